"""``shadelab.render``: one entry point for the three ways to render a scene.

``method="raster"`` is the fixed-function pipeline (``shadelab.raster``),
``"raytrace"`` Whitted ray tracing (``shadelab.raytrace``) and ``"radiosity"``
a radiosity solution drawn by the pipeline (``shadelab.radiosity``). Each
method takes its own options; an option that does not belong to the chosen
method is an error, never silently dropped. The renderers are imported when
first asked for, so that ``import shadelab`` stays light.
"""

from __future__ import annotations

import copy
import dataclasses
from typing import Any, Literal

from .image import Image
from .scene.scene import Scene

__all__ = ["ENGINES", "METHODS", "method_options", "render"]

METHODS = ("raster", "raytrace", "radiosity")

# the display transform (shadelab.display), accepted by every method
_DISPLAY = frozenset({"display", "transfer", "exposure", "tonemap", "white"})
_RASTER = frozenset({"shading", "flat_mode", "perspective_correct", "cull", "specular",
                     "shadows", "shadow_pcf", "shadow_size", "samples", "engine"}) | _DISPLAY
ENGINES = ("kernels", "numpy", "auto")
_RADIOSITY_DRAW = frozenset({"shading", "background"}) | _DISPLAY
_RADIOSITY_SOLVE = frozenset({"patches", "max_size", "form_factor", "solver", "rounds", "tol",
                              "progress", "ff_options", "solver_options"})


def method_options(method: str) -> frozenset:
    """The option names :func:`render` accepts for ``method``."""
    if method == "raster":
        return _RASTER
    if method == "raytrace":
        from .raytrace import DEFAULTS
        return frozenset(DEFAULTS) | {"specular", "compiled", "progress"} | _DISPLAY
    if method == "radiosity":
        return _RADIOSITY_DRAW | _RADIOSITY_SOLVE
    raise ValueError(f"method: expected one of {METHODS}, got {method!r}")


def render(scene: Scene, width: int = 640, height: int = 480,
           shading: Literal["flat", "gouraud", "phong"] | None = None, *,
           method: Literal["raster", "raytrace", "radiosity"] = "raster",
           **options: Any) -> Image:
    """Render ``scene`` to an :class:`~shadelab.image.Image` (``width`` x ``height`` pixels).

    Parameters
    ----------
    scene : Scene
    shading : "flat", "gouraud" or "phong" (raster; default "phong"), "flat" or
        "gouraud" (radiosity; default "gouraud"); the ray tracer takes none.
    method : "raster", "raytrace" or "radiosity".
    options : the chosen method's, see :func:`method_options`:

        * raster: ``flat_mode``, ``perspective_correct``, ``cull``, ``shadows``,
          ``shadow_pcf``, ``shadow_size``, ``samples`` (per pixel: 1, 4, 9, ...; see
          :func:`shadelab.raster.scene.render`), ``specular`` and ``engine``:
          "kernels" (default: the compiled pipeline, compiling on first use),
          "numpy" (:mod:`shadelab.raster.numpy_path`, the same picture from the
          NumPy twins without compiling; no shadows, supersampling, texture maps or
          transparency) or "auto" (the kernels when the journeys the scene needs,
          ``background.journeys_for``, are in the kernel cache, else the NumPy path
          while a detached process compiles them into the cache,
          :mod:`shadelab.background`; the kernels for what the NumPy path does not
          draw); ``image.info["engine"]`` says which drew;
        * raytrace: :data:`shadelab.raytrace.DEFAULTS` (``max_depth``,
          ``samples``, ``shadows``, ...), ``specular``, ``compiled`` and
          ``progress`` (True: a bar on stderr; or ``progress(tiles_done, tiles)``);
        * radiosity: the solver's (:func:`shadelab.radiosity.solve`: ``patches``,
          ``form_factor``, ``solver``, ...) and ``background``;
        * every method: the display transform (:mod:`shadelab.display`), a
          ``display=Display(...)`` or its fields ``transfer``, ``exposure``,
          ``tonemap``, ``white`` (over ``display``'s). Defaults: linear, exposure
          1 (raster, raytrace); sRGB, the solution's automatic exposure (radiosity).

        ``specular`` ("phong" or "blinn") overrides the scene's light model for
        this render; the scene itself is not changed.

    Raises
    ------
    TypeError
        For options that do not belong to ``method``, naming them.
    """
    if shading is not None:
        options["shading"] = shading
    known = method_options(method)
    unknown = set(options) - known
    if unknown:
        raise TypeError(f"render(method={method!r}): options {sorted(unknown)} do not belong to "
                        f"this method; its options are {sorted(known)}")
    specular = options.pop("specular", None)
    if specular is not None:
        scene = _with_specular(scene, specular)
    if method != "radiosity":
        shown = {k: options.pop(k) for k in _DISPLAY if k in options}
        shown = {k: v for k, v in shown.items() if v is not None}
        display = _display(shown)
    if method == "raster":
        return _raster(scene, width, height, options).with_display(display)
    if method == "raytrace":
        from . import raytrace
        return raytrace.render(scene, width, height, **options).with_display(display)
    from .radiosity import solve
    draw = {k: options.pop(k) for k in _RADIOSITY_DRAW if k in options}
    given = {k: v for k, v in draw.items() if k in _DISPLAY and v is not None}
    checked = _display(dict(given))                 # bad display options fail before the solve
    if "display" in given:                          # one Display, its fields overridden
        for k in given:
            draw.pop(k)
        draw["display"] = checked
    return solve(scene, **options).render(scene.camera, width, height, **draw)


def _raster(scene, width, height, options):
    """The raster picture by the engine ``options`` asks for (see :func:`render`)."""
    engine = options.pop("engine", None) or "kernels"
    if engine not in ENGINES:
        raise ValueError(f"engine: expected one of {ENGINES}, got {engine!r}")
    pid = None
    if engine == "auto":
        from . import background
        from .raster.numpy_path import unsupported
        engine = "kernels"
        if unsupported(scene, **options) is None:
            journeys = background.journeys_for(scene)
            if not all(background.journey_cached(j) for j in journeys):
                try:
                    pid, _ = background.compile_in_background(journeys)
                    engine = "numpy"
                except OSError:              # no writable cache: the kernels, as before
                    pass
    if engine == "numpy":
        from .raster.numpy_path import render as raster
    else:
        from .raster.scene import render as raster
    image = raster(scene, width, height, **options)
    image.info.setdefault("engine", "kernels")
    if pid is not None:
        image.info["compile_pid"] = pid
    return image


def _display(fields: dict):
    """A Display from ``display`` and the field options over it."""
    from .display import Display
    base = fields.pop("display", None) or Display()
    if not isinstance(base, Display):
        raise TypeError(f"display: expected a shadelab.display.Display, got {type(base).__name__}")
    return dataclasses.replace(base, **fields)


def _with_specular(scene, specular: str):
    """A shallow copy of ``scene`` whose light model uses ``specular``."""
    out = copy.copy(scene)
    out.light_model = dataclasses.replace(scene.light_model, specular=specular)
    return out
