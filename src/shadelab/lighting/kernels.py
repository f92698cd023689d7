"""The illumination model in Numba: the same function as ``reference.py``, fast.

``shade_point`` is the scalar core that every Numba caller uses (the
rasterizer's per-pixel Phong pass, the ray tracer's hit shading); ``shade``
runs it over arrays in parallel with the signature of
``reference.shade_reference``. Layouts are in ``packing.py``.
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import kernel, threaded
from .packing import (AMB, ATM_DENSITY, ATM_DEPTH_CUE, ATM_END, ATM_EXP, ATM_EXP2,
                      ATM_LINEAR, ATM_MODE, ATM_RADIAL, ATM_SB, ATM_SF, ATM_START, ATT, ATT_CAP,
                      CM_AMBIENT, CM_AMBIENT_AND_DIFFUSE, CM_DIFFUSE, CM_EMISSION, CM_SPECULAR,
                      COS_CUT, COS_INNER, DIF, DIRECTIONAL, EYE, G_AMB, KIND, LIGHT_WIDTH,
                      LOCAL_VIEWER, M_AMB, M_DIF, M_EMI, M_SHINE, M_SPE, NO_CONE, OVERFLOW,
                      OVERFLOW_CLAMP, OVERFLOW_NORMALIZE, POS, SEPARATE_SPECULAR, SPE, SPEC_BLINN,
                      SPEC_MODE, SPOT_DIR, SPOT_EXP, VIEW_DIR)

__all__ = [
    "BLOCK",
    "F_MAX",
    "TINY",
    "atmosphere_factor",
    "overflow3",
    "power",
    "shade",
    "shade_batch",
    "shade_fast",
    "shade_point",
]


F_MAX = 3.4e38     # below float32's largest value: attenuation of all-zero coefficients


@kernel(inline=True)
def overflow3(r, g, b, mode):
    """The overflow policy on one RGB triple (see ``reference.apply_overflow``)."""
    if mode == OVERFLOW_CLAMP:
        return min(max(r, 0.0), 1.0), min(max(g, 0.0), 1.0), min(max(b, 0.0), 1.0)
    if mode == OVERFLOW_NORMALIZE:
        peak = max(r, g, b, 1.0)
        return max(r, 0.0) / peak, max(g, 0.0) / peak, max(b, 0.0) / peak
    return r, g, b


@kernel(inline=True)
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


@kernel(inline=True)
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
            # min(): all-zero coefficients (OpenGL allows them) give the largest
            # float, not inf, so that 0 * f_att stays 0
            f_att = min(1.0 / (lights[i, ATT] + lights[i, ATT + 1] * d + lights[i, ATT + 2] * d * d),
                        F_MAX)
            if lights[i, ATT_CAP] != 0.0:
                f_att = min(f_att, 1.0)
        if lights[i, COS_CUT] != NO_CONE:      # OpenGL cones w = 0 lights too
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


@threaded(fastmath=True)
def _shade_many(lo, hi, P, N, mat_ids, colors, cm_mode, lights, materials, model, vis, out_p,
                out_s):
    n = P.shape[0]
    has_colors = colors.shape[0] == n
    has_vis = vis.shape[0] == n
    for i in range(lo, hi):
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


def shade(P: np.ndarray, N: np.ndarray, mat_ids: np.ndarray, lights: np.ndarray,
          materials: np.ndarray, model: np.ndarray, colors: np.ndarray | None = None,
          cm_mode: int = 0, vis: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Numba twin of :func:`shadelab.lighting.reference.shade_reference`.

    Same parameters; returns ``primary, secondary`` as (n, 3) float32.
    """
    P = np.ascontiguousarray(P, dtype=np.float32)
    N = np.ascontiguousarray(N, dtype=np.float32)
    n = len(P)
    # writable and C-contiguous, so every caller shares one compiled signature
    mat_ids = np.require(np.broadcast_to(mat_ids, (n,)), np.int32, ["C", "W"])
    lights = np.ascontiguousarray(lights, dtype=np.float64).reshape(-1, LIGHT_WIDTH)
    colors = _NO_COLORS if colors is None else np.ascontiguousarray(colors[:, :3], dtype=np.float32)
    vis = (np.zeros((0, lights.shape[0], 3), np.float32) if vis is None
           else np.ascontiguousarray(vis, dtype=np.float32))
    out_p = np.empty((n, 3), np.float32)
    out_s = np.empty((n, 3), np.float32)
    _shade_many(n, P, N, mat_ids, colors, int(cm_mode), lights,
                np.ascontiguousarray(materials, dtype=np.float64),
                np.ascontiguousarray(model, dtype=np.float64), vis, out_p, out_s)
    return out_p, out_s


@kernel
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


# ---------------------------------------------------------------------------
# The same model vectorised across points: lights outer, points inner, in
# float32 blocks, so that the inner loops compile to SIMD instructions. The
# rasterizer's per-pixel and per-vertex passes use it; tests hold it to the
# reference like ``shade_point``.
# ---------------------------------------------------------------------------

BLOCK = 256
TINY = 1e-30       # keeps 1/sqrt finite for zero vectors without a branch
# rows of the per-block scratch array
_PX, _PY, _PZ, _NX, _NY, _NZ, _VX, _VY, _VZ, _LX, _LY, _LZ, _K, _NDL, _HL, _SP, _SH, _VIS = range(18)
_ROWS = 18


@kernel(inline=True)
def _pow_rows(S, src, dst, e, k):
    """S[dst, :k] = S[src, :k] ** e (0 ** 0 = 1), by repeated squaring for whole
    exponents (vectorisable), ``**`` otherwise."""
    ki = int(e)
    if ki == e and ki <= 1024:
        for j in range(k):
            S[dst, j] = 1.0
        while ki > 0:
            if ki & 1:
                for j in range(k):
                    S[dst, j] *= S[src, j]
            ki >>= 1
            if ki:
                for j in range(k):
                    S[src, j] *= S[src, j]
    else:
        for j in range(k):
            S[dst, j] = S[src, j] ** np.float32(e)


@threaded
def shade_batch(b_lo, b_hi, P, N, mids, colors, cm_mode, lights, materials, model, vis, out_p,
                out_s):
    """Vectorised twin of ``_shade_many``: P, N (n, 3) float32, mids (n,) int32,
    colors (n, 3) float32 or (0, 3), vis (n, L) float32 each light's visibility
    (1 lit, 0 shadowed; it scales the light's diffuse and specular terms, as
    ``shade_point``'s ``vis`` does) or (0, 0) for none; writes out_p, out_s (n, 3)
    float32 after the overflow policy. Called as ``shade_batch(n_blocks, P, ...)``:
    blocks of ``BLOCK`` points, ``b_lo <= blk < b_hi``, on threads."""
    for blk in range(b_lo, b_hi):
        _shade_block(blk * BLOCK, P, N, mids, colors, cm_mode, lights, materials, model, vis,
                     out_p, out_s)


@kernel(fastmath=True)
def _shade_block(j0, P, N, mids, colors, cm_mode, lights, materials, model, vis, out_p, out_s):
    """One block of ``shade_batch``. Loops are branch-free and work on one
    scratch array so that they compile to SIMD instructions."""
    n = P.shape[0]
    has_colors = colors.shape[0] == n
    has_vis = vis.shape[0] == n and n > 0
    local = model[LOCAL_VIEWER] != 0.0
    separate = model[SEPARATE_SPECULAR] != 0.0
    blinn = model[SPEC_MODE] == SPEC_BLINN
    mode = int(model[OVERFLOW])
    f32 = np.float32
    zero = f32(0.0)
    one = f32(1.0)
    k = min(n, j0 + BLOCK) - j0
    S = np.empty((_ROWS, BLOCK), f32)
    mat = np.empty((12, BLOCK), f32)        # amb, dif, spe, emi RGB per point
    acc = np.zeros((6, BLOCK), f32)          # primary RGB, secondary RGB
    uniform = True
    m0 = mids[j0]
    for j in range(k):
        i = j0 + j
        S[_PX, j], S[_PY, j], S[_PZ, j] = P[i, 0], P[i, 1], P[i, 2]
        S[_NX, j], S[_NY, j], S[_NZ, j] = N[i, 0], N[i, 1], N[i, 2]
        mid = mids[i]
        uniform = uniform and mid == m0
        for c in range(12):
            mat[c, j] = materials[mid, c]
        S[_SH, j] = materials[mid, M_SHINE]
        if has_colors:
            if cm_mode == CM_AMBIENT or cm_mode == CM_AMBIENT_AND_DIFFUSE:
                mat[0, j], mat[1, j], mat[2, j] = colors[i, 0], colors[i, 1], colors[i, 2]
            if cm_mode == CM_DIFFUSE or cm_mode == CM_AMBIENT_AND_DIFFUSE:
                mat[3, j], mat[4, j], mat[5, j] = colors[i, 0], colors[i, 1], colors[i, 2]
            if cm_mode == CM_SPECULAR:
                mat[6, j], mat[7, j], mat[8, j] = colors[i, 0], colors[i, 1], colors[i, 2]
            if cm_mode == CM_EMISSION:
                mat[9, j], mat[10, j], mat[11, j] = colors[i, 0], colors[i, 1], colors[i, 2]
    if local:
        ex, ey, ez = f32(model[EYE]), f32(model[EYE + 1]), f32(model[EYE + 2])
        for j in range(k):
            ax, ay, az = ex - S[_PX, j], ey - S[_PY, j], ez - S[_PZ, j]
            inv = one / np.sqrt(max(ax * ax + ay * ay + az * az, f32(TINY)))
            S[_VX, j], S[_VY, j], S[_VZ, j] = ax * inv, ay * inv, az * inv
    else:
        wx, wy, wz = f32(model[VIEW_DIR]), f32(model[VIEW_DIR + 1]), f32(model[VIEW_DIR + 2])
        for j in range(k):
            S[_VX, j], S[_VY, j], S[_VZ, j] = wx, wy, wz
    for c in range(3):
        g = f32(model[G_AMB + c])
        for j in range(k):
            acc[c, j] = mat[9 + c, j] + mat[c, j] * g
    for i in range(lights.shape[0]):
        # one multiply in every case, so that a visibility of 1 gives the unshadowed bytes
        if has_vis:
            for j in range(k):
                S[_VIS, j] = vis[j0 + j, i]
        else:
            for j in range(k):
                S[_VIS, j] = one
        if lights[i, KIND] == DIRECTIONAL:
            Lx, Ly, Lz = f32(lights[i, POS]), f32(lights[i, POS + 1]), f32(lights[i, POS + 2])
            for j in range(k):
                S[_LX, j], S[_LY, j], S[_LZ, j] = Lx, Ly, Lz
                S[_K, j] = one
        else:
            Lx, Ly, Lz = f32(lights[i, POS]), f32(lights[i, POS + 1]), f32(lights[i, POS + 2])
            c1, c2, c3 = f32(lights[i, ATT]), f32(lights[i, ATT + 1]), f32(lights[i, ATT + 2])
            cap = f32(1.0) if lights[i, ATT_CAP] != 0.0 else f32(F_MAX)
            for j in range(k):
                ax, ay, az = Lx - S[_PX, j], Ly - S[_PY, j], Lz - S[_PZ, j]
                d2 = ax * ax + ay * ay + az * az
                inv = one / np.sqrt(max(d2, f32(TINY)))
                d = d2 * inv
                S[_LX, j], S[_LY, j], S[_LZ, j] = ax * inv, ay * inv, az * inv
                S[_K, j] = min(one / (c1 + c2 * d + c3 * d2), cap)
        if lights[i, COS_CUT] != NO_CONE:
            sx, sy, sz = f32(lights[i, SPOT_DIR]), f32(lights[i, SPOT_DIR + 1]), f32(lights[i, SPOT_DIR + 2])
            cut, inner = f32(lights[i, COS_CUT]), f32(lights[i, COS_INNER])
            for j in range(k):
                S[_HL, j] = max(-(S[_LX, j] * sx + S[_LY, j] * sy + S[_LZ, j] * sz), zero)
            _pow_rows(S, _HL, _SP, lights[i, SPOT_EXP], k)
            width = inner - cut if inner > cut else one
            smooth = inner > cut
            for j in range(k):
                cos_phi = -(S[_LX, j] * sx + S[_LY, j] * sy + S[_LZ, j] * sz)
                s = S[_SP, j] if cos_phi >= cut else zero
                if smooth:
                    t = min(max((cos_phi - cut) / width, zero), one)
                    s *= t * t * (f32(3.0) - f32(2.0) * t)
                S[_K, j] *= s
        for j in range(k):
            S[_NDL, j] = S[_NX, j] * S[_LX, j] + S[_NY, j] * S[_LY, j] + S[_NZ, j] * S[_LZ, j]
        if blinn:
            for j in range(k):
                hx, hy, hz = S[_LX, j] + S[_VX, j], S[_LY, j] + S[_VY, j], S[_LZ, j] + S[_VZ, j]
                inv = one / np.sqrt(max(hx * hx + hy * hy + hz * hz, f32(TINY)))
                S[_HL, j] = max((S[_NX, j] * hx + S[_NY, j] * hy + S[_NZ, j] * hz) * inv, zero)
        else:
            for j in range(k):
                d2 = f32(2.0) * S[_NDL, j]
                rx = d2 * S[_NX, j] - S[_LX, j]
                ry = d2 * S[_NY, j] - S[_LY, j]
                rz = d2 * S[_NZ, j] - S[_LZ, j]
                S[_HL, j] = max(rx * S[_VX, j] + ry * S[_VY, j] + rz * S[_VZ, j], zero)
        if uniform:
            _pow_rows(S, _HL, _SP, S[_SH, 0], k)
        else:
            for j in range(k):
                S[_SP, j] = power(S[_HL, j], S[_SH, j])
        for c in range(3):
            la = f32(lights[i, AMB + c])
            ld = f32(lights[i, DIF + c])
            ls = f32(lights[i, SPE + c])
            so = 3 + c if separate else c
            for j in range(k):
                ndl = S[_NDL, j]
                acc[c, j] += S[_K, j] * (la * mat[c, j]
                                         + ld * mat[3 + c, j] * max(ndl, zero) * S[_VIS, j])
            for j in range(k):
                sp = S[_SP, j] if S[_NDL, j] > zero else zero
                acc[so, j] += S[_K, j] * ls * mat[6 + c, j] * sp * S[_VIS, j]
    for j in range(k):
        i = j0 + j
        r, g, b = overflow3(acc[0, j], acc[1, j], acc[2, j], mode)
        out_p[i, 0], out_p[i, 1], out_p[i, 2] = r, g, b
        r, g, b = overflow3(acc[3, j], acc[4, j], acc[5, j], mode)
        out_s[i, 0], out_s[i, 1], out_s[i, 2] = r, g, b


_NO_VIS = np.zeros((0, 0), np.float32)


def shade_fast(P: np.ndarray, N: np.ndarray, mat_ids: np.ndarray, lights: np.ndarray,
               materials: np.ndarray, model: np.ndarray, colors: np.ndarray | None = None,
               cm_mode: int = 0, vis: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Like :func:`shade` through the vectorised ``shade_batch``; ``vis`` is None
    or (n, L) per-light visibility in [0, 1] (one value for the three channels,
    as a shadow map gives it), which scales each light's diffuse and specular
    terms (its ambient term stays)."""
    P = np.ascontiguousarray(P, dtype=np.float32)
    N = np.ascontiguousarray(N, dtype=np.float32)
    n = len(P)
    # writable and C-contiguous, so every caller shares one compiled signature
    mat_ids = np.require(np.broadcast_to(mat_ids, (n,)), np.int32, ["C", "W"])
    colors = _NO_COLORS if colors is None else np.ascontiguousarray(colors[:, :3], dtype=np.float32)
    lights = np.ascontiguousarray(lights, dtype=np.float64).reshape(-1, LIGHT_WIDTH)
    if vis is None:
        vis = _NO_VIS
    else:
        vis = np.require(vis, np.float32, ["C", "W"])
        if vis.shape != (n, lights.shape[0]):
            raise ValueError(f"vis: expected shape {(n, lights.shape[0])} (points, lights), "
                             f"got {vis.shape}")
    out_p = np.empty((n, 3), np.float32)
    out_s = np.empty((n, 3), np.float32)
    if n:
        shade_batch((n + BLOCK - 1) // BLOCK, P, N, mat_ids, colors, int(cm_mode), lights,
                    np.ascontiguousarray(materials, dtype=np.float64),
                    np.ascontiguousarray(model, dtype=np.float64), vis, out_p, out_s)
    return out_p, out_s
