"""Spectral distributions: interpolation and alignment against colour-science."""

import colour
import numpy as np
import pytest
from colour.algebra import LinearInterpolator, SpragueInterpolator

from shadelab.color import SpectralDistribution, interpolation_matrix, wavelength_grid


def smooth(wl):
    return 0.5 + 0.3 * np.sin(wl / 23.0) + 0.1 * np.cos(wl / 7.0)


class TestInterpolators:
    def test_sprague_matches_colour(self):
        x = wavelength_grid(380, 780, 10)
        y = smooth(x)
        query = np.linspace(380, 780, 977)
        ours = y @ interpolation_matrix(x, query, "sprague").T
        np.testing.assert_allclose(ours, SpragueInterpolator(x, y)(query), atol=1e-12)

    def test_linear_matches_colour_on_a_non_uniform_grid(self):
        x = np.array([400.0, 410, 425, 470, 480, 560, 700])
        y = smooth(x)
        query = np.linspace(400, 700, 301)
        ours = y @ interpolation_matrix(x, query, "linear").T
        np.testing.assert_allclose(ours, LinearInterpolator(x, y)(query), atol=1e-12)

    def test_samples_are_reproduced(self):
        x = wavelength_grid(400, 700, 5)
        y = smooth(x)
        for method in ("sprague", "linear"):
            np.testing.assert_allclose(y @ interpolation_matrix(x, x, method).T, y, atol=1e-12)

    def test_sprague_is_exact_for_quartics(self):
        # Sprague's osculatory quintics reproduce polynomials up to degree four.
        x = wavelength_grid(0, 20, 1)
        p = np.polynomial.Polynomial([0.3, -0.2, 0.05, 0.01, -0.002])
        q = np.linspace(2, 18, 50)  # away from the extrapolated boundary samples
        np.testing.assert_allclose(p(x) @ interpolation_matrix(x, q, "sprague").T, p(q), rtol=1e-9)

    def test_auto_picks_linear_for_non_uniform_or_short_data(self):
        x = np.array([400.0, 500, 600, 700])
        np.testing.assert_array_equal(
            interpolation_matrix(x, [450.0]), interpolation_matrix(x, [450.0], "linear")
        )

    def test_errors(self):
        with pytest.raises(ValueError, match="Sprague"):
            interpolation_matrix([1.0, 2, 4, 5, 6, 7], [3.0], "sprague")
        with pytest.raises(ValueError, match="unknown"):
            interpolation_matrix([1.0, 2], [1.5], "cubic")


class TestSpectralDistribution:
    def test_align_matches_colour_align(self):
        wl = wavelength_grid(400, 700, 5)
        values = smooth(wl)
        shape = colour.SpectralShape(360, 830, 1)
        theirs = colour.SpectralDistribution(values, wl).align(shape)
        ours = SpectralDistribution(wl, values).resample(wavelength_grid(360, 830, 1))
        np.testing.assert_allclose(ours.values, theirs.values, atol=1e-12)

    def test_constant_extrapolation(self):
        sd = SpectralDistribution([400.0, 500, 600], [1.0, 2, 3])
        np.testing.assert_array_equal(sd([300.0, 350, 650, 900]), [1, 1, 3, 3])

    def test_stacks_interpolate_together(self):
        wl = wavelength_grid(400, 700, 10)
        stack = np.stack([smooth(wl), 2 * smooth(wl), np.ones_like(wl)])
        sd = SpectralDistribution(wl, stack)
        out = sd(wavelength_grid(400, 700, 1))
        assert out.shape == (3, 301)
        np.testing.assert_allclose(out[1], 2 * out[0])
        np.testing.assert_allclose(out[2], 1)
        assert sd[1].values.shape == (31,)

    def test_call_keeps_query_shape(self):
        sd = SpectralDistribution(wavelength_grid(400, 700, 10), np.zeros((2, 31)))
        assert sd(500.0).shape == (2,)
        assert sd(np.full((4, 5), 500.0)).shape == (2, 4, 5)

    def test_arithmetic_aligns_the_other_operand(self):
        a = SpectralDistribution(wavelength_grid(400, 700, 10), np.ones(31))
        b = SpectralDistribution([400.0, 700.0], [0.0, 3.0])
        product = a * b
        np.testing.assert_allclose(product.values, np.linspace(0, 3, 31))
        np.testing.assert_allclose((a + 1).values, 2)
        np.testing.assert_allclose((2 * a - a).values, 1)

    def test_trim_and_properties(self):
        sd = SpectralDistribution(wavelength_grid(360, 830, 5), np.arange(95.0))
        trimmed = sd.trim(400, 700)
        assert trimmed.wavelengths[0] == 400 and trimmed.wavelengths[-1] == 700
        assert sd.is_uniform and sd.interval == 5
        assert SpectralDistribution([1.0, 2, 4], [0.0, 0, 0]).interval is None
        assert "360-830 nm every 5 nm" in repr(sd)

    def test_validation(self):
        with pytest.raises(ValueError, match="increasing"):
            SpectralDistribution([500.0, 400.0], [1.0, 2.0])
        with pytest.raises(ValueError, match="spectral axis"):
            SpectralDistribution([400.0, 500.0], [1.0, 2.0, 3.0])
        with pytest.raises(ValueError, match="interpolation"):
            SpectralDistribution([400.0, 500.0], [1.0, 2.0], interpolation="cubic")

    def test_integer_values_become_float(self):
        assert SpectralDistribution([400, 500], [1, 2]).values.dtype == np.float64
