"""Shipped CIE data, sd_to_XYZ and chromaticity against colour-science."""

import subprocess
import sys
from importlib import resources

import colour
import numpy as np
import pytest

from shadelab.color import (
    CIE_1931_2,
    CIE_1964_10,
    Lab_to_XYZ,
    SpectralDistribution,
    XYZ_to_Lab,
    XYZ_to_xy,
    XYZ_to_xyY,
    _arrays,
    illuminant,
    kernels,
    monochromatic_XYZ,
    observer,
    reference,
    sd_to_XYZ,
    spectral_locus,
    tristimulus_weights,
    wavelength_grid,
    white_point,
    xy_to_XYZ,
    xyY_to_XYZ,
)

COLOUR_OBSERVERS = {
    CIE_1931_2: "CIE 1931 2 Degree Standard Observer",
    CIE_1964_10: "CIE 1964 10 Degree Standard Observer",
}


def colour_sd(sd):
    return colour.SpectralDistribution(sd.values, sd.wavelengths)


class TestShippedData:
    @pytest.mark.parametrize("name", COLOUR_OBSERVERS)
    def test_observers_equal_the_cie_tables(self, name):
        ours = observer(name)
        theirs = colour.MSDS_CMFS[COLOUR_OBSERVERS[name]]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_allclose(ours.values.T, theirs.values, rtol=1e-12, atol=0)
        assert ours.wavelengths[0] == 360 and ours.wavelengths[-1] == 830 and ours.interval == 1

    @pytest.mark.parametrize("name", ["A", "C", "D65"])
    def test_illuminants_equal_the_cie_tables(self, name):
        ours = illuminant(name)
        theirs = colour.SDS_ILLUMINANTS[name]
        np.testing.assert_array_equal(ours.wavelengths, theirs.wavelengths)
        np.testing.assert_allclose(ours.values, theirs.values, rtol=1e-12, atol=0)

    def test_illuminant_E_is_flat(self):
        assert np.all(illuminant("E").values == 100)

    @pytest.mark.parametrize("name", COLOUR_OBSERVERS)
    @pytest.mark.parametrize("white", ["A", "C", "D65", "E"])
    def test_white_points(self, name, white):
        theirs = colour.CCS_ILLUMINANTS[COLOUR_OBSERVERS[name]][white]
        np.testing.assert_allclose(white_point(white, name), theirs, atol=1e-15)

    def test_data_are_small_and_inside_the_package(self):
        data = resources.files("shadelab.color").joinpath("data")
        sizes = [data.joinpath(p.name).stat().st_size for p in data.iterdir()]
        assert sum(sizes) < 200_000

    def test_loads_without_colour_science(self):
        code = (
            "import sys; sys.modules['colour'] = None\n"
            "import shadelab.color as c\n"
            "c.observer('1964'); [c.illuminant(n) for n in c.ILLUMINANT_NAMES]\n"
            "print(c.XYZ_to_xy(c.sd_to_XYZ(c.illuminant('D65'))).round(4))\n"
        )
        out = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, check=True
        )
        assert out.stdout.strip() == "[0.3127 0.329 ]"

    def test_unknown_names(self):
        with pytest.raises(ValueError, match="observer"):
            observer("CIE 2006")
        with pytest.raises(ValueError, match="illuminant"):
            illuminant("F2")
        with pytest.raises(ValueError, match="white point"):
            white_point("D50")


class TestSdToXYZ:
    @pytest.mark.parametrize("name", COLOUR_OBSERVERS)
    @pytest.mark.parametrize("light", ["A", "C", "D65", "E"])
    @pytest.mark.parametrize("step", [1, 5, 10])
    def test_reflective_matches_colour_integration(self, name, light, step):
        wl = wavelength_grid(380, 780, step)
        sd = SpectralDistribution(wl, 0.5 + 0.4 * np.sin(wl / 37.0))
        ours = sd_to_XYZ(sd, name, light)
        theirs = colour.sd_to_XYZ(
            colour_sd(sd),
            colour.MSDS_CMFS[COLOUR_OBSERVERS[name]],
            colour.SDS_ILLUMINANTS[light],
            method="Integration",
        )
        np.testing.assert_allclose(ours, theirs, rtol=1e-9, atol=1e-6)

    @pytest.mark.parametrize("light", ["A", "C", "D65"])
    def test_emissive_matches_colour_integration(self, light):
        sd = illuminant(light)
        cmfs = colour.MSDS_CMFS[COLOUR_OBSERVERS[CIE_1931_2]]
        theirs = colour.sd_to_XYZ(colour.SDS_ILLUMINANTS[light], cmfs, method="Integration")
        np.testing.assert_allclose(sd_to_XYZ(sd), theirs, rtol=1e-9)
        np.testing.assert_allclose(XYZ_to_xy(sd_to_XYZ(sd)), colour.XYZ_to_xy(theirs), atol=1e-6)

    def test_chromaticities_of_the_illuminants_match_their_white_points(self):
        for light in ("A", "C", "D65"):
            xy = XYZ_to_xy(sd_to_XYZ(illuminant(light)))
            np.testing.assert_allclose(xy, white_point(light), atol=1e-4)

    def test_perfect_white_has_Y_100(self):
        wl = wavelength_grid(360, 830, 5)
        for light in ("A", "D65"):
            assert sd_to_XYZ(SpectralDistribution(wl, np.ones_like(wl)), illuminant=light)[
                1
            ] == pytest.approx(100)

    def test_non_uniform_grid_uses_linear_interpolation(self):
        wl = np.array([400.0, 430, 470, 500, 560, 600, 650, 700])
        sd = SpectralDistribution(wl, np.linspace(0.1, 0.9, 8))
        resampled = sd.resample(observer().wavelengths, "linear")
        np.testing.assert_allclose(
            sd_to_XYZ(sd, illuminant="D65"), sd_to_XYZ(resampled, illuminant="D65")
        )

    def test_batch_matches_colour_multi_spectral(self):
        wl = wavelength_grid(360, 830, 5)
        rng = np.random.default_rng(3)
        values = rng.random((6, len(wl)))
        ours = sd_to_XYZ(SpectralDistribution(wl, values), illuminant="D65")
        msds = colour.MultiSpectralDistributions(values.T, wl)
        theirs = colour.sd_to_XYZ(
            msds,
            colour.MSDS_CMFS[COLOUR_OBSERVERS[CIE_1931_2]],
            colour.SDS_ILLUMINANTS["D65"],
            method="Integration",
        )
        np.testing.assert_allclose(ours, theirs, rtol=1e-9)

    def test_any_leading_shape_and_arrays_on_the_observer_grid(self):
        grid = observer().wavelengths
        values = np.random.default_rng(4).random((2, 3, len(grid)))
        out = sd_to_XYZ(values, illuminant="D65")
        assert out.shape == (2, 3, 3)
        np.testing.assert_allclose(
            out[1, 2], sd_to_XYZ(SpectralDistribution(grid, values[1, 2]), illuminant="D65")
        )
        with pytest.raises(ValueError, match="samples"):
            sd_to_XYZ(np.ones(10))

    def test_photometric_k(self):
        grid = observer().wavelengths
        flat = SpectralDistribution(grid, np.ones_like(grid))
        Y = sd_to_XYZ(flat, k=683)[1]
        assert Y == pytest.approx(683 * observer().values[1].sum())

    def test_nan_propagates(self):
        grid = observer().wavelengths
        values = np.ones((2, len(grid)))
        values[0, 100] = np.nan
        out = sd_to_XYZ(values, illuminant="D65")
        assert np.isnan(out[0]).all() and np.isfinite(out[1]).all()

    def test_kernel_agrees_with_reference(self, monkeypatch):
        grid = observer().wavelengths
        values = np.random.default_rng(5).random((50, len(grid)))
        W = tristimulus_weights(None, illuminant="D65")
        out = np.empty((50, 3))
        W = np.ascontiguousarray(W)
        kernels.weighted_sums(len(values), values, W, out)
        np.testing.assert_allclose(out, reference.weighted_sums(values, W), rtol=1e-12)
        out32 = np.empty((50, 3))
        kernels.weighted_sums(len(values), values.astype(np.float32), W, out32)
        np.testing.assert_allclose(out32, out, rtol=1e-6)
        monkeypatch.setattr(_arrays, "KERNEL_MIN_PIXELS", 1)
        from shadelab.color import tristimulus

        monkeypatch.setattr(tristimulus, "use_kernel", _arrays.use_kernel)
        np.testing.assert_allclose(sd_to_XYZ(values, illuminant="D65"), out, rtol=1e-12)


class TestChromaticity:
    def test_xyY_round_trip_and_colour(self):
        XYZ = np.random.default_rng(6).random((4, 5, 3))
        np.testing.assert_allclose(XYZ_to_xyY(XYZ), colour.XYZ_to_xyY(XYZ), atol=1e-15)
        np.testing.assert_allclose(XYZ_to_xy(XYZ), colour.XYZ_to_xy(XYZ), atol=1e-15)
        np.testing.assert_allclose(xyY_to_XYZ(XYZ_to_xyY(XYZ)), XYZ, atol=1e-14)
        xyY = XYZ_to_xyY(XYZ)
        np.testing.assert_allclose(xyY_to_XYZ(xyY), colour.xyY_to_XYZ(xyY), atol=1e-14)

    def test_lecture_definitions(self):
        X, Y, Z = 0.3, 0.5, 0.2
        x, y, Yo = XYZ_to_xyY([X, Y, Z])
        assert (x, y, Yo) == pytest.approx((X / 1.0, Y / 1.0, Y))
        assert 1 - x - y == pytest.approx(Z)

    def test_black(self):
        np.testing.assert_array_equal(XYZ_to_xyY([0.0, 0.0, 0.0]), [0, 0, 0])
        np.testing.assert_array_equal(xyY_to_XYZ([0.0, 0.0, 0.0]), [0, 0, 0])

    def test_nan(self):
        assert np.isnan(XYZ_to_xy([np.nan, 1.0, 1.0])).all()
        assert np.isnan(xy_to_XYZ([np.nan, 0.3])).any()

    def test_spectral_locus(self):
        wl, xy = spectral_locus()
        theirs = colour.XYZ_to_xy(colour.MSDS_CMFS[COLOUR_OBSERVERS[CIE_1931_2]].values)
        np.testing.assert_allclose(xy, theirs, atol=1e-15)
        assert wl.shape == (471,)
        _, xy520 = spectral_locus(wavelengths=[520.0])
        np.testing.assert_allclose(xy520[0], [0.07430, 0.83380], atol=1e-4)  # CIE 015 Table

    def test_monochromatic_XYZ(self):
        np.testing.assert_allclose(monochromatic_XYZ(555.0), observer().values[:, 555 - 360])
        assert monochromatic_XYZ([[500.0, 600.0]]).shape == (1, 2, 3)

    def test_Lab_against_colour(self):
        XYZ = np.random.default_rng(7).random((100, 3))
        XYZ[:10] *= 0.005  # the linear part near black
        for white in ("D65", "C", "A"):
            theirs = colour.XYZ_to_Lab(XYZ, white_point(white))
            np.testing.assert_allclose(XYZ_to_Lab(XYZ, white), theirs, atol=1e-10)
            np.testing.assert_allclose(
                Lab_to_XYZ(theirs, white), colour.Lab_to_XYZ(theirs, white_point(white)), atol=1e-12
            )
