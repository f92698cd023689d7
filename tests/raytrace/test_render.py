"""Whitted ray tracing against closed forms: the local model at exact hits, a mirror,
shadow edges where geometry puts them, transparent shadows, area lights, supersampling."""

import itertools
import math

import numpy as np
import pytest

from shadelab.lighting import pack_lights, pack_materials, pack_model, shade_reference
from shadelab.raytrace import compile_scene, render
from shadelab.raytrace.kernels import place_area_samples
from shadelab.scene import Camera, DirectionalLight, LightModel, Material, PointLight, Scene
from shadelab.scene.shapes import (
    Checker,
    DiscLight,
    Plane,
    RectLight,
    Sphere,
    SphereLight,
    expand_checkers,
)

W, H = 48, 36


def _unproject(cam, W, H):
    """Camera rays through pixel centres from the inverse of projection x view."""
    M = np.linalg.inv(cam.projection_matrix(W / H) @ cam.view_matrix())
    x = (np.arange(W) + 0.5) / W * 2 - 1
    y = 1 - (np.arange(H) + 0.5) / H * 2
    X, Y = np.meshgrid(x, y)
    def at(z):
        p = np.stack([X, Y, np.full_like(X, z), np.ones_like(X)], -1) @ M.T
        return p[..., :3] / p[..., 3:]
    a, b = at(-1.0), at(1.0)
    d = b - a
    return a, d / np.linalg.norm(d, axis=-1, keepdims=True)


def test_single_sphere_equals_the_local_model_at_every_hit():
    m = Material(ambient=(0.1, 0.05, 0.0), diffuse=(0.7, 0.3, 0.1), specular=0.6, shininess=30)
    lm = LightModel(ambient=0.3, specular="phong", local_viewer=True, overflow="none")
    s = Scene(Camera(eye=(0.5, 0.8, 4.0), target=(0, 0, 0), fov=40), [PointLight((3, 4, 5))],
              light_model=lm, background=(0.2, 0.3, 0.4))
    s.add(Sphere((0.1, 0.0, -0.2), 1.0), m)
    im = render(s, W, H)
    o, d = _unproject(s.camera, W, H)
    c = np.array([0.1, 0.0, -0.2])
    oc = o - c
    b = np.einsum("ijk,ijk->ij", oc, d)
    disc = b * b - (np.einsum("ijk,ijk->ij", oc, oc) - 1.0)
    hit = disc > 1e-9
    t = -b - np.sqrt(np.where(hit, disc, 0))
    P = (o + t[..., None] * d)[hit]
    expect = shade_reference(P, P - c, np.zeros(len(P), int), pack_lights(s.lights),
                             pack_materials([m]), pack_model(lm, s.global_ambient(), eye=s.camera.eye))[0]
    assert hit.sum() > 300
    np.testing.assert_array_equal(im.coverage, hit)
    np.testing.assert_allclose(im.color[hit], expect, atol=2e-5)
    np.testing.assert_allclose(im.color[~hit], np.broadcast_to(s.background, ((~hit).sum(), 3)))


def test_mirror_reflects_a_known_colour():
    s = Scene(Camera(eye=(0, 0, 5), target=(0, 0, 0)), [PointLight((1, 1, 4))],
              light_model=LightModel(ambient=0.5))
    mirror = Material(ambient=0, diffuse=0, specular=0, reflectance=(0.5, 0.8, 1.0))
    s.add(Plane((0, 0, 0), (0, 0, 1)), mirror)
    s.add(Plane((0, 0, 10), (0, 0, -1)), Material(diffuse=(0.2, 0.6, 0.4), illum=0))
    im = render(s, 16, 12)
    np.testing.assert_allclose(im.color, np.broadcast_to([0.1, 0.48, 0.4], im.color.shape), atol=1e-6)
    assert render(s, 16, 12, max_depth=1).color.max() == 0.0       # reflection not traced
    # a contribution threshold above the mirror's weight stops the ray as well
    assert render(s, 16, 12, threshold=1.01).color.max() == 0.0


def _shadow_scene(top_view, blocker):
    s, xz = top_view
    s.lights.append(PointLight((0, 3, 0)))
    s.add(Plane((0, 0, 0), (0, 1, 0)), Material(ambient=0, diffuse=1.0))
    s.add(Sphere((0, 1, 0), 0.5), blocker)
    return s, np.hypot(xz[..., 0], xz[..., 1])


def test_shadow_edge_where_geometry_puts_it(top_view):
    s, rho = _shadow_scene(top_view, Material(ambient=0, diffuse=1.0))
    im = render(s, 64, 64)
    edge = 3 * math.tan(math.asin(0.5 / 2.0))       # tangent cone from the light, on the floor
    px = 4 / 64
    ring = (rho > 0.5 + 1.5 * px) & (rho < edge - 1.0 * px)
    lit = rho > edge + 1.0 * px
    assert ring.sum() > 50
    assert im.color[ring].max() == 0.0
    assert im.color[lit].min() > 0.05
    # without feelers the floor in the ring is lit
    assert render(s, 64, 64, shadows=False).color[ring].min() > 0.05


def test_transparent_blocker_attenuates_by_its_transmission(top_view):
    clear = Material(ambient=0, diffuse=0, transmission=(0.5, 0.8, 1.0), ior=1.0)
    s, rho = _shadow_scene(top_view, clear)
    edge = 3 * math.tan(math.asin(0.25))
    ring = (rho > 0.5 + 0.1) & (rho < edge - 0.1)
    shadowed = render(s, 64, 64, max_depth=1).color[ring]
    free = render(s, 64, 64, max_depth=1, shadows=False).color[ring]
    # two crossings of the sphere: T^2
    np.testing.assert_allclose(shadowed, free * np.array([0.25, 0.64, 1.0]), rtol=1e-5, atol=1e-7)


def test_area_light_with_one_sample_is_the_point_light(top_view):
    s, _ = _shadow_scene(top_view, Material(ambient=0, diffuse=1.0))
    point = render(s, 64, 64).color
    for light in (RectLight((0, 3, 0), edge_u=(1, 0, 0), edge_v=(0, 0, 1), samples=1, visible=False),
                  DiscLight((0, 3, 0), radius=0.5, samples=1, visible=False),
                  SphereLight((0, 3, 0), radius=0.5, samples=1, visible=False)):
        s.lights[:] = [light]
        np.testing.assert_allclose(render(s, 64, 64, light_jitter=False).color, point, atol=1e-6)


@pytest.mark.parametrize("light", [
    RectLight((0, 3, 0), edge_u=(0.4, 0, 0), edge_v=(0, 0, 0.4), samples=64, visible=False),
    DiscLight((0, 3, 0), radius=0.2, samples=64, visible=False),
    SphereLight((0, 3, 0), radius=0.2, samples=64, visible=False)])
def test_area_lights_give_penumbrae_between_the_cones(top_view, light):
    s, rho = _shadow_scene(top_view, Material(ambient=0, diffuse=1.0))
    s.lights.append(light)
    del s.lights[0]
    c = render(s, 64, 64).color[..., 0]
    free = render(s, 64, 64, shadows=False).color[..., 0]
    frac = np.where(free > 0, c / np.where(free > 0, free, 1), 0)
    # lit fraction, averaged in rings, rises from 0 (umbra) to 1 monotonically
    bins = np.linspace(0.52, 1.4, 12)
    means = [frac[(rho >= a) & (rho < b)].mean() for a, b in itertools.pairwise(bins)]
    assert means[0] < 0.05 and means[-1] > 0.99
    assert np.all(np.diff(means) > -0.03)
    assert np.sum((frac > 0.1) & (frac < 0.9)) > 60          # a real penumbra


def test_area_light_samples_lie_on_the_shape_stratified():
    s = Scene(Camera(), [RectLight((1, 2, 3), edge_u=(2, 0, 0), edge_v=(0, 0, 1), samples=16),
                         DiscLight((0, 1, 0), normal=(0, 1, 0), radius=0.5, samples=9),
                         SphereLight((0, 5, 0), radius=0.3, samples=4)])
    cs = compile_scene(s)
    lights = cs.lights.copy()
    place_area_samples(cs.area, lights, 0.0, 0.0, 0.0, np.array([7], np.uint64), True)
    rect = lights[0:16, 1:4]
    a = (rect[:, 0] - 0) / 2 * 4       # cell index along u: x in [0, 2)
    b = (rect[:, 2] - 2.5) * 4
    assert sorted(zip(a.astype(int), b.astype(int))) == [(i, j) for i in range(4) for j in range(4)]
    assert np.allclose(rect[:, 1], 2)
    disc = lights[16:25, 1:4]
    assert np.allclose(disc[:, 1], 1) and np.all(np.hypot(disc[:, 0], disc[:, 2]) <= 0.5)
    sph = lights[25:29, 1:4] - [0, 5, 0]
    assert np.allclose(sph[:, 1], 0) and np.all(np.linalg.norm(sph, axis=1) <= 0.3)
    # every sample row carries 1 / n of the light
    assert np.allclose(lights[0:16, 7], 1 / 16) and np.allclose(lights[16:25, 7], 1 / 9)


def test_visible_area_light_shows_its_colour():
    s = Scene(Camera(eye=(0, 0, 0), target=(0, 1, 0), up=(0, 0, -1), fov=60),
              [RectLight((0, 3, 0), color=(1.0, 0.5, 0.25), edge_u=(1, 0, 0), edge_v=(0, 0, 1))])
    im = render(s, 9, 9)
    assert im.color[4, 4] == pytest.approx([1.0, 0.5, 0.25])
    assert im.color[0, 0] == pytest.approx([0, 0, 0])


def test_supersampling_is_the_box_filter_of_its_samples():
    s = Scene(Camera(eye=(0, 0, 4)), [PointLight((2, 3, 4))])
    s.add(Sphere((0, 0, 0), 1.2), Material(diffuse=(0.8, 0.4, 0.2), specular=0.5, shininess=20))
    aa = render(s, 20, 15, samples=2, jitter=False).color
    big = render(s, 40, 30).color.reshape(15, 2, 20, 2, 3).mean((1, 3))
    np.testing.assert_allclose(aa, big, atol=1e-6)
    jit = render(s, 20, 15, samples=3).color
    assert np.abs(jit - aa).max() < 0.2


def test_deterministic_for_a_fixed_seed():
    s = Scene(Camera(eye=(0, 3, 5), target=(0, 0, 0)),
              [RectLight((1, 4, 1), edge_u=(1.5, 0, 0), edge_v=(0, 0, 1.5), samples=9)])
    s.add(Plane(), Material(diffuse=0.8))
    s.add(Sphere((0, 0.7, 0), 0.7), Material(diffuse=(0.3, 0.5, 0.9), reflectance=0.3))
    a = render(s, 40, 30, samples=2, seed=5).to_uint8()
    b = render(s, 40, 30, samples=2, seed=5).to_uint8()
    c = render(s, 40, 30, samples=2, seed=6).to_uint8()
    assert a.tobytes() == b.tobytes()
    assert a.tobytes() != c.tobytes()


def test_illum_0_and_1():
    s = Scene(Camera(eye=(0, 0, 4)), [PointLight((2, 3, 4))], light_model=LightModel(ambient=0.2))
    kd = (0.3, 0.6, 0.9)
    s.add(Sphere(), Material(diffuse=kd, specular=0.8, shininess=10, illum=0))
    im = render(s, 16, 12)
    assert np.allclose(im.color[im.coverage], kd)
    s.objects[0].material = Material(diffuse=kd, specular=0.8, shininess=10, illum=1)
    one = render(s, 16, 12).color
    s.objects[0].material = Material(diffuse=kd, specular=0.0, shininess=10)
    np.testing.assert_allclose(one, render(s, 16, 12).color, atol=1e-7)


def test_checker_squares_and_their_meshes():
    dark = Material(diffuse=0.1)
    plane = Plane((0, 0, 0), (0, 1, 0), size=4, checker=Checker(dark, 1.0))
    s = Scene(Camera(eye=(0, 5, 0), target=(0, 0, 0), up=(0, 0, -1), projection="orthographic",
                     ortho_height=4), [DirectionalLight((0, -1, 0))], light_model=LightModel(ambient=0))
    s.add(plane, Material(diffuse=0.9))
    im = render(s, 8, 8)
    # pixel (row, col) covers x = -2 + (col + .5) / 2, z = -2 + (row + .5) / 2
    i = np.floor(-2 + (np.arange(8) + 0.5) / 2)
    parity = (i[None, :] + i[:, None]) % 2
    assert np.allclose(im.color[..., 0][parity == 0], 0.9, atol=0.01)
    assert np.allclose(im.color[..., 0][parity == 1], 0.1, atol=0.01)
    flat = expand_checkers(s)
    assert [o.material for o in flat.objects] == [s.objects[0].material, dark]
    assert len(flat.objects[0].mesh.faces) == len(flat.objects[1].mesh.faces) == 16
    # the expanded meshes, ray traced, give the same picture
    np.testing.assert_allclose(render(flat, 8, 8).color, im.color, atol=1e-5)


def test_transformed_shapes():
    T = np.identity(4)
    T[:3, :3] *= 2.0
    T[:3, 3] = (0.5, 0, 0)
    s = Scene(Camera(eye=(0, 0, 6)), [PointLight((2, 3, 4))])
    s.add(Sphere((0, 0, 0), 0.5), Material(diffuse=0.8), transform=T)
    t = Scene(Camera(eye=(0, 0, 6)), [PointLight((2, 3, 4))])
    t.add(Sphere((0.5, 0, 0), 1.0), Material(diffuse=0.8))
    np.testing.assert_allclose(render(s, 24, 18).color, render(t, 24, 18).color, atol=1e-5)
    # a non-uniform scale makes an ellipsoid, traced as the sphere's mesh
    T[1, 1] = 1.0
    e = render(s, 24, 18)
    assert e.info["triangles"] > 0 and e.coverage.sum() < render(t, 24, 18).coverage.sum()


def test_shadelab_render_dispatches_to_the_ray_tracer():
    import shadelab
    s = Scene(Camera(eye=(0, 0, 4)), [PointLight((2, 3, 4))])
    s.add(Sphere(), Material(diffuse=(0.8, 0.4, 0.2)))
    a = shadelab.render(s, 20, 15, method="raytrace", max_depth=2)
    assert a.info["method"] == "raytrace"
    np.testing.assert_array_equal(a.color, render(s, 20, 15, max_depth=2).color)
    with pytest.raises(TypeError, match="unknown options"):
        render(s, 4, 4, bounces=3)


def _one_ray(eye, d):
    """A 1 x 1 orthographic camera whose one ray leaves ``eye`` along ``d``."""
    eye, d = np.asarray(eye, float), np.asarray(d, float)
    return Camera(eye=tuple(eye), target=tuple(eye + d), up=(0, 0, 1), projection="orthographic",
                  ortho_height=1e-3, near=1e-3, far=50)


@pytest.mark.parametrize("theta_deg", [20.0, 45.0, 70.0])
def test_refraction_bends_the_ray_by_snells_law(theta_deg):
    """A ray enters a glass half-space (surface y = 1) at (0, 1, 0); under it a
    floor (y = 0) changes colour at x = c. The ray reaches the floor at
    x = tan(theta_2), theta_2 = asin(sin(theta_1) / 1.5), not at tan(theta_1)."""
    th = math.radians(theta_deg)
    d = np.array([math.sin(th), -math.cos(th), 0.0])
    x_floor = math.tan(math.asin(math.sin(th) / 1.5))
    light, dark = Material(diffuse=0.9, illum=0), Material(diffuse=0.1, illum=0)
    for c, expect in ((x_floor - 0.02, 0.1), (x_floor + 0.02, 0.9)):
        s = Scene(_one_ray(np.array([0, 1, 0]) - 3 * d, d), [], background=(0.5, 0.5, 0.5))
        s.add(Plane((0, 1, 0), (0, 1, 0)), Material(ambient=0, diffuse=0, transmission=1, ior=1.5))
        s.add(Plane((c, 0, 0.5), (0, 1, 0), checker=Checker(dark, 10.0)), light)
        assert render(s, 1, 1).color[0, 0, 0] == pytest.approx(expect), (theta_deg, c)
    assert abs(math.tan(th) - x_floor) > 0.1          # the unbent ray would land elsewhere


@pytest.mark.parametrize("theta_deg, tir", [(30.0, False), (41.0, False), (42.5, True), (60.0, True)])
def test_total_internal_reflection_past_the_critical_angle(theta_deg, tir):
    """From inside glass (index 1.5) a ray meets the surface at theta; past
    asin(1/1.5) = 41.81 degrees it is reflected whole, down to the floor's colour;
    below it, it leaves into the background."""
    th = math.radians(theta_deg)
    d = (math.sin(th), math.cos(th), 0.0)
    s = Scene(_one_ray((0, 0.5, 0), d), [], background=(0.2, 0.4, 0.6))
    s.add(Plane((0, 1, 0), (0, 1, 0)), Material(ambient=0, diffuse=0, transmission=1, ior=1.5))
    s.add(Plane((0, 0, 0), (0, 1, 0)), Material(diffuse=(0.9, 0.5, 0.1), illum=0))
    expect = (0.9, 0.5, 0.1) if tir else (0.2, 0.4, 0.6)
    assert render(s, 1, 1).color[0, 0] == pytest.approx(expect)
