"""Evaluators (OpenGL 2.1 section 5.1): ``glMap1/2``, ``glMapGrid1/2``, ``glEvalCoord1/2``,
``glEvalPoint1/2``, ``glEvalMesh1/2`` and ``GL_AUTO_NORMAL``.

A map is a Bézier curve (``glMap1``) or tensor-product surface (``glMap2``)
of one vertex attribute: position (``GL_MAP*_VERTEX_3/4``), normal, colour or
texture coordinates. ``glEvalCoord`` evaluates the enabled maps at a domain
point and sends the result as glColor/glNormal/glTexCoord and glVertex would,
without changing the current values; ``glEvalMesh2(GL_FILL, ...)`` sends the
grid of ``glMapGrid2`` as triangle strips into the one pipeline, row by row,
as Mesa does. With ``GL_AUTO_NORMAL`` the normal is the normalised cross
product of the surface's partial derivatives. Points are evaluated with
Mesa's Horner scheme in float32 (``math/m_eval.c``), so vertices land where
llvmpipe puts them. ``GL_LINE`` and ``GL_POINT`` meshes are line strips and points,
in Mesa's order.
"""

from __future__ import annotations

import numpy as np

from ..constants import (
    GL_AUTO_NORMAL,
    GL_COEFF,
    GL_DOMAIN,
    GL_FILL,
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_LINE,
    GL_LINE_STRIP,
    GL_MAP1_GRID_DOMAIN,
    GL_MAP1_GRID_SEGMENTS,
    GL_MAP2_GRID_DOMAIN,
    GL_MAP2_GRID_SEGMENTS,
    GL_MAX_EVAL_ORDER,
    GL_ORDER,
    GL_POINT,
    GL_POINTS,
    GL_TRIANGLE_STRIP,
)
from ..context import GLError
from .calls import FUNCTIONS, current, gl

__all__ = ["glEvalCoord1d", "glEvalCoord1dv", "glEvalCoord1f", "glEvalCoord1fv", "glEvalCoord2d",
           "glEvalCoord2dv", "glEvalCoord2f", "glEvalCoord2fv", "glEvalMesh1", "glEvalMesh2",
           "glEvalPoint1", "glEvalPoint2", "glGetMapdv", "glGetMapfv", "glGetMapiv", "glMap1d",
           "glMap1f", "glMap2d", "glMap2f", "glMapGrid1d", "glMapGrid1f", "glMapGrid2d",
           "glMapGrid2f"]

f32 = np.float32
MAX_EVAL_ORDER = 30                    # Mesa's

MAP1, MAP2 = 0x0D90, 0x0DB0
# offset from GL_MAP1_COLOR_4 / GL_MAP2_COLOR_4 -> (attribute, components)
_KINDS = {0: ("color", 4), 1: ("index", 1), 2: ("normal", 3), 3: ("texcoord", 1),
          4: ("texcoord", 2), 5: ("texcoord", 3), 6: ("texcoord", 4), 7: ("vertex", 3),
          8: ("vertex", 4)}
_DEFAULTS = {"color": (1, 1, 1, 1), "index": (1,), "normal": (0, 0, 1),
             "texcoord": (0, 0, 0, 1), "vertex": (0, 0, 0, 1)}


def _kind(target, base):
    k = int(target) - base
    if k not in _KINDS:
        raise GLError(GL_INVALID_ENUM)
    return _KINDS[k]


def _default_points(target, base, dims):
    name, k = _kind(target, base)
    p = np.array(_DEFAULTS[name][:k] if name != "texcoord" else (0, 0, 0, 1)[:k], f32)
    return p.reshape((1,) * dims + (k,))


# -- evaluation (Mesa's m_eval.c, float32) ------------------------------------------------

def horner_curve(cp, t):
    """Bézier curve points: ``cp`` (..., order, k) float32 control points (leading axes
    broadcast with ``t``'s), ``t`` (...) float32 in [0, 1]; returns (..., k) float32, by
    Mesa's Horner scheme (``_math_horner_bezier_curve``)."""
    cp = np.asarray(cp, f32)
    t = np.asarray(t, f32)[..., None]
    order = cp.shape[-2]
    if order < 2:
        return np.broadcast_to(cp[..., 0, :], np.broadcast_shapes(cp[..., 0, :].shape,
                                                                   t.shape)).astype(f32)
    s = f32(1) - t
    bincoeff = f32(order - 1)
    out = s * cp[..., 0, :] + (bincoeff * t) * cp[..., 1, :]
    powert = t * t
    for i in range(2, order):
        bincoeff = f32(bincoeff * f32(order - i))
        bincoeff = f32(bincoeff * f32(1.0 / i))
        out = s * out + (bincoeff * powert) * cp[..., i, :]
        powert = powert * t
    return out.astype(f32)


def horner_surface(cn, u, v):
    """Bézier surface points: ``cn`` (uorder, vorder, k) float32, ``u``, ``v`` (n,) float32
    in [0, 1]; returns (n, k) float32 as ``_math_horner_bezier_surf`` (the curves along
    the smaller order first)."""
    cn = np.asarray(cn, f32)
    uorder, vorder = cn.shape[:2]
    u, v = np.asarray(u, f32), np.asarray(v, f32)
    if vorder > uorder:
        if uorder >= 2:
            # control points of the curve in v: each the u-curve of a column, at u
            cp = horner_curve(np.moveaxis(cn, 1, 0)[None], u[:, None])   # (n, vorder, k)
            return horner_curve(cp, v)
        return horner_curve(cn[0][None], v)
    if vorder > 1:
        cp = horner_curve(cn[None], v[:, None])                          # (n, uorder, k)
        return horner_curve(cp, u)
    return horner_curve(cn[:, 0][None], u)


def surface_derivatives(cn, u, v):
    """(point, d/du, d/dv), each (n, k) float32, of the Bézier surface ``cn``
    (uorder, vorder, k) at (u, v) (n,), by de Casteljau's construction in float64."""
    cn = np.asarray(cn, np.float64)
    u = np.asarray(u, np.float64)[:, None, None, None]
    v = np.asarray(v, np.float64)[:, None, None]
    P = np.broadcast_to(cn, (len(u),) + cn.shape).copy()
    while P.shape[1] > 1:                  # reduce along u to 2 rows, then to 1
        if P.shape[1] == 2:
            Du = (P[:, 1] - P[:, 0]) * (cn.shape[0] - 1)
            P = (1 - u) * P[:, :1] + u * P[:, 1:]
            break
        P = (1 - u) * P[:, :-1] + u * P[:, 1:]
    else:
        Du = np.zeros_like(P[:, 0])
    Pv = P[:, 0]                           # (n, vorder, k): the curve in v at u
    Q = Pv
    while Q.shape[1] > 1:
        if Q.shape[1] == 2:
            Dv = (Q[:, 1] - Q[:, 0]) * (cn.shape[1] - 1)
            Q = (1 - v) * Q[:, :1] + v * Q[:, 1:]
            break
        Q = (1 - v) * Q[:, :-1] + v * Q[:, 1:]
    else:
        Dv = np.zeros_like(Q[:, 0])
    # d/du: the u-derivative curve in v, evaluated at v
    D = Du
    while D.shape[1] > 1:
        D = (1 - v) * D[:, :-1] + v * D[:, 1:]
    return Q[:, 0].astype(f32), D[:, 0].astype(f32), Dv.astype(f32)


def _unit(u, a, b):
    """Map domain values to [0, 1] as Mesa: (u - u1) * (1 / (u2 - u1)) in float32."""
    return ((np.asarray(u, f32) - f32(a)) * (f32(1) / (f32(b) - f32(a)))).astype(f32)


def _pick(ctx, base, maps, kinds):
    """The enabled map of each attribute: {attribute: (target, components)}; the vertex
    and texture coordinate maps of most components win."""
    chosen = {}
    for off in sorted(_KINDS):
        name, k = _KINDS[off]
        if ctx.enabled[base + off] and name in kinds:
            chosen[name] = (base + off, k)
    return chosen


def evaluate2(ctx, u, v):
    """The attributes of the enabled 2D maps at domain points (u, v) (n,):
    {attribute: (n, k) float32}; no "vertex" when no vertex map is enabled."""
    ev = ctx.evaluators
    out = {}
    chosen = _pick(ctx, MAP2, ev.maps2, ("color", "normal", "texcoord", "vertex"))
    for name, (target, k) in chosen.items():
        u1, u2, v1, v2, pts = ev.maps2.get(target, (0.0, 1.0, 0.0, 1.0, None))
        if pts is None:
            pts = _default_points(target, MAP2, 2)
        uu, vv = _unit(u, u1, u2), _unit(v, v1, v2)
        if name == "vertex" and ctx.enabled[GL_AUTO_NORMAL]:
            P, du, dv = surface_derivatives(pts, uu, vv)
            if k == 4:
                w = P[:, 3:4]
                du = du[:, :3] * w - du[:, 3:4] * P[:, :3]
                dv = dv[:, :3] * w - dv[:, 3:4] * P[:, :3]
            n = np.cross(du[:, :3].astype(np.float64), dv[:, :3].astype(np.float64))
            ln = np.linalg.norm(n, axis=1, keepdims=True)
            out["normal"] = np.where(ln > 0, n / np.where(ln > 0, ln, 1), n).astype(f32)
            out["vertex"] = P
        else:
            if name == "normal" and "normal" in out:
                continue
            out[name] = horner_surface(pts, uu, vv)
    return out


def evaluate1(ctx, u):
    """The attributes of the enabled 1D maps at domain points u (n,)."""
    ev = ctx.evaluators
    out = {}
    for name, (target, k) in _pick(ctx, MAP1, ev.maps1,
                                   ("color", "normal", "texcoord", "vertex")).items():
        u1, u2, pts = ev.maps1.get(target, (0.0, 1.0, None))
        if pts is None:
            pts = _default_points(target, MAP1, 1)
        u = np.atleast_1d(u)
        out[name] = horner_curve(np.broadcast_to(pts, (len(u),) + pts.shape), _unit(u, u1, u2))
    return out


def _send(ctx, attrs, i):
    """glColor/glNormal/glTexCoord/glVertex of evaluated point ``i`` into the open
    glBegin/glEnd block."""
    if "vertex" not in attrs:
        return
    if "color" in attrs:
        ctx.set_color(tuple(float(c) for c in attrs["color"][i]))
    if "normal" in attrs:
        ctx.set_normal(tuple(float(c) for c in attrs["normal"][i][:3]))
    if "texcoord" in attrs:
        t = [0.0, 0.0, 0.0, 1.0]
        tc = attrs["texcoord"][i]
        t[:len(tc)] = [float(c) for c in tc]
        ctx.set_texcoord(tuple(t))
    p = attrs["vertex"][i]
    ctx.vertex(float(p[0]), float(p[1]), float(p[2]), float(p[3]) if len(p) == 4 else 1.0)


class _KeepCurrent:
    """Evaluated attributes do not change the current ones (section 5.1): save and restore
    them, and the open block's, around the evaluation."""

    def __init__(self, ctx):
        self.ctx = ctx

    def __enter__(self):
        c = self.ctx
        self.cur = (c.current_color.copy(), c.current_normal.copy(), c.current_texcoord.copy())
        b = c.builder
        self.block = None if b is None else (b.color, b.normal, b.texcoord)
        return self

    def __exit__(self, *exc):
        c = self.ctx
        c.current_color, c.current_normal, c.current_texcoord = self.cur
        if self.block is not None and c.builder is not None:
            c.builder.color, c.builder.normal, c.builder.texcoord = self.block
        return False


# -- maps ---------------------------------------------------------------------------------

def _points(points, shape_dims, call):
    a = np.asarray(points, np.float64)
    if a.ndim != shape_dims + 1:
        raise ValueError(f"{call}: expected a ({'uorder, vorder' if shape_dims == 2 else 'order'}"
                         f", components) array of control points, got shape {a.shape}")
    return a


def _map1(ctx, target, u1, u2, stride, order, points):
    name, k = _kind(target, MAP1)
    if u1 == u2 or order < 1 or order > MAX_EVAL_ORDER or stride < k:
        raise GLError(GL_INVALID_VALUE)
    flat = np.asarray(points, np.float64).reshape(-1)
    if flat.size < (order - 1) * stride + k:
        raise ValueError(f"glMap1: {order} control points of stride {stride} need "
                         f"{(order - 1) * stride + k} values, got {flat.size}")
    idx = np.arange(order)[:, None] * stride + np.arange(k)[None, :]
    ctx.evaluators.maps1[int(target)] = (f32(u1), f32(u2), flat[idx].astype(f32))


def _map2(ctx, target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points):
    name, k = _kind(target, MAP2)
    if (u1 == u2 or v1 == v2 or not 1 <= uorder <= MAX_EVAL_ORDER
            or not 1 <= vorder <= MAX_EVAL_ORDER or ustride < k or vstride < k):
        raise GLError(GL_INVALID_VALUE)
    flat = np.asarray(points, np.float64).reshape(-1)
    need = (uorder - 1) * ustride + (vorder - 1) * vstride + k
    if flat.size < need:
        raise ValueError(f"glMap2: {uorder}x{vorder} control points need {need} values with "
                         f"these strides, got {flat.size}")
    idx = (np.arange(uorder)[:, None, None] * ustride + np.arange(vorder)[None, :, None] * vstride
           + np.arange(k)[None, None, :])
    ctx.evaluators.maps2[int(target)] = (f32(u1), f32(u2), f32(v1), f32(v2),
                                         flat[idx].astype(f32))


def _make_map(dims, t):
    if dims == 1:
        def fn(ctx, target, u1, u2, *rest):
            # PyOpenGL: (target, u1, u2, points (order, stride)); C: (..., stride, order, points)
            if len(rest) == 1:
                a = _points(rest[0], 1, f"glMap1{t}")
                _map1(ctx, target, float(u1), float(u2), a.shape[1], a.shape[0], a)
            elif len(rest) == 3:
                _map1(ctx, target, float(u1), float(u2), int(rest[0]), int(rest[1]), rest[2])
            else:
                raise TypeError(f"glMap1{t}(target, u1, u2, points) or (target, u1, u2, "
                                "stride, order, points)")
        fn.__doc__ = (f"Define a 1D map: ``glMap1{t}(target, u1, u2, points)`` with points "
                      "(order, components) as PyOpenGL, or the C arguments (target, u1, u2, "
                      "stride, order, points).")
    else:
        def fn(ctx, target, u1, u2, *rest):
            # PyOpenGL: (target, u1, u2, v1, v2, points (uorder, vorder, stride));
            # C: (target, u1, u2, ustride, uorder, v1, v2, vstride, vorder, points)
            if len(rest) == 3:
                a = _points(rest[2], 2, f"glMap2{t}")
                _map2(ctx, target, float(u1), float(u2), a.shape[1] * a.shape[2], a.shape[0],
                      float(rest[0]), float(rest[1]), a.shape[2], a.shape[1], a)
            elif len(rest) == 7:
                us, uo, v1, v2, vs, vo, pts = rest
                _map2(ctx, target, float(u1), float(u2), int(us), int(uo), float(v1), float(v2),
                      int(vs), int(vo), pts)
            else:
                raise TypeError(f"glMap2{t}(target, u1, u2, v1, v2, points) or the C arguments")
        fn.__doc__ = (f"Define a 2D map: ``glMap2{t}(target, u1, u2, v1, v2, points)`` with "
                      "points (uorder, vorder, components) as PyOpenGL, or the C arguments."
                      )
    fn.__name__ = fn.__qualname__ = f"glMap{dims}{t}"      # the name display lists record
    return gl()(fn)


glMap1f = _make_map(1, "f")
glMap1d = _make_map(1, "d")
glMap2f = _make_map(2, "f")
glMap2d = _make_map(2, "d")


@gl()
def glMapGrid1f(ctx, un, u1, u2):
    """The grid of glEvalMesh1/glEvalPoint1: ``un`` (> 0) segments from u1 to u2."""
    if int(un) <= 0:
        raise GLError(GL_INVALID_VALUE)
    ctx.evaluators.grid1 = (int(un), f32(u1), f32(u2))


@gl()
def glMapGrid2f(ctx, un, u1, u2, vn, v1, v2):
    """The grid of glEvalMesh2/glEvalPoint2: ``un`` x ``vn`` (> 0) segments."""
    if int(un) <= 0 or int(vn) <= 0:
        raise GLError(GL_INVALID_VALUE)
    ctx.evaluators.grid2 = (int(un), f32(u1), f32(u2), int(vn), f32(v1), f32(v2))


glMapGrid1d = glMapGrid1f
glMapGrid2d = glMapGrid2f


# -- evaluation calls ----------------------------------------------------------------------

def _eval_coord(dims, args):
    ctx = current()
    if ctx.compiling is not None:
        if ctx.builder is not None:
            raise NotImplementedError("glEvalCoord/glEvalPoint between glBegin and glEnd in a "
                                      "display list are not supported by shadelab.gl")
        if not ctx.compile_call(f"glEvalCoord{dims}f", args):
            return
    if ctx.builder is None:
        return                      # outside glBegin/glEnd: like glVertex there, ignored
    u = np.array([args[0]], f32)
    attrs = evaluate1(ctx, u) if dims == 1 else evaluate2(ctx, u, np.array([args[1]], f32))
    with _KeepCurrent(ctx):
        _send(ctx, attrs, 0)


def eval_coords2(mode, uv):
    """``glBegin(mode)``, ``glEvalCoord2f`` at each domain point of ``uv`` (n, 2), ``glEnd``,
    as one call (what GLU's NURBS renderer issues per fan and strip). A display list
    records it whole and evaluates it when it runs, with the maps and enables of then,
    as Mesa evaluates the glEvalCoord calls it compiles."""
    ctx = current()
    uv = np.asarray(uv, f32).reshape(-1, 2)
    if not ctx.compile_call("_glEvalCoords2", (int(mode), uv)):
        return
    if ctx.builder is not None:
        ctx.set_error(GL_INVALID_OPERATION)
        return
    attrs = evaluate2(ctx, uv[:, 0].copy(), uv[:, 1].copy())
    ctx.begin(int(mode))
    with _KeepCurrent(ctx):
        for i in range(len(uv)):
            _send(ctx, attrs, i)
    ctx.end()


FUNCTIONS["_glEvalCoords2"] = eval_coords2     # the name display lists record it by


def glEvalCoord1f(u):
    """Evaluate the enabled 1D maps at ``u`` (between glBegin and glEnd)."""
    _eval_coord(1, (float(f32(u)),))


def glEvalCoord2f(u, v):
    """Evaluate the enabled 2D maps at (u, v) (between glBegin and glEnd)."""
    _eval_coord(2, (float(f32(u)), float(f32(v))))


def glEvalCoord1fv(u):
    glEvalCoord1f(np.asarray(u, np.float64).reshape(-1)[0])


def glEvalCoord2fv(uv):
    a = np.asarray(uv, np.float64).reshape(-1)
    glEvalCoord2f(a[0], a[1])


glEvalCoord1d, glEvalCoord1dv = glEvalCoord1f, glEvalCoord1fv
glEvalCoord2d, glEvalCoord2dv = glEvalCoord2f, glEvalCoord2fv


def _grid_value(i, n, a, b):
    """Grid point i of n from a to b, as Mesa's glEvalPoint: the end exactly at n."""
    return f32(b) if i == n else f32(f32(a) + f32(i) * f32((f32(b) - f32(a)) / f32(n)))


def glEvalPoint1(i):
    """glEvalCoord1 at grid point ``i`` of glMapGrid1."""
    n, u1, u2 = current().evaluators.grid1
    glEvalCoord1f(_grid_value(int(i), n, u1, u2))


def glEvalPoint2(i, j):
    """glEvalCoord2 at grid point (i, j) of glMapGrid2."""
    nu, u1, u2, nv, v1, v2 = current().evaluators.grid2
    glEvalCoord2f(_grid_value(int(i), nu, u1, u2), _grid_value(int(j), nv, v1, v2))


def _steps(a, d, i1, n):
    """n float32 grid values from a + i1 d, each the previous plus d (Mesa's loops)."""
    out = np.empty(max(n, 0), f32)
    x = f32(a + f32(i1) * d)
    for k in range(len(out)):
        out[k] = x
        x = f32(x + d)
    return out


def _strip(ctx, mode, attrs, order):
    """One glBegin(mode) ... glEnd of the evaluated points ``order``."""
    if "vertex" not in attrs or len(order) == 0:
        return
    ctx.begin(mode)
    for k in order:
        _send(ctx, attrs, k)
    ctx.end()


@gl(flush=True)
def glEvalMesh1(ctx, mode, i1, i2):
    """The grid points i1..i2 of glMapGrid1 through the enabled 1D maps: one GL_LINE_STRIP
    (GL_LINE) or GL_POINTS (GL_POINT), u advancing by float32 steps, as Mesa."""
    mode, i1, i2 = int(mode), int(i1), int(i2)
    if mode not in (GL_LINE, GL_POINT):
        raise GLError(GL_INVALID_ENUM)
    n, u1, u2 = ctx.evaluators.grid1
    us = _steps(u1, f32((u2 - u1) / f32(n)), i1, i2 - i1 + 1)
    with _KeepCurrent(ctx):
        _strip(ctx, GL_LINE_STRIP if mode == GL_LINE else GL_POINTS, evaluate1(ctx, us),
               range(len(us)))


@gl(flush=True)
def glEvalMesh2(ctx, mode, i1, i2, j1, j2):
    """The grid points i1..i2 x j1..j2 of glMapGrid2 through the enabled 2D maps, as Mesa
    draws them (u and v advance by float32 steps): GL_FILL one triangle strip per row,
    (u, v) then (u, v + dv) along it; GL_LINE a line strip along each row, then one along
    each column; GL_POINT all the points, row by row, as one GL_POINTS."""
    mode, i1, i2, j1, j2 = int(mode), int(i1), int(i2), int(j1), int(j2)
    if mode not in (GL_FILL, GL_LINE, GL_POINT):
        raise GLError(GL_INVALID_ENUM)
    nu, u1, u2, nv, v1, v2 = ctx.evaluators.grid2
    du = f32((u2 - u1) / f32(nu))
    dv = f32((v2 - v1) / f32(nv))
    if mode != GL_FILL:
        us = _steps(u1, du, i1, i2 - i1 + 1)
        vs = _steps(v1, dv, j1, j2 - j1 + 1)
        if len(us) == 0 or len(vs) == 0:
            return
        gu, gv = np.tile(us, len(vs)), np.repeat(vs, len(us))     # row by row
        attrs = evaluate2(ctx, gu, gv)
        with _KeepCurrent(ctx):
            if mode == GL_POINT:
                _strip(ctx, GL_POINTS, attrs, range(len(gu)))
                return
            for r in range(len(vs)):
                _strip(ctx, GL_LINE_STRIP, attrs, range(r * len(us), (r + 1) * len(us)))
            for c in range(len(us)):
                _strip(ctx, GL_LINE_STRIP, attrs, range(c, len(gu), len(us)))
        return
    if i2 < i1 or j2 <= j1:
        return
    us = _steps(u1, du, i1, i2 - i1 + 1)
    v = f32(v1 + f32(j1) * dv)
    with _KeepCurrent(ctx):
        for _ in range(j1, j2):
            vu = np.repeat(us, 2)
            vv = np.tile(np.array([v, f32(v + dv)], f32), len(us))
            _strip(ctx, GL_TRIANGLE_STRIP, evaluate2(ctx, vu, vv), range(len(vu)))
            v = f32(v + dv)


# -- queries ------------------------------------------------------------------------------

def _get_map(ctx, target, query):
    t = int(target)
    ev = ctx.evaluators
    if MAP1 <= t <= MAP1 + 8:
        u1, u2, pts = ev.maps1.get(t, (f32(0), f32(1), None))
        if pts is None:
            pts = _default_points(t, MAP1, 1)
        table = {GL_COEFF: pts.reshape(-1), GL_ORDER: np.array([len(pts)], f32),
                 GL_DOMAIN: np.array([u1, u2], f32)}
    elif MAP2 <= t <= MAP2 + 8:
        u1, u2, v1, v2, pts = ev.maps2.get(t, (f32(0), f32(1), f32(0), f32(1), None))
        if pts is None:
            pts = _default_points(t, MAP2, 2)
        table = {GL_COEFF: pts.reshape(-1), GL_ORDER: np.array(pts.shape[:2], f32),
                 GL_DOMAIN: np.array([u1, u2, v1, v2], f32)}
    else:
        raise GLError(GL_INVALID_ENUM)
    if int(query) not in table:
        raise GLError(GL_INVALID_ENUM)
    return table[int(query)].copy()


def _answer(values, v):
    """The values, also written into the output array ``v`` when given (PyOpenGL's
    ``glGetMapfv(target, query, v)``)."""
    if v is not None:
        np.asarray(v).reshape(-1)[:values.size] = values
        return v
    return values


@gl(compiled=False)
def glGetMapfv(ctx, target, query, v=None):
    """GL_COEFF (the control points), GL_ORDER or GL_DOMAIN of a map, float32."""
    return _answer(_get_map(ctx, target, query).astype(np.float32), v)


@gl(compiled=False)
def glGetMapdv(ctx, target, query, v=None):
    return _answer(_get_map(ctx, target, query).astype(np.float64), v)


@gl(compiled=False)
def glGetMapiv(ctx, target, query, v=None):
    return _answer(np.rint(_get_map(ctx, target, query)).astype(np.int32), v)


def eval_queries(ctx):
    """The grid state values for ``glGet*`` (table 6.26)."""
    n1, a1, b1 = ctx.evaluators.grid1
    nu, u1, u2, nv, v1, v2 = ctx.evaluators.grid2
    return {GL_MAP1_GRID_SEGMENTS: n1, GL_MAP1_GRID_DOMAIN: (float(a1), float(b1)),
            GL_MAP2_GRID_SEGMENTS: (nu, nv),
            GL_MAP2_GRID_DOMAIN: (float(u1), float(u2), float(v1), float(v2)),
            GL_MAX_EVAL_ORDER: MAX_EVAL_ORDER}

