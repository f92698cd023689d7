"""Texture coordinate generation (OpenGL 2.1 section 2.11.4): ``glTexGen*``, ``glGetTexGen*``.

``glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR)`` picks how a coordinate
is generated (GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP for s and t,
GL_REFLECTION_MAP and GL_NORMAL_MAP for s, t and r); ``glTexGenfv(GL_S,
GL_OBJECT_PLANE, p)`` / ``GL_EYE_PLANE`` set its planes (an eye plane is stored
as p M^-1, M the modelview at the call); ``glEnable(GL_TEXTURE_GEN_S)`` turns it
on. The maths is in ``shadelab.gl.texgen``.
"""

from __future__ import annotations

import numpy as np

from .. import matrix as mx
from ..constants import (GL_EYE_PLANE, GL_INVALID_ENUM, GL_NORMAL_MAP, GL_OBJECT_PLANE, GL_Q,
                         GL_R, GL_REFLECTION_MAP, GL_S, GL_SPHERE_MAP, GL_T, GL_TEXTURE_GEN_MODE)
from ..context import GLError
from ..texgen import MODES
from .calls import gl
from .values import vec_len

__all__ = ["glGetTexGendv", "glGetTexGenfv", "glGetTexGeniv", "glTexGend", "glTexGendv",
           "glTexGenf", "glTexGenfv", "glTexGeni", "glTexGeniv"]

_COORDS = {GL_S: 0, GL_T: 1, GL_R: 2, GL_Q: 3}


def _coord(coord):
    i = _COORDS.get(int(coord))
    if i is None:
        raise GLError(GL_INVALID_ENUM)
    return i


def _set(ctx, coord, pname, values, vector):
    i = _coord(coord)
    pname = int(pname)
    gen = ctx.active_texgen()
    if pname == GL_TEXTURE_GEN_MODE:
        v = np.asarray(values, np.float64).reshape(-1)
        mode = int(v[0])
        if mode != v[0] or mode not in MODES:
            raise GLError(GL_INVALID_ENUM)
        if mode == GL_SPHERE_MAP and i >= 2:                 # s and t only
            raise GLError(GL_INVALID_ENUM)
        if mode in (GL_REFLECTION_MAP, GL_NORMAL_MAP) and i == 3:
            raise GLError(GL_INVALID_ENUM)
        gen.mode[i] = mode
        return
    if not vector or pname not in (GL_OBJECT_PLANE, GL_EYE_PLANE):
        raise GLError(GL_INVALID_ENUM)
    p = vec_len(pname, values, 4)[:4]
    if pname == GL_OBJECT_PLANE:
        gen.object_plane[i] = p.astype(np.float32)
    else:                              # eye coordinates: p M^-1, M the modelview now
        gen.eye_plane[i] = (p @ mx.inverse(ctx.modelview).astype(np.float64)).astype(
            np.float32)


@gl()
def glTexGeni(ctx, coord, pname, param):
    """GL_S/T/R/Q, GL_TEXTURE_GEN_MODE: GL_OBJECT_LINEAR, GL_EYE_LINEAR, GL_SPHERE_MAP
    (s, t), GL_REFLECTION_MAP or GL_NORMAL_MAP (s, t, r); GL_INVALID_ENUM otherwise."""
    _set(ctx, coord, pname, [param], False)


@gl()
def glTexGenf(ctx, coord, pname, param):
    _set(ctx, coord, pname, [param], False)


@gl()
def glTexGend(ctx, coord, pname, param):
    _set(ctx, coord, pname, [param], False)


@gl()
def glTexGeniv(ctx, coord, pname, params):
    """As glTexGeni, and GL_OBJECT_PLANE / GL_EYE_PLANE: 4 numbers (p1, p2, p3, p4)."""
    _set(ctx, coord, pname, np.asarray(params, np.float64).reshape(-1), True)


@gl()
def glTexGenfv(ctx, coord, pname, params):
    """As glTexGeniv: GL_OBJECT_PLANE in object coordinates, GL_EYE_PLANE stored in eye
    coordinates by the inverse of the current modelview."""
    _set(ctx, coord, pname, np.asarray(params, np.float64).reshape(-1), True)


@gl()
def glTexGendv(ctx, coord, pname, params):
    _set(ctx, coord, pname, np.asarray(params, np.float64).reshape(-1), True)


def _get(ctx, coord, pname):
    i = _coord(coord)
    pname = int(pname)
    gen = ctx.active_texgen()
    if pname == GL_TEXTURE_GEN_MODE:
        return gen.mode[i], False
    if pname == GL_OBJECT_PLANE:
        return gen.object_plane[i].astype(np.float64), True
    if pname == GL_EYE_PLANE:
        return gen.eye_plane[i].astype(np.float64), True
    raise GLError(GL_INVALID_ENUM)


@gl(compiled=False)
def glGetTexGeniv(ctx, coord, pname):
    """The mode (an int32) or a plane ((4,) int32, rounded) of coordinate ``coord``."""
    v, vec = _get(ctx, coord, pname)
    return np.rint(v).astype(np.int32) if vec else np.int32(v)


@gl(compiled=False)
def glGetTexGenfv(ctx, coord, pname):
    """The mode or a plane ((4,) float32; the eye plane as stored, in eye coordinates)."""
    v, vec = _get(ctx, coord, pname)
    return v.astype(np.float32) if vec else np.float32(v)


@gl(compiled=False)
def glGetTexGendv(ctx, coord, pname):
    v, vec = _get(ctx, coord, pname)
    return v if vec else np.float64(v)
