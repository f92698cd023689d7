"""Night vision, the centre-surround illusions and subtractive mixing, against the CIE
tables (through colour-science), published fits and the illusions' known direction."""

import colour
import numpy as np
import pytest

from shadelab import color as C
from shadelab.color import vision as V


def test_scotopic_table_is_the_cie_1951_one():
    ours = V.scotopic_luminous_efficiency()
    cie = colour.colorimetry.SDS_LEFS_SCOTOPIC["CIE 1951 Scotopic Standard Observer"]
    np.testing.assert_array_equal(ours.wavelengths, cie.wavelengths)
    np.testing.assert_allclose(ours.values, cie.values, rtol=0, atol=1e-12)


def test_purkinje_shift_day_555_night_507():
    assert V.purkinje_shift() == (555.0, 507.0)


def test_scotopic_weights_match_larson_rushmeier_piatko():
    """Their scotopic luminance from XYZ (1997): Y' = -0.702 X + 1.039 Y + 0.433 Z."""
    np.testing.assert_allclose(V.scotopic_weights(), [-0.702, 1.039, 0.433], atol=0.01)


def test_night_vision_darkens_red_before_blue():
    """Narrow lines at 450 nm and 620 nm of equal photopic luminance: by night the
    blue is far brighter, by V'/V of the two wavelengths (the spectral sum), and
    the XYZ-only picture (three weights) keeps the order."""
    wl = np.arange(360.0, 831.0)
    sds, XYZ = [], []
    for line in (450.0, 620.0):
        sd = C.SpectralDistribution(wl, np.exp(-0.5 * ((wl - line) / 2.0) ** 2))
        xyz = C.sd_to_XYZ(sd, k=1.0)
        sds.append(C.SpectralDistribution(wl, sd.values / xyz[1]))
        XYZ.append(xyz / xyz[1])                       # Y = 1 for both
    y_night = [V.scotopic_luminance(sd) for sd in sds]
    Vp, ybar = V.scotopic_luminous_efficiency(), C.observer().values[1]
    ratio = [np.interp(w, Vp.wavelengths, Vp.values) / np.interp(w, wl, ybar) for w in (450, 620)]
    assert y_night[0] / y_night[1] == pytest.approx(ratio[0] / ratio[1], rel=0.05)
    night = V.night_vision(np.array(XYZ), tint=(1, 1, 1))[:, 0]
    assert night[0] > 5 * night[1]


def test_hermann_grid_crossings_look_darker_than_streets():
    img, seen = V.hermann_grid(squares=4, square=24, street=6)
    step = 30
    cross = [seen[3 + i * step, 3 + j * step] for i in range(1, 4) for j in range(1, 4)]
    street = [seen[3 + i * step, 3 + j * step + 15] for i in range(1, 4) for j in range(0, 4)]
    assert np.all(img[3 + step, 3 + step] == img[3 + step, 3 + step + 15])   # the same light
    assert max(cross) < min(street)


def test_simultaneous_contrast_the_same_grey_looks_lighter_on_black():
    images, seen = V.simultaneous_contrast(grey=0.5, surrounds=(0.1, 0.9))
    assert images[0][32, 32] == images[1][32, 32] == 0.5
    assert seen[0] > 0.5 > seen[1]


def test_subtractive_mix_of_cyan_and_yellow_filters_is_green():
    wl = np.arange(380.0, 781.0, 5.0)
    cyan = C.SpectralDistribution(wl, np.where(wl < 590, 0.9, 0.05), "cyan")
    yellow = C.SpectralDistribution(wl, np.where(wl > 490, 0.9, 0.05), "yellow")
    mix = V.subtractive_mix(cyan, yellow)
    np.testing.assert_allclose(mix.values, cyan.values * yellow.values)
    ours = C.sd_to_XYZ(mix, illuminant="D65")
    ref = colour.sd_to_XYZ(colour.SpectralDistribution(dict(zip(wl, mix.values))),
                           illuminant=colour.SDS_ILLUMINANTS["D65"], method="Integration")
    np.testing.assert_allclose(ours, ref, rtol=2e-3)
    x, y = C.XYZ_to_xy(ours)
    assert y > 0.45 and x < 0.36                       # green
    with pytest.raises(TypeError, match="transmittances\\[1\\]"):
        V.subtractive_mix(cyan, [0.5] * 5)


def test_hue_discrimination_numbers_are_the_lecture_s():
    assert V.HUE_DISCRIMINATION == {"hues": 128, "saturations": 130,
                                    "values": {"blue": 16, "yellow": 23}}
