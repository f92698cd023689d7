"""The gallery's figures, in one list, and ``shadelab gallery``'s writer.

A :class:`Figure` names one picture file, its title and caption, the
function that draws it and the pip extras it needs. The topic modules hold
the figures: :mod:`.lecture` (rows of rendered example scenes),
:mod:`.color`, :mod:`.raytrace` and :mod:`.radiosity`; :data:`FIGURES` lists
them all, in gallery order. The drawing functions only call shadelab (the
renderers, ``shadelab.color.plots``); no figure computes anything itself.
"""

from __future__ import annotations

import html
import sys
import time
from pathlib import Path

from . import color, lecture, radiosity, raytrace
from .figure import EXTRAS, Figure, Options

__all__ = ["FIGURES", "TOPICS", "Figure", "Options", "select", "write_figures", "write_gallery"]

TOPICS = {"lecture": lecture.FIGURES, "color": color.FIGURES, "raytrace": raytrace.FIGURES,
          "radiosity": radiosity.FIGURES}
FIGURES = [f for figures in TOPICS.values() for f in figures]

_names = [f.name for f in FIGURES]
if len(set(_names)) != len(_names) or set(_names) & set(TOPICS):
    raise RuntimeError(f"figure names must be unique and differ from the topics: {_names}")


def select(only=None) -> list[Figure]:
    """The figures named in ``only`` (figure names or topics), in gallery order;
    all of them when ``only`` is empty. Unknown names raise ``ValueError``."""
    if not only:
        return list(FIGURES)
    unknown = [n for n in only if n not in TOPICS and n not in _names]
    if unknown:
        raise ValueError(f"no figure or topic {', '.join(map(repr, unknown))}; choose from "
                         f"the topics {', '.join(TOPICS)} or the figures {', '.join(_names)}")
    wanted = {f.name for n in only for f in TOPICS.get(n, [])} | set(only)
    return [f for f in FIGURES if f.name in wanted]


def write_figures(outdir, figures, options: Options | None = None,
                  progress: bool = True) -> list[tuple[Figure, Path, str]]:
    """Draw ``figures`` into ``outdir``; returns ``[(figure, path, caption)]``.

    A figure whose extras are not installed is left out, with one line on
    stderr per missing extra naming the install command."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    options = options or Options()
    skipped: dict[str, list[str]] = {}
    todo = []
    for f in figures:
        missing = f.missing()
        for extra in missing:
            skipped.setdefault(extra, []).append(f.name)
        if not missing:
            todo.append(f)
    for extra, names in skipped.items():
        print(f"shadelab gallery: left out {', '.join(names)}: they need {EXTRAS[extra]} "
              f"(pip install 'shadelab[{extra}]')", file=sys.stderr)
    written = []
    for i, f in enumerate(todo, 1):
        t0 = time.perf_counter()
        path, caption = f.write(outdir, options)
        if progress:
            print(f"[{i}/{len(todo)}] {f.name} ({time.perf_counter() - t0:.1f} s)",
                  file=sys.stderr, flush=True)
        written.append((f, path, caption))
    return written


def write_gallery(outdir="gallery", only=None, size=None, progress: bool = True,
                  quick: bool = False) -> Path:
    """Write the figures (all, or those ``only`` names) plus ``index.html``
    into ``outdir``; returns the index path. ``size`` (width, height) is the
    panel size of the lecture and radiosity figures; ``quick`` draws with fewer
    samples, patches and frames."""
    figures = select(only)
    t0 = time.perf_counter()
    written = write_figures(outdir, figures, Options(size=size, quick=quick), progress)
    rows = "\n".join(
        f'<figure><h2>{html.escape(f.title)}</h2><img src="{html.escape(p.name)}" '
        f'alt="{html.escape(f.title)}"><figcaption>{html.escape(c)}</figcaption></figure>'
        for f, p, c in written)
    index = Path(outdir) / "index.html"
    index.write_text(
        "<!doctype html><meta charset=utf-8><title>shadelab gallery</title>"
        "<style>body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
        "figure{margin:0 0 2em}img{max-width:100%}figcaption{color:#333;max-width:70em}</style>"
        f"<h1>shadelab: the lecture's figures</h1>\n{rows}\n"
        f"<p>Rendered in {time.perf_counter() - t0:.1f} s.</p>\n")
    return index
