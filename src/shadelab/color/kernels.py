"""Numba kernels for the hot colour conversions.

Twins of :mod:`shadelab.color.reference` (same formulas, same conventions,
see there), written pixel by pixel over a range ``lo <= n < hi`` of pixels and run as
``f(n_pixels, ...)`` on threads (:func:`shadelab.jit.threaded`).  They
write into a caller-provided ``out`` array so the public wrappers control
allocation and dtype.  Compiled lazily on first use and cached on disk.
"""

from __future__ import annotations

import math

import numpy as np
from ..jit import kernel, threaded

__all__ = [
    "RGB_to_HSV",
    "HSV_to_RGB",
    "RGB_to_HLS",
    "HLS_to_RGB",
    "apply_matrix3",
    "weighted_sums",
]


@kernel(inline=True)
def _hue(r, g, b, maxc, delta):
    rc = (maxc - r) / delta
    gc = (maxc - g) / delta
    bc = (maxc - b) / delta
    if r == maxc:
        h = bc - gc
    elif g == maxc:
        h = 2.0 + rc - bc
    else:
        h = 4.0 + gc - rc
    h = h / 6.0
    h = h - math.floor(h)
    hue = h * 360.0
    if hue >= 360.0:
        hue -= 360.0
    return hue


@kernel(inline=True)
def _finite3(a, b, c):
    return math.isfinite(a) and math.isfinite(b) and math.isfinite(c)


@threaded
def RGB_to_HSV(lo, hi, RGB, out):
    """(N, 3) RGB -> out (N, 3) HSV, H in degrees."""
    for n in range(lo, hi):
        r = np.float64(RGB[n, 0])
        g = np.float64(RGB[n, 1])
        b = np.float64(RGB[n, 2])
        if not _finite3(r, g, b):
            out[n, 0] = np.nan
            out[n, 1] = np.nan
            out[n, 2] = np.nan
            continue
        maxc = max(r, g, b)
        minc = min(r, g, b)
        delta = maxc - minc
        h = 0.0
        s = 0.0
        if delta > 0.0:
            if maxc != 0.0:
                s = delta / maxc
            h = _hue(r, g, b, maxc, delta)
        out[n, 0] = h
        out[n, 1] = s
        out[n, 2] = maxc


@threaded
def HSV_to_RGB(lo, hi, HSV, out):
    """(N, 3) HSV, H in degrees (any value, taken mod 360) -> out (N, 3) RGB."""
    for n in range(lo, hi):
        hue = np.float64(HSV[n, 0])
        s = np.float64(HSV[n, 1])
        v = np.float64(HSV[n, 2])
        if not _finite3(hue, s, v):
            out[n, 0] = np.nan
            out[n, 1] = np.nan
            out[n, 2] = np.nan
            continue
        h = hue / 360.0
        h = (h - math.floor(h)) * 6.0
        fi = math.floor(h)
        f = h - fi
        i = int(fi) % 6
        p = v * (1.0 - s)
        q = v * (1.0 - s * f)
        t = v * (1.0 - s * (1.0 - f))
        if i == 0:
            r, g, b = v, t, p
        elif i == 1:
            r, g, b = q, v, p
        elif i == 2:
            r, g, b = p, v, t
        elif i == 3:
            r, g, b = p, q, v
        elif i == 4:
            r, g, b = t, p, v
        else:
            r, g, b = v, p, q
        out[n, 0] = r
        out[n, 1] = g
        out[n, 2] = b


@threaded
def RGB_to_HLS(lo, hi, RGB, out):
    """(N, 3) RGB -> out (N, 3) HLS, H in degrees."""
    for n in range(lo, hi):
        r = np.float64(RGB[n, 0])
        g = np.float64(RGB[n, 1])
        b = np.float64(RGB[n, 2])
        if not _finite3(r, g, b):
            out[n, 0] = np.nan
            out[n, 1] = np.nan
            out[n, 2] = np.nan
            continue
        maxc = max(r, g, b)
        minc = min(r, g, b)
        delta = maxc - minc
        total = maxc + minc
        lightness = total / 2.0
        h = 0.0
        s = 0.0
        if delta > 0.0:
            if lightness <= 0.5:
                denominator = total
            else:
                denominator = 2.0 - maxc - minc
            if denominator != 0.0:
                s = delta / denominator
            h = _hue(r, g, b, maxc, delta)
        out[n, 0] = h
        out[n, 1] = lightness
        out[n, 2] = s


@kernel(inline=True)
def _hls_channel(m1, m2, hue):
    hue = hue - math.floor(hue)
    if hue < 1.0 / 6.0:
        return m1 + (m2 - m1) * hue * 6.0
    if hue < 0.5:
        return m2
    if hue < 2.0 / 3.0:
        return m1 + (m2 - m1) * (2.0 / 3.0 - hue) * 6.0
    return m1


@threaded
def HLS_to_RGB(lo, hi, HLS, out):
    """(N, 3) HLS, H in degrees (any value, taken mod 360) -> out (N, 3) RGB."""
    for n in range(lo, hi):
        hue = np.float64(HLS[n, 0])
        lightness = np.float64(HLS[n, 1])
        s = np.float64(HLS[n, 2])
        if not _finite3(hue, lightness, s):
            out[n, 0] = np.nan
            out[n, 1] = np.nan
            out[n, 2] = np.nan
            continue
        h = hue / 360.0
        h = h - math.floor(h)
        if lightness <= 0.5:
            m2 = lightness * (1.0 + s)
        else:
            m2 = lightness + s - lightness * s
        m1 = 2.0 * lightness - m2
        out[n, 0] = _hls_channel(m1, m2, h + 1.0 / 3.0)
        out[n, 1] = _hls_channel(m1, m2, h)
        out[n, 2] = _hls_channel(m1, m2, h - 1.0 / 3.0)


@threaded
def apply_matrix3(lo, hi, a, matrix, out):
    """(N, 3) a, (3, 3) matrix -> out (N, 3) = matrix @ a[n]."""
    m00, m01, m02 = matrix[0, 0], matrix[0, 1], matrix[0, 2]
    m10, m11, m12 = matrix[1, 0], matrix[1, 1], matrix[1, 2]
    m20, m21, m22 = matrix[2, 0], matrix[2, 1], matrix[2, 2]
    for n in range(lo, hi):
        x = np.float64(a[n, 0])
        y = np.float64(a[n, 1])
        z = np.float64(a[n, 2])
        out[n, 0] = m00 * x + m01 * y + m02 * z
        out[n, 1] = m10 * x + m11 * y + m12 * z
        out[n, 2] = m20 * x + m21 * y + m22 * z


@threaded
def weighted_sums(lo, hi, values, weights, out):
    """(N, n) spectra, (n, 3) float64 weights -> out (N, 3) float64 = values @ weights."""
    count = values.shape[1]
    for n in range(lo, hi):
        x = 0.0
        y = 0.0
        z = 0.0
        for j in range(count):
            v = np.float64(values[n, j])
            x += v * weights[j, 0]
            y += v * weights[j, 1]
            z += v * weights[j, 2]
        out[n, 0] = x
        out[n, 1] = y
        out[n, 2] = z
