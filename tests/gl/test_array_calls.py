"""glInterleavedArrays, glArrayElement, glMultiDrawArrays, glMultiDrawElements: state they
set, errors, and pictures equal to the plain glDrawArrays/glDrawElements they stand for
(the pictures against Mesa are tests/conformance/test_state.py)."""

import numpy as np
import pytest

from shadelab.gl import *
from shadelab.gl.api.arrays import INTERLEAVED, interleaved_layout


def _image():
    return np.asarray(glReadPixels(0, 0, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(32, 32, 4)


@pytest.fixture
def ctx():
    with Context(32, 32) as c:
        glMatrixMode(GL_PROJECTION)
        glOrtho(0, 32, 0, 32, -1, 1)
        glMatrixMode(GL_MODELVIEW)
        yield c


def test_interleaved_sets_pointers_and_enables(ctx):
    data = np.zeros(60 * 4, np.uint8)
    glEnableClientState(GL_TEXTURE_COORD_ARRAY)
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, data)
    assert glGetError() == GL_NO_ERROR
    assert glIsEnabled(GL_VERTEX_ARRAY) and glIsEnabled(GL_NORMAL_ARRAY)
    assert glIsEnabled(GL_COLOR_ARRAY) and not glIsEnabled(GL_TEXTURE_COORD_ARRAY)
    assert glGetIntegerv(GL_COLOR_ARRAY_STRIDE) == 40 and glGetIntegerv(GL_COLOR_ARRAY_SIZE) == 4
    assert glGetIntegerv(GL_VERTEX_ARRAY_SIZE) == 3
    glInterleavedArrays(GL_T2F_C4UB_V3F, 64, data)
    assert glGetIntegerv(GL_COLOR_ARRAY_TYPE) == GL_UNSIGNED_BYTE
    assert glGetIntegerv(GL_VERTEX_ARRAY_STRIDE) == 64 and not glIsEnabled(GL_NORMAL_ARRAY)
    assert glGetIntegerv(GL_TEXTURE_COORD_ARRAY_SIZE) == 2


def test_interleaved_errors_leave_state(ctx):
    glInterleavedArrays(GL_FLOAT, 0, np.zeros(8, np.float32))
    assert glGetError() == GL_INVALID_ENUM
    glInterleavedArrays(GL_V3F, -4, np.zeros(8, np.float32))
    assert glGetError() == GL_INVALID_VALUE
    assert not glIsEnabled(GL_VERTEX_ARRAY)


def test_layout_sizes_are_table_2_5():
    strides = {GL_V2F: 8, GL_V3F: 12, GL_C4UB_V2F: 12, GL_C4UB_V3F: 16, GL_C3F_V3F: 24,
               GL_N3F_V3F: 24, GL_C4F_N3F_V3F: 40, GL_T2F_V3F: 20, GL_T4F_V4F: 32,
               GL_T2F_C4UB_V3F: 24, GL_T2F_C3F_V3F: 32, GL_T2F_N3F_V3F: 32,
               GL_T2F_C4F_N3F_V3F: 48, GL_T4F_C4F_N3F_V4F: 60}
    assert set(strides) == set(INTERLEAVED)
    for f, s in strides.items():
        assert interleaved_layout(f)[1] == s


def _strip_arrays():
    V = np.array([[2, 2], [2, 12], [14, 2], [14, 12], [30, 4], [30, 14]], np.float32)
    C = np.linspace(0.1, 0.9, 24).reshape(6, 4).astype(np.float32)
    C[:, 3] = 1.0
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, V)
    glColorPointer(4, GL_FLOAT, 0, C)


def test_array_element_draws_what_draw_arrays_draws(ctx):
    _strip_arrays()
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6)
    want = _image()
    glClear(GL_COLOR_BUFFER_BIT)
    glBegin(GL_TRIANGLE_STRIP)
    for i in range(6):
        glArrayElement(i)
    glEnd()
    got = _image()
    assert (got[..., 3] > 0).sum() > 100
    assert np.array_equal(got, want)
    glArrayElement(-1)
    assert glGetError() == GL_INVALID_VALUE


def test_multidraw_equals_separate_draws(ctx):
    _strip_arrays()
    glDrawArrays(GL_TRIANGLES, 0, 3)
    glDrawArrays(GL_TRIANGLES, 3, 3)
    want = _image()
    glClear(GL_COLOR_BUFFER_BIT)
    glMultiDrawArrays(GL_TRIANGLES, [0, 3], [3, 3], 2)
    assert np.array_equal(_image(), want)
    glClear(GL_COLOR_BUFFER_BIT)
    glMultiDrawElements(GL_TRIANGLES, [3, 3], GL_UNSIGNED_INT,
                        [np.array([0, 1, 2], np.uint32), np.array([3, 4, 5], np.uint32)], 2)
    assert np.array_equal(_image(), want)
    glMultiDrawArrays(GL_TRIANGLES, [0], [3], -1)
    assert glGetError() == GL_INVALID_VALUE
