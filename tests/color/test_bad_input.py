"""Bad colour input is a ValueError or TypeError naming what was expected, never an
IndexError or AttributeError from inside."""

import numpy as np
import pytest

from shadelab import color as C


@pytest.mark.parametrize("call,error,says", [
    (lambda: C.RGB_to_HSV([0.1, 0.2]), ValueError, "3 channels"),
    (lambda: C.RGB_to_HSV([0.1, 0.2, 0.3, 0.4]), ValueError, "3 channels"),
    (lambda: C.CMYK_to_CMY([0.1, 0.2, 0.3]), ValueError, "4 channels"),
    (lambda: C.XYZ_to_xy([1.0, 2.0]), ValueError, "3 channels"),
    (lambda: C.RGB_to_HSV("red"), TypeError, "expected numbers"),
    (lambda: C.RGB_to_HSV([1 + 2j, 0, 0]), TypeError, "expected numbers"),
    (lambda: C.convert([0.1, 0.2, 0.3], "rgb", 5), TypeError, "colour model name"),
    (lambda: C.convert([0.1, 0.2, 0.3], None, "hsv"), TypeError, "colour model name"),
    (lambda: C.convert([0.1, 0.2, 0.3], "rgb", "lab2"), ValueError, "known: rgb"),
    (lambda: C.white_point(5), ValueError, "name such as 'D65'"),
    (lambda: C.white_point(object()), TypeError, "name such as 'D65'"),
    # found by tests/fuzz: 0-d input used to raise IndexError, a tiny step OverflowError
    (lambda: C.xyY_to_XYZ(0.0), ValueError, "3 channels"),
    (lambda: C.xy_to_XYZ([0.3]), ValueError, "2 channels"),
    (lambda: C.XYZ_to_Lab(1.0), ValueError, "3 channels"),
    (lambda: C.Lab_to_XYZ([50.0, 1.0]), ValueError, "3 channels"),
    (lambda: C.in_gamut(0.3, "sRGB"), ValueError, "2 channels"),
    (lambda: C.in_spectral_locus([0.3, 0.3, 0.3]), ValueError, "2 channels"),
    (lambda: C.wavelength_grid(0, 1, 5e-324), ValueError, "LIMITS"),
])
def test_refused_with_the_expected_shape_or_kind(call, error, says):
    with pytest.raises(error, match=says):
        call()


def test_integers_are_values_not_8_bit_codes():
    """Integer input is taken as the numbers it holds (documented): 1 is full
    intensity, as 1.0 is; 8-bit images are converted by the caller (/ 255)."""
    np.testing.assert_allclose(C.RGB_to_HSV([1, 0, 0]), C.RGB_to_HSV([1.0, 0.0, 0.0]))
    np.testing.assert_allclose(C.RGB_to_HSV(np.array([1, 0, 0], np.uint8)), [0.0, 1.0, 1.0])
