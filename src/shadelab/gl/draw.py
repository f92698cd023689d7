"""One OpenGL draw: assembled triangles through shadelab's lighting and rasterizer.

This is where ``shadelab.gl`` meets the shared pipeline. It does OpenGL's
per-vertex work in OpenGL's order and hands everything else on:

1. ``raster.clip`` clips against the near plane (and a guard band) and
   ``raster.kernels.rasterize`` finds the covered pixels (fixed point, the
   top-left rule, the depth test);
2. the vertices that some visible pixel needs are lit, front or back side,
   by the one illumination model (``shadelab.lighting``);
3. vertices made by clipping get the *lit colours* interpolated (OpenGL lights
   before it clips), and a flat-shaded triangle keeps the colour of its
   primitive's provoking vertex whatever clipping makes of it;
4. ``raster.planes`` interpolates colour, alpha and the fog coordinate with
   llvmpipe's float32 plane equations and applies fog per pixel; for
   ``GL_PHONG_WIN`` it interpolates eye position, normal and colour, and the
   pixels are lit by ``shadelab.lighting`` in one batch.

No lighting arithmetic happens here.
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..lighting import kernels as _lk
from ..lighting.packing import CM_AMBIENT_AND_DIFFUSE, CM_DIFFUSE, CM_NONE, SEPARATE_SPECULAR
from ..raster import planes as _pl
from ..raster.clip import clip_triangles
from ..raster.kernels import rasterize
from ..raster.shade import FLAT, GOURAUD, PHONG

__all__ = ["Geometry", "DrawState", "draw", "FLAT", "GOURAUD", "PHONG"]

TOP_IS_YMAX = False
"""Which horizontal edges the top-left rule treats as top (measured against llvmpipe)."""


class Geometry:
    """Triangles ready to draw.

    P : (n, 3) float32 eye-space positions; N : (n, 3) float32 eye-space normals
    (after GL_NORMALIZE / GL_RESCALE_NORMAL); clip : (n, 4) float64 clip
    coordinates (computed in float32 as Mesa does); C : (n, 4) float32 vertex
    colours (unclamped), or (1, 4) when one colour serves all vertices and the draw
    does not read per-vertex colours; vmat : (n,) int32 material snapshot of each vertex;
    faces : (m, 3) int64; prov : (m,) int64 provoking vertex of each face;
    CV : (n,) bool, the colour is a per-vertex attribute (else the current colour
    for the whole draw, a uniform: Mesa's shaders then see the exact constant).
    """

    __slots__ = ("P", "N", "clip", "C", "vmat", "faces", "prov", "CV")

    def __init__(self, P, N, clip, C, vmat, faces, prov, CV=None):
        self.P, self.N, self.clip, self.C = P, N, clip, C
        self.vmat, self.faces, self.prov = vmat, faces, prov
        self.CV = np.ones(len(P), bool) if CV is None else CV


class DrawState:
    """Everything a draw reads besides the geometry (packed once per flush)."""

    __slots__ = ("lighting", "lights", "mats_f", "mats_b", "alpha_f", "alpha_b", "model", "atm",
                 "cm_front", "cm_back", "two_side", "shade", "viewport", "depth_range", "cull",
                 "ccw_front", "depth_test", "depth_func", "depth_write", "scissor")


@njit(cache=True)
def _needs(faces, prov, src, seen, facing, two_sided, flat, need_f, need_b):
    """Mark the vertices some visible (clipped) triangle needs lit, per side."""
    for t in range(src.shape[0]):
        if seen[t] == 0:
            continue
        s = src[t]
        back = two_sided and facing[t] < 0
        if flat:
            if back:
                need_b[prov[s]] = 1
            else:
                need_f[prov[s]] = 1
        else:
            for k in range(3):
                if back:
                    need_b[faces[s, k]] = 1
                else:
                    need_f[faces[s, k]] = 1


@njit(parallel=True, cache=True)
def _unlit(C, out):
    for i in prange(C.shape[0]):
        for c in range(3):
            out[i, c] = min(max(C[i, c], np.float32(0.0)), np.float32(1.0))


def _shade_fn():
    return getattr(_lk, "shade_fast", None) or _lk.shade


def _light(P, N, vmat, cols, cm_mode, lights, mats, model, need):
    """Lit primary and secondary colours (n, 3) of the vertices with ``need`` set, by the
    one illumination model (``shadelab.lighting``); zeros elsewhere."""
    n = len(P)
    shade = _shade_fn()
    if np.count_nonzero(need) > n // 3:          # gathering would cost more than it saves
        cp, cs = shade(P, N, vmat, lights, mats, model,
                       colors=cols if cm_mode != CM_NONE else None, cm_mode=cm_mode)
        return np.ascontiguousarray(cp, np.float32), np.ascontiguousarray(cs, np.float32)
    idx = np.flatnonzero(need)
    cp, cs = shade(P[idx], N[idx], vmat[idx], lights, mats, model,
                   colors=cols[idx] if cm_mode != CM_NONE else None, cm_mode=cm_mode)
    if len(idx) == n:
        return np.ascontiguousarray(cp, np.float32), np.ascontiguousarray(cs, np.float32)
    vp = np.zeros((n, 3), np.float32)
    vs = np.zeros((n, 3), np.float32)
    vp[idx], vs[idx] = cp, cs
    return vp, vs


def _alphas(geo, st):
    """Per-vertex alpha of the front and back sides, clamped to [0, 1]."""
    n = len(geo.P)
    ca = np.broadcast_to(np.clip(geo.C[:, 3], 0.0, 1.0).astype(np.float32), (n,))
    if not st.lighting:
        return ca, ca
    af = ca if st.cm_front in (CM_DIFFUSE, CM_AMBIENT_AND_DIFFUSE) else \
        np.clip(st.alpha_f[geo.vmat], 0.0, 1.0).astype(np.float32)
    if not st.two_side:
        return af, af
    ab = ca if st.cm_back in (CM_DIFFUSE, CM_AMBIENT_AND_DIFFUSE) else \
        np.clip(st.alpha_b[geo.vmat], 0.0, 1.0).astype(np.float32)
    return af, ab


def _ext(cr, a, faces):
    return cr.extend(a, faces) if len(cr.new_src) else a


def draw(fb, geo: Geometry, st: DrawState) -> int:
    """Draw ``geo`` into the framebuffer ``fb`` (``color`` (H, W, 3) float32,
    ``alpha`` (H, W) float32, ``vis`` VisBuffer, ``next_tri_id``). Returns the
    number of triangles rasterized."""
    H, W = fb.vis.height, fb.vis.width
    faces = geo.faces
    if len(faces) == 0:
        return 0
    cr = clip_triangles(geo.clip, faces, W, H)
    faces_c = cr.faces
    src = cr.face_src
    m = len(faces_c)
    if m == 0:
        return 0
    off = fb.next_tri_id
    if off + m >= 2 ** 31 - 1:
        fb.vis.tri.fill(-1)
        off = 0
    fb.next_tri_id = off + m
    vis, verts = rasterize(cr.clip, faces_c, W, H, viewport=st.viewport, depth_range=st.depth_range,
                           cull=st.cull, ccw_front=st.ccw_front, depth_test=st.depth_test,
                           depth_func=st.depth_func, depth_write=st.depth_write,
                           top_is_ymax=TOP_IS_YMAX, buffers=fb.vis, tri_offset=off,
                           scissor=st.scissor, barycentrics=False)   # planes interpolate
    y0, y1 = _pl.row_range(verts.Y, faces_c, H)
    seen = np.zeros(m, np.uint8)
    _pl.mark_rows(vis.tri, off, m, y0, y1, seen)
    slot = np.empty(m, np.int32)
    k = _pl.compact(seen, slot)          # plane tables for the visible triangles only
    if k == 0:
        return m
    facing = verts.facing
    vx, vy, vw, vh = st.viewport
    nc = len(cr.clip)
    xw = np.empty(nc, np.float32)
    yw = np.empty(nc, np.float32)
    oow = np.empty(nc, np.float32)
    _pl.window_f32(cr.clip, float(vx), float(vy), float(vw), float(vh), xw, yw, oow)
    two = bool(st.two_side)
    if st.shade == PHONG and st.lighting:
        _phong(fb, geo, st, cr, faces_c, src, slot, k, facing, xw, yw, oow, off, m)
        return m
    n = len(geo.P)
    flat = st.shade == FLAT
    if st.lighting:
        need_f = np.zeros(n, np.uint8)
        need_b = np.zeros(n, np.uint8)
        _needs(faces, geo.prov, src, seen, facing, two, flat, need_f, need_b)
        cols = np.ascontiguousarray(geo.C[:, :3], np.float32) if len(geo.C) == n else None
        vfp, vfs = _light(geo.P, geo.N, geo.vmat, cols, int(st.cm_front), st.lights, st.mats_f,
                          st.model, need_f)
        vbp, vbs = vfp, vfs
        if two and need_b.any():
            vbp, vbs = _light(geo.P, -geo.N, geo.vmat, cols, int(st.cm_back), st.lights,
                              st.mats_b, st.model, need_b)
    else:
        vfp = np.empty((n, 3), np.float32)
        _unlit(geo.C, vfp)
        vfs = np.zeros((n, 3), np.float32)
        vbp, vbs = vfp, vfs
    af, ab = _alphas(geo, st)
    va, ba = af[:, None], ab[:, None]
    # unlit colours from the current colour (no glColor between glBegin and glEnd, no
    # colour array) are uniforms of Mesa's shaders: the fragments see the exact constant
    if st.lighting:
        cvert = np.zeros(n, np.uint8)     # lit colours are computed per vertex: varyings
    else:
        cvert = (~geo.CV).astype(np.uint8)
    fogz = np.abs(geo.P[:, 2:3]) if st.atm[0] != 0.0 else np.zeros((n, 1), np.float32)
    if not flat:
        vfp, vfs, vbp, vbs = (_ext(cr, a, faces) for a in (vfp, vfs, vbp, vbs))
        va, ba = _ext(cr, va, faces), _ext(cr, ba, faces)
    fogz = _ext(cr, fogz, faces)
    use_secondary = bool(st.lighting and st.model[SEPARATE_SPECULAR] != 0.0)
    a_lo, a_hi = min(af.min(), ab.min()), max(af.max(), ab.max())
    use_alpha = bool(a_lo != a_hi)
    need = np.zeros(_pl.N_ATTR, np.uint8)
    need[_pl.K_PRIMARY:_pl.K_PRIMARY + 3] = 1
    need[_pl.K_W] = 1
    need[_pl.K_SECONDARY:_pl.K_SECONDARY + 3] = use_secondary
    need[_pl.K_ALPHA] = use_alpha
    need[_pl.K_FOG] = st.atm[0] != 0.0
    coef = np.empty((k, _pl.N_ATTR, 3), np.float32)
    ctri = np.empty(k, np.uint8)
    _pl.setup_planes(faces_c, src, geo.prov, slot, facing, two, flat, xw, yw, oow,
                     np.ascontiguousarray(vfp), np.ascontiguousarray(vfs),
                     np.ascontiguousarray(vbp), np.ascontiguousarray(vbs),
                     np.ascontiguousarray(va), np.ascontiguousarray(ba),
                     np.ascontiguousarray(fogz), cvert, need, coef, ctri)
    _pl.resolve_planes(vis.tri, off, slot, coef, ctri, flat, use_secondary, use_alpha,
                       np.float32(a_lo), st.atm, y0, y1, fb.color, fb.alpha)
    return m


def _phong(fb, geo, st, cr, faces_c, src, slot, nvis, facing, xw, yw, oow, off, m):
    """GL_PHONG_WIN: eye position, normal and colour interpolated per pixel (planes), the
    normal renormalised, every pixel lit by ``shadelab.lighting``; the material of each
    primitive's provoking vertex; alpha that of the first primitive."""
    faces = geo.faces
    cm = st.cm_front if st.cm_front != CM_NONE else st.cm_back
    P = np.ascontiguousarray(_ext(cr, geo.P, faces))
    N = np.ascontiguousarray(_ext(cr, geo.N, faces))
    C3 = geo.C[:, :3] if len(geo.C) == len(geo.P) else np.repeat(geo.C[:1, :3], len(geo.P), 0)
    C = np.ascontiguousarray(_ext(cr, np.ascontiguousarray(C3, np.float32), faces))
    pcoef = np.empty((nvis, 10, 3), np.float32)
    _pl.setup_planes_phong(faces_c, slot, xw, yw, oow, P, N, C, pcoef)
    H = fb.vis.height
    counts = np.empty(H, np.int64)
    _pl.count_rows(fb.vis.tri, off, m, counts)
    row_start = np.zeros(H + 1, np.int64)
    np.cumsum(counts, out=row_start[1:])
    k = int(row_start[-1])
    Pc = np.empty((k, 3), np.float32)
    Nc = np.empty((k, 3), np.float32)
    Cc = np.empty((k if cm != CM_NONE else 0, 3), np.float32)
    midc = np.empty(k, np.int32)
    fmat = np.ascontiguousarray(geo.vmat[geo.prov[src]], np.int32)
    mats = np.ascontiguousarray(np.vstack([st.mats_f, st.mats_b]))
    _pl.gather_planes(fb.vis.tri, off, slot, pcoef, facing, bool(st.two_side), fmat, len(st.mats_f),
                      row_start, Pc, Nc, Cc, midc)
    cp, cs = _shade_fn()(Pc, Nc, midc, st.lights, mats, st.model,
                         colors=Cc if cm != CM_NONE else None, cm_mode=int(cm))
    af, _ = _alphas(geo, st)
    _pl.scatter_planes(fb.vis.tri, off, m, row_start, Pc, np.ascontiguousarray(cp, np.float32),
                       np.ascontiguousarray(cs, np.float32), np.float32(af[geo.prov[0]]),
                       st.atm, fb.color, fb.alpha)
