"""The GLU tessellator: the region each winding rule selects, checked point by point
against winding numbers counted independently, areas against the shoelace formula,
callbacks (COMBINE, EDGE_FLAG, _DATA forms) and errors. (Coverage against libGLU on Mesa:
tests/conformance/test_state.py.)"""

import numpy as np
import pytest

from shadelab.gl import *
from shadelab.gl.api.tess import WINDING_RULES


def _tessellate(contours, rule=GLU_TESS_WINDING_ODD, flags=False, boundary=False):
    t = gluNewTess()
    out, prims, errors, edge = [], [], [], []
    gluTessCallback(t, GLU_TESS_BEGIN, prims.append)
    gluTessCallback(t, GLU_TESS_VERTEX, lambda d: out.append((d, edge[-1] if edge else None)))
    gluTessCallback(t, GLU_TESS_END, lambda: None)
    gluTessCallback(t, GLU_TESS_ERROR, errors.append)
    gluTessCallback(t, GLU_TESS_COMBINE, lambda c, d, w: tuple(c))
    if flags:
        gluTessCallback(t, GLU_TESS_EDGE_FLAG, edge.append)
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule)
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, boundary)
    gluTessNormal(t, 0.0, 0.0, 1.0)
    gluTessBeginPolygon(t, None)
    for c in contours:
        gluTessBeginContour(t)
        for v in c:
            gluTessVertex(t, v, tuple(v))
        gluTessEndContour(t)
    gluTessEndPolygon(t)
    return out, prims, errors


def _winding(contours, p):
    """Crossing-number winding count of ``p``, written independently of the tessellator."""
    w = 0
    for c in contours:
        for (x0, y0, _), (x1, y1, _) in zip(c, c[1:] + c[:1]):
            if (y0 <= p[1]) != (y1 <= p[1]):
                x = x0 + (p[1] - y0) * (x1 - x0) / (y1 - y0)
                if x > p[0]:
                    w += 1 if y1 > y0 else -1
    return w        # counter-clockwise around p: its upward edges lie to the right, +1


def _in_triangles(tris, p):
    n = 0
    for a, b, c in tris:
        d1 = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
        d2 = (c[0] - b[0]) * (p[1] - b[1]) - (c[1] - b[1]) * (p[0] - b[0])
        d3 = (a[0] - c[0]) * (p[1] - c[1]) - (a[1] - c[1]) * (p[0] - c[0])
        if (d1 > 0 and d2 > 0 and d3 > 0) or (d1 < 0 and d2 < 0 and d3 < 0):
            n += 1
    return n


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("rule", sorted(WINDING_RULES))
def test_random_polygons_cover_the_selected_region(seed, rule):
    rng = np.random.default_rng(seed)
    contours = [[tuple(v) for v in np.column_stack([rng.random((k, 2)) * 100, np.zeros(k)])]
                for k in rng.integers(4, 9, size=1 + seed % 3)]
    out, prims, errors = _tessellate(contours, rule)
    assert errors == []
    tris = np.array([d for d, _ in out], np.float64).reshape(-1, 3, 3)[:, :, :2]
    assert prims == ([GL_TRIANGLES] if len(tris) else [])
    select = WINDING_RULES[rule]
    for p in rng.random((400, 2)) * 100:
        n = _in_triangles(tris, p)
        assert n <= 1, "overlapping triangles"
        assert n == int(select(_winding(contours, p))), (p, _winding(contours, p))


def test_simple_polygon_area_is_the_shoelace_area():
    rng = np.random.default_rng(7)
    ang = np.sort(rng.random(12)) * 2 * np.pi
    r = 20 + 30 * rng.random(12)
    c = [(float(50 + ri * np.cos(a)), float(50 + ri * np.sin(a)), 0.0) for a, ri in zip(ang, r)]
    out, _, _ = _tessellate([c])
    tris = np.array([d for d, _ in out]).reshape(-1, 3, 3)
    a, b = tris[:, 1] - tris[:, 0], tris[:, 2] - tris[:, 0]
    area = 0.5 * (a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
    q = np.array(c)
    shoelace = 0.5 * np.sum(q[:, 0] * np.roll(q[:, 1], -1) - np.roll(q[:, 0], -1) * q[:, 1])
    assert (area > 0).all()
    assert area.sum() == pytest.approx(shoelace, rel=1e-12)
    assert len(tris) == 10              # n - 2 triangles, no vertex added


def test_combine_at_crossings_and_edge_flags():
    star = [[(250.0, 50.0, 0.0), (325.0, 200.0, 0.0), (400.0, 50.0, 0.0), (175.0, 150.0, 0.0),
             (400.0, 150.0, 0.0)]]
    t = gluNewTess()
    combined = []

    def combine(coords, data, weights, pdata):
        combined.append((coords, data, weights, pdata))
        return ("new", tuple(coords))
    seen = []
    gluTessCallback(t, GLU_TESS_COMBINE_DATA, combine)
    gluTessCallback(t, GLU_TESS_VERTEX_DATA, lambda d, p: seen.append((d, p)))
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, lambda f: seen.append(("flag", f)))
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_NONZERO)
    gluTessBeginPolygon(t, "poly")
    gluTessBeginContour(t)
    for v in star[0]:
        gluTessVertex(t, v, v)
    gluTessEndContour(t)
    gluTessEndPolygon(t)
    assert len(combined) == 5                       # the five crossings of the star
    for coords, data, weights, pdata in combined:
        assert pdata == "poly" and sum(weights) == pytest.approx(1.0)
        assert np.allclose(np.asarray(weights) @ np.array(data), coords)
    assert seen[0] == ("flag", True) or seen[0] == ("flag", False)
    assert all(p == "poly" for d, p in seen if d != "flag")


def test_no_combine_callback_is_an_error_and_draws_nothing():
    t = gluNewTess()
    errors, verts = [], []
    gluTessCallback(t, GLU_TESS_ERROR, errors.append)
    gluTessCallback(t, GLU_TESS_VERTEX, verts.append)
    gluBeginPolygon(t)
    for v in ((0, 0, 0), (10, 10, 0), (10, 0, 0), (0, 10, 0)):
        gluTessVertex(t, v, v)
    gluEndPolygon(t)
    assert errors == [GLU_TESS_NEED_COMBINE_CALLBACK] and verts == []


def test_boundary_only_gives_line_loops():
    rect = [[(0.0, 0.0, 0.0), (10.0, 0.0, 0.0), (10.0, 10.0, 0.0), (0.0, 10.0, 0.0)],
            [(2.0, 2.0, 0.0), (8.0, 2.0, 0.0), (8.0, 8.0, 0.0), (2.0, 8.0, 0.0)]]
    out, prims, _ = _tessellate(rect, boundary=True)
    assert prims == [GL_LINE_LOOP, GL_LINE_LOOP] and len(out) == 8


def test_properties_and_errors():
    t = gluNewTess()
    errors = []
    gluTessCallback(t, GLU_TESS_ERROR, errors.append)
    assert gluGetTessProperty(t, GLU_TESS_WINDING_RULE) == GLU_TESS_WINDING_ODD
    gluTessProperty(t, GLU_TESS_WINDING_RULE, 12345)
    gluTessProperty(t, GLU_TESS_TOLERANCE, 2.0)
    gluTessProperty(t, 1, 0)
    gluTessCallback(t, 1, print)
    assert errors == [GLU_INVALID_VALUE, GLU_INVALID_VALUE, GLU_INVALID_ENUM, GLU_INVALID_ENUM]
    errors.clear()
    gluTessVertex(t, (0, 0, 0), None)
    gluTessEndPolygon(t)
    assert errors[0] == GLU_TESS_MISSING_BEGIN_CONTOUR
    gluTessEndPolygon(t)
    assert errors[-1] == GLU_TESS_MISSING_BEGIN_POLYGON
    gluDeleteTess(t)
