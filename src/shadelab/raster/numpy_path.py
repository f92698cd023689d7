"""The raster pipeline in vectorised NumPy: a first picture without compiling a kernel.

A first ``shadelab render`` on an empty kernel cache would wait half a minute for
Numba. This module draws the same picture with NumPy alone, stage by stage as
``pipeline.draw`` does, from the readable twins the tests compare the kernels
with, so that it is not a second renderer:

1. eye space and clip coordinates (the arithmetic of ``transform._affine``);
2. clipping: ``clip.clip_triangles_reference`` (near plane and guard band);
3. rasterization: the rules of ``kernels.rasterize`` and ``readable.py`` (8
   sub-pixel bits, centres at +0.5, the top-left fill rule, GL_LESS), each
   triangle's bounding box tested at once; a pixel's winner is its nearest
   fragment, the earliest triangle on a tie, which is what submission order
   under GL_LESS gives;
4. interpolation: the float32 plane equations of ``planes.py`` (llvmpipe's), the
   fused multiply-add evaluated in float64 and rounded once;
5. lighting: ``lighting.reference.shade_reference`` (per face centroid or
   provoking vertex, per vertex, or per pixel), then the colour sum with the
   overflow policy (``apply_overflow``) and fog or depth cue
   (``atmosphere_factor_reference``), as ``fragment.sum_and_fog`` orders them.

It covers what a first picture needs: flat (centroid or provoking), Gouraud and
Phong shading, every light kind, the light model's options, colour material, two-
sided lighting, culling, affine interpolation, fog and depth cue.
:func:`unsupported` names what it leaves to the kernels (shadow maps,
supersampling, texture and bump maps, transparency). Speed, the default scene at
800 x 600 on two busy cores: 0.5 s flat or Gouraud, 1.5-3 s Phong (its 300,000
lit pixels through ``shade_reference``); the kernels take tens of milliseconds a
frame once compiled, so they take over as soon as they are.
``tests/raster/test_numpy_path.py`` compares its pictures with the kernels'.
"""

from __future__ import annotations

import time
from typing import Literal

import numpy as np

from ..image import Image
from ..lighting.packing import (
    ATM_MODE,
    ATM_RADIAL,
    CM_MODES,
    CM_NONE,
    SEPARATE_SPECULAR,
    pack_atmosphere,
    pack_lights,
    pack_materials,
    pack_model,
)
from ..lighting.reference import (
    apply_atmosphere_reference,
    apply_overflow,
    atmosphere_factor_reference,
    shade_reference,
)
from ..scene.mesh import bad_face_error
from ..scene.scene import Scene
from .clip import clip_triangles_reference
from .gather import check_frame, gather
from .kernels import CULL_BACK, CULL_FRONT, HALF, ONE

__all__ = ["CHUNK_PIXELS", "render", "unsupported"]

CHUNK_PIXELS = 1 << 19
"""Bounding-box pixels tested at once (memory: about 100 bytes each while testing)."""

# the names raster.scene's SHADINGS, FLAT_MODES and CULLS take (that module imports
# the pipeline's kernels, which this one must not)
_CULLS = {"none": 0, "back": CULL_BACK, "front": CULL_FRONT}
f32 = np.float32


def unsupported(scene: Scene, shadows: bool | None = None, samples: int | None = None,
                **options: object) -> str | None:
    """Why :func:`render` cannot draw ``scene`` with these ``render`` options (a
    sentence), or None when it can. ``options`` other than ``shadows`` and
    ``samples`` are all supported."""
    opts = getattr(scene, "render_options", None) or {}
    if shadows if shadows is not None else opts.get("shadows", False):
        return "shadow maps"
    if int(samples if samples is not None else opts.get("samples", 1)) != 1:
        return "supersampling (samples > 1)"
    for o in scene.objects:
        m = o.material
        if m.map_Kd is not None or m.map_bump is not None or m.map_normal is not None:
            return f"texture and bump maps (object {o.name or '?'})"
        if m.alpha < 1.0:
            return f"transparent materials (object {o.name or '?'})"
    if len({o.material.color_material for o in scene.objects}) > 1 and any(
            o.mesh.colors is not None for o in scene.objects):
        return "vertex colours under more than one colour-material mode"
    return None


def render(scene: Scene, width: int = 640, height: int = 480,
           shading: Literal["flat", "gouraud", "phong"] = "phong", *,
           flat_mode: Literal["centroid", "provoking"] = "centroid",
           perspective_correct: bool = True, cull: Literal["none", "back", "front"] = "none",
           shadows: bool | None = None, shadow_pcf: int = 1, shadow_size: int = 0,
           samples: int | None = None) -> Image:
    """Rasterize ``scene`` in NumPy: the picture of ``raster.scene.render`` with the
    same arguments, within the agreement ``tests/raster/test_numpy_path.py`` states.

    ``shadow_pcf`` and ``shadow_size`` are accepted for the same signature (they only
    matter with ``shadows``, which this path does not draw).

    Returns an :class:`~shadelab.image.Image` (linear colour; the caller applies
    the display transform) whose ``info["engine"]`` is ``"numpy"``. Raises
    ValueError for bad arguments (as the kernel path does) and NotImplementedError
    naming what :func:`unsupported` finds.
    """
    width, height = check_frame(width, height, shading, flat_mode, cull)
    why = unsupported(scene, shadows=shadows, samples=samples)
    if why is not None:
        raise NotImplementedError(f"the NumPy raster path does not draw {why}; "
                                  "use the kernels (engine='kernels')")
    t0 = time.perf_counter()
    W, H = width, height
    view = scene.camera.view_matrix()
    proj = scene.camera.projection_matrix(W / H)
    sg = gather(scene)
    P_eye = _affine(view, sg.vertices, 3)
    rot = view.copy()
    rot[:3, 3] = 0.0
    N_eye = _affine(rot, sg.normals, 3)
    lm = scene.light_model
    lights = pack_lights(scene.lights, view)
    mats_f = pack_materials([o.material for o in scene.objects])
    mats_b = pack_materials([o.back_material or o.material for o in scene.objects])
    model = pack_model(lm, scene.global_ambient(), eye=(0, 0, 0), view_dir=(0, 0, 1))
    atm = pack_atmosphere(scene.atmosphere)
    cm = CM_NONE
    cols = None
    if sg.colors is not None and scene.objects:
        cm = CM_MODES[scene.objects[0].material.color_material]
        cols = np.ascontiguousarray(sg.colors[:, :3], np.float32)
    P32 = P_eye.astype(np.float32)
    N32 = N_eye.astype(np.float32)
    faces = np.ascontiguousarray(sg.faces, np.int64).reshape(-1, 3)
    bg = np.asarray(scene.background, np.float32).reshape(3)
    color = np.empty((H, W, 3), np.float32)
    color[:] = bg
    tri = np.full(H * W, -1, np.int32)
    depth = np.ones(H * W, np.float32)
    drawn = 0
    t1 = time.perf_counter()
    if len(faces):
        cr = clip_triangles_reference(_affine(proj, P_eye, 4), faces, W, H)
        drawn = len(cr.faces)
    if drawn:
        X, Y, Z = _window(cr.clip, W, H)
        bbox, facing = _setup(cr.faces, X, Y, Z, W, H, _CULLS[cull])
        _rasterize(cr.faces, X, Y, Z, bbox, facing, W, H, tri, depth)
        own = np.flatnonzero(tri >= 0)
        if len(own):
            st = _State(lights, mats_f, mats_b, model, atm, cm, bool(lm.two_sided),
                        shading, flat_mode, bool(perspective_correct))
            rgb = _shade(st, cr, faces, sg.vmat, P32, N32, cols, facing, tri[own], own, W, H)
            color.reshape(-1, 3)[own] = rgb
    t2 = time.perf_counter()
    tri = tri.reshape(H, W)
    return Image(color[::-1], depth.reshape(H, W)[::-1], (tri >= 0)[::-1],
                 info={"triangles": len(faces), "drawn": int(drawn), "setup_s": t1 - t0,
                       "draw_s": t2 - t1, "shading": shading, "samples": 1, "shadows": False,
                       "engine": "numpy"})


class _State:
    """What shading reads besides the geometry (the NumPy path's ``DrawState``)."""

    def __init__(self, lights, mats_f, mats_b, model, atm, cm, two_side, shading,
                 flat_mode, perspective):
        self.lights, self.mats_f, self.mats_b, self.model, self.atm = (
            lights, mats_f, mats_b, model, atm)
        self.mats = np.vstack([mats_f, mats_b])
        self.cm, self.two_side, self.shading = cm, two_side, shading
        self.flat_mode, self.perspective = flat_mode, perspective
        self.secondary = bool(model[SEPARATE_SPECULAR] != 0.0)
        self.fog = bool(atm[ATM_MODE] != 0.0)
        self.radial = self.fog and bool(atm[ATM_RADIAL] != 0.0)


# ----------------------------------------------------------------------------- stages 1-3
def _affine(m, p, rows):
    """``m @ (p, 1)``, first ``rows`` rows: (n, rows) float64, in the order of
    operations of ``transform._affine`` (so that window coordinates snap alike)."""
    p = np.asarray(p, np.float64)
    m = np.asarray(m, np.float64)
    out = np.empty((len(p), rows))
    for r in range(rows):
        out[:, r] = m[r, 0] * p[:, 0] + m[r, 1] * p[:, 1] + m[r, 2] * p[:, 2] + m[r, 3]
    return out


def _window(clip, W, H):
    """Fixed-point window X, Y (int64, 1/256 px) and depth Z: ``kernels.window_coords``
    with the whole framebuffer as viewport and depth range [0, 1]."""
    w = clip[:, 3]
    with np.errstate(divide="ignore", invalid="ignore"):
        iw = np.where(w != 0.0, 1.0 / np.where(w != 0.0, w, 1.0), 0.0)
    xw = (clip[:, 0] * iw + 1.0) * 0.5 * W + 0.0
    yw = (clip[:, 1] * iw + 1.0) * 0.5 * H + 0.0
    X = np.rint(xw * ONE).astype(np.int64)
    Y = np.rint(yw * ONE).astype(np.int64)
    Z = 0.0 + (1.0 - 0.0) * (clip[:, 2] * iw + 1.0) * 0.5
    return X, Y, Z


def _pixel_range(lo, hi):
    """Pixels whose centres p * ONE + HALF lie in [lo, hi] (fixed point)."""
    return -((HALF - lo) // ONE), (hi - HALF) // ONE


def _setup(faces, X, Y, Z, W, H, cull):
    """``kernels.setup_triangles``: (bbox (m, 4) int64 px_lo, px_hi, py_lo, py_hi;
    facing (m,) int8, 1 front, -1 back, 0 dropped: degenerate, culled, wholly
    outside the depth range or the window). Counter-clockwise is front."""
    if faces.min() < 0 or faces.max() >= len(X):
        raise bad_face_error(faces, len(X))
    ax, ay, bx, by, cx, cy = (A[faces[:, k]] for k in range(3) for A in (X, Y))
    area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
    front = area > 0
    za, zb, zc = (Z[faces[:, k]] for k in range(3))
    keep = area != 0
    if cull == CULL_BACK:
        keep &= front
    elif cull == CULL_FRONT:
        keep &= ~front
    keep &= ~(((za > 1.0) & (zb > 1.0) & (zc > 1.0)) | ((za < 0.0) & (zb < 0.0) & (zc < 0.0)))
    x_lo, x_hi = _pixel_range(np.minimum(np.minimum(ax, bx), cx), np.maximum(np.maximum(ax, bx), cx))
    y_lo, y_hi = _pixel_range(np.minimum(np.minimum(ay, by), cy), np.maximum(np.maximum(ay, by), cy))
    bbox = np.stack([np.maximum(x_lo, 0), np.minimum(x_hi, W - 1),
                     np.maximum(y_lo, 0), np.minimum(y_hi, H - 1)], axis=1)
    keep &= (bbox[:, 0] <= bbox[:, 1]) & (bbox[:, 2] <= bbox[:, 3])
    facing = np.where(keep, np.where(front, 1, -1), 0).astype(np.int8)
    return bbox, facing


def _rasterize(faces, X, Y, Z, bbox, facing, W, H, tri, depth):
    """Coverage and GL_LESS depth of the triangles with ``facing != 0`` into ``tri``
    (H * W,) int32 and ``depth`` (H * W,) float32 (window order, row 0 at the bottom),
    a chunk of triangles at a time: each row of a triangle's bounding box narrowed to
    its exact span of covered pixels, each pixel then owned by its nearest fragment
    (the earliest triangle on a tie)."""
    ids = np.flatnonzero(facing)
    if not len(ids):
        return
    b = bbox[ids]
    end = np.cumsum((b[:, 1] - b[:, 0] + 1) * (b[:, 3] - b[:, 2] + 1))
    lo = 0
    while lo < len(ids):
        # triangles lo..hi-1: at least one, at most CHUNK_PIXELS box pixels past the first
        hi = max(lo + 1, int(np.searchsorted(end, (end[lo - 1] if lo else 0) + CHUNK_PIXELS,
                                              "right")))
        _chunk(faces, X, Y, Z, ids[lo:hi], b[lo:hi], W, tri, depth)
        lo = hi


def _spans(k, b, edges, bias, sx, sy):
    """Per box row (triangle row ``k`` of the chunk, sample centre ``sx`` of its first
    pixel, ``sy`` of the row): the biased edge values ``w`` (3, R) at the first pixel,
    their steps ``s`` (3, R) per pixel and the span [j_lo, j_hi] of pixels (offsets
    from the box's left column) inside all three edges: ``kernels._edge_span`` in
    integers (x = x_lo + j is inside edge e iff w_e - j s_e >= 0)."""
    j_lo = np.zeros(len(k), np.int64)
    j_hi = (b[:, 1] - b[:, 0])[k]
    w, s = [], []
    for (dx, dy, ux, uy), be in zip(edges, bias):
        we = dx[k] * (sy - uy[k]) - dy[k] * (sx - ux[k]) + be[k]
        se = dy[k] * ONE
        div = np.where(se != 0, np.abs(se), 1)
        j_hi = np.where(se > 0, np.minimum(j_hi, we // div), j_hi)
        j_lo = np.where(se < 0, np.maximum(j_lo, -(we // div)), j_lo)
        j_hi = np.where((se == 0) & (we < 0), -1, j_hi)
        w.append(we)
        s.append(se)
    return w, s, j_lo, j_hi


def _chunk(faces, X, Y, Z, t, b, W, tri, depth):
    """:func:`_rasterize` for the triangles ``t`` with boxes ``b`` (k, 4)."""
    f = faces[t]
    ax, ay, bx, by, cx, cy = (A[f[:, k]] for k in range(3) for A in (X, Y))
    za, zb, zc = (Z[f[:, k]] for k in range(3))
    area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
    swap = area < 0                      # make it counter-clockwise, as the kernel does
    bx, cx = np.where(swap, cx, bx), np.where(swap, bx, cx)
    by, cy = np.where(swap, cy, by), np.where(swap, by, cy)
    zb, zc = np.where(swap, zc, zb), np.where(swap, zb, zc)
    inv_area = 1.0 / np.abs(area)
    # edge e opposite vertex e, and the top-left rule's bias (TOP_IS_YMAX False)
    edges = [(cx - bx, cy - by, bx, by), (ax - cx, ay - cy, cx, cy), (bx - ax, by - ay, ax, ay)]
    bias = [np.where((dy < 0) | ((dy == 0) & (dx > 0)), 0, -1) for dx, dy, _, _ in edges]
    rows = b[:, 3] - b[:, 2] + 1
    k = np.repeat(np.arange(len(t)), rows)                     # box row -> triangle
    py = b[k, 2] + np.arange(len(k)) - np.repeat(np.cumsum(rows) - rows, rows)
    w, s, j_lo, j_hi = _spans(k, b, edges, bias, b[k, 0] * ONE + HALF, py * ONE + HALF)
    n = np.maximum(j_hi - j_lo + 1, 0)
    r = np.repeat(np.arange(len(k)), n)                        # fragment -> box row
    j = j_lo[r] + np.arange(len(r)) - np.repeat(np.cumsum(n) - n, n)
    tk = k[r]
    l_b = (w[1][r] - j * s[1][r] - bias[1][tk]) * inv_area[tk]
    l_c = (w[2][r] - j * s[2][r] - bias[2][tk]) * inv_area[tk]
    z = za[tk] + l_b * (zb - za)[tk] + l_c * (zc - za)[tk]
    ok = np.flatnonzero((z >= 0.0) & (z <= 1.0))
    if not len(ok):
        return
    zf = np.clip(z[ok], 0.0, 1.0).astype(np.float32)
    r, tk = r[ok], tk[ok]
    pix = py[r] * W + b[tk, 0] + j[ok]
    # per pixel the nearest fragment, the earliest triangle on a tie: one sort by pixel
    # and a key of depth (a float32 in [0, 1]: its bits order as it does) and triangle
    key = (zf.view(np.int32).astype(np.int64) << 32) | tk
    order = np.lexsort((key, pix))
    pix, zf, tk = pix[order], zf[order], tk[order]
    first = np.ones(len(pix), bool)
    first[1:] = pix[1:] != pix[:-1]
    pix, zf, tk = pix[first], zf[first], tk[first]
    win = zf < depth[pix]                # earlier chunks hold earlier triangles: GL_LESS
    depth[pix[win]] = zf[win]
    tri[pix[win]] = t[tk[win]]


# ----------------------------------------------------------------------------- stages 4-5
def _window_f32(clip, perspective, W, H):
    """float32 window x, y and 1/w: ``planes.window_f32`` (llvmpipe's viewport transform)."""
    sx, tx = f32(W * 0.5), f32(0 + W * 0.5)
    sy, ty = f32(-H * 0.5), f32(H - H * 0.5)        # llvmpipe's y-down frame
    w = clip[:, 3].astype(np.float32)
    with np.errstate(divide="ignore"):
        iw = np.where(w != 0, f32(1.0) / np.where(w != 0, w, f32(1.0)), f32(0.0)).astype(f32)
    xw = (clip[:, 0].astype(f32) * iw) * sx + tx
    yw = (clip[:, 1].astype(f32) * iw) * sy + ty
    oow = iw if perspective else np.ones_like(iw)
    return xw, yw, oow


class _Planes:
    """``planes._triangle`` and ``planes._plane`` for the triangles ``faces_t`` (k, 3):
    ``plane(a)`` gives (a_0, dadx, dady) (k,) float32 of the vertex attribute ``a``
    (n,) float32, premultiplied by 1/w where ``perspective``."""

    def __init__(self, faces_t, xw, yw, oow):
        i0, i1, i2 = faces_t[:, 0], faces_t[:, 1], faces_t[:, 2]
        self.i = (i0, i1, i2)
        half = f32(0.5)
        self.x0c, self.y0c = xw[i0] - half, yw[i0] - half
        dx01, dy01 = xw[i0] - xw[i1], yw[i0] - yw[i1]
        dx20, dy20 = xw[i2] - xw[i0], yw[i2] - yw[i0]
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            ooa = f32(1.0) / (dx01 * dy20 - dy01 * dx20)
        self.d = (dx01 * ooa, dy01 * ooa, dx20 * ooa, dy20 * ooa)
        self.w = oow[i0], oow[i1], oow[i2]
        self.oow = self.corners(oow, weighted=False)

    def corners(self, a, weighted=True):
        """The plane of ``a`` (n,) float32 from its three corners (times 1/w)."""
        i0, i1, i2 = self.i
        a0, a1, a2 = a[i0], a[i1], a[i2]
        if weighted:
            a0, a1, a2 = a0 * self.w[0], a1 * self.w[1], a2 * self.w[2]
        dx01o, dy01o, dx20o, dy20o = self.d
        with np.errstate(invalid="ignore", over="ignore"):
            da01, da20 = a0 - a1, a2 - a0
            dadx = da01 * dy20o - da20 * dy01o
            dady = da20 * dx01o - da01 * dx20o
            return a0 - (dadx * self.x0c + dady * self.y0c), dadx, dady


def _at(plane, s, xf, yf):
    """``planes.plane_at`` at pixels (xf, yf) (float64 integers) of plane rows ``s``:
    fma32(dady, y, fma32(dadx, x, a_0)), each fma in float64 rounded to float32 once."""
    a0, dadx, dady = plane
    inner = (dadx[s].astype(np.float64) * xf + a0[s]).astype(f32)
    return (dady[s].astype(np.float64) * yf + inner).astype(f32)


def _shade(st, cr, faces, vmat, P32, N32, cols, facing, t, own, W, H):
    """(k, 3) float32 colours of the owned pixels ``own`` (flat indices, window order),
    ``t`` (k,) the clipped triangle owning each: interpolation, lighting, colour sum, fog."""
    faces_c, src = cr.faces, cr.face_src
    seen, slot = np.unique(t, return_inverse=True)      # plane tables of the seen triangles
    xw, yw, oow = _window_f32(cr.clip, st.perspective, W, H)
    pl = _Planes(faces_c[seen], xw, yw, oow)
    y, x = np.divmod(own, W)
    xf, yf = x.astype(np.float64), (H - 1 - y).astype(np.float64)   # planes.plane_y
    inv = f32(1.0) / _at(pl.oow, slot, xf, yf)
    back = ((facing[seen] < 0) & st.two_side)[slot]

    def interpolated(a):                 # a (n', ) float32 per clipped vertex
        return _at(pl.corners(np.ascontiguousarray(a, f32)), slot, xf, yf) * inv

    Pc = _ext(cr, P32, faces)
    if st.shading == "phong":            # the model at every pixel: planes.gather_planes
        p = np.stack([interpolated(Pc[:, c]) for c in range(3)], axis=1)
        Nc = _ext(cr, N32, faces)
        nx, ny, nz = (interpolated(Nc[:, c]) for c in range(3))
        ln = np.sqrt(nx * nx + ny * ny + nz * nz)
        safe = np.where(ln > 0, ln, f32(1.0))
        nrm = np.stack([np.where(ln > 0, v / safe, v) for v in (nx, ny, nz)], axis=1)
        nrm[back] = -nrm[back]
        prov = faces[:, 2]
        mid = vmat[prov[src[seen]]][slot] + np.where(back, len(st.mats_f), 0)
        colors = None
        if st.cm != CM_NONE and cols is not None:
            Cc = _ext(cr, cols, faces)
            colors = np.stack([interpolated(Cc[:, c]) for c in range(3)], axis=1)
        cp, cs = _lit(p, nrm, mid, st.lights, st.mats, st.model, colors, st.cm)
        p64 = p.astype(np.float64)
        return _sum_and_fog(st, cp, cs, np.abs(p64[:, 2]),
                            np.sqrt((p64 * p64).sum(axis=1)))
    # flat and Gouraud: colours lit per face or vertex, their planes interpolated
    vp, vs, bp, bs, prov = _colors(st, cr, faces, vmat, P32, N32, cols, facing)
    flat = st.shading == "flat"
    if not flat:                         # flat reads the provoking rows, never new vertices
        vp, vs, bp, bs = (_ext(cr, a, faces) for a in (vp, vs, bp, bs))

    def colour(front, rear):
        if flat:                         # constant planes: the provoking row
            v = prov[src[seen]][slot]
            return np.where(back[:, None], rear[v], front[v]).astype(f32)
        out = np.empty((len(own), 3), f32)
        for c in range(3):
            out[:, c] = interpolated(front[:, c])
            if back.any():
                out[back, c] = interpolated(rear[:, c])[back]
        return out

    cp = colour(vp, bp)
    cs = colour(vs, bs) if st.secondary else np.zeros_like(cp)
    fz = fr = None
    if st.fog:                           # from the clipped positions, as the kernels
        fz = interpolated(np.abs(Pc[:, 2])).astype(np.float64)
        fr = fz
        if st.radial:
            ex = interpolated(Pc[:, 0]).astype(np.float64)
            ey = interpolated(Pc[:, 1]).astype(np.float64)
            fr = np.sqrt(ex * ex + ey * ey + fz * fz)
    return _sum_and_fog(st, cp, cs, fz, fr)


def _ext(cr, a, faces):
    """Per-vertex values extended to the vertices clipping made (``ClipResult.extend``)."""
    return cr.extend(a, faces) if len(cr.new_src) else a


def _colors(st, cr, faces, vmat, P32, N32, cols, facing):
    """Stage 1 (``pipeline._colors``): (vp, vs, bp, bs, prov), lit primary and secondary
    RGB (rows, 3) float32 of the front and back sides and the row flat shading reads for
    each input face; rows are vertices, or input faces for centroid flat shading."""
    src = cr.face_src
    use_cols = cols if st.cm != CM_NONE else None
    if st.shading == "flat" and st.flat_mode == "centroid":
        face_facing = np.zeros(len(faces), np.int8)
        face_facing[src] = facing
        which = np.flatnonzero(face_facing != 0)
        Pf, Nf, colf = _face_points(faces[which], P32, use_cols)
        mid = vmat[faces[which, 2]].astype(np.int64)
        rear = (face_facing[which] < 0) & st.two_side
        Nf[rear] = -Nf[rear]
        mid[rear] += len(st.mats_f)
        cp, cs = _lit(Pf, Nf, mid, st.lights, st.mats, st.model, colf, st.cm)
        fp = np.zeros((len(faces), 3), f32)
        fs = np.zeros((len(faces), 3), f32)
        fp[which], fs[which] = cp, cs
        return fp, fs, fp, fs, np.arange(len(faces))
    prov = faces[:, 2]
    drawn = facing != 0
    rear = drawn & (facing < 0) & st.two_side
    corners = prov[src][:, None] if st.shading == "flat" else faces[src]
    need_f = np.unique(corners[drawn & ~rear])
    need_b = np.unique(corners[rear])
    vp, vs = _light(P32, N32, vmat, use_cols, st.lights, st.mats_f, st.model, need_f, st.cm)
    bp, bs = vp, vs
    if len(need_b):
        bp, bs = _light(P32, -N32, vmat, use_cols, st.lights, st.mats_b, st.model, need_b, st.cm)
    return vp, vs, bp, bs, prov


def _light(P, N, vmat, cols, lights, mats, model, idx, cm):
    """Lit (n, 3) float32 primary and secondary colours at the vertices ``idx``, zero
    elsewhere (``pipeline._light``)."""
    vp = np.zeros((len(P), 3), f32)
    vs = np.zeros((len(P), 3), f32)
    if len(idx):
        cp, cs = _lit(P[idx], N[idx], vmat[idx], lights, mats, model,
                      None if cols is None else cols[idx], cm)
        vp[idx], vs[idx] = cp, cs
    return vp, vs


SHADE_CHUNK = 16384
"""Points lit at once: ``shade_reference``'s temporaries then stay in the CPU's caches
(300,000 Phong pixels of the default scene: 1.2 s in chunks against 2.2 s at once)."""


def _lit(P, N, mid, lights, mats, model, colors, cm):
    """``shade_reference`` in chunks of :data:`SHADE_CHUNK` points -> (n, 3) float32 twice."""
    n = len(P)
    cp = np.empty((n, 3), f32)
    cs = np.empty((n, 3), f32)
    for i in range(0, n, SHADE_CHUNK):
        j = slice(i, i + SHADE_CHUNK)
        cp[j], cs[j] = shade_reference(P[j], N[j], mid[j], lights, mats, model,
                                       colors=None if colors is None else colors[j],
                                       cm_mode=int(cm))
    return cp, cs


def _face_points(f, P, cols):
    """``shade.face_points``: the centroids (k, 3) float32 of faces ``f`` (k, 3), their
    unit geometric normals from the winding, and their mean colours (or None)."""
    third = 1.0 / 3.0
    a, b, c = P[f[:, 0]], P[f[:, 1]], P[f[:, 2]]
    Pf = (third * a + third * b + third * c).astype(f32)
    u, v = b - a, c - a
    n = np.stack([u[:, 1] * v[:, 2] - u[:, 2] * v[:, 1], u[:, 2] * v[:, 0] - u[:, 0] * v[:, 2],
                  u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]], axis=1)
    ln = np.sqrt(n[:, 0] * n[:, 0] + n[:, 1] * n[:, 1] + n[:, 2] * n[:, 2])
    Nf = np.where(ln[:, None] > 0, n / np.where(ln > 0, ln, f32(1.0))[:, None], n).astype(f32)
    colf = None
    if cols is not None:
        colf = (third * cols[f[:, 0]] + third * cols[f[:, 1]] + third * cols[f[:, 2]]).astype(f32)
    return Pf, Nf, colf


def _sum_and_fog(st, cp, cs, fz, fr):
    """``fragment.sum_and_fog`` on (k, 3) float32 colours: colour sum with the overflow
    policy, then fog or depth cue from the eye-plane distance ``fz`` and eye distance
    ``fr`` (k,) float64 -> (k, 3) float32."""
    rgb = apply_overflow(cp + cs, st.model)
    if st.fog:
        s = atmosphere_factor_reference(fz, fr, st.atm)
        rgb = apply_atmosphere_reference(rgb, s, st.atm)
    return rgb.astype(f32)
