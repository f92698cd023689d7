"""Fog (OpenGL 2.1 section 3.10): ``glFog``."""

from __future__ import annotations

import numpy as np

from ..constants import (GL_EXP, GL_EXP2, GL_FOG_COLOR, GL_FOG_COORDINATE,
                         GL_FOG_COORDINATE_SOURCE, GL_FOG_DENSITY, GL_FOG_END, GL_FOG_INDEX,
                         GL_FOG_MODE, GL_FOG_START, GL_FRAGMENT_DEPTH, GL_INVALID_ENUM,
                         GL_INVALID_VALUE, GL_LINEAR)
from ..context import GLError
from .calls import gl
from .values import clamp01, finite, int_color, vec_len

__all__ = ["glFogf", "glFogfv", "glFogi", "glFogiv"]

f32 = np.float32


def _fog(ctx, pname, vals):
    f = ctx.fog
    if pname == GL_FOG_MODE:
        v = int(vals[0])
        if v not in (GL_LINEAR, GL_EXP, GL_EXP2):
            raise GLError(GL_INVALID_ENUM)
        ctx.state_change()
        f.mode = v
    elif pname == GL_FOG_DENSITY:
        if not float(vals[0]) >= 0.0:
            raise GLError(GL_INVALID_VALUE)
        ctx.state_change()
        f.density = f32(vals[0])
    elif pname == GL_FOG_START:
        ctx.state_change()
        f.start = f32(finite(vals[0]))
    elif pname == GL_FOG_END:
        ctx.state_change()
        f.end = f32(finite(vals[0]))
    elif pname == GL_FOG_COLOR:
        ctx.state_change()
        f.color = clamp01(np.asarray(vals, np.float64)[:4]).astype(f32)
    elif pname == GL_FOG_INDEX:
        f.index = f32(vals[0])
    elif pname == GL_FOG_COORDINATE_SOURCE:
        if int(vals[0]) not in (GL_FOG_COORDINATE, GL_FRAGMENT_DEPTH):
            raise GLError(GL_INVALID_ENUM)
        ctx.state_change()
        f.coord_src = int(vals[0])
    else:
        raise GLError(GL_INVALID_ENUM)


@gl()
def glFogf(ctx, pname, param):
    """GL_FOG_MODE (GL_LINEAR, GL_EXP, GL_EXP2), GL_FOG_DENSITY (>= 0), GL_FOG_START, GL_FOG_END."""
    pname = int(pname)
    if pname == GL_FOG_COLOR:
        raise GLError(GL_INVALID_ENUM)
    _fog(ctx, pname, [param])


@gl()
def glFogi(ctx, pname, param):
    pname = int(pname)
    if pname == GL_FOG_COLOR:
        raise GLError(GL_INVALID_ENUM)
    _fog(ctx, pname, [param])


@gl()
def glFogfv(ctx, pname, params):
    pname = int(pname)
    _fog(ctx, pname, vec_len(pname, params, 4 if pname == GL_FOG_COLOR else 1))


@gl()
def glFogiv(ctx, pname, params):
    pname = int(pname)
    a = vec_len(pname, params, 4 if pname == GL_FOG_COLOR else 1)
    if pname == GL_FOG_COLOR:
        a = int_color(a[:4])
    _fog(ctx, pname, a)
