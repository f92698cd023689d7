"""glBlendFunc, glAlphaFunc, stencil, masks and polygon offset: state, errors, queries, clears
and the stencil buffer read back (OpenGL 2.1 sections 4.1-4.2 and tables 6.20-6.21)."""

import numpy as np
import pytest

import shadelab.gl as G


@pytest.fixture
def ctx():
    with G.Context(8, 6, stencil=True) as c:
        yield c


def _err():
    return G.glGetError()


def test_defaults(ctx):
    assert G.glGetIntegerv(G.GL_STENCIL_BITS) == 8
    assert G.glGetIntegerv(G.GL_BLEND_SRC) == G.GL_ONE and G.glGetIntegerv(G.GL_BLEND_DST) == 0
    assert G.glGetIntegerv(G.GL_BLEND_EQUATION) == G.GL_FUNC_ADD
    assert G.glGetIntegerv(G.GL_ALPHA_TEST_FUNC) == G.GL_ALWAYS
    assert G.glGetFloatv(G.GL_ALPHA_TEST_REF) == 0.0
    assert G.glGetIntegerv(G.GL_STENCIL_FUNC) == G.GL_ALWAYS
    assert G.glGetIntegerv(G.GL_STENCIL_VALUE_MASK) == 255
    assert G.glGetIntegerv(G.GL_STENCIL_WRITEMASK) == 255
    for p in (G.GL_STENCIL_FAIL, G.GL_STENCIL_PASS_DEPTH_FAIL, G.GL_STENCIL_PASS_DEPTH_PASS):
        assert G.glGetIntegerv(p) == G.GL_KEEP
    assert list(G.glGetBooleanv(G.GL_COLOR_WRITEMASK)) == [1, 1, 1, 1]
    assert G.glGetFloatv(G.GL_POLYGON_OFFSET_FACTOR) == 0.0
    assert list(G.glGetIntegerv(G.GL_SCISSOR_BOX)) == [0, 0, 8, 6]
    for cap in (G.GL_BLEND, G.GL_ALPHA_TEST, G.GL_STENCIL_TEST, G.GL_POLYGON_OFFSET_FILL):
        assert not G.glIsEnabled(cap)
    assert _err() == G.GL_NO_ERROR


def test_setters_and_queries(ctx):
    G.glBlendFuncSeparate(G.GL_SRC_ALPHA, G.GL_ONE_MINUS_SRC_ALPHA, G.GL_ONE, G.GL_ZERO)
    assert G.glGetIntegerv(G.GL_BLEND_SRC_RGB) == G.GL_SRC_ALPHA
    assert G.glGetIntegerv(G.GL_BLEND_DST_RGB) == G.GL_ONE_MINUS_SRC_ALPHA
    assert G.glGetIntegerv(G.GL_BLEND_SRC_ALPHA) == G.GL_ONE
    G.glBlendEquationSeparate(G.GL_MIN, G.GL_FUNC_REVERSE_SUBTRACT)
    assert G.glGetIntegerv(G.GL_BLEND_EQUATION_RGB) == G.GL_MIN
    assert G.glGetIntegerv(G.GL_BLEND_EQUATION_ALPHA) == G.GL_FUNC_REVERSE_SUBTRACT
    G.glBlendColor(0.25, 2.0, -1.0, 0.5)
    np.testing.assert_allclose(G.glGetFloatv(G.GL_BLEND_COLOR), [0.25, 1, 0, 0.5])
    G.glAlphaFunc(G.GL_GREATER, 1.5)
    assert G.glGetFloatv(G.GL_ALPHA_TEST_REF) == 1.0
    G.glStencilFunc(G.GL_EQUAL, 3, 0x0F)
    G.glStencilOp(G.GL_INCR_WRAP, G.GL_DECR, G.GL_INVERT)
    G.glStencilMask(0x3C)
    assert G.glGetIntegerv(G.GL_STENCIL_REF) == 3
    assert G.glGetIntegerv(G.GL_STENCIL_VALUE_MASK) == 0x0F
    assert G.glGetIntegerv(G.GL_STENCIL_FAIL) == G.GL_INCR_WRAP
    assert G.glGetIntegerv(G.GL_STENCIL_PASS_DEPTH_PASS) == G.GL_INVERT
    assert G.glGetIntegerv(G.GL_STENCIL_WRITEMASK) == 0x3C
    G.glColorMask(1, 0, 1, 0)
    assert list(G.glGetBooleanv(G.GL_COLOR_WRITEMASK)) == [1, 0, 1, 0]
    G.glPolygonOffset(1.5, 2.0)
    assert G.glGetFloatv(G.GL_POLYGON_OFFSET_UNITS) == 2.0
    G.glEnable(G.GL_POLYGON_OFFSET_FILL)
    G.glEnable(G.GL_BLEND)
    assert G.glIsEnabled(G.GL_BLEND) and G.glIsEnabled(G.GL_POLYGON_OFFSET_FILL)
    assert _err() == G.GL_NO_ERROR


@pytest.mark.parametrize("call", [
    lambda: G.glBlendFunc(G.GL_ONE, G.GL_SRC_ALPHA_SATURATE),     # source factor only
    lambda: G.glBlendFunc(0x1234, G.GL_ONE),
    lambda: G.glBlendEquation(G.GL_ONE),
    lambda: G.glAlphaFunc(G.GL_KEEP, 0.5),
    lambda: G.glStencilFunc(G.GL_ONE, 0, 255),
    lambda: G.glStencilOp(G.GL_KEEP, G.GL_LESS, G.GL_KEEP),
])
def test_bad_enums_leave_the_state(ctx, call):
    before = [G.glGetIntegerv(p) for p in (G.GL_BLEND_SRC, G.GL_BLEND_DST, G.GL_BLEND_EQUATION,
                                           G.GL_ALPHA_TEST_FUNC, G.GL_STENCIL_FUNC,
                                           G.GL_STENCIL_PASS_DEPTH_FAIL)]
    call()
    assert _err() == G.GL_INVALID_ENUM
    after = [G.glGetIntegerv(p) for p in (G.GL_BLEND_SRC, G.GL_BLEND_DST, G.GL_BLEND_EQUATION,
                                          G.GL_ALPHA_TEST_FUNC, G.GL_STENCIL_FUNC,
                                          G.GL_STENCIL_PASS_DEPTH_FAIL)]
    assert before == after


def test_inside_begin_end_is_invalid_operation(ctx):
    G.glBegin(G.GL_TRIANGLES)
    G.glBlendFunc(G.GL_ONE, G.GL_ONE)
    G.glEnd()
    assert _err() == G.GL_INVALID_OPERATION
    assert G.glGetIntegerv(G.GL_BLEND_DST) == G.GL_ZERO


def _stencil():
    return np.asarray(G.glReadPixels(0, 0, 8, 6, G.GL_STENCIL_INDEX,
                                     G.GL_UNSIGNED_BYTE)).reshape(6, 8)


def test_clear_stencil_honours_mask_and_scissor(ctx):
    G.glClearStencil(0xFF)
    G.glClear(G.GL_STENCIL_BUFFER_BIT)
    assert (_stencil() == 255).all()
    G.glStencilMask(0x0F)
    G.glClearStencil(0x30)
    G.glEnable(G.GL_SCISSOR_TEST)
    G.glScissor(2, 1, 3, 2)
    G.glClear(G.GL_STENCIL_BUFFER_BIT)
    s = _stencil()
    assert (s[1:3, 2:5] == 0xF0).all()
    s[1:3, 2:5] = 255
    assert (s == 255).all()


def test_stencil_counts_overlaps_in_one_draw(ctx):
    G.glClear(G.GL_STENCIL_BUFFER_BIT)
    G.glEnable(G.GL_STENCIL_TEST)
    G.glStencilOp(G.GL_KEEP, G.GL_KEEP, G.GL_INCR)
    G.glBegin(G.GL_QUADS)
    for _ in range(3):                   # the same quad three times: each fragment counts
        for x, y in ((-1, -1), (0, -1), (0, 1), (-1, 1)):
            G.glVertex2f(x, y)
    G.glEnd()
    s = _stencil()
    assert (s[:, :4] == 3).all() and (s[:, 4:] == 0).all()


def test_no_stencil_buffer_without_asking():
    with G.Context(4, 4):
        assert G.glGetIntegerv(G.GL_STENCIL_BITS) == 0
        G.glEnable(G.GL_STENCIL_TEST)
        G.glStencilFunc(G.GL_NEVER, 0, 255)      # no buffer: the test passes
        G.glRectf(-1, -1, 1, 1)
        img = np.asarray(G.glReadPixels(0, 0, 4, 4, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
        assert (img.reshape(-1, 4)[:, 0] == 255).all()


def test_color_mask_on_draw_and_clear(ctx):
    G.glClearColor(0.2, 0.4, 0.6, 0.8)
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glColorMask(0, 1, 0, 1)
    G.glClearColor(1, 1, 1, 1)
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glColor4f(0.0, 0.0, 0.0, 0.0)
    G.glRectf(-1, -1, 0, 1)
    img = np.asarray(G.glReadPixels(0, 0, 8, 6, G.GL_RGBA, G.GL_UNSIGNED_BYTE)).reshape(6, 8, 4)
    assert list(img[0, 6]) == [51, 255, 153, 255]
    assert list(img[0, 1]) == [51, 0, 153, 0]


def test_logic_op_state_and_errors(ctx):
    assert G.glGetIntegerv(G.GL_LOGIC_OP_MODE) == G.GL_COPY
    G.glLogicOp(G.GL_XOR)
    assert G.glGetIntegerv(G.GL_LOGIC_OP_MODE) == G.GL_XOR
    G.glLogicOp(G.GL_ONE)
    assert _err() == G.GL_INVALID_ENUM
    assert G.glGetIntegerv(G.GL_LOGIC_OP_MODE) == G.GL_XOR
    G.glEnable(G.GL_COLOR_LOGIC_OP)
    assert G.glIsEnabled(G.GL_COLOR_LOGIC_OP)
    G.glClearColor(0.0, 1.0, 0.2, 1.0)            # green 255, blue 51
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glColor4f(1.0, 1.0, 0.6, 1.0)               # blue 153: 51 ^ 153 = 170
    G.glRectf(-1, -1, 1, 1)
    img = np.asarray(G.glReadPixels(0, 0, 8, 6, G.GL_RGBA, G.GL_UNSIGNED_BYTE)).reshape(-1, 4)
    assert (img == [255, 0, 170, 0]).all()
