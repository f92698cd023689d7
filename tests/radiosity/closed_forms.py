"""Closed-form form factors from the catalogue (Howell, "A Catalog of Radiation
Heat Transfer Configuration Factors"; Siegel & Howell, "Thermal Radiation Heat
Transfer", appendix C), the oracles for the form-factor tests."""

import math

import numpy as np


def parallel_rectangles(a, b, c):
    """Two directly opposed, parallel a x b rectangles a distance c apart (C-11)."""
    X, Y = a / c, b / c
    t = (0.5 * math.log((1 + X * X) * (1 + Y * Y) / (1 + X * X + Y * Y))
         + X * math.sqrt(1 + Y * Y) * math.atan(X / math.sqrt(1 + Y * Y))
         + Y * math.sqrt(1 + X * X) * math.atan(Y / math.sqrt(1 + X * X))
         - X * math.atan(X) - Y * math.atan(Y))
    return 2.0 / (math.pi * X * Y) * t


def perpendicular_rectangles(l, w, h):
    """From rectangle 1 (l x w) to rectangle 2 (l x h), perpendicular, sharing the
    edge of length l (C-14)."""
    W, H = w / l, h / l
    A = (1 + W * W) * (1 + H * H) / (1 + W * W + H * H)
    B = (W * W * (1 + W * W + H * H) / ((1 + W * W) * (W * W + H * H))) ** (W * W)
    C = (H * H * (1 + H * H + W * W) / ((1 + H * H) * (H * H + W * W))) ** (H * H)
    s = math.sqrt(H * H + W * W)
    return (W * math.atan(1 / W) + H * math.atan(1 / H) - s * math.atan(1 / s)
            + 0.25 * math.log(A * B * C)) / (math.pi * W)


def coaxial_discs(r1, r2, h):
    """From a disc of radius r1 to a coaxial parallel disc of radius r2 at distance h (C-41)."""
    R1, R2 = r1 / h, r2 / h
    X = 1 + (1 + R2 * R2) / (R1 * R1)
    return 0.5 * (X - math.sqrt(X * X - 4 * (R2 / R1) ** 2))


def point_to_disc(r, h, a=0.0):
    """From a differential area to a parallel disc of radius r at height h, the
    area element offset a from the disc's axis (B-13; a = 0 gives r^2/(h^2+r^2))."""
    if a == 0.0:
        return r * r / (h * h + r * r)
    H, R = h / a, r / a
    return 0.5 * (1 - (1 + H * H - R * R) / math.sqrt((1 + H * H + R * R) ** 2 - 4 * R * R))


def rect(origin, u, v):
    """A rectangle origin, origin+u, origin+u+v, origin+v as (4, 3)."""
    o, u, v = (np.asarray(x, dtype=np.float64) for x in (origin, u, v))
    return np.array([o, o + u, o + u + v, o + v])
