"""Colour models against Python's colorsys and colour-science; kernels against the NumPy reference."""

import colorsys

import colour
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from shadelab.color import (
    CMY_to_CMYK,
    CMY_to_RGB,
    CMYK_to_CMY,
    HLS_to_RGB,
    HSV_to_RGB,
    RGB_to_CMY,
    RGB_to_HLS,
    RGB_to_HSV,
    RGB_to_YIQ,
    YIQ_to_RGB,
    _arrays,
    kernels,
    reference,
)

HUE_MODELS = [("RGB_to_HSV", "HSV_to_RGB"), ("RGB_to_HLS", "HLS_to_RGB")]


def random_rgb(n, seed=0):
    rng = np.random.default_rng(seed)
    rgb = rng.random((n, 3))
    rgb[::5] = rgb[::5, :1]  # greys
    rgb[1::7, 1] = rgb[1::7, 0]  # two equal components
    rgb[2::11] = np.round(rgb[2::11] * 4) / 4  # exact ties and 0 / 1
    return rgb


def hue_difference(a, b):
    """Circular difference of hues in degrees."""
    return np.abs((a - b + 180) % 360 - 180)


@pytest.fixture(params=["reference", "kernel"])
def path(request, monkeypatch):
    """Run the public functions through the NumPy reference or through the Numba kernels."""
    monkeypatch.setattr(_arrays, "KERNEL_MIN_PIXELS", 1 if request.param == "kernel" else 1 << 60)
    return request.param


class TestAgainstColorsys:
    def test_RGB_to_HSV(self, path):
        rgb = random_rgb(3000)
        ours = RGB_to_HSV(rgb)
        theirs = np.array([colorsys.rgb_to_hsv(*p) for p in rgb])
        np.testing.assert_allclose(hue_difference(ours[:, 0], theirs[:, 0] * 360), 0, atol=1e-9)
        np.testing.assert_allclose(ours[:, 1:], theirs[:, 1:], atol=1e-12)

    def test_HSV_to_RGB(self, path):
        hsv = random_rgb(3000, seed=1)
        ours = HSV_to_RGB(hsv * [360, 1, 1])
        theirs = np.array([colorsys.hsv_to_rgb(*p) for p in hsv])
        np.testing.assert_allclose(ours, theirs, atol=1e-12)

    def test_RGB_to_HLS(self, path):
        rgb = random_rgb(3000, seed=2)
        ours = RGB_to_HLS(rgb)
        theirs = np.array([colorsys.rgb_to_hls(*p) for p in rgb])
        np.testing.assert_allclose(hue_difference(ours[:, 0], theirs[:, 0] * 360), 0, atol=1e-9)
        np.testing.assert_allclose(ours[:, 1:], theirs[:, 1:], atol=1e-12)

    def test_HLS_to_RGB(self, path):
        hls = random_rgb(3000, seed=3)
        ours = HLS_to_RGB(hls * [360, 1, 1])
        theirs = np.array([colorsys.hls_to_rgb(*p) for p in hls])
        np.testing.assert_allclose(ours, theirs, atol=1e-12)

    def test_YIQ_both_ways(self, path):
        rgb = random_rgb(3000, seed=4)
        yiq = RGB_to_YIQ(rgb)
        np.testing.assert_allclose(yiq, [colorsys.rgb_to_yiq(*p) for p in rgb], atol=1e-12)
        # colorsys clips its result to [0, 1]; in-gamut YIQ needs no clipping.
        np.testing.assert_allclose(
            YIQ_to_RGB(yiq), [colorsys.yiq_to_rgb(*p) for p in yiq], atol=1e-12
        )


class TestAgainstColourScience:
    def test_HSV_matches_colour_with_hue_scaled(self):
        rgb = random_rgb(2000, seed=5)
        theirs = colour.RGB_to_HSV(rgb)
        ours = RGB_to_HSV(rgb)
        np.testing.assert_allclose(hue_difference(ours[:, 0], theirs[:, 0] * 360), 0, atol=1e-9)
        np.testing.assert_allclose(ours[:, 1:], theirs[:, 1:], atol=1e-12)

    def test_HLS_matches_colour_HSL(self):
        rgb = random_rgb(2000, seed=6)
        theirs = colour.RGB_to_HSL(rgb)  # order H, S, L
        ours = RGB_to_HLS(rgb)
        np.testing.assert_allclose(hue_difference(ours[:, 0], theirs[:, 0] * 360), 0, atol=1e-9)
        np.testing.assert_allclose(ours[:, 1], theirs[:, 2], atol=1e-12)
        np.testing.assert_allclose(ours[:, 2], theirs[:, 1], atol=1e-12)

    def test_CMY_and_CMYK(self):
        rgb = random_rgb(2000, seed=7)
        np.testing.assert_allclose(RGB_to_CMY(rgb), colour.RGB_to_CMY(rgb), atol=1e-15)
        cmy = RGB_to_CMY(rgb)
        np.testing.assert_allclose(CMY_to_CMYK(cmy), colour.CMY_to_CMYK(cmy), atol=1e-12)
        cmyk = CMY_to_CMYK(cmy)
        np.testing.assert_allclose(CMYK_to_CMY(cmyk), colour.CMYK_to_CMY(cmyk), atol=1e-12)


class TestDefinitions:
    def test_K_is_min_of_CMY(self):
        cmy = random_rgb(500, seed=8)
        np.testing.assert_array_equal(CMY_to_CMYK(cmy)[:, 3], cmy.min(axis=1))

    def test_black_prints_with_K_only(self):
        np.testing.assert_array_equal(CMY_to_CMYK([1.0, 1.0, 1.0]), [0, 0, 0, 1])
        np.testing.assert_array_equal(CMYK_to_CMY([0.3, 0.2, 0.1, 1.0]), [1, 1, 1])

    def test_red_is_magenta_plus_yellow(self):
        np.testing.assert_array_equal(RGB_to_CMY([1.0, 0.0, 0.0]), [0, 1, 1])

    def test_primary_hues(self, path):
        rgb = np.array([[1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 1, 1], [0, 0, 1], [1, 0, 1]], float)
        np.testing.assert_allclose(RGB_to_HSV(rgb)[:, 0], [0, 60, 120, 180, 240, 300])
        np.testing.assert_allclose(RGB_to_HLS(rgb)[:, 0], [0, 60, 120, 180, 240, 300])
        np.testing.assert_allclose(RGB_to_HLS(rgb)[:, 1:], [[0.5, 1]] * 6)

    def test_achromatic_has_hue_and_saturation_zero(self, path):
        grey = np.linspace(0, 1, 11)[:, None].repeat(3, axis=1)
        for name in ("RGB_to_HSV", "RGB_to_HLS"):
            out = globals()[name](grey)
            np.testing.assert_array_equal(out[:, 0], 0)
            np.testing.assert_array_equal(out[:, 2 if name == "RGB_to_HLS" else 1], 0)

    def test_hue_in_range(self, path):
        rgb = random_rgb(20000, seed=9)
        rgb[:, 2] = np.nextafter(rgb[:, 1], 2)  # b a hair above g: hue just below 360
        for f in (RGB_to_HSV, RGB_to_HLS):
            H = f(rgb)[:, 0]
            assert H.min() >= 0 and H.max() < 360

    def test_hue_taken_mod_360(self, path):
        hsv = random_rgb(200, seed=10) * [360, 1, 1]
        for back in (HSV_to_RGB, HLS_to_RGB):
            np.testing.assert_allclose(back(hsv + [720, 0, 0]), back(hsv), atol=1e-12)
            np.testing.assert_allclose(back(hsv - [360, 0, 0]), back(hsv), atol=1e-12)

    def test_YIQ_luminance_of_white_is_one(self):
        np.testing.assert_allclose(RGB_to_YIQ([1.0, 1.0, 1.0]), [1, 0, 0], atol=1e-15)


class TestShapesAndSpecialValues:
    @pytest.mark.parametrize("forward, backward", HUE_MODELS + [("RGB_to_YIQ", "YIQ_to_RGB")])
    def test_any_leading_shape(self, forward, backward, path):
        rgb = random_rgb(2 * 3 * 4, seed=11).reshape(2, 3, 4, 3)
        out = globals()[forward](rgb)
        assert out.shape == rgb.shape
        flat = globals()[forward](rgb.reshape(-1, 3))
        np.testing.assert_array_equal(out.reshape(-1, 3), flat)
        assert globals()[forward](rgb[0, 0, 0]).shape == (3,)
        assert globals()[backward](out).shape == rgb.shape

    def test_empty_input(self):
        assert RGB_to_HSV(np.zeros((0, 3))).shape == (0, 3)

    def test_dtype(self, path):
        rgb = random_rgb(100, seed=12)
        assert RGB_to_HSV(rgb.astype(np.float32)).dtype == np.float32
        assert RGB_to_HSV((rgb * 255).astype(np.uint8) / 255).dtype == np.float64
        assert RGB_to_HSV([[0, 1, 0]]).dtype == np.float64

    def test_wrong_channel_count(self):
        with pytest.raises(ValueError, match="3 channels"):
            RGB_to_HSV(np.zeros((4, 4)))
        with pytest.raises(ValueError, match="4 channels"):
            CMYK_to_CMY(np.zeros(3))

    @pytest.mark.parametrize("name", ["RGB_to_HSV", "HSV_to_RGB", "RGB_to_HLS", "HLS_to_RGB"])
    def test_non_finite_pixels_are_nan_and_others_untouched(self, name, path):
        a = random_rgb(10, seed=13)
        a[2, 0] = np.nan
        a[4, 1] = np.inf
        a[6, 2] = -np.inf
        out = globals()[name](a)
        bad = [2, 4, 6]
        assert np.isnan(out[bad]).all()
        good = np.setdiff1d(np.arange(10), bad)
        np.testing.assert_array_equal(out[good], globals()[name](a[good]))

    def test_linear_models_follow_ieee(self):
        out = RGB_to_YIQ([np.nan, 0.0, 0.0])
        assert np.isnan(out).all()
        assert np.isnan(RGB_to_CMY([np.nan, 0.0, 0.0])[0])
        assert RGB_to_CMY([np.inf, 0.0, 0.0])[0] == -np.inf

    def test_out_of_range_inputs_are_not_clipped(self, path):
        hsv = RGB_to_HSV([1.5, 0.5, 0.25])
        np.testing.assert_allclose(hsv[2], 1.5)
        np.testing.assert_allclose(HSV_to_RGB(hsv), [1.5, 0.5, 0.25])
        # zero denominators give zero saturation rather than an error
        assert RGB_to_HSV([0.0, -0.5, -1.0])[1] == 0
        assert RGB_to_HLS([0.5, -0.5, 0.0])[2] == 0


class TestKernelsAgreeWithReference:
    @pytest.mark.parametrize("name", ["RGB_to_HSV", "HSV_to_RGB", "RGB_to_HLS", "HLS_to_RGB"])
    @pytest.mark.parametrize("dtype", [np.float64, np.float32])
    def test_random(self, name, dtype):
        a = random_rgb(5000, seed=14)
        if not name.startswith("RGB"):
            a[:, 0] = a[:, 0] * 720 - 180  # hues outside [0, 360) too
        a[7] = [np.nan, 0.5, 0.5]
        a[8] = [0.5, np.inf, 0.5]
        a = a.astype(dtype)
        out = np.empty_like(a)
        getattr(kernels, name)(len(a), a, out)
        expected = getattr(reference, name)(a)
        assert out.dtype == expected.dtype == dtype
        np.testing.assert_array_equal(np.isnan(out), np.isnan(expected))
        tolerance = 1e-12 if dtype == np.float64 else 1e-4
        np.testing.assert_allclose(out, expected, atol=tolerance)

    def test_matrix(self):
        a = random_rgb(1000, seed=15)
        M = np.random.default_rng(0).normal(size=(3, 3))
        out = np.empty_like(a)
        kernels.apply_matrix3(len(a), a, M, out)
        np.testing.assert_allclose(out, reference.apply_matrix3(a, M), atol=1e-13)


unit = st.floats(0, 1, allow_nan=False, width=64)
rgb_arrays = arrays(np.float64, st.tuples(st.integers(1, 8), st.just(3)), elements=unit)


class TestRoundTrips:
    @settings(max_examples=100, deadline=None)
    @given(rgb_arrays)
    def test_rgb_hsv_rgb(self, rgb):
        np.testing.assert_allclose(HSV_to_RGB(RGB_to_HSV(rgb)), rgb, atol=1e-6)

    @settings(max_examples=100, deadline=None)
    @given(rgb_arrays)
    def test_rgb_hls_rgb(self, rgb):
        np.testing.assert_allclose(HLS_to_RGB(RGB_to_HLS(rgb)), rgb, atol=1e-6)

    @settings(max_examples=100, deadline=None)
    @given(rgb_arrays)
    def test_rgb_yiq_rgb(self, rgb):
        np.testing.assert_allclose(YIQ_to_RGB(RGB_to_YIQ(rgb)), rgb, atol=1e-6)

    @settings(max_examples=100, deadline=None)
    @given(rgb_arrays)
    def test_rgb_cmy_cmyk_rgb(self, rgb):
        np.testing.assert_allclose(
            CMY_to_RGB(CMYK_to_CMY(CMY_to_CMYK(RGB_to_CMY(rgb)))), rgb, atol=1e-6
        )

    @settings(max_examples=100, deadline=None)
    @given(st.floats(0, 359.999), st.floats(0.01, 1), st.floats(0.01, 1))
    def test_hsv_rgb_hsv_for_chromatic_colours(self, h, s, v):
        back = RGB_to_HSV(HSV_to_RGB([h, s, v]))
        assert hue_difference(back[0], h) < 1e-6
        np.testing.assert_allclose(back[1:], [s, v], atol=1e-6)

    @settings(max_examples=100, deadline=None)
    @given(st.floats(0, 359.999), st.floats(0.01, 0.99), st.floats(0.01, 1))
    def test_hls_rgb_hls_for_chromatic_colours(self, h, lightness, s):
        back = RGB_to_HLS(HLS_to_RGB([h, lightness, s]))
        assert hue_difference(back[0], h) < 1e-6
        np.testing.assert_allclose(back[1:], [lightness, s], atol=1e-6)

    def test_large_arrays_go_through_the_kernels_and_round_trip(self):
        rgb = random_rgb(_arrays.KERNEL_MIN_PIXELS + 3, seed=16)
        for forward, backward in HUE_MODELS:
            np.testing.assert_allclose(
                globals()[backward](globals()[forward](rgb)), rgb, atol=1e-12
            )
