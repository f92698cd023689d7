"""Primitives: normals, orientation, topology and counts; trimesh as the outside oracle."""

import numpy as np
import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab.scene import Mesh
from shadelab.scene import primitives as P
from shadelab.scene.teapot_data import PATCHES, VERTICES


def weld(mesh):
    """Merge vertices at equal positions (drops normals): the surface's topology."""
    _, first, inv = np.unique(np.round(mesh.vertices, 9), axis=0, return_index=True,
                              return_inverse=True)
    return mesh.vertices[first], inv.reshape(-1)[mesh.faces]


def edge_uses(faces):
    """How often each undirected edge is used, and each directed edge."""
    e = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    _, undirected = np.unique(np.sort(e, 1), axis=0, return_counts=True)
    _, directed = np.unique(e, axis=0, return_counts=True)
    return undirected, directed


ALL = {
    "uv_sphere": lambda: P.uv_sphere(),
    "icosphere": lambda: P.icosphere(),
    "torus": lambda: P.torus(),
    "cube": lambda: P.cube(),
    "plane": lambda: P.plane(divisions=3),
    "grid": lambda: P.grid(),
    "cylinder": lambda: P.cylinder(),
    "cylinder_open": lambda: P.cylinder(caps=False),
    "cone": lambda: P.cone(),
    "teapot": lambda: P.teapot(),
}

# primitives whose surface is closed (after welding the crease copies)
CLOSED = {"uv_sphere": 2, "icosphere": 2, "torus": 0, "cube": 2, "cylinder": 2, "cone": 2}


@pytest.mark.parametrize("name", ALL)
def test_unit_normals_and_ccw_faces(name):
    m = ALL[name]()
    assert m.normals is not None and np.all(np.isfinite(m.normals))
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-12)
    # counter-clockwise faces: the geometric normal agrees with the vertex normals
    agree = np.einsum("ij,ij->i", m.face_normals, m.normals[m.faces].mean(1))
    assert np.all(agree > 0), f"{name}: {np.sum(agree <= 0)} faces wound against their normals"
    assert np.all(m.areas > 0)


@pytest.mark.parametrize("name", ["uv_sphere", "icosphere", "cube", "cylinder", "cone"])
def test_normals_point_outward_from_centre(name):
    m = ALL[name]()
    c = m.vertices[m.faces].mean(1)
    assert np.all(np.einsum("ij,ij->i", m.face_normals, c) > 0)


def test_torus_normals_point_away_from_the_tube_centre():
    R = 1.0
    m = P.torus(major=R, minor=0.25)
    v = m.vertices
    ring = v * [1, 0, 1]
    ring = ring / np.linalg.norm(ring, axis=1, keepdims=True) * R
    np.testing.assert_allclose(m.normals, (v - ring) / 0.25, atol=1e-12)


@pytest.mark.parametrize("name", CLOSED)
def test_closed_surfaces_have_no_boundary_and_the_right_euler_characteristic(name):
    m = ALL[name]()
    v, f = weld(m)
    undirected, directed = edge_uses(f)
    assert np.all(undirected == 2), "every edge shared by exactly two faces"
    assert np.all(directed == 1), "neighbours traverse their edge in opposite directions"
    E = len(undirected)
    assert len(v) - E + len(f) == CLOSED[name]
    tm = trimesh.Trimesh(v, f, process=False)         # outside oracle
    assert tm.is_watertight and tm.is_winding_consistent
    assert tm.euler_number == CLOSED[name]
    assert tm.volume > 0                              # outward, not inward, faces


def test_uv_sphere_and_torus_are_closed_without_welding():
    for m in (P.uv_sphere(), P.torus(), P.icosphere()):
        undirected, directed = edge_uses(m.faces)
        assert np.all(undirected == 2) and np.all(directed == 1)


def test_triangle_and_vertex_counts():
    assert len(P.uv_sphere(segments=10, rings=7)) == 2 * 10 * 6
    assert len(P.uv_sphere(segments=10, rings=7).vertices) == 2 + 10 * 6
    for k in range(4):
        m = P.icosphere(subdivisions=k)
        assert len(m) == 20 * 4 ** k and len(m.vertices) == 10 * 4 ** k + 2
    assert len(P.torus(major_segments=9, minor_segments=5)) == 90
    assert len(P.cube()) == 12 and len(P.cube().vertices) == 24
    assert len(P.plane(divisions=4)) == 32 and len(P.plane(divisions=4).vertices) == 25
    assert len(P.cylinder(segments=7)) == 28 and len(P.cylinder(segments=7, caps=False)) == 14
    assert len(P.cone(segments=7)) == 14 and len(P.cone(segments=7, cap=False)) == 7
    for k in (2, 3, 8):
        assert len(P.teapot(subdivisions=k)) == 64 * k * k - 8 * k


def test_cube_has_flat_normals_per_face():
    m = P.cube(size=3.0)
    assert np.abs(m.vertices).max() == 1.5
    for f in m.faces:
        n = m.normals[f]
        assert np.all(n == n[0]) and np.count_nonzero(n[0]) == 1
    assert trimesh.Trimesh(*weld(m), process=False).volume == pytest.approx(27.0)


def test_plane_faces_up():
    m = P.plane(size=(4.0, 2.0), divisions=2)
    np.testing.assert_allclose(m.face_normals, [[0, 1, 0]] * len(m))
    np.testing.assert_allclose(np.ptp(m.vertices, axis=0), [4.0, 0.0, 2.0])


def test_cylinder_rim_vertices_are_duplicated_with_their_own_normals():
    s = 16
    m = P.cylinder(radius=1.0, height=2.0, segments=s)
    top = np.isclose(m.vertices[:, 1], 1.0) & np.isclose(np.linalg.norm(m.vertices[:, [0, 2]], axis=1), 1.0)
    assert top.sum() == 2 * s                         # one copy for the side, one for the cap
    n = m.normals[top]
    side = np.isclose(n[:, 1], 0.0)
    cap = np.isclose(n[:, 1], 1.0)
    assert side.sum() == s and cap.sum() == s
    np.testing.assert_allclose(n[side], m.vertices[top][side] * [1, 0, 1], atol=1e-12)
    # one position, two normals: the rim is a crease
    _, counts = np.unique(np.round(m.vertices[top], 9), axis=0, return_counts=True)
    assert np.all(counts == 2)


def test_cone_normals_are_analytic():
    r, h = 1.0, 2.0
    m = P.cone(radius=r, height=h, segments=64, cap=False)
    base = np.isclose(m.vertices[:, 1], -h / 2)
    v, n = m.vertices[base], m.normals[base]
    # the slant normal makes the angle atan(r/h) with the horizontal
    np.testing.assert_allclose(n[:, 1], r / np.hypot(r, h), atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", n * [1, 0, 1], v), h / np.hypot(r, h), atol=1e-12)


def test_smooth_normals_agree_with_trimesh_vertex_normals():
    """Analytic normals against trimesh's averaged normals on fine tessellations."""
    for m, tol in ((P.uv_sphere(segments=128, rings=64), 2e-3), (P.icosphere(subdivisions=4), 1e-3),
                   (P.torus(major_segments=128, minor_segments=64), 2e-3)):
        tm = trimesh.Trimesh(m.vertices, m.faces, process=False)
        cos = np.einsum("ij,ij->i", tm.vertex_normals, m.normals)
        assert cos.min() > 1 - tol


def test_sphere_volume_converges_to_four_thirds_pi_r_cubed():
    r = 1.5
    errors = []
    for s in (16, 64, 256):
        tm = trimesh.Trimesh(*(lambda m: (m.vertices, m.faces))(P.uv_sphere(r, s, s // 2)), process=False)
        errors.append(abs(tm.volume - 4 / 3 * np.pi * r ** 3))
    assert errors[0] > errors[1] > errors[2] and errors[2] < 1e-3 * 4 / 3 * np.pi * r ** 3


@settings(max_examples=25, deadline=None)
@given(st.integers(3, 40), st.integers(2, 30), st.floats(0.1, 10.0))
def test_uv_sphere_any_tessellation(segments, rings, radius):
    m = P.uv_sphere(radius, segments, rings)
    assert len(m) == 2 * segments * (rings - 1)
    np.testing.assert_allclose(np.linalg.norm(m.vertices, axis=1), radius, rtol=1e-12)
    np.testing.assert_allclose(m.normals, m.vertices / radius, atol=1e-12)
    undirected, directed = edge_uses(m.faces)
    assert np.all(undirected == 2) and np.all(directed == 1)


# the build time of the 2M-triangle sphere is measured by python -m benchmarks.scene
@pytest.mark.parametrize("n", [20_000, 200_000, 2_000_000])
def test_sphere_with_triangles_hits_the_count(n):
    assert abs(len(P.sphere_with_triangles(n)) - n) < 0.01 * n


def test_bad_parameters_are_clear_errors():
    with pytest.raises(ValueError, match=r"segments: expected an integer >= 3, got 2"):
        P.uv_sphere(segments=2)
    with pytest.raises(ValueError, match=r"radius: expected a number > 0"):
        P.cylinder(radius=-1)
    with pytest.raises(ValueError, match=r"minor: expected less than major"):
        P.torus(major=1, minor=1)
    with pytest.raises(ValueError, match=r"rings: expected an integer"):
        P.uv_sphere(rings=2.5)


def test_primitives_record_how_they_were_made():
    assert P.uv_sphere().source == {"mesh": "uv_sphere"}
    assert P.uv_sphere(segments=8, radius=2).source == {"mesh": "uv_sphere", "segments": 8, "radius": 2}
    assert P.plane((1, 2)).source == {"mesh": "plane", "size": [1, 2]}
    assert P.teapot(4).source == {"mesh": "teapot", "subdivisions": 4}


# --- the teapot ------------------------------------------------------------------------------

def test_teapot_table_is_newells():
    V, Pt = np.asarray(VERTICES), np.asarray(PATCHES)
    assert V.shape == (306, 3) and Pt.shape == (32, 16) and Pt.max() == 305
    C = V[Pt].reshape(32, 4, 4, 3)
    # body, lid and bottom come in four quarters, each the last turned 90 degrees about z
    for g in (0, 4, 8, 20, 24, 28):
        for i in range(4):
            a, b = C[g + i], C[g + (i + 1) % 4]
            turned = [np.stack([s * a[..., 1], -s * a[..., 0], a[..., 2]], -1) for s in (1, -1)]
            assert min(np.abs(t - b).max() for t in turned) == 0.0
    # handle and spout: the second patch of each pair mirrors the first in y
    for g in (12, 14, 16, 18):
        np.testing.assert_array_equal((C[g] * [1, -1, 1])[:, ::-1], C[g + 1])


def test_teapot_placement_matches_glut():
    m = P.teapot()
    lo, hi = m.vertices.min(0), m.vertices.max(0)
    np.testing.assert_allclose([lo[1], hi[1]], [-0.75, 0.825], atol=1e-12)   # 0.5 (z - 1.5)
    np.testing.assert_allclose([lo[0], lo[2], hi[2]], [-1.5, -1.0, 1.0], atol=1e-12)
    assert 1.70 < hi[0] < 1.72                                               # spout tip
    big = P.teapot(size=2.0)
    np.testing.assert_allclose(big.vertices.max(0)[1], 1.65, atol=1e-12)


@pytest.mark.parametrize("k", [1, 2, 8, 20])
def test_teapot_normals_never_nan_even_at_the_poles(k):
    m = P.teapot(subdivisions=k)
    assert np.all(np.isfinite(m.normals))
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-9)
    knob = np.argmax(m.vertices[:, 1])
    bottom = np.isclose(m.vertices[:, 1], -0.75) & (np.linalg.norm(m.vertices[:, [0, 2]], axis=1) < 1e-9)
    np.testing.assert_allclose(m.normals[knob], [0, 1, 0], atol=1e-6)
    assert bottom.sum() == 1
    np.testing.assert_allclose(m.normals[bottom][0], [0, -1, 0], atol=1e-6)


def test_teapot_body_normals_point_outward():
    m = P.teapot(subdivisions=10)
    v, n = m.vertices, m.normals
    r = np.linalg.norm(v[:, [0, 2]], axis=1)
    body = (np.abs(v[:, 0]) < 0.7) & (v[:, 1] > -0.65) & (v[:, 1] < 0.4) & (r > 0.5)
    assert body.sum() > 100
    radial = np.einsum("ij,ij->i", n[body][:, [0, 2]], v[body][:, [0, 2]]) / r[body]
    assert radial.min() > 0


def test_teapot_normals_match_the_surface():
    """Patch-derivative normals against trimesh's averaged normals of a fine tessellation."""
    m = P.teapot(subdivisions=24)
    tm = trimesh.Trimesh(m.vertices, m.faces, process=False)
    cos = np.einsum("ij,ij->i", tm.vertex_normals, m.normals)
    # unwelded patch seams and the lip creases differ; the rest agrees closely
    assert np.median(cos) > 0.9999 and np.mean(cos > 0.99) > 0.97


def test_fully_degenerate_patch_gives_zero_normals_not_nan():
    C = np.zeros((1, 4, 4, 3))
    m = P.bezier_patches(C, 3)
    assert np.all(np.isfinite(m.normals)) and len(m) == 0


# --- crease splitting (Mesh.with_normals) on a cube ---------------------------------------------

def test_crease_angle_splits_a_welded_cube():
    v, f = weld(P.cube())
    cube = Mesh(v, f)
    assert len(cube.vertices) == 8
    sharp = cube.with_normals(30.0)
    smooth = cube.with_normals(180.0)
    assert len(sharp.vertices) == 24
    assert len(smooth.vertices) == 8
    # sharp normals are the face normals; smooth ones the corner diagonals
    np.testing.assert_allclose(np.abs(sharp.normals).max(1), 1.0, atol=1e-12)
    np.testing.assert_allclose(np.abs(smooth.normals), 1 / np.sqrt(3), atol=1e-12)
    tm = trimesh.Trimesh(v, f, process=False)
    np.testing.assert_allclose(smooth.normals, tm.vertex_normals, atol=1e-9)
