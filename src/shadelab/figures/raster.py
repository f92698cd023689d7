"""The rasterizer's figures: shadow maps against the ray tracer's shadow feelers,
aliased against supersampled edges."""

from __future__ import annotations

import numpy as np

from ..raster.scene import render as raster
from ..raytrace import render as trace
from ..scene import Camera, LightModel, Material, Scene, SpotLight
from ..scene.primitives import cube, plane, uv_sphere
from ..scene.shapes import RectLight
from .figure import Figure, row

__all__ = ["FIGURES"]


def _scene(light, aspect):
    s = Scene(Camera(eye=(0.0, 3.0, 5.5), target=(0, -0.3, 0), fov=45, aspect=aspect), [light],
              light_model=LightModel(ambient=0.15, specular="phong", local_viewer=True),
              background=(0.05, 0.05, 0.08))
    floor = np.identity(4)
    floor[1, 3] = -1.0
    s.add(plane(8.0, 8), Material(diffuse=0.8, specular=0.1, shininess=10), transform=floor)
    s.add(uv_sphere(0.7, 48, 24), Material(diffuse=(0.9, 0.5, 0.2), specular=0.4, shininess=40))
    box = np.identity(4)
    box[:3, 3] = (1.4, -0.6, -0.6)
    s.add(cube(0.8), Material(diffuse=(0.3, 0.5, 0.9), specular=0.2, shininess=10), transform=box)
    return s


def shadows(options=None, width=260, height=195):
    """A spot's hard shadow from the shadow maps and from the ray tracer's feelers,
    then an area light: the maps' penumbra-wide filter against 64 shadow rays."""
    quick = bool(options is not None and options.quick)
    a = width / height
    spot = _scene(SpotLight((1.5, 5.0, 1.5), direction=(-0.3, -1, -0.3), cutoff=40, exponent=2),
                  a)
    area = _scene(RectLight((1.5, 4.0, 1.5), (1.2, 0, 0), (0, 0, 1.2), samples=16 if quick else 64,
                            visible=False), a)
    return row([raster(spot, width, height, shadows=True),
                trace(spot, width, height, max_depth=1),
                raster(area, width, height, shadows=True),
                trace(area, width, height, max_depth=1)],
               ["raster: shadow map", "ray traced", "raster: area light", "ray traced"])


def antialiasing(options=None, width=160, height=120):
    """One sample against 4 x 4 supersamples per pixel (enlarged 2x)."""
    s = _scene(SpotLight((1.5, 5.0, 1.5), direction=(-0.3, -1, -0.3), cutoff=40, exponent=2),
               width / height)
    one, sixteen = (raster(s, width, height, shadows=True, samples=n).to_pil()
                    .resize((2 * width, 2 * height), 0) for n in (1, 16))
    return row([one, sixteen], ["1 sample / pixel", "16 samples / pixel"])


FIGURES = [
    Figure("raster_shadows", "Rasterized and ray-traced shadows",
           "Shadow maps in the rasterizer (a depth pass from the light, slope-scaled bias) "
           "against the ray tracer's shadow feelers, for a spotlight and for a rectangle area "
           "light, whose soft shadow the rasterizer approximates by a filter as wide as the "
           "penumbra (percentage-closer soft shadows).",
           shadows),
    Figure("raster_antialiasing", "Aliased and anti-aliased edges",
           "The rasterizer with one sample per pixel against 4x4 supersamples averaged in "
           "linear colour (the ray tracer's cell centres), shown enlarged 2x.",
           antialiasing),
]
