"""The BVH against brute force, and meshes with interpolated normals against the analytic sphere."""

import numpy as np

from shadelab.raytrace import render
from shadelab.raytrace.bvh import STACK, build_bvh, closest_hit
from shadelab.scene import Camera, Material, PointLight, Scene
from shadelab.scene.primitives import uv_sphere
from shadelab.scene.shapes import Sphere


def _brute(v, f, o, d):
    """Distance of one ray to every triangle, inf for a miss (Moller-Trumbore in NumPy, float64)."""
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    e1, e2 = b - a, c - a
    p = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, p)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1 / det
        s = o - a
        u = np.einsum("ij,ij->i", s, p) * inv
        q = np.cross(s, e1)
        w = (q @ d) * inv
        t = np.einsum("ij,ij->i", e2, q) * inv
    ok = (det != 0) & (u >= 0) & (w >= 0) & (u + w <= 1) & (t > 1e-9)
    return np.where(ok, t, np.inf)


def test_closest_hit_matches_brute_force_on_a_triangle_soup():
    rng = np.random.default_rng(3)
    centers = rng.uniform(-1, 1, (3000, 3))
    v = (centers[:, None, :] + rng.normal(scale=0.05, size=(3000, 3, 3))).reshape(-1, 3)
    f = np.arange(len(v)).reshape(-1, 3)
    bvh = build_bvh(v, f)
    assert bvh.depth() < 40
    assert sorted(bvh.order) == list(range(3000))
    stack, tstack = np.empty(STACK, np.int32), np.empty(STACK)
    hits = 0
    for _ in range(300):
        o = rng.uniform(-3, 3, 3)
        d = rng.uniform(-0.5, 0.5, 3) - o
        d /= np.linalg.norm(d)
        t, k, _, _ = closest_hit(bvh.nodes, bvh.node_ints, bvh.tris, *o, *d, 1e-9, np.inf, stack, tstack)
        all_t = _brute(v, f, o, d)
        ref = all_t.min()
        if np.isfinite(ref):
            hits += 1
            assert abs(t - ref) < 1e-5 * max(1, ref)
            assert bvh.order[k] == np.argmin(all_t)
        else:
            assert k == -1
    assert hits > 100


def test_degenerate_inputs_build():
    same = np.zeros((30, 3))
    bvh = build_bvh(same, np.arange(30).reshape(-1, 3))
    assert len(bvh) == 10
    assert len(build_bvh(np.zeros((0, 3)), np.zeros((0, 3), int))) == 0


def test_interpolated_normals_approach_the_analytic_sphere():
    def scene(shape):
        s = Scene(Camera(eye=(0, 0, 4), fov=40), [PointLight((3, 3, 5))])
        s.add(shape, Material(diffuse=(0.8, 0.6, 0.4), specular=0.5, shininess=20))
        return s
    exact = render(scene(Sphere()), 64, 48)
    mesh = render(scene(uv_sphere(1.0, 256, 128)), 64, 48)
    both = exact.coverage & mesh.coverage
    assert (exact.coverage != mesh.coverage).sum() <= 8          # silhouette pixels only
    diff = np.abs(exact.color[both] - mesh.color[both])
    assert diff.max() < 0.02 and diff.mean() < 1e-3
    assert mesh.info["triangles"] == 2 * 256 * 127
