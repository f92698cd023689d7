"""Whitted ray tracing of shadelab scenes: shadows, reflection, refraction, area lights.

The same scenes, materials and illumination model as the rasterizer; the ray
tracer adds visibility (a shadow feeler to every light) and recursion (a
mirror ray and a transmitted ray at each hit), never a second lighting
formula: every hit is lit by ``shadelab.lighting.kernels.shade_point``.

>>> from shadelab.scene import Scene, Camera, PointLight, Material
>>> from shadelab.scene.shapes import Sphere
>>> s = Scene(Camera(eye=(0, 0, 4)), [PointLight((2, 2, 4))])
>>> _ = s.add(Sphere(), Material(diffuse=(1, 0, 0)))
>>> render(s, 32, 24).color.shape
(24, 32, 3)
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from ..budget import check
from ..image import Image
from ..lighting.packing import pack_atmosphere, pack_model
from ..progress import bar
from .compile import CompiledScene, global_ambient
from .kernels import (
    C_ASPECT,
    C_EYE,
    C_F,
    C_FAR,
    C_HALF_H,
    C_NEAR,
    C_ORTHO,
    C_S,
    C_TAN,
    C_U,
    CAM_WIDTH,
    O_AA,
    O_BG,
    O_EPS,
    O_JITTER,
    O_LIGHT_JITTER,
    O_MAX_DEPTH,
    O_SEED,
    O_SHADOWS,
    O_SPREAD,
    O_SPREAD_ORTHO,
    O_THRESHOLD,
    OPT_WIDTH,
    O_CUT_OUTS,
    TILE,
    render_tiles,
)

if TYPE_CHECKING:                 # for the annotations only
    from ..scene.scene import Scene


__all__ = ["DEFAULTS", "CompiledScene", "compile_scene", "render", "render_rect"]

DEFAULTS = {"max_depth": 5, "threshold": 1.0 / 255.0, "shadows": True, "samples": 1,
            "jitter": True, "seed": 0, "light_jitter": True, "epsilon": None}
"""Options of :func:`render` and their defaults.

max_depth : int >= 1
    Rays per path, the camera ray counting as 1 (POV-Ray's ``max_trace_level``):
    1 is the local model with shadows, 5 allows four bounces. A ray past it
    contributes black.
threshold : float >= 0
    A reflected or transmitted ray whose weight (the product of the
    reflectances and transmissions along its path) is below this in every
    channel is not traced (POV-Ray's ``adc_bailout``, also 1/255).
shadows : bool
    Cast shadow feelers; False lights every point by every light.
samples : int >= 1
    Supersampling: ``samples x samples`` stratified camera rays per pixel,
    averaged with equal weights (a box filter). 1 traces the pixel centre.
jitter : bool
    Jitter the supersamples within their cells (else cell centres).
seed : int
    Seeds the jitter and the area-light sampling; equal seeds give equal
    images, byte for byte.
light_jitter : bool
    Jitter area-light samples within their strata (else cell centres: a
    fixed grid of point lights).
epsilon : float or None
    Offset of secondary ray origins from the surface (world units); None is
    1e-5 of the scene's size (at least 1e-6).
"""


def compile_scene(scene: Scene) -> CompiledScene:
    """The scene's kernel arrays; reuse it to render one scene several times."""
    return CompiledScene(scene)


def _camera_array(camera, width, height):
    eye = np.asarray(camera.eye, dtype=np.float64)
    m = camera.view_matrix()
    s, u, back = m[0, :3], m[1, :3], m[2, :3]
    cam = np.zeros(CAM_WIDTH)
    cam[C_EYE:C_EYE + 3] = eye
    cam[C_S:C_S + 3], cam[C_U:C_U + 3], cam[C_F:C_F + 3] = s, u, -back
    cam[C_TAN] = math.tan(math.radians(camera.fov) / 2)
    cam[C_ASPECT] = camera.aspect or width / height
    cam[C_ORTHO] = 0.0 if camera.is_perspective else 1.0
    cam[C_HALF_H] = camera.ortho_height / 2
    cam[C_NEAR], cam[C_FAR] = camera.near, camera.far
    return cam


def _stride(n):
    """A step coprime to n that scatters consecutive tiles across the image."""
    for p in (7919, 6007, 4993, 3001, 1009, 97, 13, 7, 3, 1):
        if math.gcd(p, n) == 1:
            return p
    return 1


def _window_depth(camera, z, width, height):
    """Eye-plane distance -> window depth in [0, 1] (1 where nothing was hit)."""
    P = camera.projection_matrix(camera.aspect or width / height)
    with np.errstate(divide="ignore", invalid="ignore"):
        ze = -z.astype(np.float64)
        if camera.is_perspective:
            ndc = (P[2, 2] * ze + P[2, 3]) / (-ze)
        else:
            ndc = P[2, 2] * ze + P[2, 3]
        d = np.where(np.isfinite(z), 0.5 * (ndc + 1.0), 1.0)
    return np.clip(d, 0.0, 1.0).astype(np.float32)


def _options(options):
    """``options`` checked and merged with :data:`DEFAULTS`."""
    unknown = set(options) - set(DEFAULTS)
    if unknown:
        raise TypeError(f"raytrace.render: unknown options {sorted(unknown)}; "
                        f"known: {sorted(DEFAULTS)}")
    o = {**DEFAULTS, **options}
    if int(o["max_depth"]) < 1:
        raise ValueError(f"max_depth: expected >= 1, got {o['max_depth']}")
    if int(o["samples"]) < 1:
        raise ValueError(f"samples: expected >= 1, got {o['samples']}")
    check("samples", int(o["samples"]), "samples (per side of a pixel)")
    if not 0.0 <= float(o["threshold"]) < math.inf:      # NaN fails too
        raise ValueError(f"threshold: expected a finite number >= 0, got {o['threshold']!r}")
    if o["epsilon"] is not None and not 0.0 < float(o["epsilon"]) < math.inf:
        raise ValueError(f"epsilon: expected a finite number > 0 or None, got {o['epsilon']!r}")
    return o


def _packed(scene, cs, width, height, o):
    """The camera, light model, atmosphere and option arrays of one render."""
    cam = _camera_array(scene.camera, width, height)
    model = pack_model(scene.light_model, global_ambient(scene), eye=scene.camera.eye)
    atm = pack_atmosphere(scene.atmosphere)
    opt = np.zeros(OPT_WIDTH)
    opt[O_MAX_DEPTH] = int(o["max_depth"])
    opt[O_THRESHOLD] = float(o["threshold"])
    opt[O_SHADOWS] = float(bool(o["shadows"]))
    opt[O_AA] = int(o["samples"])
    opt[O_JITTER] = float(bool(o["jitter"]))
    opt[O_SEED] = int(o["seed"]) & 0x7FFFFFFF
    opt[O_LIGHT_JITTER] = float(bool(o["light_jitter"]))
    opt[O_CUT_OUTS] = float(getattr(cs, "cut_outs", False))
    eps = o["epsilon"]
    opt[O_EPS] = max(1e-5 * cs.extent, 1e-6) if eps is None else float(eps)
    opt[O_BG:O_BG + 3] = scene.background
    # the ray footprint for texture filtering: a pixel sample's angle (perspective) or
    # width (orthographic) across the image height
    aa = int(o["samples"])
    if scene.camera.is_perspective:
        opt[O_SPREAD] = 2.0 * cam[C_TAN] / (height * aa)
    else:
        opt[O_SPREAD] = 2.0 * cam[C_HALF_H] / (height * aa)
        opt[O_SPREAD_ORTHO] = 1.0
    return cam, model, atm, opt


def render(scene: Scene, width: int, height: int, compiled: CompiledScene | None = None,
           progress: bool | Callable[..., Any] | None = False, **options: Any) -> Image:
    """Ray-trace ``scene`` into an :class:`~shadelab.image.Image`
    (colour top row first, linear, after the overflow policy).

    ``options`` are those of :data:`DEFAULTS`. ``compiled`` reuses a
    :func:`compile_scene` result (else the scene is compiled here).
    ``Image.info`` holds ``rays`` (all ray queries: camera, reflected,
    transmitted), ``shadow_rays``, ``trace_s`` (the kernel), ``compile_s``
    (arrays and BVH), ``bvh_s`` and ``triangles``. ``progress``: False, True
    (a bar on stderr when it is a terminal: tiles done, rays per second, time
    left) or ``progress(tiles_done, tiles)`` called as tiles finish (16 x 16
    pixels each, from the threads that trace them).
    """
    return render_rect(scene, width, height, None, compiled, progress, **options)


def render_rect(scene: Scene, width: int, height: int,
                rect: tuple[int, int, int, int] | None = None,
                compiled: CompiledScene | None = None,
                progress: bool | Callable[..., Any] | None = False, **options: Any) -> Image:
    """The pixels ``x0 <= x < x1, y0 <= y < y1`` of :func:`render` ``(scene,
    width, height, **options)``, ``rect = (x0, y0, x1, y1)`` in pixels of the
    whole image (None: all of it), as an :class:`~shadelab.image.Image` of
    ``x1 - x0`` by ``y1 - y0`` pixels.

    Every pixel's camera ray and sampling seed depend only on its place in the
    whole image, so the rectangle's colour and depth are those pixels of the
    whole render, byte for byte, whatever the rectangles an image is cut into
    (``shadelab.distributed`` traces tiles of one image on several machines).
    ``compiled``, ``progress`` and ``Image.info`` as in :func:`render`.

    >>> from shadelab.scene import Scene, Camera, PointLight, Material
    >>> from shadelab.scene.shapes import Sphere
    >>> s = Scene(Camera(eye=(0, 0, 4)), [PointLight((2, 2, 4))])
    >>> _ = s.add(Sphere(), Material(diffuse=(1, 0, 0)))
    >>> whole, part = render(s, 32, 24), render_rect(s, 32, 24, (8, 4, 20, 24))
    >>> bool((part.color == whole.color[4:24, 8:20]).all())
    True
    """
    o = _options(options)
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        raise ValueError(f"width, height: expected >= 1, got {width} x {height}")
    check("pixels", width * height, f"pixels ({width} x {height})")
    x0, y0, x1, y1 = (0, 0, width, height) if rect is None else (int(v) for v in rect)
    if not (0 <= x0 < x1 <= width and 0 <= y0 < y1 <= height):
        raise ValueError(f"rect: expected 0 <= x0 < x1 <= {width}, 0 <= y0 < y1 <= {height}, "
                         f"got {tuple(rect)}")
    t0 = time.perf_counter()
    cs = compiled if compiled is not None else CompiledScene(scene)
    t1 = time.perf_counter()
    cam, model, atm, opt = _packed(scene, cs, width, height, o)
    rw, rh = x1 - x0, y1 - y0
    color = np.zeros((rh, rw, 3), np.float32)
    zbuf = np.full((rh, rw), np.inf, np.float32)
    ntiles = ((rw + TILE - 1) // TILE) * ((rh + TILE - 1) // TILE)
    counts = np.zeros((ntiles, 2), np.int64)
    bvh = cs.bvh
    t2 = time.perf_counter()
    with bar(progress, ntiles, "ray tracing", unit="tile") as b:
        def done(tiles):
            b.update(tiles)
            # rays of the finished tiles (others may be mid-write: an estimate)
            rays = counts.sum()
            b.note(f"{rays / max(time.perf_counter() - t2, 1e-9) / 1e6:.2f} Mrays/s")
        render_tiles(ntiles, width, height, x0, y0, x1, y1, cam, cs.prims, bvh.nodes,
                     bvh.node_ints, bvh.tris, cs.tri_corners, cs.tri_mat, cs.tri_trans,
                     cs.materials, cs.rt_materials, cs.lights, cs.area, model, atm, opt,
                     cs.tex_texels, cs.tex_levels, cs.tex_params, _stride(ntiles), color, zbuf,
                     counts, done=done if progress else None)
    t3 = time.perf_counter()
    depth = _window_depth(scene.camera, zbuf, width, height)
    info = {"method": "raytrace", "rays": int(counts[:, 0].sum()),
            "shadow_rays": int(counts[:, 1].sum()), "trace_s": t3 - t2, "compile_s": t1 - t0,
            "bvh_s": bvh.build_s, "triangles": cs.n_triangles, "options": o}
    if rect is not None:
        info["rect"] = (x0, y0, x1, y1)
    return Image(color, depth, np.isfinite(zbuf), info)
