"""GLU NURBS surfaces (GLU 1.3 chapter 7) over the evaluators: ``gluNewNurbsRenderer``,
``gluNurbsProperty``, ``gluBeginSurface``/``gluNurbsSurface``/``gluEndSurface``.

A NURBS surface is cut into Bézier patches by knot insertion (Boehm's
algorithm: every interior knot raised to multiplicity order - 1); each patch
is drawn as libGLU draws one, through the evaluators: ``glMap2f`` of the
position (and of the normal, colour and texture surfaces given with it),
``glMapGrid2f`` with the number of steps the sampling method asks, then
``glEvalMesh2(GL_FILL)``. The calls are ordinary GL calls, so a surface given
while a display list is compiled goes into the list. Sampling:

- ``GLU_PATH_LENGTH`` (the default): steps = ceil((order - 1) x the longest
  edge of the patch's control net in that direction, projected to the window
  with the current matrices and viewport, / ``GLU_SAMPLING_TOLERANCE`` pixels),
  libGLU's bound on the derivative (it gives libGLU's 34 x 33 interior grid
  of ``glut_molehill.py``'s hills);
- ``GLU_PARAMETRIC_ERROR``: the flatness bound, steps = ceil(sqrt(n (n - 1)
  max |second difference| / (8 tolerance))) in window pixels;
- ``GLU_DOMAIN_DISTANCE``: ``GLU_U_STEP``/``GLU_V_STEP`` steps per unit of the
  parameter.

libGLU samples a patch's boundary more finely and stitches it to the interior
grid with triangle fans, and splits patches whose sampling rate is too high
(a control net reaching behind the eye); here the grid runs to the boundary
and has at most ``MAX_STEPS`` steps a direction, so pixels near patch edges,
and whole patches libGLU splits, differ from Mesa's. Trimming, NURBS curves, the outline
display modes and ``GLU_NURBS_TESSELLATOR`` callbacks are not supported
(``NotImplementedError``).
"""

from __future__ import annotations

import math

import numpy as np

from .. import matrix as mx
from ..constants import (
    GL_FILL,
    GL_MAP2_COLOR_4,
    GL_MAP2_GRID_DOMAIN,
    GL_MAP2_GRID_SEGMENTS,
    GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1,
    GL_MAP2_TEXTURE_COORD_2,
    GL_MAP2_TEXTURE_COORD_3,
    GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3,
    GL_MAP2_VERTEX_4,
    GLU_AUTO_LOAD_MATRIX,
    GLU_CULLING,
    GLU_DISPLAY_MODE,
    GLU_DOMAIN_DISTANCE,
    GLU_FILL,
    GLU_INVALID_ENUM,
    GLU_INVALID_VALUE,
    GLU_NURBS_MODE,
    GLU_NURBS_RENDERER,
    GLU_NURBS_TESSELLATOR,
    GLU_OUTLINE_PATCH,
    GLU_OUTLINE_POLYGON,
    GLU_PARAMETRIC_ERROR,
    GLU_PARAMETRIC_TOLERANCE,
    GLU_PATH_LENGTH,
    GLU_SAMPLING_METHOD,
    GLU_SAMPLING_TOLERANCE,
    GLU_U_STEP,
    GLU_V_STEP,
)
from .calls import current

__all__ = ["GLUnurbs", "gluBeginSurface", "gluDeleteNurbsRenderer", "gluEndSurface",
           "gluGetNurbsProperty", "gluNewNurbsRenderer", "gluNurbsProperty", "gluNurbsSurface"]

_TYPES = {GL_MAP2_VERTEX_3: 3, GL_MAP2_VERTEX_4: 4, GL_MAP2_NORMAL: 3, GL_MAP2_COLOR_4: 4,
          GL_MAP2_TEXTURE_COORD_1: 1, GL_MAP2_TEXTURE_COORD_2: 2, GL_MAP2_TEXTURE_COORD_3: 3,
          GL_MAP2_TEXTURE_COORD_4: 4}
_METHODS = (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE)
# most steps per patch direction: a control net reaching behind the eye projects to
# unbounded lengths (libGLU splits such patches adaptively; this clamps the grid instead)
MAX_STEPS = 64


class GLUnurbs:
    """The object ``gluNewNurbsRenderer`` returns: its properties (GLU defaults) and the
    surfaces of the ``gluBeginSurface`` block being collected. ``errors``: the GLU
    errors it met (``GLU_INVALID_ENUM``/``VALUE``), latest last."""

    def __init__(self):
        self.props = {GLU_SAMPLING_TOLERANCE: 50.0, GLU_PARAMETRIC_TOLERANCE: 0.5,
                      GLU_SAMPLING_METHOD: GLU_PATH_LENGTH, GLU_U_STEP: 100.0,
                      GLU_V_STEP: 100.0, GLU_DISPLAY_MODE: GLU_FILL, GLU_CULLING: 0.0,
                      GLU_AUTO_LOAD_MATRIX: 1.0, GLU_NURBS_MODE: GLU_NURBS_RENDERER}
        self.surfaces = None
        self.errors = []


def gluNewNurbsRenderer():
    """A NURBS renderer with GLU's default properties."""
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb):
    """Nothing to free."""


def gluNurbsProperty(nurb, property, value):
    """GLU_SAMPLING_TOLERANCE (> 0 pixels), GLU_PARAMETRIC_TOLERANCE (> 0),
    GLU_SAMPLING_METHOD (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE),
    GLU_U_STEP/GLU_V_STEP (> 0), GLU_DISPLAY_MODE (GLU_FILL; the outlines need lines),
    GLU_CULLING, GLU_AUTO_LOAD_MATRIX (only true: the GL matrices), GLU_NURBS_MODE
    (GLU_NURBS_RENDERER)."""
    p, v = int(property), float(value)
    if p in (GLU_SAMPLING_TOLERANCE, GLU_PARAMETRIC_TOLERANCE, GLU_U_STEP, GLU_V_STEP):
        if not v > 0:
            nurb.errors.append(GLU_INVALID_VALUE)
            return
    elif p == GLU_SAMPLING_METHOD:
        if int(v) not in _METHODS:
            nurb.errors.append(GLU_INVALID_ENUM)
            return
        v = int(v)
    elif p == GLU_DISPLAY_MODE:
        if int(v) in (GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH):
            raise NotImplementedError("gluNurbsProperty: GLU_OUTLINE_POLYGON and "
                                      "GLU_OUTLINE_PATCH need lines, which shadelab.gl does "
                                      "not draw yet")
        if int(v) != GLU_FILL:
            nurb.errors.append(GLU_INVALID_ENUM)
            return
        v = int(v)
    elif p == GLU_NURBS_MODE:
        if int(v) == GLU_NURBS_TESSELLATOR:
            raise NotImplementedError("gluNurbsProperty: GLU_NURBS_TESSELLATOR (callbacks) is "
                                      "not supported by shadelab.gl")
        if int(v) != GLU_NURBS_RENDERER:
            nurb.errors.append(GLU_INVALID_ENUM)
            return
        v = int(v)
    elif p == GLU_AUTO_LOAD_MATRIX:
        if not v:
            raise NotImplementedError("gluNurbsProperty: GLU_AUTO_LOAD_MATRIX false "
                                      "(gluLoadSamplingMatrices) is not supported by shadelab.gl")
    elif p != GLU_CULLING:
        nurb.errors.append(GLU_INVALID_ENUM)
        return
    nurb.props[p] = v


def gluGetNurbsProperty(nurb, property):
    p = int(property)
    if p not in nurb.props:
        nurb.errors.append(GLU_INVALID_ENUM)
        return 0.0
    return float(nurb.props[p])


def gluBeginSurface(nurb):
    """Start collecting the surfaces of one NURBS object (position and attributes)."""
    nurb.surfaces = []


def gluNurbsSurface(nurb, sKnots, tKnots, control, type):
    """A surface of the object: ``sKnots`` (s_count + s_order,), ``tKnots``, ``control``
    (s_count, t_count, components) control points, ``type`` GL_MAP2_VERTEX_3/4,
    GL_MAP2_NORMAL, GL_MAP2_COLOR_4 or GL_MAP2_TEXTURE_COORD_1..4 (PyOpenGL's
    signature: the orders and strides come from the arrays' shapes)."""
    t = int(type)
    if t not in _TYPES:
        nurb.errors.append(GLU_INVALID_ENUM)
        return
    sk = np.asarray(sKnots, np.float64).reshape(-1)
    tk = np.asarray(tKnots, np.float64).reshape(-1)
    P = np.asarray(control, np.float64)
    if P.ndim != 3 or P.shape[2] < _TYPES[t]:
        raise ValueError(f"gluNurbsSurface: expected (s_count, t_count, >= {_TYPES[t]}) "
                         f"control points, got shape {P.shape}")
    so, to = len(sk) - P.shape[0], len(tk) - P.shape[1]
    if so < 1 or to < 1 or np.any(np.diff(sk) < 0) or np.any(np.diff(tk) < 0):
        nurb.errors.append(GLU_INVALID_VALUE)
        return
    rec = (t, sk, tk, P[..., :_TYPES[t]], so, to)
    if nurb.surfaces is None:                 # outside gluBeginSurface: a surface of its own
        gluBeginSurface(nurb)
        nurb.surfaces.append(rec)
        gluEndSurface(nurb)
        return
    nurb.surfaces.append(rec)


# -- Bézier decomposition -------------------------------------------------------------------

def _insert(knots, P, order, u):
    """Boehm's knot insertion of ``u`` into the curves along axis 0 of ``P``."""
    k = int(np.searchsorted(knots, u, side="right")) - 1
    n = P.shape[0]
    Q = np.empty((n + 1,) + P.shape[1:])
    for i in range(n + 1):
        if i <= k - order + 1:
            Q[i] = P[i]
        elif i > k:
            Q[i] = P[i - 1]
        else:
            d = knots[i + order - 1] - knots[i]
            a = (u - knots[i]) / d if d > 0 else 0.0
            Q[i] = (1 - a) * P[i - 1] + a * P[i]
    return np.insert(knots, k + 1, u), Q


def bezier_segments(knots, P, order):
    """The Bézier pieces of the B-spline curves along axis 0 of ``P`` (n, ...):
    [(a, b, (order, ...) control points)] over the knot spans [a, b] of the domain
    [knots[order - 1], knots[n]]."""
    knots = np.asarray(knots, np.float64)
    P = np.asarray(P, np.float64)
    n = P.shape[0]
    lo, hi = knots[order - 1], knots[n]
    for u in (lo, hi):                        # clamp the ends
        while np.count_nonzero(knots == u) < order:
            knots, P = _insert(knots, P, order, u)
    for u in np.unique(knots[(knots > lo) & (knots < hi)]):
        while np.count_nonzero(knots == u) < order - 1:
            knots, P = _insert(knots, P, order, u)
    first = int(np.searchsorted(knots, lo, side="right")) - order
    out = []
    breaks = np.unique(knots[(knots >= lo) & (knots <= hi)])
    for j, (a, b) in enumerate(zip(breaks[:-1], breaks[1:])):
        s = first + j * (order - 1)
        out.append((float(a), float(b), P[s:s + order]))
    return out


def _patches(rec):
    """[(s0, s1, t0, t1, (s_order, t_order, k) Bézier control points)] of one surface."""
    t, sk, tk, P, so, to = rec
    out = []
    for s0, s1, Ps in bezier_segments(sk, P, so):
        for t0, t1, Pst in bezier_segments(tk, np.moveaxis(Ps, 1, 0), to):
            out.append((s0, s1, t0, t1, np.moveaxis(Pst, 0, 1)))
    return out


# -- sampling ---------------------------------------------------------------------------------

def _window(ctx, pts):
    """Control points (..., 3 or 4) to window x, y (..., 2) with the current matrices."""
    h = np.concatenate([pts[..., :3], np.ones(pts.shape[:-1] + (1,))], -1) if \
        pts.shape[-1] == 3 else pts[..., :4]
    c = h @ mx.matmul(ctx.projection, ctx.modelview).astype(np.float64).T
    w = np.where(np.abs(c[..., 3:]) > 1e-12, c[..., 3:], 1e-12)
    ndc = c[..., :2] / w
    vx, vy, vw, vh = ctx.rs.viewport
    return np.stack([vx + (ndc[..., 0] + 1) * 0.5 * vw, vy + (ndc[..., 1] + 1) * 0.5 * vh], -1)


def _steps(ctx, nurb, cn, s0, s1, t0, t1):
    """(s steps, t steps) of one Bézier patch (uorder, vorder, k) by the sampling method."""
    method = int(nurb.props[GLU_SAMPLING_METHOD])
    if method == GLU_DOMAIN_DISTANCE:
        return (max(1, math.ceil(nurb.props[GLU_U_STEP] * (s1 - s0))),
                max(1, math.ceil(nurb.props[GLU_V_STEP] * (t1 - t0))))
    win = _window(ctx, cn)
    out = []
    for axis in (0, 1):
        n = cn.shape[axis] - 1
        if n < 1:
            out.append(1)
            continue
        d1 = np.diff(win, axis=axis)
        if method == GLU_PATH_LENGTH:
            v = n * float(np.linalg.norm(d1, axis=-1).max())
            out.append(max(1, math.ceil(v / float(nurb.props[GLU_SAMPLING_TOLERANCE]))))
        else:
            d2 = np.diff(win, 2, axis=axis) if n >= 2 else np.zeros((1, 1, 2))
            m = n * (n - 1) * float(np.linalg.norm(d2, axis=-1).max()) if n >= 2 else 0.0
            tol = float(nurb.props[GLU_PARAMETRIC_TOLERANCE])
            out.append(max(1, math.ceil(math.sqrt(m / (8.0 * tol)))))
    return tuple(min(n, MAX_STEPS) for n in out)


def gluEndSurface(nurb):
    """Draw the surfaces collected since gluBeginSurface: per Bézier patch of the position
    surface, glMap2f of it and of the attribute surfaces, glMapGrid2f, glEvalMesh2."""
    from . import capabilities, evaluators, queries
    surfaces, nurb.surfaces = nurb.surfaces or [], None
    ctx = current()
    geom = [s for s in surfaces if s[0] in (GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4)]
    if not geom:
        return
    attrs = {}
    for s in surfaces:
        if s[0] not in (GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4):
            attrs[s[0]] = _patches(s)
    pos = _patches(geom[-1])
    targets = [geom[-1][0]] + list(attrs)
    was = {t: bool(ctx.is_enabled(t)) for t in targets}
    grid = (np.asarray(queries.glGetIntegerv(GL_MAP2_GRID_SEGMENTS)).reshape(-1),
            np.asarray(queries.glGetFloatv(GL_MAP2_GRID_DOMAIN)).reshape(-1))
    for t in targets:
        capabilities.glEnable(t)
    for k, (s0, s1, t0, t1, cn) in enumerate(pos):
        evaluators.glMap2f(geom[-1][0], s0, s1, t0, t1, cn.astype(np.float32))
        for t, patches in attrs.items():
            a = patches[k] if k < len(patches) else patches[-1]
            evaluators.glMap2f(t, s0, s1, t0, t1, a[4].astype(np.float32))
        nu, nv = _steps(ctx, nurb, cn, s0, s1, t0, t1)
        evaluators.glMapGrid2f(nu, s0, s1, nv, t0, t1)
        evaluators.glEvalMesh2(GL_FILL, 0, nu, 0, nv)
    for t in targets:
        if not was[t]:
            capabilities.glDisable(t)
    (gu, gv), (u1, u2, v1, v2) = grid[0][:2], grid[1][:4]
    evaluators.glMapGrid2f(int(gu), u1, u2, int(gv), v1, v2)
