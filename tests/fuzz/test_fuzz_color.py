"""The colour API under junk: any shape, dtype or value gives a result of the
expected shape (finite where the input was) or a ValueError/TypeError; never an
IndexError, KeyError, AttributeError or a crash."""

from __future__ import annotations

import warnings

import numpy as np
from hypothesis import given
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from shadelab import color as C

from .strategies import FUZZ, NASTY_FLOATS, junk

THREE = ("RGB_to_HSV", "HSV_to_RGB", "RGB_to_HLS", "HLS_to_RGB", "RGB_to_CMY", "CMY_to_RGB",
         "CMY_to_CMYK", "RGB_to_YIQ", "YIQ_to_RGB", "XYZ_to_xyY", "xyY_to_XYZ", "XYZ_to_xy",
         "XYZ_to_Lab", "Lab_to_XYZ", "XYZ_to_LMS", "LMS_to_XYZ", "eotf_sRGB",
         "eotf_inverse_sRGB")
ALLOWED = (ValueError, TypeError)

dtypes = st.sampled_from([np.float64, np.float32, np.float16, np.int64, np.int8, np.uint8,
                          np.bool_, np.complex128, np.object_, np.str_])
shapes = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=5)


@st.composite
def arrays(draw):
    dtype = draw(dtypes)
    shape = draw(shapes)
    if dtype in (np.object_, np.str_):
        return np.array(draw(st.lists(junk, max_size=4)), dtype=object)
    if dtype == np.float64:
        return draw(hnp.arrays(dtype, shape, elements=st.sampled_from(NASTY_FLOATS)
                               | st.floats(-2, 2)))
    return draw(hnp.arrays(dtype, shape))


def _call(fn, *args, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            return fn(*args, **kw)
        except ALLOWED:
            return None


@FUZZ
@given(name=st.sampled_from(THREE), a=arrays() | junk)
def test_conversions_refuse_or_keep_the_shape(name, a):
    out = _call(getattr(C, name), a)
    if out is None:
        return
    out = np.asarray(out)
    x = np.asarray(a)
    if np.issubdtype(x.dtype, np.number) and x.ndim and np.all(np.isfinite(x)) \
            and not np.iscomplexobj(x):
        assert out.shape[:-1] == x.shape[:-1]


@FUZZ
@given(a=arrays() | junk, src=st.sampled_from(sorted(C.MODELS)) | junk,
       dst=st.sampled_from(sorted(C.MODELS)) | junk)
def test_convert_refuses_or_answers(a, src, dst):
    _call(C.convert, a, src, dst)


@FUZZ
@given(a=arrays() | junk, which=st.sampled_from(("dominant", "complementary", "purity",
                                                 "in_gamut", "in_locus", "white", "palette",
                                                 "quantize", "inhibition")))
def test_chromaticity_and_pictures_refuse_or_answer(a, which):
    fns = {"dominant": lambda: C.dominant_wavelength(a),
           "complementary": lambda: C.complementary_wavelength(a),
           "purity": lambda: C.excitation_purity(a),
           "in_gamut": lambda: C.in_gamut(a, [[0.64, 0.33], [0.3, 0.6], [0.15, 0.06]]),
           "in_locus": lambda: C.in_spectral_locus(a),
           "white": lambda: C.white_point(a),
           "palette": lambda: C.median_cut(a, 2),
           "quantize": lambda: C.quantize(a, 8),
           "inhibition": lambda: C.lateral_inhibition(a)}
    _call(fns[which])


@FUZZ
@given(start=st.sampled_from(NASTY_FLOATS) | st.integers(-10, 2000),
       stop=st.sampled_from(NASTY_FLOATS) | st.integers(-10, 2000),
       step=st.sampled_from(NASTY_FLOATS) | st.integers(-10, 100))
def test_wavelength_grids_refuse_or_answer(start, stop, step):
    out = _call(C.wavelength_grid, start, stop, step)
    if out is not None:
        assert np.all(np.isfinite(np.asarray(out)))
