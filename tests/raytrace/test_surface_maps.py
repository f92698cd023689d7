"""map_Ks, map_Ns, map_Ke and map_d in the ray tracer: against the rasterizer and
closed forms (shadow feelers through a map_d cut-out)."""

import numpy as np
from scipy.ndimage import binary_erosion

from shadelab.raster.scene import render as raster
from shadelab.raytrace import render as trace
from shadelab.scene import Camera, LightModel, Material, Scene
from shadelab.scene import primitives as P
from shadelab.scene.lights import DirectionalLight, PointLight
from shadelab.texture import Texture

W, H = 128, 96
FACE_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])   # +y -> +z
BG = (0.1, 0.2, 0.3)


def _checker(n=8):
    return (np.indices((n, n)).sum(0) % 2).astype(np.float32)


def _all_maps():
    k = _checker()
    ramp = np.linspace(0.2, 1.0, 8, dtype=np.float32)[None, :] * np.ones((8, 1), np.float32)
    d = np.where(k > 0, 1.0, np.where(np.indices((8, 8))[0] % 4 < 2, 0.0, 0.5))
    return {
        "map_Ks": Texture.from_array(np.stack([k, 0.5 + 0.5 * k, np.ones_like(k)], -1)),
        "map_Ns": Texture.from_array(ramp),
        "map_Ke": Texture.from_array(np.stack([ramp, 1 - ramp, 0.5 * k], -1)),
        "map_d": Texture.from_array(d.astype(np.float32), mag_filter="NEAREST",
                                 min_filter="NEAREST")}


def test_a_quad_with_all_four_maps_traced_as_rasterized():
    # the local viewer in both (the ray tracer always has one); no shadows. The map_d
    # has opacities 0, 0.5 and 1: holes, blends over the background, opaque squares
    s = Scene(camera=Camera(eye=(0.4, 0.3, 3.2), fov=45),
              lights=[PointLight(position=(0.5, 0.5, 2.0))],
              light_model=LightModel(local_viewer=True))
    s.background = BG
    s.add(P.plane(size=2.0), Material(diffuse=(0.8, 0.5, 0.2), specular=0.8, shininess=40,
                                      emission=(0.3, 0.2, 0.1), **_all_maps()),
          transform=FACE_Z)
    a, b = raster(s, W, H, "phong"), trace(s, W, H, shadows=False)
    assert (a.coverage != b.coverage).sum() <= 4
    assert 0.3 < a.coverage.sum() / (W * H) < 0.6            # holes cut out of the quad
    inner = binary_erosion(a.coverage & b.coverage, iterations=2)
    d = np.abs(a.to_uint8().astype(int) - b.to_uint8().astype(int)).max(axis=2)[inner]
    assert inner.sum() > 1000
    # measured on 2604 pixels: all within 1/255, 56 % identical (the opaque squares); the
    # half-opaque ones differ by 1/255 where the rasterizer blends in its 8-bit colour
    # buffer (as llvmpipe does) and the ray tracer in float
    assert (d <= 1).mean() >= 0.99 and (d == 0).mean() >= 0.5


def _shadow_scene(sheet):
    # the floor y = 0 seen from above; a sheet at y = 2 over x in [3, 5], out of view,
    # casts its shadow along the light (-1, -1, 0) onto x in [1, 3]
    s = Scene(camera=Camera(eye=(1.0, 3.0, 0.0), target=(1.0, 0.0, 0.0), up=(0, 0, -1)),
              lights=[DirectionalLight(direction=(-1.0, -1.0, 0.0))],
              light_model=LightModel(ambient=0.2))
    s.add(P.plane(size=8.0), Material(diffuse=(0.7, 0.7, 0.7), ambient=(1, 1, 1)))
    if sheet is not None:
        s.add(P.plane(size=2.0), sheet, transform=np.array(
            [[1.0, 0, 0, 4.0], [0, 1, 0, 2.0], [0, 0, 1, 0], [0, 0, 0, 1]]))
    return s


def test_shadow_feelers_pass_through_map_d_holes_only():
    d = Texture.from_array(_checker(4), mag_filter="NEAREST", min_filter="NEAREST")
    lit = trace(_shadow_scene(None), 64, 64, shadows=True).color
    dark = trace(_shadow_scene(Material()), 64, 64, shadows=True).color
    cut = trace(_shadow_scene(Material(map_d=d)), 64, 64, shadows=True).color
    shade = np.abs(lit - dark).max(-1) > 0.1                 # the opaque sheet's shadow
    assert 0.2 < shade.mean() < 0.8
    as_lit = np.abs(cut - lit).max(-1) < 1e-6
    as_dark = np.abs(cut - dark).max(-1) < 1e-6
    assert (as_lit | as_dark)[~shade].all() and as_lit[~shade].all()
    # in the shadow every pixel is lit (under a hole) or dark (under a square), half each
    assert (as_lit | as_dark)[shade].mean() > 0.97
    assert 0.35 < as_lit[shade].mean() < 0.65


def test_the_kernels_opacity_is_the_reference_map_alpha():
    from shadelab.raytrace.kernels import opacity
    from shadelab.texture.surface import map_alpha

    rng = np.random.default_rng(7)
    texel = rng.uniform(-0.2, 1.2, (200, 4))            # out of range too: clamped
    for alpha_channel in (True, False):
        ref = map_alpha(texel, alpha_channel)
        got = [opacity(float(alpha_channel), *row) for row in texel]
        np.testing.assert_allclose(got, ref, rtol=0, atol=1e-15)


def _sphere_shadow_scene(material):
    # as _shadow_scene, the caster an analytic sphere out of view at (4, 2, 0)
    from shadelab.scene.shapes import Sphere
    s = _shadow_scene(None)
    if material is not None:
        s.add(Sphere(center=(4.0, 2.0, 0.0), radius=0.8), material)
    return s


def test_an_analytic_sphere_s_map_d_lets_its_shadow_through_its_holes():
    lit = trace(_sphere_shadow_scene(None), 64, 64, shadows=True).color
    dark = trace(_sphere_shadow_scene(Material()), 64, 64, shadows=True).color
    shade = np.abs(lit - dark).max(-1) > 0.1
    assert 0.05 < shade.mean() < 0.8
    for d, want in ((0.0, "lit"), (1.0, "dark")):            # all holes; no hole
        m = Material(map_d=Texture.from_array(np.full((4, 4), d, np.float32)))
        got = trace(_sphere_shadow_scene(m), 64, 64, shadows=True).color
        np.testing.assert_allclose(got, lit if want == "lit" else dark, rtol=0, atol=1e-6)
    m = Material(map_d=Texture.from_array(_checker(8), mag_filter="NEAREST",
                                          min_filter="NEAREST"))
    cut = trace(_sphere_shadow_scene(m), 64, 64, shadows=True).color
    as_lit = np.abs(cut - lit).max(-1) < 1e-6
    as_dark = np.abs(cut - dark).max(-1) < 1e-6
    assert as_lit[~shade].all()
    assert (as_lit | as_dark)[shade].mean() > 0.9
    # a feeler crosses the sphere twice: lit through a hole on both sides (about 1/4)
    assert 0.1 < as_lit[shade].mean() < 0.4


def test_a_feeler_crosses_a_hundred_cut_outs():
    # 100 sheets, all holes, stacked where the opaque sheet of _shadow_scene hangs: a
    # feeler crosses each (over 100 cut-out triangles, more than it once could list)
    # and the floor is lit as if they were not there
    clear = Texture.from_array(np.zeros((2, 2), np.float32))
    s = _shadow_scene(None)
    for i in range(100):
        s.add(P.plane(size=2.0), Material(map_d=clear), transform=np.array(
            [[1.0, 0, 0, 4.0], [0, 1, 0, 2.0 + 0.01 * i], [0, 0, 1, 0], [0, 0, 0, 1]]))
    lit = trace(_shadow_scene(None), 64, 64, shadows=True).color
    got = trace(s, 64, 64, shadows=True).color
    np.testing.assert_allclose(got, lit, rtol=0, atol=1e-6)
