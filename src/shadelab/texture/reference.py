"""The texture sampler in plain NumPy, as OpenGL 2.1 section 3.8.8-3.8.13 defines it.

The readable reference of ``kernels.py`` (same packed inputs, same results; a
test holds them equal). Vectorised over any number of lookups:

* wrap (per texel index, integer): REPEAT ``i mod n``; CLAMP_TO_EDGE and
  (nearest) CLAMP ``clamp(i, 0, n - 1)``; MIRRORED_REPEAT ``i mod 2n`` folded;
  CLAMP_TO_BORDER and (linear) CLAMP: outside [0, n) the border colour, CLAMP
  first clamping the coordinate to [0, 1];
* NEAREST: the texel ``floor(u)`` with u = s * width; LINEAR: the texels
  ``floor(u - 1/2)`` and the next, weights from ``frac(u - 1/2)``, in s and t;
* the level of detail ``lambda = log2(rho) + bias``, clamped to [min_lod,
  max_lod], with rho the largest of |du/dx|, |dv/dx|, |du/dy|, |dv/dy| (texels
  per pixel; llvmpipe's measured rule, not the specification's longer vector
  length); lambda <= 0 magnifies (llvmpipe, as every Gallium driver, uses
  c = 0 where the specification says 0.5 for a LINEAR magnification with a
  NEAREST_MIPMAP_* minification);
* mipmaps: *_MIPMAP_NEAREST reads level base + floor(lambda + 1/2),
  *_MIPMAP_LINEAR blends levels floor(lambda) and the next by frac(lambda),
  both clamped to the last level q.

Fixed point (``TP["FIXED"]``: 8-bit texels, wrap REPEAT or CLAMP_TO_EDGE in s
and t) follows llvmpipe's AoS path, measured bit for bit against it: the
coordinate in 1/256 texel ``U = rint(s * width * 256) - 128`` (float32
product), texel ``U >> 8``, weight ``w = U & 255``; each lerp of 8-bit values
``(a (256 - w) + b w + 128) >> 8``, first along s, then t, then between mipmap
levels (weight ``rint(frac(lambda) 256)``). NEAREST is the same in both paths.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

from .image import TP

__all__ = ["combine", "compare", "lod", "sample", "tex_env", "tex_units"]


def lod(dudx: ArrayLike, dvdx: ArrayLike, dudy: ArrayLike, dvdy: ArrayLike) -> np.ndarray:
    """Level of detail log2(rho) (before bias and clamps) from derivatives in texels per
    pixel; -inf where all are 0."""
    rho = np.maximum(np.maximum(np.abs(dudx), np.abs(dvdx)),
                     np.maximum(np.abs(dudy), np.abs(dvdy)))
    with np.errstate(divide="ignore"):
        return np.log2(rho)


def _wrap(i, n, mode):
    """Integer texel indices -> (index in [0, n), outside: use the border)."""
    if mode == 0:                                           # REPEAT
        return np.mod(i, n), np.zeros(i.shape, bool)
    if mode == 3:                                           # MIRRORED_REPEAT
        m = np.mod(i, 2 * n)
        return np.where(m >= n, 2 * n - 1 - m, m), np.zeros(i.shape, bool)
    if mode == 2:                                           # CLAMP_TO_EDGE
        return np.clip(i, 0, n - 1), np.zeros(i.shape, bool)
    out = (i < 0) | (i >= n)                                # CLAMP (linear), CLAMP_TO_BORDER
    return np.clip(i, 0, n - 1), out


def _fixed_level(img, w, h, ws, wt, linear, s, t):
    """llvmpipe's 8-bit fixed-point filtering (module docstring): RGBA as k / 255."""
    k8 = np.rint(img * 255.0).astype(np.int64)
    U = np.rint(s.astype(np.float32) * np.float32(w) * np.float32(256.0)).astype(np.int64)
    V = np.rint(t.astype(np.float32) * np.float32(h) * np.float32(256.0)).astype(np.int64)
    U, V = U - 128, V - 128
    a, b = (U & 255)[..., None], (V & 255)[..., None]
    (i0, _), (i1, _) = _wrap(U >> 8, w, ws), _wrap((U >> 8) + 1, w, ws)
    (j0, _), (j1, _) = _wrap(V >> 8, h, wt), _wrap((V >> 8) + 1, h, wt)
    h0 = (k8[j0, i0] * (256 - a) + k8[j0, i1] * a + 128) >> 8
    h1 = (k8[j1, i0] * (256 - a) + k8[j1, i1] * a + 128) >> 8
    return ((h0 * (256 - b) + h1 * b + 128) >> 8) / 255.0


_COMPARE = (np.less, np.equal, np.less_equal, np.greater, np.not_equal, np.greater_equal)


def compare(r: np.ndarray, d: np.ndarray, func: int) -> np.ndarray:
    """1.0 where the depth comparison (GL 2.1 section 3.8.14) of reference r with texel
    depth d passes, else 0.0; func 0-7: NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL,
    GEQUAL, ALWAYS."""
    r, d = np.broadcast_arrays(np.asarray(r, np.float64), np.asarray(d, np.float64))
    if func == 0 or func == 7:
        return np.full(r.shape, float(func == 7))
    return _COMPARE[func - 1](r, d).astype(np.float64)


def _level(texels, levels, p, k, linear, s, t, r=None):
    off, w, h = (int(v) for v in levels[k])
    img = texels[off:off + w * h].reshape(h, w, 4).astype(np.float64)
    if p[TP["FIXED"]] != 0 and linear:
        return _fixed_level(img, w, h, int(p[TP["WRAP_S"]]), int(p[TP["WRAP_T"]]), linear, s, t)
    border = p[TP["BORDER"]:TP["BORDER"] + 4]
    func = int(p[TP["COMPARE"]]) - 1

    def tex(j, oj, i, oi):
        v = np.where((oi | oj)[..., None], border, img[j, i])
        if func >= 0:        # compare each texel read (or the border) with r: 1 or 0
            v = np.repeat(compare(r, v[..., 0], func)[..., None], 4, -1)
        return v
    ws, wt = int(p[TP["WRAP_S"]]), int(p[TP["WRAP_T"]])
    if ws == 1:
        s = np.clip(s, 0.0, 1.0)
    if wt == 1:
        t = np.clip(t, 0.0, 1.0)
    u = s * w
    v = t * h
    if not linear:
        i, oi = _wrap(np.floor(u).astype(np.int64), w, 2 if ws == 1 else ws)
        j, oj = _wrap(np.floor(v).astype(np.int64), h, 2 if wt == 1 else wt)
        return tex(j, oj, i, oi)
    u, v = u - 0.5, v - 0.5
    i0f, j0f = np.floor(u), np.floor(v)
    a, b = (u - i0f)[..., None], (v - j0f)[..., None]
    i0, j0 = i0f.astype(np.int64), j0f.astype(np.int64)
    (i0, oi0), (i1, oi1) = _wrap(i0, w, ws), _wrap(i0 + 1, w, ws)
    (j0, oj0), (j1, oj1) = _wrap(j0, h, wt), _wrap(j0 + 1, h, wt)
    return ((1 - a) * (1 - b) * tex(j0, oj0, i0, oi0) + a * (1 - b) * tex(j0, oj0, i1, oi1)
            + (1 - a) * b * tex(j1, oj1, i0, oi0) + a * b * tex(j1, oj1, i1, oi1))


def sample(texels: np.ndarray, levels: np.ndarray, p: np.ndarray, s: ArrayLike, t: ArrayLike,
           lam: ArrayLike, r: ArrayLike = 0.0) -> np.ndarray:
    """RGBA (..., 4) float64 at texture coordinates (s, t) with level of detail ``lam``
    (before bias; -inf: magnify) for the packed texture (``image.pack``). A depth texture
    (``TP["DEPTH"]``) with compare mode on compares r, clamped to [0, 1], with every texel
    it reads before filtering; a depth texture's value v comes back as its depth texture
    mode says: LUMINANCE (v, v, v, 1), INTENSITY (v, v, v, v), ALPHA (0, 0, 0, v)."""
    s, t, lam, r = np.broadcast_arrays(*(np.asarray(a, np.float64) for a in (s, t, lam, r)))
    out = np.zeros(s.shape + (4,))
    if p[TP["ENABLED"]] == 0:
        return out
    depth = int(p[TP["DEPTH"]])
    if depth:
        v = _filtered(texels, levels, p, s.ravel(), t.ravel(), lam.ravel(),
                      np.clip(r.ravel(), 0.0, 1.0))[:, 0].reshape(s.shape)
        out[..., 0] = out[..., 1] = out[..., 2] = v if depth < 3 else 0.0
        out[..., 3] = 1.0 if depth == 1 else v
        return out
    return _filtered(texels, levels, p, s.ravel(), t.ravel(), lam.ravel(),
                     r.ravel()).reshape(s.shape + (4,))


def _filtered(texels, levels, p, s, t, lam, r):
    """RGBA (n, 4) of the packed texture at (n,) coordinates, filtered."""
    out = np.zeros(s.shape + (4,))
    minf, magf = int(p[TP["MIN"]]), int(p[TP["MAG"]])
    base, last = int(p[TP["BASE"]]), int(p[TP["LAST"]])
    lam = np.clip(lam + p[TP["BIAS"]], p[TP["MIN_LOD"]], p[TP["MAX_LOD"]])
    mag = lam <= 0.0
    out[mag] = _level(texels, levels, p, base, magf == 1, s[mag], t[mag], r[mag])
    m = ~mag
    sm, tm, lm, rm = s[m], t[m], lam[m], r[m]
    if minf in (0, 1):
        out[m] = _level(texels, levels, p, base, minf == 1, sm, tm, rm)
        return out
    linear = minf in (3, 5)
    res = np.zeros(sm.shape + (4,))
    if minf in (2, 3):                                      # *_MIPMAP_NEAREST
        d = np.floor(lm + 0.5).astype(np.int64)
        d = np.minimum(base + d, last)
        for k in np.unique(d):
            sel = d == k
            res[sel] = _level(texels, levels, p, k, linear, sm[sel], tm[sel], rm[sel])
    else:                                                   # *_MIPMAP_LINEAR
        fl = np.floor(lm)
        d1 = np.minimum(base + fl.astype(np.int64), last)
        f = np.where(d1 >= last, 0.0, lm - fl)[..., None]
        for k in np.unique(d1):
            sel = d1 == k
            t1 = _level(texels, levels, p, k, linear, sm[sel], tm[sel], rm[sel])
            k2 = min(k + 1, last)
            t2 = _level(texels, levels, p, k2, linear, sm[sel], tm[sel], rm[sel])
            if p[TP["FIXED"]] != 0:
                f8 = np.rint(f[sel] * 256.0).astype(np.int64)
                a1, a2 = np.rint(t1 * 255.0).astype(np.int64), np.rint(t2 * 255.0).astype(np.int64)
                res[sel] = ((a1 * (256 - f8) + a2 * f8 + 128) >> 8) / 255.0
            else:
                res[sel] = (1 - f[sel]) * t1 + f[sel] * t2
    out[m] = res
    return out


def tex_env(cf: np.ndarray, ct: np.ndarray, p: np.ndarray,
            cp: np.ndarray | None = None) -> np.ndarray:
    """The texture environment (GL 2.1 table 3.22): fragment colour ``cf`` (the previous
    unit's result; unit 0: the primary colour) and texture colour ``ct`` (..., 4) RGBA ->
    (..., 4), by the packed base format and mode. ``cp``: the primary colour that
    GL_COMBINE's PRIMARY_COLOR reads (None: ``cf``, as on one unit)."""
    cf, ct = np.asarray(cf, np.float64), np.asarray(ct, np.float64)
    fmt, env = int(p[TP["FORMAT"]]), int(p[TP["ENV"]])
    cc = p[TP["ENV_COLOR"]:TP["ENV_COLOR"] + 4]
    Cf, Af, Ct, At = cf[..., :3], cf[..., 3:], ct[..., :3], ct[..., 3:]
    has_rgb, has_a = fmt != 0, fmt in (0, 2, 3, 5)
    C, A = Cf, Af
    if env == 5:
        return combine(cf, ct, p, cp)
    if env == 1:                                            # REPLACE
        C = Ct if has_rgb else Cf
        A = At if has_a else Af
    elif env == 0:                                          # MODULATE
        C = Cf * Ct if has_rgb else Cf
        A = Af * At if has_a else Af
    elif env == 2:                                          # DECAL (RGB, RGBA only)
        if fmt == 4:
            C = Ct
        elif fmt == 5:
            C = Cf + At * (Ct - Cf)                         # Cf (1 - At) + Ct At, as a lerp
    elif env == 3:                                          # BLEND: Cf (1 - Ct) + Cc Ct
        C = Cf + Ct * (cc[:3] - Cf) if has_rgb else Cf
        A = (Af + At * (cc[3] - Af)) if fmt == 3 else (Af * At if has_a else Af)
    elif env == 4:                                          # ADD
        C = Cf + Ct if has_rgb else Cf
        A = (Af + At) if fmt == 3 else (Af * At if has_a else Af)
    return np.clip(np.concatenate([np.broadcast_to(C, cf.shape[:-1] + (3,)),
                                   np.broadcast_to(A, cf.shape[:-1] + (1,))], -1), 0.0, 1.0)


_FUNCS = (lambda a0, a1, a2: a0, lambda a0, a1, a2: a0 * a1, lambda a0, a1, a2: a0 + a1,
          lambda a0, a1, a2: a0 + a1 - 0.5, lambda a0, a1, a2: a0 * a2 + a1 * (1 - a2),
          lambda a0, a1, a2: a0 - a1)


def combine(cf: np.ndarray, ct: np.ndarray, p: np.ndarray,
            cp: np.ndarray | None = None) -> np.ndarray:
    """GL_COMBINE (GL 2.1 section 3.8.13, tables 3.24-3.26) of fragment colour ``cf`` (the
    previous unit's result) and texture colour ``ct`` (..., 4): each combiner's three
    arguments are a source (TEXTURE, CONSTANT, PRIMARY_COLOR ``cp``, None: ``cf`` as on one
    unit, PREVIOUS ``cf``) through
    an operand (its colour, 1 - colour, its alpha, 1 - alpha); the function of table 3.24
    (or DOT3: 4 sum (x0 - 1/2)(x1 - 1/2) in every RGB component, and alpha for DOT3_RGBA),
    times the scale, clamped to [0, 1]."""
    cp = cf if cp is None else cp
    cf, ct, cp = np.broadcast_arrays(np.asarray(cf, np.float64), np.asarray(ct, np.float64),
                                     np.asarray(cp, np.float64))
    cc = np.broadcast_to(p[TP["ENV_COLOR"]:TP["ENV_COLOR"] + 4], cf.shape)
    sources = (ct, cc, cp, cf)

    def arg(i, alpha):
        src = sources[int(p[(TP["SRC_ALPHA"] if alpha else TP["SRC_RGB"]) + i])]
        op = int(p[(TP["OP_ALPHA"] if alpha else TP["OP_RGB"]) + i])
        x = src[..., 3:] if op >= 2 or alpha else src[..., :3]
        x = np.broadcast_to(x, cf.shape[:-1] + ((1,) if alpha else (3,)))
        return 1.0 - x if op in (1, 3) else x
    frgb, fa = int(p[TP["COMBINE_RGB"]]), int(p[TP["COMBINE_ALPHA"]])
    if frgb >= 6:
        d = 4.0 * np.sum((arg(0, False) - 0.5) * (arg(1, False) - 0.5), -1, keepdims=True)
        C = np.repeat(d, 3, -1)
    else:
        C = _FUNCS[frgb](arg(0, False), arg(1, False), arg(2, False))
    C = C * p[TP["RGB_SCALE"]]
    if frgb == 7:
        A = C[..., :1]
    else:
        A = _FUNCS[fa](arg(0, True), arg(1, True), arg(2, True)) * p[TP["ALPHA_SCALE"]]
    return np.clip(np.concatenate([C, A], -1), 0.0, 1.0)


def tex_units(cp: np.ndarray, cts: Sequence[np.ndarray],
              params: Sequence[np.ndarray]) -> np.ndarray:
    """The texture units in order (GL 2.1 section 3.8.16): primary colour ``cp`` (..., 4)
    clamped to [0, 1], then each unit k whose ``params[k]`` packs a texture combines the
    result so far (PREVIOUS) with its texel ``cts[k]`` (..., 4) by its environment;
    units that pack no texture pass the colour on. params (U, TP_WIDTH) -> (..., 4)."""
    cp = np.clip(np.asarray(cp, np.float64), 0.0, 1.0)
    c = cp
    for ct, p in zip(cts, params):
        if p[TP["ENABLED"]] != 0.0:
            c = tex_env(c, ct, p, cp)
    return c
