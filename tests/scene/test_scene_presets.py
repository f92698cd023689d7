"""The OpenGL material table and the default scene."""

import numpy as np
import pytest

from shadelab.scene import DirectionalLight, PointLight, SpotLight
from shadelab.scene.presets import MATERIALS, default_scene, material

NAMES = ["brass", "bronze", "polished_bronze", "chrome", "copper", "polished_copper", "gold",
         "polished_gold", "pewter", "silver", "polished_silver", "emerald", "jade", "obsidian",
         "pearl", "ruby", "turquoise"] + [f"{c}_{k}" for k in ("plastic", "rubber")
                                          for c in ("black", "cyan", "green", "red", "white", "yellow")]


def test_the_table_is_complete():
    assert sorted(MATERIALS) == sorted(NAMES)
    for name, m in MATERIALS.items():
        assert m.name == name and 0 < m.shininess <= 128
        assert all(0 <= x <= 1 for x in m.ambient + m.diffuse + m.specular)


@pytest.mark.parametrize("name, ambient, diffuse, specular, shininess", [
    # published GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_SHININESS (0..128)
    ("brass", (0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725),
     (0.992157, 0.941176, 0.807843), 27.8974),
    ("polished_bronze", (0.25, 0.148, 0.06475), (0.4, 0.2368, 0.1036), (0.774597, 0.458561, 0.200621), 76.8),
    ("gold", (0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 51.2),
    ("polished_gold", (0.24725, 0.2245, 0.0645), (0.34615, 0.3143, 0.0903),
     (0.797357, 0.723991, 0.208006), 83.2),
    ("pewter", (0.105882, 0.058824, 0.113725), (0.427451, 0.470588, 0.541176),
     (0.333333, 0.333333, 0.521569), 9.84615),
    ("polished_silver", (0.23125, 0.23125, 0.23125), (0.2775, 0.2775, 0.2775), (0.773911,) * 3, 89.6),
    ("emerald", (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 76.8),
    ("pearl", (0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648,) * 3, 11.264),
    ("cyan_plastic", (0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078,) * 3, 32.0),
    ("yellow_rubber", (0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 10.0),
])
def test_published_values(name, ambient, diffuse, specular, shininess):
    m = MATERIALS[name]
    assert m.ambient == ambient and m.diffuse == diffuse and m.specular == specular
    assert m.shininess == pytest.approx(shininess, abs=1e-4)


def test_material_names_are_forgiving_and_copies():
    a = material("Polished Gold")
    assert a == MATERIALS["polished_gold"] and a is not MATERIALS["polished_gold"]
    assert material("polished-gold") == a
    with pytest.raises(KeyError, match=r"unknown material preset 'bras'; did you mean 'brass'"):
        material("bras")


def test_default_scene_shows_the_lighting():
    # its build time is measured by python -m benchmarks.scene
    s = default_scene()
    kinds = {type(x) for x in s.lights}
    assert kinds == {DirectionalLight, PointLight, SpotLight}
    point = next(x for x in s.lights if isinstance(x, PointLight))
    assert point.attenuation.c2 > 0 or point.attenuation.c3 > 0
    assert len(set(point.diffuse)) > 1                 # a coloured light
    shininess = sorted(o.material.shininess for o in s.objects if "sphere" in o.name)
    assert len(shininess) == 3 and len(set(shininess)) == 3
    # every object's centre is inside the view
    P = s.camera.projection_matrix(4 / 3) @ s.camera.view_matrix()
    for o in s.objects:
        if o.name == "floor":
            continue
        c = P @ np.append(o.world_mesh().vertices.mean(0), 1.0)
        assert np.all(np.abs(c[:3] / c[3]) < 0.9), o.name
