"""Materials (OpenGL 2.1 section 2.14.2 and 2.14.3): ``glMaterial``, ``glGetMaterial`` and
``glColorMaterial``. ``glMaterial`` is allowed between glBegin and glEnd."""

from __future__ import annotations

import numpy as np

from ..constants import (GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_COLOR_INDEXES,
                         GL_DIFFUSE, GL_EMISSION, GL_FRONT, GL_FRONT_AND_BACK, GL_INVALID_ENUM,
                         GL_INVALID_VALUE, GL_SHININESS, GL_SPECULAR)
from ..context import MAX_SHININESS, GLError
from .calls import current, gl
from .values import finite, float_to_int_color, int_color, state_value, vec_len

__all__ = ["glColorMaterial", "glGetMaterialfv", "glGetMaterialiv", "glMaterialf",
           "glMaterialfv", "glMateriali", "glMaterialiv"]

f32 = np.float32


_MAT_VEC = {GL_AMBIENT: 4, GL_DIFFUSE: 4, GL_SPECULAR: 4, GL_EMISSION: 4,
            GL_AMBIENT_AND_DIFFUSE: 4, GL_SHININESS: 1, GL_COLOR_INDEXES: 3}
_FACES = (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK)


def _check_material(face, pname, vals):
    if face not in _FACES or pname not in _MAT_VEC:
        raise GLError(GL_INVALID_ENUM)
    if pname == GL_SHININESS and not 0.0 <= f32(vals[0]) <= MAX_SHININESS:
        raise GLError(GL_INVALID_VALUE)


def _material(face, pname, vals):
    ctx = current()
    face, pname = int(face), int(pname)
    try:
        _check_material(face, pname, vals)
    except GLError as e:
        if ctx.executing:
            ctx.set_error(e.code)
        return
    # inside glBegin/glEnd the change belongs to the block (compiled with it)
    if ctx.builder is None and not ctx.compile_call("glMaterialfv", (face, pname, vals)):
        return
    if pname != GL_SHININESS:
        vals = finite(np.asarray(vals, np.float64).reshape(-1))   # NaN, inf: see values.finite
    ctx.set_material(face, pname, vals)


def glMaterialfv(face, pname, params):
    """Set a material parameter of GL_FRONT, GL_BACK or GL_FRONT_AND_BACK: GL_AMBIENT,
    GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE (4 values each) or
    GL_SHININESS (one value in [0, 128]). Allowed between glBegin and glEnd."""
    pname = int(pname)
    _material(face, pname, vec_len(pname, params, _MAT_VEC.get(pname, 1)))


def glMaterialf(face, pname, param):
    """Set GL_SHININESS (the only single-valued material parameter)."""
    if int(pname) != GL_SHININESS:
        current().set_error(GL_INVALID_ENUM)
        return
    _material(face, pname, [float(param)])


def glMateriali(face, pname, param):
    glMaterialf(face, pname, float(param))


def glMaterialiv(face, pname, params):
    pname = int(pname)
    a = vec_len(pname, params, _MAT_VEC.get(pname, 1))
    if pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE):
        a = int_color(a[:4])
    _material(face, pname, a)


@gl(compiled=False)
def glGetMaterialfv(ctx, face, pname):
    """A material parameter of GL_FRONT or GL_BACK."""
    face, pname = int(face), int(pname)
    if face not in (GL_FRONT, GL_BACK):
        raise GLError(GL_INVALID_ENUM)
    m = ctx.material[0 if face == GL_FRONT else 1]
    table = {GL_AMBIENT: m.ambient, GL_DIFFUSE: m.diffuse, GL_SPECULAR: m.specular,
             GL_EMISSION: m.emission, GL_SHININESS: m.shininess,
             GL_COLOR_INDEXES: m.color_indexes}
    return state_value(table, pname)


@gl(compiled=False)
def glGetMaterialiv(ctx, face, pname):
    v = glGetMaterialfv.__wrapped__(ctx, face, pname)
    if int(pname) == GL_SHININESS:
        return np.int32(round(float(v)))
    if int(pname) == GL_COLOR_INDEXES:    # indexes, not colours: rounded half away from 0
        return (np.sign(v) * np.floor(np.abs(v) + 0.5)).astype(np.int32)
    return float_to_int_color(v)


@gl()
def glColorMaterial(ctx, face, mode):
    """Which material parameters follow the current colour while GL_COLOR_MATERIAL is on."""
    face, mode = int(face), int(mode)
    if face not in _FACES or mode not in (GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE,
                                          GL_SPECULAR, GL_EMISSION):
        raise GLError(GL_INVALID_ENUM)
    ctx.state_change()
    ctx.rs.color_material_face, ctx.rs.color_material_mode = face, mode
    ctx.track_color_material()
