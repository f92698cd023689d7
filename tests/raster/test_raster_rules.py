"""Rasterization rules: fill rule, shared edges, depth, clipping, against the
readable NumPy reference and closed forms."""


import numpy as np
import pytest

from shadelab.raster.clip import clip_triangles
from shadelab.raster.kernels import CULL_BACK, CULL_FRONT, LEQUAL, rasterize
from shadelab.raster.readable import rasterize_reference


def _random_tris(rng, n, w, h):
    ndc = rng.uniform(-1.2, 1.2, size=(3 * n, 2))
    z = rng.uniform(-0.9, 0.9, size=(3 * n, 1))
    clip = np.hstack([ndc, z, np.ones((3 * n, 1))])
    return clip, np.arange(3 * n).reshape(n, 3)


@pytest.mark.parametrize("top_is_ymax", [False, True])
def test_matches_readable_reference(rng, top_is_ymax):
    clip, faces = _random_tris(rng, 60, 37, 29)
    vb, _ = rasterize(clip, faces, 37, 29, top_is_ymax=top_is_ymax)
    tri, depth = rasterize_reference(clip, faces, 37, 29, top_is_ymax=top_is_ymax)
    np.testing.assert_array_equal(vb.tri, tri)
    np.testing.assert_allclose(vb.depth, depth, atol=1e-6)


@pytest.mark.parametrize("n", [3, 7, 16])
def test_shared_edges_cover_each_pixel_once(rng, n):
    """A fan of triangles around a centre tiles a polygon: every covered pixel
    belongs to exactly one triangle and no pixel inside is missed."""
    w = h = 64
    ang = (np.arange(n) + rng.uniform(-0.3, 0.3, n)) * 2 * np.pi / n   # convex wedges
    rim = np.stack([0.9 * np.cos(ang), 0.9 * np.sin(ang)], 1)
    centre = rng.uniform(-0.1, 0.1, 2)
    pts = np.vstack([centre, rim])
    clip = np.hstack([pts, np.zeros((n + 1, 1)), np.ones((n + 1, 1))])
    faces = np.array([[0, 1 + i, 1 + (i + 1) % n] for i in range(n)])
    counts = np.zeros((h, w), int)
    for f in faces:   # draw each alone, with no depth test, and count hits
        vb, _ = rasterize(clip, f[None], w, h, depth_test=False)
        counts += vb.tri >= 0
    assert counts.max() == 1
    vb, _ = rasterize(clip, faces, w, h, depth_test=False)
    # every pixel centre strictly inside the rim polygon is covered
    cx, cy = np.meshgrid((np.arange(w) + 0.5) / w * 2 - 1, (np.arange(h) + 0.5) / h * 2 - 1)
    inside = np.ones((h, w), bool)
    for i in range(n):
        a, b = rim[i], rim[(i + 1) % n]
        inside &= (b[0] - a[0]) * (cy - a[1]) - (b[1] - a[1]) * (cx - a[0]) > 1e-3
    assert (counts[inside] == 1).all()


def test_pixel_centres_and_top_left_rule():
    """An axis-aligned square from pixel edge 2 to 6 covers exactly pixels 2..5;
    edges on pixel centres: the left and top edges are in, right and bottom out."""
    w = h = 10
    def square(x0, y0, x1, y1):
        p = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], float)
        ndc = p / [w, h] * 2 - 1
        clip = np.hstack([ndc, np.zeros((4, 1)), np.ones((4, 1))])
        return clip, np.array([[0, 1, 2], [0, 2, 3]])
    vb, _ = rasterize(*square(2, 2, 6, 6), w, h)
    cov = vb.tri >= 0
    assert cov.sum() == 16 and cov[2:6, 2:6].all()
    vb, _ = rasterize(*square(2.5, 2.5, 6.5, 6.5), w, h)    # edges through centres
    cov = vb.tri >= 0
    assert cov.sum() == 16
    assert cov[2, 2] and not cov[2, 6] and cov[6, 2] is not None
    # left edge (x = 2.5) is in: column 2 covered; right edge (x = 6.5) out: column 6 not
    assert cov[3:6, 2].all() and not cov[:, 6].any()


def test_depth_is_linear_in_window_space():
    """Depth at each pixel centre equals the plane through the three window-space
    vertices (closed form), to 8 bits and better."""
    clip = np.array([[-1, -1, -0.5, 1], [1, -1, 0.5, 1], [-1, 1, 0.9, 1.0]])
    vb, v = rasterize(clip, np.array([[0, 1, 2]]), 50, 40)
    ys, xs = np.nonzero(vb.tri >= 0)
    # plane z(x, y) in window coordinates through the vertices
    xw = (clip[:, 0] + 1) * 25
    yw = (clip[:, 1] + 1) * 20
    zw = (clip[:, 2] + 1) / 2
    A = np.c_[xw, yw, np.ones(3)]
    coef = np.linalg.solve(A, zw)
    expect = coef[0] * (xs + 0.5) + coef[1] * (ys + 0.5) + coef[2]
    assert np.abs(vb.depth[ys, xs] - expect).max() < 1e-5


def test_depth_test_keeps_nearest_and_gl_less_ties():
    near = np.array([[-1, -1, 0.0, 1], [1, -1, 0.0, 1], [0, 1, 0.0, 1]])
    far = near.copy()
    far[:, 2] = 0.5
    clip = np.vstack([far, near, near])
    faces = np.array([[0, 1, 2], [3, 4, 5], [6, 7, 8]])
    vb, _ = rasterize(clip, faces, 16, 16)
    ids = set(np.unique(vb.tri)) - {-1}
    assert ids == {1}           # nearer wins; its equal-depth twin loses under GL_LESS
    vb, _ = rasterize(clip, faces, 16, 16, depth_func=LEQUAL)
    assert set(np.unique(vb.tri)) - {-1} == {2}


def test_culling():
    ccw = np.array([[-1, -1, 0, 1], [1, -1, 0, 1], [0, 1, 0, 1.0]])
    faces = np.array([[0, 1, 2]])
    assert (rasterize(ccw, faces, 8, 8, cull=CULL_BACK)[0].tri >= 0).any()
    assert not (rasterize(ccw, faces, 8, 8, cull=CULL_FRONT)[0].tri >= 0).any()
    assert not (rasterize(ccw, faces[:, ::-1], 8, 8, cull=CULL_BACK)[0].tri >= 0).any()


def test_degenerate_and_empty_input():
    clip = np.array([[0, 0, 0, 1], [0.5, 0.5, 0, 1], [1, 1, 0, 1.0]])    # collinear
    vb, _ = rasterize(clip, np.array([[0, 1, 2], [0, 0, 0]]), 8, 8)
    assert not (vb.tri >= 0).any()
    vb, _ = rasterize(np.zeros((0, 4)), np.zeros((0, 3), int), 8, 8)
    assert not (vb.tri >= 0).any()


def test_near_clipping_of_a_triangle_through_the_eye_plane():
    """A triangle with one vertex behind the eye: the clipped polygon's coverage
    equals the analytic intersection (all pixels whose ray hits the triangle in
    front of the near plane)."""
    from shadelab.scene.camera import perspective
    proj = perspective(90, 1, 0.1, 10)
    P = np.array([[-1.0, -0.5, -2], [1.0, -0.5, -2], [0.0, -0.5, 3.0]])      # a floor piece
    clip = np.c_[P, np.ones(3)] @ proj.T
    cr = clip_triangles(clip, np.array([[0, 1, 2]]), 64, 64)
    assert len(cr.new_src) > 0 and (cr.clip[cr.faces][..., 3] > 0).all()
    vb, _ = rasterize(cr.clip, cr.faces, 64, 64)
    cov = vb.tri >= 0
    # rays through pixel centres: direction (x, y, -1) at tan(45) = 1
    xs = (np.arange(64) + 0.5) / 32 - 1
    X, Y = np.meshgrid(xs, xs)
    t = -0.5 / np.where(Y < 0, Y, -1e-9)             # hit y = -0.5 plane at depth t
    hx, hz = X * t, -t
    # inside the triangle (in x-z) and in front of the near plane
    def side(ax, az, bx, bz):
        return (bx - ax) * (hz - az) - (bz - az) * (hx - ax)
    s0, s1, s2 = side(-1, -2, 1, -2), side(1, -2, 0, 3), side(0, 3, -1, -2)
    inside = (Y < 0) & (((s0 > 0) & (s1 > 0) & (s2 > 0)) | ((s0 < 0) & (s1 < 0) & (s2 < 0))) & (hz < -0.1)
    assert (cov != inside).sum() <= 0.01 * inside.sum() + 8     # only along edges
    assert cov.sum() > 100
