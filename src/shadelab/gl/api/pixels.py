"""Pixel rectangles (OpenGL 2.1 sections 3.6, 3.7, 4.3): reading, drawing, copying, bitmaps.

``glReadPixels`` reads the framebuffer; ``glDrawPixels``, ``glBitmap`` and
``glCopyPixels`` make fragments at the current raster position
(:mod:`.rasterpos`) that go through the per-fragment operations
(``shadelab.raster.pixels.write_fragments``: scissor, depth test with the
raster position's depth, colour and depth writes), nothing when the raster
position is invalid. Client memory is read with the ``glPixelStore`` unpack
state by the one unpacker of texture images (``textures.unpack_rgba``);
``glPixelTransfer`` scales and biases the components, ``glPixelZoom`` sizes
the rectangle (negative factors mirror it). Pixel fragments are neither
textured nor fogged here (see docs/gl.md).
"""

from __future__ import annotations

import math

import numpy as np

from ..constants import (GL_ALPHA, GL_BACK, GL_BACK_LEFT, GL_BGR, GL_BGRA, GL_BLUE,
                         GL_DEPTH_COMPONENT, GL_FLOAT, GL_FRONT, GL_GREEN, GL_INVALID_ENUM,
                         GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                         GL_PACK_ALIGNMENT, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH,
                         GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_PACK_SWAP_BYTES, GL_RED,
                         GL_RGB, GL_RGBA, GL_STENCIL_INDEX, GL_UNPACK_ALIGNMENT,
                         GL_UNPACK_LSB_FIRST, GL_UNPACK_SWAP_BYTES, GL_UNSIGNED_BYTE)
from ...raster.pixels import write_fragments, write_unorm8, zoom_indices
from ..constants import (GL_ALPHA_BIAS, GL_ALPHA_SCALE, GL_BITMAP, GL_BLUE_BIAS, GL_BLUE_SCALE,
                         GL_COLOR, GL_COLOR_INDEX, GL_DEPTH, GL_DEPTH_BIAS, GL_DEPTH_SCALE,
                         GL_GREEN_BIAS, GL_GREEN_SCALE, GL_INDEX_OFFSET, GL_INDEX_SHIFT,
                         GL_MAP_COLOR, GL_MAP_STENCIL, GL_RED_BIAS, GL_RED_SCALE, GL_RENDER,
                         GL_STENCIL, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_PIXELS,
                         GL_UNPACK_SKIP_ROWS, GL_ZOOM_X, GL_ZOOM_Y)
from ..constants import (GL_MAX_PIXEL_MAP_TABLE, GL_PIXEL_MAP_A_TO_A, GL_PIXEL_MAP_B_TO_B,
                         GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_I_TO_A, GL_PIXEL_MAP_I_TO_B,
                         GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_I_TO_R,
                         GL_PIXEL_MAP_I_TO_I_SIZE, GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_S_TO_S)
from ..constants import (GL_BITMAP_TOKEN, GL_COPY_PIXEL_TOKEN, GL_DRAW_PIXEL_TOKEN,
                         GL_FEEDBACK)
from ..constants import GL_TEXTURE_1D, GL_TEXTURE_2D
from ..context import GLError
from .calls import gl
from .feedback import feedback_raster
from .textures import unpack_rgba, unpack_values
from .values import DTYPES

__all__ = ["glBitmap", "glCopyPixels", "glDrawPixels", "glGetPixelMapfv", "glGetPixelMapuiv",
           "glGetTexImage",
           "glGetPixelMapusv", "glPixelMapfv", "glPixelMapuiv", "glPixelMapusv", "glPixelStoref",
           "glPixelStorei", "glPixelTransferf", "glPixelTransferi", "glPixelZoom",
           "glReadPixels"]

f32 = np.float32

# pixel store parameters accepted without effect (glReadPixels packs tightly; swapped bytes
# matter only for types wider than a byte, which shadelab.gl reads in the machine's order)
_ACCEPTED_STORE = (GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
                   GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST)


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
    (with a stencil buffer; GL_COLOR_INDEX is GL_INVALID_OPERATION, the framebuffer being
    RGBA); ``type``: GL_UNSIGNED_BYTE or GL_FLOAT, or GL_BITMAP with GL_STENCIL_INDEX
    (bit = index & 1; (height, ceil(width / 8)) uint8, most significant bit first).
    """
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    if format == GL_STENCIL_INDEX and getattr(ctx, "stencil", None) is None:
        raise GLError(GL_INVALID_OPERATION)      # no stencil buffer (section 4.3.2)
    if format == GL_DEPTH_COMPONENT and not ctx.depth_bits:
        raise GLError(GL_INVALID_OPERATION)      # no depth buffer
    if format == GL_COLOR_INDEX:
        raise GLError(GL_INVALID_OPERATION)      # an RGBA framebuffer holds no indices
    if format not in _FORMATS and format != GL_STENCIL_INDEX:
        raise GLError(GL_INVALID_ENUM)
    if type == GL_BITMAP and format != GL_STENCIL_INDEX:
        raise GLError(GL_INVALID_ENUM)           # bitmaps hold indices only
    if type not in (GL_UNSIGNED_BYTE, GL_FLOAT, GL_BITMAP):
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
    if format == GL_STENCIL_INDEX:
        # the 8-bit stencil values through shift, offset and S_TO_S (as floats with
        # GL_FLOAT, their low 8 bits with GL_UNSIGNED_BYTE)
        sv = transfer_stencil(ctx, ctx.stencil[np.ix_(ys, xs)])
        if type == GL_BITMAP:
            # bit = index & 1, rows of ceil(width / 8) bytes, most significant bit first
            bits = np.where(inside, sv & 1, 0).astype(np.uint8)
            packed = np.packbits(bits, axis=1) if width else np.zeros((height, 0), np.uint8)
            return packed.tobytes() if outputType is bytes else packed
        sv = sv.astype(f32) if type == GL_FLOAT else (sv & 0xFF).astype(np.uint8)
        img = np.where(inside, sv, 0).astype(sv.dtype)[..., None]
    elif format == GL_DEPTH_COMPONENT:
        d = _transfer_depth(ctx, ctx.vis.depth[np.ix_(ys, xs)]).astype(np.float64)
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
        # what an 8-bit framebuffer holds (k / 255), through scale, bias and the colour maps
        held = rgba.astype(f32) / f32(255.0)
        if type == GL_FLOAT:
            rgba = _transfer_color(ctx, held)
        else:
            rgba = _to_unorm8(_transfer_color(ctx, held, True))
        rgba = np.where(inside[..., None], rgba, 0).astype(rgba.dtype)
        img = _rgba_as(rgba, format, type)
    return _returned(img, width, height, array, outputType)


def _typed_read(suffix, type_):
    """PyOpenGL's glReadPixels<suffix>(x, y, width, height, format): glReadPixels with
    ``type`` fixed (f GL_FLOAT, ub GL_UNSIGNED_BYTE; the others name their type in the
    NotImplementedError glReadPixels gives)."""
    def read(x, y, width, height, format, array=None, outputType=None):
        return glReadPixels(x, y, width, height, format, type_, array, outputType)
    read.__name__ = read.__qualname__ = f"glReadPixels{suffix}"
    read.__doc__ = f"glReadPixels with type {type_:#06x} (PyOpenGL's typed spelling)."
    return read


# GL_BYTE, GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_SHORT, GL_INT, GL_UNSIGNED_INT, GL_FLOAT,
# GL_DOUBLE
for _s, _t in (("b", 0x1400), ("ub", 0x1401), ("s", 0x1402), ("us", 0x1403), ("i", 0x1404),
               ("ui", 0x1405), ("f", 0x1406), ("d", 0x140A)):
    globals()[f"glReadPixels{_s}"] = _typed_read(_s, _t)
    __all__.append(f"glReadPixels{_s}")


def _rgba_as(rgba, format, type, lum_sum=True):
    """(h, w, 4) RGBA (uint8 for GL_UNSIGNED_BYTE, else float) -> the components of a
    colour ``format`` (section 4.3.2, "Conversion of RGBA values": L = R + G + B clamped;
    ``lum_sum=False``: L = R, as Mesa's glGetTexImage reads it)."""
    if (format == GL_LUMINANCE or format == GL_LUMINANCE_ALPHA) and not lum_sum:
        parts = [rgba[..., 0]] + ([rgba[..., 3]] if format == GL_LUMINANCE_ALPHA else [])
        return np.stack(parts, -1)
    if format == GL_LUMINANCE or format == GL_LUMINANCE_ALPHA:
        lum = np.clip(rgba[..., :3].astype(np.float64).sum(-1) if type == GL_FLOAT else
                      rgba[..., :3].astype(np.int64).sum(-1), 0, 1 if type == GL_FLOAT else 255)
        parts = [lum] + ([rgba[..., 3]] if format == GL_LUMINANCE_ALPHA else [])
        return np.stack(parts, -1).astype(rgba.dtype)
    return rgba[..., list(_FORMATS[format])]


def _returned(img, width, height, array, outputType):
    """An (h, w, c) image as PyOpenGL's image reads return it: (width, height, c) (or
    (width, height)) over its rows bottom first, bytes with ``outputType=bytes``, or
    written into ``array``."""
    img = np.ascontiguousarray(img)
    if outputType is bytes:
        return img.tobytes()
    c = img.shape[-1]
    out = img.reshape((width, height, c)) if c > 1 else img.reshape((width, height))
    if array is not None:
        np.asarray(array).reshape(-1)[:] = out.reshape(-1)
        return array
    return out


# a level's texels as GetTexImage reads them (GL 2.1 table 6.1): (R, G, B, A) from the
# stored RGBA of each base format; None: 0 (colour) or 1 (alpha)
_TEX_RGBA = {"ALPHA": (None, None, None, 3), "LUMINANCE": (0, None, None, None),
             "LUMINANCE_ALPHA": (0, None, None, 3), "INTENSITY": (0, None, None, None),
             "RGB": (0, 1, 2, None), "RGBA": (0, 1, 2, 3)}


@gl(compiled=False)
def glGetTexImage(ctx, target, level, format, type, array=None, outputType=None):
    """A level of the bound GL_TEXTURE_1D or GL_TEXTURE_2D texture, as glReadPixels
    returns an image (PyOpenGL's shape (width, height, c) over the rows bottom first;
    ``outputType=bytes``: the raw bytes). The texels become RGBA as GL 2.1 table 6.1 says
    (LUMINANCE L -> (L, 0, 0, 1), INTENSITY I -> (I, 0, 0, 1), ALPHA -> (0, 0, 0, A)),
    then the components of ``format`` (GL_RGBA, GL_RGB, GL_BGR(A), GL_RED/GREEN/BLUE/
    ALPHA, GL_LUMINANCE(_ALPHA) with L = R as Mesa reads it, not the sum glReadPixels
    takes; GL_DEPTH_COMPONENT for depth textures) in ``type``
    GL_UNSIGNED_BYTE or GL_FLOAT; no pixel transfer. A level never given: an empty image."""
    from .textures import MAX_LEVELS, check_target
    target = check_target(target, (GL_TEXTURE_1D, GL_TEXTURE_2D), "glGetTexImage")
    level, format, type = int(level), int(format), int(type)
    if level < 0 or level >= MAX_LEVELS:
        raise GLError(GL_INVALID_VALUE)
    if format not in _FORMATS or format == GL_STENCIL_INDEX:
        raise GLError(GL_INVALID_ENUM)
    if type not in (GL_UNSIGNED_BYTE, GL_FLOAT):
        if type in DTYPES:
            raise NotImplementedError(f"glGetTexImage: type {type:#x}: only GL_UNSIGNED_BYTE "
                                      "and GL_FLOAT are supported")
        raise GLError(GL_INVALID_ENUM)
    ctx.flush()
    tex = ctx.bound_texture(target)
    img = tex.levels[level] if level < len(tex.levels) else None
    if img is None:
        return _returned(np.zeros((0, 0, 1), np.uint8 if type == GL_UNSIGNED_BYTE else f32),
                         0, 0, array, outputType)
    fmt = tex.level_formats[level]
    if (format == GL_DEPTH_COMPONENT) != (fmt == "DEPTH_COMPONENT"):
        raise GLError(GL_INVALID_OPERATION)     # depth from a colour texture, or the reverse
    h, w = img.shape[:2]
    if format == GL_DEPTH_COMPONENT:
        d = img[..., :1].astype(f32)
        out = d if type == GL_FLOAT else np.rint(np.clip(d, 0, 1) * 255).astype(np.uint8)
        return _returned(out, w, h, array, outputType)
    rgba = np.zeros((h, w, 4), f32)
    rgba[..., 3] = 1.0
    for c, k in enumerate(_TEX_RGBA[fmt]):
        if k is not None:
            rgba[..., c] = img[..., k]
    rgba = rgba if type == GL_FLOAT else _to_unorm8(rgba)
    return _returned(_rgba_as(rgba, format, type, lum_sum=False), w, h, array, outputType)


@gl(compiled=False)
def glPixelStorei(ctx, pname, param):
    """GL_UNPACK_ALIGNMENT (1, 2, 4, 8), GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS,
    GL_UNPACK_SKIP_PIXELS (>= 0) and GL_UNPACK_LSB_FIRST (bitmaps) for texture images,
    glDrawPixels and glBitmap; the pack parameters are kept (gluScaleImage writes with
    them; ``glReadPixels`` returns arrays, rows packed tightly)."""
    pname, v = int(pname), int(param)
    if pname in (GL_UNPACK_ALIGNMENT, GL_PACK_ALIGNMENT) and v not in (1, 2, 4, 8):
        raise GLError(GL_INVALID_VALUE)
    if v < 0:
        raise GLError(GL_INVALID_VALUE)
    if pname in ctx.unpack:
        ctx.unpack[pname] = v
    elif pname in ctx.pack:
        ctx.pack[pname] = v
    elif pname not in _ACCEPTED_STORE:
        raise GLError(GL_INVALID_ENUM)


glPixelStoref = glPixelStorei


# -- pixel transfer and zoom -------------------------------------------------------------

_SCALE_BIAS = {GL_RED_SCALE: ("scale", 0), GL_GREEN_SCALE: ("scale", 1),
               GL_BLUE_SCALE: ("scale", 2), GL_ALPHA_SCALE: ("scale", 3),
               GL_RED_BIAS: ("bias", 0), GL_GREEN_BIAS: ("bias", 1), GL_BLUE_BIAS: ("bias", 2),
               GL_ALPHA_BIAS: ("bias", 3)}


@gl(flush=True)
def glPixelTransferf(ctx, pname, param):
    """Scale and bias of the colour (GL_RED_SCALE... GL_ALPHA_BIAS) and depth
    (GL_DEPTH_SCALE, GL_DEPTH_BIAS) components of drawn and copied pixels, and
    GL_INDEX_SHIFT/GL_INDEX_OFFSET (stencil indices); GL_MAP_COLOR/GL_MAP_STENCIL turn
    the glPixelMap lookups on (any nonzero value) or off."""
    pname, v = int(pname), float(param)
    px = ctx.pixel
    if pname in _SCALE_BIAS:
        what, i = _SCALE_BIAS[pname]
        getattr(px, what)[i] = f32(v)
    elif pname == GL_DEPTH_SCALE:
        px.depth_scale = f32(v)
    elif pname == GL_DEPTH_BIAS:
        px.depth_bias = f32(v)
    elif pname == GL_MAP_COLOR:
        px.map_color = v != 0.0
    elif pname == GL_MAP_STENCIL:
        px.map_stencil = v != 0.0
    elif pname == GL_INDEX_SHIFT:
        px.index_shift = int(v)
    elif pname == GL_INDEX_OFFSET:
        px.index_offset = int(v)
    else:
        raise GLError(GL_INVALID_ENUM)


glPixelTransferi = glPixelTransferf


@gl(flush=True)
def glPixelZoom(ctx, xfactor, yfactor):
    """Zoom factors of glDrawPixels and glCopyPixels (negative ones mirror the rectangle)."""
    ctx.pixel.zoom = (f32(xfactor), f32(yfactor))


def pixel_queries(ctx):
    """The pixel transfer, zoom and unpack state values for ``glGet*`` (tables 6.17, 6.18)."""
    px = ctx.pixel
    q = {GL_ZOOM_X: float(px.zoom[0]), GL_ZOOM_Y: float(px.zoom[1]),
         GL_DEPTH_SCALE: float(px.depth_scale), GL_DEPTH_BIAS: float(px.depth_bias),
         GL_MAP_COLOR: float(px.map_color), GL_MAP_STENCIL: float(px.map_stencil),
         GL_INDEX_SHIFT: px.index_shift, GL_INDEX_OFFSET: px.index_offset,
         GL_UNPACK_LSB_FIRST: float(ctx.unpack[GL_UNPACK_LSB_FIRST]),
         GL_UNPACK_SWAP_BYTES: float(ctx.unpack[GL_UNPACK_SWAP_BYTES])}
    for pname, (what, i) in _SCALE_BIAS.items():
        q[pname] = float(getattr(px, what)[i])
    for k in range(10):
        q[GL_PIXEL_MAP_I_TO_I_SIZE + k] = len(px.maps[GL_PIXEL_MAP_I_TO_I + k])
    q[GL_MAX_PIXEL_MAP_TABLE] = MAX_PIXEL_MAP_TABLE
    return q


# -- pixel maps (section 3.6.3) ----------------------------------------------------------

MAX_PIXEL_MAP_TABLE = 256               # Mesa's; the specification asks at least 32
_INDEX_MAPS = (GL_PIXEL_MAP_I_TO_I, GL_PIXEL_MAP_S_TO_S)
_RGBA_MAPS = (GL_PIXEL_MAP_R_TO_R, GL_PIXEL_MAP_G_TO_G, GL_PIXEL_MAP_B_TO_B,
              GL_PIXEL_MAP_A_TO_A)
_UI_MAX, _US_MAX = 4294967295.0, 65535.0


def _pixel_map(ctx, call, map, mapsize, values, scale):
    """Validate and store a pixel map: (mapsize,) values, divided by ``scale`` (2^32 - 1,
    2^16 - 1, or None for floats) for the colour maps, which hold [0, 1]; the index
    maps (I_TO_I, S_TO_S) hold integers (floats rounded to the nearest)."""
    map = int(map)
    if values is None:                      # glPixelMapfv(map, values): the size is theirs
        values, mapsize = mapsize, len(np.atleast_1d(np.asarray(mapsize)))
    mapsize = int(mapsize)
    if not GL_PIXEL_MAP_I_TO_I <= map <= GL_PIXEL_MAP_A_TO_A:
        raise GLError(GL_INVALID_ENUM)
    if mapsize < 1 or mapsize > MAX_PIXEL_MAP_TABLE:
        raise GLError(GL_INVALID_VALUE)
    # maps indexed by a colour or stencil index: their size is a power of two
    if map <= GL_PIXEL_MAP_I_TO_A and mapsize & (mapsize - 1):
        raise GLError(GL_INVALID_VALUE)
    v = np.asarray(values, np.float64).reshape(-1)
    if v.size < mapsize:
        raise ValueError(f"{call}: a map of {mapsize} entries needs {mapsize} values, "
                         f"got {v.size}")
    v = v[:mapsize].copy()
    if map in _INDEX_MAPS:
        if scale is None:                   # to the nearest integer, halves away from 0
            v = np.sign(v) * np.floor(np.abs(v) + 0.5)
    else:
        v = np.clip(np.nan_to_num(v if scale is None else v / scale, nan=0.0), 0.0, 1.0)
        v = v.astype(f32).astype(np.float64)      # held as float32, as the GL's floats
    # recorded as glPixelMapfv of the converted values (a replay converts nothing again)
    if ctx.compiling is not None and not ctx.compile_call("glPixelMapfv",
                                                          (map, mapsize, v.copy())):
        return
    ctx.bump()
    ctx.state_change()
    ctx.pixel.maps[map] = v


@gl(compiled=False)
def glPixelMapfv(ctx, map, mapsize, values=None):
    """Set pixel map ``map`` (GL_PIXEL_MAP_I_TO_I ... GL_PIXEL_MAP_A_TO_A) to ``mapsize``
    entries (1 ... GL_MAX_PIXEL_MAP_TABLE = 256, a power of two for the I_TO_* and S_TO_S
    maps, else GL_INVALID_VALUE) from ``values`` (floats: colour maps clamped to [0, 1],
    index maps rounded to integers); ``glPixelMapfv(map, values)`` takes the size from
    ``values``. The R_TO_R ... A_TO_A maps apply with GL_MAP_COLOR on, S_TO_S with
    GL_MAP_STENCIL; the I_TO_R ... I_TO_A maps turn colour indices into RGBA
    (GL_COLOR_INDEX images of glDrawPixels and glTexImage, whatever GL_MAP_COLOR); I_TO_I
    is stored and queried (an RGBA context keeps no indices)."""
    _pixel_map(ctx, "glPixelMapfv", map, mapsize, values, None)


@gl(compiled=False)
def glPixelMapuiv(ctx, map, mapsize, values=None):
    """``glPixelMapfv`` with unsigned ints: colour maps take value / (2^32 - 1), index
    maps the value."""
    _pixel_map(ctx, "glPixelMapuiv", map, mapsize, values, _UI_MAX)


@gl(compiled=False)
def glPixelMapusv(ctx, map, mapsize, values=None):
    """``glPixelMapfv`` with unsigned shorts: colour maps take value / 65535, index maps
    the value."""
    _pixel_map(ctx, "glPixelMapusv", map, mapsize, values, _US_MAX)


def _get_pixel_map(ctx, map):
    map = int(map)
    if not GL_PIXEL_MAP_I_TO_I <= map <= GL_PIXEL_MAP_A_TO_A:
        raise GLError(GL_INVALID_ENUM)
    return map, ctx.pixel.maps[map]


@gl(compiled=False)
def glGetPixelMapfv(ctx, map, values=None):
    """The entries of pixel map ``map``: (GL_PIXEL_MAP_*_SIZE,) float32 (also written
    into ``values`` when given)."""
    _, v = _get_pixel_map(ctx, map)
    return _give(v.astype(f32), values)


@gl(compiled=False)
def glGetPixelMapuiv(ctx, map, values=None):
    """The entries of ``map`` as uint32: colour entries times 2^32 - 1 (truncated, as
    Mesa), index entries clamped to [0, 2^32 - 1]."""
    m, v = _get_pixel_map(ctx, map)
    out = (np.clip(v, 0, _UI_MAX) if m in _INDEX_MAPS else
           np.floor(v * _UI_MAX))
    return _give(out.astype(np.uint32), values)


@gl(compiled=False)
def glGetPixelMapusv(ctx, map, values=None):
    """The entries of ``map`` as uint16: colour entries times 65535 rounded, index entries
    clamped to [0, 65535]."""
    m, v = _get_pixel_map(ctx, map)
    out = (np.clip(v, 0, _US_MAX) if m in _INDEX_MAPS else np.rint(v * _US_MAX))
    return _give(out.astype(np.uint16), values)


def _give(out, values):
    if values is not None:
        np.asarray(values).reshape(-1)[:len(out)] = out
        return values
    return out


def _map_rgba(px, out):
    """The RGBA-to-RGBA lookups of (..., 4) float32 ``out`` in [0, 1], in place: component
    c becomes map[round(c (size - 1))] (float32 arithmetic, halves up, as Mesa)."""
    for c, pname in enumerate(_RGBA_MAPS):
        m = px.maps[pname]
        i = np.floor(out[..., c] * f32(len(m) - 1) + f32(0.5)).astype(np.int64)
        out[..., c] = m.astype(f32)[np.clip(i, 0, len(m) - 1)]
    return out


def _index_arithmetic(px, s):
    """Arithmetic on indices (section 3.6.5): (h, w) int64 indices shifted by
    GL_INDEX_SHIFT (left when positive) and offset by GL_INDEX_OFFSET. The indices are
    fixed-point numbers with no fraction bits (the specification leaves the count open;
    Mesa keeps none), so a right shift drops the bits it moves out."""
    s = np.asarray(s, np.int64)
    sh = int(px.index_shift)
    s = (s << sh) if sh >= 0 else (s >> -sh)
    return s + int(px.index_offset)


def transfer_stencil(ctx, s):
    """Index shift and offset, then with GL_MAP_STENCIL the S_TO_S lookup (index masked
    by size - 1) of (h, w) int64 stencil indices (section 3.6.5); the result int64."""
    px = ctx.pixel
    s = _index_arithmetic(px, s)
    if px.map_stencil:
        m = px.maps[GL_PIXEL_MAP_S_TO_S]
        s = m.astype(np.int64)[s & (len(m) - 1)]
    return s


_I_TO_RGBA = (GL_PIXEL_MAP_I_TO_R, GL_PIXEL_MAP_I_TO_G, GL_PIXEL_MAP_I_TO_B,
              GL_PIXEL_MAP_I_TO_A)


def index_to_rgba(ctx, i):
    """Colour indices to RGBA in an RGBA context (section 3.6.5, "Arithmetic on Indices"
    then "Color Index Lookup"): (h, w) int64 indices shifted and offset, then each of R,
    G, B, A looked up in its I_TO_R ... I_TO_A map at index & (size - 1); the result
    (h, w, 4) float32 in [0, 1]. GL_MAP_COLOR does not matter here, and the component
    scale, bias and R_TO_R ... A_TO_A maps come before this step, so they do not apply
    to it."""
    px = ctx.pixel
    i = _index_arithmetic(px, i)
    out = np.empty(i.shape + (4,), f32)
    for c, pname in enumerate(_I_TO_RGBA):
        m = px.maps[pname].astype(f32)
        out[..., c] = m[i & (len(m) - 1)]
    return out


def unpack_indices(ctx, pixels, width, height, type, call="glDrawPixels"):
    """A GL_COLOR_INDEX or GL_STENCIL_INDEX image's (height, width) int64 indices, read
    with the unpack state: integer types their values (signed ones two's complement),
    GL_FLOAT truncated toward zero (fixed point without fraction bits, as Mesa),
    GL_BITMAP one bit a pixel (``bitmap_bits``)."""
    if type == GL_BITMAP:
        return _bitmap_bits(ctx, width, height, pixels, call).astype(np.int64)
    v = unpack_values(ctx, pixels, width, height, 1, type, call, normalized=False)[..., 0]
    if type == GL_FLOAT:
        return np.trunc(np.nan_to_num(v.astype(np.float64), nan=0.0).clip(-2.0**62, 2.0**62)
                        ).astype(np.int64)
    return v.astype(np.int64)


def index_image_rgba(ctx, pixels, width, height, type, call):
    """The texels of a GL_COLOR_INDEX texture image (glTexImage*, glTexSubImage*):
    (height, width, 4) float32 RGBA through ``index_to_rgba``; opaque black for
    ``pixels=None`` (undefined texels)."""
    if pixels is None or width == 0 or height == 0:
        rgba = np.zeros((height, width, 4), f32)
        rgba[..., 3] = 1.0
        return rgba
    return index_to_rgba(ctx, unpack_indices(ctx, pixels, width, height, type, call))


def _identity_transfer(px) -> bool:
    """Whether the pixel transfer leaves colours as they are: unit scales, no bias, no
    GL_MAP_COLOR."""
    return not (px.scale != 1).any() and not px.bias.any() and not px.map_color


def transfer_rgba(ctx, rgba):
    """The pixel transfer of a texture image (glTexImage*, section 3.8.1): (h, w, 4)
    float32 RGBA scaled, biased, clamped and looked up in the colour maps; the input itself
    when the transfer is the identity."""
    px = ctx.pixel
    if _identity_transfer(px):
        return rgba
    return _transfer_color(ctx, rgba)


# -- drawing pixels ----------------------------------------------------------------------

def _raster_origin(ctx):
    """The window pixel a rectangle starts at: the raster position rounded to the nearest
    integer (as Mesa, which then draws the zoomed rectangle from there)."""
    x, y = ctx.raster_pos.window[:2]
    return int(math.floor(float(x) + 0.5)), int(math.floor(float(y) + 0.5))


def _draw_rect(ctx, rgba, depth, mask=None):
    """Fragments of an image (height, width, 4) ``rgba`` (or None: the raster colour) and
    (height, width) ``depth`` (or None: the raster depth), zoomed from the raster
    position, through the per-fragment operations; ``mask`` (height, width) bool: the
    image pixels that exist (None: all)."""
    rp, px = ctx.raster_pos, ctx.pixel
    h, w = (rgba if rgba is not None else depth).shape[:2]
    ox, oy = _raster_origin(ctx)
    x0, ix = zoom_indices(ox, float(px.zoom[0]), w)
    y0, iy = zoom_indices(oy, float(px.zoom[1]), h)
    if len(ix) == 0 or len(iy) == 0:
        return
    if rgba is None:
        rgba = np.ascontiguousarray(np.broadcast_to(rp.color, (h, w, 4)), f32)
    z = float(rp.window[2]) if depth is None else depth
    write_fragments(ctx, x0, y0, iy, ix, rgba, z, mask, ctx.draw_state())


def _transfer_color(ctx, rgba, unorm8=False):
    """Scale, bias, the clamp to [0, 1] and, with GL_MAP_COLOR, the RGBA-to-RGBA lookups
    of RGBA components (section 3.6.5).

    ``unorm8``: the source holds 8 bits per component (values k / 255); Mesa then
    computes k * float32(1 / 255) * scale + bias in float32 and holds the result with 8
    bits again (rounded to nearest even), and so does this."""
    px = ctx.pixel
    if _identity_transfer(px):
        # the identity: 8-bit values stay k / 255, others are only clamped
        return rgba if unorm8 else np.clip(rgba, f32(0), f32(1)).astype(f32)
    if unorm8:
        k = np.rint(rgba.astype(np.float64) * 255.0).astype(f32)
        rgba = k * (f32(1) / f32(255))
    out = np.clip(rgba.astype(f32) * px.scale + px.bias, f32(0), f32(1)).astype(f32)
    if px.map_color:                    # after scale and bias (section 3.6.5)
        out = _map_rgba(px, out)
    if unorm8:
        out = np.rint(out * f32(255)).astype(f32) / f32(255)
    return out


def _transfer_depth(ctx, d):
    px = ctx.pixel
    return np.clip(d.astype(f32) * px.depth_scale + px.depth_bias, f32(0), f32(1)).astype(f32)


_DRAW_FORMATS = (GL_RGBA, GL_RGB, GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_BGRA, GL_BGR,
                 GL_LUMINANCE, GL_LUMINANCE_ALPHA)


@gl(compiled=False, flush=True)
def glDrawPixels(ctx, width, height, format, type, pixels, unpacked=None):
    """Draw a (height, width) image, bottom row first, at the raster position.

    ``format``: GL_RGBA, GL_RGB, GL_BGRA, GL_BGR, GL_RED/GREEN/BLUE/ALPHA,
    GL_LUMINANCE(_ALPHA), GL_DEPTH_COMPONENT (depth values, coloured with the raster
    colour), GL_COLOR_INDEX or GL_STENCIL_INDEX; ``type``: GL_UNSIGNED_BYTE, GL_BYTE, GL_(UNSIGNED_)SHORT, GL_(UNSIGNED_)INT
    or GL_FLOAT; ``pixels``: bytes or an array, read with the unpack state. Each
    component is scaled and biased by glPixelTransfer, clamped to [0, 1] and, with
    GL_MAP_COLOR, looked up in the R_TO_R ... A_TO_A maps. GL_COLOR_INDEX images (any
    integer type, GL_FLOAT truncated, or GL_BITMAP: one bit a pixel) are shifted, offset
    and become RGBA through the I_TO_R ... I_TO_A maps (``index_to_rgba``);
    GL_STENCIL_INDEX images (with a stencil buffer; also GL_BITMAP) are shifted, offset,
    looked up in S_TO_S with GL_MAP_STENCIL and written to the stencil buffer through its
    write mask (GL_BITMAP with another format: GL_INVALID_ENUM); the
    fragments take the raster position's depth (colour formats) and are zoomed by
    glPixelZoom. Compiled into a display list, the image is read from ``pixels`` then
    (``unpacked``: that image, as the list replays it), transfer and zoom when it runs.
    """
    width, height, format, type = int(width), int(height), int(format), int(type)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    if format not in _DRAW_FORMATS + (GL_DEPTH_COMPONENT, GL_STENCIL_INDEX, GL_COLOR_INDEX):
        raise GLError(GL_INVALID_ENUM)
    if type == GL_BITMAP:
        if format not in (GL_STENCIL_INDEX, GL_COLOR_INDEX):
            raise GLError(GL_INVALID_ENUM)
    elif type not in DTYPES or type == 0x140A:       # GL_DOUBLE is no pixel type
        unpack_rgba(ctx, None, 0, 0, GL_RGBA, type, "glDrawPixels")   # the right error
        raise GLError(GL_INVALID_ENUM)
    if format == GL_STENCIL_INDEX and ctx.stencil is None:
        raise GLError(GL_INVALID_OPERATION)          # no stencil buffer
    if format == GL_DEPTH_COMPONENT and not ctx.depth_bits:
        raise GLError(GL_INVALID_OPERATION)
    # an 8-bit colour image drawn now with the identity transfer: kept as bytes until
    # the fragments are known to pass unchanged (``write_unorm8``), no float copy
    raw8 = None
    if (unpacked is None and width and height and type == GL_UNSIGNED_BYTE
            and format in _UNORM8_ORDER and ctx.compiling is None
            and _identity_transfer(ctx.pixel)):
        nc = 1 + max(_UNORM8_ORDER[format])     # the components an image pixel holds
        raw8 = unpack_values(ctx, pixels, width, height, nc, type,
                             "glDrawPixels", normalized=False, copy=False)
    elif unpacked is None and width and height:
        if format in (GL_STENCIL_INDEX, GL_COLOR_INDEX):
            unpacked = unpack_indices(ctx, pixels, width, height, type)
        elif format == GL_DEPTH_COMPONENT:
            unpacked = unpack_values(ctx, pixels, width, height, 1, type, "glDrawPixels")[..., 0]
        else:
            unpacked = unpack_rgba(ctx, pixels, width, height, format, type, "glDrawPixels")
    if ctx.compiling is not None and not ctx.compile_call(
            "glDrawPixels", (width, height, format, type, None), {"unpacked": unpacked}):
        return
    ctx.bump()
    if ctx.render_mode == GL_FEEDBACK:
        feedback_raster(ctx, GL_DRAW_PIXEL_TOKEN)
    # GL_SELECT: no fragments and no hit (as Mesa)
    if not ctx.raster_pos.valid or width == 0 or height == 0 or ctx.render_mode != GL_RENDER:
        return
    if format == GL_DEPTH_COMPONENT:
        _draw_rect(ctx, None, _transfer_depth(ctx, unpacked))
        return
    if format == GL_STENCIL_INDEX:
        _draw_stencil(ctx, transfer_stencil(ctx, unpacked))
        return
    if format == GL_COLOR_INDEX:
        _draw_rect(ctx, index_to_rgba(ctx, unpacked), None)
        return
    if raw8 is not None:
        if _draw_rect8(ctx, raw8, _UNORM8_ORDER[format]):
            return
        unpacked = unpack_rgba(ctx, pixels, width, height, format, type, "glDrawPixels")
    _draw_rect(ctx, _transfer_color(ctx, unpacked, type == GL_UNSIGNED_BYTE), None)


# for R, G, B, A the component of an unpacked 8-bit image that holds it (-1: none)
_UNORM8_ORDER = {GL_RGBA: (0, 1, 2, 3), GL_RGB: (0, 1, 2, -1), GL_BGRA: (2, 1, 0, 3),
                 GL_BGR: (2, 1, 0, -1), GL_LUMINANCE: (0, 0, 0, -1),
                 GL_LUMINANCE_ALPHA: (0, 0, 0, 1), GL_RED: (0, -1, -1, -1),
                 GL_GREEN: (-1, 0, -1, -1), GL_BLUE: (-1, -1, 0, -1),
                 GL_ALPHA: (-1, -1, -1, 0)}


def _draw_rect8(ctx, img8, order) -> bool:
    """``_draw_rect`` of an 8-bit image when every fragment passes unchanged; False
    (nothing drawn) when some fragment operation applies."""
    ox, oy = _raster_origin(ctx)
    h, w = img8.shape[:2]
    x0, ix = zoom_indices(ox, float(ctx.pixel.zoom[0]), w)
    y0, iy = zoom_indices(oy, float(ctx.pixel.zoom[1]), h)
    if len(ix) == 0 or len(iy) == 0:
        return True
    return write_unorm8(ctx, x0, y0, iy, ix, img8, order, ctx.draw_state()) is not None


def _draw_stencil(ctx, s, inside=None):
    """Write (h, w) int64 stencil indices zoomed from the raster position: the pixel
    ownership and scissor tests, then the low 8 bits through the stencil write mask
    (section 4.3.1); no other fragment operation applies."""
    px = ctx.pixel
    h, w = s.shape
    ox, oy = _raster_origin(ctx)
    x0, ix = zoom_indices(ox, float(px.zoom[0]), w)
    y0, iy = zoom_indices(oy, float(px.zoom[1]), h)
    if len(ix) == 0 or len(iy) == 0:
        return
    H, W = ctx.stencil.shape
    bx0, by0, bx1, by1 = 0, 0, W, H
    st = ctx.draw_state()
    if st.scissor is not None:
        sx, sy, sw, sh = st.scissor
        bx0, by0, bx1, by1 = max(bx0, sx), max(by0, sy), min(bx1, sx + sw), min(by1, sy + sh)
    cx0, cy0 = max(x0, bx0), max(y0, by0)
    cx1, cy1 = min(x0 + len(ix), bx1), min(y0 + len(iy), by1)
    if cx0 >= cx1 or cy0 >= cy1:
        return
    grid = np.ix_(iy[cy0 - y0:cy1 - y0], ix[cx0 - x0:cx1 - x0])
    live = np.ones((cy1 - cy0, cx1 - cx0), bool) if inside is None else inside[grid]
    wm = int(ctx.frag.stencil_writemask) & 0xFF
    old = ctx.stencil[cy0:cy1, cx0:cx1]
    new = (old.astype(np.int64) & (~wm & 0xFF)) | (s[grid] & wm)
    ctx.stencil[cy0:cy1, cx0:cx1] = np.where(live, new, old).astype(np.uint8)


@gl(flush=True)
def glCopyPixels(ctx, x, y, width, height, type):
    """Copy a rectangle of the read buffer (GL_COLOR), of depth (GL_DEPTH) or of the
    stencil buffer (GL_STENCIL: index shift, offset and S_TO_S, then written through the
    stencil write mask) to the raster position, through pixel transfer, zoom and the per-fragment operations, as if
    glReadPixels then glDrawPixels (section 4.3.3). Pixels outside the window give no
    fragments."""
    x, y, width, height, type = int(x), int(y), int(width), int(height), int(type)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    if type not in (GL_COLOR, GL_DEPTH, GL_STENCIL):
        raise GLError(GL_INVALID_ENUM)
    if (type == GL_STENCIL and ctx.stencil is None) or (type == GL_DEPTH and not ctx.depth_bits):
        raise GLError(GL_INVALID_OPERATION)
    if ctx.render_mode == GL_FEEDBACK:
        feedback_raster(ctx, GL_COPY_PIXEL_TOKEN)
    # GL_SELECT: no fragments and no hit (as Mesa)
    if not ctx.raster_pos.valid or width == 0 or height == 0 or ctx.render_mode != GL_RENDER:
        return
    H, W = ctx.height, ctx.width
    ys, xs = np.arange(y, y + height), np.arange(x, x + width)
    inside = ((ys >= 0) & (ys < H))[:, None] & ((xs >= 0) & (xs < W))[None, :]
    grid = np.ix_(np.clip(ys, 0, H - 1), np.clip(xs, 0, W - 1))
    if type == GL_STENCIL:
        _draw_stencil(ctx, transfer_stencil(ctx, ctx.stencil[grid]), inside)
        return
    if type == GL_DEPTH:
        src = _transfer_depth(ctx, ctx.vis.depth[grid])
        rgba = None
    else:
        color, alpha = ctx.color_buffers[GL_BACK if ctx.read_buffer in (GL_BACK, GL_BACK_LEFT)
                                         else GL_FRONT]
        # what the 8-bit framebuffer holds, as k / 255
        held = _to_unorm8(np.concatenate([color[grid], alpha[grid][..., None]], -1))
        rgba = _transfer_color(ctx, held.astype(f32) / f32(255.0), True)
        src = None
    _draw_rect(ctx, rgba, src, inside)


def _bitmap_bits(ctx, width, height, bitmap, call="glBitmap"):
    """A bitmap's (height, width) bool bits, bottom row first, read with the unpack state:
    rows of ceil(row length / 8) bytes padded to the alignment, most significant bit
    first unless GL_UNPACK_LSB_FIRST (section 3.7)."""
    up = ctx.unpack
    row_len = up[GL_UNPACK_ROW_LENGTH] or width
    skip_px, skip_rows = up[GL_UNPACK_SKIP_PIXELS], up[GL_UNPACK_SKIP_ROWS]
    align = up[GL_UNPACK_ALIGNMENT]
    row_bytes = align * math.ceil(math.ceil(row_len / 8) / align)
    if isinstance(bitmap, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(bitmap), np.uint8)
    else:
        raw = np.ascontiguousarray(np.asarray(bitmap).astype(np.uint8, copy=False)).reshape(-1)
    need = skip_rows * row_bytes + (height - 1) * row_bytes + math.ceil((skip_px + width) / 8)
    if raw.size < need:
        raise ValueError(f"{call}: a {width}x{height} bitmap needs {need} bytes with this "
                         f"unpack state, got {raw.size}")
    order = "little" if up[GL_UNPACK_LSB_FIRST] else "big"
    rows = np.zeros((height, row_bytes), np.uint8)
    for j in range(height):
        seg = raw[(skip_rows + j) * row_bytes:(skip_rows + j + 1) * row_bytes]
        rows[j, :len(seg)] = seg
    bits = np.unpackbits(rows, axis=1, bitorder=order)
    return bits[:, skip_px:skip_px + width].astype(bool)


bitmap_bits = _bitmap_bits        # glPolygonStipple's unpacker (stipple.py)


@gl(compiled=False, flush=True)
def glBitmap(ctx, width, height, xorig, yorig, xmove, ymove, bitmap, unpacked=None):
    """Draw a bitmap at the raster position and move the raster position by
    (xmove, ymove) (section 3.7).

    Each set bit makes a fragment with the raster colour and depth; bit (i, j) (column,
    row from the bottom) lands on window pixel (floor(x_r - xorig) + i,
    floor(y_r - yorig) + j). ``bitmap``: bytes or a uint8 array, read with the unpack
    state (None with width or height 0: only the move). With the raster position
    invalid nothing is drawn and it does not move. Compiled into a display list, the
    bits are read then (``unpacked``: those (height, width) bool bits, as the list
    replays them).
    """
    width, height = int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    if unpacked is None and width and height and bitmap is not None:
        unpacked = _bitmap_bits(ctx, width, height, bitmap)
    if ctx.compiling is not None and not ctx.compile_call(
            "glBitmap", (width, height, xorig, yorig, xmove, ymove, None), {"unpacked": unpacked}):
        return
    ctx.bump()
    rp = ctx.raster_pos
    if not rp.valid:
        return
    if ctx.render_mode == GL_FEEDBACK:                 # the raster position before the move
        feedback_raster(ctx, GL_BITMAP_TOKEN)
    if unpacked is not None and ctx.render_mode == GL_RENDER:     # GL_SELECT: only the move
        bits = unpacked
        # Mesa's epsilon: a raster position a rounding error below an integer keeps it
        x0 = int(math.floor(float(rp.window[0]) + 1e-4 - float(xorig)))
        y0 = int(math.floor(float(rp.window[1]) + 1e-4 - float(yorig)))
        c = np.ascontiguousarray(np.broadcast_to(rp.color, (height, width, 4)), f32)
        write_fragments(ctx, x0, y0, np.arange(height), np.arange(width), c,
                        float(rp.window[2]), bits, ctx.draw_state())
    rp.window = (rp.window + np.array([xmove, ymove, 0, 0], np.float64)).astype(f32)
