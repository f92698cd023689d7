"""glAccum/glClearAccum: errors, queries, scissor and colour mask, the 16-bit arithmetic
(random operation sequences against Mesa, value for value)."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl import *
from tests.oracles import mesa


def test_without_buffer_is_invalid_operation():
    with Context(4, 4):
        assert glGetIntegerv(GL_ACCUM_RED_BITS) == 0
        glAccum(GL_ACCUM, 0.5)
        assert glGetError() == GL_INVALID_OPERATION
        glClear(GL_ACCUM_BUFFER_BIT)            # no buffer: nothing to clear, no error
        assert glGetError() == GL_NO_ERROR


def test_queries_errors_and_clamped_clear_value():
    with Context(4, 4, accum=True):
        assert [glGetIntegerv(p) for p in (GL_ACCUM_RED_BITS, GL_ACCUM_GREEN_BITS,
                                           GL_ACCUM_BLUE_BITS, GL_ACCUM_ALPHA_BITS)] == [16] * 4
        glClearAccum(2.0, -3.0, 0.5, 0.25)
        assert list(glGetFloatv(GL_ACCUM_CLEAR_VALUE)) == [1.0, -1.0, 0.5, 0.25]
        glAccum(0x1234, 1.0)
        assert glGetError() == GL_INVALID_ENUM
        glBegin(GL_POINTS)
        glAccum(GL_RETURN, 1.0)
        glEnd()
        assert glGetError() == GL_INVALID_OPERATION


def test_scissor_and_color_mask():
    with Context(8, 8, accum=True):
        glClearColor(1.0, 0.5, 0.25, 1.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glAccum(GL_LOAD, 1.0)
        glClearColor(0.0, 0.0, 0.0, 0.0)
        glClear(GL_COLOR_BUFFER_BIT)
        glEnable(GL_SCISSOR_TEST)
        glScissor(2, 2, 3, 3)
        glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE)
        glAccum(GL_RETURN, 1.0)
        img = np.asarray(glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(8, 8, 4)
        assert list(img[3, 3]) == [255, 0, 64, 255]
        assert img[0, 0].tolist() == [0, 0, 0, 0] and img[5, 5].tolist() == [0, 0, 0, 0]


def _random_sequence(gl, seed):
    rng = np.random.default_rng(seed)
    gl.glClearColor(*rng.random(4))
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glClearAccum(*(rng.random(4) * 2 - 1))
    gl.glClear(gl.GL_ACCUM_BUFFER_BIT)
    for _ in range(6):
        op = (gl.GL_ACCUM, gl.GL_LOAD, gl.GL_ADD, gl.GL_MULT)[rng.integers(4)]
        gl.glAccum(op, float(rng.random() * 1.5 - 0.4))
        gl.glClearColor(*rng.random(4))
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glAccum(gl.GL_RETURN, float(rng.random() * 2))


@pytest.mark.mesa
def test_random_operation_sequences_equal_mesa():
    """Sums outside [-1, 1] included (they wrap around the 16-bit range in Mesa)."""
    for seed in range(40):
        theirs = mesa.render(_random_sequence, 2, 2, args=(seed,), accum=True)
        with Context(2, 2, accum=True):
            _random_sequence(G, seed)
            ours = np.asarray(glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE)).reshape(2, 2, 4)
        assert np.array_equal(ours, theirs), (seed, ours[0, 0], theirs[0, 0])
