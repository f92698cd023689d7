"""Evaluators on shadelab.gl against Mesa's llvmpipe (see eval_cases.py): pictures, state
and errors; the evaluation against the Bernstein form.

Every case: the same covered pixels, at least 99.5 % identical and 99.95 % within 1/255.
"""

import math

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl.api.evaluators import horner_curve, horner_surface, surface_derivatives
from tests.conformance.compare import (
    TARGET_IDENTICAL,
    TARGET_WITHIN_1,
    agreement,
    render_mesa,
    render_shadelab,
)
from tests.conformance.eval_cases import CTRL, EVAL_CASES


@pytest.mark.mesa
@pytest.mark.parametrize("name,program,width,height", EVAL_CASES, ids=[c[0] for c in EVAL_CASES])
def test_eval_case_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    a = agreement(name, ours, theirs)
    assert errors == 0, f"{name}: the program raised GL error {errors:#x} on shadelab.gl"
    assert a.covered_mesa > 500, f"{name}: the reference drew almost nothing"
    assert a.coverage_mismatch == 0, f"{name}: {a.coverage_mismatch} pixels covered by one only"
    assert a.within_1 >= TARGET_WITHIN_1, f"{name}: {a}"
    assert a.identical >= TARGET_IDENTICAL, f"{name}: {a}"


def eval_state(gl):
    out = []

    def err():
        out.append(int(gl.glGetError()))

    def get(target, query):
        v = np.full(64, np.nan, np.float32)          # PyOpenGL's glGetMapfv fills an array
        gl.glGetMapfv(target, query, v)
        out.append(v[~np.isnan(v)].astype(np.float64).tolist())
    get(gl.GL_MAP2_VERTEX_3, gl.GL_ORDER)                       # the defaults
    get(gl.GL_MAP2_COLOR_4, gl.GL_COEFF)
    get(gl.GL_MAP1_NORMAL, gl.GL_DOMAIN)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.5, 2.0, -1.0, 3.0, CTRL[:3])
    err()
    get(gl.GL_MAP2_VERTEX_3, gl.GL_ORDER)
    get(gl.GL_MAP2_VERTEX_3, gl.GL_DOMAIN)
    get(gl.GL_MAP2_VERTEX_3, gl.GL_COEFF)
    gl.glMap1f(gl.GL_MAP1_TEXTURE_COORD_2, 0.0, 2.0, np.array([[0, 1], [2, 3], [4, 5]], np.float32))
    err()
    get(gl.GL_MAP1_TEXTURE_COORD_2, gl.GL_COEFF)
    gl.glMapGrid2f(7, 0.25, 0.75, 3, -1.0, 1.0)
    gl.glMapGrid1f(5, 2.0, 3.0)
    for p in (gl.GL_MAP2_GRID_SEGMENTS, gl.GL_MAP2_GRID_DOMAIN, gl.GL_MAP1_GRID_SEGMENTS,
              gl.GL_MAP1_GRID_DOMAIN, gl.GL_MAX_EVAL_ORDER):
        out.append(np.asarray(gl.glGetFloatv(p), np.float64).reshape(-1).tolist())
    gl.glEnable(gl.GL_MAP2_NORMAL)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    out.append([int(gl.glIsEnabled(gl.GL_MAP2_NORMAL)), int(gl.glIsEnabled(gl.GL_AUTO_NORMAL)),
                int(gl.glIsEnabled(gl.GL_MAP1_VERTEX_4))])
    # errors, each leaving the state as it was
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 1.0, 1.0, 0.0, 1.0, CTRL)            # u1 == u2
    err()
    gl.glMap2f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)            # a 1D target
    err()
    gl.glMap1f(gl.GL_MAP1_VERTEX_4, 0.0, 1.0, np.zeros((3, 3), np.float32))   # stride 3 < 4
    err()
    gl.glMapGrid2f(0, 0.0, 1.0, 4, 0.0, 1.0)
    err()
    gl.glEvalMesh2(gl.GL_TRIANGLES, 0, 1, 0, 1)
    err()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glMapGrid2f(4, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glEnd()
    err()
    get(gl.GL_MAP2_VERTEX_3, gl.GL_DOMAIN)
    out.append(np.asarray(gl.glGetFloatv(gl.GL_MAP2_GRID_SEGMENTS), np.float64).tolist())
    return out


@pytest.mark.mesa
def test_eval_state_and_errors_match_mesa():
    from tests.oracles import mesa
    with G.Context(16, 16):
        ours = eval_state(G)
    theirs = mesa.call(eval_state)
    assert len(ours) == len(theirs)
    for i, (a, b) in enumerate(zip(ours, theirs)):
        np.testing.assert_allclose(a, b, rtol=1e-6, atol=1e-6, err_msg=str(i))


def _bernstein(cp, t):
    n = len(cp) - 1
    return sum(math.comb(n, i) * t ** i * (1 - t) ** (n - i) * cp[i] for i in range(n + 1))


def test_horner_equals_the_bernstein_form():
    rng = np.random.default_rng(3)
    for order in (1, 2, 3, 5, 8):
        cp = rng.uniform(-2, 2, (order, 3)).astype(np.float32)
        t = np.linspace(0, 1, 11).astype(np.float32)
        got = horner_curve(np.broadcast_to(cp, (11, order, 3)), t)
        want = np.array([_bernstein(cp.astype(np.float64), float(x)) for x in t])
        np.testing.assert_allclose(got, want, atol=2e-5)
    for uo, vo in ((4, 4), (2, 5), (5, 2), (1, 3), (3, 1)):
        cn = rng.uniform(-2, 2, (uo, vo, 4)).astype(np.float32)
        u, v = rng.uniform(0, 1, 9).astype(np.float32), rng.uniform(0, 1, 9).astype(np.float32)
        got = horner_surface(cn, u, v)
        want = np.array([_bernstein(np.array([_bernstein(cn[i].astype(np.float64), float(b))
                                              for i in range(uo)]), float(a))
                         for a, b in zip(u, v)])
        np.testing.assert_allclose(got, want, atol=2e-5)
        P, du, dv = surface_derivatives(cn, u, v)
        np.testing.assert_allclose(P, want, atol=2e-5)
        h = 1e-3
        for d, (a, b) in ((du, (h, 0)), (dv, (0, h))):
            f = lambda s: np.array([_bernstein(np.array([_bernstein(cn[i].astype(np.float64), y)
                                                         for i in range(uo)]), x)
                                    for x, y in zip(u + s * a, v + s * b)])
            np.testing.assert_allclose(d, (f(1) - f(-1)) / (2 * h), atol=2e-3)


def test_eval_mesh_of_a_bad_mode_is_an_invalid_enum():
    with G.Context(16, 16):
        G.glMap2f(G.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)
        G.glEnable(G.GL_MAP2_VERTEX_3)
        G.glEvalMesh2(G.GL_TRIANGLES, 0, 4, 0, 4)
        assert G.glGetError() == G.GL_INVALID_ENUM
        G.glEvalMesh1(G.GL_FILL, 0, 4)                # GL_FILL is for glEvalMesh2 only
        assert G.glGetError() == G.GL_INVALID_ENUM