"""gluProject, gluUnProject, gluUnProject4 and gluErrorString against libGLU through PyOpenGL."""

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


def projections(gl, cases):
    out = []
    for model, proj, view, point in cases:
        out.append(gl.gluProject(*point, model, proj, view))
        win = out[-1]
        out.append(gl.gluUnProject(win[0], win[1], 0.25, model, proj, view))
        out.append(gl.gluUnProject4(win[0], win[1], 0.25, 1.0, model, proj, view, 0.1, 0.9))
    # the current matrices and viewport when none are given
    gl.glViewport(3, 4, 50, 40)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.gluPerspective(50.0, 1.25, 0.5, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.gluLookAt(1, 2, 5, 0, 0, 0, 0, 1, 0)
    out.append(gl.gluProject(0.3, -0.2, 0.1))
    out.append(gl.gluUnProject(20.0, 30.0, 0.5))
    out.append([gl.gluErrorString(c) for c in (0, 0x0500, 0x0501, 0x0502, 0x0503, 0x0504,
                                               0x0505, 0x18A24, 0x18A25, 0x18A26)])
    return out


def test_projection_matches_libglu():
    rng = np.random.default_rng(5)
    cases = []
    for _ in range(20):
        model = rng.normal(size=(4, 4))
        model[3] = [0, 0, 0, 1]
        proj = rng.normal(size=(4, 4))
        view = [int(rng.integers(0, 10)), int(rng.integers(0, 10)), int(rng.integers(20, 300)),
                int(rng.integers(20, 300))]
        cases.append((model.T.copy(), proj.T.copy(), view, tuple(rng.normal(size=3))))
    theirs = mesa.call(projections, cases, width=64, height=64)
    with G.Context(64, 64):
        ours = projections(G, cases)
    assert ours[-1] == theirs[-1]
    for a, b in zip(ours[:-1], theirs[:-1]):
        np.testing.assert_allclose(a, b, rtol=1e-9, atol=1e-9)


def test_singular_matrix_fails_as_pyopengl():
    with G.Context(8, 8):
        with pytest.raises(ValueError, match="Projection failed"):
            G.gluUnProject(1, 1, 0.5, np.zeros(16), np.eye(4), [0, 0, 8, 8])
