"""Misuse of ``shadelab.gl``: every bad call sets the error OpenGL specifies and draws
nothing, arguments of the wrong Python type raise TypeError/ValueError (never
KeyError, IndexError, AttributeError, OverflowError or MemoryError), and NaN or
infinite numbers never reach the colour buffer.

Each case here failed before the checks it tests were written (a negative
``first`` read from the end of the array, a wild index allocated 32 GiB, ...)."""

from __future__ import annotations

import math
import signal

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

nan, inf = math.nan, math.inf
W = H = 16
TRI = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], np.float32)


def _context():
    ctx = G.Context(W, H)
    G.glClearColor(0.25, 0.5, 0.75, 1.0)
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glEnableClientState(G.GL_VERTEX_ARRAY)
    G.glVertexPointer(3, G.GL_FLOAT, 0, TRI)
    return ctx


def _pixels():
    G.glFinish()
    return np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE)).copy()


@pytest.fixture
def blank():
    """A context with the triangle's array enabled, and its cleared picture."""
    _context()
    G.glFinish()
    before = _pixels()
    G.glColor3f(1, 0, 0)
    return before


def _draws_nothing(before, code, call):
    call()
    assert G.glGetError() == code
    assert G.glGetError() == G.GL_NO_ERROR
    np.testing.assert_array_equal(_pixels(), before)


def test_a_valid_draw_changes_pixels(blank):
    """The control: the same arrays drawn correctly do draw (so the tests below can fail)."""
    G.glDrawArrays(G.GL_TRIANGLES, 0, 3)
    assert G.glGetError() == G.GL_NO_ERROR
    assert (_pixels() != blank).any()
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_UNSIGNED_INT, [0, 1, 2])
    assert (_pixels() != blank).any()


@pytest.mark.parametrize("first, count", [(-2, 3), (-1, 1), (0, -1), (-5, -5)])
def test_draw_arrays_negative_first_or_count(blank, first, count):
    _draws_nothing(blank, G.GL_INVALID_VALUE, lambda: G.glDrawArrays(G.GL_TRIANGLES, first, count))


@pytest.mark.parametrize("first, count", [(2, 3), (0, 4), (0, 2 ** 40), (2 ** 40, 3)])
def test_draw_arrays_past_the_arrays(blank, first, count):
    """OpenGL leaves it undefined; shadelab draws nothing and sets GL_INVALID_OPERATION."""
    _draws_nothing(blank, G.GL_INVALID_OPERATION,
                   lambda: G.glDrawArrays(G.GL_TRIANGLES, first, count))


def test_draw_arrays_past_an_enabled_normal_array(blank):
    G.glEnableClientState(G.GL_NORMAL_ARRAY)
    G.glNormalPointer(G.GL_FLOAT, 0, np.zeros((2, 3), np.float32))     # one normal short
    _draws_nothing(blank, G.GL_INVALID_OPERATION, lambda: G.glDrawArrays(G.GL_TRIANGLES, 0, 3))


@pytest.mark.parametrize("indices", [np.array([0, 1, 2 ** 31], np.uint32), [0, 1, 3],
                                     np.array([0, 1, 2 ** 32 - 1], np.uint32)])
def test_draw_elements_index_past_the_arrays(blank, indices):
    """2**31 allocated 32 GiB (MemoryError) before; now nothing is drawn."""
    _draws_nothing(blank, G.GL_INVALID_OPERATION,
                   lambda: G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_UNSIGNED_INT, indices))
    _draws_nothing(blank, G.GL_INVALID_OPERATION,
                   lambda: G.glDrawRangeElements(G.GL_TRIANGLES, 0, 2, 3, G.GL_UNSIGNED_INT,
                                                 indices))


def test_draw_elements_fewer_indices_than_count(blank):
    _draws_nothing(blank, G.GL_INVALID_OPERATION,
                   lambda: G.glDrawElements(G.GL_TRIANGLES, 6, G.GL_UNSIGNED_INT, [0, 1, 2]))


def test_draw_elements_from_a_buffer_past_its_end(blank):
    buf = int(G.glGenBuffers(1))
    G.glBindBuffer(G.GL_ELEMENT_ARRAY_BUFFER, buf)
    G.glBufferData(G.GL_ELEMENT_ARRAY_BUFFER, 12, np.array([0, 1, 2], np.uint32),
                   G.GL_STATIC_DRAW)
    _draws_nothing(blank, G.GL_INVALID_OPERATION,
                   lambda: G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_UNSIGNED_INT,
                                            G.buffer_offset(8)))
    G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_UNSIGNED_INT, G.buffer_offset(0))
    assert G.glGetError() == G.GL_NO_ERROR and (_pixels() != blank).any()


@pytest.mark.parametrize("call, code", [
    (lambda: G.glDrawElements(G.GL_TRIANGLES, -1, G.GL_UNSIGNED_INT, [0, 1, 2]),
     G.GL_INVALID_VALUE),
    (lambda: G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_FLOAT, [0, 1, 2]), G.GL_INVALID_ENUM),
    (lambda: G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_INT, [0, 1, 2]), G.GL_INVALID_ENUM),
    (lambda: G.glDrawElements(0x1234, 3, G.GL_UNSIGNED_INT, [0, 1, 2]), G.GL_INVALID_ENUM),
    (lambda: G.glDrawRangeElements(G.GL_TRIANGLES, 2, 1, 3, G.GL_UNSIGNED_INT, [0, 1, 2]),
     G.GL_INVALID_VALUE),
    (lambda: G.glDrawRangeElements(G.GL_TRIANGLES, 0, 2, -3, G.GL_UNSIGNED_INT, [0, 1, 2]),
     G.GL_INVALID_VALUE),
    (lambda: G.glDrawRangeElements(G.GL_TRIANGLES, 0, 2, 3, G.GL_BYTE, [0, 1, 2]),
     G.GL_INVALID_ENUM),
    (lambda: G.glDrawArrays(0x1234, 0, 3), G.GL_INVALID_ENUM),
])
def test_draw_call_errors(blank, call, code):
    _draws_nothing(blank, code, call)


def test_misuse_inside_a_display_list_compiles_nothing(blank):
    lst = G.glGenLists(1)
    G.glNewList(lst, G.GL_COMPILE)
    G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_UNSIGNED_INT, [0, 1, 9])
    G.glDrawArrays(G.GL_TRIANGLES, -2, 3)
    G.glDrawRangeElements(G.GL_TRIANGLES, 2, 1, 3, G.GL_UNSIGNED_INT, [0, 1, 2])
    G.glEndList()
    assert G.glGetError() == G.GL_INVALID_OPERATION        # the first error is kept
    _draws_nothing(blank, G.GL_NO_ERROR, lambda: G.glCallList(lst))


def mesa_draw_errors(gl):
    """The draw misuses whose error OpenGL 2.1 defines, each followed by glGetError."""
    import numpy as np
    tri = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, tri)
    idx = np.array([0, 1, 2], np.uint32)
    out = []
    for call in (lambda: gl.glDrawArrays(gl.GL_TRIANGLES, 0, -1),
                 lambda: gl.glDrawArrays(0x1234, 0, 3),
                 lambda: gl.glDrawElements(gl.GL_TRIANGLES, -1, gl.GL_UNSIGNED_INT, idx),
                 lambda: gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_FLOAT, idx),
                 lambda: gl.glDrawElements(0x1234, 3, gl.GL_UNSIGNED_INT, idx),
                 lambda: gl.glDrawRangeElements(gl.GL_TRIANGLES, 2, 1, 3, gl.GL_UNSIGNED_INT,
                                                idx),
                 lambda: gl.glDrawRangeElements(gl.GL_TRIANGLES, 0, 2, 3, gl.GL_BYTE, idx),
                 lambda: gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)):
        try:
            call()
        except Exception:  # noqa: BLE001, S110 - PyOpenGL with error checking raises GLError
            pass
        out.append(int(gl.glGetError()))
    return out


@pytest.mark.mesa
def test_draw_error_codes_match_mesa():
    with G.Context(W, H):
        ours = mesa_draw_errors(G)
    assert ours == mesa.call(mesa_draw_errors)
    assert ours == [G.GL_INVALID_VALUE, G.GL_INVALID_ENUM, G.GL_INVALID_VALUE,
                    G.GL_INVALID_ENUM, G.GL_INVALID_ENUM, G.GL_INVALID_VALUE,
                    G.GL_INVALID_ENUM, G.GL_NO_ERROR]


# -- arguments of the wrong Python type ---------------------------------------------------

WRONG_TYPES = [
    # (call, exception): each raised KeyError/IndexError/AttributeError/OverflowError before
    (lambda: G.gluSphere(None, 1.0, 8, 8), TypeError),
    (lambda: G.gluCylinder("quadric", 1, 1, 1, 8, 8), TypeError),
    (lambda: G.gluNurbsProperty(object(), G.GLU_SAMPLING_TOLERANCE, 25.0), TypeError),
    (lambda: G.glNormal(None), TypeError),
    (lambda: G.glRectdv([1.0], [2.0]), TypeError),
    (lambda: G.glTexCoordPointerf(None), TypeError),
    (lambda: G.glCallList(inf), ValueError),
    (lambda: G.glGenLists(inf), ValueError),
    (lambda: G.glBindTexture(G.GL_TEXTURE_2D, inf), ValueError),
    (lambda: G.glutSolidSphere(1.0, inf, 8), ValueError),
    (lambda: G.glRects(2 ** 70, 0, 1, 1), ValueError),
    (lambda: G.glVertexPointeri(2 ** 70), ValueError),
    (lambda: G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_UNSIGNED_INT, [0, 1, -1]), ValueError),
    (lambda: G.glDrawElements(G.GL_TRIANGLES, 3, G.GL_UNSIGNED_INT, None), TypeError),
]


@pytest.mark.parametrize("call, exc", WRONG_TYPES)
def test_wrong_argument_types_raise_what_pyopengl_raises(blank, call, exc):
    with pytest.raises(exc) as info:
        call()
    assert type(info.value) is exc                 # not a subclass: the converted error
    np.testing.assert_array_equal(_pixels(), blank)


def test_huge_name_counts_set_out_of_memory_without_hanging():
    G.Context(4, 4)
    signal.signal(signal.SIGALRM, lambda *a: pytest.fail("glGenTextures(2**70) hung"))
    signal.alarm(20)
    try:
        G.glGenTextures(2 ** 70)
        assert G.glGetError() == G.GL_OUT_OF_MEMORY
        G.glGenLists(2 ** 70)
        assert G.glGetError() == G.GL_OUT_OF_MEMORY
    finally:
        signal.alarm(0)


# -- NaN and infinity never reach the colour buffer ---------------------------------------

NASTY_STATE = {
    "normal": lambda: G.glNormal3f(nan, 0, 1),
    "light position nan": lambda: G.glLightfv(G.GL_LIGHT0, G.GL_POSITION, [nan, 0, 1, 1]),
    "light position inf": lambda: G.glLightfv(G.GL_LIGHT0, G.GL_POSITION, [inf, 0, 1, 0]),
    "light diffuse": lambda: G.glLightfv(G.GL_LIGHT0, G.GL_DIFFUSE, [nan, inf, -inf, 1]),
    "spot direction": lambda: (G.glLightf(G.GL_LIGHT0, G.GL_SPOT_CUTOFF, 30),
                               G.glLightfv(G.GL_LIGHT0, G.GL_SPOT_DIRECTION, [nan, 0, -1])),
    "attenuation": lambda: G.glLightf(G.GL_LIGHT0, G.GL_QUADRATIC_ATTENUATION, inf),
    "material": lambda: G.glMaterialfv(G.GL_FRONT_AND_BACK, G.GL_SPECULAR, [nan, inf, 1, 1]),
    "emission": lambda: G.glMaterialfv(G.GL_FRONT_AND_BACK, G.GL_EMISSION, [inf, nan, 1, 1]),
    "model ambient": lambda: G.glLightModelfv(G.GL_LIGHT_MODEL_AMBIENT, [nan, inf, 1, 1]),
    "colour material": lambda: (G.glEnable(G.GL_COLOR_MATERIAL), G.glColor4f(nan, inf, -inf, nan)),
    "colour unlit": lambda: (G.glDisable(G.GL_LIGHTING), G.glColor4f(nan, inf, -inf, nan)),
    "modelview": lambda: G.glLoadMatrixf([nan] * 16),
    "light position far": lambda: (G.glScalef(1e30, 1e30, 1e30),
                                   G.glLightfv(G.GL_LIGHT0, G.GL_POSITION, [1e12, 1e12, 1, 1]),
                                   G.glLoadIdentity(), G.glTranslatef(0, 0, -4)),
    "projection": lambda: (G.glMatrixMode(G.GL_PROJECTION), G.glLoadMatrixf([inf] * 16),
                           G.glMatrixMode(G.GL_MODELVIEW)),
    "fog colour": lambda: (G.glEnable(G.GL_FOG), G.glFogfv(G.GL_FOG_COLOR, [nan, 1, 1, 1])),
    "fog end": lambda: (G.glEnable(G.GL_FOG), G.glFogi(G.GL_FOG_MODE, G.GL_LINEAR),
                        G.glFogf(G.GL_FOG_END, inf)),
    "clear colour": lambda: (G.glClearColor(nan, inf, -1, nan), G.glClear(G.GL_COLOR_BUFFER_BIT)),
    "blend colour": lambda: (G.glEnable(G.GL_BLEND), G.glBlendColor(nan, nan, inf, nan),
                             G.glBlendFunc(G.GL_CONSTANT_COLOR, G.GL_ONE)),
    "texture coordinates": lambda: G.glTexCoord2f(nan, inf),
    "colour array": lambda: (G.glEnableClientState(G.GL_COLOR_ARRAY),
                             G.glColorPointer(4, G.GL_FLOAT, 0,
                                              np.full((3, 4), nan, np.float32))),
}


@pytest.mark.parametrize("shade", [G.GL_SMOOTH, G.GL_FLAT, G.GL_PHONG_WIN])
@pytest.mark.parametrize("name", sorted(NASTY_STATE))
def test_nan_state_never_reaches_the_colour_buffer(name, shade):
    _context()
    G.glEnable(G.GL_LIGHTING)
    G.glEnable(G.GL_LIGHT0)
    G.glEnable(G.GL_DEPTH_TEST)
    G.glShadeModel(shade)
    G.glMatrixMode(G.GL_PROJECTION)
    G.gluPerspective(40, 1, 1, 10)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glTranslatef(0, 0, -4)
    NASTY_STATE[name]()
    G.glNormal3f(0, 0, 1)
    G.glDrawArrays(G.GL_TRIANGLES, 0, 3)
    G.glutSolidSphere(0.8, 8, 6)
    G.glBegin(G.GL_LINES)
    G.glVertex3f(-1, 0, 0)
    G.glVertex3f(1, 0.5, 0)
    G.glEnd()
    G.glFinish()
    rgba = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_FLOAT))
    assert np.isfinite(rgba).all() and rgba.min() >= 0.0 and rgba.max() <= 1.0
    assert np.isfinite(G.current_context().color).all()


def nan_colours(gl, which):
    """Unlit NaN/inf colours: where OpenGL clamps a colour, Mesa stores NaN as 0."""
    tri = ((-1, -1), (1, -1), (0, 1))
    if which == "clear":
        gl.glClearColor(float("nan"), float("inf"), 0.5, float("nan"))
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        return
    if which == "fog":
        gl.glEnable(gl.GL_FOG)
        gl.glFogfv(gl.GL_FOG_COLOR, (float("nan"), 1.0, 0.5, 1.0))
        gl.glColor3f(1, 1, 1)
    else:
        gl.glColor4f(float("nan"), float("inf"), float("-inf"), 0.5)
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y in tri:
        gl.glVertex3f(x, y, 0.5)
    gl.glEnd()


@pytest.mark.mesa
@pytest.mark.parametrize("which", ["clear", "fog", "color"])
def test_nan_colours_agree_with_mesa(which):
    with G.Context(W, H):
        nan_colours(G, which)
        G.glFinish()
        ours = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
    theirs = mesa.render(nan_colours, W, H, args=(which,))
    ours = np.asarray(ours).reshape(theirs.shape)
    assert (np.abs(ours.astype(int) - theirs.astype(int)) <= 1).mean() == 1.0
