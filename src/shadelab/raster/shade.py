"""Shading kernels: turn a visibility buffer into colours, the lecture's three ways.

* **flat**: one colour per polygon, from the illumination model evaluated once
  (at the face centroid with the face normal, or OpenGL's provoking vertex);
* **Gouraud**: the model at each vertex, colours interpolated across pixels;
* **Phong**: normals (and positions) interpolated, the model at every pixel.

Interpolation is perspective-correct by default (weights ``lambda_k / w_k``
renormalised), or affine in screen space, which shows the distortion the
lecture warns about. Only triangles and vertices that end up visible are
shaded. The illumination model itself is ``shadelab.lighting``'s
``shade_point``; nothing here re-derives it.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..lighting.kernels import atmosphere_factor, overflow3, shade_point
from ..lighting.packing import ATM_COLOR, ATM_MODE, OVERFLOW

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
def shade_vertices(P, N, vmat, colors, cm_mode, need, flip, lights, materials, model, out_p, out_s):
    """Light the vertices with ``need[i]`` set (``flip``: negate the normal, for
    back faces under two-sided lighting). vmat: per-vertex material row."""
    has_colors = colors.shape[0] == P.shape[0]
    empty_vis = np.zeros((0, lights.shape[0], 3), np.float32)
    s = -1.0 if flip else 1.0
    for i in prange(P.shape[0]):
        if need[i] == 0:
            continue
        cr = cg = cb = 0.0
        if has_colors:
            cr, cg, cb = colors[i, 0], colors[i, 1], colors[i, 2]
        pr, pg, pb, qr, qg, qb = shade_point(
            P[i, 0], P[i, 1], P[i, 2], s * N[i, 0], s * N[i, 1], s * N[i, 2], materials, vmat[i],
            cr, cg, cb, cm_mode, lights, model, empty_vis, -1)
        out_p[i, 0], out_p[i, 1], out_p[i, 2] = pr, pg, pb
        out_s[i, 0], out_s[i, 1], out_s[i, 2] = qr, qg, qb


@njit(parallel=True, cache=True)
def shade_faces(faces, P, N, fmat, colors, cm_mode, seen, facing, two_sided, use_centroid,
                lights, mats, back_offset, model, out_p, out_s):
    """Flat shading: one evaluation per visible face, at its centroid with the
    face normal (``use_centroid``) or at its last (provoking) vertex.
    mats: front material rows, then back rows from ``back_offset``."""
    has_colors = colors.shape[0] == P.shape[0]
    empty_vis = np.zeros((0, lights.shape[0], 3), np.float32)
    for t in prange(faces.shape[0]):
        if seen[t] == 0:
            continue
        i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
        if use_centroid:
            px = (P[i0, 0] + P[i1, 0] + P[i2, 0]) / 3.0
            py = (P[i0, 1] + P[i1, 1] + P[i2, 1]) / 3.0
            pz = (P[i0, 2] + P[i1, 2] + P[i2, 2]) / 3.0
            ux, uy, uz = P[i1, 0] - P[i0, 0], P[i1, 1] - P[i0, 1], P[i1, 2] - P[i0, 2]
            vx, vy, vz = P[i2, 0] - P[i0, 0], P[i2, 1] - P[i0, 1], P[i2, 2] - P[i0, 2]
            nx, ny, nz = uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx
            ln = math.sqrt(nx * nx + ny * ny + nz * nz)
            if ln > 0.0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
            cr = cg = cb = 0.0
            if has_colors:
                cr = (colors[i0, 0] + colors[i1, 0] + colors[i2, 0]) / 3.0
                cg = (colors[i0, 1] + colors[i1, 1] + colors[i2, 1]) / 3.0
                cb = (colors[i0, 2] + colors[i1, 2] + colors[i2, 2]) / 3.0
        else:
            px, py, pz = P[i2, 0], P[i2, 1], P[i2, 2]
            nx, ny, nz = N[i2, 0], N[i2, 1], N[i2, 2]
            cr = cg = cb = 0.0
            if has_colors:
                cr, cg, cb = colors[i2, 0], colors[i2, 1], colors[i2, 2]
        mid = fmat[t]
        if two_sided and facing[t] < 0:
            nx, ny, nz = -nx, -ny, -nz
            mid += back_offset
        pr, pg, pb, qr, qg, qb = shade_point(px, py, pz, nx, ny, nz, mats, mid, cr, cg, cb,
                                             cm_mode, lights, model, empty_vis, -1)
        out_p[t, 0], out_p[t, 1], out_p[t, 2] = pr, pg, pb
        out_s[t, 0], out_s[t, 1], out_s[t, 2] = qr, qg, qb


@njit(cache=True, inline="always")
def _lerp3(c, i0, i1, i2, b0, b1, b2):
    """Barycentric blend of three rows of an (n, 3) array."""
    return (b0 * c[i0, 0] + b1 * c[i1, 0] + b2 * c[i2, 0],
            b0 * c[i0, 1] + b1 * c[i1, 1] + b2 * c[i2, 1],
            b0 * c[i0, 2] + b1 * c[i1, 2] + b2 * c[i2, 2])


@njit(parallel=True, cache=True)
def resolve(tri, lam1, lam2, tri_offset, faces, inv_w, mode, perspective, facing, two_sided,
            vcol_fp, vcol_fs, vcol_bp, vcol_bs, fcol_p, fcol_s,
            P, N, fmat, colors, cm_mode, lights, mats, back_offset, model,
            atm, fill, background, out):
    """Write the colour of every pixel this draw owns into ``out`` (H, W, 3).

    mode FLAT reads face colours (fcol_*), GOURAUD interpolates vertex colours
    (vcol_f* front, vcol_b* back), PHONG interpolates P and N and lights each
    pixel with material rows ``mats`` (back rows from ``back_offset``). Primary and secondary (separate specular) are summed here, after
    interpolation, then the overflow policy and the atmosphere are applied.
    """
    H, W = tri.shape
    m = faces.shape[0]
    overflow = int(model[OVERFLOW])
    use_atm = atm[ATM_MODE] != 0.0
    has_colors = colors.shape[0] == P.shape[0]
    empty_vis = np.zeros((0, lights.shape[0], 3), np.float32)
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
            b1 = np.float64(lam1[y, x])
            b2 = np.float64(lam2[y, x])
            b0 = 1.0 - b1 - b2
            if perspective:
                q0, q1, q2 = b0 * inv_w[i0], b1 * inv_w[i1], b2 * inv_w[i2]
                s = q0 + q1 + q2
                if s != 0.0:
                    b0, b1, b2 = q0 / s, q1 / s, q2 / s
            back = two_sided and facing[t] < 0
            if mode == FLAT:
                r = fcol_p[t, 0] + fcol_s[t, 0]
                g = fcol_p[t, 1] + fcol_s[t, 1]
                b = fcol_p[t, 2] + fcol_s[t, 2]
            elif mode == GOURAUD:
                if back:
                    r, g, b = _lerp3(vcol_bp, i0, i1, i2, b0, b1, b2)
                    sr, sg, sb = _lerp3(vcol_bs, i0, i1, i2, b0, b1, b2)
                else:
                    r, g, b = _lerp3(vcol_fp, i0, i1, i2, b0, b1, b2)
                    sr, sg, sb = _lerp3(vcol_fs, i0, i1, i2, b0, b1, b2)
                r, g, b = r + sr, g + sg, b + sb
            else:
                px = b0 * P[i0, 0] + b1 * P[i1, 0] + b2 * P[i2, 0]
                py = b0 * P[i0, 1] + b1 * P[i1, 1] + b2 * P[i2, 1]
                pz = b0 * P[i0, 2] + b1 * P[i1, 2] + b2 * P[i2, 2]
                nx = b0 * N[i0, 0] + b1 * N[i1, 0] + b2 * N[i2, 0]
                ny = b0 * N[i0, 1] + b1 * N[i1, 1] + b2 * N[i2, 1]
                nz = b0 * N[i0, 2] + b1 * N[i1, 2] + b2 * N[i2, 2]
                ln = math.sqrt(nx * nx + ny * ny + nz * nz)
                if ln > 0.0:
                    nx, ny, nz = nx / ln, ny / ln, nz / ln
                mid = fmat[t]
                if back:
                    nx, ny, nz = -nx, -ny, -nz
                    mid += back_offset
                cr = cg = cb = 0.0
                if has_colors:
                    cr, cg, cb = _lerp3(colors, i0, i1, i2, b0, b1, b2)
                pr, pg, pb, qr, qg, qb = shade_point(px, py, pz, nx, ny, nz, mats, mid,
                                                     cr, cg, cb, cm_mode, lights, model,
                                                     empty_vis, -1)
                r, g, b = pr + qr, pg + qg, pb + qb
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
