"""Argument conversions shared by the ``gl*`` functions: GL types, integer colours, vectors."""

from __future__ import annotations

import math
import struct

import numpy as np

from ..constants import (GL_BYTE, GL_DOUBLE, GL_FLOAT, GL_INT, GL_INVALID_ENUM, GL_SHORT,
                         GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT)
from ...budget import LIMITS
from ..context import GLError
from numpy.typing import ArrayLike

__all__ = ["DTYPES", "MAGNITUDE", "clamp01", "finite", "finite_scalar", "float_to_int_color",
           "int_color", "round_f32", "state_value", "vec_len"]

f32 = np.float32

# the NumPy type of each GL data type
DTYPES = {GL_BYTE: np.int8, GL_UNSIGNED_BYTE: np.uint8, GL_SHORT: np.int16,
          GL_UNSIGNED_SHORT: np.uint16, GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32,
          GL_FLOAT: np.float32, GL_DOUBLE: np.float64}


MAGNITUDE = LIMITS["magnitude"]
"""Largest |value| a colour, position or direction keeps: beyond it float32 lighting
overflows to inf, and inf - inf or 0 * inf is NaN."""


def finite(v: ArrayLike) -> np.ndarray:
    """``v`` as a float64 array with NaN -> 0 and values clamped to [-MAGNITUDE,
    MAGNITUDE] (±inf included). OpenGL leaves non-numbers unspecified (2.1 section
    2.1.1) but they must not stop the GL; this keeps them out of the colour buffer."""
    a = np.nan_to_num(np.asarray(v, np.float64), nan=0.0, posinf=MAGNITUDE, neginf=-MAGNITUDE)
    return np.clip(a, -MAGNITUDE, MAGNITUDE)


_F32 = struct.Struct("f")


def round_f32(x: float) -> float:
    """``float(np.float32(x))`` without NumPy: x rounded to the nearest float32 (ties to
    even; beyond the largest, ±inf; NaN stays NaN), in a fifth of the time (immediate-mode
    calls round every coordinate)."""
    x = float(x)
    try:
        return _F32.unpack(_F32.pack(x))[0]
    except OverflowError:                   # struct refuses what rounds to inf
        return math.copysign(math.inf, x)


def finite_scalar(x: float) -> float:
    """:func:`finite` of one number, without NumPy (immediate-mode calls take it per
    vertex: 40 us through NumPy)."""
    x = float(x)
    if x != x:
        return 0.0
    return min(max(x, -MAGNITUDE), MAGNITUDE)


def clamp01(v: ArrayLike) -> np.ndarray:
    """A colour clamped to [0, 1] as OpenGL clamps clear, fog and blend colours, NaN -> 0
    (what Mesa stores; ``np.clip`` would keep the NaN)."""
    return np.clip(np.nan_to_num(np.asarray(v, np.float64), nan=0.0), 0.0, 1.0)


def int_color(v: ArrayLike) -> np.ndarray:
    """Integer colour components to floats: [-2^31, 2^31 - 1] -> [-1, 1] (GL 2.1 table 2.9)."""
    return ((2.0 * np.asarray(v, np.float64) + 1.0) / (2.0 ** 32 - 1.0)).astype(f32)


def float_to_int_color(v: ArrayLike) -> np.ndarray:
    """Float colour components as ``glGet*iv`` returns them: [-1, 1] -> the int32 range."""
    v = np.asarray(v, np.float64)
    return np.clip(np.trunc(v * 2147483647.0), -2147483648, 2147483647).astype(np.int32)


def vec_len(pname: int, values: ArrayLike, n: int) -> np.ndarray:
    """``values`` as a flat float64 array of at least ``n`` numbers (ValueError otherwise).

    Three values for a 4-vector are padded with 0: PyOpenGL passes the three and the
    driver reads a fourth past them, which Mesa reads as 0 (``[1, 2, 3]`` as a light
    position is directional), as real programs that pass colours as RGB rely on.
    """
    a = np.asarray(values, np.float64).reshape(-1)
    if n == 4 and a.size == 3:
        a = np.append(a, 0.0)
    if a.size < n:
        raise ValueError(f"expected {n} values for pname {pname:#x}, got {a.size}")
    return a


def state_value(table: dict, pname: int) -> np.ndarray | np.float32:
    """``glGet*fv``'s answer: ``table[pname]`` copied (arrays) or as float32, and
    GL_INVALID_ENUM for a pname the table lacks."""
    if pname not in table:
        raise GLError(GL_INVALID_ENUM)
    v = table[pname]
    return v.copy() if isinstance(v, np.ndarray) else f32(v)
