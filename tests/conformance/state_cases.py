"""State cases: programs that change and restore GL state, run on shadelab.gl and on Mesa.

``ATTRIB_GROUPS`` lists, per attribute group, the calls that change its state and the
queries that read it back; :func:`attrib_round_trip` pushes the group, changes it, pops it
and returns the query answers before, while changed and after the pop. The drawing cases
(``CASES``, like ``gl_cases.CASES``) draw after glPopAttrib, so that what the pop restores
is seen in the pixels, not only in glGet.
"""

from __future__ import annotations

import ctypes
import math

import numpy as np

from tests.conformance.feedback_cases import records
from tests.conformance.gl_cases import H, W, camera, clear, light, material, ortho2d


def _f(gl, pname):
    return [float(v) for v in np.asarray(gl.glGetFloatv(pname), np.float64).reshape(-1)]


def _light(gl, pname):
    return [float(v) for v in np.asarray(gl.glGetLightfv(gl.GL_LIGHT1, pname)).reshape(-1)]


def _mat(gl, pname):
    return [float(v) for v in np.asarray(gl.glGetMaterialfv(gl.GL_FRONT, pname)).reshape(-1)]


def _on(gl, cap):
    return [bool(gl.glIsEnabled(cap))]


# name -> (mask, change(gl), queries(gl) -> list)
def _current_change(gl):
    gl.glColor4f(0.25, 0.5, 0.75, 1.0)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glTexCoord4f(0.5, 0.25, 0.0, 1.0)
    gl.glEdgeFlag(gl.GL_FALSE)
    gl.glRasterPos2f(0.25, -0.5)


def _current_q(gl):
    return (_f(gl, gl.GL_CURRENT_COLOR) + _f(gl, gl.GL_CURRENT_NORMAL)
            + _f(gl, gl.GL_CURRENT_TEXTURE_COORDS) + _f(gl, gl.GL_EDGE_FLAG)
            + _f(gl, gl.GL_CURRENT_RASTER_POSITION))


def _lighting_change(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT1)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_SPECULAR)
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, (0.5, 0.25, 0.125, 1.0))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, (1.0, 2.0, 3.0, 1.0))
    gl.glLightf(gl.GL_LIGHT1, gl.GL_SPOT_CUTOFF, 30.0)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.5, 0.5, 0.5, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1, 0.2, 0.3, 1.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 64.0)
    gl.glShadeModel(gl.GL_FLAT)


def _lighting_q(gl):
    return (_on(gl, gl.GL_LIGHTING) + _on(gl, gl.GL_LIGHT1) + _on(gl, gl.GL_COLOR_MATERIAL)
            + _f(gl, gl.GL_COLOR_MATERIAL_PARAMETER) + _f(gl, gl.GL_COLOR_MATERIAL_FACE)
            + _light(gl, gl.GL_DIFFUSE) + _light(gl, gl.GL_POSITION)
            + _light(gl, gl.GL_SPOT_CUTOFF) + _f(gl, gl.GL_LIGHT_MODEL_AMBIENT)
            + _f(gl, gl.GL_LIGHT_MODEL_TWO_SIDE) + _mat(gl, gl.GL_DIFFUSE)
            + _mat(gl, gl.GL_SHININESS) + _f(gl, gl.GL_SHADE_MODEL))


def _point_change(gl):
    gl.glPointSize(4.0)
    gl.glEnable(gl.GL_POINT_SMOOTH)


def _line_change(gl):
    gl.glLineWidth(3.0)
    gl.glLineStipple(3, 0x0F0F)
    gl.glEnable(gl.GL_LINE_STIPPLE)


def _polygon_change(gl):
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glCullFace(gl.GL_FRONT)
    gl.glFrontFace(gl.GL_CW)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glPolygonOffset(2.0, 3.0)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)


def _stipple_change(gl):
    gl.glPolygonStipple(bytes(range(128)))


def _stipple_q(gl):
    return [int(b) for b in bytes(gl.glGetPolygonStipple())]


def _pixel_change(gl):
    gl.glPixelZoom(2.0, -1.5)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25)


def _fog_change(gl):
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 2.0)
    gl.glFogf(gl.GL_FOG_END, 7.0)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.5)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.25, 0.5, 0.75, 1.0))


def _depth_change(gl):
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_GEQUAL)
    gl.glClearDepth(0.25)
    gl.glDepthMask(gl.GL_FALSE)


def _accum_change(gl):
    gl.glClearAccum(0.25, -0.5, 0.75, 1.0)


def _stencil_change(gl):
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_EQUAL, 0, 0x0F)     # Mesa's context has no stencil bits: ref 0
    gl.glStencilOp(gl.GL_INCR, gl.GL_DECR, gl.GL_INVERT)
    gl.glStencilMask(0x3C)
    gl.glClearStencil(5)


def _viewport_change(gl):
    gl.glViewport(3, 4, 50, 60)
    gl.glDepthRange(0.25, 0.75)


def _transform_change(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (1.0, 2.0, 3.0, 4.0))
    gl.glEnable(gl.GL_CLIP_PLANE2)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glEnable(gl.GL_RESCALE_NORMAL)


def _transform_q(gl):
    return (_f(gl, gl.GL_MATRIX_MODE) + [float(v) for v in gl.glGetClipPlane(gl.GL_CLIP_PLANE2)]
            + _on(gl, gl.GL_CLIP_PLANE2) + _on(gl, gl.GL_NORMALIZE)
            + _on(gl, gl.GL_RESCALE_NORMAL))


def _enable_change(gl):
    for cap in (gl.GL_LIGHTING, gl.GL_LIGHT3, gl.GL_FOG, gl.GL_DEPTH_TEST, gl.GL_BLEND,
                gl.GL_CULL_FACE, gl.GL_SCISSOR_TEST, gl.GL_TEXTURE_2D, gl.GL_NORMALIZE,
                gl.GL_ALPHA_TEST, gl.GL_MAP2_VERTEX_3, gl.GL_AUTO_NORMAL):
        gl.glEnable(cap)
    gl.glDisable(gl.GL_DITHER)


def _enable_q(gl):
    return [bool(gl.glIsEnabled(c)) for c in (
        gl.GL_LIGHTING, gl.GL_LIGHT3, gl.GL_FOG, gl.GL_DEPTH_TEST, gl.GL_BLEND, gl.GL_CULL_FACE,
        gl.GL_SCISSOR_TEST, gl.GL_TEXTURE_2D, gl.GL_NORMALIZE, gl.GL_ALPHA_TEST,
        gl.GL_MAP2_VERTEX_3, gl.GL_AUTO_NORMAL, gl.GL_DITHER)]


def _color_change(gl):
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBlendEquation(gl.GL_FUNC_SUBTRACT)
    gl.glBlendColor(0.25, 0.5, 0.75, 1.0)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(gl.GL_XOR)
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE)
    gl.glClearColor(0.5, 0.25, 0.125, 1.0)
    gl.glDrawBuffer(gl.GL_NONE)


def _hint_change(gl):
    gl.glHint(gl.GL_PERSPECTIVE_CORRECTION_HINT, gl.GL_NICEST)
    gl.glHint(gl.GL_FOG_HINT, gl.GL_FASTEST)


def _eval_change(gl):
    gl.glMapGrid1f(7, 0.25, 0.75)
    gl.glMapGrid2f(5, 0.0, 2.0, 9, -1.0, 1.0)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)


def _list_change(gl):
    gl.glListBase(42)


def _texture_change(gl):
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.25, 0.5, 0.75, 1.0))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)


def _texture_q(gl):
    return (_on(gl, gl.GL_TEXTURE_2D)
            + [float(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE))]
            + [float(v) for v in gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)]
            + [float(gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S)),
               float(gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER))])


def _scissor_change(gl):
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(2, 3, 10, 11)


ATTRIB_GROUPS = {
    "current": ("GL_CURRENT_BIT", _current_change, _current_q),
    "point": ("GL_POINT_BIT", _point_change,
              lambda gl: _f(gl, gl.GL_POINT_SIZE) + _on(gl, gl.GL_POINT_SMOOTH)),
    "line": ("GL_LINE_BIT", _line_change,
             lambda gl: (_f(gl, gl.GL_LINE_WIDTH) + _f(gl, gl.GL_LINE_STIPPLE_REPEAT)
                         + _f(gl, gl.GL_LINE_STIPPLE_PATTERN) + _on(gl, gl.GL_LINE_STIPPLE))),
    "polygon": ("GL_POLYGON_BIT", _polygon_change,
                lambda gl: (_on(gl, gl.GL_CULL_FACE) + _f(gl, gl.GL_CULL_FACE_MODE)
                            + _f(gl, gl.GL_FRONT_FACE) + _f(gl, gl.GL_POLYGON_MODE)
                            + _f(gl, gl.GL_POLYGON_OFFSET_FACTOR)
                            + _f(gl, gl.GL_POLYGON_OFFSET_UNITS)
                            + _on(gl, gl.GL_POLYGON_OFFSET_FILL)
                            + _on(gl, gl.GL_POLYGON_STIPPLE))),
    "polygon_stipple": ("GL_POLYGON_STIPPLE_BIT", _stipple_change, _stipple_q),
    "pixel_mode": ("GL_PIXEL_MODE_BIT", _pixel_change,
                   lambda gl: (_f(gl, gl.GL_ZOOM_X) + _f(gl, gl.GL_ZOOM_Y)
                               + _f(gl, gl.GL_RED_SCALE) + _f(gl, gl.GL_GREEN_BIAS))),
    "lighting": ("GL_LIGHTING_BIT", _lighting_change, _lighting_q),
    "fog": ("GL_FOG_BIT", _fog_change,
            lambda gl: (_on(gl, gl.GL_FOG) + _f(gl, gl.GL_FOG_MODE) + _f(gl, gl.GL_FOG_START)
                        + _f(gl, gl.GL_FOG_END) + _f(gl, gl.GL_FOG_DENSITY)
                        + _f(gl, gl.GL_FOG_COLOR))),
    "depth_buffer": ("GL_DEPTH_BUFFER_BIT", _depth_change,
                     lambda gl: (_on(gl, gl.GL_DEPTH_TEST) + _f(gl, gl.GL_DEPTH_FUNC)
                                 + _f(gl, gl.GL_DEPTH_CLEAR_VALUE)
                                 + _f(gl, gl.GL_DEPTH_WRITEMASK))),
    "accum_buffer": ("GL_ACCUM_BUFFER_BIT", _accum_change,
                     lambda gl: _f(gl, gl.GL_ACCUM_CLEAR_VALUE)),
    "stencil_buffer": ("GL_STENCIL_BUFFER_BIT", _stencil_change,
                       lambda gl: (_on(gl, gl.GL_STENCIL_TEST) + _f(gl, gl.GL_STENCIL_FUNC)
                                   + _f(gl, gl.GL_STENCIL_REF)
                                   + _f(gl, gl.GL_STENCIL_VALUE_MASK)
                                   + _f(gl, gl.GL_STENCIL_FAIL)
                                   + _f(gl, gl.GL_STENCIL_PASS_DEPTH_FAIL)
                                   + _f(gl, gl.GL_STENCIL_PASS_DEPTH_PASS)
                                   + _f(gl, gl.GL_STENCIL_WRITEMASK)
                                   + _f(gl, gl.GL_STENCIL_CLEAR_VALUE))),
    "viewport": ("GL_VIEWPORT_BIT", _viewport_change,
                 lambda gl: _f(gl, gl.GL_VIEWPORT) + _f(gl, gl.GL_DEPTH_RANGE)),
    "transform": ("GL_TRANSFORM_BIT", _transform_change, _transform_q),
    "enable": ("GL_ENABLE_BIT", _enable_change, _enable_q),
    "color_buffer": ("GL_COLOR_BUFFER_BIT", _color_change,
                     lambda gl: (_on(gl, gl.GL_ALPHA_TEST) + _f(gl, gl.GL_ALPHA_TEST_FUNC)
                                 + _f(gl, gl.GL_ALPHA_TEST_REF) + _on(gl, gl.GL_BLEND)
                                 + _f(gl, gl.GL_BLEND_SRC_RGB) + _f(gl, gl.GL_BLEND_DST_RGB)
                                 + _f(gl, gl.GL_BLEND_EQUATION_RGB)
                                 + _f(gl, gl.GL_BLEND_COLOR) + _on(gl, gl.GL_COLOR_LOGIC_OP)
                                 + _f(gl, gl.GL_LOGIC_OP_MODE) + _f(gl, gl.GL_COLOR_WRITEMASK)
                                 + _f(gl, gl.GL_COLOR_CLEAR_VALUE)
                                 + _f(gl, gl.GL_DRAW_BUFFER))),
    "hint": ("GL_HINT_BIT", _hint_change,
             lambda gl: (_f(gl, gl.GL_PERSPECTIVE_CORRECTION_HINT)
                         + _f(gl, gl.GL_FOG_HINT))),
    "eval": ("GL_EVAL_BIT", _eval_change,
             lambda gl: (_f(gl, gl.GL_MAP1_GRID_DOMAIN) + _f(gl, gl.GL_MAP1_GRID_SEGMENTS)
                         + _f(gl, gl.GL_MAP2_GRID_DOMAIN) + _f(gl, gl.GL_MAP2_GRID_SEGMENTS)
                         + _on(gl, gl.GL_MAP1_VERTEX_3) + _on(gl, gl.GL_AUTO_NORMAL))),
    "list": ("GL_LIST_BIT", _list_change, lambda gl: _f(gl, gl.GL_LIST_BASE)),
    "texture": ("GL_TEXTURE_BIT", _texture_change, _texture_q),
    "scissor": ("GL_SCISSOR_BIT", _scissor_change,
                lambda gl: _on(gl, gl.GL_SCISSOR_TEST) + _f(gl, gl.GL_SCISSOR_BOX)),
}


def attrib_round_trip(gl, group, mask_name=None):
    """Push ``group``'s bit (or ``mask_name``), change the group, pop: the answers of its
    queries (before, changed, after the pop) and the glGetError codes seen."""
    bit, change, queries = ATTRIB_GROUPS[group]
    before = queries(gl)
    gl.glPushAttrib(getattr(gl, mask_name or bit))
    depth = int(gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH))
    change(gl)
    changed = queries(gl)
    gl.glPopAttrib()
    after = queries(gl)
    return before, changed, after, depth, int(gl.glGetError())


# --------------------------------------------------------------------------------------
# drawing after glPopAttrib
# --------------------------------------------------------------------------------------

def case_pop_lighting_then_draw(gl):
    """A lit sphere, a red unlit one inside glPushAttrib(GL_LIGHTING_BIT | GL_ENABLE_BIT),
    then a third lit again with the restored light and material."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    light(gl, 0, position=(1.0, 1.0, 2.0, 0.0), diffuse=(0.9, 0.8, 0.7, 1.0))
    material(gl, diffuse=(0.2, 0.6, 0.9, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0)
    gl.glTranslatef(-1.4, 0.0, 0.0)
    gl.gluSphere(gl.gluNewQuadric(), 0.6, 24, 16)
    gl.glPushAttrib(gl.GL_LIGHTING_BIT | gl.GL_ENABLE_BIT | gl.GL_CURRENT_BIT)
    gl.glDisable(gl.GL_LIGHTING)
    light(gl, 0, diffuse=(0.0, 1.0, 0.0, 1.0))
    material(gl, diffuse=(1.0, 1.0, 0.0, 1.0))
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glTranslatef(1.4, 0.0, 0.0)
    gl.gluSphere(gl.gluNewQuadric(), 0.6, 24, 16)
    gl.glPopAttrib()
    gl.glTranslatef(1.4, 0.0, 0.0)
    gl.gluSphere(gl.gluNewQuadric(), 0.6, 24, 16)


def case_pop_viewport_scissor_in_list(gl):
    """glPushAttrib/glPopAttrib recorded in a display list: a quad drawn into a smaller
    viewport with the scissor test and blending, then the whole-window state again."""
    clear(gl, depth=False)
    ortho2d(gl, 1, 1)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPushAttrib(gl.GL_VIEWPORT_BIT | gl.GL_SCISSOR_BIT | gl.GL_COLOR_BUFFER_BIT)
    gl.glViewport(10, 10, 60, 50)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(20, 0, 30, 96)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glColor4f(0.2, 0.4, 0.6, 1.0)
    gl.glRectf(0.0, 0.0, 1.0, 1.0)
    gl.glPopAttrib()
    gl.glEndList()
    gl.glColor4f(0.3, 0.1, 0.1, 1.0)
    gl.glRectf(0.5, 0.0, 1.0, 0.5)
    gl.glCallList(lst)
    gl.glColor4f(0.1, 0.5, 0.2, 1.0)
    gl.glRectf(0.0, 0.6, 0.7, 1.0)          # no scissor, no blend, the whole viewport


def case_pop_polygon_fog_depth(gl):
    """Fog, depth func and polygon mode changed and restored between two spheres."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 3.0)
    gl.glFogf(gl.GL_FOG_END, 7.0)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.3, 0.3, 0.4, 1.0))
    gl.glColor3f(0.9, 0.5, 0.2)
    gl.glPushAttrib(gl.GL_FOG_BIT | gl.GL_POLYGON_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_FOG)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glDepthFunc(gl.GL_ALWAYS)
    gl.glPushMatrix()
    gl.glTranslatef(-1.0, 0.0, -1.0)
    gl.gluSphere(gl.gluNewQuadric(), 0.7, 12, 8)
    gl.glPopMatrix()
    gl.glPopAttrib()
    gl.glTranslatef(1.0, 0.0, 0.0)
    gl.gluSphere(gl.gluNewQuadric(), 0.8, 20, 14)


CASES = [
    ("pop_lighting_then_draw", case_pop_lighting_then_draw, W, H),
    ("pop_viewport_scissor_in_list", case_pop_viewport_scissor_in_list, W, H),
    ("pop_polygon_fog_depth", case_pop_polygon_fog_depth, W, H),
]


# --------------------------------------------------------------------------------------
# the remaining vertex-array calls
# --------------------------------------------------------------------------------------

# format name -> (texture coordinate size, colour (size, "f" or "ub"), normal?, vertex size)
INTERLEAVED_FORMATS = {
    "GL_V2F": (0, None, False, 2), "GL_V3F": (0, None, False, 3),
    "GL_C4UB_V2F": (0, (4, "ub"), False, 2), "GL_C4UB_V3F": (0, (4, "ub"), False, 3),
    "GL_C3F_V3F": (0, (3, "f"), False, 3), "GL_N3F_V3F": (0, None, True, 3),
    "GL_C4F_N3F_V3F": (0, (4, "f"), True, 3), "GL_T2F_V3F": (2, None, False, 3),
    "GL_T4F_V4F": (4, None, False, 4), "GL_T2F_C4UB_V3F": (2, (4, "ub"), False, 3),
    "GL_T2F_C3F_V3F": (2, (3, "f"), False, 3), "GL_T2F_N3F_V3F": (2, None, True, 3),
    "GL_T2F_C4F_N3F_V3F": (2, (4, "f"), True, 3), "GL_T4F_C4F_N3F_V4F": (4, (4, "f"), True, 4),
}


def interleaved_bytes(fmt, x0, y0, size, stride_pad=0):
    """A quad's four vertices (a fan, corner (x0, y0), ``size`` wide) packed in ``fmt`` as
    table 2.5 lays it out, each element followed by ``stride_pad`` spare bytes."""
    import struct
    tc, color, normal, vsize = INTERLEAVED_FORMATS[fmt]
    out = b""
    corners = ((0, 0), (1, 0), (1, 1), (0, 1))
    for k, (u, v) in enumerate(corners):
        e = b""
        if tc:
            e += struct.pack(f"<{tc}f", *((u, v, 0.0, 1.0)[:tc]))
        if color is not None:
            c = ((0.9, 0.2, 0.1, 1.0), (0.1, 0.8, 0.3, 1.0), (0.2, 0.3, 0.9, 1.0),
                 (0.8, 0.8, 0.2, 1.0))[k][:color[0]]
            e += (bytes(round(x * 255) for x in c) if color[1] == "ub"
                  else struct.pack(f"<{color[0]}f", *c))
        if normal:
            n = np.array([u - 0.5, v - 0.5, 1.0])
            e += struct.pack("<3f", *(n / np.linalg.norm(n)))
        p = (x0 + u * size, y0 + v * size, 0.0, 1.0)
        e += struct.pack(f"<{vsize}f", *p[:vsize])
        out += e + b"\0" * stride_pad
    return out


def _checker_texture(gl):
    tex = np.zeros((4, 4, 4), np.uint8)
    tex[..., 3] = 255
    tex[::2, ::2, :3] = (255, 255, 255)
    tex[1::2, 1::2, :3] = (255, 160, 40)
    tex[::2, 1::2, :3] = (40, 80, 200)
    tex[1::2, ::2, :3] = (90, 200, 90)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 4, 4, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    tex.tobytes())
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)


def case_interleaved_arrays(gl):
    """Each of the 14 interleaved formats draws one quad (glDrawArrays of a fan), lit with
    GL_COLOR_MATERIAL where it has normals, textured where it has texture coordinates; odd
    formats with a stride 8 bytes wider than packed."""
    clear(gl, depth=False)
    ortho2d(gl)
    _checker_texture(gl)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    light(gl, 0, position=(0.3, 0.4, 1.0, 0.0))
    gl.glColor4f(0.7, 0.6, 0.5, 1.0)
    for k, fmt in enumerate(INTERLEAVED_FORMATS):
        tc, _, normal, _ = INTERLEAVED_FORMATS[fmt]
        pad = 8 if k % 2 else 0
        data = interleaved_bytes(fmt, 4 + (k % 5) * 24, 4 + (k // 5) * 30, 20, pad)
        buf = np.frombuffer(data, np.uint8).copy()
        gl.glInterleavedArrays(getattr(gl, fmt), (len(data) // 4) if pad else 0, buf)
        (gl.glEnable if normal else gl.glDisable)(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        (gl.glEnable if tc else gl.glDisable)(gl.GL_TEXTURE_2D)
        gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)


def case_array_element_and_multidraw(gl):
    """glArrayElement inside glBegin/glEnd (and compiled into a display list),
    glMultiDrawArrays and glMultiDrawElements of triangle strips."""
    clear(gl, depth=False)
    ortho2d(gl)
    n = 24
    xs = np.linspace(4.0, 124.0, n // 2)
    V = np.zeros((n, 2), np.float32)
    V[0::2, 0], V[1::2, 0] = xs, xs
    V[0::2, 1], V[1::2, 1] = 4.0, 24.0
    C = np.zeros((n, 4), np.float32)
    C[:, 0] = np.linspace(0.1, 1.0, n)
    C[:, 1] = np.linspace(1.0, 0.2, n)
    C[:, 2] = 0.5
    C[:, 3] = 1.0
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, V)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, C)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for i in range(n):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glTranslatef(0.0, 24.0, 0.0)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in (0, 1, 2, 5, 6, 7, 12, 13, 14, 19, 20, 21):
        gl.glArrayElement(i)
    gl.glEnd()
    gl.glEndList()
    C[:, 2] = 1.0                           # the list keeps the values it compiled
    gl.glCallList(lst)
    gl.glTranslatef(0.0, 24.0, 0.0)
    gl.glMultiDrawArrays(gl.GL_TRIANGLE_STRIP, np.array([0, 8, 16], np.int32),
                         np.array([6, 6, 8], np.int32), 3)
    gl.glTranslatef(0.0, 24.0, 0.0)
    # PyOpenGL passes a list of index arrays wrongly: the indices live in a buffer object
    idx = np.array([0, 1, 2, 3, 4, 5, 10, 11, 12, 13, 14, 15, 16, 17], np.uint16)
    buf = gl.glGenBuffers(1)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, buf)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
    gl.glMultiDrawElements(gl.GL_TRIANGLE_STRIP, np.array([6, 8], np.int32),
                           gl.GL_UNSIGNED_SHORT, (ctypes.c_void_p * 2)(0, 12), 2)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)


CASES += [
    ("array_element_and_multidraw", case_array_element_and_multidraw, W, H),
]

# Unlit quads whose four corners have four colours and lie on pixel corners: many colours
# land exactly halfway between two 8-bit levels and the last bit of the interpolation
# decides (the same quads drawn with glBegin/glEnd agree 99.0 % identical, 100 % within
# 1/255): these cases must cover the same pixels and stay within 1/255
TIE_CASES = [
    ("interleaved_arrays", case_interleaved_arrays, W, H),
]


# --------------------------------------------------------------------------------------
# polygon stipple
# --------------------------------------------------------------------------------------

# the Red Book's polys.c masks: a fly and a halftone
FLY = bytes([
    0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x03, 0x80, 0x01, 0xC0, 0x06, 0xC0, 0x03, 0x60,
    0x04, 0x60, 0x06, 0x20, 0x04, 0x30, 0x0C, 0x20, 0x04, 0x18, 0x18, 0x20, 0x04, 0x0C, 0x30, 0x20,
    0x04, 0x06, 0x60, 0x20, 0x44, 0x03, 0xC0, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22, 0x44, 0x01, 0x80, 0x22,
    0x66, 0x01, 0x80, 0x66, 0x33, 0x01, 0x80, 0xCC, 0x19, 0x81, 0x81, 0x98, 0x0C, 0xC1, 0x83, 0x30,
    0x07, 0xe1, 0x87, 0xe0, 0x03, 0x3f, 0xfc, 0xc0, 0x03, 0x31, 0x8c, 0xc0, 0x03, 0x33, 0xcc, 0xc0,
    0x06, 0x64, 0x26, 0x60, 0x0c, 0xcc, 0x33, 0x30, 0x18, 0xcc, 0x33, 0x18, 0x10, 0xc4, 0x23, 0x08,
    0x10, 0x63, 0xC6, 0x08, 0x10, 0x30, 0x0c, 0x08, 0x10, 0x18, 0x18, 0x08, 0x10, 0x00, 0x00, 0x08])
HALFTONE = bytes([0xAA, 0xAA, 0xAA, 0xAA, 0x55, 0x55, 0x55, 0x55] * 16)


def case_polygon_stipple(gl):
    """The Red Book's polys.c: a plain rectangle, one with the fly, one with the halftone
    (offset so the window-aligned pattern shows), and a lit, depth-tested sphere with the
    fly mask unpacked LSB first."""
    clear(gl)
    ortho2d(gl)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glRectf(2.0, 50.0, 38.0, 90.0)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glPolygonStipple(FLY)
    gl.glColor3f(0.9, 0.6, 0.2)
    gl.glRectf(42.0, 50.0, 82.0, 90.0)
    gl.glPolygonStipple(HALFTONE)
    gl.glColor3f(0.3, 0.7, 0.9)
    gl.glRectf(87.0, 51.0, 125.0, 90.0)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glPolygonStipple(FLY)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)
    camera(gl, eye=(0.0, -1.6, 5.0), center=(0.0, -1.6, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    material(gl, diffuse=(0.8, 0.3, 0.6, 1.0), specular=(0.4, 0.4, 0.4, 1.0), shininess=16.0)
    gl.glBegin(gl.GL_QUADS)                     # a wall behind, not stippled off
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glVertex3f(-2.0, -2.8, -0.5)
    gl.glVertex3f(2.0, -2.8, -0.5)
    gl.glVertex3f(2.0, -0.6, -0.5)
    gl.glVertex3f(-2.0, -0.6, -0.5)
    gl.glEnd()
    gl.glDisable(gl.GL_POLYGON_STIPPLE)
    gl.glTranslatef(0.0, -1.6, 0.0)
    gl.gluSphere(gl.gluNewQuadric(), 0.7, 24, 16)


def case_stipple_in_list_and_lines(gl):
    """glPolygonStipple compiled into a display list (the bits read when compiled), and
    polygons in GL_LINE mode, which are not stippled."""
    clear(gl, depth=False)
    ortho2d(gl)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glPolygonStipple(HALFTONE)
    gl.glEndList()
    gl.glPolygonStipple(FLY)
    gl.glCallList(lst)
    gl.glEnable(gl.GL_POLYGON_STIPPLE)
    gl.glColor3f(0.2, 0.9, 0.4)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glVertex2f(4.0, 4.0)
    gl.glVertex2f(120.0, 10.0)
    gl.glVertex2f(60.0, 90.0)
    gl.glEnd()
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(1.0, 0.3, 0.3)
    gl.glRectf(10.3, 10.6, 110.2, 80.4)


CASES += [
    ("polygon_stipple", case_polygon_stipple, W, H),
    ("stipple_in_list_and_lines", case_stipple_in_list_and_lines, W, H),
]


# --------------------------------------------------------------------------------------
# the accumulation buffer (drawn with an accumulation buffer on both sides: ACCUM_CASES)
# --------------------------------------------------------------------------------------

# the Red Book's jitter.h, 8 samples (pixel offsets)
JITTER8 = ((-0.334818, 0.435331), (0.286438, -0.393495), (0.459462, 0.141540),
           (-0.414498, -0.192829), (-0.183790, 0.082102), (-0.079263, -0.317383),
           (0.102254, 0.299133), (0.164216, -0.054399))


def _acc_frustum(gl, left, right, bottom, top, near, far, pixdx, pixdy, w, h):
    """The Red Book's accFrustum without depth of field: the frustum moved by a fraction
    of a pixel."""
    dx = -pixdx * (right - left) / w
    dy = -pixdy * (top - bottom) / h
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(left + dx, right + dx, bottom + dy, top + dy, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def case_accum_antialias(gl, jitter=JITTER8):
    """The Red Book's accpersp.c: a lit scene drawn 8 times through jittered frusta,
    each accumulated with weight 1/8, then returned."""
    gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    light(gl, 0, position=(0.0, 0.0, 10.0, 1.0))
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_FLAT)
    q = gl.gluNewQuadric()
    for jx, jy in jitter:
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        _acc_frustum(gl, -2.25 * W / H / 1.5, 2.25 * W / H / 1.5, -1.5, 1.5, 5.0, 15.0,
                     jx, jy, W, H)
        gl.glTranslatef(0.0, 0.0, -8.0)
        gl.glPushMatrix()
        gl.glTranslatef(-1.1, 0.4, 0.0)
        gl.glRotatef(30.0, 1.0, 0.3, 0.0)
        material(gl, diffuse=(0.8, 0.4, 0.1, 1.0), specular=(0.6, 0.6, 0.6, 1.0),
                 shininess=30.0)
        gl.glutSolidCube(1.0)
        gl.glPopMatrix()
        gl.glPushMatrix()
        gl.glTranslatef(0.9, -0.3, 0.5)
        material(gl, diffuse=(0.2, 0.5, 0.9, 1.0))
        gl.gluSphere(q, 0.8, 16, 12)
        gl.glPopMatrix()
        gl.glAccum(gl.GL_ACCUM, 1.0 / len(jitter))
    gl.glAccum(gl.GL_RETURN, 1.0)


def case_accum_motion_blur(gl):
    """Motion blur: a sphere moving right, each frame blended into the accumulation
    buffer with GL_MULT 0.6 and GL_ACCUM 0.4; a GL_LOAD/GL_ADD pass and a returned
    scissored strip at twice the weight."""
    gl.glClearAccum(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    light(gl, 0, position=(1.0, 1.0, 3.0, 0.0))
    material(gl, diffuse=(0.9, 0.7, 0.3, 1.0), specular=(0.5, 0.5, 0.5, 1.0), shininess=24.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    q = gl.gluNewQuadric()
    for i in range(6):
        gl.glClearColor(0.0, 0.0, 0.0, 0.0)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glPushMatrix()
        gl.glTranslatef(-1.8 + 0.6 * i, 0.2 * math.sin(i), 0.0)
        gl.gluSphere(q, 0.5, 20, 14)
        gl.glPopMatrix()
        gl.glAccum(gl.GL_MULT, 0.6)
        gl.glAccum(gl.GL_ACCUM, 0.4)
    gl.glAccum(gl.GL_RETURN, 1.0)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(0, 60, W, 20)
    gl.glAccum(gl.GL_MULT, 0.5)
    gl.glAccum(gl.GL_ADD, 0.1)
    gl.glAccum(gl.GL_RETURN, 2.0)
    gl.glDisable(gl.GL_SCISSOR_TEST)


# name, program, width, height, the pixels one frame alone already draws differently
# (accum_antialias: the first jittered frame, drawn with weight 1, differs from Mesa at one
# edge pixel, by 167/255; frames 2 to 8 are identical)
ACCUM_CASES = [
    ("accum_antialias", case_accum_antialias, W, H, 1),
    ("accum_motion_blur", case_accum_motion_blur, W, H, 0),
]


# --------------------------------------------------------------------------------------
# the GLU tessellator (the Red Book's tess.c shapes, on Mesa with libGLU)
# --------------------------------------------------------------------------------------

TESS_RECT = (((50.0, 50.0, 0.0), (300.0, 50.0, 0.0), (300.0, 300.0, 0.0), (50.0, 300.0, 0.0)),
             ((100.0, 100.0, 0.0), (250.0, 100.0, 0.0), (250.0, 250.0, 0.0),
              (100.0, 250.0, 0.0)))
TESS_STAR = (((250.0, 50.0, 0.0), (325.0, 200.0, 0.0), (400.0, 50.0, 0.0),
              (175.0, 150.0, 0.0), (400.0, 150.0, 0.0)),)
# a contour crossing the rectangle's: overlaps give winding numbers up to 2 and -1
TESS_CROSS = (((20.0, 180.0, 0.0), (330.0, 180.0, 0.0), (330.0, 220.0, 0.0),
               (20.0, 220.0, 0.0)),
              ((160.0, 20.0, 0.0), (160.0, 330.0, 0.0), (190.0, 330.0, 0.0),
               (190.0, 20.0, 0.0)))


def _tess_draw(gl, contours, rule, color, boundary=False, normal=None, old_api=False):
    tobj = gl.gluNewTess()

    def vertex(v):
        gl.glVertex3dv(v)

    def combine(coords, data, weights):
        return (coords[0], coords[1], coords[2])

    gl.gluTessCallback(tobj, gl.GLU_TESS_BEGIN, gl.glBegin)
    gl.gluTessCallback(tobj, gl.GLU_TESS_VERTEX, vertex)
    gl.gluTessCallback(tobj, gl.GLU_TESS_END, gl.glEnd)
    gl.gluTessCallback(tobj, gl.GLU_TESS_COMBINE, combine)
    gl.gluTessProperty(tobj, gl.GLU_TESS_WINDING_RULE, rule)
    gl.gluTessProperty(tobj, gl.GLU_TESS_BOUNDARY_ONLY, gl.GL_TRUE if boundary else gl.GL_FALSE)
    if normal is not None:
        gl.gluTessNormal(tobj, *normal)
    gl.glColor3f(*color)
    if old_api:
        gl.gluBeginPolygon(tobj)
        for k, c in enumerate(contours):
            if k:
                gl.gluNextContour(tobj, gl.GLU_UNKNOWN)
            for v in c:
                gl.gluTessVertex(tobj, v, v)
        gl.gluEndPolygon(tobj)
    else:
        gl.gluTessBeginPolygon(tobj, None)
        for c in contours:
            gl.gluTessBeginContour(tobj)
            for v in c:
                gl.gluTessVertex(tobj, v, v)
            gl.gluTessEndContour(tobj)
        gl.gluTessEndPolygon(tobj)
    gl.gluDeleteTess(tobj)


def case_tess(gl, rule_name="GLU_TESS_WINDING_ODD"):
    """tess.c's rectangle with a hole and self-intersecting star, and two crossing bars
    over a third rectangle, tessellated with ``rule_name``."""
    clear(gl, depth=False)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 450.0, 0.0, 350.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    rule = getattr(gl, rule_name)
    _tess_draw(gl, TESS_RECT, rule, (1.0, 1.0, 1.0))
    _tess_draw(gl, TESS_STAR, rule, (0.9, 0.5, 0.2))
    gl.glTranslatef(150.0, 0.0, 0.0)
    gl.glScalef(0.7, 0.9, 1.0)
    _tess_draw(gl, TESS_RECT[:1] + TESS_CROSS, rule, (0.3, 0.6, 1.0), old_api=True)


def case_tess_boundary_and_normal(gl):
    """GLU_TESS_BOUNDARY_ONLY (line loops around the region) and gluTessNormal(0, 0, -1),
    which turns the star's winding numbers negative."""
    clear(gl, depth=False)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 450.0, 0.0, 350.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    _tess_draw(gl, TESS_RECT, gl.GLU_TESS_WINDING_ODD, (1.0, 1.0, 0.3), boundary=True)
    _tess_draw(gl, TESS_STAR, gl.GLU_TESS_WINDING_NEGATIVE, (0.4, 0.9, 0.4),
               normal=(0.0, 0.0, -1.0))
    gl.glTranslatef(0.0, 170.0, 0.0)
    _tess_draw(gl, TESS_STAR, gl.GLU_TESS_WINDING_POSITIVE, (0.9, 0.4, 0.9),
               normal=(0.0, 0.0, 1.0))


TESS_RULES = ("GLU_TESS_WINDING_ODD", "GLU_TESS_WINDING_NONZERO", "GLU_TESS_WINDING_POSITIVE",
              "GLU_TESS_WINDING_NEGATIVE", "GLU_TESS_WINDING_ABS_GEQ_TWO")


# --------------------------------------------------------------------------------------
# feedback (the records compared value by value: feedback_program returns plain lists)
# --------------------------------------------------------------------------------------

def feedback_program(gl, type_name="GL_3D_COLOR", lighting=False, clipped_triangle=False):
    """Points, a line strip, a smooth triangle, a quad, a culled and a clipped triangle and
    a glPassThrough in GL_FEEDBACK mode; returns [(token, [[values of each vertex]])]."""
    gl.glViewport(0, 0, 64, 48)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if lighting:
        gl.glEnable(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    gl.glFeedbackBuffer(1024, getattr(gl, type_name))
    gl.glRenderMode(gl.GL_FEEDBACK)
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(1.0, 0.5, 0.25)
    gl.glVertex3f(-0.5, 0.5, 0.25)
    gl.glColor3f(0.0, 1.0, 0.0)
    gl.glVertex3f(0.5, -0.25, -0.5)
    gl.glEnd()
    gl.glPassThrough(7.0)
    gl.glBegin(gl.GL_LINE_STRIP)
    for x, y in ((-0.75, -0.75), (0.0, 0.5), (0.75, -0.5)):
        gl.glColor3f(0.5 + x / 2, 0.5, 0.5 - y / 2)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glNormal3f(0.0, 0.0, 1.0)
    gl.glTexCoord2f(0.25, 0.75)
    for (x, y), c in zip(((-0.5, -0.5), (0.5, -0.5), (0.0, 0.5)),
                         ((1, 0, 0), (0, 1, 0), (0, 0, 1))):
        gl.glColor3f(*c)
        gl.glVertex3f(x, y, 0.5)
    gl.glEnd()
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glBegin(gl.GL_TRIANGLES)                 # clockwise: culled
    gl.glVertex2f(0.0, 0.0)
    gl.glVertex2f(0.0, 0.5)
    gl.glVertex2f(0.5, 0.0)
    gl.glEnd()
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor3f(0.2, 0.4, 0.6)
    gl.glVertex2f(-0.25, -0.25)
    gl.glVertex2f(0.25, -0.25)
    gl.glColor3f(0.9, 0.1, 0.3)
    gl.glVertex2f(0.25, 0.25)
    gl.glVertex2f(-0.25, 0.25)
    gl.glEnd()
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glBegin(gl.GL_LINES)                     # through the right side: clipped
    gl.glColor3f(1.0, 0.0, 0.0)
    gl.glVertex2f(0.5, 0.25)
    gl.glColor3f(0.0, 0.0, 1.0)
    gl.glVertex2f(1.5, -0.25)
    gl.glEnd()
    if clipped_triangle:
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glColor3f(1.0, 1.0, 0.0)
        gl.glVertex2f(0.5, -0.5)
        gl.glVertex2f(1.5, -0.5)
        gl.glColor3f(0.0, 1.0, 1.0)
        gl.glVertex2f(0.5, 0.5)
        gl.glEnd()
    return records(gl, gl.glRenderMode(gl.GL_RENDER)), int(gl.glGetError())
