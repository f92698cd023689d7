"""``shadelab gallery``: every figure of the lecture, rendered, with a contact sheet.

Each figure is a row of panels rendered from the scene files in ``examples/``
(shipped inside the package as ``shadelab/scenes``), labelled with what the
slide says they show. Ray tracing, radiosity and colour add their own figures
when those modules are present.
"""

from __future__ import annotations

import html
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .raster.image import to_uint8

__all__ = ["FIGURES", "write_gallery", "scene_path"]


def scene_path(name: str) -> Path:
    """The path of a bundled example scene (``examples/`` in the repository is
    the package folder ``shadelab/scenes``)."""
    p = Path(__file__).resolve().parent / "scenes" / name
    if not p.exists():
        raise FileNotFoundError(f"example scene {name!r} not found in {p.parent}")
    return p


@dataclass
class Panel:
    scene: str
    label: str
    options: dict = field(default_factory=dict)
    edit: object = None          # optional callable(scene) -> None


@dataclass
class Figure:
    name: str
    title: str
    caption: str
    panels: list


def _set_crease(angle):
    def edit(scene):
        for o in scene.objects:
            o.crease_angle = angle
            if hasattr(o.mesh, "normals"):
                o.mesh = o.mesh.copy()
                o.mesh.normals = None
    return edit


def _coarse_floor(scene):
    """Keep the lights and camera; replace the objects by a floor of two triangles."""
    from .scene import Material, Mesh
    v = np.array([[-6, 0, 4], [6, 0, 4], [6, 0, -16], [-6, 0, -16.0]])
    scene.objects = []
    scene.add(Mesh(v, [[0, 1, 2], [0, 2, 3]], np.tile([0, 1.0, 0], (4, 1))),
              Material(ambient=(0.1, 0.1, 0.1), diffuse=(0.8, 0.8, 0.8), specular=(0.5, 0.5, 0.5),
                       shininess=20))


FIGURES = [
    Figure("specular_exponent", "Specular reflection: the exponent n",
           "The Phong highlight (R.V)^n on the same sphere at n = 0, 10 and 100: from a broad "
           "wash to a sharp, focused highlight.",
           [Panel("specular_n0.toml", "n = 0"), Panel("specular_n10.toml", "n = 10"),
            Panel("specular_n100.toml", "n = 100")]),
    Figure("terms", "The illumination model, term by term",
           "Ambient only (I_a k_a O_d), then + diffuse (I_p k_d O_d N.L), then + specular "
           "(I_p k_s O_s (R.V)^n).",
           [Panel("ambient_only.toml", "ambient"), Panel("ambient_diffuse.toml", "+ diffuse"),
            Panel("ambient_diffuse_specular.toml", "+ specular")]),
    Figure("shading_models", "Flat, Gouraud and Phong shading",
           "A coarse sphere. Flat: one colour per facet. Gouraud: the model at the vertices, "
           "colours interpolated; it misses the highlight inside a polygon and smears it along "
           "edges. Phong: normals interpolated, the model at every pixel.",
           [Panel("shading_coarse_sphere.toml", "flat", {"shading": "flat"}),
            Panel("shading_coarse_sphere.toml", "Gouraud", {"shading": "gouraud"}),
            Panel("shading_coarse_sphere.toml", "Phong", {"shading": "phong"})]),
    Figure("mach_bands", "Mach bands under flat shading",
           "Flat shading at rising tessellation. More facets do not look smoother: the eye "
           "still sees light and dark lines at every facet boundary.",
           [Panel(f"mach_bands_{k}.toml", f"{k} segments", {"shading": "flat"}) for k in (8, 16, 32, 64)]),
    Figure("attenuation", "Light-source attenuation",
           "A point light over a floor: f_att = min(1 / (c1 + c2 d + c3 d^2), 1), then the "
           "inverse-square law 1 / d^2, which falls off too fast.",
           [Panel("attenuation.toml", "1/(c1 + c2 d + c3 d^2), capped"),
            Panel("attenuation_inverse_square.toml", "1/d^2")]),
    Figure("spotlight", "A spotlight",
           "A point source limited to a cone, its intensity falling off as cos(phi)^e inside the "
           "cutoff.",
           [Panel("spotlight.toml", "Phong", {"shading": "phong"}),
            Panel("spotlight.toml", "Gouraud: a ragged cone edge", {"shading": "gouraud"})]),
    Figure("atmosphere", "Depth cueing and fog",
           "Objects further from the viewer fade towards the cue colour: the lecture's depth cue "
           "I' = s I + (1 - s) I_dc, and OpenGL's fog.",
           [Panel("depth_cue.toml", "depth cue"), Panel("fog.toml", "fog")]),
    Figure("crease_normals", "Vertex normals at creases",
           "The cylinder in pieces: left, cap and side share rim vertices and their averaged "
           "normals round the edge off; right, separate rim vertices keep the crease sharp.",
           [Panel("crease_cylinder.toml", "Gouraud", {"shading": "gouraud"}),
            Panel("crease_cylinder.toml", "Phong", {"shading": "phong"})]),
    Figure("perspective", "Interpolation and perspective",
           "A floor of just two triangles, Phong shaded under a point light: perspective-correct "
           "interpolation keeps the pool of light round; screen-space (affine) interpolation "
           "ignores the foreshortening and bends it along the diagonal.",
           [Panel("attenuation.toml", "perspective-correct", {"shading": "phong"}, _coarse_floor),
            Panel("attenuation.toml", "affine", {"shading": "phong", "perspective_correct": False},
                  _coarse_floor)]),
]


def _label(img, text, width):
    from PIL import Image as PILImage, ImageDraw, ImageFont
    try:
        font = ImageFont.truetype("DejaVuSans.ttf", 14)
    except OSError:
        font = ImageFont.load_default()
    band = PILImage.new("RGB", (width, 24), (255, 255, 255))
    ImageDraw.Draw(band).text((6, 4), text, fill=(20, 20, 20), font=font)
    out = PILImage.new("RGB", (img.width, img.height + 24), (255, 255, 255))
    out.paste(img, (0, 0))
    out.paste(band, (0, img.height))
    return out


def render_figure(fig: Figure, size=(320, 240)):
    """Render a figure's panels side by side with labels; returns a PIL image."""
    from PIL import Image as PILImage
    from . import load_scene, render
    tiles = []
    for p in fig.panels:
        scene = load_scene(scene_path(p.scene))
        if p.edit:
            p.edit(scene)
        img = render(scene, size[0], size[1], **p.options)
        tiles.append(_label(PILImage.fromarray(to_uint8(img.color)), p.label, size[0]))
    gap = 6
    W = sum(t.width for t in tiles) + gap * (len(tiles) - 1)
    sheet = PILImage.new("RGB", (W, tiles[0].height), (255, 255, 255))
    x = 0
    for t in tiles:
        sheet.paste(t, (x, 0))
        x += t.width + gap
    return sheet


_COLOR_CAPTIONS = {
    "chromaticity_diagram": "The CIE 1931 chromaticity diagram: gamuts as convex hulls of their "
                            "primaries, and dominant wavelength, purity and complement by the "
                            "lecture's construction from white C.",
    "matching_functions": "Colour matching functions: r, g, b with the negative lobe; x, y, z; "
                          "the cone absorptions.",
    "color_cubes": "The RGB and CMY cubes.",
    "hexcones": "The HSV hexcone and the HLS double hexcone.",
    "cross_sections": "Hexagonal, triangular and circular cross sections of the colour solids.",
    "displays": "Colour displays: m bits per channel, and a palette of 2^k entries.",
    "metamers": "Metamers: two spectra that match under one light and differ under another.",
    "mach_bands": "Centre/surround lateral inhibition predicting Mach bands on a step ramp.",
    "afterimage": "The afterimage experiment: the complement the eye sees after staring.",
}


def _color_figures(outdir: Path):
    try:
        from .color.plots import write_pictures
        import matplotlib  # noqa: F401
    except ImportError:
        return []
    return [(p.name, _COLOR_CAPTIONS.get(p.stem, p.stem)) for p in write_pictures(outdir)]


def _extra_figures(outdir: Path, only, progress=True):
    """Figures other modules contribute: [(group, filename, caption)]."""
    out = []
    if not only or "color" in only:
        if progress:
            print("[color] pictures...", file=sys.stderr, flush=True)
        out += [("color", name, caption) for name, caption in _color_figures(outdir)]
    for group, module in (("raytrace", "shadelab.raytrace"), ("radiosity", "shadelab.radiosity")):
        if only and group not in only:
            continue
        try:
            mod = __import__(module, fromlist=["gallery_figures"])
        except ImportError:
            continue
        fn = getattr(mod, "gallery_figures", None)
        if fn is None:
            continue
        if progress:
            print(f"[{group}] rendering...", file=sys.stderr, flush=True)
        t0 = time.perf_counter()
        items = fn(outdir)
        if progress:
            print(f"[{group}] {len(items)} figures in {time.perf_counter() - t0:.1f} s",
                  file=sys.stderr, flush=True)
        for item in items:
            name, caption = item[0], item[1]
            out.append((group, name, caption))
    return out


def write_gallery(outdir="gallery", only=None, size=None, progress=True) -> Path:
    """Write every figure as PNG plus ``index.html``; returns the index path."""
    outdir = Path(outdir)
    outdir.mkdir(parents=True, exist_ok=True)
    size = size or (320, 240)
    entries = []
    figs = [f for f in FIGURES if not only or f.name in only]
    t0 = time.perf_counter()
    for i, fig in enumerate(figs, 1):
        if progress:
            print(f"[{i}/{len(figs)}] {fig.name}", file=sys.stderr, flush=True)
        png = f"{fig.name}.png"
        render_figure(fig, size).save(outdir / png)
        entries.append((fig.title, png, fig.caption))
    for group, name, caption in _extra_figures(outdir, only, progress):
        entries.append((group.capitalize(), name, caption))
    rows = "\n".join(
        f'<figure><h2>{html.escape(t)}</h2><img src="{html.escape(p)}" alt="{html.escape(t)}">'
        f"<figcaption>{html.escape(c)}</figcaption></figure>" for t, p, c in entries)
    (outdir / "index.html").write_text(
        "<!doctype html><meta charset=utf-8><title>shadelab gallery</title>"
        "<style>body{font-family:sans-serif;max-width:1400px;margin:auto;padding:1em}"
        "figure{margin:0 0 2em}img{max-width:100%}figcaption{color:#333;max-width:70em}</style>"
        f"<h1>shadelab: the lecture's figures</h1>\n{rows}\n"
        f"<p>Rendered in {time.perf_counter() - t0:.1f} s.</p>\n")
    return outdir / "index.html"
