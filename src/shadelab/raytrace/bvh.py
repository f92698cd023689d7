"""A bounding volume hierarchy over triangles: binned SAH build and traversal, in Numba.

Layout (flattened, children of a node stored next to each other)::

    nodes : (N, 8) float32   lo x y z, hi x y z, then two int32 stored in the
                             float32 bits (view the array as int32):
                             [6] first child (inner) or first triangle (leaf),
                             [7] triangle count (0 for an inner node)
    tris  : (T, 9) float32   v0, e1 = v1 - v0, e2 = v2 - v0, in BVH order
    order : (T,) int32       BVH position -> input triangle index

Inner node ``k`` has children ``nodes[k, 6]`` and ``nodes[k, 6] + 1``.

The build is the binned surface-area heuristic (Wald 2007): at each node the
centroids are binned along each axis (``N_BINS`` bins), and the split
minimising ``C_trav + (A_l N_l + A_r N_r) / A`` (areas of the bins' boxes) is
taken, unless a leaf (cost ``N``) is cheaper and small enough.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from numba import njit

__all__ = ["BVH", "MAX_LEAF", "N_BINS", "any_hit", "build_bvh", "closest_hit"]

N_BINS = 16
MAX_LEAF = 8
C_TRAV = 1.0
INF = np.float32(np.inf)
STACK = 64
MAX_DEPTH = STACK - 2   # deeper nodes split by count (24 levels halve 16M prims); then leaves


@njit(cache=True)
def _area(lx, ly, lz, hx, hy, hz):
    ex, ey, ez = hx - lx, hy - ly, hz - lz
    if ex < 0.0:
        return 0.0
    return ex * ey + ey * ez + ez * ex


@njit(cache=True)
def _build(lo, hi, max_leaf):
    n = lo.shape[0]
    cent = (lo + hi) * 0.5
    idx = np.arange(n).astype(np.int32)
    cap = max(2 * n, 1)
    nodes = np.zeros((cap, 8), np.float32)
    ints = nodes.view(np.int32)
    stack_node = np.empty(MAX_DEPTH + 2, np.int64)
    stack_s = np.empty(MAX_DEPTH + 2, np.int64)
    stack_e = np.empty(MAX_DEPTH + 2, np.int64)
    stack_d = np.empty(MAX_DEPTH + 2, np.int64)
    stack_node[0], stack_s[0], stack_e[0], stack_d[0] = 0, 0, n, 1
    sp = 1
    n_nodes = 1
    bin_cnt = np.zeros(N_BINS, np.int64)
    bin_lo = np.empty((N_BINS, 3))
    bin_hi = np.empty((N_BINS, 3))
    right_area = np.empty(N_BINS)
    right_cnt = np.empty(N_BINS, np.int64)
    while sp > 0:
        sp -= 1
        node, s, e, depth = stack_node[sp], stack_s[sp], stack_e[sp], stack_d[sp]
        count = e - s
        blx = bly = blz = np.inf
        bhx = bhy = bhz = -np.inf
        clx = cly = clz = np.inf
        chx = chy = chz = -np.inf
        for k in range(s, e):
            i = idx[k]
            blx = min(blx, lo[i, 0]); bly = min(bly, lo[i, 1]); blz = min(blz, lo[i, 2])
            bhx = max(bhx, hi[i, 0]); bhy = max(bhy, hi[i, 1]); bhz = max(bhz, hi[i, 2])
            clx = min(clx, cent[i, 0]); cly = min(cly, cent[i, 1]); clz = min(clz, cent[i, 2])
            chx = max(chx, cent[i, 0]); chy = max(chy, cent[i, 1]); chz = max(chz, cent[i, 2])
        nodes[node, 0], nodes[node, 1], nodes[node, 2] = blx, bly, blz
        nodes[node, 3], nodes[node, 4], nodes[node, 5] = bhx, bhy, bhz
        if count <= 2 or count == 0:
            ints[node, 6], ints[node, 7] = s, count
            continue
        parent_area = _area(blx, bly, blz, bhx, bhy, bhz)
        best_cost = np.inf
        best_axis = -1
        best_bin = 0
        for axis in range(3):
            cmin = clx if axis == 0 else (cly if axis == 1 else clz)
            cmax = chx if axis == 0 else (chy if axis == 1 else chz)
            ext = cmax - cmin
            if not ext > 0.0:
                continue
            scale = N_BINS * (1.0 - 1e-6) / ext
            bin_cnt[:] = 0
            bin_lo[:] = np.inf
            bin_hi[:] = -np.inf
            for k in range(s, e):
                i = idx[k]
                b = int((cent[i, axis] - cmin) * scale)
                b = min(max(b, 0), N_BINS - 1)
                bin_cnt[b] += 1
                for c in range(3):
                    bin_lo[b, c] = min(bin_lo[b, c], lo[i, c])
                    bin_hi[b, c] = max(bin_hi[b, c], hi[i, c])
            # sweep from the right
            rlx = rly = rlz = np.inf
            rhx = rhy = rhz = -np.inf
            rc = 0
            for b in range(N_BINS - 1, 0, -1):
                rc += bin_cnt[b]
                rlx = min(rlx, bin_lo[b, 0]); rly = min(rly, bin_lo[b, 1]); rlz = min(rlz, bin_lo[b, 2])
                rhx = max(rhx, bin_hi[b, 0]); rhy = max(rhy, bin_hi[b, 1]); rhz = max(rhz, bin_hi[b, 2])
                right_area[b] = _area(rlx, rly, rlz, rhx, rhy, rhz) if rc > 0 else 0.0
                right_cnt[b] = rc
            llx = lly = llz = np.inf
            lhx = lhy = lhz = -np.inf
            lc = 0
            for b in range(N_BINS - 1):
                lc += bin_cnt[b]
                llx = min(llx, bin_lo[b, 0]); lly = min(lly, bin_lo[b, 1]); llz = min(llz, bin_lo[b, 2])
                lhx = max(lhx, bin_hi[b, 0]); lhy = max(lhy, bin_hi[b, 1]); lhz = max(lhz, bin_hi[b, 2])
                if lc == 0 or right_cnt[b + 1] == 0:
                    continue
                cost = _area(llx, lly, llz, lhx, lhy, lhz) * lc + right_area[b + 1] * right_cnt[b + 1]
                if cost < best_cost:
                    best_cost, best_axis, best_bin = cost, axis, b
        leaf_cost = float(count)
        if best_axis >= 0:
            split_cost = C_TRAV + best_cost / max(parent_area, 1e-30)
        else:
            split_cost = np.inf
        if (count <= max_leaf and split_cost >= leaf_cost) or depth >= MAX_DEPTH:
            ints[node, 6], ints[node, 7] = s, count
            continue
        mid = s
        if best_axis >= 0 and depth < MAX_DEPTH - 24:
            cmin = clx if best_axis == 0 else (cly if best_axis == 1 else clz)
            cmax = chx if best_axis == 0 else (chy if best_axis == 1 else chz)
            scale = N_BINS * (1.0 - 1e-6) / (cmax - cmin)
            j = e - 1
            k = s
            while k <= j:
                i = idx[k]
                b = int((cent[i, best_axis] - cmin) * scale)
                b = min(max(b, 0), N_BINS - 1)
                if b <= best_bin:
                    k += 1
                else:
                    idx[k] = idx[j]
                    idx[j] = i
                    j -= 1
            mid = k
        if mid <= s or mid >= e:
            mid = (s + e) // 2        # coincident centroids: split by count
        c = n_nodes
        n_nodes += 2
        ints[node, 6], ints[node, 7] = c, 0
        stack_node[sp], stack_s[sp], stack_e[sp], stack_d[sp] = c + 1, mid, e, depth + 1
        sp += 1
        stack_node[sp], stack_s[sp], stack_e[sp], stack_d[sp] = c, s, mid, depth + 1
        sp += 1
    return nodes[:n_nodes].copy(), idx


@dataclass
class BVH:
    """A built hierarchy and its triangles in BVH order (see the module docstring).

    ``order[k]`` is the input index of BVH triangle ``k``; ``build_s`` the build
    time in seconds.
    """

    nodes: np.ndarray
    tris: np.ndarray
    order: np.ndarray
    build_s: float = 0.0

    @property
    def node_ints(self) -> np.ndarray:
        return self.nodes.view(np.int32)

    def __len__(self):
        return len(self.tris)

    def depth(self) -> int:
        ints = self.node_ints
        best, stack = 0, [(0, 1)]
        while stack:
            k, d = stack.pop()
            best = max(best, d)
            if ints[k, 7] == 0 and len(self.tris):
                stack += [(ints[k, 6], d + 1), (ints[k, 6] + 1, d + 1)]
        return best


@njit(cache=True, parallel=False)
def _tri_bounds(v0, v1, v2):
    lo = np.minimum(np.minimum(v0, v1), v2)
    hi = np.maximum(np.maximum(v0, v1), v2)
    return lo, hi


def build_bvh(vertices, faces, max_leaf: int = MAX_LEAF) -> BVH:
    """Build over triangles ``vertices[faces]``: vertices (n, 3), faces (m, 3) int.

    Returns a :class:`BVH`. An empty mesh gives one empty leaf."""
    t0 = time.perf_counter()
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    if len(f) == 0:
        nodes = np.zeros((1, 8), np.float32)
        nodes[0, :3], nodes[0, 3:6] = np.inf, -np.inf
        nodes.view(np.int32)[0, 6:8] = 0
        return BVH(nodes, np.zeros((0, 9), np.float32), np.zeros(0, np.int32), 0.0)
    v0, v1, v2 = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    lo, hi = _tri_bounds(v0, v1, v2)
    nodes, order = _build(lo, hi, int(max_leaf))
    # float32 boxes rounded outwards (two ulps) so they hold the float32 triangles
    b = nodes[:, :6]
    b[:, :3] = np.nextafter(np.nextafter(b[:, :3], np.float32(-np.inf)), np.float32(-np.inf))
    b[:, 3:] = np.nextafter(np.nextafter(b[:, 3:], np.float32(np.inf)), np.float32(np.inf))
    o = order.astype(np.int64)
    tris = np.empty((len(f), 9), np.float32)
    tris[:, 0:3] = v0[o]
    tris[:, 3:6] = v1[o] - v0[o]
    tris[:, 6:9] = v2[o] - v0[o]
    return BVH(nodes, tris, order, time.perf_counter() - t0)


@njit(cache=True, inline="always")
def _safe_inv(d):
    if abs(d) < 1e-30:
        d = 1e-30 if d >= 0.0 else -1e-30
    return 1.0 / d


@njit(cache=True, inline="always")
def _box(nodes, k, ox, oy, oz, ix, iy, iz, tmin, tmax):
    """Entry distance of the ray into node ``k``'s box, or inf for a miss."""
    tx0 = (nodes[k, 0] - ox) * ix
    tx1 = (nodes[k, 3] - ox) * ix
    ty0 = (nodes[k, 1] - oy) * iy
    ty1 = (nodes[k, 4] - oy) * iy
    tz0 = (nodes[k, 2] - oz) * iz
    tz1 = (nodes[k, 5] - oz) * iz
    t_near = max(max(min(tx0, tx1), min(ty0, ty1)), max(min(tz0, tz1), tmin))
    t_far = min(min(max(tx0, tx1), max(ty0, ty1)), min(max(tz0, tz1), tmax))
    return t_near if t_near <= t_far else np.inf


@njit(cache=True, inline="always")
def tri_hit(tris, k, ox, oy, oz, dx, dy, dz, tmin, tmax):
    """Moller-Trumbore: (t, u, v) of the ray on BVH triangle ``k``; t = inf for a miss."""
    e1x, e1y, e1z = tris[k, 3], tris[k, 4], tris[k, 5]
    e2x, e2y, e2z = tris[k, 6], tris[k, 7], tris[k, 8]
    px = dy * e2z - dz * e2y
    py = dz * e2x - dx * e2z
    pz = dx * e2y - dy * e2x
    det = e1x * px + e1y * py + e1z * pz
    if det == 0.0:
        return np.inf, 0.0, 0.0
    inv = 1.0 / det
    sx, sy, sz = ox - tris[k, 0], oy - tris[k, 1], oz - tris[k, 2]
    u = (sx * px + sy * py + sz * pz) * inv
    if u < 0.0 or u > 1.0:
        return np.inf, 0.0, 0.0
    qx = sy * e1z - sz * e1y
    qy = sz * e1x - sx * e1z
    qz = sx * e1y - sy * e1x
    v = (dx * qx + dy * qy + dz * qz) * inv
    if v < 0.0 or u + v > 1.0:
        return np.inf, 0.0, 0.0
    t = (e2x * qx + e2y * qy + e2z * qz) * inv
    if t <= tmin or t >= tmax:
        return np.inf, 0.0, 0.0
    return t, u, v


@njit(cache=True, inline="always")
def closest_hit(nodes, ints, tris, ox, oy, oz, dx, dy, dz, tmin, tmax, stack, tstack):
    """Nearest triangle hit with ``tmin < t < tmax``.

    Returns ``(t, k, u, v)``: distance (in units of |d|), BVH triangle index
    (-1 for none) and barycentrics of v1 and v2. ``stack`` (int32) and
    ``tstack`` (float64) are scratch of length ``STACK``."""
    best_t = tmax
    best_k = -1
    best_u = 0.0
    best_v = 0.0
    if tris.shape[0] == 0:
        return best_t, best_k, best_u, best_v
    ix, iy, iz = _safe_inv(dx), _safe_inv(dy), _safe_inv(dz)
    if _box(nodes, 0, ox, oy, oz, ix, iy, iz, tmin, best_t) == np.inf:
        return best_t, best_k, best_u, best_v
    node = 0
    sp = 0
    while True:
        cnt = ints[node, 7]
        if cnt > 0:
            first = ints[node, 6]
            for k in range(first, first + cnt):
                t, u, v = tri_hit(tris, k, ox, oy, oz, dx, dy, dz, tmin, best_t)
                if t < best_t:
                    best_t, best_k, best_u, best_v = t, k, u, v
        else:
            c0 = ints[node, 6]
            t0 = _box(nodes, c0, ox, oy, oz, ix, iy, iz, tmin, best_t)
            t1 = _box(nodes, c0 + 1, ox, oy, oz, ix, iy, iz, tmin, best_t)
            if t0 != np.inf:
                if t1 != np.inf:
                    if t1 < t0:
                        stack[sp] = c0
                        tstack[sp] = t0
                        node = c0 + 1
                    else:
                        stack[sp] = c0 + 1
                        tstack[sp] = t1
                        node = c0
                    sp += 1
                else:
                    node = c0
                continue
            elif t1 != np.inf:
                node = c0 + 1
                continue
        # pop the next box still in front of the best hit
        found = False
        while sp > 0:
            sp -= 1
            if tstack[sp] < best_t:
                node = stack[sp]
                found = True
                break
        if not found:
            break
    return best_t, best_k, best_u, best_v


@njit(cache=True, inline="always")
def any_hit(nodes, ints, tris, tri_trans, ox, oy, oz, dx, dy, dz, tmin, tmax, stack):
    """Transmittance (r, g, b) along the segment ``tmin < t < tmax``: the
    product of ``tri_trans[k]`` (0 for opaque) over every triangle crossed;
    stops at the first opaque one."""
    ar = 1.0
    ag = 1.0
    ab = 1.0
    if tris.shape[0] == 0:
        return ar, ag, ab
    ix, iy, iz = _safe_inv(dx), _safe_inv(dy), _safe_inv(dz)
    stack[0] = 0
    sp = 1
    while sp > 0:
        sp -= 1
        node = stack[sp]
        if _box(nodes, node, ox, oy, oz, ix, iy, iz, tmin, tmax) == np.inf:
            continue
        cnt = ints[node, 7]
        if cnt > 0:
            first = ints[node, 6]
            for k in range(first, first + cnt):
                t, _, _ = tri_hit(tris, k, ox, oy, oz, dx, dy, dz, tmin, tmax)
                if t < np.inf:
                    ar *= tri_trans[k, 0]
                    ag *= tri_trans[k, 1]
                    ab *= tri_trans[k, 2]
                    if ar == 0.0 and ag == 0.0 and ab == 0.0:
                        return 0.0, 0.0, 0.0
        else:
            c0 = ints[node, 6]
            stack[sp] = c0 + 1
            stack[sp + 1] = c0
            sp += 2
    return ar, ag, ab
