"""Visibility between points, for ray-cast and hierarchical form factors.

Everything goes through one object, :class:`Occluders`, built from the
scene's surfaces (the unsubdivided input polygons, which is all that can
block). Its traversal is the ray tracer's: the BVH and ``any_hit`` /
``closest_hit`` of :mod:`shadelab.raytrace.bvh`, so radiosity sees the scene
exactly as the ray tracer does. The kernels below take the BVH arrays and
can be called from other Numba kernels (``segment_visible``).

:func:`visible_reference` is a brute-force NumPy twin used by the tests.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..raytrace.bvh import STACK, any_hit, build_bvh, closest_hit

__all__ = ["Occluders", "segment_visible", "may_block", "visible_reference", "EPS"]

EPS = 1e-6   # segment ends are trimmed by this fraction of the length (self-hits)


@njit(cache=True)
def segment_visible(nodes, ints, tris, trans, px, py, pz, qx, qy, qz, eps, stack):
    """True when nothing blocks the open segment p -> q (its ends trimmed by
    ``eps`` of its length)."""
    dx, dy, dz = qx - px, qy - py, qz - pz
    r, g, b = any_hit(nodes, ints, tris, trans, px, py, pz, dx, dy, dz, eps, 1.0 - eps, stack)
    return r > 0.0


@njit(cache=True)
def may_block(pi, nvi, pj, nvj, boxes, planes, margin):
    """Whether any occluder triangle could cut a segment between the polygons
    ``pi`` and ``pj``: its box meets their joint box (grown by ``margin``) and its
    plane has vertices of the two strictly on both sides. False proves every
    such segment clear, with no ray cast."""
    lo0 = lo1 = lo2 = np.inf
    hi0 = hi1 = hi2 = -np.inf
    for k in range(nvi):
        lo0, lo1, lo2 = min(lo0, pi[k, 0]), min(lo1, pi[k, 1]), min(lo2, pi[k, 2])
        hi0, hi1, hi2 = max(hi0, pi[k, 0]), max(hi1, pi[k, 1]), max(hi2, pi[k, 2])
    for k in range(nvj):
        lo0, lo1, lo2 = min(lo0, pj[k, 0]), min(lo1, pj[k, 1]), min(lo2, pj[k, 2])
        hi0, hi1, hi2 = max(hi0, pj[k, 0]), max(hi1, pj[k, 1]), max(hi2, pj[k, 2])
    lo0 -= margin
    lo1 -= margin
    lo2 -= margin
    hi0 += margin
    hi1 += margin
    hi2 += margin
    for t in range(boxes.shape[0]):
        if (boxes[t, 0] > hi0 or boxes[t, 3] < lo0 or boxes[t, 1] > hi1 or boxes[t, 4] < lo1
                or boxes[t, 2] > hi2 or boxes[t, 5] < lo2):
            continue
        a, b, c, d = planes[t, 0], planes[t, 1], planes[t, 2], planes[t, 3]
        front = False
        back = False
        for k in range(nvi):
            e = a * pi[k, 0] + b * pi[k, 1] + c * pi[k, 2] + d
            if e > margin:
                front = True
            elif e < -margin:
                back = True
        for k in range(nvj):
            e = a * pj[k, 0] + b * pj[k, 1] + c * pj[k, 2] + d
            if e > margin:
                front = True
            elif e < -margin:
                back = True
        if front and back:
            return True
    return False


@njit(parallel=True, cache=True)
def _visible_many(nodes, ints, tris, trans, P, Q, eps, out):
    for i in prange(P.shape[0]):
        stack = np.empty(STACK, np.int32)
        out[i] = segment_visible(nodes, ints, tris, trans, P[i, 0], P[i, 1], P[i, 2],
                                 Q[i, 0], Q[i, 1], Q[i, 2], eps, stack)


@njit(parallel=True, cache=True)
def _first_hit_many(nodes, ints, tris, order, O, D, tmin, tmax, hit, dist):
    for i in prange(O.shape[0]):
        stack = np.empty(STACK, np.int32)
        tstack = np.empty(STACK, np.float64)
        t, k, u, v = closest_hit(nodes, ints, tris, O[i, 0], O[i, 1], O[i, 2], D[i, 0], D[i, 1],
                                 D[i, 2], tmin, tmax, stack, tstack)
        hit[i] = order[k] if k >= 0 else -1
        dist[i] = t if k >= 0 else np.inf


class Occluders:
    """The triangles that can block light, with the ray tracer's BVH over them.

    Parameters
    ----------
    vertices : (n, 3) float64; faces : (m, 3) int
    owner : (m,) int, optional: an id per triangle reported by :meth:`first_hit`
    """

    def __init__(self, vertices, faces, owner=None):
        self.vertices = np.ascontiguousarray(vertices, dtype=np.float64)
        self.faces = np.ascontiguousarray(faces, dtype=np.int64).reshape(-1, 3)
        self.owner = (np.arange(len(self.faces)) if owner is None
                      else np.ascontiguousarray(owner, dtype=np.int64))
        self.bvh = build_bvh(self.vertices, self.faces)
        self.nodes = self.bvh.nodes
        self.ints = self.bvh.node_ints
        self.tris = self.bvh.tris
        self.trans = np.zeros((len(self.tris), 3), np.float32)      # all opaque
        self.order = np.ascontiguousarray(self.owner[self.bvh.order], dtype=np.int64)
        # per triangle: bounding box and plane, for the cheap "nothing can block" test
        T = self.vertices[self.faces] if len(self.faces) else np.zeros((0, 3, 3))
        self.boxes = np.ascontiguousarray(np.concatenate([T.min(axis=1), T.max(axis=1)], axis=1)
                                          if len(T) else np.zeros((0, 6)))
        nrm = np.cross(T[:, 1] - T[:, 0], T[:, 2] - T[:, 0]) if len(T) else np.zeros((0, 3))
        ln = np.linalg.norm(nrm, axis=1)
        nrm = nrm / np.where(ln > 0, ln, 1.0)[:, None]
        self.planes = np.ascontiguousarray(np.concatenate(
            [nrm, -np.einsum("ij,ij->i", nrm, T[:, 0])[:, None]], axis=1) if len(T) else np.zeros((0, 4)))

    @classmethod
    def from_surfaces(cls, surfaces):
        """From radiosity surfaces (quads split in two)."""
        verts, faces, owner = [], [], []
        base = 0
        for k, s in enumerate(surfaces):
            v = np.asarray(s.vertices, dtype=np.float64)
            verts.append(v)
            faces.append([base, base + 1, base + 2])
            owner.append(k)
            if len(v) == 4:
                faces.append([base, base + 2, base + 3])
                owner.append(k)
            base += len(v)
        if not verts:
            return cls(np.zeros((0, 3)), np.zeros((0, 3), np.int64))
        return cls(np.vstack(verts), np.array(faces), np.array(owner))

    @classmethod
    def from_patches(cls, patches):
        """From patches, each triangle reporting its patch."""
        faces, owner = patches.triangles()
        return cls(patches.vertices, faces, owner)

    @property
    def arrays(self):
        """(nodes, ints, tris, trans, boxes, planes): what the Numba kernels take."""
        return self.nodes, self.ints, self.tris, self.trans, self.boxes, self.planes

    def visible(self, p, q, eps: float = EPS) -> np.ndarray:
        """Batch visibility: (m,) bool, True where the segment p[i] -> q[i] is clear."""
        P = np.ascontiguousarray(np.asarray(p, dtype=np.float64).reshape(-1, 3))
        Q = np.ascontiguousarray(np.asarray(q, dtype=np.float64).reshape(-1, 3))
        out = np.empty(len(P), np.bool_)
        if len(P):
            _visible_many(self.nodes, self.ints, self.tris, self.trans, P, Q, float(eps), out)
        return out

    def first_hit(self, origins, directions, tmin: float = 1e-9, tmax: float = np.inf):
        """Closest hits: (owner id or -1, distance in units of |d|) for each ray."""
        O = np.ascontiguousarray(np.asarray(origins, dtype=np.float64).reshape(-1, 3))
        D = np.ascontiguousarray(np.asarray(directions, dtype=np.float64).reshape(-1, 3))
        hit = np.empty(len(O), np.int64)
        dist = np.empty(len(O))
        if len(O):
            _first_hit_many(self.nodes, self.ints, self.tris, self.order, O, D, float(tmin),
                            float(tmax), hit, dist)
        return hit, dist


def visible_reference(tri_vertices, p, q, eps: float = EPS) -> np.ndarray:
    """Brute-force twin of :meth:`Occluders.visible` in NumPy: every segment
    against every triangle (Moller-Trumbore). tri_vertices (m, 3, 3)."""
    T = np.asarray(tri_vertices, dtype=np.float64)
    P = np.asarray(p, dtype=np.float64).reshape(-1, 3)
    D = np.asarray(q, dtype=np.float64).reshape(-1, 3) - P
    v0 = T[:, 0][None]
    e1 = (T[:, 1] - T[:, 0])[None]
    e2 = (T[:, 2] - T[:, 0])[None]
    d = D[:, None, :]
    pv = np.cross(d, e2)
    det = np.sum(e1 * pv, axis=2)
    ok = det != 0
    inv = np.where(ok, 1.0 / np.where(ok, det, 1.0), 0.0)
    s = P[:, None, :] - v0
    u = np.sum(s * pv, axis=2) * inv
    qv = np.cross(s, e1)
    v = np.sum(d * qv, axis=2) * inv
    t = np.sum(e2 * qv, axis=2) * inv
    hit = ok & (u >= 0) & (u <= 1) & (v >= 0) & (u + v <= 1) & (t > eps) & (t < 1 - eps)
    return ~hit.any(axis=1)
