"""Gamuts, dominant / complementary wavelength and excitation purity against scipy and colour-science."""

import colour
import numpy as np
import pytest
from scipy.spatial import ConvexHull, Delaunay

from shadelab.color import (
    RGB_COLORSPACES,
    complementary_wavelength,
    dominant_wavelength,
    excitation_purity,
    gamut_hull,
    in_gamut,
    in_spectral_locus,
    observer,
    spectral_locus,
    white_point,
)

CMFS = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
WAVELENGTHS, LOCUS = spectral_locus()


def visible_chromaticities(n, seed):
    rng = np.random.default_rng(seed)
    xy = rng.uniform([0.0, 0.0], [0.75, 0.85], (4 * n, 2))
    return xy[in_spectral_locus(xy)][:n]


def nearest_sample(xy):
    """The tabulated wavelength nearest to a point, as colour-science reports it."""
    return WAVELENGTHS[np.argmin(np.linalg.norm(LOCUS[None] - xy[:, None], axis=-1), axis=1)]


class TestGamut:
    def test_hull_matches_scipy(self):
        points = np.random.default_rng(0).random((60, 2))
        ours = gamut_hull(points)
        theirs = points[ConvexHull(points).vertices]  # counter-clockwise too
        assert len(ours) == len(theirs)
        start = np.argmin(np.linalg.norm(theirs - ours[0], axis=1))
        np.testing.assert_allclose(ours, np.roll(theirs, -start, axis=0))

    def test_hull_of_four_or_six_primaries(self):
        square = np.array([[0.1, 0.1], [0.6, 0.1], [0.6, 0.6], [0.1, 0.6], [0.3, 0.3]])
        assert len(gamut_hull(square)) == 4

    @pytest.mark.parametrize("name", ["sRGB", "NTSC 1953", "Rec. 2020", "CIE RGB"])
    def test_in_gamut_matches_scipy(self, name):
        xy = np.random.default_rng(1).uniform(0, 0.9, (5000, 2))
        primaries = RGB_COLORSPACES[name].primaries
        theirs = Delaunay(primaries).find_simplex(xy) >= 0
        np.testing.assert_array_equal(in_gamut(xy, name), theirs)
        np.testing.assert_array_equal(in_gamut(xy, primaries), theirs)

    def test_primaries_and_edges_are_inside(self):
        p = RGB_COLORSPACES["sRGB"].primaries
        assert in_gamut(p, p).all()
        assert in_gamut((p[0] + p[1]) / 2, p)
        assert not in_gamut([np.nan, 0.3], p)
        assert in_gamut(np.zeros((2, 3, 2)), p).shape == (2, 3)

    def test_rec2020_contains_srgb_and_the_horseshoe_contains_both(self):
        assert in_gamut(RGB_COLORSPACES["sRGB"].primaries, "Rec. 2020").all()
        for space in ("sRGB", "Adobe RGB 1998"):
            assert in_spectral_locus(RGB_COLORSPACES[space].primaries).all()
        # NTSC's red (x + y = 1) sits on the red end of the locus, a hair outside.
        assert excitation_purity(RGB_COLORSPACES["NTSC 1953"].primaries[0]) == pytest.approx(
            1, abs=1e-3
        )
        # Rec. 2020's primaries are monochromatic (630, 532, 467 nm): on the locus itself.
        rec2020 = RGB_COLORSPACES["Rec. 2020"].primaries
        assert in_spectral_locus(rec2020 + 1e-3 * (white_point("D65") - rec2020)).all()
        assert excitation_purity(rec2020, "D65") == pytest.approx(1, abs=2e-3)
        assert in_spectral_locus(white_point("C"))
        assert not in_spectral_locus([[0.1, 0.1], [0.8, 0.6], [0.05, 0.9]]).any()


class TestDominantWavelength:
    @pytest.mark.parametrize("white", ["C", "D65", "E", "A"])
    def test_against_colour(self, white):
        xy = visible_chromaticities(400, seed=2)
        xy_n = white_point(white)
        ours = dominant_wavelength(xy, white)
        wl, xy_wl, xy_cwl = colour.dominant_wavelength(xy, xy_n, CMFS)
        # Same intersection points to rounding ...
        np.testing.assert_allclose(ours.xy_wl, xy_wl, atol=1e-9)
        np.testing.assert_allclose(ours.xy_cwl, xy_cwl, atol=1e-9)
        # ... same sign (purple or not), and colour-science's wavelength is the
        # tabulated sample nearest to the point where ours is interpolated.
        np.testing.assert_array_equal(np.sign(ours.wavelength), np.sign(wl))
        np.testing.assert_array_equal(nearest_sample(ours.xy_cwl), np.abs(wl))
        assert np.abs(np.abs(ours.wavelength) - np.abs(wl)).max() <= 1.0

    @pytest.mark.parametrize("white", ["C", "D65"])
    def test_complementary_against_colour(self, white):
        xy = visible_chromaticities(400, seed=3)
        ours = complementary_wavelength(xy, white)
        wl, xy_wl, xy_cwl = colour.complementary_wavelength(xy, white_point(white), CMFS)
        np.testing.assert_allclose(ours.xy_wl, xy_wl, atol=1e-9)
        np.testing.assert_allclose(ours.xy_cwl, xy_cwl, atol=1e-9)
        np.testing.assert_array_equal(np.sign(ours.wavelength), np.sign(wl))
        np.testing.assert_array_equal(nearest_sample(ours.xy_cwl), np.abs(wl))

    @pytest.mark.parametrize("white", ["C", "D65", "E"])
    def test_excitation_purity_against_colour(self, white):
        xy = visible_chromaticities(400, seed=4)
        theirs = colour.excitation_purity(xy, white_point(white), CMFS)
        np.testing.assert_allclose(excitation_purity(xy, white), theirs, atol=1e-9)

    def test_colour_science_docstring_examples(self):
        d65 = [0.3127, 0.3290]
        result = dominant_wavelength([0.54369557, 0.32107944], d65)
        assert round(float(result.wavelength)) == 616
        np.testing.assert_allclose(result.xy_wl, [0.6835474, 0.3162840], atol=1e-7)
        purple = dominant_wavelength([0.37605506, 0.24452225], d65)
        assert round(float(purple.wavelength)) == -509
        np.testing.assert_allclose(purple.xy_cwl, [0.0104096, 0.7320745], atol=1e-7)
        assert complementary_wavelength([0.54369557, 0.32107944], d65).wavelength == pytest.approx(
            492, abs=0.5
        )

    def test_monochromatic_light_has_its_own_wavelength_and_purity_one(self):
        for wl in (450.0, 520.0, 580.0, 600.0, 650.0):
            xy = LOCUS[int(wl) - 360]
            assert dominant_wavelength(xy).wavelength == pytest.approx(wl, abs=1e-9)
            assert excitation_purity(xy) == pytest.approx(1.0, abs=1e-12)

    def test_interpolates_between_samples(self):
        w = white_point("C")
        target = (LOCUS[150] + LOCUS[151]) / 2  # halfway between 510 and 511 nm
        xy = w + 0.5 * (target - w)
        assert dominant_wavelength(xy).wavelength == pytest.approx(510.5, abs=1e-6)
        assert excitation_purity(xy) == pytest.approx(0.5, abs=1e-12)

    def test_lecture_construction_on_a_line(self):
        # Colours on one line from C share the hue and their purity grows linearly.
        w = white_point("C")
        edge = dominant_wavelength(w + [0.2, -0.05]).xy_wl
        points = w + np.linspace(0.1, 1.0, 10)[:, None] * (edge - w)
        wl = dominant_wavelength(points).wavelength
        np.testing.assert_allclose(wl, wl[0])
        np.testing.assert_allclose(excitation_purity(points), np.linspace(0.1, 1.0, 10), atol=1e-12)

    def test_complement_of_complement(self):
        xy = visible_chromaticities(50, seed=5)
        a = dominant_wavelength(xy)
        b = complementary_wavelength(xy)
        # the two constructions look along opposite directions of the same line
        np.testing.assert_allclose(
            a.xy_cwl, np.where((a.wavelength < 0)[:, None], a.xy_cwl, a.xy_wl)
        )
        np.testing.assert_array_equal(
            a.wavelength < 0, ~np.isnan(a.wavelength) & (a.wavelength < 0)
        )
        both = (a.wavelength > 0) & (b.wavelength > 0)
        np.testing.assert_allclose(
            complementary_wavelength(b.xy_wl[both]).xy_wl, a.xy_wl[both], atol=1e-9
        )

    def test_white_and_nan(self):
        result = dominant_wavelength(white_point("C"))
        assert np.isnan(result.wavelength)
        assert excitation_purity(white_point("C")) == 0
        assert np.isnan(dominant_wavelength([np.nan, 0.3]).wavelength)
        assert np.isnan(excitation_purity([0.3, np.inf]))

    def test_shapes(self):
        xy = visible_chromaticities(24, seed=6).reshape(2, 3, 4, 2)
        result = dominant_wavelength(xy)
        assert result.wavelength.shape == (2, 3, 4)
        assert result.xy_wl.shape == result.xy_cwl.shape == (2, 3, 4, 2)
        assert excitation_purity(xy).shape == (2, 3, 4)
        wl, xy_wl, _ = dominant_wavelength([0.4, 0.4])  # unpacks like colour-science
        assert np.ndim(wl) == 0 and xy_wl.shape == (2,)

    def test_other_observer_and_white(self):
        xy = [0.4, 0.5]
        wl10 = dominant_wavelength(xy, "D65", "CIE 1964 10°").wavelength
        theirs = colour.dominant_wavelength(
            xy,
            white_point("D65", "CIE 1964 10°"),
            colour.MSDS_CMFS["CIE 1964 10 Degree Standard Observer"],
        )[0]
        assert abs(wl10 - theirs) <= 1.0
        assert (
            dominant_wavelength(xy, [0.33, 0.33]).wavelength
            != dominant_wavelength(xy, "C").wavelength
        )
        assert observer("10") is observer("CIE 1964 10°")
