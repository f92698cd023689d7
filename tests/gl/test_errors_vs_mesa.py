"""The same invalid calls on shadelab.gl and on Mesa: the same glGetError codes.

(Mesa deviates from the specification in one respect, deliberately not listed
here: ``glLightf``/``glMaterialf`` with a vector parameter such as GL_AMBIENT set
the first component instead of raising GL_INVALID_ENUM; shadelab.gl follows the
specification, see tests/gl/test_errors.py.)"""

import pytest

import shadelab.gl as G
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


def error_sequence(gl):
    """A series of invalid (and some valid) calls, each followed by glGetError."""
    out = []

    def check():
        out.append(int(gl.glGetError()))
    calls = [
        lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, 200.0),
        lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_EXPONENT, -1.0),
        lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 100.0),
        lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 180.0),
        lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_CONSTANT_ATTENUATION, -1.0),
        lambda: gl.glLightf(gl.GL_LIGHT0, gl.GL_QUADRATIC_ATTENUATION, 0.5),
        lambda: gl.glLightf(gl.GL_LIGHT0 + 8, gl.GL_SPOT_CUTOFF, 10.0),
        lambda: gl.glLightfv(gl.GL_LIGHT0, 0x1234, (0.0, 0.0, 0.0, 0.0)),
        lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 129.0),
        lambda: gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 64.0),
        lambda: gl.glMaterialfv(0x1234, gl.GL_DIFFUSE, (1.0, 1.0, 1.0, 1.0)),
        lambda: gl.glGetMaterialfv(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE),
        lambda: gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, 5),
        lambda: gl.glLightModelf(0x1234, 1.0),
        lambda: gl.glFogf(gl.GL_FOG_DENSITY, -1.0),
        lambda: gl.glFogi(gl.GL_FOG_MODE, gl.GL_FLAT),
        lambda: gl.glShadeModel(gl.GL_LINEAR),
        lambda: gl.glColorMaterial(gl.GL_FRONT, gl.GL_SHININESS),
        lambda: gl.glEnable(0x1234),
        lambda: gl.glDepthFunc(0x1234),
        lambda: gl.glFrontFace(gl.GL_FRONT),
        lambda: gl.glCullFace(gl.GL_CCW),
        lambda: gl.glMatrixMode(gl.GL_LIGHTING),
        lambda: gl.glPopMatrix(),
        lambda: gl.glViewport(0, 0, -1, 4),
        lambda: gl.glFrustum(-1, 1, -1, 1, 0.0, 10.0),
        lambda: gl.glOrtho(0, 1, 0, 1, 2, 2),
        lambda: gl.glClear(0x1),
        lambda: gl.glNewList(0, gl.GL_COMPILE),
        lambda: gl.glEndList(),
        lambda: gl.glEnd(),
    ]
    for call in calls:
        call()
        check()
    gl.glMatrixMode(gl.GL_PROJECTION)
    for _ in range(40):
        gl.glPushMatrix()
    check()
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnd()
    check()
    out.append(int(gl.glIsEnabled(gl.GL_LIGHTING)))
    gl.glBegin(gl.GL_TRIANGLES)
    inside = int(gl.glGetError())
    gl.glEnd()
    out += [inside, int(gl.glGetError())]
    out.append(float(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF)))
    out.append(float(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_SHININESS)))
    return out


def _ours_and_mesas(sequence):
    """``sequence(gl)`` run on a shadelab context and on Mesa: (ours, theirs)."""
    with G.Context(16, 16):
        ours = sequence(G)
    return ours, mesa.call(sequence)


def test_error_codes_match_mesa():
    ours, theirs = _ours_and_mesas(error_sequence)
    assert ours == theirs


def color_index_material(gl):
    """glMaterial's colour indexes in RGBA mode: stored and returned, no error."""
    gl.glMaterialfv(gl.GL_FRONT, gl.GL_COLOR_INDEXES, (1.25, 2.5, 3.75))
    gl.glMaterialiv(gl.GL_BACK, gl.GL_COLOR_INDEXES, (4, 5, 6))
    out = [int(gl.glGetError())]
    for face in (gl.GL_FRONT, gl.GL_BACK):
        out.append([float(x) for x in gl.glGetMaterialfv(face, gl.GL_COLOR_INDEXES)])
        out.append([int(x) for x in gl.glGetMaterialiv(face, gl.GL_COLOR_INDEXES)])
    out.append(int(gl.glGetError()))
    return out


def test_color_indexes_are_kept_as_mesa_keeps_them():
    ours, theirs = _ours_and_mesas(color_index_material)
    assert ours == theirs
    assert ours[1] == [1.25, 2.5, 3.75]
