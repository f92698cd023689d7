"""Form factors against closed forms, physical identities and the NumPy references."""

import math

import numpy as np
import pytest

from shadelab.radiosity import reference
from shadelab.radiosity.analytic import (
    circle,
    contour_form_factor,
    form_factor_matrix,
    point_contour_form_factor,
    point_polygon,
    point_polygon_many,
    polygon_polygon,
)
from shadelab.radiosity.hemicube import delta_form_factors, hemicube_form_factors, hemicube_row
from shadelab.radiosity.patches import subdivide
from shadelab.radiosity.point import point_form_factors
from shadelab.radiosity.raycast import raycast_form_factors, raycast_row
from shadelab.radiosity.visibility import Occluders
from tests.radiosity.closed_forms import (
    coaxial_discs,
    parallel_rectangles,
    perpendicular_rectangles,
    point_to_disc,
    rect,
)
from tests.radiosity.surfaces import box_polys, surfaces_of

# the stated settings of the sampled methods
HEMICUBE = {"resolution": 256, "samples": 8}
RAYS = 1 << 18


def _pair(a, b):
    return subdivide(surfaces_of([a, b]))


def _parallel(a, b, c):
    """Rectangle a x b in z = 0 facing +z and its twin in z = c facing -z."""
    return rect((0, 0, 0), (a, 0, 0), (0, b, 0)), rect((0, 0, c), (0, b, 0), (a, 0, 0))


def _perpendicular(l, w, h):
    """Floor l x w (facing +z) and wall l x h (facing +y) sharing the edge of length l."""
    return rect((0, 0, 0), (l, 0, 0), (0, w, 0)), rect((0, 0, 0), (0, 0, h), (l, 0, 0))


PARALLEL = [(1.0, 1.0, 1.0), (2.0, 3.0, 0.5), (0.2, 5.0, 1.3), (4.0, 4.0, 10.0)]
PERPENDICULAR = [(1.0, 1.0, 1.0), (1.0, 2.0, 0.5), (3.0, 0.4, 2.0), (0.5, 1.5, 1.5)]
DISCS = [(1.0, 1.0, 1.0), (0.5, 2.0, 1.0), (2.0, 1.0, 0.3)]


# ---------------------------------------------------------------- analytic

@pytest.mark.parametrize("a,b,c", PARALLEL)
def test_analytic_parallel_rectangles(a, b, c):
    p, q = _parallel(a, b, c)
    assert polygon_polygon(p, 4, q, 4) == pytest.approx(parallel_rectangles(a, b, c), abs=1e-12)


@pytest.mark.parametrize("l,w,h", PERPENDICULAR)
def test_analytic_perpendicular_rectangles(l, w, h):
    f, wall = _perpendicular(l, w, h)
    assert polygon_polygon(f, 4, wall, 4) == pytest.approx(perpendicular_rectangles(l, w, h),
                                                           abs=1e-12)


@pytest.mark.parametrize("r1,r2,h", DISCS)
def test_analytic_coaxial_discs(r1, r2, h):
    ci = circle((0, 0, 0), (0, 0, 1), r1, 512)
    cj = circle((0, 0, h), (0, 0, -1), r2, 512)
    F = contour_form_factor(ci, cj, math.pi * r1 * r1)
    assert F == pytest.approx(coaxial_discs(r1, r2, h), abs=1e-10)


@pytest.mark.parametrize("r,h,a", [(1.0, 1.0, 0.0), (0.5, 2.0, 0.0), (1.0, 1.0, 0.6),
                                   (0.7, 0.4, 2.0)])
def test_analytic_point_to_disc(r, h, a):
    disc = circle((a, 0, h), (0, 0, -1), r, 512)
    F = point_contour_form_factor((0, 0, 0), (0, 0, 1), disc)
    assert F == pytest.approx(point_to_disc(r, h, a), abs=1e-10)


def test_point_polygon_is_the_limit_of_fine_polygons():
    """The point formula on a 4096-gon approaches the disc as 1/N^2."""
    th = 2 * np.pi * np.arange(4096) / 4096
    poly = np.stack([np.cos(th), -np.sin(th), np.ones_like(th)], 1)      # faces -z
    # summed over fan triangles (a patch holds at most four vertices)
    X = np.zeros((4096, 3))
    N = np.tile([0.0, 0.0, 1.0], (4096, 1))
    tris = np.stack([np.tile([0.0, 0.0, 1.0], (4096, 1)), poly, np.roll(poly, -1, 0)], 1)
    F = point_polygon_many(X, N, tris).sum()
    area_ratio = 4096 * np.sin(2 * np.pi / 4096) / (2 * np.pi)
    assert F == pytest.approx(point_to_disc(1.0, 1.0) * area_ratio, rel=1e-6)


def _random_facing_pair(rng):
    """Two random polygons wholly in front of each other (no clipping), the
    second a triangle some of the time."""
    while True:
        a = rect(rng.normal(size=3), rng.normal(size=3), rng.normal(size=3))
        n = np.cross(a[1] - a[0], a[3] - a[0])
        n /= np.linalg.norm(n)
        c = a.mean(axis=0) + n * rng.uniform(2.5, 4.0) + rng.normal(size=3) * 0.3
        b = rect(c, rng.normal(size=3), rng.normal(size=3))
        nb = np.cross(b[1] - b[0], b[3] - b[0])
        if np.dot(nb, a.mean(axis=0) - c) < 0:
            b = b[::-1].copy()
            nb = -nb
        if rng.random() < 0.3:
            b = b[:3]
        if np.all((b - a[0]) @ n > 0) and np.all((a - b[0]) @ nb > 0):
            return a, n, b


def test_analytic_kernels_match_numpy_reference(rng):
    """Contour integrals against Gauss-Legendre on the area integral, and the
    point kernel against its NumPy twin, on random facing polygons."""
    for _ in range(30):
        a, n, b = _random_facing_pair(rng)
        nvb = len(b)
        bp = b if nvb == 4 else np.vstack([b, b[2:3]])
        exact = polygon_polygon(a, 4, bp, nvb)
        quad = reference.polygon_polygon_quadrature(a, b, order=20)
        assert exact == pytest.approx(quad, rel=1e-8, abs=1e-14)
        x = a[0] + rng.random() * (a[1] - a[0]) + rng.random() * (a[3] - a[0])
        assert point_polygon(x, n, bp, nvb) == pytest.approx(reference.point_polygon(x, n, b)[0],
                                                             rel=1e-12, abs=1e-15)
    # points whose hemisphere cuts the polygon (clipping in both twins)
    poly = rect((-1, -1, 0.5), (0, 2, 0), (2, 0, 0))          # faces -z
    for _ in range(20):
        x = rng.normal(size=3) * 0.3
        nn = rng.normal(size=3)
        nn[2] = abs(nn[2])
        nn /= np.linalg.norm(nn)
        assert point_polygon(x, nn, poly, 4) == pytest.approx(
            reference.point_polygon(x, nn, poly)[0], rel=1e-12, abs=1e-15)


def test_analytic_clips_to_the_front_half_spaces():
    """A wall that crosses the floor's plane: only the part above it counts."""
    floor = rect((0, 0, 0), (1, 0, 0), (0, 1, 0))
    wall = rect((0, -0.2, -0.5), (0, 0, 1.5), (1, 0, 0))       # y = -0.2, z in [-0.5, 1]
    wall_above = rect((0, -0.2, 0), (0, 0, 1.0), (1, 0, 0))
    assert polygon_polygon(floor, 4, wall, 4) == pytest.approx(
        polygon_polygon(floor, 4, wall_above, 4), abs=1e-14)
    quad = reference.polygon_polygon_quadrature(floor, wall, order=36)
    assert polygon_polygon(floor, 4, wall, 4) == pytest.approx(quad, rel=1e-2)


def test_analytic_rows_sum_to_one_in_a_closed_box(closed_box):
    F = form_factor_matrix(closed_box)
    assert np.abs(F.sum(axis=1) - 1).max() < 1e-9
    assert np.all(np.diag(F) == 0) and F.min() >= 0


def test_analytic_reciprocity(closed_box):
    P = closed_box
    worst = 0.0
    for i in range(0, len(P), 5):
        for j in range(len(P)):
            if i == j:
                continue
            gij = P.area[i] * polygon_polygon(P.verts[i], 4, P.verts[j], 4)
            gji = P.area[j] * polygon_polygon(P.verts[j], 4, P.verts[i], 4)
            worst = max(worst, abs(gij - gji) / max(gij, 1e-300) if gij > 1e-12 else abs(gji))
    assert worst < 1e-10


# ---------------------------------------------------------------- hemicube

def test_delta_form_factors_sum_to_one_and_match_the_textbook():
    top, side = delta_form_factors(128)
    assert top.sum() + 4 * side.sum() == pytest.approx(1.0, abs=1e-12)
    res = 128
    x = (np.arange(res) + 0.5) / res * 2 - 1
    X, Y = np.meshgrid(x, x)
    textbook = (2 / res) ** 2 / (np.pi * (X * X + Y * Y + 1) ** 2)
    assert np.abs(top - textbook).max() < 1e-3 * textbook.max()


@pytest.mark.parametrize("a,b,c", [PARALLEL[0], PARALLEL[1], PARALLEL[3]])
def test_hemicube_parallel_rectangles(a, b, c):
    # (a 0.2-wide strip seen from 1.3 away spans too few pixels at this resolution)
    F = hemicube_row(_pair(*_parallel(a, b, c)), 0, **HEMICUBE)[1]
    assert F == pytest.approx(parallel_rectangles(a, b, c), rel=0.01)


@pytest.mark.parametrize("l,w,h", PERPENDICULAR)
def test_hemicube_perpendicular_rectangles(l, w, h):
    F = hemicube_row(_pair(*_perpendicular(l, w, h)), 0, **HEMICUBE)[1]
    assert F == pytest.approx(perpendicular_rectangles(l, w, h), rel=0.01)


def _disc_polys(center, normal_z, r, sectors=64, rings=3):
    """A disc as a polar grid of quads (triangles at the centre), facing +z or -z."""
    out = []
    radii = r * np.sqrt(np.arange(rings + 1) / rings)       # equal-area rings
    th = 2 * np.pi * np.arange(sectors + 1) / sectors
    c = np.asarray(center, dtype=float)
    pt = lambda rr, t: c + np.array([rr * np.cos(t), rr * np.sin(t), 0.0])
    for k in range(rings):
        for s in range(sectors):
            r0, r1, t0, t1 = radii[k], radii[k + 1], th[s], th[s + 1]
            if k == 0:
                p = [pt(0, 0), pt(r1, t0), pt(r1, t1)]
            else:
                p = [pt(r0, t0), pt(r1, t0), pt(r1, t1), pt(r0, t1)]
            p = np.array(p)
            if normal_z < 0:
                p = p[::-1].copy()
            out.append(p)
    return out


def _disc_pair(r1, r2, h):
    a = _disc_polys((0, 0, 0), 1, r1)
    b = _disc_polys((0, 0, h), -1, r2)
    P = subdivide(surfaces_of(a + b))
    return P, len(a)


def _group(P, F, na):
    A = P.area
    return float((A[:na, None] * F[:na, na:]).sum() / A[:na].sum())


def test_hemicube_coaxial_discs():
    """By symmetry one hemicube row per ring of the first disc (its patch at
    sector 0) stands for all 64 patches of the ring."""
    P, na = _disc_pair(1.0, 1.0, 1.0)
    sectors, rings = 64, 3
    total = 0.0
    for k in range(rings):
        i = k * sectors
        row = hemicube_row(P, i, resolution=256, samples=4)
        total += sectors * P.area[i] * row[na:].sum()
    assert total / P.area[:na].sum() == pytest.approx(coaxial_discs(1.0, 1.0, 1.0), rel=0.01)


def test_hemicube_point_to_disc():
    tiny = rect((-1e-4, -1e-4, 0), (2e-4, 0, 0), (0, 2e-4, 0))
    disc = _disc_polys((0.4, 0, 0.8), -1, 0.7)
    P = subdivide(surfaces_of([tiny] + disc))
    F = hemicube_row(P, 0, resolution=256, samples=1)
    assert F[1:].sum() == pytest.approx(point_to_disc(0.7, 0.8, 0.4), rel=0.01)


# ---------------------------------------------------------------- ray cast

@pytest.mark.parametrize("a,b,c", PARALLEL)
def test_raycast_parallel_rectangles(a, b, c):
    F = raycast_form_factors(_pair(*_parallel(a, b, c)), rays=RAYS)
    assert F[0, 1] == pytest.approx(parallel_rectangles(a, b, c), rel=0.01)


@pytest.mark.parametrize("l,w,h", PERPENDICULAR)
def test_raycast_perpendicular_rectangles(l, w, h):
    F = raycast_form_factors(_pair(*_perpendicular(l, w, h)), rays=RAYS)
    assert F[0, 1] == pytest.approx(perpendicular_rectangles(l, w, h), rel=0.01)


def test_raycast_coaxial_discs():
    P, na = _disc_pair(1.0, 0.5, 1.0)
    F = raycast_form_factors(P, rays=RAYS // 64)          # 192 patches share the rays of one
    assert _group(P, F, na) == pytest.approx(coaxial_discs(1.0, 0.5, 1.0), rel=0.01)


def test_raycast_point_to_disc():
    tiny = rect((-1e-4, -1e-4, 0), (2e-4, 0, 0), (0, 2e-4, 0))
    disc = _disc_polys((0.4, 0, 0.8), -1, 0.7)
    P = subdivide(surfaces_of([tiny] + disc))
    F = raycast_row(P, 0, rays=RAYS)
    assert F[1:].sum() == pytest.approx(point_to_disc(0.7, 0.8, 0.4), rel=0.01)


# ---------------------------------------------------------------- identities with occlusion

@pytest.fixture(scope="module")
def room_with_cube():
    """A closed room with a closed cube floating inside: every patch of the room
    sees only front faces, and the cube shadows part of the room."""
    room = box_polys((2.0, 2.0, 2.0))
    cube = box_polys((0.6, 0.6, 0.6), origin=(0.5, 0.6, 0.7), inward=False)
    return subdivide(surfaces_of(room + cube), max_size=0.7)


def test_sampled_rows_sum_to_one_with_occlusion(room_with_cube):
    P = room_with_cube
    Fh = hemicube_form_factors(P, resolution=128, samples=1)
    Fr = raycast_form_factors(P, rays=4096)
    assert np.abs(Fh.sum(axis=1) - 1).max() < 2e-3
    assert np.abs(Fr.sum(axis=1) - 1).max() < 1e-12       # every ray hits a front face
    # occlusion matters: the analytic (unoccluded) rows sum to more than 1
    assert form_factor_matrix(P).sum(axis=1).max() > 1.05


def test_sampled_reciprocity():
    room = box_polys((2.0, 2.0, 2.0))
    cube = box_polys((0.6, 0.6, 0.6), origin=(0.5, 0.6, 0.7), inward=False)
    P = subdivide(surfaces_of(room + cube), max_size=1.0)
    for F, tol in ((hemicube_form_factors(P, resolution=128, samples=2), 0.02),
                   (raycast_form_factors(P, rays=1 << 14), 0.02)):
        G = P.area[:, None] * F
        big = G > 0.05 * G.max()
        rel = np.abs(G - G.T)[big] / G[big]
        assert np.median(rel) < tol


def test_point_method_matches_numpy_reference(small_cornell, small_cornell_F):
    from shadelab.radiosity.patches import surfaces_from_scene
    from shadelab.radiosity.point import OFFSET
    from shadelab.scene.cornell import cornell_box
    P = subdivide(surfaces_from_scene(cornell_box()), count=40)
    occ = Occluders.from_surfaces(P.surfaces)
    tris = occ.vertices[occ.faces]
    ref = reference.point_form_factors(P, tris, OFFSET * P.scale())
    assert np.abs(ref - point_form_factors(P)).max() < 1e-12
    # reciprocity holds by construction
    G = small_cornell.area[:, None] * small_cornell_F
    assert np.abs(G - G.T).max() < 1e-9 * G.max()


def test_point_method_without_visibility_is_close_to_analytic(closed_box):
    F = point_form_factors(closed_box, visibility=False)
    Fa = form_factor_matrix(closed_box)
    G, Ga = closed_box.area[:, None] * F, closed_box.area[:, None] * Fa
    far = Ga > 0
    assert np.median(np.abs(G - Ga)[far] / Ga[far]) < 0.05


def test_point_method_near_pairs_against_the_closed_form():
    """Two unit squares meeting at a right angle along an edge: the centroid rule
    alone is 4 % off the closed form (C-14, 0.2000438); averaging over each patch
    for near pairs is within 0.5 %."""
    P = _pair(rect((0, 0, 0), (1, 0, 0), (0, 1, 0)), rect((0, 0, 0), (0, 1, 0), (0, 0, 1)))
    exact = perpendicular_rectangles(1.0, 1.0, 1.0)
    centroid = point_polygon(P.centroid[0], P.normal[0], P.verts[1], 4)
    assert abs(centroid - exact) > 0.03 * exact
    F = point_form_factors(P, visibility=False)
    assert F[0, 1] == pytest.approx(exact, rel=5e-3)
    assert F[1, 0] == pytest.approx(exact, rel=5e-3)


@pytest.mark.parametrize("count", [245, 799, 2000])
def test_point_rows_never_sum_above_one_in_the_closed_cornell_box(count):
    """A closed room sends each patch's light to the others, no more: row sums
    <= 1 + 1e-3 at coarse and fine meshes (they reached 1.31 and 1.12 at 245 and
    799 patches with the centroid rule alone), with reciprocity kept."""
    from shadelab.radiosity.patches import surfaces_from_scene
    from shadelab.scene.cornell import cornell_box
    P = subdivide(surfaces_from_scene(cornell_box(closed=True)), count=count)
    F = point_form_factors(P)
    assert F.sum(axis=1).max() <= 1 + 1e-3
    G = P.area[:, None] * F
    assert np.abs(G - G.T).max() < 1e-9 * G.max()
    # closure only trims the estimate's overshoot: the mean row stays near 1
    assert F.sum(axis=1)[F.sum(axis=1) > 0.5].mean() > 0.97


def test_enforce_closure_matches_its_twin_and_keeps_reciprocity():
    from shadelab.radiosity.point import enforce_closure
    rng = np.random.default_rng(3)
    A = rng.uniform(0.5, 2.0, 40)
    G = rng.uniform(0, 0.06, (40, 40))
    G = G + G.T
    np.fill_diagonal(G, 0)
    F = G / A[:, None]
    want = reference.enforce_closure(F)
    got = enforce_closure(F.copy())
    assert np.abs(got - want).max() < 1e-12
    assert got.sum(axis=1).max() <= 1 + 1e-9
    Gs = A[:, None] * got
    assert np.abs(Gs - Gs.T).max() < 1e-12
    under = F.sum(axis=1) < 0.5                  # rows well below 1 only lose what
    assert np.all(got[under].sum(axis=1) <= F[under].sum(axis=1))   # their partners do
