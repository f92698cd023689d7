"""Texture state in shadelab.gl: errors and queries against Mesa, and what is refused."""

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa


def texture_errors(gl):
    """Invalid (and valid) texture calls, each followed by glGetError; then queries."""
    out = []

    def check():
        out.append(int(gl.glGetError()))
    img = np.arange(4 * 4 * 3, dtype=np.uint8)
    t1, t2 = (int(x) for x in gl.glGenTextures(2))
    out.append(int(gl.glIsTexture(t1)))                       # named, not yet a texture
    calls = [
        lambda: gl.glBindTexture(gl.GL_TEXTURE_2D, t1),
        lambda: gl.glBindTexture(gl.GL_TEXTURE_1D, t1),        # created as 2D
        lambda: gl.glBindTexture(0x1234, t2),
        lambda: gl.glTexImage2D(0x1234, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                                img),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, -1, gl.GL_RGB, 4, 4, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, -4, 4, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 2, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, 0x1234,
                                gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 1, 0, 0, 1, 1, gl.GL_RGB,
                                   gl.GL_UNSIGNED_BYTE, img),                 # no level 1
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 3, 5, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, np.zeros(64, np.uint8)),  # NPOT: fine
        lambda: gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 4, 4, 0, gl.GL_RGB,
                                gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 3, 3, 2, 2, gl.GL_RGB,
                                   gl.GL_UNSIGNED_BYTE, img),                 # out of range
        lambda: gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 1, 1, 2, 2, gl.GL_RGB,
                                   gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_LINEAR),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER,
                                   gl.GL_LINEAR_MIPMAP_LINEAR),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_REPEAT),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BASE_LEVEL, -1),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, 0x1234, 0),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T,
                                   gl.GL_MIRRORED_REPEAT),
        lambda: gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST),
        lambda: gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR,
                                    (0.25, 0.5, 0.75, 1.0)),
        lambda: gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LOD, 3.5),
        lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_LINEAR),
        lambda: gl.glTexEnvi(0x1234, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL),
        lambda: gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL),
        lambda: gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.5, 0.25, 1.0, 1.0)),
        lambda: gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 3),
        lambda: gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2),
    ]
    for call in calls:
        call()
        check()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glBindTexture(gl.GL_TEXTURE_2D, t2)
    gl.glEnd()
    check()
    out.append(int(gl.glIsTexture(t1)))
    out.append(int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)) == t1)
    for pname in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_MIN_FILTER,
                  gl.GL_TEXTURE_MAG_FILTER, gl.GL_TEXTURE_BASE_LEVEL):
        out.append(int(gl.glGetTexParameteriv(gl.GL_TEXTURE_2D, pname)))
    out.append(float(gl.glGetTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LOD)))
    out.append([float(x) for x in gl.glGetTexParameterfv(gl.GL_TEXTURE_2D,
                                                         gl.GL_TEXTURE_BORDER_COLOR)])
    out.append(int(gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE)))
    out.append([float(x) for x in gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR)])
    out.append(int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 0, gl.GL_TEXTURE_WIDTH)))
    out.append(int(gl.glGetTexLevelParameteriv(gl.GL_TEXTURE_2D, 1, gl.GL_TEXTURE_WIDTH)))
    out.append(int(gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)))
    gl.glDeleteTextures([t1])
    out.append(int(gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D)))
    out.append(int(gl.glIsTexture(t1)))
    check()
    return out


@pytest.mark.mesa
def test_texture_errors_and_queries_match_mesa():
    with G.Context(16, 16):
        ours = texture_errors(G)
    theirs = mesa.call(texture_errors)
    assert ours == theirs


def test_gen_textures_returns_pyopengl_shapes():
    with G.Context(4, 4):
        one = G.glGenTextures(1)
        three = G.glGenTextures(3)
        assert np.ndim(one) == 0 and np.shape(three) == (3,)
        assert len({int(one), *map(int, three)}) == 4
        assert G.glGetError() == G.GL_NO_ERROR


def test_unsupported_texture_features_name_themselves():
    with G.Context(4, 4):
        with pytest.raises(NotImplementedError, match="glBindTexture"):
            G.glBindTexture(G.GL_TEXTURE_3D, 1)
        with pytest.raises(NotImplementedError, match="gluBuild2DMipmaps.*GL_UNSIGNED_BYTE"):
            G.gluBuild2DMipmaps(G.GL_TEXTURE_2D, G.GL_RGB, 3, 4, G.GL_RGB, G.GL_FLOAT,
                                np.zeros(36, np.float32))


def test_incomplete_texture_draws_as_if_untextured():
    """The default minification filter needs mipmaps: one level alone leaves colours as they
    were (GL 2.1 section 3.8.10)."""
    with G.Context(8, 8):
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGB, 2, 2, 0, G.GL_RGB, G.GL_UNSIGNED_BYTE,
                       np.zeros(16, np.uint8))        # rows padded to 4 bytes
        G.glEnable(G.GL_TEXTURE_2D)
        G.glColor3f(0.2, 0.6, 1.0)
        G.glBegin(G.GL_QUADS)
        for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
            G.glTexCoord2f(x, y)
            G.glVertex2f(x, y)
        G.glEnd()
        img = np.asarray(G.glReadPixels(0, 0, 8, 8, G.GL_RGB, G.GL_UNSIGNED_BYTE)).reshape(8, 8, 3)
    assert np.all(img == (51, 153, 255))


def test_glu_build_1d_mipmaps_levels():
    """gluBuild1DMipmaps: every level down to 1 texel, means of neighbours rounded as
    libGLU's 16-bit filter gives them (its texels exactly: tests/gl/test_gluimage.py);
    a width of 3 becomes libGLU's nearest power of two, 4."""
    with G.Context(8, 8) as ctx:
        img = np.array([[10, 0, 255], [13, 1, 254], [100, 50, 0], [0, 51, 3]], np.uint8)
        name = G.glGenTextures(1)
        G.glBindTexture(G.GL_TEXTURE_1D, name)
        G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 1)
        assert G.gluBuild1DMipmaps(G.GL_TEXTURE_1D, G.GL_RGB, 4, G.GL_RGB,
                                   G.GL_UNSIGNED_BYTE, img) == 0
        tex = ctx.textures[name]
        got = [np.rint(lev[0, :, :3] * 255).astype(int).tolist() for lev in tex.levels]
        assert got == [img.tolist(), [[11, 0, 254], [50, 50, 1]], [[31, 25, 128]]]
        assert G.glGetError() == G.GL_NO_ERROR
        G.gluBuild1DMipmaps(G.GL_TEXTURE_1D, G.GL_RGB, 3, G.GL_RGB, G.GL_UNSIGNED_BYTE, img)
        assert [lev.shape[1] for lev in tex.levels] == [4, 2, 1]
        G.gluBuild1DMipmaps(G.GL_TEXTURE_2D, G.GL_RGB, 4, G.GL_RGB, G.GL_UNSIGNED_BYTE, img)
        assert G.glGetError() == G.GL_INVALID_ENUM
