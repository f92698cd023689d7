"""glPolygonStipple: the mask round trip, unpack state, the window-aligned discard
(against Mesa: tests/conformance/test_state.py)."""

import numpy as np
import pytest

from shadelab.gl import *
from tests.conformance.state_cases import FLY


@pytest.fixture
def ctx():
    with Context(40, 36) as c:
        glMatrixMode(GL_PROJECTION)
        glOrtho(0, 40, 0, 36, -1, 1)
        glMatrixMode(GL_MODELVIEW)
        yield c


def test_default_mask_is_all_ones_and_round_trips(ctx):
    assert bytes(glGetPolygonStipple()) == b"\xff" * 128
    glPolygonStipple(FLY)
    assert bytes(glGetPolygonStipple()) == FLY
    glPixelStorei(GL_UNPACK_LSB_FIRST, 1)
    glPolygonStipple(FLY)
    rev = bytes(int(f"{b:08b}"[::-1], 2) for b in FLY)
    assert bytes(glGetPolygonStipple()) == rev


def test_discard_follows_window_position(ctx):
    glPolygonStipple(FLY)
    glEnable(GL_POLYGON_STIPPLE)
    glRectf(0, 0, 40, 36)
    img = np.asarray(glReadPixels(0, 0, 40, 36, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(36, 40, 4)
    bits = np.unpackbits(np.frombuffer(FLY, np.uint8).reshape(32, 4), axis=1).astype(bool)
    want = np.tile(bits, (2, 2))[:36, :40]
    assert np.array_equal(img[..., 3] > 0, want)


def test_too_short_mask_and_begin_end(ctx):
    with pytest.raises(ValueError):
        glPolygonStipple(b"\x00" * 64)
    glBegin(GL_TRIANGLES)
    glPolygonStipple(FLY)
    glEnd()
    assert glGetError() == GL_INVALID_OPERATION
    assert bytes(glGetPolygonStipple()) == b"\xff" * 128
