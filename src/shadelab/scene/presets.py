"""The classic OpenGL material table, and a built-in scene that shows off the lighting.

The materials are the published table of Advanced Graphics Programming Using
OpenGL (McReynolds and Blythe) as used by Nate Robins' lighting tutors and
GLUT's ``teapots.c``: ``GL_AMBIENT``, ``GL_DIFFUSE`` and ``GL_SPECULAR`` as
RGB, and ``GL_SHININESS`` on OpenGL's 0..128 scale (the table's 0..1 values
times 128). Names are lower case with underscores: ``"polished_gold"``,
``"red_rubber"``.

>>> MATERIALS["gold"].shininess
51.2
"""

from __future__ import annotations

import numpy as np

from .camera import Camera
from .lightmodel import LightModel
from .lights import Attenuation, DirectionalLight, PointLight, SpotLight
from .material import Material
from .primitives import grid, teapot, uv_sphere
from .scene import Scene

__all__ = ["MATERIALS", "material", "default_scene"]

# name: ambient, diffuse, specular, shininess on the table's 0..1 scale
_TABLE = {
    "emerald": ((0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568),
                (0.633, 0.727811, 0.633), 0.6),
    "jade": ((0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63), (0.316228, 0.316228, 0.316228), 0.1),
    "obsidian": ((0.05375, 0.05, 0.06625), (0.18275, 0.17, 0.22525),
                 (0.332741, 0.328634, 0.346435), 0.3),
    "pearl": ((0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648, 0.296648, 0.296648), 0.088),
    "ruby": ((0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136),
             (0.727811, 0.626959, 0.626959), 0.6),
    "turquoise": ((0.1, 0.18725, 0.1745), (0.396, 0.74151, 0.69102),
                  (0.297254, 0.30829, 0.306678), 0.1),
    "brass": ((0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725),
              (0.992157, 0.941176, 0.807843), 0.21794872),
    "bronze": ((0.2125, 0.1275, 0.054), (0.714, 0.4284, 0.18144),
               (0.393548, 0.271906, 0.166721), 0.2),
    "polished_bronze": ((0.25, 0.148, 0.06475), (0.4, 0.2368, 0.1036),
                        (0.774597, 0.458561, 0.200621), 0.6),
    "chrome": ((0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597), 0.6),
    "copper": ((0.19125, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828),
               (0.256777, 0.137622, 0.086014), 0.1),
    "polished_copper": ((0.2295, 0.08825, 0.0275), (0.5508, 0.2118, 0.066),
                        (0.580594, 0.223257, 0.0695701), 0.4),
    "gold": ((0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648),
             (0.628281, 0.555802, 0.366065), 0.4),
    "polished_gold": ((0.24725, 0.2245, 0.0645), (0.34615, 0.3143, 0.0903),
                      (0.797357, 0.723991, 0.208006), 0.65),
    "pewter": ((0.105882, 0.058824, 0.113725), (0.427451, 0.470588, 0.541176),
               (0.333333, 0.333333, 0.521569), 0.076923),
    "silver": ((0.19225, 0.19225, 0.19225), (0.50754, 0.50754, 0.50754),
               (0.508273, 0.508273, 0.508273), 0.4),
    "polished_silver": ((0.23125, 0.23125, 0.23125), (0.2775, 0.2775, 0.2775),
                        (0.773911, 0.773911, 0.773911), 0.7),
    "black_plastic": ((0.0, 0.0, 0.0), (0.01, 0.01, 0.01), (0.50, 0.50, 0.50), 0.25),
    "cyan_plastic": ((0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392),
                     (0.50196078, 0.50196078, 0.50196078), 0.25),
    "green_plastic": ((0.0, 0.0, 0.0), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 0.25),
    "red_plastic": ((0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25),
    "white_plastic": ((0.0, 0.0, 0.0), (0.55, 0.55, 0.55), (0.70, 0.70, 0.70), 0.25),
    "yellow_plastic": ((0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.60, 0.60, 0.50), 0.25),
    "black_rubber": ((0.02, 0.02, 0.02), (0.01, 0.01, 0.01), (0.4, 0.4, 0.4), 0.078125),
    "cyan_rubber": ((0.0, 0.05, 0.05), (0.4, 0.5, 0.5), (0.04, 0.7, 0.7), 0.078125),
    "green_rubber": ((0.0, 0.05, 0.0), (0.4, 0.5, 0.4), (0.04, 0.7, 0.04), 0.078125),
    "red_rubber": ((0.05, 0.0, 0.0), (0.5, 0.4, 0.4), (0.7, 0.04, 0.04), 0.078125),
    "white_rubber": ((0.05, 0.05, 0.05), (0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 0.078125),
    "yellow_rubber": ((0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125),
}

MATERIALS: dict[str, Material] = {
    name: Material(ambient=a, diffuse=d, specular=s, shininess=round(n * 128, 6), name=name)
    for name, (a, d, s, n) in _TABLE.items()
}
"""The table as :class:`Material` objects (shininess 0..128). Use :func:`material`
for a copy you may change."""


def _key(name: str) -> str:
    return str(name).strip().lower().replace(" ", "_").replace("-", "_")


def material(name: str) -> Material:
    """A copy of a preset; ``"polished gold"``, ``"polished-gold"`` and
    ``"polished_gold"`` all name the same one. Raises ``KeyError`` with the
    closest names for an unknown one."""
    key = _key(name)
    if key not in MATERIALS:
        import difflib
        close = difflib.get_close_matches(key, MATERIALS, n=3)
        hint = f"; did you mean {', '.join(repr(c) for c in close)}?" if close else ""
        raise KeyError(f"unknown material preset {name!r}{hint}")
    return MATERIALS[key].replace()


def _translate(x, y, z, s=1.0):
    m = np.identity(4)
    m[:3, :3] *= s
    m[:3, 3] = (x, y, z)
    return m


def default_scene() -> Scene:
    """A polished-gold teapot and three spheres of rising shininess (n = 5, 30,
    120) on a floor, lit by a white directional key light, a warm point light
    with distance attenuation and a blue spotlight; Blinn specular, local viewer.

    Builds in a few milliseconds (about 9k triangles).
    """
    scene = Scene(
        camera=Camera(eye=(0.0, 1.8, 6.0), target=(0.0, -0.2, 0.0), fov=40.0, near=0.5, far=40.0),
        light_model=LightModel(ambient=(0.15, 0.15, 0.15), local_viewer=True),
        background=(0.05, 0.05, 0.08), name="default")
    scene.lights = [
        DirectionalLight(direction=(-0.4, -1.0, -0.6), color=(1.0, 1.0, 1.0), intensity=0.7),
        PointLight(position=(2.5, 1.2, 2.0), color=(1.0, 0.6, 0.3), intensity=1.0,
                   attenuation=Attenuation(1.0, 0.1, 0.05)),
        SpotLight(position=(-2.5, 3.5, 1.5), direction=(2.5, -4.2, -1.8), cutoff=24.0, exponent=8.0,
                  smooth=6.0, color=(0.5, 0.7, 1.0), intensity=0.9),
    ]
    floor = Material(ambient=(0.2, 0.2, 0.2), diffuse=(0.55, 0.55, 0.5), specular=(0.1, 0.1, 0.1),
                     shininess=10.0, name="floor")
    scene.add(grid(size=16.0, divisions=32), floor, transform=_translate(0, -1, 0), name="floor")
    # glutSolidTeapot(1) stands on y = -0.75: scaled 1.3 and raised to stand on the floor
    scene.add(teapot(), material("polished_gold"),
              transform=_translate(0, -1 + 0.75 * 1.3, -0.4, 1.3), name="teapot")
    for x, n in ((-1.5, 5.0), (0.0, 30.0), (1.5, 120.0)):
        m = Material.from_coefficients((0.2, 0.35, 0.9), k_a=0.3, k_d=0.7, k_s=0.6, n=n,
                                       name=f"blue_n{n:g}")
        scene.add(uv_sphere(0.45), m, transform=_translate(x, -0.55, 1.5), name=f"sphere_n{n:g}")
    return scene
