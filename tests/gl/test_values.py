"""The scalar argument conversions of immediate-mode calls against NumPy's."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab.gl.api.values import finite, finite_scalar, round_f32

EDGES = [3.4028235e38, 3.4028235677973366e38, 3.4028236e38, 1e39, -1e39, math.inf, -math.inf,
         1.4e-45, 7.006e-46, 7e-46, -1e-46, 0.0, -0.0, 1.0 + 2.0 ** -24, 1.0 + 3 * 2.0 ** -24]


def _same(a, b):
    return (a == b and math.copysign(1.0, a) == math.copysign(1.0, b)) or (a != a and b != b)


@settings(max_examples=300)
@given(st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(EDGES))
def test_round_f32_is_numpys_float32_rounding(x):
    with np.errstate(over="ignore"):
        want = float(np.float32(x))
    assert _same(round_f32(x), want), (x, round_f32(x), want)


@settings(max_examples=300)
@given(st.floats(allow_nan=True, allow_infinity=True) | st.sampled_from(EDGES))
def test_finite_scalar_is_finite_of_one_value(x):
    assert _same(finite_scalar(x), float(finite([x])[0]))
