"""The one Numba policy of shadelab's kernels, and the low-level helpers they share.

Every compiled function is declared with :func:`kernel`::

    @kernel                                  # a plain kernel
    @kernel(parallel=True)                   # its loop is a prange over large work
    @kernel(inline=True)                     # Numba inlines it into its callers
    @kernel(inline="llvm")                   # LLVM inlines it into its callers
    @threaded                                # f(lo, hi, ...) run as f(n, ...) on threads

Why these choices:

* cached always: a kernel is compiled once per machine, not once per
  process (tens of seconds for the tracing kernels), in the cache of
  :mod:`shadelab.kernel_cache`, which is looked up by the sources of every
  module the kernel's module imports, so that it is never stale.
* ``error_model="numpy"`` everywhere: a float division by zero gives inf or
  nan (and an integer one 0), as NumPy does, instead of raising
  ZeroDivisionError. An inlined function is compiled with its caller's
  flags, so with two error models in one package the same function would
  raise in one caller and return inf in another; with one model it behaves
  the same in all of them. (It also spares each division its check.)
* whole-frame passes (an image's rows or tiles) are :func:`threaded`: a
  serial GIL-free kernel over a range of items, run on threads in chunks from
  Python; that compiles 2-5 times faster than a parfor and balances a busy
  machine better. ``parallel=True`` is for the remaining kernels whose
  ``prange`` covers large work (all ray or patch pairs): waking Numba's thread
  pool costs milliseconds on a busy machine, more than a small call's work. A kernel
  whose work is sometimes small and sometimes large (a pass over a draw's
  vertices or triangles) is a :func:`by_size` kernel: serial below
  :data:`PARALLEL_MIN_ITEMS` rows, threaded above.
* ``inline``: ``True`` copies the function's Numba IR into each caller
  before typing. The caller then sees through the tuples and arrays it
  passes (no reference counting per call, which for arrays passed per ray
  costs more than the ray), but the body is typed again in every caller and
  takes the caller's flags: ``fastmath`` or ``parallel`` on such a function
  would have no effect, so :func:`kernel` refuses them. ``"llvm"`` (Numba's
  ``forceinline``) compiles the function once, with its own flags, and has
  LLVM inline the machine IR: cheaper to compile for a big function called
  from many places, at the price of the calling convention's reference
  counts on arrays. The ray tracer's big per-ray functions
  (``trace_sample``, ``scene_hit``, ``transmittance``) are ``"llvm"``: the
  first ray-traced picture compiled in 69 s of CPU instead of 125 s, and a
  640x480 trace of the default scene took 394-418 ms against 356-403 ms.

The helpers: :func:`borrowed` (an array view without reference counting),
the typing-time checks of hand-written intrinsics (:func:`require_array`,
:func:`require_scalar`) and builders of LLVM IR for SIMD intrinsics over
``<N x float>`` vectors (``ir_*``).
"""

from __future__ import annotations

import functools
import itertools
import threading
import types as types_
import warnings
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TYPE_CHECKING, Any, Literal

import numba
from llvmlite import ir
from numba import carray, types
from numba.core import cgutils
from numba.core.errors import TypingError
from numba.extending import intrinsic

from . import kernel_cache
from .warmup import report_library_compiles

if TYPE_CHECKING:
    from numba.core.dispatcher import Dispatcher

__all__ = ["ERROR_MODEL", "PARALLEL_MIN_ITEMS", "TypingError", "borrowed", "by_size", "fma32",
           "inlined_copy", "ir_i64", "keep_alive", "threaded", "ir_lane_mask",
           "ir_load", "ir_load_vector", "ir_max", "ir_min", "ir_splat", "ir_store_vector",
           "ir_vector", "kernel", "require_array", "require_scalar"]

report_library_compiles()      # first uses on a new machine say that they compile

ERROR_MODEL = "numpy"
_INLINE = (False, True, "llvm")


def kernel(fn: Callable[..., Any] | None = None, *, parallel: bool = False,
           fastmath: bool | set[str] = False, inline: bool | Literal["llvm"] = False,
           error_model: Literal["numpy", "python"] = ERROR_MODEL,
           nogil: bool = False) -> Dispatcher | Callable[[Callable[..., Any]], Dispatcher]:
    """``numba.njit`` with the package's policy (module docstring): always
    cached, NumPy's error model unless told otherwise.

    ``parallel``: compile ``prange`` loops for the thread pool; ``nogil``: release
    the GIL while running (for :func:`threaded`); ``fastmath``:
    as ``numba.njit`` (True or a set of LLVM flags); ``inline``: False, True
    (Numba IR inlining) or ``"llvm"`` (LLVM ``alwaysinline``). Usable bare
    (``@kernel``) or with options (``@kernel(parallel=True)``). Raises
    ValueError for an unknown ``inline`` or ``error_model``, and for
    ``fastmath``, ``parallel`` or another error model on an IR-inlined
    function, whose flags are its callers'."""
    if inline not in _INLINE:
        raise ValueError(f"kernel: inline: expected one of {_INLINE}, got {inline!r}")
    if error_model not in ("numpy", "python"):
        raise ValueError(f"kernel: error_model: expected 'numpy' or 'python', got {error_model!r}")
    if inline is True and (fastmath or parallel or error_model != ERROR_MODEL):
        raise ValueError("kernel: an IR-inlined function (inline=True) is compiled with its "
                         "callers' flags: set fastmath, parallel and error_model on the "
                         "callers, or use inline='llvm'")
    opts = dict(error_model=error_model)
    if parallel:
        opts["parallel"] = True
    if fastmath:
        opts["fastmath"] = fastmath
    if nogil:
        opts["nogil"] = True
    if inline is True:
        opts["inline"] = "always"
    elif inline == "llvm":
        opts["forceinline"] = True
    def wrap(f):
        dispatcher = numba.njit(**opts)(f)
        kernel_cache.enable(dispatcher)
        return dispatcher
    return wrap if fn is None else wrap(fn)


def inlined_copy(dispatcher: Dispatcher) -> Dispatcher:
    """An IR-inlined copy of the compiled function ``dispatcher`` (a Numba
    dispatcher) for use inside other kernels, so that its per-call arrays
    are seen through. Not cached: its cache file would be the original's."""
    return numba.njit(inline="always", error_model=ERROR_MODEL)(dispatcher.py_func)


# ----------------------------------------------------------------------------- parallel granularity
PARALLEL_MIN_ITEMS = 100_000
"""Rows of the sized argument from which a :func:`by_size` kernel uses threads."""


def by_size(fn: Callable[..., Any] | None = None, *, threshold: int = PARALLEL_MIN_ITEMS,
            size_arg: int = 0, **flags: Any) -> Callable[..., Any]:
    """``fn`` as a serial and a parallel kernel (:func:`kernel` with ``flags``), the
    parallel one used when argument ``size_arg`` has at least ``threshold`` rows.

    Waking a thread pool and joining it costs tens of microseconds on an idle
    machine and milliseconds on a busy one (the other threads wait for cores
    that other processes hold), while the per-vertex and per-triangle passes of
    a frame take 0.05-0.6 ms on one thread at 20k triangles. Each variant is
    compiled the first time a call of its size comes, so a process that only
    draws small batches never compiles the parallel one; ``prange`` runs as
    ``range`` in the serial one, which is cached under its own name.
    ``.serial`` and ``.parallel`` are the two dispatchers. Whole-frame passes
    (rasterizing spans, resolving pixels) are ``kernel(parallel=True)``.
    """
    if fn is None:
        return functools.partial(by_size, threshold=threshold, size_arg=size_arg, **flags)
    parallel = kernel(fn, parallel=True, **flags)
    twin = types_.FunctionType(fn.__code__, fn.__globals__, fn.__name__ + "_serial",
                               fn.__defaults__, fn.__closure__)
    twin.__qualname__ = fn.__qualname__ + "_serial"     # its own cache file
    twin.__module__, twin.__doc__ = fn.__module__, fn.__doc__
    serial = kernel(twin, **flags)

    @functools.wraps(fn)
    def call(*args):
        return (parallel if args[size_arg].shape[0] >= threshold else serial)(*args)

    call.serial, call.parallel, call.threshold = serial, parallel, threshold
    return call


# ----------------------------------------------------------------------------- threads without parfors
_POOL = None
_POOL_LOCK = threading.Lock()
warnings.filterwarnings("ignore", r"\s*The keyword argument 'parallel=True' was specified but no "
                        "transformation", numba.NumbaPerformanceWarning)


def _pool():
    global _POOL
    with _POOL_LOCK:
        if _POOL is None:
            _POOL = ThreadPoolExecutor(max(1, numba.config.NUMBA_NUM_THREADS - 1),
                                       thread_name_prefix="shadelab-kernel")
        return _POOL


def threaded(fn: Callable[..., Any] | None = None, *, chunks_per_thread: int = 4,
             **flags: Any) -> Callable[..., Any]:
    """``fn(lo, hi, *args)``, a serial kernel over the items ``lo <= i < hi``, as a
    GIL-free :func:`kernel` that ``f(n, *args)`` runs over all ``n`` items on
    ``numba.get_num_threads()`` threads (the caller's and the package's worker
    threads), ``chunks_per_thread`` chunks per thread handed out as threads come
    free.

    Why not ``parallel=True``: Numba's parfor lowering makes a kernel 2-5 times
    slower to compile (``raster_bands`` 6.4 s against 2.2 s, ``shade_batch`` 5.1 s
    against 1.2 s), and its OpenMP workers split the work into one fixed block
    per thread, so on a busy machine every frame waits for the thread that got
    the fewest cycles; chunks taken as threads come free keep all of them
    working. The chunks must write disjoint outputs. ``f.kernel`` is the
    compiled function; an exception in a chunk is raised in the caller.
    ``f(n, *args, done=callback)`` calls ``callback(items)`` after each chunk
    (from the thread that ran it; one thread then runs chunks too), for
    progress reports.
    """
    if fn is None:
        return functools.partial(threaded, chunks_per_thread=chunks_per_thread, **flags)
    # parallel=True without a prange: no parfor is made, but Numba's parallel
    # pipeline still runs, and these kernels then run 3x faster (raster_bands 24
    # against 75 ms a frame on one thread)
    compiled = kernel(fn, nogil=True, parallel=True, **flags)

    @functools.wraps(fn)
    def call(n, *args, done=None):
        n = int(n)
        threads = min(numba.get_num_threads(), max(1, n))
        if n == 0 and done is not None:
            return
        if threads == 1 and done is None:
            compiled(0, n, *args)
            return
        n_chunks = min(n, threads * chunks_per_thread)
        bounds = [n * c // n_chunks for c in range(n_chunks + 1)]
        taken = itertools.count()                  # next() is atomic under the GIL

        def work():
            while (c := next(taken)) < n_chunks:
                compiled(bounds[c], bounds[c + 1], *args)
                if done is not None:
                    done(bounds[c + 1] - bounds[c])
        helpers = [_pool().submit(work) for _ in range(threads - 1)]
        try:
            work()
        finally:
            for h in helpers:
                h.result()

    call.kernel = compiled
    return call


# ----------------------------------------------------------------------------- typing-time checks
def require_array(where: str, what: str, ty: types.Type, dtype: types.Type, ndim: int,
                  layout: Literal["C", "F", "A"] = "C") -> None:
    """Raise TypingError unless Numba type ``ty`` is an ``ndim``-d array of
    ``dtype`` (a Numba scalar type) with ``layout`` ('C': C-contiguous).
    ``where``, ``what``: the function and argument named in the message."""
    if (not isinstance(ty, types.Array) or ty.dtype != dtype or ty.ndim != ndim
            or ty.layout != layout):
        raise TypingError(f"{where}: {what}: expected a C-contiguous {ndim}-d {dtype} array, "
                          f"got {ty}")


def require_scalar(where: str, what: str, ty: types.Type,
                   kind: types.Type | type[types.Type]) -> None:
    """Raise TypingError unless Numba type ``ty`` is ``kind``: a Numba scalar
    type (``types.float32``) or a class of them (``types.Integer``)."""
    ok = isinstance(ty, kind) if isinstance(kind, type) else ty == kind
    if not ok:
        name = kind.__name__ if isinstance(kind, type) else str(kind)
        raise TypingError(f"{where}: {what}: expected {name}, got {ty}")


# ----------------------------------------------------------------------------- arithmetic
@intrinsic
def fma32(typingctx, a, b, c):
    """``a * b + c`` in float32 with a single rounding (LLVM's ``llvm.fma.f32``:
    one instruction where the CPU has FMA, as llvmpipe's plane evaluation uses).
    Arguments of other float types are converted to float32 first."""
    for name, ty in (("a", a), ("b", b), ("c", c)):
        require_scalar("fma32", name, ty, types.Float)
    sig = types.float32(types.float32, types.float32, types.float32)

    def codegen(context, builder, signature, args):
        f32 = ir.FloatType()
        f = cgutils.get_or_insert_function(builder.module, ir.FunctionType(f32, [f32] * 3),
                                           "llvm.fma.f32")
        return builder.call(f, args)
    return sig, codegen


# ----------------------------------------------------------------------------- borrowed views
@intrinsic
def _address_as_pointer(typingctx, address, like):
    """The integer ``address`` as a pointer to ``like``'s element type;
    ``like`` must be C-contiguous (the view made from the pointer has no
    strides)."""
    if not isinstance(like, types.Array) or like.layout != "C":
        raise TypingError(f"borrowed: expected a C-contiguous array, got {like} (a transposed "
                          "or strided view would be read as if it were contiguous; pass "
                          "np.ascontiguousarray(a))")
    sig = types.CPointer(like.dtype)(address, like)

    def codegen(context, builder, signature, args):
        return builder.inttoptr(args[0], context.get_value_type(signature.return_type))
    return sig, codegen


@kernel(inline=True)
def borrowed(a):
    """A view of the C-contiguous array ``a`` (any shape and dtype) without
    a reference count (Numba's ``carray`` over its data). Passing it to a
    function costs no atomic increment and decrement, which for arrays
    passed per ray costs more than the ray itself. Only for use while ``a``
    is alive. Any other layout is refused when the caller is compiled
    (TypingError)."""
    return carray(_address_as_pointer(a.ctypes.data, a), a.shape)


@intrinsic
def keep_alive(typingctx, a):
    """Use ``a`` here and do nothing: Numba frees a local array after its last use,
    and a :func:`borrowed` view does not count as one, so the owner of views that
    are used later must be kept alive by a call at the end of the views' use.
    (Without it a 200,000-light scene freed the ray tracer's copy of the lights,
    32 MB, back to the system while its views were read: a segfault.)"""
    if not isinstance(a, types.Array):
        raise TypingError(f"keep_alive: expected an array, got {a}")
    sig = types.none(a)

    def codegen(context, builder, signature, args):
        return context.get_dummy_value()
    return sig, codegen


# ----------------------------------------------------------------------------- LLVM IR builders
I32 = ir.IntType(32)
I64 = ir.IntType(64)


def ir_i64(builder: ir.IRBuilder, v: ir.Value) -> ir.Value:
    """The integer value ``v`` sign-extended to i64 (an array index)."""
    return builder.sext(v, I64) if v.type.width < 64 else v


def ir_vector(vt: ir.VectorType, value: float) -> ir.Constant:
    """The constant ``value`` on every lane of vector type ``vt``."""
    return ir.Constant(vt, [value] * vt.count)


def ir_splat(builder: ir.IRBuilder, x: ir.Value, vt: ir.VectorType) -> ir.Value:
    """The scalar ``x`` on every lane of vector type ``vt``."""
    v = builder.insert_element(ir.Constant(vt, ir.Undefined), x, ir.Constant(I32, 0))
    return builder.shuffle_vector(v, ir.Constant(vt, ir.Undefined),
                                  ir.Constant(ir.VectorType(I32, vt.count), [0] * vt.count))


def ir_min(builder: ir.IRBuilder, a: ir.Value, b: ir.Value) -> ir.Value:
    """Lane-wise ``a if a < b else b`` (b where either is nan)."""
    return builder.select(builder.fcmp_ordered("<", a, b), a, b)


def ir_max(builder: ir.IRBuilder, a: ir.Value, b: ir.Value) -> ir.Value:
    """Lane-wise ``a if a > b else b`` (b where either is nan)."""
    return builder.select(builder.fcmp_ordered(">", a, b), a, b)


def ir_load(builder: ir.IRBuilder, ptr: ir.Value, index: int | ir.Value) -> ir.Value:
    """The scalar at element ``index`` (a Python int or an i64) of ``ptr``."""
    if isinstance(index, int):
        index = ir.Constant(I64, index)
    return builder.load(builder.gep(ptr, [index]))


def ir_load_vector(builder: ir.IRBuilder, ptr: ir.Value, index: int | ir.Value,
                   vt: ir.VectorType) -> ir.Value:
    """``vt.count`` consecutive elements from element ``index`` (a Python int
    or an i64) of ``ptr``, as one vector load (element-aligned)."""
    if isinstance(index, int):
        index = ir.Constant(I64, index)
    p = builder.gep(ptr, [index])
    return builder.load(builder.bitcast(p, vt.as_pointer()), align=_align(vt))


def ir_store_vector(builder: ir.IRBuilder, value: ir.Value, ptr: ir.Value) -> None:
    """Store the vector ``value`` to the consecutive elements at ``ptr``."""
    builder.store(value, builder.bitcast(ptr, value.type.as_pointer()), align=_align(value.type))


def ir_lane_mask(builder: ir.IRBuilder, cond: ir.Value) -> ir.Value:
    """A ``<N x i1>`` condition as an i32 bit mask (bit j: lane j)."""
    return builder.zext(builder.bitcast(cond, ir.IntType(cond.type.count)), I32)


def _align(vt):
    e = vt.element
    return e.width // 8 if isinstance(e, ir.IntType) else (8 if isinstance(e, ir.DoubleType) else 4)
