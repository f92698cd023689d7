"""GLU NURBS curve and trimming cases (the Red Book's curve.c and trim.c and variations),
run on shadelab.gl and on Mesa with libGLU.

Same conventions as ``gl_cases.py`` (plain PyOpenGL names from ``gl``, clear to
(0, 0, 0, 0), draw with alpha > 0). libGLU's tessellation is its own (adaptive
boundary sampling, monotone regions), so the surfaces are sampled finely and the
comparison in ``test_nurbs.py`` asks for coverage and colours close to Mesa's, not the
same triangles. ``NURBS_CASES`` lists (name, program, width, height).
"""

from __future__ import annotations

import numpy as np

from tests.conformance.gl_cases import H, W, clear

KNOTS4 = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)


def _redbook_surface():
    """surface.c's control points: a 4 x 4 net over [-3, 3]^2, the middle four raised."""
    P = np.zeros((4, 4, 3), np.float32)
    for u in range(4):
        for v in range(4):
            P[u, v] = (2.0 * (u - 1.5), 2.0 * (v - 1.5),
                       3.0 if u in (1, 2) and v in (1, 2) else -3.0)
    return P


def _lit_view(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE, (0.7, 0.7, 0.7, 1.0))
    gl.glMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, 100.0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(45.0, W / H, 3.0, 8.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glRotatef(330.0, 1.0, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)


def _trim_loops(gl, nurb, outer=True):
    """trim.c's loops: the domain's edge (counterclockwise) and a hole of a NURBS curve
    and a piecewise-linear one (clockwise)."""
    if outer:
        gl.gluBeginTrim(nurb)
        gl.gluPwlCurve(nurb, np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], np.float32),
                       gl.GLU_MAP1_TRIM_2)
        gl.gluEndTrim(nurb)
    gl.gluBeginTrim(nurb)
    gl.gluNurbsCurve(nurb, KNOTS4, np.array([[0.25, 0.5], [0.25, 0.75], [0.75, 0.75],
                                             [0.75, 0.5]], np.float32), gl.GLU_MAP1_TRIM_2)
    gl.gluPwlCurve(nurb, np.array([[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], np.float32),
                   gl.GLU_MAP1_TRIM_2)
    gl.gluEndTrim(nurb)


def redbook_trim(gl):
    """The Red Book's trim.c: surface.c's lit hill with a heart-shaped hole, tolerance 5
    (finer than the book's 25, where libGLU's own boundary sampling shows)."""
    clear(gl)
    _lit_view(gl)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 5.0)
    gl.gluNurbsProperty(nurb, gl.GLU_DISPLAY_MODE, gl.GLU_FILL)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, KNOTS4, KNOTS4, _redbook_surface(), gl.GL_MAP2_VERTEX_3)
    _trim_loops(gl, nurb)
    gl.gluEndSurface(nurb)
    gl.gluDeleteNurbsRenderer(nurb)


def trim_island(gl):
    """Only an inner counterclockwise loop (a disc of a rational trim curve, GLU_MAP1_TRIM_3)
    keeps an island of the surface, unlit and coloured by a GL_MAP2_COLOR_4 surface."""
    clear(gl)
    _lit_view(gl)
    gl.glDisable(gl.GL_LIGHTING)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 5.0)
    colors = np.zeros((2, 2, 4), np.float32)
    colors[..., 3] = 1.0
    colors[1, :, 0] = 1.0
    colors[:, 1, 1] = 1.0
    colors[0, 0, 2] = 1.0
    knots2 = np.array([0, 0, 1, 1], np.float32)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, KNOTS4, KNOTS4, _redbook_surface(), gl.GL_MAP2_VERTEX_3)
    gl.gluNurbsSurface(nurb, knots2, knots2, colors, gl.GL_MAP2_COLOR_4)
    # a circle of radius 0.35 about (0.5, 0.5): four rational quadratic quarter arcs
    r, c, w = 0.35, 0.5, np.sqrt(0.5)
    pts = []
    for k in range(4):
        a0, a1 = k * np.pi / 2, (k + 1) * np.pi / 2
        p0 = (c + r * np.cos(a0), c + r * np.sin(a0))
        m = (a0 + a1) / 2                       # the corner of the arc's control triangle
        p1 = (c + r * np.sqrt(2) * np.cos(m), c + r * np.sqrt(2) * np.sin(m))
        pts += [(p0[0], p0[1], 1.0), (p1[0] * w, p1[1] * w, w)]
    pts.append(pts[0])
    knots = np.array([0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], np.float32)
    gl.gluBeginTrim(nurb)
    gl.gluNurbsCurve(nurb, knots, np.array(pts, np.float32), gl.GLU_MAP1_TRIM_3)
    gl.gluEndTrim(nurb)
    gl.gluEndSurface(nurb)


def redbook_curve(gl):
    """The Red Book's curve.c: a cubic NURBS curve (GL_MAP1_VERTEX_3), width 3, and its
    control points as yellow points."""
    clear(gl, depth=False)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluOrtho2D(-5.0, 5.0, -5.0, 5.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    ctl = np.array([[-4, -4, 0], [-2, 4, 0], [2, -4, 0], [4, 4, 0]], np.float32)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 5.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glLineWidth(3.0)
    gl.gluBeginCurve(nurb)
    gl.gluNurbsCurve(nurb, KNOTS4, ctl, gl.GL_MAP1_VERTEX_3)
    gl.gluEndCurve(nurb)
    gl.glLineWidth(1.0)
    gl.glPointSize(5.0)
    gl.glColor3f(1.0, 1.0, 0.0)
    gl.glBegin(gl.GL_POINTS)
    for p in ctl:
        gl.glVertex3f(*p)
    gl.glEnd()
    gl.glPointSize(1.0)


def curve_colored_knots(gl):
    """A quadratic NURBS curve of seven points with an interior double knot, coloured
    by a GL_MAP1_COLOR_4 curve, sampled by GLU_DOMAIN_DISTANCE."""
    clear(gl, depth=False)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluOrtho2D(0, W, 0, H)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    ctl = np.array([[10, 10, 0], [30, 80, 0], [50, 20, 0], [70, 85, 0], [90, 15, 0],
                    [110, 70, 0], [120, 30, 0]], np.float32)
    knots = np.array([0, 0, 0, 1, 2, 2, 3, 4, 4, 4], np.float32)
    cols = np.array([[1, 0, 0, 1], [1, 1, 0, 1], [0, 1, 0, 1], [0, 1, 1, 1], [0, 0, 1, 1],
                     [1, 0, 1, 1], [1, 1, 1, 1]], np.float32)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_METHOD, gl.GLU_DOMAIN_DISTANCE)
    gl.gluNurbsProperty(nurb, gl.GLU_U_STEP, 40.0)
    gl.glLineWidth(2.0)
    gl.gluBeginCurve(nurb)
    gl.gluNurbsCurve(nurb, knots, cols, gl.GL_MAP1_COLOR_4)
    gl.gluNurbsCurve(nurb, knots, ctl, gl.GL_MAP1_VERTEX_3)
    gl.gluEndCurve(nurb)
    gl.glLineWidth(1.0)


def _tessellator_view(gl, tolerance):
    """Cleared, the lit view, and a NURBS renderer in GLU_NURBS_TESSELLATOR mode at the
    sampling ``tolerance`` whose callbacks draw what they get (glBegin, glNormal3f,
    glVertex3f, glEnd)."""
    clear(gl)
    _lit_view(gl)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, tolerance)
    gl.gluNurbsProperty(nurb, gl.GLU_NURBS_MODE, gl.GLU_NURBS_TESSELLATOR)
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_BEGIN, lambda mode: gl.glBegin(mode))
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_NORMAL, lambda n: gl.glNormal3f(n[0], n[1], n[2]))
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_VERTEX, lambda v: gl.glVertex3f(v[0], v[1], v[2]))
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_END, lambda: gl.glEnd())
    return nurb


def tessellator_callbacks(gl):
    """trim.c's surface with GLU_NURBS_MODE = GLU_NURBS_TESSELLATOR: the callbacks get the
    triangles (and normals) and draw them with glBegin/glNormal/glVertex/glEnd."""
    nurb = _tessellator_view(gl, 5.0)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, KNOTS4, KNOTS4, _redbook_surface(), gl.GL_MAP2_VERTEX_3)
    _trim_loops(gl, nurb)
    gl.gluEndSurface(nurb)


def outline_patch(gl):
    """trim.c's surface in GLU_OUTLINE_PATCH: the trim loops drawn as lines on it."""
    clear(gl)
    _lit_view(gl)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glColor3f(1.0, 0.8, 0.2)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 5.0)
    gl.gluNurbsProperty(nurb, gl.GLU_DISPLAY_MODE, gl.GLU_OUTLINE_PATCH)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, KNOTS4, KNOTS4, _redbook_surface(), gl.GL_MAP2_VERTEX_3)
    _trim_loops(gl, nurb)
    gl.gluEndSurface(nurb)


def outline_polygon(gl, trimmed=False, fill=False, flip=False, cull=True):
    """surface.c's surface in GLU_OUTLINE_POLYGON, unlit, under GL_CULL_FACE (back faces
    culled): libGLU's outline lines (with ``trimmed``, trim.c's loops; with ``fill``, in
    GLU_FILL instead; with ``flip``, turned to show its back, where culling removes the
    filled surface but not the outline's lines; ``cull`` False: no GL_CULL_FACE); then a
    filled quad."""
    clear(gl)
    _lit_view(gl)
    if flip:
        gl.glRotatef(180.0, 0.0, 1.0, 0.0)
    gl.glDisable(gl.GL_LIGHTING)
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
    gl.glColor3f(0.3, 1.0, 0.6)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 25.0)
    gl.gluNurbsProperty(nurb, gl.GLU_DISPLAY_MODE,
                        gl.GLU_FILL if fill else gl.GLU_OUTLINE_POLYGON)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, KNOTS4, KNOTS4, _redbook_surface(), gl.GL_MAP2_VERTEX_3)
    if trimmed:
        _trim_loops(gl, nurb)
    gl.gluEndSurface(nurb)
    gl.glDisable(gl.GL_CULL_FACE)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-3.0, -3.0), (-2.0, -3.0), (-2.0, -2.0), (-3.0, -2.0)):
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def redbook_surface(gl):
    """The Red Book's surface.c: its lit hill untrimmed, tolerance 25 (libGLU's own
    tessellation, which shadelab.gl reproduces for untrimmed surfaces)."""
    clear(gl)
    _lit_view(gl)
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 25.0)
    gl.gluNurbsProperty(nurb, gl.GLU_DISPLAY_MODE, gl.GLU_FILL)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, KNOTS4, KNOTS4, _redbook_surface(), gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(nurb)


def surface_tessellator(gl):
    """surface.c's hill, tolerance 10, through GLU_NURBS_TESSELLATOR: the callbacks get
    libGLU's fans and quad strips with their normals and draw them."""
    nurb = _tessellator_view(gl, 10.0)
    gl.gluBeginSurface(nurb)
    gl.gluNurbsSurface(nurb, KNOTS4, KNOTS4, _redbook_surface(), gl.GL_MAP2_VERTEX_3)
    gl.gluEndSurface(nurb)


NURBS_CASES = [(f.__name__, f, W, H) for f in (redbook_trim, trim_island, redbook_curve,
                                               curve_colored_knots, tessellator_callbacks,
                                               outline_patch, redbook_surface,
                                               surface_tessellator)]


# --------------------------------------------------------------------------------------
# GLU_CULLING: seen only through GLU_NURBS_TESSELLATOR callbacks (a culled patch lies
# outside the view volume, so it draws nothing either way)
# --------------------------------------------------------------------------------------

STRIP_KNOTS = np.array([0, 0, 0, 0, 1, 2, 3, 3, 3, 3], np.float32)
"""Cubic knots of 6 control points: three Bézier pieces, s in [0, 1], [1, 2], [2, 3]."""


def culling_program(gl, culling, shift=0.0, curve=False):
    """A strip of three cubic Bézier patches along x (or, with ``curve``, a curve of three
    segments) over x in [-1.5 + shift, 8.5 + shift], seen through glOrtho(-1, 1, -1, 1);
    GLU_CULLING ``culling``; GLU_NURBS_TESSELLATOR callbacks collect the vertices.
    Returns, per piece (by the x of its vertices: the pieces' control points lie in
    [-1.5, 2], [1, 5], [4, 8.5] plus ``shift``), how many vertices libGLU handed over."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glViewport(0, 0, 64, 64)
    xs = np.array([-1.5, 0.0, 2.0, 4.5, 6.5, 8.5]) + shift
    verts = []
    nurb = gl.gluNewNurbsRenderer()
    gl.gluNurbsProperty(nurb, gl.GLU_CULLING, gl.GL_TRUE if culling else gl.GL_FALSE)
    gl.gluNurbsProperty(nurb, gl.GLU_SAMPLING_TOLERANCE, 50.0)
    gl.gluNurbsProperty(nurb, gl.GLU_NURBS_MODE, gl.GLU_NURBS_TESSELLATOR)
    gl.gluNurbsCallback(nurb, gl.GLU_NURBS_VERTEX, lambda v: verts.append(float(v[0])))
    if curve:
        ctl = np.stack([xs, 0.3 * np.sin(xs), np.zeros(6)], 1).astype(np.float32)
        gl.gluBeginCurve(nurb)
        gl.gluNurbsCurve(nurb, STRIP_KNOTS, ctl, gl.GL_MAP1_VERTEX_3)
        gl.gluEndCurve(nurb)
    else:
        P = np.zeros((6, 4, 3), np.float32)
        for u in range(6):
            for v in range(4):
                P[u, v] = (xs[u], -0.6 + 0.4 * v, 0.2 * ((u + v) % 2))
        gl.gluBeginSurface(nurb)
        gl.gluNurbsSurface(nurb, STRIP_KNOTS, np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32),
                           P, gl.GL_MAP2_VERTEX_3)
        gl.gluEndSurface(nurb)
    gl.gluDeleteNurbsRenderer(nurb)
    x = np.array(verts) - shift
    # piece k's surface lies in its control points' hull: pieces meet at x 0.667, 4.5
    bounds = (-np.inf, 0.6, 0.7, 4.4, 4.6, np.inf)
    return [int(((x > bounds[2 * k]) & (x < bounds[2 * k + 1])).sum()) for k in range(3)]
