"""Evaluator conformance cases: Bézier surfaces through glMap2 and glEvalMesh2/glEvalCoord2.

Same conventions as ``gl_cases.py``. ``EVAL_CASES`` lists (name, program, width,
height); ``test_evaluators.py`` runs them on shadelab.gl and on Mesa.
"""

from __future__ import annotations

import numpy as np

from tests.conformance.gl_cases import H, W, camera, clear, light, material
from tests.conformance.texture_cases import checker, texture

# the Red Book's bezsurf control points: a 4 x 4 patch over [-1.5, 1.5]^2
CTRL = np.array([[[-1.5, -1.5, 4.0], [-0.5, -1.5, 2.0], [0.5, -1.5, -1.0], [1.5, -1.5, 2.0]],
                 [[-1.5, -0.5, 1.0], [-0.5, -0.5, 3.0], [0.5, -0.5, 0.0], [1.5, -0.5, -1.0]],
                 [[-1.5, 0.5, 4.0], [-0.5, 0.5, 0.0], [0.5, 0.5, 3.0], [1.5, 0.5, 4.0]],
                 [[-1.5, 1.5, -2.0], [-0.5, 1.5, -2.0], [0.5, 1.5, 0.0], [1.5, 1.5, -1.0]]],
                np.float32)


def view(gl):
    camera(gl, eye=(0.0, 0.0, 6.0), far=30.0)
    gl.glRotatef(-50.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 0.0, 1.0)
    gl.glScalef(0.8, 0.8, 0.5)


def lit(gl):
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(1.0, 1.0, 3.0, 0.0), diffuse=(1.0, 0.95, 0.8, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, ambient=(0.2, 0.2, 0.2, 1.0), diffuse=(0.6, 0.6, 0.6, 1.0),
             specular=(1.0, 1.0, 1.0, 1.0), shininess=50.0)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)


def surface_auto_normal(gl):
    """The Red Book's bezsurf, lit, with GL_AUTO_NORMAL."""
    clear(gl)
    view(gl)
    lit(gl)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)


def surface_colors(gl):
    """Vertex and colour maps of different orders, unlit, part of the grid."""
    clear(gl)
    view(gl)
    cols = np.array([[[1.0, 0.0, 0.0, 1.0], [0.0, 1.0, 0.0, 1.0]],
                     [[0.0, 0.0, 1.0, 1.0], [1.0, 1.0, 0.0, 1.0]]], np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)
    gl.glMap2f(gl.GL_MAP2_COLOR_4, 0.0, 1.0, 0.0, 1.0, cols)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_COLOR_4)
    gl.glMapGrid2f(16, 0.0, 1.0, 12, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 2, 14, 1, 11)
    c = gl.glGetFloatv(gl.GL_CURRENT_COLOR)       # evaluation leaves the current colour
    assert abs(float(c[0]) - 1.0) < 1e-6 and abs(float(c[1]) - 1.0) < 1e-6


def surface_texture(gl):
    """The Red Book's texturesurf: a texture coordinate map over the patch."""
    clear(gl)
    view(gl)
    tex = np.array([[[0.0, 0.0], [0.0, 1.0]], [[1.0, 0.0], [1.0, 1.0]]], np.float32)
    texture(gl, checker(8), mag_filter=gl.GL_NEAREST, min_filter=gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)
    gl.glMap2f(gl.GL_MAP2_TEXTURE_COORD_2, 0.0, 1.0, 0.0, 1.0, tex)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_TEXTURE_COORD_2)
    gl.glMapGrid2f(20, 0.0, 1.0, 20, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 20, 0, 20)


def surface_rational(gl):
    """A rational (GL_MAP2_VERTEX_4) patch of orders 3 x 4 on the domain [2, 4] x [-1, 1],
    lit with GL_AUTO_NORMAL."""
    clear(gl)
    view(gl)
    lit(gl)
    pts = np.concatenate([CTRL[:3], np.ones((3, 4, 1), np.float32)], -1)
    pts[1, :, :] *= 2.0                              # weight 2 on the middle row
    gl.glMap2f(gl.GL_MAP2_VERTEX_4, 2.0, 4.0, -1.0, 1.0, pts)
    gl.glEnable(gl.GL_MAP2_VERTEX_4)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(18, 2.0, 4.0, 14, -1.0, 1.0)
    gl.glEvalMesh2(gl.GL_FILL, 0, 18, 0, 14)


def surface_normal_map(gl):
    """Positions and normals from their own maps, glEvalCoord2f and glEvalPoint2 between
    glBegin and glEnd."""
    clear(gl)
    view(gl)
    lit(gl)
    nrm = np.array([[[0.0, 0.0, 1.0], [0.6, 0.0, 0.8]], [[0.0, 0.6, 0.8], [-0.6, 0.0, 0.8]]],
                   np.float32)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)
    gl.glMap2f(gl.GL_MAP2_NORMAL, 0.0, 1.0, 0.0, 1.0, nrm)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_MAP2_NORMAL)
    n = 12
    for j in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for i in range(n + 1):
            gl.glEvalCoord2f(i / n, j / n)
            gl.glEvalCoord2f(i / n, (j + 1) / n)
        gl.glEnd()
    gl.glMapGrid2f(10, 0.0, 1.0, 10, 0.0, 1.0)
    gl.glTranslatef(0.0, 0.0, 1.5)
    gl.glBegin(gl.GL_TRIANGLES)
    for i, j in ((0, 0), (3, 0), (0, 3), (5, 5), (9, 5), (5, 10)):
        gl.glEvalPoint2(i, j)
    gl.glEnd()


def surface_in_list(gl):
    """glEvalMesh2 compiled into a display list, called under two modelviews."""
    clear(gl)
    view(gl)
    lit(gl)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glEnable(gl.GL_AUTO_NORMAL)
    gl.glMapGrid2f(8, 0.0, 1.0, 8, 0.0, 1.0)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glEvalMesh2(gl.GL_FILL, 0, 8, 0, 8)
    gl.glEndList()
    gl.glPushMatrix()
    gl.glTranslatef(-1.2, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glTranslatef(1.2, 0.0, 0.0)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glCallList(lst)


def mesh_lines_and_points(gl):
    """glEvalMesh2 as GL_LINE (lit, two colours of grid) and GL_POINT, glEvalMesh1 of a
    curve as GL_LINE and GL_POINT (the Red Book's bezmesh and bezcurve)."""
    clear(gl)
    view(gl)
    gl.glMap2f(gl.GL_MAP2_VERTEX_3, 0.0, 1.0, 0.0, 1.0, CTRL)
    gl.glEnable(gl.GL_MAP2_VERTEX_3)
    gl.glMapGrid2f(10, 0.0, 1.0, 8, 0.0, 1.0)
    gl.glColor3f(0.9, 0.8, 0.2)
    gl.glEvalMesh2(gl.GL_LINE, 0, 10, 0, 8)
    gl.glPointSize(3.0)
    gl.glColor3f(0.2, 0.9, 0.9)
    gl.glMapGrid2f(5, 0.0, 1.0, 4, 0.0, 1.0)
    gl.glEvalMesh2(gl.GL_POINT, 1, 4, 0, 3)
    curve = np.array([[-2.0, -1.5, 0.0], [-1.0, 2.0, 0.0], [1.0, -2.0, 0.0], [2.0, 1.5, 0.0]],
                     np.float32)
    gl.glMap1f(gl.GL_MAP1_VERTEX_3, 0.0, 1.0, curve)
    gl.glEnable(gl.GL_MAP1_VERTEX_3)
    gl.glMapGrid1f(30, 0.0, 1.0)
    gl.glColor3f(1.0, 0.3, 0.3)
    gl.glEvalMesh1(gl.GL_LINE, 0, 30)
    gl.glPointSize(4.0)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glMapGrid1f(6, 0.0, 1.0)
    gl.glEvalMesh1(gl.GL_POINT, 0, 6)


EVAL_CASES = [(f.__name__, f, W, H) for f in (
    surface_auto_normal, surface_colors, surface_texture, surface_rational, surface_normal_map,
    surface_in_list, mesh_lines_and_points)]
