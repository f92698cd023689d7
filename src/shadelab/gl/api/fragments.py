"""Per-fragment operations (OpenGL 2.1 sections 3.5.5, 4.1.4-4.1.10, 4.2.2, 4.2.3): the alpha
test, the stencil test and its operations, blending, the logic op, the colour write mask,
the stencil clear value and polygon offset. The drawing itself is ``shadelab.raster.ops``'s, in the
pipeline's ordered path (``shadelab.raster.ordered``)."""

from __future__ import annotations

import numpy as np

from ..constants import (GL_ALWAYS, GL_CLEAR, GL_SET, GL_CONSTANT_ALPHA, GL_CONSTANT_COLOR, GL_DECR, GL_DECR_WRAP,
                         GL_DST_ALPHA, GL_DST_COLOR, GL_FUNC_ADD, GL_FUNC_REVERSE_SUBTRACT,
                         GL_FUNC_SUBTRACT, GL_INCR, GL_INCR_WRAP, GL_INVERT, GL_KEEP, GL_MAX,
                         GL_MIN, GL_NEVER, GL_ONE, GL_ONE_MINUS_CONSTANT_ALPHA,
                         GL_ONE_MINUS_CONSTANT_COLOR, GL_ONE_MINUS_DST_ALPHA,
                         GL_ONE_MINUS_DST_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_SRC_COLOR,
                         GL_REPLACE, GL_SRC_ALPHA, GL_SRC_ALPHA_SATURATE, GL_SRC_COLOR, GL_ZERO)
from .calls import enum_check, gl
from .values import clamp01

__all__ = ["glAlphaFunc", "glBlendColor", "glBlendEquation", "glBlendEquationSeparate",
           "glBlendFunc", "glBlendFuncSeparate", "glClearStencil", "glLogicOp", "glPolygonOffset",
           "glStencilFunc", "glStencilMask", "glStencilOp"]

# GL's enumerants -> the codes of shadelab.raster.ops (same order as ops.FACTORS, ...)
FACTORS = (GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR,
           GL_ONE_MINUS_DST_COLOR, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA,
           GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR,
           GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE)
EQUATIONS = (GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX)
STENCIL_OPS = (GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR, GL_INVERT, GL_INCR_WRAP,
               GL_DECR_WRAP)
COMPARISONS = tuple(range(GL_NEVER, GL_ALWAYS + 1))
_DST_FACTORS = FACTORS[:-1]         # GL_SRC_ALPHA_SATURATE is a source factor only


def _clamp01(v):
    return float(clamp01(float(v)))           # NaN -> 0


@gl(flush=True)
def glAlphaFunc(ctx, func, ref):
    """The alpha test (with ``glEnable(GL_ALPHA_TEST)``): keep fragments whose alpha
    compares ``func`` (GL_NEVER..GL_ALWAYS) with ``ref``, clamped to [0, 1]."""
    enum_check(int(func), COMPARISONS)
    ctx.frag.alpha_func = int(func)
    ctx.frag.alpha_ref = _clamp01(ref)


@gl(flush=True)
def glStencilFunc(ctx, func, ref, mask):
    """The stencil test: ``(ref & mask) func (stencil & mask)``; ``ref`` is clamped to
    [0, 255] when the test runs (8 stencil bits), the value kept as given."""
    enum_check(int(func), COMPARISONS)
    ctx.frag.stencil_func = int(func)
    ctx.frag.stencil_ref = int(ref)
    ctx.frag.stencil_value_mask = int(mask) & 0xFF          # 8 stencil bits


@gl(flush=True)
def glStencilOp(ctx, sfail, dpfail, dppass):
    """What the stencil test does to the stored value when it fails, when it passes and
    the depth test fails, and when both pass: GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR,
    GL_DECR, GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP."""
    for op in (sfail, dpfail, dppass):
        enum_check(int(op), STENCIL_OPS)
    f = ctx.frag
    f.stencil_fail, f.stencil_zfail, f.stencil_zpass = int(sfail), int(dpfail), int(dppass)


@gl(flush=True)
def glStencilMask(ctx, mask):
    """The bits of the stencil buffer that drawing and ``glClear`` may change."""
    ctx.frag.stencil_writemask = int(mask) & 0xFF


@gl()
def glClearStencil(ctx, s):
    """The value ``glClear(GL_STENCIL_BUFFER_BIT)`` writes (its low 8 bits)."""
    ctx.frag.clear_stencil = int(s)


@gl(flush=True)
def glBlendFunc(ctx, sfactor, dfactor):
    """Blending (with ``glEnable(GL_BLEND)``): source * ``sfactor`` + destination *
    ``dfactor`` for the colour and the alpha; every factor of GL 2.1 table 4.2
    (GL_SRC_ALPHA_SATURATE only as the source's)."""
    glBlendFuncSeparate.__wrapped__(ctx, sfactor, dfactor, sfactor, dfactor)


@gl(flush=True)
def glBlendFuncSeparate(ctx, srcRGB, dstRGB, srcAlpha, dstAlpha):
    """Blend factors for the colour and for the alpha separately."""
    enum_check(int(srcRGB), FACTORS)
    enum_check(int(srcAlpha), FACTORS)
    enum_check(int(dstRGB), _DST_FACTORS)
    enum_check(int(dstAlpha), _DST_FACTORS)
    f = ctx.frag
    f.blend_src_rgb, f.blend_dst_rgb = int(srcRGB), int(dstRGB)
    f.blend_src_alpha, f.blend_dst_alpha = int(srcAlpha), int(dstAlpha)


@gl(flush=True)
def glBlendEquation(ctx, mode):
    """GL_FUNC_ADD (default), GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX
    (the last two ignore the factors)."""
    glBlendEquationSeparate.__wrapped__(ctx, mode, mode)


@gl(flush=True)
def glBlendEquationSeparate(ctx, modeRGB, modeAlpha):
    enum_check(int(modeRGB), EQUATIONS)
    enum_check(int(modeAlpha), EQUATIONS)
    ctx.frag.blend_eq_rgb, ctx.frag.blend_eq_alpha = int(modeRGB), int(modeAlpha)


@gl(flush=True)
def glBlendColor(ctx, red, green, blue, alpha):
    """The constant colour of the GL_CONSTANT_* factors (clamped to [0, 1])."""
    ctx.frag.blend_color = np.array([_clamp01(v) for v in (red, green, blue, alpha)],
                                    np.float32)


@gl(flush=True)
def glPolygonOffset(ctx, factor, units):
    """With ``glEnable(GL_POLYGON_OFFSET_FILL)``, polygons' window depth moves by
    ``factor * max(|dz/dx|, |dz/dy|) + units * r``, r = 2^-23 for the 24-bit depth
    buffer (what llvmpipe adds per unit, measured)."""
    ctx.frag.offset_factor = float(np.float32(factor))
    ctx.frag.offset_units = float(np.float32(units))


@gl(flush=True)
def glLogicOp(ctx, opcode):
    """The bitwise operation of ``glEnable(GL_COLOR_LOGIC_OP)`` on the 8-bit source and
    destination (GL_CLEAR..GL_SET; default GL_COPY); it replaces blending."""
    enum_check(int(opcode), tuple(range(GL_CLEAR, GL_SET + 1)))
    ctx.frag.logic_op = int(opcode)
