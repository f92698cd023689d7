"""``shadelab render``: draw a scene file (or the built-in default scene) to an image."""

from __future__ import annotations

import argparse
import os
import sys
import threading
import time

from .args import api_name, size
from .cluster import add_cluster_options, cluster, wants_cluster

__all__ = ["add_display_options", "add_parser", "display_options", "run"]


def _exposure(text: str):
    """``--exposure``: a number > 0 or ``auto``."""
    import argparse
    if text.strip().lower() == "auto":
        return "auto"
    try:
        k = float(text)
    except ValueError:
        k = float("nan")
    if not k > 0 or k == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a number > 0 or 'auto', got {text!r}")
    return k


def _positive(text: str) -> float:
    import argparse
    try:
        v = float(text)
    except ValueError:
        v = float("nan")
    if not 0 < v < float("inf"):
        raise argparse.ArgumentTypeError(f"expected a number > 0, got {text!r}")
    return v


def add_display_options(p: argparse.ArgumentParser, transfer: str = "linear",
                        exposure: str = "1") -> None:
    """``--transfer``, ``--exposure``, ``--tonemap``, ``--white``: the display
    transform (:mod:`shadelab.display`) of ``render`` and ``radiosity``; each
    defaults to None (the renderer's own default, stated in the help)."""
    p.add_argument("--transfer", choices=["linear", "srgb"], default=None,
                   help=f"display encoding: linear values as OpenGL writes them, or sRGB "
                        f"(default {transfer})")
    p.add_argument("--exposure", type=_exposure, default=None,
                   help=f"scale before the tone map: a number, or auto (the 97th percentile of "
                        f"the lit values maps to 0.85; default {exposure})")
    p.add_argument("--tonemap", choices=["none", "reinhard"], default=None,
                   help="tone map after the exposure: none (default: clamp) or reinhard "
                        "(L/(1+L) on luminance, hue kept)")
    p.add_argument("--white", type=_positive, default=None,
                   help="reinhard: the luminance that maps to white (default: none, L/(1+L))")


def display_options(args: argparse.Namespace) -> dict:
    """The display options the arguments give (only those given)."""
    return {k: getattr(args, k) for k in ("transfer", "exposure", "tonemap", "white")
            if getattr(args, k) is not None}


def add_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add the ``render`` subcommand to an argparse ``subparsers``."""
    p = subparsers.add_parser(
        "render", help="render a scene file (or the built-in default scene) to an image")
    p.add_argument("scene", nargs="?",
                   help="TOML or JSON scene file, a built-in scene's name, or a mesh file "
                        "(OBJ/MTL, PLY, STL, OFF, glTF) shown by itself; omitted: the "
                        "built-in default scene")
    p.add_argument("-o", "--output", default="shadelab.png",
                   help="output image: PNG, JPEG, ... (display-encoded 8 bits) or .hdr, .pfm, "
                        ".exr (linear floats before the display transform; .exr needs OpenEXR)")
    p.add_argument("--size", type=size, default=(800, 600), help="WIDTHxHEIGHT (default 800x600)")
    p.add_argument("--shading", choices=["flat", "gouraud", "phong"], default="phong",
                   help="rasterizer: flat (one colour per polygon), gouraud (per-vertex colours "
                        "interpolated) or phong (default: normals interpolated, lit per pixel)")
    p.add_argument("--specular", choices=["phong", "blinn"], default=None,
                   help="specular term: the lecture's (R.V)^n or OpenGL's (N.H)^n "
                        "(default: the scene's)")
    p.add_argument("--method", choices=["raster", "raytrace"], default="raster",
                   help="raster (default: the z-buffer pipeline) or raytrace (Whitted: shadows, "
                        "mirrors, glass)")
    p.add_argument("--flat-mode", type=api_name, choices=["centroid", "provoking"],
                   default="centroid",
                   help="flat shading: lit at the face centroid with the face normal (default, "
                        "the lecture) or the last vertex's colour (OpenGL's provoking vertex)")
    p.add_argument("--affine", action="store_true",
                   help="affine (not perspective-correct) interpolation")
    p.add_argument("--cull", choices=["none", "back", "front"], default="none",
                   help="faces to discard before rasterizing (default none)")
    p.add_argument("--samples", type=int, default=None, help="ray tracer: supersamples per pixel")
    p.add_argument("--max-depth", "--depth", dest="depth", type=int, default=None,
                   help="ray tracer: rays per path, the camera ray counting as 1 (default 5; "
                        "--depth is accepted too)")
    p.add_argument("--seed", type=int, default=None, help="ray tracer: sampling seed")
    p.add_argument("--ground", action="store_true",
                   help="mesh files: put a floor under the model")
    add_display_options(p)
    p.add_argument("--engine", choices=["auto", "numpy", "kernels"],
                   default=os.environ.get("SHADELAB_ENGINE") or "auto",
                   help="rasterizer: auto (default, or $SHADELAB_ENGINE): the compiled kernels "
                        "when they are in the cache, else the NumPy path while they compile "
                        "in a background process; numpy (no compiling; no shadows, "
                        "supersampling, texture maps or transparency); kernels (compile now "
                        "if need be)")
    p.add_argument("--quiet", action="store_true", help="no progress bar or notices on stderr")
    p.add_argument("--sweep", action="append", default=[], metavar="PATH=V1,V2,...",
                   help="render every combination of values (repeat for more parameters: "
                        "material.k_s=0,0.5,1 material.n=5,50, light.position=..., a render "
                        "option such as shading=flat,phong) and write their contact sheet")
    p.add_argument("--tile", type=int, default=256,
                   help="ray tracer on a cluster: pixels per side of a tile task (default 256)")
    add_cluster_options(p)
    return p


def _value(text):
    """A sweep value: a number, a list of numbers ``1:0.5:0``, or a word."""
    if ":" in text:
        return tuple(float(v) for v in text.split(":"))
    try:
        return int(text)
    except ValueError:
        pass
    try:
        return float(text)
    except ValueError:
        return text


def _sweep_params(items) -> dict:
    params = {}
    for item in items:
        path, eq, values = item.partition("=")
        if not eq or not path.strip() or not values.strip():
            raise ValueError(f"--sweep: expected PATH=V1,V2,..., got {item!r}")
        params[path.strip()] = [_value(v.strip()) for v in values.split(",")]
    return params


class _Notice:
    """Prints a line on stderr if the work it guards takes longer than ``after`` seconds."""

    def __init__(self, text, after=1.0, quiet=False):
        self._timer = threading.Timer(after, lambda: print(text, file=sys.stderr, flush=True))
        self._timer.daemon = True
        self._quiet = quiet

    def __enter__(self):
        if not self._quiet:
            self._timer.start()
        return self

    def __exit__(self, *exc):
        self._timer.cancel()


def run(args: argparse.Namespace) -> int:
    """Run ``shadelab render`` with parsed ``args``; returns the exit status."""
    import shadelab

    from ..image import check_image_path
    check_image_path(args.output)                # before the work, not after it
    from ..display import Display
    Display(**display_options(args))             # a bad --white / --exposure, before the work
    t0 = time.perf_counter()
    scene = _scene(shadelab, args.scene, ground=args.ground)
    w, h = args.size
    if args.engine == "numpy" and (args.method != "raster" or args.sweep or wants_cluster(args)):
        raise ValueError("--engine numpy: the NumPy path draws one raster picture here "
                         "(not --method raytrace, --sweep or a cluster)")
    if args.sweep or wants_cluster(args):
        return _run_distributed(shadelab, scene, args, w, h, t0)
    if args.method == "raster" and args.engine != "kernels":
        done = _first_picture(shadelab, scene, args, w, h, t0)
        if done is not None:
            return done
    if args.method == "raytrace":                # a bar of its own, tiles and rays/s
        image = _render(shadelab, scene, args, w, h)
    else:
        with _Notice(f"rendering {w}x{h} ({args.method})...", after=2.0, quiet=args.quiet):
            image = _render(shadelab, scene, args, w, h)
    image.save(args.output)
    dt = time.perf_counter() - t0
    print(f"wrote {args.output} ({w}x{h}, {args.method}"
          f"{'' if args.method == 'raytrace' else ', ' + args.shading}) in {dt:.2f} s")
    return 0


def _first_picture(shadelab, scene, args, w, h, t0):
    """--engine numpy, or auto on a cold cache: the picture by the NumPy path, the
    kernels compiling in a background process meanwhile (auto); returns the exit
    status, or None when the kernels should draw (auto: they are cached, or the
    NumPy path does not draw what was asked)."""
    from .. import background
    from ..raster.numpy_path import unsupported
    opts = _options(args)
    why = unsupported(scene, **opts)
    if args.engine == "numpy" and why is not None:
        raise ValueError(f"--engine numpy: the NumPy path does not draw {why}; "
                         "use --engine kernels")
    pid = started = None
    if args.engine == "auto":
        if why is not None:
            return None
        journeys = background.journeys_for(scene)
        if all(background.journey_cached(j) for j in journeys):
            return None
        try:
            pid, started = background.compile_in_background(journeys)
        except OSError:                      # no writable cache: the kernels, as before
            return None
    image = shadelab.render(scene, w, h, engine="numpy", **opts)
    image.save(args.output)
    dt = time.perf_counter() - t0
    print(f"wrote {args.output} ({w}x{h}, raster, {args.shading}) in {dt:.2f} s")
    if pid is not None and not args.quiet:
        if started:
            note = (f"first picture drawn with the NumPy path in {dt:.1f} s; kernels compiling "
                    f"in the background (pid {pid}), later renders use them")
        else:
            last = background.last_progress("render")
            note = (f"picture drawn with the NumPy path in {dt:.1f} s; kernels still compiling "
                    f"in the background (pid {pid}" + (f": {last}" if last else "") + ")")
        print(note, file=sys.stderr)
    return 0


def _scene(shadelab, name, ground=False):
    """The built-in default scene, a scene file, or a mesh file shown by itself
    (saying how it was framed)."""
    from pathlib import Path

    from ..scene.io import MESH_FORMATS, scene_for_mesh
    if not name:
        return shadelab.default_scene()
    if Path(name).suffix.lower().lstrip(".") in MESH_FORMATS:
        scene = scene_for_mesh(name, ground=ground)
        print(scene.name)
        return scene
    return shadelab.load_scene(name)


def _options(args) -> dict:
    """The render options the arguments give (``specular`` only when given)."""
    if args.method == "raytrace":
        opts = {k: v for k, v in (("samples", args.samples), ("max_depth", args.depth),
                                  ("seed", args.seed)) if v is not None}
    else:
        opts = {"shading": args.shading, "flat_mode": args.flat_mode,
                "perspective_correct": not args.affine, "cull": args.cull}
    if args.specular is not None:
        opts["specular"] = args.specular
    return opts | display_options(args)


def _render(shadelab, scene, args, w, h):
    if args.method == "raytrace":
        return shadelab.render(scene, w, h, method="raytrace", progress=not args.quiet,
                               **_options(args))
    return shadelab.render(scene, w, h, **_options(args))


def _run_distributed(shadelab, scene, args, w, h, t0) -> int:
    """--sweep (a contact sheet) or --scheduler/--workers (the render on a cluster)."""
    import contextlib

    from .. import distributed
    params = _sweep_params(args.sweep)
    opts = _options(args)
    shown = {k: opts.pop(k) for k in display_options(args)}   # applied to the image here
    with (cluster(args, args.quiet) if wants_cluster(args)
          else contextlib.nullcontext(None)) as client:
        if params:
            for k in params:                     # a swept option replaces the argument's
                opts.pop(k, None)
            result = distributed.sweep(scene, params, w, h, method=args.method, client=client,
                                       progress=not args.quiet, **opts)
            from ..display import Display
            result.contact_sheet(display=Display(**shown) if shown else None).save(args.output)
            n = result.images[..., 0, 0, 0].size
            for idx, err in result.errors.items():
                print(f"shadelab render: sweep frame {idx}: {err}", file=sys.stderr)
            print(f"wrote {args.output} ({n} frames of {w}x{h}, {args.method}, "
                  f"{' x '.join(f'{len(v)} {k}' for k, v in params.items())}) "
                  f"in {time.perf_counter() - t0:.2f} s")
            return 1 if result.errors else 0
        if args.method == "raytrace":
            if "specular" in opts:               # the tiles take the ray tracer's options
                from ..render import _with_specular
                scene = _with_specular(scene, opts.pop("specular"))
            image = distributed.render_tiled(scene, w, h, client=client, tile=args.tile,
                                             progress=not args.quiet, **opts)
        else:
            image, = distributed.render_frames([(scene, (w, h), args.method, opts)],
                                               client=client, errors="raise")
    image = image.with_display(**shown)
    image.save(args.output)
    print(f"wrote {args.output} ({w}x{h}, {args.method} on the cluster"
          f"{', ' + str(image.info.get('tiles')) + ' tiles' if 'tiles' in image.info else ''})"
          f" in {time.perf_counter() - t0:.2f} s")
    return 0
