"""Selection (OpenGL 2.1 section 5.2): glRenderMode(GL_SELECT), glSelectBuffer, the name
stack and gluPickMatrix, on shadelab.gl and against Mesa's llvmpipe.

Hit depths are compared as PyOpenGL returns them (near/far in [0, 1], the record's unsigned
integers divided by 2^32 - 1) within DEPTH_TOL: Mesa scales window z by 2^32 - 1 in single
precision (a 24-bit mantissa), so its integers carry about 2^8 units of rounding near 1.0;
2^-20 of the range (4096 units of 2^32) allows that and the float32 vertex transform, and
still tells apart depths 1/2^20 apart.
"""

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

DEPTH_TOL = 2.0 ** -20

# (x0, z) of three overlapping triangles named 1, 2, 3; each is tilted in z
TRIANGLES = [(-0.8, 0.3), (0.0, -0.5), (-0.4, 0.1)]
PICKS = [(10, 16), (16, 16), (20, 10), (2, 2), (27, 22), (16, 29)]


def _hits(records):
    return [(float(h.near), float(h.far), [int(n) for n in h.names]) for h in records]


def pick_triangles(gl, x, y, cull):
    gl.glSelectBuffer(64)
    vp = gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(0)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPickMatrix(x, y, 5, 5, vp)
    gl.glOrtho(-1, 1, -1, 1, -1, 1)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
    for i, (x0, z) in enumerate(TRIANGLES):
        gl.glLoadName(i + 1)
        gl.glBegin(gl.GL_TRIANGLES)
        if i == 1:                                  # clockwise: culled as a back face
            gl.glVertex3f(x0, -0.5, z)
            gl.glVertex3f(x0 + 0.4, 0.5, z + 0.4)
            gl.glVertex3f(x0 + 0.8, -0.5, z - 0.2)
        else:
            gl.glVertex3f(x0, -0.5, z)
            gl.glVertex3f(x0 + 0.8, -0.5, z - 0.2)
            gl.glVertex3f(x0 + 0.4, 0.5, z + 0.4)
        gl.glEnd()

    depth = int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH))
    mode = int(gl.glGetIntegerv(gl.GL_RENDER_MODE))
    hits = gl.glRenderMode(gl.GL_RENDER)
    return (_hits(hits), depth, mode, int(gl.glGetIntegerv(gl.GL_RENDER_MODE)),
            int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH)), int(gl.glGetError()))


def nested_names(gl):
    """Red Book select.c style: a named group of lines, points and a clipped triangle in a
    perspective view, names nested two deep."""
    gl.glSelectBuffer(128)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glFrustum(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPushName(7)
    gl.glPushName(1)
    gl.glBegin(gl.GL_LINES)                       # crosses the near plane
    gl.glVertex3f(0.0, 0.0, -0.5)
    gl.glVertex3f(0.2, 0.1, -4.0)
    gl.glEnd()
    gl.glLoadName(2)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0.1, 0.1, -3.0)
    gl.glVertex3f(50.0, 0.0, -3.0)                 # outside: no hit of its own
    gl.glEnd()
    gl.glPopName()
    gl.glPushName(3)
    gl.glBegin(gl.GL_TRIANGLES)                    # crosses the side planes
    gl.glVertex3f(-3.0, -1.0, -2.0)
    gl.glVertex3f(3.0, -1.0, -2.0)
    gl.glVertex3f(0.0, 9.0, -8.0)
    gl.glEnd()
    gl.glLoadName(4)
    gl.glBegin(gl.GL_TRIANGLES)                    # wholly outside: no record
    gl.glVertex3f(5.0, 5.0, -2.0)
    gl.glVertex3f(6.0, 5.0, -2.0)
    gl.glVertex3f(5.0, 6.0, -2.0)
    gl.glEnd()
    gl.glPopName()
    gl.glPopName()
    gl.glDepthRange(0.25, 0.75)
    gl.glBegin(gl.GL_QUADS)                        # no names: a record with count 0
    gl.glVertex3f(-0.1, -0.1, -5.0)
    gl.glVertex3f(0.1, -0.1, -5.0)
    gl.glVertex3f(0.1, 0.1, -2.0)
    gl.glVertex3f(-0.1, 0.1, -2.0)
    gl.glEnd()
    return _hits(gl.glRenderMode(gl.GL_RENDER))


def raster_pos_and_polygon_modes(gl):
    """A valid raster position is a hit; glBitmap and glDrawPixels neither hit nor draw; a
    triangle in glPolygonMode(GL_LINE) hits where its clipped edges lie, not its inside."""
    gl.glSelectBuffer(64)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(1)
    gl.glRasterPos3f(0.0, 0.0, 0.5)
    gl.glLoadName(2)
    gl.glBitmap(0, 0, 0, 0, 1, 0, None)
    gl.glLoadName(3)
    gl.glRasterPos3f(0.2, 0.0, -0.25)
    gl.glLoadName(4)
    gl.glDrawPixels(2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, np.full(8, 200, np.uint8))
    gl.glRasterPos3f(0.0, 0.0, 2.0)                # outside: invalid, no hit
    gl.glLoadName(5)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_LINE)
    gl.glBegin(gl.GL_TRIANGLES)                    # only the corners (+-1, 1) are inside
    gl.glVertex3f(-3, -3, 0.9)
    gl.glVertex3f(3, -3, 0.9)
    gl.glVertex3f(0, 3, -0.9)
    gl.glEnd()
    gl.glLoadName(6)
    gl.glPolygonMode(gl.GL_FRONT_AND_BACK, gl.GL_FILL)
    gl.glBegin(gl.GL_TRIANGLES)                    # filled, the same triangle covers z 0.35..0.65
    gl.glVertex3f(-3, -3, 0.9)
    gl.glVertex3f(3, -3, 0.9)
    gl.glVertex3f(0, 3, -0.9)
    gl.glEnd()
    hits = _hits(gl.glRenderMode(gl.GL_RENDER))
    px = gl.glReadPixels(8, 8, 2, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    px = np.frombuffer(px, np.uint8) if isinstance(px, bytes) else np.asarray(px, np.uint8)
    return hits, px.reshape(-1).tolist()


def overflow_and_errors(gl):
    out = []
    try:
        gl.glSelectBuffer(-1)                      # PyOpenGL cannot make the array
        out.append(("negative size", int(gl.glGetError())))
    except ValueError:
        out.append(("negative size", "ValueError"))
    gl.glRenderMode(0x1234)
    out.append(("bad mode", int(gl.glGetError())))
    gl.glPushName(3)                               # ignored outside GL_SELECT
    gl.glPopName()
    gl.glPopName()
    gl.glLoadName(1)
    out.append(("names in GL_RENDER", int(gl.glGetError()),
                int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH))))
    gl.glSelectBuffer(4)
    out.append(("size", int(gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE)),
                int(gl.glGetIntegerv(gl.GL_MAX_NAME_STACK_DEPTH))))
    out.append(("enter", gl.glRenderMode(gl.GL_SELECT)))
    gl.glSelectBuffer(8)
    out.append(("buffer in GL_SELECT", int(gl.glGetError()),
                int(gl.glGetIntegerv(gl.GL_SELECTION_BUFFER_SIZE))))
    gl.glLoadName(1)
    out.append(("load on empty stack", int(gl.glGetError())))
    gl.glPopName()
    out.append(("underflow", int(gl.glGetError())))
    for i in range(64):
        gl.glPushName(i)
    out.append(("64 names", int(gl.glGetError())))
    gl.glPushName(64)
    out.append(("overflow", int(gl.glGetError()),
                int(gl.glGetIntegerv(gl.GL_NAME_STACK_DEPTH))))
    gl.glInitNames()
    gl.glPushName(1)
    gl.glPushName(2)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0, 0, 0)
    gl.glEnd()
    gl.glPopName()                                 # the record needs 5 values; 4 fit
    try:
        r = gl.glRenderMode(gl.GL_RENDER)
    except Exception:  # noqa: BLE001  (PyOpenGL raises its GLError where C returns -1)
        r = -1
    out.append(("overflowed", r if isinstance(r, int) else len(r), int(gl.glGetError())))
    gl.glSelectBuffer(8)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glBegin(gl.GL_POINTS)
    gl.glVertex3f(0, 0, 0.5)
    gl.glEnd()
    out.append(("after overflow", _hits(gl.glRenderMode(gl.GL_RENDER)), int(gl.glGetError())))
    return out


@pytest.mark.mesa
def test_raster_pos_pixels_and_polygon_modes_match_mesa():
    with G.Context(16, 16):
        ours = raster_pos_and_polygon_modes(G)
    theirs = mesa.call(raster_pos_and_polygon_modes)
    assert [h[2] for h in ours[0]] == [[1], [3], [5], [6]]
    _close(ours[0], theirs[0])
    assert ours[1] == theirs[1] == [0] * 8                    # nothing drawn


def picksquare(gl, x, y):
    """The Red Book's picksquare.c: a 3 x 3 board of squares named (row, column) with two
    names each, drawn from a display list under a perspective pick region of a 60 x 60
    window; returns the hits under window pixel (x, y)."""
    gl.glSelectBuffer(512)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glPushName(0)
    vp = gl.glGetIntegerv(gl.GL_VIEWPORT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.gluPickMatrix(float(x), float(60 - y), 5.0, 5.0, vp)
    gl.gluPerspective(50.0, 1.0, 1.0, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(-1.5, -1.5, -4.0)
    gl.glRotatef(-25.0, 1.0, 0.0, 0.0)            # the board tilts: each row at its own depth
    board = gl.glGenLists(1)
    gl.glNewList(board, gl.GL_COMPILE)
    for i in range(3):
        gl.glLoadName(i)
        for j in range(3):
            gl.glPushName(j)
            gl.glColor3f(i / 3.0, j / 3.0, 0.5)
            gl.glRecti(i, j, i + 1, j + 1)
            gl.glPopName()
    gl.glEndList()
    gl.glCallList(board)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glFlush()
    return _hits(gl.glRenderMode(gl.GL_RENDER)), int(gl.glGetError())


@pytest.mark.mesa
def test_picksquare_program_matches_mesa():
    names = set()
    for x, y in [(30, 30), (8, 50), (52, 12), (45, 40), (16, 22), (30, 2)]:
        with G.Context(60, 60):
            ours = picksquare(G, x, y)
        theirs = mesa.call(picksquare, x, y, width=60, height=60)
        _close(ours[0], theirs[0])
        assert ours[1] == theirs[1] == 0
        names.update(tuple(h[2]) for h in ours[0])
    assert len(names) >= 5                                    # several squares picked


def pick_spheres(gl, x, y, front_face):
    """GLU spheres and a cylinder under gluPerspective, back faces culled (GL_CW front faces
    flip which side that is): the min/max z of each hit come from triangles cut by the
    pick region's planes."""
    gl.glSelectBuffer(256)
    gl.glRenderMode(gl.GL_SELECT)
    gl.glInitNames()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPickMatrix(float(x), float(y), 3.0, 3.0, gl.glGetIntegerv(gl.GL_VIEWPORT))
    gl.gluPerspective(45.0, 1.0, 1.0, 20.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -6.0)
    gl.glEnable(gl.GL_CULL_FACE)
    gl.glFrontFace(front_face)
    q = gl.gluNewQuadric()
    for name, (tx, tz, r) in enumerate([(-1.0, 0.0, 1.2), (0.8, -1.5, 1.5), (0.0, 1.5, 0.5)]):
        gl.glPushName(name + 10)
        gl.glPushMatrix()
        gl.glTranslatef(tx, 0.0, tz)
        gl.gluSphere(q, r, 16, 12)
        gl.glPopMatrix()
        gl.glPopName()
    gl.glPushName(20)
    gl.glBegin(gl.GL_TRIANGLE_STRIP)             # a strip: alternate windings
    for i in range(6):
        gl.glVertex3f(-2.0 + 0.8 * i, -1.0 + 2.0 * (i % 2), -1.0 - 0.3 * i)
    gl.glEnd()
    gl.glPopName()
    return _hits(gl.glRenderMode(gl.GL_RENDER)), int(gl.glGetError())


@pytest.mark.mesa
@pytest.mark.parametrize("front_face", ["GL_CCW", "GL_CW"])
def test_pick_culled_spheres_and_strip_match_mesa(front_face):
    count = 0
    for x, y in [(20, 32), (40, 32), (32, 32), (32, 10), (5, 60), (47, 20)]:
        with G.Context(64, 64):
            ours = pick_spheres(G, x, y, getattr(G, front_face))
        theirs = mesa.call(pick_spheres, x, y, getattr(G, front_face), width=64, height=64)
        _close(ours[0], theirs[0])
        assert ours[1] == theirs[1] == 0
        count += len(ours[0])
    assert count >= 6


def select_without_buffer(gl):
    # the error only: Mesa enters GL_SELECT all the same (the specification keeps the mode,
    # as shadelab does), after which PyOpenGL cannot leave it
    gl.glRenderMode(gl.GL_SELECT)
    return int(gl.glGetError())


def _close(ours, theirs):
    assert len(ours) == len(theirs), (ours, theirs)
    for (n0, f0, a), (n1, f1, b) in zip(ours, theirs):
        assert a == b, (ours, theirs)
        assert abs(n0 - n1) <= DEPTH_TOL and abs(f0 - f1) <= DEPTH_TOL, (ours, theirs)


@pytest.mark.mesa
@pytest.mark.parametrize("cull", [False, True])
def test_pick_matrix_hits_match_mesa(cull):
    nonempty = 0
    for x, y in PICKS:
        with G.Context(32, 32):
            ours = pick_triangles(G, x, y, cull)
            drawn = G.glReadPixels(0, 0, 32, 32, G.GL_RGBA, G.GL_UNSIGNED_BYTE)
        theirs = mesa.call(pick_triangles, x, y, cull, width=32, height=32)
        _close(ours[0], theirs[0])
        assert ours[1:] == theirs[1:]
        assert not np.asarray(drawn).any()                    # nothing reached the pixels
        nonempty += bool(ours[0])
    assert nonempty >= 3                                      # the picks do hit something


@pytest.mark.mesa
def test_nested_names_and_clipped_depths_match_mesa():
    with G.Context(16, 16):
        ours = nested_names(G)
    theirs = mesa.call(nested_names)
    assert len(ours) == 4
    _close(ours, theirs)


@pytest.mark.mesa
def test_overflow_and_errors_match_mesa():
    with G.Context(16, 16):
        ours = overflow_and_errors(G)
    theirs = mesa.call(overflow_and_errors)
    assert ours[:-1] == theirs[:-1]
    _close(ours[-1][1], theirs[-1][1])
    assert ours[-1][2] == theirs[-1][2] == 0
    with G.Context(16, 16):
        assert select_without_buffer(G) == G.GL_INVALID_OPERATION
        assert G.glGetIntegerv(G.GL_RENDER_MODE) == G.GL_RENDER
    assert mesa.call(select_without_buffer) == G.GL_INVALID_OPERATION


def test_hit_depth_closed_form():
    """One triangle at eye z -2 .. -4 under glOrtho(.., 1, 5): window z (d - 1) / 4."""
    with G.Context(8, 8):
        G.glSelectBuffer(16)
        G.glRenderMode(G.GL_SELECT)
        G.glInitNames()
        G.glPushName(9)
        G.glMatrixMode(G.GL_PROJECTION)
        G.glOrtho(-1, 1, -1, 1, 1, 5)
        G.glBegin(G.GL_TRIANGLES)
        G.glVertex3f(-0.5, -0.5, -2)
        G.glVertex3f(0.5, -0.5, -4)
        G.glVertex3f(0, 0.5, -3)
        G.glEnd()
        (h,) = G.glRenderMode(G.GL_RENDER)
        assert h.names == [9] and h[2] == [9]
        assert abs(h.near - 0.25) < 1e-6 and abs(h.far - 0.75) < 1e-6


def test_feedback_needs_a_buffer_and_reports_overflow():
    """(Feedback records against Mesa: tests/conformance/test_state.py.)"""
    with G.Context(8, 8):
        G.glRenderMode(G.GL_FEEDBACK)
        assert G.glGetError() == G.GL_INVALID_OPERATION
        assert G.glGetIntegerv(G.GL_RENDER_MODE) == G.GL_RENDER
        G.glFeedbackBuffer(8, 0x1234)
        assert G.glGetError() == G.GL_INVALID_ENUM
        buf = G.glFeedbackBuffer(4, G.GL_2D)
        assert G.glGetIntegerv(G.GL_FEEDBACK_BUFFER_SIZE) == 4
        G.glRenderMode(G.GL_FEEDBACK)
        G.glFeedbackBuffer(4, G.GL_2D)
        assert G.glGetError() == G.GL_INVALID_OPERATION
        G.glBegin(G.GL_POINTS)
        G.glVertex2f(0.0, 0.0)
        G.glVertex2f(0.5, 0.5)
        G.glEnd()
        assert G.glRenderMode(G.GL_RENDER) == -1            # 6 values, room for 4
        assert list(buf) == [G.GL_POINT_TOKEN, 4.0, 4.0, G.GL_POINT_TOKEN]
        G.glRenderMode(G.GL_FEEDBACK)
        G.glPassThrough(3.0)
        recs = G.glRenderMode(G.GL_RENDER)
        assert [(int(t), float(v)) for t, v in recs] == [(G.GL_PASS_THROUGH_TOKEN, 3.0)]
