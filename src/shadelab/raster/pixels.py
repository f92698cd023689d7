"""Pixel fragments: window-aligned rectangles of fragments through the per-fragment operations.

``glDrawPixels``, ``glBitmap`` and ``glCopyPixels`` (OpenGL 2.1 sections 3.6,
3.7 and 4.3.3) make fragments that are already in window coordinates: one
rectangle of them, each with its own colour and depth (or one depth for all).
They skip rasterization and interpolation and enter the pipeline at its
fragment stage. :func:`write_fragments` is that stage for them: the pixel
ownership and scissor tests, then for each colour fragment, row by row,
``ops.apply`` (alpha test, stencil, depth test, blending, logic op, masks: the
contract of ``raster/ops.py``); a depth-only copy is depth-tested and written.
It is a kernel, with :func:`write_fragments_reference` in NumPy beside it.

:func:`zoom_indices` maps window columns (or rows) to the image's under
``glPixelZoom`` (section 3.6.5): which image pixel, if any, covers each
window pixel centre.
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import borrowed, kernel, threaded
from .ops import (FS_ALPHA_TEST, FS_BLEND, FS_COLOR_MASK, FS_DEPTH_FUNC, FS_DEPTH_TEST,
                  FS_DEPTH_WRITE, FS_LOGIC_OP, FS_STENCIL_TEST, apply, apply_reference,
                  fragment_state)
from typing import TYPE_CHECKING

if TYPE_CHECKING:                 # for the annotations only (the modules import this one)
    from .pipeline import DrawState, Framebuffer


__all__ = ["DEPTH_FUNCS", "depth_passes", "write_fragments", "write_fragments_reference",
           "write_unorm8", "zoom_indices"]

f32 = np.float32

# depth functions in the order of GL_NEVER..GL_ALWAYS (0x0200 + k)
DEPTH_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")


def depth_passes(func: int, z: np.ndarray, d: np.ndarray) -> np.ndarray:
    """The depth test: (h, w) bool, ``z`` the fragments' depth against ``d`` the stored one
    (both float32 in [0, 1]); ``func`` 0..7 as :data:`DEPTH_FUNCS`."""
    return [lambda: np.zeros(np.broadcast(z, d).shape, bool), lambda: z < d, lambda: z == d,
            lambda: z <= d, lambda: z > d, lambda: z != d, lambda: z >= d,
            lambda: np.ones(np.broadcast(z, d).shape, bool)][func]()


def zoom_indices(origin: float, zoom: float, n: int) -> tuple[int, np.ndarray]:
    """Window pixels covered by ``n`` image pixels drawn from window coordinate ``origin``
    with zoom factor ``zoom`` (section 3.6.5): image pixel ``i`` covers the window span
    from origin + zoom i (included) to origin + zoom (i + 1) (excluded), which runs
    leftwards or downwards for a negative zoom (as Mesa's), and a window pixel whose
    centre lies in that span is its fragment. Returns (first window pixel, (k,) int64 image index of each of
    the k window pixels from there on)."""
    if n == 0 or zoom == 0:
        return 0, np.zeros(0, np.int64)
    a, b = origin, origin + zoom * n
    lo, hi = min(a, b), max(a, b)
    first = int(math.floor(lo)) - 1
    w = np.arange(first, int(math.ceil(hi)) + 1)
    i = np.floor((w + 0.5 - origin) / zoom).astype(np.int64)
    keep = (i >= 0) & (i < n)
    w, i = w[keep], i[keep]
    if len(w) == 0:
        return 0, np.zeros(0, np.int64)
    return int(w[0]), i


def _clip_box(fb, st, x0, y0, k, l):
    """The window rectangle [cx0, cx1) x [cy0, cy1) of the k x l fragments from (x0, y0)
    that pass the pixel ownership and scissor tests."""
    H, W = fb.vis.depth.shape
    bx0, by0, bx1, by1 = 0, 0, W, H                      # pixel ownership: the window
    if st.scissor is not None:
        sx, sy, sw, sh = st.scissor
        bx0, by0, bx1, by1 = max(bx0, sx), max(by0, sy), min(bx1, sx + sw), min(by1, sy + sh)
    return max(x0, bx0), max(y0, by0), min(x0 + l, bx1), min(y0 + k, by1)


def write_fragments_reference(fb: Framebuffer, x0: int, y0: int, iy: np.ndarray, ix: np.ndarray,
                              rgba: np.ndarray, z: np.ndarray, mask: np.ndarray,
                              st: DrawState) -> int:
    """NumPy reference of :func:`write_fragments` (same arguments and result)."""
    cx0, cy0, cx1, cy1 = _clip_box(fb, st, x0, y0, len(iy), len(ix))
    if cx0 >= cx1 or cy0 >= cy1:
        return 0
    win = (slice(cy0, cy1), slice(cx0, cx1))
    grid = np.ix_(iy[cy0 - y0:cy1 - y0], ix[cx0 - x0:cx1 - x0])
    live = np.ones((cy1 - cy0, cx1 - cx0), bool) if mask is None else mask[grid].copy()
    zz = np.asarray(z, f32)[grid] if np.ndim(z) else np.full(live.shape, f32(z))
    zz = np.clip(zz, f32(0), f32(1))
    if rgba is not None:          # colour fragments, row by row: every per-fragment operation
        yy, xx = np.nonzero(live)
        xy = np.stack([xx + cx0, yy + cy0], axis=1).astype(np.int64)
        passed = apply_reference(xy, rgba[grid][yy, xx], zz[yy, xx], fragment_state(st),
                                 fb.color, fb.alpha, fb.vis.depth, _stencil(fb))
        live[:] = False
        live[yy[passed != 0], xx[passed != 0]] = True
    elif st.depth_test:           # a depth-only copy: the depth test and write
        live &= depth_passes(int(st.depth_func), zz, fb.vis.depth[win])
        if st.depth_write:
            fb.vis.depth[win][live] = zz[live]
    fb.vis.tri[win][live] = -1                            # no triangle owns these pixels now
    return int(live.sum())


@kernel(inline="llvm")
def _depth_pass(func, z, d):
    if func == 0:
        return False
    if func == 1:
        return z < d
    if func == 2:
        return z == d
    if func == 3:
        return z <= d
    if func == 4:
        return z > d
    if func == 5:
        return z != d
    if func == 6:
        return z >= d
    return True


@kernel     # memory-bound: threads gain little and cost much on a busy machine
def _write_rect(color, alpha, depth, stencil, tri, cx0, cy0, cx1, cy1, x0, y0, iy, ix, rgba,
                has_color, zimg, zconst, has_zimg, mask, has_mask, fs):
    n = 0
    depth_test = fs[FS_DEPTH_TEST] != 0.0
    depth_func = int(fs[FS_DEPTH_FUNC])
    depth_write = fs[FS_DEPTH_WRITE] != 0.0
    # views without reference counts for the per-fragment calls (docs/dev/numba.md)
    fs_v, color_v, alpha_v, depth_v, stencil_v = (borrowed(fs), borrowed(color), borrowed(alpha),
                                                  borrowed(depth), borrowed(stencil))
    for y in range(cy0, cy1):
        r = iy[y - y0]
        for x in range(cx0, cx1):
            c = ix[x - x0]
            if has_mask and mask[r, c] == 0:
                continue
            z = zimg[r, c] if has_zimg else zconst
            z = min(max(z, np.float32(0.0)), np.float32(1.0))
            if has_color:                # a colour fragment: every per-fragment operation
                if not apply(x, y, rgba[r, c, 0], rgba[r, c, 1], rgba[r, c, 2], rgba[r, c, 3],
                             z, fs_v, color_v, alpha_v, depth_v, stencil_v):
                    continue
            elif depth_test:             # a depth-only copy: the depth test and write
                if not _depth_pass(depth_func, z, depth[y, x]):
                    continue
                if depth_write:
                    depth[y, x] = z
            tri[y, x] = -1
            n += 1
    return n


_NO_RGBA = np.zeros((1, 1, 4), f32)
_NO_Z = np.zeros((1, 1), f32)
_NO_MASK = np.zeros((1, 1), np.uint8)
_NO_STENCIL = np.zeros((0, 0), np.uint8)


def _stencil(fb):
    s = getattr(fb, "stencil", None)
    return _NO_STENCIL if s is None else s


def write_fragments(fb: Framebuffer, x0: int, y0: int, iy: np.ndarray, ix: np.ndarray,
                    rgba: np.ndarray, z: np.ndarray, mask: np.ndarray, st: DrawState) -> int:
    """Write a window-aligned rectangle of fragments through the per-fragment operations.

    fb : a framebuffer with ``color`` (H, W, 3), ``alpha`` (H, W) float32 and
        ``vis.depth`` (H, W) float32, ``vis.tri`` (H, W) int32, row 0 at the bottom
        (a ``shadelab.gl`` context);
    x0, y0 : int, window coordinates of the rectangle's lower left fragment;
    iy (k,), ix (l,) : int64, the image row and column of each of the k rows and l
        columns of fragments (``zoom_indices``); the image arrays below are indexed so:
    rgba : (h, w, 4) float32 colours in [0, 1], or None to leave colour alone (a
        depth-only copy); z : a float, or (h, w) float32 window depths in [0, 1];
    mask : (h, w) bool, the image pixels that make fragments (a bitmap's set bits,
        a copy's pixels inside the window), or None for all;
    st : a ``shadelab.raster.pipeline.DrawState`` (``depth_test``, ``depth_func``,
        ``depth_write``, ``scissor``) of the state the fragments are drawn with.

    Returns the number of fragments written. :func:`write_fragments_reference` is the
    same in NumPy.
    """
    cx0, cy0, cx1, cy1 = _clip_box(fb, st, x0, y0, len(iy), len(ix))
    if cx0 >= cx1 or cy0 >= cy1:
        return 0
    fs = fragment_state(st)
    if rgba is not None and mask is None and _passes_all(fs, fb):
        return _copy_rect(fb, cx0, cy0, cx1, cy1, x0, y0, iy, ix, rgba)
    has_z = bool(np.ndim(z))
    return int(_write_rect(
        fb.color, fb.alpha, fb.vis.depth, _stencil(fb), fb.vis.tri, cx0, cy0, cx1, cy1,
        int(x0), int(y0),
        np.ascontiguousarray(iy, np.int64), np.ascontiguousarray(ix, np.int64),
        _NO_RGBA if rgba is None else np.require(rgba, f32, ["C", "W"]), rgba is not None,
        np.require(z, f32, ["C", "W"]) if has_z else _NO_Z, f32(0.0 if has_z else z), has_z,
        _NO_MASK if mask is None else np.require(mask, np.uint8, ["C", "W"]), mask is not None,
        fs))


def _passes_all(fs: np.ndarray, fb: Framebuffer) -> bool:
    """Whether every colour fragment reaches the colour buffer unchanged: no alpha,
    stencil or depth test, no blending or logic op, every channel written."""
    s = getattr(fb, "stencil", None)
    stencil = s is not None and s.shape[0] != 0
    return (fs[FS_ALPHA_TEST] == 0.0 and (fs[FS_STENCIL_TEST] == 0.0 or not stencil)
            and fs[FS_DEPTH_TEST] == 0.0 and fs[FS_BLEND] == 0.0 and fs[FS_LOGIC_OP] == 0.0
            and bool(np.all(fs[FS_COLOR_MASK:FS_COLOR_MASK + 4] != 0.0)))


def _take_covered_clear(fb, cx0, cy0, cx1, cy1) -> None:
    """A pending clear of the whole buffer (a GL context's) that the rectangle covers
    is dropped unwritten: every pixel is overwritten."""
    H, W = fb.vis.depth.shape
    if hasattr(fb, "take_clear") and (cx0, cy0, cx1, cy1) == (0, 0, W, H):
        fb.take_clear()


def _copy_rect(fb, cx0, cy0, cx1, cy1, x0, y0, iy, ix, rgba) -> int:
    """:func:`write_fragments` when every fragment passes (``_passes_all``): the
    rectangle's colours stored as ``ops.apply`` stores them, without its tests."""
    _take_covered_clear(fb, cx0, cy0, cx1, cy1)
    _copy_block(fb.color, fb.alpha, fb.vis.tri, cx0, cy0, cx1, cy1, int(x0), int(y0),
                np.ascontiguousarray(iy, np.int64), np.ascontiguousarray(ix, np.int64),
                np.require(rgba, f32, ["C", "W"]))
    return (cy1 - cy0) * (cx1 - cx0)


@kernel     # memory-bound, as _write_rect
def _copy_block(color, alpha, tri, cx0, cy0, cx1, cy1, x0, y0, iy, ix, rgba):
    has_alpha = alpha.shape[0] != 0
    for y in range(cy0, cy1):
        r = iy[y - y0]
        for x in range(cx0, cx1):
            c = ix[x - x0]
            color[y, x, 0] = rgba[r, c, 0]
            color[y, x, 1] = rgba[r, c, 1]
            color[y, x, 2] = rgba[r, c, 2]
            if has_alpha:
                alpha[y, x] = rgba[r, c, 3]
            tri[y, x] = -1


# k / 255 in float32 for k = 0..255: the correctly rounded quotient, as the float path's
# ``astype(float32) / 255`` (IEEE division is correctly rounded in either)
_UNORM8 = np.arange(256, dtype=f32) / f32(255)


def write_unorm8(fb: Framebuffer, x0: int, y0: int, iy: np.ndarray, ix: np.ndarray,
                 img8: np.ndarray, order: tuple[int, int, int, int],
                 st: DrawState) -> int | None:
    """:func:`write_fragments` of an 8-bit unsigned normalized image, without its float
    copy: each component k stored as k / 255, when every fragment passes unchanged (no
    alpha, stencil or depth test, blending, logic op or colour mask; glDrawPixels' common
    case, a frame copied into the window).

    img8 : (h, w, nc) uint8, the image as unpacked; order : for R, G, B, A the component
    of img8 that holds it, or -1 for none (0 for a colour, 1 for alpha: RGB's alpha,
    LUMINANCE's (0, 0, 0, -1)); the other arguments as :func:`write_fragments`.

    Returns the number of fragments written, or None when some fragment operation
    applies (the caller then goes through :func:`write_fragments` with floats)."""
    cx0, cy0, cx1, cy1 = _clip_box(fb, st, x0, y0, len(iy), len(ix))
    if cx0 >= cx1 or cy0 >= cy1:
        return 0
    if not _passes_all(fragment_state(st), fb):
        return None
    _take_covered_clear(fb, cx0, cy0, cx1, cy1)
    _copy_rows8(cy1 - cy0, fb.color, fb.alpha, fb.vis.tri, cx0, cy0, cx1, int(x0), int(y0),
                np.ascontiguousarray(iy, np.int64), np.ascontiguousarray(ix, np.int64),
                np.require(img8, np.uint8, ["C", "W"]), np.array(order, np.int64), _UNORM8)
    return (cy1 - cy0) * (cx1 - cx0)


@threaded   # memory-bound: the rows of a full-window copy on every thread
def _copy_rows8(lo, hi, color, alpha, tri, cx0, cy0, cx1, x0, y0, iy, ix, img8, order, lut):
    # no branch per component (it costs 20 %): a missing one reads component 0 times 0
    # (exact: lut's values are finite), alpha adds 1
    i_r, i_g, i_b, i_a = max(order[0], 0), max(order[1], 0), max(order[2], 0), max(order[3], 0)
    m_r, m_g, m_b = f32(order[0] >= 0), f32(order[1] >= 0), f32(order[2] >= 0)
    m_a, c_a = f32(order[3] >= 0), f32(order[3] < 0)
    has_alpha = alpha.shape[0] != 0
    jx = ix[cx0 - x0:cx1 - x0]          # rows sliced from 0: indexing x - x0 costs 2x
    for y in range(cy0 + lo, cy0 + hi):
        src, dst, t_row = img8[iy[y - y0]], color[y, cx0:cx1], tri[y, cx0:cx1]
        a_row = alpha[y if has_alpha else 0, cx0:cx1]     # empty without an alpha buffer
        for x in range(cx1 - cx0):
            p = src[jx[x]]
            dst[x, 0] = lut[p[i_r]] * m_r
            dst[x, 1] = lut[p[i_g]] * m_g
            dst[x, 2] = lut[p[i_b]] * m_b
            if has_alpha:
                a_row[x] = lut[p[i_a]] * m_a + c_a
            t_row[x] = -1
