"""The fixed-function pipeline: one draw of triangles, stage by stage.

Every raster picture goes through :func:`draw`: ``shadelab.render`` (a scene,
``raster/scene.py``), every ``shadelab.gl`` draw call (``gl/context.py``) and
radiosity's display. What differs between them is data: a :class:`Geometry`
(eye-space vertices, clip coordinates, colours, materials, provoking vertices)
and a :class:`DrawState` (lights, materials, the light model, fog, shading and
the raster state), never a second path. The stages, in OpenGL's order:

1. **vertex lighting**: the vertices some visible triangle needs are lit, front
   or back side, by the one illumination model (``shadelab.lighting``); for
   the lecture's flat shading, the face centroids instead;
2. **clipping** (``clip.py``) at the near plane, a guard band and the user clip
   planes (``DrawState.clip_planes``); vertices made
   by clipping get the lit colours interpolated, as OpenGL lights before it clips;
3. **rasterization** (``kernels.py``): coverage with the top-left rule, the
   depth test, the id of the nearest triangle per pixel (a visibility buffer);
4. **interpolation** (``planes.py``): float32 plane equations of each visible
   triangle's attributes, evaluated as llvmpipe does, perspective-correct or
   affine; for Phong shading, eye position, normal and colour per pixel, each
   pixel then lit by ``shadelab.lighting``;
5. **fragment operations** (``fragment.py``) in OpenGL's order, into the
   colour and alpha buffers.

Lighting is computed once per vertex (or pixel) that is seen: the rasterizer
runs before stage 1's arithmetic, which only needs to know which vertices the
visible triangles use.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..budget import LIMITS
from ..lighting.kernels import shade_fast
from ..lighting.packing import (
    AMB,
    ATM_MODE,
    ATM_RADIAL,
    ATT,
    ATT_CAP,
    CM_AMBIENT_AND_DIFFUSE,
    CM_DIFFUSE,
    CM_NONE,
    COS_CUT,
    DIF,
    DIRECTIONAL,
    KIND,
    LIGHT_WIDTH,
    M_ALPHA,
    OVERFLOW,
    OVERFLOW_CLAMP,
    NO_CONE,
    POS,
    SEPARATE_SPECULAR,
    SPE,
)
from ..texture import bump as _bump
from ..texture import kernels as _texk
from ..texture import surface as _surf
from ..texture.image import ENVS, FORMATS, NO_TEXTURE, TP, TP_WIDTH, Texture, pack, pack_units
from . import fragment as _fr
from . import ops as _ops
from . import ordered as _ord
from . import planes as _pl
from .clip import clip_triangles
from .kernels import CULL_NONE, LESS, VisBuffer, fill_rgb, fill_rows, rasterize
from .planes import compact
from .shade import FLAT, GOURAUD, PHONG, face_points, vertex_needs

__all__ = ["Geometry", "DrawState", "Framebuffer", "draw", "FLAT", "GOURAUD", "PHONG",
           "MAX_PIXELS", "FLAT_POINTS", "shade_finite"]

MAX_PIXELS = LIMITS["pixels"]    # the pixel budget of one frame (about 7000 x 7000)
FLAT_POINTS = ("provoking", "centroid")
TOP_IS_YMAX = False
"""Which horizontal edges the top-left rule treats as top (measured against llvmpipe)."""


class Geometry:
    """Triangles ready to draw.

    P : (n, 3) float32 eye-space positions; N : (n, 3) float32 eye-space normals;
    clip : (n, 4) float64 clip coordinates; C : (n, 4) float32 vertex colours
    (unclamped), or (1, 4) when one colour serves all vertices and the draw does
    not read per-vertex colours; vmat : (n,) int32 material row of each vertex;
    faces : (m, 3) int64; prov : (m,) int64 provoking vertex of each face (its
    colour and material serve flat shading); CV : (n,) bool, the colour is a
    per-vertex attribute (else the current colour for the whole draw, a uniform:
    Mesa's shaders then see the exact constant); T : (n, 4) float32 texture
    coordinates (s, t, r, q), or None (read only when the state textures); fog : (n,)
    float32 fog coordinates that fog reads in place of the eye-plane distance (OpenGL's
    GL_FOG_COORDINATE source, their absolute values), or None (set after construction).
    """

    __slots__ = ("P", "N", "clip", "C", "vmat", "faces", "prov", "CV", "T", "fog")

    def __init__(self, P: np.ndarray, N: np.ndarray, clip: np.ndarray, C: np.ndarray,
                 vmat: np.ndarray, faces: np.ndarray, prov: np.ndarray,
                 CV: np.ndarray | None = None, T: np.ndarray | None = None) -> None:
        self.P, self.N, self.clip, self.C = P, N, clip, C
        self.vmat, self.faces, self.prov = vmat, faces, prov
        self.CV = np.ones(len(P), bool) if CV is None else CV
        self.T = T
        self.fog = None


class DrawState:
    """Everything a draw reads besides the geometry; defaults in :data:`DrawState.DEFAULTS`.

    lighting : light the vertices (else the colours ``C`` are drawn as they are);
    lights (k, LIGHT_WIDTH), model (MODEL_WIDTH,), atm (ATM_WIDTH,) : packed, eye space;
    mats_f, mats_b : (M, MATERIAL_WIDTH) front and back material rows; alpha_f,
    alpha_b : (M,) their alphas (default: the rows' ``M_ALPHA``);
    cm_front, cm_back : colour-material mode per side; two_side : two-sided lighting;
    shade : FLAT, GOURAUD or PHONG; flat_point : where flat shading lights a face,
    "provoking" (OpenGL: the provoking vertex) or "centroid" (the lecture: the face
    centroid with the face normal); perspective : perspective-correct interpolation
    (else affine in screen space);
    viewport (x, y, w, h) or None (the whole buffer); depth_range (near, far);
    cull : CULL_*; ccw_front; depth_test, depth_func (LESS...), depth_write;
    scissor (x, y, w, h) or None; background : RGB that the pixels this draw does
    not cover get (alpha 0), or None to leave them; texture : None, or the packed
    texture and its environment ``shadelab.texture.pack(...)`` (texels, levels,
    params) applied to every fragment (needs ``Geometry.T``); bump : None, or
    ``(kind, texture, scale)`` with kind "height" (Blinn's bump map, height =
    scale x red channel, eye-space units) or "normal" (a tangent-space normal map)
    and texture a ``shadelab.texture.Texture``, read at ``Geometry.T`` under Phong
    shading (tangents from the texture coordinates; ignored by flat and Gouraud);
    clip_planes : None, or (k, 4) float64 user clip planes (glClipPlane, k <= 6) in
    clip space: a vertex is kept where p . (x_c, y_c, z_c, w_c) >= 0.
    ops : None, or the
    packed per-fragment state ``raster.ops.pack(...)`` (alpha test, stencil,
    blending, logic op, masks; its depth slots are filled from the depth fields),
    which sends the draw through the ordered path when it needs every fragment
    (``raster.ordered.needs_ordered``); polygon_offset : None or (factor,
    units * r), added to each triangle's window depth; shadow : None, or the
    lights' :class:`~shadelab.raster.shadow.ShadowMaps` (in the shading frame), whose
    visibility scales each light's diffuse and specular terms wherever the draw
    lights a point: per pixel under Phong shading, per vertex (Gouraud) or per
    face (flat) otherwise; shade_offset : None, or (dx, dy) window pixels added to the
    vertices' positions the attribute planes are set up from (not to coverage or depth):
    a multisample plane drawn with the geometry moved by -(dx, dy) still shades at the
    pixel centre (``shadelab.gl.multisample``); surface : None, or ``{name: Texture}``
    of a material's ``map_Ks``, ``map_Ns``, ``map_Ke`` and ``map_d``
    (``texture.surface``), read at ``Geometry.T``: per pixel under Phong shading (the
    material rows per pixel, the opacity in the fragment's alpha); under flat and
    Gouraud shading map_Ks, map_Ns and map_Ke at the lit vertices (or face centroids)
    and map_d per pixel as one more texture unit (its opacity, MODULATE).
    """

    DEFAULTS = {"lighting": True, "lights": None, "mats_f": None, "mats_b": None,
                "alpha_f": None, "alpha_b": None, "model": None, "atm": None,
                "cm_front": CM_NONE, "cm_back": CM_NONE, "two_side": False, "shade": GOURAUD,
                "flat_point": "provoking", "perspective": True, "viewport": None,
                "depth_range": (0.0, 1.0), "cull": CULL_NONE, "ccw_front": True,
                "depth_test": True, "depth_func": LESS, "depth_write": True, "scissor": None,
                "background": None, "texture": None, "bump": None, "ops": None,
                "polygon_offset": None, "clip_planes": None, "shadow": None,
                "shade_offset": None, "surface": None}
    __slots__ = tuple(DEFAULTS)

    def __init__(self, **values: Any) -> None:
        unknown = set(values) - set(self.DEFAULTS)
        if unknown:
            raise TypeError(f"DrawState: unknown fields {sorted(unknown)}")
        for k, v in {**self.DEFAULTS, **values}.items():
            setattr(self, k, v)


class Framebuffer:
    """The buffers a draw writes: ``color`` (H, W, 3) and ``alpha`` (H, W) float32,
    ``vis`` a :class:`~shadelab.raster.kernels.VisBuffer` (depth, triangle ids), all
    in window order (row 0 at the bottom); ``next_tri_id`` the first id of the next
    draw. ``shadelab.gl``'s context has the same attributes.

    ``alpha=False`` keeps no alpha (``alpha`` is (0, 0)); ``clear=False`` leaves
    the colour unset, for a caller whose first draw fills the background.
    ``stencil=True`` adds an 8-bit stencil buffer ``stencil`` (H, W) uint8, cleared
    to 0 (else (0, 0): none).
    """

    def __init__(self, width: int, height: int, clear_depth: float = 1.0, *,
                 alpha: bool = True, clear: bool = True, stencil: bool = False) -> None:
        self.color = np.empty((height, width, 3), np.float32)
        self.alpha = np.empty((height, width) if alpha else (0, 0), np.float32)
        self.stencil = np.zeros((height, width) if stencil else (0, 0), np.uint8)
        if clear:
            fill_rgb(self.color, 0.0, 0.0, 0.0)
            fill_rows(self.alpha, np.float32(0.0))
        self.vis = VisBuffer(width, height, clear_depth)
        self.next_tri_id = 0


def draw(fb: Framebuffer | Any, geo: Geometry, st: DrawState) -> int:
    """Draw ``geo`` into the framebuffer ``fb`` (a :class:`Framebuffer` or a GL
    context). Returns the number of triangles rasterized (after clipping)."""
    H, W = fb.vis.height, fb.vis.width
    faces = geo.faces
    cr = clip_triangles(geo.clip, faces, W, H, st.clip_planes) if len(faces) else None
    m = len(cr.faces) if cr is not None else 0
    if m == 0:
        _fill_background(fb, st)
        return 0
    faces_c, src = cr.faces, cr.face_src
    if geo.fog is not None and st.shade == PHONG and st.lighting and st.atm[ATM_MODE] != 0.0:
        raise NotImplementedError("fog coordinates (GL_FOG_COORDINATE) under per-pixel "
                                  "lighting (GL_PHONG_WIN) are not supported")
    fs = _fragment_state(st)
    stencil = _stencil(fb)
    if fs is not None and _ord.depth_only(fs, stencil.shape[0] != 0):
        return _depth_only(fb, st, cr, faces_c, src, m)
    if fs is not None and _ord.needs_ordered(fs, stencil.shape[0] != 0):
        return _ordered(fb, geo, st, cr, faces_c, src, m, fs, stencil)
    off = fb.next_tri_id
    if off + m >= 2 ** 31 - 1:                  # ids wrap: earlier draws' ids are not needed
        fb.vis.tri.fill(-1)
        off = 0
    fb.next_tri_id = off + m
    viewport = st.viewport if st.viewport is not None else (0, 0, W, H)
    vis, verts = rasterize(cr.clip, faces_c, W, H, viewport=viewport, depth_range=st.depth_range,
                           cull=st.cull, ccw_front=st.ccw_front, depth_test=st.depth_test,
                           depth_func=st.depth_func, depth_write=st.depth_write,
                           top_is_ymax=TOP_IS_YMAX, buffers=fb.vis, tri_offset=off,
                           scissor=st.scissor, barycentrics=False,   # planes interpolate
                           polygon_offset=st.polygon_offset)
    y0, y1 = _pl.row_range(verts.Y, faces_c, H)
    seen = np.zeros(m, np.uint8)
    _pl.mark_rows(y1 - y0, vis.tri, off, m, y0, seen)
    slot = np.empty(m, np.int32)
    k = _pl.compact(seen, slot)          # plane tables for the visible triangles only
    if k == 0:
        _fill_background(fb, st)
        return m
    xw, yw, oow = _window_f32(cr, st, viewport, H)
    if st.shade == PHONG and st.lighting:
        _phong(fb, geo, st, cr, faces_c, src, slot, k, verts.facing, xw, yw, oow, off, m)
        return m
    _smooth_or_flat(fb, geo, st, cr, faces_c, src, seen, slot, k, verts.facing, xw, yw, oow,
                    off, m, y0, y1)
    return m


def _fragment_state(st):
    """The packed per-fragment state (``ops.pack``) of the draw, its depth test from the
    draw state's depth fields; None when the state sets no per-fragment operation
    beyond the depth test (``DrawState.ops`` None)."""
    return None if st.ops is None else _ops.fragment_state(st)


_NO_STENCIL = np.zeros((0, 0), np.uint8)


def _stencil(fb):
    s = getattr(fb, "stencil", None)
    return _NO_STENCIL if s is None else s


def _window_f32(cr, st, viewport, H):
    """float32 window x, y and 1/w of the clipped vertices in llvmpipe's frame for the
    attribute planes: y down from the top of the H-row buffer (the state tracker flips
    the viewport: scale -h/2, translate H - (y + h/2)), so a window row y reads the
    planes at H - 1 - y (``planes.plane_y``)."""
    vx, vy, vw, vh = viewport
    nc = len(cr.clip)
    xw = np.empty(nc, np.float32)
    yw = np.empty(nc, np.float32)
    oow = np.empty(nc, np.float32)
    _pl.window_f32(cr.clip, float(vx), float(H - vy), float(vw), float(-vh), xw, yw, oow)
    if not st.perspective:
        oow[:] = 1.0                     # affine: every attribute linear in window space
    if st.shade_offset is not None:      # attributes at the unmoved positions
        xw += np.float32(st.shade_offset[0])
        yw -= np.float32(st.shade_offset[1])
    return xw, yw, oow


def _depth_only(fb, st, cr, faces_c, src, m):
    """A draw that writes depth only (``ordered.depth_only``: every colour channel masked,
    no alpha or stencil test): the rasterizer's depth test and writes, nothing lit,
    interpolated or shaded, the colour buffers not touched (a pending clear of a
    ``gl.Context`` stays pending). Triangles go in submission order (clipping appends
    the ones it makes), so the last fragment wins where the order decides (ALWAYS,
    NOTEQUAL), as on the ordered path."""
    _fill_background(fb, st)
    if not (st.depth_test and st.depth_write):
        return m                         # the depth buffer is written only through the test
    if len(src) > 1 and np.any(src[1:] < src[:-1]):
        order = np.argsort(src, kind="stable")
        faces_c = np.ascontiguousarray(faces_c[order])
    off = fb.next_tri_id
    if off + m >= 2 ** 31 - 1:
        fb.vis.tri.fill(-1)
        off = 0
    fb.next_tri_id = off + m
    H, W = fb.vis.height, fb.vis.width
    viewport = st.viewport if st.viewport is not None else (0, 0, W, H)
    rasterize(cr.clip, faces_c, W, H, viewport=viewport, depth_range=st.depth_range,
              cull=st.cull, ccw_front=st.ccw_front, depth_test=True, depth_func=st.depth_func,
              depth_write=True, top_is_ymax=TOP_IS_YMAX, buffers=fb.vis, tri_offset=off,
              scissor=st.scissor, barycentrics=False, polygon_offset=st.polygon_offset)
    return m


def _ordered(fb, geo, st, cr, faces_c, src, m, fs, stencil):
    """The ordered path (``ordered.py``): every triangle, in submission order, through the
    per-fragment operations ``fs``."""
    H, W = fb.vis.height, fb.vis.width
    viewport = st.viewport if st.viewport is not None else (0, 0, W, H)
    X, Y, Z, bbox, facing = _ord.prepare(cr.clip, faces_c, W, H, viewport, st.depth_range,
                                         st.cull, st.ccw_front, st.scissor)
    seen = (facing != 0).astype(np.uint8)
    slot = np.empty(m, np.int32)
    k = compact(seen, slot)
    if k == 0:
        _fill_background(fb, st)
        return m
    xw, yw, oow = _window_f32(cr, st, viewport, H)
    if st.shade == PHONG and st.lighting:
        _phong_ordered(fb, geo, st, cr, faces_c, src, slot, k, X, Y, Z, bbox, facing, xw, yw,
                       oow, fs, stencil)
        return m
    _smooth_or_flat(fb, geo, st, cr, faces_c, src, seen, slot, k, facing, xw, yw, oow, 0, m,
                    0, H, ordered=(X, Y, Z, bbox, facing, fs, stencil))
    return m


def _phong_ordered(fb, geo, st, cr, faces_c, src, slot, nvis, X, Y, Z, bbox, facing, xw, yw,
                   oow, fs, stencil):
    """Phong shading on the ordered path: the fragments listed in submission order, lit in
    one batch (textures, bump and surface maps read per fragment as :func:`_phong` reads
    them per pixel), then through the fragment operations in that order (``ordered.py``)."""
    faces = geo.faces
    cm = st.cm_front if st.cm_front != CM_NONE else st.cm_back
    P = np.ascontiguousarray(_ext(cr, geo.P, faces))
    N = np.ascontiguousarray(_ext(cr, geo.N, faces))
    C3 = geo.C[:, :3] if len(geo.C) == len(geo.P) else np.repeat(geo.C[:1, :3], len(geo.P), 0)
    C = np.ascontiguousarray(_ext(cr, np.ascontiguousarray(C3, np.float32), faces))
    pcoef = np.empty((nvis, 10, 3), np.float32)
    _pl.setup_planes_phong(faces_c, slot, xw, yw, oow, P, N, C, pcoef)
    order = np.argsort(src, kind="stable")          # submission order: clipping appends fans
    of, ou = (0.0, 0.0) if st.polygon_offset is None else map(float, st.polygon_offset)
    xy = np.empty((0, 2), np.int64)
    ft = np.empty(0, np.int64)
    fz = np.empty(0, np.float32)
    n = _ord.list_fragments(order, faces_c, X, Y, Z, bbox, facing, TOP_IS_YMAX, of, ou, False,
                            xy, ft, fz)
    if st.background is not None:
        _fill_background(fb, st)
    if n == 0:
        return
    xy = np.empty((n, 2), np.int64)
    ft = np.empty(n, np.int64)
    fz = np.empty(n, np.float32)
    _ord.list_fragments(order, faces_c, X, Y, Z, bbox, facing, TOP_IS_YMAX, of, ou, True, xy,
                        ft, fz)
    Pc = np.empty((n, 3), np.float32)
    Nc = np.empty((n, 3), np.float32)
    Cc = np.empty((n if cm != CM_NONE else 0, 3), np.float32)
    midc = np.empty(n, np.int32)
    fmat = np.ascontiguousarray(geo.vmat[geo.prov[src]], np.int32)
    mats = np.ascontiguousarray(np.vstack([st.mats_f, st.mats_b]), np.float64)
    _ord.gather_fragments(xy, ft, slot, pcoef, facing, bool(st.two_side), fmat, len(st.mats_f),
                          Pc, Nc, Cc, midc, fb.vis.height)
    Nc, mats, midc, texel, tp = _pixel_inputs(fb, geo, st, cr, faces_c, src, slot, nvis, facing,
                                              xw, yw, oow, P, Nc, mats, midc, (xy, ft))
    cp, cs = shade_finite(Pc, Nc, midc, _lights(st), mats, st.model,
                        colors=Cc if cm != CM_NONE else None, cm_mode=int(cm),
                        vis=_vis(st, Pc, Nc))
    af, _ = _alphas(geo, st)
    texel, tp = _combine_units(texel, tp, cp, af[geo.prov[0]])
    _ord.apply_lit(xy, fz, ft, facing, Pc, cp, cs, np.float32(af[geo.prov[0]]),
                   int(st.model[OVERFLOW]), st.atm, texel, tp, fs, fb.color, fb.alpha,
                   fb.vis.depth, stencil)


# -- stage 1: vertex colours ----------------------------------------------------------------------


def shade_finite(P: np.ndarray, N: np.ndarray, mat_ids: np.ndarray, lights: np.ndarray,
                 materials: np.ndarray, model: np.ndarray, colors: np.ndarray | None = None,
                 cm_mode: int = 0,
                 vis: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """:func:`shade_fast` (same arguments; (n, 3) float32 primary and secondary) that
    never returns NaN or infinity, where the illumination model keeps them (a NaN
    normal; eye-space positions near 1e30, whose squares overflow to inf - inf).

    A point whose normal is not finite is lit as Mesa lights it: its NaN N.L and
    N.H read as 0 in ``max(N.L, 0)`` and as false in ``N.L > 0``, which leaves the
    emission and the ambient terms, the model evaluated with N = 0. What is still
    not finite then is NaN -> 0 (Mesa stores a NaN colour as 0) and +-inf -> the
    largest float32 (the colour clamp makes it 1)."""
    cp, cs = shade_fast(P, N, mat_ids, lights, materials, model, colors=colors,
                        cm_mode=cm_mode, vis=vis)
    if np.isfinite(cp).all() and np.isfinite(cs).all():
        return cp, cs
    N = np.asarray(N, np.float32)
    idx = np.flatnonzero(~np.isfinite(N).all(axis=1)
                         & ~(np.isfinite(cp).all(axis=1) & np.isfinite(cs).all(axis=1)))
    if len(idx):
        mids = np.broadcast_to(mat_ids, (len(N),))[idx]
        zp, zs = shade_fast(np.asarray(P, np.float32)[idx], np.zeros((len(idx), 3), np.float32),
                            mids, lights, materials, model,
                            colors=None if colors is None else np.asarray(colors)[idx],
                            cm_mode=cm_mode, vis=None if vis is None else np.asarray(vis)[idx])
        cp[idx], cs[idx] = zp, zs
    idx = np.flatnonzero(~(np.isfinite(cp).all(axis=1) & np.isfinite(cs).all(axis=1)))
    if len(idx):
        # where |P - light|^2 overflows (positions near 1e30) the lights are the
        # ambient terms Mesa keeps there (far_lights); emission and the scene's
        # ambient remain
        mids = np.broadcast_to(mat_ids, (len(cp),))[idx]
        zp, zs = shade_fast(np.zeros((len(idx), 3), np.float32),
                            np.zeros((len(idx), 3), np.float32), mids, far_lights(lights),
                            materials, model,
                            colors=None if colors is None else np.asarray(colors)[idx],
                            cm_mode=cm_mode)
        cp[idx], cs[idx] = zp, zs
    for c in (cp, cs):
        np.nan_to_num(c, copy=False, nan=0.0)
    return cp, cs


def far_lights(lights: np.ndarray) -> np.ndarray:
    """What each packed light (L, LIGHT_WIDTH) gives a point at an overflowing
    distance, as Mesa evaluates it there: the unit vector to the light is 0, so
    N.L = 0 (no diffuse or specular term) and cos(phi) = 0, outside a cone; zero
    attenuation coefficients are left out, so f_att = 1 / c1 when c2 = c3 = 0 and
    0 otherwise. Returned as directional lights of ambient f_att * spot * ambient."""
    L = np.array(np.reshape(lights, (-1, LIGHT_WIDTH)), np.float64)
    for row in L:
        f = 1.0
        if row[KIND] != DIRECTIONAL:
            c1, c2, c3 = row[ATT:ATT + 3]
            f = 0.0 if c2 != 0.0 or c3 != 0.0 or c1 == 0.0 else 1.0 / c1
            if row[ATT_CAP]:
                f = min(f, 1.0)
        if row[COS_CUT] != NO_CONE:     # cos(phi) = 0 < cos(cutoff) for cutoff < 90
            f = 0.0
        row[AMB:AMB + 3] *= f
        row[DIF:DIF + 3] = row[SPE:SPE + 3] = 0.0
        row[KIND], row[COS_CUT] = DIRECTIONAL, NO_CONE
        row[POS:POS + 3] = (0.0, 0.0, 1.0)
    return L


def _vis(st, P, N):
    """Per-light visibility (n, L) at points P, N of the shading frame, or None
    without shadow maps."""
    return None if st.shadow is None else st.shadow.visibility(P, N)


def _light(P, N, vmat, cols, cm_mode, lights, mats, model, need, shadow=None):
    """Lit primary and secondary colours (n, 3) float32 of the points with ``need``
    set, by the one illumination model; zeros elsewhere. ``shadow``: the draw's
    shadow maps (DrawState.shadow) or None."""
    n = len(P)
    colors = cols if cm_mode != CM_NONE else None
    if np.count_nonzero(need) > n // 3:          # gathering would cost more than it saves
        vis = None if shadow is None else shadow.visibility(P, N)
        return shade_finite(P, N, vmat, lights, mats, model, colors=colors, cm_mode=cm_mode,
                          vis=vis)
    idx = np.flatnonzero(need)
    vis = None if shadow is None else shadow.visibility(P[idx], N[idx])
    cp, cs = shade_finite(P[idx], N[idx], vmat[idx], lights, mats, model,
                        colors=None if colors is None else colors[idx], cm_mode=cm_mode,
                        vis=vis)
    vp = np.zeros((n, 3), np.float32)
    vs = np.zeros((n, 3), np.float32)
    vp[idx], vs[idx] = cp, cs
    return vp, vs


def _alphas(geo, st):
    """Per-vertex alpha (n,) float32 of the front and back sides, clamped to [0, 1]:
    the colour's where lighting is off or colour material sets the diffuse colour,
    else the material's."""
    n = len(geo.P)
    ca = np.broadcast_to(np.clip(geo.C[:, 3], 0.0, 1.0).astype(np.float32), (n,))
    if not st.lighting:
        return ca, ca
    af = ca if st.cm_front in (CM_DIFFUSE, CM_AMBIENT_AND_DIFFUSE) else \
        _material_alpha(st, geo.vmat, front=True)
    if not st.two_side:
        return af, af
    ab = ca if st.cm_back in (CM_DIFFUSE, CM_AMBIENT_AND_DIFFUSE) else \
        _material_alpha(st, geo.vmat, front=False)
    return af, ab


def _material_alpha(st, vmat, front):
    """(n,) float32 alpha of each vertex's material, in [0, 1]."""
    rows = st.alpha_f if front else st.alpha_b
    if rows is None:
        rows = (st.mats_f if front else st.mats_b)[:, M_ALPHA]
    rows = np.clip(np.asarray(rows, np.float32), 0.0, 1.0)
    if len(rows) and rows.min() == rows.max():   # one alpha: no per-vertex gather
        return np.broadcast_to(rows[:1], (len(vmat),))
    return rows[vmat]


def _lights(st):
    return st.lights if st.lights is not None else np.zeros((0, LIGHT_WIDTH))


def _colors(geo, st, cr, src, seen, facing):
    """Stage 1: what the colour planes interpolate.

    Returns (vfp, vfs, vbp, vbs, va, ba, prov, cvert): primary and secondary RGB
    of the front and back sides and alphas per row, the row flat shading reads
    for each input face, and which rows are uniform colours. Rows are vertices,
    or input faces for the lecture's centroid flat shading."""
    n = len(geo.P)
    flat = st.shade == FLAT
    two = bool(st.two_side)
    af, ab = _alphas(geo, st)
    prov = geo.prov
    cols = np.ascontiguousarray(geo.C[:, :3], np.float32) if len(geo.C) == n else None
    if st.lighting and flat and st.flat_point == "centroid":
        faces = geo.faces
        face_seen = np.zeros(len(faces), np.uint8)
        face_seen[src[seen != 0]] = 1
        which = np.flatnonzero(face_seen)
        face_facing = np.zeros(len(faces), np.int8)
        face_facing[src] = facing
        mats = np.ascontiguousarray(np.vstack([st.mats_f, st.mats_b]), np.float64)
        kk = len(which)
        Pf, Nf = np.empty((kk, 3), np.float32), np.empty((kk, 3), np.float32)
        midf = np.empty(kk, np.int32)
        use_cols = cols is not None and st.cm_front != CM_NONE
        colf = np.empty((kk if use_cols else 0, 3), np.float32)
        face_points(faces, geo.P, cols if use_cols else np.zeros((0, 3), np.float32), which,
                    face_facing, two, np.ascontiguousarray(geo.vmat[prov], np.int32),
                    len(st.mats_f), Pf, Nf, midf, colf)
        if st.surface is not None:       # the maps at the centroid's texture coordinates
            Tf = _tex_coords(geo)[faces[which]].mean(axis=1)
            mats, midf = _surface_at(st.surface, mats, midf, Tf[:, 0], Tf[:, 1])
        cp, cs = shade_finite(Pf, Nf, midf, _lights(st), mats, st.model,
                            colors=colf if use_cols else None, cm_mode=int(st.cm_front),
                            vis=_vis(st, Pf, Nf))
        fp = np.zeros((len(faces), 3), np.float32)
        fs = np.zeros((len(faces), 3), np.float32)
        fp[which], fs[which] = cp, cs
        fa, fb_ = np.ascontiguousarray(af[prov]), np.ascontiguousarray(ab[prov])
        back = face_facing < 0
        if two:                          # face_points lit back faces with the back material
            fa = np.where(back, fb_, fa).astype(np.float32)
        return (fp, fs, fp, fs, fa[:, None], fa[:, None], np.arange(len(faces)),
                np.zeros(len(faces), np.uint8))
    if st.lighting:
        need_f = np.zeros(n, np.uint8)
        need_b = np.zeros(n, np.uint8)
        vertex_needs(geo.faces, prov, src, seen, facing, two, flat, need_f, need_b)
        mats_f, vmat_f, mats_b, vmat_b = st.mats_f, geo.vmat, st.mats_b, geo.vmat
        if st.surface is not None:       # the maps at the vertices' texture coordinates
            Tv = _tex_coords(geo)
            mats_f, vmat_f = _surface_at(st.surface, mats_f, geo.vmat, Tv[:, 0], Tv[:, 1])
            if two:
                mats_b, vmat_b = _surface_at(st.surface, mats_b, geo.vmat, Tv[:, 0], Tv[:, 1])
        vfp, vfs = _light(geo.P, geo.N, vmat_f, cols, int(st.cm_front), _lights(st), mats_f,
                          st.model, need_f, st.shadow)
        vbp, vbs = vfp, vfs
        if two and need_b.any():
            vbp, vbs = _light(geo.P, -geo.N, vmat_b, cols, int(st.cm_back), _lights(st),
                              mats_b, st.model, need_b, st.shadow)
        # lit colours are computed per vertex: varyings, never uniforms
        cvert = np.zeros(n, np.uint8)
    else:
        vfp = np.ascontiguousarray(np.broadcast_to(geo.C[:, :3], (n, 3)), np.float32)
        if int(st.model[OVERFLOW]) == OVERFLOW_CLAMP:
            vfp = np.clip(vfp, 0.0, 1.0)                 # glColor clamps per vertex
        vfs = np.zeros((n, 3), np.float32)
        vbp, vbs = vfp, vfs
        # unlit colours from the current colour (no glColor between glBegin and glEnd, no
        # colour array) are uniforms of Mesa's shaders: the fragments see the exact constant
        cvert = (~geo.CV).astype(np.uint8)
    return vfp, vfs, vbp, vbs, af[:, None], ab[:, None], prov, cvert


def _ext(cr, a, faces):
    """Per-vertex values extended to the vertices clipping made (interpolated)."""
    return cr.extend(a, faces) if len(cr.new_src) else a


# -- stages 4-5: interpolation and fragments ------------------------------------------------------

def _smooth_or_flat(fb, geo, st, cr, faces_c, src, seen, slot, k, facing, xw, yw, oow, off, m,
                    y0, y1, ordered=None):
    """Flat and Gouraud shading: colour planes of the visible triangles, then the
    fragment stage: ``fragment.resolve`` over the visibility buffer, or with
    ``ordered`` = (X, Y, Z, bbox, facing, fs, stencil) every triangle in submission
    order through ``ordered.draw_triangles``."""
    faces = geo.faces
    flat = st.shade == FLAT
    vfp, vfs, vbp, vbs, va, ba, prov, cvert = _colors(geo, st, cr, src, seen, facing)
    if not flat:                         # flat reads the provoking rows, never new vertices
        vfp, vfs, vbp, vbs, va, ba = (_ext(cr, a, faces) for a in (vfp, vfs, vbp, vbs, va, ba))
    atm = st.atm
    use_fog = atm[ATM_MODE] != 0.0
    radial = use_fog and atm[ATM_RADIAL] != 0.0
    nc = len(cr.clip)
    if use_fog and geo.fog is not None:  # glFogCoord's coordinates (no radial distance)
        fogp = np.zeros((nc, 3), np.float32)
        fogp[:, 0] = np.abs(_ext(cr, np.ascontiguousarray(geo.fog, np.float32), faces))
        radial = False
    elif use_fog:                        # from the clipped positions: exact at the new vertices
        Pc = _ext(cr, geo.P, faces)
        fogp = np.empty((nc, 3), np.float32)
        fogp[:, 0] = np.abs(Pc[:, 2])
        fogp[:, 1:] = Pc[:, :2]
    else:
        fogp = np.zeros((nc, 3), np.float32)
    use_secondary = bool(st.lighting and st.model[SEPARATE_SPECULAR] != 0.0)
    a_lo, a_hi = float(min(va.min(), ba.min())), float(max(va.max(), ba.max()))
    use_alpha = a_lo != a_hi
    textured = _textured(st)
    cut = st.surface is not None and "map_d" in st.surface and st.lighting
    if textured or cut:
        texels, levels, tp = _units(st.texture) if not cut else _opacity_unit(st)
        T = _tex_coords(geo, len(tp))
        if cut:                          # the opacity unit reads unit 0's coordinates
            u0 = len(tp) - 1
            T = np.hstack([_tex_coords(geo, u0)[:, :4 * u0], _tex_coords(geo)[:, :4]])
        T = _ext(cr, np.ascontiguousarray(T), faces)
        tc = np.empty((len(T), 4 * len(tp)), np.float32)
        for u in range(len(tp)):        # unit u: (s, t, q, r), q and r only where read
            Tu = T[:, 4 * u:4 * u + 4]
            tc[:, 4 * u:4 * u + 4] = Tu[:, (0, 1, 3, 2)]
            tp[u, TP["PROJ"]] = float(np.any(Tu[:, 3] != 1.0))
    else:
        texels, levels = NO_TEXTURE
        tp = _NO_TP
        tc = np.zeros((1, 4), np.float32)
    need = np.zeros(_pl.n_attr(len(tp)), np.uint8)
    need[_pl.K_PRIMARY:_pl.K_PRIMARY + 3] = 1
    need[_pl.K_W] = 1
    need[_pl.K_SECONDARY:_pl.K_SECONDARY + 3] = use_secondary
    need[_pl.K_ALPHA] = use_alpha
    need[_pl.K_FOG] = use_fog
    need[_pl.K_EX] = need[_pl.K_EY] = radial
    if textured or cut:
        textured = True
        for u in range(len(tp)):
            ks = _pl.K_S + 4 * u
            need[ks] = need[ks + 1] = tp[u, TP["ENABLED"]] != 0.0
            need[ks + 2] = tp[u, TP["PROJ"]] != 0.0
            need[ks + 3] = tp[u, TP["COMPARE"]] != 0.0      # a depth texture's compare reads r
    coef = np.empty((k, len(need), 3), np.float32)
    ctri = np.empty(k, np.uint8)
    def c(a, dtype=None):       # C-contiguous and writable: one compiled signature for all
        return np.require(a, dtype, ["C", "W"])
    _pl.setup_planes(faces_c, src, c(prov, np.int64), slot, facing, bool(st.two_side), flat,
                     xw, yw, oow, c(vfp), c(vfs), c(vbp), c(vbs), c(va), c(ba), fogp, c(tc),
                     c(cvert), need, coef, ctri)
    fill, bg = _background(st)
    if ordered is not None:
        X, Y, Z, bbox, facing_o, fs, stencil = ordered
        if fill:
            _fill_background(fb, st)
        order = np.argsort(src, kind="stable")      # submission order: clipping appends fans
        of, ou = (0.0, 0.0) if st.polygon_offset is None else map(float, st.polygon_offset)
        H = fb.vis.height
        _ord.draw_triangles((H + _ord.BAND_ROWS - 1) // _ord.BAND_ROWS, order, faces_c, X, Y, Z,
                            bbox, facing_o, TOP_IS_YMAX, of, ou, slot, coef, ctri, flat,
                            use_secondary, use_alpha, np.float32(a_lo), int(st.model[OVERFLOW]),
                            atm, use_fog, bool(radial), texels, levels, tp, fs, fb.color,
                            fb.alpha, fb.vis.depth, stencil)
        return
    take_clear = getattr(fb, "take_clear", None)     # a gl.Context's glClear not yet written
    if not fill and take_clear is not None:
        c = take_clear()
        if c is not None:               # written here with the draw: one pass, not two
            fill, bg = True, np.asarray(c, np.float64)
    if fill:
        y0, y1 = 0, fb.vis.height
    run = _fr.resolve if tp[:, TP["ENABLED"]].any() else _fr.resolve_untextured
    run(y1 - y0, fb.vis.tri, off, slot, coef, ctri, flat, use_secondary, use_alpha,
        np.float32(a_lo), int(st.model[OVERFLOW]), atm, texels, levels, tp, y0, fill, bg,
        fb.color, fb.alpha)


def _phong(fb, geo, st, cr, faces_c, src, slot, nvis, facing, xw, yw, oow, off, m):
    """Phong shading (GL_PHONG_WIN in ``shadelab.gl``): eye position, normal and colour
    interpolated per pixel, the normal renormalised (then bumped, with ``st.bump``),
    every pixel lit by ``shadelab.lighting``; the material of each primitive's
    provoking vertex; alpha that of the first primitive. Textured: the texture
    coordinates and level of detail per pixel as flat and Gouraud shading take them
    (:func:`~shadelab.raster.fragment.pixel_texcoords`), the texel combined with the
    lit primary colour by the texture environment."""
    faces = geo.faces
    cm = st.cm_front if st.cm_front != CM_NONE else st.cm_back
    P = np.ascontiguousarray(_ext(cr, geo.P, faces))
    N = np.ascontiguousarray(_ext(cr, geo.N, faces))
    C3 = geo.C[:, :3] if len(geo.C) == len(geo.P) else np.repeat(geo.C[:1, :3], len(geo.P), 0)
    C = np.ascontiguousarray(_ext(cr, np.ascontiguousarray(C3, np.float32), faces))
    pcoef = np.empty((nvis, 10, 3), np.float32)
    _pl.setup_planes_phong(faces_c, slot, xw, yw, oow, P, N, C, pcoef)
    H = fb.vis.height
    counts = np.empty(H, np.int64)
    _pl.count_rows(H, fb.vis.tri, off, m, counts)
    row_start = np.zeros(H + 1, np.int64)
    np.cumsum(counts, out=row_start[1:])
    k = int(row_start[-1])
    Pc = np.empty((k, 3), np.float32)
    Nc = np.empty((k, 3), np.float32)
    Cc = np.empty((k if cm != CM_NONE else 0, 3), np.float32)
    midc = np.empty(k, np.int32)
    fmat = np.ascontiguousarray(geo.vmat[geo.prov[src]], np.int32)
    mats = np.ascontiguousarray(np.vstack([st.mats_f, st.mats_b]), np.float64)
    _pl.gather_planes(H, fb.vis.tri, off, slot, pcoef, facing, bool(st.two_side), fmat,
                      len(st.mats_f), row_start, Pc, Nc, Cc, midc)
    Nc, mats, midc, texel, tp = _pixel_inputs(fb, geo, st, cr, faces_c, src, slot, nvis, facing,
                                              xw, yw, oow, P, Nc, mats, midc,
                                              (off, m, k, row_start))
    cp, cs = shade_finite(Pc, Nc, midc, _lights(st), mats, st.model,
                        colors=Cc if cm != CM_NONE else None, cm_mode=int(cm),
                        vis=_vis(st, Pc, Nc))
    af, _ = _alphas(geo, st)
    texel, tp = _combine_units(texel, tp, cp, af[geo.prov[0]])
    fill, bg = _background(st)
    _fr.scatter(H, fb.vis.tri, off, m, row_start, Pc, cp, cs, np.float32(af[geo.prov[0]]),
                int(st.model[OVERFLOW]), st.atm, texel, tp, fill, bg, fb.color, fb.alpha)


def _pixel_inputs(fb, geo, st, cr, faces_c, src, slot, nvis, facing, xw, yw, oow, P, Nc, mats,
                  midc, where):
    """What Phong shading reads per pixel besides its planes: (normals (k, 3) float32,
    bumped with ``st.bump``; material rows and each pixel's row, per pixel with
    ``st.surface``; texel (k, 4) float64 and packed texture row of the texture
    environment, texel (0, 4) when untextured). ``where``: (off, m, k, row_start) for
    the pixels of the visibility buffer, or (frag_xy, frag_t) for a fragment list."""
    textured = _textured(st)
    texel, tp = np.zeros((0, 4)), _NO_TP[0]
    if not (textured or st.bump is not None or st.surface is not None):
        return Nc, mats, midc, texel, tp
    units = len(_units(st.texture)[2]) if textured else 1
    T = np.ascontiguousarray(_ext(cr, _tex_coords(geo, units), geo.faces))
    stx, face = _pixel_texcoords(fb, st, T, cr, faces_c, src, slot, nvis, facing, xw, yw, oow,
                                 where)
    if st.bump is not None:
        Nc = _bumped(st.bump, Nc, P, T, faces_c, stx, face)
    if textured and units > 1:
        # each unit's texel at its own coordinates; combined after lighting (_combine_units)
        tps = _units(st.texture)[2]
        texel = []
        for u in range(units):
            if tps[u, TP["ENABLED"]] == 0.0:
                continue
            su = stx if u == 0 else _pixel_texcoords(fb, st, T, cr, faces_c, src, slot, nvis,
                                                     facing, xw, yw, oow, where, u)[0]
            texel.append((_unit_texels(fb, st, T, cr, faces_c, src, slot, nvis, facing, xw, yw,
                                       oow, where, u, su), tps[u]))
        return Nc, mats, midc, texel, None
    if textured:
        tp = _units(st.texture)[2][0]
        texel = _unit_texels(fb, st, T, cr, faces_c, src, slot, nvis, facing, xw, yw, oow,
                             where, 0, stx)
    if st.surface is not None:
        mats, midc, texel, tp = _surface_inputs(st.surface, stx, mats, midc, texel, tp)
    return Nc, mats, midc, texel, tp


def _unit_texels(fb, st, T, cr, faces_c, src, slot, nvis, facing, xw, yw, oow, where, u, stx):
    """Texels (k, 4) float64 of texture unit ``u`` at each pixel's (s, t, lambda) ``stx``;
    a depth texture with compare mode on compares each pixel's r / q, from the unit's
    planes set up with r in t's place (the same float32 arithmetic as Gouraud's)."""
    texels, levels, tps = _units(st.texture)
    p = tps[u]
    if p[TP["COMPARE"]] == 0.0:
        return _bump.sample_at((texels, levels, p), stx[:, 0], stx[:, 1], stx[:, 2])
    Tr = T.copy()
    Tr[:, 4 * u + 1] = T[:, 4 * u + 2]
    r = _pixel_texcoords(fb, st, Tr, cr, faces_c, src, slot, nvis, facing, xw, yw, oow, where,
                         u)[0][:, 1]
    out = np.empty((len(stx), 4))
    c = np.ascontiguousarray
    _texk.sample_r_many(texels, levels, p, c(stx[:, 0]), c(stx[:, 1]), c(r), c(stx[:, 2]), out)
    return out


_REPLACE_RGBA = np.zeros(TP_WIDTH)
_REPLACE_RGBA[TP["ENABLED"]] = 1.0
_REPLACE_RGBA[TP["FORMAT"]] = FORMATS.index("RGBA")
_REPLACE_RGBA[TP["ENV"]] = ENVS.index("REPLACE")


def _combine_units(texel, tp, cp, alpha):
    """Several texture units under Phong shading: ``texel`` a list of (texels (k, 4),
    packed row) per enabled unit, combined in order with the lit primary colour ``cp``
    (k, 3) and ``alpha`` by each unit's environment (``texture.kernels.tex_env_unit``,
    as ``fragment.texture_units`` does for flat and Gouraud shading). Returns (texel
    (k, 4), tp): the result as a texel that REPLACEs the fragment's colour and alpha, or
    the arguments unchanged for one unit."""
    if tp is not None:
        return texel, tp
    k = len(cp)
    prim = np.empty((k, 4))
    prim[:, :3] = np.clip(cp, 0.0, 1.0)
    prim[:, 3] = min(max(float(alpha), 0.0), 1.0)
    cf = prim.copy()
    out = np.empty((k, 4))
    for ct, p in texel:
        _texk.tex_env_unit_many(cf, prim, np.ascontiguousarray(ct, np.float64),
                                np.ascontiguousarray(p, np.float64), out)
        cf, out = out, cf
    return cf, _REPLACE_RGBA


def _surface_inputs(surface, stx, mats, midc, texel, tp):
    """A material's map_Ks, map_Ns, map_Ke and map_d at each pixel's (s, t) and level of
    detail (``stx``): material rows per pixel (``texture.surface.surface_rows``) and the
    opacity in the texel's alpha, the texture environment MODULATE on RGBA (so the
    fragment's alpha is the material's times the map's; map_Kd's own alpha is not
    opacity). Returns (mats, midc, texel, tp)."""
    k = len(midc)
    got = {}
    for name, tex in surface.items():
        packed = pack(tex, "MODULATE")
        if packed[2][0] == 0.0:                  # incomplete: nothing to read
            continue
        base = tex.levels[tex.base_level]
        lam = _bump.map_lod((base.shape[1], base.shape[0]), stx[:, 3:7])
        got[name] = (_bump.sample_at(packed, stx[:, 0], stx[:, 1], lam), packed)
    ks, ns, ke = (got[n][0] if n in got else None for n in ("map_Ks", "map_Ns", "map_Ke"))
    if ks is not None or ns is not None or ke is not None:
        mats = _surf.surface_rows(mats[midc], None if ks is None else ks[:, :3],
                                  None if ns is None else ns[:, 0],
                                  None if ke is None else ke[:, :3])
        midc = np.arange(k, dtype=np.int32)
    if "map_d" in got:
        texel_d, packed = got["map_d"]
        a = _surf.map_alpha(texel_d, _surf.has_alpha(surface["map_d"]))
        if texel.shape[0] == 0:
            texel = np.ones((k, 4))
            tp = np.array(np.reshape(packed[2], (-1, TP_WIDTH))[0], np.float64)
        else:
            tp = np.array(tp, np.float64)
        tp[TP["FORMAT"]] = FORMATS.index("RGBA")
        tp[TP["ENV"]] = ENVS.index("MODULATE")
        texel = np.ascontiguousarray(texel)
        texel[:, 3] = a
    return mats, midc, texel, tp


def _surface_at(surface, mats, mids, s, t):
    """Flat and Gouraud shading: (material rows, row of each point) for points at texture
    coordinates (s, t) (n,), with the material's map_Ks, map_Ns and map_Ke read there at
    the base level (a vertex has no footprint) into per-point rows; ``mats``, ``mids``
    unchanged without those maps."""
    got = {}
    for name in ("map_Ks", "map_Ns", "map_Ke"):
        tex = surface.get(name)
        if tex is None:
            continue
        packed = pack(tex, "MODULATE")
        if packed[2][0] == 0.0:
            continue
        got[name] = _bump.sample_at(packed, s, t, np.full(len(s), -np.inf))
    if not got:
        return mats, mids
    ks, ns, ke = (got.get(n) for n in ("map_Ks", "map_Ns", "map_Ke"))
    rows = _surf.surface_rows(np.asarray(mats, np.float64)[mids],
                              None if ks is None else ks[:, :3],
                              None if ns is None else ns[:, 0],
                              None if ke is None else ke[:, :3])
    return rows, np.arange(len(mids), dtype=np.int32)


_OPACITY_CACHE: dict = {}


def _opacity_texture(tex):
    """A ``map_d`` as an ALPHA texture of its opacity (``texture.surface.map_alpha``),
    same size, filters and wrap modes, its mipmaps made from it: what flat and Gouraud
    shading modulate the fragment's alpha with."""
    key = id(tex)
    hit = _OPACITY_CACHE.get(key)
    if hit is not None and hit[0] is tex and hit[1] is tex.levels[tex.base_level]:
        return hit[2]
    base = tex.levels[tex.base_level]
    a = _surf.map_alpha(base.reshape(-1, 4), _surf.has_alpha(tex)).reshape(base.shape[:2])
    out = Texture.from_array(a[..., None].astype(np.float32), "ALPHA",
                             mipmaps=tex.min_filter not in ("NEAREST", "LINEAR"),
                             min_filter=tex.min_filter, mag_filter=tex.mag_filter,
                             wrap_s=tex.wrap_s, wrap_t=tex.wrap_t)
    if len(_OPACITY_CACHE) > 64:
        _OPACITY_CACHE.clear()
    _OPACITY_CACHE[key] = (tex, tex.levels[tex.base_level], out)
    return out


def _opacity_unit(st):
    """(texels, levels, tp (U, TP_WIDTH)) of the draw's texture units with one more, the
    opacity of its ``map_d`` under MODULATE (the fragment's alpha times it)."""
    packs = [pack(_opacity_texture(st.surface["map_d"]), "MODULATE")]
    if _textured(st):
        if np.ndim(st.texture[2]) != 1:
            raise NotImplementedError("map_d with several texture units under flat or "
                                      "Gouraud shading")
        packs.insert(0, st.texture)
    return _units(pack_units(packs))


def _tex_coords(geo, units=1):
    """``geo.T`` (n, 4 units) float32, units without coordinates at (0, 0, 0, 1)."""
    T = geo.T if geo.T is not None else np.zeros((len(geo.P), 0), np.float32)
    if T.shape[1] < 4 * units:
        pad = np.zeros((len(T), 4 * units - T.shape[1]), np.float32)
        pad[:, 3::4] = 1.0
        T = np.hstack([T, pad]) if T.shape[1] else pad
    return np.ascontiguousarray(T, np.float32)


def _pixel_texcoords(fb, st, T, cr, faces_c, src, slot, nvis, facing, xw, yw, oow, where,
                     unit=0):
    """(stx (k, 7), face (k,)) of :func:`~shadelab.raster.fragment.pixel_texcoords`
    (``where`` = (off, m, k, row_start)) or ``fragment_texcoords`` (``where`` =
    (frag_xy, frag_t)) for texture unit ``unit`` (its coordinates ``T[:, 4 unit:4 unit +
    4]``, lambda for its base level): the planes of s, t (and q) set up exactly as for
    Gouraud shading."""
    T = T[:, 4 * unit:4 * unit + 4]
    nc = len(T)
    use_q = bool(np.any(T[:, 3] != 1.0))
    need = np.zeros(_pl.N_ATTR, np.uint8)
    need[_pl.K_W] = need[_pl.K_S] = need[_pl.K_T] = 1
    need[_pl.K_Q] = use_q
    coef = np.empty((nvis, _pl.N_ATTR, 3), np.float32)
    ctri = np.empty(nvis, np.uint8)
    z3 = np.zeros((nc, 3), np.float32)
    z1 = np.zeros((nc, 1), np.float32)
    tc = np.ascontiguousarray(T[:, (0, 1, 3, 2)])
    prov = np.zeros(int(src.max()) + 1, np.int64)     # colour planes unused: any vertex
    _pl.setup_planes(faces_c, src, prov, slot, facing, False, False, xw, yw, oow, z3, z3, z3, z3,
                     z1, z1, z3, tc, np.zeros(nc, np.uint8), need, coef, ctri)
    if _textured(st):
        levels, tp = st.texture[1], _units(st.texture)[2][unit]
        b0 = int(tp[TP["BASE"]])
        tw, th = float(levels[b0, 1]), float(levels[b0, 2])
    else:
        tw = th = 1.0
    if len(where) == 2:
        xy, ft = where
        stx = np.empty((len(ft), 7))
        face = np.empty(len(ft), np.int64)
        _fr.fragment_texcoords(xy, ft, slot, coef, use_q, tw, th, fb.vis.height, stx, face)
        return stx, face
    off, m, k, row_start = where
    stx = np.empty((k, 7))
    face = np.empty(k, np.int64)
    _fr.pixel_texcoords(fb.vis.height, fb.vis.tri, off, m, slot, coef, use_q, tw, th, row_start,
                        stx, face)
    return stx, face


def _bumped(bump, Nc, P, T, faces_c, stx, face):
    """Per-pixel normals (k, 3) float32 bumped by ``bump`` = (kind, Texture, scale)."""
    kind, tex, scale = bump
    packed = pack(tex, "REPLACE")
    if packed[2][0] == 0.0:                      # incomplete: nothing to read
        return Nc
    size = (tex.levels[tex.base_level].shape[1], tex.levels[tex.base_level].shape[0])
    Ps, Pt = _bump.face_tangents(P, T[:, :2], faces_c)
    Ps, Pt = Ps[face], Pt[face]
    lam = _bump.map_lod(size, stx[:, 3:7])
    if kind == "height":
        hs, ht = _bump.height_gradient(packed, size, stx[:, 0], stx[:, 1], lam)
        n = _bump.perturb_height(Nc, Ps, Pt, hs, ht, scale)
    else:
        rgb = _bump.sample_at(packed, stx[:, 0], stx[:, 1], lam)[:, :3]
        n = _bump.perturb_normal_map(Nc, Ps, Pt, rgb)
    return np.ascontiguousarray(n, np.float32)


_NO_TP = np.zeros((1, TP_WIDTH))


def _units(texture):
    """``DrawState.texture`` as the fragment kernels take it: (texels, levels, tp (U,
    TP_WIDTH)), a copy of the parameters (the pipeline writes PROJ into them)."""
    texels, levels, tp = texture
    return texels, levels, np.array(np.reshape(tp, (-1, TP_WIDTH)), np.float64, order="C")


def _textured(st):
    """Whether some texture unit of the draw packs a texture."""
    return st.texture is not None and bool(np.any(np.reshape(st.texture[2], (-1, TP_WIDTH))[
        :, TP["ENABLED"]] != 0.0))


def _background(st):
    """(fill, (4,) float64 RGBA): the colour of the pixels a draw that fills its
    background does not cover (alpha 0)."""
    if st.background is None:
        return False, np.zeros(4)
    return True, np.append(np.asarray(st.background, np.float64).reshape(3), 0.0)


def _fill_background(fb, st):
    """A draw that covers nothing still clears what it was asked to."""
    if st.background is not None:
        fill_rgb(fb.color, *(float(v) for v in st.background))
        fill_rows(fb.alpha, np.float32(0.0))


def __getattr__(name):
    # the raster front end for scenes lived here; ``shadelab.raster.scene`` has it now
    if name in ("render", "gather"):
        from . import scene
        return getattr(scene, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
