"""Drawing through shadelab.gl: framebuffer reads, submission paths that must agree, and the
lighting semantics that distinguish OpenGL's options (checked against each other and by hand;
tests/conformance compares with Mesa)."""

import numpy as np
import pytest

import shadelab.gl as gl
from shadelab.gl import *  # noqa: F401,F403

W, H = 64, 48


def image(w=W, h=H):
    return np.asarray(glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(h, w, 4)


def scene(lit=True):
    glClearColor(0, 0, 0, 0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40.0, W / H, 1.0, 20.0)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    if lit:
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        glLightfv(GL_LIGHT0, GL_POSITION, (-1.0, 1.0, 1.0, 0.0))
        glMaterialfv(GL_FRONT, GL_SPECULAR, (1, 1, 1, 1))
        glMaterialf(GL_FRONT, GL_SHININESS, 50.0)


def draw_with(fn):
    with gl.Context(W, H):
        scene()
        fn()
        return image()


def test_read_pixels_shapes_and_bytes():
    with gl.Context(5, 3):
        glClearColor(1.0, 0.5, 0.25, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)
        a = glReadPixels(0, 0, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE)
        assert a.shape == (5, 3, 4) and a.dtype == np.uint8     # PyOpenGL's (width, height, c)
        img = a.reshape(3, 5, 4)
        np.testing.assert_array_equal(img[0, 0], [255, 128, 64, 0])   # round half to even
        assert glReadPixels(0, 0, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE, outputType=bytes) == a.tobytes()
        f = glReadPixels(0, 0, 5, 3, GL_RGB, GL_FLOAT)
        assert f.shape == (5, 3, 3) and f.dtype == np.float32
        d = glReadPixels(0, 0, 5, 3, GL_DEPTH_COMPONENT, GL_FLOAT)
        assert d.shape == (5, 3) and np.all(d == 1.0)
        r = glReadPixels(1, 1, 2, 2, GL_RED, GL_UNSIGNED_BYTE)
        assert r.shape == (2, 2) and np.all(r == 255)


def test_bottom_row_first():
    with gl.Context(8, 8):
        glClear(GL_COLOR_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION)
        glOrtho(0, 8, 0, 8, -1, 1)
        glColor3f(1, 0, 0)
        glBegin(GL_QUADS)
        for x, y in ((0, 0), (8, 0), (8, 2), (0, 2)):        # the two lowest rows
            glVertex2f(x, y)
        glEnd()
        img = image(8, 8)
        assert img[:2, :, 0].min() == 255 and img[2:, :, 0].max() == 0


def test_display_list_equals_immediate_mode():
    def geometry():
        q = gluNewQuadric()
        gluSphere(q, 1.2, 16, 10)

    direct = draw_with(geometry)

    def listed():
        n = glGenLists(1)
        glNewList(n, GL_COMPILE)
        geometry()
        glEndList()
        glCallList(n)
    np.testing.assert_array_equal(draw_with(listed), direct)

    def compile_and_execute():
        glNewList(7, GL_COMPILE_AND_EXECUTE)
        geometry()
        glEndList()
    np.testing.assert_array_equal(draw_with(compile_and_execute), direct)


def test_display_list_replays_state_and_uses_the_modelview_at_call_time():
    def listed(translate):
        def run():
            glNewList(3, GL_COMPILE)
            glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.2, 0.9, 0.2, 1))
            glutSolidSphere(0.8, 12, 8)
            glEndList()
            assert glGetMaterialfv(GL_FRONT, GL_DIFFUSE)[1] == pytest.approx(0.8)  # not run
            glTranslatef(translate, 0, 0)
            glCallList(3)
        return run
    a, b = draw_with(listed(0.0)), draw_with(listed(1.0))
    ca, cb = a[..., 3] > 0, b[..., 3] > 0
    xa, xb = np.nonzero(ca)[1].mean(), np.nonzero(cb)[1].mean()
    assert xb > xa + 5                                    # moved right
    assert a[ca][:, 1].max() > a[ca][:, 0].max()          # the list's green material


def test_vertex_arrays_equal_immediate_mode():
    rng = np.random.default_rng(3)
    pos = rng.uniform(-1.2, 1.2, (30, 3)).astype(np.float32)
    nrm = rng.normal(size=(30, 3)).astype(np.float32)
    nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
    col = rng.uniform(0, 1, (30, 4)).astype(np.float32)
    idx = rng.integers(0, 30, 24).astype(np.uint32)

    def immediate():
        glEnable(GL_COLOR_MATERIAL)
        glBegin(GL_TRIANGLES)
        for i in idx:
            glColor4fv(col[i])
            glNormal3fv(nrm[i])
            glVertex3fv(pos[i])
        glEnd()

    def arrays():
        glEnable(GL_COLOR_MATERIAL)
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_NORMAL_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 0, pos)
        glNormalPointer(GL_FLOAT, 0, nrm)
        glColorPointer(4, GL_FLOAT, 0, col)
        glDrawElements(GL_TRIANGLES, len(idx), GL_UNSIGNED_INT, idx)

    def interleaved_vbo():
        glEnable(GL_COLOR_MATERIAL)
        data = np.hstack([pos, nrm, col]).astype(np.float32)
        vbo, ibo = glGenBuffers(2)
        glBindBuffer(GL_ARRAY_BUFFER, vbo)
        glBufferData(GL_ARRAY_BUFFER, data.nbytes, data, GL_STATIC_DRAW)
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo)
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, GL_STATIC_DRAW)
        glEnableClientState(GL_VERTEX_ARRAY)
        glEnableClientState(GL_NORMAL_ARRAY)
        glEnableClientState(GL_COLOR_ARRAY)
        glVertexPointer(3, GL_FLOAT, 40, 0)
        glNormalPointer(GL_FLOAT, 40, 12)
        glColorPointer(4, GL_FLOAT, 40, 24)
        glDrawElements(GL_TRIANGLES, len(idx), GL_UNSIGNED_INT, 0)

    a = draw_with(immediate)
    assert (a[..., 3] > 0).sum() > 200
    np.testing.assert_array_equal(draw_with(arrays), a)
    np.testing.assert_array_equal(draw_with(interleaved_vbo), a)


def test_arrays_in_a_list_are_copied_at_compile_time():
    pos = np.array([[-1, -1, 0], [1, -1, 0], [0, 1, 0]], np.float32)

    def run():
        glDisable(GL_LIGHTING)
        glEnableClientState(GL_VERTEX_ARRAY)
        glVertexPointer(3, GL_FLOAT, 0, pos)
        glNewList(1, GL_COMPILE)
        glDrawArrays(GL_TRIANGLES, 0, 3)
        glEndList()
        pos[:] = 0                             # later changes do not reach the list
        glCallList(1)
    assert (draw_with(run)[..., 3] > 0).sum() > 100


def test_phong_finds_the_highlight_gouraud_misses():
    def coarse(shade):
        def run():
            glShadeModel(shade)
            glLightfv(GL_LIGHT0, GL_POSITION, (0.0, 0.0, 1.0, 0.0))
            glRotatef(90.0, 1.0, 0.0, 0.0)     # poles up and down: no vertex faces us
            glutSolidSphere(1.5, 6, 4)
        return run
    g, p = draw_with(coarse(GL_SMOOTH)), draw_with(coarse(GL_PHONG_WIN))
    assert p[..., :3].max() == 255 and g[..., :3].max() < 250
    f = draw_with(coarse(GL_FLAT))
    assert len(np.unique(f[f[..., 3] > 0][:, :3], axis=0)) <= 24 + 1


def test_normalize_and_rescale_differ_under_nonuniform_scale():
    def scaled(cap, s):
        def run():
            if cap:
                glEnable(cap)
            glScalef(*s)
            glutSolidSphere(1.0, 16, 12)
        return run
    n = draw_with(scaled(GL_NORMALIZE, (1.6, 0.8, 1.2)))
    r = draw_with(scaled(GL_RESCALE_NORMAL, (1.6, 0.8, 1.2)))
    assert not np.array_equal(n, r)
    # under a uniform scale both give unit normals: the same picture
    n = draw_with(scaled(GL_NORMALIZE, (1.3, 1.3, 1.3)))
    r = draw_with(scaled(GL_RESCALE_NORMAL, (1.3, 1.3, 1.3)))
    assert np.abs(n.astype(int) - r.astype(int)).max() <= 1
    none = draw_with(scaled(None, (1.3, 1.3, 1.3)))
    assert none[..., :3].astype(int).sum() < n[..., :3].astype(int).sum()   # shorter normals


def test_spot_outside_cone_gives_nothing_not_even_ambient():
    def run():
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, (0, 0, 0, 1))
        glLightfv(GL_LIGHT0, GL_AMBIENT, (1, 1, 1, 1))
        glLightfv(GL_LIGHT0, GL_DIFFUSE, (0, 0, 0, 1))
        glLightfv(GL_LIGHT0, GL_SPECULAR, (0, 0, 0, 1))
        glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 5, 1))
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, (0, 3, -5))   # points well above the sphere
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 5.0)
        glutSolidSphere(1.0, 12, 8)
    img = draw_with(run)
    cov = img[..., 3] > 0
    assert cov.sum() > 100 and img[cov][:, :3].max() == 0


def test_two_sided_uses_the_back_material():
    def run(two):
        def f():
            glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two)
            glMaterialfv(GL_FRONT, GL_SPECULAR, (0, 0, 0, 1))
            glMaterialfv(GL_BACK, GL_DIFFUSE, (0, 0, 1, 1))
            glMaterialfv(GL_FRONT, GL_DIFFUSE, (1, 0, 0, 1))
            glLightfv(GL_LIGHT0, GL_POSITION, (0, 0, 1, 0))
            glFrontFace(GL_CW)                  # the quad faces away from us
            glNormal3f(0, 0, 1)
            glBegin(GL_QUADS)
            for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                glVertex3f(x, y, 0)
            glEnd()
        return f
    one, two = draw_with(run(0)), draw_with(run(1))
    c = one[..., 3] > 0
    assert one[c][:, 0].max() > 150 and one[c][:, 2].max() < 20      # front material
    assert two[c][:, 2].max() < 20                                   # -n points away: dark
    assert two[c][:, 0].max() < 20                                   # and no front colour


def test_culling_and_front_face():
    def run(front, cull):
        def f():
            glDisable(GL_LIGHTING)
            glEnable(GL_CULL_FACE)
            glFrontFace(front)
            glCullFace(cull)
            glBegin(GL_TRIANGLES)                 # counter-clockwise on screen
            glVertex3f(-1, -1, 0)
            glVertex3f(1, -1, 0)
            glVertex3f(0, 1, 0)
            glEnd()
        return f
    drawn = lambda img: (img[..., 3] > 0).sum()   # noqa: E731
    assert drawn(draw_with(run(GL_CCW, GL_BACK))) > 0
    assert drawn(draw_with(run(GL_CCW, GL_FRONT))) == 0
    assert drawn(draw_with(run(GL_CW, GL_FRONT))) > 0
    assert drawn(draw_with(run(GL_CCW, GL_FRONT_AND_BACK))) == 0


def test_fog_blends_towards_its_colour_with_distance():
    def run():
        glDisable(GL_LIGHTING)
        glEnable(GL_FOG)
        glFogi(GL_FOG_MODE, GL_LINEAR)
        glFogf(GL_FOG_START, 4.0)
        glFogf(GL_FOG_END, 12.0)
        glFogfv(GL_FOG_COLOR, (0, 0, 1, 1))
        glColor3f(1, 0, 0)
        glBegin(GL_QUADS)
        glVertex3f(-2, -1, 0)
        glVertex3f(2, -1, 0)
        glVertex3f(2, -1, -8)
        glVertex3f(-2, -1, -8)
        glEnd()
    img = draw_with(run)
    rows = [r for r in range(H) if (img[r, :, 3] > 0).any()]
    near, far = img[rows[0], W // 2], img[rows[-1], W // 2]
    assert near[0] > far[0] and near[2] < far[2]


def test_quads_split_like_llvmpipe():
    """llvmpipe splits a quad along v1-v3, except in a non-indexed draw wholly inside the
    clip volume (then along v0-v2): the colour at the centre tells which."""
    def centre(inside):
        with gl.Context(64, 64):
            glMatrixMode(GL_PROJECTION)
            glOrtho(0, 64, 0, 64, -1, 1)
            glBegin(GL_QUADS)
            for c, (x, y) in zip(((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)),
                                 ((8, 20), (56, 20), (56, 44), (8, 44))):
                glColor3f(*c)
                glVertex2f(x, y)
            if not inside:                          # a second quad poking out of the view
                for x, y in ((0, 0), (2, 0), (2, 2), (1, 70)):
                    glVertex2f(x, y)
            glEnd()
            return image(64, 64)[32, 32]
    assert centre(True)[1] < 60          # (red + blue) / 2: the v0-v2 split
    assert centre(False)[1] > 190        # (green + white) / 2: the v1-v3 split


def test_gl_phong_win_is_accepted_and_reported():
    with gl.Context(4, 4):
        glShadeModel(GL_PHONG_WIN)
        assert glGetError() == GL_NO_ERROR
        assert glGetIntegerv(GL_SHADE_MODEL) == GL_PHONG_WIN


def test_many_small_primitives_are_drawn_in_order():
    """Later primitives win depth ties under GL_LEQUAL, earlier ones under GL_LESS."""
    def run(func):
        def f():
            glDisable(GL_LIGHTING)
            glDepthFunc(func)
            for c in ((1, 0, 0), (0, 1, 0)):
                glColor3f(*c)
                glBegin(GL_TRIANGLES)
                glVertex3f(-1, -1, 0)
                glVertex3f(1, -1, 0)
                glVertex3f(0, 1, 0)
                glEnd()
        return f
    less, lequal = draw_with(run(GL_LESS)), draw_with(run(GL_LEQUAL))
    c = less[..., 3] > 0
    assert less[c][:, 0].min() == 255 and lequal[c][:, 1].min() == 255


def _quad_in_modes(gl, front, back, facing_back):
    """A colour quad wholly inside the view, drawn in polygon modes (front, back), facing
    the viewer or away; the back faces filled, the front outlined, or as asked."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 64, 0, 64, -1, 1)
    gl.glPolygonMode(gl.GL_FRONT, front)
    gl.glPolygonMode(gl.GL_BACK, back)
    corners = [(8, 20), (56, 20), (56, 44), (8, 44)]
    if facing_back:
        corners = corners[::-1]
    gl.glBegin(gl.GL_QUADS)
    for c, (x, y) in zip(((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)), corners):
        gl.glColor3f(*c)
        gl.glVertex2f(x, y)
    gl.glEnd()


@pytest.mark.mesa
@pytest.mark.parametrize("front, back, facing_back", [
    ("GL_FILL", "GL_FILL", False), ("GL_FILL", "GL_LINE", False),
    ("GL_POINT", "GL_FILL", True), ("GL_LINE", "GL_FILL", True)])
def test_quads_in_polygon_modes_split_like_llvmpipe(front, back, facing_back):
    """A GL_LINE or GL_POINT polygon mode on either face sends a draw through Mesa's draw
    pipeline, which splits quads along v1-v3 even wholly inside the view (NeHe lesson 11's
    flag was 42 % identical before): every pixel equal to Mesa's."""
    from tests.oracles import mesa
    args = (getattr(gl, front), getattr(gl, back), facing_back)
    theirs = mesa.render(_quad_in_modes, 64, 64, args=args)
    with gl.Context(64, 64):
        _quad_in_modes(gl, *args)
        ours = np.asarray(glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(64, 64, 4)
    assert (ours[..., :3] != 0).any()
    assert np.array_equal(ours[..., :3], theirs[..., :3])


def _folded_quads_in_modes(gl, front, back):
    """A row of quads folded like a fan (alternate quads face the viewer and away), each
    corner its own colour, with the depth test on: each quad's edges meet its
    neighbours' at one depth, so the order in which the edges and fills are drawn
    decides every shared pixel (GL_LESS: the first fragment stays)."""
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glOrtho(0, 96, 0, 64, -1, 1)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glPolygonMode(gl.GL_FRONT, front)
    gl.glPolygonMode(gl.GL_BACK, back)
    gl.glBegin(gl.GL_QUADS)
    colours = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0))
    for k in range(6):
        x0, x1 = 6 + 14 * k, 20 + 14 * k
        corners = [(x0, 12), (x0, 50), (x1, 50), (x1, 12)]
        if k % 2:
            corners = corners[::-1]
        for c, (x, y) in zip(colours, corners):
            gl.glColor3f(*c)
            gl.glVertex2f(x + 0.3, y + 0.4)
    gl.glEnd()


@pytest.mark.mesa
@pytest.mark.parametrize("front, back", [("GL_LINE", "GL_FILL"), ("GL_LINE", "GL_LINE"),
                                         ("GL_FILL", "GL_LINE")])
def test_polygon_mode_edges_in_llvmpipe_order(front, back):
    """Mesa's unfilled stage draws a triangle's edges v2 -> v0, v0 -> v1, v1 -> v2, and
    each triangle's fill or edges in submission order whichever way it faces (NeHe lesson
    11's flag border). Against Mesa 22.3.6: at most 8 of the 6,144 pixels differ, by one
    level along the lines (their planes' last bits) but for three line ends where three
    edges meet (4 levels); drawing all front faces before all back faces made 116 differ."""
    from tests.oracles import mesa
    args = (getattr(gl, front), getattr(gl, back))
    theirs = mesa.render(_folded_quads_in_modes, 96, 64, args=args)
    with gl.Context(96, 64):
        _folded_quads_in_modes(gl, *args)
        ours = np.asarray(glReadPixels(0, 0, 96, 64, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(64, 96, 4)
    assert (ours[..., :3] != 0).any(axis=2).sum() > 300
    d = np.abs(ours[..., :3].astype(int) - theirs[..., :3]).max(axis=2)
    assert (d > 0).sum() <= 8 and (d > 1).sum() <= 3 and d.max() <= 4, \
        ((d > 0).sum(), (d > 1).sum(), d.max())
