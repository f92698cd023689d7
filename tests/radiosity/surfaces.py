"""Surfaces for the radiosity tests: polygons as one-object surfaces, and closed boxes."""

import numpy as np

from shadelab.radiosity.patches import Surface


def surfaces_of(polys, rho=0.5, emission=0.0, names=None):
    """Surfaces from polygons (each (3|4, 3)), one object each."""
    out = []
    for k, p in enumerate(polys):
        r = np.broadcast_to(np.asarray(rho if np.ndim(rho) <= 1 else rho[k], dtype=float), (3,))
        e = np.broadcast_to(np.asarray(emission if np.ndim(emission) <= 1 else emission[k],
                                       dtype=float), (3,))
        out.append(Surface(np.asarray(p, dtype=float), r.copy(), e.copy(),
                           names[k] if names else f"s{k}", k))
    return out


def box_polys(size=(1.0, 1.5, 2.0), origin=(0.0, 0.0, 0.0), inward=True):
    """The six faces of an axis-aligned box as quads, wound to face in (or out)."""
    o = np.asarray(origin, dtype=float)
    sx, sy, sz = size
    c = o + 0.5 * np.array(size)
    P = lambda x, y, z: o + np.array([x, y, z])
    faces = [
        [P(0, 0, 0), P(sx, 0, 0), P(sx, 0, sz), P(0, 0, sz)],          # y = 0
        [P(0, sy, 0), P(0, sy, sz), P(sx, sy, sz), P(sx, sy, 0)],      # y = sy
        [P(0, 0, 0), P(0, 0, sz), P(0, sy, sz), P(0, sy, 0)],          # x = 0
        [P(sx, 0, 0), P(sx, sy, 0), P(sx, sy, sz), P(sx, 0, sz)],      # x = sx
        [P(0, 0, 0), P(0, sy, 0), P(sx, sy, 0), P(sx, 0, 0)],          # z = 0
        [P(0, 0, sz), P(sx, 0, sz), P(sx, sy, sz), P(0, sy, sz)],      # z = sz
    ]
    out = []
    for f in faces:
        f = np.array(f)
        n = np.cross(f[1] - f[0], f[2] - f[0])
        towards = np.dot(n, c - f.mean(axis=0)) > 0
        if towards != inward:
            f = f[::-1].copy()
        out.append(f)
    return out
