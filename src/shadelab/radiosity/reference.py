"""Readable NumPy twins of the radiosity kernels, for tests and for reading.

* :func:`point_polygon` - the point-to-polygon edge sum, vectorised over points;
* :func:`polygon_polygon_quadrature` - the form-factor double area integral
  ``1/A_i \\iint cos t_i cos t_j / (pi r^2)`` by Gauss-Legendre on both
  polygons' bilinear maps (converges fast for patches that do not touch);
* :func:`point_form_factors` - the symmetrised point estimate times
  visibility, pair by pair, as :mod:`shadelab.radiosity.point` computes it;
* :func:`gauss_seidel` - the sweep written out.
"""

from __future__ import annotations

import numpy as np

from .visibility import visible_reference

__all__ = ["gauss_seidel", "point_form_factors", "point_polygon", "polygon_polygon_quadrature"]


def _clip(poly, n, d):
    """Sutherland-Hodgman: the part of ``poly`` (k, 3) with ``n . p >= d``."""
    out = []
    k = len(poly)
    for i in range(k):
        a, b = poly[i], poly[(i + 1) % k]
        da, db = a @ n - d, b @ n - d
        if da >= 0:
            out.append(a)
        if (da >= 0) != (db >= 0):
            out.append(a + (b - a) * da / (da - db))
    return np.array(out).reshape(-1, 3)


def point_polygon(x, n, poly):
    """F from differential areas at points x (m, 3) with normals n (m, 3) to one
    polygon (k, 3) wound counter-clockwise about its front normal, (m,)."""
    x = np.atleast_2d(np.asarray(x, dtype=np.float64))
    n = np.broadcast_to(np.asarray(n, dtype=np.float64), x.shape)
    poly = np.asarray(poly, dtype=np.float64)
    pn = np.cross(poly[1] - poly[0], poly[2] - poly[0])
    if len(poly) == 4:
        pn = pn + np.cross(poly[2] - poly[0], poly[3] - poly[0])
    pn = pn / np.linalg.norm(pn)
    out = np.zeros(len(x))
    for i in range(len(x)):
        if pn @ (x[i] - poly[0]) <= 1e-12:
            continue                            # behind (or in) the polygon's plane
        q = _clip(poly, n[i], n[i] @ x[i])     # the part in front of the point
        if len(q) < 3:
            continue
        R = q - x[i]
        R1 = np.roll(R, -1, axis=0)
        c = np.cross(R, R1)
        lc = np.linalg.norm(c, axis=1)
        ok = lc > 0
        gamma = np.arctan2(lc[ok], np.einsum("ij,ij->i", R[ok], R1[ok]))
        out[i] = max(0.0, -np.sum(gamma * (c[ok] @ n[i]) / lc[ok]) / (2 * np.pi))
    return out


def _gauss_points(poly, order):
    g, w = np.polynomial.legendre.leggauss(order)
    t = 0.5 * (g + 1)
    wt = 0.5 * w
    U, V = np.meshgrid(t, t, indexing="ij")
    W = np.outer(wt, wt)
    p = np.asarray(poly, dtype=np.float64)
    if len(p) == 3:
        p = np.vstack([p, p[2:3]])
    u, v = U.reshape(-1, 1), V.reshape(-1, 1)
    P = (1 - u) * (1 - v) * p[0] + u * (1 - v) * p[1] + u * v * p[2] + (1 - u) * v * p[3]
    pu = (1 - v) * (p[1] - p[0]) + v * (p[2] - p[3])
    pv = (1 - u) * (p[3] - p[0]) + u * (p[2] - p[1])
    c = np.cross(pu, pv)
    J = np.linalg.norm(c, axis=1)
    nrm = c[0] / np.linalg.norm(c[0])
    return P, W.reshape(-1) * J, nrm


def polygon_polygon_quadrature(pi, pj, order: int = 24) -> float:
    """F_ij by Gauss-Legendre (order x order on each polygon) of the kernel
    ``max(cos t_i, 0) max(cos t_j, 0) / (pi r^2)``, no occlusion."""
    Xi, wi, ni = _gauss_points(pi, order)
    Xj, wj, nj = _gauss_points(pj, order)
    D = Xj[None, :, :] - Xi[:, None, :]
    r2 = np.einsum("abk,abk->ab", D, D)
    ci = np.maximum(D @ ni, 0.0)
    cj = np.maximum(-(D @ nj), 0.0)
    K = ci * cj / (np.pi * r2 * r2)
    return float(wi @ K @ wj / wi.sum())


def point_form_factors(patches, tri_vertices=None, offset: float = 0.0) -> np.ndarray:
    """The point estimate of :func:`shadelab.radiosity.point.point_form_factors`
    (one visibility segment between the patches' bilinear midpoints, the mean
    of their four stored vertices), pair by pair in NumPy.
    ``tri_vertices`` (m, 3, 3) are the occluders (None: no occlusion)."""
    n = len(patches)
    F = np.zeros((n, n))
    polys = [patches.verts[i, :patches.nverts[i]] for i in range(n)]
    for i in range(n):
        for j in range(i + 1, n):
            fij = point_polygon(patches.centroid[i], patches.normal[i], polys[j])[0]
            fji = point_polygon(patches.centroid[j], patches.normal[j], polys[i])[0]
            G = 0.5 * (patches.area[i] * fij + patches.area[j] * fji)
            if G <= 0:
                continue
            if tri_vertices is not None:
                a = patches.verts[i].mean(axis=0) + offset * patches.normal[i]
                b = patches.verts[j].mean(axis=0) + offset * patches.normal[j]
                G *= float(visible_reference(tri_vertices, a, b)[0])
            F[i, j] = G / patches.area[i]
            F[j, i] = G / patches.area[j]
    return F


def gauss_seidel(F, rho, E, sweeps: int):
    """``sweeps`` Gauss-Seidel sweeps from B = E, row by row."""
    B = np.array(E, dtype=np.float64)
    for _ in range(sweeps):
        for i in range(len(B)):
            B[i] = E[i] + rho[i] * (F[i] @ B)
    return B
