"""Transforms: points and normals between frames, clip to window coordinates."""

from __future__ import annotations

import numpy as np

__all__ = ["transform_points", "transform_normals", "normal_matrix", "to_clip"]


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
    h = np.empty((len(p_eye), 4))
    h[:, :3] = p_eye
    h[:, 3] = 1.0
    return h @ projection.T
