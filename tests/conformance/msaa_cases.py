"""Multisampling conformance cases: drawn on ``Context(samples=4)`` and on Mesa's llvmpipe
into a 4-sample framebuffer object resolved by glBlitFramebuffer (``mesa.render(...,
samples=4)``). Same conventions as ``gl_cases.py`` (clear to (0, 0, 0, 0), draw with
alpha 1, so a resolved pixel's alpha says how many of its samples were covered).
``MSAA_CASES`` lists (name, program, width, height).
"""

from __future__ import annotations

from tests.conformance.fragment_cases import _lit_sphere
from tests.conformance.gl_cases import H, W, camera, light, lit, material, ortho2d, sphere


def _clear(gl):
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClearDepth(1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)


def msaa_rotated_cube(gl):
    """A lit cube turned on two axes: every silhouette edge is slanted."""
    _clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    lit(gl)
    light(gl, 0, position=(2.0, 3.0, 4.0, 0.0))
    material(gl, diffuse=(0.8, 0.5, 0.3, 1.0), ambient=(0.2, 0.2, 0.2, 1.0))
    gl.glRotatef(33.0, 1.0, 0.0, 0.0)
    gl.glRotatef(27.0, 0.0, 1.0, 0.0)
    gl.glutSolidCube(1.6)


def msaa_thin_triangles(gl):
    """A fan of long triangles a fraction of a pixel wide (partly covered pixels all
    along), in flat colours."""
    _clear(gl)
    ortho2d(gl)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(14):
        x = 6.0 + 8.6 * k
        gl.glColor4f(0.3 + 0.05 * k, 0.9 - 0.05 * k, 0.5, 1.0)
        gl.glVertex2f(x, 4.0)
        gl.glVertex2f(x + 0.35 + 0.1 * k, 4.0)
        gl.glVertex2f(W - x * 0.6, H - 4.0)
    gl.glEnd()


def msaa_depth_overlap(gl):
    """Two lit spheres and a slanted quad crossing them, depth tested: the intersection
    curves are resolved per sample."""
    _clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_DEPTH_TEST)
    lit(gl)
    light(gl, 0, position=(2.0, 3.0, 4.0, 0.0))
    gl.glPushMatrix()
    gl.glTranslatef(-0.5, 0.0, 0.0)
    sphere(gl, 0.9, 24, 16)
    gl.glTranslatef(1.0, 0.1, -0.3)
    material(gl, diffuse=(0.3, 0.7, 0.4, 1.0))
    sphere(gl, 0.8, 24, 16)
    gl.glPopMatrix()
    gl.glDisable(gl.GL_LIGHTING)
    gl.glBegin(gl.GL_QUADS)
    gl.glColor4f(0.2, 0.4, 0.9, 1.0)
    for x, y, z in ((-1.8, -1.0, 0.9), (1.8, -0.6, -0.9), (1.8, 0.4, -0.9), (-1.8, 0.2, 0.9)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def _sphere_backdrop(gl):
    """Cleared, a lit sphere drawn, then lighting and the depth test off and a window-sized
    orthographic view: quads drawn next cover the sphere's edges."""
    _clear(gl)
    _lit_sphere(gl)
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)


def msaa_sample_coverage(gl):
    """glSampleCoverage(0.5): a quad writes two of the four samples of each pixel over a
    lit sphere, then (inverted) another quad the other two."""
    _sphere_backdrop(gl)
    gl.glEnable(gl.GL_SAMPLE_COVERAGE)
    for invert, (x0, x1), c in ((False, (10, 80), (1.0, 0.2, 0.1, 1.0)),
                                (True, (50, 120), (0.1, 0.3, 1.0, 1.0))):
        gl.glSampleCoverage(0.5, invert)
        gl.glColor4f(*c)
        gl.glBegin(gl.GL_QUADS)
        for x, y in ((x0, 15), (x1, 20), (x1, 80), (x0, 75)):
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glDisable(gl.GL_SAMPLE_COVERAGE)


def _alpha_ramp(gl, x0, x1, y0, y1, rgb, a0=0.0, a1=1.0):
    """A quad whose alpha runs from a0 at x0 to a1 at x1."""
    gl.glBegin(gl.GL_QUADS)
    for x, y, a in ((x0, y0, a0), (x1, y0, a1), (x1, y1, a1), (x0, y1, a0)):
        gl.glColor4f(*rgb, a)
        gl.glVertex2f(x, y)
    gl.glEnd()


def msaa_alpha_to_coverage(gl):
    """GL_SAMPLE_ALPHA_TO_COVERAGE: quads whose alpha ramps from 0 to 1 over a lit sphere
    cover 0 to 4 samples of each pixel by their alpha; one with glSampleCoverage(0.5)
    as well, one under the alpha test (GREATER 0.6)."""
    _sphere_backdrop(gl)
    gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE)
    _alpha_ramp(gl, 6, 150, 6, 34, (1.0, 0.3, 0.1))
    gl.glEnable(gl.GL_SAMPLE_COVERAGE)
    gl.glSampleCoverage(0.5, True)
    _alpha_ramp(gl, 6, 150, 40, 66, (0.2, 1.0, 0.3))
    gl.glDisable(gl.GL_SAMPLE_COVERAGE)
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_GREATER, 0.6)
    _alpha_ramp(gl, 6, 150, 72, 100, (0.2, 0.4, 1.0))
    gl.glDisable(gl.GL_ALPHA_TEST)
    gl.glDisable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE)


def msaa_alpha_to_one(gl):
    """GL_SAMPLE_ALPHA_TO_COVERAGE with GL_SAMPLE_ALPHA_TO_ONE under SRC_ALPHA blending:
    the samples the alpha covers take the colour unblended (alpha 1); then alpha-to-one
    alone, which makes a translucent quad opaque."""
    _clear(gl)
    ortho2d(gl)
    gl.glColor4f(0.9, 0.9, 0.2, 1.0)
    gl.glRectf(20, 10, 140, 100)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE)
    gl.glEnable(gl.GL_SAMPLE_ALPHA_TO_ONE)
    _alpha_ramp(gl, 6, 150, 6, 50, (0.1, 0.2, 1.0))
    gl.glDisable(gl.GL_SAMPLE_ALPHA_TO_COVERAGE)
    _alpha_ramp(gl, 6, 150, 58, 104, (1.0, 0.1, 0.4), 0.3, 0.3)
    gl.glDisable(gl.GL_SAMPLE_ALPHA_TO_ONE)
    gl.glDisable(gl.GL_BLEND)


MSAA_CASES = [(f.__name__, f, W, H) for f in (msaa_rotated_cube, msaa_thin_triangles,
                                              msaa_depth_overlap, msaa_sample_coverage,
                                              msaa_alpha_to_coverage, msaa_alpha_to_one)]
