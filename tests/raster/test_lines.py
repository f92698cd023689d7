"""Points and lines (shadelab.raster.lines): the closed forms of GL's rules, the readable
reference against the kernel, and clipping."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.raster import lines as L

W, H = 64, 48


def _draw(mode, prims, size=1.0):
    """Coverage (H, W) bool of ``prims`` [(x, y), ...] drawn by shadelab.gl in window
    coordinates (an orthographic projection onto the whole buffer)."""
    with G.Context(W, H):
        G.glMatrixMode(G.GL_PROJECTION)
        G.glOrtho(0, W, 0, H, -1, 1)
        G.glPointSize(size)
        G.glLineWidth(size)
        G.glBegin(mode)
        for p in prims:
            for x, y in p:
                G.glVertex2f(x, y)
        G.glEnd()
        img = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
    return img.reshape(H, W, 4)[..., 3] > 0


def _mask(pixels):
    m = np.zeros((H, W), bool)
    for x, y in pixels:
        if 0 <= x < W and 0 <= y < H:
            m[y, x] = True
    return m


def test_horizontal_line_diamond_exit_closed_form():
    """A horizontal line at height y covers pixel c of its row exactly when it leaves the
    diamond |x - xc| + |y - yc| < 1/2 of that pixel: rightwards, xa < xc + h <= xb with
    h = 1/2 - |y - yc|; leftwards, xb <= xc - h < xa."""
    rng = np.random.default_rng(3)
    for _ in range(200):
        row = int(rng.integers(2, H - 2))
        y = row + 0.5 + float(rng.uniform(-0.45, 0.45))
        xa, xb = sorted(float(v) for v in rng.uniform(2, W - 2, 2))
        if rng.random() < 0.5:
            xa, xb = xb, xa
        h = 0.5 - abs(y - (row + 0.5))
        xc = np.arange(W) + 0.5
        if xb > xa:
            want = (xa < xc + h) & (xc + h <= xb)
        else:
            want = (xb <= xc - h) & (xc - h < xa)
        got = L.line_pixels(xa, y, xb, y)
        assert sorted(got) == [(int(c), row) for c in np.flatnonzero(want)], (xa, xb, y)


def test_point_square_closed_form():
    """A size-s point (s whole) covers the s x s pixels whose centres lie in
    (x - s/2, x + s/2] x (y - s/2, y + s/2]; fractional sizes round half down."""
    rng = np.random.default_rng(4)
    for _ in range(100):
        size = float(rng.choice([1, 2, 3, 4, 5, 8, 1.5, 2.5, 3.7, 0.3]))
        x, y = (float(v) for v in rng.uniform(6, 40, 2))
        s = max(1, int(np.ceil(size - 0.5)))
        xs = [c for c in range(W) if x - s / 2 < c + 0.5 <= x + s / 2]
        ys = [c for c in range(H) if y - s / 2 < c + 0.5 <= y + s / 2]
        assert len(xs) == len(ys) == s
        assert sorted(L.point_pixels(x, y, size)) == sorted((a, b) for b in ys for a in xs)


@pytest.mark.parametrize("width", [1.0, 2.0, 3.0, 5.0])
def test_kernel_matches_reference_lines(width):
    rng = np.random.default_rng(int(width * 10))
    segs = [[tuple(rng.uniform(3, 60, 2) * (1, 0.75)) for _ in range(2)] for _ in range(40)]
    got = _draw(G.GL_LINES, segs, width)
    want = np.zeros((H, W), bool)
    for (a, b) in segs:
        want |= _mask(L.line_pixels(*a, *b, width))
    assert np.array_equal(got, want)


@pytest.mark.parametrize("size", [1.0, 2.0, 4.0, 7.0])
def test_kernel_matches_reference_points(size):
    rng = np.random.default_rng(int(size))
    pts = [[tuple(rng.uniform(3, 60, 2) * (1, 0.75))] for _ in range(30)]
    got = _draw(G.GL_POINTS, pts, size)
    want = np.zeros((H, W), bool)
    for [p] in pts:
        want |= _mask(L.point_pixels(*p, size))
    assert np.array_equal(got, want)


def test_clip_lines_near_plane_and_outside():
    clip = np.array([[0.0, 0.0, -2.0, 1.0],     # in front of the near plane (z < -w)
                     [0.0, 0.0, 0.0, 1.0],
                     [0.5, 0.0, 0.5, 1.0],
                     [0.0, 0.0, 3.0, 1.0]])      # beyond the far plane
    segs = np.array([[0, 1], [1, 2], [2, 3], [0, 3]])
    keep, t0, t1 = L.clip_lines(clip, segs)
    assert keep.all()
    assert t0[0] == pytest.approx(0.5) and t1[0] == 1.0          # z = -w at t = 1/2
    assert (t0[1], t1[1]) == (0.0, 1.0)
    assert t1[2] == pytest.approx(0.2)                            # 0.5 + 2.5 t = 1
    assert t0[3] == pytest.approx(0.2) and t1[3] == pytest.approx(0.6)    # z = -2 + 5 t
    keep, _, _ = L.clip_lines(clip, np.array([[3, 3]]))
    assert not keep.any()


def test_clip_points_whole():
    clip = np.array([[0.0, 0.0, 0.0, 1.0], [1.01, 0.0, 0.0, 1.0], [0.0, -1.0, 1.0, 1.0]])
    assert L.clip_points(clip, np.array([0, 1, 2])).tolist() == [True, False, True]


def test_stipple_counters_run_along_a_strip():
    from shadelab.raster.pipeline import DrawState, Geometry
    clip = np.array([[-1.0, 0.0, 0.0, 1.0], [-0.5, 0.0, 0.0, 1.0], [0.0, 0.3, 0.0, 1.0]])
    geo = Geometry(np.zeros((3, 3), np.float32), np.zeros((3, 3), np.float32), clip,
                   np.ones((1, 4), np.float32), np.zeros(3, np.int32),
                   np.array([[0, 1], [1, 2]]), np.array([1, 2]))
    st = DrawState(viewport=(0, 0, 40, 40))
    c = L.stipple_counters(geo, st, np.array([True, False]), 40, 40)
    assert c.tolist() == [0, 10]                     # the first segment steps 10 pixels
    c = L.stipple_counters(geo, st, np.array([True, True]), 40, 40)
    assert c.tolist() == [0, 0]
