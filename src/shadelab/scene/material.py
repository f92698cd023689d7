"""Surface materials: the lecture's coefficients and OpenGL's colours, one object.

The lecture writes the ambient, diffuse and specular reflectances as a scalar
coefficient times a colour, ``k_a O_d``, ``k_d O_d`` and ``k_s O_s``; OpenGL
stores their products directly (``GL_AMBIENT``, ``GL_DIFFUSE``,
``GL_SPECULAR``). :class:`Material` stores the products, and
:meth:`Material.from_coefficients` builds one from ``k`` and ``O`` separately.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from ..texture.image import Texture

__all__ = ["COLOR_MATERIAL", "MAPS", "Material", "as_rgb", "as_map"]

MAPS = ("map_Kd", "map_Ks", "map_Ns", "map_d", "map_bump", "map_normal", "map_Ke")
"""The texture maps a material may carry (MTL's names; ``map_normal`` is MTL's ``norm``)."""

# glColorMaterial's modes: which reflectance a mesh's per-vertex colours replace
COLOR_MATERIAL = ("none", "ambient", "diffuse", "ambient_and_diffuse", "specular", "emission")


def as_rgb(value: float | ArrayLike, name: str = "colour") -> tuple[float, float, float]:
    """Turn a scalar grey or an RGB(A) sequence into an RGB tuple of floats.

    A scalar ``g`` means ``(g, g, g)``; a 4-vector drops its alpha.
    Raises ``ValueError`` naming ``name`` for anything else or for non-finite values.
    """
    a = np.asarray(value, dtype=np.float64).reshape(-1)
    if a.size == 1:
        a = np.repeat(a, 3)
    elif a.size == 4:
        a = a[:3]
    if a.size != 3:
        raise ValueError(f"{name}: expected a number or 3 numbers (RGB), got {value!r}")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: expected finite numbers, got {value!r}")
    return (float(a[0]), float(a[1]), float(a[2]))


def as_map(value: Texture | str | Path | ArrayLike | None, name: str = "map",
           base_dir: str | Path | None = None) -> Texture | None:
    """A material map as a :class:`~shadelab.texture.Texture`.

    ``value`` : None; a Texture (kept as it is); an image file path (PNG, JPEG...,
    relative to ``base_dir`` if given), read 8-bit with its top row at t = 1 and a
    trilinear mipmap chain (``LINEAR_MIPMAP_LINEAR``, ``REPEAT``); or an array
    (h, w) or (h, w, c) in [0, 1] (float) or 0..255 (uint8), row 0 at t = 0, with
    the same sampler settings. Raises ``ValueError`` naming ``name``.
    """
    if value is None or isinstance(value, Texture):
        return value
    if isinstance(value, (str, os.PathLike)):
        path = Path(value)
        if base_dir is not None and not path.is_absolute():
            path = Path(base_dir) / path
        if not path.is_file():
            raise ValueError(f"{name}: no such image file {str(path)!r}")
        try:
            tex = Texture.from_file(path, mipmaps=True, min_filter="LINEAR_MIPMAP_LINEAR")
        except Exception as e:                        # Pillow raises many kinds
            raise ValueError(f"{name}: cannot read {str(path)!r} as an image: {e}") from None
        tex.source = str(path)
        return tex
    a = np.asarray(value)
    if a.dtype.kind not in "uif" or a.ndim not in (2, 3) or (a.ndim == 3 and a.shape[2] > 4):
        raise ValueError(f"{name}: expected a Texture, an image path or an (h, w[, c]) array, "
                         f"got {type(value).__name__} {getattr(a, 'shape', '')}")
    if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: the image holds non-finite values")
    return Texture.from_array(a if a.dtype == np.uint8 else a.astype(np.float32), mipmaps=True,
                              min_filter="LINEAR_MIPMAP_LINEAR")


@dataclass
class Material:
    """A surface's reflectances for the local illumination model.

    Attributes
    ----------
    ambient : RGB, each >= 0 (usually 0..1)
        ``k_a O_d``: the fraction of ambient light reflected. OpenGL default 0.2.
    diffuse : RGB, >= 0
        ``k_d O_d``: Lambertian reflectance. OpenGL default 0.8.
    specular : RGB, >= 0
        ``k_s O_s``: the highlight colour. OpenGL default 0.
    emission : RGB, >= 0
        Light the surface gives off itself (not cast on others by local models).
    shininess : float, >= 0
        The specular exponent ``n`` (1 to several hundred; OpenGL allows 0..128).
    alpha : float in [0, 1]
        Opacity; OpenGL takes the lit alpha from the diffuse alpha.
    reflectance : RGB in [0, 1]
        Mirror reflection weight, used by the ray tracer.
    transmission : RGB in [0, 1]
        Transmitted fraction (transparent surfaces), used by the ray tracer.
    ior : float > 0
        Index of refraction (MTL ``Ni``), used by the ray tracer.
    illum : int or None
        The MTL illumination model 0..10 when the material came from an MTL file.
    name : str
        For messages and presets.
    fresnel : bool
        Weight reflection and transmission by the Fresnel equations (ray tracer).
    color_material : str
        Which reflectance the mesh's per-vertex colours (``Mesh.colors``) replace,
        as OpenGL's ``glColorMaterial``: "none" (default: colours unused),
        "ambient", "diffuse", "ambient_and_diffuse", "specular" or "emission".
        "emission" with zero ambient, diffuse and specular draws the colours
        unlit, as they are (see :meth:`unlit`).
    map_Kd, map_Ks, map_Ke : Texture or None
        Texture maps (MTL's names): the texel's RGB multiplies the diffuse and
        ambient, the specular and the emission colour (OpenGL's MODULATE).
    map_Ns : Texture or None
        Its first channel (0..1) multiplies the shininess (a white map leaves it).
    map_d : Texture or None
        The opacity: its alpha channel where the image has one, else its
        luminance, times ``alpha``; 0 cuts the surface out (``texture.surface``).
    map_bump : Texture or None
        A height map in [0, 1] (its red channel), scaled by ``bump_scale`` in
        texture-space units: Blinn's perturbed normal from its gradient.
    bump_scale : float
        MTL's ``-bm``; height = ``bump_scale`` x texel value.
    map_normal : Texture or None
        A tangent-space normal map (RGB = (n + 1) / 2), tangents from the UVs.

    A map given as an image path or an array becomes a Texture by :func:`as_map`;
    maps are read at the mesh's texture coordinates (``Mesh.uv``).
    """

    ambient: tuple = (0.2, 0.2, 0.2)
    diffuse: tuple = (0.8, 0.8, 0.8)
    specular: tuple = (0.0, 0.0, 0.0)
    emission: tuple = (0.0, 0.0, 0.0)
    shininess: float = 0.0
    alpha: float = 1.0
    reflectance: tuple = (0.0, 0.0, 0.0)
    transmission: tuple = (0.0, 0.0, 0.0)
    ior: float = 1.0
    illum: int | None = None
    name: str = ""
    fresnel: bool = False
    color_material: str = "none"
    map_Kd: Texture | None = field(default=None, compare=False)
    map_Ks: Texture | None = field(default=None, compare=False)
    map_Ns: Texture | None = field(default=None, compare=False)
    map_d: Texture | None = field(default=None, compare=False)
    map_bump: Texture | None = field(default=None, compare=False)
    bump_scale: float = 1.0
    map_normal: Texture | None = field(default=None, compare=False)
    map_Ke: Texture | None = field(default=None, compare=False)

    def __post_init__(self):
        for f in ("ambient", "diffuse", "specular", "emission", "reflectance", "transmission"):
            rgb = as_rgb(getattr(self, f), f)
            if min(rgb) < 0:
                raise ValueError(f"{f}: expected values >= 0, got {rgb}")
            setattr(self, f, rgb)
        self.shininess = float(self.shininess)
        if not np.isfinite(self.shininess) or self.shininess < 0:
            raise ValueError(f"shininess: expected a finite number >= 0, got {self.shininess}")
        self.alpha = float(self.alpha)
        if not 0.0 <= self.alpha <= 1.0:
            raise ValueError(f"alpha: expected 0..1, got {self.alpha}")
        self.ior = float(self.ior)
        if not np.isfinite(self.ior) or self.ior <= 0:
            raise ValueError(f"ior: expected a number > 0, got {self.ior}")
        if self.color_material not in COLOR_MATERIAL:
            raise ValueError(f"color_material: expected one of {', '.join(COLOR_MATERIAL)}, "
                             f"got {self.color_material!r}")
        for name in MAPS:
            setattr(self, name, as_map(getattr(self, name), name))
        self.bump_scale = float(self.bump_scale)
        if not np.isfinite(self.bump_scale):
            raise ValueError(f"bump_scale: expected a finite number, got {self.bump_scale}")

    @property
    def maps(self) -> dict:
        """``{name: Texture}`` of the maps this material has."""
        return {k: getattr(self, k) for k in MAPS if getattr(self, k) is not None}

    @classmethod
    def unlit(cls, name: str = "unlit") -> "Material":
        """A material that shows the mesh's per-vertex colours as they are: no
        ambient, diffuse or specular reflection, the colours as emission."""
        return cls(ambient=0.0, diffuse=0.0, specular=0.0, color_material="emission", name=name)

    @classmethod
    def from_coefficients(cls, O_d: float | ArrayLike, k_a: float = 0.2, k_d: float = 0.8,
                          k_s: float = 0.0, O_s: float | ArrayLike = (1.0, 1.0, 1.0),
                          n: float = 0.0, **kw: Any) -> "Material":
        """The lecture's parametrisation: ``ambient = k_a O_d``, ``diffuse = k_d O_d``,
        ``specular = k_s O_s``, ``shininess = n``.

        >>> m = Material.from_coefficients((1, 0.5, 0), k_a=0.1, k_d=0.6, k_s=0.4, n=20)
        >>> m.diffuse
        (0.6, 0.3, 0.0)
        """
        O_d = np.asarray(as_rgb(O_d, "O_d"))
        O_s = np.asarray(as_rgb(O_s, "O_s"))
        for k, v in (("k_a", k_a), ("k_d", k_d), ("k_s", k_s)):
            if not 0.0 <= float(v) <= 1.0:
                raise ValueError(f"{k}: expected 0..1, got {v}")
        return cls(ambient=tuple(k_a * O_d), diffuse=tuple(k_d * O_d),
                   specular=tuple(k_s * O_s), shininess=n, **kw)

    def replace(self, **changes: Any) -> "Material":
        """A copy with some fields changed."""
        return replace(self, **changes)


Material.DEFAULT = Material()
