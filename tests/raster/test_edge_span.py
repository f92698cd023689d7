"""The row spans of the rasterizer: found from the edge values, equal to testing
every pixel of the row (the integer inside test ``w - j * s >= 0``)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab.raster.kernels import _edge_span, _recip

# edge values and steps of the size a 16k-pixel frame with 8 subpixel bits gives
BIG = 1 << 46


@settings(max_examples=400, deadline=None)
@given(w=st.integers(-BIG, BIG), s=st.integers(-(1 << 23), 1 << 23), n=st.integers(0, 300))
def test_span_is_the_set_of_inside_steps(w, s, n):
    j = np.arange(n + 1, dtype=object)
    inside = [int(k) for k in j if w - int(k) * s >= 0]
    lo, hi = _edge_span(w, s, _recip(s), 0, n)
    got = list(range(lo, hi + 1))
    assert got == inside            # an edge's inside is one run of steps


@given(w=st.integers(-1000, 1000), s=st.integers(-50, 50))
def test_near_the_boundary(w, s):
    """Values where the float guess w / s lands on or next to an integer."""
    for ww in (w * max(abs(s), 1), w * max(abs(s), 1) - 1, w * max(abs(s), 1) + 1):
        lo, hi = _edge_span(ww, s, _recip(s), 0, 2000)
        inside = [k for k in range(2001) if ww - k * s >= 0]
        assert list(range(lo, hi + 1)) == inside
