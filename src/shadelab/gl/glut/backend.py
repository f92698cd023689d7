"""The :mod:`shadelab.gl` back end of the headless GLUT: a :class:`~shadelab.gl.Context` per
window."""

from __future__ import annotations

import numpy as np

from ...raster.kernels import VisBuffer
from ..context import Context

__all__ = ["ShadelabBackend"]


class _GL:
    """The GL functions GLUT itself calls, looked up when called (``shadelab.gl`` imports
    this package)."""

    def __getattr__(self, name):
        from .. import api, unsupported
        fn = getattr(api, name, None) or getattr(unsupported, name)
        return fn


class ShadelabBackend:
    """Windows as shadelab.gl contexts (RGBA8 colour, 24-bit depth whatever the display
    mode asks: a context has no other framebuffer)."""

    def __init__(self):
        self.gl = _GL()
        from .. import unsupported
        from ..api import quadrics
        self.shapes = {n: getattr(quadrics, n) for n in quadrics.__all__ if n.startswith("glut")}
        self.shapes.update((n, getattr(unsupported, n)) for n in unsupported.__all__
                           if n.startswith(("glutWire", "glutSolid")))

    def open(self, width, height, mode):
        return Context(width, height)      # made current

    def make_current(self, ctx):
        ctx.make_current()

    def resize(self, ctx, width, height):
        """A resized window keeps its GL state; its buffers are new (and cleared)."""
        ctx.flush()
        ctx.width, ctx.height = int(width), int(height)
        ctx.color = np.zeros((height, width, 3), np.float32)
        ctx.alpha = np.zeros((height, width), np.float32)
        ctx.vis = VisBuffer(width, height)

    def read(self, ctx):
        """(rgba, depth): (h, w, 4) uint8 and (h, w) float32, bottom row first."""
        from ..api.pixels import glReadPixels
        from ..constants import GL_DEPTH_COMPONENT, GL_FLOAT, GL_RGBA, GL_UNSIGNED_BYTE
        prev = None
        from ..context import current_context
        if current_context() is not ctx:
            prev = current_context()
            ctx.make_current()
        try:
            w, h = ctx.width, ctx.height
            rgba = np.asarray(glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(h, w, 4)
            depth = np.asarray(glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT)).reshape(h, w)
        finally:
            if prev is not None:
                prev.make_current()
        return rgba.copy(), depth.copy()

    def close(self, ctx):
        ctx.flush()
