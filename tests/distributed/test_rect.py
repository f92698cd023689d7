"""raytrace.render_rect: any pixel rectangle of a render is those pixels of the
whole render, byte for byte (the tiles of shadelab.distributed rest on it)."""

from __future__ import annotations

import numpy as np
import pytest

from shadelab import raytrace
from shadelab.scene import Camera, Material, PointLight, Scene
from shadelab.scene.shapes import Sphere


def scene():
    s = Scene(Camera(eye=(0.3, 0.4, 4)), [PointLight((2, 2, 4))])
    s.add(Sphere(), Material(diffuse=(0.9, 0.2, 0.1), specular=(0.6, 0.6, 0.6), shininess=30,
                             reflectance=(0.3, 0.3, 0.3)))
    return s


@pytest.mark.parametrize("rect", [(0, 0, 37, 29), (5, 3, 30, 29), (36, 28, 37, 29),
                                  (16, 0, 32, 16), (1, 17, 36, 18)])
def test_a_rectangle_is_the_whole_renders_pixels(rect):
    s = scene()
    cs = raytrace.compile_scene(s)
    whole = raytrace.render(s, 37, 29, compiled=cs, samples=2, seed=7)
    x0, y0, x1, y1 = rect
    part = raytrace.render_rect(s, 37, 29, rect, compiled=cs, samples=2, seed=7)
    assert part.color.shape == (y1 - y0, x1 - x0, 3)
    assert part.color.tobytes() == whole.color[y0:y1, x0:x1].tobytes()
    assert part.depth.tobytes() == whole.depth[y0:y1, x0:x1].tobytes()
    assert np.array_equal(part.coverage, whole.coverage[y0:y1, x0:x1])
    # the jittered samples are seeded per pixel: another seed changes the pixels
    other = raytrace.render_rect(s, 37, 29, rect, compiled=cs, samples=2, seed=8)
    assert other.color.tobytes() != part.color.tobytes() or part.coverage.sum() == 0


@pytest.mark.parametrize("rect", [(0, 0, 38, 29), (5, 5, 5, 9), (-1, 0, 4, 4), (3, 4, 2, 8)])
def test_a_rectangle_outside_the_image_is_an_error(rect):
    with pytest.raises(ValueError, match="rect"):
        raytrace.render_rect(scene(), 37, 29, rect)
