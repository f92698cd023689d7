"""glClipPlane state: eye-space storage (OpenGL 2.1 section 2.12), glGetClipPlane, the
GL_CLIP_PLANEi capabilities, GL_MAX_CLIP_PLANES, errors, display lists, and what the
planes do to a draw (closed forms)."""

import numpy as np
import pytest

import shadelab.gl as gl
from shadelab.gl import *  # noqa: F401,F403


@pytest.fixture
def ctx():
    with gl.Context(32, 24) as c:
        yield c


def test_defaults_and_limits(ctx):
    assert glGetIntegerv(GL_MAX_CLIP_PLANES) == 6
    for i in range(6):
        assert not glIsEnabled(GL_CLIP_PLANE0 + i)
        assert np.array_equal(glGetClipPlane(GL_CLIP_PLANE0 + i), np.zeros(4))
    assert glGetError() == GL_NO_ERROR


def test_plane_is_stored_in_eye_space(ctx):
    # p' = p M^-1: under a translation by (0, 0, -5) the plane z >= 0 becomes z_e >= -5
    glTranslatef(0.0, 0.0, -5.0)
    glClipPlane(GL_CLIP_PLANE0, (0.0, 0.0, 1.0, 0.0))
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE0), (0, 0, 1, 5))
    # a rotation by 90 degrees about z takes the plane x >= 0 to y_e >= 0 ... as a point
    # (1, 0, 0) of the object goes to (0, 1, 0) in eye space
    glLoadIdentity()
    glRotatef(90.0, 0.0, 0.0, 1.0)
    glClipPlane(GL_CLIP_PLANE3, [1.0, 0.0, 0.0, 0.5])
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE3), (0, 1, 0, 0.5), atol=1e-7)
    # a general modelview: p' . (M v) == p . v for any object point v
    rng = np.random.default_rng(3)
    glLoadIdentity()
    glRotatef(33.0, 0.2, 0.9, 0.4)
    glTranslatef(0.3, -1.2, 2.0)
    glScalef(1.5, 0.7, 2.0)
    p = rng.normal(size=4)
    glClipPlane(GL_CLIP_PLANE5, p)
    M = np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX), np.float64).reshape(4, 4).T
    v = np.append(rng.normal(size=3), 1.0)
    assert glGetClipPlane(GL_CLIP_PLANE5) @ (M @ v) == pytest.approx(p @ v, rel=1e-5, abs=1e-5)
    assert glGetError() == GL_NO_ERROR


def test_enable_disable_and_get(ctx):
    glEnable(GL_CLIP_PLANE2)
    assert glIsEnabled(GL_CLIP_PLANE2) and not glIsEnabled(GL_CLIP_PLANE1)
    assert glGetBooleanv(GL_CLIP_PLANE2)
    glDisable(GL_CLIP_PLANE2)
    assert not glIsEnabled(GL_CLIP_PLANE2)
    assert glGetError() == GL_NO_ERROR


def test_errors_leave_state_unchanged(ctx):
    glClipPlane(GL_CLIP_PLANE0, (1.0, 2.0, 3.0, 4.0))
    glClipPlane(GL_CLIP_PLANE0 + 6, (0.0, 1.0, 0.0, 0.0))
    assert glGetError() == GL_INVALID_ENUM
    glClipPlane(GL_LIGHT0, (0.0, 1.0, 0.0, 0.0))
    assert glGetError() == GL_INVALID_ENUM
    glGetClipPlane(GL_CLIP_PLANE0 - 1)
    assert glGetError() == GL_INVALID_ENUM
    glBegin(GL_TRIANGLES)
    glClipPlane(GL_CLIP_PLANE0, (0.0, 1.0, 0.0, 0.0))
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    glBegin(GL_TRIANGLES)
    glGetClipPlane(GL_CLIP_PLANE0)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE0), (1, 2, 3, 4))
    with pytest.raises(ValueError):
        glClipPlane(GL_CLIP_PLANE0, (1.0, 2.0))


def test_display_list_records_the_plane_and_its_modelview(ctx):
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glClipPlane(GL_CLIP_PLANE1, (1.0, 0.0, 0.0, 0.0))
    glEnable(GL_CLIP_PLANE1)
    glEndList()
    assert not glIsEnabled(GL_CLIP_PLANE1)
    glTranslatef(2.0, 0.0, 0.0)
    glCallList(lst)               # the modelview at glCallList time transforms the plane
    assert glIsEnabled(GL_CLIP_PLANE1)
    assert np.allclose(glGetClipPlane(GL_CLIP_PLANE1), (1, 0, 0, -2))
    assert glGetError() == GL_NO_ERROR


def _coverage(draw):
    with gl.Context(64, 64):
        glClearColor(0, 0, 0, 0)
        glClear(GL_COLOR_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        glOrtho(0, 64, 0, 64, -1, 1)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        draw()
        img = np.asarray(glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(64, 64, 4)
    return img[..., 3] > 0


def test_a_plane_keeps_its_half_space():
    def quad(*planes):
        def draw():
            for i, p in enumerate(planes):
                glClipPlane(GL_CLIP_PLANE0 + i, p)
                glEnable(GL_CLIP_PLANE0 + i)
            glColor4f(1, 1, 1, 1)
            glRectf(0, 0, 64, 64)
        return draw
    full = _coverage(quad())
    assert full.all()
    # x >= 20.0 keeps pixel columns 20..63 (pixel centres x + 0.5 >= 20)
    right = _coverage(quad((1.0, 0.0, 0.0, -20.0)))
    assert right[:, 20:].all() and not right[:, :20].any()
    # the box 10 <= x <= 30, 40 <= y: 20 x 24 pixels
    box = _coverage(quad((1, 0, 0, -10), (-1, 0, 0, 30), (0, 1, 0, -40)))
    assert box.sum() == 20 * 24 and box[40:, 10:30].all()
    # points are kept or dropped whole; lines are cut
    def prims():
        glClipPlane(GL_CLIP_PLANE4, (0.0, 1.0, 0.0, -32.0))
        glEnable(GL_CLIP_PLANE4)
        glPointSize(5.0)
        glBegin(GL_POINTS)
        glVertex2f(10.5, 31.5)               # below the plane (its square would cross it)
        glVertex2f(20.5, 33.5)
        glEnd()
        glBegin(GL_LINES)
        glVertex2f(40.5, 5.0)
        glVertex2f(40.5, 60.0)
        glEnd()
    cov = _coverage(prims)
    assert not cov[:, 8:13].any() and cov[31:36, 18:23].all()
    assert cov[32:60, 40].all() and not cov[:32, 40].any()
