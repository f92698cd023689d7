"""Capabilities: ``glEnable``/``glDisable`` (each section names its own) and ``glIsEnabled``."""

from __future__ import annotations

from .calls import gl

__all__ = ["glDisable", "glEnable", "glIsEnabled"]


@gl()
def glEnable(ctx, cap):
    """Switch a capability on: GL_LIGHTING, GL_LIGHTi, GL_NORMALIZE, GL_RESCALE_NORMAL,
    GL_COLOR_MATERIAL, GL_FOG, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST."""
    ctx.set_enabled(cap, True)


@gl()
def glDisable(ctx, cap):
    ctx.set_enabled(cap, False)


@gl(compiled=False, default=False)
def glIsEnabled(ctx, cap):
    return ctx.is_enabled(cap)
