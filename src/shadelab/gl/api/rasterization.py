"""Rasterization state (OpenGL 2.1 sections 2.11.1, 3.5, 4.1 and 4.2.2): the viewport, depth
range, scissor box, culling, polygon mode, depth test and write masks."""

from __future__ import annotations

from ..constants import (GL_ALWAYS, GL_BACK, GL_CCW, GL_CW, GL_FILL, GL_FRONT,
                         GL_FRONT_AND_BACK, GL_INVALID_VALUE, GL_NEVER)
from ..context import MAX_VIEWPORT_DIMS, GLError
from .calls import enum_check, gl

__all__ = ["glColorMask", "glCullFace", "glDepthFunc", "glDepthMask", "glDepthRange",
           "glFrontFace", "glPolygonMode", "glScissor", "glViewport"]


@gl(flush=True)
def glViewport(ctx, x, y, width, height):
    """Map normalised device coordinates to window pixels ``[x, x+width) x [y, y+height)``."""
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    ctx.rs.viewport = (x, y, min(width, MAX_VIEWPORT_DIMS), min(height, MAX_VIEWPORT_DIMS))


@gl(flush=True)
def glScissor(ctx, x, y, width, height):
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    ctx.rs.scissor = (x, y, width, height)


@gl(flush=True)
def glDepthRange(ctx, near, far):
    ctx.rs.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))


@gl(flush=True)
def glFrontFace(ctx, mode):
    """Which winding in window coordinates is front-facing: GL_CCW (default) or GL_CW."""
    enum_check(int(mode), (GL_CW, GL_CCW))
    ctx.rs.front_face = int(mode)


@gl(flush=True)
def glCullFace(ctx, mode):
    """Which faces GL_CULL_FACE removes: GL_BACK (default), GL_FRONT or GL_FRONT_AND_BACK."""
    enum_check(int(mode), (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK))
    ctx.rs.cull_face_mode = int(mode)


@gl(flush=True)
def glDepthFunc(ctx, func):
    """The depth comparison: GL_NEVER, GL_LESS (default), GL_EQUAL, GL_LEQUAL, GL_GREATER,
    GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS."""
    enum_check(int(func), tuple(range(GL_NEVER, GL_ALWAYS + 1)))
    ctx.rs.depth_func = int(func)


@gl(flush=True)
def glDepthMask(ctx, flag):
    ctx.rs.depth_mask = bool(flag)


@gl()
def glPolygonMode(ctx, face, mode):
    """Only GL_FILL is supported."""
    if int(mode) != GL_FILL:
        raise NotImplementedError("glPolygonMode: only GL_FILL is supported (lines and points "
                                  "are outside shadelab.gl's scope)")


@gl(flush=True)
def glColorMask(ctx, r, g, b, a):
    """Which colour channels drawing and ``glClear`` write (GL_TRUE: written)."""
    ctx.frag.color_mask = (bool(r), bool(g), bool(b), bool(a))
