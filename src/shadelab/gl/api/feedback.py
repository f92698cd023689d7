"""Feedback (OpenGL 2.1 section 5.3): ``glFeedbackBuffer``, ``glPassThrough`` and
``glRenderMode(GL_FEEDBACK)`` (in :mod:`.selection`, with GL_SELECT).

In GL_FEEDBACK mode nothing is drawn: every point, line segment and triangle that
survives culling and clipping is written to the feedback buffer as a token and its
vertices, each vertex as the buffer's type asks: window x, y (GL_2D), and z (GL_3D), the
colour (GL_3D_COLOR; lit when lighting is on; each vertex's own, also under GL_FLAT, as
Mesa reports it), the
texture coordinates (GL_3D_COLOR_TEXTURE, through the texture matrix), and clip
w (GL_4D_COLOR_TEXTURE). Triangles are GL_POLYGON_TOKEN 3 (quads split along v1-v3, as
Mesa's feedback splits them); a triangle the clip volume cuts becomes the fan of
triangles (p_i, p_i+1, p_0) of the clipped polygon p_0 ... p_k-1, each GL_POLYGON_TOKEN 3,
as Mesa writes it. With two-sided lighting a back-facing triangle carries its back
colours. Segments are GL_LINE_RESET_TOKEN where the line stipple (when enabled) restarts
and GL_LINE_TOKEN otherwise, points GL_POINT_TOKEN. glBitmap, glDrawPixels and
glCopyPixels write GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN and GL_COPY_PIXEL_TOKEN with the
current raster position as the vertex (its window coordinates and clip w, colour and
texture coordinates; nothing when it is invalid). ``glRenderMode(GL_RENDER)`` returns the
records as PyOpenGL's ``parseFeedback`` does: tuples (token, vertices...) whose vertices
have ``vertex``, ``color`` and ``texture``; -1 when the buffer overflowed.
"""

from __future__ import annotations

import copy

import numpy as np

from ...raster.kernels import CULL_BACK, CULL_BOTH, CULL_FRONT
from ..constants import (
    GL_2D,
    GL_3D,
    GL_3D_COLOR,
    GL_3D_COLOR_TEXTURE,
    GL_4D_COLOR_TEXTURE,
    GL_BITMAP_TOKEN,
    GL_COPY_PIXEL_TOKEN,
    GL_DRAW_PIXEL_TOKEN,
    GL_FEEDBACK,
    GL_FEEDBACK_BUFFER_SIZE,
    GL_FEEDBACK_BUFFER_TYPE,
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_LINE_RESET_TOKEN,
    GL_LINE_STIPPLE,
    GL_LINE_TOKEN,
    GL_PASS_THROUGH_TOKEN,
    GL_POINT_TOKEN,
    GL_POLYGON_TOKEN,
)
from ..context import GLError
from .calls import gl
from .selection import CLIP_VOLUME, clip_polygon, result_buffer

__all__ = ["glFeedbackBuffer", "glPassThrough"]

# type -> (position size, colour?, texture?)
TYPES = {GL_2D: (2, False, False), GL_3D: (3, False, False), GL_3D_COLOR: (3, True, False),
         GL_3D_COLOR_TEXTURE: (3, True, True), GL_4D_COLOR_TEXTURE: (4, True, True)}



class Feedback:
    """The feedback state: buffer (float32 (size,)), type, values written (count; more
    than the size after an overflow)."""

    def __init__(self):
        self.buffer = None
        self.type = GL_2D
        self.count = 0

    def write(self, values):
        for v in values:
            if self.count < len(self.buffer):
                self.buffer[self.count] = v
            self.count += 1


class Vertex:
    """A feedback vertex, as PyOpenGL's ``OpenGL.GL.feedback.Vertex``."""

    __slots__ = ("color", "texture", "vertex")

    def __init__(self, vertex, color=None, texture=None):
        self.vertex, self.color, self.texture = vertex, color, texture

    def __repr__(self):
        return f"Vertex({self.vertex!r}, {self.color!r}, {self.texture!r})"


def _state(ctx) -> Feedback:
    if ctx.feedback is None:
        ctx.feedback = Feedback()
    return ctx.feedback


@gl(compiled=False)
def glFeedbackBuffer(ctx, size, type, buffer=None):
    """Set the feedback buffer: ``size`` floats of vertex ``type`` (GL_2D, GL_3D,
    GL_3D_COLOR, GL_3D_COLOR_TEXTURE, GL_4D_COLOR_TEXTURE); returns it (a float32 array,
    ``buffer`` itself when given). GL_INVALID_ENUM for another type, GL_INVALID_VALUE for
    a negative size, GL_INVALID_OPERATION in GL_FEEDBACK mode."""
    size, type = int(size), int(type)
    if type not in TYPES:
        raise GLError(GL_INVALID_ENUM)
    if size < 0:
        raise GLError(GL_INVALID_VALUE)
    if ctx.render_mode == GL_FEEDBACK:
        raise GLError(GL_INVALID_OPERATION)
    buffer = result_buffer(buffer, size, np.float32, "glFeedbackBuffer")
    fb = _state(ctx)
    fb.buffer, fb.type, fb.count = buffer[:size], type, 0
    return buffer


@gl()
def glPassThrough(ctx, token):
    """In GL_FEEDBACK mode, write GL_PASS_THROUGH_TOKEN and ``token`` (ignored otherwise)."""
    if ctx.render_mode == GL_FEEDBACK:
        ctx.state_change()
        _state(ctx).write((GL_PASS_THROUGH_TOKEN, float(np.float32(token))))


def feedback_queries(ctx):
    fb = _state(ctx)
    return {GL_FEEDBACK_BUFFER_SIZE: 0 if fb.buffer is None else len(fb.buffer),
            GL_FEEDBACK_BUFFER_TYPE: fb.type}


def begin_feedback(ctx):
    """glRenderMode(GL_FEEDBACK): GL_INVALID_OPERATION without a feedback buffer."""
    fb = _state(ctx)
    if fb.buffer is None:
        raise GLError(GL_INVALID_OPERATION)
    fb.count = 0


def end_feedback(ctx):
    """Leaving GL_FEEDBACK: the records (PyOpenGL's parsed form), or -1 after an overflow."""
    fb = _state(ctx)
    n, fb.count = fb.count, 0
    if n > len(fb.buffer):
        return -1
    return parse(fb.buffer, n, fb.type)


def parse(buffer, count, type):
    """The first ``count`` values of a feedback ``buffer`` of vertex ``type`` as records."""
    size, color, texture = TYPES[type]
    per = size + 4 * color + 4 * texture

    def vertex(i):
        v = buffer[i:i + size]
        c = buffer[i + size:i + size + 4] if color else None
        t = buffer[i + size + 4:i + per] if texture else None
        return Vertex(v, c, t), i + per
    out, i = [], 0
    while i < count:
        token = int(buffer[i])
        i += 1
        if token in (GL_POINT_TOKEN, GL_BITMAP_TOKEN, GL_DRAW_PIXEL_TOKEN, GL_COPY_PIXEL_TOKEN):
            v, i = vertex(i)
            out.append((token, v))
        elif token in (GL_LINE_TOKEN, GL_LINE_RESET_TOKEN):
            a, i = vertex(i)
            b, i = vertex(i)
            out.append((token, a, b))
        elif token == GL_POLYGON_TOKEN:
            k = int(buffer[i])
            i += 1
            rec = [token]
            for _ in range(k):
                v, i = vertex(i)
                rec.append(v)
            out.append(tuple(rec))
        elif token == GL_PASS_THROUGH_TOKEN:
            out.append((token, buffer[i]))
            i += 1
        else:
            raise ValueError(f"unrecognised token {token} in the feedback buffer")
    return out


def feedback_raster(ctx, token):
    """glBitmap, glDrawPixels, glCopyPixels in GL_FEEDBACK mode: ``token`` and the current
    raster position as a vertex (window x, y, z, clip w, raster colour and texture
    coordinates, as the buffer's type asks); nothing when the raster position is
    invalid."""
    rp = ctx.raster_pos
    if not rp.valid:
        return
    fb = _state(ctx)
    size, want_color, want_tex = TYPES[fb.type]
    values = [token] + [float(v) for v in rp.window[:size]]
    if want_color:
        values += [float(v) for v in rp.color]
    if want_tex:
        values += [float(v) for v in rp.texcoord]
    fb.write(values)


def _vertex_attrs(geo, colors):
    """(n, 12) float64: clip coordinates, colours clamped to [0, 1], texture coordinates."""
    clip = np.ascontiguousarray(geo.clip, np.float64)
    n = len(clip)
    C = np.asarray(colors, np.float64)
    C = np.broadcast_to(C, (n, 4)) if len(C) != n else C
    T = np.zeros((n, 4)) if geo.T is None else np.asarray(geo.T, np.float64)
    if geo.T is None:
        T[:, 3] = 1.0
    return np.concatenate([clip, np.clip(C, 0.0, 1.0), T], axis=1)


def _back_colors(ctx, geo, st):
    """The vertices' colours lit with the back material and the reversed normals (two-sided
    lighting's back faces), as glPolygonMode's back faces are lit."""
    from ...raster.pipeline import Geometry
    bst = copy.copy(st)
    bst.mats_f, bst.alpha_f, bst.cm_front = st.mats_b, st.alpha_b, st.cm_back
    bgeo = Geometry(geo.P, -geo.N, geo.clip, geo.C, geo.vmat, geo.faces, geo.prov, geo.CV,
                    geo.T)
    return ctx.vertex_colors(bgeo, bst)


def feedback_primitives(ctx, geo, st, colors, restart=None):
    """GL_FEEDBACK: write the primitives ``geo.faces`` ((m, 3), (m, 2) or (m, 1) into
    ``geo.clip`` (n, 4)) with their vertex ``colors`` (n, 4) to the feedback buffer."""
    fb = _state(ctx)
    size, want_color, want_tex = TYPES[fb.type]
    clip = np.ascontiguousarray(geo.clip, np.float64)
    attrs = _vertex_attrs(geo, colors)                                  # (n, 12)
    faces = np.asarray(geo.faces, np.int64)
    back = None
    if faces.shape[1] == 3 and want_color and st.two_side:
        back = _vertex_attrs(geo, _back_colors(ctx, geo, st))
    stipple = bool(ctx.enabled[GL_LINE_STIPPLE])
    vx, vy, vw, vh = (float(v) for v in st.viewport)
    dn, df = (float(v) for v in st.depth_range)

    def vertex_values(a):
        x, y, z, w = a[:4]
        out = [(x / w + 1.0) * 0.5 * vw + vx, (y / w + 1.0) * 0.5 * vh + vy]
        if size >= 3:
            out.append((z / w) * 0.5 * (df - dn) + 0.5 * (df + dn))
        if size == 4:
            out.append(w)
        if want_color:
            out += list(a[4:8])
        if want_tex:
            out += list(a[8:12])
        return out

    for k, f in enumerate(faces):
        poly = attrs[f].copy()
        if len(f) == 3 and (st.cull != 0 or back is not None):
            det = np.linalg.det(clip[f][:, (0, 1, 3)])
            front = (det > 0) == bool(st.ccw_front)
            if (st.cull in (CULL_BACK, CULL_BOTH) and not front) or \
                    (st.cull in (CULL_FRONT, CULL_BOTH) and front):
                continue
            if back is not None and not front:
                poly = back[f].copy()
        d = poly[:, :4] @ CLIP_VOLUME.T
        inside = bool((d >= 0).all())
        if inside:
            kept = poly
        elif len(f) == 1:
            continue
        elif len(f) == 2:                       # the segment's part inside each plane
            t0, t1 = 0.0, 1.0
            for d0, d1 in d.T:
                if d0 < 0 and d1 < 0:
                    t0, t1 = 1.0, 0.0
                    break
                if d0 < 0:
                    t0 = max(t0, d0 / (d0 - d1))
                elif d1 < 0:
                    t1 = min(t1, d0 / (d0 - d1))
            if t0 >= t1:
                continue
            kept = np.array([poly[0] + t0 * (poly[1] - poly[0]),
                             poly[0] + t1 * (poly[1] - poly[0])])
        else:
            kept = clip_polygon(poly)
            if len(kept) < 3:
                continue
        values = []
        if len(f) == 3:
            # the clipped polygon as the fan (p_i, p_i+1, p_0), as Mesa's feedback writes it
            for i in range(1, len(kept) - 1):
                values += [GL_POLYGON_TOKEN, 3]
                for a in kept if inside else (kept[i], kept[i + 1], kept[0]):
                    values += vertex_values(a)
            fb.write(values)
            continue
        if len(f) == 1:
            values.append(GL_POINT_TOKEN)
        else:
            reset = stipple and (restart is None or bool(restart[k]))
            values.append(GL_LINE_RESET_TOKEN if reset else GL_LINE_TOKEN)
        for a in kept:
            values += vertex_values(a)
        fb.write(values)
