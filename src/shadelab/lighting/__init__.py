"""The one local illumination model of shadelab.

``reference`` is the readable NumPy version, ``kernels`` the Numba version
with the same signature; ``packing`` turns scene lights, materials and the
light model into the flat arrays both read. Everything that lights a
surface (rasterizer, ray tracer, ``shadelab.gl``, tutors) goes through here.
"""

from . import packing
from .kernels import atmosphere_factor, shade, shade_point
from .packing import pack_atmosphere, pack_lights, pack_materials, pack_model
from .reference import (apply_atmosphere_reference, apply_overflow, atmosphere_factor_reference,
                        shade_reference)

__all__ = ["shade", "shade_point", "shade_reference", "atmosphere_factor",
           "atmosphere_factor_reference", "apply_atmosphere_reference", "apply_overflow",
           "pack_lights", "pack_materials", "pack_model", "pack_atmosphere", "packing"]
