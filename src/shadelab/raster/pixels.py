"""Pixel fragments: window-aligned rectangles of fragments through the per-fragment operations.

``glDrawPixels``, ``glBitmap`` and ``glCopyPixels`` (OpenGL 2.1 sections 3.6,
3.7 and 4.3.3) make fragments that are already in window coordinates: one
rectangle of them, each with its own colour and depth (or one depth for all).
They skip rasterization and interpolation and enter the pipeline at its
fragment stage. :func:`write_fragments` is that stage for them: the pixel
ownership and scissor tests, the depth test, then the colour and depth writes.
Alpha test, stencil, blending and masks belong here too, in the order of
``fragment.FRAGMENT_OPS``, when the pipeline gains them.

:func:`zoom_indices` maps window columns (or rows) to the image's under
``glPixelZoom`` (section 3.6.5): which image pixel, if any, covers each
window pixel centre.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["DEPTH_FUNCS", "depth_passes", "write_fragments", "zoom_indices"]

f32 = np.float32

# depth functions in the order of GL_NEVER..GL_ALWAYS (0x0200 + k)
DEPTH_FUNCS = ("never", "less", "equal", "lequal", "greater", "notequal", "gequal", "always")


def depth_passes(func, z, d):
    """The depth test: (h, w) bool, ``z`` the fragments' depth against ``d`` the stored one
    (both float32 in [0, 1]); ``func`` 0..7 as :data:`DEPTH_FUNCS`."""
    return [lambda: np.zeros(np.broadcast(z, d).shape, bool), lambda: z < d, lambda: z == d,
            lambda: z <= d, lambda: z > d, lambda: z != d, lambda: z >= d,
            lambda: np.ones(np.broadcast(z, d).shape, bool)][func]()


def zoom_indices(origin, zoom, n):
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


def write_fragments(fb, x0, y0, rgba, z, mask, st):
    """Write a rectangle of fragments through the per-fragment operations.

    fb : a framebuffer with ``color`` (H, W, 3), ``alpha`` (H, W) float32 and
        ``vis.depth`` (H, W) float32, ``vis.tri`` (H, W) int32, row 0 at the bottom
        (a ``shadelab.gl`` context);
    x0, y0 : int, window coordinates of the rectangle's lower left fragment;
    rgba : (h, w, 4) float32 colours in [0, 1], or None to leave colour alone (a
        depth-only copy); z : float or (h, w) float32 window depth in [0, 1];
    mask : (h, w) bool, the fragments that exist (a bitmap's set bits), or None for all;
    st : a ``shadelab.raster.pipeline.DrawState`` (``depth_test``, ``depth_func``,
        ``depth_write``, ``scissor``) of the state the fragments are drawn with.

    Returns the number of fragments written.
    """
    H, W = fb.vis.depth.shape
    h, w = (rgba.shape[:2] if rgba is not None else np.shape(z)[:2]) if mask is None else \
        mask.shape
    xa, ya, xb, yb = x0, y0, x0 + w, y0 + h
    bx0, by0, bx1, by1 = 0, 0, W, H                      # pixel ownership: the window
    if st.scissor is not None:
        sx, sy, sw, sh = st.scissor
        bx0, by0, bx1, by1 = max(bx0, sx), max(by0, sy), min(bx1, sx + sw), min(by1, sy + sh)
    cx0, cy0, cx1, cy1 = max(xa, bx0), max(ya, by0), min(xb, bx1), min(yb, by1)
    if cx0 >= cx1 or cy0 >= cy1:
        return 0
    win = (slice(cy0, cy1), slice(cx0, cx1))
    src = (slice(cy0 - y0, cy1 - y0), slice(cx0 - x0, cx1 - x0))
    live = np.ones((cy1 - cy0, cx1 - cx0), bool) if mask is None else mask[src].copy()
    zz = np.broadcast_to(np.asarray(z, f32), (h, w))[src] if np.ndim(z) else \
        np.full((cy1 - cy0, cx1 - cx0), f32(z))
    zz = np.clip(zz, f32(0), f32(1))
    if st.depth_test:
        live &= depth_passes(int(st.depth_func), zz, fb.vis.depth[win])
        if st.depth_write:
            fb.vis.depth[win][live] = zz[live]
    if rgba is not None:
        c = rgba[src]
        fb.color[win][live] = c[..., :3][live]
        fb.alpha[win][live] = c[..., 3][live]
    fb.vis.tri[win][live] = -1                            # no triangle owns these pixels now
    return int(live.sum())
