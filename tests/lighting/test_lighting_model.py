"""The illumination model: Numba kernel against the NumPy reference, and each
term against values computed by hand from the lecture's formulas."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab.lighting.kernels import shade_fast
from shadelab.lighting import (atmosphere_factor, atmosphere_factor_reference, pack_atmosphere,
                               pack_lights, pack_materials, pack_model, shade, shade_reference)
from shadelab.lighting import packing as pk
from shadelab.scene import (Attenuation, DepthCue, DirectionalLight, Fog, LightModel, Material,
                            PointLight, SpotLight)


def _unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _random_setup(rng, n=400):
    lights = [DirectionalLight(rng.normal(size=3), color=rng.random(3), ambient=rng.random(3) * .2),
              PointLight(rng.normal(size=3) * 3, color=rng.random(3),
                         attenuation=Attenuation(1, rng.random(), rng.random(), cap=True)),
              SpotLight(rng.normal(size=3) * 3, rng.normal(size=3), cutoff=40, exponent=7, smooth=6,
                        color=rng.random(3), attenuation=Attenuation(0.5, 0.2, 0.1))]
    mats = [Material(rng.random(3), rng.random(3), rng.random(3), rng.random(3) * .1,
                     shininess=float(rng.integers(0, 120))) for _ in range(3)]
    P = rng.normal(size=(n, 3))
    N = _unit(rng.normal(size=(n, 3)))
    ids = rng.integers(0, 3, n)
    return pack_lights(lights), pack_materials(mats), P, N, ids


@pytest.mark.parametrize("spec", ["phong", "blinn"])
@pytest.mark.parametrize("local", [False, True])
@pytest.mark.parametrize("separate", [False, True])
@pytest.mark.parametrize("overflow", ["clamp", "normalize", "none"])
def test_kernel_matches_reference(rng, spec, local, separate, overflow):
    L, M, P, N, ids = _random_setup(rng)
    model = pack_model(LightModel(ambient=(.3, .2, .1), local_viewer=local, separate_specular=separate,
                                  specular=spec, overflow=overflow), eye=(0.5, 1, 4), view_dir=(0, 0, 1))
    colors = rng.random((len(P), 3))
    vis = rng.random((len(P), len(L), 3))
    for cm in range(6):
        a = shade(P, N, ids, L, M, model, colors, cm, vis)
        b = shade_reference(P, N, ids, L, M, model, colors, cm, vis)
        np.testing.assert_allclose(a[0], b[0], atol=2e-5, rtol=2e-5)
        np.testing.assert_allclose(a[1], b[1], atol=2e-5, rtol=2e-5)
        # the vectorised float32 kernel the rasterizer uses (no shadowing)
        a = shade_fast(P, N, ids, L, M, model, colors, cm)
        b = shade_reference(P, N, ids, L, M, model, colors, cm)
        np.testing.assert_allclose(a[0], b[0], atol=3e-5, rtol=3e-5)
        np.testing.assert_allclose(a[1], b[1], atol=3e-5, rtol=3e-5)
        # and with a shadow map's visibility, one value per light for all channels
        v1 = vis[:, :, 0]
        a = shade_fast(P, N, ids, L, M, model, colors, cm, vis=v1)
        b = shade_reference(P, N, ids, L, M, model, colors, cm, np.repeat(v1[..., None], 3, -1))
        np.testing.assert_allclose(a[0], b[0], atol=3e-5, rtol=3e-5)
        np.testing.assert_allclose(a[1], b[1], atol=3e-5, rtol=3e-5)


def test_vectorised_kernel_with_one_material_and_odd_sizes(rng):
    L, M, _, _, _ = _random_setup(rng)
    model = pack_model(LightModel(specular="blinn"))
    for n in (1, 255, 256, 257, 1000):
        P = rng.normal(size=(n, 3))
        N = _unit(rng.normal(size=(n, 3)))
        a = shade_fast(P, N, 1, L, M, model)
        b = shade_reference(P, N, np.ones(n, int), L, M, model)
        np.testing.assert_allclose(a[0], b[0], atol=3e-5)


@settings(max_examples=60, deadline=None)
@given(st.floats(0, 128), st.floats(-1, 1), st.floats(0, 90))
def test_kernel_matches_reference_hypothesis(n_s, cz, cutoff):
    light = SpotLight((0, 0, 2), (0, 0, -1), cutoff=cutoff, exponent=n_s / 4)
    L = pack_lights([light, DirectionalLight((0, -1, -1))])
    M = pack_materials([Material(specular=(1, 1, 1), shininess=n_s)])
    N = _unit(np.array([[0.3, math.sqrt(max(0, 1 - cz * cz)) * 0.5, cz + 1e-3]]))
    P = np.array([[0.1, -0.2, 0.0]])
    for spec in ("phong", "blinn"):
        model = pack_model(LightModel(specular=spec))
        a = shade(P, N, 0, L, M, model)
        b = shade_reference(P, N, [0], L, M, model)
        np.testing.assert_allclose(a[0], b[0], atol=2e-5)


def _one(light, material, model=None, P=(0, 0, 0), N=(0, 0, 1), **kw):
    L = pack_lights([light] if light is not None else [])
    M = pack_materials([material])
    model = pack_model(model or LightModel(ambient=0), **kw)
    ref = shade_reference(np.array([P], float), np.array([N], float), [0], L, M, model)
    fast = shade(np.array([P], float), np.array([N], float), 0, L, M, model)
    np.testing.assert_allclose(fast[0], ref[0], atol=1e-6)
    return ref[0][0] + ref[1][0]


def test_ambient_only():
    m = Material(ambient=(0.5, 0.25, 1.0), diffuse=(1, 1, 1))
    # I = I_a k_a O_d, independent of the normal
    for N in ((0, 0, 1), (1, 0, 0), (0, -1, 0)):
        c = _one(None, m, LightModel(ambient=(0.4, 0.4, 0.4)), N=N)
        np.testing.assert_allclose(c, [0.2, 0.1, 0.4])


@pytest.mark.parametrize("theta", [0, 15, 30, 45, 60, 89, 95, 135])
def test_diffuse_cosine_law(theta):
    t = math.radians(theta)
    light = DirectionalLight((-math.sin(t), 0, -math.cos(t)), color=(1, 1, 1), intensity=0.9)
    m = Material(ambient=0, diffuse=(0.6, 0.5, 0.4))
    c = _one(light, m)
    expect = 0.9 * np.array([0.6, 0.5, 0.4]) * max(math.cos(t), 0)     # I_p k_d O_d (N.L)
    np.testing.assert_allclose(c, expect, atol=1e-12)


@pytest.mark.parametrize("spec", ["phong", "blinn"])
@pytest.mark.parametrize("n", [1, 10, 100])
def test_highlight_peak_at_alpha_zero(spec, n):
    """The viewer along the mirror direction sees I_p k_s O_s exactly (alpha = 0);
    off the mirror direction it falls as cos(alpha)^n."""
    light = DirectionalLight((0, 0, -1), ambient=0, diffuse=0, specular=(1, 1, 1))
    m = Material(ambient=0, diffuse=0, specular=(0.7, 0.7, 0.7), shininess=n)
    c = _one(light, m, LightModel(ambient=0, specular=spec))
    np.testing.assert_allclose(c, 0.7)
    a = math.radians(20)
    # Phong: V rotated by alpha from R = N; Blinn: N.H = cos(alpha/2) for the same V
    m_view = dict(view_dir=(math.sin(a), 0, math.cos(a)))
    c = _one(light, m, LightModel(ambient=0, specular=spec), **m_view)
    angle = a if spec == "phong" else a / 2
    np.testing.assert_allclose(c, 0.7 * math.cos(angle) ** n, rtol=1e-9)


def test_no_specular_behind_surface():
    light = DirectionalLight((0, 0, 1), specular=(1, 1, 1))     # light from behind
    m = Material(ambient=0, diffuse=0, specular=(1, 1, 1), shininess=0)
    np.testing.assert_allclose(_one(light, m), 0)


@pytest.mark.parametrize("d", [0.5, 1, 2, 5])
@pytest.mark.parametrize("cap", [False, True])
def test_attenuation(d, cap):
    att = Attenuation(0.5, 0.25, 0.125, cap=cap)
    light = PointLight((0, 0, d), color=(1, 1, 1), ambient=(0.2, 0.2, 0.2), attenuation=att)
    m = Material(ambient=1, diffuse=(0.5, 0.5, 0.5))
    f = 1 / (0.5 + 0.25 * d + 0.125 * d * d)
    if cap:
        f = min(f, 1)
    np.testing.assert_allclose(_one(light, m, LightModel(ambient=0, overflow="none")),
                               f * (0.2 + 0.5), rtol=1e-12)


def test_inverse_square_is_one_setting():
    from shadelab.scene import INVERSE_SQUARE
    for d in (1, 2, 4):
        light = PointLight((0, 0, d), attenuation=INVERSE_SQUARE)
        c = _one(light, Material(ambient=0, diffuse=1), LightModel(ambient=0, overflow="none"))
        np.testing.assert_allclose(c, 1 / d ** 2)


@pytest.mark.parametrize("phi", [0, 10, 29.9, 30.1, 60])
def test_spot_cutoff_and_exponent(phi):
    """Spot at distance 1 above the point, axis tilted by phi away from it:
    cos(phi)^e inside the 30 degree cone, nothing (ambient included) outside."""
    p = math.radians(phi)
    light = SpotLight((0, 0, 1), (math.sin(p), 0, -math.cos(p)), cutoff=30, exponent=8,
                      color=(1, 1, 1), ambient=(0.1, 0.1, 0.1))
    m = Material(ambient=1, diffuse=1)
    c = _one(light, m, LightModel(ambient=0, overflow="none"))
    expect = (math.cos(p) ** 8) * (0.1 + 1.0) if phi <= 30 else 0.0
    np.testing.assert_allclose(c, expect, rtol=1e-9, atol=1e-12)


def test_spot_cutoff_180_is_a_point_light():
    s = SpotLight((0, 0, 1), (1, 0, 0), cutoff=180, exponent=50)
    p = PointLight((0, 0, 1))
    m = Material(ambient=0, diffuse=1)
    np.testing.assert_allclose(_one(s, m), _one(p, m))


def test_separate_specular_goes_to_secondary():
    light = DirectionalLight((0, 0, -1), specular=(1, 1, 1))
    m = Material(ambient=0, diffuse=(0.5, 0.5, 0.5), specular=(0.25, 0.25, 0.25), shininess=1)
    L, M = pack_lights([light]), pack_materials([m])
    P, N = np.zeros((1, 3)), np.array([[0, 0, 1.0]])
    p, s = shade_reference(P, N, [0], L, M, pack_model(LightModel(ambient=0, separate_specular=True)))
    np.testing.assert_allclose(p[0], 0.5)
    np.testing.assert_allclose(s[0], 0.25)


def test_overflow_policies():
    lights = [DirectionalLight((0, 0, -1), color=(1, 0.5, 0.25), intensity=2.0)]
    m = Material(ambient=0, diffuse=1)
    c_none = _one(lights[0], m, LightModel(ambient=0, overflow="none"))
    np.testing.assert_allclose(c_none, [2, 1, 0.5])
    np.testing.assert_allclose(_one(lights[0], m, LightModel(ambient=0, overflow="clamp")), [1, 1, 0.5])
    # normalize keeps the ratio of the channels (the hue)
    np.testing.assert_allclose(_one(lights[0], m, LightModel(ambient=0, overflow="normalize")),
                               [1, 0.5, 0.25])


def test_zero_normal_gives_ambient_and_emission_only():
    light = DirectionalLight((0, 0, -1), specular=(1, 1, 1))
    m = Material(ambient=(.5, .5, .5), diffuse=1, specular=1, emission=(.1, 0, 0), shininess=10)
    c = _one(light, m, LightModel(ambient=(.2, .2, .2)), N=(0, 0, 0))
    np.testing.assert_allclose(c, [0.2, 0.1, 0.1])


@pytest.mark.parametrize("atm,expect", [
    (Fog("linear", start=2, end=10), lambda c: (10 - c) / 8),
    (Fog("exp", density=0.3), lambda c: math.exp(-0.3 * c)),
    (Fog("exp2", density=0.3), lambda c: math.exp(-(0.3 * c) ** 2)),
    (DepthCue(front=2, back=10, s_f=0.9, s_b=0.2), lambda c: 0.9 + (0.2 - 0.9) * (c - 2) / 8),
])
@pytest.mark.parametrize("c", [2.5, 4.0, 9.0])
def test_fog_and_depth_cue(atm, expect, c):
    a = pack_atmosphere(atm)
    np.testing.assert_allclose(atmosphere_factor_reference(np.array([-c]), np.array([99.0]), a), expect(c))
    np.testing.assert_allclose(atmosphere_factor(-c, 99.0, a), expect(c))


def test_fog_radial_distance():
    a = pack_atmosphere(Fog("linear", start=0, end=10, distance="radial"))
    assert atmosphere_factor(-3.0, 5.0, a) == pytest.approx(0.5)


def test_depth_cue_clamps_outside_planes():
    a = pack_atmosphere(DepthCue(front=2, back=10, s_f=1, s_b=0.25))
    assert atmosphere_factor(-1.0, 0, a) == 1.0
    assert atmosphere_factor(-50.0, 0, a) == 0.25


def test_packing_moves_lights_to_eye_space():
    from shadelab.scene import look_at
    view = look_at((0, 0, 5), (0, 0, 0))
    L = pack_lights([PointLight((1, 2, 3)), DirectionalLight((0, -1, 0))], view)
    np.testing.assert_allclose(L[0, pk.POS:pk.POS + 3], [1, 2, -2])
    np.testing.assert_allclose(L[1, pk.POS:pk.POS + 3], [0, 1, 0])


def test_cone_on_a_directional_row():
    """OpenGL applies GL_SPOT_CUTOFF/EXPONENT to w = 0 lights as well: with L fixed,
    the factor is one constant (or 0 outside the cone)."""
    from shadelab.lighting.packing import DIRECTIONAL, light_row
    m = pack_materials([Material(ambient=0, diffuse=1)])
    P, N = np.zeros((1, 3)), np.array([[0, 0, 1.0]])
    for axis, expect in (((0, 0.2, -1), (1 / math.sqrt(1.04)) ** 4), ((0, 1, -0.2), 0.0)):
        L = light_row(DIRECTIONAL, (0, 0, 1), 0, 1, 0, axis, cutoff=45, exponent=4)[None]
        model = pack_model(LightModel(ambient=0, overflow="none"))
        for f in (shade_reference, shade, shade_fast):
            got = f(P, N, np.zeros(1, int), L, m, model)[0][0]
            np.testing.assert_allclose(got, expect, rtol=1e-5, atol=1e-7)


def test_all_zero_attenuation_is_finite_in_every_implementation():
    """OpenGL accepts constant = linear = quadratic = 0; the light is then as bright
    as a float allows: lit points clamp to 1, unlit ones keep only the ambient."""
    from shadelab.lighting.packing import POINT, light_row
    L = light_row(POINT, (0, 0, 1), 0, 1, 0, attenuation=(0, 0, 0))[None]
    M = pack_materials([Material()])
    model = pack_model(LightModel())
    P = np.zeros((2, 3))
    N = np.array([[0, 0, 1.0], [0, 0, -1.0]])
    for f in (shade_reference, shade, shade_fast):
        c = f(P, N, np.zeros(2, int), L, M, model)[0]
        np.testing.assert_allclose(c, [[1, 1, 1], [0.04, 0.04, 0.04]], rtol=1e-6)
