"""Camera rays in frustum packets (``RayCaster.cast_camera(packets=True)``):
the same nearest hits as a brute-force float64 intersection of every ray
with every triangle (``nearest_hits_reference``), and as one ray at a time,
for cameras anywhere."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab.raytrace.caster import RayCaster, _frustum_planes, camera_rays, nearest_hits_reference
from shadelab.scene import Camera
from shadelab.scene.primitives import icosphere, teapot


def on_face(mesh, faces, points, eps=1e-4):
    """Whether each point lies on its face, to eps in barycentric coordinates."""
    v = np.asarray(mesh.vertices, float)[np.asarray(mesh.faces)[faces]]
    e1, e2, w = v[:, 1] - v[:, 0], v[:, 2] - v[:, 0], np.asarray(points, float) - v[:, 0]
    d11, d12, d22 = (e1 * e1).sum(1), (e1 * e2).sum(1), (e2 * e2).sum(1)
    w1, w2 = (w * e1).sum(1), (w * e2).sum(1)
    den = d11 * d22 - d12 * d12
    b1 = (d22 * w1 - d12 * w2) / den
    b2 = (d11 * w2 - d12 * w1) / den
    return np.minimum(np.minimum(b1, b2), 1 - b1 - b2) > -eps


def check_against_reference(mesh, cam, W, H):
    rc = RayCaster(mesh.vertices, mesh.faces)
    tp, kp = rc.cast_camera(cam, W, H, packets=True)
    ts, ks = rc.cast_camera(cam, W, H, packets=False)
    O, D = camera_rays(cam, W, H)
    tr, kr = nearest_hits_reference(mesh.vertices, mesh.faces, O, D)
    tp, kp, ts, ks = tp.ravel(), kp.ravel(), ts.ravel(), ks.ravel()
    # the same coverage; where two triangles tie (a shared edge) either may win
    assert np.array_equal(kp >= 0, kr >= 0) or np.mean((kp >= 0) == (kr >= 0)) > 0.999
    both = (kp >= 0) & (kr >= 0)
    assert np.allclose(tp[both], tr[both], rtol=2e-5, atol=1e-6)
    # a different face only where the ray meets an edge or vertex it shares with the reference's
    other = both & (kp != kr)
    assert other.mean() < 0.03
    assert on_face(mesh, kp[other], O[other] + tp[other, None] * D[other]).all()
    # packets and single rays run the same float32 triangle test (in another order: ties differ)
    assert np.array_equal(kp >= 0, ks >= 0)
    hit = kp >= 0
    assert np.allclose(tp[hit], ts[hit], rtol=1e-6)
    other = hit & (kp != ks)
    assert other.mean() < 0.03
    assert on_face(mesh, ks[other], O[other] + tp[other, None] * D[other]).all()
    return kp


@pytest.fixture(scope="module")
def ball():
    return icosphere(1.0, 3)                     # 1,280 triangles


@pytest.mark.parametrize("eye, target, up, fov, size", [
    ((0.3, 0.2, 2.6), (0, 0, 0), (0, 1, 0), 45, (37, 29)),        # not a multiple of 4 or 16
    ((0, 0, 3), (0, 0, 0), (0, 1, 0), 30, (64, 48)),              # axis-aligned view
    ((0, 4, 0), (0, 0, 0), (0, 0, -1), 40, (33, 33)),             # looking straight down
    ((2.5, -1.5, 1.0), (0, 0, 0), (0, 0, 1), 60, (41, 23)),
    ((0.2, 0.1, 0.3), (1, 0, 0), (0, 1, 0), 90, (40, 30)),        # inside the sphere
    ((0, 0, 40), (0, 0, 0), (0, 1, 0), 3, (31, 27)),              # far away, narrow
    ((0, 0, 1.05), (0, 0, 0), (0, 1, 0), 150, (45, 35)),          # close and very wide
])
def test_packets_match_brute_force(ball, eye, target, up, fov, size):
    W, H = size
    cam = Camera(eye=eye, target=target, up=up, fov=fov, aspect=W / H)
    kp = check_against_reference(ball, cam, W, H)
    assert (kp >= 0).any()


def test_inside_the_sphere_every_ray_hits(ball):
    cam = Camera(eye=(0.1, -0.2, 0.15), target=(0.3, 1, 0.2), fov=100, aspect=1.0)
    t, k = RayCaster(ball.vertices, ball.faces).cast_camera(cam, 32, 32)
    assert (k >= 0).all()
    assert np.all((t > 0.7) & (t < 1.4))


def test_far_from_the_origin(ball):
    """Boxes and the eye are compared relative to the eye: a scene 10^4 units
    off the origin still gives the hits of a scene at the origin."""
    off = np.array([1e4, -2e4, 3e4])
    cam0 = Camera(eye=(0.4, 0.3, 2.2), target=(0, 0, 0), fov=50, aspect=36 / 28)
    cam1 = Camera(eye=tuple(off + cam0.eye), target=tuple(off), fov=50, aspect=36 / 28)
    rc0 = RayCaster(ball.vertices, ball.faces)
    rc1 = RayCaster(ball.vertices + off, ball.faces)
    t0, k0 = rc0.cast_camera(cam0, 36, 28)
    t1, k1 = rc1.cast_camera(cam1, 36, 28)
    _, ks = rc1.cast_camera(cam1, 36, 28, packets=False)
    assert np.mean(k1 == ks) > 0.999              # packets = single rays on the far scene
    # float32 vertices at 3e4 are rounded by 2e-3: the same silhouette, faces may move at edges
    assert np.mean((k0 >= 0) == (k1 >= 0)) > 0.99
    assert np.mean(k0 == k1) > 0.95
    hit = (k0 >= 0) & (k1 >= 0)
    # (a grazing ray may slip through a crack the rounding opened: look at the 99th percentile)
    assert np.quantile(np.abs(t0[hit] - t1[hit]), 0.99) < 2e-2


def test_a_plane_at_a_known_distance():
    """Two triangles filling the view at z = -d: t = d / cos(angle to the axis)."""
    d = 3.0
    v = np.array([[-50, -50, -d], [50, -50, -d], [50, 50, -d], [-50, 50, -d]], float)
    f = np.array([[0, 1, 2], [0, 2, 3]])
    W, H = 40, 30
    cam = Camera(eye=(0, 0, 0), target=(0, 0, -1), fov=70, aspect=W / H)
    t, k = RayCaster(v, f).cast_camera(cam, W, H)
    _, D = camera_rays(cam, W, H)
    assert (k >= 0).all()
    assert np.allclose(t.ravel(), d / -D[:, 2].astype(float), rtol=1e-6)


def test_teapot_overlapping_surfaces():
    mesh = teapot(4)
    cam = Camera(eye=(2.0, 1.5, 2.5), target=(0, 0.3, 0), fov=40, aspect=44 / 30)
    check_against_reference(mesh, cam, 44, 30)


@settings(max_examples=60, deadline=None)
@given(x0=st.integers(0, 200), y0=st.integers(0, 150), w=st.integers(1, 4), h=st.integers(1, 4),
       yaw=st.floats(-math.pi, math.pi), pitch=st.floats(-1.5, 1.5), fov=st.floats(5, 170))
def test_every_packet_ray_is_inside_its_frustum(x0, y0, w, h, yaw, pitch, fov):
    W, H = 204, 154
    f = np.array([math.cos(pitch) * math.sin(yaw), math.sin(pitch),
                  -math.cos(pitch) * math.cos(yaw)])
    s = np.cross(f, [0.0, 1.0, 0.0])
    s /= np.linalg.norm(s)
    u = np.cross(s, f)
    tan_y, aspect = math.tan(math.radians(fov) / 2), W / H
    planes = np.empty((4, 3), np.float32)
    _frustum_planes(s, u, f, tan_y, aspect, W, H, x0, y0, x0 + w - 1, y0 + h - 1, planes)
    xs, ys = np.meshgrid(np.arange(x0, x0 + w) + 0.5, np.arange(y0, y0 + h) + 0.5)
    a = (2 * xs / W - 1) * tan_y * aspect
    b = (1 - 2 * ys / H) * tan_y
    d = f + a[..., None] * s + b[..., None] * u
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    n = planes.astype(float) / np.linalg.norm(planes.astype(float), axis=1, keepdims=True)
    # strictly inside, by the widening margin (a fraction of a pixel's angle)
    assert (d.reshape(-1, 3) @ n.T).min() > 0.0


def test_bad_requests_are_refused(ball):
    rc = RayCaster(ball.vertices, ball.faces)
    with pytest.raises(ValueError, match="perspective"):
        rc.cast_camera(Camera(projection="orthographic"), 8, 8)
    with pytest.raises(ValueError, match="width"):
        rc.cast_camera(Camera(), 0, 8)
    with pytest.raises(ValueError, match="height"):
        rc.cast_camera(Camera(), 8, 2.5)
