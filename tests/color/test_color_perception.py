"""Opponent channels, lateral inhibition (against scipy.ndimage), afterimages and metamers."""

import numpy as np
import pytest
from scipy import ndimage

from shadelab.color import (
    SpectralDistribution,
    afterimage,
    illuminant,
    lateral_inhibition,
    mach_bands,
    metamer,
    metameric_failure,
    opponent_channels,
    sd_to_XYZ,
    wavelength_grid,
)
from shadelab.color.perception import _blur


def staircase(steps=6, width=40, low=0.2, high=0.8, rows=None):
    profile = np.repeat(np.linspace(low, high, steps), width)
    return profile if rows is None else np.tile(profile, (rows, 1))


class TestOpponentChannels:
    def test_lecture_formulas(self):
        RGB = np.random.default_rng(0).random((4, 5, 3))
        out = opponent_channels(RGB)
        R, G, B = np.moveaxis(RGB, -1, 0)
        np.testing.assert_allclose(out[..., 0], R + G)
        np.testing.assert_allclose(out[..., 1], R + G - B)
        np.testing.assert_allclose(out[..., 2], B + R - G)

    def test_opponent_pairs(self):
        yellow, blue, red, green = opponent_channels([[1, 1, 0], [0, 0, 1], [1, 0, 0], [0, 1, 0]])
        assert yellow[1] > 0 > blue[1]
        assert red[2] > 0 > green[2]


class TestLateralInhibition:
    @pytest.mark.parametrize("sigma", [0.7, 1.0, 2.5, 4.0])
    def test_blur_matches_scipy(self, sigma):
        image = np.random.default_rng(1).random((30, 40))
        ours = _blur(image, sigma, (0, 1))
        theirs = ndimage.gaussian_filter(image, sigma, mode="nearest", truncate=4.0)
        np.testing.assert_allclose(ours, theirs, atol=1e-12)

    def test_difference_of_gaussians_matches_scipy(self):
        image = staircase(rows=8)
        w = 0.6
        theirs = (
            ndimage.gaussian_filter(image, 1.0, mode="nearest")
            - w * ndimage.gaussian_filter(image, 4.0, mode="nearest")
        ) / (1 - w)
        np.testing.assert_allclose(lateral_inhibition(image, 1.0, 4.0, w), theirs, atol=1e-12)

    def test_uniform_fields_and_ramps_have_no_bands(self):
        np.testing.assert_allclose(mach_bands(np.full((20, 20), 0.4)), 0, atol=1e-12)
        ramp = np.tile(np.linspace(0.1, 0.9, 200), (5, 1))
        assert np.abs(mach_bands(ramp)[:, 30:170]).max() < 1e-12

    def test_bands_at_every_step_of_a_flat_shaded_ramp(self):
        image = staircase(steps=6, width=40, rows=10)
        bands = mach_bands(image)
        row = bands[5]
        for edge in range(40, 240, 40):
            dark = row[edge - 8 : edge - 1]  # just left of the step: the darker facet
            light = row[edge + 1 : edge + 8]  # just right: the brighter facet
            assert dark.min() < -0.02 and light.max() > 0.02
            assert dark.max() < 0 < light.min()
        # middles of the facets are seen as they are
        for middle in range(20, 240, 40):
            assert abs(row[middle]) < 1e-3
        # each column of a vertical-edge image behaves the same
        np.testing.assert_allclose(bands, bands[[5]].repeat(10, axis=0), atol=1e-12)

    def test_image_border_is_not_an_edge(self):
        assert np.abs(mach_bands(staircase(steps=2, width=50))[:10]).max() < 1e-12

    def test_threshold_shapes_and_channels(self):
        image = staircase(rows=4)
        assert np.count_nonzero(mach_bands(image, threshold=0.01)) < np.count_nonzero(
            mach_bands(image)
        )
        colour_image = np.stack([image, image * 0.5, image * 0.25], axis=-1)
        out = mach_bands(colour_image)
        assert out.shape == colour_image.shape
        np.testing.assert_allclose(out[..., 1], 0.5 * out[..., 0], atol=1e-12)
        assert mach_bands(staircase()).shape == (240,)

    def test_stronger_inhibition_stronger_bands(self):
        image = staircase()
        weak, strong = (np.abs(mach_bands(image, inhibition=w)).max() for w in (0.3, 0.8))
        assert strong > weak

    def test_validation(self):
        with pytest.raises(ValueError):
            lateral_inhibition(np.zeros(10), inhibition=1.0)
        with pytest.raises(ValueError):
            lateral_inhibition(np.zeros(10), sigma_center=3, sigma_surround=2)
        with pytest.raises(ValueError):
            lateral_inhibition(np.zeros((2, 2, 2, 2)))


class TestAfterimage:
    def test_complement(self):
        blue, green = afterimage([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]])
        np.testing.assert_array_equal(blue, [1, 1, 0])  # yellow
        np.testing.assert_array_equal(green, [1, 0, 1])  # magenta: "a desaturated reddish"
        image = np.random.default_rng(2).random((3, 4, 3))
        np.testing.assert_allclose(afterimage(afterimage(image)), image)


def sample_reflectance():
    wl = wavelength_grid(380, 780, 5)
    r = (
        0.45
        + 0.25 * np.exp(-0.5 * ((wl - 600) / 40) ** 2)
        - 0.2 * np.exp(-0.5 * ((wl - 450) / 30) ** 2)
    )
    return SpectralDistribution(wl, r, "sample")


class TestMetamers:
    def test_same_XYZ_different_spectrum_plausible(self):
        sd = sample_reflectance()
        m = metamer(sd, "D65", "A")
        np.testing.assert_allclose(
            sd_to_XYZ(m, illuminant="D65"), sd_to_XYZ(sd, illuminant="D65"), rtol=1e-9
        )
        assert m.values.min() >= 0 and m.values.max() <= 1
        assert np.abs(m.values - sd.values).max() > 0.2

    def test_metameric_failure_under_another_light(self):
        sd = sample_reflectance()
        failure = metameric_failure(sd, metamer(sd, "D65", "A"), ("D65", "A"))
        assert failure.delta_E[0] < 1e-6
        assert failure.delta_E[1] > 5
        np.testing.assert_allclose(failure.sRGB[0, 0], failure.sRGB[0, 1], atol=1e-9)
        assert np.abs(failure.sRGB[1, 0] - failure.sRGB[1, 1]).max() > 0.03

    def test_emissive_metamer_is_non_negative(self):
        d65 = illuminant("D65").trim(380, 780)
        m = metamer(d65, illuminant=None, other="A", upper=None, amplitude=50)
        assert m.values.min() >= 0
        assert np.abs(m.values - d65.values).max() > 10
        np.testing.assert_allclose(sd_to_XYZ(m), sd_to_XYZ(d65), rtol=1e-9)

    def test_single_spectrum_only(self):
        with pytest.raises(ValueError):
            metamer(SpectralDistribution([400.0, 500, 600], np.ones((2, 3))))
