"""GLU image scaling (GLU 1.3 section 3.1): gluScaleImage, and the rescale to a power of
two that gluBuild1DMipmaps / gluBuild2DMipmaps make of other sizes.

libGLU has two box filters and shadelab.gl follows each as libGLU computes it (float32
arithmetic, its rounding and edge rules), so that a program's texels are libGLU's:

- :func:`scale_ushort`, gluScaleImage's (and gluBuild1DMipmaps'): the image converted
  to 16-bit components (8-bit k -> 257 k), a box of the output pixel's footprint
  (enlarging: one input pixel wide), coverage-weighted, indices wrapping around the
  image's edges, ``(sum + 0.5) / area`` truncated, back to 8 bits by ``>> 8``; an exact
  halving averages 2x2 with rounding.
- :func:`scale_ubyte`, gluBuild2DMipmaps': on the 8-bit components directly, the box
  walked from the image's corner in steps of (w_in / w_out, h_in / h_out), clamped at the
  right and bottom edges, ``sum / area`` truncated.

The new size is libGLU's "nearest power of two" (:func:`nearest_power`: 5 -> 4, 6 -> 8),
halved while over GL_MAX_TEXTURE_SIZE. Both filters are short loops over the output
pixels' footprints, vectorised over every output pixel: an image of a few hundred
pixels a side takes milliseconds.
"""

from __future__ import annotations

import math

import numpy as np

from ..constants import (GL_ALPHA, GL_BGR, GL_BGRA, GL_BLUE, GL_COLOR_INDEX,
                         GL_DEPTH_COMPONENT, GL_FLOAT, GL_GREEN, GL_LUMINANCE,
                         GL_LUMINANCE_ALPHA, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
                         GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_RED, GL_RGB, GL_RGBA,
                         GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT,
                         GLU_INVALID_ENUM, GLU_INVALID_VALUE)
from .calls import current

__all__ = ["gluScaleImage"]

f32 = np.float32

GROUP = {GL_COLOR_INDEX: 1, GL_STENCIL_INDEX: 1, GL_DEPTH_COMPONENT: 1, GL_RED: 1,
         GL_GREEN: 1, GL_BLUE: 1, GL_ALPHA: 1, GL_LUMINANCE: 1, GL_LUMINANCE_ALPHA: 2,
         GL_RGB: 3, GL_BGR: 3, GL_RGBA: 4, GL_BGRA: 4}
"""Components per pixel of each format gluScaleImage takes."""
INDEX_FORMATS = (GL_COLOR_INDEX, GL_STENCIL_INDEX)
TYPES = {GL_UNSIGNED_BYTE: np.uint8, GL_UNSIGNED_SHORT: np.uint16, GL_FLOAT: np.float32}
"""The component types shadelab's gluScaleImage reads and writes (libGLU also takes the
signed, 32-bit and packed types: NotImplementedError names them)."""


def nearest_power(n: int) -> int:
    """libGLU's power of two nearest ``n`` >= 1 (a tie goes up: 3 -> 4, 6 -> 8)."""
    p = 1
    while n > 1:
        if n == 3:
            return 4 * p
        n >>= 1
        p *= 2
    return p


def halve(img: np.ndarray) -> np.ndarray:
    """libGLU's exact halving, (2h, 2w, c) -> (h, w, c) int64: each 2x2 block's sum plus 2,
    divided by 4 (rounded means; halveImage, halveImage_ubyte)."""
    s = img.astype(np.int64)
    return (s[0::2, 0::2] + s[0::2, 1::2] + s[1::2, 0::2] + s[1::2, 1::2] + 2) // 4


# -- gluScaleImage's filter (16-bit components) --------------------------------------------

def _footprints(n_in: int, n_out: int) -> tuple[np.ndarray, np.ndarray]:
    """Per output pixel along one axis, its input indices and coverages, (n_out, k) each
    (zero coverage pads the shorter lists), in libGLU's float32 steps."""
    conv = f32(n_in) / f32(n_out)
    half = conv / f32(2)
    idx, cov = [], []
    for j in range(n_out):
        x = f32(float(conv) * (j + 0.5))            # float * double, stored as float
        if n_in > n_out:
            lo, hi = x - half, x + half
        else:
            lo, hi = f32(float(x) - 0.5), f32(float(x) + 0.5)
        xs, ws = [], []
        x, xint = lo, math.floor(lo)
        while x < hi:
            ws.append(hi - x if hi < xint + 1 else f32(xint + 1) - x)
            xs.append((xint + n_in) % n_in)
            xint += 1
            x = f32(xint)
        idx.append(xs)
        cov.append(ws)
    k = max(map(len, idx))
    index = np.zeros((n_out, k), np.intp)
    cover = np.zeros((n_out, k), f32)
    for j, (xs, ws) in enumerate(zip(idx, cov)):
        index[j, :len(xs)] = xs
        cover[j, :len(ws)] = ws
    return index, cover


def scale_ushort(img: np.ndarray, w_out: int, h_out: int) -> np.ndarray:
    """libGLU's ``scale_internal``: (h, w, c) uint16 -> (h_out, w_out, c) uint16."""
    h, w, c = img.shape
    if w == 2 * w_out and h == 2 * h_out:            # halveImage: 2x2 means, rounded
        return halve(img).astype(np.uint16)
    Ix, Cx = _footprints(w, w_out)
    Iy, Cy = _footprints(h, h_out)
    data = img.astype(f32)
    total = np.zeros((h_out, w_out, c), f32)
    area = np.zeros((h_out, w_out), f32)
    for ty in range(Iy.shape[1]):                    # libGLU's order: rows, then columns
        rows = data[Iy[:, ty]]
        for tx in range(Ix.shape[1]):
            p = Cx[None, :, tx] * Cy[:, ty, None]    # xpercent * ypercent
            area += p
            total += rows[:, Ix[:, tx]] * p[..., None]
    out = (total.astype(np.float64) + 0.5) / area.astype(np.float64)[..., None]
    return out.astype(np.uint16)


# -- gluBuild2DMipmaps' filter (8-bit components) ------------------------------------------

def _walk(n_in: int, n_out: int, clamp_low: bool) -> list[tuple[int, float, int, float]]:
    """libGLU's (low_int, low_frac, high_int, high_frac) per output pixel along one
    axis: steps of n_in / n_out from 0 in float32. Columns (``clamp_low``) shift the
    whole box back when it passes the last pixel; rows clamp only its far end."""
    conv = f32(n_in) / f32(n_out)
    c_int = math.floor(conv)
    c_frac = conv - f32(c_int)
    lo_i, lo_f, hi_i, hi_f = 0, f32(0), c_int, c_frac
    out = []
    for _ in range(n_out):
        if not clamp_low and hi_i >= n_in:
            hi_i = n_in - 1
        out.append((lo_i, lo_f, hi_i, hi_f))
        lo_i, lo_f = hi_i, hi_f
        hi_i += c_int
        hi_f = hi_f + c_frac
        if hi_f > 1:
            hi_f = hi_f - f32(1)
            hi_i += 1
        if clamp_low and hi_i > n_in - 1:
            lo_i -= hi_i - n_in + 1
            hi_i = n_in - 1
    return out


def scale_ubyte(img: np.ndarray, w_out: int, h_out: int) -> np.ndarray:
    """libGLU's ``scale_internal_ubyte``: (h, w, c) uint8 -> (h_out, w_out, c) uint8
    (gluBuild2DMipmaps' rescale of a size that is not a power of two). One column of
    output pixels at a time, every row at once; rows whose boxes are shorter add
    zero-weighted terms, which leave float32 sums unchanged."""
    h, w, c = img.shape
    if w == 2 * w_out and h == 2 * h_out:            # halveImage_ubyte
        return halve(img).astype(np.uint8)
    one = f32(1)
    area = (f32(w) / f32(w_out)) * (f32(h) / f32(h_out))
    rows = _walk(h, h_out, clamp_low=False)
    LY = np.array([r[0] for r in rows])
    LYF = np.array([r[1] for r in rows], f32)[:, None]
    HY = np.array([r[2] for r in rows])
    HYF = np.array([r[3] for r in rows], f32)[:, None]
    tall = HY > LY
    D = img.astype(f32)
    flat = D.reshape(-1, c)
    out = np.empty((h_out, w_out, c), np.uint8)
    for j, (lx, lxf, hx, hxf) in enumerate(_walk(w, w_out, clamp_low=True)):
        t = np.zeros((h_out, c), f32)
        for g in (tall, ~tall):
            if not g.any():
                continue
            ly, lyf, hy, hyf = LY[g], LYF[g], HY[g], HYF[g]
            tg = np.zeros((len(ly), c), f32)
            inner = [(mm, ly + mm < hy, np.minimum(ly + mm, h - 1))
                     for mm in range(1, int((hy - ly).max()))]
            if hx > lx and g is tall:
                for yy, yp in ((ly, one - lyf), (hy, hyf)):
                    tg += D[yy, lx] * (yp * (one - lxf))
                    for x in range(lx + 1, hx):
                        tg += D[yy, x] * yp
                    tg += D[yy, hx] * (yp * hxf)
                # the first and last columns: libGLU's pointers move on by one pixel a
                # row as they go down (kept: these are its texels)
                for mm, m, y in inner:
                    left = flat[np.minimum(y * w + lx + mm - 1, len(flat) - 1)]
                    right = flat[np.minimum(y * w + hx + mm - 1, len(flat) - 1)]
                    tg += (left * (one - lxf) + right * hxf) * m[:, None]
                for mm, m, y in inner:                      # the body
                    for x in range(lx + 1, hx):
                        tg += D[y, x] * m[:, None]
            elif g is tall:
                xp = hxf - lxf
                tg += D[ly, lx] * ((one - lyf) * xp)
                for mm, m, y in inner:
                    tg += (D[y, lx] * xp) * m[:, None]
                tg += D[hy, lx] * (xp * hyf)
            elif hx > lx:
                yp = hyf - lyf
                tg += D[ly, lx] * ((one - lxf) * yp)
                for x in range(lx + 1, hx):
                    tg += D[ly, x] * yp
                tg += D[ly, hx] * (yp * hxf)
            else:
                tg += D[ly, lx] * ((hyf - lyf) * (hxf - lxf))
            t[g] = tg
        out[:, j] = (t / area).astype(np.uint8)
    return out


# -- the calls ------------------------------------------------------------------------------

def _pack_into(ctx, dataout, img: np.ndarray, call: str) -> None:
    """Write (h, w, c) components into the client buffer ``dataout`` with the pack state
    (alignment, row length, skipped rows and pixels)."""
    h, w, c = img.shape
    try:
        buf = np.frombuffer(memoryview(dataout).cast("B"), np.uint8)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{call}: dataout: expected a writable buffer (NumPy array, "
                        f"bytearray, ctypes array), got {type(dataout).__name__}") from exc
    if buf.flags.writeable is False:
        raise TypeError(f"{call}: dataout: the buffer is read-only")
    size = img.dtype.itemsize
    group = c * size
    row = (ctx.pack[GL_PACK_ROW_LENGTH] or w) * group
    align = ctx.pack[GL_PACK_ALIGNMENT]
    if size < align:
        row = align * math.ceil(row / align)
    start = ctx.pack[GL_PACK_SKIP_ROWS] * row + ctx.pack[GL_PACK_SKIP_PIXELS] * group
    need = start + (h - 1) * row + w * group
    if buf.size < need:
        raise ValueError(f"{call}: {w}x{h} pixels of {c} components need {need} bytes with "
                         f"this pack state, got {buf.size}")
    src = np.ascontiguousarray(img).view(np.uint8).reshape(h, w * group)
    for y in range(h):
        buf[start + y * row:start + y * row + w * group] = src[y]


def _type_dtype(type_, call):
    type_ = int(type_)
    if type_ in TYPES:
        return np.dtype(TYPES[type_])
    from .values import DTYPES
    if type_ in DTYPES:
        raise NotImplementedError(f"{call}: type {type_:#x}: shadelab.gl reads and writes "
                                  "GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT and GL_FLOAT")
    return None


def to_ushort(vals: np.ndarray, index: bool) -> np.ndarray:
    """libGLU's 16-bit working components of client values (h, w, c) of any of TYPES."""
    if vals.dtype == np.uint8:
        return vals.astype(np.uint16) * (1 if index else 257)
    if vals.dtype == np.uint16:
        return vals
    v = vals.astype(f32) if index else vals.astype(f32) * f32(65535)
    return np.clip(np.nan_to_num(v), 0, 65535).astype(np.uint16)


def from_ushort(u: np.ndarray, dtype: np.dtype, index: bool) -> np.ndarray:
    """The client type's values of libGLU's 16-bit components."""
    if dtype == np.uint8:
        return (u & 0xFF if index else u >> 8).astype(np.uint8)
    if dtype == np.uint16:
        return u
    return u.astype(f32) if index else u.astype(f32) / f32(65535)


def gluScaleImage(format, widthin, heightin, typein, datain, widthout, heightout, typeout,
                  dataout):
    """Scale an image as libGLU does (see the module text) from ``datain`` (read with the
    unpack state) into ``dataout`` (a writable buffer, written with the pack state).
    Types GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT. Returns 0, GLU_INVALID_VALUE for
    negative sizes, GLU_INVALID_ENUM for a format or type GLU does not know."""
    from .textures import unpack_values
    ctx = current()
    call = "gluScaleImage"
    w, h, wo, ho = int(widthin), int(heightin), int(widthout), int(heightout)
    if min(w, h, wo, ho) < 0:
        return GLU_INVALID_VALUE
    if min(w, h, wo, ho) == 0:
        return 0
    format = int(format)
    if format not in GROUP:
        return GLU_INVALID_ENUM
    din, dout = _type_dtype(typein, call), _type_dtype(typeout, call)
    if din is None or dout is None:
        return GLU_INVALID_ENUM
    nc, index = GROUP[format], format in INDEX_FORMATS
    vals = unpack_values(ctx, datain, w, h, nc, int(typein), call, normalized=False)
    if vals is None:
        raise TypeError(f"{call}: datain: expected the image's pixels, got None")
    scaled = scale_ushort(to_ushort(vals, index), wo, ho)
    _pack_into(ctx, dataout, from_ushort(scaled, dout, index), call)
    return 0
