"""shadelab on a Dask cluster (``dask.distributed``): many frames, one large
ray-traced image in tiles, parameter sweeps, radiosity form factors and
batches of OpenGL programs, with the work spread over the cluster's workers.

An optional extra: ``pip install "shadelab[distributed]"``. Every function
takes ``client``: a ``distributed.Client``, or None for the current default
client (or, where there is none, a :class:`~distributed.LocalCluster` started
for the call and closed after it). :func:`connect` makes a client from a
scheduler address or a worker count, as the command line's ``--scheduler``
and ``--workers`` do.

Dask recomputes the tasks of a worker that dies: the scenes and patches are
scattered to every worker (``broadcast=True``), so a lost worker loses no
data, and a result never depends on which worker computed it.

>>> import shadelab.distributed as sd                       # doctest: +SKIP
>>> with sd.connect(workers=2) as client:                   # doctest: +SKIP
...     images = sd.render_frames(frames, client=client)
"""

from __future__ import annotations

try:
    import distributed as _distributed  # noqa: F401
except ImportError as exc:                       # pragma: no cover - depends on the install
    raise ImportError('shadelab.distributed needs Dask: pip install "shadelab[distributed]" '
                      f"(or pip install \"dask[distributed]\"); {exc}") from exc

from .cluster import Cluster, connect, dashboard_link
from .frames import Frame, FrameError, frames_along, render_frames, render_tiled
from .gl import ProgramResult, run_programs
from .radiosity import form_factors, progressive, solve
from .sweep import Sweep, sweep

__all__ = [
    "Cluster",
    "Frame",
    "FrameError",
    "ProgramResult",
    "Sweep",
    "connect",
    "dashboard_link",
    "form_factors",
    "frames_along",
    "progressive",
    "render_frames",
    "render_tiled",
    "run_programs",
    "solve",
    "sweep",
]
