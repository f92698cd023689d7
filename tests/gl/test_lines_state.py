"""Point, line and polygon-mode state in shadelab.gl: setters, glGet queries, errors
(values as Mesa 22.3.6 answers them), and the primitives in display lists and arrays."""

import numpy as np
import pytest

import shadelab.gl as G


@pytest.fixture
def ctx():
    with G.Context(32, 24) as c:
        yield c


def err():
    return G.glGetError()


def test_defaults_and_ranges(ctx):
    assert G.glGetFloatv(G.GL_POINT_SIZE) == 1.0
    assert G.glGetFloatv(G.GL_LINE_WIDTH) == 1.0
    assert G.glGetFloatv(G.GL_POINT_SIZE_RANGE).tolist() == [1.0, 255.0]
    assert G.glGetFloatv(G.GL_LINE_WIDTH_RANGE).tolist() == [1.0, 255.0]
    assert G.glGetFloatv(G.GL_ALIASED_LINE_WIDTH_RANGE).tolist() == [1.0, 255.0]
    assert G.glGetFloatv(G.GL_POINT_SIZE_GRANULARITY) == pytest.approx(0.1)
    assert G.glGetIntegerv(G.GL_LINE_STIPPLE_PATTERN) == 0xFFFF
    assert G.glGetIntegerv(G.GL_LINE_STIPPLE_REPEAT) == 1
    assert G.glGetIntegerv(G.GL_POLYGON_MODE).tolist() == [G.GL_FILL, G.GL_FILL]
    assert G.glGetBooleanv(G.GL_EDGE_FLAG) == 1
    assert not G.glIsEnabled(G.GL_LINE_STIPPLE)
    assert err() == G.GL_NO_ERROR


def test_setters_and_errors(ctx):
    G.glPointSize(4.5)
    G.glLineWidth(300.0)                 # kept as given, as Mesa does
    assert G.glGetFloatv(G.GL_POINT_SIZE) == 4.5
    assert G.glGetFloatv(G.GL_LINE_WIDTH) == 300.0
    for call in (lambda: G.glPointSize(0.0), lambda: G.glPointSize(-1.0),
                 lambda: G.glLineWidth(0.0), lambda: G.glLineWidth(float("nan"))):
        call()
        assert err() == G.GL_INVALID_VALUE
    assert G.glGetFloatv(G.GL_POINT_SIZE) == 4.5 and G.glGetFloatv(G.GL_LINE_WIDTH) == 300.0
    G.glLineStipple(0, 0x1FFFF)          # factor clamped to 1..256, pattern to 16 bits
    assert err() == G.GL_NO_ERROR
    assert G.glGetIntegerv(G.GL_LINE_STIPPLE_REPEAT) == 1
    assert G.glGetIntegerv(G.GL_LINE_STIPPLE_PATTERN) == 0xFFFF
    G.glLineStipple(999, 0x00F0)
    assert G.glGetIntegerv(G.GL_LINE_STIPPLE_REPEAT) == 256
    G.glPolygonMode(G.GL_FRONT, G.GL_LINE)
    G.glPolygonMode(G.GL_BACK, G.GL_POINT)
    assert G.glGetIntegerv(G.GL_POLYGON_MODE).tolist() == [G.GL_LINE, G.GL_POINT]
    G.glPolygonMode(G.GL_FRONT, 0x1234)
    assert err() == G.GL_INVALID_ENUM
    G.glPolygonMode(G.GL_LINE, G.GL_LINE)
    assert err() == G.GL_INVALID_ENUM
    assert G.glGetIntegerv(G.GL_POLYGON_MODE).tolist() == [G.GL_LINE, G.GL_POINT]
    G.glBegin(G.GL_LINES)
    G.glEdgeFlag(G.GL_FALSE)             # allowed between glBegin and glEnd
    G.glEnd()
    assert err() == G.GL_NO_ERROR
    assert G.glGetBooleanv(G.GL_EDGE_FLAG) == 0
    G.glBegin(G.GL_LINES)
    G.glLineWidth(2.0)                   # not allowed there
    G.glEnd()
    assert err() == G.GL_INVALID_OPERATION
    assert G.glGetFloatv(G.GL_LINE_WIDTH) == 300.0
    G.glEnable(G.GL_LINE_STIPPLE)
    assert G.glIsEnabled(G.GL_LINE_STIPPLE)
    G.glEnable(G.GL_LINE_SMOOTH)         # accepted; drawn aliased
    G.glEnable(G.GL_POINT_SMOOTH)
    assert err() == G.GL_NO_ERROR
    G.glBegin(0x0A)
    assert err() == G.GL_INVALID_ENUM


def _image():
    return np.asarray(G.glReadPixels(0, 0, 32, 24, G.GL_RGBA, G.GL_UNSIGNED_BYTE)).reshape(
        24, 32, 4)


def _ortho():
    G.glMatrixMode(G.GL_PROJECTION)
    G.glLoadIdentity()
    G.glOrtho(0, 32, 0, 24, -1, 1)
    G.glMatrixMode(G.GL_MODELVIEW)


def _loop():
    G.glBegin(G.GL_LINE_LOOP)
    for x, y in ((4.2, 3.3), (27.6, 5.1), (20.3, 19.7)):
        G.glVertex2f(x, y)
    G.glEnd()


def test_display_list_and_arrays_draw_what_immediate_mode_draws(ctx):
    _ortho()
    G.glColor3f(1.0, 0.25, 0.0)
    _loop()
    ref = _image().copy()
    assert (ref[..., 3] > 0).sum() > 40
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    lst = G.glGenLists(1)
    G.glNewList(lst, G.GL_COMPILE)
    _loop()
    G.glEndList()
    G.glCallList(lst)
    assert np.array_equal(_image(), ref)
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    v = np.array([(4.2, 3.3), (27.6, 5.1), (20.3, 19.7)], np.float32)
    G.glEnableClientState(G.GL_VERTEX_ARRAY)
    G.glVertexPointer(2, G.GL_FLOAT, 0, v)
    G.glDrawArrays(G.GL_LINE_LOOP, 0, 3)
    assert np.array_equal(_image(), ref)
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glDrawElements(G.GL_LINES, 6, G.GL_UNSIGNED_INT, np.array([0, 1, 1, 2, 2, 0], np.uint32))
    assert np.array_equal(_image(), ref)


def test_polygon_mode_line_draws_the_outline_not_the_diagonal(ctx):
    _ortho()
    quad = ((4.3, 3.2), (27.7, 3.9), (26.4, 20.2), (5.1, 19.6))
    G.glBegin(G.GL_LINE_LOOP)
    for p in quad:
        G.glVertex2f(*p)
    G.glEnd()
    loop = _image()[..., 3] > 0
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glPolygonMode(G.GL_FRONT_AND_BACK, G.GL_LINE)
    G.glBegin(G.GL_QUADS)
    for p in quad:
        G.glVertex2f(*p)
    G.glEnd()
    outline = _image()[..., 3] > 0
    assert outline[12, 16] == 0                       # no diagonal through the middle
    assert (outline != loop).sum() <= 4               # corners: edge directions differ
    G.glClear(G.GL_COLOR_BUFFER_BIT)
    G.glEnable(G.GL_CULL_FACE)                        # counter-clockwise: front, kept
    G.glCullFace(G.GL_FRONT)
    G.glBegin(G.GL_QUADS)
    for p in quad:
        G.glVertex2f(*p)
    G.glEnd()
    assert not (_image()[..., 3] > 0).any()


def test_state_calls_compile_into_display_lists(ctx):
    lst = G.glGenLists(1)
    G.glNewList(lst, G.GL_COMPILE)
    G.glLineWidth(3.0)
    G.glPointSize(2.0)
    G.glLineStipple(2, 0x0F0F)
    G.glPolygonMode(G.GL_FRONT_AND_BACK, G.GL_LINE)
    G.glEndList()
    assert G.glGetFloatv(G.GL_LINE_WIDTH) == 1.0            # compiled, not executed
    G.glCallList(lst)
    assert G.glGetFloatv(G.GL_LINE_WIDTH) == 3.0 and G.glGetFloatv(G.GL_POINT_SIZE) == 2.0
    assert G.glGetIntegerv(G.GL_LINE_STIPPLE_REPEAT) == 2
    assert G.glGetIntegerv(G.GL_POLYGON_MODE).tolist() == [G.GL_LINE, G.GL_LINE]
