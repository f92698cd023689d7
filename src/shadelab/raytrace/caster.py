"""Ray casting against a triangle mesh behind one interface, with two engines.

``RayCaster(vertices, faces, engine="shadelab")`` builds our SAH BVH and
casts on its 4-wide collapse (``bvh.closest_hit4``);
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

from .bvh import F32_INF, STACK, STACK4, build_bvh, closest_hit4
from .kernels import borrowed

__all__ = ["RayCaster", "camera_rays", "embree_available"]


def embree_available() -> bool:
    try:
        import embreex.rtcore_scene  # noqa: F401
    except (ImportError, OSError):
        return False
    return True


@njit(cache=True, parallel=True)
def _intersect(wide, wints, tris, O, D, tmax, t_out, k_out, chunk):
    n = O.shape[0]
    nchunks = (n + chunk - 1) // chunk
    for c in prange(nchunks):
        _intersect_chunk(wide, wints, tris, O, D, tmax, t_out, k_out, c * chunk,
                         min(n, (c + 1) * chunk))


@njit(cache=True)
def _intersect_chunk(wide, wints, tris, O, D, tmax, t_out, k_out, lo, hi):
    sref = np.empty(STACK4, np.int32)
    scnt = np.empty(STACK4, np.int32)
    st = np.empty(STACK4, np.float32)
    tn = np.empty(4, np.float32)
    # borrowed views: the inlined per-ray traversal passes them without reference counting
    bw, bi, bt = borrowed(wide), borrowed(wints), borrowed(tris)
    b_ref, b_cnt, b_st, b_tn = borrowed(sref), borrowed(scnt), borrowed(st), borrowed(tn)
    tm = np.float32(tmax)
    for i in range(lo, hi):
        t, k, _, _ = closest_hit4(bw, bi, bt, O[i, 0], O[i, 1], O[i, 2], D[i, 0], D[i, 1], D[i, 2],
                                  tm, b_ref, b_cnt, b_st, b_tn)
        t_out[i] = t if k >= 0 else np.inf
        k_out[i] = k


@njit(cache=True, parallel=True)
def _cast_camera(wide, wints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out, k_out):
    """Primary rays through pixel centres, generated in the kernel, 8 x 8 tiles."""
    tiles_x = (width + 7) // 8
    n_tiles = tiles_x * ((height + 7) // 8)
    for tile in prange(n_tiles):
        _camera_tile(wide, wints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out,
                     k_out, tile, tiles_x)


@njit(cache=True)
def _camera_tile(wide, wints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out, k_out,
                 tile, tiles_x):
    sref = np.empty(STACK4, np.int32)
    scnt = np.empty(STACK4, np.int32)
    st = np.empty(STACK4, np.float32)
    tn = np.empty(4, np.float32)
    bw, bi, bt = borrowed(wide), borrowed(wints), borrowed(tris)
    b_ref, b_cnt, b_st, b_tn = borrowed(sref), borrowed(scnt), borrowed(st), borrowed(tn)
    ox, oy, oz = np.float32(eye[0]), np.float32(eye[1]), np.float32(eye[2])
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
            t, k, _, _ = closest_hit4(bw, bi, bt, ox, oy, oz, np.float32(dx / dl),
                                      np.float32(dy / dl), np.float32(dz / dl), F32_INF,
                                      b_ref, b_cnt, b_st, b_tn)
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

    vertices : (n, 3), faces : (m, 3) int; engine : "shadelab", "embree" or
    "auto" (Embree when ``embreex`` is installed: for bulk ray arrays it beats
    our traversal on the 2-core machine this was measured on, see
    ``benchmarks/raytrace.py``; else ours). ``build_s`` is the acceleration
    structure's build time in seconds.
    """

    def __init__(self, vertices, faces, engine: str = "shadelab"):
        if engine == "auto":
            engine = "embree" if embree_available() else "shadelab"
        self.engine = engine
        v = np.asarray(vertices, dtype=np.float64)
        f = np.asarray(faces, dtype=np.int64)
        t0 = time.perf_counter()
        if engine == "shadelab":
            self.bvh = build_bvh(v, f)
            self.bvh.wide                   # the 4-wide nodes the casting kernels traverse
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
        w = self.bvh.wide
        _intersect(w, w.view(np.int32), self.bvh.tris, O, D, float(tmax), t, k, 64)
        hit = k >= 0
        k[hit] = self.bvh.order[k[hit]]
        return t, k

    def cast_camera(self, camera, width, height, packets: bool = True):
        """Primary rays of a perspective camera generated inside the kernel:
        (t, triangle) arrays of shape (H, W). Our engine only. ``packets``:
        4 x 4 rays traverse the binary BVH together (one node fetch for sixteen
        rays); else one ray at a time on the 4-wide BVH (``BVH.wide``), which
        is the faster of the two on a large mesh (``benchmarks/raytrace.py``)."""
        if self.engine != "shadelab":
            t, k = self.intersect(*camera_rays(camera, width, height))
            return t.reshape(height, width), k.reshape(height, width)
        m = camera.view_matrix()
        t = np.empty((height, width))
        k = np.empty((height, width), np.int64)
        if packets:
            kernel, nodes = _cast_camera_packets, self.bvh.nodes
        else:
            kernel, nodes = _cast_camera, self.bvh.wide
        kernel(nodes, nodes.view(np.int32), self.bvh.tris, self.bvh.order,
               np.asarray(camera.eye, np.float64), m[0, :3].copy(), m[1, :3].copy(),
               -m[2, :3].copy(), math.tan(math.radians(camera.fov) / 2),
               camera.aspect or width / height, width, height, t, k)
        return t, k


# ----------------------------------------------------------------------------- ray packets
PACKET = 4                     # 4 x 4 coherent camera rays traverse together
NP = PACKET * PACKET


@njit(cache=True, fastmath=True)
def _packet_boxes(nodes, k, ox, oy, oz, ix, iy, iz, tmax, tnear):
    """Entry distance of each packet ray into node ``k``'s box (inf for a miss);
    returns the smallest (inf when no ray hits). One loop over the rays, free
    of branches, so that LLVM vectorises it."""
    lx, ly, lz = nodes[k, 0], nodes[k, 1], nodes[k, 2]
    hx, hy, hz = nodes[k, 3], nodes[k, 4], nodes[k, 5]
    best = np.float32(np.inf)
    for r in range(NP):
        tx0 = (lx - ox) * ix[r]
        tx1 = (hx - ox) * ix[r]
        ty0 = (ly - oy) * iy[r]
        ty1 = (hy - oy) * iy[r]
        tz0 = (lz - oz) * iz[r]
        tz1 = (hz - oz) * iz[r]
        tn = max(max(min(tx0, tx1), min(ty0, ty1)), max(min(tz0, tz1), np.float32(0.0)))
        tf = min(min(max(tx0, tx1), max(ty0, ty1)), min(max(tz0, tz1), tmax[r]))
        t = tn if tn <= tf else np.float32(np.inf)
        tnear[r] = t
        best = min(best, t)
    return best


@njit(cache=True, fastmath=True)
def _packet_tris(tris, first, cnt, ox, oy, oz, dx, dy, dz, tmax, kbest):
    for k in range(first, first + cnt):
        v0x, v0y, v0z = tris[k, 0], tris[k, 1], tris[k, 2]
        e1x, e1y, e1z = tris[k, 3], tris[k, 4], tris[k, 5]
        e2x, e2y, e2z = tris[k, 6], tris[k, 7], tris[k, 8]
        sx, sy, sz = ox - v0x, oy - v0y, oz - v0z
        qx = sy * e1z - sz * e1y
        qy = sz * e1x - sx * e1z
        qz = sx * e1y - sy * e1x
        tq = e2x * qx + e2y * qy + e2z * qz
        for r in range(NP):
            px = dy[r] * e2z - dz[r] * e2y
            py = dz[r] * e2x - dx[r] * e2z
            pz = dx[r] * e2y - dy[r] * e2x
            det = e1x * px + e1y * py + e1z * pz
            inv = np.float32(1.0) / det
            u = (sx * px + sy * py + sz * pz) * inv
            v = (dx[r] * qx + dy[r] * qy + dz[r] * qz) * inv
            t = tq * inv
            ok = (det != 0) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0) & (t < tmax[r])
            tmax[r] = t if ok else tmax[r]
            kbest[r] = k if ok else kbest[r]


@njit(cache=True)
def _packet_tile(nodes, ints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out, k_out,
                 x0, y0, size):
    bn, bi, bt = borrowed(nodes), borrowed(ints), borrowed(tris)
    dx = np.empty(NP, np.float32)
    dy = np.empty(NP, np.float32)
    dz = np.empty(NP, np.float32)
    ix = np.empty(NP, np.float32)
    iy = np.empty(NP, np.float32)
    iz = np.empty(NP, np.float32)
    tmax = np.empty(NP, np.float32)
    kbest = np.empty(NP, np.int32)
    t0 = np.empty(NP, np.float32)
    t1 = np.empty(NP, np.float32)
    stack = np.empty(STACK, np.int32)
    tstack = np.empty(STACK, np.float32)
    # borrowed views: the per-node calls below pass them without reference counting
    dx, dy, dz, ix, iy, iz = (borrowed(dx), borrowed(dy), borrowed(dz), borrowed(ix), borrowed(iy),
                              borrowed(iz))
    tmax, kbest, t0, t1 = borrowed(tmax), borrowed(kbest), borrowed(t0), borrowed(t1)
    ox, oy, oz = np.float32(eye[0]), np.float32(eye[1]), np.float32(eye[2])
    for py0 in range(y0, min(y0 + size, height), PACKET):
        for px0 in range(x0, min(x0 + size, width), PACKET):
            for r in range(NP):
                x = min(px0 + r % PACKET, width - 1)
                y = min(py0 + r // PACKET, height - 1)
                a = (2.0 * (x + 0.5) / width - 1.0) * tan_y * aspect
                b = (1.0 - 2.0 * (y + 0.5) / height) * tan_y
                ddx = f[0] + a * s[0] + b * u[0]
                ddy = f[1] + a * s[1] + b * u[1]
                ddz = f[2] + a * s[2] + b * u[2]
                dl = math.sqrt(ddx * ddx + ddy * ddy + ddz * ddz)
                ddx, ddy, ddz = ddx / dl, ddy / dl, ddz / dl
                dx[r], dy[r], dz[r] = ddx, ddy, ddz
                ix[r] = 1.0 / ddx if abs(ddx) > 1e-30 else 1e30
                iy[r] = 1.0 / ddy if abs(ddy) > 1e-30 else 1e30
                iz[r] = 1.0 / ddz if abs(ddz) > 1e-30 else 1e30
                tmax[r] = np.inf
                kbest[r] = -1
            if _packet_boxes(bn, 0, ox, oy, oz, ix, iy, iz, tmax, t0) < np.inf:
                node = 0
                sp = 0
                while True:
                    cnt = bi[node, 7]
                    if cnt > 0:
                        _packet_tris(bt, bi[node, 6], cnt, ox, oy, oz, dx, dy, dz, tmax, kbest)
                    else:
                        c0 = bi[node, 6]
                        n0 = _packet_boxes(bn, c0, ox, oy, oz, ix, iy, iz, tmax, t0)
                        n1 = _packet_boxes(bn, c0 + 1, ox, oy, oz, ix, iy, iz, tmax, t1)
                        if n0 < np.inf and n1 < np.inf:
                            if n1 < n0:
                                stack[sp] = c0
                                tstack[sp] = n0
                                node = c0 + 1
                            else:
                                stack[sp] = c0 + 1
                                tstack[sp] = n1
                                node = c0
                            sp += 1
                            continue
                        if n0 < np.inf:
                            node = c0
                            continue
                        if n1 < np.inf:
                            node = c0 + 1
                            continue
                    # pop the next node some ray could still hit in front of its hit
                    tfar = tmax[0]
                    for r in range(1, NP):
                        tfar = max(tfar, tmax[r])
                    found = False
                    while sp > 0:
                        sp -= 1
                        if tstack[sp] < tfar:
                            node = stack[sp]
                            found = True
                            break
                    if not found:
                        break
            for r in range(NP):
                x = px0 + r % PACKET
                y = py0 + r // PACKET
                if x < width and y < height:
                    k = kbest[r]
                    t_out[y, x] = tmax[r] if k >= 0 else np.inf
                    k_out[y, x] = order[k] if k >= 0 else -1


@njit(cache=True, parallel=True)
def _cast_camera_packets(nodes, ints, tris, order, eye, s, u, f, tan_y, aspect, width, height,
                         t_out, k_out):
    size = 32
    tiles_x = (width + size - 1) // size
    n_tiles = tiles_x * ((height + size - 1) // size)
    for tile in prange(n_tiles):
        _packet_tile(nodes, ints, tris, order, eye, s, u, f, tan_y, aspect, width, height, t_out,
                     k_out, (tile % tiles_x) * size, (tile // tiles_x) * size, size)
