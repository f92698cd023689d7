"""The Cornell box, built from the published Cornell box data.

The numbers are Cornell University's "Cornell Box Data" (geometry in
millimetres, y up, the camera looking along +z so that x = 0 is the camera's
right-hand, green wall); they ship with shadelab as
``shadelab/scene/data/cornell_box.json`` with their source in
``cornell_box.SOURCE.txt``. The published reflectances are measured spectra
that are not part of that file, so the materials use the RGB stand-ins it
lists, the values renderers commonly use for this scene (approximations, not
measurements):

==========  ======================  ==========================
material    diffuse RGB             emission RGB
==========  ======================  ==========================
white       (0.725, 0.71, 0.68)
red         (0.63, 0.065, 0.05)
green       (0.14, 0.45, 0.091)
light       (0.78, 0.78, 0.78)      (17, 12, 4)
==========  ======================  ==========================

(The light's diffuse reflectance is the published one's usual stand-in; it
only matters for light falling back onto the lamp.) The lamp's four published
spectral samples give a similar, more saturated orange through the colour
module (:func:`lamp_rgb_from_samples`).

Every surface faces into the room (blocks: out of the block), so the mesh
winding is counter-clockwise seen from the lit side. Two changes to the raw
data, both the usual ones:

* the ceiling gets a hole where the light is (the published ceiling quad runs
  through the light), so that no two surfaces overlap: the ceiling becomes
  the eight rectangles around the lamp;
* the published red wall is not quite planar (one corner is 3.2 mm off the
  plane of the other three), so it is kept as the two triangles of its quad
  rather than flattened.

>>> scene = cornell_box()
>>> [o.name for o in scene.objects][:3]
['floor', 'ceiling', 'light']
"""

from __future__ import annotations

import json
import math
from functools import lru_cache
from importlib import resources

import numpy as np

from .camera import Camera
from .lights import PointLight
from .material import Material
from .mesh import Mesh
from .scene import Scene

__all__ = ["CORNELL_SURFACES", "LIGHT_REFLECTANCE", "cornell_box", "cornell_box_data"]

CORNELL_SURFACES = ("floor", "ceiling", "light", "back_wall", "right_wall_green", "left_wall_red")
LIGHT_REFLECTANCE = (0.78, 0.78, 0.78)


@lru_cache(maxsize=1)
def _raw() -> str:
    return resources.files("shadelab.scene").joinpath("data/cornell_box.json").read_text()


def cornell_box_data() -> dict:
    """The published numbers as a dict (a fresh copy each call); keys as in the JSON:
    ``camera``, ``surfaces``, ``blocks``, ``materials_rgb_approx``,
    ``light_emission_spectrum_samples``."""
    return json.loads(_raw())


def lamp_rgb_from_samples(data: dict | None = None) -> np.ndarray:
    """Linear sRGB of the lamp's four published spectral samples (400-700 nm),
    interpolated linearly every 5 nm and integrated with the CIE 1931 2-degree
    observer (``shadelab.color``), scaled to 1 in red. Four samples cannot pin
    the spectrum down; the result, about (1, 0.52, 0.13), is the same orange as
    the stand-in (17, 12, 4) / 17 = (1, 0.71, 0.24), more saturated. The scene
    keeps the stand-in."""
    from ..color.rgb import sd_to_RGB
    from ..color.spectrum import SpectralDistribution, wavelength_grid
    d = cornell_box_data() if data is None else data
    samples = d["light_emission_spectrum_samples"]
    wl = np.array(sorted(float(k) for k in samples))
    values = np.array([samples[k] for k in sorted(samples, key=float)], dtype=np.float64)
    sd = SpectralDistribution(wl, values).resample(wavelength_grid(wl[0], wl[-1], 5.0),
                                                   method="linear")
    rgb = np.asarray(sd_to_RGB(sd), dtype=np.float64)
    return rgb / rgb[0]


def _unit(v):
    v = np.asarray(v, dtype=np.float64)
    return v / np.linalg.norm(v)


def _newell(poly):
    p = np.asarray(poly, dtype=np.float64)
    q = np.roll(p, -1, axis=0)
    return np.array([np.sum((p[:, 1] - q[:, 1]) * (p[:, 2] + q[:, 2])),
                     np.sum((p[:, 2] - q[:, 2]) * (p[:, 0] + q[:, 0])),
                     np.sum((p[:, 0] - q[:, 0]) * (p[:, 1] + q[:, 1]))])


def _facing(poly, toward):
    """``poly`` wound so that its normal points towards the point ``toward``."""
    p = np.asarray(poly, dtype=np.float64)
    n = _newell(p)
    if np.dot(n, np.asarray(toward) - p.mean(axis=0)) < 0:
        p = p[::-1].copy()
    return p


def _away(poly, frm):
    p = np.asarray(poly, dtype=np.float64)
    n = _newell(p)
    if np.dot(n, p.mean(axis=0) - np.asarray(frm)) < 0:
        p = p[::-1].copy()
    return p


def _quads_mesh(quads, name):
    """Quads (k, 4, 3) as one mesh; each quad becomes the fan (a, b, c), (a, c, d)."""
    quads = np.asarray(quads, dtype=np.float64).reshape(-1, 4, 3)
    v = quads.reshape(-1, 3)
    base = 4 * np.arange(len(quads))[:, None]
    faces = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]], axis=1).reshape(-1, 3)
    return Mesh(v, faces, name=name)


def _ceiling_with_hole(ceiling, light):
    """The ceiling rectangle minus the light's rectangle, as eight quads wound as
    the ceiling is."""
    c = np.asarray(ceiling, dtype=np.float64)
    lt = np.asarray(light, dtype=np.float64)
    y = c[0, 1]
    xs = sorted({float(c[:, 0].min()), float(lt[:, 0].min()), float(lt[:, 0].max()), float(c[:, 0].max())})
    zs = sorted({float(c[:, 2].min()), float(lt[:, 2].min()), float(lt[:, 2].max()), float(c[:, 2].max())})
    down = _unit(_newell(c))
    quads = []
    for i in range(3):
        for j in range(3):
            if i == 1 and j == 1:
                continue
            q = np.array([[xs[i], y, zs[j]], [xs[i + 1], y, zs[j]],
                          [xs[i + 1], y, zs[j + 1]], [xs[i], y, zs[j + 1]]])
            if np.dot(_newell(q), down) < 0:
                q = q[::-1].copy()
            quads.append(q)
    return np.array(quads)


def _block_quads(top, height):
    """The top face and four side walls of a block, all facing out of the block."""
    top = np.asarray(top, dtype=np.float64)
    centre = top.mean(axis=0) - np.array([0.0, height / 2.0, 0.0])
    quads = [_away(top, centre)]
    for k in range(4):
        a, b = top[k], top[(k + 1) % 4]
        a0, b0 = a.copy(), b.copy()
        a0[1] = b0[1] = top[:, 1].min() - height
        quads.append(_away(np.array([a, b, b0, a0]), centre))
    return np.array(quads)


def cornell_box(*, closed: bool = False, local_light: bool = False, data: dict | None = None) -> Scene:
    """The Cornell box as a :class:`~shadelab.scene.Scene` (millimetres).

    Parameters
    ----------
    closed : bool
        Add a white front wall over the opening at z = 0 (facing in), making a
        closed enclosure: what the energy-balance tests need. The published box
        is open at the front, where the camera is.
    local_light : bool
        Also add a point light just under the lamp, for the local illumination
        models (the rasterizer and the ray tracer light with point sources; the
        radiosity solver lights with the emissive lamp and would count this one
        as well). Its colour is the lamp's, scaled to 1 in red.
    data : dict, optional
        Numbers in the form of :func:`cornell_box_data` (default: the shipped data).

    Objects are named after the published surfaces (``floor``, ``ceiling``,
    ``light``, ``back_wall``, ``right_wall_green``, ``left_wall_red``,
    ``short_block``, ``tall_block``, and ``front_wall`` when closed).
    """
    d = cornell_box_data() if data is None else data
    rgb = d["materials_rgb_approx"]
    emission = tuple(float(x) for x in rgb["light_emission"])
    materials = {
        "white": Material(ambient=rgb["white"], diffuse=rgb["white"], name="white"),
        "red": Material(ambient=rgb["red"], diffuse=rgb["red"], name="red"),
        "green": Material(ambient=rgb["green"], diffuse=rgb["green"], name="green"),
        "light": Material(ambient=(0, 0, 0), diffuse=LIGHT_REFLECTANCE, emission=emission, name="light"),
    }
    s = d["surfaces"]
    all_pts = np.array([p for v in s.values() for p in v["quad"]], dtype=np.float64)
    room_centre = 0.5 * (all_pts.min(axis=0) + all_pts.max(axis=0))
    scene = Scene(name="cornell_box")
    for name in CORNELL_SURFACES:
        surf = s[name]
        quad = np.asarray(surf["quad"], dtype=np.float64)
        if name == "ceiling":
            quads = _ceiling_with_hole(quad, s["light"]["quad"])
        else:
            quads = _facing(quad, room_centre)[None]
        mesh = _quads_mesh(quads, name)
        scene.add(mesh, materials[surf["material"]], name=name, crease_angle=0.0)
    for name, blk in d["blocks"].items():
        mesh = _quads_mesh(_block_quads(blk["top"], float(blk["height"])), name)
        scene.add(mesh, materials[blk["material"]], name=name, crease_angle=0.0)
    if closed:
        fl = np.asarray(s["floor"]["quad"], dtype=np.float64)
        ce = np.asarray(s["ceiling"]["quad"], dtype=np.float64)
        z0 = fl[:, 2].min()
        lo = [p for p in fl if p[2] == z0]
        hi = [p for p in ce if p[2] == z0]
        lo.sort(key=lambda p: p[0])
        hi.sort(key=lambda p: p[0])
        front = np.array([lo[0], lo[1], hi[1], hi[0]])
        scene.add(_quads_mesh(_facing(front, room_centre)[None], "front_wall"), materials["white"],
                  name="front_wall", crease_angle=0.0)
    cam = d["camera"]
    eye = np.asarray(cam["position"], dtype=np.float64)
    fov = 2.0 * math.degrees(math.atan(0.5 * cam["film_height_m"] / cam["focal_length_m"]))
    aspect = cam["film_width_m"] / cam["film_height_m"]
    scene.camera = Camera(eye=tuple(eye), target=tuple(eye + np.asarray(cam["direction"], dtype=np.float64)),
                          up=tuple(cam["up"]), fov=fov, aspect=aspect, near=10.0, far=3000.0)
    if local_light:
        lq = np.asarray(s["light"]["quad"], dtype=np.float64)
        pos = lq.mean(axis=0) - np.array([0.0, 1.0, 0.0])
        colour = np.asarray(emission) / max(emission)
        scene.lights.append(PointLight(position=tuple(pos), color=tuple(colour), intensity=1.0))
    return scene
