"""Transforms: points and normals between frames, clip to window coordinates."""

from __future__ import annotations

import numpy as np
from numba import prange

from ..jit import by_size

__all__ = ["transform_points", "transform_normals", "normal_matrix", "to_clip", "affine_points"]


@by_size(size_arg=1)
def _affine(m, p, out):
    for i in prange(p.shape[0]):
        x, y, z = p[i, 0], p[i, 1], p[i, 2]
        for r in range(out.shape[1]):
            out[i, r] = m[r, 0] * x + m[r, 1] * y + m[r, 2] * z + m[r, 3]


def affine_points(m: np.ndarray, p: np.ndarray, rows: int = 3) -> np.ndarray:
    """``m @ (p, 1)`` for points (n, 3), keeping the first ``rows`` (3 or 4) rows
    of the result: (n, rows) float64. With a rotation-only ``m`` (zero translation)
    it also maps normals under rigid transforms."""
    p = np.ascontiguousarray(p, dtype=np.float64)
    out = np.empty((len(p), rows))
    if len(p):
        _affine(np.ascontiguousarray(m, dtype=np.float64), p, out)
    return out


def transform_points(m: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Affine transform of points (n, 3) by a 4x4 matrix (its last row taken as 0 0 0 1)."""
    return p @ m[:3, :3].T + m[:3, 3]


def normal_matrix(m: np.ndarray) -> np.ndarray:
    """The inverse transpose of the upper 3x3, which keeps normals perpendicular
    to surfaces under non-uniform scale."""
    return np.linalg.inv(m[:3, :3]).T


def transform_normals(m: np.ndarray, n: np.ndarray, normalize: bool = True) -> np.ndarray:
    """Normals (n, 3) by the inverse transpose of ``m``; unit length if ``normalize``."""
    out = n @ normal_matrix(m).T
    if normalize:
        length = np.linalg.norm(out, axis=1, keepdims=True)
        out = out / np.where(length > 0, length, 1.0)
    return out


def to_clip(projection: np.ndarray, p_eye: np.ndarray) -> np.ndarray:
    """Eye-space points (n, 3) -> homogeneous clip coordinates (n, 4)."""
    return affine_points(projection, p_eye, 4)
