"""shadelab.gl state: OpenGL 2.1 defaults, queries and the transforms applied at glLight time."""

import numpy as np
import pytest

import shadelab.gl as gl
from shadelab.gl import *  # noqa: F401,F403  (the point: course code's import line)


@pytest.fixture
def ctx():
    with gl.Context(32, 24) as c:
        yield c


def test_star_import_gives_pyopengl_names():
    for name in ("glEnable", "glLightfv", "glMaterialfv", "glLightModelfv", "glShadeModel",
                 "gluPerspective", "gluLookAt", "gluSphere", "glutSolidTeapot", "GL_LIGHT0",
                 "GL_PHONG_WIN", "glReadPixels", "glGenLists", "glDrawElements", "Context"):
        assert name in gl.__all__ and hasattr(gl, name), name


def test_enum_values_are_the_real_ones():
    assert (GL_LIGHTING, GL_LIGHT0, GL_LIGHT7, GL_NORMALIZE, GL_RESCALE_NORMAL) == \
        (0x0B50, 0x4000, 0x4007, 0x0BA1, 0x803A)
    assert (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_POSITION, GL_SPOT_DIRECTION) == \
        (0x1200, 0x1201, 0x1202, 0x1203, 0x1204)
    assert (GL_SEPARATE_SPECULAR_COLOR, GL_FLAT, GL_SMOOTH, GL_PHONG_WIN) == \
        (0x81FA, 0x1D00, 0x1D01, 0x80EA)
    assert (GL_INVALID_ENUM, GL_INVALID_VALUE, GL_INVALID_OPERATION, GL_STACK_OVERFLOW,
            GL_STACK_UNDERFLOW) == (0x500, 0x501, 0x502, 0x503, 0x504)


def test_light_defaults(ctx):
    assert glGetIntegerv(GL_MAX_LIGHTS) == 8
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [1, 1, 1, 1])
    np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0, GL_SPECULAR), [1, 1, 1, 1])
    for i in range(1, 8):
        np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0 + i, GL_DIFFUSE), [0, 0, 0, 1])
        np.testing.assert_array_equal(glGetLightfv(GL_LIGHT0 + i, GL_SPECULAR), [0, 0, 0, 1])
    for i in range(8):
        L = GL_LIGHT0 + i
        np.testing.assert_array_equal(glGetLightfv(L, GL_AMBIENT), [0, 0, 0, 1])
        np.testing.assert_array_equal(glGetLightfv(L, GL_POSITION), [0, 0, 1, 0])
        np.testing.assert_array_equal(glGetLightfv(L, GL_SPOT_DIRECTION), [0, 0, -1])
        assert glGetLightfv(L, GL_SPOT_EXPONENT) == 0
        assert glGetLightfv(L, GL_SPOT_CUTOFF) == 180
        assert glGetLightfv(L, GL_CONSTANT_ATTENUATION) == 1
        assert glGetLightfv(L, GL_LINEAR_ATTENUATION) == 0
        assert glGetLightfv(L, GL_QUADRATIC_ATTENUATION) == 0
        assert not glIsEnabled(L)


def test_material_and_model_defaults(ctx):
    for face in (GL_FRONT, GL_BACK):
        np.testing.assert_allclose(glGetMaterialfv(face, GL_AMBIENT), [0.2, 0.2, 0.2, 1])
        np.testing.assert_allclose(glGetMaterialfv(face, GL_DIFFUSE), [0.8, 0.8, 0.8, 1])
        np.testing.assert_array_equal(glGetMaterialfv(face, GL_SPECULAR), [0, 0, 0, 1])
        np.testing.assert_array_equal(glGetMaterialfv(face, GL_EMISSION), [0, 0, 0, 1])
        assert glGetMaterialfv(face, GL_SHININESS) == 0
    np.testing.assert_allclose(glGetFloatv(GL_LIGHT_MODEL_AMBIENT), [0.2, 0.2, 0.2, 1])
    assert not glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE)
    assert not glGetBooleanv(GL_LIGHT_MODEL_LOCAL_VIEWER)
    assert glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL) == GL_SINGLE_COLOR
    assert glGetIntegerv(GL_COLOR_MATERIAL_FACE) == GL_FRONT_AND_BACK
    assert glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER) == GL_AMBIENT_AND_DIFFUSE
    assert glGetIntegerv(GL_SHADE_MODEL) == GL_SMOOTH
    assert glGetIntegerv(GL_FRONT_FACE) == GL_CCW
    assert glGetIntegerv(GL_CULL_FACE_MODE) == GL_BACK
    assert glGetIntegerv(GL_DEPTH_FUNC) == GL_LESS
    assert glGetIntegerv(GL_FOG_MODE) == GL_EXP
    assert glGetFloatv(GL_FOG_DENSITY) == 1 and glGetFloatv(GL_FOG_START) == 0
    assert glGetFloatv(GL_FOG_END) == 1
    np.testing.assert_array_equal(glGetFloatv(GL_FOG_COLOR), [0, 0, 0, 0])
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_COLOR), [1, 1, 1, 1])
    np.testing.assert_array_equal(glGetFloatv(GL_CURRENT_NORMAL), [0, 0, 1])
    np.testing.assert_array_equal(glGetIntegerv(GL_VIEWPORT), [0, 0, 32, 24])
    for cap in (GL_LIGHTING, GL_NORMALIZE, GL_RESCALE_NORMAL, GL_COLOR_MATERIAL, GL_FOG,
                GL_DEPTH_TEST, GL_CULL_FACE):
        assert glIsEnabled(cap) is False
    assert glIsEnabled(GL_DITHER)


def test_query_types_follow_pyopengl(ctx):
    assert isinstance(glGetIntegerv(GL_MAX_LIGHTS), np.int32)
    assert glGetIntegerv(GL_VIEWPORT).dtype == np.int32
    m = glGetFloatv(GL_MODELVIEW_MATRIX)
    assert m.shape == (4, 4) and m.dtype == np.float32
    assert glGetDoublev(GL_PROJECTION_MATRIX).dtype == np.float64
    assert glGetBooleanv(GL_LIGHTING).dtype == np.uint8
    # colours as integers span the whole int range (OpenGL's float-to-int rule)
    assert glGetIntegerv(GL_CURRENT_COLOR)[0] == 2147483647


def test_light_position_uses_the_modelview_at_call_time(ctx):
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(1.0, 2.0, 3.0)
    glRotatef(90.0, 0.0, 0.0, 1.0)
    glLightfv(GL_LIGHT1, GL_POSITION, (1.0, 0.0, 0.0, 1.0))
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, (1.0, 0.0, 0.0))
    glLightfv(GL_LIGHT2, GL_POSITION, (1.0, 0.0, 0.0, 0.0))
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT1, GL_POSITION), [1, 3, 3, 1], atol=1e-6)
    # directions: the upper 3x3 only (no translation)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION), [0, 1, 0], atol=1e-6)
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT2, GL_POSITION), [0, 1, 0, 0], atol=1e-6)
    glLoadIdentity()   # changing the matrix later does not move the light
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT1, GL_POSITION), [1, 3, 3, 1], atol=1e-6)


def test_matrices_are_column_major_as_in_opengl(ctx):
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glTranslatef(1.0, 2.0, 3.0)
    m = glGetFloatv(GL_MODELVIEW_MATRIX)
    np.testing.assert_array_equal(m[3], [1, 2, 3, 1])           # translation in the last row
    glLoadMatrixf(np.arange(16, dtype=np.float32))
    np.testing.assert_array_equal(glGetFloatv(GL_MODELVIEW_MATRIX).reshape(-1), np.arange(16))
    glLoadIdentity()
    glMultMatrixd([2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 5, 6, 7, 1])
    np.testing.assert_array_equal(glGetFloatv(GL_MODELVIEW_MATRIX)[3], [5, 6, 7, 1])


def test_projection_helpers(ctx):
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(90.0, 2.0, 1.0, 3.0)
    p = glGetDoublev(GL_PROJECTION_MATRIX).T
    np.testing.assert_allclose(p, [[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, -2, -3], [0, 0, -1, 0]],
                               atol=1e-6)
    glLoadIdentity()
    gluOrtho2D(0, 4, 0, 2)
    p = glGetDoublev(GL_PROJECTION_MATRIX).T
    np.testing.assert_allclose(p @ [4, 2, 0, 1], [1, 1, 0, 1], atol=1e-6)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    m = glGetDoublev(GL_MODELVIEW_MATRIX).T
    np.testing.assert_allclose(m @ [0, 0, 0, 1], [0, 0, -5, 1], atol=1e-6)


def test_matrix_stacks(ctx):
    glMatrixMode(GL_MODELVIEW)
    glPushMatrix()
    glTranslatef(1, 0, 0)
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == 2
    glPopMatrix()
    assert glGetIntegerv(GL_MODELVIEW_STACK_DEPTH) == 1
    np.testing.assert_array_equal(glGetFloatv(GL_MODELVIEW_MATRIX), np.identity(4))
    assert glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH) == 32
    assert glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH) >= 2


def test_color_material_tracks_the_current_colour(ctx):
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)
    glColor4f(0.1, 0.2, 0.3, 0.4)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.1, 0.2, 0.3, 0.4])
    np.testing.assert_allclose(glGetMaterialfv(GL_BACK, GL_DIFFUSE), [0.8, 0.8, 0.8, 1])
    glDisable(GL_COLOR_MATERIAL)
    glColor3f(1, 1, 1)
    np.testing.assert_allclose(glGetMaterialfv(GL_FRONT, GL_DIFFUSE), [0.1, 0.2, 0.3, 0.4])


def test_ambient_and_diffuse_sets_both(ctx):
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, (0.3, 0.4, 0.5, 0.6))
    for face in (GL_FRONT, GL_BACK):
        np.testing.assert_allclose(glGetMaterialfv(face, GL_AMBIENT), [0.3, 0.4, 0.5, 0.6])
        np.testing.assert_allclose(glGetMaterialfv(face, GL_DIFFUSE), [0.3, 0.4, 0.5, 0.6])


def test_integer_variants_map_colours(ctx):
    glLightiv(GL_LIGHT0, GL_DIFFUSE, (2147483647, 0, 2147483647, 2147483647))
    np.testing.assert_allclose(glGetLightfv(GL_LIGHT0, GL_DIFFUSE), [1, 0, 1, 1], atol=1e-6)
    glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 45)
    assert glGetLightfv(GL_LIGHT0, GL_SPOT_CUTOFF) == 45
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1)
    assert glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE)
    glMateriali(GL_FRONT, GL_SHININESS, 12)
    assert glGetMaterialfv(GL_FRONT, GL_SHININESS) == 12
    glFogi(GL_FOG_MODE, GL_LINEAR)
    assert glGetIntegerv(GL_FOG_MODE) == GL_LINEAR


def test_contexts_are_separate():
    a = gl.Context(8, 8)
    glEnable(GL_LIGHTING)
    b = gl.Context(8, 8)
    assert not glIsEnabled(GL_LIGHTING)
    with a:
        assert glIsEnabled(GL_LIGHTING)
    assert gl.current_context() is b


def test_strings(ctx):
    assert b"2.1" in glGetString(GL_VERSION)
    assert b"WIN_phong_shading" in glGetString(GL_EXTENSIONS)
