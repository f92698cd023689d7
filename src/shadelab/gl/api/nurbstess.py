"""libGLU's tessellation of an untrimmed Bézier patch (SGI's libnurbs, as Mesa's libGLU
ships it), in the domain: which (s, t) points it evaluates and in which primitives.

For one patch with ``GLU_PATH_LENGTH`` or ``GLU_PARAMETRIC_ERROR`` sampling, libGLU

1. takes the control points into its sampling space (the modelview and projection
   matrices, x and y scaled by half the viewport, z dropped; float32 throughout, as
   libnurbs' ``REAL`` is float) and bounds the partial derivatives there:
   ``m_s = (order - 1) / range_s x max |row difference|`` over the whole net and, for
   each boundary curve, over its row alone;
2. chooses the interior step ``t1 / (2 m)`` (path length ``t1`` =
   ``GLU_SAMPLING_TOLERANCE``) and, for each of the four sides, the coarser side step
   ``t1 / m_side``; while the interior step in s is below ``range_s / GLU_U_STEP``
   (more than 100 steps by default; libnurbs ORs the s flag into both directions, so
   t alone never cuts) the patch is cut in half, at t first, then alternating, at
   most 6 times, and each half sampled again, the sides already sampled kept (a cut
   side's three points around the cut become a fan of their own, drawn first: flat
   in (s, t), a sliver on the surface);
3. samples each side with ``1 + int(length / side step)`` equal steps (float32 sums
   from the lower end, the upper end exact), the interior with
   ``n_u = 1 + int(range_s / step_s)`` lines strictly inside in s and
   ``n_v = int(range_t / step_t)`` in t (libnurbs' ``slice_new`` counts them so);
4. draws the inner lines as one ``glMapGrid2`` / ``glEvalMesh2(GL_FILL)`` grid (t
   running down) and stitches each side to the outermost inner line with triangle
   fans (``evalUStrip`` / ``evalVStrip``: a merge of the two sorted rows); a patch
   with fewer than one inner line a direction is cut into fans and a quad strip
   between its opposite sides (``triangulateRect``).

With ``GLU_DOMAIN_DISTANCE`` libGLU draws an untrimmed patch as one grid of
``int(GLU_U_STEP x range_s)`` by ``int(GLU_V_STEP x range_t)`` steps, sides included.

The functions here return that plan; :mod:`.nurbs` issues it as GL calls (the
renderer) or evaluates it for the GLU_NURBS_TESSELLATOR callbacks. Written from the
behaviour of libnurbs (``patch.cc``, ``arctess.cc``, ``slicer.cc``, ``glsurfeval.cc``)
and checked against the installed libGLU's calls (``tests/gl/nurbs_recorder.c``).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["MAX_RATE", "MAX_SUBDIVISIONS", "plan", "sampling_points", "side_points",
           "stepsizes"]

f32 = np.float32
# GLU's N_S_STEPS / N_T_STEPS (most interior steps per patch before it is cut) and
# N_SUBDIVISIONS (most cuts)
MAX_RATE = 100.0
MAX_SUBDIVISIONS = 6


def sampling_points(cn: ArrayLike, mvp: ArrayLike, viewport: Sequence[float]) -> np.ndarray:
    """Control points (so, to, 3 or 4) to libGLU's sampling space: (so, to, 4) float32
    homogeneous (x, y scaled by half the viewport's size, z dropped)."""
    cn = np.asarray(cn, np.float64)
    h = cn if cn.shape[-1] == 4 else np.concatenate([cn, np.ones(cn.shape[:-1] + (1,))], -1)
    S = np.diag([0.5 * viewport[2], 0.5 * viewport[3], 0.0, 1.0])
    m = (S @ np.asarray(mvp, np.float64)).astype(f32)
    return (h.astype(f32) @ m.T).astype(f32)


def _velocity(p, sp, tp, rs, rt, side=None):
    """libnurbs' calcPartialVelocity: the largest magnitude of the (sp, tp) partial
    derivative's control net of the projected net p (so, to, 2), and with ``side`` 0
    (1) the largest over its first and last column (row): the boundary curves t = t0,
    t1 (s = s0, s1). float32 as libnurbs."""
    d = np.asarray(p, f32)
    for _ in range(sp):
        d = np.diff(d, axis=0).astype(f32)
    for _ in range(tp):
        d = np.diff(d, axis=1).astype(f32)
    mag = (d * d).sum(-1, dtype=f32)
    fac = f32(1.0)
    for n, k, r in ((p.shape[0] - 1, sp, rs), (p.shape[1] - 1, tp, rt)):
        inv = f32(1.0) / f32(r)
        for j in range(n, n - k, -1):
            fac = f32(fac * f32(f32(j) * inv))
    m = f32(fac * np.sqrt(mag.max()))
    if side is None:
        return m, None
    rows = (mag[:, 0], mag[:, -1]) if side == 0 else (mag[0, :], mag[-1, :])
    return m, tuple(f32(fac * np.sqrt(r.max())) for r in rows)


def _fixed(rs, rt, ns, nt):
    """Patchspec::getstepsize(max): ``max`` steps over the range (one below 1), the sides
    alike, never cut."""
    ss = rs / f32(ns) if ns >= 1 else rs
    st = rt / f32(nt) if nt >= 1 else rt
    return (ss, st), ((ss, ss), (st, st)), (False, False)


def stepsizes(spts: np.ndarray, ranges: tuple[float, float], how: tuple) -> tuple:
    """Patch::getstepsize: ((stepsize_s, stepsize_t), ((side_s at t0, at t1), (side_t
    at s0, at s1)), (needs cut in s, in t)); ``how`` = (method "path", "param" or
    "domain", GLU_SAMPLING_TOLERANCE (pixels), GLU_PARAMETRIC_TOLERANCE, (GLU_U_STEP,
    GLU_V_STEP): the most interior steps a patch, or with "domain" per unit)."""
    method, t1, t2, rates = how
    rs, rt = (f32(r) for r in ranges)
    maxs, maxt = (f32(r) for r in rates)
    if method == "domain":
        return _fixed(rs, rt, f32(maxs * rs), f32(maxt * rt))
    w = spts[..., 3]
    if not (np.all(w > 0) or np.all(w < 0)):
        return _fixed(rs, rt, maxs, maxt)      # the net crosses infinity
    p = (spts[..., :2] / w[..., None]).astype(f32)
    step, sides = (_parametric if method == "param" else _path_length)(p, rs, rt, f32(t1),
                                                                         f32(t2))
    mins = (rs / maxs if maxs > 0 else f32(0), rt / maxt if maxt > 0 else f32(0))
    # Patchlist::needsSamplingSubdivision ORs the patches' s flag into both directions
    # (pspec[1] |= p->pspec[0]): libGLU cuts a patch only while its s sampling is too
    # fine, and then in both directions alternately
    cut = bool(step[0] < mins[0])
    return tuple(f32(x) for x in step), sides, (cut, cut)


def _path_length(p, rs, rt, t1, t2):
    """GLU_PATH_LENGTH: interior steps t1 / (2 m), sides t1 / m_side (pixels)."""
    ms, msv = _velocity(p, 1, 0, rs, rt, 0)
    mt, mtv = _velocity(p, 0, 1, rs, rt, 1)

    def side(v, r):
        return t1 / v if v * r > t1 else r

    if ms != 0 and mt != 0:
        ds, dt = t1 / (f32(2.0) * ms), t1 / (f32(2.0) * mt)
        return ((min(ds, rs), min(dt, rt)),
                ((side(msv[0], rs), side(msv[1], rs)), (side(mtv[0], rt), side(mtv[1], rt))))
    if ms != 0:
        return ((t1 / ms if t1 < ms * rs else rs, rt),
                ((side(msv[0], rs), side(msv[1], rs)), (rt, rt)))
    if mt != 0:
        return ((rs, t1 / mt if t1 < mt * rt else rt),
                ((rs, rs), (side(mtv[0], rt), side(mtv[1], rt))))
    return (rs, rt), ((rs, rs), (rt, rt))


def _parametric(p, rs, rt, t1, t2):
    """GLU_PARAMETRIC_ERROR: steps from the second partials' bound with the distance
    tolerance t2 (pixels); the sides from their own second partials."""
    ss, ssv = _velocity(p, 2, 0, rs, rt, 0)
    st, _ = _velocity(p, 1, 1, rs, rt)
    tt, ttv = _velocity(p, 0, 2, rs, rt, 1)
    two = f32(2.0) * t2

    def side(v, r):
        return np.sqrt(f32(two / v)) if v > f32(two / f32(r * r)) else r

    def root(x, a):         # (sqrt(x^2 + 8 t2 a) - x) / a, the sum in double as libnurbs
        return f32((np.sqrt(f32(np.float64(f32(x * x)) + 8.0 * np.float64(t2) * np.float64(a)))
                    - x) / a)

    if ss != 0 and tt != 0:
        ttq, ssq = np.sqrt(ss), np.sqrt(tt)
        four = f32(4.0) * t2
        ds = np.sqrt(f32(f32(four * ttq) / f32(f32(ss * ttq) + f32(st * ssq))))
        dt = np.sqrt(f32(f32(four * ssq) / f32(f32(tt * ssq) + f32(st * ttq))))
        return ((min(ds, rs), min(dt, rt)),
                ((side(ssv[0], rs), side(ssv[1], rs)), (side(ttv[0], rt), side(ttv[1], rt))))
    if ss != 0:
        return ((min(root(f32(rt * st), ss), rs), rt),
                ((side(ssv[0], rs), side(ssv[1], rs)), (rt, rt)))
    if tt != 0:
        return ((rs, min(root(f32(rs * st), tt), rt)),
                ((rs, rs), (side(ttv[0], rt), side(ttv[1], rt))))
    if 4.0 * float(t2) > float(st) * float(rs) * float(rt):
        return (rs, rt), ((rs, rs), (rt, rt))
    area = f32(4.0 * float(t2) / float(st))
    ds, dt = np.sqrt(f32(f32(area * rs) / rt)), np.sqrt(f32(f32(area * rt) / rs))
    return (min(ds, rs), min(dt, rt)), ((rs, rs), (rt, rt))


def side_points(lo: float, hi: float, rate: float) -> np.ndarray:
    """ArcTessellator's pwl side from lo to hi (lo < hi): (n + 1,) float32, n =
    max(1, 1 + int((hi - lo) / rate)) equal steps summed from lo, hi exact."""
    lo, hi = f32(lo), f32(hi)
    n = max(1, 1 + int(f32(hi - lo) / f32(rate)))
    step = f32(hi - lo) / f32(n)
    out = np.empty(n + 1, f32)
    x = lo
    for i in range(n):
        out[i] = x
        x = f32(x + step)
    out[n] = hi
    return out


def _split(arc, mid, at, side, out):
    """A side's sorted points cut at mid: (points <= mid ending at mid, points >= mid
    starting at mid), as arc_split leaves them. Where no point was at mid, libnurbs
    also leaves the three points around the cut as a loop of their own, which it draws
    (a fan, in the order opposite to the side's) before the halves: flat in (s, t), a
    sliver on the surface. ``at`` the side's constant coordinate."""
    lo = arc[arc < mid]
    hi = arc[arc > mid]
    m = np.array([mid], f32)
    if not np.any(arc == mid) and len(lo) and len(hi):
        run = (hi[0], mid, lo[-1]) if side in ("bottom", "right") else (lo[-1], mid, hi[0])
        pts = [(x, at) for x in run] if side in ("bottom", "top") else [(at, x) for x in run]
        _fan(out, pts)
    return np.concatenate([lo, m]), np.concatenate([m, hi])


def plan(spts: ArrayLike, s0: float, s1: float, t0: float, t1: float, how: tuple) -> list:
    """libGLU's primitives for one untrimmed patch: a list of ``("fan", (m, 2))``,
    ``("qstrip", (m, 2))`` domain points (float32) and ``("grid", u0, u1, nu, v0, v1,
    nv)`` (a glMapGrid2 and the whole glEvalMesh2(GL_FILL) of it), in drawing order.
    ``spts`` from :func:`sampling_points`; ``how`` as :func:`stepsizes` takes it."""
    if how[0] == "domain":
        # GLU_DOMAIN_DISTANCE on an untrimmed surface: one grid over the patch,
        # int(rate x range) steps (at least one), no stitching
        rates = how[3]
        nu = max(1, int(f32(f32(rates[0]) * f32(f32(s1) - f32(s0)))))
        nv = max(1, int(f32(f32(rates[1]) * f32(f32(t1) - f32(t0)))))
        return [("grid", f32(s0), f32(s1), nu, f32(t1), f32(t0), nv)]
    out = []
    sides = {"bottom": None, "right": None, "top": None, "left": None}
    _sample(np.asarray(spts, f32), f32(s0), f32(s1), f32(t0), f32(t1), sides, how,
            MAX_SUBDIVISIONS, 0, out)
    return out


def _sample(spts, s0, s1, t0, t1, sides, how, subdivisions, param, out):
    """Subdivider::samplingSplit: sample the sides not yet sampled, then cut the patch
    in half while its interior sampling is too fine, else slice it."""
    rs, rt = f32(s1 - s0), f32(t1 - t0)
    step, side, needs = stepsizes(spts, (rs, rt), how)
    # tessellate the sides not yet sampled, at this patch's side rates
    rates = {"bottom": side[0][0], "top": side[0][1], "left": side[1][0], "right": side[1][1]}
    span = {"bottom": (s0, s1), "top": (s0, s1), "left": (t0, t1), "right": (t0, t1)}
    for k, v in sides.items():
        if v is None:
            sides[k] = side_points(*span[k], rates[k])
    if (needs[0] or needs[1]) and subdivisions > 0:
        param = 1 if not needs[0] else 0 if not needs[1] else 1 - param
        if param == 1:
            mid = f32(f32(t0 + t1) * f32(0.5))
            lo, hi = _cut(spts, 1, f32((mid - t0) / rt))
            la, ua = _split(sides["left"], mid, s0, "left", out)
            lr, ur = _split(sides["right"], mid, s1, "right", out)
            _sample(lo, s0, s1, t0, mid, {"bottom": sides["bottom"], "right": lr, "top": None,
                                          "left": la}, how, subdivisions - 1, param, out)
            _sample(hi, s0, s1, mid, t1, {"bottom": None, "right": ur, "top": sides["top"],
                                          "left": ua}, how, subdivisions - 1, param, out)
        else:
            mid = f32(f32(s0 + s1) * f32(0.5))
            lo, hi = _cut(spts, 0, f32((mid - s0) / rs))
            lt, ut = _split(sides["top"], mid, t1, "top", out)
            lb, ub = _split(sides["bottom"], mid, t0, "bottom", out)
            _sample(lo, s0, mid, t0, t1, {"bottom": lb, "right": None, "top": lt,
                                          "left": sides["left"]}, how, subdivisions - 1,
                    param, out)
            _sample(hi, mid, s1, t0, t1, {"bottom": ub, "right": sides["right"], "top": ut,
                                          "left": None}, how, subdivisions - 1, param, out)
        return
    _slice(s0, s1, t0, t1, sides, step, out)


def _cut(spts, axis, d):
    """The patch cut at fraction d along axis: (lower, upper) nets, float32 de Casteljau
    (the lower net from the first points of each level, the upper from the last)."""
    P = np.moveaxis(np.asarray(spts, f32), axis, 0).copy()
    d, md = f32(d), f32(1.0) - f32(d)
    n = P.shape[0]
    lower = np.empty_like(P)
    for k in range(n):
        lower[k] = P[0]
        for i in range(n - 1 - k):
            P[i] = (md * P[i] + d * P[i + 1]).astype(f32)
    # after level k the entry n-1-k holds the upper net's point n-1-k
    return np.moveaxis(lower, 0, axis), np.moveaxis(P, 0, axis)


def _slice(s0, s1, t0, t1, sides, step, out):
    """Slicer::slice_new for a rectangle: the interior lines, the four stitches."""
    du, dv = abs(step[0]), abs(step[1])
    ru, rv = f32(s1 - s0), f32(t1 - t0)
    nu = 2 if du > ru else 3 + int(f32(ru / du))
    nv = 2 if dv >= rv else 2 + int(f32(rv / dv))
    bot, right, top, left = sides["bottom"], sides["right"], sides["top"], sides["left"]
    if nu <= 2 or nv <= 2:
        _rect(s0, s1, t0, t1, bot, right, top, left, out)
        return
    nu, nv = nu - 2, nv - 2
    su, sv = f32(ru / f32(nu + 1)), f32(rv / f32(nv + 1))
    u = np.empty(nu, f32)
    v = np.empty(nv, f32)
    x = f32(s0 + su)
    for i in range(nu):
        u[i] = x
        x = f32(x + su)
    x = f32(t0 + sv)
    for i in range(nv):
        v[i] = x
        x = f32(x + sv)
    _ustrip(top, t1, u, v[-1], out)
    _ustrip(u, v[0], bot, t0, out)
    _vstrip(left, s0, v, u[0], out)
    _vstrip(v, u[-1], right, s1, out)
    if nu > 1 and nv > 1:
        out.append(("grid", u[0], u[-1], nu - 1, v[-1], v[0], nv - 1))


def _fan(out, pts):
    out.append(("fan", np.array(pts, f32).reshape(-1, 2)))


def _ustrip(upper, vu, lower, vl, out):
    """evalUStrip: fans between the rows upper (at t = vu) and lower (at t = vl), both
    sorted in s, scanned left to right."""
    nup, nlo = len(upper), len(lower)
    if upper[0] <= lower[0]:
        i, j, left = 1, 0, (upper[0], vu)
    else:
        i, j, left = 0, 1, (lower[0], vl)
    while True:
        if i >= nup:
            if j < nlo - 1:
                _fan(out, [left] + [(lower[k], vl) for k in range(j, nlo)])
            return
        if j >= nlo:
            if i < nup - 1:
                _fan(out, [left] + [(upper[k], vu) for k in range(nup - 1, i - 1, -1)])
            return
        if upper[i] <= lower[j]:
            k = i
            while k < nup and not upper[k] > lower[j]:
                k += 1
            k -= 1
            _fan(out, [(lower[j], vl)] + [(upper[m], vu) for m in range(k, i - 1, -1)]
                 + [left])
            i, left = k + 1, (upper[k], vu)
        else:
            pts = [(upper[i], vu), left]
            k = j
            while k < nlo and not lower[k] >= upper[i]:
                pts.append((lower[k], vl))
                k += 1
            _fan(out, pts)
            j, left = k, (lower[k - 1], vl)


def _vstrip(lft, ul, rgt, ur, out):
    """evalVStrip: fans between the columns lft (at s = ul) and rgt (at s = ur), both
    sorted in t, scanned bottom to top."""
    nl, nr = len(lft), len(rgt)
    if lft[0] <= rgt[0]:
        i, j, bot = 1, 0, (ul, lft[0])
    else:
        i, j, bot = 0, 1, (ur, rgt[0])
    while True:
        if i >= nl:
            if j < nr - 1:
                _fan(out, [bot] + [(ur, rgt[k]) for k in range(j, nr)])
            return
        if j >= nr:
            if i < nl - 1:
                _fan(out, [bot] + [(ul, lft[k]) for k in range(nl - 1, i - 1, -1)])
            return
        if lft[i] <= rgt[j]:
            k = i
            while k < nl and not lft[k] > rgt[j]:
                k += 1
            k -= 1
            _fan(out, [(ur, rgt[j])] + [(ul, lft[m]) for m in range(k, i - 1, -1)] + [bot])
            i, bot = k + 1, (ul, lft[k])
        else:
            pts = [(ul, lft[i]), bot]
            k = j
            while k < nr and not rgt[k] >= lft[i]:
                pts.append((ur, rgt[k]))
                k += 1
            _fan(out, pts)
            j, bot = k, (ur, rgt[k - 1])


def _rect(s0, s1, t0, t1, bot, right, top, left, out):
    """triangulateRect (no inner line one way): fans at the ends and a quad strip
    between the two longer opposite sides, each side as its arc runs (top right to
    left, left top to bottom, bottom left to right, right bottom to top)."""
    T = np.stack([top[::-1], np.full(len(top), t1, f32)], 1)
    L = np.stack([np.full(len(left), s0, f32), left[::-1]], 1)
    B = np.stack([bot, np.full(len(bot), t0, f32)], 1)
    R = np.stack([np.full(len(right), s1, f32), right], 1)
    if len(T) + len(B) < len(L) + len(R):
        _rect_aux(L, R, B, T, out)
    else:
        _rect_aux(T, B, L, R, out)


def _rect_aux(top, bot, left, right, out):
    nt, nb = len(top), len(bot)
    if nt == 2:
        _fan(out, [top[0]] + list(left) + list(bot[1:nb - 1]))
        _fan(out, [bot[nb - 2]] + list(right))
        return
    if nb == 2:
        _fan(out, [bot[0]] + list(right) + list(top[1:nt - 1]))
        _fan(out, [top[nt - 2]] + list(left))
        return
    d = len(left) // 2
    _fan(out, [top[nt - 2]] + list(left[:d + 1]))
    _fan(out, [bot[1], top[nt - 2]] + list(left[d:]))
    d = len(right) // 2
    if d < len(right) - 1:
        _fan(out, [top[1]] + list(right[d:]))
    _fan(out, [bot[nb - 2]] + list(right[:d + 1]) + [top[1]])
    tl, tr, bl, br = nt - 2, 1, 1, nb - 2
    if nt < nb:
        delta = nb - nt
        h = delta // 2
        bl, br = 1 + h, nb - 2 - (delta - h)
        if bl > 1:
            _fan(out, [top[nt - 2]] + list(bot[1:bl + 1]))
        if br < nb - 2:
            _fan(out, [top[1]] + list(bot[br:nb - 1]))
    elif nt > nb:
        delta = nt - nb
        h = delta // 2
        tl, tr = nt - 2 - h, 1 + delta - h
        if tl < nt - 2:
            _fan(out, [bot[1]] + list(top[tl:nt - 1]))
        if tr > 1:
            _fan(out, [bot[nb - 2]] + list(top[1:tr + 1]))
    if tl <= tr:
        return
    pts = []
    for k, i in enumerate(range(tl, tr - 1, -1)):
        pts += [top[i], bot[bl + k]]
    out.append(("qstrip", np.array(pts, f32).reshape(-1, 2)))
