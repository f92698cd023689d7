"""Matrices (OpenGL 2.1 section 2.11.2) and the GLU helpers that build them."""

from __future__ import annotations

import numpy as np

from .. import matrix as mx
from ..constants import GL_INVALID_VALUE, GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE
from ..context import GLError
from .calls import enum_check, gl

__all__ = ["glFrustum", "glLoadIdentity", "glLoadMatrixd", "glLoadMatrixf",
           "glLoadTransposeMatrixd", "glLoadTransposeMatrixf", "glMatrixMode", "glMultMatrixd",
           "glMultMatrixf", "glMultTransposeMatrixd", "glMultTransposeMatrixf", "glOrtho",
           "glPopMatrix", "glPushMatrix", "glRotated", "glRotatef", "glScaled", "glScalef",
           "glTranslated", "glTranslatef", "gluLookAt", "gluOrtho2D", "gluPerspective"]

f32 = np.float32


@gl()
def glMatrixMode(ctx, mode):
    enum_check(mode, (GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE))
    ctx.matrix_mode = int(mode)


@gl()
def glLoadIdentity(ctx):
    ctx.matrix = mx.IDENTITY.copy()


def _matrix_arg(m):
    a = np.asarray(m, dtype=np.float64).reshape(-1)
    if a.size < 16:
        raise ValueError(f"expected 16 matrix entries, got {a.size}")
    return a[:16].astype(f32).reshape(4, 4).T      # OpenGL's column-major -> M[row, col]


@gl()
def glLoadMatrixf(ctx, m):
    """Replace the current matrix by ``m`` (16 numbers, column-major as OpenGL)."""
    ctx.matrix = _matrix_arg(m)


@gl()
def glLoadMatrixd(ctx, m):
    ctx.matrix = _matrix_arg(m)


@gl()
def glMultMatrixf(ctx, m):
    """Multiply the current matrix on the right by ``m`` (column-major)."""
    ctx.matrix = mx.matmul(ctx.matrix, _matrix_arg(m))


@gl()
def glMultMatrixd(ctx, m):
    ctx.matrix = mx.matmul(ctx.matrix, _matrix_arg(m))


@gl()
def glLoadTransposeMatrixf(ctx, m):
    ctx.matrix = _matrix_arg(m).T


@gl()
def glMultTransposeMatrixf(ctx, m):
    ctx.matrix = mx.matmul(ctx.matrix, _matrix_arg(m).T)


glLoadTransposeMatrixd = glLoadTransposeMatrixf
glMultTransposeMatrixd = glMultTransposeMatrixf


@gl()
def glPushMatrix(ctx):
    ctx.push_matrix()


@gl()
def glPopMatrix(ctx):
    ctx.pop_matrix()


@gl()
def glTranslatef(ctx, x, y, z):
    ctx.matrix = mx.translate(ctx.matrix, x, y, z)


@gl()
def glTranslated(ctx, x, y, z):
    ctx.matrix = mx.translate(ctx.matrix, x, y, z)


@gl()
def glScalef(ctx, x, y, z):
    ctx.matrix = mx.scale(ctx.matrix, x, y, z)


@gl()
def glScaled(ctx, x, y, z):
    ctx.matrix = mx.scale(ctx.matrix, x, y, z)


@gl()
def glRotatef(ctx, angle, x, y, z):
    """Rotate by ``angle`` degrees about the axis (x, y, z), counter-clockwise seen from its tip."""
    if f32(angle) == 0:
        return
    r = mx.rotation(angle, x, y, z)
    if r is not None:
        ctx.matrix = mx.matmul(ctx.matrix, r)


@gl()
def glRotated(ctx, angle, x, y, z):
    if f32(angle) == 0:
        return
    r = mx.rotation(angle, x, y, z)
    if r is not None:
        ctx.matrix = mx.matmul(ctx.matrix, r)


@gl()
def glOrtho(ctx, left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        raise GLError(GL_INVALID_VALUE)
    ctx.matrix = mx.matmul(ctx.matrix, mx.ortho(left, right, bottom, top, near, far))


@gl()
def glFrustum(ctx, left, right, bottom, top, near, far):
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        raise GLError(GL_INVALID_VALUE)
    ctx.matrix = mx.matmul(ctx.matrix, mx.frustum(left, right, bottom, top, near, far))


def gluPerspective(fovy, aspect, zNear, zFar):
    """A perspective projection: ``fovy`` degrees vertically, multiplied onto the current matrix."""
    m = mx.perspective(fovy, aspect, zNear, zFar)
    if m is not None:
        glMultMatrixd(m.T)


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    """A viewing transform: the eye at ``eye`` looking at ``center`` with ``up`` upwards."""
    m = mx.look_at((eyeX, eyeY, eyeZ), (centerX, centerY, centerZ), (upX, upY, upZ))
    glMultMatrixf(m.T)
    glTranslated(-eyeX, -eyeY, -eyeZ)


def gluOrtho2D(left, right, bottom, top):
    glOrtho(left, right, bottom, top, -1.0, 1.0)
