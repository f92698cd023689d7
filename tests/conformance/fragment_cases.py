"""Per-fragment conformance cases: blending, the alpha test, depth functions and masks,
stencil programs, polygon offset and scissor, run on shadelab.gl and Mesa's llvmpipe.

Same conventions as ``gl_cases.py`` (plain PyOpenGL names from ``gl``, clear to
(0, 0, 0, 0), draw with alpha > 0). Every case runs on a framebuffer with an 8-bit
stencil buffer. ``FRAGMENT_CASES`` lists (name, program, width, height); the
agreement each reaches is in ``docs/dev/llvmpipe.md``.
"""

from __future__ import annotations

import math

from tests.conformance.gl_cases import H, W, camera, light, lit, material, ortho2d, sphere


def _clear_all(gl, stencil=0):
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(1.0)
    gl.glClearStencil(stencil)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT | gl.GL_STENCIL_BUFFER_BIT)


def _quad(gl, x0, y0, x1, y1, colors, z=0.0):
    """A quad in window pixels (ortho2d), one RGBA per corner (or one for all)."""
    if len(colors) == 1:
        colors = colors * 4
    gl.glBegin(gl.GL_QUADS)
    for (x, y), c in zip(((x0, y0), (x1, y0), (x1, y1), (x0, y1)), colors):
        gl.glColor4f(*c)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _lit_sphere(gl):
    camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    lit(gl)
    light(gl, 0, position=(2.0, 3.0, 4.0, 0.0))
    sphere(gl, 1.1)
    gl.glDisable(gl.GL_LIGHTING)


def _over_sphere(gl, src, dst, color=(0.2, 0.6, 1.0, 0.45), equation=None, blend_color=None):
    """A lit sphere, then two overlapping smooth triangles in one draw blended over it."""
    _clear_all(gl)
    _lit_sphere(gl)
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(src, dst)
    if equation is not None:
        gl.glBlendEquation(equation)
    if blend_color is not None:
        gl.glBlendColor(*blend_color)
    r, g, b, a = color
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), c in zip(((10, 8), (100, 20), (40, 88)),
                         ((r, g, b, a), (g, b, r, a * 0.5), (b, r, g, min(1.0, a * 1.8)))):
        gl.glColor4f(*c)
        gl.glVertex2f(x, y)
    for (x, y), c in zip(((30, 30), (120, 50), (70, 92)),
                         ((1.0, 0.3, 0.1, 0.6), (0.3, 1.0, 0.2, 0.3), (0.8, 0.8, 0.1, 0.9))):
        gl.glColor4f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()


# -- blending ----------------------------------------------------------------------------------

def blend_src_alpha(gl):
    """SRC_ALPHA / ONE_MINUS_SRC_ALPHA, the transparency pair, overlapping in one draw."""
    _over_sphere(gl, gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)


def blend_additive(gl):
    """ONE / ONE: additive glow."""
    _over_sphere(gl, gl.GL_ONE, gl.GL_ONE, color=(0.3, 0.2, 0.5, 1.0))


def blend_src_alpha_one(gl):
    """SRC_ALPHA / ONE: additive particles."""
    _over_sphere(gl, gl.GL_SRC_ALPHA, gl.GL_ONE)


def blend_modulate(gl):
    """DST_COLOR / ZERO: multiply (a light map over the scene)."""
    _over_sphere(gl, gl.GL_DST_COLOR, gl.GL_ZERO, color=(0.9, 0.5, 0.7, 1.0))


def blend_premultiplied(gl):
    """ONE / ONE_MINUS_SRC_ALPHA: premultiplied alpha."""
    _over_sphere(gl, gl.GL_ONE, gl.GL_ONE_MINUS_SRC_ALPHA, color=(0.2, 0.3, 0.4, 0.5))


def blend_constant_color(gl):
    """CONSTANT_COLOR / ONE_MINUS_CONSTANT_COLOR with glBlendColor."""
    _over_sphere(gl, gl.GL_CONSTANT_COLOR, gl.GL_ONE_MINUS_CONSTANT_COLOR,
                 blend_color=(0.3, 0.6, 0.9, 0.5))


def blend_constant_alpha(gl):
    """CONSTANT_ALPHA / ONE_MINUS_CONSTANT_ALPHA: a fixed cross-fade."""
    _over_sphere(gl, gl.GL_CONSTANT_ALPHA, gl.GL_ONE_MINUS_CONSTANT_ALPHA,
                 blend_color=(0.0, 0.0, 0.0, 0.3))


def blend_dst_alpha(gl):
    """DST_ALPHA / ONE_MINUS_DST_ALPHA: the destination's alpha decides."""
    _over_sphere(gl, gl.GL_DST_ALPHA, gl.GL_ONE_MINUS_DST_ALPHA)


def blend_one_minus_dst_color(gl):
    """ONE_MINUS_DST_COLOR / ONE_MINUS_SRC_COLOR: an inverting pair."""
    _over_sphere(gl, gl.GL_ONE_MINUS_DST_COLOR, gl.GL_ONE_MINUS_SRC_COLOR)


def blend_saturate(gl):
    """SRC_ALPHA_SATURATE / ONE: front-to-back antialiasing's pair."""
    _over_sphere(gl, gl.GL_SRC_ALPHA_SATURATE, gl.GL_ONE)


def blend_separate(gl):
    """glBlendFuncSeparate: colour SRC_ALPHA / ONE_MINUS_SRC_ALPHA, alpha ONE / ZERO."""
    _clear_all(gl)
    _lit_sphere(gl)
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFuncSeparate(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA, gl.GL_ONE, gl.GL_ZERO)
    _quad(gl, 20, 10, 110, 80, [(0.9, 0.2, 0.1, 0.3), (0.1, 0.9, 0.2, 0.6),
                                (0.1, 0.2, 0.9, 0.9), (0.9, 0.9, 0.2, 0.5)])


def _equation(gl, eq):
    _over_sphere(gl, gl.GL_ONE, gl.GL_ONE, color=(0.5, 0.4, 0.3, 1.0),
                 equation=getattr(gl, eq))


def blend_subtract(gl):
    _equation(gl, "GL_FUNC_SUBTRACT")


def blend_reverse_subtract(gl):
    _equation(gl, "GL_FUNC_REVERSE_SUBTRACT")


def blend_min(gl):
    _equation(gl, "GL_MIN")


def blend_max(gl):
    _equation(gl, "GL_MAX")


# -- alpha test --------------------------------------------------------------------------------

def _alpha_test(gl, func):
    """An opaque backdrop, then a quad whose alpha runs 0.1..1 across, alpha-tested at 0.55."""
    _clear_all(gl)
    ortho2d(gl)
    _quad(gl, 4, 4, 124, 92, [(0.3, 0.3, 0.35, 1.0)])
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(getattr(gl, func), 0.55)
    _quad(gl, 10, 10, 118, 86, [(0.9, 0.2, 0.1, 0.1), (0.2, 0.9, 0.1, 1.0),
                                (0.1, 0.3, 0.9, 0.9), (0.9, 0.9, 0.2, 0.15)])


def _make_alpha_case(func):
    def case(gl):
        _alpha_test(gl, func)
    case.__name__ = case.__qualname__ = "alpha_" + func[3:].lower()
    case.__doc__ = f"glAlphaFunc({func}, 0.55) over an opaque backdrop."
    return case


ALPHA_FUNCS = ("GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
               "GL_GEQUAL", "GL_ALWAYS")
_ALPHA_CASES = [_make_alpha_case(f) for f in ALPHA_FUNCS]
for _c in _ALPHA_CASES:
    globals()[_c.__name__] = _c


def alpha_test_texture_cutout(gl):
    """The classic cut-out: a lit sphere, then a blended quad alpha-tested GREATER 0.3 in
    front of it, depth test on (a discarded fragment must not write depth)."""
    _clear_all(gl)
    _lit_sphere(gl)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.3)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBegin(gl.GL_QUADS)
    for (x, y), a in zip(((-1.6, -1.0), (1.6, -1.0), (1.6, 1.0), (-1.6, 1.0)),
                         (0.0, 0.9, 0.2, 1.0)):
        gl.glColor4f(0.2, 0.8, 0.3, a)
        gl.glVertex3f(x, y, 0.6)
    gl.glEnd()


# -- depth functions and masks ----------------------------------------------------------------

def _depth(gl, func):
    """A lit sphere (GL_LESS), then a tilted quad through it with ``func``."""
    _clear_all(gl)
    _lit_sphere(gl)
    gl.glDepthFunc(getattr(gl, func))
    gl.glBegin(gl.GL_QUADS)
    for (x, y, z), c in zip(((-2.0, -1.2, 1.0), (2.0, -1.2, -1.0), (2.0, 1.2, -1.0),
                             (-2.0, 1.2, 1.0)),
                            ((0.9, 0.2, 0.1), (0.2, 0.9, 0.1), (0.1, 0.3, 0.9), (0.9, 0.9, 0.2))):
        gl.glColor4f(*c, 1.0)
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _make_depth_case(func):
    def case(gl):
        _depth(gl, func)
    case.__name__ = case.__qualname__ = "depth_" + func[3:].lower()
    case.__doc__ = f"glDepthFunc({func}) for a quad through a sphere."
    return case


_DEPTH_CASES = [_make_depth_case(f) for f in ALPHA_FUNCS]
for _c in _DEPTH_CASES:
    globals()[_c.__name__] = _c


def depth_mask_off(gl):
    """glDepthMask(GL_FALSE): two overlapping quads in one draw, both tested against the
    sphere's depth only, the later one on top of the earlier."""
    _clear_all(gl)
    _lit_sphere(gl)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glBegin(gl.GL_QUADS)
    for z, c in ((-0.8, (0.9, 0.2, 0.1)), (0.5, (0.1, 0.3, 0.9))):
        gl.glColor4f(*c, 1.0)
        for x, y in ((-2.0 + z, -1.0), (1.0 + z, -1.0), (1.0 + z, 1.0), (-2.0 + z, 1.0)):
            gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glDepthMask(gl.GL_TRUE)


def color_mask(gl):
    """glColorMask(TRUE, FALSE, TRUE, TRUE): a lit sphere over a green backdrop keeps the
    backdrop's green."""
    _clear_all(gl)
    ortho2d(gl)
    _quad(gl, 0, 0, W, H, [(0.2, 0.7, 0.3, 1.0)])
    gl.glColorMask(gl.GL_TRUE, gl.GL_FALSE, gl.GL_TRUE, gl.GL_TRUE)
    _lit_sphere(gl)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)


def color_mask_alpha_clear(gl):
    """glColorMask with alpha off, then glClear: the clear keeps the masked channel."""
    _clear_all(gl)
    _lit_sphere(gl)
    gl.glColorMask(gl.GL_FALSE, gl.GL_TRUE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glClearColor(0.5, 0.5, 0.5, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)


# -- stencil -----------------------------------------------------------------------------------

def _show_stencil(gl, values):
    """Paint each stencil value in ``values`` its own colour (GL_EQUAL tests)."""
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    for k, v in enumerate(values):
        gl.glStencilFunc(gl.GL_EQUAL, v, 0xFF)
        _quad(gl, 0, 0, W, H, [((k * 0.37) % 1.0, (k * 0.61 + 0.2) % 1.0,
                                (k * 0.23 + 0.5) % 1.0, 1.0)])


def _stencil_op(gl, op):
    """Three overlapping quads with glStencilOp(KEEP, KEEP, op) over a buffer cleared to 2
    (ref 5, write mask 0xFF), then the stencil values shown as colours."""
    _clear_all(gl, stencil=2)
    ortho2d(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 5, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, getattr(gl, op))
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glBegin(gl.GL_QUADS)
    for x0, y0 in ((8, 8), (40, 24), (64, 40)):
        for x, y in ((x0, y0), (x0 + 56, y0), (x0 + 56, y0 + 48), (x0, y0 + 48)):
            gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    _show_stencil(gl, (0, 1, 2, 3, 4, 5, 250, 253, 254, 255))


STENCIL_OPS = ("GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT",
               "GL_INCR_WRAP", "GL_DECR_WRAP")


def _make_stencil_case(op):
    def case(gl):
        _stencil_op(gl, op)
    case.__name__ = case.__qualname__ = "stencil_" + op[3:].lower()
    case.__doc__ = f"glStencilOp(GL_KEEP, GL_KEEP, {op}) counted over three quads."
    return case


_STENCIL_CASES = [_make_stencil_case(op) for op in STENCIL_OPS]
for _c in _STENCIL_CASES:
    globals()[_c.__name__] = _c


def stencil_depth_fail(gl):
    """The depth-fail / depth-pass distinction: a sphere, then a quad through it with
    glStencilOp(KEEP, INCR, REPLACE) ref 3, write mask 0x0F, value mask 0x07."""
    _clear_all(gl, stencil=0x30)
    _lit_sphere(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 3, 0x07)
    gl.glStencilMask(0x0F)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_REPLACE)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glBegin(gl.GL_QUADS)
    for x, y, z in ((-2.0, -1.2, 1.0), (2.0, -1.2, -1.0), (2.0, 1.2, -1.0), (-2.0, 1.2, 1.0)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glStencilMask(0xFF)
    _show_stencil(gl, (0x30, 0x31, 0x33))


def _floor(gl, y=-1.0, size=3.0, color=(0.5, 0.55, 0.6, 1.0)):
    gl.glColor4f(*color)
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    for x, z in ((-size, size), (size, size), (size, -size), (-size, -size)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _floor_camera(gl):
    camera(gl, eye=(0.0, 2.2, 5.0), center=(0.0, -0.4, 0.0))


def _object(gl):
    gl.glEnable(gl.GL_LIGHTING)
    material(gl, diffuse=(0.8, 0.45, 0.3, 1.0), ambient=(0.25, 0.2, 0.2, 1.0),
             specular=(0.9, 0.9, 0.9, 1.0), shininess=30.0)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.1, 0.0)
    sphere(gl, 0.8, 20, 14)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)


def stencil_planar_shadow(gl):
    """The Red Book's planar shadow: the floor marks the stencil, the object is squashed
    onto the floor plane by the shadow matrix and drawn once per pixel (GL_INCR stops
    double blending) as translucent black, then the object itself."""
    _clear_all(gl)
    _floor_camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    L = (2.0, 4.0, 1.5, 1.0)
    light(gl, 0, position=L)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    _floor(gl)
    # shadow matrix onto the plane y = -1 (n . p + d = 0, n = (0, 1, 0), d = 1)
    P = (0.0, 1.0, 0.0, 1.0)
    dot = sum(p * l for p, l in zip(P, L))
    M = [[dot * (i == j) - L[i] * P[j] for j in range(4)] for i in range(4)]
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glPushMatrix()
    gl.glMultMatrixf([M[i][j] for j in range(4) for i in range(4)])   # column-major
    gl.glColor4f(0.0, 0.0, 0.0, 0.5)
    gl.glTranslatef(0.0, 0.1, 0.0)
    sphere(gl, 0.8, 20, 14)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_BLEND)
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_DEPTH_TEST)
    _object(gl)


def stencil_reflection(gl):
    """NeHe 26's mirror: the floor marks the stencil (colour and depth writes off), the
    object mirrored in the floor is drawn where the stencil is 1, the floor is blended
    over it, then the object itself."""
    _clear_all(gl)
    _floor_camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    light(gl, 0, position=(2.0, 4.0, 1.5, 0.0))
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    _floor(gl, size=2.0)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, -2.0, 0.0)      # mirror in y = -1
    gl.glScalef(1.0, -1.0, 1.0)
    gl.glFrontFace(gl.GL_CW)
    light(gl, 0, position=(2.0, 4.0, 1.5, 0.0))
    _object(gl)
    gl.glFrontFace(gl.GL_CCW)
    gl.glPopMatrix()
    light(gl, 0, position=(2.0, 4.0, 1.5, 0.0))
    gl.glDisable(gl.GL_STENCIL_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    _floor(gl, size=2.0, color=(0.6, 0.65, 0.8, 0.6))
    gl.glDisable(gl.GL_BLEND)
    _object(gl)


# -- polygon offset and scissor ---------------------------------------------------------------

def polygon_offset_decal(gl):
    """A decal coplanar with a tilted wall, pulled forward by glPolygonOffset(-1, -2)."""
    _clear_all(gl)
    camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    gl.glRotatef(25.0, 0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.5, 0.5, 0.55, 1.0)
    for x, y in ((-1.8, -1.8), (1.8, -1.8), (1.8, 1.8), (-1.8, 1.8)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(-1.0, -2.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(6):
        a0, a1 = 2 * math.pi * k / 6, 2 * math.pi * (k + 1) / 6
        gl.glColor4f(0.9, 0.3 + 0.1 * k, 0.1, 1.0)
        gl.glVertex3f(0.0, 0.0, 0.0)
        gl.glVertex3f(1.1 * math.cos(a0), 1.1 * math.sin(a0), 0.0)
        gl.glVertex3f(1.1 * math.cos(a1), 1.1 * math.sin(a1), 0.0)
    gl.glEnd()
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)


def polygon_offset_outline(gl):
    """The hidden-line trick's fill pass: a sphere pushed back by glPolygonOffset(1, 1),
    then the same sphere again in another colour with depth GL_LEQUAL over it."""
    _clear_all(gl)
    camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(1.0, 1.0)
    gl.glColor4f(0.2, 0.3, 0.8, 1.0)
    sphere(gl, 1.2, 16, 12)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glColor4f(0.9, 0.8, 0.2, 0.5)
    gl.glRotatef(10.0, 0.0, 1.0, 0.0)
    sphere(gl, 1.2, 16, 12)


def scissor(gl):
    """glScissor: a lit sphere drawn through a box, then a glClear inside another box."""
    _clear_all(gl)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(20, 10, 70, 60)
    _lit_sphere(gl)
    gl.glScissor(50, 40, 30, 20)
    gl.glClearColor(0.2, 0.9, 0.4, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDisable(gl.GL_SCISSOR_TEST)


FRAGMENT_CASES = [(f.__name__, f, W, H) for f in (
    blend_src_alpha, blend_additive, blend_src_alpha_one, blend_modulate, blend_premultiplied,
    blend_constant_color, blend_constant_alpha, blend_dst_alpha, blend_one_minus_dst_color,
    blend_saturate, blend_separate, blend_subtract, blend_reverse_subtract, blend_min, blend_max,
    *_ALPHA_CASES, alpha_test_texture_cutout, *_DEPTH_CASES, depth_mask_off, color_mask,
    color_mask_alpha_clear, *_STENCIL_CASES, stencil_depth_fail, stencil_planar_shadow,
    stencil_reflection, polygon_offset_decal, polygon_offset_outline, scissor)]


# -- textured fragments through the ordered path ----------------------------------------------

def _alpha_texture(gl):
    import numpy as np
    from tests.conformance.texture_cases import texture
    n = 16
    i, j = np.indices((n, n))
    img = np.empty((n, n, 4), np.uint8)
    img[..., 0] = (j * 255) // (n - 1)
    img[..., 1] = (i * 255) // (n - 1)
    img[..., 2] = 120
    img[..., 3] = np.where((i // 4 + j // 4) % 2 == 0, 230, 40)
    texture(gl, img, min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)


def _textured_quad(gl):
    gl.glBegin(gl.GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                              ((-1.5, -1.1), (1.5, -1.1), (1.5, 1.1), (-1.5, 1.1))):
        gl.glColor4f(1.0, 1.0, 1.0, 1.0)
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, 0.6)
    gl.glEnd()


def texture_alpha_cutout(gl):
    """A texture's alpha cut out by the alpha test (GL_GREATER 0.5) in front of a sphere."""
    _clear_all(gl)
    _lit_sphere(gl)
    _alpha_texture(gl)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.5)
    _textured_quad(gl)


def texture_blended(gl):
    """A texture's alpha as blending weight (SRC_ALPHA / ONE_MINUS_SRC_ALPHA) over a sphere."""
    _clear_all(gl)
    _lit_sphere(gl)
    _alpha_texture(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    _textured_quad(gl)


FRAGMENT_CASES += [(f.__name__, f, W, H) for f in (texture_alpha_cutout, texture_blended)]


def _logic(gl, op):
    """glLogicOp over a lit sphere: two overlapping triangles in one draw."""
    _clear_all(gl)
    _lit_sphere(gl)
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_COLOR_LOGIC_OP)
    gl.glLogicOp(getattr(gl, op))
    gl.glBegin(gl.GL_TRIANGLES)
    for (x, y), c in zip(((10, 8), (100, 20), (40, 88), (30, 30), (120, 50), (70, 92)),
                         ((0.2, 0.6, 1.0, 0.45), (0.6, 1.0, 0.2, 0.7), (1.0, 0.2, 0.6, 0.9),
                          (1.0, 0.3, 0.1, 0.6), (0.3, 1.0, 0.2, 0.3), (0.8, 0.8, 0.1, 0.9))):
        gl.glColor4f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_COLOR_LOGIC_OP)


def logic_xor(gl):
    _logic(gl, "GL_XOR")


def logic_or(gl):
    _logic(gl, "GL_OR")


def logic_equiv(gl):
    _logic(gl, "GL_EQUIV")


FRAGMENT_CASES += [(f.__name__, f, W, H) for f in (logic_xor, logic_or, logic_equiv)]


def blend_phong(gl):
    """Per-pixel lighting (GL_PHONG_WIN) of a translucent sphere (diffuse alpha 0.5)
    blended over a backdrop: the ordered path's batch-lit fragments."""
    _clear_all(gl)
    ortho2d(gl)
    _quad(gl, 0, 0, W, H, [(0.2, 0.5, 0.3, 1.0), (0.6, 0.2, 0.3, 1.0), (0.3, 0.3, 0.8, 1.0),
                           (0.7, 0.7, 0.2, 1.0)])
    camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    material(gl, diffuse=(0.8, 0.45, 0.3, 0.5), ambient=(0.25, 0.2, 0.2, 0.5),
             specular=(0.9, 0.9, 0.9, 0.5), shininess=40.0)
    light(gl, 0, position=(2.0, 3.0, 4.0, 0.0))
    gl.glShadeModel(gl.GL_PHONG_WIN)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_CULL_FACE)
    sphere(gl, 1.1)
    gl.glShadeModel(gl.GL_SMOOTH)


FRAGMENT_CASES += [("blend_phong", blend_phong, W, H)]


# -- points, lines and pixel rectangles through the same operations -------------------------------

def blend_lines_and_points(gl):
    """Wide translucent lines and points blended over a lit sphere, overlapping each other
    within one draw (the classic GL_BLEND set-up of line drawing programs)."""
    _clear_all(gl)
    _lit_sphere(gl)
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glLineWidth(3.0)
    gl.glBegin(gl.GL_LINES)
    for (x0, y0, x1, y1), c in zip(((5, 10, 150, 100), (5, 100, 150, 12), (80, 2, 82, 118)),
                                   ((1.0, 0.2, 0.1, 0.5), (0.1, 1.0, 0.3, 0.4),
                                    (0.2, 0.4, 1.0, 0.7))):
        gl.glColor4f(*c)
        gl.glVertex2f(x0, y0)
        gl.glVertex2f(x1, y1)
    gl.glEnd()
    gl.glPointSize(6.0)
    gl.glBegin(gl.GL_POINTS)
    for x, y in ((40, 40), (43, 42), (120, 80), (80, 60)):
        gl.glColor4f(1.0, 1.0, 0.2, 0.45)
        gl.glVertex2f(x, y)
    gl.glEnd()


def stencil_lines(gl):
    """A stencil mask drawn by a quad, then lines drawn only where the stencil is not set."""
    _clear_all(gl)
    ortho2d(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glColorMask(False, False, False, False)
    _quad(gl, 40, 30, 110, 90, [(1.0, 1.0, 1.0, 1.0)])
    gl.glColorMask(True, True, True, True)
    gl.glStencilFunc(gl.GL_NOTEQUAL, 1, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glLineWidth(2.0)
    gl.glBegin(gl.GL_LINES)
    for k in range(12):
        gl.glColor4f(0.3 + 0.05 * k, 0.9 - 0.05 * k, 0.4, 1.0)
        gl.glVertex2f(2 + 13 * k, 2)
        gl.glVertex2f(150 - 11 * k, 117)
    gl.glEnd()
    gl.glDisable(gl.GL_STENCIL_TEST)


def blend_draw_pixels(gl):
    """glDrawPixels of an RGBA image with varying alpha blended over a lit sphere, and a
    glBitmap through the alpha test and stencil."""
    import numpy as np
    _clear_all(gl)
    _lit_sphere(gl)
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    i, j = np.indices((40, 60))
    img = np.empty((40, 60, 4), np.uint8)
    img[..., 0] = (j * 255) // 59
    img[..., 1] = (i * 255) // 39
    img[..., 2] = 200
    img[..., 3] = ((i + j) * 3) % 256
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glRasterPos2i(30, 20)
    gl.glPixelZoom(2.0, 2.0)              # 1.5 would put pixel centres on ties
    gl.glDrawPixels(60, 40, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(1.0, 1.0)
    gl.glDisable(gl.GL_BLEND)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFunc(gl.GL_ALWAYS, 2, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    bits = np.array([0xAA, 0x55] * 16, np.uint8)
    gl.glColor4f(1.0, 0.2, 0.2, 1.0)
    gl.glRasterPos2i(5, 95)
    gl.glBitmap(16, 16, 0.0, 0.0, 20.0, 0.0, bits)
    gl.glStencilFunc(gl.GL_EQUAL, 2, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    _quad(gl, 0, 90, 40, 115, [(0.2, 0.3, 1.0, 1.0)])
    gl.glDisable(gl.GL_STENCIL_TEST)


FRAGMENT_CASES += [(f.__name__, f, W, H) for f in (blend_lines_and_points, stencil_lines,
                                                   blend_draw_pixels)]


# -- two-sided stencil: the one-pass shadow volume ------------------------------------------------

_SV_LIGHT = (0.6, 3.0, 0.8)


def _shadow_volume(occluder, light, k=12.0):
    """The closed shadow volume of the convex polygon ``occluder`` (points) lit from the
    point ``light``: the polygon moved a little away from the light (so the volume does not
    z-fight with the occluder), its far copy pushed ``k`` times further, the sides between;
    every face wound counter-clockwise seen from outside."""
    def away(p, t):
        return tuple(p[i] + t * (p[i] - light[i]) for i in range(3))
    near = [away(p, 0.02) for p in occluder]
    far = [away(p, k) for p in occluder]
    n = len(occluder)
    faces = [near[::-1], far] + [[near[i], near[(i + 1) % n], far[(i + 1) % n], far[i]]
                                 for i in range(n)]
    pts = near + far
    c = [sum(p[i] for p in pts) / len(pts) for i in range(3)]
    out = []
    for f in faces:              # orient each face's normal away from the centroid
        a, b, d = f[0], f[1], f[2]
        u = [b[i] - a[i] for i in range(3)]
        v = [d[i] - a[i] for i in range(3)]
        nrm = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        m = [sum(p[i] for p in f) / len(f) - c[i] for i in range(3)]
        out.append(f if sum(nrm[i] * m[i] for i in range(3)) > 0 else f[::-1])
    return out


_SV_OCCLUDER = [(-0.5, 0.3, -0.3), (0.45, 0.4, -0.5), (0.55, 0.35, 0.45), (-0.4, 0.3, 0.5)]


def _sv_scene(gl):
    """The receivers (a floor and a sphere) and the occluder, lit by GL_LIGHT0 at
    _SV_LIGHT."""
    _floor(gl)
    material(gl, diffuse=(0.3, 0.7, 0.4, 1.0), ambient=(0.2, 0.3, 0.2, 1.0))
    gl.glPushMatrix()
    gl.glTranslatef(0.2, -0.55, 0.1)
    sphere(gl, 0.45, 20, 14)
    gl.glPopMatrix()
    material(gl, diffuse=(0.8, 0.5, 0.3, 1.0), ambient=(0.3, 0.2, 0.1, 1.0))
    gl.glNormal3f(0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    for p in _SV_OCCLUDER:
        gl.glVertex3f(*p)
    gl.glEnd()


def _sv_program(gl, set_ops):
    """Ambient pass, the shadow volume counted in one pass (``set_ops(gl)`` sets front
    faces to GL_INCR_WRAP and back faces to GL_DECR_WRAP on depth pass), then the lit pass
    where the stencil is 0 (GL_EQUAL depth, additive)."""
    _clear_all(gl)
    _floor_camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=_SV_LIGHT + (1.0,), diffuse=(0.0, 0.0, 0.0, 1.0),
          specular=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.4, 0.4, 0.4, 1.0))
    _sv_scene(gl)                                   # ambient only
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColorMask(False, False, False, False)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glEnable(gl.GL_STENCIL_TEST)
    set_ops(gl)
    for f in _shadow_volume(_SV_OCCLUDER, _SV_LIGHT):
        gl.glBegin(gl.GL_POLYGON)
        for p in f:
            gl.glVertex3f(*p)
        gl.glEnd()
    gl.glColorMask(True, True, True, True)
    gl.glStencilFunc(gl.GL_EQUAL, 0, 0xFF)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glDepthFunc(gl.GL_EQUAL)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_ONE, gl.GL_ONE)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=_SV_LIGHT + (1.0,), diffuse=(0.9, 0.9, 0.85, 1.0),
          specular=(0.0, 0.0, 0.0, 1.0), ambient=(0.0, 0.0, 0.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    _sv_scene(gl)                                   # the light where nothing shadows
    gl.glDisable(gl.GL_BLEND)
    gl.glDepthFunc(gl.GL_LESS)
    gl.glDepthMask(gl.GL_TRUE)
    gl.glDisable(gl.GL_STENCIL_TEST)


def _separate_ops(gl):
    gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
    gl.glStencilOpSeparate(gl.GL_FRONT, gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR_WRAP)
    gl.glStencilOpSeparate(gl.GL_BACK, gl.GL_KEEP, gl.GL_KEEP, gl.GL_DECR_WRAP)


def stencil_two_sided_shadow_volume(gl):
    """The one-pass shadow volume with GL 2.0's glStencilOpSeparate: front faces of the
    volume incr-wrap, back faces decr-wrap, then the lit pass where the count is 0."""
    _sv_program(gl, _separate_ops)


def stencil_two_side_ext_shadow_volume(gl):
    """The same with GL_EXT_stencil_two_side (glActiveStencilFaceEXT, back state used while
    GL_STENCIL_TEST_TWO_SIDE_EXT is on), the volume drawn with glFrontFace(GL_CW): the
    facing the stencil uses is the one culling uses."""
    def ops(gl):
        gl.glFrontFace(gl.GL_CW)
        gl.glActiveStencilFaceEXT(gl.GL_BACK)
        gl.glEnable(gl.GL_STENCIL_TEST_TWO_SIDE_EXT)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_INCR_WRAP)   # CW front = CCW back
        gl.glActiveStencilFaceEXT(gl.GL_FRONT)
        gl.glStencilFunc(gl.GL_ALWAYS, 0, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_DECR_WRAP)
    _sv_program(gl, ops)
    gl.glFrontFace(gl.GL_CCW)


def stencil_separate_funcs(gl):
    """glStencilFuncSeparate and glStencilMaskSeparate: overlapping triangles, some wound
    counter-clockwise (front), some clockwise (back), mark the stencil with ref 0x05 and
    write mask 0x0F from front faces and ref 0x50, mask 0xF0 from back faces, then each
    value is shown."""
    _clear_all(gl)
    ortho2d(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilFuncSeparate(gl.GL_FRONT, gl.GL_ALWAYS, 0x05, 0xFF)
    gl.glStencilFuncSeparate(gl.GL_BACK, gl.GL_ALWAYS, 0x50, 0xFF)
    gl.glStencilMaskSeparate(gl.GL_FRONT, 0x0F)
    gl.glStencilMaskSeparate(gl.GL_BACK, 0xF0)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
    gl.glColorMask(False, False, False, False)
    gl.glBegin(gl.GL_TRIANGLES)
    for (x0, y0), (x1, y1), (x2, y2) in (((6, 8), (90, 14), (30, 88)),       # CCW
                                         ((40, 20), (120, 90), (122, 10)),   # CW
                                         ((60, 92), (20, 50), (100, 60))):   # CW
        gl.glVertex2f(x0, y0)
        gl.glVertex2f(x1, y1)
        gl.glVertex2f(x2, y2)
    gl.glEnd()
    gl.glColorMask(True, True, True, True)
    gl.glStencilMask(0xFF)
    _show_stencil(gl, (0x05, 0x50, 0x55))


FRAGMENT_CASES += [(f.__name__, f, W, H) for f in (stencil_two_sided_shadow_volume,
                                                   stencil_two_side_ext_shadow_volume,
                                                   stencil_separate_funcs)]
