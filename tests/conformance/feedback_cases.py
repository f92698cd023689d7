"""GL_FEEDBACK programs run on shadelab.gl and Mesa: clipped polygons, the pixel tokens
of glBitmap / glDrawPixels / glCopyPixels, two-sided lighting.

Each program takes the feedback ``type_name`` and returns (records, glGetError()) with
the records as plain lists ([(token, [[values of each vertex]])]), compared value by
value within 2e-6 by ``test_feedback.py``. ``FEEDBACK_CASES`` lists the programs.
"""

from __future__ import annotations

import numpy as np


def records(gl, parsed):
    """PyOpenGL's parsed feedback records as [(token, [[vertex values...]])]."""
    out = []
    for rec in parsed:
        token = int(rec[0])
        if token == gl.GL_PASS_THROUGH_TOKEN:
            out.append((token, [[float(rec[1])]]))
            continue
        verts = []
        for v in rec[1:]:
            vals = [float(x) for x in v.vertex]
            for extra in (v.color, v.texture):
                if extra is not None:
                    vals += [float(x) for x in extra]
            verts.append(vals)
        out.append((token, verts))
    return out


def _begin(gl, type_name, perspective=False):
    gl.glViewport(0, 0, 64, 48)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if perspective:
        gl.glFrustum(-0.5, 0.5, -0.4, 0.4, 1.0, 10.0)
    else:
        gl.glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glFeedbackBuffer(4096, getattr(gl, type_name))
    gl.glRenderMode(gl.GL_FEEDBACK)


def _end(gl):
    return records(gl, gl.glRenderMode(gl.GL_RENDER)), int(gl.glGetError())


def clipped_polygons(gl, type_name):
    """A triangle through the right edge, a quad through all four, a triangle cut at a
    corner, a polygon of six vertices partly outside, each vertex its own colour and
    texture coordinates; then a perspective view whose near plane cuts a quad."""
    _begin(gl, type_name)
    gl.glBegin(gl.GL_TRIANGLES)
    for c, (x, y) in zip(((1, 1, 0), (1, 0, 1), (0, 1, 1)), ((0.5, -0.5), (1.5, -0.5),
                                                               (0.5, 0.5))):
        gl.glColor3f(*c)
        gl.glTexCoord2f(x, y)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_QUADS)
    for c, (x, y) in zip(((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)),
                         ((-1.5, -0.2), (0.0, -1.5), (1.5, 0.2), (0.0, 1.5))):
        gl.glColor3f(*c)
        gl.glVertex3f(x, y, 0.3 * x)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLES)
    for c, (x, y) in zip(((0.2, 0.4, 0.6), (0.9, 0.1, 0.3), (0.5, 0.5, 0.0)),
                         ((0.6, 0.6), (1.4, 0.8), (0.8, 1.4))):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glBegin(gl.GL_POLYGON)
    for k in range(6):
        a = 2 * np.pi * k / 6
        gl.glColor3f(0.5 + 0.5 * np.cos(a), 0.5 + 0.5 * np.sin(a), 0.25)
        gl.glVertex2f(-0.6 + 0.7 * np.cos(a), -0.5 + 0.7 * np.sin(a))
    gl.glEnd()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.4, 0.4, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glBegin(gl.GL_QUADS)
    for c, (x, z) in zip(((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0)),
                         ((-0.3, -0.5), (0.3, -0.5), (0.3, -4.0), (-0.3, -4.0))):
        gl.glColor3f(*c)
        gl.glVertex3f(x, -0.2, z)
    gl.glEnd()
    return _end(gl)


def pixel_tokens(gl, type_name):
    """glBitmap (moving the raster position), glDrawPixels and glCopyPixels at a lit-free
    raster position with a colour and texture coordinates, a glutBitmap-like run of
    bitmaps, then the same calls at an invalid raster position (no tokens), in a display
    list too."""
    _begin(gl, type_name)
    gl.glColor4f(0.25, 0.5, 0.75, 0.625)
    gl.glTexCoord4f(0.1, 0.2, 0.3, 1.0)
    gl.glRasterPos3f(0.25, -0.5, 0.5)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glBitmap(8, 2, 1.0, 1.0, 3.0, 2.0, bytes([0xFF, 0x81]))
    gl.glDrawPixels(2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(8))
    gl.glCopyPixels(0, 0, 2, 2, gl.GL_COLOR)
    gl.glBitmap(0, 0, 0.0, 0.0, 7.5, -1.25, None)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBitmap(8, 1, 0.0, 0.0, 8.0, 0.0, bytes([0x3C]))
    gl.glEndList()
    gl.glCallList(lst)
    gl.glCallList(lst)
    gl.glWindowPos2f(10.5, 20.25)
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
    gl.glRasterPos3f(5.0, 0.0, 0.0)                       # outside: invalid
    gl.glBitmap(8, 1, 0.0, 0.0, 3.0, 2.0, bytes([0xFF]))
    gl.glDrawPixels(1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(4))
    gl.glCopyPixels(0, 0, 1, 1, gl.GL_COLOR)
    gl.glPassThrough(1.0)
    return _end(gl)


def two_sided(gl, type_name):
    """Two-sided lighting: a front- and a back-facing triangle, a quad strip and a
    back-facing quad, lit with different front and back materials, then the same with one-sided
    lighting and with back faces culled."""
    _begin(gl, type_name)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (0.3, 0.5, 1.0, 0.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.9, 0.2, 0.1, 1.0))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_DIFFUSE, (0.1, 0.3, 0.9, 0.5))
    gl.glMaterialfv(gl.GL_BACK, gl.GL_AMBIENT, (0.3, 0.3, 0.0, 1.0))

    def scene():
        gl.glNormal3f(0.0, 0.0, 1.0)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex2f(0.0, 0.0)
        gl.glVertex2f(0.5, 0.0)
        gl.glVertex2f(0.0, 0.5)
        gl.glNormal3f(0.2, 0.3, -0.9)
        gl.glVertex2f(-0.5, 0.0)
        gl.glVertex2f(-0.5, 0.5)
        gl.glVertex2f(0.0, 0.0)
        gl.glEnd()
        gl.glBegin(gl.GL_QUAD_STRIP)
        for k, x in enumerate((-0.9, -0.6, -0.3, 0.0)):
            gl.glNormal3f(0.0, 0.6 * (-1) ** k, 0.8)
            gl.glVertex2f(x, -0.8 + 0.1 * (k % 2))
            gl.glVertex2f(x, -0.3)
        gl.glEnd()
        gl.glBegin(gl.GL_QUADS)                 # clockwise: back-facing
        for k, (x, y) in enumerate(((0.2, -0.2), (0.2, -0.7), (0.8, -0.8), (0.7, -0.1))):
            gl.glNormal3f(0.3 * k - 0.4, 0.2, 0.9)
            gl.glVertex2f(x, y)
        gl.glEnd()
    scene()
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_FALSE)
    scene()
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glEnable(gl.GL_CULL_FACE)
    scene()
    return _end(gl)


FEEDBACK_CASES = [(f.__name__, f) for f in (clipped_polygons, pixel_tokens, two_sided)]
FEEDBACK_TYPES = ("GL_2D", "GL_3D", "GL_3D_COLOR", "GL_3D_COLOR_TEXTURE", "GL_4D_COLOR_TEXTURE")
