"""Parallel granularity: a kernel runs on Numba's threads only when a call is large.

Waking a thread pool and joining it costs tens of microseconds on an idle
machine and milliseconds on a busy one (the other threads wait for cores that
other processes hold), while the per-vertex and per-triangle passes of a
frame take 0.05-0.6 ms on one thread at 20k triangles. :func:`by_size`
compiles such a kernel twice, serial and parallel, and picks by the size of
the call; each variant is compiled the first time a call of its size comes,
so a process that only draws small batches never compiles the parallel one.
Whole-frame passes (rasterizing spans, resolving pixels) stay ``parallel=True``.
"""

from __future__ import annotations

import functools
import types

from numba import njit

__all__ = ["by_size", "PARALLEL_MIN_ITEMS"]

PARALLEL_MIN_ITEMS = 100_000
"""Rows of the sized argument from which a :func:`by_size` kernel uses threads."""


def by_size(fn=None, *, threshold: int = PARALLEL_MIN_ITEMS, size_arg: int = 0, **flags):
    """Decorator: ``fn`` as a serial and a parallel Numba kernel (``cache=True``,
    ``flags`` passed to both), the parallel one used when argument ``size_arg``
    has at least ``threshold`` rows. ``prange`` loops run as ``range`` in the
    serial kernel. The two are cached under different names; ``.serial`` and
    ``.parallel`` are the dispatchers."""
    if fn is None:
        return functools.partial(by_size, threshold=threshold, size_arg=size_arg, **flags)
    parallel = njit(parallel=True, cache=True, **flags)(fn)
    twin = types.FunctionType(fn.__code__, fn.__globals__, fn.__name__ + "_serial",
                              fn.__defaults__, fn.__closure__)
    twin.__qualname__ = fn.__qualname__ + "_serial"     # its own cache file
    twin.__module__, twin.__doc__ = fn.__module__, fn.__doc__
    serial = njit(cache=True, **flags)(twin)

    @functools.wraps(fn)
    def call(*args):
        return (parallel if args[size_arg].shape[0] >= threshold else serial)(*args)

    call.serial, call.parallel, call.threshold = serial, parallel, threshold
    return call
