"""The ``shadelab`` command: render, gallery, color, radiosity, tutor."""

from __future__ import annotations

import argparse
import sys
import time


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = text.lower().split("x")
        w, h = int(w), int(h)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 800x600, got {text!r}")
    if w < 1 or h < 1:
        raise argparse.ArgumentTypeError(f"expected positive sizes, got {text!r}")
    return w, h


def _add_render(sub):
    p = sub.add_parser("render", help="render a scene file (or the built-in default scene) to an image")
    p.add_argument("scene", nargs="?", help="TOML or JSON scene file; omitted: the built-in default scene")
    p.add_argument("-o", "--output", default="shadelab.png", help="output image (PNG, JPEG, ...)")
    p.add_argument("--size", type=_size, default=(800, 600), help="WIDTHxHEIGHT (default 800x600)")
    p.add_argument("--shading", choices=["flat", "gouraud", "phong"], default="phong")
    p.add_argument("--specular", choices=["phong", "blinn"], default=None,
                   help="specular term: the lecture's (R.V)^n or OpenGL's (N.H)^n (default: the scene's)")
    p.add_argument("--method", choices=["raster", "raytrace"], default="raster")
    p.add_argument("--flat-mode", choices=["centroid", "provoking"], default="centroid")
    p.add_argument("--affine", action="store_true", help="affine (not perspective-correct) interpolation")
    p.add_argument("--cull", choices=["none", "back", "front"], default="none")
    p.add_argument("--samples", type=int, default=None, help="ray tracer: supersamples per pixel")
    p.add_argument("--depth", type=int, default=None, help="ray tracer: maximum recursion depth")
    p.add_argument("--seed", type=int, default=None, help="ray tracer: sampling seed")


class _Notice:
    """Prints a line on stderr if the work it guards takes longer than ``after`` seconds."""

    def __init__(self, text, after=1.0):
        import threading
        self._timer = threading.Timer(after, lambda: print(text, file=sys.stderr, flush=True))
        self._timer.daemon = True

    def __enter__(self):
        self._timer.start()
        return self

    def __exit__(self, *exc):
        self._timer.cancel()


def _run_render(args) -> int:
    import shadelab
    t0 = time.perf_counter()
    scene = shadelab.load_scene(args.scene) if args.scene else shadelab.default_scene()
    w, h = args.size
    with _Notice("rendering... (the first run compiles shadelab's kernels once; later runs start warm)"):
        image = _render(shadelab, scene, args, w, h)
    image.save(args.output)
    dt = time.perf_counter() - t0
    print(f"wrote {args.output} ({w}x{h}, {args.method}"
          f"{'' if args.method == 'raytrace' else ', ' + args.shading}) in {dt:.2f} s")
    return 0


def _render(shadelab, scene, args, w, h):
    if args.method == "raytrace":
        opts = {k: v for k, v in (("samples", args.samples), ("max_depth", args.depth),
                                  ("seed", args.seed)) if v is not None}
        if args.specular:
            scene.light_model.specular = args.specular
        return shadelab.render(scene, w, h, method="raytrace", **opts)
    return shadelab.render(scene, w, h, shading=args.shading, flat_mode=args.flat_mode,
                           perspective_correct=not args.affine, cull=args.cull,
                           specular=args.specular)


def _add_gallery(sub):
    p = sub.add_parser("gallery", help="write every lecture figure as PNG plus an index.html")
    p.add_argument("dir", nargs="?", default="gallery")
    p.add_argument("--only", nargs="*", help="figure groups to write (default: all)")
    p.add_argument("--size", type=_size, default=None, help="panel size WIDTHxHEIGHT")


def _run_gallery(args) -> int:
    from .gallery import write_gallery
    path = write_gallery(args.dir, only=args.only, size=args.size)
    print(f"wrote {path}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="shadelab", description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--version", action="version", version=f"shadelab {__import__('shadelab').__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    _add_render(sub)
    _add_gallery(sub)
    for module in ("shadelab.color_cli", "shadelab.radiosity.cli", "shadelab.tutor.cli"):
        try:
            mod = __import__(module, fromlist=["add_parser"])
        except ImportError:
            continue
        mod.add_parser(sub)
    return parser


RUNNERS = {"render": _run_render, "gallery": _run_gallery}


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not args.command:
        parser.print_help()
        return 0
    run = RUNNERS.get(args.command)
    if run is None:
        module = {"color": "shadelab.color_cli", "radiosity": "shadelab.radiosity.cli",
                  "tutor": "shadelab.tutor.cli"}[args.command]
        run = __import__(module, fromlist=["run"]).run
    try:
        return int(run(args) or 0)
    except (ValueError, FileNotFoundError, OSError) as exc:
        print(f"shadelab {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
