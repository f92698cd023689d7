"""Shading kernels: turn a visibility buffer into colours, the lecture's three ways.

* **flat**: one colour per polygon, from the illumination model evaluated once
  (at the face centroid with the face normal, or OpenGL's provoking vertex);
* **Gouraud**: the model at each vertex, colours interpolated across pixels;
* **Phong**: normals (and positions) interpolated, the model at every pixel.

Interpolation is perspective-correct by default (weights ``lambda_k / w_k``
renormalised), or affine in screen space, which shows the distortion the
lecture warns about. Only triangles and vertices that end up visible are
shaded. The illumination model itself is ``shadelab.lighting``'s
``shade_batch``; nothing here re-derives it.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..lighting.kernels import atmosphere_factor, overflow3
from ..lighting.packing import ATM_COLOR, ATM_MODE

FLAT, GOURAUD, PHONG = 0, 1, 2


@njit(parallel=True, cache=True)
def mark_visible(tri, tri_offset, m, seen):
    """seen[t] = 1 for each triangle t (of this draw) that owns a pixel."""
    H, W = tri.shape
    for y in prange(H):
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t >= 0 and t < m:
                seen[t] = 1


@njit(cache=True)
def vertex_needs(faces, fmat, seen, facing, two_sided, need_front, need_back, vmat):
    """Which vertices must be lit, for which side, given the visible triangles;
    vmat gets each such vertex's material row."""
    for t in range(faces.shape[0]):
        if seen[t]:
            back = two_sided and facing[t] < 0
            for k in range(3):
                vmat[faces[t, k]] = fmat[t]
                if back:
                    need_back[faces[t, k]] = 1
                else:
                    need_front[faces[t, k]] = 1


@njit(parallel=True, cache=True)
def face_points(faces, P, N, colors, which, facing, two_sided, use_centroid, fmat, back_offset,
                Pf, Nf, midf, colf):
    """Where flat shading evaluates the model for each face in ``which``: the
    centroid with the face normal (``use_centroid``), or the last (provoking)
    vertex with its normal; negated normal and back material on back faces
    under two-sided lighting."""
    has_colors = colors.shape[0] == P.shape[0]
    for j in prange(which.shape[0]):
        t = which[j]
        i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
        if use_centroid:
            third = 1.0 / 3.0
            px, py, pz = _lerp3(P, i0, i1, i2, third, third, third)
            ux, uy, uz = P[i1, 0] - P[i0, 0], P[i1, 1] - P[i0, 1], P[i1, 2] - P[i0, 2]
            vx, vy, vz = P[i2, 0] - P[i0, 0], P[i2, 1] - P[i0, 1], P[i2, 2] - P[i0, 2]
            nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
            ln = math.sqrt(nx * nx + ny * ny + nz * nz)
            if ln > 0.0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
            if has_colors:
                colf[j, 0], colf[j, 1], colf[j, 2] = _lerp3(colors, i0, i1, i2, third, third, third)
        else:
            px, py, pz = P[i2, 0], P[i2, 1], P[i2, 2]
            nx, ny, nz = N[i2, 0], N[i2, 1], N[i2, 2]
            if has_colors:
                colf[j, 0], colf[j, 1], colf[j, 2] = colors[i2, 0], colors[i2, 1], colors[i2, 2]
        mid = fmat[t]
        if two_sided and facing[t] < 0:
            nx, ny, nz = -nx, -ny, -nz
            mid += back_offset
        Pf[j, 0], Pf[j, 1], Pf[j, 2] = px, py, pz
        Nf[j, 0], Nf[j, 1], Nf[j, 2] = nx, ny, nz
        midf[j] = mid


@njit(cache=True, inline="always")
def _weights(l1, l2, q0, q1, q2, perspective):
    """Interpolation weights of a pixel from its screen-space barycentrics
    (of vertices 1 and 2) and the vertices' 1/w: perspective-correct
    (``lambda_k / w_k`` renormalised) or affine."""
    b1 = np.float64(l1)
    b2 = np.float64(l2)
    b0 = 1.0 - b1 - b2
    if perspective:
        q0, q1, q2 = b0 * q0, b1 * q1, b2 * q2
        s = q0 + q1 + q2
        if s != 0.0:
            return q0 / s, q1 / s, q2 / s
    return b0, b1, b2


@njit(cache=True, inline="always")
def _lerp3(c, i0, i1, i2, b0, b1, b2):
    """Barycentric blend of three rows of an (n, 3) array."""
    return (b0 * c[i0, 0] + b1 * c[i1, 0] + b2 * c[i2, 0],
            b0 * c[i0, 1] + b1 * c[i1, 1] + b2 * c[i2, 1],
            b0 * c[i0, 2] + b1 * c[i1, 2] + b2 * c[i2, 2])


@njit(parallel=True, cache=True)
def resolve(tri, lam1, lam2, tri_offset, faces, inv_w, mode, perspective, facing, two_sided,
            vcol_fp, vcol_fs, vcol_bp, vcol_bs, fcol_p, fcol_s, secondary, P, overflow, atm, fill,
            background, out):
    """Write the colour of every pixel this draw owns into ``out`` (H, W, 3).

    mode FLAT reads face colours (fcol_*), GOURAUD interpolates vertex colours
    (vcol_f* front, vcol_b* back); ``secondary`` False says the secondary
    (separate specular) colours are all zero, so they are not read. P (eye
    positions) serve the atmosphere.
    ``lam1``/``lam2`` are read only where interpolation needs them (not by
    FLAT without atmosphere, whose rasterization may skip writing them). Primary and secondary (separate specular) are summed here, after
    interpolation, then the overflow policy and the atmosphere are applied.
    """
    H, W = tri.shape
    m = faces.shape[0]
    use_atm = atm[ATM_MODE] != 0.0
    for y in prange(H):
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t < 0 or t >= m:
                if fill:
                    out[y, x, 0] = background[0]
                    out[y, x, 1] = background[1]
                    out[y, x, 2] = background[2]
                continue
            i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
            b0 = b1 = b2 = 0.0
            if mode != FLAT or use_atm:     # flat, fog-free pixels need no barycentrics
                b0, b1, b2 = _weights(lam1[y, x], lam2[y, x], inv_w[i0], inv_w[i1], inv_w[i2],
                                      perspective)
            back = two_sided and facing[t] < 0
            if mode == FLAT:
                r, g, b = fcol_p[t, 0], fcol_p[t, 1], fcol_p[t, 2]
                if secondary:
                    r, g, b = r + fcol_s[t, 0], g + fcol_s[t, 1], b + fcol_s[t, 2]
            else:
                if back:
                    r, g, b = _lerp3(vcol_bp, i0, i1, i2, b0, b1, b2)
                    if secondary:
                        sr, sg, sb = _lerp3(vcol_bs, i0, i1, i2, b0, b1, b2)
                        r, g, b = r + sr, g + sg, b + sb
                else:
                    r, g, b = _lerp3(vcol_fp, i0, i1, i2, b0, b1, b2)
                    if secondary:
                        sr, sg, sb = _lerp3(vcol_fs, i0, i1, i2, b0, b1, b2)
                        r, g, b = r + sr, g + sg, b + sb
            r, g, b = overflow3(r, g, b, overflow)
            if use_atm:
                ez = b0 * P[i0, 2] + b1 * P[i1, 2] + b2 * P[i2, 2]
                ex = b0 * P[i0, 0] + b1 * P[i1, 0] + b2 * P[i2, 0]
                ey = b0 * P[i0, 1] + b1 * P[i1, 1] + b2 * P[i2, 1]
                f = atmosphere_factor(ez, math.sqrt(ex * ex + ey * ey + ez * ez), atm)
                r = f * r + (1.0 - f) * atm[ATM_COLOR]
                g = f * g + (1.0 - f) * atm[ATM_COLOR + 1]
                b = f * b + (1.0 - f) * atm[ATM_COLOR + 2]
            out[y, x, 0] = r
            out[y, x, 1] = g
            out[y, x, 2] = b


# ---------------------------------------------------------------------------
# Per-pixel (Phong) shading in three passes: gather the covered pixels'
# interpolated positions and normals into flat arrays, light them all with the
# vectorised ``shade_batch``, then write the colours back with fog.
# ---------------------------------------------------------------------------

@njit(parallel=True, cache=True)
def count_pixels(tri, tri_offset, m, counts):
    """counts[y] = pixels of row y this draw owns."""
    H, W = tri.shape
    for y in prange(H):
        c = 0
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t >= 0 and t < m:
                c += 1
        counts[y] = c


@njit(parallel=True, cache=True)
def gather_pixels(tri, lam1, lam2, tri_offset, faces, inv_w, perspective, facing, two_sided,
                  P, N, fmat, colors, back_offset, row_start, Pc, Nc, midc, colc):
    """Interpolated eye position, unit normal (negated on back faces under
    two-sided lighting), material row and colour of each owned pixel, in row order."""
    H, W = tri.shape
    m = faces.shape[0]
    has_colors = colors.shape[0] == P.shape[0]
    for y in prange(H):
        j = row_start[y]
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t < 0 or t >= m:
                continue
            i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
            b0, b1, b2 = _weights(lam1[y, x], lam2[y, x], inv_w[i0], inv_w[i1], inv_w[i2],
                                  perspective)
            px, py, pz = _lerp3(P, i0, i1, i2, b0, b1, b2)
            nx, ny, nz = _lerp3(N, i0, i1, i2, b0, b1, b2)
            ln = math.sqrt(nx * nx + ny * ny + nz * nz)
            if ln > 0.0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
            mid = fmat[t]
            if two_sided and facing[t] < 0:
                nx, ny, nz = -nx, -ny, -nz
                mid += back_offset
            Pc[j, 0], Pc[j, 1], Pc[j, 2] = px, py, pz
            Nc[j, 0], Nc[j, 1], Nc[j, 2] = nx, ny, nz
            midc[j] = mid
            if has_colors:
                colc[j, 0], colc[j, 1], colc[j, 2] = _lerp3(colors, i0, i1, i2, b0, b1, b2)
            j += 1


@njit(parallel=True, cache=True)
def scatter_pixels(tri, tri_offset, m, row_start, Pc, cp, cs, overflow, atm, fill, background, out):
    """Write lit colours (primary + secondary, overflow policy, atmosphere) back
    to the owned pixels; with ``fill`` the rest get ``background``."""
    H, W = tri.shape
    use_atm = atm[ATM_MODE] != 0.0
    for y in prange(H):
        j = row_start[y]
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t < 0 or t >= m:
                if fill:
                    out[y, x, 0] = background[0]
                    out[y, x, 1] = background[1]
                    out[y, x, 2] = background[2]
                continue
            r, g, b = overflow3(np.float64(cp[j, 0]) + cs[j, 0], np.float64(cp[j, 1]) + cs[j, 1],
                                np.float64(cp[j, 2]) + cs[j, 2], overflow)
            if use_atm:
                ex, ey, ez = np.float64(Pc[j, 0]), np.float64(Pc[j, 1]), np.float64(Pc[j, 2])
                f = atmosphere_factor(ez, math.sqrt(ex * ex + ey * ey + ez * ez), atm)
                r = f * r + (1.0 - f) * atm[ATM_COLOR]
                g = f * g + (1.0 - f) * atm[ATM_COLOR + 1]
                b = f * b + (1.0 - f) * atm[ATM_COLOR + 2]
            out[y, x, 0] = r
            out[y, x, 1] = g
            out[y, x, 2] = b
            j += 1
