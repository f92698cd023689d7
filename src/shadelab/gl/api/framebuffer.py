"""The framebuffer (OpenGL 2.1 section 4.2): clearing it and finishing drawing into it."""

from __future__ import annotations

import numpy as np

from ...jit import kernel
from ..constants import (GL_ACCUM_BUFFER_BIT, GL_AUX0, GL_AUX1, GL_AUX2, GL_AUX3, GL_BACK,
                         GL_BACK_LEFT, GL_BACK_RIGHT, GL_COLOR_BUFFER_BIT, GL_DEPTH_BUFFER_BIT,
                         GL_FRONT, GL_FRONT_AND_BACK, GL_FRONT_LEFT, GL_FRONT_RIGHT,
                         GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LEFT, GL_NONE,
                         GL_RIGHT, GL_SCISSOR_TEST, GL_STENCIL_BUFFER_BIT)
from ..context import GLError
from .accum import clear_accum
from .calls import gl
from .values import clamp01

__all__ = ["glClear", "glClearColor", "glClearDepth", "glClearDepthf", "glDrawBuffer", "glFinish",
           "glFlush", "glReadBuffer"]

f32 = np.float32


@kernel     # memory-bound: threads gain little and cost much on a busy machine
def _clear(color, alpha, x0, y0, x1, y1, r, g, b, a):
    for y in range(y0, y1):
        for x in range(x0, x1):
            color[y, x, 0] = r
            color[y, x, 1] = g
            color[y, x, 2] = b
            alpha[y, x] = a


def _clear_masked(ctx, x0, y0, x1, y1, c):
    """glClear of the colour buffer through the colour write mask (the channels masked
    off keep their values)."""
    m = ctx.frag.color_mask
    for i in range(3):
        if m[i]:
            ctx.color[y0:y1, x0:x1, i] = c[i]
    if m[3]:
        ctx.alpha[y0:y1, x0:x1] = c[3]


@gl()
def glClearColor(ctx, red, green, blue, alpha):
    """The colour ``glClear`` writes (clamped to [0, 1])."""
    ctx.rs.clear_color = clamp01(np.array([red, green, blue, alpha], np.float64)).astype(f32)


@gl()
def glClearDepth(ctx, depth):
    ctx.rs.clear_depth = min(max(float(depth), 0.0), 1.0)


glClearDepthf = glClearDepth


@gl(flush=True)
def glClear(ctx, mask):
    """Clear the colour, depth and/or stencil buffer (inside the scissor box when it is on,
    through the colour, depth and stencil write masks)."""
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
    sb = ctx.sample_buffer
    if (mask & GL_COLOR_BUFFER_BIT and sb is None and (x0, y0, x1, y1) == (0, 0, ctx.width, ctx.height)
            and all(ctx.frag.color_mask)):
        # the whole colour buffer: written by the next draw as it resolves (Context.take_clear)
        ctx.discard_clear()                 # what an earlier one would have written is covered
        _clear_buffers(ctx, mask & ~GL_COLOR_BUFFER_BIT, x0, y0, x1, y1)
        ctx.defer_clear(ctx.rs.clear_color)
        if mask & GL_ACCUM_BUFFER_BIT:
            clear_accum(ctx)
        return
    if sb is not None:              # a multisample buffer: every sample is cleared alike
        sb.for_each_sample(ctx, lambda: _clear_buffers(ctx, mask, x0, y0, x1, y1))
    _clear_buffers(ctx, mask, x0, y0, x1, y1)
    if sb is not None:
        sb.mark_resolved(ctx)
    if mask & GL_ACCUM_BUFFER_BIT:
        clear_accum(ctx)
    # the triangle-id buffer needs no clearing: every draw owns a fresh range of ids


def _clear_buffers(ctx, mask, x0, y0, x1, y1):
    """glClear's colour, depth and stencil part on the context's current buffers."""
    c = ctx.rs.clear_color
    do_color = bool(mask & GL_COLOR_BUFFER_BIT)
    if do_color and not all(ctx.frag.color_mask):
        _clear_masked(ctx, x0, y0, x1, y1, c)
        do_color = False
    if do_color:
        _clear(ctx.color, ctx.alpha, x0, y0, x1, y1, f32(c[0]), f32(c[1]), f32(c[2]), f32(c[3]))
    if mask & GL_DEPTH_BUFFER_BIT and ctx.rs.depth_mask:
        # NumPy's fill: a memset, several times the speed of the kernel's loop
        ctx.vis.depth[y0:y1, x0:x1] = f32(ctx.rs.clear_depth)
    if mask & GL_STENCIL_BUFFER_BIT and ctx.stencil is not None:
        # through the stencil write mask: the bits it leaves out keep their values
        wm = ctx.frag.stencil_writemask & 0xFF
        s = ctx.stencil[y0:y1, x0:x1]
        s[...] = (s & (~wm & 0xFF)) | (ctx.frag.clear_stencil & wm)


@gl(compiled=False)
def glFinish(ctx):
    """Draw everything submitted so far."""
    ctx.bump()
    ctx.flush()


@gl(compiled=False)
def glFlush(ctx):
    ctx.bump()
    ctx.flush()


# the colour buffers each glDrawBuffer/glReadBuffer name selects on a mono window
# (OpenGL 2.1 table 4.4); RIGHT and AUX buffers never exist here
_SELECTS = {GL_NONE: (), GL_FRONT_LEFT: (GL_FRONT,), GL_FRONT: (GL_FRONT,), GL_LEFT:
            (GL_FRONT, GL_BACK), GL_BACK_LEFT: (GL_BACK,), GL_BACK: (GL_BACK,),
            GL_FRONT_AND_BACK: (GL_FRONT, GL_BACK), GL_FRONT_RIGHT: (), GL_BACK_RIGHT: (),
            GL_RIGHT: (), GL_AUX0: (), GL_AUX1: (), GL_AUX2: (), GL_AUX3: ()}


def _buffers(ctx, mode):
    """The existing buffers ``mode`` selects; GL_INVALID_ENUM for a name that is not a
    colour buffer, GL_INVALID_OPERATION when none of those it names exists."""
    mode = int(mode)
    if mode not in _SELECTS:
        raise GLError(GL_INVALID_ENUM)
    found = tuple(b for b in _SELECTS[mode] if b in ctx.color_buffers)
    if mode != GL_NONE and not found:
        raise GLError(GL_INVALID_OPERATION)
    return mode, found


@gl(flush=True)
def glDrawBuffer(ctx, mode):
    """The colour buffer drawing and glClear write: GL_BACK (a double-buffered window's
    default), GL_FRONT (the default otherwise, and what ``glutSwapBuffers`` shows) or
    GL_NONE. A buffer the framebuffer lacks (GL_BACK of a single-buffered one, RIGHT,
    AUX) is GL_INVALID_OPERATION."""
    mode, found = _buffers(ctx, mode)
    if len(found) > 1:
        raise NotImplementedError("glDrawBuffer: drawing into the front and the back buffer "
                                  "at once (GL_FRONT_AND_BACK, GL_LEFT) is not supported")
    ctx.select_draw_buffer(found[0] if found else GL_NONE)
    ctx.draw_buffer = mode          # as glGet(GL_DRAW_BUFFER) answers it


@gl()
def glReadBuffer(ctx, mode):
    """The colour buffer glReadPixels reads: GL_FRONT (also GL_FRONT_LEFT, GL_LEFT) or GL_BACK
    (GL_BACK_LEFT). GL_NONE and GL_FRONT_AND_BACK are GL_INVALID_ENUM (OpenGL 2.1 section
    4.3.2; Mesa, following later versions, accepts them)."""
    mode = int(mode)
    if mode in (GL_NONE, GL_FRONT_AND_BACK):
        raise GLError(GL_INVALID_ENUM)
    _buffers(ctx, GL_FRONT if mode == GL_LEFT else mode)
    ctx.read_buffer = mode
