"""Mirror reflection, Snell refraction and Fresnel reflectance, one ray at a time.

These are the only optics the ray tracer adds to the illumination model:
where a ray goes after a surface, and what fraction goes each way. All are
plain Numba functions, callable from Python too (the tests do).

Conventions: ``d`` is the unit incoming direction, ``n`` the unit normal on
the side the ray comes from (``d . n < 0``), ``eta = n_1 / n_2`` the ratio of
the index the ray leaves to the index it enters.
"""

from __future__ import annotations

import math

from ..jit import kernel

__all__ = ["critical_angle", "fresnel_dielectric", "reflect", "refract", "schlick"]


@kernel(inline=True)
def reflect(dx, dy, dz, nx, ny, nz):
    """``R = d - 2 (d . n) n``: the mirror direction."""
    k = 2.0 * (dx * nx + dy * ny + dz * nz)
    return dx - k * nx, dy - k * ny, dz - k * nz


@kernel(inline=True)
def refract(dx, dy, dz, nx, ny, nz, eta):
    """Snell's law ``n_1 sin(theta_1) = n_2 sin(theta_2)`` in vector form.

    Returns ``(ok, tx, ty, tz)``: ``ok`` False under total internal
    reflection (``sin(theta_2) > 1``), else the unit transmitted direction
    ``T = eta d + (eta cos_1 - cos_2) n`` with ``cos_1 = -d . n``.
    """
    cos1 = -(dx * nx + dy * ny + dz * nz)
    sin2_sq = eta * eta * (1.0 - cos1 * cos1)
    if sin2_sq > 1.0:
        return False, 0.0, 0.0, 0.0
    cos2 = math.sqrt(1.0 - sin2_sq)
    k = eta * cos1 - cos2
    return True, eta * dx + k * nx, eta * dy + k * ny, eta * dz + k * nz


@kernel(inline=True)
def fresnel_dielectric(cos1, eta):
    """Unpolarised Fresnel reflectance of a smooth dielectric boundary:
    the mean of ``R_s`` and ``R_p`` (1 under total internal reflection)."""
    cos1 = min(max(cos1, 0.0), 1.0)
    sin2_sq = eta * eta * (1.0 - cos1 * cos1)
    if sin2_sq >= 1.0:
        return 1.0
    cos2 = math.sqrt(1.0 - sin2_sq)
    rs = (eta * cos1 - cos2) / (eta * cos1 + cos2)
    rp = (cos1 - eta * cos2) / (cos1 + eta * cos2)
    return 0.5 * (rs * rs + rp * rp)


@kernel(inline=True)
def schlick(cos1, f0):
    """Schlick's approximation ``F0 + (1 - F0) (1 - cos)^5``: a reflectance
    ``f0`` at normal incidence rising to 1 at grazing."""
    c = 1.0 - min(max(cos1, 0.0), 1.0)
    c2 = c * c
    return f0 + (1.0 - f0) * c2 * c2 * c


def critical_angle(n1: float, n2: float) -> float:
    """The angle of incidence (radians) past which light going from index
    ``n1`` into ``n2 < n1`` is totally reflected: ``asin(n2 / n1)``."""
    if n2 >= n1:
        return math.pi / 2
    return math.asin(n2 / n1)
