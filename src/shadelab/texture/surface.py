"""A material's per-point maps (MTL ``map_Ks``, ``map_Ns``, ``map_Ke``, ``map_d``) as
per-point inputs of the one illumination model.

The maps do not change the lighting formula: they change the material it reads.
Each lit point (a pixel under Phong shading, a ray hit in the ray tracer) gets
its own material row (``lighting.packing`` layout), the material's row with

- ``specular``  x the ``map_Ks`` texel's RGB (``k_s O_s`` per point),
- ``shininess`` x the ``map_Ns`` texel's first channel (a multiplier of ``Ns``,
  as Blender's and three.js's MTL importers read it: a white map leaves ``Ns``),
- ``emission``  x the ``map_Ke`` texel's RGB (emission is then part of the primary
  colour, which ``map_Kd`` modulates, exactly as a scalar ``Ke`` is),

and ``map_d`` gives the point an opacity: the texel's alpha where the image has an
alpha channel, else its luminance (Rec. 709 weights), times the material's ``d``.

This module is the NumPy reference; the ray tracer's kernel does the same per hit
(``raytrace/kernels.py``), tested equal through their pictures.
"""

from __future__ import annotations

import numpy as np

from ..lighting.packing import M_EMI, M_SHINE, M_SPE
from .image import Texture

__all__ = ["LUMA", "SURFACE_MAPS", "has_alpha", "map_alpha", "surface_rows"]

SURFACE_MAPS = ("map_Ks", "map_Ns", "map_Ke", "map_d")
"""The maps that change the material row (or the opacity) per point."""
LUMA = (0.2126, 0.7152, 0.0722)
"""Luminance weights of linear RGB (Rec. 709) for a ``map_d`` without alpha."""
_ALPHA_FORMATS = ("ALPHA", "LUMINANCE_ALPHA", "INTENSITY", "RGBA")


def has_alpha(tex: Texture) -> bool:
    """Whether the texture's base level has an alpha channel (its format's)."""
    fmt = tex.level_formats[tex.base_level] if tex.level_formats else tex.format
    return (fmt or tex.format) in _ALPHA_FORMATS


def map_alpha(texel: np.ndarray, alpha_channel: bool) -> np.ndarray:
    """Opacity (k,) in [0, 1] from filtered texels (k, 4) of a ``map_d``: the alpha
    channel, or with ``alpha_channel`` False the luminance of RGB."""
    texel = np.asarray(texel, np.float64)
    if alpha_channel:
        a = texel[:, 3]
    else:
        a = texel[:, 0] * LUMA[0] + texel[:, 1] * LUMA[1] + texel[:, 2] * LUMA[2]
    return np.clip(a, 0.0, 1.0)


def surface_rows(rows: np.ndarray, ks: np.ndarray | None = None, ns: np.ndarray | None = None,
                 ke: np.ndarray | None = None) -> np.ndarray:
    """Per-point material rows (k, MATERIAL_WIDTH) float64: ``rows`` (k, W), each
    point's material, with the specular colour times ``ks`` (k, 3), the shininess
    times ``ns`` (k,) and the emission times ``ke`` (k, 3) (each None: unchanged).
    Returns a new C-contiguous array."""
    out = np.array(rows, np.float64, order="C")
    if ks is not None:
        out[:, M_SPE:M_SPE + 3] *= ks
    if ns is not None:
        out[:, M_SHINE] *= ns
    if ke is not None:
        out[:, M_EMI:M_EMI + 3] *= ke
    return out
