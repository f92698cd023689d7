"""Fog coordinates (GL 1.4 / EXT_fog_coord: ``glFog(GL_FOG_COORDINATE_SOURCE,
GL_FOG_COORDINATE)``, ``glFogCoord*``): fog reads each vertex's fog coordinate in place of
its eye-plane distance. Compared with Mesa pixel for pixel: triangles with a coordinate per
vertex (negative ones too), a display list whose first vertices inherit the coordinate
current when it runs, lines and points, and GL_FRAGMENT_DEPTH switched back."""

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

W = H = 48


def fog_program(gl, mode):
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, mode)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.9, 0.5, 0.1, 1.0))
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogf(gl.GL_FOG_END, 2.0)
    gl.glFogf(gl.GL_FOG_DENSITY, 0.8)
    gl.glFogi(gl.GL_FOG_COORDINATE_SOURCE, gl.GL_FOG_COORDINATE)
    gl.glBegin(gl.GL_TRIANGLES)                       # a coordinate per vertex
    for f, (x, y) in zip((0.0, 1.0, -1.7), ((-1, -1), (0, -1), (-1, 0))):
        gl.glColor3f(0.2, 0.4, 0.9)
        gl.glFogCoordf(f)
        gl.glVertex2f(x, y)
    gl.glEnd()
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBegin(gl.GL_QUADS)                           # the first two inherit
    gl.glColor3f(0.3, 0.9, 0.3)
    gl.glVertex2f(0.1, -1.0)
    gl.glVertex2f(1.0, -1.0)
    gl.glFogCoordf(1.9)
    gl.glVertex2f(1.0, -0.1)
    gl.glVertex2f(0.1, -0.1)
    gl.glEnd()
    gl.glEndList()
    gl.glFogCoordf(0.6)
    gl.glCallList(lst)
    gl.glBegin(gl.GL_LINES)
    gl.glColor3f(1.0, 1.0, 1.0)
    gl.glFogCoordfv([0.2])
    gl.glVertex2f(-0.9, 0.3)
    gl.glFogCoordd(1.8)
    gl.glVertex2f(0.9, 0.5)
    gl.glEnd()
    gl.glPointSize(3.0)
    gl.glBegin(gl.GL_POINTS)
    gl.glFogCoordf(1.2)
    gl.glVertex2f(0.5, 0.8)
    gl.glEnd()
    gl.glFogi(gl.GL_FOG_COORDINATE_SOURCE, gl.GL_FRAGMENT_DEPTH)
    gl.glBegin(gl.GL_TRIANGLES)                       # the depth again
    gl.glColor3f(0.9, 0.9, 0.2)
    gl.glVertex3f(-0.9, 0.6, 0.5)
    gl.glVertex3f(-0.2, 0.6, -0.5)
    gl.glVertex3f(-0.5, 0.95, 0.0)
    gl.glEnd()


@pytest.mark.mesa
@pytest.mark.parametrize("mode", ["GL_LINEAR", "GL_EXP", "GL_EXP2"])
def test_fog_coordinates_are_mesa_s(mode):
    theirs = mesa.render(fog_program, W, H, args=(getattr(G, mode),))
    with G.Context(W, H):
        fog_program(G, getattr(G, mode))
        ours = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE)).reshape(H, W, 4)
    d = np.abs(ours[..., :3].astype(int) - theirs[..., :3].astype(int)).max(-1)
    covered = (theirs[..., :3] != [26, 26, 26]).any(-1)
    assert covered.sum() > 400
    assert (d <= 1).all(), (d.max(), np.argwhere(d > 1)[:5])
    assert (d == 0).mean() >= 0.99


def test_fog_coordinate_state():
    with G.Context(4, 4):
        assert G.glGetIntegerv(G.GL_FOG_COORD_SRC) == G.GL_FRAGMENT_DEPTH
        G.glFogi(G.GL_FOG_COORDINATE_SOURCE, G.GL_FOG_COORDINATE)
        assert G.glGetIntegerv(G.GL_FOG_COORD_SRC) == G.GL_FOG_COORDINATE
        G.glFogCoordfEXT(0.25)
        assert float(G.glGetFloatv(G.GL_CURRENT_FOG_COORD)) == 0.25
        G.glFogi(G.GL_FOG_COORDINATE_SOURCE, G.GL_LINEAR)
        assert G.glGetError() == G.GL_INVALID_ENUM
        G.glPushAttrib(G.GL_FOG_BIT)
        G.glFogi(G.GL_FOG_COORDINATE_SOURCE, G.GL_FRAGMENT_DEPTH)
        G.glPopAttrib()
        assert G.glGetIntegerv(G.GL_FOG_COORD_SRC) == G.GL_FOG_COORDINATE


def fog_array_program(gl):
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogfv(gl.GL_FOG_COLOR, (1.0, 1.0, 1.0, 1.0))
    gl.glFogf(gl.GL_FOG_START, 0.0)
    gl.glFogf(gl.GL_FOG_END, 1.0)
    gl.glFogi(gl.GL_FOG_COORD_SRC, gl.GL_FOG_COORD)
    pos = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]], np.float32)
    fog = np.array([0.0, 0.3, 1.0, 0.6], np.float32)
    gl.glColor3f(0.0, 0.2, 0.8)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, pos)
    gl.glFogCoordPointer(gl.GL_FLOAT, 0, fog)
    gl.glDrawArrays(gl.GL_TRIANGLE_FAN, 0, 4)
    gl.glDisableClientState(gl.GL_FOG_COORD_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


@pytest.mark.mesa
def test_fog_coordinate_arrays_are_mesa_s():
    theirs = mesa.render(fog_array_program, W, H)
    with G.Context(W, H):
        fog_array_program(G)
        assert not G.glIsEnabled(G.GL_FOG_COORD_ARRAY)
        ours = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE)).reshape(H, W, 4)
    d = np.abs(ours[..., :3].astype(int) - theirs[..., :3].astype(int)).max(-1)
    assert ours[..., 0].std() > 20            # the coordinates, not the depth, decide
    assert (d <= 1).all(), d.max()
    assert (d == 0).mean() >= 0.99
