"""The per-fragment operations after fog, in OpenGL's order (GL 2.1 sections 4.1.4-4.2.2).

alpha test -> stencil test -> depth test (stencil ops on stencil fail, depth fail,
depth pass) -> depth write -> blending or the logic op -> colour masks.

The contract every rasterizer follows
-------------------------------------
A rasterizer (triangles in ``raster/ordered.py``; points, lines and pixel
rectangles use the same entry) produces fragments *in submission order*, each
an (x, y) pixel with its final colour (after texturing, colour sum and fog:
``fragment.fragment``) and its window depth z, and hands each one to
:func:`apply`::

    apply(x, y, r, g, b, a, z, fs, color, alpha, depth, stencil)

which does everything from the alpha test to the colour write, reading and
writing the framebuffer arrays. Triangles call :func:`apply_faced` instead, with
``back`` True for a back-facing triangle's fragment: its stencil test and
operations then read the back slots (``FS_STENCIL_BACK``, two-sided stencil):

color : (H, W, 3) float32, row 0 at the bottom; alpha : (H, W) float32 or (0, 0)
    (no alpha buffer: destination alpha reads as 1); depth : (H, W) float32 in
    [0, 1]; stencil : (H, W) uint8 or (0, 0) (no stencil buffer: the stencil test
    passes and nothing is written, GL 2.1 section 4.1.5).
r, g, b, a : the fragment colour, each in [0, 1]; z : float32 window depth in
    [0, 1], polygon offset already added (it is the rasterizer's business).
fs : (FS_WIDTH,) float64, the packed state (:func:`pack`; the ``FS_*`` offsets
    name its slots).

Scissoring and pixel ownership are the rasterizer's (it makes no fragment
outside the scissor box). :func:`apply_fragments` runs a batch of fragments in
order through :func:`apply`, for rasterizers whose fragments are a list; it
and :func:`apply_reference` (plain Python and NumPy, the readable statement of
the same rules) are held equal by ``tests/raster/test_ops.py``.

The colour buffer is RGBA8: blending reads the destination as the 8-bit value
it holds, converts the source and the constant colour to 8 bits
(rint(c * 255)) and blends in 8-bit arithmetic as llvmpipe does on an 8-bit
buffer (each product a * b / 255 rounded, sums saturated); what it writes is
k / 255.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from ..jit import kernel

if TYPE_CHECKING:                 # for the annotations only (the modules import this one)
    from .pipeline import DrawState


__all__ = ["FS_WIDTH", "pack", "fragment_state", "apply", "apply_faced", "apply_fragments",
           "apply_reference", "passes",
           "NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS",
           "FACTORS", "EQUATIONS", "STENCIL_OPS"]

# comparisons, GL's order (GL_NEVER + k), shared by the alpha, stencil and depth tests
NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS = range(8)

# blend factors (GL 2.1 table 4.1/4.2)
ZERO, ONE, SRC_COLOR, ONE_MINUS_SRC_COLOR, DST_COLOR, ONE_MINUS_DST_COLOR, SRC_ALPHA, \
    ONE_MINUS_SRC_ALPHA, DST_ALPHA, ONE_MINUS_DST_ALPHA, CONSTANT_COLOR, \
    ONE_MINUS_CONSTANT_COLOR, CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA, SRC_ALPHA_SATURATE = \
    range(15)
FACTORS = ("ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR", "ONE_MINUS_DST_COLOR",
           "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA", "ONE_MINUS_DST_ALPHA",
           "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR", "CONSTANT_ALPHA",
           "ONE_MINUS_CONSTANT_ALPHA", "SRC_ALPHA_SATURATE")
# blend equations
FUNC_ADD, FUNC_SUBTRACT, FUNC_REVERSE_SUBTRACT, MIN, MAX = range(5)
EQUATIONS = ("FUNC_ADD", "FUNC_SUBTRACT", "FUNC_REVERSE_SUBTRACT", "MIN", "MAX")
# stencil operations
KEEP, S_ZERO, REPLACE, INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP = range(8)
STENCIL_OPS = ("KEEP", "ZERO", "REPLACE", "INCR", "DECR", "INVERT", "INCR_WRAP", "DECR_WRAP")

# offsets of the packed state
FS_ALPHA_TEST, FS_ALPHA_FUNC, FS_ALPHA_REF = 0, 1, 2
FS_STENCIL_TEST, FS_STENCIL_FUNC, FS_STENCIL_REF, FS_STENCIL_VALUE_MASK = 3, 4, 5, 6
FS_STENCIL_FAIL, FS_STENCIL_ZFAIL, FS_STENCIL_ZPASS, FS_STENCIL_WRITEMASK = 7, 8, 9, 10
FS_DEPTH_TEST, FS_DEPTH_FUNC, FS_DEPTH_WRITE = 11, 12, 13
FS_BLEND, FS_EQ_RGB, FS_EQ_ALPHA = 14, 15, 16
FS_SRC_RGB, FS_DST_RGB, FS_SRC_ALPHA, FS_DST_ALPHA = 17, 18, 19, 20
FS_BLEND_COLOR = 21                 # 4 slots: r, g, b, a
FS_COLOR_MASK = 25                  # 4 slots: r, g, b, a (1 written, 0 kept)
FS_LOGIC_OP, FS_LOGIC_CODE = 29, 30  # logic op on (blending then off) and its code
# the back faces' stencil state: 7 slots in the order of FS_STENCIL_FUNC..FS_STENCIL_WRITEMASK
FS_STENCIL_BACK = 31
# the multisample fragment operations (GL 2.1 section 4.1.3) of one sample's pass, read
# only with FS_ALPHA_TEST set: the fragment passes only if alpha > FS_A2C (-1: always;
# GL_SAMPLE_ALPHA_TO_COVERAGE), then takes alpha 1 when FS_A2ONE (GL_SAMPLE_ALPHA_TO_ONE)
FS_A2C, FS_A2ONE = 38, 39
FS_WIDTH = 40

# logic operations (GL 2.1 table 4.3), GL's order (GL_CLEAR + k)
L_CLEAR, L_AND, L_AND_REVERSE, L_COPY, L_AND_INVERTED, L_NOOP, L_XOR, L_OR, L_NOR, L_EQUIV, \
    L_INVERT, L_OR_REVERSE, L_COPY_INVERTED, L_OR_INVERTED, L_NAND, L_SET = range(16)


def pack(*, alpha_test: bool = False, alpha_func: int = ALWAYS, alpha_ref: float = 0.0,
         stencil_test: bool = False, stencil_func: int = ALWAYS, stencil_ref: int = 0,
         stencil_value_mask: int = 255, stencil_fail: int = KEEP, stencil_zfail: int = KEEP,
         stencil_zpass: int = KEEP, stencil_writemask: int = 255, depth_test: bool = False,
         depth_func: int = LESS, depth_write: bool = True, blend: bool = False,
         eq_rgb: int = FUNC_ADD, eq_alpha: int = FUNC_ADD, src_rgb: int = ONE,
         dst_rgb: int = ZERO, src_alpha: int = ONE, dst_alpha: int = ZERO,
         blend_color: Sequence[float] = (0.0, 0.0, 0.0, 0.0),
         color_mask: Sequence[bool] = (True, True, True, True), logic_op: bool = False,
         logic_code: int = L_COPY,
         stencil_back: Sequence[int] | None = None) -> np.ndarray:
    """The packed state (FS_WIDTH,) float64 of the per-fragment operations.

    Comparisons are ``NEVER``..``ALWAYS``, factors ``ZERO``..``SRC_ALPHA_SATURATE``
    (:data:`FACTORS`), equations ``FUNC_ADD``..``MAX``, stencil operations
    ``KEEP``..``DECR_WRAP`` (:data:`STENCIL_OPS`). ``alpha_ref`` and the blend
    colour are clamped to [0, 1], ``stencil_ref`` to [0, 255]; masks keep their
    low 8 bits. ``logic_op`` with ``logic_code`` (``L_CLEAR``..``L_SET``) replaces
    blending by a bitwise operation on the 8-bit values (GL 2.1 section 4.1.10).
    ``stencil_back`` is (func, ref, value_mask, fail, zfail, zpass, writemask), the
    stencil state of back-facing polygons' fragments (GL 2.0 two-sided stencil); None
    gives them the front's. Defaults: every test off, blending and the logic op off,
    every channel written.
    """
    front = (stencil_func, stencil_ref, stencil_value_mask, stencil_fail, stencil_zfail,
             stencil_zpass, stencil_writemask)
    back = front if stencil_back is None else tuple(stencil_back)
    if len(back) != 7:
        raise ValueError(f"ops.pack: stencil_back expects 7 values, got {len(back)}")
    for i in (0, 3, 4, 5):
        if int(back[i]) != back[i] or not 0 <= back[i] <= 7:
            raise ValueError(f"ops.pack: stencil_back[{i}] expects an integer code in 0..7, "
                             f"got {back[i]!r}")
    fs = np.zeros(FS_WIDTH, np.float64)
    for k, v, hi in ((FS_ALPHA_FUNC, alpha_func, 7), (FS_STENCIL_FUNC, stencil_func, 7),
                     (FS_DEPTH_FUNC, depth_func, 7), (FS_STENCIL_FAIL, stencil_fail, 7),
                     (FS_STENCIL_ZFAIL, stencil_zfail, 7), (FS_STENCIL_ZPASS, stencil_zpass, 7),
                     (FS_EQ_RGB, eq_rgb, 4), (FS_EQ_ALPHA, eq_alpha, 4), (FS_SRC_RGB, src_rgb, 14),
                     (FS_DST_RGB, dst_rgb, 14), (FS_SRC_ALPHA, src_alpha, 14),
                     (FS_DST_ALPHA, dst_alpha, 14), (FS_LOGIC_CODE, logic_code, 15)):
        if int(v) != v or not 0 <= v <= hi:
            raise ValueError(f"ops.pack: slot {k} expects an integer code in 0..{hi}, got {v!r}")
        fs[k] = int(v)
    fs[FS_ALPHA_TEST] = bool(alpha_test)
    fs[FS_A2C] = -1.0
    fs[FS_ALPHA_REF] = np.float32(min(max(float(alpha_ref), 0.0), 1.0))
    fs[FS_STENCIL_TEST] = bool(stencil_test)
    fs[FS_STENCIL_REF] = min(max(int(stencil_ref), 0), 255)
    fs[FS_STENCIL_VALUE_MASK] = int(stencil_value_mask) & 255
    fs[FS_STENCIL_WRITEMASK] = int(stencil_writemask) & 255
    fs[FS_DEPTH_TEST] = bool(depth_test)
    fs[FS_DEPTH_WRITE] = bool(depth_write)
    fs[FS_BLEND] = bool(blend)
    fs[FS_BLEND_COLOR:FS_BLEND_COLOR + 4] = np.clip(np.asarray(blend_color, np.float64), 0, 1)
    fs[FS_COLOR_MASK:FS_COLOR_MASK + 4] = [bool(m) for m in color_mask]
    fs[FS_LOGIC_OP] = bool(logic_op)
    b = FS_STENCIL_BACK
    fs[b:b + 7] = (int(back[0]), min(max(int(back[1]), 0), 255), int(back[2]) & 255,
                   int(back[3]), int(back[4]), int(back[5]), int(back[6]) & 255)
    return fs


def fragment_state(st: DrawState) -> np.ndarray:
    """The packed state (FS_WIDTH,) float64 a draw's fragments go through: the
    ``DrawState``'s ``ops`` (or :func:`pack`'s defaults: every test off, every channel
    written) with the depth test from its ``depth_test``, ``depth_func`` (``LESS``...)
    and ``depth_write`` fields."""
    fs = pack() if st.ops is None else np.array(st.ops, np.float64)
    fs[FS_DEPTH_TEST] = bool(st.depth_test)
    fs[FS_DEPTH_FUNC] = int(st.depth_func)
    fs[FS_DEPTH_WRITE] = bool(st.depth_write)
    return fs


@kernel(inline="llvm")
def passes(func, a, b):
    """The comparison ``func`` (NEVER..ALWAYS) of the incoming ``a`` with the stored ``b``."""
    if func == LESS:
        return a < b
    if func == LEQUAL:
        return a <= b
    if func == ALWAYS:
        return True
    if func == GREATER:
        return a > b
    if func == GEQUAL:
        return a >= b
    if func == EQUAL:
        return a == b
    if func == NOTEQUAL:
        return a != b
    return False


@kernel(inline="llvm")
def _stencil_op(op, s, ref):
    """The new stencil value (0..255) of operation ``op`` on the stored ``s``."""
    if op == S_ZERO:
        return 0
    if op == REPLACE:
        return ref
    if op == INCR:
        return min(s + 1, 255)
    if op == DECR:
        return max(s - 1, 0)
    if op == INVERT:
        return 255 - s
    if op == INCR_WRAP:
        return (s + 1) & 255
    if op == DECR_WRAP:
        return (s - 1) & 255
    return s


@kernel(inline=True)
def _stencil_write(stencil, y, x, op, s, ref, wmask):
    """Write ``op``'s result through the stencil write mask."""
    if op != KEEP:
        v = _stencil_op(op, s, ref)
        stencil[y, x] = np.uint8((s & ~wmask & 255) | (v & wmask))


@kernel(inline="llvm")
def _unorm8(c):
    """A colour as the 8-bit framebuffer holds it: rint(float32(c) * 255) of c clamped to
    [0, 1] (ties to even, as llvmpipe converts), an integer 0..255."""
    return int(np.rint(np.float32(min(max(c, 0.0), 1.0)) * np.float32(255.0)))


@kernel(inline="llvm")
def _mul8(a, b):
    """a * b / 255 rounded, for 8-bit a, b, as llvmpipe multiplies normalized bytes:
    (ab + (ab >> 8) + 128) >> 8."""
    ab = a * b
    return (ab + (ab >> 8) + 128) >> 8


@kernel(inline="llvm")
def _factor(f, c_s, a_s, c_d, a_d, c_c, a_c, alpha_channel):
    """Blend factor ``f`` (8-bit) for one channel: c_s, c_d, c_c the source, destination
    and constant values of that channel, a_s, a_d, a_c their alphas (all 0..255)."""
    if f == ZERO:
        return 0
    if f == ONE:
        return 255
    if f == SRC_COLOR:
        return c_s
    if f == ONE_MINUS_SRC_COLOR:
        return 255 - c_s
    if f == DST_COLOR:
        return c_d
    if f == ONE_MINUS_DST_COLOR:
        return 255 - c_d
    if f == SRC_ALPHA:
        return a_s
    if f == ONE_MINUS_SRC_ALPHA:
        return 255 - a_s
    if f == DST_ALPHA:
        return a_d
    if f == ONE_MINUS_DST_ALPHA:
        return 255 - a_d
    if f == CONSTANT_COLOR:
        return c_c
    if f == ONE_MINUS_CONSTANT_COLOR:
        return 255 - c_c
    if f == CONSTANT_ALPHA:
        return a_c
    if f == ONE_MINUS_CONSTANT_ALPHA:
        return 255 - a_c
    # SRC_ALPHA_SATURATE: (f, f, f, 1) with f = min(A_s, 1 - A_d)
    return 255 if alpha_channel else min(a_s, 255 - a_d)


@kernel(inline="llvm")
def _equation(eq, s, fs_, d, fd):
    """One channel of the blend equation on 8-bit values, saturated to 0..255."""
    if eq == MIN:
        v = min(s, d)
    elif eq == MAX:
        v = max(s, d)
    elif eq == FUNC_SUBTRACT:
        v = _mul8(s, fs_) - _mul8(d, fd)
    elif eq == FUNC_REVERSE_SUBTRACT:
        v = _mul8(d, fd) - _mul8(s, fs_)
    else:
        v = _mul8(s, fs_) + _mul8(d, fd)
    return np.float32(min(max(v, 0), 255)) / np.float32(255.0)


@kernel(inline=True)
def _blend(r, g, b, a, dr, dg, db, da, fs):
    """Source (r, g, b, a) in [0, 1] blended over the destination's 8-bit values (dr, dg,
    db, da), in llvmpipe's 8-bit arithmetic; returns float32 values k / 255."""
    cr, cg = _unorm8(fs[FS_BLEND_COLOR]), _unorm8(fs[FS_BLEND_COLOR + 1])
    cb, ca = _unorm8(fs[FS_BLEND_COLOR + 2]), _unorm8(fs[FS_BLEND_COLOR + 3])
    sr, sg, sb, sa = _unorm8(r), _unorm8(g), _unorm8(b), _unorm8(a)
    srgb, drgb = int(fs[FS_SRC_RGB]), int(fs[FS_DST_RGB])
    sal, dal = int(fs[FS_SRC_ALPHA]), int(fs[FS_DST_ALPHA])
    e, ea = int(fs[FS_EQ_RGB]), int(fs[FS_EQ_ALPHA])
    r = _equation(e, sr, _factor(srgb, sr, sa, dr, da, cr, ca, False), dr,
                  _factor(drgb, sr, sa, dr, da, cr, ca, False))
    g = _equation(e, sg, _factor(srgb, sg, sa, dg, da, cg, ca, False), dg,
                  _factor(drgb, sg, sa, dg, da, cg, ca, False))
    b = _equation(e, sb, _factor(srgb, sb, sa, db, da, cb, ca, False), db,
                  _factor(drgb, sb, sa, db, da, cb, ca, False))
    a = _equation(ea, sa, _factor(sal, sa, sa, da, da, ca, ca, True), da,
                  _factor(dal, sa, sa, da, da, ca, ca, True))
    return r, g, b, a


@kernel(inline="llvm")
def _logic(op, s, d):
    """Logic operation ``op`` on the 8-bit source ``s`` and destination ``d`` -> float32
    k / 255."""
    if op == L_CLEAR:
        v = 0
    elif op == L_AND:
        v = s & d
    elif op == L_AND_REVERSE:
        v = s & ~d
    elif op == L_COPY:
        v = s
    elif op == L_AND_INVERTED:
        v = ~s & d
    elif op == L_NOOP:
        v = d
    elif op == L_XOR:
        v = s ^ d
    elif op == L_OR:
        v = s | d
    elif op == L_NOR:
        v = ~(s | d)
    elif op == L_EQUIV:
        v = ~(s ^ d)
    elif op == L_INVERT:
        v = ~d
    elif op == L_OR_REVERSE:
        v = s | ~d
    elif op == L_COPY_INVERTED:
        v = ~s
    elif op == L_OR_INVERTED:
        v = ~s | d
    elif op == L_NAND:
        v = ~(s & d)
    else:
        v = 255
    return np.float32(v & 255) / np.float32(255.0)


@kernel(inline=True)
def apply(x, y, r, g, b, a, z, fs, color, alpha, depth, stencil):
    """One fragment at pixel (x, y) through the alpha test, stencil test, depth test,
    stencil and depth writes, blending and colour masks (see the module's contract).
    Returns True when it reached the colour buffer.

    The work is :func:`_apply`, compiled once for one signature (int64 pixel, float32
    colour and depth) and inlined by LLVM: IR-inlined into each rasterizer it cost each
    of them 10-20 s of compile."""
    return _apply(np.int64(x), np.int64(y), np.float32(r), np.float32(g), np.float32(b),
                  np.float32(a), np.float32(z), False, fs, color, alpha, depth, stencil)


@kernel(inline=True)
def apply_faced(x, y, r, g, b, a, z, back, fs, color, alpha, depth, stencil):
    """:func:`apply` for a polygon's fragment: ``back`` True when the polygon is back
    facing (the facing culling uses), whose stencil test and operations are then the
    back state (``FS_STENCIL_BACK``). Points, lines and pixel rectangles are front
    facing (GL 2.1 section 4.1.5)."""
    return _apply(np.int64(x), np.int64(y), np.float32(r), np.float32(g), np.float32(b),
                  np.float32(a), np.float32(z), bool(back), fs, color, alpha, depth, stencil)


@kernel(inline="llvm")
def _apply(x, y, r, g, b, a, z, back, fs, color, alpha, depth, stencil):
    """:func:`apply` with its arguments of one type each; ``back`` picks the back faces'
    stencil slots."""
    if fs[FS_ALPHA_TEST] != 0.0:
        if fs[FS_A2C] >= 0.0 and not np.float32(a) > np.float32(fs[FS_A2C]):
            return False                 # not this sample's share of the coverage
        if fs[FS_A2ONE] != 0.0:
            a = np.float32(1.0)
        if not passes(int(fs[FS_ALPHA_FUNC]), np.float32(a), np.float32(fs[FS_ALPHA_REF])):
            return False
    has_stencil = stencil.shape[0] != 0
    s_test = has_stencil and fs[FS_STENCIL_TEST] != 0.0
    s = 0
    ref = 0
    wmask = 0
    o = FS_STENCIL_BACK - FS_STENCIL_FUNC if back else 0     # front or back slots
    if s_test:
        s = int(stencil[y, x])
        ref = int(fs[FS_STENCIL_REF + o])
        vmask = int(fs[FS_STENCIL_VALUE_MASK + o])
        wmask = int(fs[FS_STENCIL_WRITEMASK + o])
        if not passes(int(fs[FS_STENCIL_FUNC + o]), ref & vmask, s & vmask):
            _stencil_write(stencil, y, x, int(fs[FS_STENCIL_FAIL + o]), s, ref, wmask)
            return False
    if fs[FS_DEPTH_TEST] != 0.0:
        if not passes(int(fs[FS_DEPTH_FUNC]), z, depth[y, x]):
            if s_test:
                _stencil_write(stencil, y, x, int(fs[FS_STENCIL_ZFAIL + o]), s, ref, wmask)
            return False
        if fs[FS_DEPTH_WRITE] != 0.0:
            depth[y, x] = z
    if s_test:
        _stencil_write(stencil, y, x, int(fs[FS_STENCIL_ZPASS + o]), s, ref, wmask)
    has_alpha = alpha.shape[0] != 0
    if fs[FS_LOGIC_OP] != 0.0:        # replaces blending
        op = int(fs[FS_LOGIC_CODE])
        da = _unorm8(alpha[y, x]) if has_alpha else 255
        r = _logic(op, _unorm8(r), _unorm8(color[y, x, 0]))
        g = _logic(op, _unorm8(g), _unorm8(color[y, x, 1]))
        b = _logic(op, _unorm8(b), _unorm8(color[y, x, 2]))
        a = _logic(op, _unorm8(a), da)
    elif fs[FS_BLEND] != 0.0:
        da = _unorm8(alpha[y, x]) if has_alpha else 255
        r, g, b, a = _blend(r, g, b, a, _unorm8(color[y, x, 0]), _unorm8(color[y, x, 1]),
                            _unorm8(color[y, x, 2]), da, fs)
    if fs[FS_COLOR_MASK] != 0.0:
        color[y, x, 0] = r
    if fs[FS_COLOR_MASK + 1] != 0.0:
        color[y, x, 1] = g
    if fs[FS_COLOR_MASK + 2] != 0.0:
        color[y, x, 2] = b
    if has_alpha and fs[FS_COLOR_MASK + 3] != 0.0:
        alpha[y, x] = a
    return True


@kernel
def apply_fragments(xy, rgba, z, fs, color, alpha, depth, stencil, passed, back):
    """Fragments k = 0, 1, ... in order through :func:`apply_faced`: ``xy`` (n, 2) int64
    pixel, ``rgba`` (n, 4) float32 colour in [0, 1], ``z`` (n,) float32 window depth,
    ``back`` (n,) uint8, 1 for a back-facing polygon's fragment; ``passed`` (n,) uint8
    out, 1 where the fragment reached the colour buffer."""
    for k in range(xy.shape[0]):
        ok = apply_faced(xy[k, 0], xy[k, 1], rgba[k, 0], rgba[k, 1], rgba[k, 2], rgba[k, 3],
                         z[k], back[k] != 0, fs, color, alpha, depth, stencil)
        passed[k] = 1 if ok else 0


# -- the readable statement of the same rules -----------------------------------------------------

_CMP = {NEVER: lambda a, b: False, LESS: lambda a, b: a < b, EQUAL: lambda a, b: a == b,
        LEQUAL: lambda a, b: a <= b, GREATER: lambda a, b: a > b,
        NOTEQUAL: lambda a, b: a != b, GEQUAL: lambda a, b: a >= b, ALWAYS: lambda a, b: True}


def _q8(c):
    """rint(float32(c) * 255) of c clamped to [0, 1]: the 8-bit value."""
    return int(np.rint(np.float32(np.clip(c, 0.0, 1.0)) * np.float32(255)))


def _mul8_ref(a, b):
    return (a * b + ((a * b) >> 8) + 128) >> 8


def _factors_ref(code, src, dst, const):
    """(4,) 8-bit factor of ``code`` given (4,) 8-bit source, destination and constant."""
    src, dst, const = (np.asarray(v, np.int64) for v in (src, dst, const))
    one = np.full(4, 255)
    sat = min(src[3], 255 - dst[3])
    table = {ZERO: 0 * one, ONE: one, SRC_COLOR: src, ONE_MINUS_SRC_COLOR: 255 - src,
             DST_COLOR: dst, ONE_MINUS_DST_COLOR: 255 - dst, SRC_ALPHA: src[3] * one // 255,
             ONE_MINUS_SRC_ALPHA: (255 - src[3]) * one // 255, DST_ALPHA: dst[3] * one // 255,
             ONE_MINUS_DST_ALPHA: (255 - dst[3]) * one // 255, CONSTANT_COLOR: const,
             ONE_MINUS_CONSTANT_COLOR: 255 - const, CONSTANT_ALPHA: const[3] * one // 255,
             ONE_MINUS_CONSTANT_ALPHA: (255 - const[3]) * one // 255,
             SRC_ALPHA_SATURATE: np.array([sat, sat, sat, 255])}
    return np.asarray(table[code], np.int64)


def apply_reference(xy: np.ndarray, rgba: np.ndarray, z: np.ndarray, fs: np.ndarray,
                    color: np.ndarray, alpha: np.ndarray | None, depth: np.ndarray,
                    stencil: np.ndarray | None, back: np.ndarray | None = None) -> np.ndarray:
    """:func:`apply_fragments` in plain Python and NumPy (same arguments, buffers updated
    in place); ``back`` (n,) bool marks back-facing fragments (:func:`apply_faced`'s
    ``back``), None none. Returns the (n,) uint8 ``passed``."""
    fs0 = np.asarray(fs, np.float64)
    passed = np.zeros(len(xy), np.uint8)
    for k, ((x, y), c, zk) in enumerate(zip(xy, rgba, z)):
        fs = fs0.copy()
        if back is not None and back[k]:        # the back slots stand in for the front's
            fs[FS_STENCIL_FUNC:FS_STENCIL_WRITEMASK + 1] = fs0[FS_STENCIL_BACK:FS_STENCIL_BACK + 7]
        if fs[FS_ALPHA_TEST] and fs[FS_A2C] >= 0 and not np.float32(c[3]) > np.float32(fs[FS_A2C]):
            continue
        if fs[FS_ALPHA_TEST] and fs[FS_A2ONE]:
            c = np.array([c[0], c[1], c[2], 1.0], np.float32)
        if fs[FS_ALPHA_TEST] and not _CMP[int(fs[FS_ALPHA_FUNC])](np.float32(c[3]),
                                                                 np.float32(fs[FS_ALPHA_REF])):
            continue
        s_test = stencil.size and fs[FS_STENCIL_TEST]
        if s_test:
            s, ref = int(stencil[y, x]), int(fs[FS_STENCIL_REF])
            vm, wm = int(fs[FS_STENCIL_VALUE_MASK]), int(fs[FS_STENCIL_WRITEMASK])

            def op(which):
                code = int(fs[which])
                v = {KEEP: s, S_ZERO: 0, REPLACE: ref, INCR: min(s + 1, 255),
                     DECR: max(s - 1, 0), INVERT: 255 - s, INCR_WRAP: (s + 1) % 256,
                     DECR_WRAP: (s - 1) % 256}[code]
                stencil[y, x] = (s & ~wm & 255) | (v & wm)
            if not _CMP[int(fs[FS_STENCIL_FUNC])](ref & vm, s & vm):
                op(FS_STENCIL_FAIL)
                continue
        if fs[FS_DEPTH_TEST]:
            if not _CMP[int(fs[FS_DEPTH_FUNC])](np.float32(zk), depth[y, x]):
                if s_test:
                    op(FS_STENCIL_ZFAIL)
                continue
            if fs[FS_DEPTH_WRITE]:
                depth[y, x] = zk
        if s_test:
            op(FS_STENCIL_ZPASS)
        out = np.asarray(c, np.float64)
        if fs[FS_LOGIC_OP]:
            src = [_q8(v) for v in c]
            dst = [_q8(v) for v in color[y, x]] + [_q8(alpha[y, x]) if alpha.size else 255]
            code = int(fs[FS_LOGIC_CODE])
            table = [lambda s, d: 0, lambda s, d: s & d, lambda s, d: s & ~d, lambda s, d: s,
                     lambda s, d: ~s & d, lambda s, d: d, lambda s, d: s ^ d,
                     lambda s, d: s | d, lambda s, d: ~(s | d), lambda s, d: ~(s ^ d),
                     lambda s, d: ~d, lambda s, d: s | ~d, lambda s, d: ~s,
                     lambda s, d: ~s | d, lambda s, d: ~(s & d), lambda s, d: 255]
            out = np.array([table[code](a, b) & 255 for a, b in zip(src, dst)],
                           np.float32) / np.float32(255)
        elif fs[FS_BLEND]:
            src = [_q8(v) for v in c]
            dst = [_q8(v) for v in color[y, x]] + [_q8(alpha[y, x]) if alpha.size else 255]
            const = [_q8(v) for v in fs[FS_BLEND_COLOR:FS_BLEND_COLOR + 4]]
            f_s = _factors_ref(int(fs[FS_SRC_RGB]), src, dst, const)[:3].tolist() + \
                [_factors_ref(int(fs[FS_SRC_ALPHA]), src, dst, const)[3]]
            f_d = _factors_ref(int(fs[FS_DST_RGB]), src, dst, const)[:3].tolist() + \
                [_factors_ref(int(fs[FS_DST_ALPHA]), src, dst, const)[3]]
            f_s, f_d = np.array(f_s), np.array(f_d)
            eqs = [int(fs[FS_EQ_RGB])] * 3 + [int(fs[FS_EQ_ALPHA])]
            m = _mul8_ref
            out = np.array([{FUNC_ADD: m(s, a) + m(d, b), FUNC_SUBTRACT: m(s, a) - m(d, b),
                             FUNC_REVERSE_SUBTRACT: m(d, b) - m(s, a), MIN: min(s, d),
                             MAX: max(s, d)}[e]
                            for e, s, a, d, b in zip(eqs, src, f_s, dst, f_d)])
            out = np.clip(out, 0, 255).astype(np.float32) / np.float32(255)
        mask = fs[FS_COLOR_MASK:FS_COLOR_MASK + 4] != 0
        for i in range(3):
            if mask[i]:
                color[y, x, i] = out[i]
        if alpha.size and mask[3]:
            alpha[y, x] = out[3]
        passed[k] = 1
    return passed
