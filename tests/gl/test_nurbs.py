"""GLU NURBS surfaces: the Bézier decomposition against de Boor's algorithm, libGLU's
sampling of glut_molehill.py's red hill, properties and errors."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl.api.evaluators import horner_curve
from shadelab.gl.api.nurbs import _steps, bezier_segments


def de_boor(knots, P, order, u):
    """The B-spline curve of ``P`` (n, k) at u, by de Boor's algorithm (float64)."""
    n = len(P)
    k = min(max(int(np.searchsorted(knots, u, side="right")) - 1, order - 1), n - 1)
    d = [P[j + k - order + 1].astype(np.float64) for j in range(order)]
    for r in range(1, order):
        for j in range(order - 1, r - 1, -1):
            i = j + k - order + 1
            den = knots[i + order - r] - knots[i]
            a = 0.0 if den == 0 else (u - knots[i]) / den
            d[j] = (1 - a) * d[j - 1] + a * d[j]
    return d[order - 1]


@pytest.mark.parametrize("order,n,seed", [(4, 4, 0), (4, 7, 1), (3, 6, 2), (2, 5, 3), (4, 9, 4)])
def test_bezier_pieces_trace_the_b_spline(order, n, seed):
    rng = np.random.default_rng(seed)
    inner = np.sort(rng.uniform(0, 1, n - order))
    if seed == 4:
        inner[1] = inner[0]                       # a double knot
    knots = np.concatenate([np.zeros(order), inner, np.ones(order)])
    P = rng.uniform(-3, 3, (n, 3))
    segs = bezier_segments(knots, P, order)
    assert segs[0][0] == 0.0 and segs[-1][1] == 1.0
    for a, b, cp in segs:
        for t in (0.0, 0.3, 0.7, 1.0):
            u = a + t * (b - a)
            got = horner_curve(cp.astype(np.float32)[None], np.array([t], np.float32))[0]
            np.testing.assert_allclose(got, de_boor(knots, P, order, min(u, 1 - 1e-12)),
                                       atol=2e-4)


def red_hill():
    p = np.zeros((4, 4, 3))
    for u in range(4):
        for v in range(4):
            p[u, v] = (2.0 * u, 2.0 * v, 6.0 if u in (1, 2) and v in (1, 2) else 0.0)
    p[3, 3, 2], p[0, 0, 2] = 6.0, 1.0
    return p


def test_path_length_sampling_gives_libglus_grid():
    """libGLU (through PyOpenGL's GLU_NURBS_TESSELLATOR callbacks on Mesa) samples the red
    hill of glut_molehill.py, at tolerance 5 in a 160 x 120 window, on a 34 x 33 grid."""
    with G.Context(160, 120) as ctx:
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluPerspective(55.0, 1.0, 2.0, 24.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glTranslatef(0.0, 0.0, -15.0)
        G.glRotatef(330.0, 1.0, 0.0, 0.0)
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, 5.0)
        assert _steps(ctx, nurb, red_hill(), 0, 1, 0, 1) == (34, 33)
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_METHOD, G.GLU_DOMAIN_DISTANCE)
        G.gluNurbsProperty(nurb, G.GLU_U_STEP, 10)
        G.gluNurbsProperty(nurb, G.GLU_V_STEP, 4)
        assert _steps(ctx, nurb, red_hill(), 0, 1, 0, 0.5) == (10, 2)


def test_surface_draws_and_leaves_the_evaluator_state():
    knots = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
    with G.Context(64, 48):
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluPerspective(55.0, 4 / 3, 2.0, 24.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glTranslatef(-3.0, -3.0, -12.0)
        G.glMapGrid2f(3, 0.0, 1.0, 5, 0.0, 1.0)
        nurb = G.gluNewNurbsRenderer()
        G.gluBeginSurface(nurb)
        G.gluNurbsSurface(nurb, knots, knots, red_hill().astype(np.float32), G.GL_MAP2_VERTEX_3)
        G.gluEndSurface(nurb)
        img = np.asarray(G.glReadPixels(0, 0, 64, 48, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
        assert (img.reshape(48, 64, 4)[..., 0] == 255).sum() > 300          # white surface
        assert not G.glIsEnabled(G.GL_MAP2_VERTEX_3)
        assert G.glGetIntegerv(G.GL_MAP2_GRID_SEGMENTS).tolist() == [3, 5]
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, -1.0)
        G.gluNurbsSurface(nurb, knots, knots, red_hill(), 0x1234)
        assert nurb.errors == [G.GLU_INVALID_VALUE, G.GLU_INVALID_ENUM]
        assert G.gluGetNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE) == 50.0
        with pytest.raises(NotImplementedError, match="GLU_OUTLINE_POLYGON"):
            G.gluNurbsProperty(nurb, G.GLU_DISPLAY_MODE, G.GLU_OUTLINE_POLYGON)
        assert G.glGetError() == G.GL_NO_ERROR
