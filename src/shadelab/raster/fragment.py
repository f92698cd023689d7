"""The fragment stage: every pixel a draw owns, through OpenGL's per-fragment operations.

A draw reaches this stage with a visibility buffer (which triangle owns each
pixel, from ``kernels.rasterize``) and either plane equations of the colours
(flat and Gouraud shading, ``planes.setup_planes``) or colours already lit per
pixel (Phong shading, ``planes.gather_planes`` then ``shadelab.lighting``).
Each owned pixel then goes through :func:`fragment`, which applies the
operations in the order OpenGL 1.x defines (:data:`FRAGMENT_OPS`).

Depth is tested while rasterizing (the nearest fragment owns the pixel), which
is the same as testing it here for as long as no earlier operation discards
fragments. Draws whose result depends on every fragment in order (blending, the
alpha and stencil tests, colour masks) go through ``ordered.py`` instead, which
shades each fragment with :func:`shade_pixel` and hands it to ``ops.apply``.
"""

from __future__ import annotations

import math

import numpy as np

from ..jit import borrowed, kernel, threaded
from ..lighting.kernels import atmosphere_factor, overflow3
from ..lighting.packing import ATM_COLOR, ATM_MODE, ATM_RADIAL
from ..texture.kernels import lod as _lod
from ..texture.image import TP
from ..texture.kernels import sample_r as _sample_r
from ..texture.kernels import tex_env, tex_env_unit
from .planes import (K_ALPHA, K_EX, K_EY, K_FOG, K_Q, K_R, K_S, K_SECONDARY, K_T, K_W, plane_at,
                     plane_y)

__all__ = ["FRAGMENT_OPS", "IMPLEMENTED_OPS", "fragment", "resolve", "resolve_untextured", "scatter",
           "pixel_texcoords", "fragment_texcoords", "shade_pixel", "sum_and_fog", "texture_units", "any_unit",
           "quad_memo"]

_COMPARE = TP["COMPARE"]      # the packed texture's depth compare (0: off)
_ENABLED, _BASE, _PROJ = TP["ENABLED"], TP["BASE"], TP["PROJ"]
_MIN, _MAG = TP["MIN"], TP["MAG"]

FRAGMENT_OPS = ("texture", "color sum", "fog", "alpha test", "stencil", "depth", "blend", "masks")
"""The per-fragment operations in OpenGL's order (glspec 1.5, sections 3.8-4.1)."""

IMPLEMENTED_OPS = FRAGMENT_OPS
"""Those the pipeline performs: texture, colour sum and fog here (:func:`fragment`), the
rest in ``ops.py`` (the ordered path, ``ordered.py``; the fast path's depth test is the
rasterizer's). Texturing is done for flat and Gouraud shading (``resolve`` and the
ordered path) and for Phong's ``scatter`` (the texels looked up at the coordinates of
:func:`pixel_texcoords`) and Phong's ordered path (those of :func:`fragment_texcoords`)."""


@kernel(inline=True)
def fragment(r, g, b, sr, sg, sb, a, fog_z, fog_radial, overflow, atm, textured, tr, tg, tb, ta,
             tp):
    """One fragment: primary (r, g, b) and secondary (sr, sg, sb) colour, alpha
    ``a``, eye-plane distance ``fog_z`` and eye distance ``fog_radial`` (eye
    units) -> the (r, g, b, a) written to the colour buffer.

    ``overflow`` is the lecture's overflow policy (``packing.OVERFLOW_*``;
    OpenGL clamps); ``atm`` the packed fog or depth cue (mode 0: none). With
    ``textured``, (tr, tg, tb, ta) is the filtered texel and ``tp`` the packed
    texture (``shadelab.texture.pack``) whose environment combines it with the
    primary colour, clamped to [0, 1] first as OpenGL's colours are.
    """
    # texture: the environment (GL 2.1 table 3.22) on the primary colour; the
    # separate specular colour is added after it (colour sum)
    if textured:
        r, g, b, a = tex_env(min(max(r, 0.0), 1.0), min(max(g, 0.0), 1.0),
                             min(max(b, 0.0), 1.0), min(max(a, 0.0), 1.0), tr, tg, tb, ta, tp)
    return sum_and_fog(r, g, b, sr, sg, sb, a, fog_z, fog_radial, overflow, atm)


@kernel(inline=True)
def sum_and_fog(r, g, b, sr, sg, sb, a, fog_z, fog_radial, overflow, atm):
    """The operations after texturing that :func:`fragment` applies: colour sum with the
    overflow policy, then fog or depth cue -> (r, g, b, a), alpha clamped to [0, 1]."""
    # colour sum (the separate specular colour added after interpolation), then overflow
    r, g, b = overflow3(r + sr, g + sg, b + sb, overflow)
    # fog / depth cue: the lecture's I' = s I + (1 - s) I_dc, one formula for every renderer
    if atm[ATM_MODE] != 0.0:
        s = atmosphere_factor(fog_z, fog_radial, atm)
        r = s * r + (1.0 - s) * atm[ATM_COLOR]
        g = s * g + (1.0 - s) * atm[ATM_COLOR + 1]
        b = s * b + (1.0 - s) * atm[ATM_COLOR + 2]
    # alpha test, stencil, depth, blend, masks: ops.apply (ordered path) or, for an
    # opaque draw, the rasterizer's depth test and a plain write (see the module)
    return r, g, b, min(max(a, 0.0), 1.0)


@kernel(inline=True)
def _background(out, alpha, y, x, has_alpha, bg0, bg1, bg2, bg3):
    """A pixel no fragment of the draw reached, when the draw fills the background."""
    out[y, x, 0] = bg0
    out[y, x, 1] = bg1
    out[y, x, 2] = bg2
    if has_alpha:
        alpha[y, x] = bg3


@threaded
def resolve(lo, hi, tri, tri_offset, slot, coef, ctri, flat, use_secondary, use_alpha,
            alpha_value, overflow, atm, texels, levels, tp, y0, fill, background, out, alpha):
    """Flat and Gouraud shading (:func:`_resolve_rows` with the texture stage where
    ``tp`` enables a unit; :func:`resolve_untextured` for draws with none)."""
    _resolve_rows(lo, hi, tri, tri_offset, slot, coef, ctri, flat, use_secondary, use_alpha,
                  alpha_value, overflow, atm, texels, levels, tp, y0, fill, background, out,
                  alpha, any_unit(tp))


@threaded
def resolve_untextured(lo, hi, tri, tri_offset, slot, coef, ctri, flat, use_secondary,
                       use_alpha, alpha_value, overflow, atm, texels, levels, tp, y0, fill,
                       background, out, alpha):
    """:func:`resolve` for a draw that enables no texture unit (``tp`` packs none; it
    and the texel arrays are not read): the same pixels from code compiled without the
    texture stage (its constant ``textured=False`` prunes it before typing), so that an
    untextured program compiles in 8 s what took 20."""
    _resolve_rows(lo, hi, tri, tri_offset, slot, coef, ctri, flat, use_secondary, use_alpha,
                  alpha_value, overflow, atm, texels, levels, tp, y0, fill, background, out,
                  alpha, False)


@kernel(inline=True)
def _resolve_rows(lo, hi, tri, tri_offset, slot, coef, ctri, flat, use_secondary, use_alpha,
                  alpha_value, overflow, atm, texels, levels, tp, y0, fill, background, out,
                  alpha, textured):
    """Flat and Gouraud shading: every pixel this draw owns, its attributes from the
    plane equations ``coef`` (k, N_ATTR, 3) of its triangle (row ``slot[t]``),
    through :func:`fragment` into ``out`` (H, W, 3) and ``alpha`` (H, W) float32
    (or (0, 0): no alpha kept).

    ``flat`` or ``ctri[slot] != 0``: colours are the planes' constants. Without
    ``use_secondary`` the secondary colour is 0; without ``use_alpha`` every
    pixel's alpha is ``alpha_value``. Radial fog (``atm[ATM_RADIAL]``) reads the
    eye distance from the planes K_EX, K_EY, K_FOG, other fog K_FOG alone. Called
    as ``resolve(y1 - y0, tri, ..., y0, ...)``: rows y0 <= y < y1 on threads; with
    ``fill`` (pass y0 = 0, y1 = H) pixels the draw does not own get
    ``background`` (4,) float64 (RGB, then alpha).

    Texturing: ``tp`` (U, TP_WIDTH) the packed texture units drawn, in unit order
    (``texture.image.pack_units``; row 0 packing no texture: untextured), unit k's
    coordinates from the planes K_S + 4 k, K_T + 4 k (divided by K_Q + 4 k when its
    PROJ slot is set), the level of detail from their differences over the pixel's 2x2
    quad (:func:`_texcoords`), where ``textured`` (whether ``tp`` enables a unit; a
    constant False leaves the texture stage out of the compiled code).
    """
    H, W = tri.shape
    m = slot.shape[0]
    has_alpha = alpha.shape[0] != 0
    use_fog = atm[ATM_MODE] != 0.0
    radial = atm[ATM_RADIAL] != 0.0
    bg0, bg1, bg2 = np.float32(background[0]), np.float32(background[1]), np.float32(background[2])
    bg3 = np.float32(background[3])
    # views without reference counts (the arguments outlive the call): the texture
    # stage's calls would otherwise count references to each array they are passed,
    # atomically, on every pixel, which cost more than the sampling on two threads
    coef_v, ctri_v, atm_v = borrowed(coef), borrowed(ctri), borrowed(atm)
    texels_v, levels_v, tp_v = borrowed(texels), borrowed(levels), borrowed(tp)
    memo = quad_memo(tp)
    memo_v = borrowed(memo)
    # most frames have no texture, secondary colour or fog: a body of a fifth the size
    plain = not textured and not use_fog and not use_secondary
    for y in range(y0 + lo, y0 + hi):
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t < 0 or t >= m:
                if fill:
                    _background(out, alpha, y, x, has_alpha, bg0, bg1, bg2, bg3)
                continue
            if plain:
                r, g, b, a = _plain_pixel(coef_v, slot[t], x, y, H, flat, ctri_v, use_alpha,
                                          alpha_value, overflow)
            else:
                r, g, b, a = shade_pixel(coef_v, slot[t], x, y, H, flat, ctri_v, use_secondary,
                                         use_alpha, alpha_value, overflow, atm_v, use_fog,
                                         radial, textured, texels_v, levels_v, tp_v, memo_v)
            out[y, x, 0] = r
            out[y, x, 1] = g
            out[y, x, 2] = b
            if has_alpha:
                alpha[y, x] = a


@kernel(inline=True)
def _plain_pixel(coef, t, x, y, H, flat, ctri, use_alpha, alpha_value, overflow):
    """:func:`shade_pixel` of a pixel without texture, secondary colour or fog: the same
    arithmetic with none of the branches and calls those need."""
    zero = np.float32(0.0)
    xf = np.float32(x)
    yf = plane_y(H, y)
    if flat or ctri[t] != 0:
        r, g, b = coef[t, 0, 0], coef[t, 1, 0], coef[t, 2, 0]
        a = coef[t, K_ALPHA, 0] if use_alpha else alpha_value
    else:
        inv = np.float32(1.0) / plane_at(coef, t, K_W, xf, yf)
        r = plane_at(coef, t, 0, xf, yf) * inv
        g = plane_at(coef, t, 1, xf, yf) * inv
        b = plane_at(coef, t, 2, xf, yf) * inv
        a = plane_at(coef, t, K_ALPHA, xf, yf) * inv if use_alpha else alpha_value
    r, g, b = overflow3(r + zero, g + zero, b + zero, overflow)     # sum_and_fog's
    return r, g, b, min(max(a, 0.0), 1.0)


@kernel(inline=True)
def shade_pixel(coef, t, x, y, H, flat, ctri, use_secondary, use_alpha, alpha_value, overflow,
                atm, use_fog, radial, textured, texels, levels, tp, memo):
    """The (r, g, b, a) of pixel (x, y) of the triangle in plane-table row ``t``: its
    attributes from the planes, the texture units in order (:func:`texture_units`), then
    :func:`fragment` (colour sum, fog). The arguments are :func:`resolve`'s, ``memo`` a
    :func:`quad_memo` of ``tp`` kept over the pixels of one call; the ordered path
    (``ordered.py``) shades its fragments with it too."""
    one = np.float32(1.0)
    zero = np.float32(0.0)
    xf = np.float32(x)
    yf = plane_y(H, y)
    const = flat or ctri[t] != 0
    # 1/W: for anything interpolated (a flat, fog-free pixel needs none)
    inv = one / plane_at(coef, t, K_W, xf, yf) if not const or use_fog else one
    if const:
        r, g, b = coef[t, 0, 0], coef[t, 1, 0], coef[t, 2, 0]
    else:
        r = plane_at(coef, t, 0, xf, yf) * inv
        g = plane_at(coef, t, 1, xf, yf) * inv
        b = plane_at(coef, t, 2, xf, yf) * inv
    sr = sg = sb = zero
    if use_secondary:
        k = K_SECONDARY
        if const:
            sr, sg, sb = coef[t, k, 0], coef[t, k + 1, 0], coef[t, k + 2, 0]
        else:
            sr = plane_at(coef, t, k, xf, yf) * inv
            sg = plane_at(coef, t, k + 1, xf, yf) * inv
            sb = plane_at(coef, t, k + 2, xf, yf) * inv
    if not use_alpha:
        a = alpha_value
    elif const:
        a = coef[t, K_ALPHA, 0]
    else:
        a = plane_at(coef, t, K_ALPHA, xf, yf) * inv
    fz = fr = 0.0
    if use_fog:
        fz = np.float64(plane_at(coef, t, K_FOG, xf, yf) * inv)
        if radial:
            ex = np.float64(plane_at(coef, t, K_EX, xf, yf) * inv)
            ey = np.float64(plane_at(coef, t, K_EY, xf, yf) * inv)
            fr = math.sqrt(ex * ex + ey * ey + fz * fz)
    if textured:
        r, g, b, a = texture_units(r, g, b, a, coef, t, x, y, H, texels, levels, tp, memo)
    return sum_and_fog(r, g, b, sr, sg, sb, a, fz, fr, overflow, atm)


@kernel(inline=True)
def any_unit(tp):
    """Whether some row of the packed units ``tp`` (U, TP_WIDTH) packs a texture."""
    for u in range(tp.shape[0]):
        if tp[u, _ENABLED] != 0.0:
            return True
    return False


@kernel(inline=True)
def quad_memo(tp):
    """A memo for :func:`texture_units` over the pixels of one call: per unit of ``tp``
    (U, TP_WIDTH) the last 2x2 quad whose derivatives were taken (U, 10) float64, keyed by
    nothing yet."""
    memo = np.empty((tp.shape[0], 10), np.float64)
    for u in range(tp.shape[0]):    # a loop: an array expression would be a parfor in the
        memo[u, 0] = -1.0           # threaded kernels, a nested parallel region
    return memo


@kernel(inline="llvm")
def texture_units(r, g, b, a, coef, t, x, y, H, texels, levels, tp, memo):
    """The texture stage (GL 2.1 section 3.8.16) of pixel (x, y) of plane-table row ``t``:
    the primary colour (r, g, b, a), clamped to [0, 1], through each unit of ``tp``
    (U, TP_WIDTH) in order, unit k's texel sampled at its coordinates (planes K_S + 4 k
    ...) and combined by its environment with the result so far (PREVIOUS) and the
    primary colour (PRIMARY_COLOR) -> RGBA in [0, 1]. A row packing no texture passes
    the colour on. ``memo``: a :func:`quad_memo` of ``tp`` (see :func:`_texcoords`)."""
    pr, pg, pb, pa = (min(max(r, 0.0), 1.0), min(max(g, 0.0), 1.0), min(max(b, 0.0), 1.0),
                      min(max(a, 0.0), 1.0))
    cr, cg, cb, ca = pr, pg, pb, pa
    for u in range(tp.shape[0]):
        p = tp[u]
        if p[_ENABLED] == 0.0:
            continue
        ks = K_S + 4 * u
        use_q = p[_PROJ] != 0.0
        b0 = int(p[_BASE])
        minf = p[_MIN]
        # the filter depends on the level of detail only through mipmaps, or through the
        # choice of a minification filter unlike the magnification one
        need_lod = minf >= 2.0 or minf != p[_MAG]
        ts, tt, lam = _texcoords(coef, t, x, y, H, use_q, np.float64(levels[b0, 1]),
                                 np.float64(levels[b0, 2]), ks, need_lod, memo, u)
        rr = 0.0
        if p[_COMPARE] != 0.0:          # a depth texture's compare: r (divided by q)
            rr = _r(coef, t, use_q, np.float32(x), plane_y(H, y), ks)
        tr, tg, tb, ta = _sample_r(texels, levels, p, ts, tt, rr, lam)
        cr, cg, cb, ca = tex_env_unit(cr, cg, cb, ca, pr, pg, pb, pa, tr, tg, tb, ta, p)
    return cr, cg, cb, ca


@kernel(inline="llvm")
def _r(coef, t, use_q, xf, yf, ks):
    """Perspective-correct r (divided by q) of the unit whose s is plane row ``ks``, at
    pixel (xf, yf) of triangle row t, float32."""
    inv = np.float32(1.0) / plane_at(coef, t, K_W, xf, yf)
    r = plane_at(coef, t, ks + (K_R - K_S), xf, yf) * inv
    if use_q:
        r = r / (plane_at(coef, t, ks + (K_Q - K_S), xf, yf) * inv)
    return np.float64(r)


@kernel(inline="llvm")
def _st(coef, t, use_q, xf, yf, ks):
    """Perspective-correct (s, t) of the unit whose s is plane row ``ks``, at pixel
    (xf, yf) of triangle row t, float32 as llvmpipe."""
    inv = np.float32(1.0) / plane_at(coef, t, K_W, xf, yf)
    s = plane_at(coef, t, ks, xf, yf) * inv
    tt = plane_at(coef, t, ks + (K_T - K_S), xf, yf) * inv
    if use_q:
        q = plane_at(coef, t, ks + (K_Q - K_S), xf, yf) * inv
        s, tt = s / q, tt / q
    return s, tt


@kernel(inline="llvm")
def _texcoords(coef, t, x, y, H, use_q, tw, th, ks, need_lod, memo, u):
    """Texture coordinates (s, t) of the unit whose s is plane row ``ks`` at pixel (x, y)
    and the level of detail of its 2x2 quad: llvmpipe shades pixels in quads aligned in
    memory (row 0 at the top), and takes the derivatives as differences from the quad's
    top-left pixel, with the plane of the triangle being shaded evaluated at all four
    (tw, th: base level size). Without ``need_lod`` the level of detail is 0 (unused).

    ``memo[u]`` keeps the last quad's (qx, qy, t, s0, t0, sx, tx, sy, ty, lambda): the
    next pixel of the same quad and triangle (the right one of a pair) reuses them, and a
    pixel at one of the three corners evaluated takes its own (s, t) from them, the same
    float32 values as evaluated again."""
    yd = (H - 1) - y                              # llvmpipe's row (0 at the top)
    if not need_lod:
        s, tt = _st(coef, t, use_q, np.float32(x), np.float32(yd), ks)
        return np.float64(s), np.float64(tt), 0.0
    qx = x - (x & 1)
    qy = yd & ~1                                  # the quad's top row
    if memo[u, 0] == qx and memo[u, 1] == qy and memo[u, 2] == t:
        s0, t0 = np.float32(memo[u, 3]), np.float32(memo[u, 4])
        sx, tx = np.float32(memo[u, 5]), np.float32(memo[u, 6])
        sy, ty = np.float32(memo[u, 7]), np.float32(memo[u, 8])
        lam = memo[u, 9]
    else:
        s0, t0 = _st(coef, t, use_q, np.float32(qx), np.float32(qy), ks)
        sx, tx = _st(coef, t, use_q, np.float32(qx + 1), np.float32(qy), ks)
        sy, ty = _st(coef, t, use_q, np.float32(qx), np.float32(qy + 1), ks)
        fw, fh = np.float32(tw), np.float32(th)
        lam = _lod(np.float64((sx - s0) * fw), np.float64((tx - t0) * fh),
                   np.float64((sy - s0) * fw), np.float64((ty - t0) * fh))
        memo[u, 0], memo[u, 1], memo[u, 2] = qx, qy, t
        memo[u, 3], memo[u, 4], memo[u, 5], memo[u, 6] = s0, t0, sx, tx
        memo[u, 7], memo[u, 8], memo[u, 9] = sy, ty, lam
    if yd == qy:
        s, tt = (s0, t0) if x == qx else (sx, tx)
    elif x == qx:
        s, tt = sy, ty
    else:
        s, tt = _st(coef, t, use_q, np.float32(x), np.float32(yd), ks)
    return np.float64(s), np.float64(tt), lam


@threaded
def pixel_texcoords(y_lo, y_hi, tri, tri_offset, m, slot, coef, use_q, tw, th, row_start, stx,
                    face):
    """Per-pixel texture coordinates for Phong shading, packed row by row as
    ``gather_planes`` packs the pixels: ``stx`` (k, 7) float64 rows (s, t, lambda,
    ds/dx, dt/dx, ds/dy, dt/dy) with lambda and the differences as :func:`_texcoords`
    takes them (lambda for a base level of tw x th texels; the differences per pixel,
    unscaled, for maps of other sizes), ``face`` (k,) int64 the drawn triangle of
    each pixel. ``pixel_texcoords(H, tri, ...)``: rows ``y_lo <= y < y_hi`` on threads."""
    H, W = tri.shape
    fw, fh = np.float32(tw), np.float32(th)
    coef_v, stx_v = borrowed(coef), borrowed(stx)     # no reference counts per call (see resolve)
    for y in range(y_lo, y_hi):
        k = row_start[y]
        for x in range(W):
            t0 = tri[y, x] - tri_offset
            if t0 < 0 or t0 >= m:
                continue
            _stx_at(coef_v, slot[t0], use_q, x, y, H, fw, fh, stx_v, k)
            face[k] = t0
            k += 1


@kernel
def fragment_texcoords(frag_xy, frag_t, slot, coef, use_q, tw, th, H, stx, face):
    """:func:`pixel_texcoords` for a list of fragments (Phong shading's ordered path):
    ``frag_xy`` (k, 2) int64 window pixels, ``frag_t`` (k,) int64 their triangles,
    ``H`` the buffer height; ``stx`` (k, 7) and ``face`` (k,) as there."""
    fw, fh = np.float32(tw), np.float32(th)
    for k in range(frag_t.shape[0]):
        t0 = frag_t[k]
        _stx_at(coef, slot[t0], use_q, frag_xy[k, 0], frag_xy[k, 1], H, fw, fh, stx, k)
        face[k] = t0


@kernel(inline=True)
def _stx_at(coef, t, use_q, x, y, H, fw, fh, stx, k):
    """Row k of ``stx``: (s, t, lambda, ds/dx, dt/dx, ds/dy, dt/dy) at pixel (x, y) of
    triangle row t, the differences over the pixel's 2x2 quad as :func:`_texcoords`."""
    yd = (H - 1) - y                              # llvmpipe's row (0 at the top)
    s, tt = _st(coef, t, use_q, np.float32(x), np.float32(yd), K_S)
    qx = x - (x & 1)
    qy = yd & ~1
    s0, t00 = _st(coef, t, use_q, np.float32(qx), np.float32(qy), K_S)
    sx, tx = _st(coef, t, use_q, np.float32(qx + 1), np.float32(qy), K_S)
    sy, ty = _st(coef, t, use_q, np.float32(qx), np.float32(qy + 1), K_S)
    stx[k, 0] = np.float64(s)
    stx[k, 1] = np.float64(tt)
    stx[k, 2] = _lod(np.float64((sx - s0) * fw), np.float64((tx - t00) * fh),
                     np.float64((sy - s0) * fw), np.float64((ty - t00) * fh))
    stx[k, 3] = np.float64(sx - s0)
    stx[k, 4] = np.float64(tx - t00)
    stx[k, 5] = np.float64(sy - s0)
    stx[k, 6] = np.float64(ty - t00)


@threaded
def scatter(y_lo, y_hi, tri, tri_offset, m, row_start, Pc, cp, cs, alpha_value, overflow, atm,
            texel, tp, fill, background, out, alpha):
    """Phong shading: the pixels lit one by one (``cp``, ``cs`` (k, 3) primary and
    secondary, eye positions ``Pc`` (k, 3), packed row by row from ``row_start``)
    through :func:`fragment` into ``out`` and ``alpha``; with ``fill`` the pixels
    the draw does not own get ``background`` (RGB, alpha). ``texel`` (k, 4) float64:
    each pixel's filtered texel, combined by the environment of the packed texture
    ``tp`` (``texel`` (0, 4): untextured). ``scatter(H, tri, ...)``: rows
    ``y_lo <= y < y_hi`` on threads."""
    H, W = tri.shape
    has_alpha = alpha.shape[0] != 0
    textured = texel.shape[0] != 0
    bg0, bg1, bg2 = np.float32(background[0]), np.float32(background[1]), np.float32(background[2])
    bg3 = np.float32(background[3])
    tr = tg = tb = ta = 0.0
    atm_v, tp_v = borrowed(atm), borrowed(tp)       # no reference counts per call (see resolve)
    for y in range(y_lo, y_hi):
        k = row_start[y]
        for x in range(W):
            t = tri[y, x] - tri_offset
            if t < 0 or t >= m:
                if fill:
                    _background(out, alpha, y, x, has_alpha, bg0, bg1, bg2, bg3)
                continue
            ex, ey, ez = np.float64(Pc[k, 0]), np.float64(Pc[k, 1]), np.float64(Pc[k, 2])
            if textured:
                tr, tg, tb, ta = texel[k, 0], texel[k, 1], texel[k, 2], texel[k, 3]
            r, g, b, a = fragment(cp[k, 0], cp[k, 1], cp[k, 2], cs[k, 0], cs[k, 1], cs[k, 2],
                                  alpha_value, abs(ez), math.sqrt(ex * ex + ey * ey + ez * ez),
                                  overflow, atm_v, textured, tr, tg, tb, ta, tp_v)
            out[y, x, 0] = r
            out[y, x, 1] = g
            out[y, x, 2] = b
            if has_alpha:
                alpha[y, x] = a
            k += 1
