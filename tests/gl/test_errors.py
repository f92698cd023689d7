"""OpenGL error semantics (GL 2.1 section 2.5 and the lighting commands): invalid calls
record the specified error for glGetError, leave the state unchanged and never raise."""

import numpy as np
import pytest

import shadelab.gl as gl
from shadelab.gl import *  # noqa: F401,F403


@pytest.fixture
def ctx():
    with gl.Context(16, 16) as c:
        yield c


def err():
    return glGetError()


@pytest.mark.parametrize("call,pname,value,expected", [
    (glLightf, GL_SPOT_EXPONENT, -1.0, GL_INVALID_VALUE),
    (glLightf, GL_SPOT_EXPONENT, 128.5, GL_INVALID_VALUE),
    (glLightf, GL_SPOT_CUTOFF, -0.5, GL_INVALID_VALUE),
    (glLightf, GL_SPOT_CUTOFF, 90.5, GL_INVALID_VALUE),
    (glLightf, GL_SPOT_CUTOFF, 179.0, GL_INVALID_VALUE),
    (glLightf, GL_CONSTANT_ATTENUATION, -0.1, GL_INVALID_VALUE),
    (glLightf, GL_LINEAR_ATTENUATION, -1.0, GL_INVALID_VALUE),
    (glLightf, GL_QUADRATIC_ATTENUATION, -2.0, GL_INVALID_VALUE),
    (glLightf, GL_AMBIENT, 0.5, GL_INVALID_ENUM),          # not single-valued
    (glLightf, 0x1234, 1.0, GL_INVALID_ENUM),
])
def test_light_errors_leave_state(ctx, call, pname, value, expected):
    before = {p: np.array(glGetLightfv(GL_LIGHT0, p), copy=True)
              for p in (GL_AMBIENT, GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION,
                        GL_LINEAR_ATTENUATION, GL_QUADRATIC_ATTENUATION)}
    call(GL_LIGHT0, pname, value)
    assert err() == expected
    assert err() == GL_NO_ERROR                         # read once, then clear
    for p, v in before.items():
        np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0, p), v)


def test_valid_light_boundaries(ctx):
    for pname, v in ((GL_SPOT_EXPONENT, 0.0), (GL_SPOT_EXPONENT, 128.0), (GL_SPOT_CUTOFF, 0.0),
                     (GL_SPOT_CUTOFF, 90.0), (GL_SPOT_CUTOFF, 180.0), (GL_LINEAR_ATTENUATION, 0.0)):
        glLightf(GL_LIGHT0, pname, v)
        assert err() == GL_NO_ERROR
        assert glGetLightfv(GL_LIGHT0, pname) == v


def test_bad_light_name(ctx):
    glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, (1, 1, 1, 1))
    assert err() == GL_INVALID_ENUM
    glGetLightfv(GL_LIGHT0 - 1, GL_DIFFUSE)
    assert err() == GL_INVALID_ENUM


def test_material_errors(ctx):
    glMaterialf(GL_FRONT, GL_SHININESS, 128.5)
    assert err() == GL_INVALID_VALUE
    glMaterialf(GL_FRONT, GL_SHININESS, -1)
    assert err() == GL_INVALID_VALUE
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 0
    glMaterialf(GL_FRONT, GL_DIFFUSE, 0.5)                   # not single-valued
    assert err() == GL_INVALID_ENUM
    glMaterialfv(0x1234, GL_DIFFUSE, (1, 1, 1, 1))
    assert err() == GL_INVALID_ENUM
    glMaterialfv(GL_FRONT, 0x1234, (1, 1, 1, 1))
    assert err() == GL_INVALID_ENUM
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE)          # a single face only
    assert err() == GL_INVALID_ENUM
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.8, 0.8, 0.8, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0)
    assert err() == GL_NO_ERROR


def test_model_fog_and_mode_errors(ctx):
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FLAT)
    assert err() == GL_INVALID_ENUM
    glLightModelf(0x1234, 1.0)
    assert err() == GL_INVALID_ENUM
    glFogf(GL_FOG_DENSITY, -0.5)
    assert err() == GL_INVALID_VALUE
    assert glGetFloatv(GL_FOG_DENSITY) == 1
    glFogi(GL_FOG_MODE, GL_FLAT)
    assert err() == GL_INVALID_ENUM
    glShadeModel(GL_LINEAR)
    assert err() == GL_INVALID_ENUM
    assert glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH
    glColorMaterial(GL_FRONT, GL_SHININESS)
    assert err() == GL_INVALID_ENUM
    glFrontFace(GL_FRONT)
    assert err() == GL_INVALID_ENUM
    glCullFace(GL_CCW)
    assert err() == GL_INVALID_ENUM
    glDepthFunc(0x1234)
    assert err() == GL_INVALID_ENUM
    glEnable(0x1234)
    assert err() == GL_INVALID_ENUM
    glIsEnabled(0x1234)
    assert err() == GL_INVALID_ENUM
    glMatrixMode(GL_LIGHTING)
    assert err() == GL_INVALID_ENUM
    glGetFloatv(0x1234)
    assert err() == GL_INVALID_ENUM


def test_value_errors(ctx):
    glViewport(0, 0, -1, 4)
    assert err() == GL_INVALID_VALUE
    np.testing.assert_array_equal(glGetIntegerv(GL_VIEWPORT), [0, 0, 16, 16])
    glFrustum(-1, 1, -1, 1, 0.0, 10.0)
    assert err() == GL_INVALID_VALUE
    glFrustum(-1, -1, -1, 1, 1.0, 10.0)
    assert err() == GL_INVALID_VALUE
    glOrtho(0, 1, 0, 1, 2, 2)
    assert err() == GL_INVALID_VALUE
    np.testing.assert_array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), np.identity(4))
    glClear(0x1)
    assert err() == GL_INVALID_VALUE
    glDrawArrays(GL_TRIANGLES, 0, -1)
    assert err() == GL_INVALID_VALUE
    glVertexPointer(5, GL_FLOAT, 0, np.zeros(10, np.float32))
    assert err() == GL_INVALID_VALUE
    glVertexPointer(3, GL_UNSIGNED_BYTE, 0, np.zeros(9, np.uint8))
    assert err() == GL_INVALID_ENUM
    glGenLists(-1)
    assert err() == GL_INVALID_VALUE


def test_stack_errors(ctx):
    glPopMatrix()
    assert err() == GL_STACK_UNDERFLOW
    glMatrixMode(GL_PROJECTION)
    for _ in range(31):
        glPushMatrix()
    assert err() == GL_NO_ERROR
    glPushMatrix()
    assert err() == GL_STACK_OVERFLOW
    assert glGetIntegerv(GL_PROJECTION_STACK_DEPTH) == 32


def test_first_error_sticks_until_read(ctx):
    glEnable(0x1234)
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 500.0)
    assert err() == GL_INVALID_ENUM
    assert err() == GL_NO_ERROR


def test_calls_between_begin_and_end(ctx):
    glBegin(GL_TRIANGLES)
    glEnable(GL_LIGHTING)                  # not allowed here
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 10.0)
    glMatrixMode(GL_PROJECTION)
    assert glGetError() == 0               # itself an error inside glBegin/glEnd
    glColor3f(1, 0, 0)                     # these are allowed
    glNormal3f(0, 0, 1)
    glMaterialfv(GL_FRONT, GL_DIFFUSE, (0.5, 0.5, 0.5, 1))
    glVertex3f(0, 0, 0)
    glBegin(GL_QUADS)                      # nested
    glEnd()
    assert err() == GL_INVALID_OPERATION
    assert not glIsEnabled(GL_LIGHTING)
    assert glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF) == 180
    assert glGetIntegerv(GL_MATRIX_MODE) == GL_MODELVIEW
    glEnd()                                # no glBegin open
    assert err() == GL_INVALID_OPERATION


def test_display_list_errors(ctx):
    glNewList(0, GL_COMPILE)
    assert err() == GL_INVALID_VALUE
    glNewList(1, 0x1234)
    assert err() == GL_INVALID_ENUM
    glEndList()
    assert err() == GL_INVALID_OPERATION
    glNewList(1, GL_COMPILE)
    glNewList(2, GL_COMPILE)
    assert err() == GL_INVALID_OPERATION
    glEndList()
    assert glIsList(1)


def test_errors_never_raise(ctx):
    for call in (lambda: glLightfv(GL_LIGHT0 + 9, GL_AMBIENT, (0, 0, 0, 1)),
                 lambda: glMaterialf(GL_FRONT, GL_SHININESS, 1e9),
                 lambda: glPopMatrix(),
                 lambda: glEnable(7),
                 lambda: glBegin(0x77),
                 lambda: glDepthFunc(GL_FRONT),
                 lambda: glFogf(GL_FOG_DENSITY, float("nan")),
                 lambda: glLightModelfv(GL_LIGHT0, (0, 0, 0, 0))):
        call()
        assert err() != GL_NO_ERROR


def test_unsupported_functions_raise_not_implemented(ctx):
    with pytest.raises(NotImplementedError, match="glTexImage3D"):
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 1, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
    with pytest.raises(NotImplementedError, match="glutSolidTeacup"):
        glutSolidTeacup(1.0)
    with pytest.raises(NotImplementedError, match="GL_POLYGON_SMOOTH"):
        glEnable(GL_POLYGON_SMOOTH)
    glDisable(GL_POLYGON_SMOOTH)                          # the default: harmless
    assert err() == GL_NO_ERROR


def test_no_context():
    from shadelab.gl import context as C
    saved = C._current
    C._current = None
    try:
        with pytest.raises(RuntimeError, match="no current shadelab.gl context"):
            glEnable(GL_LIGHTING)
    finally:
        C._current = saved


def test_every_gl_1_5_function_is_there_or_names_what_it_is():
    """Each function of OpenGL 1.0-1.5 (PyOpenGL's list) is shadelab.gl's, or raises
    NotImplementedError naming itself and the feature (a program never meets a NameError)."""
    import importlib
    import shadelab.gl as G
    names = set()
    for v in ("1_0", "1_1", "1_2", "1_3", "1_4", "1_5"):
        m = importlib.import_module(f"OpenGL.raw.GL.VERSION.GL_{v}")
        names |= {n for n in dir(m) if n.startswith("gl") and callable(getattr(m, n))}
    assert len(names) > 400
    missing = sorted(n for n in names if not hasattr(G, n))
    assert not missing, missing
    for name in ("glIndexi", "glSecondaryColor3f", "glBeginQuery", "glPointParameterf",
                 "glCompressedTexImage2D", "glTexSubImage3D", "glGetPointerv"):
        with pytest.raises(NotImplementedError, match=f"^{name}: .+ outside the scope"):
            getattr(G, name)(0)


def test_texture_residency_and_priorities(ctx):
    t = glGenTextures(2)
    glBindTexture(GL_TEXTURE_2D, int(t[0]))
    assert glAreTexturesResident([int(t[0])]) is True
    assert glGetError() == GL_NO_ERROR
    glAreTexturesResident(1, [int(t[1])], None)      # named, never bound: no object
    assert glGetError() == GL_INVALID_VALUE
    glPrioritizeTextures([int(t[0]), 999], [0.25, 0.5])
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 0.25
    glPrioritizeTextures(1, [int(t[0])], [1.5])
    assert glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY) == 1.0
