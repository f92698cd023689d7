"""Parameter sweeps: one frame per combination of values, a labelled grid and
a contact sheet."""

from __future__ import annotations

import copy
import dataclasses
import itertools
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from . import _worker
from .cluster import gather_queued, scatter_once, using
from .frames import FrameError

if TYPE_CHECKING:                 # for the annotations only (Dask is imported when used)
    import PIL.Image
    from distributed import Client

    from ..display import Display
    from ..scene.scene import Scene


__all__ = ["Sweep", "apply", "sweep"]

_INDEX = re.compile(r"^(\w+)(?:\[(\d+)\])?$")
LECTURE = {"k_a", "k_d", "k_s", "n"}
"""The lecture's material coefficients a sweep may set (besides Material's fields)."""


def _hue(rgb):
    """``O``: an RGB's colour at unit maximum (white where it is black)."""
    rgb = np.asarray(rgb, dtype=np.float64)
    m = rgb.max()
    return tuple(rgb / m) if m > 0 else (1.0, 1.0, 1.0)


def _material(m, name, value):
    """``m`` with one field or lecture coefficient set: ``k_a``/``k_d`` scale
    ``O_d`` (the diffuse colour's hue), ``k_s`` scales ``O_s`` (the specular
    colour's hue, white if it is black), ``n`` is the shininess."""
    if name == "n":
        return dataclasses.replace(m, shininess=value)
    if name in ("k_a", "k_d"):
        O_d = _hue(m.diffuse)
        return dataclasses.replace(m, **{"ambient" if name == "k_a" else "diffuse":
                                         tuple(float(value) * c for c in O_d)})
    if name == "k_s":
        return dataclasses.replace(m, specular=tuple(float(value) * c for c in _hue(m.specular)))
    if name not in {f.name for f in dataclasses.fields(m)}:
        raise KeyError(f"material.{name}: expected a Material field or one of {sorted(LECTURE)}")
    return dataclasses.replace(m, **{name: value})


def _set(obj, parts, value, path):
    """A copy of dataclass ``obj`` with ``parts`` (``["lights[0]", "position"]``) set."""
    head, rest = parts[0], parts[1:]
    m = _INDEX.match(head)
    if not m:
        raise KeyError(f"{path}: cannot read {head!r}")
    name, idx = m.group(1), m.group(2)
    from ..scene.material import Material
    if isinstance(obj, Material) and not rest:
        return _material(obj, name, value)
    if not hasattr(obj, name):
        raise KeyError(f"{path}: {type(obj).__name__} has no {name!r}")
    cur = getattr(obj, name)
    if idx is not None:
        items = list(cur)
        i = int(idx)
        if i >= len(items):
            raise KeyError(f"{path}: {name} has {len(items)} items, no [{i}]")
        items[i] = _set(items[i], rest, value, path) if rest else value
        new = items
    elif rest:
        new = _set(cur, rest, value, path)
    else:
        new = value
    out = copy.copy(obj)
    setattr(out, name, new)
    return out


def apply(scene: Scene, assignment: dict) -> Scene:
    """A copy of ``scene`` with ``{path: value}`` set; the meshes are shared.

    Paths read as Python: ``camera.fov``, ``lights[0].position``,
    ``objects[1].material.shininess``, ``light_model.specular``, ``background``;
    ``material.X`` sets every object's material and ``light.X`` every light.
    A material takes its fields and the lecture's ``k_a k_d k_s n``."""
    for path, value in assignment.items():
        parts = path.split(".")
        if parts[0] in ("material", "back_material"):
            objs = [_set(o, parts, value, path) for o in scene.objects]
            scene = copy.copy(scene)
            scene.objects = objs
        elif parts[0] == "light":
            lights = [_set(light, parts[1:], value, path) for light in scene.lights]
            scene = copy.copy(scene)
            scene.lights = lights
        else:
            scene = _set(scene, parts, value, path)
    return scene


@_worker.task
def _sweep_task(scene, key, assignment, size, method, options):
    from .. import render
    try:
        return render(apply(scene, assignment), *size, method=method, **options)
    except Exception as exc:  # noqa: BLE001 - reported in the frame's place
        return FrameError(-1, f"{type(exc).__name__}: {exc}")


def _label(v) -> str:
    if isinstance(v, float):
        return f"{v:g}"
    if isinstance(v, (list, tuple)) and all(isinstance(x, (int, float)) for x in v):
        return "(" + ", ".join(f"{x:g}" for x in v) + ")"
    if isinstance(v, (list, tuple)):
        return f"{len(v)} " + (type(v[0]).__name__ if v else "items")
    return str(v)


@dataclass
class Sweep:
    """The frames of a sweep.

    images : (n_1, ..., n_k, H, W, 3) float32, one axis per parameter (in the
        order given), linear colour; a failed frame is NaN
    dims : the parameter names, then "y", "x", "channel"
    coords : {name: values}
    errors : {combination index tuple: message} of the frames that failed
    """

    images: np.ndarray
    dims: tuple
    coords: dict
    errors: dict

    @property
    def grid(self) -> Any:
        """An ``xarray.DataArray`` with the dims and coords when xarray is
        installed, else :attr:`images` (with :attr:`dims`, :attr:`coords`)."""
        try:
            import xarray as xr
        except ImportError:
            return self.images
        coords = {}
        for k, v in self.coords.items():
            simple = all(isinstance(x, (int, float, str, bool, np.number)) for x in v)
            coords[k] = list(v) if simple else [_label(x) for x in v]
        return xr.DataArray(self.images, dims=self.dims, coords=coords)

    def contact_sheet(self, label: bool = True,
                      display: Display | None = None) -> PIL.Image.Image:
        """A ``PIL.Image``: the frames in a grid, the last parameter across,
        the others down, each frame captioned with its values; each frame shown
        through ``display`` (a :class:`shadelab.display.Display`; default the
        clamped linear values, as ``Image`` shows them)."""
        from PIL import Image as PILImage
        from PIL import ImageDraw

        from ..display import encode
        from ..image import to_uint8
        names = list(self.coords)
        shape = self.images.shape[:len(names)]
        h, w = self.images.shape[-3:-1]
        cols = shape[-1] if shape else 1
        rows = int(np.prod(shape[:-1])) if len(shape) > 1 else 1
        cells = list(itertools.product(*(range(s) for s in shape)))
        # the default bitmap font is 6 x 11 pixels a character: captions wrap to the frame
        chars = max(1, (w - 2) // 6)
        captions = [_wrap([f"{n.split('.')[-1]}={_label(self.coords[n][i])}"
                           for n, i in zip(names, idx)], chars) if label else []
                    for idx in cells]
        cap = 11 * max(map(len, captions), default=0) + (1 if label else 0)
        sheet = PILImage.new("RGB", (cols * (w + 2), rows * (h + cap + 2)), (40, 40, 40))
        draw = ImageDraw.Draw(sheet)
        for k, (idx, lines) in enumerate(zip(cells, captions)):
            r, col = divmod(k, cols)
            x, y = col * (w + 2) + 1, r * (h + cap + 2) + 1
            frame = self.images[idx] if display is None else encode(self.images[idx], display)
            sheet.paste(PILImage.fromarray(to_uint8(frame), "RGB"), (x, y + cap))
            for j, line in enumerate(lines):
                draw.text((x + 1, y + 11 * j), line, fill=(230, 230, 230))
        return sheet

    @property
    def sheet(self) -> PIL.Image.Image:
        """:meth:`contact_sheet` with captions."""
        return self.contact_sheet()


def _wrap(tokens: list[str], chars: int) -> list[str]:
    """``tokens`` joined by spaces into lines of at most ``chars`` characters,
    breaking between tokens; a token longer than a line is cut to it."""
    lines: list[str] = []
    for t in tokens:
        t = t[:chars]
        if lines and len(lines[-1]) + 1 + len(t) <= chars:
            lines[-1] += " " + t
        else:
            lines.append(t)
    return lines


def sweep(scene: Scene, params: dict, width: int = 160, height: int = 120, method: str = "raster",
          client: Client | None = None, progress: bool | Callable[..., Any] | None = False,
          **options: Any) -> Sweep:
    """Render ``scene`` for every combination of ``params`` (``{path: values}``,
    paths as :func:`apply` reads them, e.g. ``{"material.k_s": [0, 0.5, 1],
    "material.n": [5, 50]}``; a name of one of the method's options, such as
    ``"shading"``, sweeps that option) on the cluster: a :class:`Sweep`
    (``.grid`` labelled, ``.sheet`` the contact sheet). The scene is scattered
    to the workers once; each task sends only its values."""
    from ..render import method_options
    if not params:
        raise ValueError("sweep: expected at least one parameter")
    names = list(params)
    values = [list(params[k]) for k in names]
    for k, v in zip(names, values):
        if not v:
            raise ValueError(f"sweep: {k}: no values")
    known = method_options(method)
    combos = list(itertools.product(*(range(len(v)) for v in values)))
    with using(client) as c:
        shared = scatter_once(c, scene)
        jobs = []
        for idx in combos:
            opts, assign = dict(options), {}
            for k, v, i in zip(names, values, idx):
                (opts if "." not in k and k in known else assign)[k] = v[i]
            jobs.append((assign, opts))

        def submit(i):
            assign, opts = jobs[i]
            return c.submit(_sweep_task, shared.future, shared.key, assign, (width, height),
                            method, opts, pure=False)
        frames = gather_queued(
            submit, len(jobs), len(jobs), c, progress, "sweep", "frame",
            on_error=lambda i, exc: FrameError(i, f"{type(exc).__name__}: {exc}"))
    images = np.full((*(len(v) for v in values), height, width, 3), np.nan, np.float32)
    errors = {}
    for idx, f in zip(combos, frames):
        if isinstance(f, FrameError):
            errors[idx] = f.error
        else:
            images[idx] = f.color
    return Sweep(images, (*names, "y", "x", "channel"), dict(zip(names, values)), errors)
