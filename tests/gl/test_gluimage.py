"""gluScaleImage and gluBuild1D/2DMipmaps of sizes that are not powers of two, against
libGLU (through Mesa: the same program on both): scaled bytes identical, every mipmap
level's texels identical."""

from __future__ import annotations

import ctypes

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl.api.gluimage import nearest_power
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


def _dtype(gl, t):
    return {gl.GL_UNSIGNED_BYTE: np.uint8, gl.GL_UNSIGNED_SHORT: np.uint16,
            gl.GL_FLOAT: np.float32}[t]


def scaled(gl, w, h, wo, ho, fmt, nc, tin, tout, align):
    """gluScaleImage of a random image; (status, output bytes)."""
    rng = np.random.default_rng(w * 1000 + h)
    dt = _dtype(gl, tin)
    data = (rng.random((h, w, nc)).astype(np.float32) if dt == np.float32 else
            rng.integers(0, np.iinfo(dt).max + 1, (h, w, nc)).astype(dt))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, align)
    out = np.zeros(ho * (wo * nc * np.dtype(_dtype(gl, tout)).itemsize + align), np.uint8)
    if isinstance(gl, type(G)):
        r = gl.gluScaleImage(fmt, w, h, tin, data, wo, ho, tout, out)
    else:                                   # PyOpenGL's raw call: pointers
        r = gl.gluScaleImage(fmt, w, h, tin, data.ctypes.data_as(ctypes.c_void_p), wo, ho,
                             tout, out.ctypes.data_as(ctypes.c_void_p))
    return int(r), out.tobytes()


SIZES = [(7, 5, 4, 3), (5, 7, 8, 8), (10, 10, 5, 5), (13, 9, 4, 16), (3, 3, 7, 2),
         (100, 60, 128, 64), (17, 1, 8, 1)]


@pytest.mark.parametrize("tin, tout", [("GL_UNSIGNED_BYTE", "GL_UNSIGNED_BYTE"),
                                       ("GL_UNSIGNED_BYTE", "GL_FLOAT"),
                                       ("GL_FLOAT", "GL_UNSIGNED_BYTE"),
                                       ("GL_UNSIGNED_SHORT", "GL_UNSIGNED_SHORT")])
@pytest.mark.parametrize("fmt, nc", [("GL_RGB", 3), ("GL_LUMINANCE_ALPHA", 2)])
def test_scale_image_bytes_are_libglu_s(tin, tout, fmt, nc):
    for size in SIZES:
        args = (*size, getattr(G, fmt), nc, getattr(G, tin), getattr(G, tout),
                4 if size[0] == 13 else 1)
        theirs = mesa.call(scaled, *args)
        with G.Context(4, 4):
            ours = scaled(G, *args)
            assert G.glGetError() == G.GL_NO_ERROR
        assert ours == theirs, f"{size}: differs from libGLU"


def test_scale_image_errors_and_empty_sizes():
    with G.Context(4, 4):
        out = np.zeros(12, np.uint8)
        img = np.zeros(12, np.uint8)
        G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 1)
        G.glPixelStorei(G.GL_PACK_ALIGNMENT, 1)
        assert G.gluScaleImage(G.GL_RGB, -1, 2, G.GL_UNSIGNED_BYTE, img, 2, 2,
                               G.GL_UNSIGNED_BYTE, out) == G.GLU_INVALID_VALUE
        assert G.gluScaleImage(G.GL_RGB, 0, 2, G.GL_UNSIGNED_BYTE, img, 2, 2,
                               G.GL_UNSIGNED_BYTE, out) == 0
        assert G.gluScaleImage(0x1234, 2, 2, G.GL_UNSIGNED_BYTE, img, 2, 2,
                               G.GL_UNSIGNED_BYTE, out) == G.GLU_INVALID_ENUM
        with pytest.raises(ValueError, match="need 12 bytes"):
            G.gluScaleImage(G.GL_RGB, 2, 2, G.GL_UNSIGNED_BYTE, img, 2, 2,
                            G.GL_UNSIGNED_BYTE, np.zeros(5, np.uint8))
        with pytest.raises(TypeError, match="read-only"):
            G.gluScaleImage(G.GL_RGB, 2, 2, G.GL_UNSIGNED_BYTE, img, 2, 2,
                            G.GL_UNSIGNED_BYTE, b"\0" * 12)
        with pytest.raises(NotImplementedError, match="GL_UNSIGNED_BYTE"):
            G.gluScaleImage(G.GL_RGB, 2, 2, G.GL_SHORT, img, 2, 2, G.GL_UNSIGNED_BYTE, out)


def test_nearest_power_is_libglu_s():
    assert [nearest_power(n) for n in (1, 2, 3, 4, 5, 6, 7, 8, 12, 100, 191, 192)] == \
        [1, 2, 4, 4, 4, 8, 8, 8, 16, 128, 128, 256]


def mipmap_levels(gl, w, h, dims, fmt, nc):
    """gluBuild{1,2}DMipmaps of a random w x h image, each level then drawn texel for
    pixel (GL_NEAREST, BASE_LEVEL = MAX_LEVEL = k) side by side along the bottom."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    W, H = 256, 72
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, W, 0, H, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    rng = np.random.default_rng(w + 7 * h)
    img = rng.integers(0, 256, (h, w, nc)).astype(np.uint8)
    target = gl.GL_TEXTURE_2D if dims == 2 else gl.GL_TEXTURE_1D
    gl.glBindTexture(target, gl.glGenTextures(1))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    if dims == 2:
        gl.gluBuild2DMipmaps(target, gl.GL_RGBA, w, h, fmt, gl.GL_UNSIGNED_BYTE, img)
    else:
        gl.gluBuild1DMipmaps(target, gl.GL_RGBA, w, fmt, gl.GL_UNSIGNED_BYTE, img)
    pw = 1
    while pw * 2 <= w * 1.5:
        pw *= 2
    ph = 1
    while dims == 2 and ph * 2 <= h * 1.5:
        ph *= 2
    gl.glTexParameteri(target, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(target, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST_MIPMAP_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(target)
    x, k, lw, lh = 0, 0, pw, ph
    while True:
        gl.glTexParameteri(target, gl.GL_TEXTURE_BASE_LEVEL, k)
        gl.glTexParameteri(target, gl.GL_TEXTURE_MAX_LEVEL, k)
        gl.glBegin(gl.GL_QUADS)
        for s, t, px, py in ((0, 0, x, 0), (1, 0, x + lw, 0), (1, 1, x + lw, lh),
                             (0, 1, x, lh)):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(px, py if dims == 2 else py * 8)
        gl.glEnd()
        if lw == 1 and lh == 1:
            break
        x, k, lw, lh = x + lw, k + 1, max(1, lw // 2), max(1, lh // 2)


@pytest.mark.parametrize("w, h, dims, fmt, nc", [
    (100, 60, 2, "GL_RGB", 3), (24, 40, 2, "GL_RGBA", 4), (90, 33, 2, "GL_LUMINANCE", 1),
    (65, 31, 2, "GL_RGB", 3), (50, 1, 1, "GL_RGB", 3), (100, 1, 1, "GL_LUMINANCE_ALPHA", 2),
    (64, 32, 2, "GL_RGB", 3), (128, 1, 1, "GL_RGB", 3)])       # and powers of two
def test_mipmap_levels_are_libglu_s_texels(w, h, dims, fmt, nc):
    args = (w, h, dims, getattr(G, fmt), nc)
    theirs = mesa.render(mipmap_levels, 256, 72, args=args)
    with G.Context(256, 72):
        mipmap_levels(G, *args)
        assert G.glGetError() == G.GL_NO_ERROR
        ours = np.asarray(G.glReadPixels(0, 0, 256, 72, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
    ours = ours.reshape(72, 256, 4)
    assert theirs[..., :3].any()
    same = (ours == theirs).all(-1)
    assert same.all(), f"{(~same).sum()} of {same.size} pixels differ from libGLU's texels"
