"""NaN and overflowing numbers inside lighting (a NaN or infinite normal, eye-space
positions near 1e30 from a ``glScalef(1e30)``-size modelview) never put NaN or
infinity into the colour buffer, and the picture is Mesa's (llvmpipe stores a NaN
colour as 0)."""

from __future__ import annotations

import math

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

nan, inf = math.nan, math.inf
W = H = 24
CASES = ("nan normal", "nan normal one vertex", "inf normal", "huge modelview",
         "huge modelview local viewer", "huge modelview spot", "huge modelview light ambient",
         "huge modelview attenuated light ambient")


def nan_lighting(gl, which, shade):
    """A lit triangle pair with a hostile normal or a 1e30-scale modelview."""
    gl.glClearColor(0.25, 0.5, 0.75, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glShadeModel(shade)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 20.0)
    s, normals = 1.0, [(0.2, 0.1, 1.0)] * 3
    if which.startswith("huge"):
        s = 1e30
        gl.glEnable(gl.GL_NORMALIZE)
        if which.endswith("light ambient"):
            gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.3, 0.2, 0.1, 1.0))
        if which.startswith("huge modelview attenuated"):
            gl.glLightf(gl.GL_LIGHT0, gl.GL_LINEAR_ATTENUATION, 0.5)
        if which.endswith("local viewer"):
            gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    elif which == "nan normal":
        normals = [(nan, 0.0, 1.0)] * 3
    elif which == "nan normal one vertex":
        normals = [(0.2, 0.1, 1.0), (0.0, nan, 1.0), (0.2, 0.1, 1.0)]
    else:
        normals = [(inf, 0.0, 1.0)] * 3
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-s, s, -s, s, -s, s)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glScalef(s, s, s)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.2, 1.0, 1.0))
    if which.endswith("spot"):
        gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 60.0)
        gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPOT_DIRECTION, (0.0, 0.0, -1.0))
    gl.glBegin(gl.GL_TRIANGLES)
    for n, (x, y) in zip(normals, ((-0.9, -0.9), (0.9, -0.9), (0.0, 0.9))):
        gl.glNormal3f(*n)
        gl.glVertex3f(x, y, 0.0)
    gl.glNormal3f(0.0, 0.3, 1.0)                   # a sane triangle beside it
    for x, y in ((-0.9, 0.95), (-0.2, 0.95), (-0.9, 0.2)):
        gl.glVertex3f(x, y, 0.1)
    gl.glEnd()


def _ours(which, shade):
    with G.Context(W, H) as ctx:
        nan_lighting(G, which, shade)
        G.glFinish()
        rgba8 = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
        rgbaf = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_FLOAT))
        color = ctx.color.copy()
    return rgba8.reshape(H, W, 4), rgbaf, color


@pytest.mark.parametrize("shade", [G.GL_SMOOTH, G.GL_FLAT, G.GL_PHONG_WIN])
@pytest.mark.parametrize("which", CASES)
def test_colour_buffer_stays_finite(which, shade):
    _, rgbaf, color = _ours(which, shade)
    assert np.isfinite(rgbaf).all() and rgbaf.min() >= 0.0 and rgbaf.max() <= 1.0
    bad = int((~np.isfinite(color)).sum())
    assert bad == 0, f"{bad} non-finite components in the colour buffer"


# Not compared with Mesa: an attenuated light at d = inf, where Mesa's 1 / (kc + kl d)
# is NaN and its colour clamp makes the whole colour white; here f_att is its limit, 0.
MESA_CASES = tuple(c for c in CASES if c != "huge modelview attenuated light ambient")


@pytest.mark.mesa
@pytest.mark.parametrize("shade", [G.GL_SMOOTH, G.GL_FLAT])
@pytest.mark.parametrize("which", MESA_CASES)
def test_agrees_with_mesa(which, shade):
    ours = _ours(which, shade)[0].astype(int)
    theirs = mesa.render(nan_lighting, W, H, args=(which, shade)).astype(int)
    d = np.abs(ours - theirs).max(axis=2)
    exact, within1 = (d == 0).mean(), (d <= 1).mean()
    assert within1 == 1.0, (f"{which}: identical {exact:.3f}, within 1/255 {within1:.3f}, "
                            f"max difference {d.max()}")


@pytest.mark.parametrize("kw, kept", [
    ({}, 1.0),                                           # kc = 1, kl = kq = 0: f_att = 1
    ({"attenuation": (2.0, 0.0, 0.0)}, 0.5),             # 1 / kc
    ({"attenuation": (1.0, 0.5, 0.0)}, 0.0),             # kl d -> inf
    ({"attenuation": (1.0, 0.0, 0.1)}, 0.0),             # kq d^2 -> inf
    ({"cutoff": 60.0}, 0.0),                             # cos(phi) = 0 is outside the cone
    ({"cutoff": 89.0}, 0.0),
])
def test_far_lights_keep_what_mesa_keeps_at_an_overflowing_distance(kw, kept):
    from shadelab.lighting import packing as pk
    from shadelab.raster.pipeline import far_lights
    kind = pk.SPOT if "cutoff" in kw else pk.POINT
    row = pk.light_row(kind, (1e30, 0, 0), (0.3, 0.2, 0.1), (1, 1, 1), (1, 1, 1), **kw)
    far = far_lights(row[None])[0]
    assert far[pk.KIND] == pk.DIRECTIONAL and far[pk.COS_CUT] == pk.NO_CONE
    np.testing.assert_allclose(far[pk.AMB:pk.AMB + 3], np.multiply((0.3, 0.2, 0.1), kept))
    assert not far[pk.DIF:pk.DIF + 3].any() and not far[pk.SPE:pk.SPE + 3].any()
