"""Front and back buffers, glDrawBuffer/glReadBuffer, and framebuffers without depth
(OpenGL 2.1 sections 4.1.5, 4.2.1, 4.3.2), on shadelab.gl and against Mesa."""

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

# (call, argument) whose outcome on a single-buffered framebuffer OpenGL 2.1 and Mesa agree
# on; Mesa's OSMesa also accepts GL_BACK and GL_BACK_LEFT there (its back buffer is the
# front one) and, following OpenGL 3, glReadBuffer(GL_NONE / GL_FRONT_AND_BACK)
AGREED = [("glDrawBuffer", "GL_FRONT_RIGHT"), ("glDrawBuffer", "GL_AUX0"),
          ("glDrawBuffer", "GL_FRONT_AND_BACK"), ("glDrawBuffer", "GL_NONE"),
          ("glDrawBuffer", "GL_LEFT"), ("glDrawBuffer", "GL_FRONT_LEFT"),
          ("glDrawBuffer", "GL_FRONT"), ("glReadBuffer", "GL_FRONT"),
          ("glReadBuffer", "GL_AUX1"), ("glReadBuffer", "GL_LEFT"),
          ("glReadBuffer", "GL_FRONT_LEFT"), ("glReadBuffer", "GL_RIGHT"),
          ("glDrawBuffer", 0x1234), ("glReadBuffer", 0x1234)]


def buffer_calls(gl):
    out = []
    for fn, arg in AGREED:
        getattr(gl, fn)(getattr(gl, arg) if isinstance(arg, str) else arg)
        out.append((fn, arg, int(gl.glGetError()), int(gl.glGetIntegerv(gl.GL_DRAW_BUFFER)),
                    int(gl.glGetIntegerv(gl.GL_READ_BUFFER))))
    out.append(int(gl.glGetIntegerv(gl.GL_DOUBLEBUFFER)))
    return out


@pytest.mark.mesa
def test_single_buffered_errors_and_state_match_mesa():
    with G.Context(8, 8):
        ours = buffer_calls(G)
    assert ours == mesa.call(buffer_calls)


def _pixel(fmt_buffer):
    G.glReadBuffer(fmt_buffer)
    return G.glReadPixels(0, 0, 1, 1, G.GL_RGB, G.GL_UNSIGNED_BYTE).reshape(3).tolist()


def test_double_buffered_front_and_back():
    with G.Context(4, 4, double_buffer=True):
        assert G.glGetIntegerv(G.GL_DOUBLEBUFFER) == 1
        assert G.glGetIntegerv(G.GL_DRAW_BUFFER) == G.GL_BACK
        assert G.glGetIntegerv(G.GL_READ_BUFFER) == G.GL_BACK
        G.glClearColor(1, 0, 0, 1)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        G.current_context().swap_buffers()            # what glutSwapBuffers does
        G.glClearColor(0, 0, 1, 1)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        assert _pixel(G.GL_FRONT) == [255, 0, 0] and _pixel(G.GL_BACK) == [0, 0, 255]
        G.glDrawBuffer(G.GL_FRONT)
        G.glClearColor(0, 1, 0, 1)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        assert _pixel(G.GL_FRONT_LEFT) == [0, 255, 0] and _pixel(G.GL_BACK_LEFT) == [0, 0, 255]
        G.glDrawBuffer(G.GL_NONE)                      # colour writes go nowhere
        G.glClearColor(1, 1, 1, 1)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        assert _pixel(G.GL_LEFT) == [0, 255, 0] and _pixel(G.GL_BACK) == [0, 0, 255]
        assert G.glGetError() == G.GL_NO_ERROR
        with pytest.raises(NotImplementedError, match="GL_FRONT_AND_BACK"):
            G.glDrawBuffer(G.GL_FRONT_AND_BACK)


def test_single_buffered_has_no_back_buffer():
    with G.Context(4, 4):
        G.glDrawBuffer(G.GL_BACK)
        assert G.glGetError() == G.GL_INVALID_OPERATION
        G.glReadBuffer(G.GL_NONE)
        assert G.glGetError() == G.GL_INVALID_ENUM
        assert G.glGetIntegerv(G.GL_DRAW_BUFFER) == G.GL_FRONT


def test_no_depth_buffer():
    with G.Context(4, 4, depth_bits=0):
        assert G.glGetIntegerv(G.GL_DEPTH_BITS) == 0
        G.glReadPixels(0, 0, 1, 1, G.GL_DEPTH_COMPONENT, G.GL_FLOAT)
        assert G.glGetError() == G.GL_INVALID_OPERATION
        G.glReadPixels(0, 0, 1, 1, G.GL_STENCIL_INDEX, G.GL_UNSIGNED_BYTE)
        assert G.glGetError() == G.GL_INVALID_OPERATION


# a GLUT program that asks for no depth buffer yet enables the depth test: the far square,
# drawn last, must cover the near one, as on a window without a depth buffer
NO_DEPTH = """
from OpenGL.GL import *
from OpenGL.GLUT import *
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glColor3f(1, 0, 0); glBegin(GL_QUADS)
    for x, y in ((-0.8, -0.8), (0.4, -0.8), (0.4, 0.4), (-0.8, 0.4)): glVertex3f(x, y, -0.5)
    glEnd()
    glColor3f(0, 0, 1); glBegin(GL_QUADS)
    for x, y in ((-0.4, -0.4), (0.8, -0.4), (0.8, 0.8), (-0.4, 0.8)): glVertex3f(x, y, 0.5)
    glEnd()
    glutSwapBuffers()
glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE%s)
glutInitWindowSize(32, 32)
glutCreateWindow("no depth")
glutDisplayFunc(display)
glutMainLoop()
"""


@pytest.mark.mesa
@pytest.mark.parametrize("depth", ["", " | GLUT_DEPTH"])
def test_glut_display_mode_depth_as_on_mesa(tmp_path, depth):
    from tests.oracles import glut_mesa
    prog = tmp_path / "nodepth.py"
    prog.write_text(NO_DEPTH % depth)
    ours = G.run_program(prog, frames=1)[0].info["rgba"][::-1]
    ref = glut_mesa.run(prog, frames=1)
    assert ref["error"] is None
    np.testing.assert_array_equal(ours, ref["frames"][0])
    blue_on_top = ours[16, 10, 2] == 255          # where the squares overlap
    assert blue_on_top == (depth == "")
