"""Patches and visibility."""

import numpy as np
import pytest

from shadelab.radiosity.patches import (
    make_patches,
    smoothing_groups,
    subdivide,
    surfaces_from_scene,
)
from shadelab.radiosity.visibility import Occluders, visible_reference
from shadelab.scene import Material, Mesh, Scene
from shadelab.scene.cornell import cornell_box
from tests.radiosity.closed_forms import rect
from tests.radiosity.surfaces import surfaces_of


def test_quads_come_back_from_triangle_pairs():
    S = surfaces_from_scene(cornell_box())
    names = [s.name for s in S]
    assert names.count("ceiling") == 8 and names.count("floor") == 1
    assert names.count("left_wall_red") == 2             # not planar: two triangles
    assert sum(len(s.vertices) == 4 for s in S) == len(S) - 2
    groups = smoothing_groups(S)
    red = [g for s, g in zip(S, groups) if s.name == "left_wall_red"]
    assert red[0] == red[1]                              # but shaded as one wall
    blk = {g for s, g in zip(S, groups) if s.name == "tall_block"}
    assert len(blk) == 5                                 # the block keeps its edges


def test_subdivision_size_count_and_sharing():
    S = surfaces_of([rect((0, 0, 0), (2, 0, 0), (0, 1, 0)),
                     np.array([[0, 0, 1.0], [1, 0, 1], [0, 1, 1]])])
    P = subdivide(S, max_size=0.5)
    # quad 2 x 1 in 0.5 cells; triangle's longest edge sqrt(2) in 3 parts: 9 triangles
    assert np.sum(P.surface == 0) == 8 and np.sum(P.surface == 1) == 9
    np.testing.assert_allclose(P.area[P.surface == 0], 0.25)
    np.testing.assert_allclose(P.area[P.surface == 1].sum(), 0.5)
    assert len(P.vertices) == 15 + 10                    # 5 x 3 grid; triangle 4+3+2+1
    np.testing.assert_allclose(P.normal[P.surface == 0], [[0, 0, 1]] * 8)
    faces, owner = P.triangles()
    assert len(faces) == 2 * 8 + 9 and np.bincount(owner).max() == 2
    Pc = subdivide(S, count=100)
    assert abs(len(Pc) - 100) <= 20
    with pytest.raises(ValueError, match="count"):
        subdivide(S, count=1)
    with pytest.raises(ValueError, match="max_size"):
        subdivide(S, max_size=-1)


def test_points_are_an_area_rule():
    S = surfaces_of([np.array([[0, 0, 0.0], [3, 0, 0], [0, 1, 0]])])
    P = subdivide(S)
    pts, w = P.points(6)
    np.testing.assert_allclose(w.sum(axis=1), 1.0)
    # the centroid of the triangle from the weighted points
    np.testing.assert_allclose((w[0][:, None] * pts[0]).sum(axis=0), [1, 1 / 3, 0], atol=1e-12)


def test_reflectance_of_one_is_refused():
    scene = Scene()
    scene.add(Mesh(np.eye(3), [[0, 1, 2]]), Material(diffuse=(1.0, 0.5, 0.5)), name="mirrorish")
    with pytest.raises(ValueError, match="must be < 1"):
        make_patches(scene)


def test_visibility_matches_brute_force(rng):
    S = surfaces_from_scene(cornell_box())
    occ = Occluders.from_surfaces(S)
    tris = occ.vertices[occ.faces]
    p = rng.uniform([0, 0, 0], [556, 549, 559], (400, 3))
    q = rng.uniform([0, 0, 0], [556, 549, 559], (400, 3))
    np.testing.assert_array_equal(occ.visible(p, q), visible_reference(tris, p, q))
    assert 0.2 < occ.visible(p, q).mean() < 0.95
    # a ray straight down from above the tall block hits its top
    hit, t = occ.first_hit([[368.0, 500.0, 351.0]], [[0.0, -1.0, 0.0]])
    names = [S[k].name for k in hit]
    assert names == ["tall_block"] and t[0] == pytest.approx(170.0, abs=1e-3)
    hit, t = occ.first_hit([[278.0, 273.0, -800.0]], [[0.0, 0.0, -1.0]])
    assert hit[0] == -1 and np.isinf(t[0])
