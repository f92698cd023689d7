"""The illumination model in Numba: the same function as ``reference.py``, fast.

``shade_point`` is the scalar core that every Numba caller uses (the
rasterizer's per-pixel Phong pass, the ray tracer's hit shading); ``shade``
runs it over arrays in parallel with the signature of
``reference.shade_reference``. Layouts are in ``packing.py``.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from .packing import (AMB, ATM_COLOR, ATM_DENSITY, ATM_DEPTH_CUE, ATM_END, ATM_EXP, ATM_EXP2,
                      ATM_LINEAR, ATM_MODE, ATM_RADIAL, ATM_SB, ATM_SF, ATM_START, ATT, ATT_CAP,
                      CM_AMBIENT, CM_AMBIENT_AND_DIFFUSE, CM_DIFFUSE, CM_EMISSION, CM_SPECULAR,
                      COS_CUT, COS_INNER, DIF, DIRECTIONAL, EYE, G_AMB, KIND, LIGHT_WIDTH,
                      LOCAL_VIEWER, M_AMB, M_DIF, M_EMI, M_SHINE, M_SPE, NO_CONE, OVERFLOW,
                      OVERFLOW_CLAMP, OVERFLOW_NORMALIZE, POS, SEPARATE_SPECULAR, SPE, SPEC_BLINN,
                      SPEC_MODE, SPOT_DIR, SPOT_EXP, VIEW_DIR)


@njit(cache=True, inline="always")
def overflow3(r, g, b, mode):
    """The overflow policy on one RGB triple (see ``reference.apply_overflow``)."""
    if mode == OVERFLOW_CLAMP:
        return min(max(r, 0.0), 1.0), min(max(g, 0.0), 1.0), min(max(b, 0.0), 1.0)
    if mode == OVERFLOW_NORMALIZE:
        peak = max(r, g, b, 1.0)
        return max(r, 0.0) / peak, max(g, 0.0) / peak, max(b, 0.0) / peak
    return r, g, b


@njit(cache=True, inline="always")
def power(x, e):
    """``x ** e`` for x >= 0; exact repeated squaring for whole exponents up to 1024
    (several times faster than ``pow``), ``pow`` otherwise. 0 ** 0 is 1."""
    if e == 0.0:
        return 1.0
    k = int(e)
    if k == e and k <= 1024:
        r = 1.0
        b = x
        while k > 0:
            if k & 1:
                r *= b
            b *= b
            k >>= 1
        return r
    return x ** e


@njit(cache=True, fastmath=True, inline="always")
def shade_point(px, py, pz, nx, ny, nz, materials, mid, cr, cg, cb, cm_mode,
                lights, model, vis, vi):
    """Illumination at one point; returns (primary RGB, secondary RGB) after overflow.

    p, n : position and normal in the shading frame (n used as given).
    materials, mid : the packed material table and this point's row.
    cr, cg, cb, cm_mode : per-point colour and the colour-material mode.
    lights, model : packed arrays.
    vis, vi : (k, L, 3) visibility and this point's index in it, or vi < 0 for
        no shadowing.
    """
    ar, ag, ab = materials[mid, M_AMB], materials[mid, M_AMB + 1], materials[mid, M_AMB + 2]
    dr, dg, db = materials[mid, M_DIF], materials[mid, M_DIF + 1], materials[mid, M_DIF + 2]
    sr, sg, sb = materials[mid, M_SPE], materials[mid, M_SPE + 1], materials[mid, M_SPE + 2]
    er, eg, eb = materials[mid, M_EMI], materials[mid, M_EMI + 1], materials[mid, M_EMI + 2]
    if cm_mode == CM_AMBIENT or cm_mode == CM_AMBIENT_AND_DIFFUSE:
        ar, ag, ab = cr, cg, cb
    if cm_mode == CM_DIFFUSE or cm_mode == CM_AMBIENT_AND_DIFFUSE:
        dr, dg, db = cr, cg, cb
    if cm_mode == CM_SPECULAR:
        sr, sg, sb = cr, cg, cb
    if cm_mode == CM_EMISSION:
        er, eg, eb = cr, cg, cb
    shininess = materials[mid, M_SHINE]

    if model[LOCAL_VIEWER] != 0.0:
        vx, vy, vz = model[EYE] - px, model[EYE + 1] - py, model[EYE + 2] - pz
        vl = math.sqrt(vx * vx + vy * vy + vz * vz)
        if vl > 0.0:
            vx, vy, vz = vx / vl, vy / vl, vz / vl
    else:
        vx, vy, vz = model[VIEW_DIR], model[VIEW_DIR + 1], model[VIEW_DIR + 2]

    pr = er + ar * model[G_AMB]
    pg = eg + ag * model[G_AMB + 1]
    pb = eb + ab * model[G_AMB + 2]
    qr = 0.0
    qg = 0.0
    qb = 0.0
    separate = model[SEPARATE_SPECULAR] != 0.0
    blinn = model[SPEC_MODE] == SPEC_BLINN
    for i in range(lights.shape[0]):
        f_att = 1.0
        spot = 1.0
        if lights[i, KIND] == DIRECTIONAL:
            lx, ly, lz = lights[i, POS], lights[i, POS + 1], lights[i, POS + 2]
        else:
            lx, ly, lz = lights[i, POS] - px, lights[i, POS + 1] - py, lights[i, POS + 2] - pz
            d = math.sqrt(lx * lx + ly * ly + lz * lz)
            if d > 0.0:
                lx, ly, lz = lx / d, ly / d, lz / d
            f_att = 1.0 / (lights[i, ATT] + lights[i, ATT + 1] * d + lights[i, ATT + 2] * d * d)
            if lights[i, ATT_CAP] != 0.0:
                f_att = min(f_att, 1.0)
            if lights[i, COS_CUT] != NO_CONE:
                cos_phi = -(lx * lights[i, SPOT_DIR] + ly * lights[i, SPOT_DIR + 1] + lz * lights[i, SPOT_DIR + 2])
                if cos_phi < lights[i, COS_CUT]:
                    continue          # outside the cone: the whole light is off
                spot = power(max(cos_phi, 0.0), lights[i, SPOT_EXP])
                if lights[i, COS_INNER] > lights[i, COS_CUT]:
                    t = (cos_phi - lights[i, COS_CUT]) / (lights[i, COS_INNER] - lights[i, COS_CUT])
                    t = min(max(t, 0.0), 1.0)
                    spot *= t * t * (3.0 - 2.0 * t)
        k = f_att * spot
        n_dot_l = nx * lx + ny * ly + nz * lz
        diffuse = max(n_dot_l, 0.0)
        specular = 0.0
        if n_dot_l > 0.0:
            if blinn:
                hx, hy, hz = lx + vx, ly + vy, lz + vz
                hl = math.sqrt(hx * hx + hy * hy + hz * hz)
                if hl > 0.0:
                    hx, hy, hz = hx / hl, hy / hl, hz / hl
                highlight = max(nx * hx + ny * hy + nz * hz, 0.0)
            else:
                rx = 2.0 * n_dot_l * nx - lx
                ry = 2.0 * n_dot_l * ny - ly
                rz = 2.0 * n_dot_l * nz - lz
                highlight = max(rx * vx + ry * vy + rz * vz, 0.0)
            specular = power(highlight, shininess)
        wr = 1.0
        wg = 1.0
        wb = 1.0
        if vi >= 0:
            wr, wg, wb = vis[vi, i, 0], vis[vi, i, 1], vis[vi, i, 2]
        pr += k * (lights[i, AMB] * ar + wr * lights[i, DIF] * dr * diffuse)
        pg += k * (lights[i, AMB + 1] * ag + wg * lights[i, DIF + 1] * dg * diffuse)
        pb += k * (lights[i, AMB + 2] * ab + wb * lights[i, DIF + 2] * db * diffuse)
        s = k * specular
        if separate:
            qr += s * wr * lights[i, SPE] * sr
            qg += s * wg * lights[i, SPE + 1] * sg
            qb += s * wb * lights[i, SPE + 2] * sb
        else:
            pr += s * wr * lights[i, SPE] * sr
            pg += s * wg * lights[i, SPE + 1] * sg
            pb += s * wb * lights[i, SPE + 2] * sb
    mode = int(model[OVERFLOW])
    pr, pg, pb = overflow3(pr, pg, pb, mode)
    qr, qg, qb = overflow3(qr, qg, qb, mode)
    return pr, pg, pb, qr, qg, qb


@njit(parallel=True, cache=True, fastmath=True)
def _shade_many(P, N, mat_ids, colors, cm_mode, lights, materials, model, vis, out_p, out_s):
    n = P.shape[0]
    has_colors = colors.shape[0] == n
    has_vis = vis.shape[0] == n
    for i in prange(n):
        cr = cg = cb = 0.0
        vi = -1
        if has_vis:
            vi = np.int64(i)
        if has_colors:
            cr, cg, cb = colors[i, 0], colors[i, 1], colors[i, 2]
        pr, pg, pb, qr, qg, qb = shade_point(
            P[i, 0], P[i, 1], P[i, 2], N[i, 0], N[i, 1], N[i, 2], materials, mat_ids[i],
            cr, cg, cb, cm_mode, lights, model, vis, vi)
        out_p[i, 0], out_p[i, 1], out_p[i, 2] = pr, pg, pb
        out_s[i, 0], out_s[i, 1], out_s[i, 2] = qr, qg, qb


_NO_COLORS = np.zeros((0, 3), np.float32)


def shade(P, N, mat_ids, lights, materials, model, colors=None, cm_mode=0, vis=None):
    """Numba twin of :func:`shadelab.lighting.reference.shade_reference`.

    Same parameters; returns ``primary, secondary`` as (n, 3) float32.
    """
    P = np.ascontiguousarray(P, dtype=np.float32)
    N = np.ascontiguousarray(N, dtype=np.float32)
    n = len(P)
    mat_ids = np.ascontiguousarray(np.broadcast_to(mat_ids, (n,)), dtype=np.int32)
    lights = np.ascontiguousarray(lights, dtype=np.float64).reshape(-1, LIGHT_WIDTH)
    colors = _NO_COLORS if colors is None else np.ascontiguousarray(colors[:, :3], dtype=np.float32)
    vis = (np.zeros((0, lights.shape[0], 3), np.float32) if vis is None
           else np.ascontiguousarray(vis, dtype=np.float32))
    out_p = np.empty((n, 3), np.float32)
    out_s = np.empty((n, 3), np.float32)
    _shade_many(P, N, mat_ids, colors, int(cm_mode), lights,
                np.ascontiguousarray(materials, dtype=np.float64),
                np.ascontiguousarray(model, dtype=np.float64), vis, out_p, out_s)
    return out_p, out_s


@njit(cache=True)
def atmosphere_factor(z_eye, radial, atm):
    """Scalar twin of ``reference.atmosphere_factor_reference``."""
    mode = int(atm[ATM_MODE])
    c = radial if atm[ATM_RADIAL] != 0.0 else abs(z_eye)
    if mode == ATM_LINEAR:
        f = (atm[ATM_END] - c) / (atm[ATM_END] - atm[ATM_START])
    elif mode == ATM_EXP:
        f = math.exp(-atm[ATM_DENSITY] * c)
    elif mode == ATM_EXP2:
        dc = atm[ATM_DENSITY] * c
        f = math.exp(-dc * dc)
    elif mode == ATM_DEPTH_CUE:
        t = min(max((c - atm[ATM_START]) / (atm[ATM_END] - atm[ATM_START]), 0.0), 1.0)
        f = atm[ATM_SF] + (atm[ATM_SB] - atm[ATM_SF]) * t
    else:
        f = 1.0
    return min(max(f, 0.0), 1.0)
