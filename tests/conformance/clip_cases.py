"""Conformance cases for user clip planes (glClipPlane): programs run on shadelab.gl and on
Mesa's llvmpipe.

Each case is a plain function ``case(gl)`` with PyOpenGL names from ``gl``, as in
``gl_cases.py``: it clears to (0, 0, 0, 0) and draws with alpha > 0, so the covered pixels
are those with alpha > 0. ``CLIP_CASES`` lists them with their framebuffer size. Planes are
chosen so that no vertex of the tessellations lies exactly on one (there the kept side is
decided by the last bit of the distance).
"""

from __future__ import annotations

import math
import types

from tests.conformance.gl_cases import H, W, camera, clear, light, lit, ortho2d
from tests.conformance.line_cases import _glut


def redbook_clip(gl):
    """The Red Book's clip.c: a wire sphere cut by y >= 0 and x >= 0, both planes given
    under the translated modelview, the sphere drawn after a further rotation."""
    clear(gl, depth=False)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(60.0, W / H, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.0, -5.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.0, 1.0, 0.0, 0.0))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 0.0, 0.0, 0.0))
    gl.glEnable(gl.GL_CLIP_PLANE1)
    gl.glRotatef(90.0, 1.0, 0.0, 0.0)
    _glut(gl, "glutWireSphere", 1.0, 20, 16)
    gl.glPopMatrix()


def solid_sphere_two_planes(gl):
    """clip.c's planes (tilted a little) on a lit solid sphere: the inside shows through."""
    clear(gl)
    camera(gl, eye=(0.0, 0.0, 5.0))
    light(gl, position=(2.0, 3.0, 4.0, 1.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, 1)
    lit(gl)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.07, 1.0, 0.0, 0.013))
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 0.05, 0.11, -0.021))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glEnable(gl.GL_CLIP_PLANE1)
    gl.glRotatef(90.0, 1.0, 0.0, 0.0)
    gl.glutSolidSphere(1.3, 24, 16)


def teapot_rotated_plane(gl):
    """A lit teapot cut by one plane given under a rotated modelview."""
    clear(gl)
    camera(gl, eye=(0.0, 1.0, 6.0))
    light(gl, position=(2.0, 3.0, 4.0, 1.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    lit(gl)
    gl.glPushMatrix()
    gl.glRotatef(35.0, 0.3, 1.0, 0.2)
    gl.glRotatef(-20.0, 1.0, 0.0, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE2, (0.6, -0.3, 0.74, 0.137))
    gl.glEnable(gl.GL_CLIP_PLANE2)
    gl.glutSolidTeapot(1.2)
    gl.glPopMatrix()


def six_plane_box(gl):
    """All six planes as a box |x|, |y|, |z| <= 0.9 around a rotated sphere of radius 1.3,
    smooth colours per vertex (no lighting): the new vertices' colours interpolated."""
    clear(gl)
    camera(gl, eye=(0.0, 0.0, 5.5))
    gl.glRotatef(30.0, 1.0, 0.7, 0.1)
    for i, (a, b, c) in enumerate(((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1),
                                   (0, 0, -1))):
        gl.glClipPlane(gl.GL_CLIP_PLANE0 + i, (a, b, c, 0.9 + 0.0137 * i))
        gl.glEnable(gl.GL_CLIP_PLANE0 + i)
    gl.glRotatef(-12.0, 0.0, 1.0, 0.0)
    stacks, slices, r = 16, 24, 1.3
    for i in range(stacks):
        t0, t1 = math.pi * i / stacks, math.pi * (i + 1) / stacks
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            p = 2 * math.pi * j / slices
            for t in (t0, t1):
                x, y, z = math.sin(t) * math.cos(p), math.sin(t) * math.sin(p), math.cos(t)
                gl.glColor3f(0.55 + 0.4 * x, 0.55 + 0.4 * y, 0.55 + 0.4 * z)
                gl.glVertex3f(r * x, r * y, r * z)
        gl.glEnd()


def lines_and_points(gl):
    """A slanted plane cutting a fan of smooth-shaded lines (cut at the plane, colours
    interpolated) and a grid of points (each kept or dropped whole)."""
    clear(gl, depth=False)
    ortho2d(gl)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (1.0, 0.62, 0.0, -101.37))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glClipPlane(gl.GL_CLIP_PLANE3, (-0.2, 1.0, 0.0, -8.31))
    gl.glEnable(gl.GL_CLIP_PLANE3)
    cx, cy = 64.31, 47.77
    gl.glBegin(gl.GL_LINES)
    for i in range(40):
        a = 2 * math.pi * (i + 0.37) / 40
        gl.glColor3f(1.0, 1.0, 1.0)
        gl.glVertex2f(cx + 3.1 * math.cos(a), cy + 3.1 * math.sin(a))
        gl.glColor3f(0.25 + 0.7 * (i % 3) / 2, 0.95 - 0.6 * (i % 5) / 4, 0.35)
        gl.glVertex2f(cx + 44.3 * math.cos(a), cy + 44.3 * math.sin(a))
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    for i in range(14):
        for j in range(6):
            gl.glColor3f(0.3 + 0.05 * i, 0.9 - 0.1 * j, 1.0)
            gl.glVertex2f(5.37 + 8.8 * i, 4.41 + 4.6 * j)
    gl.glEnd()


def plane_under_other_modelview(gl):
    """A plane given under one modelview (rotated, translated) stays fixed in eye space
    while the lit, smooth-shaded geometry is drawn under another; one plane is switched
    off again before the last draw."""
    clear(gl)
    camera(gl, eye=(0.0, 0.0, 6.0))
    light(gl, position=(-2.0, 3.0, 4.0, 0.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    lit(gl)
    gl.glPushMatrix()
    gl.glTranslatef(0.3, -0.2, 0.0)
    gl.glRotatef(50.0, 0.0, 0.0, 1.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE4, (1.0, 0.0, 0.0, 0.113))
    gl.glPopMatrix()
    gl.glClipPlane(gl.GL_CLIP_PLANE5, (0.0, 0.0, 1.0, 0.517))
    gl.glEnable(gl.GL_CLIP_PLANE4)
    gl.glEnable(gl.GL_CLIP_PLANE5)
    gl.glPushMatrix()
    gl.glTranslatef(-1.2, 0.0, 0.0)
    gl.glRotatef(70.0, 1.0, 0.4, 0.0)
    gl.glutSolidTorus(0.35, 0.8, 16, 28)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_CLIP_PLANE5)
    gl.glPushMatrix()
    gl.glTranslatef(1.3, 0.1, 0.0)
    gl.glRotatef(-40.0, 0.2, 1.0, 0.0)
    gl.glutSolidCube(1.3)
    gl.glPopMatrix()


def polygon_mode_cut(gl):
    """glPolygonMode(GL_LINE) under a plane: unlit quads (the edges clipping makes along
    the plane are drawn too, as llvmpipe draws them) and a lit sphere's front faces."""
    clear(gl)
    camera(gl)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.3, 1.0, 0.1, 0.213))
    gl.glEnable(gl.GL_CLIP_PLANE0)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glColor3f(1.0, 0.8, 0.3)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((-1.9, -1.2), (-0.5, -1.2)):
        for dx, dy in ((0, 0), (1.2, 0), (1.2, 2.3), (0, 2.3)):
            gl.glVertex3f(x + dx, y + dy, 0.0)
    gl.glEnd()
    light(gl, position=(2.0, 3.0, 4.0, 1.0), diffuse=(1, 1, 1, 1), specular=(1, 1, 1, 1))
    lit(gl)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glTranslatef(1.3, 0.0, 0.0)
    gl.glRotatef(60.0, 1.0, 0.2, 0.0)
    gl.glutSolidSphere(0.9, 16, 10)


CLIP_CASES = [
    ("redbook_clip", redbook_clip, W, H),
    ("solid_sphere_two_planes", solid_sphere_two_planes, W, H),
    ("teapot_rotated_plane", teapot_rotated_plane, W, H),
    ("six_plane_box", six_plane_box, W, H),
    ("lines_and_points", lines_and_points, W, H),
    ("plane_under_other_modelview", plane_under_other_modelview, W, H),
    ("polygon_mode_cut", polygon_mode_cut, W, H),
]


def without_planes(gl, name):
    """Case ``name`` with its glEnable(GL_CLIP_PLANEi) calls dropped (what it draws
    unclipped), to measure how much its planes cut away."""
    program = {n: p for n, p, *_ in CLIP_CASES}[name]
    ns = types.SimpleNamespace(**{k: getattr(gl, k) for k in dir(gl) if k.startswith(("gl", "GL"))})
    planes = {gl.GL_CLIP_PLANE0 + i for i in range(6)}
    ns.glEnable = lambda cap: None if cap in planes else gl.glEnable(cap)
    ns.__name__ = getattr(gl, "__name__", "")
    program(ns)


def clip_plane_state(gl):
    """glGetClipPlane after planes given under several modelviews, glIsEnabled, and the
    errors of bad calls, each followed by glGetError: a list to compare with Mesa's.
    (Mesa's llvmpipe has 8 planes, shadelab.gl the 6 the issue asks for: plane 6 is not
    asked about.)"""
    out = []
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.3, -1.2, -5.0)
    gl.glRotatef(33.0, 0.2, 0.9, 0.4)
    gl.glScalef(1.5, 0.7, 2.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE0, (0.6, -0.3, 0.74, 0.137))
    gl.glLoadIdentity()
    gl.glRotatef(90.0, 1.0, 0.0, 0.0)
    gl.glClipPlane(gl.GL_CLIP_PLANE5, (0.0, 1.0, 0.0, 2.0))
    for i in (0, 1, 5):
        out.append([float(x) for x in gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + i)])
    out.append(int(gl.glGetError()))
    gl.glEnable(gl.GL_CLIP_PLANE5)
    out += [bool(gl.glIsEnabled(gl.GL_CLIP_PLANE5)), bool(gl.glIsEnabled(gl.GL_CLIP_PLANE4))]
    for call in (lambda: gl.glClipPlane(gl.GL_CLIP_PLANE0 - 1, (1.0, 0.0, 0.0, 0.0)),
                 lambda: gl.glClipPlane(gl.GL_LIGHT0, (1.0, 0.0, 0.0, 0.0)),
                 lambda: gl.glGetClipPlane(gl.GL_CLIP_PLANE0 + 16)):
        call()
        out.append(int(gl.glGetError()))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glClipPlane(gl.GL_CLIP_PLANE1, (1.0, 0.0, 0.0, 0.0))
    gl.glEnd()
    out.append(int(gl.glGetError()))
    out.append([float(x) for x in gl.glGetClipPlane(gl.GL_CLIP_PLANE1)])
    return out
