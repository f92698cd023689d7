"""GLU quadrics and GLUT solids: tessellated as libGLU and freeglut do (:mod:`shadelab.gl.shapes`)
and drawn through the same path as glBegin/glEnd or glDrawElements."""

from __future__ import annotations

import numpy as np

from .. import shapes as tess
from ..constants import (GL_INVALID_OPERATION, GLU_ERROR, GLU_FILL, GLU_FLAT, GLU_INSIDE,
                         GLU_INVALID_ENUM, GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT,
                         GLU_SILHOUETTE, GLU_SMOOTH)
from ..context import Prim
from ..geometry import LINE_MODES, decompose, decompose_lines, edge_flags
from .calls import current

__all__ = ["GLUquadric", "gluCylinder", "gluDeleteQuadric", "gluDisk", "gluNewQuadric",
           "gluPartialDisk", "gluQuadricCallback", "gluQuadricDrawStyle", "gluQuadricNormals",
           "gluQuadricOrientation", "gluQuadricTexture", "gluSphere", "glutSolidCone",
           "glutSolidCube", "glutSolidCylinder", "glutSolidDodecahedron", "glutSolidIcosahedron",
           "glutSolidOctahedron", "glutSolidRhombicDodecahedron", "glutSolidSierpinskiSponge",
           "glutSolidSphere", "glutSolidTeapot", "glutSolidTetrahedron", "glutSolidTorus",
           "glutWireCone", "glutWireCube", "glutWireCylinder", "glutWireDodecahedron",
           "glutWireIcosahedron", "glutWireOctahedron", "glutWireRhombicDodecahedron",
           "glutWireSierpinskiSponge", "glutWireSphere", "glutWireTeapot", "glutWireTetrahedron",
           "glutWireTorus"]

f32 = np.float32


def _emit_batches(batches):
    """Draw GLU/GLUT batches through the same path as glBegin/glEnd or glDrawElements."""
    ctx = current()
    if ctx.builder is not None:
        ctx.set_error(GL_INVALID_OPERATION)
        return
    for b in batches:
        n = len(b.positions)
        V = np.ones((n, 4), f32)
        V[:, :3] = b.positions
        restart = edges = None
        m = n if b.indices is None else len(b.indices)
        if b.mode in LINE_MODES:
            faces, prov, restart = decompose_lines(b.mode, m)
        else:
            faces, prov = decompose(b.mode, m)
            edges = edge_flags(b.mode, m)
        if b.indices is not None:
            idx = b.indices.astype(np.int64)
            faces, prov = idx[faces], idx[prov]
        C = np.ones((n, 4), f32)
        if b.normals is None:
            N = np.zeros((n, 3), f32)
            p = Prim(V, N, C, faces, prov, n, n)
        elif b.normal_set is not None:
            # immediate mode (GLU): leading vertices without glNormal inherit the current one
            # (an unset normal after a set one cannot happen: the emitter carries the last)
            lead = int(np.argmax(b.normal_set)) if b.normal_set.any() else n
            N = np.nan_to_num(b.normals.astype(f32), nan=0.0)
            last_n = tuple(float(x) for x in b.normals[np.flatnonzero(b.normal_set)[-1]]) \
                if b.normal_set.any() else None
            p = Prim(V, N, C, faces, prov, lead, n, last_n, None)
        else:
            p = Prim(V, np.asarray(b.normals, f32), C, faces, prov, 0, n)
        if b.texcoords is not None:            # gluQuadricTexture: one per vertex
            p.T = np.zeros((n, 4), f32)
            p.T[:, :2] = b.texcoords
            p.T[:, 3] = 1.0
            p.t_inherit = 0
            p.last_t = tuple(float(x) for x in p.T[-1])
        p.restart, p.edges = restart, edges
        ctx.emit(p)


class GLUquadric(tess.Quadric):
    """The object ``gluNewQuadric`` returns."""


def gluNewQuadric():
    """A quadric object: normals GLU_SMOOTH, orientation GLU_OUTSIDE, style GLU_FILL."""
    return GLUquadric()


def gluDeleteQuadric(quad):
    """Nothing to free."""


def gluQuadricNormals(quad, normal):
    if normal not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.normals = int(normal)


def gluQuadricOrientation(quad, orientation):
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricDrawStyle(quad, draw):
    """GLU_FILL (default), GLU_LINE (the mesh's lines), GLU_SILHOUETTE (outline lines only)
    or GLU_POINT (its vertices), as libGLU draws them."""
    if draw not in (GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.draw_style = int(draw)


def gluQuadricTexture(quad, texture):
    """Whether the quadrics carry libGLU's texture coordinates (every draw style)."""
    quad.texture = bool(texture)


def gluQuadricCallback(quad, which, callback):
    if which != GLU_ERROR:
        quad.error(GLU_INVALID_ENUM)
        return
    quad.callback = callback


def gluSphere(quad, radius, slices, stacks):
    """A sphere about the z axis, as libGLU tessellates it (fans at the poles, quad strips)."""
    batches, _ = tess.glu_sphere(quad, radius, slices, stacks, current_normal=None)
    _emit_batches(batches)


def gluCylinder(quad, base, top, height, slices, stacks):
    """An open tube along +z from radius ``base`` at z = 0 to ``top`` at z = height."""
    batches, _ = tess.glu_cylinder(quad, base, top, height, slices, stacks, current_normal=None)
    _emit_batches(batches)


def gluDisk(quad, inner, outer, slices, loops):
    batches, _ = tess.glu_disk(quad, inner, outer, slices, loops, current_normal=None)
    _emit_batches(batches)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    batches, _ = tess.glu_partial_disk(quad, inner, outer, slices, loops, start, sweep,
                                         current_normal=None)
    _emit_batches(batches)


def glutSolidSphere(radius, slices, stacks):
    """freeglut's sphere about the z axis: one triangle strip per stack."""
    _emit_batches(tess.glut_sphere(radius, slices, stacks))


def glutSolidCube(size):
    _emit_batches(tess.glut_cube(size))


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _emit_batches(tess.glut_torus(innerRadius, outerRadius, nsides, rings))


def glutSolidCone(base, height, slices, stacks):
    _emit_batches(tess.glut_cone(base, height, slices, stacks))


def glutSolidCylinder(radius, height, slices, stacks):
    _emit_batches(tess.glut_cylinder(radius, height, slices, stacks))


def glutSolidTeapot(size):
    """The Utah teapot, evaluated as freeglut does (y up, spout towards +x)."""
    _emit_batches(tess.glut_teapot(size))


def glutWireSphere(radius, slices, stacks):
    """freeglut's wire sphere: a line strip per slice, a line loop per stack."""
    _emit_batches(tess.glut_wire_sphere(radius, slices, stacks))


def glutWireCube(size):
    """freeglut's wire cube: a line loop around each face."""
    _emit_batches(tess.glut_wire_cube(size))


def glutWireTorus(innerRadius, outerRadius, nsides, rings):
    _emit_batches(tess.glut_wire_torus(innerRadius, outerRadius, nsides, rings))


def glutWireCone(base, height, slices, stacks):
    _emit_batches(tess.glut_wire_cone(base, height, slices, stacks))


def glutWireCylinder(radius, height, slices, stacks):
    _emit_batches(tess.glut_wire_cylinder(radius, height, slices, stacks))


def glutWireTeapot(size):
    """The Utah teapot as freeglut's wire frame (10 x 10 samples a patch)."""
    _emit_batches(tess.glut_wire_teapot(size))



def glutSolidTetrahedron():
    """freeglut's solid tetrahedron (radius 1)."""
    _emit_batches(tess.glut_polyhedron("tetrahedron"))


def glutWireTetrahedron():
    """freeglut's wire tetrahedron: a line loop around each face."""
    _emit_batches(tess.glut_polyhedron("tetrahedron", wire=True))


def glutSolidOctahedron():
    """freeglut's solid octahedron (radius 1)."""
    _emit_batches(tess.glut_polyhedron("octahedron"))


def glutWireOctahedron():
    """freeglut's wire octahedron: a line loop around each face."""
    _emit_batches(tess.glut_polyhedron("octahedron", wire=True))


def glutSolidIcosahedron():
    """freeglut's solid icosahedron (radius 1)."""
    _emit_batches(tess.glut_polyhedron("icosahedron"))


def glutWireIcosahedron():
    """freeglut's wire icosahedron: a line loop around each face."""
    _emit_batches(tess.glut_polyhedron("icosahedron", wire=True))


def glutSolidDodecahedron():
    """freeglut's solid dodecahedron (radius 1)."""
    _emit_batches(tess.glut_polyhedron("dodecahedron"))


def glutWireDodecahedron():
    """freeglut's wire dodecahedron: a line loop around each face."""
    _emit_batches(tess.glut_polyhedron("dodecahedron", wire=True))


def glutSolidRhombicDodecahedron():
    """freeglut's solid rhombic dodecahedron (radius 1)."""
    _emit_batches(tess.glut_polyhedron("rhombic_dodecahedron"))


def glutWireRhombicDodecahedron():
    """freeglut's wire rhombic dodecahedron: a line loop around each face."""
    _emit_batches(tess.glut_polyhedron("rhombic_dodecahedron", wire=True))


def glutSolidSierpinskiSponge(num_levels, offset, scale):
    """freeglut's Sierpinski sponge: 4**num_levels tetrahedra about ``offset`` (3 numbers)."""
    _emit_batches(tess.glut_sierpinski_sponge(num_levels, _vec3(offset), scale))


def glutWireSierpinskiSponge(num_levels, offset, scale):
    """The sponge as a line loop around every tetrahedron face."""
    _emit_batches(tess.glut_sierpinski_sponge(num_levels, _vec3(offset), scale, wire=True))


def _vec3(v):
    a = np.asarray(v, np.float64).reshape(-1)
    if a.size < 3:
        raise ValueError(f"glutSierpinskiSponge: offset needs 3 numbers, got {a.size}")
    return a[:3]
