"""The framebuffer (OpenGL 2.1 section 4.2): clearing it and finishing drawing into it."""

from __future__ import annotations

import numpy as np

from ...jit import kernel
from ..constants import (GL_ACCUM_BUFFER_BIT, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT,
                         GL_INVALID_VALUE, GL_SCISSOR_TEST, GL_STENCIL_BUFFER_BIT)
from ..context import GLError
from .calls import gl

__all__ = ["glClear", "glClearColor", "glClearDepth", "glClearDepthf", "glFinish", "glFlush"]

f32 = np.float32


@kernel     # memory-bound: threads gain little and cost much on a busy machine
def _clear(color, alpha, depth, x0, y0, x1, y1, do_color, do_depth, r, g, b, a, d):
    for y in range(y0, y1):
        for x in range(x0, x1):
            if do_color:
                color[y, x, 0] = r
                color[y, x, 1] = g
                color[y, x, 2] = b
                alpha[y, x] = a
            if do_depth:
                depth[y, x] = d


@gl()
def glClearColor(ctx, red, green, blue, alpha):
    """The colour ``glClear`` writes (clamped to [0, 1])."""
    ctx.rs.clear_color = np.clip(np.array([red, green, blue, alpha], np.float64), 0, 1).astype(f32)


@gl()
def glClearDepth(ctx, depth):
    ctx.rs.clear_depth = min(max(float(depth), 0.0), 1.0)


glClearDepthf = glClearDepth


@gl(flush=True)
def glClear(ctx, mask):
    """Clear the colour and/or depth buffer (inside the scissor box when it is on)."""
    mask = int(mask)
    valid = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT
    if mask & ~valid:
        raise GLError(GL_INVALID_VALUE)
    x0, y0, x1, y1 = 0, 0, ctx.width, ctx.height
    if ctx.enabled[GL_SCISSOR_TEST]:
        sx, sy, sw, sh = ctx.rs.scissor
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
        if x1 <= x0 or y1 <= y0:
            return
    c = ctx.rs.clear_color
    _clear(ctx.color, ctx.alpha, ctx.vis.depth, x0, y0, x1, y1, bool(mask & GL_COLOR_BUFFER_BIT),
           bool(mask & GL_DEPTH_BUFFER_BIT) and ctx.rs.depth_mask, f32(c[0]), f32(c[1]),
           f32(c[2]), f32(c[3]), f32(ctx.rs.clear_depth))
    # the triangle-id buffer needs no clearing: every draw owns a fresh range of ids


@gl(compiled=False)
def glFinish(ctx):
    """Draw everything submitted so far."""
    ctx.bump()
    ctx.flush()


@gl(compiled=False)
def glFlush(ctx):
    ctx.bump()
    ctx.flush()
