"""``fragment.resolve_untextured`` (compiled without the texture stage) draws what
``fragment.resolve`` draws for every draw that enables no texture unit."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.raster import fragment as F


def _frame(shade, fog, secondary):
    with G.Context(96, 72) as ctx:
        G.glClearColor(0.1, 0.2, 0.3, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
        G.glEnable(G.GL_DEPTH_TEST)
        G.glEnable(G.GL_LIGHTING)
        G.glEnable(G.GL_LIGHT0)
        G.glShadeModel(shade)
        if secondary:
            G.glLightModeli(G.GL_LIGHT_MODEL_COLOR_CONTROL, G.GL_SEPARATE_SPECULAR_COLOR)
        G.glMaterialfv(G.GL_FRONT, G.GL_SPECULAR, [0.9, 0.9, 0.9, 1.0])
        G.glMaterialf(G.GL_FRONT, G.GL_SHININESS, 30.0)
        if fog:
            G.glEnable(G.GL_FOG)
            G.glFogi(G.GL_FOG_MODE, G.GL_EXP)
            G.glFogf(G.GL_FOG_DENSITY, 0.2)
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluPerspective(40.0, 96 / 72, 1.0, 20.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glTranslatef(0.0, 0.0, -5.0)
        G.glutSolidTeapot(1.0)
        G.glDisable(G.GL_LIGHTING)
        G.glBegin(G.GL_TRIANGLES)                 # unlit vertex colours beside it
        for c, v in (((1, 0, 0), (-2, -1, 0)), ((0, 1, 0), (-1, -1, 0)), ((0, 0, 1), (-1.5, 0, 0))):
            G.glColor3f(*c)
            G.glVertex3f(*v)
        G.glEnd()
        return ctx.color.copy(), ctx.vis.depth.copy()


@pytest.mark.parametrize("shade", ["GL_SMOOTH", "GL_FLAT"])
@pytest.mark.parametrize("fog, secondary", [(False, False), (True, False), (False, True)])
def test_untextured_resolve_draws_what_resolve_draws(monkeypatch, shade, fog, secondary):
    shade = getattr(G, shade)
    calls = []
    real = F.resolve_untextured

    def counted(*a, **k):
        calls.append(1)
        return real(*a, **k)
    monkeypatch.setattr(F, "resolve_untextured", counted)
    untextured = _frame(shade, fog, secondary)
    assert calls, "an untextured draw went through resolve_untextured"
    monkeypatch.setattr(F, "resolve_untextured", F.resolve)    # the texturing kernel
    general = _frame(shade, fog, secondary)
    assert (untextured[0] != np.float32(0.1)).any()
    for a, b in zip(untextured, general):
        assert np.array_equal(a, b)
