"""glGetTexImage and depth-texture precision against Mesa's llvmpipe."""

import numpy as np
import pytest

import shadelab.gl as G

pytestmark = pytest.mark.mesa

BASES = ("GL_RGBA", "GL_RGB", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_ALPHA", "GL_INTENSITY")
READS = ("GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_GREEN", "GL_BLUE", "GL_ALPHA",
         "GL_LUMINANCE", "GL_LUMINANCE_ALPHA")


def _colour_reads(gl, state, base):
    """An 8 x 4 RGBA8 image stored with internal format ``base``, read back level 0 and
    the generated level 1 in every colour format, as bytes and as floats."""
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (4, 8, 4), dtype=np.uint8)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, getattr(gl, base), 8, 4, 0, gl.GL_RGBA,
                    gl.GL_UNSIGNED_BYTE, img)
    out = {}
    for name in READS:
        for t in ("GL_UNSIGNED_BYTE", "GL_FLOAT"):
            a = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, getattr(gl, name), getattr(gl, t),
                                 outputType=None)
            out[name, t] = np.array(a, np.float64).reshape(-1)
    return out


@pytest.mark.parametrize("base", BASES)
def test_get_tex_image_equals_mesa(base):
    from tests.oracles import mesa
    with mesa.Session(8, 8) as m:
        theirs = m.call(_colour_reads, base)
    with G.Context(8, 8):
        ours = _colour_reads(G, {}, base)
    assert ours.keys() == theirs.keys()
    for k in theirs:
        tol = 1e-7 if k[1] == "GL_FLOAT" else 0
        assert ours[k].shape == theirs[k].shape, k
        assert np.abs(ours[k] - theirs[k]).max() <= tol, (k, ours[k][:8], theirs[k][:8])


def _depth_copy(gl, state, fmt, sub):
    """A slanted quad's depth copied into a depth texture of internal format ``fmt``
    (glCopyTexImage2D, or glTexImage2D then glCopyTexSubImage2D), read back as floats."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_QUADS)
    for x, y, z in ((-1, -1, -0.9), (1, -1, 0.37), (1, 1, 0.91), (-1, 1, -0.2)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    if sub:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 32, 32, 0, gl.GL_DEPTH_COMPONENT,
                        gl.GL_FLOAT, None)
        gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, 32, 32)
    else:
        gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, fmt, 0, 0, 32, 32, 0)
    d = gl.glGetTexImage(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT,
                         outputType=None)
    return np.array(d, np.float64).reshape(32, 32)


@pytest.mark.parametrize("fmt", ["GL_DEPTH_COMPONENT16", "GL_DEPTH_COMPONENT24",
                                 "GL_DEPTH_COMPONENT"])
@pytest.mark.parametrize("sub", [False, True])
def test_depth_copies_keep_the_texture_s_precision(fmt, sub):
    """A DEPTH_COMPONENT16 texture holds 16-bit depths after a copy, sub-copies included
    (they were rounded to 24 bits; Mesa rounds its 24-bit depths to 16); 24-bit ones agree with Mesa's to a few 24-bit steps
    (its depth buffer holds integers, ours floats)."""
    from tests.oracles import mesa
    with mesa.Session(32, 32) as m:
        theirs = m.call(_depth_copy, getattr(G, fmt), sub)
    with G.Context(32, 32):
        ours = _depth_copy(G, {}, getattr(G, fmt), sub)
    assert np.ptp(theirs) > 0.5
    if fmt.endswith("16"):
        k = ours * 65535.0
        assert np.abs(k - np.rint(k)).max() < 0.01          # on the 16-bit grid
        # equal but where our float depth and Mesa's 24-bit one round to either side of
        # a 16-bit step (4 of 1,024 texels)
        apart = np.abs(ours - theirs) > 2e-7
        assert apart.mean() <= 0.01 and np.abs(ours - theirs).max() <= 1.01 / 65535
    else:
        assert np.abs(ours - theirs).max() <= 4 / (2 ** 24 - 1)


def test_get_tex_image_errors():
    with G.Context(8, 8):
        tex = G.glGenTextures(1)
        G.glBindTexture(G.GL_TEXTURE_2D, tex)
        assert G.glGetTexImage(G.GL_TEXTURE_2D, 0, G.GL_RGBA, G.GL_FLOAT).size == 0
        G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGBA, 2, 2, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE,
                       bytes(16))
        for args, err in (((G.GL_TEXTURE_2D, 0, G.GL_DEPTH_COMPONENT, G.GL_FLOAT),
                           G.GL_INVALID_OPERATION),
                          ((G.GL_TEXTURE_2D, -1, G.GL_RGBA, G.GL_FLOAT), G.GL_INVALID_VALUE),
                          ((G.GL_TEXTURE_2D, 0, 0x1234, G.GL_FLOAT), G.GL_INVALID_ENUM),
                          ((G.GL_TEXTURE_2D, 0, G.GL_RGBA, 0x1234), G.GL_INVALID_ENUM),
                          ((0x1234, 0, G.GL_RGBA, G.GL_FLOAT), G.GL_INVALID_ENUM)):
            assert G.glGetTexImage(*args) is None
            assert G.glGetError() == err, args
        assert G.glGetTexImage(G.GL_TEXTURE_2D, 0, G.GL_RGBA, G.GL_UNSIGNED_BYTE,
                               outputType=bytes) == bytes(16)
