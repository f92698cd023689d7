"""GL_COMBINE state: defaults (GL 2.1 table 6.22), queries and the errors of misuse."""

import pytest

import shadelab.gl as G

ENV = G.GL_TEXTURE_ENV


def test_defaults():
    with G.Context(4, 4):
        want = {G.GL_COMBINE_RGB: G.GL_MODULATE, G.GL_COMBINE_ALPHA: G.GL_MODULATE,
                G.GL_SOURCE0_RGB: G.GL_TEXTURE, G.GL_SOURCE1_RGB: G.GL_PREVIOUS,
                G.GL_SOURCE2_RGB: G.GL_CONSTANT, G.GL_SOURCE0_ALPHA: G.GL_TEXTURE,
                G.GL_SOURCE1_ALPHA: G.GL_PREVIOUS, G.GL_SOURCE2_ALPHA: G.GL_CONSTANT,
                G.GL_OPERAND0_RGB: G.GL_SRC_COLOR, G.GL_OPERAND1_RGB: G.GL_SRC_COLOR,
                G.GL_OPERAND2_RGB: G.GL_SRC_ALPHA, G.GL_OPERAND0_ALPHA: G.GL_SRC_ALPHA,
                G.GL_OPERAND1_ALPHA: G.GL_SRC_ALPHA, G.GL_OPERAND2_ALPHA: G.GL_SRC_ALPHA}
        for pname, v in want.items():
            assert G.glGetTexEnviv(ENV, pname) == v, hex(pname)
        assert G.glGetTexEnvfv(ENV, G.GL_RGB_SCALE) == 1.0
        assert G.glGetTexEnvfv(ENV, G.GL_ALPHA_SCALE) == 1.0


def test_set_and_query():
    with G.Context(4, 4):
        G.glTexEnvi(ENV, G.GL_TEXTURE_ENV_MODE, G.GL_COMBINE)
        G.glTexEnvi(ENV, G.GL_COMBINE_RGB, G.GL_DOT3_RGBA)
        G.glTexEnvi(ENV, G.GL_SRC1_RGB, G.GL_PRIMARY_COLOR)
        G.glTexEnvi(ENV, G.GL_SOURCE2_ALPHA, G.GL_TEXTURE0)     # unit 0: GL_TEXTURE
        G.glTexEnvi(ENV, G.GL_OPERAND2_RGB, G.GL_ONE_MINUS_SRC_COLOR)
        G.glTexEnvf(ENV, G.GL_ALPHA_SCALE, 4.0)
        assert G.glGetError() == G.GL_NO_ERROR
        assert G.glGetTexEnviv(ENV, G.GL_TEXTURE_ENV_MODE) == G.GL_COMBINE
        assert G.glGetTexEnviv(ENV, G.GL_COMBINE_RGB) == G.GL_DOT3_RGBA
        assert G.glGetTexEnviv(ENV, G.GL_SOURCE1_RGB) == G.GL_PRIMARY_COLOR
        assert G.glGetTexEnviv(ENV, G.GL_SOURCE2_ALPHA) == G.GL_TEXTURE
        assert G.glGetTexEnviv(ENV, G.GL_OPERAND2_RGB) == G.GL_ONE_MINUS_SRC_COLOR
        assert G.glGetTexEnvfv(ENV, G.GL_ALPHA_SCALE) == 4.0


@pytest.mark.parametrize("pname,value,err", [
    (G.GL_COMBINE_RGB, G.GL_DECAL, G.GL_INVALID_ENUM),
    (G.GL_COMBINE_ALPHA, G.GL_DOT3_RGB, G.GL_INVALID_ENUM),
    (G.GL_SOURCE0_RGB, G.GL_SRC_COLOR, G.GL_INVALID_ENUM),
    (G.GL_OPERAND0_RGB, G.GL_TEXTURE, G.GL_INVALID_ENUM),
    (G.GL_OPERAND1_ALPHA, G.GL_SRC_COLOR, G.GL_INVALID_ENUM),
    (G.GL_RGB_SCALE, 3, G.GL_INVALID_VALUE),
    (G.GL_ALPHA_SCALE, 0, G.GL_INVALID_VALUE),
])
def test_misuse(pname, value, err):
    with G.Context(4, 4):
        before = G.glGetTexEnvfv(ENV, pname)
        G.glTexEnvf(ENV, pname, value)
        assert G.glGetError() == err
        assert G.glGetTexEnvfv(ENV, pname) == before
