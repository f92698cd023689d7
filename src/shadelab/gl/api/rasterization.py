"""Rasterization state (OpenGL 2.1 sections 2.11.1, 3.3-3.5, 4.1 and 4.2.2): the viewport,
depth range, scissor box, point size, line width and stipple, culling, polygon mode, depth
test and write masks."""

from __future__ import annotations

from ..constants import (GL_ALWAYS, GL_BACK, GL_CCW, GL_CW, GL_FILL, GL_FRONT,
                         GL_FRONT_AND_BACK, GL_INVALID_VALUE, GL_LINE, GL_NEVER, GL_POINT)
from ..context import MAX_VIEWPORT_DIMS, GLError
from .calls import enum_check, gl

__all__ = ["glColorMask", "glCullFace", "glDepthFunc", "glDepthMask", "glDepthRange",
           "glFrontFace", "glLineStipple", "glLineWidth", "glPointSize", "glPolygonMode",
           "glScissor", "glViewport"]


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


@gl(flush=True)
def glPolygonMode(ctx, face, mode):
    """How polygons of ``face`` (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK) are drawn: GL_FILL
    (default), GL_LINE (their edges, where the edge flag is set) or GL_POINT (their
    vertices), after culling, with the line and point state."""
    face, mode = int(face), int(mode)
    enum_check(face, (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK))
    enum_check(mode, (GL_POINT, GL_LINE, GL_FILL))
    for i in {GL_FRONT: (0,), GL_BACK: (1,), GL_FRONT_AND_BACK: (0, 1)}[face]:
        ctx.rs.polygon_mode[i] = mode


@gl(flush=True)
def glPointSize(ctx, size):
    """The diameter of points in pixels (> 0; rounded half down to a whole pixel, at least
    1, as non-smooth points are drawn; kept as given for glGet)."""
    size = float(size)
    if not size > 0.0:
        raise GLError(GL_INVALID_VALUE)
    ctx.rs.point_size = size


@gl(flush=True)
def glLineWidth(ctx, width):
    """The width of lines in pixels (> 0; lines thinner than 1 are drawn 1 wide)."""
    width = float(width)
    if not width > 0.0:
        raise GLError(GL_INVALID_VALUE)
    ctx.rs.line_width = width


@gl(flush=True)
def glLineStipple(ctx, factor, pattern):
    """The line stipple (with GL_LINE_STIPPLE): bit ``(c / factor) mod 16`` of the 16-bit
    ``pattern`` decides whether the line's fragment ``c`` is drawn; ``factor`` is clamped
    to 1..256."""
    ctx.rs.line_stipple = (min(max(int(factor), 1), 256), int(pattern) & 0xFFFF)


@gl(flush=True)
def glColorMask(ctx, r, g, b, a):
    """Which colour channels drawing and ``glClear`` write (GL_TRUE: written)."""
    ctx.frag.color_mask = (bool(r), bool(g), bool(b), bool(a))
