"""PyOpenGL's conventions on shadelab.gl and on PyOpenGL over Mesa: the same answers
(types, shapes, values) and the same pictures."""

import array
import ctypes

import numpy as np
import pytest

import shadelab.gl as G
from tests.oracles import mesa

pytestmark = pytest.mark.mesa

GETS = ["GL_MAX_LIGHTS", "GL_VIEWPORT", "GL_MODELVIEW_MATRIX", "GL_DEPTH_TEST", "GL_SHADE_MODEL",
        "GL_COLOR_CLEAR_VALUE", "GL_LIGHT_MODEL_TWO_SIDE", "GL_FOG_DENSITY", "GL_CURRENT_COLOR",
        "GL_MATRIX_MODE", "GL_DEPTH_RANGE"]


def answers(gl):
    """What glGet* and the 3-value vector calls give, as (type, dtype, shape, values)."""
    out = {}

    def record(key, v):
        out[key] = (type(v).__name__, str(getattr(v, "dtype", None)), np.shape(v),
                    np.asarray(v).tolist())
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE, [0.5, 0.25, 0.125])
    record("light rgb", gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE))
    gl.glLightfv(gl.GL_LIGHT1, gl.GL_POSITION, [1.0, 2.0, 3.0])
    record("light xyz", gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_POSITION))
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE, (0.5, 0.25, 0.125))
    record("material rgb", gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE))
    gl.glMaterial(gl.GL_FRONT, gl.GL_SPECULAR, [0.25, 0.5, 0.75, 1.0])
    gl.glMaterial(gl.GL_FRONT, gl.GL_SHININESS, 12.0)
    record("glMaterial", gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SPECULAR))
    record("glMaterial shininess", gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, [0.1, 0.2, 0.3])
    record("light model rgb", gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT))
    gl.glFogfv(gl.GL_FOG_COLOR, [0.1, 0.2, 0.3])
    record("fog rgb", gl.glGetFloatv(gl.GL_FOG_COLOR))
    for name in GETS:
        for fn in ("glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv"):
            if name == "GL_MODELVIEW_MATRIX" and fn == "glGetIntegerv":
                continue        # Mesa maps matrices to integers as colours; see docs/gl.md
            record((name, fn), getattr(gl, fn)(getattr(gl, name)))
    return out


def test_answers_match_pyopengl_on_mesa():
    theirs = mesa.call(answers)
    with G.Context(16, 16):
        ours = answers(G)
    assert ours.keys() == theirs.keys()
    for key in theirs:
        assert ours[key][:3] == theirs[key][:3], key
        np.testing.assert_allclose(ours[key][3], theirs[key][3], rtol=1e-6, err_msg=str(key))


QUAD = [[-0.9, -0.9], [-0.1, -0.9], [-0.1, -0.1], [-0.9, -0.1]]


def spellings(gl):
    """Suffix-less calls, glRect and vertex data in every form PyOpenGL accepts."""
    gl.glClearColor(0.1, 0.1, 0.1, 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glPushMatrix()
    gl.glTranslate(0.5, 0.5, 0.0)
    gl.glRotate(30.0, 0.0, 0.0, 1.0)
    gl.glScale(0.8, 0.8, 1.0)
    gl.glColor(1.0, 0.5, 0.25)
    gl.glRectf(-0.3, -0.3, 0.3, 0.3)
    gl.glPopMatrix()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor([0.2, 0.9, 0.4, 1.0])
    gl.glVertex(0.1, -0.9)
    gl.glVertex([0.9, -0.9])
    gl.glVertex(0.5, -0.2, 0.0)
    gl.glEnd()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    q = np.array(QUAD, np.float32)
    forms = [q.tobytes(), bytearray(q.tobytes()), memoryview(q.tobytes()),
             (gl.GLfloat * 8)(*q.reshape(-1)),
             q.astype(np.float64), q.tolist()]
    for i, data in enumerate(forms):
        gl.glColor3f(0.1 + 0.12 * i, 0.3, 0.9 - 0.1 * i)
        gl.glPushMatrix()
        gl.glTranslatef(0.12 * i, 0.12 * i, 0.0)
        gl.glScalef(0.3, 0.3, 1.0)
        gl.glVertexPointer(2, gl.GL_FLOAT, 0, data)
        gl.glDrawArrays(gl.GL_QUADS, 0, 4)
        gl.glPopMatrix()
    gl.glVertexPointerd(np.array(QUAD) * 0.2 + 0.75)
    gl.glDrawElements(gl.GL_QUADS, 4, gl.GL_UNSIGNED_BYTE, bytes([0, 1, 2, 3]))
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def test_spellings_and_array_forms_draw_as_on_mesa():
    theirs = mesa.render(spellings, 96, 96)
    with G.Context(96, 96):
        spellings(G)
        ours = np.asarray(G.glReadPixels(0, 0, 96, 96, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
    ours = ours.reshape(96, 96, 4)
    assert len(np.unique(theirs.reshape(-1, 4), axis=0)) >= 8     # every shape drew
    np.testing.assert_array_equal(ours, theirs)


def test_array_array_is_memory_of_the_declared_type():
    # PyOpenGL 4 has no handler for array.array in glVertexPointer; shadelab reads its memory
    from shadelab.gl.api.arrays import client_data
    a = client_data(array.array("f", [1.0, 2.5]), np.float32)
    assert a.dtype == np.float32 and a.tolist() == [1.0, 2.5]
    assert client_data(bytes(np.array([7], np.uint16)), np.uint16).tolist() == [7]
    assert client_data([1.5, 2.0], np.float32).dtype == np.float32


def test_ctypes_types_and_helpers():
    assert G.GLfloat_4 is not None and G.GLfloat_4._type_ is ctypes.c_float
    assert G.GLfloat_4._length_ == 4 and G.GLdouble_3._length_ == 3
    assert G.as_8_bit("abc") == b"abc" and G.as_8_bit(b"x") == b"x"
    assert G.buffer_offset(12).value == 12


def get_shapes(gl, pnames):
    """(type, dtype, shape, error) of glGet{Integer,Float,Double,Boolean}v for each pname."""
    out = {}
    for p in pnames:
        for fn in ("glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv"):
            v = getattr(gl, fn)(p)
            out[p, fn] = (type(v).__name__, str(getattr(v, "dtype", None)), np.shape(v),
                          int(gl.glGetError()))
    return out


def test_every_queryable_state_has_pyopengls_type_and_shape():
    import inspect
    import re

    from shadelab.gl.api import queries
    names = sorted(set(re.findall(r"\b(GL_[A-Z0-9_]+):", inspect.getsource(queries._query))))
    pnames = [getattr(G, n) for n in names]
    assert len(pnames) > 60
    with G.Context(8, 8):
        ours = get_shapes(G, pnames)
    theirs = mesa.call(get_shapes, pnames)
    bad = [(n, fn, ours[p, fn], theirs[p, fn]) for n, p in zip(names, pnames)
           for fn in ("glGetIntegerv", "glGetFloatv", "glGetDoublev", "glGetBooleanv")
           if ours[p, fn] != theirs[p, fn]]
    assert not bad, bad


def test_glut_star_import_leaks_what_pyopengls_does():
    """PyOpenGL's modules have no ``__all__``: ``from OpenGL.GLUT import *`` hands a program
    the standard modules they import (proesch's stereo demo reads ``sys.argv`` that way);
    the run's OpenGL.GLUT gives the same objects for those names."""
    from shadelab.gl.run import pyopengl_modules
    real = {}
    try:
        exec("from OpenGL.GLUT import *", real)
    except Exception as exc:            # no libglut to load
        pytest.skip(f"PyOpenGL's GLUT does not import here: {exc}")
    ours = pyopengl_modules()["OpenGL.GLUT"]
    for name in ("sys", "os", "ctypes", "logging", "traceback", "c_int", "c_void_p", "GLfloat",
                 "GLint", "sizeof"):
        assert name in real, name
        assert ours[name] is real[name], name
