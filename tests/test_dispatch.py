"""``shadelab.render``: one dispatcher, each method's own options, nothing dropped."""

import numpy as np
import pytest

import shadelab
from shadelab.scene import Camera, LightModel, Material, PointLight, Scene
from shadelab.scene.primitives import uv_sphere


def _scene(specular="blinn"):
    sc = Scene(camera=Camera(eye=(0, 0, 4), fov=40), lights=[PointLight((2, 2, 3))],
               light_model=LightModel(ambient=0.1, specular=specular))
    sc.add(uv_sphere(1.0, 24, 12),
           Material(diffuse=(0.6, 0.3, 0.2), specular=(0.8, 0.8, 0.8), shininess=12))
    return sc


@pytest.mark.parametrize("method, bad", [("raster", "max_depth"), ("raytrace", "flat_mode"),
                                         ("raytrace", "shading"), ("radiosity", "max_depth")])
def test_options_of_another_method_are_refused_by_name(method, bad):
    with pytest.raises(TypeError, match=bad):
        shadelab.render(_scene(), 16, 12, method=method, **{bad: 1})


def test_unknown_method_lists_the_methods():
    with pytest.raises(ValueError, match="raytrace"):
        shadelab.render(_scene(), 16, 12, method="scanline")


@pytest.mark.parametrize("method", ["raster", "raytrace"])
def test_specular_applies_to_the_render_and_leaves_the_scene_alone(method):
    sc = _scene("blinn")
    phong = shadelab.render(sc, 48, 36, method=method, specular="phong").color
    assert sc.light_model.specular == "blinn"
    blinn = shadelab.render(sc, 48, 36, method=method).color
    same = shadelab.render(_scene("phong"), 48, 36, method=method).color
    np.testing.assert_array_equal(phong, same)
    assert np.abs(phong - blinn).max() > 0.05      # the highlights differ


def test_radiosity_method_draws_a_solution():
    from shadelab.scene.cornell import cornell_box
    sc = cornell_box()
    img = shadelab.render(sc, 32, 32, "flat", method="radiosity", patches=60)
    assert img.color.shape == (32, 32, 3)
    assert img.coverage.mean() > 0.9
    assert img.color.max() > 0.2


def test_the_raster_pipeline_imports_no_other_renderer():
    """No import cycle raster -> raytrace -> raster: each renderer is imported when asked for."""
    import subprocess
    import sys
    code = ("import sys, shadelab, shadelab.raster.scene, shadelab.gl; "
            "print(sorted(m for m in sys.modules if m.startswith(('shadelab.raytrace', "
            "'shadelab.radiosity'))))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
