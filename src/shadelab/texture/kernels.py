"""The one texture sampler as Numba kernels: one lookup at a time, for the fragment stage.

Same rules and same packed inputs as the NumPy reference (``reference.py``,
which documents them); ``sample_many`` runs :func:`sample` over arrays so that
a test can hold the two equal. ``texels`` (N, 4) float32, ``levels`` (L, 3)
int64 (offset, width, height), ``p`` the float64 parameters (``image.TP``).
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import borrowed, kernel
from .image import TP

__all__ = ["lod", "sample", "sample_r", "sample_many", "sample_r_many", "tex_env", "tex_env_unit",
           "tex_env_many", "tex_env_unit_many"]

_ENABLED, _WRAP_S, _WRAP_T, _MIN, _MAG = TP["ENABLED"], TP["WRAP_S"], TP["WRAP_T"], TP["MIN"], \
    TP["MAG"]
_BORDER, _MIN_LOD, _MAX_LOD, _BIAS = TP["BORDER"], TP["MIN_LOD"], TP["MAX_LOD"], TP["BIAS"]
_BASE, _LAST, _FORMAT, _ENV, _ENV_COLOR = TP["BASE"], TP["LAST"], TP["FORMAT"], TP["ENV"], \
    TP["ENV_COLOR"]
_FIXED, _COMPARE, _DEPTH = TP["FIXED"], TP["COMPARE"], TP["DEPTH"]
_C_RGB, _C_A, _SRC_RGB, _OP_RGB = TP["COMBINE_RGB"], TP["COMBINE_ALPHA"], TP["SRC_RGB"], \
    TP["OP_RGB"]
_SRC_A, _OP_A, _RGB_SCALE, _A_SCALE = TP["SRC_ALPHA"], TP["OP_ALPHA"], TP["RGB_SCALE"], \
    TP["ALPHA_SCALE"]


@kernel(inline="llvm")
def lod(dudx, dvdx, dudy, dvdy):
    """Level of detail log2(rho) from derivatives in texels per pixel (before bias and
    clamps), rho the largest of their magnitudes; -inf when all are 0."""
    rho = max(max(abs(dudx), abs(dvdx)), max(abs(dudy), abs(dvdy)))
    return math.log2(rho) if rho > 0.0 else -math.inf


@kernel(inline="llvm")
def _wrap(i, n, mode):
    """(index in [0, n), outside: use the border) of integer texel index i."""
    if mode == 0:
        # i mod n; a power of two (most textures) by a mask, which is the same
        # non-negative residue without the integer division
        return (i & (n - 1) if n & (n - 1) == 0 else i % n), False
    if mode == 3:
        m = i % (2 * n)
        return (2 * n - 1 - m if m >= n else m), False
    out = mode != 2 and (i < 0 or i >= n)
    return min(max(i, 0), n - 1), out


@kernel(inline="llvm")
def _compare(r, d, func):
    """The depth comparison (GL 2.1 section 3.8.14) of reference r with texel depth d:
    1 or 0; ``func`` 0-7 in GL's order NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL,
    GEQUAL, ALWAYS."""
    if func == 0:
        ok = False
    elif func == 1:
        ok = r < d
    elif func == 2:
        ok = r == d
    elif func == 3:
        ok = r <= d
    elif func == 4:
        ok = r > d
    elif func == 5:
        ok = r != d
    elif func == 6:
        ok = r >= d
    else:
        ok = True
    return 1.0 if ok else 0.0


@kernel(inline="llvm")
def _lerp8x2(x00, x10, x01, x11, a, b):
    """llvmpipe's 8-bit bilinear weighting of four 8-bit values (float32, integer-valued)
    with weights a, b in [0, 256]: ((x00 (256 - a) + x10 a + 128) >> 8, the same of the
    other row, then the two the same way by b. In float32 every value is an integer below
    2**17, so each sum is exact and the shift is a floor of the product by 1/256."""
    one8 = np.float32(256.0)
    half = np.float32(128.0)
    s8 = np.float32(1.0 / 256.0)
    h0 = np.floor((x00 * (one8 - a) + x10 * a + half) * s8)
    h1 = np.floor((x01 * (one8 - a) + x11 * a + half) * s8)
    return np.floor((h0 * (one8 - b) + np.float32(h1) * b + half) * s8)


@kernel(inline="llvm")
def _fixed_level(texels, off, w, h, ws, wt, s, t):
    """llvmpipe's 8-bit fixed-point bilinear filtering (see ``reference.py``) of the level at
    ``off`` (w x h texels): RGBA as 8-bit values k, float32 (the texel is k / 255)."""
    U = np.int64(np.rint(np.float32(s) * np.float32(w) * np.float32(256.0)))
    V = np.int64(np.rint(np.float32(t) * np.float32(h) * np.float32(256.0)))
    U -= 128
    V -= 128
    a, b = np.float32(U & 255), np.float32(V & 255)
    i0, _ = _wrap(U >> 8, w, ws)
    i1, _ = _wrap((U >> 8) + 1, w, ws)
    j0, _ = _wrap(V >> 8, h, wt)
    j1, _ = _wrap((V >> 8) + 1, h, wt)
    # scalars, not a 4-array: an array here was a heap allocation per fragment (whose
    # atomic counters two threads then fight over); the channels written out, not a
    # loop with a branch per channel, so that LLVM keeps them in registers
    k00, k10, k01, k11 = off + j0 * w + i0, off + j0 * w + i1, off + j1 * w + i0, off + j1 * w + i1
    c = np.float32(255.0)
    return (_lerp8x2(np.rint(texels[k00, 0] * c), np.rint(texels[k10, 0] * c),
                     np.rint(texels[k01, 0] * c), np.rint(texels[k11, 0] * c), a, b),
            _lerp8x2(np.rint(texels[k00, 1] * c), np.rint(texels[k10, 1] * c),
                     np.rint(texels[k01, 1] * c), np.rint(texels[k11, 1] * c), a, b),
            _lerp8x2(np.rint(texels[k00, 2] * c), np.rint(texels[k10, 2] * c),
                     np.rint(texels[k01, 2] * c), np.rint(texels[k11, 2] * c), a, b),
            _lerp8x2(np.rint(texels[k00, 3] * c), np.rint(texels[k10, 3] * c),
                     np.rint(texels[k01, 3] * c), np.rint(texels[k11, 3] * c), a, b))


@kernel(inline="llvm")
def _fixed_filtered(texels, levels, p, d1, d2, f, s, t):
    """Fixed-point LINEAR filtering of level d1, blended with level d2 by f (d2 = -1:
    none) as llvmpipe does in 8 bits: ((k1 (256 - f8) + k2 f8 + 128) >> 8) / 255 with
    f8 = rint(256 f) -> RGBA float64."""
    ws, wt = int(p[_WRAP_S]), int(p[_WRAP_T])
    r1, g1, b1, a1 = _fixed_level(texels, levels[d1, 0], levels[d1, 1], levels[d1, 2], ws, wt,
                                  s, t)
    if d2 >= 0:
        r2, g2, b2, a2 = _fixed_level(texels, levels[d2, 0], levels[d2, 1], levels[d2, 2], ws,
                                      wt, s, t)
        return _lerp8(r1, r2, g1, g2, b1, b2, a1, a2, f)
    return (np.float64(r1) / 255.0, np.float64(g1) / 255.0, np.float64(b1) / 255.0,
            np.float64(a1) / 255.0)


@kernel(inline="llvm")
def _lerp8(r1, r2, g1, g2, b1, b2, a1, a2, f):
    """Two levels' RGBA as 8-bit values k (integer-valued floats) blended by f as llvmpipe
    does: ((k1 (256 - f8) + k2 f8 + 128) >> 8) / 255 with f8 = rint(256 f) -> float64.
    Exact in float32 (integers below 2**17; the shift a floor of the product by 1/256)."""
    f8 = np.float32(np.rint(f * 256.0))
    half = np.float32(128.0)
    s8 = np.float32(1.0 / 256.0)
    g = np.float32(256.0) - f8
    r = np.floor((np.float32(r1) * g + np.float32(r2) * f8 + half) * s8)
    gg = np.floor((np.float32(g1) * g + np.float32(g2) * f8 + half) * s8)
    b = np.floor((np.float32(b1) * g + np.float32(b2) * f8 + half) * s8)
    a = np.floor((np.float32(a1) * g + np.float32(a2) * f8 + half) * s8)
    return (np.float64(r) / 255.0, np.float64(gg) / 255.0, np.float64(b) / 255.0,
            np.float64(a) / 255.0)


@kernel(inline="llvm")
def _level(texels, levels, p, k, linear, s, t, r):
    """RGBA of level k at (s, t), NEAREST or LINEAR (r: the depth compare's reference)."""
    off, w, h = levels[k, 0], levels[k, 1], levels[k, 2]
    ws, wt = int(p[_WRAP_S]), int(p[_WRAP_T])
    if ws == 1:
        s = min(max(s, 0.0), 1.0)
    if wt == 1:
        t = min(max(t, 0.0), 1.0)
    u = s * w
    v = t * h
    # one loop over the corners, not unrolled call sites: those multiplied through
    # _filtered and sample_r made every sampling kernel compile some 200 copies of a
    # per-texel helper
    if linear:
        u -= 0.5
        v -= 0.5
        fi, fj = math.floor(u), math.floor(v)
        a, b = u - fi, v - fj
        i0, oi0 = _wrap(np.int64(fi), w, ws)
        i1, oi1 = _wrap(np.int64(fi) + 1, w, ws)
        j0, oj0 = _wrap(np.int64(fj), h, wt)
        j1, oj1 = _wrap(np.int64(fj) + 1, h, wt)
        w00, w10, w01, w11 = (1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b
        corners = 4
    else:                               # one corner of weight 1: 0 + 1 T is T exactly
        i0, oi0 = _wrap(np.int64(math.floor(u)), w, 2 if ws == 1 else ws)
        j0, oj0 = _wrap(np.int64(math.floor(v)), h, 2 if wt == 1 else wt)
        i1, oi1, j1, oj1 = i0, oi0, j0, oj0
        w00, w10, w01, w11 = 1.0, 0.0, 0.0, 0.0
        corners = 1
    compare = int(p[_COMPARE])
    # per channel w00 T00 + w10 T10 + w01 T01 + w11 T11, in that order: the corners in
    # the outer loop, each texel read once (a corner outside the image is the border
    # colour; a depth texture with compare mode on gives every channel the comparison
    # of r with the texel's depth)
    rd = g = bl = al = 0.0
    for q in range(corners):
        if q == 0:
            ii, jj, oo, wq = i0, j0, oi0 or oj0, w00
        elif q == 1:
            ii, jj, oo, wq = i1, j0, oi1 or oj0, w10
        elif q == 2:
            ii, jj, oo, wq = i0, j1, oi0 or oj1, w01
        else:
            ii, jj, oo, wq = i1, j1, oi1 or oj1, w11
        if oo:
            t0, t1, t2, t3 = p[_BORDER], p[_BORDER + 1], p[_BORDER + 2], p[_BORDER + 3]
        else:
            k = off + jj * w + ii
            t0, t1, t2, t3 = (np.float64(texels[k, 0]), np.float64(texels[k, 1]),
                              np.float64(texels[k, 2]), np.float64(texels[k, 3]))
        if compare != 0:
            t0 = t1 = t2 = t3 = _compare(r, t0, compare - 1)
        rd = rd + wq * t0
        g = g + wq * t1
        bl = bl + wq * t2
        al = al + wq * t3
    return rd, g, bl, al


@kernel(inline="llvm")
def sample(texels, levels, p, s, t, lam):
    """RGBA (4 floats) at (s, t) with level of detail ``lam`` (before bias; -inf:
    magnify); zeros when ``p`` packs no texture."""
    return sample_r(texels, levels, p, s, t, 0.0, lam)


@kernel(inline="llvm")
def sample_r(texels, levels, p, s, t, r, lam):
    """:func:`sample` with the r coordinate: a depth texture with compare mode on
    compares r (clamped to [0, 1]) with each texel it reads before filtering (LINEAR:
    the weighted fraction of the four that pass, as llvmpipe), and a depth texture's
    value v is returned as GL_DEPTH_TEXTURE_MODE says: LUMINANCE (v, v, v, 1),
    INTENSITY (v, v, v, v), ALPHA (0, 0, 0, v)."""
    if p[_ENABLED] == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    depth = p[_DEPTH] != 0.0
    c0, c1, c2, c3 = _filtered(texels, levels, p, s, t,
                               min(max(r, 0.0), 1.0) if depth else 0.0, lam)
    if not depth:
        return c0, c1, c2, c3
    v = c0
    mode = int(p[_DEPTH])
    if mode == 1:
        return v, v, v, 1.0
    if mode == 2:
        return v, v, v, v
    return 0.0, 0.0, 0.0, v


@kernel(inline="llvm")
def _filtered(texels, levels, p, s, t, r, lam):
    """RGBA of the packed texture at (s, t), level of detail ``lam``, filtered."""
    minf, magf = int(p[_MIN]), int(p[_MAG])
    base, last = int(p[_BASE]), int(p[_LAST])
    lam = min(max(lam + p[_BIAS], p[_MIN_LOD]), p[_MAX_LOD])
    # the level(s) to read: d1, and d2 with weight f for a blend of two (d2 = -1: none)
    d1, d2, f = base, -1, 0.0
    if lam <= 0.0:                      # magnify (llvmpipe: c = 0 for every filter pair)
        linear = magf == 1
    elif minf < 2:
        linear = minf == 1
    else:
        linear = minf == 3 or minf == 5
        if minf < 4:
            d1 = min(base + int(math.floor(lam + 0.5)), last)
        else:
            fl = math.floor(lam)
            d1 = min(base + int(fl), last)
            if d1 < last:
                d2, f = d1 + 1, lam - fl
    if p[_FIXED] != 0.0 and linear:     # 8-bit texels filtered in 8 bits, as llvmpipe
        return _fixed_filtered(texels, levels, p, d1, d2, f, s, t)
    r1 = g1 = b1 = a1 = r2 = g2 = b2 = a2 = 0.0
    for q in range(1 if d2 < 0 else 2):     # one call site of the inlined _level
        x0, x1, x2, x3 = _level(texels, levels, p, d1 if q == 0 else d2, linear, s, t, r)
        if q == 0:
            r1, g1, b1, a1 = x0, x1, x2, x3
        else:
            r2, g2, b2, a2 = x0, x1, x2, x3
    if d2 < 0:
        return r1, g1, b1, a1
    if p[_FIXED] != 0.0:                # NEAREST_MIPMAP_LINEAR of 8-bit texels: 8-bit blend
        c = 255.0
        return _lerp8(np.rint(r1 * c), np.rint(r2 * c), np.rint(g1 * c), np.rint(g2 * c),
                      np.rint(b1 * c), np.rint(b2 * c), np.rint(a1 * c), np.rint(a2 * c), f)
    return ((1 - f) * r1 + f * r2, (1 - f) * g1 + f * g2, (1 - f) * b1 + f * b2,
            (1 - f) * a1 + f * a2)


@kernel(inline="llvm")
def _source(src, r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p):
    """RGBA of a combiner source: 0 TEXTURE, 1 CONSTANT, 2 PRIMARY_COLOR ((pr, pg, pb, pa),
    the fragment's primary colour), 3 PREVIOUS ((r, g, b, a): the previous unit's result,
    on unit 0 the primary colour)."""
    if src == 0:
        return tr, tg, tb, ta
    if src == 1:
        e = _ENV_COLOR
        return p[e], p[e + 1], p[e + 2], p[e + 3]
    if src == 2:
        return pr, pg, pb, pa
    return r, g, b, a


@kernel(inline="llvm")
def _operand(op, x, xa):
    """Operand op (0 SRC_COLOR, 1 ONE_MINUS_SRC_COLOR, 2 SRC_ALPHA, 3 ONE_MINUS_SRC_ALPHA)
    of component x with alpha xa."""
    if op == 0:
        return x
    if op == 1:
        return 1.0 - x
    if op == 2:
        return xa
    return 1.0 - xa


@kernel(inline="llvm")
def _combine_fn(f, a0, a1, a2):
    """GL 2.1 table 3.24 on one component (f: REPLACE, MODULATE, ADD, ADD_SIGNED,
    INTERPOLATE, SUBTRACT)."""
    if f == 0:
        return a0
    if f == 1:
        return a0 * a1
    if f == 2:
        return a0 + a1
    if f == 3:
        return a0 + a1 - 0.5
    if f == 4:
        return a0 * a2 + a1 * (1.0 - a2)
    return a0 - a1


@kernel(inline="llvm")
def _arg(i, c, r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p):
    """Argument i (0-2) of the RGB combiner, component c (0-2; 3: the alpha combiner's)."""
    if c == 3:
        sr, sg, sb, sa = _source(int(p[_SRC_A + i]), r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p)
        return _operand(int(p[_OP_A + i]), sa, sa)
    sr, sg, sb, sa = _source(int(p[_SRC_RGB + i]), r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p)
    x = sr if c == 0 else (sg if c == 1 else sb)
    return _operand(int(p[_OP_RGB + i]), x, sa)


@kernel(inline="llvm")
def _combine(r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p):
    """GL_COMBINE (GL 2.1 section 3.8.13, tables 3.24-3.26): the RGB and alpha combiners
    on their three arguments, scaled by GL_RGB_SCALE / GL_ALPHA_SCALE, clamped to [0, 1].
    DOT3_RGB(A): 4 ((r0 - 1/2)(r1 - 1/2) + (g0 - 1/2)(g1 - 1/2) + (b0 - 1/2)(b1 - 1/2)) in
    every RGB component (and alpha for DOT3_RGBA)."""
    frgb, fa = int(p[_C_RGB]), int(p[_C_A])
    # a{i}{c}: argument i of component c (c = a: the alpha combiner's), in scalars (an
    # array here was a heap allocation per fragment). One call site of _arg (LLVM-inlined),
    # not one per argument and component
    a0r = a0g = a0b = a0a = a1r = a1g = a1b = a1a = a2r = a2g = a2b = a2a = 0.0
    for k in range(12):
        v = _arg(k // 4, k % 4, r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p)
        if k == 0:
            a0r = v
        elif k == 1:
            a0g = v
        elif k == 2:
            a0b = v
        elif k == 3:
            a0a = v
        elif k == 4:
            a1r = v
        elif k == 5:
            a1g = v
        elif k == 6:
            a1b = v
        elif k == 7:
            a1a = v
        elif k == 8:
            a2r = v
        elif k == 9:
            a2g = v
        elif k == 10:
            a2b = v
        else:
            a2a = v
    d = 0.0
    d += (a0r - 0.5) * (a1r - 0.5)
    d += (a0g - 0.5) * (a1g - 0.5)
    d += (a0b - 0.5) * (a1b - 0.5)
    d = 4.0 * d
    o0 = o1 = o2 = o3 = 0.0
    for c in range(4):
        if c == 0:
            x0, x1, x2 = a0r, a1r, a2r
        elif c == 1:
            x0, x1, x2 = a0g, a1g, a2g
        elif c == 2:
            x0, x1, x2 = a0b, a1b, a2b
        else:
            x0, x1, x2 = a0a, a1a, a2a
        if c == 3 and frgb == 7:        # DOT3_RGBA: alpha is the scaled dot product too
            o3 = o0
            continue
        x = d if c < 3 and frgb >= 6 else _combine_fn(fa if c == 3 else frgb, x0, x1, x2)
        x = x * (p[_A_SCALE] if c == 3 else p[_RGB_SCALE])
        if c == 0:
            o0 = x
        elif c == 1:
            o1 = x
        elif c == 2:
            o2 = x
        else:
            o3 = x
    return (min(max(o0, 0.0), 1.0), min(max(o1, 0.0), 1.0), min(max(o2, 0.0), 1.0),
            min(max(o3, 0.0), 1.0))


@kernel(inline="llvm")
def tex_env(r, g, b, a, tr, tg, tb, ta, p):
    """The texture environment (GL 2.1 table 3.22) of fragment colour (r, g, b, a) and
    texture colour (tr, tg, tb, ta) -> RGBA clamped to [0, 1] (one unit: PREVIOUS and
    PRIMARY_COLOR are both the fragment colour)."""
    return tex_env_unit(r, g, b, a, r, g, b, a, tr, tg, tb, ta, p)


@kernel(inline="llvm")
def tex_env_unit(r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p):
    """The texture environment of one texture unit: (r, g, b, a) the previous unit's
    result (unit 0: the primary colour), (pr, pg, pb, pa) the fragment's primary
    colour (GL_COMBINE's PRIMARY_COLOR), (tr, tg, tb, ta) this unit's texel, ``p`` its
    packed parameters -> RGBA clamped to [0, 1]."""
    fmt, env = int(p[_FORMAT]), int(p[_ENV])
    has_rgb = fmt != 0
    has_a = fmt == 0 or fmt == 2 or fmt == 3 or fmt == 5
    if env == 1:                                            # REPLACE
        if has_rgb:
            r, g, b = tr, tg, tb
        if has_a:
            a = ta
    elif env == 0:                                          # MODULATE
        if has_rgb:
            r, g, b = r * tr, g * tg, b * tb
        if has_a:
            a = a * ta
    elif env == 2:                                          # DECAL
        if fmt == 4:
            r, g, b = tr, tg, tb
        elif fmt == 5:                  # as a lerp, Cf + At (Ct - Cf), the way llvmpipe rounds
            r, g, b = r + ta * (tr - r), g + ta * (tg - g), b + ta * (tb - b)
    elif env == 3:                                          # BLEND: Cf + Ct (Cc - Cf)
        if has_rgb:
            r = r + tr * (p[_ENV_COLOR] - r)
            g = g + tg * (p[_ENV_COLOR + 1] - g)
            b = b + tb * (p[_ENV_COLOR + 2] - b)
        if fmt == 3:
            a = a + ta * (p[_ENV_COLOR + 3] - a)
        elif has_a:
            a = a * ta
    elif env == 5:                                          # COMBINE
        return _combine(r, g, b, a, pr, pg, pb, pa, tr, tg, tb, ta, p)
    elif env == 4:                                          # ADD
        if has_rgb:
            r, g, b = r + tr, g + tg, b + tb
        if fmt == 3:
            a = a + ta
        elif has_a:
            a = a * ta
    return (min(max(r, 0.0), 1.0), min(max(g, 0.0), 1.0), min(max(b, 0.0), 1.0),
            min(max(a, 0.0), 1.0))


@kernel
def sample_many(texels, levels, p, s, t, lam, out):
    """out[i] = :func:`sample` at (s[i], t[i], lam[i]); out (n, 4) float64."""
    tx, lv, pv = borrowed(texels), borrowed(levels), borrowed(p)   # no counts per call
    for i in range(s.shape[0]):
        r, g, b, a = sample(tx, lv, pv, s[i], t[i], lam[i])
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = r, g, b, a


@kernel
def sample_r_many(texels, levels, p, s, t, r, lam, out):
    """out[i] = :func:`sample_r` at (s[i], t[i], r[i], lam[i]); out (n, 4) float64."""
    tx, lv, pv = borrowed(texels), borrowed(levels), borrowed(p)   # no counts per call
    for i in range(s.shape[0]):
        a, b, c, d = sample_r(tx, lv, pv, s[i], t[i], r[i], lam[i])
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = a, b, c, d


@kernel
def tex_env_many(cf, ct, p, out):
    """out[i] = :func:`tex_env` of cf[i] and ct[i] (n, 4) float64."""
    for i in range(cf.shape[0]):
        r, g, b, a = tex_env(cf[i, 0], cf[i, 1], cf[i, 2], cf[i, 3], ct[i, 0], ct[i, 1],
                             ct[i, 2], ct[i, 3], p)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = r, g, b, a


@kernel
def tex_env_unit_many(cf, cp, ct, p, out):
    """out[i] = :func:`tex_env_unit` of previous colour cf[i], primary colour cp[i] and
    texel ct[i] (n, 4) float64."""
    for i in range(cf.shape[0]):
        r, g, b, a = tex_env_unit(cf[i, 0], cf[i, 1], cf[i, 2], cf[i, 3], cp[i, 0], cp[i, 1],
                                  cp[i, 2], cp[i, 3], ct[i, 0], ct[i, 1], ct[i, 2], ct[i, 3], p)
        out[i, 0], out[i, 1], out[i, 2], out[i, 3] = r, g, b, a
