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


def _kernel_line_pixels(a, b, width):
    """The pixels ``raster_prims`` draws for one line with window ends ``a``, ``b`` exactly
    as given (float32; no transform to round them), every test off."""
    from shadelab.lighting.packing import ATM_WIDTH
    from shadelab.raster import ops
    out = np.zeros((H, W, 3), np.float32)
    A = np.ones((2, L.N_LATTR), np.float32)
    L.raster_prims.kernel(0, H, L.LINES, np.array([[0, 1]], np.int64), A[:1].copy(),
                          np.zeros(1, np.int64), np.array([a[0], b[0]], np.float32),
                          np.array([a[1], b[1]], np.float32), np.zeros(2, np.float32),
                          np.ones(2, np.float32), A, False, False, float(width), False,
                          np.zeros(3, np.int64), np.array([0, 0, W, H], np.int64), ops.pack(),
                          0, np.zeros(ATM_WIDTH), False, np.ones((H, W), np.float32), out,
                          np.zeros((H, W), np.float32), np.zeros((0, 0), np.uint8))
    return out[..., 0] > 0


def test_kernel_matches_reference_line_by_line():
    """Each line alone: the kernel's pixels (its quad's edges stepped as integers along
    the major axis) are the readable twin's (the edge test at every pixel centre), for
    ends on and off the pixel grid (centres, edges, corners: the top-left rule's ties),
    every direction and widths from 1 to 4."""
    rng = np.random.default_rng(11)
    for k in range(400):
        grid = (1, 2, 4, 256)[k % 4]        # ends on 1, 1/2, 1/4 or 1/256 pixel steps
        a, b = (tuple(np.round(rng.uniform(3, 60, 2) * (1, 0.75) * grid) / grid)
                for _ in range(2))
        if k % 7 == 0:                       # axis-aligned and diagonal
            b = (a[0], b[1]) if k % 2 else (b[0], a[1] + (b[0] - a[0]) * (1 if k % 3 else -1))
        width = (1.0, 1.0, 1.5, 2.0, 3.0, 4.0)[k % 6]
        want = _mask(L.line_pixels(*a, *b, width))
        assert np.array_equal(_kernel_line_pixels(a, b, width), want), (a, b, width)


def test_bands_on_threads_draw_as_one_band(monkeypatch):
    """A draw of RASTER_THREADS_MIN lines or more is rasterized in row bands on threads,
    each band taking every line in order: with blending (whose result depends on the
    order) and a depth test it leaves the colour, alpha and depth of one band."""
    rng = np.random.default_rng(5)
    n = L.RASTER_THREADS_MIN + 500
    v = np.empty((2 * n, 3), np.float32)
    v[0::2] = rng.uniform((-1, -1, -0.5), (1, 1, 0.5), (n, 3))
    v[1::2] = v[0::2] + rng.uniform(-0.1, 0.1, (n, 3))
    col = rng.uniform(0, 1, (2 * n, 4)).astype(np.float32)

    def draw():
        with G.Context(160, 120) as ctx:
            G.glEnable(G.GL_DEPTH_TEST)
            G.glDepthFunc(G.GL_LEQUAL)
            G.glEnable(G.GL_BLEND)
            G.glBlendFunc(G.GL_SRC_ALPHA, G.GL_ONE_MINUS_SRC_ALPHA)
            G.glLineWidth(1.5)
            G.glEnableClientState(G.GL_VERTEX_ARRAY)
            G.glEnableClientState(G.GL_COLOR_ARRAY)
            G.glVertexPointer(3, G.GL_FLOAT, 0, v)
            G.glColorPointer(4, G.GL_FLOAT, 0, col)
            G.glDrawArrays(G.GL_LINES, 0, 2 * n)
            G.glFinish()
            return np.array(ctx.color), np.array(ctx.alpha), np.array(ctx.vis.depth)

    banded = draw()
    monkeypatch.setattr(L, "RASTER_THREADS_MIN", 10 ** 9)
    whole = draw()
    for a, b in zip(banded, whole):
        assert np.array_equal(a, b)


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


def _smooth_alpha(mode, prims, size, alpha=1.0, perspective=False):
    """Framebuffer alpha (H, W) float of smooth ``prims`` drawn with glBlendFunc(GL_ONE,
    GL_ZERO) (the fragments' own alpha), in window coordinates or, ``perspective``, as
    (x, y, w) points given in clip space."""
    with G.Context(W, H):
        G.glMatrixMode(G.GL_PROJECTION)
        if not perspective:
            G.glOrtho(0, W, 0, H, -1, 1)
        G.glEnable(G.GL_LINE_SMOOTH)
        G.glEnable(G.GL_POINT_SMOOTH)
        G.glEnable(G.GL_BLEND)
        G.glBlendFunc(G.GL_ONE, G.GL_ZERO)
        G.glPointSize(size)
        G.glLineWidth(size)
        G.glColor4f(1.0, 1.0, 1.0, alpha)
        G.glBegin(mode)
        for p in prims:
            for v in p:
                if perspective:       # window x = (x / w + 1) W / 2
                    x, y, w = v
                    G.glVertex4f((2 * x / W - 1) * w, (2 * y / H - 1) * w, 0.0, w)
                else:
                    G.glVertex2f(*v)
        G.glEnd()
        img = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_FLOAT))
    return img.reshape(H, W, 4)[..., 3]


def _want(cov):
    m = np.zeros((H, W))
    for (x, y), c in cov.items():
        if 0 <= x < W and 0 <= y < H:
            m[y, x] = min(c, 1.0)
    return m


@pytest.mark.parametrize("seed", range(4))
def test_smooth_lines_kernel_matches_reference(seed):
    """GL_LINE_SMOOTH: the kernel's coverage (the framebuffer alpha) is the readable
    reference's, at random widths, slopes and 1/w at the ends, to 8-bit rounding."""
    rng = np.random.default_rng(seed)
    width = float(rng.uniform(0.5, 6.0))
    a, b = rng.uniform(6, 58, 2), rng.uniform(6, 42, 2)
    a[1], b[0] = rng.uniform(6, 42), rng.uniform(6, 58)
    w1, w2 = (1.0, 1.0) if seed < 2 else tuple(rng.uniform(0.5, 3.0, 2))
    got = _smooth_alpha(G.GL_LINES, [[(a[0], a[1], w1), (b[0], b[1], w2)]], width,
                        perspective=True)
    want = _want(L.smooth_line_coverage(a[0], a[1], b[0], b[1], width, 1 / w1, 1 / w2))
    assert np.abs(got - want).max() <= 1.5 / 255
    assert ((got > 0) == (want > 1 / 510)).mean() > 0.995


def test_smooth_line_closed_form():
    """A horizontal smooth line of width 1 at y = 8.25: the rows above and below get
    3/4 and 1/4 (llvmpipe's 191 and 64 before blending)."""
    got = _smooth_alpha(G.GL_LINES, [[(5.0, 8.25), (25.0, 8.25)]], 1.0)
    np.testing.assert_allclose(got[8, 5:25], 0.75, atol=1 / 255)
    np.testing.assert_allclose(got[7, 5:25], 0.25, atol=1 / 255)
    assert got[8, 4] == 0 and got[8, 25] == 0 and got[9].max() == 0


def test_smooth_points_kernel_matches_reference():
    """GL_POINT_SMOOTH's alpha factor in the kernel is the reference's (float32 against
    float64), sizes 1..10."""
    for size in (1.0, 2.0, 3.5, 4.0, 7.0, 10.0):
        x, y = 31.3, 23.6
        got = _smooth_alpha(G.GL_POINTS, [[(x, y)]], size, alpha=0.25)
        want = _want({k: 0.25 * c for k, c in L.smooth_point_coverage(x, y, size).items()})
        both = (got > 0) & (want > 0)
        assert np.abs(got - want)[both].max() <= 1.5 / 255, size
        # a rim pixel whose centre lies on the circle to float32 rounding may differ
        assert ((got > 0) != (want > 0)).sum() <= 1, size


def _thin_and_general(prims, xw, yw, zw, A, aprov, cbase, flat, uniform, size, stip, box, fs,
                      sec, has_alpha, depth0=0.5):
    """(colour, depth, alpha) that ``raster_prims`` and ``raster_thin_lines`` write for the
    same lines (window coordinates as given, 1/w = 1, the depth buffer at ``depth0``)."""
    from shadelab.lighting.packing import ATM_WIDTH
    outs = []
    for fn in (L.raster_prims, L.raster_thin_lines):
        depth = np.full((H, W), depth0, np.float32)
        out = np.zeros((H, W, 3), np.float32)
        alpha = np.zeros((H, W) if has_alpha else (0, 0), np.float32)
        fn.kernel(0, int(box[3] - box[1]), L.LINES, prims, aprov, cbase, xw, yw, zw,
                  np.ones(len(xw), np.float32), A, flat, uniform, size, False, stip, box, fs, 0,
                  np.zeros(ATM_WIDTH), sec, depth, out, alpha, np.zeros((0, 0), np.uint8))
        outs.append((out, depth, alpha))
    return outs


@pytest.mark.parametrize("uniform, flat, stippled, depth_test", [
    (True, False, False, False), (False, False, False, True), (False, True, True, True),
    (True, False, True, False)])
def test_thin_line_kernel_draws_what_the_general_one_draws(uniform, flat, stippled, depth_test):
    """``raster_thin_lines`` (compiled without GL_LINE_SMOOTH's code) and
    ``raster_prims`` write the same colour and depth for 60 lines of every slope, several
    of them crossing, in one colour or varying, flat, stippled, depth-tested or not."""
    from shadelab.raster import ops
    rng = np.random.default_rng(5)
    n = 60
    xw = rng.uniform(-3, W + 3, 2 * n).astype(np.float32)
    yw = rng.uniform(-3, H + 3, 2 * n).astype(np.float32)
    zw = rng.uniform(0.1, 0.9, 2 * n).astype(np.float32)
    A = rng.uniform(0, 1, (2 * n, L.N_LATTR)).astype(np.float32)
    prims = np.arange(2 * n, dtype=np.int64).reshape(n, 2)
    aprov = np.ascontiguousarray(A[prims[:, 1]])
    stip = np.array([1, 2, 0x3F0F], np.int64) if stippled else np.zeros(3, np.int64)
    outs = _thin_and_general(prims, xw, yw, zw, A, aprov, np.zeros(n, np.int64), flat, uniform,
                             1.0, stip, np.array([0, 0, W, H], np.int64),
                             ops.pack(depth_test=depth_test), False, True, depth0=1.0)
    assert (outs[0][0] > 0).any(axis=2).sum() > 200
    for a, b in zip(*outs):
        assert np.array_equal(a, b)


def test_thin_line_kernel_agrees_over_random_states():
    """The same over 80 random draws: 1-40 lines (some sharing vertices, some on half
    pixels), widths 0.5-5.5, flat, uniform, stipple with counters, depth test and function,
    depth writes, blending, secondary colour, with and without an alpha buffer, a box
    inside the buffer. (The kernels' compile with NUMBA_BOUNDSCHECK=1 passed 300 such draws
    with no index out of bounds.)"""
    from shadelab.raster import ops
    rng = np.random.default_rng(11)
    for trial in range(80):
        n = int(rng.integers(1, 40))
        xw = rng.uniform(-4, W + 4, 2 * n)
        yw = rng.uniform(-4, H + 4, 2 * n)
        if rng.random() < 0.3:
            xw, yw = np.round(xw * 2) / 2, np.round(yw * 2) / 2
        xw, yw = xw.astype(np.float32), yw.astype(np.float32)
        zw = rng.uniform(0, 1, 2 * n).astype(np.float32)
        A = rng.uniform(0, 1, (2 * n, L.N_LATTR)).astype(np.float32)
        prims = np.arange(2 * n, dtype=np.int64).reshape(n, 2)
        if rng.random() < 0.3:
            prims = rng.integers(0, 2 * n, (n, 2)).astype(np.int64)
        aprov = np.ascontiguousarray(A[prims[:, 1]])
        flat, uniform = bool(rng.random() < 0.3), bool(rng.random() < 0.3)
        size = float(rng.choice([1.0, 1.0, 2.0, 3.0, 0.5, 5.5]))
        stip = (np.array([1, int(rng.integers(1, 4)), int(rng.integers(0, 65536))], np.int64)
                if rng.random() < 0.3 else np.zeros(3, np.int64))
        fs = ops.pack(depth_test=bool(rng.random() < 0.6),
                      depth_func=int(rng.choice([ops.LESS, ops.LEQUAL, ops.ALWAYS, ops.GREATER])),
                      depth_write=bool(rng.random() < 0.8), blend=bool(rng.random() < 0.2),
                      src_rgb=ops.SRC_ALPHA, dst_rgb=ops.ONE_MINUS_SRC_ALPHA)
        sec = bool(rng.random() < 0.3)
        has_alpha = rng.random() < 0.5
        box = np.array([rng.integers(0, 6), rng.integers(0, 6), W - rng.integers(0, 6),
                        H - rng.integers(0, 6)], np.int64)
        cbase = rng.integers(0, 30, n).astype(np.int64)
        outs = _thin_and_general(prims, xw, yw, zw, A, aprov, cbase, flat, uniform, size, stip,
                                 box, fs, sec, has_alpha)
        for a, b in zip(*outs):
            assert np.array_equal(a, b), trial
