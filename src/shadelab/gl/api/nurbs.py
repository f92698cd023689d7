"""GLU NURBS surfaces (GLU 1.3 chapter 7) over the evaluators: ``gluNewNurbsRenderer``,
``gluNurbsProperty``, ``gluBeginSurface``/``gluNurbsSurface``/``gluEndSurface``.

A NURBS surface is cut into Bézier patches by knot insertion (Boehm's
algorithm: every interior knot raised to multiplicity order - 1); each patch
is drawn as libGLU draws one, through the evaluators: ``glMap2f`` of the
position (and of the normal, colour and texture surfaces given with it), then,
for an untrimmed surface, libGLU's tessellation of the patch
(:mod:`.nurbstess`: its sampling, the inner ``glMapGrid2f`` /
``glEvalMesh2(GL_FILL)`` grid and the ``GL_TRIANGLE_FAN`` blocks of
``glEvalCoord2f`` that stitch the sampled sides to it, equal to the installed
libGLU's calls). The calls are ordinary GL calls, so a surface given while a
display list is compiled goes into the list.

Trimmed surfaces (and ``GLU_OUTLINE_POLYGON`` / ``GLU_OUTLINE_PATCH``) use one
evaluator grid per patch instead, with the number of steps the sampling method
asks (t running from its upper end down, so that the strips turn
counterclockwise in (s, t) and face as libGLU's triangles face):

- ``GLU_PATH_LENGTH`` (the default): steps = ceil((order - 1) x the longest
  edge of the patch's control net in that direction, projected to the window
  with the current matrices and viewport, / ``GLU_SAMPLING_TOLERANCE`` pixels);
- ``GLU_PARAMETRIC_ERROR``: the flatness bound, steps = ceil(sqrt(n (n - 1)
  max |second difference| / (8 tolerance))) in window pixels;
- ``GLU_DOMAIN_DISTANCE``: ``GLU_U_STEP``/``GLU_V_STEP`` steps per unit of the
  parameter;

at most ``MAX_STEPS`` a direction (libGLU samples their boundaries more finely
and splits patches whose sampling rate is too high, which this grid does not).

Curves (``gluBeginCurve``/``gluNurbsCurve``/``gluEndCurve``) are cut into Bézier
segments the same way and drawn with ``glMap1f``, ``glMapGrid1f`` and
``glEvalMesh1(GL_LINE)``, the steps by the same sampling methods.

Trimming (``gluBeginTrim``, ``gluPwlCurve``, ``gluNurbsCurve`` with
``GLU_MAP1_TRIM_2``/``_3``, ``gluEndTrim``): each trim loop becomes a polygon in the
(s, t) domain (NURBS trim curves sampled with ``TRIM_STEPS`` steps per Bézier
segment); the region kept is where the loops' winding number is positive (the
region to the left of each loop: outer loops counterclockwise, holes clockwise, as
GLU asks). A Bézier patch that no loop meets is tessellated whole as an untrimmed
one (libGLU's plan) or left out when it lies outside. In a patch a loop meets, grid
cells wholly inside the region are drawn with ``glEvalMesh2`` row runs,
cells the loops cross are clipped to it (each loop clipped to the cell,
Sutherland-Hodgman, then the GLU tessellator with GLU_TESS_WINDING_POSITIVE) and
drawn as ``glEvalCoord2f`` triangles, cells outside are left out.

``GLU_DISPLAY_MODE``: ``GLU_FILL`` (face culling keeps what libGLU keeps);
``GLU_OUTLINE_POLYGON`` (the grid as ``glEvalMesh2(GL_LINE)`` lines and each trimmed
cell's triangle as a GL_LINE_LOOP: line primitives, never culled, as libGLU draws its
outlines); ``GLU_OUTLINE_PATCH`` (each patch's boundary and
the trim loops as line strips). ``GLU_NURBS_MODE`` = ``GLU_NURBS_TESSELLATOR`` draws
nothing and hands the same primitives to the ``gluNurbsCallback`` functions
(GLU_NURBS_BEGIN/VERTEX/NORMAL/COLOR/TEXTURE_COORD/END and their _DATA forms,
evaluated here in float64): for an untrimmed patch libGLU's fans, then its grid
as GL_QUAD_STRIPs, for a patch a trim loop meets GL_TRIANGLES; GLU_NURBS_ERROR gets the GLU errors. With
``GLU_AUTO_LOAD_MATRIX`` false the sampling uses the matrices and viewport of
``gluLoadSamplingMatrices`` instead of GL's. With ``GLU_CULLING`` true a Bézier patch
whose control points all lie outside one plane of the view volume (with the sampling
matrices) is skipped, drawn and tessellated for no callback, as libGLU skips it.
"""

from __future__ import annotations

import math

import numpy as np

from .. import matrix as mx
from ..constants import (
    GL_FILL,
    GL_LINE,
    GL_LINE_LOOP,
    GL_LINE_STRIP,
    GL_MAP1_COLOR_4,
    GL_MAP1_NORMAL,
    GL_MAP1_TEXTURE_COORD_1,
    GL_MAP1_TEXTURE_COORD_2,
    GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4,
    GL_MAP1_VERTEX_3,
    GL_MAP1_VERTEX_4,
    GL_MAP1_GRID_DOMAIN,
    GL_MAP1_GRID_SEGMENTS,
    GL_QUAD_STRIP,
    GL_TRIANGLE_FAN,
    GL_TRIANGLES,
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
    GLU_MAP1_TRIM_2,
    GLU_MAP1_TRIM_3,
    GLU_NURBS_BEGIN,
    GLU_NURBS_BEGIN_DATA,
    GLU_NURBS_COLOR,
    GLU_NURBS_COLOR_DATA,
    GLU_NURBS_END,
    GLU_NURBS_END_DATA,
    GLU_NURBS_ERROR,
    GLU_NURBS_ERROR13,
    GLU_NURBS_ERROR14,
    GLU_NURBS_ERROR15,
    GLU_NURBS_ERROR16,
    GLU_NURBS_ERROR17,
    GLU_NURBS_ERROR25,
    GLU_NURBS_MODE,
    GLU_NURBS_NORMAL,
    GLU_NURBS_NORMAL_DATA,
    GLU_NURBS_TEXTURE_COORD,
    GLU_NURBS_TEXTURE_COORD_DATA,
    GLU_NURBS_VERTEX,
    GLU_NURBS_VERTEX_DATA,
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
    GLU_TESS_WINDING_POSITIVE,
    GLU_TESS_WINDING_RULE,
    GLU_TESS_BEGIN,
    GLU_TESS_VERTEX,
    GLU_TESS_END,
    GLU_TESS_COMBINE,
)
from . import nurbstess
from .calls import current
from .evaluators import horner_surface, surface_derivatives

__all__ = ["GLUnurbs", "gluBeginCurve", "gluBeginSurface", "gluBeginTrim",
           "gluDeleteNurbsRenderer", "gluEndCurve", "gluEndSurface", "gluEndTrim",
           "gluGetNurbsProperty", "gluLoadSamplingMatrices", "gluNewNurbsRenderer",
           "gluNurbsCallback", "gluNurbsCallbackData", "gluNurbsCurve", "gluNurbsProperty",
           "gluNurbsSurface", "gluPwlCurve"]

_TYPES = {GL_MAP2_VERTEX_3: 3, GL_MAP2_VERTEX_4: 4, GL_MAP2_NORMAL: 3, GL_MAP2_COLOR_4: 4,
          GL_MAP2_TEXTURE_COORD_1: 1, GL_MAP2_TEXTURE_COORD_2: 2, GL_MAP2_TEXTURE_COORD_3: 3,
          GL_MAP2_TEXTURE_COORD_4: 4}
_TYPES1 = {GL_MAP1_VERTEX_3: 3, GL_MAP1_VERTEX_4: 4, GL_MAP1_NORMAL: 3, GL_MAP1_COLOR_4: 4,
           GL_MAP1_TEXTURE_COORD_1: 1, GL_MAP1_TEXTURE_COORD_2: 2, GL_MAP1_TEXTURE_COORD_3: 3,
           GL_MAP1_TEXTURE_COORD_4: 4}
_TRIMS = {GLU_MAP1_TRIM_2: 2, GLU_MAP1_TRIM_3: 3}
# the attribute each map type gives (the GLU_NURBS_TESSELLATOR callbacks)
_KIND = {GL_MAP2_VERTEX_3: "vertex", GL_MAP2_VERTEX_4: "vertex", GL_MAP2_NORMAL: "normal",
         GL_MAP2_COLOR_4: "color", GL_MAP2_TEXTURE_COORD_1: "texcoord",
         GL_MAP2_TEXTURE_COORD_2: "texcoord", GL_MAP2_TEXTURE_COORD_3: "texcoord",
         GL_MAP2_TEXTURE_COORD_4: "texcoord", GL_MAP1_VERTEX_3: "vertex",
         GL_MAP1_VERTEX_4: "vertex", GL_MAP1_NORMAL: "normal", GL_MAP1_COLOR_4: "color",
         GL_MAP1_TEXTURE_COORD_1: "texcoord", GL_MAP1_TEXTURE_COORD_2: "texcoord",
         GL_MAP1_TEXTURE_COORD_3: "texcoord", GL_MAP1_TEXTURE_COORD_4: "texcoord"}
_CALLBACKS = {GLU_NURBS_BEGIN: "begin", GLU_NURBS_VERTEX: "vertex", GLU_NURBS_NORMAL: "normal",
              GLU_NURBS_COLOR: "color", GLU_NURBS_TEXTURE_COORD: "texcoord",
              GLU_NURBS_END: "end", GLU_NURBS_BEGIN_DATA: "begin_data",
              GLU_NURBS_VERTEX_DATA: "vertex_data", GLU_NURBS_NORMAL_DATA: "normal_data",
              GLU_NURBS_COLOR_DATA: "color_data",
              GLU_NURBS_TEXTURE_COORD_DATA: "texcoord_data", GLU_NURBS_END_DATA: "end_data",
              GLU_NURBS_ERROR: "error"}
# steps per Bézier segment of a NURBS trim curve (in the (s, t) domain)
TRIM_STEPS = 32
_METHODS = (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE)
# most steps per patch direction: a control net reaching behind the eye projects to
# unbounded lengths (libGLU splits such patches adaptively; this clamps the grid instead)
MAX_STEPS = 64


class GLUnurbs:
    """The object ``gluNewNurbsRenderer`` returns: its properties (GLU defaults), the
    surfaces, trim loops and curves of the block being collected, its callbacks.
    ``errors``: the GLU errors it met (``GLU_INVALID_ENUM``/``VALUE``, GLU_NURBS_ERRORn),
    latest last; each also goes to the GLU_NURBS_ERROR callback."""

    def __init__(self) -> None:
        self.props = {GLU_SAMPLING_TOLERANCE: 50.0, GLU_PARAMETRIC_TOLERANCE: 0.5,
                      GLU_SAMPLING_METHOD: GLU_PATH_LENGTH, GLU_U_STEP: 100.0,
                      GLU_V_STEP: 100.0, GLU_DISPLAY_MODE: GLU_FILL, GLU_CULLING: 0.0,
                      GLU_AUTO_LOAD_MATRIX: 1.0, GLU_NURBS_MODE: GLU_NURBS_RENDERER}
        self.surfaces = None
        self.curves = None
        self.loops = None         # the surface's trim loops: [(m, 2) float64 polygons]
        self.trim = None          # the pieces of the trim loop being given
        self.callbacks = {}
        self.user_data = None
        self.sampling = None      # (modelview, projection, viewport) of gluLoadSamplingMatrices
        self.errors = []

    def error(self, code: int) -> None:
        """Record a GLU error and hand it to the GLU_NURBS_ERROR callback."""
        self.errors.append(code)
        fn = self.callbacks.get("error")
        if fn is not None:
            fn(code)


def gluNewNurbsRenderer():
    """A NURBS renderer with GLU's default properties."""
    return GLUnurbs()


def gluDeleteNurbsRenderer(nurb):
    """Nothing to free."""


def gluNurbsProperty(nurb, property, value):
    """GLU_SAMPLING_TOLERANCE (> 0 pixels), GLU_PARAMETRIC_TOLERANCE (> 0),
    GLU_SAMPLING_METHOD (GLU_PATH_LENGTH, GLU_PARAMETRIC_ERROR, GLU_DOMAIN_DISTANCE),
    GLU_U_STEP/GLU_V_STEP (> 0), GLU_DISPLAY_MODE (GLU_FILL, GLU_OUTLINE_POLYGON,
    GLU_OUTLINE_PATCH), GLU_CULLING (true: skip the pieces outside the view volume),
    GLU_AUTO_LOAD_MATRIX (true: sample with GL's matrices; false: with
    gluLoadSamplingMatrices'), GLU_NURBS_MODE
    (GLU_NURBS_RENDERER, GLU_NURBS_TESSELLATOR: the callbacks get the primitives).
    Anything else: GLU_INVALID_ENUM / GLU_INVALID_VALUE to the error callback."""
    p, v = int(property), float(value)
    if p in (GLU_SAMPLING_TOLERANCE, GLU_PARAMETRIC_TOLERANCE, GLU_U_STEP, GLU_V_STEP):
        if not v > 0:
            nurb.error(GLU_INVALID_VALUE)
            return
    elif p == GLU_SAMPLING_METHOD:
        if int(v) not in _METHODS:
            nurb.error(GLU_INVALID_ENUM)
            return
        v = int(v)
    elif p == GLU_DISPLAY_MODE:
        if int(v) not in (GLU_FILL, GLU_OUTLINE_POLYGON, GLU_OUTLINE_PATCH):
            nurb.error(GLU_INVALID_ENUM)
            return
        v = int(v)
    elif p == GLU_NURBS_MODE:
        if int(v) not in (GLU_NURBS_RENDERER, GLU_NURBS_TESSELLATOR):
            nurb.error(GLU_INVALID_ENUM)
            return
        v = int(v)
    elif p == GLU_AUTO_LOAD_MATRIX:
        v = 1.0 if v else 0.0
    elif p != GLU_CULLING:
        nurb.error(GLU_INVALID_ENUM)
        return
    nurb.props[p] = v


def gluGetNurbsProperty(nurb, property):
    p = int(property)
    if p not in nurb.props:
        nurb.error(GLU_INVALID_ENUM)
        return 0.0
    return float(nurb.props[p])


def gluBeginSurface(nurb):
    """Start collecting the surfaces of one NURBS object (position and attributes) and
    its trim loops."""
    if nurb.surfaces is not None or nurb.curves is not None:
        nurb.error(GLU_NURBS_ERROR16 if nurb.surfaces is not None else GLU_NURBS_ERROR17)
        return
    nurb.surfaces = []
    nurb.loops = []


def gluNurbsCallback(nurb, which, fn):
    """Set (or with None clear) the callback ``which``: GLU_NURBS_ERROR (fn(code)),
    GLU_NURBS_BEGIN (fn(GL primitive type)), GLU_NURBS_VERTEX / NORMAL (fn((3,) float)),
    GLU_NURBS_COLOR (fn((4,) float)), GLU_NURBS_TEXTURE_COORD (fn((k,) float)),
    GLU_NURBS_END (fn()); the _DATA forms get the gluNurbsCallbackData object last.
    Primitives go to them with GLU_NURBS_MODE = GLU_NURBS_TESSELLATOR."""
    w = int(which)
    if w not in _CALLBACKS:
        nurb.error(GLU_INVALID_ENUM)
        return
    if fn is None:
        nurb.callbacks.pop(_CALLBACKS[w], None)
    else:
        nurb.callbacks[_CALLBACKS[w]] = fn


def gluNurbsCallbackData(nurb, data):
    """The object the _DATA callbacks get."""
    nurb.user_data = data


def gluLoadSamplingMatrices(nurb, model, perspective, view):
    """The modelview and projection matrices (16 floats each, column-major as GL's) and
    viewport (x, y, width, height) the sampling uses while GLU_AUTO_LOAD_MATRIX is
    false."""
    m = np.asarray(model, np.float64).reshape(4, 4).T       # GL's column-major order
    p = np.asarray(perspective, np.float64).reshape(4, 4).T
    v = tuple(float(x) for x in np.asarray(view, np.float64).reshape(-1)[:4])
    nurb.sampling = (m, p, v)


def gluBeginTrim(nurb):
    """Start a trim loop of the surface being given (inside gluBeginSurface)."""
    if nurb.surfaces is None:
        nurb.error(GLU_NURBS_ERROR15)          # trimming outside a surface
        return
    if nurb.trim is not None:
        nurb.error(GLU_NURBS_ERROR13)          # nested trims
        return
    nurb.trim = []


def gluPwlCurve(nurb, data, type):
    """A piecewise-linear piece of the trim loop: ``data`` (count, 2) (s, t) points with
    GLU_MAP1_TRIM_2 or (count, 3) homogeneous (s, t, w) with GLU_MAP1_TRIM_3."""
    t = int(type)
    if t not in _TRIMS:
        nurb.error(GLU_INVALID_ENUM)
        return
    if nurb.trim is None:
        nurb.error(GLU_NURBS_ERROR14)          # a trim curve outside gluBeginTrim
        return
    k = _TRIMS[t]
    P = np.asarray(data, np.float64).reshape(-1)
    P = P[:len(P) // k * k].reshape(-1, k)
    if len(P) < 2:
        nurb.error(GLU_INVALID_VALUE)
        return
    nurb.trim.append(P[:, :2] / P[:, 2:3] if k == 3 else P)


def gluEndTrim(nurb):
    """Close the trim loop: its pieces joined end to start, one polygon of the domain."""
    if nurb.trim is None:
        nurb.error(GLU_NURBS_ERROR14)
        return
    pieces, nurb.trim = nurb.trim, None
    if not pieces:
        return
    loop = np.concatenate([pc if k == 0 else pc[1:] if np.allclose(pc[0], pieces[k - 1][-1])
                           else pc for k, pc in enumerate(pieces)])
    if np.allclose(loop[0], loop[-1]):
        loop = loop[:-1]
    if len(loop) < 3 or not np.allclose(pieces[0][0], pieces[-1][-1], atol=1e-6):
        nurb.error(GLU_NURBS_ERROR25)          # the loop is not closed
        return
    nurb.loops.append(loop)


def gluBeginCurve(nurb):
    """Start collecting the curves of one NURBS curve object (position and attributes)."""
    if nurb.curves is not None or nurb.surfaces is not None:
        nurb.error(GLU_NURBS_ERROR17 if nurb.surfaces is None else GLU_NURBS_ERROR16)
        return
    nurb.curves = []


def gluNurbsCurve(nurb, knots, control, type):
    """A curve of the object: ``knots`` (count + order,), ``control`` (count, components)
    control points, ``type`` GL_MAP1_VERTEX_3/4, GL_MAP1_NORMAL, GL_MAP1_COLOR_4 or
    GL_MAP1_TEXTURE_COORD_1..4; inside gluBeginTrim, GLU_MAP1_TRIM_2 (s, t) or
    GLU_MAP1_TRIM_3 (s, t, w): a piece of the trim loop (PyOpenGL's signature: the order
    and stride come from the arrays' shapes)."""
    t = int(type)
    kn = np.asarray(knots, np.float64).reshape(-1)
    P = np.asarray(control, np.float64)
    if P.ndim == 1:
        P = P.reshape(len(P), 1)
    if t in _TRIMS:
        if nurb.trim is None:
            nurb.error(GLU_NURBS_ERROR14)
            return
        k = _TRIMS[t]
        order = len(kn) - P.shape[0]
        if P.ndim != 2 or P.shape[1] < k or order < 1 or np.any(np.diff(kn) < 0):
            nurb.error(GLU_INVALID_VALUE)
            return
        pts = []
        for a, b, cp in bezier_segments(kn, P[:, :k], order):
            u = np.linspace(0.0, 1.0, TRIM_STEPS + 1)
            q = _bezier1(cp, u)
            pts.append(q if not pts else q[1:])
        q = np.concatenate(pts)
        nurb.trim.append(q[:, :2] / q[:, 2:3] if k == 3 else q)
        return
    if t not in _TYPES1:
        nurb.error(GLU_INVALID_ENUM)
        return
    order = len(kn) - P.shape[0]
    if P.ndim != 2 or P.shape[1] < _TYPES1[t]:
        raise ValueError(f"gluNurbsCurve: expected (count, >= {_TYPES1[t]}) control points, "
                         f"got shape {P.shape}")
    if order < 1 or np.any(np.diff(kn) < 0):
        nurb.error(GLU_INVALID_VALUE)
        return
    rec = (t, kn, P[:, :_TYPES1[t]], order)
    if nurb.curves is None:                   # outside gluBeginCurve: a curve of its own
        gluBeginCurve(nurb)
        nurb.curves.append(rec)
        gluEndCurve(nurb)
        return
    nurb.curves.append(rec)


def _bezier1(cp, u):
    """Bernstein evaluation of one Bézier segment (order, k) at parameters u (n,) in
    [0, 1]: (n, k) float64."""
    n = len(cp) - 1
    u = np.asarray(u, np.float64)[:, None]
    out = np.zeros((u.shape[0], cp.shape[1]))
    for i in range(n + 1):
        out += math.comb(n, i) * u ** i * (1 - u) ** (n - i) * cp[i]
    return out


def gluEndCurve(nurb):
    """Draw the curves collected since gluBeginCurve: per Bézier segment of the position
    curve (unless GLU_CULLING culls it), glMap1f of it and of the attribute curves,
    glMapGrid1f, glEvalMesh1(GL_LINE) (or, with GLU_NURBS_TESSELLATOR, the same line
    strips to the callbacks)."""
    from . import capabilities, evaluators, queries
    curves, nurb.curves = nurb.curves, None
    if not curves:
        return
    ctx = current()
    geom = [c for c in curves if c[0] in (GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4)]
    if not geom:
        return
    segs = {c[0]: bezier_segments(c[1], c[2], c[3]) for c in curves if c not in geom}
    vtx = geom[-1][0]
    pos = bezier_segments(geom[-1][1], geom[-1][2], geom[-1][3])
    tess = int(nurb.props[GLU_NURBS_MODE]) == GLU_NURBS_TESSELLATOR
    if not tess:
        targets = [vtx] + list(segs)
        was = {t: bool(ctx.is_enabled(t)) for t in targets}
        grid = (np.asarray(queries.glGetIntegerv(GL_MAP1_GRID_SEGMENTS)).reshape(-1),
                np.asarray(queries.glGetFloatv(GL_MAP1_GRID_DOMAIN)).reshape(-1))
        for t in targets:
            capabilities.glEnable(t)
    for k, (a, b, cp) in enumerate(pos):
        if culled(ctx, nurb, cp):
            continue
        n = _curve_steps(ctx, nurb, cp, a, b)
        if tess:
            u = np.linspace(0.0, 1.0, n + 1)
            attrs = {"vertex": _bezier1(cp, u)}
            for t, ss in segs.items():
                attrs[_KIND[t]] = _bezier1(ss[min(k, len(ss) - 1)][2], u)
            _emit(nurb, GL_LINE_STRIP, attrs)
            continue
        evaluators.glMap1f(vtx, a, b, cp.astype(np.float32))
        for t, ss in segs.items():
            evaluators.glMap1f(t, a, b, ss[min(k, len(ss) - 1)][2].astype(np.float32))
        evaluators.glMapGrid1f(n, a, b)
        evaluators.glEvalMesh1(GL_LINE, 0, n)
    if not tess:
        for t in targets:
            if not was[t]:
                capabilities.glDisable(t)
        evaluators.glMapGrid1f(int(grid[0][0]), grid[1][0], grid[1][1])


def _curve_steps(ctx, nurb, cp, a, b):
    """Steps of one Bézier segment (order, k) of a curve by the sampling method."""
    method = int(nurb.props[GLU_SAMPLING_METHOD])
    if method == GLU_DOMAIN_DISTANCE:
        return max(1, math.ceil(nurb.props[GLU_U_STEP] * (b - a)))
    n = len(cp) - 1
    if n < 1:
        return 1
    win = _window(ctx, nurb, cp)
    if method == GLU_PATH_LENGTH:
        v = n * float(np.linalg.norm(np.diff(win, axis=0), axis=-1).max())
        steps = math.ceil(v / float(nurb.props[GLU_SAMPLING_TOLERANCE]))
    else:
        m = (n * (n - 1) * float(np.linalg.norm(np.diff(win, 2, axis=0), axis=-1).max())
             if n >= 2 else 0.0)
        steps = math.ceil(math.sqrt(m / (8.0 * float(nurb.props[GLU_PARAMETRIC_TOLERANCE]))))
    return min(max(1, steps), MAX_STEPS)


def _emit(nurb, mode, attrs, order=None):
    """One primitive to the GLU_NURBS_TESSELLATOR callbacks: BEGIN(mode), per vertex its
    COLOR, NORMAL, TEXTURE_COORD and VERTEX (homogeneous positions divided by w), END."""
    cb, data = nurb.callbacks, nurb.user_data
    V = attrs["vertex"]
    if V.shape[1] == 4:
        V = V[:, :3] / V[:, 3:4]
    idx = range(len(V)) if order is None else order

    def call(name, *args):
        if name in cb:
            cb[name](*args)
        if name + "_data" in cb:
            cb[name + "_data"](*args, data)

    call("begin", mode)
    for i in idx:
        for name in ("color", "normal", "texcoord"):
            if name in attrs:
                call(name, attrs[name][i].copy())
        call("vertex", V[i].copy())
    call("end")


def gluNurbsSurface(nurb, sKnots, tKnots, control, type):
    """A surface of the object: ``sKnots`` (s_count + s_order,), ``tKnots``, ``control``
    (s_count, t_count, components) control points, ``type`` GL_MAP2_VERTEX_3/4,
    GL_MAP2_NORMAL, GL_MAP2_COLOR_4 or GL_MAP2_TEXTURE_COORD_1..4 (PyOpenGL's
    signature: the orders and strides come from the arrays' shapes)."""
    t = int(type)
    if t not in _TYPES:
        nurb.error(GLU_INVALID_ENUM)
        return
    sk = np.asarray(sKnots, np.float64).reshape(-1)
    tk = np.asarray(tKnots, np.float64).reshape(-1)
    P = np.asarray(control, np.float64)
    if P.ndim != 3 or P.shape[2] < _TYPES[t]:
        raise ValueError(f"gluNurbsSurface: expected (s_count, t_count, >= {_TYPES[t]}) "
                         f"control points, got shape {P.shape}")
    so, to = len(sk) - P.shape[0], len(tk) - P.shape[1]
    if so < 1 or to < 1 or np.any(np.diff(sk) < 0) or np.any(np.diff(tk) < 0):
        nurb.error(GLU_INVALID_VALUE)
        return
    rec = (t, sk, tk, P[..., :_TYPES[t]], so, to)
    if nurb.surfaces is None:                 # outside gluBeginSurface: a surface of its own
        gluBeginSurface(nurb)
        nurb.surfaces.append(rec)
        gluEndSurface(nurb)
        return
    nurb.surfaces.append(rec)


# -- Bézier decomposition -------------------------------------------------------------------

def _insert(knots, P, order, u, left=False):
    """Boehm's knot insertion of ``u`` into the curves along axis 0 of ``P``, in the knot
    span u starts (``left``: the span it ends, for the domain's far end, whose own span
    lies past the last control point)."""
    k = int(np.searchsorted(knots, u, side="left" if left else "right")) - 1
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
            knots, P = _insert(knots, P, order, u, left=u == hi)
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

def _clip_coords(ctx, nurb, pts):
    """Control points (..., 3 or 4) to clip coordinates (..., 4) with the current matrices
    (or gluLoadSamplingMatrices' while GLU_AUTO_LOAD_MATRIX is false), and the viewport
    that goes with them."""
    h = np.concatenate([pts[..., :3], np.ones(pts.shape[:-1] + (1,))], -1) if \
        pts.shape[-1] == 3 else pts[..., :4]
    if not nurb.props[GLU_AUTO_LOAD_MATRIX] and nurb.sampling is not None:
        m, p, viewport = nurb.sampling
        mvp = p @ m
    else:
        mvp = mx.matmul(ctx.projection, ctx.modelview).astype(np.float64)
        viewport = ctx.rs.viewport
    return h @ mvp.T, viewport


def culled(ctx, nurb, cn):
    """GLU_CULLING: True when every control point of a Bézier patch or curve segment
    ``cn`` (..., 3 or 4) lies outside one and the same plane of the view volume, so that
    its convex hull, and the surface in it, cannot be seen (libGLU's trivial reject)."""
    if not nurb.props[GLU_CULLING]:
        return False
    c, _ = _clip_coords(ctx, nurb, np.asarray(cn, np.float64).reshape(-1, cn.shape[-1]))
    x, y, z, w = c.T
    return any(bool(np.all(d < 0)) for d in (w + x, w - x, w + y, w - y, w + z, w - z))


def _window(ctx, nurb, pts):
    """Control points (..., 3 or 4) to window x, y (..., 2) with the current matrices (or
    gluLoadSamplingMatrices' while GLU_AUTO_LOAD_MATRIX is false)."""
    c, viewport = _clip_coords(ctx, nurb, pts)
    w = np.where(np.abs(c[..., 3:]) > 1e-12, c[..., 3:], 1e-12)
    ndc = c[..., :2] / w
    vx, vy, vw, vh = viewport
    return np.stack([vx + (ndc[..., 0] + 1) * 0.5 * vw, vy + (ndc[..., 1] + 1) * 0.5 * vh], -1)


def _steps(ctx, nurb, cn, s0, s1, t0, t1):
    """(s steps, t steps) of one Bézier patch (uorder, vorder, k) by the sampling method."""
    method = int(nurb.props[GLU_SAMPLING_METHOD])
    if method == GLU_DOMAIN_DISTANCE:
        return (max(1, math.ceil(nurb.props[GLU_U_STEP] * (s1 - s0))),
                max(1, math.ceil(nurb.props[GLU_V_STEP] * (t1 - t0))))
    win = _window(ctx, nurb, cn)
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
    surface (unless GLU_CULLING culls it), glMap2f of it and of the attribute surfaces,
    glMapGrid2f, then the patch's grid (glEvalMesh2) or, trimmed, its cells inside the
    trim loops; with
    GLU_NURBS_TESSELLATOR the same triangles go to the callbacks instead."""
    from . import capabilities, evaluators, queries
    surfaces, nurb.surfaces = nurb.surfaces or [], None
    loops, nurb.loops, nurb.trim = nurb.loops or [], None, None
    ctx = current()
    geom = [s for s in surfaces if s[0] in (GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4)]
    if not geom:
        return
    attrs = {}
    for s in surfaces:
        if s[0] not in (GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4):
            attrs[s[0]] = _patches(s)
    pos = _patches(geom[-1])
    display = int(nurb.props[GLU_DISPLAY_MODE])
    # per patch: True when no loop crosses it and it is kept whole (libGLU then tessellates
    # it as an untrimmed patch), False when a loop crosses it, None when it is trimmed away
    whole = [patch_kept(loops, s0, s1, t0, t1) for s0, s1, t0, t1, _ in pos]
    if int(nurb.props[GLU_NURBS_MODE]) == GLU_NURBS_TESSELLATOR:
        for k, (s0, s1, t0, t1, cn) in enumerate(pos):
            if whole[k] is None or culled(ctx, nurb, cn):
                continue
            if whole[k]:
                for mode, uv in _plan_primitives(_plan(ctx, nurb, cn, s0, s1, t0, t1)):
                    _emit(nurb, mode, _evaluate_patch(cn, attrs, k, s0, s1, t0, t1, uv))
                continue
            nu, nv = _steps(ctx, nurb, cn, s0, s1, t0, t1)
            tri = _domain_triangles(loops, s0, s1, t0, t1, nu, nv)
            if len(tri):
                uv = tri.reshape(-1, 2)
                _emit(nurb, GL_TRIANGLES, _evaluate_patch(cn, attrs, k, s0, s1, t0, t1, uv))
        return
    targets = [geom[-1][0]] + list(attrs)
    was = {t: bool(ctx.is_enabled(t)) for t in targets}
    grid = (np.asarray(queries.glGetIntegerv(GL_MAP2_GRID_SEGMENTS)).reshape(-1),
            np.asarray(queries.glGetFloatv(GL_MAP2_GRID_DOMAIN)).reshape(-1))
    for t in targets:
        capabilities.glEnable(t)
    outline = display == GLU_OUTLINE_POLYGON
    for k, (s0, s1, t0, t1, cn) in enumerate(pos):
        if culled(ctx, nurb, cn) or (whole[k] is None and display != GLU_OUTLINE_PATCH):
            continue
        evaluators.glMap2f(geom[-1][0], s0, s1, t0, t1, cn.astype(np.float32))
        for t, patches in attrs.items():
            a = patches[k] if k < len(patches) else patches[-1]
            evaluators.glMap2f(t, s0, s1, t0, t1, a[4].astype(np.float32))
        if whole[k] and display == GLU_FILL:
            _draw_plan(evaluators, _plan(ctx, nurb, cn, s0, s1, t0, t1))
            continue
        nu, nv = _steps(ctx, nurb, cn, s0, s1, t0, t1)
        # GLU_FILL: the grid with t running down, so that glEvalMesh2's strips turn
        # counterclockwise in (s, t), the way libGLU's triangles face (face culling keeps
        # what libGLU keeps); row j of the patch is row nv - 1 - j of that grid
        fill = display == GLU_FILL
        evaluators.glMapGrid2f(nu, s0, s1, nv, t1 if fill else t0, t0 if fill else t1)
        if display == GLU_OUTLINE_PATCH:
            if not loops:
                _outline(evaluators, _box(s0, s1, t0, t1, nu, nv))
            else:
                for loop in loops:
                    for piece in _pieces_in(loop, s0, s1, t0, t1):
                        _outline(evaluators, piece, closed=False)
            continue
        runs, tri = [(0, 0, nu, nv)], None          # (first row, i1, i2, rows)
        if not whole[k]:
            r, tri = _trim_cells(loops, s0, s1, t0, t1, nu, nv)
            runs = [(j, i1, i2, 1) for j, i1, i2 in r]
        for j, i1, i2, rows in runs:
            if outline:         # lines, never culled: libGLU outlines with line primitives
                evaluators.glEvalMesh2(GL_LINE, i1, i2, j, j + rows)
            else:
                evaluators.glEvalMesh2(GL_FILL, i1, i2, nv - j - rows, nv - j)
        if tri is not None:
            _triangles(evaluators, tri, outline)
    for t in targets:
        if not was[t]:
            capabilities.glDisable(t)
    (gu, gv), (u1, u2, v1, v2) = grid[0][:2], grid[1][:4]
    evaluators.glMapGrid2f(int(gu), u1, u2, int(gv), v1, v2)


def _plan(ctx, nurb, cn, s0, s1, t0, t1):
    """libGLU's tessellation of one untrimmed Bézier patch (:func:`.nurbstess.plan`)
    with the sampling matrices, tolerance and GLU_U_STEP / GLU_V_STEP of ``nurb``."""
    if not nurb.props[GLU_AUTO_LOAD_MATRIX] and nurb.sampling is not None:
        m, p, viewport = nurb.sampling
        mvp = p @ m
    else:
        mvp = mx.matmul(ctx.projection, ctx.modelview).astype(np.float64)
        viewport = ctx.rs.viewport
    spts = nurbstess.sampling_points(cn, mvp, viewport)
    method = {GLU_PATH_LENGTH: "path", GLU_PARAMETRIC_ERROR: "param",
              GLU_DOMAIN_DISTANCE: "domain"}[int(nurb.props[GLU_SAMPLING_METHOD])]
    how = (method, float(nurb.props[GLU_SAMPLING_TOLERANCE]),
           float(nurb.props[GLU_PARAMETRIC_TOLERANCE]),
           (float(nurb.props[GLU_U_STEP]), float(nurb.props[GLU_V_STEP])))
    return nurbstess.plan(spts, s0, s1, t0, t1, how)


def _draw_plan(evaluators, plan):
    """The plan as libGLU's renderer draws it: glBegin(GL_TRIANGLE_FAN / GL_QUAD_STRIP)
    with glEvalCoord2f, the grid as glMapGrid2f and glEvalMesh2(GL_FILL)."""
    for prim in plan:
        if prim[0] == "grid":
            u0, u1, nu, v0, v1, nv = prim[1:]
            evaluators.glMapGrid2f(nu, u0, u1, nv, v0, v1)
            evaluators.glEvalMesh2(GL_FILL, 0, nu, 0, nv)
        else:
            evaluators.eval_coords2(GL_TRIANGLE_FAN if prim[0] == "fan" else GL_QUAD_STRIP,
                                    prim[1])


def _plan_primitives(plan):
    """The plan as libGLU's GLU_NURBS_TESSELLATOR hands it over: [(GL mode, (m, 2) domain
    points)], the fans as GL_TRIANGLE_FAN and the grid as GL_QUAD_STRIPs (one per step
    of its longer direction, libnurbs' mapmesh2f with output_triangles)."""
    f32 = np.float32
    out = []
    for prim in plan:
        if prim[0] != "grid":
            out.append((GL_TRIANGLE_FAN if prim[0] == "fan" else GL_QUAD_STRIP,
                        np.asarray(prim[1], np.float64)))
            continue
        u0, u1, nu, v0, v1, nv = prim[1:]
        du, dv = f32(f32(u1 - u0) / f32(nu)), f32(f32(v1 - v0) / f32(nv))

        def at(x0, x1, d, n, i):
            return x1 if i == n else f32(x0 + f32(i * d))

        if nu >= nv:
            for i in range(nu):
                a, b = at(u0, u1, du, nu, i), at(u0, u1, du, nu, i + 1)
                vs = [at(v0, v1, dv, nv, j) for j in range(nv, -1, -1)]
                out.append((GL_QUAD_STRIP, np.array([(x, v) for v in vs for x in (a, b)],
                                                    np.float64)))
        else:
            for i in range(nv):
                a, b = at(v0, v1, dv, nv, i), at(v0, v1, dv, nv, i + 1)
                us = [at(u0, u1, du, nu, j) for j in range(nu, -1, -1)]
                out.append((GL_QUAD_STRIP, np.array([(u, y) for u in us for y in (b, a)],
                                                    np.float64)))
    return out


def _triangles(evaluators, tri, outline):
    """(m, 3, 2) domain triangles through the enabled maps: one GL_TRIANGLES, or with
    ``outline`` a GL_LINE_LOOP each."""
    if not len(tri):
        return
    if outline:
        for t in tri:
            _outline(evaluators, t)
        return
    # one call a display list records whole (glEvalCoord inside glBegin/glEnd is evaluated
    # when the list runs, with its maps)
    evaluators.eval_coords2(GL_TRIANGLES, tri.reshape(-1, 2))


def _outline(evaluators, uv, closed=True):
    """A GL_LINE_LOOP (or GL_LINE_STRIP) through the enabled maps at domain points uv."""
    if len(uv) < 2:
        return
    evaluators.eval_coords2(GL_LINE_LOOP if closed else GL_LINE_STRIP, uv)


def _box(s0, s1, t0, t1, nu, nv):
    """The boundary of a patch's domain, counterclockwise, at its grid's steps."""
    su, tv = np.linspace(s0, s1, nu + 1), np.linspace(t0, t1, nv + 1)
    return np.concatenate([np.stack([su, np.full_like(su, t0)], 1),
                           np.stack([np.full_like(tv, s1), tv], 1)[1:],
                           np.stack([su[::-1], np.full_like(su, t1)], 1)[1:],
                           np.stack([np.full_like(tv, s0), tv[::-1]], 1)[1:-1]])


def _pieces_in(loop, s0, s1, t0, t1):
    """The runs of a closed trim loop's points inside the patch domain [s0, s1] x [t0, t1]
    (its outline there, drawn with the patch's maps)."""
    closed = np.concatenate([loop, loop[:1]])
    eps = 1e-9
    inside = ((closed[:, 0] >= s0 - eps) & (closed[:, 0] <= s1 + eps)
              & (closed[:, 1] >= t0 - eps) & (closed[:, 1] <= t1 + eps))
    out, run = [], []
    for p, ok in zip(closed, inside):
        if ok:
            run.append(p)
        elif run:
            out.append(np.array(run))
            run = []
    if run:
        out.append(np.array(run))
    return out


# -- trimming -----------------------------------------------------------------------------

def winding(loops, pts):
    """Winding numbers (n,) int of the closed polygons ``loops`` [(m, 2)] around the
    domain points ``pts`` (n, 2): positive inside a counterclockwise loop."""
    pts = np.asarray(pts, np.float64).reshape(-1, 2)
    w = np.zeros(len(pts), np.int64)
    for L in loops:
        a, b = L, np.roll(L, -1, axis=0)
        px, py = pts[:, 0:1], pts[:, 1:2]
        up = (a[None, :, 1] <= py) & (b[None, :, 1] > py)
        down = (b[None, :, 1] <= py) & (a[None, :, 1] > py)
        cr = ((b[None, :, 0] - a[None, :, 0]) * (py - a[None, :, 1])
              - (px - a[None, :, 0]) * (b[None, :, 1] - a[None, :, 1]))
        w += (up & (cr > 0)).sum(1) - (down & (cr < 0)).sum(1)
    return w


def _clip(poly, x0, x1, y0, y1):
    """Sutherland-Hodgman: the closed polygon ``poly`` (m, 2) clipped to the rectangle
    [x0, x1] x [y0, y1] (orientation kept; it may run along the rectangle's edges)."""
    pts = [tuple(p) for p in poly]
    for axis, bound, keep_less in ((0, x0, False), (0, x1, True), (1, y0, False),
                                   (1, y1, True)):
        if not pts:
            break
        out = []
        for k in range(len(pts)):
            p, q = pts[k - 1], pts[k]
            pin = p[axis] <= bound if keep_less else p[axis] >= bound
            qin = q[axis] <= bound if keep_less else q[axis] >= bound
            if qin != pin:
                f = (bound - p[axis]) / (q[axis] - p[axis])
                x = (p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]))
                x = (bound, x[1]) if axis == 0 else (x[0], bound)
                out.append(x)
            if qin:
                out.append(q)
        pts = out
    return np.array(pts, np.float64).reshape(-1, 2)


def _area(poly):
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _tessellate_region(polys):
    """Triangles (m, 3, 2) of the region of positive winding number of ``polys``, by the
    GLU tessellator (GLU_TESS_WINDING_POSITIVE)."""
    from . import tess as T
    tris, cur = [], []
    t = T.gluNewTess()
    T.gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_POSITIVE)
    T.gluTessCallback(t, GLU_TESS_BEGIN, lambda mode: None)
    T.gluTessCallback(t, GLU_TESS_VERTEX, lambda d: cur.append(d))
    T.gluTessCallback(t, GLU_TESS_END, lambda: None)
    T.gluTessCallback(t, GLU_TESS_COMBINE, lambda c, d, w: (float(c[0]), float(c[1])))
    T.gluTessNormal(t, 0.0, 0.0, 1.0)
    T.gluTessBeginPolygon(t, None)
    for poly in polys:
        T.gluTessBeginContour(t)
        for p in poly:
            T.gluTessVertex(t, (float(p[0]), float(p[1]), 0.0), (float(p[0]), float(p[1])))
        T.gluTessEndContour(t)
    T.gluTessEndPolygon(t)
    T.gluDeleteTess(t)
    n = len(cur) // 3 * 3
    tris = np.array(cur[:n], np.float64).reshape(-1, 3, 2)
    return tris


def patch_kept(loops, s0, s1, t0, t1):
    """How the trim loops [(m, 2)] treat the patch [s0, s1] x [t0, t1]: True when none of
    their edges meets the closed rectangle and the rectangle lies where the winding number
    is positive (kept whole: libGLU then tessellates it as an untrimmed patch), None when
    it lies outside (trimmed away), False when an edge meets it, along its sides too (a
    loop's edge on a side replaces libGLU's sampled side with the loop's points).
    No loops: True."""
    if not loops:
        return True
    for L in loops:
        a, b = L, np.roll(L, -1, axis=0)
        # Liang-Barsky: the parameter interval of each edge inside the rectangle
        lo, hi = np.zeros(len(L)), np.ones(len(L))
        meets = np.ones(len(L), bool)
        for axis, (m0, m1) in enumerate(((s0, s1), (t0, t1))):
            x, d = a[:, axis], b[:, axis] - a[:, axis]
            flat = d == 0
            meets &= ~flat | ((x >= m0) & (x <= m1))
            with np.errstate(divide="ignore", invalid="ignore"):
                e0, e1 = (m0 - x) / d, (m1 - x) / d
            lo = np.where(flat, lo, np.maximum(lo, np.minimum(e0, e1)))
            hi = np.where(flat, hi, np.minimum(hi, np.maximum(e0, e1)))
        if np.any(meets & (lo <= hi)):
            return False
    centre = np.array([[(s0 + s1) / 2, (t0 + t1) / 2]])
    return True if winding(loops, centre)[0] > 0 else None


def _trim_cells(loops, s0, s1, t0, t1, nu, nv):
    """The grid of one patch (nu x nv cells over [s0, s1] x [t0, t1]) against the trim
    loops: (runs [(row j, first point i1, last point i2)] of cells wholly inside, for
    glEvalMesh2, and (m, 3, 2) domain triangles of the cells the loops cross, clipped to
    the kept region)."""
    us = s0 + (s1 - s0) * np.arange(nu + 1) / nu
    vs = t0 + (t1 - t0) * np.arange(nv + 1) / nv
    crossed = np.zeros((nv, nu), bool)
    for L in loops:
        a, b = L, np.roll(L, -1, axis=0)
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        i0 = np.clip(np.searchsorted(us, lo[:, 0], "right") - 1, 0, nu - 1)
        i1 = np.clip(np.searchsorted(us, hi[:, 0], "left") - 1, 0, nu - 1)
        j0 = np.clip(np.searchsorted(vs, lo[:, 1], "right") - 1, 0, nv - 1)
        j1 = np.clip(np.searchsorted(vs, hi[:, 1], "left") - 1, 0, nv - 1)
        keep = (hi[:, 0] >= s0) & (lo[:, 0] <= s1) & (hi[:, 1] >= t0) & (lo[:, 1] <= t1)
        for e in np.nonzero(keep)[0]:
            crossed[j0[e]:j1[e] + 1, max(i0[e], 0):i1[e] + 1] = True
    cu, cv = np.meshgrid((us[:-1] + us[1:]) / 2, (vs[:-1] + vs[1:]) / 2)
    inside = (winding(loops, np.stack([cu.ravel(), cv.ravel()], 1)) > 0).reshape(nv, nu)
    inside &= ~crossed
    runs = []
    for j in range(nv):
        row = np.concatenate([[False], inside[j], [False]])
        d = np.diff(row.astype(np.int8))
        for a, b in zip(np.nonzero(d == 1)[0], np.nonzero(d == -1)[0]):
            runs.append((j, int(a), int(b)))
    tris = []
    for j, i in zip(*np.nonzero(crossed)):
        polys = [c for c in (_clip(L, us[i], us[i + 1], vs[j], vs[j + 1]) for L in loops)
                 if len(c) >= 3 and abs(_area(c)) > 1e-14]
        if polys:
            tris.append(_tessellate_region(polys))
    tri = np.concatenate(tris) if tris else np.zeros((0, 3, 2))
    return runs, tri


def _domain_triangles(loops, s0, s1, t0, t1, nu, nv):
    """All the domain triangles (m, 3, 2) of one patch: its grid cells (two triangles
    each, as glEvalMesh2's strips cut them), trimmed by the loops."""
    us = s0 + (s1 - s0) * np.arange(nu + 1) / nu
    vs = t0 + (t1 - t0) * np.arange(nv + 1) / nv
    if loops:
        runs, tri = _trim_cells(loops, s0, s1, t0, t1, nu, nv)
    else:
        runs, tri = [(j, 0, nu) for j in range(nv)], np.zeros((0, 3, 2))
    out = [tri]
    for j, i1, i2 in runs:
        for i in range(i1, i2):
            a, b = (us[i], vs[j]), (us[i + 1], vs[j])
            c, d = (us[i + 1], vs[j + 1]), (us[i], vs[j + 1])
            out.append(np.array([[a, d, b], [b, d, c]], np.float64))
    return np.concatenate(out) if out else np.zeros((0, 3, 2))


def _evaluate_patch(cn, attrs, k, s0, s1, t0, t1, uv):
    """The surface (and attribute surfaces) of patch ``k`` at domain points uv (n, 2):
    {"vertex", "normal", "color", "texcoord": (n, components)} for the callbacks; the
    normal from the partial derivatives when no GL_MAP2_NORMAL surface is given."""
    u = (uv[:, 0] - s0) / (s1 - s0)
    v = (uv[:, 1] - t0) / (t1 - t0)
    P, du, dv = surface_derivatives(cn, u, v)
    P, du, dv = (np.asarray(x, np.float64) for x in (P, du, dv))
    out = {"vertex": P}
    for t, patches in attrs.items():
        a = patches[k] if k < len(patches) else patches[-1]
        out[_KIND[t]] = np.asarray(horner_surface(a[4], u, v), np.float64)
    if "normal" not in out:
        if P.shape[1] == 4:
            w = P[:, 3:4]
            du = du[:, :3] * w - du[:, 3:4] * P[:, :3]
            dv = dv[:, :3] * w - dv[:, 3:4] * P[:, :3]
        n = np.cross(du[:, :3], dv[:, :3])
        ln = np.linalg.norm(n, axis=1, keepdims=True)
        out["normal"] = n / np.where(ln > 0, ln, 1)
    return out
