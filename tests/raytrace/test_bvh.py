"""The BVH against brute force, and meshes with interpolated normals against the analytic sphere."""

import numpy as np

from shadelab.raytrace import render
from shadelab.raytrace.bvh import STACK, STACK4, build_bvh, closest_hit, closest_hit4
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


def _wide_hit(bvh, o, d, tmax=np.inf):
    w = bvh.wide
    scratch = (np.empty(STACK4, np.int32), np.empty(STACK4, np.int32), np.empty(STACK4, np.float32),
               np.empty(4, np.float32))
    f = np.float32
    return closest_hit4(w, w.view(np.int32), bvh.tris, *map(f, o), *map(f, d), f(tmax), *scratch)


def test_wide_bvh_covers_every_triangle_once_inside_its_parents():
    rng = np.random.default_rng(5)
    v = rng.uniform(-1, 1, (2000, 3, 3))
    bvh = build_bvh(v.reshape(-1, 3), np.arange(3 * len(v)).reshape(-1, 3))
    w = bvh.wide
    wi = w.view(np.int32)
    assert len(w) < len(bvh.nodes) / 2
    seen = np.zeros(len(bvh), int)
    stack = [(0, np.array([-np.inf] * 3), np.array([np.inf] * 3))]
    while stack:
        q, plo, phi = stack.pop()
        for c in range(4):
            cnt = wi[q, 28 + c]
            if cnt < 0:
                continue
            lo, hi = w[q, [c, 4 + c, 8 + c]], w[q, [12 + c, 16 + c, 20 + c]]
            assert np.all(lo >= plo) and np.all(hi <= phi)
            if cnt > 0:
                k = slice(wi[q, 24 + c], wi[q, 24 + c] + cnt)
                seen[k] += 1
                pts = v[bvh.order[k]].reshape(-1, 3).astype(np.float32)
                assert np.all(pts >= lo) and np.all(pts <= hi)
            else:
                stack.append((wi[q, 24 + c], lo, hi))
    assert np.all(seen == 1)


def test_wide_closest_hit_matches_brute_force():
    rng = np.random.default_rng(4)
    centers = rng.uniform(-1, 1, (3000, 3))
    v = (centers[:, None, :] + rng.normal(scale=0.05, size=(3000, 3, 3))).reshape(-1, 3)
    f = np.arange(len(v)).reshape(-1, 3)
    bvh = build_bvh(v, f)
    hits = 0
    for i in range(400):
        o = rng.uniform(-3, 3, 3) if i % 2 else rng.uniform(-0.5, 0.5, 3)   # outside and inside
        d = rng.uniform(-0.5, 0.5, 3) - o if i % 2 else rng.normal(size=3)
        if i % 7 == 0:
            d[i % 3] = 0.0                                                # axis-parallel planes
        d /= np.linalg.norm(d)
        t, k, u, w = _wide_hit(bvh, o, d)
        all_t = _brute(v, f, o, d)
        ref = all_t.min()
        if np.isfinite(ref):
            hits += 1
            assert abs(t - ref) < 1e-5 * max(1, ref)
            assert bvh.order[k] == np.argmin(all_t)
            a, e1, e2 = v[f[bvh.order[k]]][0], *(v[f[bvh.order[k]]][1:] - v[f[bvh.order[k]]][0])
            assert np.allclose(a + u * e1 + w * e2, o + t * d, atol=1e-4)
            t2, k2, _, _ = _wide_hit(bvh, o, d, ref * 0.999)     # tmax cuts the hit off
            assert k2 == -1 or all_t[bvh.order[k2]] < ref * 0.999
        else:
            assert k == -1
    assert hits > 150


def test_wide_bvh_of_tiny_and_empty_meshes():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    one = build_bvh(v, [[0, 1, 2]])
    t, k, _, _ = _wide_hit(one, (0.2, 0.2, 1.0), (0, 0, -1.0))
    assert k == 0 and abs(t - 1) < 1e-6
    assert _wide_hit(one, (2.0, 2.0, 1.0), (0, 0, -1.0))[1] == -1
    empty = build_bvh(np.zeros((0, 3)), np.zeros((0, 3), int))
    assert _wide_hit(empty, (0, 0, 1.0), (0, 0, -1.0))[1] == -1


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
