"""Textures and bump maps in the ray tracer: against the rasterizer, closed forms."""

import math

import numpy as np
import pytest
from scipy.ndimage import binary_erosion

from shadelab.raster.scene import render as raster
from shadelab.raytrace import render as trace
from shadelab.scene import Camera, LightModel, Material, Scene
from shadelab.scene import primitives as P
from shadelab.scene.lights import DirectionalLight
from shadelab.scene.shapes import Plane, Sphere
from shadelab.texture import Texture

W, H = 128, 96
FACE_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])   # +y -> +z


def _checker(n=8):
    k = (np.indices((n, n)).sum(0) % 2).astype(bool)
    img = np.empty((n, n, 3), np.uint8)
    img[k], img[~k] = (230, 40, 30), (30, 60, 220)
    return img


def _turned(angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])


@pytest.mark.parametrize("filt", ["LINEAR", "NEAREST"])
def test_a_textured_quad_traced_as_rasterized(filt):
    # same camera, no shadows, a magnified texture: the ray tracer's barycentric
    # coordinates and the rasterizer's perspective-correct planes meet the same texels
    tex = Texture.from_array(_checker(), mag_filter=filt, min_filter=filt)
    s = Scene(camera=Camera(eye=(0.4, 0.3, 3.2), fov=45),
              lights=[DirectionalLight(direction=(0.3, -0.2, -1))])
    s.add(P.plane(size=2.0), Material(map_Kd=tex), transform=_turned(0.4) @ FACE_Z)
    a, b = raster(s, W, H, "phong"), trace(s, W, H, shadows=False)
    assert (a.coverage != b.coverage).sum() <= 4
    inner = binary_erosion(a.coverage & b.coverage, iterations=2)
    d = np.abs(a.to_uint8().astype(int) - b.to_uint8().astype(int)).max(axis=2)[inner]
    assert inner.sum() > 3000
    # measured: 100 % identical (LINEAR and NEAREST) on 4434 pixels
    assert (d <= 2).mean() >= 0.99 and (d == 0).mean() >= 0.95


def test_analytic_sphere_longitude_latitude():
    # four quadrants: the point facing +z has u = 0.75 (phi = -90 deg), v = 0.5
    img = np.zeros((2, 2, 3), np.uint8)
    img[0, 0], img[0, 1], img[1, 0], img[1, 1] = (255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 0)
    tex = Texture.from_array(img[::-1], mag_filter="NEAREST", min_filter="NEAREST")
    s = Scene(camera=Camera(eye=(0, 0, 4)), lights=[DirectionalLight(direction=(0, 0, -1))],
              light_model=LightModel(ambient=0.0))
    s.add(Sphere(radius=1.0), Material(ambient=0.0, diffuse=1.0, map_Kd=tex))
    im = trace(s, 64, 64, shadows=False)
    # just above the centre: t > 0.5, u = 0.75 -> image row 0 (top), column 1: green
    np.testing.assert_allclose(im.color[28, 33], (0, 1, 0), atol=0.02)
    # just below: bottom row, column 1: yellow
    np.testing.assert_allclose(im.color[36, 33], (1, 1, 0), atol=0.03)


def _rect_scene(material):
    s = Scene(camera=Camera(eye=(0, 0, 3.2), fov=45), lights=[DirectionalLight(direction=(0, 0, -1))],
              light_model=LightModel(ambient=0.0))
    s.add(Plane(point=(0, 0, 0), normal=(0, 0, 1), size=2.0), material)
    return s


def test_a_constant_bump_map_changes_nothing_in_the_ray_tracer():
    plain = trace(_rect_scene(Material(diffuse=0.7, map_Kd=_checker())), W, H)
    flat = Material(diffuse=0.7, map_Kd=_checker(), map_bump=np.full((8, 8), 0.3), bump_scale=5.0)
    np.testing.assert_array_equal(trace(_rect_scene(flat), W, H).color, plain.color)


def test_a_height_ramp_tilts_the_traced_normal_by_the_closed_form_angle():
    ramp = np.broadcast_to(((np.arange(64) + 0.5) / 64)[None, :, None], (4, 64, 1))
    tex = Texture.from_array(np.ascontiguousarray(ramp, np.float32), min_filter="LINEAR",
                             wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE")
    c = 1.0
    im = trace(_rect_scene(Material(ambient=0.0, diffuse=1.0, map_bump=tex, bump_scale=c)), W, H)
    inner = im.color[H // 2 - 10:H // 2 + 10, W // 2 - 10:W // 2 + 10, 0]
    np.testing.assert_allclose(inner, math.cos(math.atan(c / 2.0)), atol=1e-5)   # |dP/ds| = 2
    # the same bump on the mesh plane under Phong raster
    s = _rect_scene(Material(ambient=0.0, diffuse=1.0, map_bump=tex, bump_scale=c))
    s.objects[0].mesh = P.plane(size=2.0)
    s.objects[0].transform = FACE_Z
    r = raster(s, W, H, "phong").color[H // 2 - 10:H // 2 + 10, W // 2 - 10:W // 2 + 10, 0]
    np.testing.assert_allclose(r, inner, atol=1e-5)


def test_the_ray_footprint_selects_coarser_levels_far_away():
    # a floor of fine checks: near pixels keep the contrast, far ones see the grey mean
    img = _checker(64)
    s = Scene(camera=Camera(eye=(0, 1.0, 0), target=(0, 0, -10), fov=60),
              lights=[DirectionalLight(direction=(0, -1, 0))], light_model=LightModel(ambient=0.0))
    s.add(Plane(point=(0, 0, 0), normal=(0, 1, 0)), Material(ambient=0.0, diffuse=1.0,
                                                             map_Kd=img))
    im = trace(s, 96, 64, shadows=False)
    far = im.color[33:36, 30:66]                     # near the horizon
    assert far.std(axis=(0, 1)).max() < 0.05         # filtered to the mean colour
    mean = np.array([130, 50, 125]) / 255
    np.testing.assert_allclose(far.mean(axis=(0, 1)), mean, atol=0.03)
