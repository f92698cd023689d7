"""GLU's projection helpers: ``gluProject``, ``gluUnProject``, ``gluUnProject4`` and
``gluErrorString``, with PyOpenGL's signatures.

The arithmetic is libGLU's (``project.c``), in float64: matrices as OpenGL stores them
(column-major, what ``glGetDoublev(GL_MODELVIEW_MATRIX)`` returns), the vector product
summed in libGLU's order, window x/y mapped through the viewport and z left in [0, 1]
(libGLU ignores glDepthRange). Omitted matrices and viewport are the current ones, as
PyOpenGL fills them in; a singular matrix or w = 0 raises ``ValueError("Projection
failed!")`` as PyOpenGL does when libGLU answers GL_FALSE.
"""

from __future__ import annotations

import numpy as np

from ..constants import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_MODELVIEW,
                         GL_NO_ERROR, GL_OUT_OF_MEMORY, GL_PROJECTION, GL_STACK_OVERFLOW,
                         GL_STACK_UNDERFLOW, GLU_INVALID_ENUM, GLU_INVALID_VALUE,
                         GLU_OUT_OF_MEMORY)
from .calls import current

__all__ = ["gluErrorString", "gluProject", "gluUnProject", "gluUnProject4"]


def _current(model, proj, view):
    if model is None or proj is None or view is None:
        ctx = current()
        if model is None:
            model = ctx.stacks[GL_MODELVIEW][-1].T      # column-major, as glGetDoublev
        if proj is None:
            proj = ctx.stacks[GL_PROJECTION][-1].T
        if view is None:
            view = ctx.rs.viewport
    m = np.asarray(model, np.float64).reshape(16)
    p = np.asarray(proj, np.float64).reshape(16)
    v = np.asarray(view, np.float64).reshape(4)
    return m, p, v


def _mult_vec(m, vin):
    """libGLU's __gluMultMatrixVecd: out[i] = sum_j in[j] * m[4 j + i], left to right."""
    return np.array([vin[0] * m[i] + vin[1] * m[4 + i] + vin[2] * m[8 + i] + vin[3] * m[12 + i]
                     for i in range(4)])


def _mult_mat(a, b):
    """libGLU's __gluMultMatricesd(a, b): r[4 i + j] = sum_k a[4 i + k] * b[4 k + j]."""
    r = np.empty(16)
    for i in range(4):
        for j in range(4):
            r[i * 4 + j] = (a[i * 4 + 0] * b[0 * 4 + j] + a[i * 4 + 1] * b[1 * 4 + j]
                            + a[i * 4 + 2] * b[2 * 4 + j] + a[i * 4 + 3] * b[3 * 4 + j])
    return r


def _invert(m):
    """The inverse of a 16-vector 4x4 matrix (None when singular)."""
    a = m.reshape(4, 4)
    if np.linalg.det(a) == 0.0:
        return None
    try:
        return np.linalg.inv(a).reshape(16)
    except np.linalg.LinAlgError:
        return None


def gluProject(objX, objY, objZ, model=None, proj=None, view=None):
    """Object coordinates to window coordinates: returns (winX, winY, winZ)."""
    m, p, v = _current(model, proj, view)
    out = _mult_vec(p, _mult_vec(m, [float(objX), float(objY), float(objZ), 1.0]))
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    out = out[:3] / out[3] * 0.5 + 0.5
    return (float(out[0] * v[2] + v[0]), float(out[1] * v[3] + v[1]), float(out[2]))


def gluUnProject(winX, winY, winZ, model=None, proj=None, view=None):
    """Window coordinates (z in [0, 1]) back to object coordinates: returns (x, y, z)."""
    m, p, v = _current(model, proj, view)
    final = _invert(_mult_mat(m, p))
    if final is None:
        raise ValueError("Projection failed!")
    vin = np.array([(float(winX) - v[0]) / v[2], (float(winY) - v[1]) / v[3], float(winZ), 1.0])
    vin[:3] = vin[:3] * 2 - 1
    out = _mult_vec(final, vin)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(float(c) for c in out[:3] / out[3])


def gluUnProject4(winX, winY, winZ, clipW, model=None, proj=None, view=None, near=0.0,
                  far=1.0):
    """gluUnProject with a clip-space w and a depth range: returns (x, y, z, w)."""
    m, p, v = _current(model, proj, view)
    final = _invert(_mult_mat(m, p))
    if final is None:
        raise ValueError("Projection failed!")
    vin = np.array([(float(winX) - v[0]) / v[2], (float(winY) - v[1]) / v[3],
                    (float(winZ) - near) / (far - near), float(clipW)])
    vin[:3] = vin[:3] * 2 - 1
    out = _mult_vec(final, vin)
    if out[3] == 0.0:
        raise ValueError("Projection failed!")
    return tuple(float(c) for c in out)


_ERRORS = {GL_NO_ERROR: b"no error", GL_INVALID_ENUM: b"invalid enumerant",
           GL_INVALID_VALUE: b"invalid value", GL_INVALID_OPERATION: b"invalid operation",
           GL_STACK_OVERFLOW: b"stack overflow", GL_STACK_UNDERFLOW: b"stack underflow",
           GL_OUT_OF_MEMORY: b"out of memory", 0x8031: b"table too large",   # GL_TABLE_TOO_LARGE
           GLU_INVALID_ENUM: b"invalid enumerant", GLU_INVALID_VALUE: b"invalid value",
           GLU_OUT_OF_MEMORY: b"out of memory",
           0x18A27: b"incompatible gl version",        # GLU_INCOMPATIBLE_GL_VERSION
           0x18A28: b"invalid operation"}              # GLU_INVALID_OPERATION


def gluErrorString(errorCode):
    """libGLU's message for a GL or GLU error code, as bytes (None for an unknown code)."""
    return _ERRORS.get(int(errorCode))
