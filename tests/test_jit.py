"""shadelab.jit: the decorator policy, borrowed views and the intrinsics' typing checks."""

import numpy as np
import pytest

from shadelab.jit import TypingError, borrowed, by_size, fma32, kernel, threaded
from shadelab.raytrace.bvh import WIDE_COLS, WIDE_HI, WIDE_LANES, WIDE_LO, slab4
from shadelab.raytrace.caster import NP, _frustum4, _tri_lanes


@kernel
def _copy_borrowed(a):
    return borrowed(a).copy()


@kernel
def _divide(a, b):
    return a / b


@kernel(inline="llvm")
def _twice(x):
    return 2.0 * x


@kernel
def _call_twice(x):
    return _twice(x) + 1.0


@kernel
def _slab(wide, node, ix, iy, iz, ox, oy, oz, tmax, out):
    nx = WIDE_LO if ix >= 0 else WIDE_HI
    ny = WIDE_LO + WIDE_LANES if iy >= 0 else WIDE_HI + WIDE_LANES
    nz = WIDE_LO + 2 * WIDE_LANES if iz >= 0 else WIDE_HI + 2 * WIDE_LANES
    return slab4(wide, node, nx, ny, nz, ix, iy, iz, ox * ix, oy * iy, oz * iz, tmax, out)


@kernel
def _frustum(wide, planes, eye, out):
    return _frustum4(wide, 0, planes, eye, np.float32(np.inf), out)


@kernel
def _lanes(tris, dx, dy, dz, tmax, kbest):
    _tri_lanes(tris, 0, np.float32(0.0), np.float32(0.0), np.float32(0.0), dx, dy, dz, tmax, kbest)


# ----------------------------------------------------------------------------- the policy
def test_kernel_uses_numpy_error_model():
    assert _divide(1.0, 0.0) == np.inf
    assert np.isnan(_divide(0.0, 0.0))


def test_kernel_llvm_inline_compiles():
    assert _call_twice(3.0) == 7.0


@pytest.mark.parametrize("opts", [dict(inline=True, fastmath=True),
                                  dict(inline=True, error_model="python"),
                                  dict(inline=True, parallel=True),
                                  dict(inline="always"), dict(error_model="nan")])
def test_kernel_refuses_flags_without_effect(opts):
    with pytest.raises(ValueError, match="kernel"):
        kernel(**opts)


# ----------------------------------------------------------------------------- borrowed
def test_borrowed_c_contiguous_slice_reads_its_values():
    x = np.arange(30.0).reshape(6, 5)
    part = x[2:5]
    assert part.flags.c_contiguous and not part.flags.owndata
    np.testing.assert_array_equal(_copy_borrowed(part), part)
    np.testing.assert_array_equal(_copy_borrowed(x[3]), x[3])


@pytest.mark.parametrize("view", ["transposed", "strided"])
def test_borrowed_refuses_non_contiguous(view):
    x = np.arange(30.0).reshape(6, 5)
    a = x.T if view == "transposed" else x[:, 1:]
    with pytest.raises(TypingError, match="borrowed: expected a C-contiguous array"):
        _copy_borrowed(a)


# ----------------------------------------------------------------------------- intrinsics
def _wide_node(rng):
    w = np.zeros((1, WIDE_COLS), np.float32)
    for a in range(3):
        lo = rng.uniform(-2, 1, 4).astype(np.float32)
        w[0, WIDE_LO + WIDE_LANES * a:WIDE_LO + WIDE_LANES * (a + 1)] = lo
        w[0, WIDE_HI + WIDE_LANES * a:WIDE_HI + WIDE_LANES * (a + 1)] = lo + np.float32(1.5)
    return w


def test_slab4_matches_scalar_slab_test():
    rng = np.random.default_rng(3)
    f = np.float32
    for _ in range(20):
        w = _wide_node(rng)
        o = rng.uniform(-4, 4, 3).astype(f)
        d = rng.normal(size=3)
        inv = (f(1.0) / (d / np.linalg.norm(d)).astype(f)).astype(f)
        out = np.empty(4, f)
        mask = _slab(w, 0, inv[0], inv[1], inv[2], o[0], o[1], o[2], f(10.0), out)
        t0 = np.stack([w[0, WIDE_LO + 4 * a:WIDE_LO + 4 * a + 4] * inv[a] - o[a] * inv[a]
                       for a in range(3)])
        t1 = np.stack([w[0, WIDE_HI + 4 * a:WIDE_HI + 4 * a + 4] * inv[a] - o[a] * inv[a]
                       for a in range(3)])
        near = np.maximum(np.minimum(t0, t1).max(0), f(0.0))
        far = np.minimum(np.maximum(t0, t1).min(0), f(10.0))
        hit = near <= far
        assert mask == sum(1 << j for j in range(4) if hit[j])
        np.testing.assert_array_equal(out, np.where(hit, near, np.inf).astype(f))


def test_slab4_refuses_wrong_dtype_and_layout():
    f = np.float32
    args = (0, f(1), f(1), f(1), f(0), f(0), f(0), f(1))
    with pytest.raises(TypingError, match="slab4: wide: expected a C-contiguous 2-d float32"):
        _slab(np.zeros((1, WIDE_COLS)), *args, np.empty(4, f))
    with pytest.raises(TypingError, match="slab4: wide: expected a C-contiguous"):
        _slab(np.zeros((WIDE_COLS, 2), f).T, *args, np.empty(4, f))
    with pytest.raises(TypingError, match="slab4: out: expected"):
        _slab(np.zeros((1, WIDE_COLS), f), *args, np.empty(8, f)[::2])
    with pytest.raises(TypingError, match="slab4: ix: expected float32"):
        _slab(np.zeros((1, WIDE_COLS), f), 0, 1.0, f(1), f(1), f(0), f(0), f(0), f(1),
              np.empty(4, f))


def test_frustum4_refuses_wrong_dtype():
    f = np.float32
    with pytest.raises(TypingError, match="_frustum4: planes: expected a C-contiguous 2-d float32"):
        _frustum(np.zeros((1, WIDE_COLS), f), np.zeros((4, 3)), np.zeros(3, f), np.empty(4, f))


def test_tri_lanes_hits_and_refuses_wrong_dtype():
    f = np.float32
    tris = np.array([[-1, -1, 5, 2, 0, 0, 0, 2, 0]], f)       # z = 5, x, y in [-1, 1]
    d = np.zeros((3, NP), f)
    d[2] = 1.0
    d[0, 1] = 0.5                                              # ray 1 misses (x = 2.5 at z = 5)
    tmax = np.full(NP, np.inf, f)
    kbest = np.full(NP, -1, np.int32)
    _lanes(tris, d[0], d[1], d[2], tmax, kbest)
    assert kbest[0] == 0 and tmax[0] == 5.0
    assert kbest[1] == -1 and tmax[1] == np.inf
    with pytest.raises(TypingError, match="_tri_lanes: kbest: expected a C-contiguous 1-d int32"):
        _lanes(tris, d[0], d[1], d[2], tmax, kbest.astype(np.int64))
    with pytest.raises(TypingError, match="_tri_lanes: tris: expected"):
        _lanes(tris.astype(np.float64), d[0], d[1], d[2], tmax, kbest)


def _round_f32(x):
    """The float32 nearest the exact rational ``x`` (ties to even)."""
    from fractions import Fraction
    f = np.float32(float(x))
    cands = [f, np.nextafter(f, np.float32(np.inf)), np.nextafter(f, np.float32(-np.inf))]
    best = min(cands, key=lambda c: (abs(Fraction(float(c)) - x),
                                     int(np.frombuffer(c.tobytes(), np.uint32)[0]) & 1))
    return best


@kernel
def _fma_all(a, b, c, out):
    for i in range(a.shape[0]):
        out[i] = fma32(a[i], b[i], c[i])


def test_fma32_rounds_once_exactly():
    """Against exact rational arithmetic, and where rounding a*b + c to float64
    first and then to float32 (double rounding) gives another value."""
    from fractions import Fraction
    rng = np.random.default_rng(7)
    n = 4000
    a = rng.standard_normal(n).astype(np.float32)
    b = rng.standard_normal(n).astype(np.float32)
    # c close to -a*b: the sum cancels, where a single rounding matters most
    c = (-(a.astype(np.float64) * b) * (1 + rng.standard_normal(n) * 1e-7)).astype(np.float32)
    c[::2] = rng.standard_normal(n // 2).astype(np.float32)
    out = np.empty(n, np.float32)
    _fma_all(a, b, c, out)
    exact = [_round_f32(Fraction(float(x)) * Fraction(float(y)) + Fraction(float(z)))
             for x, y, z in zip(a, b, c)]
    np.testing.assert_array_equal(out, np.array(exact, np.float32))
    # (1 + 2^-12)^2 + 2^-60 lies just above the midpoint between two float32s; rounding
    # to float64 first drops the 2^-60 and the tie then goes to even: one step low
    x, z = np.float32(1 + 2 ** -12), np.float32(2 ** -60)
    one = np.empty(1, np.float32)
    _fma_all(np.array([x]), np.array([x]), np.array([z]), one)
    assert one[0] == np.float32(1 + 2 ** -11 + 2 ** -23)
    assert np.float32(np.float64(x) * np.float64(x) + np.float64(z)) == np.float32(1 + 2 ** -11)


def test_by_size_runs_the_same_function_serial_and_parallel():
    from numba import prange

    @by_size(threshold=100)
    def _double(a, out):
        for i in prange(a.shape[0]):
            out[i] = 2 * a[i]

    for n in (10, 1000):
        a = np.arange(n, dtype=np.float64)
        out = np.empty(n)
        _double(a, out)
        np.testing.assert_array_equal(out, 2 * a)
    assert _double.serial.signatures and _double.parallel.signatures
    assert _double.serial is not _double.parallel


@threaded
def _square_rows(lo, hi, a, out, seen):
    for i in range(lo, hi):
        out[i] = a[i] * a[i]
        seen[i] += 1


@threaded
def _fail_at(lo, hi, bad, out):
    for i in range(lo, hi):
        if i == bad:
            raise ValueError("bad row")
        out[i] = i


@pytest.mark.parametrize("n", [0, 1, 7, 1000, 100_003])
@pytest.mark.parametrize("threads", [1, 2])
def test_threaded_covers_every_item_once(n, threads):
    import numba
    a = np.arange(n, dtype=np.float64)
    out = np.full(n, -1.0)
    seen = np.zeros(n, np.int64)
    before = numba.get_num_threads()
    numba.set_num_threads(min(threads, numba.config.NUMBA_NUM_THREADS))
    try:
        _square_rows(n, a, out, seen)
        np.testing.assert_array_equal(out, a * a)
        np.testing.assert_array_equal(seen, 1)
        done = []                                # per-chunk reports add up to n, on 1 thread too
        _square_rows(n, a, out, seen, done=done.append)
    finally:
        numba.set_num_threads(before)
    assert sum(done) == n and (n < 2 or len(done) > 1)
    np.testing.assert_array_equal(seen, 2)


def test_threaded_raises_a_chunks_error_in_the_caller():
    out = np.zeros(5000, np.int64)
    with pytest.raises(ValueError, match="bad row"):
        _fail_at(5000, 4321, out)
    assert _fail_at.kernel.signatures
