"""glPushAttrib/glPopAttrib and the client attribute stack: depth, errors, display lists,
groups left alone (the per-group round trips against Mesa are tests/conformance/test_state.py)."""

import numpy as np
import pytest

from shadelab.gl import *


@pytest.fixture
def ctx():
    with Context(32, 24, stencil=True) as c:
        yield c


def test_depth_limits_and_errors(ctx):
    assert glGetIntegerv(GL_MAX_ATTRIB_STACK_DEPTH) == 16
    assert glGetIntegerv(GL_MAX_CLIENT_ATTRIB_STACK_DEPTH) == 16
    glPopAttrib()
    assert glGetError() == GL_STACK_UNDERFLOW
    glPopClientAttrib()
    assert glGetError() == GL_STACK_UNDERFLOW
    for i in range(16):
        glPushAttrib(GL_ALL_ATTRIB_BITS)
        glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)
    assert glGetError() == GL_NO_ERROR
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 16
    glPushAttrib(GL_ALL_ATTRIB_BITS)
    assert glGetError() == GL_STACK_OVERFLOW
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)
    assert glGetError() == GL_STACK_OVERFLOW
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 16
    assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == 16


def test_not_allowed_between_begin_and_end(ctx):
    glBegin(GL_TRIANGLES)
    glPushAttrib(GL_CURRENT_BIT)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 0


def test_groups_not_pushed_keep_their_new_values(ctx):
    glPushAttrib(GL_FOG_BIT)
    glViewport(1, 2, 3, 4)
    glFogf(GL_FOG_DENSITY, 0.25)
    glPopAttrib()
    assert list(glGetIntegerv(GL_VIEWPORT)) == [1, 2, 3, 4]
    assert glGetFloatv(GL_FOG_DENSITY) == 1.0


def test_nested_pushes_restore_in_order(ctx):
    glLineWidth(2.0)
    glPushAttrib(GL_LINE_BIT)
    glLineWidth(3.0)
    glPushAttrib(GL_LINE_BIT)
    glLineWidth(4.0)
    glPopAttrib()
    assert glGetFloatv(GL_LINE_WIDTH) == 3.0
    glPopAttrib()
    assert glGetFloatv(GL_LINE_WIDTH) == 2.0


def test_recorded_in_display_lists(ctx):
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glPushAttrib(GL_POINT_BIT)
    glPointSize(5.0)
    glEndList()
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 0 and glGetFloatv(GL_POINT_SIZE) == 1.0
    glCallList(lst)
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 1 and glGetFloatv(GL_POINT_SIZE) == 5.0
    glNewList(lst + 1 if glIsList(lst + 1) else glGenLists(1), GL_COMPILE)
    glPopAttrib()
    glEndList()
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 1
    glCallList(lst + 1)
    assert glGetIntegerv(GL_ATTRIB_STACK_DEPTH) == 0 and glGetFloatv(GL_POINT_SIZE) == 1.0


def test_pop_draws_pending_geometry_with_the_state_it_was_given(ctx):
    glPushAttrib(GL_CURRENT_BIT | GL_ENABLE_BIT)
    glColor3f(1.0, 0.0, 0.0)
    glRectf(-1, -1, 1, 1)
    glPopAttrib()
    img = np.asarray(glReadPixels(0, 0, 32, 24, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(24, 32, 4)
    assert (img[..., :3] == (255, 0, 0)).all()
    assert list(glGetFloatv(GL_CURRENT_COLOR)) == [1, 1, 1, 1]


def test_client_attrib_restores_pixel_store_and_arrays(ctx):
    v = np.zeros((3, 3), np.float32)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2)
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 12, v)
    glPopClientAttrib()
    assert glGetIntegerv(GL_UNPACK_ALIGNMENT) == 2
    assert not glIsEnabled(GL_VERTEX_ARRAY)
    assert glGetIntegerv(GL_VERTEX_ARRAY_SIZE) == 4 and glGetIntegerv(GL_VERTEX_ARRAY_STRIDE) == 0
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)
    glEnableClientState(GL_VERTEX_ARRAY)
    glPopClientAttrib()
    assert glIsEnabled(GL_VERTEX_ARRAY)         # not in the pushed group


def test_client_attrib_is_not_compiled(ctx):
    lst = glGenLists(1)
    glNewList(lst, GL_COMPILE)
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT)
    glEndList()
    assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == 1
    glCallList(lst)
    assert glGetIntegerv(GL_CLIENT_ATTRIB_STACK_DEPTH) == 1


def test_hints_are_kept_and_checked(ctx):
    assert glGetIntegerv(GL_FOG_HINT) == GL_DONT_CARE
    glHint(GL_FOG_HINT, GL_NICEST)
    assert glGetIntegerv(GL_FOG_HINT) == GL_NICEST
    glHint(GL_FOG_HINT, GL_LINE)
    assert glGetError() == GL_INVALID_ENUM and glGetIntegerv(GL_FOG_HINT) == GL_NICEST
    glHint(0x1234, GL_NICEST)
    assert glGetError() == GL_INVALID_ENUM
