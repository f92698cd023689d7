"""Hierarchical radiosity: the tree, agreement with the full matrix, link growth."""

import numpy as np
import pytest

from shadelab.radiosity.hierarchy import build_hierarchy, hierarchical
from shadelab.radiosity.patches import surfaces_from_scene
from shadelab.radiosity.point import point_form_factors
from shadelab.radiosity.solvers import direct, gauss_seidel
from shadelab.scene.cornell import cornell_box


@pytest.fixture(scope="module")
def surfaces():
    return surfaces_from_scene(cornell_box())


def test_hierarchy_structure(surfaces):
    h = build_hierarchy(surfaces, elements=1000)
    base = h.level == 0
    L = h.n_levels - 1
    assert len(h.leaves) == base.sum() * 4 ** L
    assert np.all(h.height[h.leaves] == 0) and np.all(h.child[h.leaves] == -1)
    inner = np.flatnonzero(h.child >= 0)
    kids = h.child[inner][:, None] + np.arange(4)
    assert np.all(h.parent[kids] == inner[:, None])          # children contiguous
    assert np.all(kids > inner[:, None])                     # parents come first
    np.testing.assert_allclose(h.area[kids].sum(axis=1), h.area[inner], rtol=1e-12)
    np.testing.assert_allclose(h.elements.area.sum(), h.base.area.sum(), rtol=1e-12)
    # the leaves are the patches the full-matrix solvers would use
    np.testing.assert_allclose(h.elements.area, h.area[h.leaves])


def test_fully_refined_hierarchy_is_the_full_matrix(surfaces):
    h = build_hierarchy(surfaces, elements=256)
    P = h.elements
    F = point_form_factors(P, closure=False)      # links are not rescaled row by row
    full = direct(F, P.rho, P.emission).B
    res = hierarchical(h, eps=0.0, tol=1e-12)
    assert np.abs(res.B - full).max() < 1e-9 * full.max()


def _mean_relative_error(B, ref, P):
    lum = np.array([0.2126, 0.7152, 0.0722])
    b, r = B @ lum, ref @ lum
    m = (r > 1e-6 * r.max()) & (P.emission.max(axis=1) == 0)
    return float(np.mean(np.abs(b[m] - r[m]) / r[m]))


def test_hierarchical_agrees_with_the_full_solution(surfaces):
    """Default settings, about 1k elements: within 2 % mean relative error of
    Gauss-Seidel on the full matrix of the same elements (lit, non-emitting
    elements; luminance), with far fewer links than the matrix has entries."""
    h = build_hierarchy(surfaces, elements=1024)
    P = h.elements
    F = point_form_factors(P)
    full = gauss_seidel(F, P.rho, P.emission, tol=1e-9).B
    res = hierarchical(h)
    err = _mean_relative_error(res.B, full, P)
    assert err < 0.02
    assert res.info["links"] < 0.25 * np.count_nonzero(F)


def test_links_grow_about_linearly(surfaces):
    ns, links = [], []
    for n in (256, 1024, 4096):
        h = build_hierarchy(surfaces, elements=n)
        res = hierarchical(h)
        ns.append(len(h.leaves))
        links.append(res.info["links"])
    slope = np.polyfit(np.log(ns), np.log(links), 1)[0]
    assert slope < 1.2


def test_bf_criterion_runs_and_converges(surfaces):
    h = build_hierarchy(surfaces, elements=256)
    P = h.elements
    full = direct(point_form_factors(P), P.rho, P.emission).B
    coarse = hierarchical(h, criterion="bf", bf_tol=0.1)
    fine = hierarchical(h, criterion="bf", bf_tol=1e-4)
    assert coarse.info["links"] < fine.info["links"]
    assert _mean_relative_error(fine.B, full, P) < _mean_relative_error(coarse.B, full, P)
    assert _mean_relative_error(fine.B, full, P) < 0.01
    with pytest.raises(ValueError, match="criterion"):
        hierarchical(h, criterion="nope")
