"""Textures and bump maps through shadelab.render(method="raster"): closed forms and identities."""

import math

import numpy as np
import pytest

from shadelab.raster.scene import render
from shadelab.scene import Camera, LightModel, Material, Scene
from shadelab.scene import primitives as P
from shadelab.scene.lights import DirectionalLight
from shadelab.texture import Texture
from shadelab.texture import bump as B

W, H = 96, 72
FACE_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])  # +y -> +z


def _quad_scene(material, light=(0.0, 0.0, -1.0), **lm):
    """The plane (size 2, so |dP/ds| = |dP/dt| = 2) facing the camera, one directional light."""
    s = Scene(camera=Camera(eye=(0, 0, 3.2), fov=45), lights=[DirectionalLight(direction=light)],
              light_model=LightModel(ambient=0.0, **lm))
    s.add(P.plane(size=2.0, divisions=2), material, transform=FACE_Z)
    return s


def _checker(n=16):
    k = (np.indices((n, n)).sum(0) % 2).astype(bool)
    img = np.empty((n, n, 3), np.uint8)
    img[k], img[~k] = (230, 40, 30), (30, 60, 220)
    return img


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_a_white_map_kd_changes_nothing(shading):
    # MODULATE by 1 with the separate specular colour: the untextured picture with
    # GL_SEPARATE_SPECULAR_COLOR, exactly
    mat = dict(diffuse=(0.7, 0.5, 0.3), specular=0.6, shininess=20)
    plain = render(_quad_scene(Material(**mat), light=(0.3, -0.2, -1), separate_specular=True),
                   W, H, shading)
    white = render(_quad_scene(Material(map_Kd=np.full((4, 4, 3), 255, np.uint8), **mat),
                               light=(0.3, -0.2, -1)), W, H, shading)
    np.testing.assert_array_equal(white.color, plain.color)


def test_map_kd_modulates_diffuse_and_ambient_and_phong_equals_gouraud_on_a_flat_light():
    img = Texture.from_array(_checker(), mag_filter="NEAREST", min_filter="NEAREST")
    mat = Material(ambient=0.0, diffuse=(0.8, 0.8, 0.8), map_Kd=img)
    g = render(_quad_scene(mat), W, H, "gouraud")
    p = render(_quad_scene(mat), W, H, "phong")
    # constant lighting: Phong's per-pixel lit colour is Gouraud's, the same texels
    d = np.abs(g.to_uint8().astype(int) - p.to_uint8().astype(int)).max(axis=2)
    assert (d[g.coverage] <= 1).mean() == 1.0 and (d[g.coverage] == 0).mean() >= 0.99
    # NEAREST texels: every pixel is 0.8 x one of the two texels (the light along the normal)
    rgb = g.color[g.coverage].astype(np.float64)
    texels = np.array([[230, 40, 30], [30, 60, 220]]) / 255
    err = np.abs(rgb[:, None, :] - 0.8 * texels[None]).max(axis=2).min(axis=1)
    assert err.max() < 1e-6
    assert set(np.abs(rgb[:, None, :] - 0.8 * texels[None]).max(axis=2).argmin(axis=1)) == {0, 1}


def test_perspective_false_is_affine_texture_interpolation():
    floor = Scene(camera=Camera(eye=(0, 1.0, 3.0), target=(0, 0, -2), fov=60),
                  lights=[DirectionalLight(direction=(0, -1, 0))])
    floor.add(P.plane(size=6.0), Material(map_Kd=_checker(8)))
    a = render(floor, W, H, "gouraud").to_uint8()
    b = render(floor, W, H, "gouraud", perspective_correct=False).to_uint8()
    assert (np.abs(a.astype(int) - b.astype(int)).max(axis=2) > 30).mean() > 0.05


def test_objects_with_different_maps_are_drawn_each_with_its_own():
    s = _quad_scene(Material(ambient=0.0, diffuse=1.0, map_Kd=np.full((2, 2, 3), 0.25)))
    other = P.cube(0.5)
    t = np.identity(4)
    t[:3, 3] = (0, 0, 1.0)
    s.add(other, Material(ambient=0.0, diffuse=1.0, map_Kd=np.full((2, 2, 3), 1.0)), transform=t)
    im = render(s, W, H, "gouraud")
    centre = im.color[H // 2, W // 2]
    corner = im.color[H // 2, 28]
    np.testing.assert_allclose(centre, 1.0, atol=1 / 255)       # the cube's white map
    np.testing.assert_allclose(corner, 0.25, atol=1e-6)          # the plane's (float texels)


# -- bump mapping ------------------------------------------------------------------------------

def test_blinn_closed_forms():
    n = np.tile([0.0, 0.0, 1.0], (3, 1))
    Ps = np.tile([2.0, 0.0, 0.0], (3, 1))
    Pt = np.tile([0.0, 2.0, 0.0], (3, 1))
    out = B.perturb_height(n, Ps, Pt, np.array([0.0, 0.5, 0.0]), np.array([0.0, 0.0, -1.5]))
    np.testing.assert_array_equal(out[0], n[0])               # no gradient: untouched
    # h = c s rising along +x: the normal leans towards -x by atan(c / |Ps|)
    assert out[1, 0] < 0 and math.isclose(math.acos(out[1, 2]), math.atan(0.5 / 2), rel_tol=1e-12)
    assert out[2, 1] > 0 and math.isclose(math.acos(out[2, 2]), math.atan(1.5 / 2), rel_tol=1e-12)
    # a normal map's (0.5, 0.5, 1) is the unperturbed normal
    np.testing.assert_allclose(B.perturb_normal_map(n, Ps, Pt, np.tile([0.5, 0.5, 1.0], (3, 1))),
                               n, atol=1e-15)


def test_face_tangents_of_a_primitive_plane():
    m = P.plane(size=(4.0, 2.0))
    Ps, Pt = B.face_tangents(m.vertices, m.uv, m.faces)
    np.testing.assert_allclose(Ps, np.tile([4.0, 0, 0], (len(m), 1)), atol=1e-12)
    np.testing.assert_allclose(Pt, np.tile([0, 0, -2.0], (len(m), 1)), atol=1e-12)


@pytest.mark.parametrize("kind", ["map_bump", "map_normal"])
def test_a_flat_bump_map_changes_nothing(kind):
    flat = np.full((8, 8, 3), 0.5 if kind == "map_bump" else (0.5, 0.5, 1.0))
    mat = dict(diffuse=(0.7, 0.5, 0.3), specular=0.5, shininess=30, map_Kd=_checker())
    s = Scene(camera=Camera(eye=(0, 0.6, 3.0)), lights=[DirectionalLight(direction=(-1, -1, -1))])
    s.add(P.uv_sphere(1.0, 24, 12, uv=True), Material(**mat))
    plain = render(s, W, H, "phong")
    s.objects[0].material = Material(**mat, **{kind: flat}, bump_scale=3.0)
    bumped = render(s, W, H, "phong")
    if kind == "map_bump":
        np.testing.assert_array_equal(bumped.color, plain.color)   # exact: zero gradient
    else:                                   # 8-bit texels: 128/255 and 255/255, not 0.5 and 1
        d = np.abs(bumped.to_uint8().astype(int) - plain.to_uint8().astype(int))
        assert np.percentile(d.max(axis=2), 99) <= 3


def test_a_height_ramp_tilts_the_normal_by_the_closed_form_angle():
    # h(s) = s on float texels, bump_scale c: tilt atan(c / |Ps|) = atan(c / 2); the light
    # along the unbumped normal sees cos(tilt)
    ramp = np.broadcast_to(((np.arange(64) + 0.5) / 64)[None, :, None], (4, 64, 1))
    tex = Texture.from_array(np.ascontiguousarray(ramp, np.float32), min_filter="LINEAR",
                             wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE")
    for c in (0.5, 2.0):
        im = render(_quad_scene(Material(ambient=0.0, diffuse=1.0, map_bump=tex, bump_scale=c)),
                    W, H, "phong")
        inner = im.color[H // 2 - 10:H // 2 + 10, W // 2 - 10:W // 2 + 10, 0]
        np.testing.assert_allclose(inner, math.cos(math.atan(c / 2.0)), atol=1e-5)


def test_bump_is_ignored_by_gouraud_and_a_bumped_sphere_differs_under_phong():
    rng = np.random.default_rng(3)
    s = Scene(camera=Camera(eye=(0, 0.6, 3.0)), lights=[DirectionalLight(direction=(-1, -1, -1))])
    s.add(P.uv_sphere(1.0, 24, 12, uv=True), Material(diffuse=0.8))
    plain_g, plain_p = render(s, W, H, "gouraud"), render(s, W, H, "phong")
    s.objects[0].material = Material(diffuse=0.8, map_bump=rng.random((32, 32)), bump_scale=0.05)
    np.testing.assert_array_equal(render(s, W, H, "gouraud").color, plain_g.color)
    bumped = render(s, W, H, "phong")
    assert np.abs(bumped.color - plain_p.color).max() > 0.1
