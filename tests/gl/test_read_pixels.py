"""glReadPixels in every common format and type, against PyOpenGL over Mesa."""

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

pytestmark = pytest.mark.mesa

FORMATS = ["GL_RGBA", "GL_RGB", "GL_BGRA", "GL_BGR", "GL_RED", "GL_GREEN", "GL_BLUE",
           "GL_ALPHA", "GL_LUMINANCE", "GL_LUMINANCE_ALPHA", "GL_DEPTH_COMPONENT"]
TYPES = ["GL_UNSIGNED_BYTE", "GL_FLOAT"]
W, H = 24, 16
# the fraction of values that must be equal: the interpolated alpha of the triangle rounds
# differently from llvmpipe's on a few percent of its pixels (one level), colours on fewer
SAME = {f: 0.99 for f in FORMATS}
SAME.update(GL_ALPHA=0.98, GL_RGBA=0.98, GL_BGRA=0.98, GL_LUMINANCE_ALPHA=0.97)


def scene(gl):
    gl.glClearColor(0.2, 0.1, 0.05, 0.5)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(1.0, 0.2, 0.1, 0.8)
    gl.glVertex3f(-0.9, -0.9, -0.5)
    gl.glColor4f(0.1, 0.9, 0.3, 0.4)
    gl.glVertex3f(0.9, -0.7, 0.2)
    gl.glColor4f(0.3, 0.4, 1.0, 1.0)
    gl.glVertex3f(0.0, 0.9, 0.6)
    gl.glEnd()


def reads(gl):
    scene(gl)
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    out = {}
    for f in FORMATS:
        for t in TYPES:
            v = gl.glReadPixels(2, 1, W - 5, H - 3, getattr(gl, f), getattr(gl, t))
            out[f, t] = np.asarray(v).copy()
    return out


def test_formats_and_types_match_mesa():
    theirs = mesa.call(reads, width=W, height=H)
    with G.Context(W, H):
        ours = reads(G)
    for key, ref in theirs.items():
        got = ours[key]
        if ref.shape == ():
            # PyOpenGL gives GL_UNSIGNED_BYTE images as bytes; shadelab.gl as an array
            # (and as bytes to programs run by run_program), the same bytes in order
            ref = np.frombuffer(ref.item(), np.uint8).reshape(got.shape)
        assert got.shape == ref.shape and got.dtype == ref.dtype, (key, got.shape, ref.shape)
        if key[0] == "GL_DEPTH_COMPONENT":
            # Mesa's depth is the exact plane value to 2^-24 (0.28771105 at the first pixel);
            # shadelab.gl's interpolated depth is off by 7.4e-6 there and by up to about
            # 3e-5 elsewhere (the rasterizer's depth plane), below an 8-bit level (3.9e-3)
            tol = 1.0 if key[1] == "GL_UNSIGNED_BYTE" else 1e-4
            np.testing.assert_allclose(got.astype(float), ref.astype(float), atol=tol,
                                       err_msg=str(key))
        elif key[1] == "GL_UNSIGNED_BYTE":
            assert np.abs(got.astype(int) - ref.astype(int)).max() <= 1, key
            assert (got == ref).mean() >= SAME[key[0]], (key, (got == ref).mean())
        else:
            np.testing.assert_allclose(got, ref, atol=1.01 / 255, err_msg=str(key))
            same = np.isclose(got, ref, atol=1e-7).mean()
            assert same >= SAME[key[0]], (key, same)
