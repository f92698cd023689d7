"""glCopyTexImage*/glCopyTexSubImage*, depth textures and their compare state: errors,
queries and round trips against glReadPixels."""

import numpy as np
import pytest

import shadelab.gl as G


def _scene():
    G.glClearColor(0.0, 0.0, 0.0, 0.0)
    G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
    G.glEnable(G.GL_DEPTH_TEST)
    G.glBegin(G.GL_TRIANGLES)
    for c, v in (((1, 0, 0), (-1, -1, -0.5)), ((0, 1, 0), (1, -1, 0.5)), ((0, 0, 1), (0, 1, 0))):
        G.glColor3f(*c)
        G.glVertex3f(*v)
    G.glEnd()


def test_copy_colour_is_what_read_pixels_reads():
    with G.Context(16, 12):
        _scene()
        want = np.asarray(G.glReadPixels(2, 1, 8, 8, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
        want = want.reshape(8, 8, 4)
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glCopyTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGBA, 2, 1, 8, 8, 0)
        assert G.glGetError() == G.GL_NO_ERROR
        assert G.glGetTexLevelParameteriv(G.GL_TEXTURE_2D, 0, G.GL_TEXTURE_WIDTH) == 8
        tex = G.current_context().bound_texture(G.GL_TEXTURE_2D)
        got = np.rint(tex.levels[0] * 255).astype(np.uint8)
        assert np.array_equal(got, want)
        # a sub-rectangle copied again, shifted: texels (1..4, 2..4) <- window (0.., 0..)
        G.glCopyTexSubImage2D(G.GL_TEXTURE_2D, 0, 1, 2, 0, 0, 4, 3)
        sub = np.asarray(G.glReadPixels(0, 0, 4, 3, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
        got = np.rint(tex.levels[0] * 255).astype(np.uint8)
        assert np.array_equal(got[2:5, 1:5], sub.reshape(3, 4, 4))
        assert np.array_equal(got[:2], want[:2])


def test_copy_depth_is_the_depth_buffer_in_24_bits():
    with G.Context(16, 12):
        _scene()
        d = np.asarray(G.glReadPixels(0, 0, 16, 12, G.GL_DEPTH_COMPONENT, G.GL_FLOAT))
        d = d.reshape(12, 16).astype(np.float64)
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glCopyTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_DEPTH_COMPONENT24, 0, 0, 16, 12, 0)
        assert G.glGetError() == G.GL_NO_ERROR
        assert (G.glGetTexLevelParameteriv(G.GL_TEXTURE_2D, 0, G.GL_TEXTURE_INTERNAL_FORMAT)
                == G.GL_DEPTH_COMPONENT)
        tex = G.current_context().bound_texture(G.GL_TEXTURE_2D)
        m = 2.0 ** 24 - 1
        assert np.array_equal(tex.levels[0][..., 0], (np.rint(d * m) / m).astype(np.float32))
        assert np.array_equal(tex.levels[0][..., 0], tex.levels[0][..., 3])


@pytest.mark.parametrize("call,err", [
    (lambda: G.glCopyTexImage2D(G.GL_TEXTURE_1D, 0, G.GL_RGB, 0, 0, 4, 4, 0), G.GL_INVALID_ENUM),
    (lambda: G.glCopyTexImage2D(G.GL_TEXTURE_2D, -1, G.GL_RGB, 0, 0, 4, 4, 0),
     G.GL_INVALID_VALUE),
    (lambda: G.glCopyTexImage2D(G.GL_TEXTURE_2D, 0, 3, 0, 0, 4, 4, 0), G.GL_INVALID_VALUE),
    (lambda: G.glCopyTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGB, 0, 0, -1, 4, 0),
     G.GL_INVALID_VALUE),
    (lambda: G.glCopyTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGB, 0, 0, 4, 4, 2), G.GL_INVALID_VALUE),
    (lambda: G.glCopyTexSubImage2D(G.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 4, 4), G.GL_INVALID_OPERATION),
    (lambda: G.glCopyTexImage1D(G.GL_TEXTURE_2D, 0, G.GL_RGB, 0, 0, 4, 0), G.GL_INVALID_ENUM),
    (lambda: G.glCopyTexSubImage1D(G.GL_TEXTURE_1D, 0, 0, 0, 0, 4), G.GL_INVALID_OPERATION),
    (lambda: G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_DEPTH_COMPONENT, 2, 2, 0, G.GL_RGBA,
                            G.GL_UNSIGNED_BYTE, None), G.GL_INVALID_OPERATION),
    (lambda: G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGBA, 2, 2, 0, G.GL_DEPTH_COMPONENT,
                            G.GL_FLOAT, None), G.GL_INVALID_OPERATION),
    (lambda: G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_MODE, G.GL_LEQUAL),
     G.GL_INVALID_ENUM),
    (lambda: G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_FUNC, G.GL_NONE),
     G.GL_INVALID_ENUM),
    (lambda: G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_DEPTH_TEXTURE_MODE, G.GL_RGB),
     G.GL_INVALID_ENUM),
])
def test_misuse_sets_the_error_and_changes_nothing(call, err):
    with G.Context(8, 8):
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        call()
        assert G.glGetError() == err
        assert G.glGetTexLevelParameteriv(G.GL_TEXTURE_2D, 0, G.GL_TEXTURE_WIDTH) == 0
        assert G.glGetTexParameteriv(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_MODE) == G.GL_NONE
        assert G.glGetTexParameteriv(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_FUNC) == G.GL_LEQUAL
        assert G.glGetTexParameteriv(G.GL_TEXTURE_2D, G.GL_DEPTH_TEXTURE_MODE) == G.GL_LUMINANCE


def test_copy_sub_image_outside_the_level_is_invalid_value():
    with G.Context(8, 8):
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glCopyTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGB, 0, 0, 4, 4, 0)
        G.glCopyTexSubImage2D(G.GL_TEXTURE_2D, 0, 2, 2, 0, 0, 3, 3)
        assert G.glGetError() == G.GL_INVALID_VALUE


def test_copy_depth_without_a_depth_buffer_is_invalid_operation():
    with G.Context(8, 8, depth_bits=0):
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glCopyTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0)
        assert G.glGetError() == G.GL_INVALID_OPERATION
        assert G.glGetTexLevelParameteriv(G.GL_TEXTURE_2D, 0, G.GL_TEXTURE_WIDTH) == 0


def test_compare_state_queries():
    with G.Context(8, 8):
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_MODE, G.GL_COMPARE_R_TO_TEXTURE)
        G.glTexParameteri(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_FUNC, G.GL_GREATER)
        G.glTexParameterf(G.GL_TEXTURE_2D, G.GL_DEPTH_TEXTURE_MODE, G.GL_INTENSITY)
        assert G.glGetError() == G.GL_NO_ERROR
        assert (G.glGetTexParameteriv(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_MODE)
                == G.GL_COMPARE_R_TO_TEXTURE)
        assert G.glGetTexParameterfv(G.GL_TEXTURE_2D, G.GL_TEXTURE_COMPARE_FUNC) == G.GL_GREATER
        assert G.glGetTexParameteriv(G.GL_TEXTURE_2D, G.GL_DEPTH_TEXTURE_MODE) == G.GL_INTENSITY


def test_depth_image_from_client_memory():
    with G.Context(8, 8):
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        d = np.array([[0, 65535], [32768, 16384]], np.uint16)
        G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_DEPTH_COMPONENT16, 2, 2, 0,
                       G.GL_DEPTH_COMPONENT, G.GL_UNSIGNED_SHORT, d)
        assert G.glGetError() == G.GL_NO_ERROR
        tex = G.current_context().bound_texture(G.GL_TEXTURE_2D)
        assert np.allclose(tex.levels[0][..., 0], d / 65535.0, atol=1e-7)
        assert tex.levels[0].dtype == np.float32 and not tex.eight_bit
