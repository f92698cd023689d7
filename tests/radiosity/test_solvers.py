"""Solvers: the furnace, agreement with a direct solve, the lecture's rounds,
progressive refinement's unshot energy, colour bleeding."""

import numpy as np
import pytest

from shadelab.radiosity import reference
from shadelab.radiosity.analytic import form_factor_matrix
from shadelab.radiosity.patches import subdivide
from shadelab.radiosity.solvers import ambient_term, direct, gauss_seidel, jacobi, progressive
from tests.radiosity.surfaces import surfaces_of


@pytest.fixture(scope="module")
def box_F(closed_box):
    return form_factor_matrix(closed_box)


@pytest.mark.parametrize("rho", [0.3, 0.5, 0.9])
def test_furnace(closed_box, box_F, rho):
    """A closed box of uniform reflectance rho and emission E: B = E / (1 - rho)
    everywhere, by every solver."""
    n = len(closed_box)
    R = np.full((n, 3), rho)
    E = np.tile([1.0, 2.0, 0.5], (n, 1))
    expect = E / (1 - rho)
    results = {
        "direct": direct(box_F, R, E).B,
        "jacobi": jacobi(box_F, R, E, tol=1e-14).B,
        "gauss_seidel": gauss_seidel(box_F, R, E, tol=1e-14).B,
        "progressive": progressive(box_F, R, E, closed_box.area, tol=1e-13, max_shots=10 ** 6).B,
    }
    for name, B in results.items():
        assert np.abs(B / expect - 1).max() < 1e-9, name


def test_progressive_ambient_term_in_the_furnace(closed_box, box_F):
    """In the furnace the ambient term stands in for almost all the light not yet
    shot: after a few shots B is far off, B + ambient close."""
    n = len(closed_box)
    R = np.full((n, 3), 0.6)
    E = np.ones((n, 3))
    res = progressive(box_F, R, E, closed_box.area, max_shots=5)
    assert res.iterations == 5
    err_B = np.abs(res.B / 2.5 - 1).mean()
    err_D = np.abs(res.B_display / 2.5 - 1).mean()
    assert err_B > 0.3 and err_D < 0.1 * err_B
    # total energy: B_display holds exactly what the ambient estimate promises
    A = closed_box.area
    assert (res.B_display[:, 0] * A).sum() == pytest.approx((2.5 * A).sum(), rel=0.02)


def test_solvers_agree_with_a_direct_solve(small_cornell, small_cornell_F):
    P, F = small_cornell, small_cornell_F
    ref = direct(F, P.rho, P.emission).B
    scale = ref.max()
    for B in (jacobi(F, P.rho, P.emission, tol=1e-13).B,
              gauss_seidel(F, P.rho, P.emission, tol=1e-13).B,
              progressive(F, P.rho, P.emission, P.area, tol=1e-12).B):
        assert np.abs(B - ref).max() < 1e-9 * scale


def test_gauss_seidel_kernel_matches_reference(small_cornell, small_cornell_F, rng):
    P, F = small_cornell, small_cornell_F
    E = rng.random((len(P), 3))
    res = gauss_seidel(F, P.rho, E, tol=0.0, max_sweeps=3)
    assert res.iterations == 3
    np.testing.assert_allclose(res.B, reference.gauss_seidel(F, P.rho, E, 3), rtol=1e-12)
    # float32 matrices give the same answer to float32 accuracy
    B32 = gauss_seidel(F.astype(np.float32), P.rho, E, tol=1e-12).B
    B64 = gauss_seidel(F, P.rho, E, tol=1e-12).B
    assert np.abs(B32 - B64).max() < 1e-5 * B64.max()


def test_jacobi_rounds_are_the_bounces(small_cornell, small_cornell_F):
    """Round k is E + (rho F) E + ... + (rho F)^k E: round 1 is the first bounce."""
    P, F = small_cornell, small_cornell_F
    E = P.emission
    res = jacobi(F, P.rho, E, rounds=3, keep_rounds=True)
    assert res.iterations == 3 and len(res.rounds) == 4
    term = E.copy()
    total = E.copy()
    for k in range(1, 4):
        term = P.rho * (F @ term)
        total = total + term
        np.testing.assert_allclose(res.rounds[k], total, rtol=1e-12, atol=1e-15)
    np.testing.assert_array_equal(res.rounds[0], E)
    # the surfaces the lamp cannot see stay black after round one
    hidden = (F[:, P.emission.max(axis=1) > 0].sum(axis=1) == 0) & (E.max(axis=1) == 0)
    assert hidden.any() and np.all(res.rounds[1][hidden] == 0)
    # ... and those that see a lit patch are lit by round two
    sees_lit = (F @ (res.rounds[1].max(axis=1) > 0)) > 0
    assert (hidden & sees_lit).any()
    assert np.all(res.rounds[2][hidden & sees_lit].max(axis=1) > 0)


def _facing(poly, point):
    poly = np.asarray(poly, dtype=float)
    n = np.cross(poly[1] - poly[0], poly[2] - poly[0])
    return poly if np.dot(n, np.asarray(point) - poly[0]) > 0 else poly[::-1].copy()


def test_lecture_three_walls():
    """Three walls red, green, blue and a white lamp. After round one each wall
    holds only light in its own colour; round two adds light that arrived from
    the other two walls (the lecture's RG + RB, GR + GB, BR + BG): on the red
    wall it came in green and blue."""
    from tests.radiosity.closed_forms import rect
    c = (0.5, 0.5, 0.5)
    walls = [_facing(rect((0, 0, 0), (0, 0, 1), (0, 1, 0)), c),     # x = 0
             _facing(rect((1, 0, 0), (0, 1, 0), (0, 0, 1)), c),     # x = 1
             _facing(rect((0, 0, 1), (1, 0, 0), (0, 1, 0)), c)]     # z = 1
    lamp = _facing(rect((0.3, 0.999, 0.3), (0.4, 0, 0), (0, 0, 0.4)), c)
    rho = [[0.8, 0.1, 0.1], [0.1, 0.8, 0.1], [0.1, 0.1, 0.8], [0, 0, 0]]
    em = [[0, 0, 0]] * 3 + [[1.0, 1.0, 1.0]]
    P = subdivide(surfaces_of(walls + [lamp], rho=rho, emission=em), max_size=0.25)
    F = form_factor_matrix(P)
    res = jacobi(F, P.rho, P.emission, rounds=2, keep_rounds=True)
    r1, r2 = res.rounds[1], res.rounds[2]
    for k in range(3):
        m = P.surface == k
        own = r1[m].sum(axis=0)
        np.testing.assert_allclose(own / own.sum(), np.array(rho[k]) / sum(rho[k]), rtol=1e-9)
        incoming = (r2 - r1)[m].sum(axis=0) / np.array(rho[k])   # light that arrived in round 2
        others = [j for j in range(3) if j != k]
        assert np.all(incoming[others] > 2.0 * incoming[k])


def test_progressive_unshot_energy_falls_monotonically(closed_box, box_F, small_cornell,
                                                        small_cornell_F):
    n = len(closed_box)
    rng = np.random.default_rng(3)
    R = rng.uniform(0.2, 0.8, (n, 3))
    E = np.zeros((n, 3))
    E[:4] = [5.0, 4.0, 3.0]
    for F, P, rho, emission in ((box_F, closed_box, R, E),
                                (small_cornell_F, small_cornell, small_cornell.rho,
                                 small_cornell.emission)):
        res = progressive(F, rho, emission, P.area, tol=1e-6)
        h = np.array(res.history)
        assert len(h) > 10 and np.all(np.diff(h) <= 1e-12 * h[0])
        assert h[-1] <= 1e-6 * h[0]
        assert res.info["unshot_fraction"] <= 1e-6


def test_progressive_early_stop_and_ambient(small_cornell, small_cornell_F):
    P, F = small_cornell, small_cornell_F
    full = direct(F, P.rho, P.emission).B
    res = progressive(F, P.rho, P.emission, P.area, tol=0.3)
    assert res.info["unshot_fraction"] <= 0.3 and res.iterations < len(P)
    lit = P.emission.max(axis=1) == 0
    err_b = np.abs(res.B - full)[lit].mean()
    err_d = np.abs(res.B_display - full)[lit].mean()
    assert err_d < 0.6 * err_b             # the ambient term brings the display closer
    amb = ambient_term(P.rho, P.area, np.zeros((len(P), 3)))
    assert np.all(amb == 0)


def test_colour_bleeding(small_cornell, small_cornell_F):
    """The white back wall is redder near the red wall than near the green one,
    and the red tint is interreflection: it is not there after round one."""
    P, F = small_cornell, small_cornell_F
    res = jacobi(F, P.rho, P.emission, tol=1e-10, keep_rounds=True)
    B, r1 = res.B, res.rounds[1]
    back = P.surface_mask("back_wall")
    x = P.centroid[:, 0]
    red_side = back & (x > 400)          # x = 556 is the red wall
    green_side = back & (x < 150)        # x = 0 is the green wall
    ratio = lambda M, m: M[m, 0].sum() / M[m, 1].sum()
    assert ratio(B, red_side) > 1.15 * ratio(B, green_side)
    assert ratio(B, red_side) > 1.1 * ratio(r1, red_side)
    gratio = lambda M, m: M[m, 1].sum() / M[m, 0].sum()
    assert gratio(B, green_side) > 1.1 * gratio(r1, green_side)


def test_bad_shapes_are_rejected(small_cornell_F):
    with pytest.raises(ValueError, match="shapes"):
        jacobi(small_cornell_F, np.zeros((3, 3)), np.zeros((3, 3)))
    with pytest.raises(ValueError, match="give F or column"):
        progressive(None, np.zeros((3, 3)), np.zeros((3, 3)), np.ones(3))


def test_default_patch_count_and_the_line_before_the_work(capsys):
    """Without a count or size a solve makes about DEFAULT_PATCHES patches and says
    so, with the expected time, before any form factor is computed."""
    import io

    from shadelab.radiosity.progress import Progress
    from shadelab.radiosity.solution import DEFAULT_PATCHES, LARGE, _announce, solve
    from shadelab.scene.cornell import cornell_box
    sol = solve(cornell_box(), progress=True, solver="jacobi", rounds=1)
    err = capsys.readouterr().err
    n = len(sol.patches)
    assert abs(n - DEFAULT_PATCHES) < 0.1 * DEFAULT_PATCHES
    assert err.splitlines()[0].startswith(f"radiosity: {n} patches from 24 surfaces, point")
    assert err.index("patches from") < err.index("point F")      # before the work
    out = io.StringIO()
    _announce(Progress(stream=out), LARGE + 1, 10, "gauss_seidel", "point")
    assert "about" in out.getvalue() and "--solver hierarchical" in out.getvalue()
    out = io.StringIO()
    _announce(Progress(stream=out), LARGE + 1, 10, "hierarchical", None)
    assert "hierarchical" not in out.getvalue().split("\n", 1)[1]
