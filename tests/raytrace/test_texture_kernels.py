"""The ray tracer's texture helpers against their NumPy references (texture.bump, uv_at)."""

import numpy as np

from shadelab.raytrace.compile import (
    P_C,
    P_N,
    P_R,
    P_TYPE,
    P_U,
    P_V,
    PRIM_WIDTH,
    T_PLANE,
    T_RECT,
    T_SPHERE,
)
from shadelab.raytrace.kernels import bump_normal, hit_uv
from shadelab.scene.shapes import Plane, Sphere
from shadelab.texture import Texture
from shadelab.texture import bump as B
from shadelab.texture.image import pack, pack_many

RNG = np.random.default_rng(7)


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def test_bump_normal_kernel_equals_the_numpy_reference():
    height = Texture.from_array(RNG.random((16, 16)).astype(np.float32), min_filter="LINEAR")
    normal = Texture.from_array(RNG.random((8, 8, 3)).astype(np.float32), min_filter="LINEAR")
    texels, levels, params = pack_many([height, normal])
    k = 50
    n = _unit(RNG.normal(size=(k, 3)))
    Ps, Pt = RNG.normal(size=(k, 3)), RNG.normal(size=(k, 3))
    s, t = RNG.random(k), RNG.random(k)
    lam = np.zeros(k)
    hs, ht = B.height_gradient(pack(height, "REPLACE"), (16, 16), s, t, lam)
    want_h = B.perturb_height(n, Ps, Pt, hs, ht, 0.3)
    want_n = B.perturb_normal_map(n, Ps, Pt, B.sample_at(pack(normal, "REPLACE"), s, t, lam)[:, :3])
    for i in range(k):
        got = bump_normal(texels, levels, params, 0, 1, 0.3, s[i], t[i], 0.0, *n[i], *Ps[i], *Pt[i])
        np.testing.assert_allclose(got, want_h[i], atol=1e-12)
        got = bump_normal(texels, levels, params, 1, 2, 1.0, s[i], t[i], 0.0, *n[i], *Ps[i], *Pt[i])
        np.testing.assert_allclose(got, want_n[i], atol=1e-12)


def test_hit_uv_of_analytic_shapes_equals_uv_at():
    corners = np.zeros((1, 30), np.float32)
    sphere = np.zeros((1, PRIM_WIDTH))
    sphere[0, P_TYPE], sphere[0, P_C:P_C + 3], sphere[0, P_R] = T_SPHERE, (1, 2, 3), 2.0
    g = _unit(RNG.normal(size=(20, 3)))
    want = Sphere.uv_at(g)
    for gi, w in zip(g, want):
        p = np.array([1, 2, 3]) + 2.0 * gi
        s, t, *tangents = hit_uv(1, 0, sphere, corners, *p, 0.0, 0.0)
        np.testing.assert_allclose((s, t), w, atol=1e-12)
        # the analytic tangents: dP/ds x dP/dt is the outward normal
        Ps, Pt = np.array(tangents[:3]), np.array(tangents[3:])
        assert np.dot(np.cross(Ps, Pt), gi) > 0
        # finite differences of the parametrisation agree with them
        eps = 1e-6
        phi, theta = 2 * np.pi * s, np.pi * (1 - t)

        def P(a, b):
            return np.array([1, 2, 3]) + 2.0 * np.array([np.sin(b) * np.cos(a), np.cos(b),
                                                         -np.sin(b) * np.sin(a)])
        dPs = (P(phi + 2 * np.pi * eps, theta) - P(phi - 2 * np.pi * eps, theta)) / (2 * eps)
        dPt = (P(phi, theta - np.pi * eps) - P(phi, theta + np.pi * eps)) / (2 * eps)
        np.testing.assert_allclose(Ps, dPs, atol=1e-5)
        np.testing.assert_allclose(Pt, dPt, atol=1e-5)
    for size in (None, (3.0, 2.0)):
        plane = Plane(point=(0.5, -1, 2), normal=(0.3, 1, -0.2), size=size)
        u, v = (np.asarray(a) for a in plane.axes)
        row = np.zeros((1, PRIM_WIDTH))
        row[0, P_C:P_C + 3], row[0, P_N:P_N + 3] = plane.point, plane.normal
        if size is None:
            row[0, P_TYPE], row[0, P_U:P_U + 3], row[0, P_V:P_V + 3] = T_PLANE, u, v
        else:
            row[0, P_TYPE] = T_RECT
            row[0, P_U:P_U + 3], row[0, P_V:P_V + 3] = u * size[0] / 2, v * size[1] / 2
        pts = np.asarray(plane.point) + RNG.normal(size=(10, 1)) * u + RNG.normal(size=(10, 1)) * v
        for p, w in zip(pts, plane.uv_at(pts)):
            s, t, *_ = hit_uv(1, 0, row, corners, *p, 0.0, 0.0)
            np.testing.assert_allclose((s, t), w, atol=1e-12)


def test_pack_many_samples_each_texture_as_pack_does():
    a = Texture.from_array(RNG.integers(0, 256, (8, 4, 3)).astype(np.uint8), mipmaps=True,
                           min_filter="LINEAR_MIPMAP_LINEAR")
    b = Texture.from_array(RNG.random((5, 7)).astype(np.float32), min_filter="NEAREST",
                           wrap_s="MIRRORED_REPEAT")
    texels, levels, params = pack_many([a, b])
    s, t, lam = RNG.random(30) * 3 - 1, RNG.random(30) * 3 - 1, RNG.random(30) * 4 - 1
    for k, tex in enumerate((a, b)):
        np.testing.assert_array_equal(B.sample_at((texels, levels, params[k]), s, t, lam),
                                      B.sample_at(pack(tex), s, t, lam))
