"""The lecture's figures: rows of panels rendered from the example scenes.

The scene files are ``examples/`` in the repository, shipped inside the
package as ``shadelab/scenes``; each panel is one scene, optionally edited,
rendered with the options that the slide contrasts.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import load_scene, render
from ..scene import Camera, DirectionalLight, Material, Mesh, Scene
from ..scene.primitives import plane, uv_sphere
from ..texture import Texture
from .figure import Figure, Options, row

__all__ = ["FIGURES", "Panel", "scene_path"]

SIZE = (320, 240)       # default panel size, pixels


def scene_path(name: str) -> Path:
    """The path of a bundled example scene."""
    p = Path(__file__).resolve().parent.parent / "scenes" / name
    if not p.exists():
        raise FileNotFoundError(f"example scene {name!r} not found in {p.parent}")
    return p


@dataclass(frozen=True)
class Panel:
    """One panel: ``scene`` (a file name in ``shadelab/scenes``) rendered with
    ``options`` of :func:`shadelab.render`, after ``edit(scene)`` if given."""

    scene: str
    label: str
    options: dict = field(default_factory=dict)
    edit: Callable | None = None


def panels(*items: Panel) -> Callable[[Options], object]:
    """The ``draw`` of a figure that renders ``items`` side by side."""
    def draw(options: Options):
        w, h = options.size or SIZE
        images = []
        for p in items:
            scene = load_scene(scene_path(p.scene))
            if p.edit:
                p.edit(scene)
            images.append(render(scene, w, h, **p.options))
        return row(images, [p.label for p in items])
    return draw


def _coarse_floor(scene):
    """Keep the lights and camera; replace the objects by a floor of two triangles."""
    v = np.array([[-6, 0, 4], [6, 0, 4], [6, 0, -16], [-6, 0, -16.0]])
    scene.objects = []
    scene.add(Mesh(v, [[0, 1, 2], [0, 2, 3]], np.tile([0, 1.0, 0], (4, 1))),
              Material(ambient=(0.1, 0.1, 0.1), diffuse=(0.8, 0.8, 0.8), specular=(0.5, 0.5, 0.5),
                       shininess=20))


def _checker(n: int, c0=(235, 225, 200), c1=(40, 60, 120)):
    """(n, n, 3) uint8 checkerboard of two colours (texture data, not a computation)."""
    k = (np.indices((n, n)).sum(0) % 2).astype(bool)
    img = np.empty((n, n, 3), np.uint8)
    img[~k], img[k] = c0, c1
    return img


def _textured_floor():
    """A floor of two triangles, a checkerboard of 12 x 24 squares over it."""
    v = np.array([[-6, 0, 4], [6, 0, 4], [6, 0, -16], [-6, 0, -16.0]])
    uv = np.array([[0, 0], [1.5, 0], [1.5, 3], [0, 3.0]])
    s = Scene(camera=Camera(eye=(0, 2.5, 6), target=(0, 0, -4), fov=50),
              lights=[DirectionalLight(direction=(0.2, -1, -0.3))], background=(0.55, 0.7, 0.9))
    s.add(Mesh(v, [[0, 1, 2], [0, 2, 3]], np.tile([0, 1.0, 0], (4, 1)), uv=uv),
          Material(ambient=0.3, diffuse=0.8,
                   map_Kd=Texture.from_array(_checker(8), mipmaps=True, mag_filter="NEAREST",
                                             min_filter="LINEAR_MIPMAP_LINEAR")))
    return s


def _texture_perspective(options: Options):
    w, h = options.size or SIZE
    scene = _textured_floor()
    images = [render(scene, w, h, shading="gouraud"),
              render(scene, w, h, shading="gouraud", perspective_correct=False)]
    return row(images, ["perspective-correct", "affine"])


def _bump_sphere(bump: bool):
    # dimples: a height field of 16 x 8 bumps in (u, v)
    u, v = np.meshgrid(np.arange(128) / 128, np.arange(64) / 64)
    height = 0.5 + 0.5 * np.sin(2 * np.pi * 16 * u) * np.sin(2 * np.pi * 8 * v)
    s = Scene(camera=Camera(eye=(0, 0.8, 3.6)),
              lights=[DirectionalLight(direction=(-0.6, -0.5, -1.0))])
    m = Material(ambient=(0.15, 0.05, 0.05), diffuse=(0.75, 0.2, 0.15), specular=0.6,
                 shininess=40, map_bump=height if bump else None, bump_scale=0.03)
    s.add(uv_sphere(1.0, 16, 8, uv=True), m)
    return s


def _bump_shading(options: Options):
    w, h = options.size or SIZE
    images = [render(_bump_sphere(False), w, h, shading=k) for k in ("flat", "gouraud", "phong")]
    images.append(render(_bump_sphere(True), w, h, shading="phong"))
    return row(images, ["flat", "Gouraud", "Phong", "Phong + bump map"])


def _cut_out_scene():
    # a uv sphere with a fence of map_d bars (gaps cut out) and a map_Ks checker, over a floor
    j, i = np.indices((64, 64))
    fence = np.where((j // 4) % 3 == 0, 0.0, 1.0)                       # bars along t
    shiny = np.where(((i // 8 + j // 8) % 2)[..., None] == 0, 1.0, 0.1) * np.ones(3)
    s = Scene(camera=Camera(eye=(0.0, 1.2, 4.0), target=(0.0, 0.2, 0.0), fov=40),
              lights=[DirectionalLight(direction=(-0.4, -1.0, -0.6))])
    s.background = (0.15, 0.18, 0.25)
    m = Material(diffuse=(0.85, 0.45, 0.15), specular=0.9, shininess=12,
                 map_d=Texture.from_array(fence, mag_filter="NEAREST", min_filter="NEAREST"),
                 map_Ks=Texture.from_array(shiny, mag_filter="NEAREST", min_filter="NEAREST"))
    s.add(uv_sphere(1.0, 48, 24, uv=True), m)
    floor = np.identity(4)
    floor[1, 3] = -1.0
    s.add(plane(6.0), Material(diffuse=(0.5, 0.55, 0.5)), transform=floor)
    return s


def _surface_maps(options: Options):
    w, h = options.size or SIZE
    s = _cut_out_scene()
    images = [render(s, w, h, shading="phong"), render(s, w, h, shading="gouraud"),
              render(s, w, h, method="raytrace", shadows=True)]
    return row(images, ["Phong", "Gouraud", "ray traced, shadows"])


FIGURES = [
    Figure("specular_exponent", "Specular reflection: the exponent n",
           "The Phong highlight (R.V)^n on the same sphere at n = 0, 10 and 100: from a broad "
           "wash to a sharp, focused highlight.",
           panels(Panel("specular_n0.toml", "n = 0"), Panel("specular_n10.toml", "n = 10"),
                  Panel("specular_n100.toml", "n = 100"))),
    Figure("terms", "The illumination model, term by term",
           "Ambient only (I_a k_a O_d), then + diffuse (I_p k_d O_d N.L), then + specular "
           "(I_p k_s O_s (R.V)^n).",
           panels(Panel("ambient_only.toml", "ambient"),
                  Panel("ambient_diffuse.toml", "+ diffuse"),
                  Panel("ambient_diffuse_specular.toml", "+ specular"))),
    Figure("shading_models", "Flat, Gouraud and Phong shading",
           "A coarse sphere. Flat: one colour per facet. Gouraud: the model at the vertices, "
           "colours interpolated; it misses the highlight inside a polygon and smears it along "
           "edges. Phong: normals interpolated, the model at every pixel.",
           panels(Panel("shading_coarse_sphere.toml", "flat", {"shading": "flat"}),
                  Panel("shading_coarse_sphere.toml", "Gouraud", {"shading": "gouraud"}),
                  Panel("shading_coarse_sphere.toml", "Phong", {"shading": "phong"}))),
    Figure("mach_bands", "Mach bands under flat shading",
           "Flat shading at rising tessellation. More facets do not look smoother: the eye "
           "still sees light and dark lines at every facet boundary.",
           panels(*(Panel(f"mach_bands_{k}.toml", f"{k} segments", {"shading": "flat"})
                    for k in (8, 16, 32, 64)))),
    Figure("attenuation", "Light-source attenuation",
           "A point light over a floor: f_att = min(1 / (c1 + c2 d + c3 d^2), 1), then the "
           "inverse-square law 1 / d^2, which falls off too fast.",
           panels(Panel("attenuation.toml", "1/(c1 + c2 d + c3 d^2), capped"),
                  Panel("attenuation_inverse_square.toml", "1/d^2"))),
    Figure("spotlight", "A spotlight",
           "A point source limited to a cone, its intensity falling off as cos(phi)^e inside the "
           "cutoff.",
           panels(Panel("spotlight.toml", "Phong", {"shading": "phong"}),
                  Panel("spotlight.toml", "Gouraud: a ragged cone edge", {"shading": "gouraud"}))),
    Figure("atmosphere", "Depth cueing and fog",
           "Objects further from the viewer fade towards the cue colour: the lecture's depth cue "
           "I' = s I + (1 - s) I_dc, and OpenGL's fog.",
           panels(Panel("depth_cue.toml", "depth cue"), Panel("fog.toml", "fog"))),
    Figure("crease_normals", "Vertex normals at creases",
           "The cylinder in pieces: left, cap and side share rim vertices and their averaged "
           "normals round the edge off; right, separate rim vertices keep the crease sharp.",
           panels(Panel("crease_cylinder.toml", "Gouraud", {"shading": "gouraud"}),
                  Panel("crease_cylinder.toml", "Phong", {"shading": "phong"}))),
    Figure("perspective", "Interpolation and perspective",
           "A floor of just two triangles, Phong shaded under a point light: perspective-correct "
           "interpolation keeps the pool of light round; screen-space (affine) interpolation "
           "ignores the foreshortening and bends it along the diagonal.",
           panels(Panel("attenuation.toml", "perspective-correct", {"shading": "phong"},
                        _coarse_floor),
                  Panel("attenuation.toml", "affine",
                        {"shading": "phong", "perspective_correct": False}, _coarse_floor))),
    Figure("texture_perspective", "Texture coordinates and perspective",
           "A checkered floor of two triangles. Perspective-correct interpolation of (s, t) "
           "keeps the squares' rows straight as they recede; affine interpolation in screen "
           "space bends them along the triangles' shared diagonal.", _texture_perspective),
    Figure("bump_shading", "Flat, Gouraud, Phong and bump mapping",
           "The same coarse sphere flat, Gouraud and Phong shaded, then Phong with Blinn's bump "
           "map: the normal perturbed by the gradient of a height field of dimples, the "
           "geometry unchanged (see the silhouette).", _bump_shading),
    Figure("surface_maps", "A map_d cut-out and a map_Ks checker",
           "A sphere whose map_d cuts gaps between bars (opacity 0: the far side and the floor "
           "show through) and whose map_Ks lights the highlight only on the bright squares. "
           "Phong reads both maps per pixel; Gouraud reads map_Ks at the vertices but cuts "
           "map_d per pixel; the ray tracer's shadow feelers pass through the gaps.",
           _surface_maps),
]
