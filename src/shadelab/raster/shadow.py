"""Shadow maps: what each light sees, so that the rasterizer can shade in shadow.

``render(scene, shadows=True)`` first draws the scene's depth from every light
(a depth-only pass through the same clipper and rasterizer as the picture),
then asks, for every point it lights, whether the light's map holds something
nearer to the light than the point: if so the point is in that light's shadow,
and the light's diffuse and specular terms are multiplied by the visibility
(0 shadowed, 1 lit, a fraction with percentage-closer filtering); its ambient
term stays. That is what the ray tracer's shadow feeler does, with a depth
image in place of a ray.

The maps, per light kind (all in world space, fitted to the scene's bounds):

* directional: one orthographic map looking along the light's direction,
  covering the scene's bounding box;
* spot (cutoff up to ``SPOT_MAX_CUTOFF`` degrees): one perspective map on the
  cone's axis, its field of view the cone's;
* point, wider spots, and area lights: a cube map, six 90-degree perspective
  faces; a point is looked up in the face it projects most centrally into.

Depth bias. A point compares its distance from the light ``d`` (along the
map's axis, world units) with the map's ``d_map``: it is shadowed where
``d - b > d_map`` with ``b = t (BIAS_CONSTANT + BIAS_SLOPE (r + 1) tan(theta))``,
``t`` the size of one texel at the point (world units), ``theta`` the angle
between the surface normal and the light, ``r`` the filter radius in texels:
a constant part for the depth quantisation of a flat texel, and a slope-scaled
part for a surface tilted away from the light, whose texel spans a depth range
of about ``t tan(theta)`` (``tan`` capped at ``TAN_MAX``). Both are in texels,
so the bias shrinks as the maps grow; at the default sizes it is a few
thousandths of the scene's size, small enough that contact shadows stay
attached (no peter-panning) and large enough that lit surfaces do not shadow
themselves (no acne).

Percentage-closer filtering: ``pcf=N`` (odd, >= 1) averages the comparison
over N x N texels around the point, so that shadow edges fade over N texels.
Area lights (``RectLight``, ``DiscLight``, ``SphereLight``) are drawn as point
lights at their centre by the rasterizer; their shadows are softened by a
filter whose width follows the penumbra of a light of that size
(percentage-closer soft shadows): the mean depth ``d_b`` of the occluders in a
search window of ``AREA_SEARCH`` texels, then a penumbra of
``w = size (d - d_b) / d_b`` world units at the point, filtered over
``w / (2 t)`` texels either side (at most ``AREA_MAX_RADIUS``). It is an
approximation of the ray tracer's stratified shadow rays: the penumbra's width
is right to first order, its profile a box filter's.
"""

from __future__ import annotations

import math
import threading
from typing import TYPE_CHECKING

import numpy as np

from ..jit import kernel, threaded
from ..scene.camera import look_at, orthographic, perspective
from ..scene.lights import AmbientLight, DirectionalLight, SpotLight
from .clip import clip_triangles
from .kernels import CULL_NONE, VisBuffer, rasterize
from .transform import to_clip

if TYPE_CHECKING:                 # for the annotations only (the modules import this one)
    from ..scene.scene import Scene


__all__ = ["ShadowMaps", "build", "visibility_reference", "MAP_SIZE", "CUBE_SIZE",
           "BIAS_CONSTANT", "BIAS_SLOPE", "TAN_MAX", "SPOT_MAX_CUTOFF", "AREA_SEARCH",
           "AREA_MAX_RADIUS"]

MAP_SIZE = 1024
"""Texels per side of a directional or spot light's map."""
CUBE_SIZE = 512
"""Texels per side of each of a cube map's six faces."""
BIAS_CONSTANT = 1.0
"""Constant depth bias, in texels at the point."""
BIAS_SLOPE = 1.0
"""Slope-scaled depth bias, in texels per unit of tan(theta)."""
TAN_MAX = 100.0
"""The largest tan(theta) the slope-scaled bias uses (grazing light)."""
SPOT_MAX_CUTOFF = 70.0
"""Spots with a wider cone (degrees) get a cube map."""
AREA_SEARCH = 6
"""Half-width (texels) of the window in which area lights look for occluders."""
AREA_MAX_RADIUS = 12
"""The widest filter (half-width, texels) an area light's penumbra gets."""

# columns of ShadowMaps.info, one row per map face
(I_PERSP, I_NEAR, I_FAR, I_TEXEL, I_LX, I_LY, I_LZ, I_PCF, I_AREA, I_CUBE, I_SIZE,
 I_OFFSET) = range(12)
INFO_WIDTH = 12


class ShadowMaps:
    """The depth maps of a scene's lights, ready for :meth:`visibility`.

    depth : (sum of S_f**2,) float32 window depth of every face, one after the other,
    each S_f x S_f texels row by row (row 0 at the bottom, 1 where nothing was drawn;
    :meth:`face` gives one as an image); M : (F, 4, 4) float64, shading frame -> the
    face's clip space; info : (F, INFO_WIDTH) float64 (perspective flag, near, far,
    texel size (world units at unit distance, or absolute for orthographic maps), the
    light's position in the shading frame (its unit direction towards the light for
    directional ones), PCF half-width in texels, area-light size in world units, cube
    flag, the face's size S_f in texels, its first texel in ``depth``); face_lo :
    (L + 1,) int64, the faces of packed light ``i`` are ``face_lo[i] <= f <
    face_lo[i + 1]``. ``pass_s`` is the time the depth passes took (seconds).
    """

    def __init__(self, depth: np.ndarray, M: np.ndarray, info: np.ndarray, face_lo: np.ndarray,
                 pass_s: float = 0.0) -> None:
        self.depth, self.M, self.info, self.face_lo = depth, M, info, face_lo
        self.pass_s = pass_s

    @property
    def n_lights(self) -> int:
        return len(self.face_lo) - 1

    def face(self, f: int) -> np.ndarray:
        """(S_f, S_f) float32 depth image of face ``f`` (a view of :attr:`depth`)."""
        S, off = int(self.info[f, I_SIZE]), int(self.info[f, I_OFFSET])
        return self.depth[off:off + S * S].reshape(S, S)

    def visibility(self, P: np.ndarray, N: np.ndarray) -> np.ndarray:
        """(n, L) float32 visibility of every light at the points ``P`` with normals
        ``N`` ((n, 3) float32, shading frame): 1 lit, 0 in shadow, between with PCF."""
        P = np.require(P, np.float32, ["C", "W"])
        N = np.require(N, np.float32, ["C", "W"])
        vis = np.empty((len(P), self.n_lights), np.float32)
        if len(P):
            _visibility(len(P), P, N, self.M, self.info, self.depth, self.face_lo, vis)
        return vis


def _area_size(light) -> float:
    """The size (world units) of an area light, 0 for a point source."""
    from ..scene.shapes import DiscLight, RectLight, SphereLight
    if isinstance(light, RectLight):
        return float(max(np.linalg.norm(light.edge_u), np.linalg.norm(light.edge_v)))
    if isinstance(light, (DiscLight, SphereLight)):
        return 2.0 * float(light.radius)
    return 0.0


def _up_for(d):
    """An up vector not parallel to ``d``."""
    return (0.0, 0.0, 1.0) if abs(d[1]) > 0.9 * np.linalg.norm(d) else (0.0, 1.0, 0.0)


_CUBE = (((1, 0, 0), (0, -1, 0)), ((-1, 0, 0), (0, -1, 0)), ((0, 1, 0), (0, 0, 1)),
         ((0, -1, 0), (0, 0, -1)), ((0, 0, 1), (0, -1, 0)), ((0, 0, -1), (0, -1, 0)))


def _depth_range(lo, hi, pos):
    """Near and far distances from ``pos`` that hold the box ``lo``..``hi``."""
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])])
    far = float(np.linalg.norm(corners - pos, axis=1).max()) * 1.01
    nearest = np.clip(pos, lo, hi)
    near = float(np.linalg.norm(nearest - pos)) * 0.9
    far = max(far, 1e-6)
    return max(near, far * 1e-3), far


CUT_OUT_ALPHA = 0.5
"""A map_d cut-out casts a shadow where its opacity is above this (an alpha test)."""


def build(scene: Scene, vertices: np.ndarray, faces: np.ndarray, frame: np.ndarray, *,
          size: int = MAP_SIZE, cube_size: int = CUBE_SIZE, pcf: int = 1,
          area: bool = True, cut_outs: tuple | None = None) -> ShadowMaps:
    """Depth maps of every (non-ambient) light of ``scene``, in the order
    ``packing.pack_lights`` packs them.

    vertices : (n, 3) float64 world-space positions; faces : (m, 3) int64 (every
    face casts); frame : (4, 4) the shading frame's matrix (the view matrix: the
    rasterizer shades in eye space); size, cube_size : texels per side of a
    directional or spot map and of a cube face; pcf : odd filter width N (N x N
    texels; 1 is a hard shadow); area : soften area lights' shadows by their size;
    cut_outs : None, or (uv (n, 2), [(face mask (m,) bool, opacity Texture), ...]):
    faces whose material has a ``map_d``, drawn into the depth maps through the
    pipeline with the alpha test GREATER :data:`CUT_OUT_ALPHA` on their opacity, so
    their holes let light through.
    """
    import time
    t0 = time.perf_counter()
    size, cube_size, pcf = int(size), int(cube_size), int(pcf)
    if size < 16 or cube_size < 16:
        raise ValueError(f"shadow map size: expected >= 16 texels, got {size}, {cube_size}")
    if pcf < 1 or pcf % 2 == 0:
        raise ValueError(f"shadow_pcf: expected an odd filter width >= 1, got {pcf}")
    lights = [x for x in scene.lights if not isinstance(x, AmbientLight)]
    vertices = np.ascontiguousarray(vertices, np.float64)
    faces = np.ascontiguousarray(faces, np.int64).reshape(-1, 3)
    if len(vertices):
        lo, hi = vertices.min(axis=0), vertices.max(axis=0)
    else:
        lo = hi = np.zeros(3)
    frame = np.asarray(frame, np.float64)
    to_world = np.linalg.inv(frame)
    passes, Ms, infos, face_lo = [], [], [], [0]       # passes: (PV, S) per face
    offset = 0
    radius = pcf // 2
    for light in lights:
        rows = []            # (view, projection, info, map size)
        if isinstance(light, DirectionalLight):
            d = np.asarray(light.direction, np.float64)
            d = d / np.linalg.norm(d)
            c = 0.5 * (lo + hi)
            R = max(0.5 * float(np.linalg.norm(hi - lo)), 1e-6)
            V = look_at(c - 2.0 * R * d, c, _up_for(d))
            corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                                for z in (lo[2], hi[2])]) @ V.T
            x0, y0 = corners[:, 0].min(), corners[:, 1].min()
            x1, y1 = corners[:, 0].max(), corners[:, 1].max()
            half = 0.5 * max(x1 - x0, y1 - y0, 1e-6) * (1.0 + 4.0 / size)   # 2 texels spare
            cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
            near = max(float(-corners[:, 2].max()) - 0.01 * R, 1e-6)
            far = float(-corners[:, 2].min()) + 0.01 * R
            proj = orthographic(cx - half, cx + half, cy - half, cy + half, near, far)
            rows.append((V, proj, (0.0, near, far, 2.0 * half / size), size, -d, False))
        else:
            pos = np.asarray(light.position, np.float64)
            near, far = _depth_range(lo, hi, pos)
            if isinstance(light, SpotLight) and light.cutoff <= SPOT_MAX_CUTOFF:
                d = np.asarray(light.direction, np.float64)
                d = d / np.linalg.norm(d)
                # the cone's half-angle, with a texel to spare for the filter
                t = math.tan(math.radians(light.cutoff)) * (1.0 + 2.0 * (radius + 2) / size)
                fov = 2.0 * math.degrees(math.atan(t))
                V = look_at(pos, pos + d, _up_for(d))
                rows.append((V, perspective(fov, 1.0, near, far),
                             (1.0, near, far, 2.0 * t / size), size, pos, False))
            else:
                # 90 degrees and a margin for the filter taps near a face's edge
                spare = radius + (AREA_MAX_RADIUS if area and _area_size(light) > 0 else 0) + 2
                t = cube_size / max(cube_size - 2.0 * spare, 1.0)
                fov = 2.0 * math.degrees(math.atan(t))
                for axis, up in _CUBE:
                    V = look_at(pos, pos + np.asarray(axis, np.float64), up)
                    rows.append((V, perspective(fov, 1.0, near, far),
                                 (1.0, near, far, 2.0 * t / cube_size), cube_size, pos, True))
        a = _area_size(light) if area else 0.0
        for V, proj, (persp, near, far, texel), S, where, cube in rows:
            PV = proj @ V
            passes.append((PV, S))
            Ms.append(PV @ to_world)
            info = np.zeros(INFO_WIDTH)
            info[I_PERSP], info[I_NEAR], info[I_FAR], info[I_TEXEL] = persp, near, far, texel
            if persp:       # the light's position in the shading frame
                info[I_LX:I_LZ + 1] = frame[:3, :3] @ where + frame[:3, 3]
            else:           # the unit vector towards the light
                info[I_LX:I_LZ + 1] = frame[:3, :3] @ where
            info[I_PCF], info[I_AREA], info[I_CUBE], info[I_SIZE] = radius, a, float(cube), S
            info[I_OFFSET] = offset
            offset += S * S
            infos.append(info)
        face_lo.append(len(passes))
    # every face drawn straight into its part of one buffer (cleared by the pass), the
    # triangle ids into one scratch buffer: no (F, S, S) buffer of ones, no copies
    depth = np.empty(max(offset, 1), np.float32)
    depth[offset:] = 1.0
    tri = _scratch(max([S * S for _, S in passes], default=0))
    for (PV, S), info in zip(passes, infos):
        off = int(info[I_OFFSET])
        _depth_pass(PV, vertices, faces, S, cut_outs, depth[off:off + S * S].reshape(S, S),
                    tri[:S * S].reshape(S, S))
    M = np.ascontiguousarray(np.array(Ms).reshape(-1, 4, 4), np.float64)
    info = np.ascontiguousarray(np.array(infos).reshape(-1, INFO_WIDTH), np.float64)
    return ShadowMaps(depth, M, info, np.asarray(face_lo, np.int64),
                      time.perf_counter() - t0)


_SCRATCH = threading.local()


def _scratch(n):
    """(n,) int32 scratch kept per thread between renders (the depth passes' triangle
    ids, which nothing reads: a new buffer would cost its page faults every frame)."""
    a = getattr(_SCRATCH, "tri", None)
    if a is None or len(a) < n:
        a = _SCRATCH.tri = np.empty(n, np.int32)
    return a


def _depth_pass(PV, vertices, faces, S, cut_outs, depth, tri):
    """Into ``depth`` (S, S) float32: the window depth of the triangles seen through
    ``PV`` (world -> clip), through the pipeline's clipper and rasterizer (no
    shading), 1 where none is; the faces of ``cut_outs`` (see :func:`build`)
    alpha-tested on their opacity. ``tri`` (S, S) int32: scratch for the triangle ids."""
    # cleared; the ids are read only by the cut-out faces' draw (its fragments' owners)
    vis = VisBuffer(S, S, depth=depth, tri=tri, ids=cut_outs is not None)
    if len(faces) == 0:
        return
    clip = to_clip(PV, vertices)
    solid = faces
    if cut_outs is not None:
        any_cut = np.zeros(len(faces), bool)
        for mask, _ in cut_outs[1]:
            any_cut |= mask
        solid = faces[~any_cut]
    cr = clip_triangles(clip, solid, S, S) if len(solid) else None
    if cr is not None and len(cr.faces):
        rasterize(cr.clip, cr.faces, S, S, cull=CULL_NONE, barycentrics=False, buffers=vis)
    if cut_outs is not None:
        _cut_out_depth(clip, faces, S, cut_outs, vis)


def _cut_out_depth(clip, faces, S, cut_outs, vis):
    """The cut-out faces drawn into the depth map ``vis`` (a VisBuffer): unlit, their
    opacity the texture's alpha, the alpha test discarding the holes."""
    from ..lighting.packing import pack_atmosphere, pack_model
    from ..scene.lightmodel import LightModel
    from ..texture.image import pack
    from . import ops
    from .pipeline import GOURAUD, DrawState, Framebuffer, Geometry, draw

    fb = Framebuffer(S, S, alpha=False)
    fb.vis = vis
    uv, groups = cut_outs
    n = len(clip)
    T = np.zeros((n, 4), np.float32)
    T[:, :2] = uv
    T[:, 3] = 1.0
    zero = np.zeros((n, 3), np.float32)
    st = DrawState(lighting=False, shade=GOURAUD, model=pack_model(LightModel()),
                   atm=pack_atmosphere(None),
                   ops=ops.pack(alpha_test=True, alpha_func=ops.GREATER, alpha_ref=CUT_OUT_ALPHA,
                                color_mask=(False, False, False, False)))
    for mask, tex in groups:
        fc = faces[mask]
        if not len(fc):
            continue
        st.texture = pack(tex, "MODULATE")
        draw(fb, Geometry(zero, zero, clip, np.ones((1, 4), np.float32), np.zeros(n, np.int32),
                          fc, fc[:, 2].copy(), T=T), st)


# -- the lookup: a kernel and its readable twin ---------------------------------------------------

@threaded
def _visibility(lo, hi, P, N, M, info, depth, face_lo, vis):
    """Rows ``lo <= i < hi`` of :meth:`ShadowMaps.visibility` (see the module for the
    comparison, the bias and the filters). ``_visibility(n, P, ...)`` on threads."""
    L = face_lo.shape[0] - 1
    for i in range(lo, hi):
        px, py, pz = np.float64(P[i, 0]), np.float64(P[i, 1]), np.float64(P[i, 2])
        nx, ny, nz = np.float64(N[i, 0]), np.float64(N[i, 1]), np.float64(N[i, 2])
        nl = math.sqrt(nx * nx + ny * ny + nz * nz)
        if nl > 0.0:
            nx, ny, nz = nx / nl, ny / nl, nz / nl
        for li in range(L):
            f0, f1 = face_lo[li], face_lo[li + 1]
            v = 1.0
            # the face the point projects most centrally into
            best = -1
            best_m = 1.0
            bx = by = bw = 0.0
            for f in range(f0, f1):
                cx = M[f, 0, 0] * px + M[f, 0, 1] * py + M[f, 0, 2] * pz + M[f, 0, 3]
                cy = M[f, 1, 0] * px + M[f, 1, 1] * py + M[f, 1, 2] * pz + M[f, 1, 3]
                cw = M[f, 3, 0] * px + M[f, 3, 1] * py + M[f, 3, 2] * pz + M[f, 3, 3]
                if cw <= 0.0:
                    continue
                m = max(abs(cx), abs(cy)) / cw
                if m <= best_m:
                    best, best_m, bx, by, bw = f, m, cx / cw, cy / cw, cw
            if best >= 0:
                v = _lookup(best, bx, by, bw, px, py, pz, nx, ny, nz, M, info, depth)
            vis[i, li] = v


@kernel(inline=True)
def _linear(zw, persp, near, far):
    """A window depth of a map -> distance along its axis (world units)."""
    ndc = 2.0 * zw - 1.0
    if persp:
        return 2.0 * far * near / ((far + near) - ndc * (far - near))
    return 0.5 * (ndc * (far - near) + far + near)


@kernel(inline="llvm")
def _lookup(f, xn, yn, w, px, py, pz, nx, ny, nz, M, info, depth):
    """Visibility of one light's face ``f`` at a point whose normalised map
    coordinates are (xn, yn) and clip w is ``w`` (``visibility_reference`` runs its
    Python source)."""
    persp = info[f, I_PERSP] != 0.0
    near, far, texel = info[f, I_NEAR], info[f, I_FAR], info[f, I_TEXEL]
    S = int(info[f, I_SIZE])
    off = int(info[f, I_OFFSET])
    if persp:
        d = w                                   # clip w is the distance along the axis
        lx, ly, lz = info[f, I_LX] - px, info[f, I_LY] - py, info[f, I_LZ] - pz
        ll = math.sqrt(lx * lx + ly * ly + lz * lz)
        if ll > 0.0:
            lx, ly, lz = lx / ll, ly / ll, lz / ll
        t = texel * d
    else:
        zc = M[f, 2, 0] * px + M[f, 2, 1] * py + M[f, 2, 2] * pz + M[f, 2, 3]
        d = 0.5 * (zc * (far - near) + far + near)
        lx, ly, lz = info[f, I_LX], info[f, I_LY], info[f, I_LZ]
        t = texel
    c = abs(nx * lx + ny * ly + nz * lz)
    tan_t = TAN_MAX
    if c > 0.0:
        tan_t = min(math.sqrt(max(1.0 - c * c, 0.0)) / c, TAN_MAX)
    xs = (xn + 1.0) * 0.5 * S
    ys = (yn + 1.0) * 0.5 * S
    ix = min(max(int(math.floor(xs)), 0), S - 1)
    iy = min(max(int(math.floor(ys)), 0), S - 1)
    r = int(info[f, I_PCF])
    size = info[f, I_AREA]
    if size > 0.0:
        # percentage-closer soft shadows: the occluders' mean depth sets the width
        b = t * (BIAS_CONSTANT + BIAS_SLOPE * (AREA_SEARCH + 1) * tan_t)
        total = 0.0
        count = 0
        for dy in range(-AREA_SEARCH, AREA_SEARCH + 1):
            yy = min(max(iy + dy, 0), S - 1)
            for dx in range(-AREA_SEARCH, AREA_SEARCH + 1):
                xx = min(max(ix + dx, 0), S - 1)
                dm = _linear(np.float64(depth[off + yy * S + xx]), persp, near, far)
                if d - b > dm:
                    total += dm
                    count += 1
        if count == 0:
            return 1.0
        d_b = total / count
        w_pen = size * (d - d_b) / max(d_b, 1e-12)
        r = max(r, min(int(0.5 * w_pen / t + 0.5), AREA_MAX_RADIUS))
    b = t * (BIAS_CONSTANT + BIAS_SLOPE * (r + 1) * tan_t)
    lit = 0
    for dy in range(-r, r + 1):
        yy = min(max(iy + dy, 0), S - 1)
        for dx in range(-r, r + 1):
            xx = min(max(ix + dx, 0), S - 1)
            dm = _linear(np.float64(depth[off + yy * S + xx]), persp, near, far)
            if d - b <= dm:
                lit += 1
    return lit / ((2 * r + 1) * (2 * r + 1))


def visibility_reference(maps: ShadowMaps, P: np.ndarray, N: np.ndarray) -> np.ndarray:
    """Readable twin of :meth:`ShadowMaps.visibility`: a Python loop over points
    and lights, the face chosen with NumPy, the lookup in plain Python."""
    P = np.asarray(P, np.float64)
    N = np.asarray(N, np.float64)
    out = np.ones((len(P), maps.n_lights), np.float32)
    for i in range(len(P)):
        n = N[i] / (np.linalg.norm(N[i]) or 1.0)
        for li in range(maps.n_lights):
            f0, f1 = maps.face_lo[li], maps.face_lo[li + 1]
            if f0 == f1:
                continue
            clip = maps.M[f0:f1] @ np.append(P[i], 1.0)
            w = clip[:, 3]
            ok = w > 0
            if not ok.any():
                continue
            m = np.where(ok, np.maximum(abs(clip[:, 0]), abs(clip[:, 1])) / np.where(ok, w, 1), 9)
            k = int(np.flatnonzero(m == m.min())[-1])   # the kernel keeps the last of ties
            if m[k] > 1.0:
                continue
            f = f0 + k
            out[i, li] = _lookup.py_func(f, clip[k, 0] / w[k], clip[k, 1] / w[k], w[k], *P[i], *n,
                                    maps.M, maps.info, maps.depth)
    return out
