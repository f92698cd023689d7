"""GLU NURBS surfaces: the Bézier decomposition against de Boor's algorithm, the
tessellation of untrimmed surfaces against the installed libGLU's calls, properties
and errors."""

import math
import os

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl.api.evaluators import horner_curve
from shadelab.gl.api.nurbs import _steps, bezier_segments


def de_boor(knots, P, order, u):
    """The B-spline curve of ``P`` (n, k) at u, by de Boor's algorithm (float64)."""
    n = len(P)
    k = min(max(int(np.searchsorted(knots, u, side="right")) - 1, order - 1), n - 1)
    d = [P[j + k - order + 1].astype(np.float64) for j in range(order)]
    for r in range(1, order):
        for j in range(order - 1, r - 1, -1):
            i = j + k - order + 1
            den = knots[i + order - r] - knots[i]
            a = 0.0 if den == 0 else (u - knots[i]) / den
            d[j] = (1 - a) * d[j - 1] + a * d[j]
    return d[order - 1]


@pytest.mark.parametrize("order,n,seed", [(4, 4, 0), (4, 7, 1), (3, 6, 2), (2, 5, 3), (4, 9, 4)])
def test_bezier_pieces_trace_the_b_spline(order, n, seed):
    rng = np.random.default_rng(seed)
    inner = np.sort(rng.uniform(0, 1, n - order))
    if seed == 4:
        inner[1] = inner[0]                       # a double knot
    knots = np.concatenate([np.zeros(order), inner, np.ones(order)])
    P = rng.uniform(-3, 3, (n, 3))
    segs = bezier_segments(knots, P, order)
    assert segs[0][0] == 0.0 and segs[-1][1] == 1.0
    for a, b, cp in segs:
        for t in (0.0, 0.3, 0.7, 1.0):
            u = a + t * (b - a)
            got = horner_curve(cp.astype(np.float32)[None], np.array([t], np.float32))[0]
            np.testing.assert_allclose(got, de_boor(knots, P, order, min(u, 1 - 1e-12)),
                                       atol=2e-4)


def red_hill():
    p = np.zeros((4, 4, 3))
    for u in range(4):
        for v in range(4):
            p[u, v] = (2.0 * u, 2.0 * v, 6.0 if u in (1, 2) and v in (1, 2) else 0.0)
    p[3, 3, 2], p[0, 0, 2] = 6.0, 1.0
    return p


def test_path_length_sampling_gives_libglus_grid():
    """The grid of trimmed surfaces (``_steps``) for the red hill of glut_molehill.py, at
    tolerance 5 in a 160 x 120 window: 34 x 33, the steps libGLU takes along the hill's
    top and right sides (its interior grid is twice as fine, test below)."""
    with G.Context(160, 120) as ctx:
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluPerspective(55.0, 1.0, 2.0, 24.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glTranslatef(0.0, 0.0, -15.0)
        G.glRotatef(330.0, 1.0, 0.0, 0.0)
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, 5.0)
        assert _steps(ctx, nurb, red_hill(), 0, 1, 0, 1) == (34, 33)
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_METHOD, G.GLU_DOMAIN_DISTANCE)
        G.gluNurbsProperty(nurb, G.GLU_U_STEP, 10)
        G.gluNurbsProperty(nurb, G.GLU_V_STEP, 4)
        assert _steps(ctx, nurb, red_hill(), 0, 1, 0, 0.5) == (10, 2)


def test_surface_draws_and_leaves_the_evaluator_state():
    knots = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
    with G.Context(64, 48):
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluPerspective(55.0, 4 / 3, 2.0, 24.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glTranslatef(-3.0, -3.0, -12.0)
        G.glMapGrid2f(3, 0.0, 1.0, 5, 0.0, 1.0)
        nurb = G.gluNewNurbsRenderer()
        G.gluBeginSurface(nurb)
        G.gluNurbsSurface(nurb, knots, knots, red_hill().astype(np.float32), G.GL_MAP2_VERTEX_3)
        G.gluEndSurface(nurb)
        img = np.asarray(G.glReadPixels(0, 0, 64, 48, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
        assert (img.reshape(48, 64, 4)[..., 0] == 255).sum() > 300          # white surface
        assert not G.glIsEnabled(G.GL_MAP2_VERTEX_3)
        assert G.glGetIntegerv(G.GL_MAP2_GRID_SEGMENTS).tolist() == [3, 5]
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, -1.0)
        G.gluNurbsSurface(nurb, knots, knots, red_hill(), 0x1234)
        assert nurb.errors == [G.GLU_INVALID_VALUE, G.GLU_INVALID_ENUM]
        assert G.gluGetNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE) == 50.0
        G.gluNurbsProperty(nurb, G.GLU_DISPLAY_MODE, G.GLU_OUTLINE_POLYGON)
        assert G.gluGetNurbsProperty(nurb, G.GLU_DISPLAY_MODE) == G.GLU_OUTLINE_POLYGON
        G.gluNurbsProperty(nurb, G.GLU_DISPLAY_MODE, 0x1234)
        assert nurb.errors[-1] == G.GLU_INVALID_ENUM
        assert G.glGetError() == G.GL_NO_ERROR


def _circle_curve():
    """The unit circle as a rational quadratic NURBS (nine homogeneous points, knots at
    the quarters): the textbook construction, weights 1 and sqrt(2) / 2."""
    w = np.sqrt(0.5)
    xy = [(1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1), (1, 0)]
    P = np.array([(x * (w if k % 2 else 1), y * (w if k % 2 else 1), 0.0, w if k % 2 else 1)
                  for k, (x, y) in enumerate(xy)], np.float32)
    knots = np.array([0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4], np.float32)
    return knots, P


def test_rational_circle_lies_on_the_circle():
    """GLU_NURBS_TESSELLATOR hands over the sampled curve: every vertex of the rational
    quadratic circle is on the unit circle (to float32 rounding), the line strips close
    up, and the chords are as fine as the tolerance asks (sagitta <= tolerance / scale)."""
    with G.Context(200, 200):
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluOrtho2D(-1.25, 1.25, -1.25, 1.25)          # 80 pixels per unit
        knots, P = _circle_curve()
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_NURBS_MODE, G.GLU_NURBS_TESSELLATOR)
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, 2.0)
        strips, modes = [], []
        G.gluNurbsCallback(nurb, G.GLU_NURBS_BEGIN, lambda m: (modes.append(m), strips.append([])))
        G.gluNurbsCallback(nurb, G.GLU_NURBS_VERTEX, lambda v: strips[-1].append(v))
        G.gluBeginCurve(nurb)
        G.gluNurbsCurve(nurb, knots, P, G.GL_MAP1_VERTEX_4)
        G.gluEndCurve(nurb)
        assert set(modes) == {G.GL_LINE_STRIP} and len(strips) == 4      # one per quarter
        V = np.concatenate([np.array(s) for s in strips])
        np.testing.assert_allclose(np.hypot(V[:, 0], V[:, 1]), 1.0, atol=1e-6)
        np.testing.assert_allclose(V[0], V[-1], atol=1e-6)
        for s in strips:
            s = np.array(s)[:, :2]
            half = np.linalg.norm(np.diff(s, axis=0), axis=1).max() / 2
            assert 1 - np.sqrt(1 - half ** 2) <= 2.0 / 80      # the sagitta of the chord
        assert G.glGetError() == G.GL_NO_ERROR


def test_trimmed_surface_triangles_cover_the_kept_domain():
    """The triangles of a trimmed plane (GLU_NURBS_TESSELLATOR) lie on it and cover the
    domain less the hole: area 1 - the hole's, to the sampling of the hole's NURBS arc."""
    knots = np.array([0, 0, 1, 1], np.float32)
    plane = np.array([[[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [1, 1, 0]]], np.float32)
    hole_arc = np.array([[0.25, 0.5], [0.25, 0.75], [0.75, 0.75], [0.75, 0.5]], np.float32)
    k4 = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
    with G.Context(100, 100):
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluOrtho2D(0, 1, 0, 1)
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_NURBS_MODE, G.GLU_NURBS_TESSELLATOR)
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, 10.0)
        got = []
        G.gluNurbsCallback(nurb, G.GLU_NURBS_VERTEX, lambda v: got.append(v))
        G.gluBeginSurface(nurb)
        G.gluNurbsSurface(nurb, knots, knots, plane, G.GL_MAP2_VERTEX_3)
        G.gluBeginTrim(nurb)                # the outer loop (a hole alone keeps nothing,
        G.gluPwlCurve(nurb, np.array([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], np.float32),
                      G.GLU_MAP1_TRIM_2)    # as in libGLU)
        G.gluEndTrim(nurb)
        G.gluBeginTrim(nurb)
        G.gluNurbsCurve(nurb, k4, hole_arc, G.GLU_MAP1_TRIM_2)
        G.gluPwlCurve(nurb, np.array([[0.75, 0.5], [0.5, 0.25], [0.25, 0.5]], np.float32),
                      G.GLU_MAP1_TRIM_2)
        G.gluEndTrim(nurb)
        G.gluEndSurface(nurb)
        T = np.array(got).reshape(-1, 3, 3)
        assert np.abs(T[..., 2]).max() < 1e-6
        a = T[:, 1, :2] - T[:, 0, :2]
        b = T[:, 2, :2] - T[:, 0, :2]
        area = np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]).sum() / 2
        # the hole: the triangle under y = 0.5 (area 1/16) and the region between the
        # cubic arc and y = 0.5 (integrated finely)
        t = np.linspace(0, 1, 20001)
        c = hole_arc.astype(np.float64)
        B = ((1 - t) ** 3)[:, None] * c[0] + (3 * t * (1 - t) ** 2)[:, None] * c[1] + \
            (3 * t ** 2 * (1 - t))[:, None] * c[2] + (t ** 3)[:, None] * c[3]
        cap = -np.trapezoid(B[:, 1] - 0.5, B[:, 0])
        assert area == pytest.approx(1 - 1 / 16 - abs(cap), abs=2e-3)


def test_trim_and_curve_errors_reach_the_error_callback():
    codes = []
    nurb = G.gluNewNurbsRenderer()
    G.gluNurbsCallback(nurb, G.GLU_NURBS_ERROR, codes.append)
    with G.Context(8, 8):
        G.gluBeginTrim(nurb)                                   # outside a surface
        G.gluPwlCurve(nurb, np.zeros((2, 2), np.float32), G.GLU_MAP1_TRIM_2)
        G.gluNurbsProperty(nurb, G.GLU_NURBS_MODE, 0x1234)
        G.gluBeginSurface(nurb)
        G.gluBeginTrim(nurb)
        G.gluBeginTrim(nurb)                                   # nested
        G.gluEndTrim(nurb)
        G.gluEndSurface(nurb)
        G.gluNurbsCurve(nurb, np.zeros(3, np.float32), np.zeros((4, 3), np.float32),
                        G.GL_MAP1_VERTEX_3)                    # order < 1
    assert codes == [G.GLU_NURBS_ERROR15, G.GLU_NURBS_ERROR14, G.GLU_INVALID_ENUM,
                     G.GLU_NURBS_ERROR13, G.GLU_INVALID_VALUE]
    assert nurb.errors == codes


def test_sampling_matrices_replace_the_gl_ones():
    """With GLU_AUTO_LOAD_MATRIX false the steps follow gluLoadSamplingMatrices, not GL's
    matrices and viewport."""
    with G.Context(160, 120) as ctx:
        G.glMatrixMode(G.GL_PROJECTION)
        G.gluPerspective(55.0, 1.0, 2.0, 24.0)
        G.glMatrixMode(G.GL_MODELVIEW)
        G.glTranslatef(0.0, 0.0, -15.0)
        G.glRotatef(330.0, 1.0, 0.0, 0.0)
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, 5.0)
        model = G.glGetFloatv(G.GL_MODELVIEW_MATRIX)
        proj = G.glGetFloatv(G.GL_PROJECTION_MATRIX)
        G.gluLoadSamplingMatrices(nurb, model, proj, (0, 0, 160, 120))
        G.gluNurbsProperty(nurb, G.GLU_AUTO_LOAD_MATRIX, 0.0)
        assert _steps(ctx, nurb, red_hill(), 0, 1, 0, 1) == (34, 33)
        G.glViewport(0, 0, 320, 120)
        G.gluNurbsProperty(nurb, G.GLU_AUTO_LOAD_MATRIX, 1.0)
        wide = _steps(ctx, nurb, red_hill(), 0, 1, 0, 1)      # GL's, in a wider viewport
        assert wide[0] > 34
        G.glViewport(0, 0, 160, 120)
        G.glLoadIdentity()                                   # GL's matrices: not used
        G.gluLoadSamplingMatrices(nurb, model, proj, (0, 0, 320, 120))
        G.gluNurbsProperty(nurb, G.GLU_AUTO_LOAD_MATRIX, 0.0)
        assert _steps(ctx, nurb, red_hill(), 0, 1, 0, 1) == wide


# -- against the installed libGLU -----------------------------------------------------------

def _molehill_hills():
    """glut_molehill.py's four control nets (4, 4, 4, 3)."""
    pts = np.zeros((4, 4, 4, 3))
    for u in range(4):
        for v in range(4):
            pts[:, u, v] = [(2.0 * u, 2.0 * v, 0), (2.0 * u - 6, 2.0 * v - 6, 0),
                            (2.0 * u - 6, 2.0 * v, 0), (2.0 * u, 2.0 * v - 6, 0)]
            if u in (1, 2) and v in (1, 2):
                pts[0, u, v, 2] = 6.0
                pts[1, u, v, 2] = 15.0 if (u, v) == (1, 1) else -2.0
                pts[2, u, v, 2] = 11.0 if (u, v) == (1, 2) else 2.0
            if u != 0 and v in (1, 2):
                pts[3, u, v, 2] = -2.0 if v == 1 else 5.0
    pts[0, 3, 3, 2], pts[1, 0, 0, 2] = 6.0, -2.0
    pts[0, 0, 0, 2] = pts[1, 3, 3, 2] = pts[2, 3, 0, 2] = pts[3, 0, 3, 2] = 1.0
    return pts.astype(np.float32)


@pytest.fixture(scope="module")
def libglu(tmp_path_factory):
    """Run tests/gl/nurbs_recorder.c over the installed libGLU: fn(mv, proj, viewport, props,
    surfaces [(sknots, tknots, (ns, nt, k) points[, trim loops])], tess) -> per surface
    [prims]: renderer
    ("fan"/"qstrip", (m, 2) uv) and ("grid", u0, u1, nu, v0, v1, nv); tessellator (mode,
    (m, 3) vertices)."""
    import shutil
    import subprocess
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        pytest.skip("no C compiler (apt-get install gcc libglu1-mesa-dev)")
    exe = tmp_path_factory.mktemp("nurbsrec") / "rec"
    src = os.path.join(os.path.dirname(__file__), "nurbs_recorder.c")
    r = subprocess.run([cc, "-O1", "-rdynamic", "-o", str(exe), src, "-lGLU", "-lGL"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip("libGLU development files missing (apt-get install libglu1-mesa-dev): "
                    + r.stderr.strip()[-200:])

    def trim_lines(trims):
        """trims: loops [[("pwl", (n, 2)) or ("curve", order, knots, (n, 2))]]."""
        out = []
        for loop in trims:
            out.append("T")
            for piece in loop:
                if piece[0] == "pwl":
                    pts = np.ravel(piece[1])
                    out.append(f"W {len(pts) // 2} " + " ".join(repr(float(x)) for x in pts))
                else:
                    _, order, kn, pts = piece
                    out.append(f"Q {order} {len(pts)} " + " ".join(
                        repr(float(x)) for x in np.concatenate([np.ravel(kn), np.ravel(pts)])))
            out.append("Y")
        return out

    def run(mv, proj, viewport, props, surfaces, tess=False):
        tol, method, us, vs = props
        lines = [" ".join(repr(float(x)) for x in np.asarray(mv, np.float32).T.reshape(-1)),
                 " ".join(repr(float(x)) for x in np.asarray(proj, np.float32).T.reshape(-1)),
                 " ".join(str(int(x)) for x in viewport),
                 f"{tol} {int(method)} {us} {vs} {int(tess)}"]
        for sk, tk, P, *trims in surfaces:
            ns, nt, k = P.shape
            lines += ["S", f"P {len(sk) - ns} {len(tk) - nt} {ns} {nt} "
                      f"{G.GL_MAP2_VERTEX_3 if k == 3 else G.GL_MAP2_VERTEX_4} {k} "
                      + " ".join(repr(float(x)) for x in np.concatenate(
                          [np.ravel(sk), np.ravel(tk), np.ravel(P)]))]
            lines += trim_lines(trims[0] if trims else []) + ["X"]
        txt = subprocess.run([str(exe)], input="\n".join(lines), capture_output=True,
                             text=True, check=True).stdout
        out, grid = [], None
        for line in txt.splitlines():
            w = line.split()
            if w[0] == "S":
                out.append([])
            elif w[0] == "B":
                out[-1].append([int(w[1]), []])
            elif w[0] in ("C", "V"):
                out[-1][-1][1].append([float.fromhex(x) for x in w[1:]])
            elif w[0] == "G":
                grid = (float.fromhex(w[2]), float.fromhex(w[3]), int(w[1]),
                        float.fromhex(w[5]), float.fromhex(w[6]), int(w[4]))
            elif w[0] == "M":
                out[-1].append(("grid",) + grid)
        return out
    return run


def _ours(ctx, nurb, sk, tk, P):
    """Our plan for each Bézier patch of a surface, in libGLU's recorded form."""
    from shadelab.gl.api.nurbs import _patches, _plan
    out = []
    for s0, s1, t0, t1, cn in _patches((G.GL_MAP2_VERTEX_3, np.asarray(sk, np.float64),
                                        np.asarray(tk, np.float64), P.astype(np.float64),
                                        len(sk) - P.shape[0], len(tk) - P.shape[1])):
        for p in _plan(ctx, nurb, cn, s0, s1, t0, t1):
            if p[0] == "grid":
                out.append(("grid",) + tuple(float(x) for x in p[1:]))
            else:
                out.append([G.GL_TRIANGLE_FAN if p[0] == "fan" else G.GL_QUAD_STRIP,
                            p[1].astype(np.float64).tolist()])
    return out


def _canonical(prims):
    """The primitives with each run of consecutive cut-side fans (three points along one
    side of the domain, where libGLU cuts a patch) sorted: their order within a run
    follows libnurbs' linked lists of arcs, which is not reproduced."""
    def flat(p):
        if p[0] == "grid":
            return False
        a = np.array(p[1])
        return len(a) == 3 and (len(set(a[:, 0])) == 1 or len(set(a[:, 1])) == 1)
    out, run = [], []
    for p in prims:
        if flat(p):
            run.append(list(p))
            continue
        out += sorted(run, key=repr)
        run = []
        out.append(list(p))
    return out + sorted(run, key=repr)


def _view(size, setup):
    ctx = G.Context(*size)
    ctx.__enter__()
    setup()
    mv = np.asarray(G.glGetFloatv(G.GL_MODELVIEW_MATRIX), np.float32).reshape(4, 4).T
    pr = np.asarray(G.glGetFloatv(G.GL_PROJECTION_MATRIX), np.float32).reshape(4, 4).T
    return ctx, mv, pr


def _molehill_view():
    G.glMatrixMode(G.GL_PROJECTION)
    G.gluPerspective(55.0, 1.0, 2.0, 24.0)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glTranslatef(0.0, 0.0, -15.0)
    G.glRotatef(330.0, 1.0, 0.0, 0.0)


def _two_span():
    """A cubic NURBS of 6 x 5 control points (two spans in s, with a non-uniform knot;
    two in t), heights from a fixed seed."""
    rng = np.random.default_rng(7)
    P = np.zeros((6, 5, 3), np.float32)
    for i in range(6):
        for j in range(5):
            P[i, j] = (1.2 * i - 3, 1.5 * j - 3, rng.uniform(-1.5, 2.5))
    sk = np.array([0, 0, 0, 0, 0.4, 0.7, 1, 1, 1, 1], np.float32)
    tk = np.array([0, 0, 0, 0, 0.5, 1, 1, 1, 1], np.float32)
    return sk, tk, P


@pytest.mark.glu
@pytest.mark.parametrize("case", ["molehill", "two_span_50", "two_span_8", "domain",
                                  "parametric", "parametric_fine", "coarse", "coarser",
                                  "cut", "cut_parametric", "cut_to_the_limit"])
def test_untrimmed_tessellation_is_libglus(libglu, case):
    """Every fan, strip and grid libGLU's renderer issues (glEvalCoord2f points, exact
    float32; glMapGrid2 / glEvalMesh2 arguments) is ours, in the same order (bar the
    order within runs of cut-side fans, ``_canonical``): the
    molehill hills (two of them cut in parts), a two-span surface at four path-length
    tolerances (the coarse ones with no inner line, triangulateRect's fans and strips),
    two parametric-error ones, with GLU_DOMAIN_DISTANCE, and with GLU_U_STEP /
    GLU_V_STEP so low that its patches are cut again and again (the cut sides' zero-area
    fans included, as libGLU draws them)."""
    size = (160, 120) if case == "molehill" else (200, 150)
    knots = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
    if case == "molehill":
        ctx, mv, pr = _view(size, _molehill_view)
        surfaces = [(knots, knots, h) for h in _molehill_hills()]
        props = (5.0, G.GLU_PATH_LENGTH, 100.0, 100.0)
    else:
        def setup():
            G.glMatrixMode(G.GL_PROJECTION)
            G.gluPerspective(45.0, 4 / 3, 1.0, 30.0)
            G.glMatrixMode(G.GL_MODELVIEW)
            G.gluLookAt(2.0, -7.0, 6.0, 0, 0, 0, 0, 0, 1)
        ctx, mv, pr = _view(size, setup)
        surfaces = [_two_span()]
        props = {"two_span_50": (50.0, G.GLU_PATH_LENGTH, 100.0, 100.0),
                 "two_span_8": (8.0, G.GLU_PATH_LENGTH, 100.0, 100.0),
                 "domain": (50.0, G.GLU_DOMAIN_DISTANCE, 20.0, 13.0),
                 "parametric": (0.5, G.GLU_PARAMETRIC_ERROR, 100.0, 100.0),
                 "parametric_fine": (0.05, G.GLU_PARAMETRIC_ERROR, 100.0, 100.0),
                 "coarse": (150.0, G.GLU_PATH_LENGTH, 100.0, 100.0),
                 "coarser": (600.0, G.GLU_PATH_LENGTH, 100.0, 100.0),
                 "cut": (8.0, G.GLU_PATH_LENGTH, 10.0, 7.0),
                 "cut_parametric": (0.1, G.GLU_PARAMETRIC_ERROR, 12.0, 5.0),
                 "cut_to_the_limit": (20.0, G.GLU_PATH_LENGTH, 1.0, 1.0)}[case]
    try:
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, props[0])
        G.gluNurbsProperty(nurb, G.GLU_PARAMETRIC_TOLERANCE, props[0])
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_METHOD, props[1])
        G.gluNurbsProperty(nurb, G.GLU_U_STEP, props[2])
        G.gluNurbsProperty(nurb, G.GLU_V_STEP, props[3])
        ref = libglu(mv, pr, (0, 0) + size, props, surfaces)
        for k, (sk, tk, P) in enumerate(surfaces):
            theirs, ours = _canonical(ref[k]), _canonical(_ours(ctx, nurb, sk, tk, P))
            assert len(ours) == len(theirs), (k, len(ours), len(theirs))
            for a, b in zip(ours, theirs):
                assert list(a) == list(b), (k, a, b)
    finally:
        ctx.__exit__(None, None, None)


@pytest.mark.glu
@pytest.mark.parametrize("hill", [0, 1, 2])
def test_tessellator_callbacks_are_libglus(libglu, hill):
    """GLU_NURBS_TESSELLATOR: the primitives (fans, then the grid's quad strips; for the
    cut hills 1 and 2 per part, the cut sides' fans first) and their vertex counts are
    libGLU's, the vertices equal to float32 rounding."""
    knots = np.array([0, 0, 0, 0, 1, 1, 1, 1], np.float32)
    hills = _molehill_hills()
    ctx, mv, pr = _view((160, 120), _molehill_view)
    try:
        ref = libglu(mv, pr, (0, 0, 160, 120), (5.0, G.GLU_PATH_LENGTH, 100.0, 100.0),
                     [(knots, knots, hills[hill])], tess=True)[0]
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, 5.0)
        G.gluNurbsProperty(nurb, G.GLU_NURBS_MODE, G.GLU_NURBS_TESSELLATOR)
        got = []
        G.gluNurbsCallback(nurb, G.GLU_NURBS_BEGIN, lambda m: got.append([m, []]))
        G.gluNurbsCallback(nurb, G.GLU_NURBS_VERTEX, lambda v: got[-1][1].append(v))
        G.gluBeginSurface(nurb)
        G.gluNurbsSurface(nurb, knots, knots, hills[hill], G.GL_MAP2_VERTEX_3)
        G.gluEndSurface(nurb)
    finally:
        ctx.__exit__(None, None, None)
    assert [(m, len(v)) for m, v in got] == [(m, len(v)) for m, v in ref]
    for (_, a), (_, b) in zip(got, ref):
        np.testing.assert_allclose(np.array(a), np.array(b), atol=2e-5)


def _with_area(prims):
    """The primitives less the fans along one side of the domain (zero area: they draw
    nothing). libGLU adds them where a neighbouring patch is split, at the split's
    point on the side they share."""
    return [p for p in prims if p[0] == "grid" or len(p[1]) != 3
            or len({q[0] for q in p[1]}) > 1 and len({q[1] for q in p[1]}) > 1]


def _damped_surface(t):
    """PyOpenGL-Demo's proesch/nurbs.py surface: 15 x 15 control points of a damped
    oscillation, cubic, knots clamped to two zeros and two ones (domain [1/14, 13/14])."""
    P = np.zeros((15, 15, 3))
    for i in range(15):
        for j in range(15):
            u, v = -1 + i / 7, -1 + j / 7
            r2 = u * u + v * v
            P[i, j] = (u, v, 0.5 * math.exp(-r2 / 0.5) * math.cos(4 * math.pi * math.sqrt(r2) - t))
    knots = np.array([0.0, 0.0] + [i / 14 for i in range(15)] + [1.0, 1.0], np.float32)
    return knots, knots, P.astype(np.float32)


def _circle_trim(centre, radius):
    """A clockwise cubic trim circle as the program gives it: 16 points and the first three
    again, uniform knots."""
    a = -2 * np.pi * np.arange(16) / 16
    pts = np.stack([centre[0] + radius * np.cos(a), centre[1] + radius * np.sin(a)], 1)
    pts = np.concatenate([pts, pts[:3]]).astype(np.float32)
    return [("curve", 4, np.arange(len(pts) + 4, dtype=np.float32) / (len(pts) + 3), pts)]


def _pwl(pts):
    return [("pwl", np.array(pts, np.float32))]


def _give_trims(nurb, trims):
    for loop in trims:
        G.gluBeginTrim(nurb)
        for piece in loop:
            if piece[0] == "pwl":
                G.gluPwlCurve(nurb, piece[1], G.GLU_MAP1_TRIM_2)
            else:
                G.gluNurbsCurve(nurb, piece[2], piece[3], G.GLU_MAP1_TRIM_2)
        G.gluEndTrim(nurb)


@pytest.mark.glu
@pytest.mark.parametrize("case", ["holes", "holes_far", "aligned"])
def test_trimmed_surface_keeps_libglus_untouched_patches(libglu, case):
    """A trimmed surface: every Bézier patch that no trim loop meets and that is kept whole
    is tessellated exactly as libGLU tessellates it (the untrimmed plan), and libGLU draws
    nothing in the patches trimmed away. The program's two holes (a square and a NURBS
    circle) with its enclosing loop outside the domain, seen near and far (the display
    list compiled under other matrices); and loops along the patch sides (the domain's
    edge and a hole of four whole patches), where the sides touched are libGLU's own, with
    a hole that holds four patches whole (libGLU draws nothing there)."""
    from shadelab.gl.api.nurbs import _patches, _plan, patch_kept
    sk, tk, P = _damped_surface(0.05)
    lo, hi, h0, h1 = 1 / 14, 13 / 14, 4.5 / 14, 7.5 / 14
    if case == "aligned":
        a0, a1, b0, b1 = 9 / 14, 11 / 14, 2 / 14, 4 / 14
        trims = [_pwl([[lo, lo], [hi, lo], [hi, hi], [lo, hi], [lo, lo]]),
                 _pwl([[a0, b0], [a0, b1], [a1, b1], [a1, b0], [a0, b0]]),
                 _pwl([[h0, h0], [h0, h1], [h1, h1], [h1, h0], [h0, h0]]),
                 _circle_trim((0.4, 0.8), 0.05)]
    else:
        trims = [_pwl([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]]),
                 _pwl([[0.4, 0.4], [0.4, 0.45], [0.45, 0.45], [0.45, 0.4], [0.4, 0.4]]),
                 _circle_trim((0.4, 0.6), 0.05)]

    def setup():
        if case == "holes_far":
            G.glMatrixMode(G.GL_PROJECTION)
            G.gluPerspective(60.0, 160 / 120, 0.1, 50.0)
            G.glMatrixMode(G.GL_MODELVIEW)
            G.glTranslatef(0.0, 0.0, -12.0)
    ctx, mv, pr = _view((160, 120), setup)
    props = (2.0, G.GLU_PATH_LENGTH, 100.0, 100.0)
    try:
        ref = libglu(mv, pr, (0, 0, 160, 120), props, [(sk, tk, P, trims)])[0]
        nurb = G.gluNewNurbsRenderer()
        G.gluNurbsProperty(nurb, G.GLU_SAMPLING_TOLERANCE, props[0])
        G.gluBeginSurface(nurb)
        _give_trims(nurb, trims)
        loops = nurb.loops
        by_patch = {}
        for p in ref:
            uv = (np.array(p[1]) if p[0] != "grid" else
                  np.array([[p[1], p[4]], [p[2], p[5]]]))
            key = tuple(int(x) for x in uv.mean(0) * 14)
            by_patch.setdefault(key, []).append(list(p))
        kept = gone = 0
        for s0, s1, t0, t1, cn in _patches((G.GL_MAP2_VERTEX_3, sk.astype(np.float64),
                                            tk.astype(np.float64), P.astype(np.float64), 4, 4)):
            key = (int(round(s0 * 14)), int(round(t0 * 14)))
            whole = patch_kept(loops, s0, s1, t0, t1)
            if whole is None:
                assert key not in by_patch, key
                gone += 1
            elif whole:
                ours = [["grid"] + [float(x) for x in q[1:]] if q[0] == "grid" else
                        [G.GL_TRIANGLE_FAN if q[0] == "fan" else G.GL_QUAD_STRIP,
                         q[1].astype(np.float64).tolist()]
                        for q in _plan(ctx, nurb, cn, s0, s1, t0, t1)]
                theirs = [["grid"] + list(q[1:]) if q[0] == "grid" else q
                          for q in by_patch[key]]
                assert _canonical(_with_area(ours)) == _canonical(_with_area(theirs)), key
                kept += 1
    finally:
        ctx.__exit__(None, None, None)
    assert kept == {"aligned": 66, "holes": 134, "holes_far": 134}[case], kept
    assert gone == (4 if case == "aligned" else 0)
