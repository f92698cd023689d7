"""Calls accepted and ignored: hints, which do not change shadelab's output (they are kept,
for ``glGet*`` and GL_HINT_BIT)."""

from __future__ import annotations

from ..constants import (
    GL_DONT_CARE,
    GL_FASTEST,
    GL_FOG_HINT,
    GL_FRAGMENT_SHADER_DERIVATIVE_HINT,
    GL_GENERATE_MIPMAP_HINT,
    GL_LINE_SMOOTH_HINT,
    GL_NICEST,
    GL_PERSPECTIVE_CORRECTION_HINT,
    GL_POINT_SMOOTH_HINT,
    GL_POLYGON_SMOOTH_HINT,
    GL_TEXTURE_COMPRESSION_HINT,
)
from .calls import enum_check, gl

__all__ = ["glHint"]

HINTS = (GL_PERSPECTIVE_CORRECTION_HINT, GL_POINT_SMOOTH_HINT, GL_LINE_SMOOTH_HINT,
         GL_POLYGON_SMOOTH_HINT, GL_FOG_HINT, GL_GENERATE_MIPMAP_HINT,
         GL_TEXTURE_COMPRESSION_HINT, GL_FRAGMENT_SHADER_DERIVATIVE_HINT)


@gl()
def glHint(ctx, target, mode):
    """Accepted and kept (GL_FASTEST, GL_NICEST, GL_DONT_CARE); hints do not change
    shadelab's output. GL_INVALID_ENUM for another target or mode."""
    enum_check(int(target), HINTS)
    enum_check(int(mode), (GL_DONT_CARE, GL_FASTEST, GL_NICEST))
    ctx.hints[int(target)] = int(mode)


def hint_queries(ctx):
    """The hint values for ``glGet*`` (table 6.37)."""
    return {t: ctx.hints.get(t, GL_DONT_CARE) for t in HINTS}
