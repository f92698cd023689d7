"""What a worker process keeps between tasks: compiled scenes (BVHs), radiosity
drawers and occluders, loaded scene files; built once per key per process."""

from __future__ import annotations

import threading
from collections import Counter, OrderedDict

__all__ = ["builds", "cached", "clear", "task"]

KEEP = 16
"""Entries kept per worker process (least recently used dropped first)."""

_values: OrderedDict = OrderedDict()
_locks: dict = {}
_lock = threading.Lock()
builds: Counter = Counter()
"""How many times each (kind, key) was built in this process (read by the tests)."""


def cached(kind: str, key: str, make):
    """``make()`` for (``kind``, ``key``), built once in this process (threads of
    one worker wait for the first build rather than building it twice)."""
    k = (kind, key)
    with _lock:
        if k in _values:
            _values.move_to_end(k)
            return _values[k]
        lock = _locks.setdefault(k, threading.Lock())
    with lock:
        with _lock:
            if k in _values:
                return _values[k]
        value = make()
        with _lock:
            builds[kind + ":" + key] += 1
            _values[k] = value
            while len(_values) > KEEP:
                old, _ = _values.popitem(last=False)
                _locks.pop(old, None)
    return value


def stats() -> dict:
    """``{kind:key: builds}`` of this process."""
    with _lock:
        return dict(builds)


def clear() -> None:
    with _lock:
        _values.clear()
        _locks.clear()
        builds.clear()


_frozen = False


def _freeze() -> None:
    """Once per worker process (one a nanny started), after its first task:
    the objects alive then (Dask's, Numba's, the loaded kernels and scenes,
    some 150,000) moved out of the cyclic garbage collector's reach
    (``gc.freeze``). They live as long as the worker; a full collection
    scanned them all, 0.09 s with the GIL held in a 120-frame walkthrough
    (0.001 s after). Objects still go when their last reference does. Not in
    a process that is no multiprocessing child (threads of the client's own
    process, ``processes=False``): its objects are not this package's."""
    global _frozen
    with _lock:
        if _frozen:
            return
        _frozen = True
    import gc
    import multiprocessing
    if multiprocessing.parent_process() is not None:
        gc.freeze()


def task(fn):
    """A task function: its kernels on ``$SHADELAB_WORKER_THREADS`` threads
    (``numba.set_num_threads`` is per thread, so it is set in the task's own);
    after the first, :func:`_freeze`."""
    import functools
    import os

    @functools.wraps(fn)
    def run(*args, **kw):
        n = os.environ.get("SHADELAB_WORKER_THREADS")
        if n:
            import numba
            numba.set_num_threads(max(1, min(int(n), numba.config.NUMBA_NUM_THREADS)))
        try:
            return fn(*args, **kw)
        finally:
            if not _frozen:
                _freeze()
    return run
