"""shadelab.render with transparent materials (alpha < 1): opaque objects first, then the
transparent triangles back to front, blended SRC_ALPHA, ONE_MINUS_SRC_ALPHA."""

import numpy as np
import pytest

from shadelab.raster.scene import render
from shadelab.scene import Camera, DirectionalLight, Material, Scene
from shadelab.scene.primitives import uv_sphere


def _scene(alpha, with_back=True, with_front=True):
    sc = Scene(camera=Camera(eye=(0, 0, 5), fov=40, near=0.5, far=20),
               lights=[DirectionalLight((-0.4, -0.5, -1), color=(1, 0.9, 0.8))])
    back = np.identity(4)
    back[:3, 3] = (0.5, 0.2, -1.5)
    front = np.identity(4)
    front[:3, 3] = (-0.4, 0.0, 0.8)
    if with_back:
        sc.add(uv_sphere(1.0, 32, 16), Material(diffuse=(0.2, 0.4, 0.9)), transform=back)
    if with_front:
        sc.add(uv_sphere(0.8, 32, 16), Material(diffuse=(0.9, 0.3, 0.1), alpha=alpha),
               transform=front)
    return sc


@pytest.mark.parametrize("shading", ["gouraud", "phong"])
def test_blend_is_the_closed_form_over_the_opaque_picture(shading):
    a = 0.4
    kw = dict(width=96, height=72, shading=shading, cull="back")   # one layer of the front
    mixed = render(_scene(a), **kw)
    under = render(_scene(a, with_front=False), **kw)
    over = render(_scene(1.0, with_back=False), **kw)
    q = lambda c: np.rint(np.clip(c, 0, 1) * 255)                   # the 8-bit operands
    m = over.coverage
    want = np.rint(q(over.color) * a_8(a) / 255 + q(under.color) * (255 - a_8(a)) / 255)
    got = q(mixed.color)
    assert np.abs(got[m] - want[m]).max() <= 2
    assert (got[~m] == q(under.color)[~m]).all()
    assert (mixed.coverage == (under.coverage | over.coverage)).all()


def a_8(a):
    return float(np.rint(np.float32(a) * 255))


def test_back_to_front_order_decides():
    """Two transparent spheres: the nearer one's colour dominates where they overlap,
    whichever order the objects were added in."""
    kw = dict(width=64, height=48, shading="flat", cull="back")
    sc = _scene(0.6)
    sc.objects[0].material = Material(diffuse=(0.2, 0.4, 0.9), alpha=0.6)
    a = render(sc, **kw).color
    sc.objects.reverse()
    b = render(sc, **kw).color
    np.testing.assert_allclose(a, b, atol=0.5 / 255)
