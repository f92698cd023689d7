"""Lighting (OpenGL 2.1 section 2.14): lights, the light model and the shade model.

Materials, the other half of the lighting equation, are in :mod:`.materials`.
"""

from __future__ import annotations

import numpy as np

from .. import matrix as mx
from ..constants import (GL_AMBIENT, GL_CONSTANT_ATTENUATION, GL_DIFFUSE, GL_FLAT,
                         GL_INVALID_ENUM, GL_INVALID_VALUE, GL_LIGHT_MODEL_AMBIENT,
                         GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER,
                         GL_LIGHT_MODEL_TWO_SIDE, GL_LINEAR_ATTENUATION, GL_PHONG_WIN,
                         GL_POSITION, GL_QUADRATIC_ATTENUATION, GL_SEPARATE_SPECULAR_COLOR,
                         GL_SINGLE_COLOR, GL_SMOOTH, GL_SPECULAR, GL_SPOT_CUTOFF,
                         GL_SPOT_DIRECTION, GL_SPOT_EXPONENT)
from ..context import MAX_SPOT_EXPONENT, GLError
from .calls import enum_check, gl
from .values import finite, float_to_int_color, int_color, state_value, vec_len

__all__ = ["glGetLightfv", "glGetLightiv", "glLightModelf", "glLightModelfv", "glLightModeli",
           "glLightModeliv", "glLightf", "glLightfv", "glLighti", "glLightiv", "glShadeModel"]

f32 = np.float32


_LIGHT_VEC = {GL_AMBIENT: 4, GL_DIFFUSE: 4, GL_SPECULAR: 4, GL_POSITION: 4, GL_SPOT_DIRECTION: 3}
_LIGHT_SCALAR = (GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                 GL_QUADRATIC_ATTENUATION)


def _light(ctx, light, pname, values):
    L = ctx.light(light)
    if pname in _LIGHT_VEC:
        v = finite(np.asarray(values, np.float64).reshape(-1)[:_LIGHT_VEC[pname]]).astype(f32)
        if pname == GL_POSITION:
            new = mx.transform_point(ctx.modelview, v)
        elif pname == GL_SPOT_DIRECTION:
            new = mx.transform_direction(ctx.modelview, v)
        else:
            new = v
        new = finite(new).astype(f32)          # a NaN modelview, or one that overflows
        ctx.state_change()
        setattr(L, {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular",
                    GL_POSITION: "position", GL_SPOT_DIRECTION: "spot_direction"}[pname], new)
        return
    if pname not in _LIGHT_SCALAR:
        raise GLError(GL_INVALID_ENUM)
    x = f32(np.asarray(values, np.float64).reshape(-1)[0])
    if pname == GL_SPOT_EXPONENT:
        if not 0.0 <= x <= MAX_SPOT_EXPONENT:
            raise GLError(GL_INVALID_VALUE)
        ctx.state_change()
        L.spot_exponent = x
    elif pname == GL_SPOT_CUTOFF:
        if not ((0.0 <= x <= 90.0) or x == 180.0):
            raise GLError(GL_INVALID_VALUE)
        ctx.state_change()
        L.spot_cutoff = x
    else:
        if not x >= 0.0:
            raise GLError(GL_INVALID_VALUE)
        ctx.state_change()
        setattr(L, {GL_CONSTANT_ATTENUATION: "constant", GL_LINEAR_ATTENUATION: "linear",
                    GL_QUADRATIC_ATTENUATION: "quadratic"}[pname], x)


@gl()
def glLightfv(ctx, light, pname, params):
    """Set a light parameter. Colours (GL_AMBIENT/DIFFUSE/SPECULAR) take 4 values;
    GL_POSITION (x, y, z, w) is moved to eye space by the current modelview (w = 0:
    a directional light towards (x, y, z)); GL_SPOT_DIRECTION by its upper 3x3;
    GL_SPOT_EXPONENT in [0, 128], GL_SPOT_CUTOFF in [0, 90] or 180, attenuations >= 0."""
    pname = int(pname)
    n = _LIGHT_VEC.get(pname, 1)
    _light(ctx, int(light), pname, vec_len(pname, params, n))


@gl()
def glLightf(ctx, light, pname, param):
    """Set a single-valued light parameter (spot exponent/cutoff, attenuations)."""
    pname = int(pname)
    if pname not in _LIGHT_SCALAR:
        raise GLError(GL_INVALID_ENUM)
    _light(ctx, int(light), pname, [float(param)])


@gl()
def glLighti(ctx, light, pname, param):
    pname = int(pname)
    if pname not in _LIGHT_SCALAR:
        raise GLError(GL_INVALID_ENUM)
    _light(ctx, int(light), pname, [float(param)])


@gl()
def glLightiv(ctx, light, pname, params):
    pname = int(pname)
    n = _LIGHT_VEC.get(pname, 1)
    a = vec_len(pname, params, n)
    if pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR):
        a = int_color(a[:4])
    _light(ctx, int(light), pname, a)


@gl(compiled=False)
def glGetLightfv(ctx, light, pname):
    """A light parameter as OpenGL stores it (positions and directions in eye space)."""
    light, pname = int(light), int(pname)
    L = ctx.light(light)
    table = {GL_AMBIENT: L.ambient, GL_DIFFUSE: L.diffuse, GL_SPECULAR: L.specular,
             GL_POSITION: L.position, GL_SPOT_DIRECTION: L.spot_direction,
             GL_SPOT_EXPONENT: L.spot_exponent, GL_SPOT_CUTOFF: L.spot_cutoff,
             GL_CONSTANT_ATTENUATION: L.constant, GL_LINEAR_ATTENUATION: L.linear,
             GL_QUADRATIC_ATTENUATION: L.quadratic}
    return state_value(table, pname)


@gl(compiled=False)
def glGetLightiv(ctx, light, pname):
    v = glGetLightfv.__wrapped__(ctx, light, pname)
    if int(pname) in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR):
        return float_to_int_color(v)
    return np.rint(np.asarray(v, np.float64)).astype(np.int32) if isinstance(v, np.ndarray) \
        else np.int32(round(float(v)))


def _light_model(ctx, pname, vals):
    lm = ctx.light_model
    if pname == GL_LIGHT_MODEL_AMBIENT:
        ctx.state_change()
        lm.ambient = finite(np.asarray(vals, np.float64)[:4]).astype(f32)
    elif pname == GL_LIGHT_MODEL_TWO_SIDE:
        ctx.state_change()
        lm.two_side = bool(vals[0] != 0)
    elif pname == GL_LIGHT_MODEL_LOCAL_VIEWER:
        ctx.state_change()
        lm.local_viewer = bool(vals[0] != 0)
    elif pname == GL_LIGHT_MODEL_COLOR_CONTROL:
        v = int(vals[0])
        if v not in (GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR):
            raise GLError(GL_INVALID_ENUM)
        ctx.state_change()
        lm.color_control = v
    else:
        raise GLError(GL_INVALID_ENUM)


@gl()
def glLightModelfv(ctx, pname, params):
    """GL_LIGHT_MODEL_AMBIENT (4 values), _TWO_SIDE, _LOCAL_VIEWER, _COLOR_CONTROL."""
    pname = int(pname)
    n = 4 if pname == GL_LIGHT_MODEL_AMBIENT else 1
    _light_model(ctx, pname, vec_len(pname, params, n))


@gl()
def glLightModelf(ctx, pname, param):
    pname = int(pname)
    if pname == GL_LIGHT_MODEL_AMBIENT:
        raise GLError(GL_INVALID_ENUM)
    _light_model(ctx, pname, [param])


@gl()
def glLightModeli(ctx, pname, param):
    pname = int(pname)
    if pname == GL_LIGHT_MODEL_AMBIENT:
        raise GLError(GL_INVALID_ENUM)
    _light_model(ctx, pname, [param])


@gl()
def glLightModeliv(ctx, pname, params):
    pname = int(pname)
    n = 4 if pname == GL_LIGHT_MODEL_AMBIENT else 1
    a = vec_len(pname, params, n)
    if pname == GL_LIGHT_MODEL_AMBIENT:
        a = int_color(a[:4])
    _light_model(ctx, pname, a)


@gl(flush=True)
def glShadeModel(ctx, mode):
    """GL_FLAT (one colour per primitive, its provoking vertex's), GL_SMOOTH (Gouraud) or
    GL_PHONG_WIN (0x80EA: the lighting equation at every pixel with the interpolated,
    renormalised eye-space normal and position)."""
    enum_check(int(mode), (GL_FLAT, GL_SMOOTH, GL_PHONG_WIN))
    ctx.rs.shade_model = int(mode)
