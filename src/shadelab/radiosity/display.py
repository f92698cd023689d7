"""Showing a radiosity solution: patch values, vertex averages, the rasterizer.

Radiosity gives one value per patch. The lecture draws it with flat shading
("once the patch colours are determined, render using a flat shading model")
and allows Gouraud: for that each vertex takes the area-weighted average of
the patches around it (:func:`vertex_radiosity`), and the rasterizer
interpolates. No lighting happens here: the colours go through the
pipeline unlit (``shadelab.raster.pipeline.draw`` with lighting off and no
overflow clamp), linear and perspective-correct, and are encoded for the display (exposure, then
sRGB) per pixel afterwards.
"""

from __future__ import annotations

import numpy as np

from ..image import Image
from ..lighting.packing import pack_atmosphere, pack_model
from ..raster.pipeline import FLAT, GOURAUD, DrawState, Framebuffer, Geometry, draw as draw_pipeline
from ..raster.transform import affine_points, to_clip
from ..scene.lightmodel import LightModel

__all__ = ["SHADINGS", "auto_exposure", "draw", "encode", "vertex_radiosity"]

SHADINGS = ("flat", "gouraud")
LUMA = np.array([0.2126, 0.7152, 0.0722])     # Rec. 709 / sRGB luminance weights


def vertex_radiosity(patches, B) -> np.ndarray:
    """Per shared vertex, the area-weighted mean of the patches that meet there,
    (V, 3). A vertex on one patch only keeps that patch's value."""
    B = np.asarray(B, dtype=np.float64).reshape(-1, 3)
    V = len(patches.vertices)
    acc = np.zeros((V, 3))
    w = np.zeros(V)
    for k in range(4):
        # a triangle's repeated corner must count once
        use = np.ones(len(patches), bool) if k < 3 else patches.nverts == 4
        idx = patches.corners[use, k]
        a = patches.area[use]
        np.add.at(acc, idx, B[use] * a[:, None])
        np.add.at(w, idx, a)
    return acc / np.where(w > 0, w, 1.0)[:, None]


def auto_exposure(patches, B, key: float = 0.85, percentile: float = 97.0) -> float:
    """A scale for display: the ``percentile`` (by area) of the non-emitting
    patches' largest channel maps to ``key``. 1 if nothing is lit."""
    B = np.asarray(B, dtype=np.float64).reshape(-1, 3)
    lit = patches.emission.max(axis=1) <= 0
    if not lit.any():
        lit = np.ones(len(B), bool)
    v = B[lit].max(axis=1)
    a = patches.area[lit]
    order = np.argsort(v)
    cum = np.cumsum(a[order]) / a.sum()
    top = v[order][min(len(v) - 1, int(np.searchsorted(cum, percentile / 100.0)))]
    return float(key / top) if top > 0 else 1.0


def encode(linear, exposure: float = 1.0, transfer: str = "srgb") -> np.ndarray:
    """Scale, clip to [0, 1] and encode for display ("srgb" or "linear")."""
    x = np.clip(np.asarray(linear, dtype=np.float64) * exposure, 0.0, 1.0)
    if transfer == "linear":
        return x.astype(np.float32)
    if transfer != "srgb":
        raise ValueError(f"transfer: expected 'srgb' or 'linear', got {transfer!r}")
    from ..color.rgb import eotf_inverse_sRGB
    return np.asarray(eotf_inverse_sRGB(x), dtype=np.float32)


def _unlit_state(shading):
    """Colours drawn as they are: no lighting, no clamp (values above 1 are exposed later)."""
    model = pack_model(LightModel(overflow="none"), global_ambient=(0.0, 0.0, 0.0))
    return DrawState(lighting=False, model=model, atm=pack_atmosphere(None),
                     shade=FLAT if shading == "flat" else GOURAUD)


def draw(patches, B, camera, width: int = 512, height: int = 512, shading: str = "gouraud",
         exposure: float | None = None, transfer: str = "srgb", background=(0.0, 0.0, 0.0),
         vertex_values=None) -> Image:
    """Draw patch radiosities ``B`` (n, 3) from ``camera`` with the rasterizer.

    shading : "flat" (each patch its own value) or "gouraud" (vertex averages
        interpolated across the patches). ``exposure`` defaults to
        :func:`auto_exposure`; ``vertex_values`` overrides the averages.
    """
    if shading not in SHADINGS:
        raise ValueError(f"shading: expected 'flat' or 'gouraud', got {shading!r}")
    width, height = int(width), int(height)
    B = np.asarray(B, dtype=np.float64).reshape(-1, 3)
    if exposure is None:
        exposure = auto_exposure(patches, B)
    if shading == "flat":
        tri, owner = patches.polygon_triangles()
        P = tri.reshape(-1, 3)
        faces = np.arange(len(P)).reshape(-1, 3)
        colors = np.repeat(B[owner], 3, axis=0)
    else:
        faces, owner = patches.triangles()
        P = patches.vertices
        colors = (vertex_radiosity(patches, B) if vertex_values is None
                  else np.asarray(vertex_values))
    view = camera.view_matrix()
    proj = camera.projection_matrix(width / height)
    P_eye = affine_points(view, P)
    n = len(P_eye)
    C = np.ones((n, 4), np.float32)
    C[:, :3] = colors * exposure
    fb = Framebuffer(width, height)
    faces = np.ascontiguousarray(faces, np.int64)
    geo = Geometry(np.ascontiguousarray(P_eye, np.float32), np.zeros((n, 3), np.float32),
                   to_clip(proj, P_eye), C, np.zeros(n, np.int32), faces, faces[:, 2].copy())
    draw_pipeline(fb, geo, _unlit_state(shading))
    color, buffers = fb.color, fb.vis
    covered = buffers.tri >= 0
    out = encode(color, 1.0, transfer)
    bg = encode(np.asarray(background, dtype=np.float64), 1.0, transfer)
    out[~covered] = bg
    return Image(out[::-1].copy(), buffers.depth[::-1].copy(), covered[::-1].copy(),
                 info={"triangles": len(faces), "shading": shading, "exposure": exposure})
