"""Array plumbing shared by the colour functions: channels-last inputs and kernel dispatch.

Every public conversion accepts an array of any leading shape with the
channels on the last axis, flattens it to ``(pixels, channels)``, and hands it
either to the NumPy reference (small inputs: no Numba import, no compile) or
to the Numba kernel (``KERNEL_MIN_PIXELS`` pixels or more).  Both paths give
the same numbers; the tests check it.
"""

from __future__ import annotations

import numpy as np

from . import reference

#: Inputs with at least this many pixels go to the Numba kernels.
KERNEL_MIN_PIXELS = 1 << 15


def as_float_array(a) -> np.ndarray:
    """``a`` as a float array: float32 and float64 kept, everything else float64."""
    a = np.asarray(a)
    if a.dtype == np.float32 or a.dtype == np.float64:
        return a
    if a.dtype.kind not in "biuf":                 # strings, objects, complex: not colours
        raise TypeError(f"expected numbers, got {a.dtype} values such as {a.ravel()[:1].tolist()}")
    return a.astype(np.float64)


def with_channels(a, channels: int, name: str) -> np.ndarray:
    """``a`` as a float array (:func:`as_float_array`) of shape (..., channels); a
    ValueError naming ``name`` and the shape otherwise."""
    a = as_float_array(a)
    if a.ndim == 0 or a.shape[-1] != channels:
        raise ValueError(f"{name} must have {channels} channels on its last axis, "
                         f"got shape {a.shape}")
    return a


def as_pixels(a, channels: int = 3, name: str = "input") -> tuple[np.ndarray, tuple]:
    """Flatten ``(..., channels)`` to a C-contiguous ``(pixels, channels)`` float array."""
    a = as_float_array(a)
    if a.ndim == 0 or a.shape[-1] != channels:
        raise ValueError(
            f"{name} must have {channels} channels on its last axis, got shape {a.shape}"
        )
    return np.ascontiguousarray(a.reshape(-1, channels)), a.shape


def use_kernel(pixels: int) -> bool:
    return pixels >= KERNEL_MIN_PIXELS


def apply_matrix(matrix: np.ndarray, a) -> np.ndarray:
    """``matrix @ a[..., :, None]`` for a (3, 3) matrix and a (..., 3) array.

    The result has ``a``'s float dtype (float64 for integer input).  NaN and
    infinity follow IEEE arithmetic.
    """
    flat, shape = as_pixels(a)
    matrix = np.asarray(matrix, dtype=np.float64)
    if use_kernel(len(flat)):
        from . import kernels

        out = np.empty_like(flat)
        kernels.apply_matrix3(len(flat), flat, np.ascontiguousarray(matrix), out)
    else:
        out = reference.apply_matrix3(flat, matrix)
    return out.reshape(shape)
