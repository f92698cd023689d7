"""llvmpipe sets its attribute planes up in the buffer's y-down frame (OSMesa's surface
is Y_0_TOP: the state tracker flips the viewport, rows count from the top), and so
does shadelab (``pipeline._window_f32``, ``planes.plane_y``): the Gouraud colours of
``redbook_smooth.py``'s triangle, read back as float32 from a GL_FLOAT OSMesa buffer,
equal shadelab's colour buffer bit for bit. In GL's y-up window frame 5929 of these
9480 channel values were 1 ulp apart, which at 8 bits showed on the exact k + 1/2
ties (111 pixels of that program). Perspective-divided colours still differ by a few
ulp in either frame (docs/dev/llvmpipe.md), so this asks an affine triangle."""

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

pytestmark = pytest.mark.mesa

W, H = 160, 120


def _smooth_triangle(gl):
    """smooth.c: red, green, blue corners under gluOrtho2D(0, 40, 0, 30)."""
    gl.glClearColor(0.0, 0.0, 0.0, 0.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glOrtho(0.0, 40.0, 0.0, 30.0, -1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glBegin(gl.GL_TRIANGLES)
    for c, v in (((1.0, 0.0, 0.0), (5.0, 5.0)), ((0.0, 1.0, 0.0), (25.0, 5.0)),
                 ((0.0, 0.0, 1.0), (5.0, 25.0))):
        gl.glColor3f(*c)
        gl.glVertex2f(*v)
    gl.glEnd()


def _mesa_float(gl):
    """In the Mesa worker: the triangle drawn into a GL_FLOAT OSMesa buffer, (H, W, 4)
    float32 bottom row first."""
    from OpenGL import GL, osmesa
    ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 0, 0, 0, None)
    buf = (GL.GLfloat * (W * H * 4))()
    if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_FLOAT, W, H):
        raise RuntimeError("OSMesaMakeCurrent(GL_FLOAT) failed")
    try:
        GL.glViewport(0, 0, W, H)
        _smooth_triangle(gl)
        GL.glFinish()
        return np.frombuffer(buf, np.float32).reshape(H, W, 4).copy()
    finally:
        osmesa.OSMesaDestroyContext(ctx)


def test_gouraud_colours_are_llvmpipes_to_the_bit():
    theirs = mesa.call(_mesa_float, width=8, height=8)
    with G.Context(W, H) as ctx:
        _smooth_triangle(G)
        G.glFinish()
        ours = ctx.color.copy()
    cov = theirs[..., 3] > 0
    assert cov.sum() == 3160
    same = ours[cov] == theirs[cov][:, :3]
    assert same.all(), f"{(~same).sum()} of {same.size} channel values differ"
