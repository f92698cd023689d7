"""Polygon stipple (OpenGL 2.1 section 3.5.2): ``glPolygonStipple``, ``glGetPolygonStipple``.

With GL_POLYGON_STIPPLE enabled a filled polygon's fragment at window (x, y) is discarded
unless bit (x mod 32, y mod 32) of the 32x32 mask is set. Bits are unpacked as a bitmap's
(glBitmap): rows of 4 bytes bottom row first, most significant bit first unless
GL_UNPACK_LSB_FIRST, with the unpack alignment, row length and skips. Points, lines and
polygons drawn as points or lines are not stippled.

The discard runs after the rasterizer, at no compile cost: the pixels of the draw's masked
positions are put back as they were before it (colour, alpha, depth, stencil), which is
what discarding each fragment there before any test or write leaves.
"""

from __future__ import annotations

import numpy as np

from ..constants import GL_POLYGON_STIPPLE
from .calls import gl
from .pixels import bitmap_bits

__all__ = ["glGetPolygonStipple", "glPolygonStipple"]


@gl(compiled=False)
def glPolygonStipple(ctx, mask, unpacked=None):
    """Set the 32x32 stipple mask from ``mask`` (bytes or a uint8 array, 128 bytes with the
    default unpack state). Compiled into a display list, the bits are read then
    (``unpacked``: (32, 32) bool, [y, x])."""
    if unpacked is None:
        unpacked = bitmap_bits(ctx, 32, 32, mask)
    if ctx.compiling is not None and not ctx.compile_call(
            "glPolygonStipple", (None,), {"unpacked": unpacked}):
        return
    ctx.bump()
    if ctx.enabled[GL_POLYGON_STIPPLE]:
        ctx.state_change()
    ctx.polygon_stipple = np.array(unpacked, bool).reshape(32, 32)


@gl(compiled=False)
def glGetPolygonStipple(ctx):
    """The mask as 128 bytes (uint8 array), bottom row first, most significant bit first."""
    return np.packbits(ctx.polygon_stipple, axis=1, bitorder="big").reshape(-1)


def window_mask(stipple, height, width):
    """(height, width) bool: the window pixels the stipple ``stipple`` (32, 32) lets through."""
    reps = (-(-height // 32), -(-width // 32))
    return np.tile(stipple, reps)[:height, :width]
