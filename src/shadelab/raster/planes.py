"""Attribute interpolation with float32 plane equations, as Mesa's llvmpipe does it.

The pipeline's one interpolation back end. Double-precision barycentrics
would give the mathematically exact value, but an 8-bit picture of it differs
from an OpenGL implementation's in the last bit wherever a colour lies within
about 1e-6 of a rounding boundary (about 1 % of Gouraud pixels against
llvmpipe). This module reproduces llvmpipe's arithmetic instead
(``lp_state_setup.c``, ``lp_bld_interp.c``), which makes those pixels
identical too:

* per triangle, from the float32 window coordinates (xw, yw) and 1/w of its
  vertices v0, v1, v2 *in submission order*, y counted down from the top of the
  buffer as llvmpipe counts it (OSMesa's surface is Y_0_TOP: ``window_f32`` with
  the viewport flipped, ``pipeline._window_f32``)::

      x0c, y0c = xw0 - 0.5, yw0 - 0.5
      dx01, dy01 = xw0 - xw1, yw0 - yw1;  dx20, dy20 = xw2 - xw0, yw2 - yw0
      ooa = 1 / (dx01 dy20 - dy01 dx20)
      plane(a0, a1, a2):  da01 = a0 - a1,  da20 = a2 - a0
          dadx = da01 dy20 ooa - da20 dy01 ooa
          dady = da20 dx01 ooa - da01 dx20 ooa
          a_0  = a0 - (dadx x0c + dady y0c)

* perspective-correct attributes are premultiplied by 1/w; at the pixel
  (x, y) (integers, y = ``plane_y(H, window row)`` = H - 1 - the row)
  ``A = fma(dady, y, fma(dadx, x, a_0))`` and the value is
  ``A * (1 / W)``, W being the interpolated 1/w. All float32.

Coverage comes from ``kernels.rasterize``; what is done with the interpolated
values is the fragment stage's (``fragment.py``). ``tests/conformance``
compares the result with Mesa.
"""

from __future__ import annotations

import math

import numpy as np
from numba import prange

from ..jit import by_size, fma32, kernel, threaded

__all__ = ["window_f32", "compact", "mark_rows", "row_range", "setup_planes", "plane_at",
           "plane_y",
           "setup_planes_phong", "count_rows", "gather_planes", "N_ATTR", "n_attr", "K_PRIMARY",
           "K_SECONDARY", "K_ALPHA", "K_FOG", "K_W", "K_EX", "K_EY", "K_S", "K_T", "K_Q", "K_R"]

f32 = np.float32
# attribute rows of a triangle's plane table: primary RGB, secondary RGB, alpha, the
# fog coordinate |z_eye|, 1/w, eye x, y (for radial fog), texture coordinates s, t, q, and r
# (read by a depth texture's compare only) of the first texture unit drawn; the k-th unit
# drawn has its s, t, q, r in rows K_S + 4 k .. K_R + 4 k (a table for U units has
# n_attr(U) rows)
K_PRIMARY, K_SECONDARY, K_ALPHA, K_FOG, K_W, K_EX, K_EY, K_S, K_T, K_Q, K_R = \
    0, 3, 6, 7, 8, 9, 10, 11, 12, 13, 14
N_ATTR = 15


def n_attr(units: int) -> int:
    """Rows of a plane table with texture coordinates for ``units`` texture units (>= 1)."""
    return K_S + 4 * max(int(units), 1)


@kernel(inline=True)
def plane_at(coef, t, k, xf, yf):
    """Attribute ``k`` of plane table row ``t`` at pixel (xf, yf), as llvmpipe
    evaluates it (still premultiplied by 1/w where the attribute is)."""
    return fma32(coef[t, k, 2], yf, fma32(coef[t, k, 1], xf, coef[t, k, 0]))


@kernel(inline=True)
def plane_y(H, y):
    """The row at which the planes are read for window row ``y`` (0 at the bottom) of an
    H-row buffer: llvmpipe rasterizes the window top down (row 0 at the top; the planes'
    vertices are in that frame, see ``pipeline._window_f32``), float32 H - 1 - y."""
    return np.float32(H - 1 - y)


@threaded
def count_rows(y_lo, y_hi, tri, tri_offset, m, counts):
    """counts[y] = pixels of row y this draw owns; ``count_rows(H, tri, ...)``."""
    W = tri.shape[1]
    for y in range(y_lo, y_hi):
        c = 0
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t >= 0 and t < m:
                c += 1
        counts[y] = c


@by_size
def window_f32(clip, vx, vy, vw, vh, xw, yw, oow):
    """Clip (n, 4) float32 -> float32 window x, y and 1/w, llvmpipe's viewport transform."""
    sx, tx = np.float32(vw * 0.5), np.float32(vx + vw * 0.5)
    sy, ty = np.float32(vh * 0.5), np.float32(vy + vh * 0.5)
    one = np.float32(1.0)
    for i in prange(clip.shape[0]):
        w = np.float32(clip[i, 3])
        iw = one / w if w != 0 else np.float32(0.0)
        xw[i] = np.float32(np.float32(np.float32(clip[i, 0]) * iw) * sx) + tx
        yw[i] = np.float32(np.float32(np.float32(clip[i, 1]) * iw) * sy) + ty
        oow[i] = iw


@kernel(inline=True)
def _triangle(xw, yw, i0, i1, i2):
    """llvmpipe's per-triangle set-up from the float32 window coordinates of the
    vertices in submission order: (x0c, y0c, dx01/A, dy01/A, dx20/A, dy20/A)."""
    half = np.float32(0.5)
    x0c = xw[i0] - half
    y0c = yw[i0] - half
    dx01 = xw[i0] - xw[i1]
    dy01 = yw[i0] - yw[i1]
    dx20 = xw[i2] - xw[i0]
    dy20 = yw[i2] - yw[i0]
    ooa = np.float32(1.0) / (dx01 * dy20 - dy01 * dx20)
    return x0c, y0c, dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa


@kernel(inline=True)
def _plane(coef, q, k, a0, a1, a2, dx01o, dy01o, dx20o, dy20o, x0c, y0c):
    """Row k of plane table q from the attribute's values at the three vertices."""
    da01 = a0 - a1
    da20 = a2 - a0
    dadx = da01 * dy20o - da20 * dy01o
    dady = da20 * dx01o - da01 * dx20o
    coef[q, k, 0] = a0 - (dadx * x0c + dady * y0c)
    coef[q, k, 1] = dadx
    coef[q, k, 2] = dady


@kernel(inline=True)
def _constant(coef, q, k, v):
    coef[q, k, 0] = v
    coef[q, k, 1] = np.float32(0.0)
    coef[q, k, 2] = np.float32(0.0)


@by_size
def setup_planes(faces, src, prov, slot, facing, two_sided, flat, xw, yw, oow, vp, vs, bp, bs,
                 va, ba, fogp, tc, cvert, need, coef, ctri):
    """Plane coefficients (k, N_ATTR, 3) = (a_0, dadx, dady) of each visible triangle,
    triangle t in row ``slot[t]`` (-1: not visible, skipped; see :func:`compact`).

    faces : (m, 3) vertex indices of the drawn (clipped) triangles; src : (m,) the
    input primitive triangle each came from; prov : provoking vertex per *input*
    triangle (the row of vp, vs, va, bp, bs, ba, cvert that flat shading reads).
    vp/vs (primary/secondary RGB), va (alpha) per vertex, bp/bs/ba the back-face
    colours (two-sided lighting); fogp (n, 3): the fog coordinate |z_eye| and eye
    x, y per vertex; tc (n, 4 U): texture coordinates s, t, q, r per vertex of each of
    the U = (len(need) - K_S) / 4 units drawn (unit k's read when ``need[K_S + 4 k]``; q
    when ``need[K_Q + 4 k]``, else q = 1; r when ``need[K_R + 4 k]``). Flat triangles get constant colour planes from the provoking
    vertex; the fog attributes and 1/w are always interpolated. ``cvert`` (n,) marks
    vertices whose colour is a uniform of the draw (not a per-vertex attribute):
    their triangles get the exact constant (``ctri[t] = 1``), as a shader reading
    the uniform does. ``need`` (N_ATTR,) uint8 selects the attributes to set up
    (the others are left as they are); 1/w and the primary colour always are.
    """
    use_secondary = need[K_SECONDARY] != 0
    use_alpha = need[K_ALPHA] != 0
    use_fog = need[K_FOG] != 0
    use_radial = need[K_EX] != 0
    n_units = (need.shape[0] - K_S) // 4
    for t in prange(faces.shape[0]):
        q = slot[t]
        if q < 0:
            continue
        i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
        x0c, y0c, dx01o, dy01o, dx20o, dy20o = _triangle(xw, yw, i0, i1, i2)
        w0, w1, w2 = oow[i0], oow[i1], oow[i2]
        _plane(coef, q, K_W, w0, w1, w2, dx01o, dy01o, dx20o, dy20o, x0c, y0c)
        back = two_sided and facing[t] < 0
        v = prov[src[t]]
        const = flat or cvert[v] != 0
        ctri[q] = 1 if cvert[v] != 0 else 0
        p = bp if back else vp
        s = bs if back else vs
        a = ba if back else va
        for c in range(3):
            if const:
                _constant(coef, q, K_PRIMARY + c, p[v, c])
            else:
                _plane(coef, q, K_PRIMARY + c, p[i0, c] * w0, p[i1, c] * w1, p[i2, c] * w2,
                       dx01o, dy01o, dx20o, dy20o, x0c, y0c)
        if use_secondary:
            for c in range(3):
                if const:
                    _constant(coef, q, K_SECONDARY + c, s[v, c])
                else:
                    _plane(coef, q, K_SECONDARY + c, s[i0, c] * w0, s[i1, c] * w1,
                           s[i2, c] * w2, dx01o, dy01o, dx20o, dy20o, x0c, y0c)
        if use_alpha:
            if const:
                _constant(coef, q, K_ALPHA, a[v, 0])
            else:
                _plane(coef, q, K_ALPHA, a[i0, 0] * w0, a[i1, 0] * w1, a[i2, 0] * w2,
                       dx01o, dy01o, dx20o, dy20o, x0c, y0c)
        if use_fog:
            for c in range(3 if use_radial else 1):     # |z|, then eye x, y for radial fog
                _plane(coef, q, (K_FOG, K_EX, K_EY)[c], fogp[i0, c] * w0, fogp[i1, c] * w1,
                       fogp[i2, c] * w2, dx01o, dy01o, dx20o, dy20o, x0c, y0c)
        for u in range(n_units):         # s, t (q for projective coordinates, r to compare)
            ks = K_S + 4 * u
            if need[ks] == 0:
                continue
            for c in range(4):
                if c < 2 or need[ks + c] != 0:
                    k = 4 * u + c
                    _plane(coef, q, ks + c, tc[i0, k] * w0, tc[i1, k] * w1, tc[i2, k] * w2,
                           dx01o, dy01o, dx20o, dy20o, x0c, y0c)


@threaded
def mark_rows(lo, hi, tri, tri_offset, m, y0, seen):
    """seen[t] = 1 for each triangle t of this draw owning a pixel in rows y0 + lo ..
    y0 + hi - 1; ``mark_rows(y1 - y0, tri, tri_offset, m, y0, seen)`` marks rows
    y0..y1-1 (threads may write the same 1 to a triangle)."""
    W = tri.shape[1]
    for y in range(y0 + lo, y0 + hi):
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t >= 0 and t < m:
                seen[t] = 1


@by_size(size_arg=1)
def row_range(Y, faces, H):
    """Rows (y0, y1) that triangles with fixed-point window y ``Y`` (1/256 px) can touch."""
    lo = 1 << 62
    hi = -(1 << 62)
    for t in prange(faces.shape[0]):
        a, b, c = Y[faces[t, 0]], Y[faces[t, 1]], Y[faces[t, 2]]
        lo = min(lo, min(a, min(b, c)))
        hi = max(hi, max(a, max(b, c)))
    y0 = max(0, (lo >> 8) - 1)
    y1 = min(H, (hi >> 8) + 2)
    return y0, max(y0, y1)


@kernel
def compact(seen, slot):
    """slot[t] = rank of t among the triangles with seen[t] != 0, else -1; returns their
    number (plane tables hold the visible triangles only)."""
    k = 0
    for t in range(seen.shape[0]):
        if seen[t] != 0:
            slot[t] = k
            k += 1
        else:
            slot[t] = -1
    return k


@threaded
def gather_planes(y_lo, y_hi, tri, tri_offset, slot, pcoef, facing, two_sided, fmat, back_offset,
                  row_start, Pc, Nc, Cc, midc):
    """Per-pixel (Phong) inputs from planes: eye position, normal (renormalised, negated on
    back faces under two-sided lighting), colour, material row; packed row by row.

    pcoef : (k, 10, 3) planes of eye x, y, z, normal x, y, z, colour r, g, b and 1/w
    (attributes premultiplied by 1/w) of triangle t in row ``slot[t]``. Called as
    ``gather_planes(H, tri, ...)``: rows ``y_lo <= y < y_hi`` on threads."""
    H, W = tri.shape
    m = slot.shape[0]
    one = np.float32(1.0)
    for y in range(y_lo, y_hi):
        yf = plane_y(H, y)
        k = row_start[y]
        for x in range(W):
            t0 = tri[y, x] - tri_offset
            if t0 < 0 or t0 >= m:
                continue
            t = slot[t0]
            xf = np.float32(x)
            inv = one / plane_at(pcoef, t, 9, xf, yf)
            px = plane_at(pcoef, t, 0, xf, yf) * inv
            py = plane_at(pcoef, t, 1, xf, yf) * inv
            pz = plane_at(pcoef, t, 2, xf, yf) * inv
            nx = plane_at(pcoef, t, 3, xf, yf) * inv
            ny = plane_at(pcoef, t, 4, xf, yf) * inv
            nz = plane_at(pcoef, t, 5, xf, yf) * inv
            ln = np.float32(math.sqrt(nx * nx + ny * ny + nz * nz))
            if ln > 0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
            mid = fmat[t0]
            if two_sided and facing[t0] < 0:
                nx, ny, nz = -nx, -ny, -nz
                mid += back_offset
            Pc[k, 0], Pc[k, 1], Pc[k, 2] = px, py, pz
            Nc[k, 0], Nc[k, 1], Nc[k, 2] = nx, ny, nz
            if Cc.shape[0] > 0:
                Cc[k, 0] = plane_at(pcoef, t, 6, xf, yf) * inv
                Cc[k, 1] = plane_at(pcoef, t, 7, xf, yf) * inv
                Cc[k, 2] = plane_at(pcoef, t, 8, xf, yf) * inv
            midc[k] = mid
            k += 1


@by_size
def setup_planes_phong(faces, slot, xw, yw, oow, P, N, C, pcoef):
    """Planes (k, 10, 3) of eye position, normal, colour and 1/w for per-pixel lighting,
    triangle t in row ``slot[t]`` (-1: skipped)."""
    for t in prange(faces.shape[0]):
        q = slot[t]
        if q < 0:
            continue
        i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
        x0c, y0c, dx01o, dy01o, dx20o, dy20o = _triangle(xw, yw, i0, i1, i2)
        w0, w1, w2 = oow[i0], oow[i1], oow[i2]
        _plane(pcoef, q, 9, w0, w1, w2, dx01o, dy01o, dx20o, dy20o, x0c, y0c)
        for c in range(3):
            _plane(pcoef, q, c, np.float32(P[i0, c]) * w0, np.float32(P[i1, c]) * w1,
                   np.float32(P[i2, c]) * w2, dx01o, dy01o, dx20o, dy20o, x0c, y0c)
            _plane(pcoef, q, 3 + c, np.float32(N[i0, c]) * w0, np.float32(N[i1, c]) * w1,
                   np.float32(N[i2, c]) * w2, dx01o, dy01o, dx20o, dy20o, x0c, y0c)
            _plane(pcoef, q, 6 + c, np.float32(C[i0, c]) * w0, np.float32(C[i1, c]) * w1,
                   np.float32(C[i2, c]) * w2, dx01o, dy01o, dx20o, dy20o, x0c, y0c)
