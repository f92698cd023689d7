"""``render``: a scene through transform, clipping, rasterization and shading.

The stages follow the fixed-function pipeline the lecture describes: model
and view transforms into eye space (normals by the inverse transpose), the
projection into clip space, homogeneous clipping at the near plane, the
viewport, back-face culling, a z-buffer, then one of the three shading models
with the one illumination model of ``shadelab.lighting``.
"""

from __future__ import annotations

import time

import numpy as np

from ..lighting.kernels import shade_batch
from ..lighting.packing import (ATM_MODE, CM_MODES, CM_NONE, OVERFLOW, pack_atmosphere,
                                pack_lights, pack_materials, pack_model)
from .clip import clip_triangles
from .image import Image
from .kernels import CULL_BACK, CULL_FRONT, CULL_NONE, VisBuffer, fill_rgb, rasterize
from .shade import (FLAT, GOURAUD, PHONG, count_pixels, face_points, gather_pixels, mark_visible,
                    resolve, scatter_pixels, vertex_needs)
from .transform import affine_points, to_clip

__all__ = ["render", "SHADINGS", "MAX_PIXELS", "draw_triangles", "Geometry", "gather"]

SHADINGS = {"flat": FLAT, "gouraud": GOURAUD, "phong": PHONG}
CULLS = {"none": CULL_NONE, None: CULL_NONE, False: CULL_NONE, "back": CULL_BACK,
         True: CULL_BACK, "front": CULL_FRONT}
MAX_PIXELS = 50_000_000          # the pixel budget of one render (about 7000 x 7000)


class Geometry:
    """All objects of a scene as one triangle list in world space.

    vertices, normals : (n, 3) float64; faces : (m, 3) int64; fmat : (m,) int32
    object (= material row) of each face; colors : (n, 3) float32 or None.
    """

    def __init__(self, vertices, normals, faces, fmat, colors=None):
        self.vertices, self.normals, self.faces, self.fmat, self.colors = (
            vertices, normals, faces, fmat, colors)


_world_cache: dict = {}


def _world_mesh(obj):
    key = (id(obj.mesh), obj.transform.tobytes(), obj.crease_angle)
    hit = _world_cache.get(id(obj))
    if hit is not None and hit[0] == key and hit[1] is obj.mesh:
        return hit[2]
    mesh = obj.world_mesh()
    if len(_world_cache) > 256:
        _world_cache.clear()
    _world_cache[id(obj)] = (key, obj.mesh, mesh)
    return mesh


def gather(scene) -> Geometry:
    """Concatenate the scene's objects (world space, with normals)."""
    meshes = [_world_mesh(o) for o in scene.objects]
    if len(meshes) == 1:
        m = meshes[0]
        return Geometry(m.vertices, m.normals, m.faces, np.zeros(len(m.faces), np.int32),
                        None if m.colors is None else m.colors.astype(np.float32))
    if not meshes:
        z = np.zeros((0, 3))
        return Geometry(z, z, np.zeros((0, 3), np.int64), np.zeros(0, np.int32))
    offsets = np.cumsum([0] + [len(m.vertices) for m in meshes])
    faces = np.vstack([m.faces + o for m, o in zip(meshes, offsets)])
    fmat = np.concatenate([np.full(len(m.faces), i, np.int32) for i, m in enumerate(meshes)])
    colors = None
    if any(m.colors is not None for m in meshes):
        colors = np.vstack([m.colors if m.colors is not None else np.ones((len(m.vertices), 3))
                            for m in meshes]).astype(np.float32)
    return Geometry(np.vstack([m.vertices for m in meshes]), np.vstack([m.normals for m in meshes]),
                    faces, fmat, colors)


_NO_COLORS = np.zeros((0, 3), np.float32)
_EMPTY3 = np.zeros((0, 3), np.float32)


def draw_triangles(buffers, color_out, P_eye, N_eye, faces, fmat, projection, *,
                   lights, materials_f, materials_b, model, atmosphere, shading="phong",
                   flat_mode="centroid", perspective_correct=True, cull="none", ccw_front=True,
                   two_sided=False, colors=None, cm_mode=CM_NONE, vertex_colors=None,
                   viewport=None, depth_test=True, depth_func=1, depth_write=True,
                   top_is_ymax=False, tri_offset=0, depth_range=(0.0, 1.0), background=None):
    """Draw one batch of lit triangles into shared buffers (the GL layer's entry point).

    P_eye, N_eye : (n, 3) eye-space positions and normals (normals used as given
        by flat-provoking and Gouraud; renormalised per pixel by Phong).
    faces : (m, 3); fmat : (m,) material row of each face in materials_f/_b.
    lights, model, atmosphere : packed arrays (eye space).
    vertex_colors : optional (primary, secondary) (n, 3) each: colours already
        computed per vertex (unlit drawing); then no lighting is done and
        ``shading`` picks flat (provoking vertex) or smooth interpolation.
    color_out : (H, W, 3) float32, window order (row 0 at the bottom).
    background : RGB or None; given, pixels this draw does not cover are set to
        it (a frame drawn in one batch needs no separate clear).
    Returns the number of triangles rasterized.
    """
    H, W = buffers.height, buffers.width
    mode = SHADINGS[shading] if isinstance(shading, str) else int(shading)
    clip = to_clip(projection, P_eye)
    cr = clip_triangles(clip, faces, W, H)
    faces_in = faces
    if len(cr.new_src):
        P_eye = cr.extend(np.asarray(P_eye, np.float64), faces_in)
        N_eye = cr.extend(np.asarray(N_eye, np.float64), faces_in)
        if colors is not None:
            colors = cr.extend(np.asarray(colors, np.float32), faces_in)
        if vertex_colors is not None:
            vertex_colors = tuple(cr.extend(np.asarray(c, np.float32), faces_in) for c in vertex_colors)
    faces = cr.faces
    fmat = np.ascontiguousarray(np.asarray(fmat, np.int32)[cr.face_src])
    m = len(faces)
    # flat shading without fog reads no barycentrics: the rasterizer need not write them
    barycentrics = not (mode == FLAT and atmosphere[ATM_MODE] == 0.0)
    buffers, verts = rasterize(cr.clip, faces, W, H, viewport=viewport, cull=CULLS.get(cull, cull),
                               buffers=buffers, barycentrics=barycentrics,
                               ccw_front=ccw_front, depth_test=depth_test, depth_func=depth_func,
                               depth_write=depth_write, top_is_ymax=top_is_ymax,
                               tri_offset=tri_offset, depth_range=depth_range)
    if m == 0:
        if background is not None:
            fill_rgb(color_out, *background)
        return 0
    P = np.ascontiguousarray(P_eye, dtype=np.float64)
    N = np.ascontiguousarray(N_eye, dtype=np.float64)
    cols = _NO_COLORS if colors is None else np.ascontiguousarray(colors[:, :3], np.float32)
    n = len(P)
    # Light only what is visible, when that saves work: finding it costs a pass
    # over the pixels, so small meshes are lit whole.
    lit_vertices = vertex_colors is None and mode == GOURAUD
    lit_faces = vertex_colors is None and mode == FLAT
    if (lit_vertices and n > W * H // 16) or (lit_faces and m > W * H // 16):
        seen = np.zeros(m, np.uint8)
        mark_visible(buffers.tri, tri_offset, m, seen)
    else:
        seen = np.ones(m, np.uint8)
    mats = np.ascontiguousarray(np.vstack([materials_f, materials_b]), dtype=np.float64)
    back_offset = len(materials_f)
    zero_v = np.zeros((1, 3), np.float32)
    vfp = vfs = vbp = vbs = zero_v
    fp = fs = zero_v
    if vertex_colors is not None:
        vfp = vbp = np.ascontiguousarray(vertex_colors[0], np.float32)
        vfs = vbs = np.ascontiguousarray(vertex_colors[1], np.float32)
        if mode == FLAT:                # OpenGL: the provoking (last) vertex's colour
            last = faces[:, 2]
            fp, fs = vfp[last], vfs[last]
        else:
            mode = GOURAUD
    elif mode == GOURAUD:
        need_f = np.zeros(n, np.uint8)
        need_b = np.zeros(n, np.uint8)
        vmat = np.zeros(n, np.int32)
        vertex_needs(faces, fmat, seen, verts.facing, bool(two_sided), need_f, need_b, vmat)
        vfp, vfs = _light_points(P, N, vmat, cols, cm_mode, lights, mats, model, need_f)
        vbp, vbs = vfp, vfs
        if two_sided and need_b.any():
            vbp, vbs = _light_points(P, -N, vmat + back_offset, cols, cm_mode, lights, mats, model,
                                     need_b)
    if vertex_colors is None and mode == FLAT:
        which = np.flatnonzero(seen)
        k = len(which)
        Pf, Nf = np.empty((k, 3), np.float32), np.empty((k, 3), np.float32)
        midf = np.empty(k, np.int32)
        colf = np.empty((k if len(cols) else 0, 3), np.float32)
        face_points(faces, P, N, cols, which, verts.facing, bool(two_sided),
                    flat_mode == "centroid", fmat, back_offset, Pf, Nf, midf, colf)
        cp, cs = _batch(Pf, Nf, midf, colf, cm_mode, lights, mats, model)
        fp = np.zeros((m, 3), np.float32)
        fs = np.zeros((m, 3), np.float32)
        fp[which], fs[which] = cp, cs
    bg = np.asarray(background if background is not None else (0, 0, 0), np.float64)
    if mode == PHONG:
        _per_pixel(buffers, tri_offset, faces, verts, perspective_correct, two_sided, P, N, fmat,
                   cols, cm_mode, lights, mats, back_offset, model, atmosphere, background, bg,
                   color_out)
        return m
    secondary = bool(fs.any()) if mode == FLAT else bool(vfs.any() or vbs.any())
    resolve(buffers.tri, buffers.lam1, buffers.lam2, tri_offset, faces, verts.inv_w, mode,
            bool(perspective_correct), verts.facing, bool(two_sided), vfp, vfs, vbp, vbs, fp, fs,
            secondary, P, int(model[OVERFLOW]), atmosphere, background is not None, bg, color_out)
    return m


def _batch(P, N, mids, cols, cm_mode, lights, mats, model):
    """The illumination model at k points (float32 in and out)."""
    k = len(P)
    cp = np.empty((k, 3), np.float32)
    cs = np.empty((k, 3), np.float32)
    if k:
        shade_batch(np.ascontiguousarray(P, np.float32), np.ascontiguousarray(N, np.float32),
                    np.ascontiguousarray(mids, np.int32), np.ascontiguousarray(cols, np.float32),
                    int(cm_mode), lights, mats, model, cp, cs)
    return cp, cs


def _light_points(P, N, mids, cols, cm_mode, lights, mats, model, need):
    """Per-vertex colours (n, 3) primary and secondary, lit where ``need`` is set."""
    n = len(P)
    if need.all():
        return _batch(P, N, mids, cols, cm_mode, lights, mats, model)
    idx = np.flatnonzero(need)
    cp, cs = _batch(P[idx], N[idx], mids[idx], cols[idx] if len(cols) else cols, cm_mode, lights,
                    mats, model)
    vp = np.zeros((n, 3), np.float32)
    vs = np.zeros((n, 3), np.float32)
    vp[idx], vs[idx] = cp, cs
    return vp, vs


def _per_pixel(buffers, tri_offset, faces, verts, perspective_correct, two_sided, P, N, fmat,
               cols, cm_mode, lights, mats, back_offset, model, atmosphere, background, bg, out):
    """Phong shading: gather the owned pixels, light them in one vectorised batch,
    write them back."""
    m = len(faces)
    H = buffers.height
    counts = np.empty(H, np.int64)
    count_pixels(buffers.tri, tri_offset, m, counts)
    row_start = np.zeros(H + 1, np.int64)
    np.cumsum(counts, out=row_start[1:])
    k = int(row_start[-1])
    Pc = np.empty((k, 3), np.float32)
    Nc = np.empty((k, 3), np.float32)
    midc = np.empty(k, np.int32)
    colc = np.empty((k if len(cols) else 0, 3), np.float32)
    gather_pixels(buffers.tri, buffers.lam1, buffers.lam2, tri_offset, faces, verts.inv_w,
                  bool(perspective_correct), verts.facing, bool(two_sided), P, N, fmat, cols,
                  back_offset, row_start, Pc, Nc, midc, colc)
    cp, cs = _batch(Pc, Nc, midc, colc, cm_mode, lights, mats, model)
    scatter_pixels(buffers.tri, tri_offset, m, row_start, Pc, cp, cs, int(model[OVERFLOW]),
                   atmosphere, background is not None, bg, out)


def _cm_groups(scene, geo):
    """(cm_mode, faces, fmat) per colour-material mode in use, in object order of
    first appearance; one group with mode CM_NONE when no mesh has colours."""
    modes = np.array([CM_MODES[o.material.color_material] for o in scene.objects], np.int64)
    if geo.colors is None or not modes.any() or len(set(modes.tolist())) == 1:
        mode = int(modes[0]) if len(modes) and geo.colors is not None else CM_NONE
        return [(mode, geo.faces, geo.fmat)]
    face_mode = modes[geo.fmat]
    order = list(dict.fromkeys(modes.tolist()))
    return [(mode, geo.faces[face_mode == mode], geo.fmat[face_mode == mode]) for mode in order]


def render(scene, width: int = 640, height: int = 480, shading: str = "phong", *,
           flat_mode: str = "centroid", perspective_correct: bool = True, cull="none",
           specular: str | None = None, method: str = "raster", **options) -> Image:
    """Render a scene to an :class:`Image`.

    Parameters
    ----------
    scene : Scene
    width, height : pixels (at most ``MAX_PIXELS`` in all).
    shading : "flat", "gouraud" or "phong".
    flat_mode : "centroid" (the lecture: one evaluation at the face centroid with
        the face normal) or "provoking" (OpenGL: the last vertex's lit colour).
    perspective_correct : interpolate with perspective correction (default) or
        affinely in screen space.
    cull : "none", "back" or "front" faces removed before rasterization.
    specular : "phong" or "blinn" overrides the scene's light model.
    method : "raster" (this pipeline) or "raytrace" (``shadelab.raytrace``).
    """
    if method == "raytrace":
        from .. import raytrace
        return raytrace.render(scene, width, height, **options)
    if method != "raster":
        raise ValueError(f"method: expected 'raster' or 'raytrace', got {method!r}")
    if options:
        raise TypeError(f"render: unexpected options {sorted(options)}")
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        raise ValueError(f"size: expected positive width and height, got {width}x{height}")
    if width * height > MAX_PIXELS:
        raise ValueError(f"size: {width}x{height} is {width * height} pixels, over the budget of "
                         f"{MAX_PIXELS} (shadelab.raster.MAX_PIXELS)")
    if shading not in SHADINGS:
        raise ValueError(f"shading: expected one of {sorted(SHADINGS)}, got {shading!r}")
    if flat_mode not in ("centroid", "provoking"):
        raise ValueError(f"flat_mode: expected 'centroid' or 'provoking', got {flat_mode!r}")
    if cull not in CULLS:
        raise ValueError(f"cull: expected 'none', 'back' or 'front', got {cull!r}")
    t0 = time.perf_counter()
    lm = scene.light_model
    if specular is not None:
        if specular not in ("phong", "blinn"):
            raise ValueError(f"specular: expected 'phong' or 'blinn', got {specular!r}")
        lm = type(lm)(**{**lm.__dict__, "specular": specular})
    cam = scene.camera
    view = cam.view_matrix()
    proj = cam.projection_matrix(width / height)
    geo = gather(scene)
    P_eye = affine_points(view, geo.vertices)
    rot = view.copy()
    rot[:3, 3] = 0.0
    N_eye = affine_points(rot, geo.normals)           # the view matrix is a rotation
    lights = pack_lights(scene.lights, view)
    mats_f = pack_materials([o.material for o in scene.objects])
    mats_b = pack_materials([o.back_material or o.material for o in scene.objects])
    model = pack_model(lm, scene.global_ambient(), eye=(0, 0, 0),
                       view_dir=(0, 0, 1))
    atm = pack_atmosphere(scene.atmosphere)
    buffers = VisBuffer(width, height)
    color = np.empty((height, width, 3), np.float32)
    t1 = time.perf_counter()
    drawn = 0
    background = scene.background
    # one draw per colour-material mode (the kernels take one mode a draw), into
    # shared buffers: later draws own the pixels where they are nearer, as in GL
    for cm_mode, faces, fmat in _cm_groups(scene, geo):
        drawn += draw_triangles(buffers, color, P_eye, N_eye, faces, fmat, proj,
                                lights=lights, materials_f=mats_f, materials_b=mats_b,
                                model=model, atmosphere=atm, shading=shading, flat_mode=flat_mode,
                                perspective_correct=perspective_correct, cull=cull,
                                two_sided=lm.two_sided, colors=geo.colors, cm_mode=cm_mode,
                                tri_offset=drawn, background=background)
        background = None                 # the first draw filled the uncovered pixels
    t2 = time.perf_counter()
    return Image(color[::-1], buffers.depth[::-1], buffers.tri[::-1] >= 0,
                 info={"triangles": int(len(geo.faces)), "drawn": drawn,
                       "setup_s": t1 - t0, "draw_s": t2 - t1, "shading": shading})
