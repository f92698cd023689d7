"""Rendering scenes: the shading models against closed forms."""

import math

import numpy as np
import pytest

import shadelab
from shadelab.lighting import pack_lights, pack_materials, pack_model, shade_reference
from shadelab.scene import (Camera, DirectionalLight, Fog, LightModel, Material, Mesh, PointLight,
                            Scene)
from shadelab.scene.primitives import uv_sphere


def _sphere_scene(segments=64, rings=32, **lm):
    sc = Scene(camera=Camera(eye=(0, 0, 4), fov=40, near=0.5, far=10),
               lights=[DirectionalLight((-0.4, -0.5, -1), color=(1, 0.9, 0.8)),
                       PointLight((2, 2, 2), color=(0.3, 0.4, 1.0))],
               light_model=LightModel(ambient=(0.15, 0.15, 0.15), **lm))
    sc.add(uv_sphere(1.0, segments, rings),
           Material(ambient=(0.3, 0.2, 0.2), diffuse=(0.7, 0.3, 0.2), specular=(0.6, 0.6, 0.6), shininess=30))
    return sc


def _analytic_sphere(scene, w, h):
    """Per pixel: the local model at the exact ray-sphere hit (eye space), or None."""
    cam = scene.camera
    view = cam.view_matrix()
    t = math.tan(math.radians(cam.fov) / 2)
    xs = ((np.arange(w) + 0.5) / w * 2 - 1) * t * w / h
    ys = (1 - (np.arange(h) + 0.5) / h * 2) * t
    X, Y = np.meshgrid(xs, ys)
    d = np.stack([X, Y, -np.ones_like(X)], -1)
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    c = view[:3, 3]                                    # sphere centre in eye space
    b = d @ c
    disc = b * b - (c @ c - 1.0)
    hit = disc > 0
    tt = b - np.sqrt(np.where(hit, disc, 0))
    P = d * tt[..., None]
    N = P - c
    o = scene.objects[0]
    L = pack_lights(scene.lights, view)
    M = pack_materials([o.material])
    model = pack_model(scene.light_model, scene.global_ambient())
    p, s = shade_reference(P[hit], N[hit], np.zeros(hit.sum(), int), L, M, model)
    out = np.zeros((h, w, 3))
    out[hit] = np.clip(p + s, 0, 1)
    return out, hit


@pytest.mark.parametrize("spec", ["phong", "blinn"])
def test_phong_shading_matches_the_exact_sphere(spec):
    sc = _sphere_scene(160, 80, specular=spec)
    img = shadelab.render(sc, 160, 120, shading="phong")
    exact, hit = _analytic_sphere(sc, 160, 120)
    both = hit & img.coverage
    assert (hit != img.coverage).sum() < 0.02 * hit.sum()      # silhouette pixels only
    err = np.abs(img.color[both] - exact[both]).max(axis=1)
    assert np.mean(err <= 2 / 255) > 0.99


def test_gouraud_misses_a_highlight_inside_a_polygon():
    """On a coarse sphere with the highlight in the middle of a facet, Phong
    shows it and Gouraud, which lights only the vertices, does not."""
    sc = _sphere_scene(8, 4)
    sc.lights = [DirectionalLight((0, 0, -1), ambient=0, diffuse=(0.3, 0.3, 0.3), specular=(1, 1, 1))]
    sc.objects[0].material = Material(ambient=0, diffuse=(0.5, 0.5, 0.5), specular=(1, 1, 1), shininess=80)
    sc.objects[0].transform = np.diag([1, 1, 1, 1.0])
    # rotate so a facet centre (not a vertex) faces the viewer
    a = math.pi / 8
    rot = np.identity(4)
    rot[:3, :3] = [[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]]
    sc.objects[0].transform = rot
    ph = shadelab.render(sc, 120, 120, shading="phong").color.max()
    go = shadelab.render(sc, 120, 120, shading="gouraud").color.max()
    fl = shadelab.render(sc, 120, 120, shading="flat").color.max()
    assert ph > 0.95 and go < ph - 0.2
    assert fl <= ph


def _fog_plane(perspective, shading="gouraud"):
    """A floor plane seen at a grazing angle, coloured only by linear fog of
    the eye-plane distance: pixel = (end - |z_eye|) / (end - start)."""
    sc = Scene(camera=Camera(eye=(0, 1, 0), target=(0, 1 - math.tan(math.radians(25)), -1), fov=50,
                             near=0.1, far=100),
               light_model=LightModel(ambient=0), background=(0, 0, 0),
               atmosphere=Fog("linear", color=(0, 0, 0), start=0.0, end=12.0))
    v = np.array([[-20, 0, 2], [20, 0, 2], [20, 0, -40], [-20, 0, -40.0]])
    sc.add(Mesh(v, [[0, 1, 2], [0, 2, 3]], np.tile([0, 1.0, 0], (4, 1))),
           Material(ambient=0, diffuse=0, emission=(1, 1, 1)))
    img = shadelab.render(sc, 96, 72, shading=shading, perspective_correct=perspective)
    # exact |z_eye| at each pixel centre by ray-plane intersection
    view = sc.camera.view_matrix()
    t = math.tan(math.radians(25))
    xs = ((np.arange(96) + 0.5) / 96 * 2 - 1) * t * 96 / 72
    ys = (1 - (np.arange(72) + 0.5) / 72 * 2) * t
    X, Y = np.meshgrid(xs, ys)
    d_eye = np.stack([X, Y, -np.ones_like(X)], -1)
    d_world = d_eye @ view[:3, :3]                      # eye -> world rotation
    s = -1.0 / d_world[..., 1]                          # from y = 1 down to y = 0
    z_eye = np.where(s > 0, s, np.inf)                  # |z_eye| = s since d_eye.z = -1
    expect = np.clip((12 - z_eye) / 12, 0, 1)
    return img, expect


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_perspective_correct_interpolation_is_exact(shading):
    img, expect = _fog_plane(True, shading)
    cov = img.coverage
    assert cov.sum() > 2000
    assert np.abs(img.color[cov, 0] - expect[cov]).max() < 1e-3    # 8 bits is 3.9e-3


def test_affine_interpolation_shows_the_distortion():
    img, expect = _fog_plane(False)
    cov = img.coverage
    assert np.abs(img.color[cov, 0] - expect[cov]).max() > 0.05


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_two_sided_uses_back_material_on_back_faces(shading):
    # a single quad facing away from the camera
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0.0]])
    mesh = Mesh(v, [[0, 2, 1], [0, 3, 2]], np.tile([0, 0, -1.0], (4, 1)))
    for two_sided, expect in ((True, (0, 0.8, 0)), (False, (0, 0, 0))):
        sc = Scene(camera=Camera(eye=(0, 0, 3)), lights=[DirectionalLight((0, 0, -1))],
                   light_model=LightModel(ambient=0, two_sided=two_sided))
        sc.add(mesh, Material(ambient=0, diffuse=(0.8, 0, 0)), back_material=Material(ambient=0, diffuse=(0, 0.8, 0)))
        img = shadelab.render(sc, 32, 32, shading=shading)
        np.testing.assert_allclose(img.color[16, 16], expect, atol=1e-6)


def test_bad_input_is_handled():
    # NaN and zero-length normals: no NaN in the image (ambient + emission there)
    v = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0.0]])
    n = np.array([[np.nan, 0, 1], [0, 0, 0], [0, 0, 1.0]])
    sc = Scene(camera=Camera(eye=(0, 0, 3)), lights=[DirectionalLight((0, 0, -1))])
    sc.add(Mesh(v, [[0, 1, 2]], n))
    for s in ("flat", "gouraud", "phong"):
        assert np.isfinite(shadelab.render(sc, 16, 16, shading=s).color).all()
    # an empty scene gives the background
    empty = Scene(background=(0.1, 0.2, 0.3))
    np.testing.assert_allclose(shadelab.render(empty, 8, 8).color[0, 0], [0.1, 0.2, 0.3], rtol=1e-6)
    empty.add(Mesh(np.zeros((0, 3)), np.zeros((0, 3), int)))
    assert shadelab.render(empty, 8, 8).coverage.sum() == 0
    with pytest.raises(ValueError, match="budget"):
        shadelab.render(sc, 100_000, 100_000)
    with pytest.raises(ValueError, match="shading"):
        shadelab.render(sc, 8, 8, shading="toon")
    with pytest.raises(ValueError, match="vertices"):
        Mesh(np.array([[0, 0, np.inf]]), [])
    with pytest.raises(ValueError, match="out of range"):
        Mesh(np.zeros((3, 3)), [[0, 1, 5]])


def test_geometry_through_the_eye_plane_renders():
    sc = Scene(camera=Camera(eye=(0, 0.5, 0), target=(0, 0.5, -1), near=0.1), lights=[DirectionalLight((0, -1, 0))])
    v = np.array([[-5, 0, 5], [5, 0, 5], [5, 0, -20], [-5, 0, -20.0]])
    sc.add(Mesh(v, [[0, 1, 2], [0, 2, 3]], np.tile([0, 1.0, 0], (4, 1))))
    img = shadelab.render(sc, 40, 30)
    assert img.coverage[-1].all() and not img.coverage[0].any()


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_separate_specular_adds_the_same_highlight(shading):
    """Without texturing, OpenGL's separate specular colour changes nothing while
    no sum overflows: the secondary colour is interpolated and added back."""
    images = []
    for separate in (False, True):
        sc = Scene(camera=Camera(eye=(0, 0, 3), target=(0, 0, 0), fov=40),
                   lights=[PointLight((2, 2, 3))],
                   light_model=LightModel(ambient=0.1, separate_specular=separate))
        sc.add(uv_sphere(1.0, 32, 16), Material(diffuse=(0.5, 0.2, 0.2), specular=(0.4, 0.4, 0.4),
                                                shininess=20))
        images.append(shadelab.render(sc, 80, 60, shading=shading).color)
    assert images[0].max() < 1.0                      # no overflow: the two must agree
    # to float32 rounding: two interpolated planes summed against one (llvmpipe's arithmetic)
    assert np.abs(images[0] - images[1]).max() < 4e-6
    assert images[1][..., 2].max() > 0.3              # blue comes only from the highlight
