"""One 8 x 2 pixel block of a small triangle under GL_LESS, as LLVM vector code.

:func:`block_less` is what :func:`shadelab.raster.kernels.raster_bands` does to
the pixels of a block, for all 16 at once: the three integer edge functions
(``<16 x i32>``), one test that rejects an empty block, the depth of every pixel
from its screen-space barycentrics (``<16 x double>``, the same float64
operations in the same order as ``kernels._pixel_less``, so depth and coverage
are bit-identical to the pixel loop), the GL_LESS test against the depth buffer
and masked stores of depth and triangle id. LLVM does not vectorise the
equivalent scalar loop (tried: 2.4 times slower than the pixel loop).
:func:`block_less_reference` is the same function in NumPy, for tests.

Lane ``(i, j)`` of the block at pixel ``(qx, qy)`` (``0 <= i < BLOCK_W``,
``0 <= j < BLOCK_H``) is pixel ``(qx + i, qy + j)``; its edge value is
``w - i * s + j * t`` with ``w`` the value at the block's first pixel (fill-rule
bias included), ``s`` the decrease a pixel to the right, ``t`` the increase a
row up. The values must fit in int32 on every lane (the caller takes triangles
less than :data:`BLOCK_MAX_EXTENT` pixels wide and high), and the block must lie
inside the buffers.
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import types
from numba.core import cgutils
from numba.extending import intrinsic

from ..jit import I32, I64, ir_i64, ir_splat, ir_vector, require_array, require_scalar

__all__ = ["BLOCK_H", "BLOCK_MAX_EXTENT", "BLOCK_W", "block_less", "block_less_reference"]

BLOCK_W, BLOCK_H = 8, 2     # 8 x 2 measured fastest (4 x 4, 4 x 2, 8 x 1, 8 x 4 tried)
# |edge value| <= 2 * e * (e + 9) * 256**2 at 8 sub-pixel bits, e the extent in pixels
# (blocks reach 7 pixels past the box): 1.3e9 < 2**31 for e < 96
BLOCK_MAX_EXTENT = 96
_NL = BLOCK_W * BLOCK_H


def _concat(builder, parts):
    """Equal-length vectors joined into one, first lane first."""
    while len(parts) > 1:
        n = parts[0].type.count
        idx = ir.Constant(ir.VectorType(I32, 2 * n), list(range(2 * n)))
        parts = [builder.shuffle_vector(parts[k], parts[k + 1], idx)
                 for k in range(0, len(parts), 2)]
    return parts[0]


def _row(builder, v, j):
    """Row ``j`` of a block's vector: its lanes ``j * BLOCK_W ...``."""
    idx = ir.Constant(ir.VectorType(I32, BLOCK_W), list(range(j * BLOCK_W, (j + 1) * BLOCK_W)))
    return builder.shuffle_vector(v, ir.Constant(v.type, ir.Undefined), idx)


def _masked_store(builder, value, ptr, mask):
    """``llvm.masked.store``: the lanes of ``value`` where ``mask`` is set, to ``ptr``."""
    vt = value.type
    e = "f32" if isinstance(vt.element, ir.FloatType) else "i32"
    fnty = ir.FunctionType(ir.VoidType(), [vt, ptr.type, I32, mask.type])
    # the typed-pointer name of LLVM 14; later versions upgrade it to their ".p0"
    f = cgutils.get_or_insert_function(builder.module, fnty,
                                       f"llvm.masked.store.v{vt.count}{e}.p0v{vt.count}{e}")
    builder.call(f, [value, ptr, ir.Constant(I32, 4), mask])


@intrinsic
def block_less(typingctx, depth, tri_id, qx, qy, w0, w1, w2, s0, s1, s2, t0, t1, t2, bias1,
               bias2, inv_area, za, dzb, dzc, zoff, tid):
    """The block of pixels ``qx .. qx + 7`` x ``qy .. qy + 1`` of one triangle:
    where all three edge values are >= 0, the depth
    ``z = za + l_b * dzb + l_c * dzc`` with ``l_b = (w1 - bias1) * inv_area``,
    ``l_c = (w2 - bias2) * inv_area``; where ``0 <= z <= 1`` and
    ``zf = float32(min(max(z + zoff, 0), 1)) < depth[y, x]``, ``depth[y, x] = zf``
    and ``tri_id[y, x] = tid``. ``depth`` (H, W) float32 and ``tri_id`` (H, W)
    int32, C-contiguous; the others integers, except ``inv_area``, ``za``,
    ``dzb``, ``dzc``, ``zoff`` (float64). Other types are refused when the
    caller is compiled (TypingError)."""
    require_array("block_less", "depth", depth, types.float32, 2)
    require_array("block_less", "tri_id", tri_id, types.int32, 2)
    ints = (("qx", qx), ("qy", qy), ("w0", w0), ("w1", w1), ("w2", w2), ("s0", s0), ("s1", s1),
            ("s2", s2), ("t0", t0), ("t1", t1), ("t2", t2), ("bias1", bias1), ("bias2", bias2),
            ("tid", tid))
    for what, ty in ints:
        require_scalar("block_less", what, ty, types.Integer)
    for what, ty in (("inv_area", inv_area), ("za", za), ("dzb", dzb), ("dzc", dzc),
                     ("zoff", zoff)):
        require_scalar("block_less", what, ty, types.float64)
    sig = types.void(depth, tri_id, qx, qy, w0, w1, w2, s0, s1, s2, t0, t1, t2, bias1, bias2,
                     inv_area, za, dzb, dzc, zoff, tid)

    def codegen(context, builder, signature, args):
        dep = context.make_array(signature.args[0])(context, builder, args[0])
        tri = context.make_array(signature.args[1])(context, builder, args[1])
        width = cgutils.unpack_tuple(builder, dep.shape, 2)[1]
        iv = ir.VectorType(I32, _NL)
        dv = ir.VectorType(ir.DoubleType(), _NL)
        fv = ir.VectorType(ir.FloatType(), _NL)
        lane_i = ir.Constant(iv, [k % BLOCK_W for k in range(_NL)])
        lane_j = ir.Constant(iv, [k // BLOCK_W for k in range(_NL)])

        def ints32(x):          # an integer scalar on every i32 lane (values fit: see above)
            if x.type.width > 32:
                x = builder.trunc(x, I32)
            elif x.type.width < 32:
                x = builder.sext(x, I32)
            return ir_splat(builder, x, iv)

        def doubles(x):
            return ir_splat(builder, x, dv)

        def edge(w, s, t):      # w - i s + j t on lane (i, j)
            return builder.add(builder.sub(ints32(w), builder.mul(ints32(s), lane_i)),
                               builder.mul(ints32(t), lane_j))

        e0, e1, e2 = edge(args[4], args[7], args[10]), edge(args[5], args[8], args[11]), \
            edge(args[6], args[9], args[12])
        inside = builder.icmp_signed(">=", builder.or_(builder.or_(e0, e1), e2),
                                     ir.Constant(iv, [0] * _NL))
        bits = builder.bitcast(inside, ir.IntType(_NL))
        covered = builder.icmp_unsigned("!=", bits, ir.Constant(ir.IntType(_NL), 0))
        with builder.if_then(covered, likely=True):
            # _pixel_less's float64 arithmetic, in its order (no contraction to fma)
            ia = doubles(args[15])
            l_b = builder.fmul(builder.sitofp(builder.sub(e1, ints32(args[13])), dv), ia)
            l_c = builder.fmul(builder.sitofp(builder.sub(e2, ints32(args[14])), dv), ia)
            z = builder.fadd(builder.fadd(doubles(args[16]), builder.fmul(l_b, doubles(args[17]))),
                             builder.fmul(l_c, doubles(args[18])))
            zero, one = ir_vector(dv, 0.0), ir_vector(dv, 1.0)
            ok = builder.and_(inside, builder.and_(builder.fcmp_ordered(">=", z, zero),
                                                   builder.fcmp_ordered("<=", z, one)))
            x = builder.fadd(z, doubles(args[19]))
            # Numba's max(x, 0.0) and min(x, 1.0) are these selects (ties keep x)
            x = builder.select(builder.fcmp_ordered(">", zero, x), zero, x)
            x = builder.select(builder.fcmp_ordered("<", one, x), one, x)
            zf = builder.fptrunc(x, fv)
            first = builder.add(builder.mul(ir_i64(builder, args[3]), width),
                                ir_i64(builder, args[2]))
            rf = ir.VectorType(ir.FloatType(), BLOCK_W)
            ri = ir.VectorType(I32, BLOCK_W)
            d_rows, t_rows = [], []
            for j in range(BLOCK_H):
                at = builder.add(first, builder.mul(ir.Constant(I64, j), width))
                d_rows.append(builder.bitcast(builder.gep(dep.data, [at]), rf.as_pointer()))
                t_rows.append(builder.bitcast(builder.gep(tri.data, [at]), ri.as_pointer()))
            d = _concat(builder, [builder.load(p, align=4) for p in d_rows])
            passed = builder.and_(ok, builder.fcmp_ordered("<", zf, d))
            ids = ints32(args[20])
            for j in range(BLOCK_H):
                m = _row(builder, passed, j)
                _masked_store(builder, _row(builder, zf, j), d_rows[j], m)
                _masked_store(builder, _row(builder, ids, j), t_rows[j], m)
        return context.get_dummy_value()
    return sig, codegen


def block_less_reference(depth: np.ndarray, tri_id: np.ndarray, qx: int, qy: int, w0: int,
                         w1: int, w2: int, s0: int, s1: int, s2: int, t0: int, t1: int,
                         t2: int, bias1: int, bias2: int, inv_area: float, za: float,
                         dzb: float, dzc: float, zoff: float, tid: int) -> None:
    """:func:`block_less` in NumPy (the same arithmetic, lane by lane): writes
    ``depth`` and ``tri_id`` in place."""
    i = np.arange(BLOCK_W, dtype=np.int64)[None, :]
    j = np.arange(BLOCK_H, dtype=np.int64)[:, None]
    e0, e1, e2 = w0 - i * s0 + j * t0, w1 - i * s1 + j * t1, w2 - i * s2 + j * t2
    inside = (e0 | e1 | e2) >= 0
    l_b = (e1 - bias1).astype(np.float64) * inv_area
    l_c = (e2 - bias2).astype(np.float64) * inv_area
    z = za + l_b * dzb + l_c * dzc
    x = z + zoff
    x = np.where(0.0 > x, 0.0, x)
    x = np.where(1.0 < x, 1.0, x)
    zf = x.astype(np.float32)
    rows, cols = slice(qy, qy + BLOCK_H), slice(qx, qx + BLOCK_W)
    passed = inside & (z >= 0.0) & (z <= 1.0) & (zf < depth[rows, cols])
    depth[rows, cols][passed] = zf[passed]
    tri_id[rows, cols][passed] = np.int32(tid)
