"""The current raster position (OpenGL 2.1 section 2.13): ``glRasterPos*`` and ``glWindowPos*``.

``glRasterPos`` treats its point as a vertex: the modelview and projection
matrices transform it, the one illumination model lights it when lighting is
on (with the current normal and material), the texture matrix transforms the
current texture coordinates, and the point is tested against the clip volume:
outside it the raster position becomes invalid, and ``glDrawPixels``,
``glBitmap`` and ``glCopyPixels`` then draw nothing. ``glWindowPos`` sets
window coordinates directly, with the current colour, always valid.
The state is ``Context.raster_pos`` (:class:`shadelab.gl.state.RasterPos`).
"""

from __future__ import annotations

import math

import numpy as np

from ...lighting.packing import M_ALPHA
from ...raster.pipeline import shade_finite
from .. import matrix as mx
from ..constants import (
    GL_CURRENT_RASTER_COLOR,
    GL_CURRENT_RASTER_DISTANCE,
    GL_CURRENT_RASTER_INDEX,
    GL_CURRENT_RASTER_POSITION,
    GL_CURRENT_RASTER_POSITION_VALID,
    GL_CURRENT_RASTER_SECONDARY_COLOR,
    GL_CURRENT_RASTER_TEXTURE_COORDS,
    GL_LIGHTING,
    GL_NORMALIZE,
    GL_RESCALE_NORMAL,
)
from .calls import gl
from .selection import select_raster_pos

f32 = np.float32

__all__ = []        # the glRasterPos / glWindowPos variants, made below


def _pos(ctx, x, y, z, w):
    """glRasterPos4: transform, light and clip the point (x, y, z, w) object coordinates."""
    rp = ctx.raster_pos
    v = np.array([x, y, z, w], f32).astype(np.float64)
    mv = ctx.modelview.astype(np.float64)
    eye = (mv @ v).astype(f32)
    clip = (mx.matmul(ctx.projection, ctx.modelview).astype(np.float64) @ v).astype(f32)
    cw = clip[3]
    # the clip volume -w <= x, y, z <= w and the enabled user clip planes (clip space)
    planes = ctx.user_clip_planes()
    if not bool(np.all(np.abs(clip[:3]) <= cw)) or cw <= 0 or (
            planes is not None and not bool(np.all(planes @ clip.astype(np.float64) >= 0))):
        rp.valid = False
        return
    ndc = clip[:3].astype(np.float64) / float(cw)
    vx, vy, vw, vh = ctx.rs.viewport
    n, f = ctx.rs.depth_range
    rp.window = np.array([vx + (ndc[0] + 1.0) * 0.5 * vw, vy + (ndc[1] + 1.0) * 0.5 * vh,
                          n + (ndc[2] + 1.0) * 0.5 * (f - n), cw], f32)
    rp.valid = True
    select_raster_pos(ctx)                 # GL_SELECT: a valid raster position is a hit
    # the distance of the eye coordinates (x_e, y_e, z_e), not divided by w_e (as Mesa)
    rp.distance = f32(math.sqrt(float(eye[:3].astype(np.float64) @ eye[:3])))
    e = eye[:3].astype(np.float64) / (float(eye[3]) if eye[3] not in (0.0, 1.0) else 1.0)
    if ctx.enabled[GL_LIGHTING]:
        rp.color, rp.secondary = _lit(ctx, ctx.draw_state(), e)
    else:
        rp.color = np.clip(ctx.current_color, 0.0, 1.0).astype(f32)
        rp.secondary = np.array([0, 0, 0, 1], f32)
    tm = ctx.unit(0).stack[-1].astype(np.float64)            # glTexCoord's unit
    rp.texcoord = (tm @ ctx.current_texcoord.astype(np.float64)).astype(f32)


def _lit(ctx, st, eye):
    """(primary, secondary) RGBA of the raster position lit with the front material."""
    inv = mx.inverse(ctx.modelview).astype(np.float64)
    N = inv[:3, :3].T @ ctx.current_normal.astype(np.float64)
    if ctx.enabled[GL_NORMALIZE]:
        ln = math.sqrt(float(N @ N))
        N = N / ln if ln > 0 else N
    elif ctx.enabled[GL_RESCALE_NORMAL]:
        s = math.sqrt(inv[2, 0] ** 2 + inv[2, 1] ** 2 + inv[2, 2] ** 2)
        N = N / s if s > 0 else N
    cp, cs = shade_finite(eye[None].astype(f32), N[None].astype(f32), np.zeros(1, np.int32),
                          st.lights, st.mats_f, st.model)
    alpha = f32(np.clip(st.mats_f[0, M_ALPHA], 0.0, 1.0))
    prim = np.append(np.clip(cp[0], 0.0, 1.0), alpha).astype(f32)
    sec = np.append(np.clip(cs[0], 0.0, 1.0), 1.0).astype(f32)
    return prim, sec


def _window_pos(ctx, x, y, z):
    """glWindowPos3: window coordinates as given, depth mapped by the depth range
    (section 2.13: z <= 0 gives n, z >= 1 gives f)."""
    rp = ctx.raster_pos
    n, f = ctx.rs.depth_range
    zc = min(max(float(z), 0.0), 1.0)
    rp.window = np.array([x, y, n + zc * (f - n), 1.0], f32)
    rp.valid = True
    rp.color = np.clip(ctx.current_color, 0.0, 1.0).astype(f32)
    rp.secondary = np.array([0, 0, 0, 1], f32)
    rp.texcoord = ctx.current_texcoord.astype(f32).copy()
    rp.distance = f32(0)       # GL_FOG_COORD_SRC is GL_FRAGMENT_DEPTH


@gl(flush=True)
def glRasterPos4d(ctx, x, y, z, w):
    """Set the raster position from object coordinates (x, y, z, w)."""
    _pos(ctx, float(x), float(y), float(z), float(w))


@gl(flush=True)
def glWindowPos3d(ctx, x, y, z):
    """Set the raster position to window coordinates (x, y) and depth z in [0, 1]."""
    _window_pos(ctx, float(x), float(y), float(z))


def _make_variants():
    g = globals()
    for n in (2, 3, 4):
        pad = (0.0, 1.0)[n - 2:]
        for t in ("s", "i", "f", "d"):
            def f(*a, _n=n, _pad=pad, _name=f"glRasterPos{n}{t}"):
                if len(a) != _n:
                    raise TypeError(f"{_name}: expected {_n} coordinates, got {len(a)}")
                glRasterPos4d(*(tuple(f32(c) if _name[-1] == "f" else c for c in a) + _pad))

            def fv(v, _n=n, _pad=pad, _name=f"glRasterPos{n}{t}v"):
                a = np.asarray(v, np.float64).reshape(-1)
                if a.size < _n:
                    raise ValueError(f"{_name}: expected {_n} coordinates, got {a.size}")
                glRasterPos4d(*(tuple(a[:_n].tolist()) + _pad))
            for fn, name in ((f, f"glRasterPos{n}{t}"), (fv, f"glRasterPos{n}{t}v")):
                if name == "glRasterPos4d":
                    continue
                fn.__name__ = fn.__qualname__ = name
                fn.__doc__ = f"glRasterPos with {n} coordinates (see glRasterPos4d)."
                g[name] = fn
                __all__.append(name)
    __all__.append("glRasterPos4d")
    for n in (2, 3):
        for t in ("s", "i", "f", "d"):
            def w(*a, _n=n, _name=f"glWindowPos{n}{t}"):
                if len(a) != _n:
                    raise TypeError(f"{_name}: expected {_n} coordinates, got {len(a)}")
                glWindowPos3d(*(tuple(a) + (0.0,) * (3 - _n)))

            def wv(v, _n=n, _name=f"glWindowPos{n}{t}v"):
                a = np.asarray(v, np.float64).reshape(-1)
                if a.size < _n:
                    raise ValueError(f"{_name}: expected {_n} coordinates, got {a.size}")
                glWindowPos3d(*(tuple(a[:_n].tolist()) + (0.0,) * (3 - _n)))
            for fn, name in ((w, f"glWindowPos{n}{t}"), (wv, f"glWindowPos{n}{t}v")):
                if name == "glWindowPos3d":
                    continue
                fn.__name__ = fn.__qualname__ = name
                fn.__doc__ = f"glWindowPos with {n} coordinates (see glWindowPos3d)."
                g[name] = fn
                __all__.append(name)
    __all__.append("glWindowPos3d")


_make_variants()


def raster_queries(ctx):
    """The raster position's state values for ``glGet*`` (table 6.5)."""
    rp = ctx.raster_pos
    return {GL_CURRENT_RASTER_POSITION: tuple(rp.window.tolist()),
            GL_CURRENT_RASTER_POSITION_VALID: float(rp.valid),
            GL_CURRENT_RASTER_COLOR: tuple(rp.color.tolist()),
            GL_CURRENT_RASTER_SECONDARY_COLOR: tuple(rp.secondary.tolist()),
            GL_CURRENT_RASTER_TEXTURE_COORDS: tuple(rp.texcoord.tolist()),
            GL_CURRENT_RASTER_DISTANCE: float(rp.distance),
            GL_CURRENT_RASTER_INDEX: float(rp.index)}
