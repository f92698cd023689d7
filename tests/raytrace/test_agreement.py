"""Agreement with the rasterizer (no shadows, no recursion) and with POV-Ray 3.7."""

import numpy as np
import pytest

from shadelab.raster.scene import render as raster_render
from shadelab.raytrace import povray, render
from shadelab.raytrace.scenes import spheres_on_checker
from shadelab.scene import Camera, LightModel, Material, PointLight, Scene
from shadelab.scene.primitives import cube, uv_sphere


def _local_scene():
    lm = LightModel(ambient=0.2, specular="phong", local_viewer=True)
    s = Scene(Camera(eye=(0.8, 1.2, 4.5), target=(0, 0, 0), fov=45),
              [PointLight((3, 4, 5), intensity=0.8), PointLight((-4, 1, 2), color=(0.3, 0.4, 0.9))],
              light_model=lm, background=(0.1, 0.1, 0.15))
    s.add(uv_sphere(0.9, 48, 24), Material(ambient=(0.2, 0.05, 0.05), diffuse=(0.8, 0.2, 0.2),
                                          specular=0.6, shininess=40))
    T = np.identity(4)
    T[:3, 3] = (1.2, -0.4, -1.0)
    s.add(cube(1.0), Material(diffuse=(0.2, 0.6, 0.9), specular=0.3, shininess=10), transform=T)
    return s


def test_agrees_with_the_phong_rasterizer():
    s = _local_scene()
    W, H = 96, 72
    rt = render(s, W, H, shadows=False, max_depth=1)
    ra = raster_render(s, W, H, shading="phong")
    a, b = rt.to_uint8().astype(int), ra.to_uint8().astype(int)
    close = np.abs(a - b).max(-1) <= 2
    assert close.mean() >= 0.99, f"{close.mean():.4f} of pixels within 2/255"
    assert (rt.coverage == ra.coverage).mean() >= 0.99


@pytest.mark.parametrize("mode", ["diffuse", "ambient_and_diffuse", "specular", "emission"])
def test_vertex_colours_agree_with_the_rasterizer(mode):
    """Material.color_material: the ray tracer interpolates the corner colours at
    the hit as the rasterizer does per pixel."""
    s = _local_scene()
    s.objects = s.objects[:1]
    mesh = s.objects[0].mesh
    mesh.colors = 0.5 + 0.5 * mesh.normals[:, [2, 0, 1]]
    s.objects[0].material = (Material.unlit() if mode == "emission" else
                             Material(ambient=0.2, diffuse=0.7, specular=0.5, shininess=30,
                                      color_material=mode))
    W, H = 96, 72
    rt = render(s, W, H, shadows=False, max_depth=1)
    ra = raster_render(s, W, H, shading="phong")
    a, b = rt.to_uint8().astype(int), ra.to_uint8().astype(int)
    close = np.abs(a - b).max(-1) <= 2
    assert close.mean() >= 0.99, f"{close.mean():.4f} of pixels within 2/255"
    s.objects[0].material = Material(**{**s.objects[0].material.__dict__, "color_material": "none"})
    plain = render(s, W, H, shadows=False, max_depth=1).to_uint8().astype(int)
    assert np.abs(plain - a).max() > 10            # the colours made a difference


@pytest.mark.povray
def test_agrees_with_povray(record_property):
    s = spheres_on_checker()
    W, H = 160, 120
    ours = render(s, W, H).to_uint8().astype(int)
    pov = povray.render_povray(s, W, H).to_uint8().astype(int)
    d = np.abs(ours - pov).max(-1)
    within2 = (d <= 2).mean()
    record_property("povray_within_2", float(within2))
    record_property("povray_mean_abs", float(np.abs(ours - pov).mean()))
    print(f"POV-Ray: {within2:.4f} of pixels within 2/255, mean |diff| "
          f"{np.abs(ours - pov).mean():.3f}/255, max {d.max()}")
    assert within2 >= 0.95
    assert np.abs(ours - pov).mean() < 1.5


def test_pov_export_rejects_what_it_cannot_say():
    s = _local_scene()
    with pytest.raises(ValueError):
        povray.to_pov(s, 10, 10)
    text = povray.to_pov(spheres_on_checker(), 64, 48)
    assert "phong_size 50" in text and "ior 1.5" in text and "reflection" in text
    s = spheres_on_checker()
    s.objects[-1].material = Material(**{**s.objects[-1].material.__dict__,
                                         "color_material": "diffuse"})
    with pytest.raises(ValueError, match="color_material"):
        povray.to_pov(s, 64, 48)


@pytest.mark.parametrize("alpha", [0.25, 0.5, 0.8])
def test_a_thin_transparent_sheet_agrees_with_the_rasterizer(alpha):
    """A sheet of opacity ``alpha`` (MTL ``d``) in front of a lit sphere and the
    background: the ray tracer's straight-through transmission (weight 1 - alpha,
    the sheet's own shading alpha) and the rasterizer's SRC_ALPHA blending give
    the same colour within 2/255, over the sphere, over the background and where
    the sheet's highlight is."""
    from shadelab.scene.primitives import plane
    s = _local_scene()
    s.objects = s.objects[:1]
    T = np.identity(4)
    T[:3, :3] = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]            # the xz plane stood up, facing +z
    T[:3, 3] = (0.0, 0.0, 1.4)
    s.add(plane(1.6), Material(ambient=(0.05, 0.1, 0.2), diffuse=(0.2, 0.4, 0.8), specular=0.5,
                               shininess=30, alpha=alpha), transform=T)
    W, H = 96, 72
    rt = render(s, W, H, shadows=False, max_depth=2)
    ra = raster_render(s, W, H, shading="phong")
    a, b = rt.to_uint8().astype(int), ra.to_uint8().astype(int)
    d = np.abs(a - b).max(-1)
    s.objects = s.objects[:1]
    behind = render(s, W, H, shadows=False, max_depth=1).to_uint8().astype(int)
    sheet = np.abs(a - behind).max(-1) > 3                      # pixels the sheet changes
    assert sheet.mean() > 0.15, sheet.mean()
    assert (d[sheet] <= 2).mean() >= 0.99, f"{(d[sheet] <= 2).mean():.4f} within 2/255"
    assert (d <= 2).mean() >= 0.99
