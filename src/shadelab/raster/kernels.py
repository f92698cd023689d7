"""Rasterization kernels (Numba): triangles -> a visibility buffer.

The rasterizer writes, for every pixel, the nearest triangle's id and the
screen-space barycentric coordinates of the pixel centre in it (a
*visibility buffer*). Shading then runs once per visible pixel
(``shade.py``), which is what makes per-pixel Phong affordable.

Rules, as OpenGL implementations (and Mesa's llvmpipe) apply them:

* vertex window coordinates are snapped to 1/256 pixel (8 sub-pixel bits) and
  edge functions are evaluated exactly in 64-bit integers;
* a pixel is covered when its centre (x + 0.5, y + 0.5) is inside the triangle;
  centres exactly on an edge belong to the triangle only if the edge is a
  *top* or *left* edge, so triangles sharing an edge neither overlap nor leave
  a gap;
* depth is interpolated linearly in window space and compared per pixel.

Window coordinates here are OpenGL's: x right, y up, row 0 at the bottom.
``readable.py`` has the same rasterizer in plain NumPy for tests.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from numba import config, get_num_threads, prange, set_num_threads

from ..jit import by_size, kernel, threaded
from ..scene.mesh import bad_face_error
from .blocks import BLOCK_H, BLOCK_MAX_EXTENT, BLOCK_W, block_less

__all__ = [
    "ALWAYS",
    "CULL_BACK",
    "CULL_BOTH",
    "CULL_FRONT",
    "CULL_NONE",
    "EQUAL",
    "GEQUAL",
    "GREATER",
    "HALF",
    "LEQUAL",
    "LESS",
    "NEVER",
    "NOTEQUAL",
    "ONE",
    "SPAN_MIN_WIDTH",
    "SUBPIXEL_BITS",
    "Vertices",
    "VisBuffer",
    "bin_triangles",
    "clear_vis",
    "fill_rgb",
    "fill_rows",
    "raster_bands",
    "rasterize",
    "setup_triangles",
    "window_coords",
]

SUBPIXEL_BITS = 8
ONE = 1 << SUBPIXEL_BITS
HALF = ONE >> 1

# depth functions, in GL's order (GL_NEVER + k)
NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS = range(8)
# cull modes
CULL_NONE, CULL_BACK, CULL_FRONT, CULL_BOTH = 0, 1, 2, 3
_NO_LAM = np.empty((1, 1), np.float32)      # stands in for barycentrics nobody reads


@by_size
def window_coords(clip, vx, vy, vw, vh, near_d, far_d, X, Y, Z, inv_w):
    """Clip (n, 4) -> fixed-point window X, Y (int64, 1/256 px), depth Z and 1/w."""
    for i in prange(clip.shape[0]):
        w = clip[i, 3]
        iw = 1.0 / w if w != 0.0 else 0.0
        xn = clip[i, 0] * iw
        yn = clip[i, 1] * iw
        zn = clip[i, 2] * iw
        xw = (xn + 1.0) * 0.5 * vw + vx
        yw = (yn + 1.0) * 0.5 * vh + vy
        X[i] = np.int64(np.rint(xw * ONE))      # half to even, as np.round; rint is one
        Y[i] = np.int64(np.rint(yw * ONE))      # instruction, round() compiles a digits loop
        Z[i] = near_d + (far_d - near_d) * (zn + 1.0) * 0.5
        inv_w[i] = iw


@kernel
def _ceil_div(a, b):
    return -((-a) // b)


@kernel
def _pixel_range(lo, hi):
    """Pixels whose centres p*ONE + HALF lie in [lo, hi] (fixed point)."""
    return _ceil_div(lo - HALF, ONE), (hi - HALF) // ONE


@kernel
def _shift_of(n):
    """k with 2**k = n (n > 0), or -1 when n is not a power of two."""
    k = 0
    while (1 << k) < n:
        k += 1
    return k if (1 << k) == n else -1


@kernel(inline=True)
def _band(py, band_h, shift):
    """py // band_h for a row py >= 0, by a shift where band_h is a power of two (a
    64-bit division per triangle edge cost a third of the binning)."""
    return py >> shift if shift >= 0 else py // band_h


@by_size
def setup_triangles(faces, X, Y, Z, x0, y0, x1, y1, cull, ccw_front, band_h, n_bands,
                    n_chunks, bbox, facing, counts, bad):
    """Per triangle: facing, culling, pixel bounding box; per (chunk, band) counts.

    bbox : (m, 4) int32 out, (px_lo, px_hi, py_lo, py_hi); facing : (m,) int8
    out, 1 front, -1 back, 0 dropped. counts : (n_chunks, n_bands) int64 out.
    bad : (n_chunks,) int64 out, triangles naming a vertex that does not exist.
    The scissor box is [x0, x1) x [y0, y1) pixels.
    """
    m = faces.shape[0]
    n_vertices = X.shape[0]
    per = (m + n_chunks - 1) // n_chunks
    shift = _shift_of(band_h)
    for c in prange(n_chunks):
        bad[c] = 0
        for b in range(n_bands):
            counts[c, b] = 0
        for t in range(c * per, min(m, (c + 1) * per)):
            facing[t] = 0
            i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
            if min(i0, i1, i2) < 0 or max(i0, i1, i2) >= n_vertices:
                bad[c] += 1                 # nothing is read for it
                continue
            ax, ay, bx, by, cx, cy = X[i0], Y[i0], X[i1], Y[i1], X[i2], Y[i2]
            area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
            if area == 0:
                continue
            front = (area > 0) == ccw_front
            if cull == CULL_BOTH or (cull == CULL_BACK and not front) or (cull == CULL_FRONT and front):
                continue
            za, zb, zc = Z[i0], Z[i1], Z[i2]
            if (za > 1.0 and zb > 1.0 and zc > 1.0) or (za < 0.0 and zb < 0.0 and zc < 0.0):
                continue
            px_lo, px_hi = _pixel_range(min(ax, bx, cx), max(ax, bx, cx))
            py_lo, py_hi = _pixel_range(min(ay, by, cy), max(ay, by, cy))
            px_lo = max(px_lo, x0)
            px_hi = min(px_hi, x1 - 1)
            py_lo = max(py_lo, y0)
            py_hi = min(py_hi, y1 - 1)
            if px_lo > px_hi or py_lo > py_hi:
                continue
            bbox[t, 0], bbox[t, 1], bbox[t, 2], bbox[t, 3] = px_lo, px_hi, py_lo, py_hi
            facing[t] = 1 if front else -1
            for b in range(_band(py_lo, band_h, shift), _band(py_hi, band_h, shift) + 1):
                counts[c, b] += 1


@by_size
def bin_triangles(bbox, facing, band_h, n_chunks, offsets, bins):
    """Write triangle ids into per-band lists; ``offsets`` (n_chunks, n_bands) are the
    start positions (exclusive prefix sums of the counts, band-major)."""
    m = facing.shape[0]
    per = (m + n_chunks - 1) // n_chunks
    shift = _shift_of(band_h)
    for c in prange(n_chunks):
        pos = offsets[c].copy()
        for t in range(c * per, min(m, (c + 1) * per)):
            if facing[t] == 0:
                continue
            for b in range(_band(bbox[t, 2], band_h, shift), _band(bbox[t, 3], band_h, shift) + 1):
                bins[pos[b]] = t
                pos[b] += 1


SPAN_MIN_WIDTH = 8      # bounding boxes at least this wide (pixels - 1) rasterize by row spans


@kernel(inline=True)
def _depth_pass(func, z, zbuf):
    if func == LESS:
        return z < zbuf
    if func == LEQUAL:
        return z <= zbuf
    if func == ALWAYS:
        return True
    if func == GREATER:
        return z > zbuf
    if func == GEQUAL:
        return z >= zbuf
    if func == EQUAL:
        return z == zbuf
    if func == NOTEQUAL:
        return z != zbuf
    return False


@threaded
def raster_bands(b_lo, b_hi, faces, X, Y, Z, bbox, band_start, bins, band_h, depth_test,
                 depth_func, depth_write, top_is_ymax, tri_offset, offset_factor, offset_units,
                 depth, tri_id, lam1, lam2, write_lam):
    """Rasterize the binned triangles band by band into the visibility buffer.

    depth : (H, W) float32; tri_id : (H, W) int32 (-1 empty); lam1, lam2 : (H, W)
    float32 screen-space barycentrics of the triangle's 2nd and 3rd vertices
    (written only with ``write_lam``).
    Within a band, triangles go in submission order, so depth ties resolve as
    in OpenGL (the earlier triangle stays under GL_LESS). ``offset_factor`` and
    ``offset_units`` (units * r, window depth) are glPolygonOffset's: each triangle's
    depth moves by max(|dz/dx|, |dz/dy|) * factor + units, then is clamped to [0, 1].
    Called as ``raster_bands(n_bands, faces, ...)``: bands ``b_lo <= b < b_hi`` on threads.
    Under GL_LESS with depth writes and no barycentrics, triangles less than
    ``BLOCK_MAX_EXTENT`` pixels wide and high whose box the scissor does not cut go
    through 8 x 2 pixel blocks (``blocks.block_less``, the same arithmetic as the
    pixel loop); ``depth`` and ``tri_id`` must then be C-contiguous.
    """
    H, W = depth.shape[0], depth.shape[1]
    use_offset = offset_factor != 0.0 or offset_units != 0.0
    # the usual state (GL_LESS, depth writes, no barycentrics) has a pixel loop of its
    # own: the general one's branches on the state cost about a tenth of the kernel
    less = depth_test and depth_func == LESS and depth_write and not write_lam
    # blocks sit on a grid from pixel (0, 0): with bands a whole number of block rows
    # no two threads write one block; blocks must end inside the buffers
    blocks = less and band_h % BLOCK_H == 0
    x_end, y_end = W - W % BLOCK_W, H - H % BLOCK_H
    small = BLOCK_MAX_EXTENT * ONE
    for b in range(b_lo, b_hi):
        row_lo = b * band_h
        row_hi = min(H, row_lo + band_h) - 1
        for k in range(band_start[b], band_start[b + 1]):
            t = bins[k]
            i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
            ax, ay, bx, by, cx, cy = X[i0], Y[i0], X[i1], Y[i1], X[i2], Y[i2]
            za, zb, zc = Z[i0], Z[i1], Z[i2]
            area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
            swapped = area < 0
            if swapped:    # make it counter-clockwise; remember which lambda is which
                bx, by, cx, cy = cx, cy, bx, by
                zb, zc = zc, zb
                area = -area
            inv_area = 1.0 / area
            # edge k is opposite vertex k: e0 = b->c, e1 = c->a, e2 = a->b
            e0dx, e0dy = cx - bx, cy - by
            e1dx, e1dy = ax - cx, ay - cy
            e2dx, e2dy = bx - ax, by - ay
            # top-left rule: a left edge runs downwards (dy < 0); a top edge is
            # horizontal with the interior below (y up: dx < 0) or above (dx > 0)
            if top_is_ymax:
                bias0 = 0 if (e0dy < 0 or (e0dy == 0 and e0dx < 0)) else -1
                bias1 = 0 if (e1dy < 0 or (e1dy == 0 and e1dx < 0)) else -1
                bias2 = 0 if (e2dy < 0 or (e2dy == 0 and e2dx < 0)) else -1
            else:
                bias0 = 0 if (e0dy < 0 or (e0dy == 0 and e0dx > 0)) else -1
                bias1 = 0 if (e1dy < 0 or (e1dy == 0 and e1dx > 0)) else -1
                bias2 = 0 if (e2dy < 0 or (e2dy == 0 and e2dx > 0)) else -1
            px_lo, px_hi = bbox[t, 0], bbox[t, 1]
            py_lo, py_hi = max(bbox[t, 2], row_lo), min(bbox[t, 3], row_hi)
            sx = px_lo * ONE + HALF
            dzb = zb - za
            dzc = zc - za
            zoff = 0.0
            if use_offset:          # GL 2.1 eq. 3.9: m * factor + r * units
                dzdx = (dzb * (cy - ay) - dzc * (by - ay)) * inv_area * ONE
                dzdy = (dzc * (bx - ax) - dzb * (cx - ax)) * inv_area * ONE
                zoff = max(abs(dzdx), abs(dzdy)) * offset_factor + offset_units
            s0, s1, s2 = e0dy * ONE, e1dy * ONE, e2dy * ONE
            tid = np.int32(t + tri_offset)
            if blocks and px_hi < x_end and bbox[t, 3] < y_end:
                x_min, x_max = min(ax, bx, cx), max(ax, bx, cx)
                y_min, y_max = min(ay, by, cy), max(ay, by, cy)
                if x_max - x_min < small and y_max - y_min < small:
                    # the box as setup_triangles found it before the scissor: not cut
                    rx_lo, rx_hi = _pixel_range(x_min, x_max)
                    ry_lo, ry_hi = _pixel_range(y_min, y_max)
                    if (rx_lo == px_lo and rx_hi == px_hi and ry_lo == bbox[t, 2]
                            and ry_hi == bbox[t, 3]):
                        t0, t1, t2 = e0dx * ONE, e1dx * ONE, e2dx * ONE
                        qx_lo = px_lo - px_lo % BLOCK_W
                        sx_q = qx_lo * ONE + HALF
                        for qy in range(py_lo - py_lo % BLOCK_H, py_hi + 1, BLOCK_H):
                            sy = qy * ONE + HALF
                            w0 = e0dx * (sy - by) - e0dy * (sx_q - bx) + bias0
                            w1 = e1dx * (sy - cy) - e1dy * (sx_q - cx) + bias1
                            w2 = e2dx * (sy - ay) - e2dy * (sx_q - ax) + bias2
                            for qx in range(qx_lo, px_hi + 1, BLOCK_W):
                                block_less(depth, tri_id, qx, qy, w0, w1, w2, s0, s1, s2, t0,
                                           t1, t2, bias1, bias2, inv_area, za, dzb, dzc, zoff,
                                           tid)
                                w0 -= BLOCK_W * s0
                                w1 -= BLOCK_W * s1
                                w2 -= BLOCK_W * s2
                        continue
            # Narrow triangles test every pixel of their box; wide ones first narrow
            # each row to its span from the edge values (x = px_lo + j is inside
            # edge k iff w_k - j * s_k >= 0), which skips the box's empty corners.
            spans = px_hi - px_lo >= SPAN_MIN_WIDTH
            r0 = r1 = r2 = 0.0
            if spans:
                r0, r1, r2 = _recip(s0), _recip(s1), _recip(s2)
            for py in range(py_lo, py_hi + 1):
                sy = py * ONE + HALF
                # edge values with the fill-rule bias folded in: inside iff all >= 0
                w0 = e0dx * (sy - by) - e0dy * (sx - bx) + bias0
                w1 = e1dx * (sy - cy) - e1dy * (sx - cx) + bias1
                w2 = e2dx * (sy - ay) - e2dy * (sx - ax) + bias2
                j_lo, j_hi = np.int64(0), px_hi - px_lo   # not Literal[int](0): one signature
                if spans:
                    j_lo, j_hi = _edge_span(w0, s0, r0, j_lo, j_hi)
                    j_lo, j_hi = _edge_span(w1, s1, r1, j_lo, j_hi)
                    j_lo, j_hi = _edge_span(w2, s2, r2, j_lo, j_hi)
                    w0 -= j_lo * s0
                    w1 -= j_lo * s1
                    w2 -= j_lo * s2
                if less:
                    for px in range(px_lo + j_lo, px_lo + j_hi + 1):
                        if (w0 | w1 | w2) >= 0:      # no sign bit set (always, within a span)
                            _pixel_less(py, px, (w1 - bias1) * inv_area, (w2 - bias2) * inv_area,
                                        za, dzb, dzc, zoff, tid, depth, tri_id)
                        w0 -= s0
                        w1 -= s1
                        w2 -= s2
                    continue
                for px in range(px_lo + j_lo, px_lo + j_hi + 1):
                    if (w0 | w1 | w2) >= 0:
                        _pixel(py, px, (w1 - bias1) * inv_area, (w2 - bias2) * inv_area, za, dzb,
                               dzc, zoff, swapped, tid, depth_test, depth_func, depth_write,
                               write_lam, depth, tri_id, lam1, lam2)
                    w0 -= s0
                    w1 -= s1
                    w2 -= s2


@kernel(inline=True)
def _pixel(py, px, l_b, l_c, za, dzb, dzc, zoff, swapped, tid, depth_test, depth_func,
           depth_write, write_lam, depth, tri_id, lam1, lam2):
    """One covered pixel: depth from the screen-space barycentrics (plus the polygon
    offset ``zoff``), the depth test, then the visibility-buffer writes."""
    z = za + l_b * dzb + l_c * dzc
    if z >= 0.0 and z <= 1.0:
        zf = np.float32(min(max(z + zoff, 0.0), 1.0))
        if not depth_test or _depth_pass(depth_func, zf, depth[py, px]):
            if depth_write:
                depth[py, px] = zf
            tri_id[py, px] = tid
            if write_lam:
                if swapped:
                    lam1[py, px] = l_c
                    lam2[py, px] = l_b
                else:
                    lam1[py, px] = l_b
                    lam2[py, px] = l_c


@kernel(inline=True)
def _pixel_less(py, px, l_b, l_c, za, dzb, dzc, zoff, tid, depth, tri_id):
    """:func:`_pixel` under GL_LESS with depth writes and no barycentrics (the same
    arithmetic)."""
    z = za + l_b * dzb + l_c * dzc
    if z >= 0.0 and z <= 1.0:
        zf = np.float32(min(max(z + zoff, 0.0), 1.0))
        if zf < depth[py, px]:
            depth[py, px] = zf
            tri_id[py, px] = tid


@kernel
def _recip(s):
    return 1.0 / s if s != 0 else 0.0


@kernel
def _edge_span(w, s, r, j_lo, j_hi):
    """Narrow ``[j_lo, j_hi]`` to the steps ``j`` with ``w - j * s >= 0``
    (integers; ``r`` = 1 / s as a float, a first guess corrected exactly).
    Not inlined by Numba (LLVM still may): inlining it in the parallel kernel
    doubled the kernel's compile time."""
    if s == 0:
        return (j_lo, j_hi) if w >= 0 else (1, 0)
    j = np.int64(math.floor(w * r))
    # the float guess can be one off either way: settle it in integers
    if s > 0:           # w falls along the row: inside up to the last j with w - j s >= 0
        while w - (j + 1) * s >= 0:
            j += 1
        while w - j * s < 0:
            j -= 1
        return j_lo, min(j_hi, j)
    while w - (j - 1) * s >= 0:   # w rises: inside from the first such j
        j -= 1
    while w - j * s < 0:
        j += 1
    return max(j_lo, j), j_hi


def rasterize(clip: np.ndarray, faces: np.ndarray, width: int, height: int, *,
              viewport: Sequence[int] | None = None,
              depth_range: tuple[float, float] = (0.0, 1.0), cull: int = CULL_NONE,
              ccw_front: bool = True, depth_test: bool = True, depth_func: int = LESS,
              depth_write: bool = True, top_is_ymax: bool = False,
              buffers: VisBuffer | None = None, tri_offset: int = 0,
              scissor: Sequence[int] | None = None, barycentrics: bool = True,
              threads: int | None = None,
              polygon_offset: tuple[float, float] | None = None) -> tuple[VisBuffer, Vertices]:
    """Rasterize triangles into a visibility buffer.

    Parameters
    ----------
    clip : (n, 4) float64 clip coordinates (already clipped: w > 0).
    faces : (m, 3) int vertex indices.
    width, height : framebuffer size in pixels.
    viewport : (x, y, w, h) in pixels, default the whole framebuffer.
    cull : CULL_NONE / CULL_BACK / CULL_FRONT / CULL_BOTH; ``ccw_front``: which
        winding (in window space, y up) is front-facing.
    depth_func : LESS, LEQUAL, ... (GL order); ``depth_test`` off always writes.
    top_is_ymax : which horizontal edges count as "top" for the fill rule:
        False, the edge nearest row 0 of the image (top of a top-down image).
    buffers : a :class:`VisBuffer` to draw into (several draws share a depth
        buffer); ``tri_offset`` is added to triangle ids written.
    barycentrics : write ``lam1``/``lam2`` (callers that interpolate otherwise,
        such as plane equations, can skip them).
    polygon_offset : None or (factor, units * r): glPolygonOffset's depth offset
        (r the depth buffer's minimum resolvable difference, in window depth).
    threads : how many of Numba's threads this call uses (default: all). For
        many tiny rasterizations (a hemicube face of a few triangles) waking
        the threads costs more than the work: ``threads=1`` runs on the caller.

    Returns
    -------
    (VisBuffer, Vertices) : the buffers and the per-vertex window data
    (``X``, ``Y`` fixed point, ``Z`` depth, ``inv_w``) plus per-triangle ``facing``.
    """
    if threads is not None:
        most = config.NUMBA_NUM_THREADS
        if isinstance(threads, bool) or int(threads) != threads or not 1 <= threads <= most:
            raise ValueError(f"threads: expected an integer in 1..{most}, got {threads!r}")
        before = get_num_threads()
        set_num_threads(int(threads))
        try:
            return rasterize(clip, faces, width, height, viewport=viewport,
                             depth_range=depth_range, cull=cull, ccw_front=ccw_front,
                             depth_test=depth_test, depth_func=depth_func, depth_write=depth_write,
                             top_is_ymax=top_is_ymax, buffers=buffers, tri_offset=tri_offset,
                             scissor=scissor, barycentrics=barycentrics,
                             polygon_offset=polygon_offset)
        finally:
            set_num_threads(before)
    n, m = len(clip), len(faces)
    vx, vy, vw, vh = viewport if viewport is not None else (0, 0, width, height)
    if buffers is None:
        buffers = VisBuffer(width, height)
    clip = np.ascontiguousarray(clip, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int64).reshape(-1, 3)
    X = np.empty(n, np.int64)
    Y = np.empty(n, np.int64)
    Z = np.empty(n, np.float64)
    inv_w = np.empty(n, np.float64)
    if n:
        window_coords(clip, float(vx), float(vy), float(vw), float(vh),
                      float(depth_range[0]), float(depth_range[1]), X, Y, Z, inv_w)
    sx0, sy0, sx1, sy1 = max(0, int(vx)), max(0, int(vy)), min(width, int(vx + vw)), min(height, int(vy + vh))
    if scissor is not None:
        sx0, sy0 = max(sx0, scissor[0]), max(sy0, scissor[1])
        sx1, sy1 = min(sx1, scissor[0] + scissor[2]), min(sy1, scissor[1] + scissor[3])
    facing = np.zeros(m, np.int8)
    if m and sx1 > sx0 and sy1 > sy0:
        band_h = 8 if height <= 256 else 32      # 32: a sixth fewer triangle-band pairs than 16 at 1024x768
        n_bands = (height + band_h - 1) // band_h
        n_chunks = max(1, min(4 * get_num_threads(), (m + 4095) // 4096))
        bbox = np.empty((m, 4), np.int32)
        counts = np.empty((n_chunks, n_bands), np.int64)
        bad = np.empty(n_chunks, np.int64)
        setup_triangles(faces, X, Y, Z, sx0, sy0, sx1, sy1, int(cull), bool(ccw_front),
                        band_h, n_bands, n_chunks, bbox, facing, counts, bad)
        if bad.any():
            raise bad_face_error(faces, n)
        flat = counts.T.reshape(-1)                     # band-major
        starts = np.zeros(len(flat) + 1, np.int64)
        np.cumsum(flat, out=starts[1:])
        offsets = starts[:-1].reshape(n_bands, n_chunks).T.copy()
        band_start = np.ascontiguousarray(starts[::n_chunks])
        bins = np.empty(starts[-1], np.int64)
        bin_triangles(bbox, facing, band_h, n_chunks, offsets, bins)
        of, ou = (0.0, 0.0) if polygon_offset is None else map(float, polygon_offset)
        raster_bands(n_bands, faces, X, Y, Z, bbox, band_start, bins, band_h, bool(depth_test),
                     int(depth_func), bool(depth_write), bool(top_is_ymax), int(tri_offset),
                     of, ou, buffers.depth, buffers.tri, *(buffers._barycentrics() if barycentrics
                                                   else (_NO_LAM, _NO_LAM)), bool(barycentrics))
    return buffers, Vertices(X, Y, Z, inv_w, facing)


@kernel
def fill_rows(a, value):
    """a[...] = value for a 2-D array (memory-bound: one thread is as fast)."""
    for y in range(a.shape[0]):
        for x in range(a.shape[1]):
            a[y, x] = value


@kernel
def clear_vis(depth, tri, d, do_depth):
    """tri[...] = -1 and, with ``do_depth``, depth[...] = d, in one pass."""
    for y in range(tri.shape[0]):
        for x in range(tri.shape[1]):
            tri[y, x] = -1
            if do_depth:
                depth[y, x] = d


@kernel
def fill_rgb(a, r, g, b):
    """a[..., :] = (r, g, b) for an (H, W, 3) array."""
    for y in range(a.shape[0]):
        for x in range(a.shape[1]):
            a[y, x, 0] = r
            a[y, x, 1] = g
            a[y, x, 2] = b


class VisBuffer:
    """Per-pixel depth (float32, cleared to ``clear_depth``), nearest triangle id
    (int32, -1 for none) and its barycentrics ``lam1``, ``lam2`` (float32, written
    only by ``rasterize(barycentrics=True)``), all (H, W) with row 0 at the bottom
    (OpenGL's window order)."""

    def __init__(self, width: int, height: int, clear_depth: float = 1.0, *,
                 depth: np.ndarray | None = None, tri: np.ndarray | None = None,
                 ids: bool = True) -> None:
        """``depth``, ``tri``: (height, width) C-contiguous float32 / int32 arrays to draw
        into (cleared here) instead of new ones: a view of a larger buffer, scratch kept
        between draws. ``ids=False``: nothing will read the triangle ids (a depth map's
        pass), so ``tri`` is scratch left as it is and only the depth is cleared."""
        self.width, self.height = width, height
        self.depth = np.empty((height, width), np.float32) if depth is None else depth
        self.tri = np.empty((height, width), np.int32) if tri is None else tri
        for name, a, dt in (("depth", self.depth, np.float32), ("tri", self.tri, np.int32)):
            if a.shape != (height, width) or a.dtype != dt or not a.flags.c_contiguous:
                raise ValueError(f"VisBuffer: {name}: expected a C-contiguous ({height}, "
                                 f"{width}) {np.dtype(dt)} array, got {a.shape} {a.dtype}")
        if ids:
            clear_vis(self.depth, self.tri, np.float32(clear_depth), True)
        else:
            self.depth.fill(np.float32(clear_depth))
        self._lam = None

    @property
    def lam1(self) -> np.ndarray:
        return self._barycentrics()[0]

    @property
    def lam2(self) -> np.ndarray:
        return self._barycentrics()[1]

    def _barycentrics(self):
        if self._lam is None:            # most draws interpolate by planes and never ask
            self._lam = (np.empty((self.height, self.width), np.float32),
                         np.empty((self.height, self.width), np.float32))
        return self._lam

    def clear(self, depth: bool = True, clear_depth: float = 1.0) -> None:
        clear_vis(self.depth, self.tri, np.float32(clear_depth), bool(depth))


class Vertices:
    """Window-space vertex data from :func:`rasterize` and triangle facing."""

    def __init__(self, X: np.ndarray, Y: np.ndarray, Z: np.ndarray, inv_w: np.ndarray,
                 facing: np.ndarray) -> None:
        self.X, self.Y, self.Z, self.inv_w, self.facing = X, Y, Z, inv_w, facing
