"""A bounding volume hierarchy over triangles: binned SAH build and traversal, in Numba.

Layout (flattened, children of a node stored next to each other)::

    nodes : (N, 8) float32   lo x y z, hi x y z, then two int32 stored in the
                             float32 bits (view the array as int32):
                             [6] first child (inner) or first triangle (leaf),
                             [7] triangle count (0 for an inner node)
    tris  : (T, 9) float32   v0, e1 = v1 - v0, e2 = v2 - v0, in BVH order
    order : (T,) int32       BVH position -> input triangle index

Inner node ``k`` has children ``nodes[k, 6]`` and ``nodes[k, 6] + 1``.

For bulk ray casting the binary tree is collapsed into a 4-wide one
(:func:`collapse4`, ``BVH.wide``), four child boxes per node in
structure-of-arrays order so that one node's four slab tests are one SIMD
operation (:func:`slab4`)::

    wide : (M, 32) float32   [0:4] lo x of the 4 children, [4:8] lo y,
                             [8:12] lo z, [12:16] hi x, [16:20] hi y,
                             [20:24] hi z; int32 bits: [24:28] child (a wide
                             node, or the first triangle of a leaf),
                             [28:32] triangle count (0: wide node, -1: empty
                             slot, whose box is empty)

The build is the binned surface-area heuristic (Wald 2007): at each node the
centroids are binned along each axis (``N_BINS`` bins), and the split
minimising ``C_trav + (A_l N_l + A_r N_r) / A`` (areas of the bins' boxes) is
taken, unless a leaf (cost ``N``) is cheaper and small enough.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

from ..jit import (I64, ir_i64, ir_lane_mask, ir_load_vector, ir_max, ir_min, ir_splat,
                   ir_store_vector, ir_vector, kernel, require_array, require_scalar)
from ..scene.mesh import bad_face_error
from numpy.typing import ArrayLike

__all__ = ["BVH", "MAX_LEAF", "N_BINS", "STACK4", "WIDE_CHILD", "WIDE_COLS", "WIDE_COUNT",
           "WIDE_HI", "WIDE_LANES", "WIDE_LO", "any_hit", "any_hit_marked", "build_bvh", "check_mesh", "closest_hit",
           "closest_hit4", "collapse4", "pop_nearer", "push_children4"]

N_BINS = 16
MAX_LEAF = 8
C_TRAV = 1.0
INF = np.float32(np.inf)
STACK = 64
STACK4 = 256            # >= 3 * (MAX_DEPTH + 1) + 1: a wide node pushes at most 3 more
MAX_DEPTH = STACK - 2   # deeper nodes split by count (24 levels halve 16M prims); then leaves
# columns of a 4-wide node (module docstring): axis a of child j at LO / HI + WIDE_LANES * a + j
WIDE_LANES = 4
WIDE_LO, WIDE_HI, WIDE_CHILD, WIDE_COUNT, WIDE_COLS = 0, 12, 24, 28, 32
TRI_COLS = 9            # a triangle row: v0, e1, e2


@kernel
def _area(lx, ly, lz, hx, hy, hz):
    ex, ey, ez = hx - lx, hy - ly, hz - lz
    if ex < 0.0:
        return 0.0
    return ex * ey + ey * ez + ez * ex


@kernel
def _build(lo, hi, max_leaf):
    n = lo.shape[0]
    # the boxes travel with their indices through the partitions, so that
    # every pass over a node's primitives reads memory in order
    box = np.empty((n, 6))
    for i in range(n):              # element loops: an array-from-array slice copy
        for c in range(3):          # compiles Numba's shape-mismatch message (seconds)
            box[i, c] = lo[i, c]
            box[i, 3 + c] = hi[i, c]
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
    bin_cnt = np.zeros((3, N_BINS), np.int64)
    bin_box = np.empty((3, N_BINS, 6))
    right_area = np.empty(N_BINS)
    right_cnt = np.empty(N_BINS, np.int64)
    cmin = np.empty(3)
    scale = np.empty(3)
    while sp > 0:
        sp -= 1
        node, s, e, depth = stack_node[sp], stack_s[sp], stack_e[sp], stack_d[sp]
        count = e - s
        blx = bly = blz = np.inf
        bhx = bhy = bhz = -np.inf
        clx = cly = clz = np.inf
        chx = chy = chz = -np.inf
        for k in range(s, e):
            lx, ly, lz = box[k, 0], box[k, 1], box[k, 2]
            hx, hy, hz = box[k, 3], box[k, 4], box[k, 5]
            blx = min(blx, lx)
            bly = min(bly, ly)
            blz = min(blz, lz)
            bhx = max(bhx, hx)
            bhy = max(bhy, hy)
            bhz = max(bhz, hz)
            cx, cy, cz = (lx + hx) * 0.5, (ly + hy) * 0.5, (lz + hz) * 0.5
            clx = min(clx, cx)
            cly = min(cly, cy)
            clz = min(clz, cz)
            chx = max(chx, cx)
            chy = max(chy, cy)
            chz = max(chz, cz)
        nodes[node, 0], nodes[node, 1], nodes[node, 2] = blx, bly, blz
        nodes[node, 3], nodes[node, 4], nodes[node, 5] = bhx, bhy, bhz
        if count <= 2 or count == 0:
            ints[node, 6], ints[node, 7] = s, count
            continue
        parent_area = _area(blx, bly, blz, bhx, bhy, bhz)
        best_cost = np.inf
        best_axis = -1
        best_bin = 0
        # bin the centroids along all three axes in one pass
        cmin[0], cmin[1], cmin[2] = clx, cly, clz
        ext0, ext1, ext2 = chx - clx, chy - cly, chz - clz
        scale[0] = N_BINS * (1.0 - 1e-6) / ext0 if ext0 > 0.0 else 0.0
        scale[1] = N_BINS * (1.0 - 1e-6) / ext1 if ext1 > 0.0 else 0.0
        scale[2] = N_BINS * (1.0 - 1e-6) / ext2 if ext2 > 0.0 else 0.0
        bin_cnt[:] = 0
        for ax in range(bin_box.shape[0]):
            for q in range(bin_box.shape[1]):
                for c in range(3):
                    bin_box[ax, q, c] = np.inf
                    bin_box[ax, q, 3 + c] = -np.inf
        for k in range(s, e):
            for axis in range(3):
                c = (box[k, axis] + box[k, 3 + axis]) * 0.5
                b = int((c - cmin[axis]) * scale[axis])
                b = min(max(b, 0), N_BINS - 1)
                bin_cnt[axis, b] += 1
                for j in range(3):
                    bin_box[axis, b, j] = min(bin_box[axis, b, j], box[k, j])
                    bin_box[axis, b, 3 + j] = max(bin_box[axis, b, 3 + j], box[k, 3 + j])
        for axis in range(3):
            if scale[axis] == 0.0:
                continue
            # sweep from the right
            rlx = rly = rlz = np.inf
            rhx = rhy = rhz = -np.inf
            rc = 0
            for b in range(N_BINS - 1, 0, -1):
                rc += bin_cnt[axis, b]
                rlx = min(rlx, bin_box[axis, b, 0])
                rly = min(rly, bin_box[axis, b, 1])
                rlz = min(rlz, bin_box[axis, b, 2])
                rhx = max(rhx, bin_box[axis, b, 3])
                rhy = max(rhy, bin_box[axis, b, 4])
                rhz = max(rhz, bin_box[axis, b, 5])
                right_area[b] = _area(rlx, rly, rlz, rhx, rhy, rhz) if rc > 0 else 0.0
                right_cnt[b] = rc
            llx = lly = llz = np.inf
            lhx = lhy = lhz = -np.inf
            lc = 0
            for b in range(N_BINS - 1):
                lc += bin_cnt[axis, b]
                llx = min(llx, bin_box[axis, b, 0])
                lly = min(lly, bin_box[axis, b, 1])
                llz = min(llz, bin_box[axis, b, 2])
                lhx = max(lhx, bin_box[axis, b, 3])
                lhy = max(lhy, bin_box[axis, b, 4])
                lhz = max(lhz, bin_box[axis, b, 5])
                if lc == 0 or right_cnt[b + 1] == 0:
                    continue
                cost = (_area(llx, lly, llz, lhx, lhy, lhz) * lc
                        + right_area[b + 1] * right_cnt[b + 1])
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
            cm, sc = cmin[best_axis], scale[best_axis]
            j = e - 1
            k = s
            while k <= j:
                c = (box[k, best_axis] + box[k, 3 + best_axis]) * 0.5
                b = int((c - cm) * sc)
                b = min(max(b, 0), N_BINS - 1)
                if b <= best_bin:
                    k += 1
                else:
                    i = idx[k]
                    idx[k] = idx[j]
                    idx[j] = i
                    for a in range(6):
                        box[k, a], box[j, a] = box[j, a], box[k, a]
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
    _wide: np.ndarray | None = None

    @property
    def node_ints(self) -> np.ndarray:
        return self.nodes.view(np.int32)

    @property
    def wide(self) -> np.ndarray:
        """The 4-wide collapse of ``nodes`` (see the module docstring), made on first use."""
        if self._wide is None:
            self._wide = collapse4(self.nodes, self.node_ints)
        return self._wide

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


@kernel
def _tri_bounds(v, f):
    m = f.shape[0]
    lo = np.empty((m, 3))
    hi = np.empty((m, 3))
    for i in range(m):
        a, b, c = f[i, 0], f[i, 1], f[i, 2]
        for j in range(3):
            lo[i, j] = min(v[a, j], v[b, j], v[c, j])
            hi[i, j] = max(v[a, j], v[b, j], v[c, j])
    return lo, hi


@kernel
def _pack_tris(v, f, order):
    """(T, 9) float32 v0, e1, e2 of the triangles in BVH order."""
    tris = np.empty((order.shape[0], 9), np.float32)
    for k in range(order.shape[0]):
        i = order[k]
        a, b, c = f[i, 0], f[i, 1], f[i, 2]
        for j in range(3):
            tris[k, j] = v[a, j]
            tris[k, 3 + j] = v[b, j] - v[a, j]
            tris[k, 6 + j] = v[c, j] - v[a, j]
    return tris


def check_mesh(vertices: ArrayLike, faces: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """``(vertices, faces)`` as contiguous float64 (n, 3) and int64 (m, 3)
    arrays, or a ValueError saying what is wrong: the kernels index vertices
    by faces without bounds checks, so a bad index must not reach them."""
    v = np.asarray(vertices)
    if v.ndim != 2 or v.shape[1] != 3 or not np.issubdtype(v.dtype, np.number):
        raise ValueError(f"vertices: expected an (n, 3) array of numbers, got shape {v.shape}")
    v = np.ascontiguousarray(v, dtype=np.float64)
    if not np.isfinite(v).all():
        bad = int(np.flatnonzero(~np.isfinite(v).all(axis=1))[0])
        raise ValueError(f"vertices: expected finite coordinates, vertex {bad} is "
                         f"{v[bad].tolist()}")
    f = np.asarray(faces)
    if f.size == 0:
        return v, np.zeros((0, 3), np.int64)
    if f.ndim != 2 or f.shape[1] != 3:
        raise ValueError(f"faces: expected an (m, 3) array of vertex indices, got shape {f.shape}")
    whole = np.issubdtype(f.dtype, np.integer) or (
        np.issubdtype(f.dtype, np.floating) and bool(np.all(np.mod(f, 1) == 0)))
    if not whole:
        raise ValueError("faces: expected integer vertex indices")
    f = np.ascontiguousarray(f, dtype=np.int64)
    if len(f) and (f.min() < 0 or f.max() >= len(v)):
        raise bad_face_error(f, len(v))
    return v, f


def build_bvh(vertices: ArrayLike, faces: ArrayLike, max_leaf: int = MAX_LEAF) -> BVH:
    """Build over triangles ``vertices[faces]``: vertices (n, 3), faces (m, 3) int.

    Returns a :class:`BVH`. An empty mesh gives one empty leaf; malformed
    arrays raise ValueError (:func:`check_mesh`)."""
    t0 = time.perf_counter()
    v, f = check_mesh(vertices, faces)
    if len(f) == 0:
        nodes = np.zeros((1, 8), np.float32)
        nodes[0, :3], nodes[0, 3:6] = np.inf, -np.inf
        nodes.view(np.int32)[0, 6:8] = 0
        return BVH(nodes, np.zeros((0, 9), np.float32), np.zeros(0, np.int32), 0.0)
    lo, hi = _tri_bounds(v, f)
    nodes, order = _build(lo, hi, int(max_leaf))
    # float32 boxes rounded outwards (two ulps) so they hold the float32 triangles
    b = nodes[:, :6]
    b[:, :3] = np.nextafter(np.nextafter(b[:, :3], np.float32(-np.inf)), np.float32(-np.inf))
    b[:, 3:] = np.nextafter(np.nextafter(b[:, 3:], np.float32(np.inf)), np.float32(np.inf))
    tris = _pack_tris(v, f, order)
    return BVH(nodes, tris, order, time.perf_counter() - t0)


@kernel(inline=True)
def _safe_inv(d):
    if abs(d) < 1e-30:
        d = 1e-30 if d >= 0.0 else -1e-30
    return 1.0 / d


@kernel(inline=True)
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


@kernel(inline=True)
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


@kernel(inline=True)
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


@kernel(inline=True)
def any_hit(nodes, ints, tris, tri_trans, ox, oy, oz, dx, dy, dz, tmin, tmax, stack):
    """Transmittance (r, g, b) along the segment ``tmin < t < tmax``: the
    product of ``tri_trans[k]`` (0 for opaque) over every triangle crossed;
    stops at the first opaque one."""
    # mark NaN equals nothing, so nothing is listed and ``marks`` is never written:
    # tri_trans stands in for it (no allocation per ray)
    tr, tg, tb, _ = any_hit_marked(nodes, ints, tris, tri_trans, ox, oy, oz, dx, dy, dz, tmin,
                                   tmax, stack, np.nan, tri_trans)
    return tr, tg, tb


@kernel(inline=True)
def any_hit_marked(nodes, ints, tris, tri_trans, ox, oy, oz, dx, dy, dz, tmin, tmax, stack,
                   mark, marks):
    """:func:`any_hit`, except that a crossed triangle whose ``tri_trans[k, 0]`` equals
    ``mark`` is not multiplied in but listed in ``marks`` (m, 3): row j < n holds (k, u, v)
    (its barycentrics at the crossing). Returns (r, g, b, n); more than m crossings
    count as opaque (0, 0, 0). ``mark`` NaN lists none."""
    ar = 1.0
    ag = 1.0
    ab = 1.0
    n_marks = 0
    if tris.shape[0] == 0:
        return ar, ag, ab, n_marks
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
                t, u, v = tri_hit(tris, k, ox, oy, oz, dx, dy, dz, tmin, tmax)
                if t < np.inf:
                    if tri_trans[k, 0] == mark:
                        if n_marks == marks.shape[0]:
                            return 0.0, 0.0, 0.0, n_marks
                        marks[n_marks, 0], marks[n_marks, 1], marks[n_marks, 2] = k, u, v
                        n_marks += 1
                        continue
                    ar *= tri_trans[k, 0]
                    ag *= tri_trans[k, 1]
                    ab *= tri_trans[k, 2]
                    if ar == 0.0 and ag == 0.0 and ab == 0.0:
                        return 0.0, 0.0, 0.0, n_marks
        else:
            c0 = ints[node, 6]
            stack[sp] = c0 + 1
            stack[sp + 1] = c0
            sp += 2
    return ar, ag, ab, n_marks


# ----------------------------------------------------------------------------- 4-wide BVH
@kernel
def collapse4(nodes, ints):
    """The binary BVH ``nodes`` as a 4-wide one (layout in the module
    docstring): each wide node takes a binary node's children and opens the
    inner child of largest surface area until it has four."""
    n2 = nodes.shape[0]
    out = np.zeros((n2 // 2 + 1, WIDE_COLS), np.float32)
    oi = out.view(np.int32)
    work_b = np.empty(n2 + 1, np.int64)
    work_q = np.empty(n2 + 1, np.int64)
    work_b[0], work_q[0] = 0, 0
    ws = 1
    m = 1
    kids = np.empty(4, np.int64)
    while ws > 0:
        ws -= 1
        b, q = work_b[ws], work_q[ws]
        if ints[b, 7] > 0 or n2 == 1:           # a root leaf: one leaf child
            kids[0] = b
            nk = 1
        else:
            kids[0], kids[1] = ints[b, 6], ints[b, 6] + 1
            nk = 2
            while nk < 4:
                best, best_a = -1, -1.0
                for j in range(nk):
                    c = kids[j]
                    if ints[c, 7] == 0:
                        a = _area(nodes[c, 0], nodes[c, 1], nodes[c, 2],
                                  nodes[c, 3], nodes[c, 4], nodes[c, 5])
                        if a > best_a:
                            best, best_a = j, a
                if best < 0:
                    break
                c = kids[best]
                kids[best], kids[nk] = ints[c, 6], ints[c, 6] + 1
                nk += 1
        for j in range(4):
            if j < nk:
                c = kids[j]
                for a in range(3):
                    out[q, WIDE_LO + WIDE_LANES * a + j] = nodes[c, a]
                    out[q, WIDE_HI + WIDE_LANES * a + j] = nodes[c, 3 + a]
                if ints[c, 7] > 0 or n2 == 1:
                    oi[q, WIDE_CHILD + j], oi[q, WIDE_COUNT + j] = ints[c, 6], ints[c, 7]
                else:
                    oi[q, WIDE_CHILD + j], oi[q, WIDE_COUNT + j] = m, 0
                    work_b[ws], work_q[ws] = c, m
                    ws += 1
                    m += 1
            else:
                for a in range(3):
                    out[q, WIDE_LO + WIDE_LANES * a + j] = np.inf
                    out[q, WIDE_HI + WIDE_LANES * a + j] = -np.inf
                oi[q, WIDE_CHILD + j], oi[q, WIDE_COUNT + j] = 0, -1
    return out[:m].copy()


@kernel(inline=True)
def push_children4(wints, ref, mask, dist, sp, st, sref, scnt):
    """Stack the children of wide node ``ref`` whose bit is set in ``mask``,
    ordered by ``dist[c]`` so that the nearest is on top; returns the new
    stack size. ``st`` (distances), ``sref``, ``scnt`` are the stack."""
    base = sp
    for c in range(4):
        if (mask >> c) & 1:
            a = dist[c]
            j = sp
            while j > base and st[j - 1] < a:
                st[j], sref[j], scnt[j] = st[j - 1], sref[j - 1], scnt[j - 1]
                j -= 1
            st[j], sref[j], scnt[j] = a, wints[ref, WIDE_CHILD + c], wints[ref, WIDE_COUNT + c]
            sp += 1
    return sp


@kernel(inline=True)
def pop_nearer(sp, st, sref, scnt, limit):
    """Pop stacked entries until one nearer than ``limit``: (found, sp, ref, cnt)."""
    while sp > 0:
        sp -= 1
        if st[sp] < limit:
            return True, sp, sref[sp], scnt[sp]
    return False, 0, 0, 0


@intrinsic
def slab4(typingctx, wide, node, nx, ny, nz, ix, iy, iz, oxi, oyi, ozi, tmax, out):
    """The four slab tests of wide node ``node`` as one <4 x float32>
    operation: each child's entry distance into ``out[0:4]`` (inf for a
    miss); returns the bit mask of children hit. ``wide`` (M, 32) float32,
    ``out`` (4,) float32, both C-contiguous. ``nx, ny, nz``: integer column
    of the near planes (``WIDE_LO`` / ``WIDE_HI``, plus ``WIDE_LANES`` times
    the axis, for a positive / negative direction); ``ix..`` the inverse
    direction, ``oxi..`` origin times it, ``tmax``: float32. Other types are
    refused when the caller is compiled (TypingError)."""
    for what, ty in (("wide", wide), ("out", out)):
        require_array("slab4", what, ty, types.float32, 2 if what == "wide" else 1)
    for what, ty in (("node", node), ("nx", nx), ("ny", ny), ("nz", nz)):
        require_scalar("slab4", what, ty, types.Integer)
    for what, ty in (("ix", ix), ("iy", iy), ("iz", iz), ("oxi", oxi), ("oyi", oyi),
                     ("ozi", ozi), ("tmax", tmax)):
        require_scalar("slab4", what, ty, types.float32)
    sig = types.int32(wide, node, nx, ny, nz, ix, iy, iz, oxi, oyi, ozi, tmax, out)

    def codegen(context, builder, signature, args):
        nodes = context.make_array(signature.args[0])(context, builder, args[0])
        dest = context.make_array(signature.args[12])(context, builder, args[12])
        f4 = ir.VectorType(ir.FloatType(), WIDE_LANES)
        row = builder.mul(ir_i64(builder, args[1]), ir.Constant(I64, WIDE_COLS))

        def load(col):
            return ir_load_vector(builder, nodes.data, builder.add(row, col), f4)

        def splat(x):
            return ir_splat(builder, x, f4)

        def vmin(a, b):
            return ir_min(builder, a, b)

        def vmax(a, b):
            return ir_max(builder, a, b)

        near = [ir_i64(builder, args[2 + a]) for a in range(3)]
        # the far plane of an axis is its other column: LO + HI + 2 * LANES * a - near
        far = [builder.sub(ir.Constant(I64, WIDE_LO + WIDE_HI + 2 * WIDE_LANES * a), near[a])
               for a in range(3)]
        inv = [splat(args[5 + a]) for a in range(3)]
        org = [splat(args[8 + a]) for a in range(3)]

        def dist(col, a):
            return builder.fsub(builder.fmul(load(col), inv[a]), org[a])
        t_near = vmax(vmax(dist(near[0], 0), dist(near[1], 1)),
                      vmax(dist(near[2], 2), ir_vector(f4, 0.0)))
        t_far = vmin(vmin(dist(far[0], 0), dist(far[1], 1)), vmin(dist(far[2], 2), splat(args[11])))
        hit = builder.fcmp_ordered("<=", t_near, t_far)
        res = builder.select(hit, t_near, ir_vector(f4, float("inf")))
        ir_store_vector(builder, res, dest.data)
        return ir_lane_mask(builder, hit)
    return sig, codegen


F32_0 = np.float32(0.0)
F32_INF = np.float32(np.inf)


@kernel(inline=True)
def _inv32(d):
    if abs(d) < 1e-20:
        return np.float32(1e20) if d >= 0 else np.float32(-1e20)
    return np.float32(1.0) / d


@kernel(inline=True)
def _tri32(tris, k, ox, oy, oz, dx, dy, dz, tmax):
    """Moller-Trumbore in float32 without early outs: (t, u, v), t = inf for a miss."""
    e1x, e1y, e1z = tris[k, 3], tris[k, 4], tris[k, 5]
    e2x, e2y, e2z = tris[k, 6], tris[k, 7], tris[k, 8]
    px = dy * e2z - dz * e2y
    py = dz * e2x - dx * e2z
    pz = dx * e2y - dy * e2x
    det = e1x * px + e1y * py + e1z * pz
    inv = np.float32(1.0) / det
    sx, sy, sz = ox - tris[k, 0], oy - tris[k, 1], oz - tris[k, 2]
    u = (sx * px + sy * py + sz * pz) * inv
    qx = sy * e1z - sz * e1y
    qy = sz * e1x - sx * e1z
    qz = sx * e1y - sy * e1x
    v = (dx * qx + dy * qy + dz * qz) * inv
    t = (e2x * qx + e2y * qy + e2z * qz) * inv
    ok = (det != 0) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0) & (t < tmax)
    return (t if ok else F32_INF), u, v


@kernel(inline=True)
def closest_hit4(wide, wints, tris, ox, oy, oz, dx, dy, dz, tmax, sref, scnt, st, tn):
    """Nearest hit with ``0 < t < tmax`` on the 4-wide BVH, in float32 (all
    arguments float32): ``(t, k, u, v)`` as :func:`closest_hit`. Children are
    visited nearest first; stacked ones beyond the best hit are skipped.
    Scratch: ``sref``, ``scnt`` int32 and ``st`` float32 of ``STACK4``,
    ``tn`` float32 of 4."""
    best, best_k, best_u, best_v = tmax, -1, F32_0, F32_0
    if tris.shape[0] == 0:
        return best, best_k, best_u, best_v
    ix, iy, iz = _inv32(dx), _inv32(dy), _inv32(dz)
    nx = WIDE_LO if ix >= 0 else WIDE_HI
    ny = WIDE_LO + WIDE_LANES if iy >= 0 else WIDE_HI + WIDE_LANES
    nz = WIDE_LO + 2 * WIDE_LANES if iz >= 0 else WIDE_HI + 2 * WIDE_LANES
    oxi, oyi, ozi = ox * ix, oy * iy, oz * iz
    ref, cnt, sp = 0, 0, 0
    while True:
        if cnt > 0:
            for k in range(ref, ref + cnt):
                t, u, v = _tri32(tris, k, ox, oy, oz, dx, dy, dz, best)
                if t < best:
                    best, best_k, best_u, best_v = t, k, u, v
        else:
            mask = slab4(wide, ref, nx, ny, nz, ix, iy, iz, oxi, oyi, ozi, best, tn)
            if mask != 0:
                # stack the children hit, farthest deepest; go on with the nearest
                sp = push_children4(wints, ref, mask, tn, sp, st, sref, scnt) - 1
                ref, cnt = sref[sp], scnt[sp]
                continue
        found, sp, ref, cnt = pop_nearer(sp, st, sref, scnt, best)
        if not found:
            break
    return best, best_k, best_u, best_v
