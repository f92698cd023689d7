"""Textures: images in a base format, wrap modes, filters and mipmaps, and the one sampler.

:class:`Texture` holds the levels and the sampler state; :func:`pack` makes the
arrays the kernels read; ``reference`` is the sampler in plain NumPy and
``kernels`` the same in Numba (the fragment stage of ``shadelab.raster`` uses
it, and so do ``shadelab.gl``'s texture objects). See ``docs/dev/pipeline.md``.
"""

from .image import ENVS, FILTERS, FORMATS, MIPMAP_FILTERS, TP, TP_WIDTH, WRAPS, Texture, pack

__all__ = ["Texture", "pack", "FORMATS", "WRAPS", "FILTERS", "MIPMAP_FILTERS", "ENVS", "TP",
           "TP_WIDTH"]
