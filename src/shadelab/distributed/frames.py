"""Frames on the workers: animations, walkthroughs, turntables, and one large
ray-traced image cut into tiles."""

from __future__ import annotations

import copy
import traceback
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from . import _worker
from .cluster import Shared, gather_queued, scatter_once, using

if TYPE_CHECKING:                 # for the annotations only (Dask is imported when used)
    from distributed import Client

    from ..image import Image
    from ..scene.camera import Camera
    from ..scene.scene import Scene


__all__ = ["TASK_BYTES", "Frame", "FrameError", "frames_along", "guided", "render_frames",
           "render_tiled", "tile_rects"]


@dataclass
class Frame:
    """One frame to render.

    scene : Scene, a :class:`~shadelab.radiosity.Solution` (a walkthrough of a
        solved scene) or the path of a scene file (read on the worker, which
        must see the same file)
    size : (width, height) in pixels
    method : "raster", "raytrace" or "radiosity" (as :func:`shadelab.render`);
        ignored for a Solution, which is drawn by the raster pipeline
    options : the method's options (``shading``, ``samples``, ``seed``, ...)
    camera : Camera or None (None: the scene's own)
    """

    scene: object
    size: tuple = (640, 480)
    method: str = "raster"
    options: dict = field(default_factory=dict)
    camera: object = None

    def __post_init__(self):
        w, h = (int(v) for v in self.size)
        if w < 1 or h < 1:
            raise ValueError(f"size: expected positive (width, height), got {self.size}")
        self.size = (w, h)
        self.options = dict(self.options or {})


@dataclass
class FrameError:
    """A frame that failed: its index, ``error`` (``Type: message``) and the
    worker's ``traceback`` text. It stands in the frame's place; the other
    frames complete."""

    index: int
    error: str
    traceback: str = ""

    def __str__(self):
        return f"frame {self.index}: {self.error}"


def frames_along(scene: Scene, cameras: Iterable[Camera], size: tuple[int, int] = (640, 480),
                 method: str = "raster", **options: Any) -> list[Frame]:
    """One :class:`Frame` of ``scene`` per camera (a camera path, e.g.
    :func:`shadelab.radiosity.camera_path`)."""
    return [Frame(scene, size, method, dict(options), cam) for cam in cameras]


def _as_frame(f) -> Frame:
    if isinstance(f, Frame):
        return f
    if isinstance(f, (tuple, list)) and 1 <= len(f) <= 5:
        return Frame(*f)
    raise TypeError(f"frames: expected Frame or (scene, size, method, options[, camera]), "
                    f"got {type(f).__name__}")


def _scene_key(scene) -> str | None:
    """A file's key (its resolved path and modification time); None for objects."""
    if isinstance(scene, (str, Path)):
        p = Path(scene)
        try:
            return f"{p.resolve()}@{p.stat().st_mtime_ns}"
        except OSError:
            return str(p)
    return None


def _with_camera(scene, camera):
    if camera is None:
        return scene
    out = copy.copy(scene)
    out.camera = camera
    return out


def _compiled(scene, key):
    """The scene's ray-tracing arrays and BVH, built once per worker."""
    from ..raytrace import compile_scene
    return _worker.cached("bvh", key, lambda: compile_scene(scene))


def _load(scene, key):
    if isinstance(scene, (str, Path)):
        from ..scene.files import load_scene
        return _worker.cached("file", key, lambda: load_scene(scene))
    return scene


def render_one(scene, key, size, method, options, camera):
    """Render one frame where this runs (a worker): a Solution drawn, a ray
    trace with the worker's compiled scene, else :func:`shadelab.render`."""
    from .. import render
    from ..radiosity import Solution
    w, h = size
    scene = _load(scene, key)
    if isinstance(scene, Solution):
        return scene.render(camera, w, h, **options)
    if method == "raytrace" and "compiled" not in options:
        options = {**options, "compiled": _compiled(scene, key)}
    return render(_with_camera(scene, camera), w, h, method=method, **options)


def write_image(image, out: str, name: str) -> str:
    """Write ``image`` as ``out/name`` (a folder or any fsspec URL); the path."""
    if "://" in str(out):
        import fsspec
        url = str(out).rstrip("/") + "/" + name
        fs, path = fsspec.core.url_to_fs(url)
        fs.makedirs(fs._parent(path), exist_ok=True)
        with fs.open(path, "wb") as f:
            image.to_pil().save(f, format=Path(name).suffix.lstrip(".").upper() or "PNG")
        return url
    p = Path(out) / name
    p.parent.mkdir(parents=True, exist_ok=True)
    image.save(p)
    return str(p)


@_worker.task
def _frames_task(scene, key, frames, out, name):
    """Frames ``(index, size, method, options, camera)`` of one scene, in order; a
    frame that fails is a :class:`FrameError` in its place."""
    results = []
    for index, size, method, options, camera in frames:
        try:
            image = render_one(scene, key, size, method, options, camera)
            results.append(image if out is None else write_image(image, out, name.format(index)))
        except Exception as exc:  # noqa: BLE001 - reported in the frame's place
            results.append(FrameError(index, f"{type(exc).__name__}: {exc}",
                                      traceback.format_exc()))
    return results


TASK_BYTES = 64 * 2 ** 20
"""The most result bytes (17 a pixel: colour, depth, coverage) one frame task
is planned to send back."""


def guided(left: int, workers: int, item_bytes: int) -> int:
    """Items the next task takes when ``left`` remain: ``ceil(left / (2
    workers))``, at most :data:`TASK_BYTES` of results of ``item_bytes``
    each, at least one. Long tasks first (few to schedule: a task costs the
    scheduler and the client milliseconds), a frame or tile at the end (the
    workers finish together)."""
    return max(1, min(-(-left // (2 * max(1, workers))), TASK_BYTES // max(1, item_bytes)))


def _chunks(frames, refs, per_task=None, workers=1):
    """Runs of consecutive frames that share a scene: (first index, ref, key,
    frames). ``per_task`` frames each; None: guided, a run starting with ``r``
    frames left takes ``ceil(r / (2 workers))`` (at most :data:`TASK_BYTES` of
    results), so the first tasks are long (few of them to schedule) and the
    last ones a frame or two (no worker finishes long after the others)."""
    out, size = [], 0
    n = len(frames)
    for i, (f, (ref, key)) in enumerate(zip(frames, refs)):
        item = (i, f.size, f.method, f.options, f.camera)
        if out and out[-1][2] == key and len(out[-1][3]) < size:
            out[-1][3].append(item)
            continue
        w, h = f.size
        size = int(per_task) if per_task is not None else guided(n - i, workers, 17 * w * h)
        out.append((i, ref, key, [item]))
    return out


def render_frames(frames: Sequence[Frame | tuple], client: Client | None = None,
                  out: str | Path | None = None, name: str = "frame_{:04d}.png",
                  progress: bool | Callable[..., Any] | None = False,
                  errors: Literal["report", "raise"] = "report",
                  frames_per_task: int | None = None) -> list:
    """Render ``frames`` on the cluster's workers, in frame order.

    frames : list of :class:`Frame` or ``(scene, size, method, options[, camera])``
    out : None (return :class:`~shadelab.image.Image` s) or a folder / fsspec URL
        (``s3://bucket/walk``, ``file:///tmp/walk``) the workers write
        ``name.format(index)`` into; the paths are returned.
    progress : True (a bar on stderr over the whole job, in frames) or
        ``progress(done, total)``.
    errors : "report" (a failed frame is a :class:`FrameError` in its place, the
        others complete) or "raise" (RuntimeError after all frames, naming the
        failed ones).
    frames_per_task : consecutive frames of one scene rendered by one task; None:
        shrinking tasks, half the frames left shared by the workers, down to
        one frame (a small frame renders in tens of milliseconds, about what
        the scheduler spends on a task, so it pays to batch them; the small
        last tasks keep the workers busy to the end).

    Tasks are handed out two per worker at a time, the next as one finishes,
    so a faster worker renders more frames. Each distinct scene object is
    scattered to every worker once (not sent with every frame); a ray-traced
    scene's BVH is built once per worker.
    """
    if errors not in ("report", "raise"):
        raise ValueError(f"errors: expected 'report' or 'raise', got {errors!r}")
    frames = [_as_frame(f) for f in frames]
    if out is not None and "://" not in str(out):
        out = str(Path(out).resolve())
    if frames_per_task is not None and int(frames_per_task) < 1:
        raise ValueError(f"frames_per_task: expected a positive count, got {frames_per_task}")
    with using(client) as c:
        sent = {}                                     # id(scene) -> Shared
        refs = []
        for f in frames:
            key = _scene_key(f.scene)
            if key is not None:
                refs.append((str(f.scene), key))
                continue
            if id(f.scene) not in sent:
                sent[id(f.scene)] = scatter_once(c, f.scene)
            refs.append((sent[id(f.scene)], sent[id(f.scene)].key))
        workers = max(1, len(c.scheduler_info()["workers"]))
        chunks = _chunks(frames, refs, frames_per_task, workers)

        def submit(k):
            _, ref, key, items = chunks[k]
            ref = ref.future if isinstance(ref, Shared) else ref
            return c.submit(_frames_task, ref, key, items, out, name, pure=False)

        def failed_chunk(k, exc):
            return [FrameError(item[0], f"{type(exc).__name__}: {exc}") for item in chunks[k][3]]
        results = [r for chunk in gather_queued(submit, len(chunks), 2 * workers, c, progress,
                                                "frames", "frame", on_error=failed_chunk,
                                                sizes=[len(ch[3]) for ch in chunks])
                   for r in chunk]
    failed = [r for r in results if isinstance(r, FrameError)]
    if failed and errors == "raise":
        raise RuntimeError(f"{len(failed)} of {len(frames)} frames failed: "
                           + "; ".join(str(e) for e in failed[:5]))
    return results


def tile_rects(width: int, height: int,
               tile: int | tuple[int, int] = 256) -> list[tuple[int, int, int, int]]:
    """``(x0, y0, x1, y1)`` rectangles covering ``width x height``, rows first;
    ``tile`` an int or (tile width, tile height)."""
    tw, th = (tile, tile) if np.isscalar(tile) else tile
    tw, th = int(tw), int(th)
    if tw < 1 or th < 1:
        raise ValueError(f"tile: expected positive sizes, got {tile}")
    return [(x, y, min(x + tw, width), min(y + th, height))
            for y in range(0, height, th) for x in range(0, width, tw)]


@_worker.task
def _tiles_task(scene, key, width, height, rects, options):
    from ..raytrace import render_rect
    compiled = _compiled(scene, key)
    return [render_rect(scene, width, height, r, compiled=compiled, **options) for r in rects]


def render_tiled(scene: Scene, width: int, height: int, client: Client | None = None,
                 tile: int | tuple[int, int] = 256,
                 progress: bool | Callable[..., Any] | None = False,
                 tiles_per_task: int | None = None, **options: Any) -> Image:
    """Ray-trace ``scene`` at ``width x height`` in tiles on the workers: the
    assembled :class:`~shadelab.image.Image` is byte for byte
    :func:`shadelab.raytrace.render` ``(scene, width, height, **options)``
    (sampling is seeded per pixel, not per task). ``tile``: pixels per side
    (int or (w, h)); ``tiles_per_task``: consecutive tiles (rows first) one
    task traces, None: :func:`guided` sizes, handed out two per worker at a
    time as in :func:`render_frames`. The scene goes to each worker once, and
    each worker builds its BVH once. ``Image.info`` adds ``tiles`` and
    ``workers``. The display transform options of :func:`shadelab.render`
    (``display``, ``transfer``, ``exposure``, ``tonemap``, ``white``) are
    checked before any work and carried by the returned image."""
    from ..image import Image
    from ..raytrace import DEFAULTS
    from ..render import _DISPLAY, _display
    shown = {k: options.pop(k) for k in _DISPLAY if k in options}
    display = _display({k: v for k, v in shown.items() if v is not None})
    unknown = set(options) - set(DEFAULTS)
    if unknown:
        raise TypeError(f"render_tiled: unknown options {sorted(unknown)}; "
                        f"known: {sorted(DEFAULTS) + sorted(_DISPLAY)}")
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        raise ValueError(f"width, height: expected >= 1, got {width} x {height}")
    if tiles_per_task is not None and int(tiles_per_task) < 1:
        raise ValueError(f"tiles_per_task: expected a positive count, got {tiles_per_task}")
    rects = tile_rects(width, height, tile)
    with using(client) as c:
        workers = max(1, len(c.scheduler_info()["workers"]))
        x0, y0, x1, y1 = rects[0]
        groups, i = [], 0
        while i < len(rects):
            k = (int(tiles_per_task) if tiles_per_task is not None else
                 guided(len(rects) - i, workers, 17 * (x1 - x0) * (y1 - y0)))
            groups.append(rects[i:i + k])
            i += k
        shared = scatter_once(c, scene)

        def submit(g):
            return c.submit(_tiles_task, shared.future, shared.key, width, height, groups[g],
                            options, pure=False)
        parts = [p for group in gather_queued(submit, len(groups), 2 * workers, c, progress,
                                              "tiles", "tile", sizes=[len(g) for g in groups])
                 for p in group]
        workers = len(c.scheduler_info()["workers"])
    color = np.zeros((height, width, 3), np.float32)
    depth = np.ones((height, width), np.float32)
    coverage = np.zeros((height, width), bool)
    for (x0, y0, x1, y1), p in zip(rects, parts):
        color[y0:y1, x0:x1] = p.color
        depth[y0:y1, x0:x1] = p.depth
        coverage[y0:y1, x0:x1] = p.coverage
    info = {"method": "raytrace", "rays": sum(p.info["rays"] for p in parts),
            "shadow_rays": sum(p.info["shadow_rays"] for p in parts),
            "trace_s": sum(p.info["trace_s"] for p in parts), "triangles": parts[0].info[
                "triangles"], "options": parts[0].info["options"], "tiles": len(rects),
            "workers": workers}
    return Image(color, depth, coverage, info).with_display(display)
