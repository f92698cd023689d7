"""The headless GLUT: constants against PyOpenGL's GLUT module, the simulated clock,
timers, scripted input, menus and fonts (against freeglut's X fonts' metrics)."""

import numpy as np
import pytest

from shadelab.gl import glut
from shadelab.gl.glut import constants as K
from shadelab.gl.glut.window import Glut, parse_events

# where PyOpenGL's GLUT module and freeglut 3's headers disagree, the headers (the values
# the library reads) win
PYOPENGL_DIFFERS = {"GLUT_KEY_NUM_LOCK", "GLUT_KEY_BEGIN", "GLUT_KEY_DELETE",
                    "GLUT_DIRECT_RENDERING", "GLUT_FULL_SCREEN"}


def test_constants_match_pyopengl():
    GLUT = pytest.importorskip("OpenGL.GLUT")
    theirs = {n: getattr(GLUT, n) for n in dir(GLUT) if n.startswith("GLUT_")
              and isinstance(getattr(GLUT, n), int)}
    assert len(theirs) > 150
    missing = set(theirs) - set(K.__all__)
    assert not missing, sorted(missing)
    wrong = {n for n in theirs if theirs[n] != getattr(K, n)} - PYOPENGL_DIFFERS
    assert not wrong, sorted(wrong)
    assert K.GLUT_KEY_DELETE == 0x006F and K.GLUT_BITMAP_HELVETICA_18 == 8


class _Null:
    """A back end that draws nothing: frames are zeros of the window size."""

    class gl:
        viewports = []

        @classmethod
        def glViewport(cls, *a):
            cls.viewports.append(a)

    shapes = {}

    def open(self, w, h, mode):
        return [w, h]

    def make_current(self, h):
        pass

    def resize(self, h, w, hh):
        h[:] = [w, hh]

    def read(self, h):
        return np.zeros((h[1], h[0], 4), np.uint8)

    def close(self, h):
        pass


def _window(g, mode=K.GLUT_DOUBLE):
    g.glutInit([])
    g.glutInitDisplayMode(mode)
    g.glutInitWindowSize(40, 30)
    return g.glutCreateWindow(b"t")


def test_clock_timers_and_frames_are_deterministic():
    g = Glut(_Null(), frames=10)
    _window(g)
    log = []

    def display():
        log.append(("display", g.glutGet(K.GLUT_ELAPSED_TIME)))
        g.glutSwapBuffers()

    def timer(v):
        log.append(("timer", v, g.glutGet(K.GLUT_ELAPSED_TIME)))
        if v < 3:
            g.glutTimerFunc(50, timer, v + 1)
        g.glutPostRedisplay()
    g.glutDisplayFunc(display)
    g.glutTimerFunc(50, timer, 1)
    g.glutMainLoop()
    # 1/60 s ticks: 0, 16, 33, 50 ms...; a timer fires on the first tick at or after it is due
    assert log == [("display", 0), ("timer", 1, 50), ("display", 50), ("timer", 2, 100),
                   ("display", 100), ("timer", 3, 150), ("display", 150)]
    assert [f.time_ms for f in g.frames] == [0, 50, 100, 150]
    assert [f.tick for f in g.frames] == [0, 3, 6, 9]


def test_reshape_first_then_display_and_idle_until_frames():
    g = Glut(_Null(), frames=3, size=(64, 48))
    _window(g)
    seen = []
    g.glutReshapeFunc(lambda w, h: seen.append(("reshape", w, h)))
    g.glutDisplayFunc(lambda: (seen.append("display"), g.glutSwapBuffers()))
    g.glutIdleFunc(g.glutPostRedisplay)
    g.glutMainLoop()
    assert seen == [("reshape", 64, 48), "display", "display", "display"]
    assert g.glutGet(K.GLUT_WINDOW_WIDTH) == 64 and len(g.frames) == 3
    assert g.frames[0].rgba.shape == (48, 64, 4)


def test_single_buffer_frame_after_display_and_leave_main_loop():
    g = Glut(_Null(), frames=100, exit_at_end=False)
    _window(g, K.GLUT_SINGLE)
    n = []

    def display():
        n.append(1)
        if len(n) == 4:
            g.glutLeaveMainLoop()
    g.glutDisplayFunc(display)
    g.glutIdleFunc(g.glutPostRedisplay)
    g.glutMainLoop()
    assert len(n) == 4 and len(g.frames) == 4


def test_static_program_ends_when_nothing_is_left():
    g = Glut(_Null(), frames=60)
    _window(g, K.GLUT_SINGLE)
    g.glutDisplayFunc(lambda: None)
    g.glutMainLoop()
    assert len(g.frames) == 1 and g.tick == 1


def test_scripted_events():
    events = [{"frame": 1, "key": "a", "modifiers": ["shift"]},
              {"frame": 1, "key": "esc", "up": True},
              {"frame": 2, "special": "left"},
              {"frame": 3, "mouse": "left", "x": 5, "y": 6},
              {"frame": 4, "drag": [[0, 0], [10, 20]], "button": "right", "frames": 2},
              {"frame": 7, "motion": [3, 4]},
              {"frame": 8, "menu": 42, "button": "middle"}]
    g = Glut(_Null(), frames=1000, events=events)
    _window(g)
    got = []
    g.glutKeyboardFunc(lambda k, x, y: got.append(("key", k, g.glutGetModifiers())))
    g.glutKeyboardUpFunc(lambda k, x, y: got.append(("key up", k)))
    g.glutSpecialFunc(lambda k, x, y: got.append(("special", k)))
    g.glutMouseFunc(lambda b, s, x, y: got.append(("mouse", b, s, x, y)))
    g.glutMotionFunc(lambda x, y: got.append(("motion", x, y)))
    g.glutPassiveMotionFunc(lambda x, y: got.append(("passive", x, y)))
    g.glutCreateMenu(lambda v: got.append(("menu", v, g.glutGetMenu())))
    g.glutAddMenuEntry("answer", 42)
    g.glutAttachMenu(K.GLUT_MIDDLE_BUTTON)
    g.glutDisplayFunc(lambda: None)
    g.glutMainLoop()
    assert got == [("key", b"a", K.GLUT_ACTIVE_SHIFT), ("key up", b"\x1b"),
                   ("special", K.GLUT_KEY_LEFT),
                   ("mouse", K.GLUT_LEFT_BUTTON, K.GLUT_DOWN, 5, 6),
                   ("mouse", K.GLUT_LEFT_BUTTON, K.GLUT_UP, 5, 6),
                   ("mouse", K.GLUT_RIGHT_BUTTON, K.GLUT_DOWN, 0, 0), ("motion", 5, 10),
                   ("motion", 10, 20), ("mouse", K.GLUT_RIGHT_BUTTON, K.GLUT_UP, 10, 20),
                   ("passive", 3, 4), ("menu", 42, 1)]
    assert g.glutGetModifiers() == 0


def test_events_from_toml(tmp_path):
    f = tmp_path / "events.toml"
    f.write_text('[[event]]\nframe = 2\nkey = "q"\n\n[[event]]\nframe = 5\nreshape = [80, 60]\n')
    assert parse_events(f) == [(2, "keyboard", (b"q", 0, 0), 0), (5, "reshape", (80, 60), 0)]
    with pytest.raises(ValueError, match="unknown special key"):
        parse_events([{"special": "nope"}])
    with pytest.raises(ValueError, match="expected one of key"):
        parse_events([{"frame": 1}])


def test_get_answers_and_unknown_queries():
    g = Glut(_Null())
    _window(g, K.GLUT_DOUBLE | K.GLUT_DEPTH | K.GLUT_ALPHA)
    assert g.glutGet(K.GLUT_WINDOW_DOUBLEBUFFER) == 1
    assert g.glutGet(K.GLUT_WINDOW_DEPTH_SIZE) == 24
    assert g.glutGet(K.GLUT_WINDOW_STENCIL_SIZE) == 0
    assert g.glutGet(K.GLUT_WINDOW_ALPHA_SIZE) == 8
    assert g.glutGet(K.GLUT_INIT_WINDOW_WIDTH) == 40
    assert g.glutGet(0x7FFF) == -1
    assert g.glutDeviceGet(K.GLUT_NUM_MOUSE_BUTTONS) == 3
    assert g.glutGetWindow() == 1


def test_fonts_have_the_x_fonts_metrics():
    g = Glut(_Null())
    # fixed fonts: every glyph as wide as the font's name says; -misc-fixed 8x13 is 13 + 1
    assert {g.glutBitmapWidth(K.GLUT_BITMAP_8_BY_13, chr(c)) for c in range(32, 127)} == {8}
    assert {g.glutBitmapWidth(K.GLUT_BITMAP_9_BY_15, chr(c)) for c in range(32, 127)} == {9}
    assert g.glutBitmapHeight(K.GLUT_BITMAP_HELVETICA_18) == 23
    assert g.glutBitmapLength(K.GLUT_BITMAP_8_BY_13, b"abc\nde") == 24
    # proportional: Times is narrower for "i" than for "W"
    assert g.glutBitmapWidth(K.GLUT_BITMAP_TIMES_ROMAN_24, "i") < \
        g.glutBitmapWidth(K.GLUT_BITMAP_TIMES_ROMAN_24, "W")
    mono = {round(g.glutStrokeWidthf(K.GLUT_STROKE_MONO_ROMAN, chr(c)), 3) for c in range(32, 127)}
    assert mono == {104.762}
    assert g.glutStrokeHeight(K.GLUT_STROKE_ROMAN) == pytest.approx(152.381, abs=1e-3)
    with pytest.raises(ValueError, match="not a GLUT bitmap font"):
        g.glutBitmapWidth(99, "a")


def test_module_functions_drive_shadelab_contexts():
    from shadelab import gl
    glut.configure(frames=2)
    gl.glutInit()
    gl.glutInitDisplayMode(gl.GLUT_RGBA | gl.GLUT_DOUBLE | gl.GLUT_DEPTH)
    gl.glutInitWindowSize(8, 6)
    gl.glutCreateWindow("x")

    def display():
        gl.glClearColor(0.2 * (1 + len(glut.frames())), 0, 0, 1)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glutSwapBuffers()
    gl.glutDisplayFunc(display)
    gl.glutIdleFunc(gl.glutPostRedisplay)
    gl.glutMainLoop()
    assert [int(f.rgba[0, 0, 0]) for f in glut.frames()] == [51, 102]
    assert glut.frames()[0].rgba.shape == (6, 8, 4)


class _Recorder(_Null):
    """Records the GL calls GLUT's text functions make."""

    def __init__(self):
        calls = self.calls = []

        class gl:
            def __getattr__(self, name):
                if name.startswith("glGet"):         # the program's unpack state: 4s
                    return lambda *a: calls.append((name,) + a) or 4
                return lambda *a: calls.append((name,) + a)
        self.gl = gl()


def test_bitmap_and_stroke_text_draw_as_freeglut():
    b = _Recorder()
    g = Glut(b)
    g.glutBitmapCharacter(K.GLUT_BITMAP_8_BY_13, ord("A"))
    unpack = list(range(0x0CF0, 0x0CF6))     # GL_UNPACK_SWAP_BYTES .. GL_UNPACK_ALIGNMENT
    gets, sets, bitmap, restores = b.calls[:6], b.calls[6:12], b.calls[12], b.calls[13:]
    # freeglut pushes the pixel store state, draws with packed rows, pops it
    assert gets == [("glGetIntegerv", p) for p in unpack]
    assert sets == [("glPixelStorei", p, 1 if p == 0x0CF5 else 0) for p in unpack]
    assert restores == [("glPixelStorei", p, 4) for p in unpack]
    name, w, h, xorig, yorig, xmove, ymove, bits = bitmap
    # freeglut: glBitmap(width, font height, xorig, yorig, advance, 0, rows bottom first)
    assert (name, w, h, xorig, yorig, xmove, ymove) == ("glBitmap", 8, 14, 0.0, 3.0, 8.0, 0.0)
    assert bits.dtype == np.uint8 and bits.size == 14 and bits.any()
    b.calls.clear()
    g.glutStrokeCharacter(K.GLUT_STROKE_ROMAN, "L")
    kinds = [c[0] for c in b.calls]
    assert kinds.count("glBegin") == kinds.count("glEnd") == 2     # "L": two strokes
    assert all(c[1] == 0x0003 for c in b.calls if c[0] == "glBegin")   # GL_LINE_STRIP
    assert b.calls[-1][:2] == ("glTranslatef", pytest.approx(g.glutStrokeWidthf(
        K.GLUT_STROKE_ROMAN, "L")))


def test_frame_kernels_equal_their_references():
    from shadelab.gl.glut import capture as F
    rng = np.random.default_rng(7)
    color = rng.uniform(-0.3, 1.3, (9, 13, 3)).astype(np.float32)
    alpha = rng.uniform(-0.3, 1.3, (9, 13)).astype(np.float32)
    color[0, 0] = [np.nan, np.inf, -np.inf]
    k = np.arange(256, dtype=np.float32)
    color[1, :, 0] = (k[:13] + 0.5) / 255        # exact ties round to even
    rgba = F.capture_rgba8(color, alpha)
    np.testing.assert_array_equal(rgba, F.capture_rgba8_reference(color, alpha))
    assert rgba[0, 0, :3].tolist() == [0, 255, 0]
    from shadelab.image import to_uint8
    np.testing.assert_array_equal(rgba[..., :3], to_uint8(color))
    np.testing.assert_array_equal(F.rgba8_to_color(rgba), F.rgba8_to_color_reference(rgba))
    assert (to_uint8(F.rgba8_to_color(rgba)) == rgba[::-1, :, :3]).all()


def test_text_names_the_glut_call_when_gl_lacks_what_it_needs():
    class Lacking(_Null):
        class gl:
            def __getattr__(self, name):
                def fn(*a):
                    raise NotImplementedError(f"{name}: not here")
                return fn
        gl = gl()
    g = Glut(Lacking())
    with pytest.raises(NotImplementedError, match=r"^glutBitmapCharacter: draws with glGetIntegerv"):
        g.glutBitmapCharacter(K.GLUT_BITMAP_8_BY_13, ord("a"))
    with pytest.raises(NotImplementedError, match=r"^glutStrokeCharacter: draws with glBegin"):
        g.glutStrokeCharacter(K.GLUT_STROKE_ROMAN, ord("a"))


def test_a_program_driving_its_own_loop_is_stopped():
    from shadelab.gl.glut.window import LeaveProgram
    g = Glut(_Null(), frames=3, exit_at_end=True)
    _window(g)
    g.glutDisplayFunc(g.glutSwapBuffers)
    g.glutIdleFunc(g.glutPostRedisplay)
    with pytest.raises(LeaveProgram):
        for _ in range(100):
            g.glutMainLoopEvent()
    assert len(g.frames) == 3


def test_wheel_events_as_freeglut_reports_them():
    events = [{"frame": 0, "wheel": 1, "x": 3, "y": 4}, {"frame": 1, "wheel": -1}]
    g = Glut(_Null(), frames=100, events=events)
    _window(g)
    got = []
    g.glutMouseFunc(lambda b, s, x, y: got.append((b, s, x, y)))
    g.glutDisplayFunc(lambda: None)
    g.glutMainLoop()
    assert got == [(3, K.GLUT_DOWN, 3, 4), (3, K.GLUT_UP, 3, 4), (4, K.GLUT_DOWN, 0, 0),
                   (4, K.GLUT_UP, 0, 0)]
    g = Glut(_Null(), frames=100, events=events)
    _window(g)
    g.glutMouseWheelFunc(lambda w, d, x, y: got.append(("wheel", w, d, x, y)))
    g.glutDisplayFunc(lambda: None)
    g.glutMainLoop()
    assert got[4:] == [("wheel", 0, 1, 3, 4), ("wheel", 0, -1, 0, 0)]


def test_glut_get_reports_the_buffers_the_context_has():
    from shadelab import gl
    glut.configure()
    gl.glutInit()
    gl.glutInitDisplayMode(gl.GLUT_RGB | gl.GLUT_DEPTH | gl.GLUT_STENCIL | gl.GLUT_ACCUM)
    gl.glutCreateWindow(b"b")
    assert gl.glutGet(gl.GLUT_WINDOW_DEPTH_SIZE) == 24
    assert gl.glutGet(gl.GLUT_WINDOW_STENCIL_SIZE) == 8      # GLUT_STENCIL: 8 bits
    assert gl.glGetIntegerv(gl.GL_STENCIL_BITS) == 8
    assert gl.glutGet(gl.GLUT_WINDOW_ACCUM_RED_SIZE) == 16     # GLUT_ACCUM: 16 bits
    assert gl.glGetIntegerv(gl.GL_ACCUM_RED_BITS) == 16
    assert gl.glutGet(gl.GLUT_WINDOW_DOUBLEBUFFER) == 0
    assert gl.glGetIntegerv(gl.GL_DEPTH_BITS) == 24
