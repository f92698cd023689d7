"""The Whitted integrator in Numba: camera rays, intersection, feelers, recursion.

Per pixel sample the recursion of Whitted (1980) runs as an explicit stack of
rays with weights::

    I = w_local * I_local + k_r * I(reflected ray) + k_t * I(transmitted ray)

``I_local`` is ``shadelab.lighting.kernels.shade_point`` at the hit, in world
space, with the viewer at the ray's origin (``LOCAL_VIEWER`` = 1, ``EYE`` set
per hit) and a visibility per light row found by a shadow ray. Array layouts
are in ``compile.py`` (shapes, materials, area lights) and
``shadelab.lighting.packing`` (lights, materials, model).
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import borrowed, inlined_copy, keep_alive, kernel, threaded
from ..lighting.kernels import atmosphere_factor, overflow3, shade_point
from ..lighting.packing import (
    ATM_COLOR,
    ATM_MODE,
    CM_AMBIENT_AND_DIFFUSE,
    CM_DIFFUSE,
    DIRECTIONAL,
    EYE,
    KIND,
    LOCAL_VIEWER,
    M_DIF,
    M_EMI,
    M_SHINE,
    M_SPE,
    MATERIAL_WIDTH,
    OVERFLOW,
    POS,
)
from ..texture.image import TP
from ..texture.kernels import sample as _sample
from ..texture.surface import LUMA
from .bvh import STACK, any_hit_marked, closest_hit
from .compile import (
    A_C,
    A_DISC,
    A_EMIT,
    A_GU,
    A_GV,
    A_R,
    A_RECT,
    A_ROW,
    A_TYPE,
    A_U,
    A_V,
    CUT_OUT,
    FRESNEL_DIELECTRIC,
    FRESNEL_SCHLICK,
    P_C,
    P_CHECKER,
    P_CU,
    P_CV,
    P_LIGHT,
    P_MAT,
    P_MAT_BACK,
    P_MAT_ODD,
    P_MAT_ODD_BACK,
    P_N,
    P_R,
    P_SHADOW,
    P_TYPE,
    P_U,
    P_V,
    R_ANY,
    R_BEND,
    R_BUMP,
    R_BUMP_KIND,
    R_BUMP_SCALE,
    R_CM,
    R_D_ALPHA,
    R_MAP_D,
    R_MAP_KS,
    R_SURFACE,
    R_CONST,
    R_FRESNEL,
    R_IOR,
    R_LOCAL,
    R_REFL,
    R_TEX,
    R_TRANS,
    T_DISC,
    T_PLANE,
    T_RECT,
    T_SPHERE,
)
from .optics import fresnel_dielectric, reflect, refract, schlick

__all__ = [
    "CAM_WIDTH",
    "C_ASPECT",
    "C_EYE",
    "C_F",
    "C_FAR",
    "C_HALF_H",
    "C_NEAR",
    "C_ORTHO",
    "C_S",
    "C_TAN",
    "C_U",
    "MAX_STACK",
    "OPT_WIDTH",
    "O_CUT_OUTS",
    "O_AA",
    "O_BG",
    "O_EPS",
    "O_JITTER",
    "O_LIGHT_JITTER",
    "O_MAX_DEPTH",
    "O_SEED",
    "O_SHADOWS",
    "O_SPREAD",
    "O_SPREAD_ORTHO",
    "O_THRESHOLD",
    "TILE",
    "bump_normal",
    "camera_ray",
    "footprint_lod",
    "hit_uv",
    "place_area_samples",
    "prim_hit",
    "render_tiles",
    "scatter",
    "scene_hit",
    "trace_sample",
    "trace_tile",
    "transmittance",
]

# The illumination model itself, compiled into the tracing kernel (Numba
# inlines it there, so the per-hit call passes no arrays): the same function,
# shadelab.lighting.kernels.shade_point, not a copy of its maths.
_shade = inlined_copy(shade_point)

# camera array
(C_EYE, C_S, C_U, C_F, C_TAN, C_ASPECT, C_ORTHO, C_HALF_H, C_NEAR, C_FAR) = (
    0, 3, 6, 9, 12, 13, 14, 15, 16, 17)
CAM_WIDTH = 18
# options array
(O_MAX_DEPTH, O_THRESHOLD, O_SHADOWS, O_AA, O_JITTER, O_SEED, O_EPS, O_BG, O_LIGHT_JITTER,
 O_SPREAD, O_SPREAD_ORTHO, O_CUT_OUTS) = (0, 1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 13)
OPT_WIDTH = 14
_LUMA_R, _LUMA_G, _LUMA_B = LUMA
_TP_BASE = TP["BASE"]
MAX_STACK = 64
MAX_CUTS = 1024          # cut-out triangles one shadow feeler may cross (more: opaque)
TILE = 16


# ----------------------------------------------------------------------------- random numbers
@kernel(inline=True)
def _mix(z):
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@kernel(inline=True)
def _rand(state):
    """splitmix64: a uniform float in [0, 1) from a one-element uint64 state."""
    z = state[0] + np.uint64(0x9E3779B97F4A7C15)
    state[0] = z
    return float(_mix(z) >> np.uint64(11)) * (1.0 / 9007199254740992.0)


@kernel(inline=True)
def _seed(state, seed, index):
    state[0] = _mix(np.uint64(seed) * np.uint64(0x9E3779B97F4A7C15) + np.uint64(index))


# ----------------------------------------------------------------------------- analytic shapes
@kernel(inline=True)
def _plane_t(prims, k, ox, oy, oz, dx, dy, dz):
    nx, ny, nz = prims[k, P_N], prims[k, P_N + 1], prims[k, P_N + 2]
    den = dx * nx + dy * ny + dz * nz
    if den == 0.0:
        return np.inf, 0.0, 0.0, 0.0
    t = ((prims[k, P_C] - ox) * nx + (prims[k, P_C + 1] - oy) * ny
         + (prims[k, P_C + 2] - oz) * nz) / den
    return (t, ox + t * dx - prims[k, P_C], oy + t * dy - prims[k, P_C + 1],
            oz + t * dz - prims[k, P_C + 2])


@kernel(inline=True)
def prim_hit(prims, k, ox, oy, oz, dx, dy, dz, tmin, tmax, second):
    """Distance to analytic shape ``k`` within (tmin, tmax), inf for a miss.
    ``second``: for a sphere, the far root instead of the first valid one."""
    typ = prims[k, P_TYPE]
    if typ == T_SPHERE:
        cx, cy, cz = ox - prims[k, P_C], oy - prims[k, P_C + 1], oz - prims[k, P_C + 2]
        r = prims[k, P_R]
        b = cx * dx + cy * dy + cz * dz
        c = cx * cx + cy * cy + cz * cz - r * r
        disc = b * b - c
        if disc < 0.0:
            return np.inf
        sq = math.sqrt(disc)
        t0 = -b - sq
        if not second and t0 > tmin and t0 < tmax:
            return t0
        t1 = -b + sq
        if t1 > tmin and t1 < tmax and (not second or t0 > tmin):
            return t1
        return np.inf
    t, hx, hy, hz = _plane_t(prims, k, ox, oy, oz, dx, dy, dz)
    if not (t > tmin and t < tmax):
        return np.inf
    if typ == T_RECT:
        ux, uy, uz = prims[k, P_U], prims[k, P_U + 1], prims[k, P_U + 2]
        vx, vy, vz = prims[k, P_V], prims[k, P_V + 1], prims[k, P_V + 2]
        a = (hx * ux + hy * uy + hz * uz) / (ux * ux + uy * uy + uz * uz)
        b = (hx * vx + hy * vy + hz * vz) / (vx * vx + vy * vy + vz * vz)
        if abs(a) > 1.0 or abs(b) > 1.0:
            return np.inf
    elif typ == T_DISC:
        r = prims[k, P_R]
        if hx * hx + hy * hy + hz * hz > r * r:
            return np.inf
    return t


@kernel(inline=True)
def _prim_material(prims, k, px, py, pz, front):
    """Material row at a point of shape ``k`` (checker parity), front or back."""
    if prims[k, P_CHECKER] != 0.0:
        hx, hy, hz = px - prims[k, P_C], py - prims[k, P_C + 1], pz - prims[k, P_C + 2]
        i = math.floor(hx * prims[k, P_CU] + hy * prims[k, P_CU + 1] + hz * prims[k, P_CU + 2])
        j = math.floor(hx * prims[k, P_CV] + hy * prims[k, P_CV + 1] + hz * prims[k, P_CV + 2])
        if (int(i) + int(j)) & 1:
            return int(prims[k, P_MAT_ODD] if front else prims[k, P_MAT_ODD_BACK])
    return int(prims[k, P_MAT] if front else prims[k, P_MAT_BACK])


@kernel(inline="llvm")
def scene_hit(prims, nodes, ints, tris, ox, oy, oz, dx, dy, dz, tmin, tmax, stack, tstack):
    """Nearest hit: ``(t, kind, index, u, v)``, kind 0 none, 1 analytic shape, 2 triangle."""
    best = tmax
    kind = 0
    idx = -1
    for k in range(prims.shape[0]):
        t = prim_hit(prims, k, ox, oy, oz, dx, dy, dz, tmin, best, False)
        if t < best:
            best, kind, idx = t, 1, k
    t, tk, u, v = closest_hit(nodes, ints, tris, ox, oy, oz, dx, dy, dz, tmin, best, stack, tstack)
    if tk >= 0:
        return t, 2, tk, u, v
    return best, kind, idx, 0.0, 0.0


@kernel(inline="llvm")
def opacity(alpha_channel, r, g, b, a):
    """A ``map_d`` texel's opacity in [0, 1]: its alpha, or its luminance when the map
    has no alpha channel (``texture.surface.map_alpha``)."""
    v = a if alpha_channel != 0.0 else _LUMA_R * r + _LUMA_G * g + _LUMA_B * b
    return min(max(v, 0.0), 1.0)


@kernel(inline=True)
def cut_out_opacity(k, bu, bv, corners, tri_mat, rtm, tex_texels, tex_levels, tex_params):
    """Opacity of triangle k (a ``map_d`` material's, front side) at barycentrics
    (bu, bv), its map read at the base level (a shadow feeler has no footprint)."""
    mid = tri_mat[k, 0]
    w0 = 1.0 - bu - bv
    s = w0 * corners[k, 18] + bu * corners[k, 20] + bv * corners[k, 22]
    t = w0 * corners[k, 19] + bu * corners[k, 21] + bv * corners[k, 23]
    mk = int(rtm[mid, R_MAP_D])
    c0, c1, c2, c3 = _sample(tex_texels, tex_levels, tex_params[mk], np.float64(s),
                             np.float64(t), -np.inf)
    return opacity(rtm[mid, R_D_ALPHA], c0, c1, c2, c3)


@kernel(inline="llvm")
def transmittance(prims, nodes, ints, tris, tri_trans, rtm, ox, oy, oz, dx, dy, dz, tmax, stack,
                  marks, corners, tri_mat, tex, cut_outs):
    """What reaches along a shadow feeler from o to distance tmax: the product
    of the transmission of every surface crossed (0 for an opaque one). With
    ``cut_outs`` (some material has a ``map_d``), a crossed cut-out triangle
    (``tri_trans`` CUT_OUT, listed in ``marks`` by ``bvh.any_hit_marked``) or
    analytic shape lets ``1 - opacity x (1 - its material's transmission)`` through
    at the point crossed."""
    ar = 1.0
    ag = 1.0
    ab = 1.0
    for k in range(prims.shape[0]):
        if prims[k, P_SHADOW] == 0.0:
            continue
        for which in range(2):
            t = prim_hit(prims, k, ox, oy, oz, dx, dy, dz, 0.0, tmax, which == 1)
            if t == np.inf:
                if prims[k, P_TYPE] != T_SPHERE:
                    break
                continue
            hx, hy, hz = ox + t * dx, oy + t * dy, oz + t * dz
            m = _prim_material(prims, k, hx, hy, hz, True)
            mk = int(rtm[m, R_MAP_D])
            if cut_outs and mk >= 0:
                # a map_d cut-out, as on triangles: its opacity where the feeler crosses
                su, sv, _a, _b, _c, _d, _e, _f = hit_uv(1, k, prims, corners, hx, hy, hz, 0.0,
                                                        0.0)
                c0, c1, c2, c3 = _sample(tex[0], tex[1], tex[2][mk], su, sv, -np.inf)
                a = opacity(rtm[m, R_D_ALPHA], c0, c1, c2, c3)
                ar *= 1.0 - a * (1.0 - rtm[m, R_TRANS])
                ag *= 1.0 - a * (1.0 - rtm[m, R_TRANS + 1])
                ab *= 1.0 - a * (1.0 - rtm[m, R_TRANS + 2])
            else:
                ar *= rtm[m, R_TRANS]
                ag *= rtm[m, R_TRANS + 1]
                ab *= rtm[m, R_TRANS + 2]
            if ar == 0.0 and ag == 0.0 and ab == 0.0:
                return 0.0, 0.0, 0.0
            if prims[k, P_TYPE] != T_SPHERE:
                break
    tr, tg, tb, n = any_hit_marked(nodes, ints, tris, tri_trans, ox, oy, oz, dx, dy, dz, 0.0,
                                   tmax, stack, CUT_OUT if cut_outs else np.nan, marks)
    ar, ag, ab = ar * tr, ag * tg, ab * tb
    if ar == 0.0 and ag == 0.0 and ab == 0.0:
        return 0.0, 0.0, 0.0
    tex_texels, tex_levels, tex_params = tex
    for j in range(n):
        k = int(marks[j, 0])
        a = cut_out_opacity(k, marks[j, 1], marks[j, 2], corners, tri_mat, rtm, tex_texels,
                            tex_levels, tex_params)
        m = tri_mat[k, 0]
        ar *= 1.0 - a * (1.0 - rtm[m, R_TRANS])
        ag *= 1.0 - a * (1.0 - rtm[m, R_TRANS + 1])
        ab *= 1.0 - a * (1.0 - rtm[m, R_TRANS + 2])
    return ar, ag, ab


# ----------------------------------------------------------------------------- area lights
@kernel(inline=True)
def _concentric(a, b):
    """Shirley-Chiu: the square [-1, 1]^2 onto the unit disc, area preserving."""
    if a == 0.0 and b == 0.0:
        return 0.0, 0.0
    if abs(a) > abs(b):
        r = a
        phi = (math.pi / 4) * (b / a)
    else:
        r = b
        phi = (math.pi / 2) - (math.pi / 4) * (a / b)
    return r * math.cos(phi), r * math.sin(phi)


@kernel
def place_area_samples(area, lights, px, py, pz, state, jitter):
    """Move each area light's sample rows in ``lights`` to stratified points
    on the light (jittered within their cells when ``jitter``)."""
    for a in range(area.shape[0]):
        gu = int(area[a, A_GU])
        gv = int(area[a, A_GV])
        row = int(area[a, A_ROW])
        typ = area[a, A_TYPE]
        cx, cy, cz = area[a, A_C], area[a, A_C + 1], area[a, A_C + 2]
        ux, uy, uz = area[a, A_U], area[a, A_U + 1], area[a, A_U + 2]
        vx, vy, vz = area[a, A_V], area[a, A_V + 1], area[a, A_V + 2]
        r = area[a, A_R]
        if typ != A_RECT and typ != A_DISC:
            # a sphere: the disc of its radius facing the point
            wx, wy, wz = px - cx, py - cy, pz - cz
            wl = math.sqrt(wx * wx + wy * wy + wz * wz)
            if wl > 0.0:
                wx, wy, wz = wx / wl, wy / wl, wz / wl
            else:
                wx, wy, wz = 0.0, 0.0, 1.0
            if abs(wx) < 0.9:
                ux, uy, uz = 0.0, -wz, wy          # x cross w
            else:
                ux, uy, uz = wz, 0.0, -wx          # y cross w
            ul = math.sqrt(ux * ux + uy * uy + uz * uz)
            ux, uy, uz = ux / ul, uy / ul, uz / ul
            vx, vy, vz = wy * uz - wz * uy, wz * ux - wx * uz, wx * uy - wy * ux
        for s in range(gu * gv):
            i = s % gu
            j = s // gu
            if jitter:
                xi, eta = _rand(state), _rand(state)
            else:
                xi, eta = 0.5, 0.5
            a1 = 2.0 * (i + xi) / gu - 1.0
            b1 = 2.0 * (j + eta) / gv - 1.0
            if typ != A_RECT:
                a1, b1 = _concentric(a1, b1)
                a1 *= r
                b1 *= r
            lights[row + s, POS] = cx + a1 * ux + b1 * vx
            lights[row + s, POS + 1] = cy + a1 * uy + b1 * vy
            lights[row + s, POS + 2] = cz + a1 * uz + b1 * vz


# ----------------------------------------------------------------------------- textures
@kernel(inline=True)
def hit_uv(kind, idx, prims, corners, px, py, pz, bu, bv):
    """Texture coordinates (s, t) at a hit and the tangents ``dP/ds``, ``dP/dt``
    (world space): barycentric on a triangle (``corners`` [18:30]), analytic on a
    sphere (longitude, latitude), a rectangle and an infinite plane (their axes)."""
    if kind == 2:
        w0 = 1.0 - bu - bv
        s = w0 * corners[idx, 18] + bu * corners[idx, 20] + bv * corners[idx, 22]
        t = w0 * corners[idx, 19] + bu * corners[idx, 21] + bv * corners[idx, 23]
        return (np.float64(s), np.float64(t), np.float64(corners[idx, 24]),
                np.float64(corners[idx, 25]), np.float64(corners[idx, 26]),
                np.float64(corners[idx, 27]), np.float64(corners[idx, 28]),
                np.float64(corners[idx, 29]))
    typ = prims[idx, P_TYPE]
    hx, hy, hz = px - prims[idx, P_C], py - prims[idx, P_C + 1], pz - prims[idx, P_C + 2]
    if typ == T_SPHERE:
        r = prims[idx, P_R]
        gx, gy, gz = hx / r, hy / r, hz / r
        gy = min(max(gy, -1.0), 1.0)
        st = math.sqrt(max(1.0 - gy * gy, 0.0))
        s = math.atan2(-gz, gx) / (2.0 * math.pi)
        if s < 0.0:
            s += 1.0
        t = 1.0 - math.acos(gy) / math.pi
        c = 2.0 * math.pi * r
        if st > 0.0:
            q = -math.pi * r
            return s, t, c * gz, 0.0, -c * gx, q * gy * gx / st, -q * st, q * gy * gz / st
        return s, t, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    ux, uy, uz = prims[idx, P_U], prims[idx, P_U + 1], prims[idx, P_U + 2]
    vx, vy, vz = prims[idx, P_V], prims[idx, P_V + 1], prims[idx, P_V + 2]
    a = hx * ux + hy * uy + hz * uz
    b = hx * vx + hy * vy + hz * vz
    if typ == T_PLANE:
        return a, -b, ux, uy, uz, -vx, -vy, -vz
    if typ == T_RECT:
        a /= ux * ux + uy * uy + uz * uz
        b /= vx * vx + vy * vy + vz * vz
        return (0.5 * a + 0.5, 0.5 - 0.5 * b, 2.0 * ux, 2.0 * uy, 2.0 * uz, -2.0 * vx,
                -2.0 * vy, -2.0 * vz)
    return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0


@kernel(inline=True)
def footprint_lod(levels, params, k, width, cosv, psl, ptl):
    """Level of detail of map ``k`` for a ray footprint ``width`` (world units, across
    the ray) on a surface at ``cosv`` = |cos| to the ray with tangent lengths
    ``psl = |dP/ds|``, ``ptl = |dP/dt|``: log2 of the texels the footprint covers,
    stretched by 1 / cos along the surface."""
    b = int(params[k, _TP_BASE])
    rho = 0.0
    if psl > 0.0:
        rho = levels[b, 1] / psl
    if ptl > 0.0:
        rho = max(rho, levels[b, 2] / ptl)
    rho *= width / max(cosv, 1e-3)
    return math.log2(rho) if rho > 0.0 else -math.inf


@kernel(inline=True)
def bump_normal(texels, levels, params, k, kind, scale, s, t, lam, nx, ny, nz, psx, psy, psz,
                ptx, pty, ptz):
    """The shading normal bumped by map ``k``: kind 1 Blinn's height map (central
    differences a texel apart, height = scale x red), kind 2 a tangent-space normal
    map; see ``shadelab.texture.bump`` (the same formulas in NumPy)."""
    b = int(params[k, _TP_BASE])
    p = params[k]
    w, h = levels[b, 1], levels[b, 2]
    # one call site of the (LLVM-inlined) sampler in a loop over the taps: five
    # call sites made this function 47 s of compile CPU, and trace_tile with it
    hs = ht = 0.0
    r = g = bb = 0.0
    for j in range(4 if kind == 1 else 1):
        ss, tt = s, t
        if kind == 1:                   # +s, -s, +t, -t, a texel apart
            if j == 0:
                ss = s + 1.0 / w
            elif j == 1:
                ss = s - 1.0 / w
            elif j == 2:
                tt = t + 1.0 / h
            else:
                tt = t - 1.0 / h
        c = _sample(texels, levels, p, ss, tt, lam)
        if kind != 1:
            r, g, bb = c[0], c[1], c[2]
        elif j == 0:
            hs = c[0]
        elif j == 1:
            hs = hs - c[0]
        elif j == 2:
            ht = c[0]
        else:
            ht = ht - c[0]
    if kind == 1:
        hs = scale * hs * (0.5 * w)
        ht = scale * ht * (0.5 * h)
        # D = hs (n x Pt) + ht (Ps x n), over |Ps x Pt|
        ax, ay, az = psy * ptz - psz * pty, psz * ptx - psx * ptz, psx * pty - psy * ptx
        area = math.sqrt(ax * ax + ay * ay + az * az)
        Dx = hs * (ny * ptz - nz * pty) + ht * (psy * nz - psz * ny)
        Dy = hs * (nz * ptx - nx * ptz) + ht * (psz * nx - psx * nz)
        Dz = hs * (nx * pty - ny * ptx) + ht * (psx * ny - psy * nx)
        if area == 0.0 or (Dx == 0.0 and Dy == 0.0 and Dz == 0.0):
            return nx, ny, nz
        mx, my, mz = nx + Dx / area, ny + Dy / area, nz + Dz / area
    else:
        r, g, bb = 2.0 * r - 1.0, 2.0 * g - 1.0, 2.0 * bb - 1.0
        d = nx * psx + ny * psy + nz * psz
        Tx, Ty, Tz = psx - d * nx, psy - d * ny, psz - d * nz
        tl = math.sqrt(Tx * Tx + Ty * Ty + Tz * Tz)
        if tl == 0.0:
            return nx, ny, nz
        Tx, Ty, Tz = Tx / tl, Ty / tl, Tz / tl
        hand = 1.0
        if ((psy * ptz - psz * pty) * nx + (psz * ptx - psx * ptz) * ny
                + (psx * pty - psy * ptx) * nz) < 0.0:
            hand = -1.0
        Bx, By, Bz = hand * (ny * Tz - nz * Ty), hand * (nz * Tx - nx * Tz), hand * (nx * Ty - ny * Tx)
        mx, my, mz = r * Tx + g * Bx + bb * nx, r * Ty + g * By + bb * ny, r * Tz + g * Bz + bb * nz
    ml = math.sqrt(mx * mx + my * my + mz * mz)
    if ml == 0.0:
        return nx, ny, nz
    return mx / ml, my / ml, mz / ml


# ----------------------------------------------------------------------------- one sample
@kernel
def scatter(rtm, mid, front, dx, dy, dz, nx, ny, nz):
    """Weights and direction of the secondary rays at a hit.

    ``d`` the unit incoming direction, ``n`` the unit shading normal turned
    towards the ray, ``front`` whether the ray arrives from the outside (the
    normal's side). Returns ``(has_t, kr_r, kr_g, kr_b, kt_r, kt_g, kt_b, tx,
    ty, tz)``: the mirror ray's weight, the transmitted ray's weight and unit
    direction (``has_t`` False when there is none). Snell's law with
    ``eta = 1 / ior`` going in and ``ior`` coming out (the outside is air);
    under total internal reflection the transmitted weight joins the
    reflected one; with Fresnel the dielectric reflectance moves a share
    ``F`` of the transmitted weight to the mirror ray, and Schlick's
    approximation raises an opaque mirror's weight towards grazing."""
    kr_r, kr_g, kr_b = rtm[mid, R_REFL], rtm[mid, R_REFL + 1], rtm[mid, R_REFL + 2]
    kt_r, kt_g, kt_b = rtm[mid, R_TRANS], rtm[mid, R_TRANS + 1], rtm[mid, R_TRANS + 2]
    has_t = kt_r > 0.0 or kt_g > 0.0 or kt_b > 0.0
    cos1 = -(dx * nx + dy * ny + dz * nz)
    fres = int(rtm[mid, R_FRESNEL])
    tx = ty = tz = 0.0
    if has_t:
        if rtm[mid, R_BEND] != 0.0:
            eta = 1.0 / rtm[mid, R_IOR] if front else rtm[mid, R_IOR]
            ok, tx, ty, tz = refract(dx, dy, dz, nx, ny, nz, eta)
            if not ok:
                kr_r, kr_g, kr_b = kr_r + kt_r, kr_g + kt_g, kr_b + kt_b
                kt_r = kt_g = kt_b = 0.0
                has_t = False
            elif fres == FRESNEL_DIELECTRIC:
                F = fresnel_dielectric(cos1, eta)
                kr_r, kr_g, kr_b = kr_r + F * kt_r, kr_g + F * kt_g, kr_b + F * kt_b
                kt_r, kt_g, kt_b = (1.0 - F) * kt_r, (1.0 - F) * kt_g, (1.0 - F) * kt_b
            tl = math.sqrt(tx * tx + ty * ty + tz * tz)
            if tl > 0.0:
                tx, ty, tz = tx / tl, ty / tl, tz / tl
        else:
            tx, ty, tz = dx, dy, dz
    if fres == FRESNEL_SCHLICK:
        kr_r, kr_g, kr_b = schlick(cos1, kr_r), schlick(cos1, kr_g), schlick(cos1, kr_b)
    return has_t, kr_r, kr_g, kr_b, kt_r, kt_g, kt_b, tx, ty, tz


@kernel(inline="llvm")
def trace_sample(ox, oy, oz, dx, dy, dz, tmin0, tmax0, geo, shading, scratch, tex):
    """Colour of one camera ray, and its eye-plane depth (inf for a miss).

    ``geo`` = (prims, nodes, ints, tris, corners, tri_mat, tri_trans), ``corners``
    (T, 18) the triangles' corner normals [0:9] and corner colours [9:18];
    ``shading`` = (cam, materials, rtm, lights, area, model, atm, opt), where
    ``lights`` and ``model`` are this thread's copies (sample positions and the
    eye are written into them); ``scratch`` = (state, st_o, st_d, st_w,
    st_depth, stack, tstack, vis, counts): ``counts`` [0] counts ray queries,
    [1] shadow feelers; ``tex`` = (texels, levels, params) the materials' maps
    (``texture.image.pack_many``), sampled at the hit's texture coordinates with
    the level of detail of the ray's footprint (``opt[O_SPREAD]`` radians per
    sample, or world units for an orthographic camera's primary rays).
    (Grouped in tuples to stay under Python's 30-argument call form, which
    Numba cannot inline.)"""
    prims, nodes, ints, tris, corners, tri_mat, tri_trans = geo
    cam, materials, rtm, lights, area, model, atm, opt = shading
    tex_texels, tex_levels, tex_params = tex
    spread = opt[O_SPREAD]
    ortho = opt[O_SPREAD_ORTHO] != 0.0
    state, st_o, st_d, st_w, st_depth, stack, tstack, vis, counts, mrow, marks = scratch
    cut_outs = opt[O_CUT_OUTS] != 0.0
    max_depth = int(opt[O_MAX_DEPTH])
    threshold = opt[O_THRESHOLD]
    shadows = opt[O_SHADOWS] != 0.0
    eps = opt[O_EPS]
    light_jitter = opt[O_LIGHT_JITTER] != 0.0
    n_lights = lights.shape[0]
    cr = 0.0
    cg = 0.0
    cb = 0.0
    z_depth = np.inf
    st_o[0, 0], st_o[0, 1], st_o[0, 2] = ox, oy, oz
    st_d[0, 0], st_d[0, 1], st_d[0, 2] = dx, dy, dz
    st_w[0, 0] = st_w[0, 1] = st_w[0, 2] = 1.0
    st_depth[0] = 1
    sp = 1
    while sp > 0:
        sp -= 1
        ox, oy, oz = st_o[sp, 0], st_o[sp, 1], st_o[sp, 2]
        dx, dy, dz = st_d[sp, 0], st_d[sp, 1], st_d[sp, 2]
        wr, wg, wb = st_w[sp, 0], st_w[sp, 1], st_w[sp, 2]
        depth = st_depth[sp]
        primary = depth == 1
        tmin = tmin0 if primary else 0.0
        tmax = tmax0 if primary else np.inf
        t, kind, idx, bu, bv = scene_hit(prims, nodes, ints, tris, ox, oy, oz, dx, dy, dz,
                                         tmin, tmax, stack, tstack)
        counts[0] += 1
        if kind == 0:
            cr += wr * opt[O_BG]
            cg += wg * opt[O_BG + 1]
            cb += wb * opt[O_BG + 2]
            continue
        px, py, pz = ox + t * dx, oy + t * dy, oz + t * dz
        if primary:
            fx, fy, fz = cam[C_F], cam[C_F + 1], cam[C_F + 2]
            z_depth = t * (dx * fx + dy * fy + dz * fz)
            if atm[ATM_MODE] != 0.0:
                f = atmosphere_factor(-z_depth, t, atm)
                cr += wr * (1.0 - f) * atm[ATM_COLOR]
                cg += wg * (1.0 - f) * atm[ATM_COLOR + 1]
                cb += wb * (1.0 - f) * atm[ATM_COLOR + 2]
                wr *= f
                wg *= f
                wb *= f
        # surface: geometric normal g, shading normal n, material
        if kind == 1:
            li = int(prims[idx, P_LIGHT])
            if li >= 0:
                cr += wr * area[li, A_EMIT]
                cg += wg * area[li, A_EMIT + 1]
                cb += wb * area[li, A_EMIT + 2]
                continue
            if prims[idx, P_TYPE] == T_SPHERE:
                rr = prims[idx, P_R]
                gx = (px - prims[idx, P_C]) / rr
                gy = (py - prims[idx, P_C + 1]) / rr
                gz = (pz - prims[idx, P_C + 2]) / rr
            else:
                gx, gy, gz = prims[idx, P_N], prims[idx, P_N + 1], prims[idx, P_N + 2]
            nx, ny, nz = gx, gy, gz
            vr = vg = vb = 1.0                  # analytic shapes have no vertex colours
        else:
            e1x, e1y, e1z = tris[idx, 3], tris[idx, 4], tris[idx, 5]
            e2x, e2y, e2z = tris[idx, 6], tris[idx, 7], tris[idx, 8]
            gx = e1y * e2z - e1z * e2y
            gy = e1z * e2x - e1x * e2z
            gz = e1x * e2y - e1y * e2x
            gl = math.sqrt(gx * gx + gy * gy + gz * gz)
            gx, gy, gz = gx / gl, gy / gl, gz / gl
            w0 = 1.0 - bu - bv
            vr = w0 * corners[idx, 9] + bu * corners[idx, 12] + bv * corners[idx, 15]
            vg = w0 * corners[idx, 10] + bu * corners[idx, 13] + bv * corners[idx, 16]
            vb = w0 * corners[idx, 11] + bu * corners[idx, 14] + bv * corners[idx, 17]
            nx = w0 * corners[idx, 0] + bu * corners[idx, 3] + bv * corners[idx, 6]
            ny = w0 * corners[idx, 1] + bu * corners[idx, 4] + bv * corners[idx, 7]
            nz = w0 * corners[idx, 2] + bu * corners[idx, 5] + bv * corners[idx, 8]
            nl = math.sqrt(nx * nx + ny * ny + nz * nz)
            if nl > 0.0:
                nx, ny, nz = nx / nl, ny / nl, nz / nl
            else:
                nx, ny, nz = gx, gy, gz
        front = dx * gx + dy * gy + dz * gz < 0.0
        if not front:
            gx, gy, gz = -gx, -gy, -gz
            nx, ny, nz = -nx, -ny, -nz
        if kind == 1:
            mid = _prim_material(prims, idx, px, py, pz, front)
        else:
            mid = tri_mat[idx, 0] if front else tri_mat[idx, 1]
        # texture maps: map_Kd's texel (tr, tg, tb), the bumped shading normal; map_Ks,
        # map_Ns and map_Ke change this hit's material row (mt[mi], a copy in mrow),
        # map_d gives it an opacity (texture.surface)
        ti = int(rtm[mid, R_TEX])
        bi = int(rtm[mid, R_BUMP])
        surf = rtm[mid, R_SURFACE] != 0.0
        tr = tg = tb = 1.0
        alpha = 1.0
        mt, mi = materials, mid
        if ti >= 0 or bi >= 0 or surf:
            su, sv, psx, psy, psz, ptx, pty, ptz = hit_uv(kind, idx, prims, corners, px, py, pz,
                                                          bu, bv)
            width = spread if ortho and primary else spread * t
            cosv = abs(dx * gx + dy * gy + dz * gz)
            psl = math.sqrt(psx * psx + psy * psy + psz * psz)
            ptl = math.sqrt(ptx * ptx + pty * pty + ptz * ptz)
            if surf:
                for c in range(MATERIAL_WIDTH):
                    mrow[0, c] = materials[mid, c]
                mt, mi = mrow, 0
            # one call site of the (LLVM-inlined) sampler for map_Kd and the four others
            for j in range(5 if surf else 1):
                mk = ti if j == 0 else int(rtm[mid, R_MAP_KS + j - 1])
                if mk < 0:
                    continue
                lam = footprint_lod(tex_levels, tex_params, mk, width, cosv, psl, ptl)
                c0, c1, c2, c3 = _sample(tex_texels, tex_levels, tex_params[mk], su, sv, lam)
                if j == 0:
                    tr, tg, tb = c0, c1, c2
                elif j == 1:
                    mrow[0, M_SPE] *= c0
                    mrow[0, M_SPE + 1] *= c1
                    mrow[0, M_SPE + 2] *= c2
                elif j == 2:
                    mrow[0, M_SHINE] *= c0
                elif j == 3:
                    mrow[0, M_EMI] *= c0
                    mrow[0, M_EMI + 1] *= c1
                    mrow[0, M_EMI + 2] *= c2
                else:
                    alpha = opacity(rtm[mid, R_D_ALPHA], c0, c1, c2, c3)
            if bi >= 0:
                lam = footprint_lod(tex_levels, tex_params, bi, width, cosv, psl, ptl)
                nx, ny, nz = bump_normal(tex_texels, tex_levels, tex_params, bi,
                                         int(rtm[mid, R_BUMP_KIND]), rtm[mid, R_BUMP_SCALE], su,
                                         sv, lam, nx, ny, nz, psx, psy, psz, ptx, pty, ptz)
        if alpha < 1.0:
            # a map_d's opacity: this hit weighs alpha, the ray goes on unbent with the
            # rest (pushed past max_depth too: a hole is no bounce)
            ar, ag, ab = wr * (1.0 - alpha), wg * (1.0 - alpha), wb * (1.0 - alpha)
            if max(ar, ag, ab) >= threshold and sp < MAX_STACK:
                st_o[sp, 0], st_o[sp, 1], st_o[sp, 2] = px - eps * gx, py - eps * gy, pz - eps * gz
                st_d[sp, 0], st_d[sp, 1], st_d[sp, 2] = dx, dy, dz
                st_w[sp, 0], st_w[sp, 1], st_w[sp, 2] = ar, ag, ab
                st_depth[sp] = depth + 1
                sp += 1
            wr, wg, wb = wr * alpha, wg * alpha, wb * alpha
            if primary and alpha == 0.0:
                z_depth = np.inf            # a hole: the pixel shows what is behind
            if alpha == 0.0:
                continue
        # local illumination, with a feeler to every light
        w_loc = rtm[mid, R_LOCAL]
        cm = int(rtm[mid, R_CM])            # which reflectance the vertex colour replaces
        if rtm[mid, R_CONST] != 0.0:
            lr = mt[mi, M_DIF]
            lg = mt[mi, M_DIF + 1]
            lb = mt[mi, M_DIF + 2]
            if cm == CM_DIFFUSE or cm == CM_AMBIENT_AND_DIFFUSE:
                lr, lg, lb = vr, vg, vb
            lr, lg, lb = lr * tr, lg * tg, lb * tb
        elif w_loc > 0.0:
            if area.shape[0] > 0:
                place_area_samples(area, lights, px, py, pz, state, light_jitter)
            sx, sy, sz = px + eps * gx, py + eps * gy, pz + eps * gz
            vi = -1
            if shadows:
                vi = 0
                for i in range(n_lights):
                    if lights[i, KIND] == DIRECTIONAL:
                        lx, ly, lz = lights[i, POS], lights[i, POS + 1], lights[i, POS + 2]
                        dist = np.inf
                    else:
                        lx = lights[i, POS] - sx
                        ly = lights[i, POS + 1] - sy
                        lz = lights[i, POS + 2] - sz
                        dist = math.sqrt(lx * lx + ly * ly + lz * lz)
                        if dist > 0.0:
                            lx, ly, lz = lx / dist, ly / dist, lz / dist
                        dist *= 1.0 - 1e-7
                    if nx * lx + ny * ly + nz * lz <= 0.0:
                        # the light is behind the surface: the model gives it no
                        # diffuse or specular whatever the visibility
                        vis[0, i, 0] = vis[0, i, 1] = vis[0, i, 2] = 0.0
                        continue
                    ar, ag, ab = transmittance(prims, nodes, ints, tris, tri_trans, rtm,
                                               sx, sy, sz, lx, ly, lz, dist, stack, marks,
                                               corners, tri_mat, tex, cut_outs)
                    counts[1] += 1
                    vis[0, i, 0], vis[0, i, 1], vis[0, i, 2] = ar, ag, ab
            model[EYE], model[EYE + 1], model[EYE + 2] = ox, oy, oz
            p1, p2, p3, q1, q2, q3 = _shade(px, py, pz, nx, ny, nz, mt, mi,
                                                 vr, vg, vb, cm, lights, model, vis, vi)
            if ti >= 0:
                # OpenGL's MODULATE on the primary colour (clamped first, as GL's colours
                # are), the separate specular colour added after it: as the rasterizer
                p1 = min(max(p1, 0.0), 1.0) * tr
                p2 = min(max(p2, 0.0), 1.0) * tg
                p3 = min(max(p3, 0.0), 1.0) * tb
            lr, lg, lb = p1 + q1, p2 + q2, p3 + q3
        else:
            lr = lg = lb = 0.0
        cr += wr * w_loc * lr
        cg += wg * w_loc * lg
        cb += wb * w_loc * lb
        if depth >= max_depth:
            continue
        # the reflected and transmitted rays
        if rtm[mid, R_ANY] == 0.0:
            continue
        has_t, kr_r, kr_g, kr_b, kt_r, kt_g, kt_b, tx, ty, tz = scatter(
            rtm, mid, front, dx, dy, dz, nx, ny, nz)
        if has_t:
            ar, ag, ab = wr * kt_r, wg * kt_g, wb * kt_b
            if max(ar, ag, ab) >= threshold and sp < MAX_STACK:
                st_o[sp, 0], st_o[sp, 1], st_o[sp, 2] = px - eps * gx, py - eps * gy, pz - eps * gz
                st_d[sp, 0], st_d[sp, 1], st_d[sp, 2] = tx, ty, tz
                st_w[sp, 0], st_w[sp, 1], st_w[sp, 2] = ar, ag, ab
                st_depth[sp] = depth + 1
                sp += 1
        ar, ag, ab = wr * kr_r, wg * kr_g, wb * kr_b
        if max(ar, ag, ab) >= threshold and sp < MAX_STACK:
            rx, ry, rz = reflect(dx, dy, dz, nx, ny, nz)
            rl = math.sqrt(rx * rx + ry * ry + rz * rz)
            st_o[sp, 0], st_o[sp, 1], st_o[sp, 2] = px + eps * gx, py + eps * gy, pz + eps * gz
            st_d[sp, 0], st_d[sp, 1], st_d[sp, 2] = rx / rl, ry / rl, rz / rl
            st_w[sp, 0], st_w[sp, 1], st_w[sp, 2] = ar, ag, ab
            st_depth[sp] = depth + 1
            sp += 1
    return cr, cg, cb, z_depth


@kernel(inline=True)
def camera_ray(cam, x, y, width, height):
    """Origin, unit direction and the (tmin, tmax) of the near/far planes for
    the image point (x, y) in pixels (x right, y down, pixel centres at +0.5)."""
    xn = 2.0 * x / width - 1.0
    yn = 1.0 - 2.0 * y / height
    sx, sy, sz = cam[C_S], cam[C_S + 1], cam[C_S + 2]
    ux, uy, uz = cam[C_U], cam[C_U + 1], cam[C_U + 2]
    fx, fy, fz = cam[C_F], cam[C_F + 1], cam[C_F + 2]
    if cam[C_ORTHO] != 0.0:
        h = cam[C_HALF_H]
        a = xn * h * cam[C_ASPECT]
        b = yn * h
        return (cam[C_EYE] + a * sx + b * ux, cam[C_EYE + 1] + a * sy + b * uy,
                cam[C_EYE + 2] + a * sz + b * uz, fx, fy, fz, cam[C_NEAR], cam[C_FAR])
    a = xn * cam[C_TAN] * cam[C_ASPECT]
    b = yn * cam[C_TAN]
    dx, dy, dz = fx + a * sx + b * ux, fy + a * sy + b * uy, fz + a * sz + b * uz
    dl = math.sqrt(dx * dx + dy * dy + dz * dz)
    dx, dy, dz = dx / dl, dy / dl, dz / dl
    df = dx * fx + dy * fy + dz * fz
    return cam[C_EYE], cam[C_EYE + 1], cam[C_EYE + 2], dx, dy, dz, cam[C_NEAR] / df, cam[C_FAR] / df


@kernel
def trace_tile(tx0, ty0, x0, y0, x1, y1, width, height, cam, prims, nodes, ints, tris, corners,
               tri_mat, tri_trans, materials, rtm, lights, area, model, atm, opt, tex_texels,
               tex_levels, tex_params, color, zbuf, counts):
    """One tile of the ``width x height`` image, from pixel (tx0, ty0), clipped to
    the rectangle ``x0 <= x < x1, y0 <= y < y1``: every pixel's samples traced,
    averaged into ``color[y - y0, x - x0]`` and ``zbuf[y - y0, x - x0]``."""
    aa = int(opt[O_AA])
    jitter = opt[O_JITTER] != 0.0
    seed = int(opt[O_SEED])
    mode = int(model[OVERFLOW])
    inv_n = 1.0 / (aa * aa)
    n_lights = lights.shape[0]
    my_lights = lights.copy()
    my_model = model.copy()
    my_model[LOCAL_VIEWER] = 1.0
    st_o = np.empty((MAX_STACK + 2, 3))
    st_d = np.empty((MAX_STACK + 2, 3))
    st_w = np.empty((MAX_STACK + 2, 3))
    st_depth = np.empty(MAX_STACK + 2, np.int64)
    stack = np.empty(STACK, np.int32)
    tstack = np.empty(STACK)
    vis = np.ones((1, max(n_lights, 1), 3))
    state = np.zeros(1, np.uint64)
    cnt = np.zeros(2, np.int64)
    mrow = np.empty((1, materials.shape[1]))     # a hit's material with its maps applied
    marks = np.zeros((MAX_CUTS, 3))              # the cut-out triangles a feeler crosses
    # borrowed views: no reference counting when the tuples are unpacked per ray
    geo = (borrowed(prims), borrowed(nodes), borrowed(ints), borrowed(tris), borrowed(corners),
           borrowed(tri_mat), borrowed(tri_trans))
    shading = (borrowed(cam), borrowed(materials), borrowed(rtm), borrowed(my_lights),
               borrowed(area), borrowed(my_model), borrowed(atm), borrowed(opt))
    scratch = (borrowed(state), borrowed(st_o), borrowed(st_d), borrowed(st_w), borrowed(st_depth),
               borrowed(stack), borrowed(tstack), borrowed(vis), borrowed(cnt), borrowed(mrow),
               borrowed(marks))
    tex = (borrowed(tex_texels), borrowed(tex_levels), borrowed(tex_params))
    for py in range(ty0, min(ty0 + TILE, y1)):
        for px in range(tx0, min(tx0 + TILE, x1)):
            r = 0.0
            g = 0.0
            b = 0.0
            zmin = np.inf
            for s in range(aa * aa):
                _seed(scratch[0], seed, (py * width + px) * aa * aa + s)
                if aa == 1:
                    jx, jy = 0.5, 0.5
                elif jitter:
                    jx = ((s % aa) + _rand(scratch[0])) / aa
                    jy = ((s // aa) + _rand(scratch[0])) / aa
                else:
                    jx = ((s % aa) + 0.5) / aa
                    jy = ((s // aa) + 0.5) / aa
                ox, oy, oz, dx, dy, dz, t0, t1 = camera_ray(cam, px + jx, py + jy, width, height)
                sr, sg, sb, z = trace_sample(ox, oy, oz, dx, dy, dz, t0, t1, geo, shading, scratch,
                                             tex)
                sr, sg, sb = overflow3(sr, sg, sb, mode)
                r += sr
                g += sg
                b += sb
                zmin = min(zmin, z)
            color[py - y0, px - x0, 0] = r * inv_n
            color[py - y0, px - x0, 1] = g * inv_n
            color[py - y0, px - x0, 2] = b * inv_n
            zbuf[py - y0, px - x0] = zmin
    counts[0] += cnt[0]
    counts[1] += cnt[1]
    # the owners of the borrowed views live until here (jit.keep_alive)
    keep_alive(my_lights)
    keep_alive(my_model)
    keep_alive(st_o)
    keep_alive(st_d)
    keep_alive(st_w)
    keep_alive(st_depth)
    keep_alive(stack)
    keep_alive(tstack)
    keep_alive(vis)
    keep_alive(state)


@threaded(chunks_per_thread=16)
def render_tiles(k_lo, k_hi, width, height, x0, y0, x1, y1, cam, prims, nodes, ints, tris,
                 corners, tri_mat, tri_trans, materials, rtm, lights, area, model, atm, opt,
                 tex_texels, tex_levels, tex_params, stride, color, zbuf, tile_counts):
    """Render the pixels ``x0 <= x < x1, y0 <= y < y1`` of the ``width x height``
    image into ``color`` (y1 - y0, x1 - x0, 3) float32 and ``zbuf`` (y1 - y0,
    x1 - x0) (eye-plane depth, inf where no surface), over 16 x 16 tiles from
    (x0, y0) visited in a scrambled order (``stride`` coprime to the tile count)
    so that threads get even work. A pixel's samples and seeds depend only on
    its place in the whole image, so any rectangle gets the whole render's
    bytes. Called as ``render_tiles(n_tiles, width, ...)``: tiles
    ``k_lo <= k < k_hi`` on threads."""
    ntx = (x1 - x0 + TILE - 1) // TILE
    nty = (y1 - y0 + TILE - 1) // TILE
    n_tiles = ntx * nty
    for k in range(k_lo, k_hi):
        tile = (k * stride) % n_tiles
        counts = np.zeros(2, np.int64)
        trace_tile(x0 + (tile % ntx) * TILE, y0 + (tile // ntx) * TILE, x0, y0, x1, y1, width,
                   height, cam, prims, nodes, ints, tris, corners, tri_mat, tri_trans, materials,
                   rtm, lights, area, model, atm, opt, tex_texels, tex_levels, tex_params, color,
                   zbuf, counts)
        tile_counts[tile, 0] = counts[0]
        tile_counts[tile, 1] = counts[1]
