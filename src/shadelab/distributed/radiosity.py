"""Radiosity on the workers: blocks of form-factor rows (hemicube or ray
cast), the solve on the client; progressive refinement with its shooters'
rows computed in batches."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _worker
from .cluster import gather_queued, scatter_once, using

if TYPE_CHECKING:                 # for the annotations only (Dask is imported when used)
    from distributed import Client

    from ..radiosity.patches import Patches
    from ..radiosity.solution import Solution
    from ..radiosity.solvers import SolveResult
    from ..scene.scene import Scene


__all__ = ["METHODS", "form_factors", "progressive", "shooting_column", "solve"]

METHODS = {"hemicube": ("resolution", "samples"), "raycast": ("rays", "seed")}
"""The form-factor methods computed by rows, and their options."""


def _check(method, options):
    if method not in METHODS:
        raise ValueError(f"form factors on a cluster: expected one of {sorted(METHODS)} "
                         f"(methods computed row by row), got {method!r}")
    unknown = set(options) - set(METHODS[method])
    if unknown:
        raise TypeError(f"{method} form factors: unknown options {sorted(unknown)}; "
                        f"known: {list(METHODS[method])}")


def _rows(patches, key, method, options, rows):
    """Form-factor rows ``rows`` (a list of indices) of ``patches``, (k, n), here."""
    if method == "hemicube":
        from ..radiosity.hemicube import hemicube_drawer, hemicube_rows
        res = options.get("resolution", 256)
        d = _worker.cached("hemicube", f"{key}:{res}", lambda: hemicube_drawer(patches, res))
        return np.concatenate([hemicube_rows(patches, i, i + 1, drawer=d, **options)
                               for i in rows]) if rows else np.zeros((0, len(patches)))
    from ..radiosity.raycast import raycast_rows, raycast_setup
    seed = options.get("seed", 0)
    s = _worker.cached("raycast", f"{key}:{seed}", lambda: raycast_setup(patches, seed))
    return np.concatenate([raycast_rows(patches, i, i + 1, setup=s, **options)
                           for i in rows]) if rows else np.zeros((0, len(patches)))


@_worker.task
def _block_task(patches, key, method, options, lo, hi):
    return _rows(patches, key, method, options, list(range(lo, hi)))


@_worker.task
def _list_task(patches, key, method, options, rows):
    return _rows(patches, key, method, options, rows)


def form_factors(patches: Patches, method: str = "hemicube", client: Client | None = None,
                 block: int | None = None, progress: bool | Callable[..., Any] | None = False,
                 **options: Any) -> np.ndarray:
    """The dense (n, n) form factors of ``patches`` by ``method`` ("hemicube":
    ``resolution``, ``samples``; "raycast": ``rays``, ``seed``), blocks of
    ``block`` rows computed on the workers (default: about 8 blocks a worker),
    equal to :func:`shadelab.radiosity.form_factors` row for row. The patches
    are scattered to every worker once; each worker builds its hemicube drawer
    or occluder BVH once."""
    _check(method, options)
    n = len(patches)
    with using(client) as c:
        if block is None:
            workers = max(1, len(c.scheduler_info()["workers"]))
            block = max(1, -(-n // (8 * workers)))
        block = int(block)
        if block < 1:
            raise ValueError(f"block: expected at least 1 row, got {block}")
        shared = scatter_once(c, patches)
        bounds = [(lo, min(n, lo + block)) for lo in range(0, n, block)]

        def submit(i):
            return c.submit(_block_task, shared.future, shared.key, method, options,
                            *bounds[i], pure=False)
        parts = gather_queued(submit, len(bounds), len(bounds), c, progress,
                              f"{method} form factors", "block")
    return np.concatenate(parts) if parts else np.zeros((0, 0))


def solve(scene: Scene, client: Client | None = None, *, form_factor: str = "hemicube",
          block: int | None = None, ff_options: dict | None = None,
          **options: Any) -> Solution:
    """:func:`shadelab.radiosity.solve` with the form factors computed on the
    cluster (:func:`form_factors`) and the solve on the client: the same
    :class:`~shadelab.radiosity.Solution`. ``options`` are ``solve``'s."""
    from ..radiosity import solve as solve_here
    _check(form_factor, ff_options or {})

    def rows(P, method, progress=None, **o):
        return form_factors(P, method, client=client, block=block, **o)
    return solve_here(scene, form_factor=form_factor, ff_options=ff_options,
                      form_factors_fn=rows, **options)


def shooting_column(row: np.ndarray, i: int, area: np.ndarray) -> np.ndarray:
    """The column ``F[:, i]`` a shot from patch ``i`` needs, from its row
    ``F[i, :]`` by reciprocity (``A_i F_ij = A_j F_ji``), as Cohen et al.'s
    progressive refinement takes it from the shooter's own hemicube."""
    area = np.asarray(area, dtype=np.float64)
    return np.asarray(row, dtype=np.float64) * (area[i] / area)


def progressive(patches: Patches, E: np.ndarray | None = None, client: Client | None = None,
                method: str = "hemicube", batch: int = 16, ff_options: dict | None = None,
                **options: Any) -> SolveResult:
    """Progressive refinement (:func:`shadelab.radiosity.progressive`) with
    form factors computed as it goes: the rows of the ``batch`` patches of most
    unshot power are computed together on the workers, split over them, when
    the next shooter's is not yet known; each row becomes the shooter's column
    by :func:`shooting_column`. ``E`` (n, 3) the emission (default the
    patches'); ``options`` are ``progressive``'s (``tol``, ``max_shots``, ...).
    The shots and the result equal ``progressive(None, rho, E, area,
    column=lambda i: shooting_column(F[i], i, area))`` on one machine."""
    from ..radiosity.solvers import progressive as progressive_here
    ff = dict(ff_options or {})
    _check(method, ff)
    E = patches.emission if E is None else E
    with using(client) as c:
        shared = scatter_once(c, patches)
        workers = max(1, len(c.scheduler_info()["workers"]))

        def columns(indices):
            split = [p for p in np.array_split(np.asarray(indices), min(workers, len(indices)))
                     if len(p)]

            def submit(i):
                return c.submit(_list_task, shared.future, shared.key, method, ff,
                                [int(k) for k in split[i]], pure=False)
            rows = np.concatenate(gather_queued(submit, len(split), len(split), c))
            return [shooting_column(r, k, patches.area) for k, r in zip(indices, rows)]
        return progressive_here(None, patches.rho, E, patches.area, columns=columns,
                                batch=batch, **options)
