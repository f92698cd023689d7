"""The radiosity figures of ``shadelab gallery``.

* the Cornell box by radiosity, flat and Gouraud (the lecture: "render using
  a flat shading model"; "it is possible to use Gouraud");
* the rounds: after round 1 (the first bounce: direct light only), round 2
  (the light reflected once more: the white walls turn red and green) and
  converged;
* local versus global: the same box by the local illumination model
  (rasterizer, Phong shading, a point light at the lamp), by the ray tracer
  (shadows from the lamp as an area light) and by radiosity;
* a walkthrough of the solved box as an animated GIF, every frame drawn from
  the one solution.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

__all__ = ["cornell_solution", "gallery_figures"]


def cornell_solution(patches: int = 2400, samples: int = 2):
    """The Cornell box solved by Jacobi rounds on point form factors with
    ``samples`` x ``samples`` visibility rays per patch pair, rounds kept."""
    from ..scene.cornell import cornell_box
    from .solution import solve
    return solve(cornell_box(), patches=patches, solver="jacobi", keep_rounds=True, tol=1e-7,
                 ff_options={"samples": samples})


def _label(img, text):
    from PIL import Image, ImageDraw
    pad = 22
    out = Image.new("RGB", (img.width, img.height + pad), (255, 255, 255))
    out.paste(img, (0, pad))
    ImageDraw.Draw(out).text((6, 5), text, fill=(0, 0, 0))
    return out


def _strip(images, labels, gap=6):
    from PIL import Image
    tiles = [_label(im, lb) for im, lb in zip(images, labels)]
    w = sum(t.width for t in tiles) + gap * (len(tiles) - 1)
    h = max(t.height for t in tiles)
    sheet = Image.new("RGB", (w, h), (255, 255, 255))
    x = 0
    for t in tiles:
        sheet.paste(t, (x, 0))
        x += t.width + gap
    return sheet


def _lamp_lights(scene):
    """Lights standing in for the lamp in the local models: a point light at its
    centre for the rasterizer, a rectangular area light for the ray tracer."""
    from ..scene.cornell import cornell_box_data
    from ..scene.lights import PointLight
    d = cornell_box_data()
    q = np.asarray(d["surfaces"]["light"]["quad"], dtype=np.float64)
    e = np.asarray(d["materials_rgb_approx"]["light_emission"], dtype=np.float64)
    centre = q.mean(axis=0) - np.array([0.0, 1.0, 0.0])
    colour = tuple(e / e.max())
    point = PointLight(position=tuple(centre), color=colour, intensity=1.0)
    try:
        from ..scene.shapes import RectLight
        area = RectLight(position=tuple(centre), color=colour, intensity=1.0,
                         edge_u=tuple(q[1] - q[0]), edge_v=tuple(q[3] - q[0]), samples=16,
                         visible=False)
    except (ImportError, TypeError, ValueError):
        area = point
    return point, area


def gallery_figures(outdir, size: int = 384, quick: bool = False):
    """Write the radiosity figures into ``outdir``; returns ``[(filename, caption)]``.
    ``quick`` uses fewer patches and frames (for tests)."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    n = 400 if quick else 2400
    t0 = time.perf_counter()
    sol = cornell_solution(patches=n, samples=1 if quick else 2)
    solve_s = time.perf_counter() - t0
    figs = []
    s = size
    flat = sol.render(width=s, height=s, shading="flat").to_pil()
    gour = sol.render(width=s, height=s, shading="gouraud").to_pil()
    flat.save(outdir / "radiosity_cornell_flat.png")
    gour.save(outdir / "radiosity_cornell_gouraud.png")
    figs.append(("radiosity_cornell_flat.png",
                 (f"The Cornell box by radiosity, flat shaded: {len(sol)} patches, each one "
                 f"constant colour (point-to-polygon form factors with ray-cast visibility, "
                 f"Jacobi rounds to convergence; solved in {solve_s:.1f} s).")))
    figs.append(("radiosity_cornell_gouraud.png",
                 ("The same solution with Gouraud shading: every vertex takes the area-weighted "
                 "average of the patches around it and the rasterizer interpolates. The white "
                 "walls and blocks pick up red and green from the side walls (colour bleeding).")))
    rounds = sol.rounds
    panels = [sol.render(width=s, height=s, values=rounds[1]).to_pil(),
              sol.render(width=s, height=s, values=rounds[2]).to_pil(),
              gour]
    _strip(panels, ["after round 1", "after round 2", f"converged ({len(rounds) - 1} rounds)"]
           ).save(outdir / "radiosity_rounds.png")
    figs.append(("radiosity_rounds.png",
                 ("The lecture's rounds (Jacobi iteration, one exposure for all three): round 1 "
                 "is the first bounce, light from the lamp reflected once, with hard black where "
                 "the lamp is hidden; round 2 adds light reflected twice, so the white walls turn "
                 "red and green near the coloured ones (RG + RB, GR + GB, ...); repeated, the "
                 "rounds converge to the energy balance.")))
    # local versus global
    from ..raster.pipeline import render
    from ..scene.cornell import cornell_box
    local_scene = cornell_box()
    point, area = _lamp_lights(local_scene)
    local_scene.lights.append(point)
    imgs = [render(local_scene, s, s, shading="phong").to_pil()]
    labels = ["local model (Phong shading)"]
    try:
        from .. import raytrace
        rt_scene = cornell_box()
        rt_scene.lights.append(area)
        imgs.append(raytrace.render(rt_scene, s, s, samples=1 if quick else 2).to_pil())
        labels.append("ray traced (area-light shadows)")
    except Exception as exc:             # noqa: BLE001 - the ray tracer is optional here
        print(f"radiosity gallery: ray-traced panel left out ({exc})", file=sys.stderr)
    imgs.append(gour)
    labels.append("radiosity")
    _strip(imgs, labels).save(outdir / "radiosity_local_vs_global.png")
    figs.append(("radiosity_local_vs_global.png",
                 ("Local versus global models on one scene. The local model lights each point "
                 "from the lamp (here a point light) and fills the rest with a flat ambient "
                 "term; the ray tracer adds shadows; radiosity adds the diffuse-diffuse "
                 "interreflection: lit ceiling, soft light in the shadows, colour bleeding.")))
    # walkthrough
    from .walk import write_walk
    frames = 12 if quick else 40
    ws = 160 if quick else 256
    t1 = time.perf_counter()
    write_walk(sol, outdir / "radiosity_walkthrough.gif", frames=frames, width=ws, height=ws)
    walk_s = time.perf_counter() - t1
    figs.append(("radiosity_walkthrough.gif",
                 (f"A walkthrough of the solved box: radiosity is view-independent, so all "
                 f"{frames} frames are drawn from the one solution by the rasterizer "
                 f"({walk_s:.1f} s in all), none solved again.")))
    return figs
