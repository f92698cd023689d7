"""The ray-casting interface: ray arrays, in-kernel camera rays one at a time and in packets,
and Embree where it is installed, all give the same hits."""

import numpy as np
import pytest

from shadelab.raytrace.caster import (RayCaster, camera_rays, embree_available,
                                     nearest_hits_reference)
from shadelab.scene import Camera
from shadelab.scene.primitives import sphere_with_triangles


@pytest.fixture(scope="module")
def mesh():
    return sphere_with_triangles(5000)


def test_camera_rays_agree(mesh):
    cam = Camera(eye=(0.3, 0.2, 2.6), target=(0, 0, 0), fov=45)
    W, H = 37, 29                       # not a multiple of the packet or tile size
    rc = RayCaster(mesh.vertices, mesh.faces)
    t, k = rc.intersect(*camera_rays(cam, W, H))
    for packets in (False, True):
        tc, kc = rc.cast_camera(cam, W, H, packets)
        assert (kc.reshape(-1) == k).mean() > 0.995
        both = (kc.reshape(-1) >= 0) & (k >= 0)
        assert np.allclose(tc.reshape(-1)[both], t[both], rtol=1e-4)
    hit = k >= 0
    assert 0.3 < hit.mean() < 0.9
    # hits lie on the unit sphere (the mesh's vertices do; its faces are slightly inside)
    o, d = camera_rays(cam, W, H)
    p = o[hit] + t[hit, None] * d[hit]
    assert np.all(np.abs(np.linalg.norm(p, axis=1) - 1) < 2e-3)


@pytest.mark.skipif(not embree_available(), reason="embreex is not installed")
def test_embree_gives_the_same_hits(mesh):
    rng = np.random.default_rng(2)
    o = rng.uniform(-0.5, 0.5, (2000, 3))
    d = rng.normal(size=(2000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    t1, k1 = RayCaster(mesh.vertices, mesh.faces).intersect(o, d)
    t2, k2 = RayCaster(mesh.vertices, mesh.faces, "embree").intersect(o, d)
    assert (k1 == k2).mean() > 0.995
    assert np.allclose(t1[k1 == k2], t2[k1 == k2], rtol=1e-4)


def test_auto_engine(mesh):
    from numba import get_num_threads
    rc = RayCaster(mesh.vertices, mesh.faces, "auto")
    single = get_num_threads() < 2
    assert rc.engine == ("embree" if embree_available() and single else "shadelab")
    with pytest.raises(ValueError, match="engine"):
        RayCaster(mesh.vertices, mesh.faces, "optix")


@pytest.mark.parametrize("vertices, faces, match", [
    (np.zeros((3, 2)), [[0, 1, 2]], r"vertices: expected an \(n, 3\)"),
    ([[0, 0, np.nan], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], "vertex 0"),
    (np.eye(3), [[0, 1, 3]], r"face 0 is \[0, 1, 3\].*\[0, 3\)"),
    (np.eye(3), [[0, 1, 2], [0, -1, 2]], "face 1"),
    (np.eye(3), [[0, 1]], r"faces: expected an \(m, 3\)"),
    (np.eye(3), [[0, 1, 1.5]], "integer"),
])
def test_malformed_meshes_are_refused(vertices, faces, match):
    with pytest.raises(ValueError, match=match):
        RayCaster(vertices, faces)


def test_malformed_rays_are_refused(mesh):
    rc = RayCaster(mesh.vertices, mesh.faces)
    with pytest.raises(ValueError, match="origins"):
        rc.intersect(np.zeros((3, 2)), np.ones((3, 3)))
    with pytest.raises(ValueError, match="as many"):
        rc.intersect(np.zeros((3, 3)), np.ones((2, 3)))
    with pytest.raises(ValueError, match="directions: expected finite"):
        rc.intersect(np.zeros((1, 3)), [[np.inf, 0, 0]])
    t, k = rc.intersect(np.zeros((0, 3)), np.zeros((0, 3)))
    assert len(t) == len(k) == 0


def test_reference_against_closed_form():
    """The NumPy reference itself: a unit right triangle at z = 0 seen from z = 2."""
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])
    o = np.array([[0.2, 0.2, 2.0], [0.8, 0.8, 2.0], [0.2, 0.2, -2.0], [0.2, 0.2, 2.0]])
    d = np.array([[0, 0, -1.0], [0, 0, -1.0], [0, 0, -1.0], [0, 0, 1.0]])
    t, k = nearest_hits_reference(v, [[0, 1, 2]], o, d)
    assert t[0] == 2.0 and k[0] == 0               # inside
    assert k[1] == -1 and t[1] == np.inf           # outside the hypotenuse
    assert k[2] == -1 and k[3] == -1               # behind the origin


def test_ray_arrays_match_the_reference(mesh):
    rng = np.random.default_rng(5)
    o = rng.uniform(-0.5, 0.5, (3000, 3))
    d = rng.normal(size=(3000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    t, k = RayCaster(mesh.vertices, mesh.faces).intersect(o, d)
    tr, kr = nearest_hits_reference(mesh.vertices, mesh.faces, o, d)
    assert (k >= 0).all() and (kr >= 0).all()     # origins inside the sphere
    assert np.allclose(t, tr, rtol=2e-5)
    assert (k == kr).mean() > 0.995
