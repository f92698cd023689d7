"""Ray casting against a triangle mesh behind one interface, with two engines.

``RayCaster(vertices, faces, engine="shadelab")`` builds our SAH BVH;
``engine="embree"`` uses Intel Embree through ``embreex`` when it is
installed. Both answer :meth:`RayCaster.intersect` with the same arrays, so
the benchmark measures them on equal terms. The Whitted integrator itself
runs inside Numba and uses our BVH: Embree cannot be called from Numba code,
and on this machine our traversal is the faster one (``benchmarks/raytrace.py``).
"""

from __future__ import annotations

import math
import time

import numpy as np
from numba import njit, prange

from .bvh import STACK, build_bvh, closest_hit
from .kernels import borrowed

__all__ = ["RayCaster", "embree_available", "camera_rays"]


def embree_available() -> bool:
    try:
        import embreex.rtcore_scene  # noqa: F401
    except Exception:
        return False
    return True


@njit(cache=True, parallel=True)
def _intersect(nodes, ints, tris, O, D, tmax, t_out, k_out, chunk):
    n = O.shape[0]
    nchunks = (n + chunk - 1) // chunk
    for c in prange(nchunks):
        _intersect_chunk(nodes, ints, tris, O, D, tmax, t_out, k_out, c * chunk, min(n, (c + 1) * chunk))


@njit(cache=True)
def _intersect_chunk(nodes, ints, tris, O, D, tmax, t_out, k_out, lo, hi):
    stack = np.empty(STACK, np.int32)
    tstack = np.empty(STACK)
    bn, bi, bt = borrowed(nodes), borrowed(ints), borrowed(tris)
    for i in range(lo, hi):
        t, k, u, v = closest_hit(bn, bi, bt, O[i, 0], O[i, 1], O[i, 2],
                                 D[i, 0], D[i, 1], D[i, 2], 0.0, tmax, stack, tstack)
        t_out[i] = t if k >= 0 else np.inf
        k_out[i] = k


@njit(cache=True, parallel=True)
def _cast_camera(nodes, ints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out, k_out):
    """Primary rays through pixel centres, generated in the kernel, 8 x 8 tiles."""
    tiles_x = (width + 7) // 8
    n_tiles = tiles_x * ((height + 7) // 8)
    for tile in prange(n_tiles):
        _camera_tile(nodes, ints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out,
                     k_out, tile, tiles_x)


@njit(cache=True)
def _camera_tile(nodes, ints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out, k_out,
                 tile, tiles_x):
    stack = np.empty(STACK, np.int32)
    tstack = np.empty(STACK)
    bn, bi, bt = borrowed(nodes), borrowed(ints), borrowed(tris)
    x0 = (tile % tiles_x) * 8
    y0 = (tile // tiles_x) * 8
    for y in range(y0, min(y0 + 8, height)):
        b = (1.0 - 2.0 * (y + 0.5) / height) * tan_y
        for x in range(x0, min(x0 + 8, width)):
            a = (2.0 * (x + 0.5) / width - 1.0) * tan_y * aspect
            dx = f[0] + a * s[0] + b * u[0]
            dy = f[1] + a * s[1] + b * u[1]
            dz = f[2] + a * s[2] + b * u[2]
            dl = math.sqrt(dx * dx + dy * dy + dz * dz)
            t, k, _, _ = closest_hit(bn, bi, bt, eye[0], eye[1], eye[2], dx / dl, dy / dl,
                                     dz / dl, 0.0, np.inf, stack, tstack)
            t_out[y, x] = t if k >= 0 else np.inf
            k_out[y, x] = order[k] if k >= 0 else -1


def camera_rays(camera, width, height):
    """Origins and unit directions (H*W, 3) float32 through pixel centres, top row first."""
    m = camera.view_matrix()
    s, u, f = m[0, :3], m[1, :3], -m[2, :3]
    ty = math.tan(math.radians(camera.fov) / 2)
    asp = camera.aspect or width / height
    a = (2 * (np.arange(width) + 0.5) / width - 1) * ty * asp
    b = (1 - 2 * (np.arange(height) + 0.5) / height) * ty
    A, B = np.meshgrid(a, b)
    d = f + A[..., None] * s + B[..., None] * u
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    o = np.broadcast_to(np.asarray(camera.eye), d.shape)
    return (np.ascontiguousarray(o.reshape(-1, 3), np.float32),
            np.ascontiguousarray(d.reshape(-1, 3), np.float32))


class RayCaster:
    """Nearest-hit queries on one triangle mesh.

    vertices : (n, 3), faces : (m, 3) int; engine : "shadelab" or "embree".
    ``build_s`` is the acceleration structure's build time in seconds.
    """

    def __init__(self, vertices, faces, engine: str = "shadelab"):
        self.engine = engine
        v = np.asarray(vertices, dtype=np.float64)
        f = np.asarray(faces, dtype=np.int64)
        t0 = time.perf_counter()
        if engine == "shadelab":
            self.bvh = build_bvh(v, f)
        elif engine == "embree":
            from embreex import rtcore_scene
            from embreex.mesh_construction import TriangleMesh
            self._scene = rtcore_scene.EmbreeScene()
            TriangleMesh(self._scene, np.ascontiguousarray(v[f], dtype=np.float32))
            # Embree builds lazily on the first query: make it build now
            self._scene.run(np.zeros((1, 3), np.float32), np.ones((1, 3), np.float32), output=1)
        else:
            raise ValueError(f"engine: expected 'shadelab' or 'embree', got {engine!r}")
        self.build_s = time.perf_counter() - t0

    def intersect(self, origins, directions, tmax: float = np.inf):
        """(t, triangle) per ray: distance along the unit direction (inf for a
        miss) and the input face index (-1 for a miss)."""
        O = np.ascontiguousarray(origins, dtype=np.float32).reshape(-1, 3)
        D = np.ascontiguousarray(directions, dtype=np.float32).reshape(-1, 3)
        if self.engine == "embree":
            res = self._scene.run(O, D, output=1)
            k = np.asarray(res["primID"], dtype=np.int64)
            t = np.where(k >= 0, np.asarray(res["tfar"], dtype=np.float64), np.inf)
            return t, k
        t = np.empty(len(O))
        k = np.empty(len(O), np.int64)
        _intersect(self.bvh.nodes, self.bvh.node_ints, self.bvh.tris, O, D, float(tmax), t, k, 64)
        hit = k >= 0
        k[hit] = self.bvh.order[k[hit]]
        return t, k

    def cast_camera(self, camera, width, height):
        """Primary rays of a perspective camera generated inside the kernel:
        (t, triangle) arrays of shape (H, W). Our engine only."""
        if self.engine != "shadelab":
            return self.intersect(*camera_rays(camera, width, height))
        m = camera.view_matrix()
        t = np.empty((height, width))
        k = np.empty((height, width), np.int64)
        _cast_camera(self.bvh.nodes, self.bvh.node_ints, self.bvh.tris, self.bvh.order,
                     np.asarray(camera.eye, np.float64), m[0, :3].copy(), m[1, :3].copy(),
                     -m[2, :3].copy(), math.tan(math.radians(camera.fov) / 2),
                     camera.aspect or width / height, width, height, t, k)
        return t, k
