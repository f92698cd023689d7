"""Snell's law, total internal reflection and Fresnel, at the level of one ray."""

import math

import numpy as np
import pytest

from shadelab.raytrace.compile import rt_material
from shadelab.raytrace.kernels import scatter
from shadelab.raytrace.optics import critical_angle, fresnel_dielectric, reflect, refract, schlick
from shadelab.scene import Material


def _ray(theta):
    """Unit direction hitting the plane z = 0 (normal +z) at angle theta, in the xz plane."""
    return np.array([math.sin(theta), 0.0, -math.cos(theta)])


@pytest.mark.parametrize("n1, n2", [(1.0, 1.5), (1.5, 1.0), (1.0, 1.33), (2.4, 1.0)])
def test_snell_angles(n1, n2):
    for theta in np.linspace(0.0, 1.5, 31):
        d = _ray(theta)
        ok, tx, ty, tz = refract(*d, 0.0, 0.0, 1.0, n1 / n2)
        s2 = n1 / n2 * math.sin(theta)
        assert ok == (s2 <= 1.0)
        if ok:
            assert math.isclose(tx * tx + ty * ty + tz * tz, 1.0, rel_tol=1e-12)
            assert tz < 0 and ty == 0
            # n1 sin(theta1) = n2 sin(theta2); the ray stays in the plane of incidence
            assert n1 * math.sin(theta) == pytest.approx(n2 * math.sqrt(tx * tx + ty * ty), abs=1e-12)
            assert math.copysign(1, tx) == math.copysign(1, d[0]) or theta == 0


def test_total_internal_reflection_past_critical_angle():
    tc = critical_angle(1.5, 1.0)
    assert tc == pytest.approx(math.asin(1 / 1.5))
    assert refract(*_ray(tc - 1e-6), 0, 0, 1, 1.5)[0]
    assert not refract(*_ray(tc + 1e-6), 0, 0, 1, 1.5)[0]
    assert fresnel_dielectric(math.cos(tc + 1e-6), 1.5) == 1.0


def test_reflect_mirror_law():
    d = _ray(0.7)
    r = np.array(reflect(*d, 0.0, 0.0, 1.0))
    assert r == pytest.approx([d[0], d[1], -d[2]])


def test_fresnel_values():
    # normal incidence: ((n1 - n2) / (n1 + n2))^2 = 0.04 for glass, both ways
    assert fresnel_dielectric(1.0, 1 / 1.5) == pytest.approx(0.04)
    assert fresnel_dielectric(1.0, 1.5) == pytest.approx(0.04)
    # Brewster's angle: R_p = 0, so R = R_s / 2
    tb = math.atan(1.5)
    c1, c2 = math.cos(tb), math.cos(math.asin(math.sin(tb) / 1.5))
    rs = ((c1 - 1.5 * c2) / (c1 + 1.5 * c2)) ** 2
    assert fresnel_dielectric(c1, 1 / 1.5) == pytest.approx(rs / 2)
    assert fresnel_dielectric(0.0, 1 / 1.5) == pytest.approx(1.0)
    assert schlick(1.0, 0.3) == pytest.approx(0.3) and schlick(0.0, 0.3) == pytest.approx(1.0)


def _scatter(m, theta, front=True):
    _, rt = rt_material(m)
    d = _ray(theta)
    n = (0.0, 0.0, 1.0)
    return scatter(rt[None, :], 0, front, *d, *n)


def test_scatter_snell_and_tir_weights():
    glass = Material(diffuse=0, ambient=0, transmission=0.9, reflectance=0.1, ior=1.5)
    has_t, *k, tx, ty, _ = _scatter(glass, 0.5, front=True)
    assert has_t and k == pytest.approx([0.1] * 3 + [0.9] * 3)
    assert math.sin(0.5) == pytest.approx(1.5 * math.hypot(tx, ty))
    # leaving the glass past the critical angle: all of it is reflected
    has_t, *k, _, _, _ = _scatter(glass, critical_angle(1.5, 1.0) + 0.01, front=False)
    assert not has_t and k == pytest.approx([1.0] * 3 + [0.0] * 3)


def test_scatter_fresnel_splits_the_transmitted_share():
    m = Material(diffuse=0, ambient=0, transmission=1.0, ior=1.5, fresnel=True)
    for theta in (0.0, 0.6, 1.2, 1.5):
        has_t, kr, _, _, kt, _, _, *_ = _scatter(m, theta)
        F = fresnel_dielectric(math.cos(theta), 1 / 1.5)
        assert kr == pytest.approx(F) and kt == pytest.approx(1 - F) and has_t


@pytest.mark.parametrize("illum, refl, trans, fresnel, bend", [
    (0, 0, 0, 0, 0), (1, 0, 0, 0, 0), (2, 0, 0, 0, 0), (3, 0.4, 0, 0, 0), (4, 0.4, 0.7, 0, 0),
    (5, 0.4, 0, 1, 0), (6, 0.4, 0.7, 0, 1), (7, 0.4, 0.7, 2, 1), (8, 0, 0, 0, 0), (9, 0, 0.7, 0, 0)])
def test_mtl_illum_table(illum, refl, trans, fresnel, bend):
    from shadelab.lighting.packing import M_SPE
    from shadelab.raytrace.compile import R_BEND, R_CONST, R_FRESNEL, R_REFL, R_TRANS
    m = Material(specular=0.4, shininess=10, transmission=0.7, ior=1.5, illum=illum)
    light, rt = rt_material(m)
    assert rt[R_REFL] == pytest.approx(refl) and rt[R_TRANS] == pytest.approx(trans)
    assert rt[R_FRESNEL] == fresnel and rt[R_BEND] == bend
    assert rt[R_CONST] == (illum == 0)
    assert light[M_SPE] == (0.0 if illum == 1 else 0.4)
    with pytest.raises(ValueError, match="illum 11"):
        rt_material(Material(illum=11))
