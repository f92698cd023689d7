"""Homogeneous clipping of triangles in clip space.

Only triangles that cross the near plane (``z = -w``), leave a wide guard
band around the viewport or cross an enabled user clip plane (glClipPlane,
given in clip space) are clipped; the rasterizer handles the rest by
bounding boxes, as hardware does. A clipped triangle's new vertices are
written as barycentric weights of its three original vertices, so any
per-vertex attribute (eye position, normal, colour) follows by the same
weights: clip space is linear, so this is exact.
"""

from __future__ import annotations

import numpy as np
from numba import prange

from ..jit import by_size, kernel
from ..scene.mesh import bad_face_error

__all__ = ["GUARD_BAND_PX", "MAX_USER_PLANES", "ClipResult", "classify_reference",
           "clip_triangles", "clip_triangles_reference"]

GUARD_BAND_PX = 1 << 20   # |window coordinate| limit for the fixed-point rasterizer


class ClipResult:
    """Output of :func:`clip_triangles`.

    clip : (n + k, 3+1) clip coordinates: the originals, then k new vertices.
    faces : (m', 3) triangles to draw (indices into ``clip``).
    face_src : (m',) index of the input triangle each output triangle came from.
    new_src : (k,) input triangle of each new vertex; new_w : (k, 3) its weights
        over that triangle's vertices.
    """

    def __init__(self, clip: np.ndarray, faces: np.ndarray, face_src: np.ndarray,
                 new_src: np.ndarray, new_w: np.ndarray, n_orig: int) -> None:
        self.clip, self.faces, self.face_src = clip, faces, face_src
        self.new_src, self.new_w, self.n_orig = new_src, new_w, n_orig

    def extend(self, attr: np.ndarray, faces_in: np.ndarray) -> np.ndarray:
        """Per-vertex attribute (n, ...) -> (n + k, ...) with the new vertices'
        values interpolated."""
        if len(self.new_src) == 0:
            return attr
        corners = attr[faces_in[self.new_src]]            # (k, 3, ...)
        w = self.new_w.reshape(self.new_w.shape + (1,) * (attr.ndim - 1))
        return np.concatenate([attr, (corners * w).sum(axis=1).astype(attr.dtype)])


MAX_USER_PLANES = 6    # GL_MAX_CLIP_PLANES


def _planes(width, height, user_planes=None):
    """Clip planes as 4-vectors p with p . (x, y, z, w) >= 0 inside: the near plane,
    the guard band, then ``user_planes`` (k, 4) clip-space planes (k <= 6) if given."""
    gx = GUARD_BAND_PX / max(width, 1) * 2.0
    gy = GUARD_BAND_PX / max(height, 1) * 2.0
    fixed = np.array([[0, 0, 1, 1],          # near: z >= -w
                      [-1, 0, 0, gx], [1, 0, 0, gx],
                      [0, -1, 0, gy], [0, 1, 0, gy]], dtype=np.float64)
    if user_planes is None or len(user_planes) == 0:
        return fixed
    u = np.asarray(user_planes, np.float64).reshape(-1, 4)
    if len(u) > MAX_USER_PLANES:
        raise ValueError(f"clip_triangles: at most {MAX_USER_PLANES} user planes, got {len(u)}")
    return np.ascontiguousarray(np.vstack([fixed, u]))


@by_size
def _classify(clip, faces, planes, status):
    """status[t]: 0 wholly inside, 1 wholly outside one plane, 2 crosses a plane,
    3 names a vertex that does not exist (nothing is read for it)."""
    n = clip.shape[0]
    codes = np.empty(n, np.int32)
    for i in prange(n):
        c = 0
        for p in range(planes.shape[0]):
            d = (planes[p, 0] * clip[i, 0] + planes[p, 1] * clip[i, 1]
                 + planes[p, 2] * clip[i, 2] + planes[p, 3] * clip[i, 3])
            if not d >= 0:          # NaN counts as outside
                c |= 1 << p
        codes[i] = c
    for t in prange(faces.shape[0]):
        i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
        if min(i0, i1, i2) < 0 or max(i0, i1, i2) >= n:
            status[t] = 3
            continue
        a, b, c = codes[i0], codes[i1], codes[i2]
        if (a & b & c) != 0:
            status[t] = 1
        elif (a | b | c) != 0:
            status[t] = 2
        else:
            status[t] = 0


MAX_POLY = 16     # vertices a clipped triangle may have (11 planes add at most 11 to 3)


@kernel
def _clip_fans(clip, faces, planes, crossing, n0, new_clip, new_w, new_src, fan_faces, fan_src):
    """Sutherland-Hodgman for each triangle in ``crossing`` against every
    plane, in turn; the polygon left (if any) is written as new vertices
    (clip coordinates, weights over the triangle's corners, source triangle)
    and a fan of triangles over them. Capacity: ``MAX_POLY`` vertices and
    ``MAX_POLY - 2`` fan triangles per input. Returns (new vertices, fan
    triangles) written."""
    pc = np.empty((2, MAX_POLY, 4))
    pw = np.empty((2, MAX_POLY, 3))
    nv = 0
    nf = 0
    for t in crossing:
        for k in range(3):                  # element loops: a slice copy compiles its
            for c in range(4):              # shape-mismatch message (seconds of compile)
                pc[0, k, c] = clip[faces[t, k], c]
            for c in range(3):
                pw[0, k, c] = 1.0 if c == k else 0.0
        cur, m = 0, 3
        for p in range(planes.shape[0]):
            if m == 0:
                break
            nxt, mm = 1 - cur, 0
            for i in range(m):
                j = (i + 1) % m
                da = (pc[cur, i, 0] * planes[p, 0] + pc[cur, i, 1] * planes[p, 1]
                      + pc[cur, i, 2] * planes[p, 2] + pc[cur, i, 3] * planes[p, 3])
                db = (pc[cur, j, 0] * planes[p, 0] + pc[cur, j, 1] * planes[p, 1]
                      + pc[cur, j, 2] * planes[p, 2] + pc[cur, j, 3] * planes[p, 3])
                if mm + 2 > MAX_POLY:       # only non-finite input grows a polygon this far
                    mm = 0
                    break
                if da >= 0:
                    for c in range(4):
                        pc[nxt, mm, c] = pc[cur, i, c]
                    for c in range(3):
                        pw[nxt, mm, c] = pw[cur, i, c]
                    mm += 1
                if (da >= 0) != (db >= 0):
                    s = da / (da - db)
                    for c in range(4):
                        pc[nxt, mm, c] = pc[cur, i, c] + s * (pc[cur, j, c] - pc[cur, i, c])
                    for c in range(3):
                        pw[nxt, mm, c] = pw[cur, i, c] + s * (pw[cur, j, c] - pw[cur, i, c])
                    mm += 1
            cur, m = nxt, mm
        if m < 3:
            continue
        base = n0 + nv
        for i in range(m):
            for c in range(4):
                new_clip[nv, c] = pc[cur, i, c]
            for c in range(3):
                new_w[nv, c] = pw[cur, i, c]
            new_src[nv] = t
            nv += 1
        for i in range(1, m - 1):
            fan_faces[nf, 0], fan_faces[nf, 1], fan_faces[nf, 2] = base, base + i, base + i + 1
            fan_src[nf] = t
            nf += 1
    return nv, nf


def clip_triangles(clip: np.ndarray, faces: np.ndarray, width: int, height: int,
                   user_planes: np.ndarray | None = None) -> ClipResult:
    """Clip triangles against the near plane, the guard band and the user planes.

    clip : (n, 4) float64 clip coordinates; faces : (m, 3) int; user_planes :
    None or (k, 4) float64 (k <= 6) planes in clip space, a point kept where
    p . (x_c, y_c, z_c, w_c) >= 0 (an eye-space plane times the inverse
    projection: the same distance as p_eye . P_eye, as Mesa evaluates it).
    Triangles wholly outside a plane are dropped; those crossing one are cut
    into a fan of triangles (Sutherland-Hodgman, :func:`_clip_fans`; the
    readable twin is :func:`clip_triangles_reference`); the rest pass unchanged.
    """
    planes = _planes(width, height, user_planes)
    faces = np.ascontiguousarray(faces, dtype=np.int64).reshape(-1, 3)
    clip = np.ascontiguousarray(clip, dtype=np.float64)
    status = np.empty(len(faces), np.int8)
    if len(faces):
        _classify(clip, faces, planes, status)
    n = len(clip)
    worst = int(status.max()) if len(faces) else 0
    if worst == 3:
        raise bad_face_error(faces, n)
    if worst == 0:                                       # the common case: nothing to clip
        return ClipResult(clip, faces, np.arange(len(faces)), np.zeros(0, np.int64),
                          np.zeros((0, 3)), n)
    keep = np.flatnonzero(status == 0)
    crossing = np.flatnonzero(status == 2)
    k = len(crossing)
    new_clip = np.empty((k * MAX_POLY, 4))
    new_w = np.empty((k * MAX_POLY, 3))
    new_src = np.empty(k * MAX_POLY, np.int64)
    fan_faces = np.empty((k * (MAX_POLY - 2), 3), np.int64)
    fan_src = np.empty(k * (MAX_POLY - 2), np.int64)
    nv, nf = _clip_fans(clip, faces, planes, crossing, n, new_clip, new_w, new_src, fan_faces,
                        fan_src)
    return ClipResult(np.vstack([clip, new_clip[:nv]]),
                      np.concatenate([faces[keep], fan_faces[:nf]]),
                      np.concatenate([keep, fan_src[:nf]]).astype(np.int64),
                      new_src[:nv].copy(), new_w[:nv].copy(), n)


def classify_reference(clip: np.ndarray, faces: np.ndarray, planes: np.ndarray) -> np.ndarray:
    """NumPy twin of :func:`_classify`: (m,) int8 status per triangle, 0 wholly inside,
    1 wholly outside one plane, 2 crossing a plane, 3 naming a vertex that does not
    exist. clip (n, 4), faces (m, 3) int64, planes (p, 4) as :func:`_planes` gives."""
    n = len(clip)
    # the kernel's order of operations (a matrix product may round a vertex on a plane
    # to the other side)
    d = (clip[:, None, 0] * planes[:, 0] + clip[:, None, 1] * planes[:, 1]
         + clip[:, None, 2] * planes[:, 2] + clip[:, None, 3] * planes[:, 3])     # (n, p)
    out = ~(d >= 0)                                      # NaN counts as outside
    codes = (out * (1 << np.arange(len(planes), dtype=np.int64))).sum(axis=1)
    status = np.zeros(len(faces), np.int8)
    if not len(faces):
        return status
    bad = (faces.min(axis=1) < 0) | (faces.max(axis=1) >= n)
    f = np.where(bad[:, None], 0, faces)
    a, b, c = codes[f[:, 0]], codes[f[:, 1]], codes[f[:, 2]]
    status[(a | b | c) != 0] = 2
    status[(a & b & c) != 0] = 1
    status[bad] = 3
    return status


def clip_triangles_reference(clip: np.ndarray, faces: np.ndarray, width: int,
                             height: int, user_planes: np.ndarray | None = None) -> ClipResult:
    """Readable twin of :func:`clip_triangles` (a Python loop per crossing
    triangle, no kernel), for tests and the NumPy path (``numpy_path.py``)."""
    planes = _planes(width, height, user_planes)
    faces = np.ascontiguousarray(faces, dtype=np.int64).reshape(-1, 3)
    clip = np.ascontiguousarray(clip, dtype=np.float64)
    status = classify_reference(clip, faces, planes)
    n = len(clip)
    if (status == 3).any():
        raise bad_face_error(faces, n)
    if not status.any():                                 # the common case: nothing to clip
        return ClipResult(clip, faces, np.arange(len(faces)), np.zeros(0, np.int64),
                          np.zeros((0, 3)), n)
    keep = status == 0
    needs = status == 2
    face_src = np.flatnonzero(keep)
    out_faces = [faces[keep]]
    out_src = [face_src]
    new_clip, new_src, new_w = [], [], []
    eye = np.identity(3)
    for t in np.flatnonzero(needs):
        poly = [(clip[v], eye[k]) for k, v in enumerate(faces[t])]
        for p in planes:
            if not poly:
                break
            res = []
            for i in range(len(poly)):
                (a, wa), (b, wb) = poly[i], poly[(i + 1) % len(poly)]
                da, db = a @ p, b @ p
                if da >= 0:
                    res.append((a, wa))
                if (da >= 0) != (db >= 0):
                    s = da / (da - db)
                    res.append((a + s * (b - a), wa + s * (wb - wa)))
            poly = res
        if len(poly) < 3:
            continue
        base = n + len(new_clip)
        for c, w in poly:
            new_clip.append(c)
            new_src.append(t)
            new_w.append(w)
        for i in range(1, len(poly) - 1):
            out_faces.append(np.array([[base, base + i, base + i + 1]]))
            out_src.append(np.array([t]))
    all_clip = np.vstack([clip, np.array(new_clip).reshape(-1, 4)]) if new_clip else clip
    return ClipResult(all_clip, np.concatenate(out_faces).astype(np.int64),
                      np.concatenate(out_src).astype(np.int64),
                      np.array(new_src, dtype=np.int64), np.array(new_w).reshape(-1, 3), n)
