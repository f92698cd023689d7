"""The ordered triangle path: every fragment of a draw, in submission order, through the ops.

The fast path (``kernels.rasterize`` -> a visibility buffer -> ``fragment.resolve``)
keeps one fragment per pixel per draw, the nearest; that is exact while a fragment
simply replaces the pixel. When the result depends on every fragment and their
order, :func:`needs_ordered` sends the draw here instead: triangle after triangle
in the order they were submitted, each covered pixel shaded from the same plane
equations (``planes.setup_planes``, set up for every drawn triangle) by
``fragment.shade_pixel``, then through ``ops.apply_faced`` (alpha test, stencil with
the back faces' state for back-facing triangles, depth, blending, masks).

Coverage is the fast path's: the same fixed-point window coordinates
(``kernels.window_coords``, 8 sub-pixel bits), bounding boxes, culling and
scissor (``kernels.setup_triangles``), the same edge functions with the top-left
rule and the same depth interpolation; ``tests/raster/test_ordered.py`` checks
that both paths give identical pictures when blending ONE, ZERO.

Rows are cut into bands run on threads: every fragment of a pixel lies in one
band, and within a band the triangles go in submission order, so each pixel sees
its fragments in order.

Per-pixel (Phong) shading lights fragments in batches, so its ordered path lists
the fragments first (:func:`list_fragments`, the same coverage and depth), gathers
their eye positions, normals and colours (:func:`gather_fragments`), lights them in
one call of ``lighting.kernels.shade_fast`` and then pushes them in order through
``fragment.fragment`` and ``ops.apply`` (:func:`apply_lit`): the fragment contract
of ``ops.py`` with a list.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from ..jit import borrowed, kernel, threaded
from . import ops
from .fragment import any_unit, fragment, quad_memo, shade_pixel
from .kernels import HALF, ONE, setup_triangles, window_coords
from .planes import plane_at, plane_y

__all__ = ["needs_ordered", "depth_only", "prepare", "draw_triangles", "list_fragments",
           "gather_fragments", "apply_lit", "BAND_ROWS"]

BAND_ROWS = 16


def needs_ordered(fs: np.ndarray, has_stencil: bool = True) -> bool:
    """Whether the per-fragment state ``fs`` (``ops.pack``) makes the result depend on every
    fragment in order, not only on the nearest one per pixel:

    - blending on (each fragment combines with what is there), or a logic op other
      than GL_COPY;
    - the alpha test on (a nearer fragment it discards must not hide a farther one);
    - the stencil test on with a stencil buffer (its ops count every fragment);
    - a colour channel masked (the fast path writes every channel);
    - depth test with writes off, or depth test off: the last fragment in order wins,
      where the visibility buffer keeps the nearest (``depth_func`` ALWAYS and NEVER
      and every other test with writes on are the fast path's).
    """
    if fs[ops.FS_BLEND] or fs[ops.FS_ALPHA_TEST]:
        return True
    if fs[ops.FS_LOGIC_OP] and fs[ops.FS_LOGIC_CODE] != ops.L_COPY:
        return True
    if has_stencil and fs[ops.FS_STENCIL_TEST]:
        return True
    if not all(fs[ops.FS_COLOR_MASK:ops.FS_COLOR_MASK + 4]):
        return True
    if not fs[ops.FS_DEPTH_TEST] or not fs[ops.FS_DEPTH_WRITE]:
        return True
    return False


def depth_only(fs: np.ndarray, has_stencil: bool = True) -> bool:
    """Whether a draw under the per-fragment state ``fs`` (``ops.pack``) changes nothing but
    the depth buffer: every colour channel masked off (blending and the logic op then
    write nothing), the alpha test off (it would need each fragment's colour) and no
    stencil test on a stencil buffer. Such a draw (a shadow map's depth pass) needs no
    lighting, no planes and no fragment colours: its depth buffer is what the fast
    path's rasterizer writes (``pipeline`` draws it there; the ordered path gives the
    same depth, every test with writes on keeping the nearest, or the last in
    submission order under ALWAYS and NOTEQUAL, which the pipeline rasterizes in
    submission order)."""
    if any(fs[ops.FS_COLOR_MASK:ops.FS_COLOR_MASK + 4]) or fs[ops.FS_ALPHA_TEST]:
        return False
    return not (has_stencil and fs[ops.FS_STENCIL_TEST])


def prepare(clip: np.ndarray, faces: np.ndarray, width: int, height: int,
            viewport: Sequence[int] | None, depth_range: tuple[float, float], cull: int,
            ccw_front: bool, scissor: Sequence[int] | None
            ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Window coordinates and per-triangle setup exactly as ``kernels.rasterize`` makes
    them: X, Y (n,) int64 fixed point, Z (n,) float64 window depth, bbox (m, 4) int32
    pixel box (x_lo, x_hi, y_lo, y_hi) inside viewport and scissor, facing (m,) int8
    (1 front, -1 back, 0 dropped)."""
    n, m = len(clip), len(faces)
    vx, vy, vw, vh = viewport
    X = np.empty(n, np.int64)
    Y = np.empty(n, np.int64)
    Z = np.empty(n, np.float64)
    inv_w = np.empty(n, np.float64)
    window_coords(clip, float(vx), float(vy), float(vw), float(vh), float(depth_range[0]),
                  float(depth_range[1]), X, Y, Z, inv_w)
    sx0, sy0 = max(0, int(vx)), max(0, int(vy))
    sx1, sy1 = min(width, int(vx + vw)), min(height, int(vy + vh))
    if scissor is not None:
        sx0, sy0 = max(sx0, scissor[0]), max(sy0, scissor[1])
        sx1, sy1 = min(sx1, scissor[0] + scissor[2]), min(sy1, scissor[1] + scissor[3])
    bbox = np.zeros((m, 4), np.int32)
    facing = np.zeros(m, np.int8)
    if m and sx1 > sx0 and sy1 > sy0:
        counts = np.empty((1, 1), np.int64)
        bad = np.empty(1, np.int64)
        setup_triangles(faces, X, Y, Z, sx0, sy0, sx1, sy1, int(cull), bool(ccw_front),
                        height + 1, 1, 1, bbox, facing, counts, bad)
    return X, Y, Z, bbox, facing


@threaded
def draw_triangles(b_lo, b_hi, order, faces, X, Y, Z, bbox, facing, top_is_ymax, offset_factor,
                   offset_units, slot, coef, ctri, flat, use_secondary, use_alpha, alpha_value,
                   overflow, atm, use_fog, radial, texels, levels, tp, fs, color, alpha, depth,
                   stencil):
    """Rasterize triangles ``order[0], order[1], ...`` (submission order) and push every
    covered pixel's fragment through ``ops.apply``.

    faces, X, Y, Z, bbox, facing : from :func:`prepare`; slot (m,) plane-table row of each
    triangle, coef/ctri and the shading arguments as ``fragment.resolve`` takes them;
    offset_factor, offset_units : glPolygonOffset's factor and units * r (window depth);
    fs : ``ops.pack``; color (H, W, 3), alpha (H, W) or (0, 0), depth (H, W), stencil
    (H, W) uint8 or (0, 0). Called as ``draw_triangles(n_bands, order, ...)``: row bands
    of BAND_ROWS rows ``b_lo <= b < b_hi`` on threads.
    """
    H = depth.shape[0]
    textured = any_unit(tp)
    use_offset = offset_factor != 0.0 or offset_units != 0.0
    # views without reference counts for the per-fragment calls (fragment.resolve says why)
    coef_v, ctri_v, atm_v = borrowed(coef), borrowed(ctri), borrowed(atm)
    texels_v, levels_v, tp_v, fs_v = borrowed(texels), borrowed(levels), borrowed(tp), borrowed(fs)
    memo = quad_memo(tp)
    memo_v = borrowed(memo)
    color_v, alpha_v, depth_v, stencil_v = (borrowed(color), borrowed(alpha), borrowed(depth),
                                            borrowed(stencil))
    for band in range(b_lo, b_hi):
        row_lo = band * BAND_ROWS
        row_hi = min(H, row_lo + BAND_ROWS) - 1
        for k in range(order.shape[0]):
            t = order[k]
            if facing[t] == 0 or bbox[t, 3] < row_lo or bbox[t, 2] > row_hi:
                continue
            i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
            ax, ay, bx, by, cx, cy = X[i0], Y[i0], X[i1], Y[i1], X[i2], Y[i2]
            za, zb, zc = Z[i0], Z[i1], Z[i2]
            area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
            if area < 0:            # counter-clockwise, as the fast path
                bx, by, cx, cy = cx, cy, bx, by
                zb, zc = zc, zb
                area = -area
            inv_area = 1.0 / area
            e0dx, e0dy = cx - bx, cy - by
            e1dx, e1dy = ax - cx, ay - cy
            e2dx, e2dy = bx - ax, by - ay
            if top_is_ymax:
                bias0 = 0 if (e0dy < 0 or (e0dy == 0 and e0dx < 0)) else -1
                bias1 = 0 if (e1dy < 0 or (e1dy == 0 and e1dx < 0)) else -1
                bias2 = 0 if (e2dy < 0 or (e2dy == 0 and e2dx < 0)) else -1
            else:
                bias0 = 0 if (e0dy < 0 or (e0dy == 0 and e0dx > 0)) else -1
                bias1 = 0 if (e1dy < 0 or (e1dy == 0 and e1dx > 0)) else -1
                bias2 = 0 if (e2dy < 0 or (e2dy == 0 and e2dx > 0)) else -1
            dzb = zb - za
            dzc = zc - za
            zoff = 0.0
            if use_offset:          # GL 2.1 eq. 3.9: m * factor + r * units
                dzdx = (dzb * (cy - ay) - dzc * (by - ay)) * inv_area * ONE
                dzdy = (dzc * (bx - ax) - dzb * (cx - ax)) * inv_area * ONE
                zoff = max(abs(dzdx), abs(dzdy)) * offset_factor + offset_units
            px_lo, px_hi = bbox[t, 0], bbox[t, 1]
            py_lo, py_hi = max(bbox[t, 2], row_lo), min(bbox[t, 3], row_hi)
            sx = px_lo * ONE + HALF
            s0, s1, s2 = e0dy * ONE, e1dy * ONE, e2dy * ONE
            q = slot[t]
            for py in range(py_lo, py_hi + 1):
                sy = py * ONE + HALF
                w0 = e0dx * (sy - by) - e0dy * (sx - bx) + bias0
                w1 = e1dx * (sy - cy) - e1dy * (sx - cx) + bias1
                w2 = e2dx * (sy - ay) - e2dy * (sx - ax) + bias2
                for px in range(px_lo, px_hi + 1):
                    if (w0 | w1 | w2) >= 0:
                        z = za + (w1 - bias1) * inv_area * dzb + (w2 - bias2) * inv_area * dzc
                        if z >= 0.0 and z <= 1.0:
                            z = min(max(z + zoff, 0.0), 1.0)
                            r, g, b, a = shade_pixel(coef_v, q, px, py, H, flat, ctri_v,
                                                     use_secondary, use_alpha, alpha_value,
                                                     overflow, atm_v, use_fog, radial, textured,
                                                     texels_v, levels_v, tp_v, memo_v)
                            ops.apply_faced(px, py, r, g, b, a, np.float32(z), facing[t] < 0,
                                            fs_v, color_v, alpha_v, depth_v, stencil_v)
                    w0 -= s0
                    w1 -= s1
                    w2 -= s2


# -- per-pixel (Phong) shading: fragments listed in order, lit in one batch, then the ops -------

@kernel
def list_fragments(order, faces, X, Y, Z, bbox, facing, top_is_ymax, offset_factor,
                   offset_units, fill, frag_xy, frag_t, frag_z):
    """The fragments of triangles ``order[0], order[1], ...`` in submission order, with the
    coverage and depth rules of :func:`draw_triangles`. Returns their number; with ``fill``
    writes pixel ``frag_xy`` (n, 2) int64, triangle ``frag_t`` (n,) int64 and window depth
    ``frag_z`` (n,) float32 (call once without ``fill`` to size them)."""
    n = 0
    use_offset = offset_factor != 0.0 or offset_units != 0.0
    for k in range(order.shape[0]):
        t = order[k]
        if facing[t] == 0:
            continue
        i0, i1, i2 = faces[t, 0], faces[t, 1], faces[t, 2]
        ax, ay, bx, by, cx, cy = X[i0], Y[i0], X[i1], Y[i1], X[i2], Y[i2]
        za, zb, zc = Z[i0], Z[i1], Z[i2]
        area = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay)
        if area < 0:
            bx, by, cx, cy = cx, cy, bx, by
            zb, zc = zc, zb
            area = -area
        inv_area = 1.0 / area
        e0dx, e0dy = cx - bx, cy - by
        e1dx, e1dy = ax - cx, ay - cy
        e2dx, e2dy = bx - ax, by - ay
        if top_is_ymax:
            bias0 = 0 if (e0dy < 0 or (e0dy == 0 and e0dx < 0)) else -1
            bias1 = 0 if (e1dy < 0 or (e1dy == 0 and e1dx < 0)) else -1
            bias2 = 0 if (e2dy < 0 or (e2dy == 0 and e2dx < 0)) else -1
        else:
            bias0 = 0 if (e0dy < 0 or (e0dy == 0 and e0dx > 0)) else -1
            bias1 = 0 if (e1dy < 0 or (e1dy == 0 and e1dx > 0)) else -1
            bias2 = 0 if (e2dy < 0 or (e2dy == 0 and e2dx > 0)) else -1
        dzb = zb - za
        dzc = zc - za
        zoff = 0.0
        if use_offset:
            dzdx = (dzb * (cy - ay) - dzc * (by - ay)) * inv_area * ONE
            dzdy = (dzc * (bx - ax) - dzb * (cx - ax)) * inv_area * ONE
            zoff = max(abs(dzdx), abs(dzdy)) * offset_factor + offset_units
        px_lo, px_hi = bbox[t, 0], bbox[t, 1]
        sx = px_lo * ONE + HALF
        s0, s1, s2 = e0dy * ONE, e1dy * ONE, e2dy * ONE
        for py in range(bbox[t, 2], bbox[t, 3] + 1):
            sy = py * ONE + HALF
            w0 = e0dx * (sy - by) - e0dy * (sx - bx) + bias0
            w1 = e1dx * (sy - cy) - e1dy * (sx - cx) + bias1
            w2 = e2dx * (sy - ay) - e2dy * (sx - ax) + bias2
            for px in range(px_lo, px_hi + 1):
                if (w0 | w1 | w2) >= 0:
                    z = za + (w1 - bias1) * inv_area * dzb + (w2 - bias2) * inv_area * dzc
                    if z >= 0.0 and z <= 1.0:
                        if fill:
                            frag_xy[n, 0] = px
                            frag_xy[n, 1] = py
                            frag_t[n] = t
                            frag_z[n] = np.float32(min(max(z + zoff, 0.0), 1.0))
                        n += 1
                w0 -= s0
                w1 -= s1
                w2 -= s2
    return n


@kernel
def gather_fragments(frag_xy, frag_t, slot, pcoef, facing, two_sided, fmat, back_offset, Pc,
                     Nc, Cc, midc, H):
    """Eye position, normal (renormalised; negated on back faces under two-sided
    lighting), colour and material row of each listed fragment, from the planes
    ``pcoef`` (k, 10, 3) of ``planes.setup_planes_phong`` (as ``planes.gather_planes``
    does for the pixels of a visibility buffer)."""
    one = np.float32(1.0)
    for k in range(frag_t.shape[0]):
        t0 = frag_t[k]
        t = slot[t0]
        xf = np.float32(frag_xy[k, 0])
        yf = plane_y(H, frag_xy[k, 1])
        inv = one / plane_at(pcoef, t, 9, xf, yf)
        nx = plane_at(pcoef, t, 3, xf, yf) * inv
        ny = plane_at(pcoef, t, 4, xf, yf) * inv
        nz = plane_at(pcoef, t, 5, xf, yf) * inv
        ln = np.float32(math.sqrt(nx * nx + ny * ny + nz * nz))
        if ln > 0:
            nx, ny, nz = nx / ln, ny / ln, nz / ln
        mid = fmat[t0]
        if two_sided and facing[t0] < 0:
            nx, ny, nz = -nx, -ny, -nz
            mid += back_offset
        Pc[k, 0] = plane_at(pcoef, t, 0, xf, yf) * inv
        Pc[k, 1] = plane_at(pcoef, t, 1, xf, yf) * inv
        Pc[k, 2] = plane_at(pcoef, t, 2, xf, yf) * inv
        Nc[k, 0], Nc[k, 1], Nc[k, 2] = nx, ny, nz
        if Cc.shape[0] > 0:
            Cc[k, 0] = plane_at(pcoef, t, 6, xf, yf) * inv
            Cc[k, 1] = plane_at(pcoef, t, 7, xf, yf) * inv
            Cc[k, 2] = plane_at(pcoef, t, 8, xf, yf) * inv
        midc[k] = mid


@kernel
def apply_lit(frag_xy, frag_z, frag_t, facing, Pc, cp, cs, alpha_value, overflow, atm, texel, tp,
              fs, color, alpha, depth, stencil):
    """The listed fragments, lit per pixel (``cp``, ``cs`` primary and secondary colour,
    ``Pc`` eye position), through ``fragment.fragment`` (texture, colour sum, fog) and
    ``ops.apply_faced`` in order (back facing where ``facing[frag_t]`` < 0). ``texel``
    (k, 4) float64: each fragment's filtered texel, combined by the environment of the
    packed texture ``tp`` ((0, 4): untextured), as ``fragment.scatter``."""
    textured = texel.shape[0] != 0
    tr = tg = tb = ta = 0.0
    for k in range(frag_z.shape[0]):
        ex, ey, ez = np.float64(Pc[k, 0]), np.float64(Pc[k, 1]), np.float64(Pc[k, 2])
        if textured:
            tr, tg, tb, ta = texel[k, 0], texel[k, 1], texel[k, 2], texel[k, 3]
        r, g, b, a = fragment(cp[k, 0], cp[k, 1], cp[k, 2], cs[k, 0], cs[k, 1], cs[k, 2],
                              alpha_value, abs(ez), math.sqrt(ex * ex + ey * ey + ez * ez),
                              overflow, atm, textured, tr, tg, tb, ta, tp)
        ops.apply_faced(frag_xy[k, 0], frag_xy[k, 1], r, g, b, a, frag_z[k],
                        facing[frag_t[k]] < 0, fs, color, alpha, depth, stencil)
