"""The conformance cases: OpenGL programs run on shadelab.gl and on Mesa's llvmpipe.

Each case is a plain function ``case(gl)`` using only PyOpenGL names from the
namespace ``gl`` (``shadelab.gl`` itself, or the Mesa worker's namespace of
PyOpenGL's GL and GLU). Every case clears to (0, 0, 0, 0) and draws with alpha
> 0, so the covered pixels are those with alpha > 0. ``CASES`` lists them with
their framebuffer size and what they exercise.
"""

from __future__ import annotations

import math

import numpy as np

W, H = 128, 96


# --------------------------------------------------------------------------------------
# helpers (plain GL calls, the same on both sides)
# --------------------------------------------------------------------------------------

def clear(gl, depth=True):
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | (gl.GL_DEPTH_BUFFER_BIT if depth else 0))
    if depth:
        gl.glEnable(gl.GL_DEPTH_TEST)


def camera(gl, fovy=40.0, aspect=W / H, eye=(0.0, 0.0, 5.0), center=(0.0, 0.0, 0.0), near=1.0,
           far=20.0):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(fovy, aspect, near, far)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(*eye, *center, 0.0, 1.0, 0.0)


def ortho2d(gl, w=W, h=H):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0, w, 0, h, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def material(gl, face=None, ambient=None, diffuse=None, specular=None, emission=None,
             shininess=None):
    face = gl.GL_FRONT_AND_BACK if face is None else face
    for pname, v in ((gl.GL_AMBIENT, ambient), (gl.GL_DIFFUSE, diffuse),
                     (gl.GL_SPECULAR, specular), (gl.GL_EMISSION, emission)):
        if v is not None:
            gl.glMaterialfv(face, pname, v)
    if shininess is not None:
        gl.glMaterialf(face, gl.GL_SHININESS, shininess)


def light(gl, i=0, position=None, ambient=None, diffuse=None, specular=None, direction=None,
          cutoff=None, exponent=None, att=None):
    L = gl.GL_LIGHT0 + i
    gl.glEnable(L)
    for pname, v in ((gl.GL_AMBIENT, ambient), (gl.GL_DIFFUSE, diffuse),
                     (gl.GL_SPECULAR, specular), (gl.GL_POSITION, position),
                     (gl.GL_SPOT_DIRECTION, direction)):
        if v is not None:
            gl.glLightfv(L, pname, v)
    if cutoff is not None:
        gl.glLightf(L, gl.GL_SPOT_CUTOFF, cutoff)
    if exponent is not None:
        gl.glLightf(L, gl.GL_SPOT_EXPONENT, exponent)
    if att is not None:
        gl.glLightf(L, gl.GL_CONSTANT_ATTENUATION, att[0])
        gl.glLightf(L, gl.GL_LINEAR_ATTENUATION, att[1])
        gl.glLightf(L, gl.GL_QUADRATIC_ATTENUATION, att[2])


def sphere(gl, r=1.3, slices=24, stacks=16):
    q = gl.gluNewQuadric()
    gl.gluSphere(q, r, slices, stacks)


def grid(gl, size=4.0, n=24, y=0.0):
    """A horizontal square of n x n quads (normal +y) centred at the origin."""
    s = np.linspace(-size / 2, size / 2, n + 1)
    gl.glNormal3f(0.0, 1.0, 0.0)
    for i in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(n + 1):
            gl.glVertex3f(s[j], y, s[i + 1])
            gl.glVertex3f(s[j], y, s[i])
        gl.glEnd()


def wall(gl, size=4.0, n=24, z=0.0):
    """A vertical square of n x n quads (normal +z) in the plane z."""
    s = np.linspace(-size / 2, size / 2, n + 1)
    gl.glNormal3f(0.0, 0.0, 1.0)
    for i in range(n):
        gl.glBegin(gl.GL_TRIANGLE_STRIP)
        for j in range(n + 1):
            gl.glVertex3f(s[j], s[i], z)
            gl.glVertex3f(s[j], s[i + 1], z)
        gl.glEnd()


def lit(gl, specular=True):
    gl.glEnable(gl.GL_LIGHTING)
    material(gl, diffuse=(0.8, 0.45, 0.3, 1.0), ambient=(0.25, 0.2, 0.2, 1.0),
             specular=(0.9, 0.9, 0.9, 1.0) if specular else None, shininess=40.0)


# --------------------------------------------------------------------------------------
# geometry and rasterization (unlit)
# --------------------------------------------------------------------------------------

def triangle_colors(gl):
    """Smooth colour interpolation across one triangle (glColor3f per vertex)."""
    clear(gl, depth=False)
    ortho2d(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glVertex2f(6.3, 5.1)
    gl.glColor3f(0, 1, 0)
    gl.glVertex2f(121.7, 12.4)
    gl.glColor3f(0, 0, 1)
    gl.glVertex2f(52.2, 90.6)
    gl.glEnd()


def _all_primitives(gl, shade):
    clear(gl, depth=False)
    ortho2d(gl)
    gl.glShadeModel(shade)
    pal = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1), (1, 0, 1), (1, 1, 1),
           (0.5, 0.2, 0.8)]

    def run(mode, pts):
        gl.glBegin(mode)
        for k, p in enumerate(pts):
            gl.glColor3f(*pal[k % len(pal)])
            gl.glVertex2f(*p)
        gl.glEnd()
    # vertices off the integer grid: with integer corners and 0/1 colours a colour can
    # sit exactly halfway between two 8-bit levels along whole lines of pixels, where
    # the last bit of the interpolation decides (see report.py)
    def j(pts):
        return [(x + 0.37, y + 0.21) for x, y in pts]
    run(gl.GL_TRIANGLES, j([(2, 2), (38, 4), (20, 40), (4, 44), (36, 46), (18, 90)]))
    run(gl.GL_TRIANGLE_STRIP, j([(44, 4), (44, 40), (62, 6), (64, 42), (80, 4), (82, 44)]))
    run(gl.GL_TRIANGLE_FAN, j([(105, 25), (90, 4), (124, 6), (126, 40), (100, 46), (86, 30)]))
    run(gl.GL_QUADS, j([(44, 50), (70, 52), (66, 90), (42, 88), (72, 50), (84, 54), (86, 70),
                        (74, 66)]))
    run(gl.GL_QUAD_STRIP, j([(88, 50), (88, 70), (100, 52), (102, 72), (112, 50), (114, 74),
                             (126, 52), (124, 92)]))
    run(gl.GL_POLYGON, j([(52, 72), (62, 70), (70, 80), (64, 94), (50, 92), (44, 82)]))


def primitives_smooth(gl):
    """GL_TRIANGLES, _STRIP, _FAN, GL_QUADS, GL_QUAD_STRIP, GL_POLYGON, smooth."""
    _all_primitives(gl, gl.GL_SMOOTH)


def primitives_flat(gl):
    """The same primitives flat: each takes its provoking vertex's colour (last of a
    triangle, quad or strip cell; first of a polygon)."""
    _all_primitives(gl, gl.GL_FLAT)


def fill_rule(gl):
    """Edges through pixel centres and shared edges: the top-left rule."""
    clear(gl, depth=False)
    ortho2d(gl)
    gl.glBegin(gl.GL_QUADS)
    for k, (x, y) in enumerate([(10.5, 10.5), (30.5, 10.5), (10.5, 30.5), (30.5, 30.5)]):
        gl.glColor3f(0.3 + 0.2 * k, 0.9 - 0.2 * k, 0.5)
        gl.glVertex2f(x, y)
        gl.glVertex2f(x + 20, y)
        gl.glVertex2f(x + 20, y + 20)
        gl.glVertex2f(x, y + 20)
    gl.glEnd()
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    gl.glColor3f(1, 1, 1)
    gl.glVertex2f(90.5, 48.5)
    for k in range(13):
        a = 2 * math.pi * k / 12
        gl.glColor3f(0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.sin(a), 0.2)
        gl.glVertex2f(90.5 + 30 * math.cos(a), 48.5 + 30 * math.sin(a))
    gl.glEnd()


def depth_test_funcs(gl):
    """glDepthFunc GL_LESS, GL_GREATER and GL_LEQUAL, glDepthMask, glDepthRange."""
    clear(gl)
    camera(gl)
    gl.glColor3f(0.9, 0.2, 0.2)
    wall(gl, 3.0, 2, z=0.0)
    gl.glDepthFunc(gl.GL_GREATER)
    gl.glColor3f(0.2, 0.9, 0.2)
    gl.glPushMatrix()
    gl.glTranslatef(0.8, 0.4, -0.5)
    wall(gl, 2.0, 2)          # behind the first wall: only GREATER lets it through
    gl.glPopMatrix()
    gl.glDepthFunc(gl.GL_LEQUAL)
    gl.glDepthMask(gl.GL_FALSE)
    gl.glColor3f(0.2, 0.2, 0.9)
    gl.glPushMatrix()
    gl.glTranslatef(-0.8, -0.4, 0.5)
    wall(gl, 2.0, 2)
    gl.glPopMatrix()
    gl.glDepthMask(gl.GL_TRUE)
    gl.glDepthRange(0.2, 0.6)
    gl.glColor3f(0.9, 0.9, 0.2)
    gl.glPushMatrix()
    gl.glTranslatef(1.3, -1.2, 0.3)
    wall(gl, 1.0, 1)
    gl.glPopMatrix()


def viewports(gl):
    """Four glViewport quadrants, each drawing the same coloured triangle fan."""
    clear(gl)
    for k, (x, y) in enumerate([(0, 0), (64, 0), (0, 48), (64, 48)]):
        gl.glViewport(x, y, 64, 48)
        camera(gl, aspect=64 / 48, eye=(0.0, 0.0, 4.0 + k))
        gl.glBegin(gl.GL_TRIANGLE_FAN)
        gl.glColor3f(1, 1, 1)
        gl.glVertex3f(0, 0, 0)
        for j in range(7):
            a = 2 * math.pi * j / 6
            gl.glColor3f(0.5 + 0.5 * math.cos(a + k), 0.5 + 0.5 * math.sin(a), 0.3 * k)
            gl.glVertex3f(math.cos(a), math.sin(a), 0.3 * math.sin(2 * a))
        gl.glEnd()


def matrix_stack(gl):
    """glPushMatrix/glPopMatrix, glRotate/Translate/Scale f and d, glMultMatrixf,
    glLoadMatrixd, glFrustum and glOrtho."""
    clear(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 30.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadMatrixd([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, -6, 1])
    lit(gl)
    light(gl, 0, position=(0.5, 1.0, 1.0, 0.0))
    q = gl.gluNewQuadric()
    for k in range(5):
        gl.glPushMatrix()
        gl.glRotated(72.0 * k + 10, 0, 0, 1)
        gl.glTranslated(1.5, 0, 0)
        gl.glPushMatrix()
        gl.glRotatef(30.0 * k, 1, 1, 0)
        gl.glScaled(0.6, 0.6, 0.6)
        gl.glMultMatrixf([1, 0, 0, 0, 0.3, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1])
        gl.glEnable(gl.GL_NORMALIZE)
        gl.gluSphere(q, 0.8, 12, 8)
        gl.glPopMatrix()
        gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(-4, 4, -3, 3, -10, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0, 0, -1)
    gl.glScalef(0.5, 0.5, 0.5)
    gl.gluSphere(q, 1.0, 10, 6)


# --------------------------------------------------------------------------------------
# light sources
# --------------------------------------------------------------------------------------

def directional_diffuse(gl):
    """LIGHT0 with its defaults: white, directional along -z (position (0, 0, 1, 0))."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    sphere(gl)


def directional_specular(gl):
    """A directional light from the upper left with a white highlight (shininess 40)."""
    clear(gl)
    camera(gl)
    lit(gl)
    light(gl, 0, position=(-1.0, 1.0, 1.0, 0.0))
    sphere(gl)


def point_light(gl):
    """A positional light (w = 1) close to the sphere."""
    clear(gl)
    camera(gl)
    lit(gl)
    light(gl, 0, position=(1.5, 1.0, 2.0, 1.0))
    sphere(gl)


def point_attenuation(gl):
    """Constant, linear and quadratic attenuation of a point light over a floor."""
    clear(gl)
    camera(gl, eye=(0.0, 3.0, 4.0))
    lit(gl)
    light(gl, 0, position=(0.0, 0.6, 0.0, 1.0), diffuse=(1.0, 1.0, 0.9, 1.0),
          specular=(0.5, 0.5, 0.5, 1.0), att=(0.3, 0.4, 0.8))
    grid(gl, 5.0, 30, y=-0.5)


def spot_cutoff(gl):
    """A spotlight with a hard edge (cutoff 25, exponent 0) on a finely divided floor."""
    clear(gl)
    camera(gl, eye=(0.0, 3.0, 4.0))
    lit(gl, specular=False)
    light(gl, 0, position=(0.3, 2.0, 0.5, 1.0), direction=(0.0, -1.0, -0.2), cutoff=25.0,
          exponent=0.0)
    grid(gl, 5.0, 40, y=-0.5)


def spot_exponent(gl):
    """A spotlight with cutoff 50 and exponent 30: the falloff towards the edge."""
    clear(gl)
    camera(gl, eye=(0.0, 3.0, 4.0))
    lit(gl)
    light(gl, 0, position=(0.0, 2.0, 0.0, 1.0), direction=(0.2, -1.0, 0.0), cutoff=50.0,
          exponent=30.0)
    grid(gl, 5.0, 40, y=-0.5)


def spot_ambient_outside(gl):
    """Outside a spotlight's cone the whole light, its ambient too, contributes nothing."""
    clear(gl)
    camera(gl, eye=(0.0, 3.0, 4.0))
    lit(gl, specular=False)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    light(gl, 0, position=(0.0, 2.0, 0.0, 1.0), direction=(0.0, -1.0, 0.0), cutoff=30.0,
          ambient=(0.6, 0.3, 0.6, 1.0), diffuse=(0.3, 0.3, 0.3, 1.0))
    grid(gl, 5.0, 40, y=-0.5)


def spot_directional(gl):
    """A spot cutoff on a directional (w = 0) light: the cone test uses its direction."""
    clear(gl)
    camera(gl)
    lit(gl)
    light(gl, 0, position=(0.0, 0.0, 1.0, 0.0), direction=(0.0, -0.2, -1.0), cutoff=30.0,
          exponent=10.0)
    light(gl, 1, position=(1.0, 0.0, 0.2, 0.0), direction=(0.0, 0.0, -1.0), cutoff=20.0,
          diffuse=(0.0, 0.0, 1.0, 1.0))
    sphere(gl)


def multiple_lights(gl):
    """A red directional, a green point with attenuation and a blue spot at once."""
    clear(gl)
    camera(gl)
    lit(gl)
    light(gl, 0, position=(-1.0, 0.5, 1.0, 0.0), diffuse=(0.8, 0.1, 0.1, 1.0),
          specular=(0.6, 0.3, 0.3, 1.0))
    light(gl, 1, position=(2.0, 1.0, 2.0, 1.0), diffuse=(0.1, 0.9, 0.1, 1.0),
          specular=(0.3, 0.9, 0.3, 1.0), att=(1.0, 0.1, 0.05))
    light(gl, 2, position=(0.0, 3.0, 2.0, 1.0), direction=(0.0, -1.0, -0.8), cutoff=20.0,
          exponent=8.0, diffuse=(0.2, 0.2, 1.0, 1.0), specular=(0.5, 0.5, 1.0, 1.0))
    sphere(gl, slices=32, stacks=20)


def eight_lights(gl):
    """All eight lights (GL_MAX_LIGHTS), each its own colour and place."""
    clear(gl)
    camera(gl)
    lit(gl)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.05, 0.05, 0.05, 1.0))
    for i in range(8):
        a = 2 * math.pi * i / 8
        c = (0.5 + 0.5 * math.cos(a), 0.5 + 0.5 * math.cos(a + 2.1), 0.5 + 0.5 * math.cos(a + 4.2), 1)
        col = tuple(0.35 * x for x in c[:3]) + (1.0,)
        light(gl, i, position=(2.5 * math.cos(a), 2.5 * math.sin(a), 1.5, float(i % 2)),
              diffuse=col, specular=col)
    sphere(gl, slices=32, stacks=20)


def light_positions(gl):
    """Light positions under three modelviews: fixed to the eye (identity), in the world
    (after gluLookAt) and in the model (after the object's rotation)."""
    clear(gl)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(40.0, W / H, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    lit(gl)
    light(gl, 0, position=(0.0, 0.0, 1.0, 0.0), diffuse=(0.6, 0.2, 0.2, 1.0))   # eye
    gl.gluLookAt(3.0, 2.0, 4.0, 0, 0, 0, 0, 1, 0)
    light(gl, 1, position=(0.0, 3.0, 0.0, 1.0), diffuse=(0.2, 0.6, 0.2, 1.0))   # world
    gl.glRotatef(60.0, 0.0, 1.0, 0.0)
    gl.glTranslatef(0.5, 0.0, 0.0)
    light(gl, 2, position=(1.5, 0.0, 1.5, 1.0), diffuse=(0.2, 0.2, 0.8, 1.0),
          direction=(-1.0, 0.0, -1.0), cutoff=40.0)                               # model
    sphere(gl, 1.2, 28, 18)


def attenuation_directional(gl):
    """Attenuation is for positional lights only: a directional light ignores it."""
    clear(gl)
    camera(gl)
    lit(gl)
    light(gl, 0, position=(1.0, 1.0, 1.0, 0.0), att=(2.0, 1.0, 1.0))
    light(gl, 1, position=(-3.0, 0.0, 2.0, 1.0), att=(0.5, 0.2, 0.1),
          diffuse=(0.3, 0.3, 0.8, 1.0))
    sphere(gl)


# --------------------------------------------------------------------------------------
# light model and materials
# --------------------------------------------------------------------------------------

def local_viewer(gl):
    """GL_LIGHT_MODEL_LOCAL_VIEWER: the highlight moves (two spheres, left infinite viewer,
    right local viewer)."""
    clear(gl)
    camera(gl, fovy=60.0, eye=(0.0, 0.0, 3.5))
    lit(gl)
    material(gl, shininess=20.0)
    light(gl, 0, position=(0.0, 0.0, 1.0, 0.0))
    gl.glPushMatrix()
    gl.glTranslatef(-1.2, 0, 0)
    sphere(gl, 0.9)
    gl.glPopMatrix()
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    gl.glPushMatrix()
    gl.glTranslatef(1.2, 0, 0)
    sphere(gl, 0.9)
    gl.glPopMatrix()


def _cylinder(gl, two_side):
    clear(gl)
    camera(gl, eye=(0.0, 2.6, 3.0), center=(0.0, 0.2, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.5, 2.0, 2.0, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE if two_side else gl.GL_FALSE)
    material(gl, gl.GL_FRONT, ambient=(0.2, 0.1, 0.1, 1), diffuse=(0.9, 0.3, 0.2, 1),
             specular=(0.6, 0.6, 0.6, 1), shininess=30.0)
    material(gl, gl.GL_BACK, ambient=(0.1, 0.1, 0.2, 1), diffuse=(0.2, 0.4, 0.9, 1),
             specular=(0.3, 0.8, 0.3, 1), shininess=10.0)
    gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    q = gl.gluNewQuadric()
    gl.gluCylinder(q, 1.0, 0.7, 1.2, 32, 4)


def two_sided_cylinder(gl):
    """Two-sided lighting on an open cylinder: the inside uses the back material and the
    negated normal."""
    _cylinder(gl, True)


def one_sided_cylinder(gl):
    """The same cylinder one-sided: the inside is lit with the front material and the
    outward normal."""
    _cylinder(gl, False)


def separate_specular(gl):
    """GL_SEPARATE_SPECULAR_COLOR: the highlight is added after the primary colour."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    material(gl, ambient=(0.3, 0.0, 0.0, 1), diffuse=(0.9, 0.1, 0.0, 1),
             specular=(0.2, 0.9, 1.0, 1), shininess=25.0)
    light(gl, 0, position=(-1.0, 1.0, 1.5, 0.0), diffuse=(1.2, 1.2, 1.2, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    sphere(gl)


def emission_and_global_ambient(gl):
    """Emission and GL_LIGHT_MODEL_AMBIENT: left sphere with no light at all, right one
    glowing."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    # 0.55 x 0.5 and not 0.6 x 0.5: 0.3 x 255 = 76.5 lies exactly between two levels
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.55, 0.4, 0.2, 1.0))
    material(gl, ambient=(0.5, 0.7, 0.9, 1.0))
    gl.glPushMatrix()
    gl.glTranslatef(-1.2, 0, 0)
    sphere(gl, 0.9)
    gl.glPopMatrix()
    light(gl, 0, position=(0.0, 1.0, 1.0, 0.0), diffuse=(0.4, 0.4, 0.4, 1.0))
    material(gl, emission=(0.1, 0.3, 0.1, 1.0))
    gl.glPushMatrix()
    gl.glTranslatef(1.2, 0, 0)
    sphere(gl, 0.9)
    gl.glPopMatrix()


def color_material(gl):
    """glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE): per-vertex colours replace the
    material on a lit floor."""
    clear(gl)
    camera(gl, eye=(0.0, 3.0, 4.0))
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.5, 2.0, 1.0, 1.0), specular=(0.7, 0.7, 0.7, 1))
    material(gl, specular=(0.6, 0.6, 0.6, 1), shininess=20.0)
    gl.glColorMaterial(gl.GL_FRONT, gl.GL_AMBIENT_AND_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    n = 20
    s = np.linspace(-2.5, 2.5, n + 1)
    gl.glNormal3f(0, 1, 0)
    for i in range(n):
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(n + 1):
            for z in (s[i + 1], s[i]):
                gl.glColor3f(0.5 + 0.5 * math.sin(s[j] * 1.3), 0.5 + 0.5 * math.cos(z * 1.7), 0.4)
                gl.glVertex3f(s[j], -0.5, z)
        gl.glEnd()


def color_material_modes(gl):
    """GL_COLOR_MATERIAL with GL_DIFFUSE, GL_SPECULAR, GL_EMISSION and GL_AMBIENT; and the
    tracked material keeping the last colour after GL_COLOR_MATERIAL is turned off."""
    clear(gl)
    camera(gl, eye=(0.0, 0.0, 6.0))
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(-1.0, 1.0, 1.0, 0.0))
    material(gl, specular=(0.5, 0.5, 0.5, 1), shininess=30.0)
    q = gl.gluNewQuadric()
    for k, mode in enumerate((gl.GL_DIFFUSE, gl.GL_SPECULAR, gl.GL_EMISSION, gl.GL_AMBIENT)):
        gl.glColorMaterial(gl.GL_FRONT_AND_BACK, mode)
        gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glColor4f(0.2 + 0.2 * k, 0.9 - 0.2 * k, 0.3, 1.0)
        gl.glPushMatrix()
        gl.glTranslatef(-1.8 + 1.2 * k, 0.6, 0)
        gl.gluSphere(q, 0.55, 16, 12)
        gl.glPopMatrix()
    gl.glDisable(gl.GL_COLOR_MATERIAL)
    gl.glColor3f(1.0, 1.0, 1.0)          # no effect now: the ambient keeps the last colour
    gl.glPushMatrix()
    gl.glTranslatef(0.0, -1.0, 0)
    gl.gluSphere(q, 0.55, 16, 12)
    gl.glPopMatrix()


def material_in_begin_end(gl):
    """glMaterialfv between glBegin and glEnd changes the material per vertex."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.0, 0.5, 1.0, 0.0))
    gl.glBegin(gl.GL_TRIANGLE_STRIP)
    for k in range(9):
        x = -2.0 + 0.5 * k
        gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.1 * k, 0.9 - 0.1 * k, 0.5, 1.0))
        gl.glNormal3f(0.3 * math.sin(k), 0.2, 1.0)
        gl.glVertex3f(x, -0.8 + 0.1 * k, 0.0)
        gl.glVertex3f(x, 0.8, -0.2 * k)
    gl.glEnd()


def shininess_zero(gl):
    """Shininess 0: the specular term is the full specular colour wherever N.L > 0."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    material(gl, diffuse=(0.3, 0.3, 0.5, 1), specular=(0.4, 0.2, 0.0, 1), shininess=0.0)
    light(gl, 0, position=(1.0, 0.5, 0.5, 0.0))
    sphere(gl)


# --------------------------------------------------------------------------------------
# normals
# --------------------------------------------------------------------------------------

def _scaled_spheres(gl, normalize, rescale, scale):
    clear(gl)
    camera(gl, eye=(0.0, 0.0, 6.0))
    lit(gl)
    light(gl, 0, position=(-1.0, 1.0, 1.0, 0.0))
    if normalize:
        gl.glEnable(gl.GL_NORMALIZE)
    if rescale:
        gl.glEnable(gl.GL_RESCALE_NORMAL)
    gl.glScalef(*scale)
    sphere(gl, 1.0, 24, 16)


def normalize_nonuniform(gl):
    """GL_NORMALIZE under a non-uniform scale: unit normals from the inverse transpose."""
    _scaled_spheres(gl, True, False, (1.6, 0.8, 1.2))


def rescale_nonuniform(gl):
    """GL_RESCALE_NORMAL under the same non-uniform scale: one factor from the inverse's
    third row, so the normals are not unit length (differs from GL_NORMALIZE)."""
    _scaled_spheres(gl, False, True, (1.6, 0.8, 1.2))


def rescale_uniform(gl):
    """GL_RESCALE_NORMAL under a uniform scale: exact unit normals again."""
    _scaled_spheres(gl, False, True, (1.4, 1.4, 1.4))


def unnormalized_scaled(gl):
    """Neither: the scaled normals are too short and the sphere too dark."""
    _scaled_spheres(gl, False, False, (1.4, 1.4, 1.4))


def flat_provoking(gl):
    """Lit flat shading: each triangle's colour is the lighting at its provoking vertex
    (its normal and position)."""
    clear(gl)
    camera(gl)
    lit(gl)
    light(gl, 0, position=(1.5, 1.0, 2.0, 1.0))
    gl.glShadeModel(gl.GL_FLAT)
    sphere(gl, 1.3, 16, 10)


# --------------------------------------------------------------------------------------
# fog
# --------------------------------------------------------------------------------------

def _fog_row(gl, mode, **params):
    clear(gl)
    camera(gl, fovy=50.0, eye=(0.0, 1.0, 3.0), far=30.0)
    lit(gl)
    light(gl, 0, position=(0.5, 1.0, 1.0, 0.0))
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, mode)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.6, 0.7, 1.0))
    for k, v in params.items():
        gl.glFogf({"density": gl.GL_FOG_DENSITY, "start": gl.GL_FOG_START,
                   "end": gl.GL_FOG_END}[k], v)
    q = gl.gluNewQuadric()
    for i in range(5):
        gl.glPushMatrix()
        gl.glTranslatef(-1.6 + 0.9 * i, 0.0, -2.5 * i)
        gl.gluSphere(q, 0.6, 16, 12)
        gl.glPopMatrix()


def fog_linear(gl):
    """GL_LINEAR fog from the eye-plane distance, start 2, end 14."""
    _fog_row(gl, gl.GL_LINEAR, start=2.0, end=14.0)


def fog_exp(gl):
    """GL_EXP fog, density 0.15."""
    _fog_row(gl, gl.GL_EXP, density=0.15)


def fog_exp2(gl):
    """GL_EXP2 fog, density 0.12."""
    _fog_row(gl, gl.GL_EXP2, density=0.12)


def fog_unlit(gl):
    """Fog on unlit colour-interpolated geometry (fog after the colour sum)."""
    clear(gl)
    camera(gl, eye=(0.0, 2.0, 3.0), far=30.0)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 1.0)
    gl.glFogf(gl.GL_FOG_END, 12.0)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.9, 0.9, 0.9, 1.0))
    gl.glBegin(gl.GL_QUADS)
    for k in range(8):
        z = -1.5 * k
        gl.glColor3f(1.0, 0.2 * (k % 3), 0.1 * k)
        gl.glVertex3f(-2.0, -0.5, z)
        gl.glColor3f(0.1, 0.9, 0.4)
        gl.glVertex3f(2.0, -0.5, z)
        gl.glColor3f(0.2, 0.3, 1.0)
        gl.glVertex3f(2.0, -0.5, z - 1.5)
        gl.glColor3f(0.8, 0.8, 0.1)
        gl.glVertex3f(-2.0, -0.5, z - 1.5)
    gl.glEnd()


# --------------------------------------------------------------------------------------
# clipping and culling
# --------------------------------------------------------------------------------------

def near_clip(gl):
    """Geometry crossing the near plane: clip-space interpolation of the lit colours."""
    clear(gl)
    camera(gl, eye=(0.0, 0.5, 2.0), near=1.0)
    lit(gl)
    light(gl, 0, position=(0.0, 1.0, 1.0, 0.0))
    light(gl, 1, position=(0.5, 0.2, 1.5, 1.0), diffuse=(0.3, 0.6, 0.2, 1.0))
    grid(gl, 6.0, 6, y=-0.2)


def near_clip_flat(gl):
    """Flat shading across the near plane: the clipped pieces keep their primitive's
    provoking-vertex colour."""
    clear(gl)
    camera(gl, eye=(0.0, 0.5, 2.0), near=1.0)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(6):
        x = -3.0 + k
        gl.glColor3f(1, 0, 0)
        gl.glVertex3f(x, -0.2, 3.0)
        gl.glColor3f(0, 1, 0)
        gl.glVertex3f(x + 1.0, -0.2, 3.0)
        gl.glColor3f(0.1 * k, 0.5, 1.0 - 0.1 * k)
        gl.glVertex3f(x + 0.5, -0.2, -3.0)
    gl.glEnd()


def cull_back(gl):
    """GL_CULL_FACE with GL_BACK (default) on an open cylinder: the far inside is gone."""
    clear(gl)
    camera(gl, eye=(0.0, 2.0, 3.0))
    lit(gl)
    light(gl, 0, position=(0.0, 1.0, 1.0, 0.0))
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    q = gl.gluNewQuadric()
    gl.gluCylinder(q, 1.0, 1.0, 1.0, 24, 2)


def cull_front_cw(gl):
    """glFrontFace(GL_CW) with glCullFace(GL_FRONT), and GL_FRONT_AND_BACK."""
    clear(gl)
    camera(gl, eye=(0.0, 2.0, 3.0))
    lit(gl)
    light(gl, 0, position=(0.0, 1.0, 1.0, 0.0))
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glFrontFace(gl.GL_CW)
    gl.glCullFace(gl.GL_FRONT)
    gl.glPushMatrix()
    gl.glTranslatef(-0.8, 0, 0)
    gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    q = gl.gluNewQuadric()
    gl.gluCylinder(q, 0.7, 0.7, 1.0, 24, 2)
    gl.glPopMatrix()
    gl.glCullFace(gl.GL_FRONT_AND_BACK)
    gl.glTranslatef(1.0, 0, 0)
    gl.gluSphere(q, 0.5, 12, 8)


# --------------------------------------------------------------------------------------
# submission paths
# --------------------------------------------------------------------------------------

def display_lists(gl):
    """A model compiled once into a display list (with its material) and called three
    times under different transforms; a second list nests the first."""
    clear(gl)
    camera(gl, eye=(0.0, 0.0, 7.0))
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(1.0, 1.0, 1.0, 0.0))
    base = gl.glGenLists(2)
    gl.glNewList(base, gl.GL_COMPILE)
    material(gl, diffuse=(0.3, 0.7, 0.9, 1.0), specular=(1, 1, 1, 1), shininess=60.0)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(6):
        a, b = 2 * math.pi * k / 6, 2 * math.pi * (k + 1) / 6
        gl.glNormal3f(0, 0, 1)
        gl.glVertex3f(0, 0, 0.5)
        gl.glNormal3f(math.cos(a), math.sin(a), 0.2)
        gl.glVertex3f(math.cos(a), math.sin(a), 0)
        gl.glNormal3f(math.cos(b), math.sin(b), 0.2)
        gl.glVertex3f(math.cos(b), math.sin(b), 0)
    gl.glEnd()
    gl.glEndList()
    gl.glNewList(base + 1, gl.GL_COMPILE)
    gl.glPushMatrix()
    gl.glScalef(0.5, 0.5, 0.5)
    gl.glCallList(base)
    gl.glPopMatrix()
    gl.glEndList()
    for k in range(3):
        gl.glPushMatrix()
        gl.glTranslatef(-2.2 + 2.2 * k, 0.3 * k, 0)
        gl.glRotatef(25.0 * k, 1, 0, 0)
        gl.glCallList(base)
        gl.glPopMatrix()
    gl.glTranslatef(0, -1.8, 0)
    gl.glCallList(base + 1)


def vertex_arrays(gl):
    """glVertexPointer/glNormalPointer/glColorPointer with glDrawArrays and
    glDrawElements (unsigned int and unsigned short indices), colour material on."""
    clear(gl)
    camera(gl, eye=(0.0, 2.0, 5.0))
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.3, 1.0, 0.8, 0.0))
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    n = 16
    u, v = np.meshgrid(np.linspace(-2, 2, n), np.linspace(-2, 2, n))
    h = 0.3 * np.sin(u * 1.5) * np.cos(v * 1.2)
    pos = np.stack([u, h, v], -1).reshape(-1, 3).astype(np.float32)
    du = 0.45 * np.cos(u * 1.5) * np.cos(v * 1.2)
    dv = -0.36 * np.sin(u * 1.5) * np.sin(v * 1.2)
    nrm = np.stack([-du, np.ones_like(du), -dv], -1)
    nrm = (nrm / np.linalg.norm(nrm, axis=-1, keepdims=True)).reshape(-1, 3).astype(np.float32)
    col = np.stack([0.5 + 0.5 * np.sin(u), 0.5 + 0.5 * np.cos(v), np.full_like(u, 0.4)],
                   -1).reshape(-1, 3).astype(np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, col)
    i, j = np.meshgrid(np.arange(n - 1), np.arange(n - 1), indexing="ij")
    a = i * n + j
    tri = np.stack([a, a + n, a + 1, a + 1, a + n, a + n + 1], -1).reshape(-1)
    half = len(tri) // 2
    gl.glDrawElements(gl.GL_TRIANGLES, half, gl.GL_UNSIGNED_INT, tri[:half].astype(np.uint32))
    gl.glDrawElements(gl.GL_TRIANGLES, len(tri) - half, gl.GL_UNSIGNED_SHORT,
                      tri[half:].astype(np.uint16))
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glColor3f(0.9, 0.9, 0.2)
    gl.glTranslatef(0, 1.0, 0)
    gl.glDrawArrays(gl.GL_TRIANGLE_STRIP, 0, 2 * n)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)


def glu_quadrics(gl):
    """gluSphere with flat normals, gluCylinder inside-out, gluDisk and gluPartialDisk."""
    clear(gl)
    camera(gl, eye=(0.0, 1.5, 6.0))
    lit(gl)
    light(gl, 0, position=(-0.5, 1.0, 1.0, 0.0))
    q = gl.gluNewQuadric()
    gl.gluQuadricNormals(q, gl.GLU_FLAT)
    gl.glPushMatrix()
    gl.glTranslatef(-1.8, 0.5, 0)
    gl.gluSphere(q, 0.8, 14, 10)
    gl.glPopMatrix()
    gl.gluQuadricNormals(q, gl.GLU_SMOOTH)
    gl.gluQuadricOrientation(q, gl.GLU_INSIDE)
    gl.glPushMatrix()
    gl.glTranslatef(0.0, 0.0, 0)
    gl.glRotatef(-70.0, 1, 0, 0)
    gl.gluCylinder(q, 0.8, 0.5, 1.4, 20, 3)
    gl.glPopMatrix()
    gl.gluQuadricOrientation(q, gl.GLU_OUTSIDE)
    gl.glPushMatrix()
    gl.glTranslatef(1.8, 0.5, 0)
    gl.gluDisk(q, 0.3, 0.9, 20, 3)
    gl.glTranslatef(0.0, -1.6, 0)
    gl.gluPartialDisk(q, 0.0, 0.8, 16, 2, 30.0, 250.0)
    gl.glPopMatrix()


def glut_solids(gl):
    """glutSolidSphere, glutSolidCube, glutSolidTorus, glutSolidCone and glutSolidTeapot."""
    clear(gl)
    camera(gl, eye=(0.0, 2.0, 7.0))
    lit(gl)
    light(gl, 0, position=(-1.0, 1.0, 1.0, 0.0))
    for k, draw in enumerate((lambda: gl.glutSolidSphere(0.6, 16, 12),
                              lambda: gl.glutSolidCube(0.9),
                              lambda: gl.glutSolidTorus(0.2, 0.5, 12, 20),
                              lambda: gl.glutSolidCone(0.5, 1.0, 16, 4),
                              lambda: gl.glutSolidTeapot(0.6))):
        gl.glPushMatrix()
        gl.glTranslatef(-2.4 + 1.2 * k, 0.0 if k % 2 else 0.7, 0)
        gl.glRotatef(20.0 + 15 * k, 1, 1, 0)
        draw()
        gl.glPopMatrix()


def teapot_lecture(gl):
    """The lecture's "Light Material Tutorial" settings on glutSolidTeapot."""
    clear(gl)
    camera(gl, fovy=35.0, eye=(0.0, 1.0, 4.0))
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (-2.0, 2.0, 2.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_AMBIENT, (0.0, 0.0, 0.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0))
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_SPECULAR, (1.0, 1.0, 1.0, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_AMBIENT, (0.11, 0.06, 0.11, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.43, 0.47, 0.54, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR, (0.33, 0.33, 0.52, 1.0))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_EMISSION, (0.0, 0.0, 0.0, 0.0))
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 10.0)
    gl.glutSolidTeapot(1.0)


def scissor_clear(gl):
    """glScissor with GL_SCISSOR_TEST: clears and draws inside the box only."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_SCISSOR_TEST)
    gl.glScissor(20, 10, 70, 60)
    gl.glClearColor(0.2, 0.3, 0.4, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    sphere(gl)


# --------------------------------------------------------------------------------------
# Phong shading (GL_PHONG_WIN; Mesa runs the GLSL per-pixel program)
# --------------------------------------------------------------------------------------

def phong_sphere(gl):
    """Per-pixel lighting of a coarse sphere: the highlight Gouraud misses."""
    clear(gl)
    camera(gl)
    lit(gl)
    material(gl, shininess=60.0)
    light(gl, 0, position=(-1.0, 1.0, 1.5, 0.0))
    gl.glShadeModel(gl.GL_PHONG_WIN)
    sphere(gl, 1.3, 12, 8)


def phong_lights(gl):
    """Per-pixel lighting with a point light, a spotlight and fog."""
    clear(gl)
    camera(gl, eye=(0.0, 3.0, 4.0))
    lit(gl)
    light(gl, 0, position=(0.0, 2.0, 0.0, 1.0), direction=(0.2, -1.0, 0.0), cutoff=35.0,
          exponent=10.0)
    light(gl, 1, position=(-1.5, 0.5, 1.0, 1.0), diffuse=(0.2, 0.4, 0.8, 1), att=(1.0, 0.2, 0.1))
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_EXP)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.08)
    gl.glShadeModel(gl.GL_PHONG_WIN)
    grid(gl, 5.0, 8, y=-0.5)


def phong_two_sided(gl):
    """Per-pixel two-sided lighting on the open cylinder, local viewer, separate specular."""
    clear(gl)
    camera(gl, eye=(0.0, 2.6, 3.0), center=(0.0, 0.2, 0.0))
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.5, 2.0, 2.0, 1.0))
    gl.glLightModeli(gl.GL_LIGHT_MODEL_TWO_SIDE, gl.GL_TRUE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_LOCAL_VIEWER, gl.GL_TRUE)
    gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    material(gl, gl.GL_FRONT, diffuse=(0.9, 0.3, 0.2, 1), specular=(0.6, 0.6, 0.6, 1),
             shininess=30.0)
    material(gl, gl.GL_BACK, diffuse=(0.2, 0.4, 0.9, 1), specular=(0.3, 0.8, 0.3, 1),
             shininess=10.0)
    gl.glShadeModel(gl.GL_PHONG_WIN)
    gl.glRotatef(-90.0, 1.0, 0.0, 0.0)
    q = gl.gluNewQuadric()
    gl.gluCylinder(q, 1.0, 0.7, 1.2, 16, 2)


# --------------------------------------------------------------------------------------
# the table
# --------------------------------------------------------------------------------------

CASES = [
    # name, program, width, height
    ("triangle_colors", triangle_colors, W, H),
    ("primitives_smooth", primitives_smooth, W, H),
    ("primitives_flat", primitives_flat, W, H),
    ("fill_rule", fill_rule, W, H),
    ("depth_test_funcs", depth_test_funcs, W, H),
    ("viewports", viewports, W, H),
    ("matrix_stack", matrix_stack, W, H),
    ("directional_diffuse", directional_diffuse, W, H),
    ("directional_specular", directional_specular, W, H),
    ("point_light", point_light, W, H),
    ("point_attenuation", point_attenuation, W, H),
    ("attenuation_directional", attenuation_directional, W, H),
    ("spot_cutoff", spot_cutoff, 200, 150),
    ("spot_exponent", spot_exponent, W, H),
    ("spot_ambient_outside", spot_ambient_outside, W, H),
    ("spot_directional", spot_directional, W, H),
    ("multiple_lights", multiple_lights, 200, 150),
    ("eight_lights", eight_lights, W, H),
    ("light_positions", light_positions, W, H),
    ("local_viewer", local_viewer, W, H),
    ("two_sided_cylinder", two_sided_cylinder, W, H),
    ("one_sided_cylinder", one_sided_cylinder, W, H),
    ("separate_specular", separate_specular, W, H),
    ("emission_and_global_ambient", emission_and_global_ambient, W, H),
    ("color_material", color_material, W, H),
    ("color_material_modes", color_material_modes, W, H),
    ("material_in_begin_end", material_in_begin_end, W, H),
    ("shininess_zero", shininess_zero, W, H),
    ("normalize_nonuniform", normalize_nonuniform, W, H),
    ("rescale_nonuniform", rescale_nonuniform, W, H),
    ("rescale_uniform", rescale_uniform, W, H),
    ("unnormalized_scaled", unnormalized_scaled, W, H),
    ("flat_provoking", flat_provoking, W, H),
    ("fog_linear", fog_linear, W, H),
    ("fog_exp", fog_exp, W, H),
    ("fog_exp2", fog_exp2, W, H),
    ("fog_unlit", fog_unlit, W, H),
    ("near_clip", near_clip, W, H),
    ("near_clip_flat", near_clip_flat, W, H),
    ("cull_back", cull_back, W, H),
    ("cull_front_cw", cull_front_cw, W, H),
    ("display_lists", display_lists, W, H),
    ("vertex_arrays", vertex_arrays, W, H),
    ("glu_quadrics", glu_quadrics, W, H),
    ("glut_solids", glut_solids, 200, 150),
    ("teapot_lecture", teapot_lecture, 200, 150),
    ("scissor_clear", scissor_clear, W, H),
    ("phong_sphere", phong_sphere, W, H),
    ("phong_lights", phong_lights, W, H),
    ("phong_two_sided", phong_two_sided, W, H),
]



# --------------------------------------------------------------------------------------
# exact halfway colours: reported, not held to the targets
# --------------------------------------------------------------------------------------

def tie_ambient_product(gl):
    """A sphere lit only by the global ambient, 0.6 x 0.5 = 0.3: 0.3 x 255 rounds to
    76.5 in float32, exactly halfway, so every pixel's level is decided by the last
    bit of its perspective interpolation (Mesa: 76 or 77 in a noise pattern)."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.6, 0.4, 0.2, 1.0))
    material(gl, ambient=(0.5, 0.7, 0.9, 1.0))
    sphere(gl)


def tie_integer_grid(gl):
    """Colour gradients between integer window positions: along whole lines of pixels
    the colour is exactly halfway between two 8-bit levels."""
    clear(gl, depth=False)
    ortho2d(gl)
    gl.glBegin(gl.GL_TRIANGLE_FAN)
    for c, p in zip([(1, 0, 0), (0, 0, 1), (1, 1, 0), (0, 1, 1)],
                    [(105, 25), (124, 6), (126, 40), (100, 46)]):
        gl.glColor3f(*c)
        gl.glVertex2f(*p)
    gl.glEnd()


TIE_CASES = [
    ("tie_ambient_product", tie_ambient_product, W, H),
    ("tie_integer_grid", tie_integer_grid, W, H),
]
