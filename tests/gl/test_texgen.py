"""glTexGen state, errors and the generated coordinates against closed forms."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl.texgen import TexGen, generate


def test_defaults_and_queries():
    with G.Context(4, 4):
        for c in (G.GL_S, G.GL_T, G.GL_R, G.GL_Q):
            assert G.glGetTexGeniv(c, G.GL_TEXTURE_GEN_MODE) == G.GL_EYE_LINEAR
        assert np.array_equal(G.glGetTexGenfv(G.GL_S, G.GL_OBJECT_PLANE), [1, 0, 0, 0])
        assert np.array_equal(G.glGetTexGenfv(G.GL_T, G.GL_EYE_PLANE), [0, 1, 0, 0])
        assert np.array_equal(G.glGetTexGendv(G.GL_Q, G.GL_OBJECT_PLANE), [0, 0, 0, 0])
        assert not G.glIsEnabled(G.GL_TEXTURE_GEN_S)
        G.glEnable(G.GL_TEXTURE_GEN_R)
        assert G.glIsEnabled(G.GL_TEXTURE_GEN_R)
        assert G.glGetError() == G.GL_NO_ERROR


@pytest.mark.parametrize("call", [
    lambda: G.glTexGeni(G.GL_TEXTURE_2D, G.GL_TEXTURE_GEN_MODE, G.GL_OBJECT_LINEAR),
    lambda: G.glTexGeni(G.GL_S, G.GL_TEXTURE_GEN_MODE, G.GL_LINEAR),
    lambda: G.glTexGeni(G.GL_R, G.GL_TEXTURE_GEN_MODE, G.GL_SPHERE_MAP),
    lambda: G.glTexGeni(G.GL_Q, G.GL_TEXTURE_GEN_MODE, G.GL_SPHERE_MAP),
    lambda: G.glTexGeni(G.GL_Q, G.GL_TEXTURE_GEN_MODE, G.GL_REFLECTION_MAP),
    lambda: G.glTexGeni(G.GL_Q, G.GL_TEXTURE_GEN_MODE, G.GL_NORMAL_MAP),
    lambda: G.glTexGenf(G.GL_S, G.GL_OBJECT_PLANE, 1.0),
    lambda: G.glTexGenfv(G.GL_S, G.GL_TEXTURE_ENV_MODE, (1, 0, 0, 0)),
    lambda: G.glGetTexGenfv(G.GL_S, G.GL_TEXTURE_ENV_MODE),
])
def test_misuse_sets_invalid_enum_and_changes_nothing(call):
    with G.Context(4, 4):
        call()
        assert G.glGetError() == G.GL_INVALID_ENUM
        for c in (G.GL_S, G.GL_T, G.GL_R, G.GL_Q):
            assert G.glGetTexGeniv(c, G.GL_TEXTURE_GEN_MODE) == G.GL_EYE_LINEAR
        assert np.array_equal(G.glGetTexGenfv(G.GL_S, G.GL_OBJECT_PLANE), [1, 0, 0, 0])


def test_inside_begin_end_is_invalid_operation():
    with G.Context(4, 4):
        G.glBegin(G.GL_POINTS)
        G.glTexGeni(G.GL_S, G.GL_TEXTURE_GEN_MODE, G.GL_OBJECT_LINEAR)
        G.glEnd()
        assert G.glGetError() == G.GL_INVALID_OPERATION
        assert G.glGetTexGeniv(G.GL_S, G.GL_TEXTURE_GEN_MODE) == G.GL_EYE_LINEAR


def test_eye_plane_is_stored_through_the_inverse_modelview():
    """p M^-1 (GL 2.1 eq. 2.7): a translation by (1, 2, 3) turns x = 0 into x - 1 = 0."""
    with G.Context(4, 4):
        G.glTranslatef(1.0, 2.0, 3.0)
        G.glScalef(2.0, 1.0, 1.0)
        G.glTexGenfv(G.GL_S, G.GL_EYE_PLANE, (1.0, 0.0, 0.0, 0.0))
        assert np.allclose(G.glGetTexGenfv(G.GL_S, G.GL_EYE_PLANE), [0.5, 0, 0, -0.5])
        G.glTexGenfv(G.GL_T, G.GL_OBJECT_PLANE, (1.0, 2.0, 3.0, 4.0))
        assert np.array_equal(G.glGetTexGeniv(G.GL_T, G.GL_OBJECT_PLANE), [1, 2, 3, 4])


def test_texgen_is_recorded_in_display_lists():
    with G.Context(4, 4):
        G.glNewList(1, G.GL_COMPILE)
        G.glTexGeni(G.GL_S, G.GL_TEXTURE_GEN_MODE, G.GL_SPHERE_MAP)
        G.glEndList()
        assert G.glGetTexGeniv(G.GL_S, G.GL_TEXTURE_GEN_MODE) == G.GL_EYE_LINEAR
        G.glCallList(1)
        assert G.glGetTexGeniv(G.GL_S, G.GL_TEXTURE_GEN_MODE) == G.GL_SPHERE_MAP


def test_generate_closed_forms():
    gen = TexGen()
    gen.mode = [G.GL_OBJECT_LINEAR, G.GL_EYE_LINEAR, G.GL_REFLECTION_MAP, G.GL_EYE_LINEAR]
    gen.object_plane[0] = (1.0, 2.0, 0.0, 0.5)
    gen.eye_plane[1] = (0.0, 0.0, -1.0, 0.0)
    V = np.array([[1.0, 1.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]], np.float32)
    E = np.array([[0.0, 0.0, -4.0, 1.0], [3.0, 0.0, -4.0, 1.0]], np.float32)
    Ne = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]], np.float32)
    T = np.tile(np.float32([9, 9, 9, 1]), (2, 1))
    out = generate(T, [True, True, True, False], gen, V, E, Ne)
    assert np.allclose(out[:, 0], [3.5, 0.5])                # plane . object coordinates
    assert np.allclose(out[:, 1], [4.0, 4.0])                # plane . eye coordinates
    assert np.allclose(out[0, 2], 1.0)                      # u = (0, 0, -1) reflected: +z
    assert np.allclose(out[1, 2], -0.8)                     # u = (0.6, 0, -0.8), n = +y
    assert np.array_equal(out[:, 3], [1, 1])                # q not generated
    # the sphere map of a head-on view: u = -z, n = +z: f = +z, m = 4, (s, t) = (0.5, 0.5)
    gen.mode = [G.GL_SPHERE_MAP, G.GL_SPHERE_MAP, G.GL_NORMAL_MAP, G.GL_EYE_LINEAR]
    out = generate(T, [True, True, True, False], gen, V, E, Ne)
    assert np.allclose(out[0, :3], [0.5, 0.5, 1.0])
    f = np.array([0.6, 0.0, -0.8])                           # n = +y: f = u
    m = 2 * np.sqrt(f[0] ** 2 + f[1] ** 2 + (f[2] + 1) ** 2)
    assert np.allclose(out[1, :3], [f[0] / m + 0.5, f[1] / m + 0.5, 0.0])     # r = n_z
