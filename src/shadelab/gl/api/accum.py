"""The accumulation buffer (OpenGL 2.1 section 4.2.4): ``glAccum``, ``glClearAccum``.

A context made with ``Context(..., accum=True)`` (GLUT: ``GLUT_ACCUM``) has an RGBA
accumulation buffer held as Mesa holds it: 16-bit signed integers per channel
(GL_ACCUM_*_BITS 16), k standing for k / 32767. ``glAccum(op, value)`` works on the pixels
inside the scissor box (when the scissor test is on), in float32 with each result cut to an
integer toward zero as Mesa's C casts do:

==========  ==============================================================
GL_ACCUM    A += (int) (C * value * 32767)  (C the read buffer's 8-bit colours / 255)
GL_LOAD     A = (int) (C * value * 32767)
GL_ADD      A += (int) (value * 32767)
GL_MULT     A = (int) (A * value)
GL_RETURN   C = A * value / 32767, clamped to [0, 1], into the draw buffer through the
            colour write mask
==========  ==============================================================

The specification leaves results outside [-1, 1] undefined; as in Mesa they wrap around
the 16-bit range (an accumulation of 1.3 reads back as -0.7), so programs should keep the
sum of their weights at 1. ``glClear(GL_ACCUM_BUFFER_BIT)`` sets A to
(int) (glClearAccum's value * 32767). Without an accumulation buffer glAccum sets
GL_INVALID_OPERATION.
"""

from __future__ import annotations

import numpy as np

from ..constants import (
    GL_ACCUM,
    GL_ACCUM_ALPHA_BITS,
    GL_ACCUM_BLUE_BITS,
    GL_ACCUM_CLEAR_VALUE,
    GL_ACCUM_GREEN_BITS,
    GL_ACCUM_RED_BITS,
    GL_ADD,
    GL_INVALID_OPERATION,
    GL_LOAD,
    GL_MULT,
    GL_RETURN,
    GL_SCISSOR_TEST,
)
from ..context import GLError
from .calls import enum_check, gl

__all__ = ["glAccum", "glClearAccum"]

f32 = np.float32
ACCUM_BITS = 16
_STEP = float(2 ** (ACCUM_BITS - 1) - 1)      # 32767: signed normalised 16-bit values


def to_short(a):
    """float32 values to the 16-bit integers the buffer holds: cut toward zero, wrapped
    around the 16-bit range (int16)."""
    return np.trunc(np.nan_to_num(np.asarray(a, f32))).astype(np.int64).astype(np.int16)


def _box(ctx):
    """The pixels glAccum and glClear work on: (row slice, column slice)."""
    x0, y0, x1, y1 = 0, 0, ctx.width, ctx.height
    if ctx.enabled[GL_SCISSOR_TEST]:
        sx, sy, sw, sh = ctx.rs.scissor
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
    return slice(y0, max(y0, y1)), slice(x0, max(x0, x1))


def clear_accum(ctx):
    """glClear(GL_ACCUM_BUFFER_BIT): the box to the clear value (no accumulation buffer:
    nothing)."""
    if ctx.accum is not None:
        ctx.accum[_box(ctx)] = to_short(ctx.accum_clear * f32(_STEP))


def _read_colors(ctx, rows, cols):
    """(h, w, 4) float32: the read buffer's colours as the 8-bit values it stores / 255."""
    color, alpha = ctx.color_buffers.get(ctx.read_buffer, (ctx.color, ctx.alpha))
    c = np.concatenate([color[rows, cols], alpha[rows, cols][..., None]], axis=-1)
    c = np.clip(np.nan_to_num(c, nan=0.0), 0.0, 1.0).astype(f32)
    return np.rint(c * f32(255.0)).astype(f32) / f32(255.0)


@gl(flush=True)
def glAccum(ctx, op, value):
    """Accumulate (GL_ACCUM, GL_LOAD, GL_ADD, GL_MULT) or return (GL_RETURN) ``value``
    times the colours, as the table above says."""
    op = int(op)
    enum_check(op, (GL_ACCUM, GL_LOAD, GL_RETURN, GL_MULT, GL_ADD))
    if ctx.accum is None:
        raise GLError(GL_INVALID_OPERATION)
    v = f32(value)
    rows, cols = _box(ctx)
    A = ctx.accum[rows, cols]
    if op in (GL_ACCUM, GL_LOAD):
        add = to_short(_read_colors(ctx, rows, cols) * (v * f32(_STEP)))
        ctx.accum[rows, cols] = add if op == GL_LOAD else A + add      # int16: wraps
    elif op == GL_ADD:
        ctx.accum[rows, cols] = A + to_short(v * f32(_STEP))
    elif op == GL_MULT:
        ctx.accum[rows, cols] = to_short(A.astype(f32) * v)
    else:
        out = np.clip(A.astype(f32) * (v / f32(_STEP)), 0.0, 1.0).astype(f32)
        m = ctx.frag.color_mask
        for i in range(3):
            if m[i]:
                ctx.color[rows, cols, i] = out[..., i]
        if m[3]:
            ctx.alpha[rows, cols] = out[..., 3]


@gl()
def glClearAccum(ctx, red, green, blue, alpha):
    """The value ``glClear(GL_ACCUM_BUFFER_BIT)`` writes (clamped to [-1, 1])."""
    ctx.accum_clear = np.clip(np.array([red, green, blue, alpha], np.float64), -1, 1).astype(f32)


def accum_queries(ctx):
    """The accumulation buffer values for ``glGet*`` (tables 6.22, 6.40)."""
    bits = ACCUM_BITS if ctx.accum is not None else 0
    return {GL_ACCUM_RED_BITS: bits, GL_ACCUM_GREEN_BITS: bits, GL_ACCUM_BLUE_BITS: bits,
            GL_ACCUM_ALPHA_BITS: bits, GL_ACCUM_CLEAR_VALUE: tuple(ctx.accum_clear)}
