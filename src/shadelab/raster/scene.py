"""A scene through the raster pipeline: ``shadelab.render(scene, method="raster")``.

The scene's objects become one :class:`~shadelab.raster.pipeline.Geometry` in eye
space (normals by the view's rotation; the model transforms were applied by
``SceneObject.world_mesh``), its lights, materials, light model and atmosphere
one :class:`~shadelab.raster.pipeline.DrawState`, and
:func:`~shadelab.raster.pipeline.draw` does the rest, as it does for every
``shadelab.gl`` draw.

Texture maps: the meshes' ``uv`` become ``Geometry.T``; objects are drawn in
groups of one colour-material mode and one set of maps. ``map_Kd`` is the draw's
texture under OpenGL's MODULATE with the separate specular colour
(``GL_SEPARATE_SPECULAR_COLOR``): the texel multiplies the lit emission + ambient
+ diffuse colour and the highlight is added after it, white on a dark texel as
in other viewers (MTL's ``Kd`` map scales the diffuse and ambient reflectance,
not ``Ks``). ``map_bump`` (or else ``map_normal``) bumps the normals under Phong
shading.

Shadows (``shadows=True``): the lights' depth maps (``raster/shadow.py``) are drawn
first, then every point the draw lights is lit with each light's visibility: per
pixel under Phong shading; per vertex (Gouraud) or per face centroid (flat), which
is where those shadings evaluate the lights, so that their shadows have the
resolution of the mesh (use Phong shading for per-pixel shadows).

Anti-aliasing (``samples=N``, N = n * n): the picture is drawn at n times the
width and height, in horizontal bands of at most ``AA_BAND_SAMPLES`` samples each
(each band a window of the same projection), and each pixel is the mean of its
n x n samples' linear colours: the sample at (x + (i + 0.5) / n, y + (j + 0.5) / n),
the cell centres of the ray tracer's supersampling with ``jitter=False``.
"""

from __future__ import annotations

import math
import time
from typing import Literal

import numpy as np

from ..image import Image
from ..lighting.packing import (
    CM_MODES,
    CM_NONE,
    SEPARATE_SPECULAR,
    pack_atmosphere,
    pack_lights,
    pack_materials,
    pack_model,
)
from ..scene.scene import Scene
from ..texture.image import pack
from ..texture.surface import SURFACE_MAPS
from . import ops
from . import shadow as _shadow
from .gather import SceneGeometry, check_frame, gather
from .kernels import CULL_BACK, CULL_FRONT, CULL_NONE
from .pipeline import (
    FLAT,
    GOURAUD,
    PHONG,
    DrawState,
    Framebuffer,
    Geometry,
    _opacity_texture,
    draw,
)
from .transform import affine_points, to_clip

__all__ = ["render", "gather", "SceneGeometry", "SHADINGS", "CULLS", "FLAT_MODES",
           "AA_BAND_SAMPLES"]

SHADINGS = {"flat": FLAT, "gouraud": GOURAUD, "phong": PHONG}
CULLS = {"none": CULL_NONE, "back": CULL_BACK, "front": CULL_FRONT}
FLAT_MODES = ("centroid", "provoking")
AA_BAND_SAMPLES = 1 << 22
"""The most samples (pixels of the supersampled picture) drawn at once: bands of rows."""
MAX_SIDE_SAMPLES = 8
"""The finest supersampling grid: 8 x 8 samples a pixel."""


def _map_key(m):
    return (id(m.map_Kd), id(m.map_bump), id(m.map_normal), m.bump_scale) + tuple(
        id(getattr(m, k)) for k in SURFACE_MAPS)


def _groups(scene, geo):
    """(cm_mode, face mask or None, material whose maps the group draws) per colour-
    material mode and set of maps in use, in object order of first appearance; one
    group with mode CM_NONE when no mesh has colours."""
    if not scene.objects:
        return [(CM_NONE, None, None)]
    coloured = geo.colors is not None
    modes = [CM_MODES[o.material.color_material] if coloured else CM_NONE
             for o in scene.objects]
    keys = [(mode,) + _map_key(o.material) for mode, o in zip(modes, scene.objects)]
    first = {}
    for i, key in enumerate(keys):
        first.setdefault(key, i)
    if len(first) == 1:
        return [(modes[0], None, scene.objects[0].material)]
    code = np.array([list(first).index(key) for key in keys], np.int64)
    face_group = code[geo.fmat]
    return [(modes[i], face_group == g, scene.objects[i].material)
            for g, i in enumerate(first.values())]


def _maps(material, packed):
    """(texture, bump, surface) of a DrawState for ``material``'s maps (packed once per
    render)."""
    if material is None:
        return None, None, None
    texture = None
    if material.map_Kd is not None:
        key = id(material.map_Kd)
        if key not in packed:
            packed[key] = pack(material.map_Kd, "MODULATE")
        texture = packed[key]
    bump = None
    if material.map_bump is not None:
        bump = ("height", material.map_bump, material.bump_scale)
    elif material.map_normal is not None:
        bump = ("normal", material.map_normal, 1.0)
    surface = {k: getattr(material, k) for k in SURFACE_MAPS if getattr(material, k) is not None}
    return texture, bump, surface or None


def _cut_out(material):
    """Whether the material's opacity varies over its surface (``map_d``): its fully
    opaque texels drawn with the opaque objects, the rest blended with the transparent."""
    return material is not None and material.map_d is not None


def render(scene: Scene, width: int = 640, height: int = 480,
           shading: Literal["flat", "gouraud", "phong"] = "phong", *,
           flat_mode: Literal["centroid", "provoking"] = "centroid",
           perspective_correct: bool = True,
           cull: Literal["none", "back", "front"] = "none", shadows: bool | None = None,
           shadow_pcf: int = 1,
           shadow_size: int = _shadow.MAP_SIZE, samples: int | None = None) -> Image:
    """Rasterize a scene to an :class:`~shadelab.image.Image`.

    Parameters
    ----------
    scene : Scene
    width, height : pixels (at most ``shadelab.raster.pipeline.MAX_PIXELS`` in all).
    shading : "flat", "gouraud" or "phong".
    flat_mode : "centroid" (the lecture: one evaluation at the face centroid with
        the face normal) or "provoking" (OpenGL: the last vertex's lit colour).
    perspective_correct : interpolate with perspective correction (default) or
        affinely in screen space (colours and texture coordinates: the lecture's
        distortion of a textured floor).
    cull : "none", "back" or "front" faces removed before rasterization.
    shadows : shadow maps for every light (see the module and
        ``shadelab.raster.shadow``); None: the scene's ``render_options``
        (a scene file's ``[render]`` table), else off.
    shadow_pcf : odd width N of the percentage-closer filter (N x N texels; 1:
        hard shadows).
    shadow_size : texels per side of a directional or spot light's map (a cube
        map's faces get half as many).
    samples : samples per pixel, a square n * n (1, 4, 9, 16, ...): anti-aliasing
        by supersampling on an n x n grid, the linear colours averaged. None: the
        scene's ``render_options``, else 1. (The ray tracer's ``samples`` counts
        per side: its ``samples=2`` is this ``samples=4``.)

    Objects whose material has ``alpha`` < 1 or a ``map_d`` are transparent: drawn
    after the opaque ones, their triangles sorted back to front (by eye depth of the
    centroid, all transparent objects in one order, whatever their maps) and
    blended SRC_ALPHA, ONE_MINUS_SRC_ALPHA through the pipeline's ordered path,
    depth-tested against the opaque ones without writing depth. A
    ``map_d`` object is drawn twice: with the opaque objects, only its fragments of
    opacity 1 (alpha test GEQUAL 1, writing depth), then with the transparent ones
    those of opacity between 0 and 1 (alpha test GREATER 0; the opaque ones fail the
    depth test LESS there): fragments of opacity 0 are cut out, in neither pass.
    """
    width, height = check_frame(width, height, shading, flat_mode, cull)
    opts = getattr(scene, "render_options", None) or {}
    if shadows is None:
        shadows = bool(opts.get("shadows", False))
    if samples is None:
        samples = int(opts.get("samples", 1))
    if shadow_pcf == 1 and "shadow_pcf" in opts:
        shadow_pcf = int(opts["shadow_pcf"])
    if isinstance(samples, bool) or int(samples) != samples or samples < 1 \
            or math.isqrt(int(samples)) ** 2 != int(samples):
        raise ValueError(f"samples: expected a square number of samples per pixel (1, 4, 9, "
                         f"16, ...), got {samples!r}")
    n = math.isqrt(int(samples))
    if n > MAX_SIDE_SAMPLES:
        raise ValueError(f"samples: at most {MAX_SIDE_SAMPLES ** 2} per pixel, got {samples}")
    if not isinstance(shadows, (bool, np.bool_)):
        raise TypeError(f"shadows: expected True or False, got {shadows!r}")
    t0 = time.perf_counter()
    maps = None
    if shadows:
        sg = gather(scene)
        cut = [(sg.fmat == i, _opacity_texture(o.material.map_d))
               for i, o in enumerate(scene.objects) if o.material.map_d is not None]
        uv = sg.uv if sg.uv is not None else np.zeros((len(sg.vertices), 2))
        maps = _shadow.build(scene, sg.vertices, sg.faces, scene.camera.view_matrix(),
                             cut_outs=(uv, cut) if cut else None,
                             size=shadow_size, cube_size=max(int(shadow_size) // 2, 16),
                             pcf=shadow_pcf)
    t1 = time.perf_counter()
    if n == 1:
        image = _draw(scene, width, height, width, height, 0, height, shading, flat_mode,
                      perspective_correct, cull, maps)
    else:
        image = _supersampled(scene, width, height, n, shading, flat_mode, perspective_correct,
                              cull, maps)
    image.info["samples"] = n * n
    image.info["shadows"] = bool(shadows)
    if maps is not None:
        image.info["shadow_s"] = t1 - t0
    return image


def _supersampled(scene, width, height, n, shading, flat_mode, perspective_correct, cull,
                  maps):
    """The picture drawn at n x n samples a pixel in bands of rows, each pixel the mean
    of its samples (linear colour), its depth the nearest sample's, covered where any
    sample is."""
    Ws, Hs = width * n, height * n
    rows = max(n, (AA_BAND_SAMPLES // Ws) // n * n)      # whole output rows per band
    color = np.empty((height, width, 3), np.float32)
    depth = np.empty((height, width), np.float32)
    covered = np.empty((height, width), bool)
    info = {}
    for r0 in range(0, Hs, rows):
        r1 = min(r0 + rows, Hs)
        band = _draw(scene, width, height, Ws, Hs, r0, r1, shading, flat_mode,
                     perspective_correct, cull, maps)
        o0, o1 = r0 // n, r1 // n
        h = o1 - o0
        c = band.color.reshape(h, n, width, n, 3).astype(np.float64)
        color[o0:o1] = c.mean(axis=(1, 3))
        depth[o0:o1] = band.depth.reshape(h, n, width, n).min(axis=(1, 3))
        covered[o0:o1] = band.coverage.reshape(h, n, width, n).any(axis=(1, 3))
        for k in ("triangles", "drawn", "setup_s", "draw_s"):
            info[k] = info.get(k, 0) + band.info[k] if k != "triangles" else band.info[k]
        info["shading"] = band.info["shading"]
    return Image(color, depth, covered, info=info)


def _draw(scene, width, height, Ws, Hs, r0, r1, shading, flat_mode, perspective_correct, cull,
          maps):
    """Rows ``r0 <= r < r1`` (top row 0) of the scene drawn ``Ws`` x ``Hs`` pixels with the
    projection of a ``width`` x ``height`` picture (``Ws = width``, ``Hs = height``, rows
    0..height: the whole picture)."""
    t0 = time.perf_counter()
    lm = scene.light_model
    view = scene.camera.view_matrix()
    proj = scene.camera.projection_matrix(width / height)
    if (r0, r1) != (0, Hs):
        # a band of rows: the window of the projection that maps them onto [-1, 1]
        c, h = 1.0 - (r0 + r1) / Hs, (r1 - r0) / Hs
        A = np.identity(4)
        A[1, 1], A[1, 3] = 1.0 / h, -c / h
        proj = A @ proj
    width, height = Ws, r1 - r0
    sg = gather(scene)
    P_eye = affine_points(view, sg.vertices)
    rot = view.copy()
    rot[:3, 3] = 0.0
    N_eye = affine_points(rot, sg.normals)           # the view matrix is a rotation
    n = len(P_eye)
    if sg.colors is None:
        C = np.ones((1, 4), np.float32)
    else:
        C = np.ones((n, 4), np.float32)
        C[:, :3] = sg.colors[:, :3]
    mats_f = pack_materials([o.material for o in scene.objects])
    st = DrawState(
        lighting=True, lights=pack_lights(scene.lights, view), mats_f=mats_f,
        mats_b=pack_materials([o.back_material or o.material for o in scene.objects]),
        model=pack_model(lm, scene.global_ambient(), eye=(0, 0, 0), view_dir=(0, 0, 1)),
        atm=pack_atmosphere(scene.atmosphere), two_side=bool(lm.two_sided),
        shade=SHADINGS[shading], flat_point=flat_mode, perspective=bool(perspective_correct),
        cull=CULLS[cull], background=scene.background, shadow=maps)
    P32 = np.ascontiguousarray(P_eye, np.float32)
    N32 = np.ascontiguousarray(N_eye, np.float32)
    clip = to_clip(proj, P_eye)
    T = None
    if sg.uv is not None:
        T = np.zeros((n, 4), np.float32)
        T[:, :2] = sg.uv
        T[:, 3] = 1.0
    see_through = np.array([o.material.alpha < 1.0 or _cut_out(o.material)
                            for o in scene.objects], bool)
    clear_face = see_through[sg.fmat] if see_through.any() else None
    fb = Framebuffer(width, height, alpha=False, clear=False,   # the first draw fills
                     stencil=clear_face is not None)
    t1 = time.perf_counter()
    drawn = 0
    model, packed = st.model, {}

    def use(cm_mode, material):
        st.cm_front = st.cm_back = cm_mode
        st.texture, st.bump, st.surface = _maps(material, packed)
        st.model = model
        if st.texture is not None:           # MODULATE, the highlight added after it
            st.model = model.copy()
            st.model[SEPARATE_SPECULAR] = 1.0

    # one draw per colour-material mode (a draw has one mode a side) and set of maps,
    # into shared buffers: later draws own the pixels where they are nearer, as in GL
    groups = _groups(scene, sg)
    for cm_mode, mask, material in groups:
        if clear_face is not None:           # opaque objects first
            mask = ~clear_face if mask is None else mask & ~clear_face
        faces = sg.faces if mask is None else sg.faces[mask]
        use(cm_mode, material)
        drawn += draw(fb, Geometry(P32, N32, clip, C, sg.vmat, faces, faces[:, 2].copy(), T=T),
                      st)
        st.background = None                 # the first draw filled the uncovered pixels
    if clear_face is not None:
        # the opaque fragments of map_d cut-outs, with the opaque objects: alpha 1 only
        st.ops = ops.pack(alpha_test=True, alpha_func=ops.GEQUAL, alpha_ref=1.0,
                          stencil_test=True, stencil_ref=1, stencil_zpass=ops.REPLACE)
        for cm_mode, mask, material in groups:
            if not _cut_out(material) or material.alpha < 1.0:
                continue
            faces = sg.faces[clear_face if mask is None else clear_face & mask]
            use(cm_mode, material)
            drawn += draw(fb, Geometry(P32, N32, clip, C, sg.vmat, faces, faces[:, 2].copy(),
                                       T=T), st)
        # then the transparent ones, back to front, blended over what is there; the
        # stencil marks the pixels they cover (the image's mask)
        st.ops = ops.pack(blend=True, src_rgb=ops.SRC_ALPHA, dst_rgb=ops.ONE_MINUS_SRC_ALPHA,
                          src_alpha=ops.SRC_ALPHA, dst_alpha=ops.ONE_MINUS_SRC_ALPHA,
                          stencil_test=True, stencil_ref=1, stencil_zpass=ops.REPLACE,
                          alpha_test=True, alpha_func=ops.GREATER, alpha_ref=0.0)
        st.depth_write = False
        z = P_eye[:, 2][sg.faces].sum(axis=1)
        idx = np.flatnonzero(clear_face)
        idx = idx[np.argsort(z[idx], kind="stable")]         # farthest (most negative z) first
        # one back-to-front order across all groups: a draw per run of one group's faces
        group = np.zeros(len(sg.faces), np.int64)
        for g, (_, mask, _) in enumerate(groups):
            if mask is not None:
                group[mask] = g
        g_idx = group[idx]
        cuts = np.flatnonzero(np.diff(g_idx)) + 1
        for a, b in zip(np.r_[0, cuts], np.r_[cuts, len(idx)]):
            cm_mode, _, material = groups[int(g_idx[a])]
            faces = sg.faces[idx[a:b]]
            use(cm_mode, material)
            drawn += draw(fb, Geometry(P32, N32, clip, C, sg.vmat, faces, faces[:, 2].copy(),
                                       T=T), st)
    t2 = time.perf_counter()
    covered = fb.vis.tri >= 0
    if clear_face is not None:
        covered |= fb.stencil != 0
    return Image(fb.color[::-1], fb.vis.depth[::-1], covered[::-1],
                 info={"triangles": int(len(sg.faces)), "drawn": drawn,
                       "setup_s": t1 - t0, "draw_s": t2 - t1, "shading": shading})
