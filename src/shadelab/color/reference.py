"""NumPy reference implementations of the hot colour conversions.

Each function here has a Numba twin of the same name and signature in
:mod:`shadelab.color.kernels`; the public functions in
:mod:`shadelab.color.models` and :mod:`shadelab.color.tristimulus` pick one
by input size, and the tests check that the two agree.  This file is the
one to read: the formulas are those of Python's ``colorsys`` (which follows
Smith 1978 and Foley & van Dam), with hue in degrees.

All functions take ``(N, 3)`` float arrays (float32 or float64), compute in
float64 like the kernels, and return a new ``(N, 3)`` array of the input dtype.

Conventions (shared with the kernels):

* achromatic pixels (max = min) have H = 0 and S = 0;
* hue is in [0, 360); on the way back any hue is taken modulo 360;
* inputs are not clipped: components outside [0, 1] go through the same
  formulas, except that a saturation whose denominator is 0 is 0;
* a pixel with any NaN or infinite component gives NaN in all three outputs.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "RGB_to_HSV",
    "HSV_to_RGB",
    "RGB_to_HLS",
    "HLS_to_RGB",
    "apply_matrix3",
    "weighted_sums",
]


def _hue(R, G, B, maxc, delta, chromatic):
    """Hue in degrees [0, 360) from the position of the largest component."""
    safe = np.where(chromatic, delta, 1)
    rc = (maxc - R) / safe
    gc = (maxc - G) / safe
    bc = (maxc - B) / safe
    h = np.where(R == maxc, bc - gc, np.where(G == maxc, 2 + rc - bc, 4 + gc - rc))
    h = h / 6
    h = h - np.floor(h)
    H = h * 360
    H = np.where(H >= 360, H - 360, H)
    return np.where(chromatic, H, 0)


def _finish(out, RGB):
    out[~np.isfinite(RGB).all(axis=-1)] = np.nan
    return out


def RGB_to_HSV(RGB: np.ndarray) -> np.ndarray:
    """(N, 3) RGB -> (N, 3) HSV; V = max, S = (max - min) / max."""
    R, G, B = RGB.astype(np.float64, copy=False).T
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        maxc = np.maximum(np.maximum(R, G), B)
        minc = np.minimum(np.minimum(R, G), B)
        delta = maxc - minc
        chromatic = delta > 0
        has_s = chromatic & (maxc != 0)
        S = np.where(has_s, delta / np.where(has_s, maxc, 1), 0)
        H = _hue(R, G, B, maxc, delta, chromatic)
        out = np.stack([H, S, maxc], axis=-1).astype(RGB.dtype, copy=False)
    return _finish(out, RGB)


def HSV_to_RGB(HSV: np.ndarray) -> np.ndarray:
    """(N, 3) HSV -> (N, 3) RGB, the hexcone sector by sector."""
    H, S, V = HSV.astype(np.float64, copy=False).T
    with np.errstate(invalid="ignore", over="ignore"):
        h = H / 360
        h = (h - np.floor(h)) * 6
        i = np.floor(h)
        f = h - i
        i = np.where(np.isfinite(i), i, 0).astype(np.int64) % 6
        p = V * (1 - S)
        q = V * (1 - S * f)
        t = V * (1 - S * (1 - f))
        table = np.stack(
            [
                np.stack([V, t, p], axis=-1),
                np.stack([q, V, p], axis=-1),
                np.stack([p, V, t], axis=-1),
                np.stack([p, q, V], axis=-1),
                np.stack([t, p, V], axis=-1),
                np.stack([V, p, q], axis=-1),
            ]
        )
        out = table[i, np.arange(len(i))].astype(HSV.dtype, copy=False)
    return _finish(out, HSV)


def RGB_to_HLS(RGB: np.ndarray) -> np.ndarray:
    """(N, 3) RGB -> (N, 3) HLS; L = (max + min) / 2, S relative to the double hexcone."""
    R, G, B = RGB.astype(np.float64, copy=False).T
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        maxc = np.maximum(np.maximum(R, G), B)
        minc = np.minimum(np.minimum(R, G), B)
        delta = maxc - minc
        total = maxc + minc
        L = total / 2
        chromatic = delta > 0
        denominator = np.where(L <= 0.5, total, 2 - maxc - minc)
        has_s = chromatic & (denominator != 0)
        S = np.where(has_s, delta / np.where(has_s, denominator, 1), 0)
        H = _hue(R, G, B, maxc, delta, chromatic)
        out = np.stack([H, L, S], axis=-1).astype(RGB.dtype, copy=False)
    return _finish(out, RGB)


def _hls_channel(m1, m2, hue):
    hue = hue - np.floor(hue)
    return np.where(
        hue < 1 / 6,
        m1 + (m2 - m1) * hue * 6,
        np.where(hue < 0.5, m2, np.where(hue < 2 / 3, m1 + (m2 - m1) * (2 / 3 - hue) * 6, m1)),
    )


def HLS_to_RGB(HLS: np.ndarray) -> np.ndarray:
    """(N, 3) HLS -> (N, 3) RGB."""
    H, L, S = HLS.astype(np.float64, copy=False).T
    with np.errstate(invalid="ignore", over="ignore"):
        h = H / 360
        h = h - np.floor(h)
        m2 = np.where(L <= 0.5, L * (1 + S), L + S - L * S)
        m1 = 2 * L - m2
        out = np.stack(
            [
                _hls_channel(m1, m2, h + 1 / 3),
                _hls_channel(m1, m2, h),
                _hls_channel(m1, m2, h - 1 / 3),
            ],
            axis=-1,
        ).astype(HLS.dtype, copy=False)
    return _finish(out, HLS)


def apply_matrix3(a: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """(N, 3) -> (N, 3): ``matrix @ a[i]`` for every row."""
    return (a.astype(np.float64, copy=False) @ matrix.T).astype(a.dtype, copy=False)


def weighted_sums(values: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """(N, n) spectra, (n, 3) weights -> (N, 3) float64 sums ``values @ weights``."""
    return values @ weights.astype(np.float64)
