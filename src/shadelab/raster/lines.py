"""Points and lines: clipping, the window transform and rasterization as Mesa's llvmpipe does it.

:func:`draw` is the point-and-line twin of ``pipeline.draw``: the same
:class:`~shadelab.raster.pipeline.Geometry` and
:class:`~shadelab.raster.pipeline.DrawState`, with ``faces`` holding one
vertex per point or two per line segment. The stages:

1. **vertex colours**: each vertex a primitive uses is lit once by the one
   illumination model (``pipeline._light``, front material: points and lines
   have no back side), or takes its colour when lighting is off;
2. **clipping**: a point is kept whole when its vertex lies inside the clip
   volume and the enabled user clip planes and dropped otherwise; a segment is
   cut at the near and far planes, at a wide guard band on the side planes and
   at the user clip planes (``DrawState.clip_planes``), its colours, alpha and fog
   coordinate interpolated linearly in clip space at the new ends (OpenGL 2.1
   section 2.12); pixels outside the viewport and scissor box are never drawn;
3. **rasterization** (:func:`raster_prims`, primitives in submission order; a draw
   of :data:`RASTER_THREADS_MIN` or more runs bands of rows on threads, each band
   taking every primitive that reaches it, in order) as llvmpipe's
   ``lp_setup_line`` and ``lp_setup_point`` do:

   - a line becomes a parallelogram: for an x-major line (|dx| >= |dy|) the
     ends are moved along the line by up to half a pixel where GL's
     *diamond-exit* rule says the end pixel is (or is not) drawn, and the
     quad extends ``width / 2`` above and below the line (left and right for
     a y-major line); corners are snapped to 1/256 pixel and the quad is
     filled with the triangles' top-left rule at pixel centres (the kernel
     steps each edge's bound along the major axis as exact integers, a DDA,
     where the readable :func:`line_pixels` tests every pixel centre);
   - a point of size ``s`` (rounded to an integer, at least 1) covers the
     pixels whose centres lie in ``(x - s/2, x + s/2] x (y - s/2, y + s/2]``;
   - attributes along a line vary along its major axis only, as llvmpipe's
     float32 line planes: ``da/dx = (a1 - a2) / (x1 - x2)``, ``da/dy = 0`` for
     an x-major line (the other way round for a y-major one), anchored at the
     first end, perspective-correct through 1/w; a point's are its
     vertex's; flat shading takes the provoking vertex (the last of each
     segment);
   - line stipple: fragment ``k`` along the major axis from the start of a
     segment has stipple counter ``c = c0 + k``, drawn when bit
     ``(c / factor) mod 16`` of the pattern is set; the counter runs on along a
     strip or loop and restarts at each independent segment;
4. **fragments**: :func:`shadelab.raster.fragment.fragment` (colour sum, fog),
   then ``ops.apply`` (alpha, stencil and depth tests, blending, logic op,
   masks: the contract of ``raster/ops.py``) for every fragment in submission
   order, in one inline function (:func:`_put`).

With GL_POINT_SMOOTH a point covers the pixels whose centres lie within
``max(size, 2) / 2`` of it (the size not rounded), its alpha scaled as
llvmpipe's antialiased points do (:func:`smooth_point_coverage`).
With GL_LINE_SMOOTH a line covers the pixels whose centres lie within
``width / 2 + 1/2`` of it and within 1/2 beyond its ends, its alpha multiplied by
linear ramps one pixel wide across its edges and ends
(:func:`smooth_line_coverage`, measured on llvmpipe); blending makes that the
antialiasing, as programs use it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from ..jit import borrowed, kernel, threaded
from ..lighting.packing import ATM_MODE, ATM_RADIAL, OVERFLOW, OVERFLOW_CLAMP, SEPARATE_SPECULAR
from .fragment import fragment
from .ops import (FS_ALPHA_TEST, FS_BLEND, FS_COLOR_MASK, FS_DEPTH_FUNC, FS_DEPTH_TEST,
                  FS_DEPTH_WRITE, FS_LOGIC_OP, FS_STENCIL_TEST, apply, fragment_state, passes)

if TYPE_CHECKING:                 # for the annotations only (the modules import this one)
    from .pipeline import DrawState, Framebuffer, Geometry


__all__ = ["GUARD_BAND", "LINES", "N_LATTR", "POINTS", "RASTER_THREADS_MIN", "clip_lines",
           "clip_points", "draw", "line_pixels", "point_pixels", "stipple_counters"]

POINTS, LINES = 1, 2
GUARD_BAND = 8.0
"""Side planes clip at |x|, |y| <= GUARD_BAND * w; the viewport bounds the pixels."""

# per-vertex attributes the kernel interpolates
L_R, L_G, L_B, L_A, L_SR, L_SG, L_SB, L_FZ, L_EX, L_EY = range(10)
N_LATTR = 10

f32 = np.float32


# -- the readable reference: which pixels a point or a line covers -----------------------------

def point_pixels(x: float, y: float, size: float) -> list[tuple[int, int]]:
    """Pixels (ix, iy) covered by a non-smooth point at window (x, y) of ``size`` pixels,
    as llvmpipe draws it: size rounded half down to an integer (at least 1), pixel centres
    in ``(x - s/2, x + s/2]`` and ``(y - s/2, y + s/2]``, on the 1/256 pixel grid."""
    s = _point_size(size)
    fw = s * 256
    X0 = int(np.rint(f32(x) * f32(256))) - fw // 2
    Y0 = int(np.rint(f32(y) * f32(256))) - fw // 2
    xs = [p for p in range(X0 // 256 - 1, (X0 + fw) // 256 + 2) if X0 < p * 256 + 128 <= X0 + fw]
    ys = [p for p in range(Y0 // 256 - 1, (Y0 + fw) // 256 + 2) if Y0 < p * 256 + 128 <= Y0 + fw]
    return [(px, py) for py in ys for px in xs]


def _point_size(size):
    return max(1, int(math.ceil(float(size) - 0.5)))


def line_pixels(x1: float, y1: float, x2: float, y2: float,
                width: float = 1.0) -> list[tuple[int, int]]:
    """Pixels (ix, iy) covered by a non-smooth line from window (x1, y1) to (x2, y2):
    the readable twin of the kernel's :func:`_line_quad` and edge test."""
    q = _line_quad(f32(x1), f32(y1), f32(x2), f32(y2), f32(_line_width(width)))
    if not q[8]:
        return []
    X, Y = q[0:4], q[4:8]
    out = []
    for py in range(min(Y) // 256 - 1, max(Y) // 256 + 2):
        for px in range(min(X) // 256 - 1, max(X) // 256 + 2):
            if _inside(X[0], Y[0], X[1], Y[1], X[2], Y[2], X[3], Y[3], px * 256, py * 256):
                out.append((px, py))
    return out


def _line_width(width):
    return max(1.0, float(width))


def smooth_point_coverage(x, y, size):
    """GL_POINT_SMOOTH as llvmpipe draws it: {(ix, iy): alpha factor} of a point at window
    (x, y): the pixels whose centres lie within r = max(size, 2) / 2, the factor
    (1 - d^2 / r^2) / (1 - k) inside the inner radius (d^2 / r^2 < k = ((r - 1) / r)^2)
    and 1 outside it (measured on Mesa 22.3.6: its antialiased-point shader raises the
    inner disc's alpha, above 1 at the centre, and leaves the rim's; the fragment's alpha,
    times this, is clamped to 1). The readable twin of the kernel's :func:`_aa_point_cov`."""
    r = max(float(f32(size)) / 2, 1.0)
    k = ((r - 1) / r) ** 2
    out = {}
    for py in range(math.floor(y - r) - 1, math.ceil(y + r) + 2):
        for px in range(math.floor(x - r) - 1, math.ceil(x + r) + 2):
            d2 = (px + 0.5 - x) ** 2 + (py + 0.5 - y) ** 2
            if d2 < r * r:
                n = d2 / (r * r)
                out[(px, py)] = (1 - n) / (1 - k) if n < k else 1.0
    return out


def smooth_line_coverage(x1, y1, x2, y2, width=1.0, q1=1.0, q2=1.0):
    """GL_LINE_SMOOTH as llvmpipe draws it: {(ix, iy): coverage in (0, 1]} of the pixels
    of a line from window (x1, y1) to (x2, y2) (pixel centres at k + 1/2), ``q1``, ``q2``
    its ends' 1/w. llvmpipe draws a quad reaching ``width / 2 + 1/2``
    to each side and 1/2 beyond each end, cut into two triangles by the diagonal from
    the first end's left corner to the second end's right; it carries the distance d
    across the line and s along it (s from -1/2 to L + 1/2, L the length) as varyings,
    interpolated perspective-correct, and multiplies the fragment's alpha by
    ramp(width / 2 + 1/2 - |d|) x ramp(1/2 + s) x ramp(1/2 + L - s), ramp clamping to
    [0, 1] (measured on Mesa 22.3.6). Without perspective (q1 = q2) d and s are the
    pixel centre's own distances. The readable twin of the kernel's
    :func:`_aa_cov_persp`."""
    x1, y1, x2, y2 = (np.float64(f32(v)) for v in (x1, y1, x2, y2))
    L = math.hypot(x2 - x1, y2 - y1)
    if L == 0:
        return {}
    ux, uy = (x2 - x1) / L, (y2 - y1) / L
    hw = float(width) / 2 + 0.5
    ext = hw + 1
    px, py = np.meshgrid(np.arange(math.floor(min(x1, x2) - ext), math.ceil(max(x1, x2) + ext) + 1),
                         np.arange(math.floor(min(y1, y2) - ext), math.ceil(max(y1, y2) + ext) + 1))
    rx, ry = px + 0.5 - x1, py + 0.5 - y1
    b = (rx * ux + ry * uy + 0.5) / (L + 1)           # the window-space fraction along
    dn = (ry * ux - rx * uy) / hw                      # across, -1 .. 1 over the quad
    den = (1 - b) * q1 + b * q2
    # the triangle (first end's two corners, second end's right one) or the other
    d = np.where(dn < 1 - 2 * b, hw * ((dn + b) * q1 - b * q2) / den,
                 hw * ((1 - b) * q1 + (dn - 1 + b) * q2) / den)
    s = ((1 - b) * -0.5 * q1 + b * (L + 0.5) * q2) / den
    cov = np.clip(hw - np.abs(d), 0, 1) * np.clip(0.5 + s, 0, 1) * np.clip(0.5 + L - s, 0, 1)
    keep = cov > 0
    return {(int(a), int(c)): float(v) for a, c, v in zip(px[keep], py[keep], cov[keep])}


# -- kernels ----------------------------------------------------------------------------------

@kernel(inline="llvm")
def _aa_point_cov(d2, r):
    """GL_POINT_SMOOTH's alpha factor at squared distance ``d2`` from a point of radius
    ``r`` (see :func:`smooth_point_coverage`)."""
    d2n = d2 / (r * r)
    k = (r - np.float32(1.0)) / r
    k = k * k
    if d2n < k:
        return (np.float32(1.0) - d2n) / (np.float32(1.0) - k)
    return np.float32(1.0)


@kernel(inline="llvm")
def _aa_cov_persp(rx, ry, ux, uy, ln, hw, q0, q1):
    """GL_LINE_SMOOTH coverage of a pixel centre at (rx, ry) from the line's first end
    (direction (ux, uy), length ``ln``, half width ``hw`` = width / 2 + 1/2, the ends' 1/w
    ``q0``, ``q1``): the distances as llvmpipe's quad interpolates them (see
    :func:`smooth_line_coverage`)."""
    s = rx * ux + ry * uy
    d = ry * ux - rx * uy                        # signed: positive to the line's left
    b = (s + np.float32(0.5)) / (ln + np.float32(1.0))      # window-space along fraction
    den = (np.float32(1.0) - b) * q0 + b * q1
    dn = d / hw
    if dn < np.float32(1.0) - np.float32(2.0) * b:
        v = hw * ((dn + b) * q0 - b * q1) / den
    else:
        v = hw * ((np.float32(1.0) - b) * q0 + (dn - np.float32(1.0) + b) * q1) / den
    sv = ((np.float32(1.0) - b) * np.float32(-0.5) * q0 + b * (ln + np.float32(0.5)) * q1) / den
    c0 = min(max(hw - abs(v), np.float32(0.0)), np.float32(1.0))
    c1 = min(max(np.float32(0.5) + sv, np.float32(0.0)), np.float32(1.0))
    c2 = min(max(np.float32(0.5) + ln - sv, np.float32(0.0)), np.float32(1.0))
    return c0 * c1 * c2


@kernel(inline="llvm")
def _sgn(v):
    """llvmpipe's sign test: v >= 0 (so that -0.0 counts as positive)."""
    return v >= 0.0


@kernel(inline="llvm")
def _snap(v):
    """Window coordinate (float32, pixel offset removed) -> 1/256 pixel fixed point."""
    return np.int64(np.rint(v * np.float32(256.0)))


@kernel(inline="llvm")
def _line_quad(x1, y1, x2, y2, width):
    """llvmpipe's line set-up: the quad corners (X0..X3, Y0..Y3, fixed point, pixel offset
    removed), whether anything is drawn, and the ends (x1, y1, x2, y2) after it orders them.
    All arithmetic float32, as llvmpipe's (``np.floor``: an instruction, where
    ``math.floor`` is a call that spills the caller's registers)."""
    half = np.float32(0.5)
    one = np.float32(1.0)
    zero = np.float32(0.0)
    hw = max(width, one) * half
    dx = x1 - x2
    dy = y1 - y2
    xo = yo = xoe = yoe = zero
    if dx * dx + dy * dy == zero:
        return (0, 0, 0, 0, 0, 0, 0, 0, False, x1, y1, x2, y2)
    x1d = x1 - np.floor(x1) - half
    y1d = y1 - np.floor(y1) - half
    x2d = x2 - np.floor(x2) - half
    y2d = y2 - np.floor(y2) - half
    if abs(dx) >= abs(dy):
        dydx = dy / dx
        if y2d == -half and dy < zero:
            y2d = half
        # diamond-exit rule at the start
        if abs(x1d) + abs(y1d) < half:
            ds = True
        elif _sgn(x1d) == _sgn(-dx):
            ds = False
        elif _sgn(-y1d) != _sgn(dy):
            ds = True
        else:
            yi = (y1 - np.floor(y1)) + x1d * dydx
            ds = yi < one and yi > zero
        # ... and at the end
        if abs(x2d) + abs(y2d) < half or _sgn(x2d) != _sgn(-dx):
            de = False
        elif _sgn(-y2d) == _sgn(dy):
            de = True
        else:
            yi = (y2 - np.floor(y2)) + x2d * dydx
            de = yi < one and yi > zero
        wds = _sgn(-x1d) != _sgn(dx)
        wde = _sgn(x2d) == _sgn(-dx) or x2d == zero
        if dx < zero:
            x1, y1, x2, y2 = x2, y2, x1, y1
            if wds != ds:
                xoe = -x1d - half
                yoe = xoe * dydx
            if wde != de:
                xo = -x2d - half
                yo = xo * dydx
        else:
            if wds != ds:
                xo = -x1d + half
                yo = xo * dydx
            if wde != de:
                xoe = -x2d + half
                yoe = xoe * dydx
        ax = x1 + xo - half
        bx = x2 + xoe - half
        return (_snap(ax), _snap(ax), _snap(bx), _snap(bx),
                _snap(y1 + yo - hw - half), _snap(y1 + yo + hw - half),
                _snap(y2 + yoe + hw - half), _snap(y2 + yoe - hw - half), True, x1, y1, x2, y2)
    dxdy = dx / dy
    if x2d == -half and dx < zero:
        x2d = half
    if abs(x1d) + abs(y1d) < half:
        ds = True
    elif _sgn(y1d) == _sgn(-dy):
        ds = False
    elif _sgn(-x1d) != _sgn(dx):
        ds = True
    else:
        xi = (x1 - np.floor(x1)) + y1d * dxdy
        ds = xi < one and xi > zero
    if abs(x2d) + abs(y2d) < half or _sgn(y2d) != _sgn(-dy):
        de = False
    elif _sgn(-x2d) == _sgn(dx):
        de = True
    else:
        xi = (x2 - np.floor(x2)) + y2d * dxdy
        de = xi < one and xi > zero
    wds = _sgn(-y1d) != _sgn(dy)
    wde = _sgn(y2d) == _sgn(-dy) or y2d == zero
    if dy > zero:
        x1, y1, x2, y2 = x2, y2, x1, y1
        if wds != ds:
            yoe = -y1d + half
            xoe = yoe * dxdy
        if wde != de:
            yo = -y2d + half
            xo = yo * dxdy
    else:
        if wds != ds:
            yo = -y1d - half
            xo = yo * dxdy
        if wde != de:
            yoe = -y2d - half
            xoe = yoe * dxdy
    ay = y1 + yo - half
    by = y2 + yoe - half
    return (_snap(x1 + xo - hw - half), _snap(x1 + xo + hw - half),
            _snap(x2 + xoe + hw - half), _snap(x2 + xoe - hw - half),
            _snap(ay), _snap(ay), _snap(by), _snap(by), True, x1, y1, x2, y2)


@kernel(inline="llvm")
def _edge_in(xa, ya, xb, yb, px, py, ccw):
    """Whether (px, py) is on the inner side of edge a->b (fixed point), ties by the
    top-left rule."""
    if not ccw:
        xa, ya, xb, yb = xb, yb, xa, ya
    ex = xb - xa
    ey = yb - ya
    e = ex * (py - ya) - ey * (px - xa)
    if e > 0:
        return True
    if e < 0:
        return False
    return ey < 0 or (ey == 0 and ex > 0)


@kernel(inline="llvm")
def _inside(X0, Y0, X1, Y1, X2, Y2, X3, Y3, px, py):
    """Whether the pixel at fixed-point (px, py) is inside the quad (any winding)."""
    area = (X0 * Y1 - X1 * Y0) + (X1 * Y2 - X2 * Y1) + (X2 * Y3 - X3 * Y2) + (X3 * Y0 - X0 * Y3)
    ccw = area > 0
    return (_edge_in(X0, Y0, X1, Y1, px, py, ccw) and _edge_in(X1, Y1, X2, Y2, px, py, ccw)
            and _edge_in(X2, Y2, X3, Y3, px, py, ccw) and _edge_in(X3, Y3, X0, Y0, px, py, ccw))


@kernel(inline="llvm")
def _line_plane(a1, a2, inv, xmaj, cx, cy):
    """llvmpipe's line plane of an attribute with values ``a1``, ``a2`` (over w) at the
    ends: (da/dx, da/dy, a at the origin), varying along the major axis only, ``inv``
    1 / the ends' difference along it, anchored at (cx, cy). float32."""
    g = (a1 - a2) * inv
    gx = g if xmaj else np.float32(0.0)
    gy = np.float32(0.0) if xmaj else g
    return gx, gy, a1 - (gx * cx + gy * cy)


@kernel(inline="llvm")
def _edge_bound(xa, ya, xb, yb, ccw, xmajor, m0):
    """The quad edge a -> b (fixed point; ``ccw``: the quad's winding) as a bound on the
    minor pixel coordinate n of the pixel centres it keeps (the edge test of
    :func:`_edge_in`), at major coordinate ``m0`` and per step along the major axis:
    (kind, S, dS, D, q, tie). The edge function is e = A n + B(m) (centres at 256 n,
    256 m); kind 1 (A > 0): n >= q + 1, kind -1 (A < 0): n < q + 1, with q = floor(S / D)
    kept as q and the remainder 0 <= S < D, S growing by dS a step; kind 0 (A = 0): every
    n or none, e = S (tie: whether e = 0 keeps a pixel, the top-left rule)."""
    if not ccw:
        xa, ya, xb, yb = xb, yb, xa, ya
    ex = xb - xa
    ey = yb - ya
    tie = ey < 0 or (ey == 0 and ex > 0)
    if xmajor:
        ak = 256 * ex
        bk = ey * xa - ex * ya - ey * (256 * m0)
        dbk = -256 * ey
    else:
        ak = -256 * ey
        bk = ey * xa - ex * ya + ex * (256 * m0)
        dbk = 256 * ex
    if ak == 0:
        return 0, bk, dbk, np.int64(1), np.int64(0), tie
    if ak > 0:                       # e > 0 (or >= 0): n > -B / A
        kind, sv, ds, d = 1, -bk - (1 if tie else 0), -dbk, ak
    else:                            # n < B / -A
        kind, sv, ds, d = -1, bk - (0 if tie else 1), dbk, -ak
    # floor(S / D) through float64 (exact operands, |S| < 2^53), then made exact
    q = np.int64(math.floor(np.float64(sv) / np.float64(d)))
    r = sv - q * d
    if r < 0:
        q -= 1
        r += d
    elif r >= d:
        q += 1
        r -= d
    return kind, r, ds, d, q, tie


@kernel(inline="llvm")
def _dda_step(q, r, ds, d):
    """One step of an edge bound along the major axis: q + r / d (0 <= r < d) moved by
    ds / d, as exact integers -> the new (q, r)."""
    r += ds
    while r >= d:
        r -= d
        q += 1
    while r < 0:
        r += d
        q -= 1
    return q, r


@kernel(inline="llvm")
def _put(x, y, z, r, g, b, a, sr, sg, sb, fz, fr, overflow, atm, fs, depth, out, alpha,
         stencil, plain, tested):
    """One fragment at pixel (x, y) with window depth ``z``: colour sum and fog
    (``fragment.fragment``), then the per-fragment operations ``ops.apply`` (alpha,
    stencil and depth tests, blending, masks) with the packed state ``fs``. The one
    place a point or line fragment reaches the framebuffer.

    ``plain``: the state has no alpha or stencil test, blending, logic op or masked
    channel (:func:`_plain`), so the operations are the depth test (skipped when
    ``tested``: it passed already) and the writes, done here as ``ops.apply`` does them."""
    if z < 0.0 or z > 1.0:
        z = min(max(z, np.float32(0.0)), np.float32(1.0))
    ztest = fs[FS_DEPTH_TEST] != 0.0
    if plain and ztest and not tested and not passes(int(fs[FS_DEPTH_FUNC]), z, depth[y, x]):
        return
    r, g, b, a = fragment(r, g, b, sr, sg, sb, a, fz, fr, overflow, atm, False, 0.0, 0.0, 0.0,
                          0.0, atm)
    if not plain:
        apply(x, y, r, g, b, a, z, fs, out, alpha, depth, stencil)
        return
    if ztest and fs[FS_DEPTH_WRITE] != 0.0:
        depth[y, x] = z
    out[y, x, 0] = np.float32(r)
    out[y, x, 1] = np.float32(g)
    out[y, x, 2] = np.float32(b)
    if alpha.shape[0] != 0:
        alpha[y, x] = np.float32(a)


@kernel(inline="llvm")
def _plain(fs, stencil):
    """Whether the packed state ``fs`` leaves a fragment only the depth test and the
    writes: no alpha test, no stencil test (or no stencil buffer), no blending or logic
    op, every channel written."""
    return (fs[FS_ALPHA_TEST] == 0.0 and (stencil.shape[0] == 0 or fs[FS_STENCIL_TEST] == 0.0)
            and fs[FS_BLEND] == 0.0 and fs[FS_LOGIC_OP] == 0.0 and fs[FS_COLOR_MASK] != 0.0
            and fs[FS_COLOR_MASK + 1] != 0.0 and fs[FS_COLOR_MASK + 2] != 0.0
            and fs[FS_COLOR_MASK + 3] != 0.0)


@kernel(inline="llvm")
def _line_fragment(p, px, py, cov, xmajor, sx, sy, cbase, stipple, dadx, dady, a0, early_z,
                   zfunc, ks, nk, const, aprov, av, use_fog, radial, overflow, atm, fs, depth,
                   out, alpha, stencil, plain):
    """Line ``p``'s fragment at pixel (px, py) of coverage ``cov``: the stipple, its depth
    and attributes from the line's planes (``dadx``, ``dady``, ``a0``: the ``nk``
    attributes ``ks``, then 1/w and depth; ``const``: the colours are ``aprov[p]``'s),
    then :func:`_put`. ``early_z``: the depth test decides first (no alpha or stencil
    test comes before it). The arrays are borrowed views (no reference counts)."""
    half = np.float32(0.5)
    if stipple[0] != 0:
        d = abs(np.float32(px) + half - sx) if xmajor else abs(np.float32(py) + half - sy)
        c = cbase[p] + int(np.floor(d))
        if (stipple[2] >> ((c // stipple[1]) & 15)) & 1 == 0:
            return
    xf = np.float32(px)
    yf = np.float32(py)
    z = dadx[N_LATTR + 1] * xf + dady[N_LATTR + 1] * yf + a0[N_LATTR + 1]
    if early_z:
        zt = z
        if zt < 0.0 or zt > 1.0:             # as _put clamps it
            zt = min(max(zt, np.float32(0.0)), np.float32(1.0))
        if not passes(zfunc, zt, depth[py, px]):
            return
    w = np.float32(1.0) / (dadx[N_LATTR] * xf + dady[N_LATTR] * yf + a0[N_LATTR])
    if nk == 4 and not const:            # colour and alpha only (the usual): in registers
        zero = np.float32(0.0)
        _put(px, py, z, (dadx[L_R] * xf + dady[L_R] * yf + a0[L_R]) * w,
             (dadx[L_G] * xf + dady[L_G] * yf + a0[L_G]) * w,
             (dadx[L_B] * xf + dady[L_B] * yf + a0[L_B]) * w,
             ((dadx[L_A] * xf + dady[L_A] * yf + a0[L_A]) * w) * cov, zero, zero, zero, 0.0,
             0.0, overflow, atm, fs, depth, out, alpha, stencil, plain, early_z)
        return
    for t in range(nk):
        k = ks[t]
        if const and k < L_FZ:
            av[k] = aprov[p, k]
        else:
            av[k] = (dadx[k] * xf + dady[k] * yf + a0[k]) * w
    fz = 0.0
    fr = 0.0
    if use_fog:
        fz = np.float64(av[L_FZ])
        if radial:
            fr = math.sqrt(np.float64(av[L_EX]) ** 2 + np.float64(av[L_EY]) ** 2 + fz * fz)
    _put(px, py, z, av[L_R], av[L_G], av[L_B], av[L_A] * cov, av[L_SR], av[L_SG], av[L_SB],
         fz, fr, overflow, atm, fs, depth, out, alpha, stencil, plain, early_z)


RASTER_THREADS_MIN = 4_000
"""Primitives from which :func:`draw` rasterizes in row bands on threads (fewer: one
band, on the caller's thread)."""


@threaded
def raster_prims(band0, band1, kind, prims, aprov, cbase, xw, yw, zw, oow, A, flat, uniform,
                 size, round_points, stipple, box, fs, overflow, atm, sec, depth, out, alpha,
                 stencil):
    """Points and lines of every kind (:func:`_raster_rows`; :func:`raster_thin_lines`
    for lines without GL_LINE_SMOOTH)."""
    _raster_rows(band0, band1, kind, prims, aprov, cbase, xw, yw, zw, oow, A, flat, uniform,
                 size, round_points, stipple, box, fs, overflow, atm, sec, depth, out, alpha,
                 stencil)


@threaded
def raster_thin_lines(band0, band1, kind, prims, aprov, cbase, xw, yw, zw, oow, A, flat,
                      uniform, size, round_points, stipple, box, fs, overflow, atm, sec, depth,
                      out, alpha, stencil):
    """:func:`raster_prims` for lines (``kind`` LINES) without GL_LINE_SMOOTH
    (``round_points`` False), the usual wire frame: the same pixels from code compiled
    with ``round_points`` the constant False, which Numba prunes before typing (no
    antialiasing code: it compiles and runs faster). ``kind`` stays an argument: with
    the constant LINES as well, pruning the points' branch (it ends in ``continue``)
    made code that crashed on a second line drawn in one uniform colour (Numba 0.68)."""
    _raster_rows(band0, band1, kind, prims, aprov, cbase, xw, yw, zw, oow, A, flat, uniform,
                 size, False, stipple, box, fs, overflow, atm, sec, depth, out, alpha, stencil)


@kernel(inline=True)
def _raster_rows(band0, band1, kind, prims, aprov, cbase, xw, yw, zw, oow, A, flat, uniform,
                 size, round_points, stipple, box, fs, overflow, atm, sec, depth, out, alpha,
                 stencil):
    """Rasterize points or lines in submission order and write their fragments in the
    rows ``box[1] + band0 <= y < box[1] + band1``: ``raster_prims(box[3] - box[1], ...)``
    runs bands of rows on threads. Every band takes every primitive that reaches it, in
    order, so each pixel still meets its fragments in submission order.

    kind : POINTS or LINES; prims : (m, 2) int64 vertex rows (a point uses column 0);
    aprov : (m, N_LATTR) float32 the provoking vertex's attributes (flat shading);
    cbase : (m,) int64 stipple counter at each segment's start; xw, yw, zw, oow : (n,)
    float32 window x, y, depth and 1/w; A : (n, N_LATTR) float32 attributes (see
    ``L_*``); flat, uniform : take
    ``aprov`` (flat shading, or one uniform colour for the draw);
    size : point size or line width (pixels); round_points : GL_POINT_SMOOTH or
    GL_LINE_SMOOTH: points are the pixels whose centres lie within ``max(size, 2) / 2`` of
    the vertex, lines cover pixels partly (``_aa_cov_persp`` times the fragment's alpha);
    stipple : (enabled, factor, pattern) int64;
    box : (x0, y0, x1, y1) int64 pixels that may be drawn (viewport, scissor, buffer);
    fs : (FS_WIDTH,) float64 the per-fragment state (``ops.pack``, depth test included);
    sec : whether lines interpolate the secondary colour (A's ``L_SR..L_SB``; else it is
    0 everywhere and not read);
    depth (H, W) float32, out (H, W, 3), alpha (H, W) or (0, 0) float32, stencil (H, W)
    uint8 or (0, 0): read and written by ``ops.apply``.
    """
    use_fog = atm[ATM_MODE] != 0.0
    radial = atm[ATM_RADIAL] != 0.0
    bx0, bx1 = box[0], box[2]
    by0 = box[1] + band0
    by1 = min(box[3], box[1] + band1)
    # with no alpha or stencil test before it, a fragment that fails the depth test
    # writes nothing: test it before its attributes are computed
    early_z = (fs[FS_DEPTH_TEST] != 0.0 and fs[FS_ALPHA_TEST] == 0.0
               and (stencil.shape[0] == 0 or fs[FS_STENCIL_TEST] == 0.0))
    zfunc = int(fs[FS_DEPTH_FUNC])
    plain = _plain(fs, stencil)
    # views without reference counts for the per-fragment _put (docs/dev/numba.md)
    atm_v, fs_v, depth_v, out_v, alpha_v, stencil_v = (borrowed(atm), borrowed(fs),
                                                       borrowed(depth), borrowed(out),
                                                       borrowed(alpha), borrowed(stencil))
    half = np.float32(0.5)
    one = np.float32(1.0)
    av = np.empty(N_LATTR, np.float32)
    for k in range(N_LATTR):        # (a loop: np.zeros would be a parfor here)
        av[k] = 0.0
    dadx = np.empty(N_LATTR + 2, np.float32)
    dady = np.empty(N_LATTR + 2, np.float32)
    a0 = np.empty(N_LATTR + 2, np.float32)
    # the attributes a line's fragments read (the rest stay 0): colour and alpha, the
    # secondary colour, the fog coordinate, the eye x and y of radial fog
    ks = np.empty(N_LATTR, np.int64)
    nk = 0
    for k in range(N_LATTR):
        if (L_SR <= k <= L_SB and not sec) or (k == L_FZ and not use_fog) or \
                (k >= L_EX and not radial):
            continue
        ks[nk] = k
        nk += 1
    e_kind = np.empty(4, np.int64)   # a line's edges (see the DDA below)
    e_s = np.empty(4, np.int64)
    e_ds = np.empty(4, np.int64)
    e_d = np.empty(4, np.int64)
    e_q = np.empty(4, np.int64)
    e_tie = np.empty(4, np.bool_)
    # the per-fragment helper's arrays, borrowed too
    cbase_v, stipple_v, aprov_v, av_v, ks_v = (borrowed(cbase), borrowed(stipple),
                                               borrowed(aprov), borrowed(av), borrowed(ks))
    dadx_v, dady_v, a0_v = borrowed(dadx), borrowed(dady), borrowed(a0)
    # a band takes the primitives whose pixels may reach its rows
    reach_y = np.float32(size) * half + np.float32(2.0)
    band_lo = np.float32(by0) - reach_y
    band_hi = np.float32(by1) + reach_y
    # those primitives first, in a tight loop (the main loop's test of each of 200k lines
    # cost 1.7 ms a band; this one a fraction)
    mine = np.empty(prims.shape[0], np.int64)
    n_mine = 0
    last = 0 if kind == POINTS else 1
    for p in range(prims.shape[0]):
        ya, yb = yw[prims[p, 0]], yw[prims[p, last]]
        if min(ya, yb) < band_hi and max(ya, yb) >= band_lo:
            mine[n_mine] = p
            n_mine += 1
    for p_mine in range(n_mine):
        p = mine[p_mine]
        i = prims[p, 0]
        if kind == POINTS:
            r = np.float32(size) * half
            if round_points:
                r = max(r, one)              # llvmpipe draws smooth points 2 wide at least
                px0 = max(bx0, int(math.floor(xw[i] - r)))
                px1 = min(bx1, int(math.ceil(xw[i] + r)) + 1)
                py0 = max(by0, int(math.floor(yw[i] - r)))
                py1 = min(by1, int(math.ceil(yw[i] + r)) + 1)
            else:
                s = max(1, int(math.ceil(size - 0.5)))
                fw = np.int64(s) * 256
                X0 = _snap(xw[i]) - fw // 2
                Y0 = _snap(yw[i]) - fw // 2
                # pixel centres p*256 + 128 in (X0, X0 + fw]
                px0 = max(bx0, (X0 - 128) // 256 + 1)
                px1 = min(bx1, (X0 + fw - 128) // 256 + 1)
                py0 = max(by0, (Y0 - 128) // 256 + 1)
                py1 = min(by1, (Y0 + fw - 128) // 256 + 1)
            for k in range(N_LATTR):
                av[k] = aprov[p, k] if flat or uniform else A[i, k]
            fz = np.float64(av[L_FZ])
            fr = 0.0
            if radial:
                fr = math.sqrt(np.float64(av[L_EX]) ** 2 + np.float64(av[L_EY]) ** 2 + fz * fz)
            for py in range(py0, py1):
                for px in range(px0, px1):
                    cov = one
                    if round_points:
                        ddx = np.float32(px) + half - xw[i]
                        ddy = np.float32(py) + half - yw[i]
                        if ddx * ddx + ddy * ddy >= r * r:
                            continue
                        cov = _aa_point_cov(ddx * ddx + ddy * ddy, r)
                    _put(px, py, zw[i], av[L_R], av[L_G], av[L_B], av[L_A] * cov, av[L_SR],
                         av[L_SG], av[L_SB], fz, fr, overflow, atm_v, fs_v, depth_v, out_v,
                         alpha_v, stencil_v, plain, False)
            continue
        j = prims[p, 1]
        q = _line_quad(xw[i], yw[i], xw[j], yw[j], np.float32(size))
        if not q[8]:
            continue
        X0, X1, X2, X3, Y0, Y1, Y2, Y3 = q[0], q[1], q[2], q[3], q[4], q[5], q[6], q[7]
        swapped = q[9] != xw[i] or q[10] != yw[i]
        v1, v2 = (j, i) if swapped else (i, j)
        const = flat or uniform
        # llvmpipe's line planes: attributes vary along the major axis only (measured),
        # anchored at v1's pixel-centre offset
        ldx = xw[v1] - xw[v2]
        ldy = yw[v1] - yw[v2]
        xmaj = abs(ldx) >= abs(ldy)
        inv = one / (ldx if xmaj else ldy)
        cx, cy = xw[v1] - half, yw[v1] - half
        ux = uy = ln = np.float32(0.0)
        if round_points:
            # GL_LINE_SMOOTH: llvmpipe draws a quad reaching 1/2 beyond both ends, the
            # attributes varying along the line over it: t = (s + 1/2) / (L + 1) (measured)
            ln = np.float32(math.sqrt((xw[j] - xw[i]) ** 2 + (yw[j] - yw[i]) ** 2))
            ux = (xw[j] - xw[i]) / ln
            uy = (yw[j] - yw[i]) / ln
        if not round_points:             # the attributes read (not the provoking
            o1, o2 = oow[v1], oow[v2]    # vertex's colours), then 1/w and depth
            for t in range(nk):
                k = ks[t]
                if not (const and k < L_FZ):
                    dadx[k], dady[k], a0[k] = _line_plane(A[v1, k] * o1, A[v2, k] * o2, inv,
                                                          xmaj, cx, cy)
            dadx[N_LATTR], dady[N_LATTR], a0[N_LATTR] = _line_plane(o1, o2, inv, xmaj, cx, cy)
            dadx[N_LATTR + 1], dady[N_LATTR + 1], a0[N_LATTR + 1] = _line_plane(
                zw[v1], zw[v2], inv, xmaj, cx, cy)
        for t in range(nk + 2 if round_points else 0):    # GL_LINE_SMOOTH's planes
            k = ks[t] if t < nk else N_LATTR + t - nk
            if const and k < L_FZ:
                continue                 # the provoking vertex's
            if k < N_LATTR:
                b1, b2 = A[i, k] * oow[i], A[j, k] * oow[j]
            elif k == N_LATTR:
                b1, b2 = oow[i], oow[j]
            else:
                b1, b2 = zw[i], zw[j]
            g = (b2 - b1) / (ln + one)
            dadx[k], dady[k] = g * ux, g * uy
            a0[k] = b1 + g * ((half - xw[i]) * ux + (half - yw[i]) * uy + half)
        # stipple: counter from the segment's first submitted vertex, along the major axis
        xmajor = abs(xw[i] - xw[j]) >= abs(yw[i] - yw[j])
        sx, sy = xw[i], yw[i]
        # the pixel centres (256 p, fixed point) within the quad's box: a convex quad
        px0 = max(bx0, -(-min(X0, X1, X2, X3) // 256))
        px1 = min(bx1, max(X0, X1, X2, X3) // 256 + 1)
        py0 = max(by0, -(-min(Y0, Y1, Y2, Y3) // 256))
        py1 = min(by1, max(Y0, Y1, Y2, Y3) // 256 + 1)
        slope = (yw[i] - yw[j]) / (xw[i] - xw[j]) if xmajor else \
            (xw[i] - xw[j]) / (yw[i] - yw[j])
        n_major = (px1 - px0) if xmajor else (py1 - py0)
        hw = np.float32(size) * half + half
        # DDA state (see below); every name typed on both paths
        trapezoid = spans = False
        ql = rl = dsl = dl = qh = rh = dsh = dh = sz = dsz = sj = dsj = np.int64(0)
        tz = tj = False
        n_lo = n_hi = np.int64(0)
        reach = np.float32(0.0)
        if not round_points:
            # the quad's edges as e = A n + B(m) in the minor (n) and major (m) pixel
            # coordinates: each bounds n from below (A > 0) or above (A < 0), or holds or
            # fails for a whole step (A = 0); the bounds step along the major axis as exact
            # integers (a DDA), the pixels the edge test of every pixel would keep
            area = (X0 * Y1 - X1 * Y0) + (X1 * Y2 - X2 * Y1) + (X2 * Y3 - X3 * Y2) + \
                (X3 * Y0 - X0 * Y3)
            ccw = area > 0
            m0 = px0 if xmajor else py0
            e_kind[0], e_s[0], e_ds[0], e_d[0], e_q[0], e_tie[0] = _edge_bound(
                X0, Y0, X1, Y1, ccw, xmajor, m0)
            e_kind[1], e_s[1], e_ds[1], e_d[1], e_q[1], e_tie[1] = _edge_bound(
                X1, Y1, X2, Y2, ccw, xmajor, m0)
            e_kind[2], e_s[2], e_ds[2], e_d[2], e_q[2], e_tie[2] = _edge_bound(
                X2, Y2, X3, Y3, ccw, xmajor, m0)
            e_kind[3], e_s[3], e_ds[3], e_d[3], e_q[3], e_tie[3] = _edge_bound(
                X3, Y3, X0, Y0, ccw, xmajor, m0)
            n_lo, n_hi = (py0, py1) if xmajor else (px0, px1)
            # the quad's two sides across the minor axis (kind 0) and its two long edges,
            # one bound below and one above, as scalars (any other shape: the arrays)
            il = ih = iz = jz = -1
            for k in range(4):
                if e_kind[k] > 0:
                    il = k
                elif e_kind[k] < 0:
                    ih = k
                elif iz < 0:
                    iz = k
                else:
                    jz = k
            trapezoid = il >= 0 and ih >= 0 and iz >= 0 and jz >= 0
            if trapezoid:
                ql, rl, dsl, dl = e_q[il], e_s[il], e_ds[il], e_d[il]
                qh, rh, dsh, dh = e_q[ih], e_s[ih], e_ds[ih], e_d[ih]
                sz, dsz, tz = e_s[iz], e_ds[iz], e_tie[iz]
                sj, dsj, tj = e_s[jz], e_ds[jz], e_tie[jz]
        else:
            # GL_LINE_SMOOTH: the footprint reaches hw + 1/2 out; walk the major axis,
            # across it only the pixels near the line (the coverage decides), so a long
            # diagonal costs its length, not its bounding box
            ext = hw + one
            px0 = max(bx0, int(math.floor(min(xw[i], xw[j]) - ext)))
            px1 = min(bx1, int(math.ceil(max(xw[i], xw[j]) + ext)) + 1)
            py0 = max(by0, int(math.floor(min(yw[i], yw[j]) - ext)))
            py1 = min(by1, int(math.ceil(max(yw[i], yw[j]) + ext)) + 1)
            reach = hw * np.float32(1.5) + np.float32(1.5)
            n_major = (px1 - px0) if xmajor else (py1 - py0)
            n_lo, n_hi = (py0, py1) if xmajor else (px0, px1)
            spans = (n_hi - n_lo) > 2.0 * reach + 3.0    # worth narrowing (a long slant)
        for u in range(n_major):
            lo, hi = n_lo, n_hi
            if round_points:
                if spans and xmajor:
                    yc = yw[i] + (np.float32(px0 + u) + half - xw[i]) * slope
                    lo = max(py0, int(math.floor(yc - reach)))
                    hi = min(py1, int(math.ceil(yc + reach)) + 1)
                elif spans:
                    xc = xw[i] + (np.float32(py0 + u) + half - yw[i]) * slope
                    lo = max(px0, int(math.floor(xc - reach)))
                    hi = min(px1, int(math.ceil(xc + reach)) + 1)
            elif trapezoid:
                lo = max(n_lo, ql + 1)
                hi = min(n_hi, qh + 1)
                if not ((sz > 0 or (sz == 0 and tz)) and (sj > 0 or (sj == 0 and tj))):
                    hi = lo
                sz += dsz
                sj += dsj
                ql, rl = _dda_step(ql, rl, dsl, dl)
                qh, rh = _dda_step(qh, rh, dsh, dh)
            else:
                for k in range(4):
                    if e_kind[k] == 0:
                        if not (e_s[k] > 0 or (e_s[k] == 0 and e_tie[k])):
                            hi = lo
                        e_s[k] += e_ds[k]
                        continue
                    if e_kind[k] > 0:
                        lo = max(lo, e_q[k] + 1)
                    else:
                        hi = min(hi, e_q[k] + 1)
                    e_q[k], e_s[k] = _dda_step(e_q[k], e_s[k], e_ds[k], e_d[k])
            for v in range(lo, hi):
                if xmajor:
                    px, py = px0 + u, v
                else:
                    px, py = v, py0 + u
                cov = one
                if round_points:
                    cov = _aa_cov_persp(np.float32(px) + half - xw[i],
                                        np.float32(py) + half - yw[i], ux, uy, ln, hw, oow[i],
                                        oow[j])
                    if cov <= np.float32(0.0):
                        continue
                _line_fragment(p, px, py, cov, xmajor, sx, sy, cbase_v, stipple_v, dadx_v,
                               dady_v, a0_v, early_z, zfunc, ks_v, nk, const, aprov_v, av_v,
                               use_fog, radial, overflow, atm_v, fs_v, depth_v, out_v, alpha_v,
                               stencil_v, plain)

# -- clipping ---------------------------------------------------------------------------------

def clip_points(clip: np.ndarray, idx: np.ndarray,
                user_planes: np.ndarray | None = None) -> np.ndarray:
    """The points (indices ``idx`` (m,) into ``clip`` (n, 4)) whose vertex lies inside the
    clip volume -x, y, z <= w... and on the kept side (p . c >= 0) of every user plane
    ``user_planes`` (k, 4) (clip space; None: none) (a point is kept or dropped whole): a
    bool mask (m,)."""
    c = clip[idx]
    w = c[:, 3:4]
    keep = np.all((c[:, :3] <= w) & (c[:, :3] >= -w), axis=1) & (c[:, 3] > 0)
    if user_planes is not None and len(user_planes):
        keep &= np.all(c @ np.asarray(user_planes, np.float64).reshape(-1, 4).T >= 0, axis=1)
    return keep


def _line_planes(guard, user_planes):
    """The planes p (p . c >= 0 inside) lines are clipped against: near, far, the guard
    band's sides, then the user planes."""
    fixed = np.array([[0, 0, -1, 1], [0, 0, 1, 1], [-1, 0, 0, guard], [1, 0, 0, guard],
                      [0, -1, 0, guard], [0, 1, 0, guard]], np.float64)
    if user_planes is None or len(user_planes) == 0:
        return fixed
    return np.vstack([fixed, np.asarray(user_planes, np.float64).reshape(-1, 4)])


def clip_lines(clip: np.ndarray, segs: np.ndarray, guard: float = GUARD_BAND,
               user_planes: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Liang-Barsky clipping of segments ``segs`` (m, 2) int64 into ``clip`` (n, 4) float64
    against the near and far planes (-w <= z <= w), the side planes at the guard band
    (|x|, |y| <= guard w) and the user planes ``user_planes`` (k, 4) (clip space, p . c >= 0
    kept; None: none). Returns (keep (m,) bool, t0, t1 (m,) float64): the part of each
    kept segment from ``v0 + t0 (v1 - v0)`` to ``v0 + t1 (v1 - v0)``."""
    a = clip[segs[:, 0]]
    b = clip[segs[:, 1]]
    t0 = np.zeros(len(segs))
    t1 = np.ones(len(segs))
    keep = np.ones(len(segs), bool)
    with np.errstate(divide="ignore", invalid="ignore"):
        for p in _line_planes(guard, user_planes):
            da = a @ p
            db = b @ p
            out_a, out_b = da < 0, db < 0
            keep &= ~(out_a & out_b)
            t = da / (da - db)
            t0 = np.where(out_a & ~out_b, np.maximum(t0, t), t0)
            t1 = np.where(out_b & ~out_a, np.minimum(t1, t), t1)
    keep &= t0 <= t1
    return keep, t0, t1


def _inside_guard(clip, guard=GUARD_BAND, user_planes=None):
    """Whether every vertex lies inside the near and far planes, the guard band and the
    user planes (k, 4) (None: none)."""
    w = clip[:, 3]
    inside = bool(np.all((np.abs(clip[:, 2]) <= w) & (np.abs(clip[:, 0]) <= guard * w)
                         & (np.abs(clip[:, 1]) <= guard * w)))
    if inside and user_planes is not None and len(user_planes):
        inside = bool(np.all(clip @ np.asarray(user_planes, np.float64).reshape(-1, 4).T >= 0))
    return inside


# -- the draw ---------------------------------------------------------------------------------

def draw(fb: Framebuffer, geo: Geometry, st: DrawState, kind: int, size: float = 1.0,
         stipple: tuple[int, int] | None = None, counters: np.ndarray | None = None,
         smooth: bool = False) -> int:
    """Draw points (``kind`` POINTS, ``geo.faces`` (m, 1)) or line segments (LINES,
    ``geo.faces`` (m, 2), ``geo.prov`` (m,) the provoking vertex of each) into ``fb``.

    ``size``: point size or line width in pixels; ``stipple``: None or (factor, pattern)
    (factor 1..256, a 16-bit pattern); ``counters`` (m,) int64: the stipple counter at
    each segment's first vertex (default 0: every segment restarts); ``smooth``: round
    points (GL_POINT_SMOOTH: :func:`smooth_point_coverage` times alpha) or antialiased
    lines (GL_LINE_SMOOTH: :func:`smooth_line_coverage` times alpha). Returns the number
    of primitives rasterized after clipping.
    """
    from . import pipeline as _p
    H, W = fb.vis.height, fb.vis.width
    faces = np.asarray(geo.faces, np.int64).reshape(len(geo.faces), -1)
    m = len(faces)
    if m == 0:
        return 0
    n = len(geo.P)
    clip = np.ascontiguousarray(geo.clip, np.float64)
    # stage 1: vertex attributes (front side only)
    used = np.zeros(n, np.uint8)
    used[faces.reshape(-1)] = 1
    A = np.zeros((n, N_LATTR), np.float32)
    cols = np.ascontiguousarray(geo.C[:, :3], np.float32) if len(geo.C) == n else None
    if st.lighting:
        vp, vs = _p._light(geo.P, geo.N, geo.vmat, cols, int(st.cm_front), _p._lights(st),
                           st.mats_f, st.model, used)
        A[:, L_R:L_B + 1] = vp
        if st.model[SEPARATE_SPECULAR] != 0.0:
            A[:, L_SR:L_SB + 1] = vs
        else:
            A[:, L_R:L_B + 1] += vs
    else:
        c = np.broadcast_to(geo.C[:, :3], (n, 3))
        if int(st.model[OVERFLOW]) == OVERFLOW_CLAMP:
            c = np.clip(c, 0.0, 1.0)
        A[:, L_R:L_B + 1] = c
    A[:, L_A] = _p._alphas(geo, st)[0]
    atm = np.ascontiguousarray(st.atm, np.float64)
    if atm[ATM_MODE] != 0.0:                 # the fog coordinates only where fog reads them
        A[:, L_FZ] = np.abs(geo.P[:, 2]) if geo.fog is None else np.abs(geo.fog)
        if atm[ATM_RADIAL] != 0.0:
            A[:, L_EX:L_EY + 1] = geo.P[:, :2]
    uniform = (not st.lighting) and not np.any(geo.CV)
    # the provoking vertex's attributes, read by flat shading and a uniform colour only
    const = st.shade == _p.FLAT or uniform
    aprov = np.ascontiguousarray(A[np.asarray(geo.prov, np.int64)]) if const else \
        np.zeros((1, N_LATTR), np.float32)
    cbase = np.zeros(m, np.int64) if counters is None else np.asarray(counters, np.int64)
    # stage 2: clipping
    if kind == POINTS:
        keep = clip_points(clip, faces[:, 0], st.clip_planes)
        prims = np.zeros((int(keep.sum()), 2), np.int64)
        prims[:, 0] = faces[keep, 0]
        prims[:, 1] = prims[:, 0]
        Kc, Ac = clip, A
    elif _inside_guard(clip, user_planes=st.clip_planes):
        # nothing to clip (the common case): the segments as they are
        keep = np.ones(m, bool)
        prims = np.ascontiguousarray(faces)
        Kc, Ac = clip, A
    else:
        keep, t0, t1 = clip_lines(clip, faces, user_planes=st.clip_planes)
        fk = faces[keep]
        t0, t1 = t0[keep][:, None], t1[keep][:, None]
        k = len(fk)
        ca, cb = clip[fk[:, 0]], clip[fk[:, 1]]
        aa, ab = A[fk[:, 0]].astype(np.float64), A[fk[:, 1]].astype(np.float64)
        Kc = np.empty((2 * k, 4))
        Kc[0::2] = np.where(t0 > 0, ca + t0 * (cb - ca), ca)
        Kc[1::2] = np.where(t1 < 1, ca + t1 * (cb - ca), cb)
        Ac = np.empty((2 * k, N_LATTR), np.float32)
        Ac[0::2] = np.where(t0 > 0, aa + t0 * (ab - aa), aa)
        Ac[1::2] = np.where(t1 < 1, aa + t1 * (ab - aa), ab)
        prims = np.arange(2 * k, dtype=np.int64).reshape(k, 2)
        # the stipple counter where a clipped segment now starts
        cbase = cbase[keep]
    if const and not keep.all():
        aprov = np.ascontiguousarray(aprov[keep])
    cbase = np.ascontiguousarray(cbase[:len(prims)], np.int64)
    if len(prims) == 0:
        return 0
    # window transform, float32 as llvmpipe
    vx, vy, vw, vh = st.viewport if st.viewport is not None else (0, 0, W, H)
    nk = len(Kc)
    xw = np.empty(nk, np.float32)
    yw = np.empty(nk, np.float32)
    oow = np.empty(nk, np.float32)
    from .planes import window_f32
    Kc = np.ascontiguousarray(Kc, np.float64)
    window_f32(Kc, float(vx), float(vy), float(vw), float(vh), xw, yw, oow)
    n_, f_ = st.depth_range
    zn = (Kc[:, 2] / Kc[:, 3]).astype(np.float32)
    zw = (f32((f_ - n_) * 0.5) * zn + f32((f_ + n_) * 0.5)).astype(np.float32)
    x0, y0 = max(0, int(vx)), max(0, int(vy))
    x1, y1 = min(W, int(vx) + int(vw)), min(H, int(vy) + int(vh))
    if st.scissor is not None:
        sx, sy, sw, sh = st.scissor
        x0, y0, x1, y1 = max(x0, sx), max(y0, sy), min(x1, sx + sw), min(y1, sy + sh)
    box = np.array([x0, y0, x1, y1], np.int64)
    stip = np.zeros(3, np.int64)
    if stipple is not None and kind == LINES:
        stip[:] = (1, int(stipple[0]), int(stipple[1]) & 0xFFFF)
    rows = y1 - y0
    if rows <= 0 or x1 <= x0:
        return len(prims)
    # row bands on threads for a large draw (each takes the primitives in order)
    fn = raster_thin_lines if kind == LINES and not smooth else raster_prims
    run = fn if len(prims) >= RASTER_THREADS_MIN else (lambda n, *args: fn.kernel(0, n, *args))
    run(rows, int(kind), prims, aprov, cbase, xw, yw, zw, oow,
        np.ascontiguousarray(Ac, np.float32), st.shade == _p.FLAT, bool(uniform), float(size),
        bool(smooth), stip, box, fragment_state(st), int(st.model[OVERFLOW]), atm,
        bool(st.model[SEPARATE_SPECULAR] != 0.0),
        fb.vis.depth, fb.color, fb.alpha, _p._stencil(fb))
    return len(prims)


def stipple_counters(geo: Geometry, st: DrawState, restart: np.ndarray, width: float,
                     height: float) -> np.ndarray:
    """The line stipple counter at the first vertex of each segment (m,) int64: 0 where
    ``restart`` (m,) is set, else the previous segment's counter plus the whole pixels it
    steps along its major axis (``ceil(max(|dx|, |dy|))``, as Mesa's stipple stage
    counts them)."""
    faces = np.asarray(geo.faces, np.int64)
    vx, vy, vw, vh = st.viewport if st.viewport is not None else (0, 0, width, height)
    c = np.asarray(geo.clip, np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        x = (c[:, 0] / c[:, 3] + 1.0) * 0.5 * vw + vx
        y = (c[:, 1] / c[:, 3] + 1.0) * 0.5 * vh + vy
    a, b = faces[:, 0], faces[:, 1]
    steps = np.ceil(np.nan_to_num(np.maximum(np.abs(x[b] - x[a]), np.abs(y[b] - y[a])),
                                  posinf=0.0)).astype(np.int64)
    out = np.zeros(len(faces), np.int64)
    run = 0
    for k in range(len(faces)):          # a short scan (strips are what restarts)
        run = 0 if restart[k] else run
        out[k] = run
        run += int(steps[k])
    return out
