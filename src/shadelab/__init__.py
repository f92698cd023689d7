"""shadelab: lighting, shading and colour, computed headless on the CPU."""

__version__ = "0.1.0"
