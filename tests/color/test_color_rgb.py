"""RGB colourspaces, sRGB encoding, the three-primary match and adaptation against colour-science."""

import colour
import numpy as np
import pytest

from shadelab.color import (
    RGB_COLORSPACES,
    LMS_to_XYZ,
    RGB_colorspace,
    RGB_to_XYZ,
    SpectralDistribution,
    XYZ_to_LMS,
    XYZ_to_RGB,
    XYZ_to_xy,
    chromatic_adaptation_VonKries,
    color_match,
    cone_fundamentals,
    eotf_inverse_sRGB,
    eotf_sRGB,
    in_gamut,
    monochromatic_XYZ,
    observer,
    reflectance_to_linear_RGB,
    rgb_color_matching_functions,
    sd_to_RGB,
    sd_to_sRGB,
    sd_to_XYZ,
    wavelength_grid,
    white_point,
    xy_to_XYZ,
)

COLOUR_NAMES = {
    "sRGB": "sRGB",
    "Rec. 709": "ITU-R BT.709",
    "NTSC 1953": "NTSC (1953)",
    "Adobe RGB 1998": "Adobe RGB (1998)",
    "Rec. 2020": "ITU-R BT.2020",
    "CIE RGB": "CIE RGB",
}


class TestColorspaces:
    @pytest.mark.parametrize("name", COLOUR_NAMES)
    def test_normalised_primary_matrix_matches_colour(self, name):
        space = RGB_COLORSPACES[name]
        theirs = colour.normalised_primary_matrix(space.primaries, space.white)
        np.testing.assert_allclose(space.matrix_RGB_to_XYZ, theirs, atol=1e-12)

    @pytest.mark.parametrize("name", COLOUR_NAMES)
    def test_primaries_and_white_match_colour(self, name):
        ours, theirs = RGB_COLORSPACES[name], colour.RGB_COLOURSPACES[COLOUR_NAMES[name]]
        np.testing.assert_allclose(ours.white, theirs.whitepoint, atol=1e-12)
        # CIE RGB: shadelab derives the primaries from the five-digit CIE 1931
        # matrix, colour-science from a four-digit rounding of it.
        tolerance = 2e-4 if name == "CIE RGB" else 1e-12
        np.testing.assert_allclose(ours.primaries, theirs.primaries, atol=tolerance)

    @pytest.mark.parametrize("name", COLOUR_NAMES)
    def test_RGB_to_XYZ_matches_colour_with_a_derived_matrix(self, name):
        space = RGB_COLORSPACES[name]
        derived = colour.RGB_Colourspace(
            name,
            space.primaries,
            space.white,
            use_derived_matrix_RGB_to_XYZ=True,
            use_derived_matrix_XYZ_to_RGB=True,
        )
        RGB = np.random.default_rng(0).random((3, 7, 3))
        np.testing.assert_allclose(
            RGB_to_XYZ(RGB, name), colour.RGB_to_XYZ(RGB, derived), atol=1e-12
        )
        XYZ = RGB_to_XYZ(RGB, name)
        np.testing.assert_allclose(
            XYZ_to_RGB(XYZ, name), colour.XYZ_to_RGB(XYZ, derived), atol=1e-12
        )
        np.testing.assert_allclose(XYZ_to_RGB(XYZ, name), RGB, atol=1e-12)

    @pytest.mark.parametrize("name", ["sRGB", "Adobe RGB 1998"])
    def test_published_rounded_matrices_differ_by_little(self, name):
        theirs = colour.RGB_COLOURSPACES[COLOUR_NAMES[name]].matrix_RGB_to_XYZ
        np.testing.assert_allclose(RGB_COLORSPACES[name].matrix_RGB_to_XYZ, theirs, atol=5e-5)

    def test_white_maps_to_white(self):
        for space in RGB_COLORSPACES.values():
            np.testing.assert_allclose(
                RGB_to_XYZ([1.0, 1.0, 1.0], space), xy_to_XYZ(space.white), atol=1e-14
            )

    def test_names(self):
        assert RGB_colorspace("srgb") is RGB_COLORSPACES["sRGB"]
        assert RGB_colorspace("BT.2020") is RGB_COLORSPACES["Rec. 2020"]
        assert RGB_colorspace("ntsc").white_name == "C"
        with pytest.raises(ValueError, match="unknown"):
            RGB_colorspace("ProPhoto")

    def test_large_arrays(self):
        RGB = np.random.default_rng(1).random((300, 300, 3))
        M = RGB_COLORSPACES["sRGB"].matrix_RGB_to_XYZ
        np.testing.assert_allclose(RGB_to_XYZ(RGB), RGB @ M.T, atol=1e-14)


class TestTransferFunction:
    def test_against_colour(self):
        V = np.linspace(-0.1, 1.1, 1201)
        np.testing.assert_allclose(eotf_sRGB(V), colour.models.eotf_sRGB(V), atol=1e-14)
        np.testing.assert_allclose(
            eotf_inverse_sRGB(V), colour.models.eotf_inverse_sRGB(V), atol=1e-14
        )

    def test_round_trip_and_nan(self):
        L = np.random.default_rng(2).random((10, 3))
        np.testing.assert_allclose(eotf_sRGB(eotf_inverse_sRGB(L)), L, atol=1e-12)
        assert np.isnan(eotf_sRGB(np.nan)) and np.isnan(eotf_inverse_sRGB(np.nan))


class TestSpectraToRGB:
    def test_perfect_white_reflector_is_white_under_any_light(self):
        wl = wavelength_grid(380, 780, 5)
        white = SpectralDistribution(wl, np.ones_like(wl))
        for light in ("A", "C", "D65", "E"):
            np.testing.assert_allclose(
                reflectance_to_linear_RGB(white, light), [1, 1, 1], atol=1e-12
            )
            np.testing.assert_allclose(sd_to_sRGB(white, light), [1, 1, 1], atol=1e-12)

    def test_without_adaptation_the_light_shows(self):
        wl = wavelength_grid(380, 780, 5)
        white = SpectralDistribution(wl, np.ones_like(wl))
        warm = sd_to_RGB(white, "sRGB", "A", adapt=False)
        assert warm[0] > warm[1] > warm[2]

    def test_reflectance_equals_colour_pipeline(self):
        # colour-science: XYZ by integration, then XYZ -> RGB adapting (von Kries)
        # from the computed white of the light to the colourspace's white.
        wl = wavelength_grid(400, 700, 10)
        sd = SpectralDistribution(wl, 0.2 + 0.6 * (wl > 580))
        XYZ = (
            colour.sd_to_XYZ(
                colour.SpectralDistribution(sd.values, wl),
                colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"],
                colour.SDS_ILLUMINANTS["D65"],
                method="Integration",
            )
            / 100
        )
        white = SpectralDistribution(wl, np.ones_like(wl))
        derived = colour.RGB_Colourspace(
            "s",
            RGB_COLORSPACES["sRGB"].primaries,
            white_point("D65"),
            use_derived_matrix_RGB_to_XYZ=True,
            use_derived_matrix_XYZ_to_RGB=True,
        )
        theirs = colour.XYZ_to_RGB(
            XYZ,
            derived,
            illuminant=XYZ_to_xy(sd_to_XYZ(white, illuminant="D65")),
            chromatic_adaptation_transform="Von Kries",
        )
        np.testing.assert_allclose(reflectance_to_linear_RGB(sd, "D65"), theirs, atol=1e-6)

    def test_cornell_box_light_is_warm(self):
        # The Cornell box light's published emission samples (400-700 nm).
        sd = SpectralDistribution([400.0, 500.0, 600.0, 700.0], [0.0, 8.0, 15.6, 18.4])
        RGB = sd_to_RGB(sd)  # emissive
        assert RGB[0] > RGB[1] > RGB[2] > 0

    def test_stack_of_reflectances(self):
        wl = wavelength_grid(400, 700, 20)
        stack = SpectralDistribution(
            wl, np.stack([np.full(16, 0.5), np.where(wl > 600, 0.8, 0.05)])
        )
        RGB = reflectance_to_linear_RGB(stack, "D65")
        assert RGB.shape == (2, 3)
        np.testing.assert_allclose(RGB[0], 0.5, atol=1e-12)
        assert RGB[1, 0] > 3 * max(RGB[1, 1], RGB[1, 2])


class TestColorMatch:
    def test_reconstructs_the_colour(self):
        rng = np.random.default_rng(3)
        P = rng.random((3, 3)) + np.eye(3)
        XYZ = rng.random((20, 3))
        T = color_match(XYZ, P)
        np.testing.assert_allclose(T @ P, XYZ, atol=1e-12)

    def test_matches_linear_RGB_for_a_colorspace(self):
        XYZ = np.random.default_rng(4).random((5, 3))
        np.testing.assert_allclose(
            color_match(XYZ, "Rec. 2020"), XYZ_to_RGB(XYZ, "Rec. 2020"), atol=1e-12
        )

    def test_negative_weight_exactly_outside_the_gamut(self):
        rng = np.random.default_rng(5)
        xy = rng.uniform([0.0, 0.0], [0.8, 0.9], (2000, 2))
        xy = xy[xy.sum(axis=1) < 1]
        T = color_match(xy_to_XYZ(xy), "sRGB")
        inside = in_gamut(xy, "sRGB")
        np.testing.assert_array_equal((T >= 0).all(axis=1), inside)

    def test_monochromatic_primaries_and_spectra(self):
        wavelengths = np.array([700.0, 546.1, 435.8])
        P = monochromatic_XYZ(wavelengths)
        XYZ = monochromatic_XYZ(520.0)
        T = color_match(XYZ, wavelengths)
        np.testing.assert_allclose(T @ P, XYZ, atol=1e-12)
        assert T[0] < 0  # 520 nm needs negative red: the negative lobe of r̄
        grid = observer().wavelengths
        spectra = SpectralDistribution(
            grid, np.stack([np.exp(-0.5 * ((grid - w) / 10) ** 2) for w in wavelengths])
        )
        T = color_match(XYZ, spectra)
        np.testing.assert_allclose(T @ (sd_to_XYZ(spectra) / 100), XYZ, atol=1e-12)

    def test_rgb_color_matching_functions_match_the_cie_1931_tables(self):
        ours = rgb_color_matching_functions()
        theirs = colour.MSDS_CMFS["Wright & Guild 1931 2 Degree RGB CMFs"]
        o = ours(theirs.wavelengths).T
        t = theirs.values
        # the CIE's own values and scale (the 1931 tables were smoothed before x̄ȳz̄
        # were derived from them, so agreement is to about 1e-3)
        np.testing.assert_allclose(o, t, atol=2e-3 * t.max())
        for wl, r in ((600, 0.34429), (700, 0.0041)):
            assert abs(ours(wl)[0] - r) < 1e-3
        assert theirs.wavelengths[np.argmin(o[:, 0])] == 515
        assert abs(o[:, 0].min() - (-0.0936)) < 2e-3
        # equal areas, and the CIE's luminance relation ȳ = r̄ + 4.5907 ḡ + 0.0601 b̄
        full = ours.values
        np.testing.assert_allclose(full.sum(axis=1), full[0].sum(), rtol=1e-9)
        y = observer().values[1]
        L = np.linalg.lstsq(full.T, y, rcond=None)[0]
        np.testing.assert_allclose(full.T @ L, y, atol=1e-12)
        np.testing.assert_allclose(L, [1.0, 4.5907, 0.0601], rtol=5e-3)


class TestAdaptation:
    def test_von_kries_matches_colour(self):
        rng = np.random.default_rng(6)
        XYZ = rng.random((10, 3))
        for source, target in (("A", "D65"), ("D65", "C"), ("E", "A")):
            XYZ_w, XYZ_wr = xy_to_XYZ(white_point(source)), xy_to_XYZ(white_point(target))
            theirs = colour.adaptation.chromatic_adaptation_VonKries(
                XYZ, XYZ_w, XYZ_wr, transform="Von Kries"
            )
            np.testing.assert_allclose(
                chromatic_adaptation_VonKries(XYZ, XYZ_w, XYZ_wr), theirs, atol=1e-12
            )

    def test_white_goes_to_white_and_ratios_are_kept(self):
        XYZ_w, XYZ_wr = xy_to_XYZ(white_point("A")), xy_to_XYZ(white_point("D65"))
        np.testing.assert_allclose(
            chromatic_adaptation_VonKries(XYZ_w, XYZ_w, XYZ_wr), XYZ_wr, atol=1e-14
        )
        a, b = np.array([0.3, 0.2, 0.1]), np.array([0.1, 0.4, 0.2])
        ratio_before = XYZ_to_LMS(a) / XYZ_to_LMS(b)
        after = [XYZ_to_LMS(chromatic_adaptation_VonKries(c, XYZ_w, XYZ_wr)) for c in (a, b)]
        np.testing.assert_allclose(after[0] / after[1], ratio_before, rtol=1e-12)

    def test_von_kries_models_colour_constancy(self):
        # A surface under tungsten (A) and under daylight (D65): raw, its colour
        # changes a lot; with the cones rescaled to each light's white it stays put.
        from shadelab.color import XYZ_to_Lab, delta_E_CIE1976, sd_to_XYZ

        wl = wavelength_grid(380, 780, 5)
        yellow = SpectralDistribution(wl, 0.1 + 0.75 / (1 + np.exp(-(wl - 520) / 15)))
        white = SpectralDistribution(wl, np.ones_like(wl))
        XYZ = {light: sd_to_XYZ(yellow, illuminant=light) / 100 for light in ("A", "D65")}
        XYZ_w = {light: sd_to_XYZ(white, illuminant=light) / 100 for light in ("A", "D65")}
        d65 = XYZ_to_xy(XYZ_w["D65"])
        raw = delta_E_CIE1976(XYZ_to_Lab(XYZ["A"], d65), XYZ_to_Lab(XYZ["D65"], d65))
        adapted = chromatic_adaptation_VonKries(XYZ["A"], XYZ_w["A"], XYZ_w["D65"])
        constant = delta_E_CIE1976(XYZ_to_Lab(adapted, d65), XYZ_to_Lab(XYZ["D65"], d65))
        assert raw > 15 and constant < 0.25 * raw

    def test_LMS_round_trip(self):
        XYZ = np.random.default_rng(7).random((4, 4, 3))
        np.testing.assert_allclose(LMS_to_XYZ(XYZ_to_LMS(XYZ)), XYZ, atol=1e-14)

    def test_cone_fundamentals(self):
        lms = cone_fundamentals()
        assert lms.values.shape == (3, 471)
        np.testing.assert_allclose(lms.values.max(axis=1), 1)
        peaks = lms.wavelengths[np.argmax(lms.values, axis=1)]
        # Long, medium, short: within 10 nm of Stockman & Sharpe's 2° fundamentals.
        ss = colour.MSDS_CMFS["Stockman & Sharpe 2 Degree Cone Fundamentals"]
        ss_peaks = ss.wavelengths[np.argmax(ss.values, axis=0)]
        np.testing.assert_allclose(peaks, ss_peaks, atol=10)
        assert peaks[0] > peaks[1] > peaks[2]
