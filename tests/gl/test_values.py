"""The scalar argument conversions of immediate-mode calls against NumPy's."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab.gl.api.values import finite, finite_scalar, round_f32

EDGES = [3.4028235e38, 3.4028235677973366e38, 3.4028236e38, 1e39, -1e39, math.inf, -math.inf,
         1.4e-45, 7.006e-46, 7e-46, -1e-46, 0.0, -0.0, 1.0 + 2.0 ** -24, 1.0 + 3 * 2.0 ** -24]


def _same(a, b):
    return (a == b and math.copysign(1.0, a) == math.copysign(1.0, b)) or (a != a and b != b)


@settings(max_examples=300)
@given(st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(EDGES))
def test_round_f32_is_numpys_float32_rounding(x):
    with np.errstate(over="ignore"):
        want = float(np.float32(x))
    assert _same(round_f32(x), want), (x, round_f32(x), want)


@settings(max_examples=300)
@given(st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(EDGES))
def test_finite_scalar_is_finite_of_one_value(x):
    assert _same(finite_scalar(x), float(finite([x])[0]))


def test_a_str_of_pixels_is_its_utf8_bytes_as_pyopengl_takes_it():
    """NeHe lesson 43 builds its glyph textures as a str of chr() values: PyOpenGL passes a
    str on as its UTF-8 bytes, and so does shadelab.gl (a longer buffer than asked for)."""
    import shadelab.gl as G
    with G.Context(4, 4):
        t = G.glGenTextures(1)
        G.glBindTexture(G.GL_TEXTURE_2D, t)
        G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 1)
        G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_LUMINANCE, 2, 1, 0, G.GL_LUMINANCE,
                       G.GL_UNSIGNED_BYTE, "A\xff")
        got = np.asarray(G.glGetTexImage(G.GL_TEXTURE_2D, 0, G.GL_LUMINANCE, G.GL_UNSIGNED_BYTE))
        assert got.reshape(-1).tolist() == list("A\xff".encode("utf-8")[:2])


def test_typed_read_pixels():
    import shadelab.gl as G
    with G.Context(4, 4):
        G.glClearColor(0.5, 0.25, 1.0, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
        assert G.glReadPixelsf(0, 0, 1, 1, G.GL_DEPTH_COMPONENT).reshape(-1).tolist() == [1.0]
        assert G.glReadPixelsub(0, 0, 1, 1, G.GL_RGB).reshape(-1).tolist() == [128, 64, 255]
        with pytest.raises(NotImplementedError, match="type 0x1404"):
            G.glReadPixelsi(0, 0, 1, 1, G.GL_RGB)
