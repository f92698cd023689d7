"""Reading pixels (OpenGL 2.1 section 4.3): ``glReadPixels`` and ``glPixelStore``."""

from __future__ import annotations

import numpy as np

from ..constants import (GL_ALPHA, GL_BACK, GL_BACK_LEFT, GL_BGR, GL_BGRA, GL_BLUE,
                         GL_DEPTH_COMPONENT, GL_FLOAT, GL_FRONT, GL_GREEN, GL_INVALID_ENUM,
                         GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                         GL_PACK_ALIGNMENT, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH,
                         GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_PACK_SWAP_BYTES, GL_RED,
                         GL_RGB, GL_RGBA, GL_STENCIL_INDEX, GL_UNPACK_ALIGNMENT,
                         GL_UNPACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES, GL_UNSIGNED_BYTE)
from ..context import GLError
from .calls import gl
from .values import DTYPES

__all__ = ["glPixelStoref", "glPixelStorei", "glReadPixels"]

f32 = np.float32

# pixel store parameters accepted without effect (glReadPixels packs tightly; swapped bytes
# and bit order matter only for formats shadelab.gl does not read)
_ACCEPTED_STORE = (GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
                   GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES,
                   GL_UNPACK_LSB_FIRST)


def _to_unorm8(c):
    """Float colours to 8 bits: clamped, NaN as 0, rounded to nearest even, as Mesa converts."""
    c = np.clip(np.nan_to_num(c, nan=0.0), 0.0, 1.0).astype(f32)
    return np.rint(c * f32(255.0)).astype(np.uint8)


_FORMATS = {GL_RGBA: (0, 1, 2, 3), GL_RGB: (0, 1, 2), GL_RED: (0,), GL_GREEN: (1,), GL_BLUE: (2,),
            GL_ALPHA: (3,), GL_BGRA: (2, 1, 0, 3), GL_BGR: (2, 1, 0), GL_LUMINANCE: None,
            GL_LUMINANCE_ALPHA: None, GL_DEPTH_COMPONENT: None}


@gl(compiled=False)
def glReadPixels(ctx, x, y, width, height, format, type, array=None, outputType=None):
    """Read a block of the framebuffer, bottom row first.

    Returns what PyOpenGL returns when it returns an array: shape
    ``(width, height, components)`` (or ``(width, height)`` for one component)
    whose memory holds the rows of the block bottom first, so
    ``.reshape(height, width, -1)`` is the image. ``outputType=bytes`` gives
    the raw bytes instead. ``format``: GL_RGBA, GL_RGB, GL_BGRA, GL_BGR,
    GL_RED/GREEN/BLUE/ALPHA, GL_LUMINANCE(_ALPHA), GL_DEPTH_COMPONENT, GL_STENCIL_INDEX
    (with a stencil buffer);
    ``type``: GL_UNSIGNED_BYTE or GL_FLOAT.
    """
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    if format == GL_STENCIL_INDEX and getattr(ctx, "stencil", None) is None:
        raise GLError(GL_INVALID_OPERATION)      # no stencil buffer (section 4.3.2)
    if format == GL_DEPTH_COMPONENT and not ctx.depth_bits:
        raise GLError(GL_INVALID_OPERATION)      # no depth buffer
    if format not in _FORMATS and format != GL_STENCIL_INDEX:
        raise GLError(GL_INVALID_ENUM)
    if type not in (GL_UNSIGNED_BYTE, GL_FLOAT):
        if type in DTYPES:
            raise NotImplementedError(f"glReadPixels: type {type:#x}: only GL_UNSIGNED_BYTE and "
                                      "GL_FLOAT are supported")
        raise GLError(GL_INVALID_ENUM)
    ctx.flush()
    H, W = ctx.height, ctx.width
    ys = np.clip(np.arange(y, y + height), 0, H - 1)
    xs = np.clip(np.arange(x, x + width), 0, W - 1)
    inside = ((np.arange(y, y + height) >= 0) & (np.arange(y, y + height) < H))[:, None] & \
             ((np.arange(x, x + width) >= 0) & (np.arange(x, x + width) < W))[None, :]
    if format == GL_STENCIL_INDEX:        # the 8-bit stencil values (as floats with GL_FLOAT)
        sv = ctx.stencil[np.ix_(ys, xs)]
        img = np.where(inside, sv, 0).astype(f32 if type == GL_FLOAT else np.uint8)[..., None]
    elif format == GL_DEPTH_COMPONENT:
        d = ctx.vis.depth[np.ix_(ys, xs)].astype(np.float64)
        if type == GL_FLOAT:
            img = d.astype(f32)
        else:
            img = np.rint(np.clip(d, 0, 1) * 255).astype(np.uint8)
        img = np.where(inside, img, 0)[..., None]
    else:
        # the glReadBuffer choice: the front or the back buffer
        color, alpha = ctx.color_buffers[GL_BACK if ctx.read_buffer in (GL_BACK, GL_BACK_LEFT)
                                         else GL_FRONT]
        rgb = color[np.ix_(ys, xs)]
        a = alpha[np.ix_(ys, xs)]
        rgba = np.concatenate([rgb, a[..., None]], -1)
        rgba = _to_unorm8(rgba)
        if type == GL_FLOAT:        # what an 8-bit framebuffer holds, as floats (k / 255)
            rgba = rgba.astype(f32) / f32(255.0)
        rgba = np.where(inside[..., None], rgba, 0).astype(rgba.dtype)
        if format == GL_LUMINANCE or format == GL_LUMINANCE_ALPHA:
            lum = np.clip(rgba[..., :3].astype(np.float64).sum(-1) if type == GL_FLOAT else
                          rgba[..., :3].astype(np.int64).sum(-1), 0, 1 if type == GL_FLOAT else 255)
            parts = [lum] + ([rgba[..., 3]] if format == GL_LUMINANCE_ALPHA else [])
            img = np.stack(parts, -1).astype(rgba.dtype)
        else:
            img = rgba[..., list(_FORMATS[format])]
    img = np.ascontiguousarray(img)
    if outputType is bytes:
        return img.tobytes()
    c = img.shape[-1]
    out = img.reshape((width, height, c)) if c > 1 else img.reshape((width, height))
    if array is not None:
        np.asarray(array).reshape(-1)[:] = out.reshape(-1)
        return array
    return out


@gl(compiled=False)
def glPixelStorei(ctx, pname, param):
    """GL_UNPACK_ALIGNMENT (1, 2, 4, 8), GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS and
    GL_UNPACK_SKIP_PIXELS (>= 0) for texture images; the pack parameters are accepted
    (``glReadPixels`` always packs rows tightly)."""
    pname, v = int(pname), int(param)
    if pname in (GL_UNPACK_ALIGNMENT, GL_PACK_ALIGNMENT) and v not in (1, 2, 4, 8):
        raise GLError(GL_INVALID_VALUE)
    if v < 0:
        raise GLError(GL_INVALID_VALUE)
    if pname in ctx.unpack:
        ctx.unpack[pname] = v
    elif pname not in _ACCEPTED_STORE:
        raise GLError(GL_INVALID_ENUM)


glPixelStoref = glPixelStorei
