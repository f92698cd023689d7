"""Clients and clusters: a running scheduler, a LocalCluster, or the default client."""

from __future__ import annotations

import contextlib
import os
from collections.abc import Callable, Iterator, Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:                 # for the annotations only (Dask is imported when used)
    from distributed import Client, Future, LocalCluster


__all__ = ["LOST", "QUIET", "RESUBMITS", "THREADS_ENV", "Cluster", "Shared", "connect",
           "dashboard_link", "gather", "gather_queued", "scatter_once", "using"]


THREADS_ENV = "SHADELAB_WORKER_THREADS"
"""Environment variable: the threads a worker's kernels use (``numba.set_num_threads``
in each task); unset, Numba's default (every core). ``dask worker`` processes
on a machine of C cores running W workers want ``C // W``."""


QUIET = {"distributed.admin.tick.interval": "500ms",
         "distributed.admin.system-monitor.interval": "2s",
         "distributed.admin.system-monitor.disk": False,
         "distributed.worker.memory.monitor-interval": "500ms"}
"""Dask settings of the clusters :func:`connect` starts: fewer of the periodic
callbacks every scheduler, nanny and worker runs whether or not it has work
(Dask's defaults: an event-loop health tick every 20 ms, a psutil sample of
CPU, memory, network and disk every 500 ms, a memory check every 100 ms).
Each wakes the process, and a worker's event loop must take the GIL from the
task's kernel to run them. With them, an idle 1-worker cluster used 52 ms of
CPU a second in the client's process and 27 ms in the worker, 9 ms and 5 ms
with these; a 60-frame walkthrough's event loops 0.49-0.56 s (client) and
0.45 s (worker) of CPU, 0.28-0.30 s and 0.30-0.34 s (measured under load,
results still gathered through the scheduler). The worker
still reports to the scheduler (heartbeats) as often, and the memory limits
are still enforced, checked every 0.5 s."""


class Cluster:
    """A :class:`distributed.Client` and, when this object started it, its
    :class:`~distributed.LocalCluster`; a context manager that closes what it
    started (a cluster it only connected to keeps running)."""

    def __init__(self, client: Client, local: LocalCluster | None = None) -> None:
        self.client, self.local = client, local

    @property
    def dashboard_link(self) -> str:
        return dashboard_link(self.client)

    def close(self) -> None:
        self.client.close()
        if self.local is not None:
            self.local.close()

    def __enter__(self):
        return self.client

    def __exit__(self, *exc):
        self.close()


def connect(scheduler: str | None = None, workers: int | None = None, *,
            threads_per_worker: int = 1, processes: bool = True, profile: bool = False,
            **cluster_options: Any) -> Cluster:
    """A :class:`Cluster`: the scheduler at ``scheduler`` (``tcp://HOST:8786``,
    started by ``dask scheduler``), or a new ``LocalCluster`` of ``workers``
    worker processes of ``threads_per_worker`` threads each (default: one per
    core). The workers inherit this process's environment (``NUMBA_CACHE_DIR``
    among it: they use the compiled kernels already cached); a local worker's
    kernels use ``threads_per_worker`` threads (:data:`THREADS_ENV`) so that
    workers do not compete for the same cores. ``profile``: keep Dask's
    statistical profiler on the local workers (the dashboard's Profile page);
    it samples every task thread every 10 ms, which made a ray-traced tile
    30 % slower on a busy 2-core machine, so it is off by default."""
    from distributed import Client, LocalCluster
    if scheduler is not None and workers is not None:
        raise ValueError("give a scheduler address or a worker count, not both")
    if scheduler is not None:
        return Cluster(Client(scheduler))
    if workers is not None and int(workers) < 1:
        raise ValueError(f"workers: expected at least 1, got {workers}")
    n = int(workers) if workers is not None else max(1, (os.cpu_count() or 1)
                                                     // max(1, threads_per_worker))
    env = {THREADS_ENV: str(int(threads_per_worker))}
    for k in ("NUMBA_CACHE_DIR", "SHADELAB_CACHE_DIR", "PYTHONPATH"):
        if k in os.environ:
            env[k] = os.environ[k]
    cluster_options.setdefault("dashboard_address", ":0")
    import dask
    # all ready tasks go to the workers at once (no round trip to the scheduler
    # between two tasks of a worker: 20 ms each on a busy machine); work
    # stealing still evens out the workers
    # Dask sets MALLOC_TRIM_THRESHOLD_ in its workers; an explicit threshold stops
    # glibc from raising its mmap threshold, so every frame-sized array became a
    # fresh mmap (4x the page faults of the same render in this process)
    spawn_env = {k: v for k, v in dask.config.get("distributed.nanny.pre-spawn-environ",
                                                  {}).items() if k != "MALLOC_TRIM_THRESHOLD_"}
    with dask.config.set({"distributed.worker.profile.enabled": bool(profile),
                          "distributed.scheduler.worker-saturation": float("inf"),
                          "distributed.nanny.pre-spawn-environ": spawn_env, **QUIET}):
        local = LocalCluster(n_workers=n, threads_per_worker=threads_per_worker,
                             processes=processes, env=env, **cluster_options)
    # results straight from the workers: through the scheduler (Dask's default,
    # for clients that cannot reach the workers) each is pickled in-band with
    # protocol 4 by the worker and crosses this process's sockets twice
    return Cluster(Client(local, direct_to_workers=True), local)


def dashboard_link(client: Client) -> str:
    """The Dask dashboard's address ('' when the scheduler serves none)."""
    try:
        return client.dashboard_link or ""
    except Exception:  # noqa: BLE001 - no dashboard (bokeh missing, or turned off)
        return ""


@contextlib.contextmanager
def using(client: Client | None) -> Iterator[Client]:
    """``client``; or the default client; or a LocalCluster for the block."""
    if client is not None:
        yield client
        return
    from distributed import default_client
    try:
        yield default_client()
        return
    except ValueError:                   # no client made yet
        pass
    with connect() as c:
        yield c


class Shared:
    """A value on every worker: scattered once to all of them (``broadcast``: a
    worker that dies loses no data) and scattered again if every copy was lost
    anyway (Dask cannot recompute scattered data: dask/distributed#3149, whose
    dependents it cancels), so that :func:`gather_queued`'s resubmitted tasks find
    it. ``key``: a hash of the contents (``dask.base.tokenize``) under which the
    workers keep what they build from it (BVHs, hemicube drawers), so that a later
    job with the same value finds them. The future's own key is new at each
    scatter: a key released by one job and scattered again by the next could be
    forgotten under the second."""

    def __init__(self, client: Client, value: Any) -> None:
        from dask.base import tokenize
        self.client, self.value = client, value
        self.key = f"{type(value).__name__}-{tokenize(value)}"
        self._future: Future | None = None

    @property
    def future(self) -> Future:
        if self._future is None or self._future.status in LOST:
            self._future = self.client.scatter(self.value, broadcast=True, hash=False)
        return self._future


LOST = ("lost", "cancelled")
"""Future states of a task whose inputs or result Dask lost (every worker that held
them died): :func:`gather_queued` submits such tasks again."""
RESUBMITS = 3
"""How many times :func:`gather_queued` submits a lost task again before it
counts as failed."""


def scatter_once(client: Client, value: Any) -> Shared:
    """``value`` on every worker (:class:`Shared`: ``.future`` for the tasks,
    ``.key`` for what the workers build from it)."""
    return Shared(client, value)


def gather(client: Client, futures: Sequence[Future],
           progress: bool | Callable[..., Any] | None = False, desc: str = "tasks",
           unit: str = "task", on_error: Callable[[int, BaseException], Any] | None = None) -> list:
    """The results of ``futures`` in their order, with a bar over the whole job
    (:func:`shadelab.progress.bar`: True draws tqdm on stderr, or a callable
    ``progress(done, total)``). A future that failed (its task raised, or the
    workers that ran it died too often) gives ``on_error(index, exception)``,
    or raises when ``on_error`` is None."""
    futures = list(futures)
    return gather_queued(futures.__getitem__, len(futures), len(futures), client, progress,
                         desc, unit, on_error)


def gather_queued(submit: Callable[[int], Future], count: int, window: int,
                  client: Client, progress: bool | Callable[..., Any] | None = False,
                  desc: str = "tasks", unit: str = "task",
                  on_error: Callable[[int, BaseException], Any] | None = None,
                  sizes: Sequence[int] | None = None) -> list:
    """The results of ``submit(i)`` (a future) for ``0 <= i < count``, in that
    order, with at most ``window`` tasks submitted and unfinished: each one
    that finishes lets the next in, so a worker that runs faster (or has a
    core to itself) gets more of them, and none waits at the end for a long
    queue of another's. ``sizes``: each task's share of the bar (default 1);
    ``progress`` and ``on_error`` as in :func:`gather`. A task Dask lost (its
    future :data:`LOST`: the workers holding its inputs or result died) is
    submitted again, up to :data:`RESUBMITS` times; its ``submit(i)`` must take
    scattered inputs from a :class:`Shared`."""
    from concurrent.futures import CancelledError

    from distributed import as_completed

    from ..progress import bar
    sizes = [1] * count if sizes is None else list(sizes)
    out: list = [None] * count
    index: dict = {}
    tries = [0] * count
    issued = 0

    def more(i=None):
        nonlocal issued
        if i is None:
            i, issued = issued, issued + 1
        f = submit(i)
        index[f.key] = i
        return f
    pending = as_completed([more() for _ in range(min(max(1, window), count))])
    with bar(progress, sum(sizes), desc, unit=unit) as b:
        # in batches of what has finished: one transfer each, not one per future
        for batch in pending.batches():
            lost = [f for f in batch if f.status in LOST and tries[index[f.key]] < RESUBMITS]
            for f in lost:
                tries[index[f.key]] += 1
                pending.add(more(index[f.key]))
            batch = [f for f in batch if f not in lost]
            for _ in batch:                    # the next tasks first: the workers' queues
                if issued < count:             # stay full while this process unpacks
                    pending.add(more())
            done = [f for f in batch if f.status == "finished"]
            for f in batch:
                if f.status != "finished":
                    exc = f.exception() if f.status == "error" else CancelledError(
                        f"task {index[f.key]}: {f.status} {1 + tries[index[f.key]]} times "
                        "(the workers holding its inputs died)")
                    if on_error is None:
                        raise exc
                    out[index[f.key]] = on_error(index[f.key], exc)
            for f, r in zip(done, client.gather(done)):
                out[index[f.key]] = r
            for f in batch + lost:
                f.release()
            b.update(sum(sizes[index[f.key]] for f in batch))
    return out
