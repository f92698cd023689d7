"""Homogeneous clipping of triangles in clip space.

Only triangles that cross the near plane (``z = -w``) or leave a wide guard
band around the viewport are clipped; the rasterizer handles the rest by
bounding boxes, as hardware does. A clipped triangle's new vertices are
written as barycentric weights of its three original vertices, so any
per-vertex attribute (eye position, normal, colour) follows by the same
weights: clip space is linear, so this is exact.
"""

from __future__ import annotations

import numpy as np

__all__ = ["ClipResult", "clip_triangles", "GUARD_BAND_PX"]

GUARD_BAND_PX = 1 << 20   # |window coordinate| limit for the fixed-point rasterizer


class ClipResult:
    """Output of :func:`clip_triangles`.

    clip : (n + k, 3+1) clip coordinates: the originals, then k new vertices.
    faces : (m', 3) triangles to draw (indices into ``clip``).
    face_src : (m',) index of the input triangle each output triangle came from.
    new_src : (k,) input triangle of each new vertex; new_w : (k, 3) its weights
        over that triangle's vertices.
    """

    def __init__(self, clip, faces, face_src, new_src, new_w, n_orig):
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


def _planes(width, height):
    """Clip planes as 4-vectors p with p . (x, y, z, w) >= 0 inside."""
    gx = GUARD_BAND_PX / max(width, 1) * 2.0
    gy = GUARD_BAND_PX / max(height, 1) * 2.0
    return np.array([[0, 0, 1, 1],          # near: z >= -w
                     [-1, 0, 0, gx], [1, 0, 0, gx],
                     [0, -1, 0, gy], [0, 1, 0, gy]], dtype=np.float64)


def clip_triangles(clip: np.ndarray, faces: np.ndarray, width: int, height: int) -> ClipResult:
    """Clip triangles against the near plane and the guard band.

    clip : (n, 4) float64 clip coordinates; faces : (m, 3) int.
    Triangles wholly outside a plane are dropped; those crossing one are cut
    into a fan of triangles (Sutherland-Hodgman); the rest pass unchanged.
    """
    planes = _planes(width, height)
    d = np.einsum("nk,pk->np", clip, planes)             # (n, planes)
    inside = d >= 0
    fin = inside[faces]                                  # (m, 3, planes)
    all_in = fin.all(axis=1).all(axis=1)
    any_plane_all_out = (~fin).all(axis=1).any(axis=1)
    needs = ~all_in & ~any_plane_all_out
    keep = all_in
    face_src = np.flatnonzero(keep)
    out_faces = [faces[keep]]
    out_src = [face_src]
    new_clip, new_src, new_w = [], [], []
    n = len(clip)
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
