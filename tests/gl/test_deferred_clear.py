"""glClear of the whole colour buffer is written by the next draw that resolves
(``Context.take_clear``) or by whatever reads the buffers first: every picture must
be the one of a clear written at once."""

import numpy as np
import pytest

import shadelab.gl as G

W, H = 48, 32


def _triangles(shade):
    G.glShadeModel(shade)
    G.glBegin(G.GL_TRIANGLES)
    G.glColor3f(1.0, 0.0, 0.0)
    G.glVertex3f(-0.8, -0.7, 0.1)
    G.glColor3f(0.0, 1.0, 0.0)
    G.glVertex3f(0.7, -0.5, -0.2)
    G.glColor3f(0.0, 0.0, 1.0)
    G.glVertex3f(0.1, 0.8, 0.0)
    G.glEnd()


def _lines():
    G.glBegin(G.GL_LINES)
    G.glColor3f(1.0, 1.0, 0.0)
    G.glVertex2f(-0.9, -0.9)
    G.glVertex2f(0.9, 0.6)
    G.glEnd()


def _blended():
    G.glEnable(G.GL_BLEND)
    G.glBlendFunc(G.GL_SRC_ALPHA, G.GL_ONE_MINUS_SRC_ALPHA)
    G.glColor4f(0.9, 0.5, 0.1, 0.5)
    G.glRectf(-0.5, -0.5, 0.6, 0.4)
    G.glDisable(G.GL_BLEND)


def _depth_only():
    G.glColorMask(False, False, False, False)      # a shadow map's depth pass: the clear waits
    G.glRectf(-0.5, -0.5, 0.6, 0.4)
    G.glColorMask(True, True, True, True)
    _triangles(G.GL_SMOOTH)


DRAWS = {
    "smooth": lambda: _triangles(G.GL_SMOOTH),
    "flat": lambda: _triangles(G.GL_FLAT),
    "per pixel": lambda: _triangles(G.GL_PHONG_WIN),
    "lines": _lines,
    "blended": _blended,
    "depth only, then smooth": _depth_only,
    "nothing": lambda: None,
}


def _frame(draw, written_at_once, ctx):
    G.glClearColor(0.2, 0.3, 0.4, 0.25)
    G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
    if written_at_once:
        _ = ctx.color           # reading the buffer writes the pending clear now
    draw()
    G.glFinish()
    return ctx.color.copy(), ctx.alpha.copy(), ctx.vis.depth.copy()


@pytest.mark.parametrize("name", list(DRAWS))
def test_picture_is_that_of_a_clear_written_at_once(name):
    pictures = []
    for at_once in (False, True):
        with G.Context(W, H) as ctx:
            G.glEnable(G.GL_DEPTH_TEST)
            G.glColor3f(0.5, 0.5, 0.5)
            G.glRectf(-1, -1, 1, 1)            # something for the clear to remove
            G.glFinish()
            pictures.append(_frame(DRAWS[name], at_once, ctx))
    for deferred, at_once in zip(*pictures):
        assert deferred.tobytes() == at_once.tobytes()
    color, alpha, _ = pictures[0]
    assert np.any(np.all(color == np.float32([0.2, 0.3, 0.4]), axis=-1))  # the clear shows
    assert np.any(alpha == np.float32(0.25))


def test_the_draw_takes_the_clear():
    with G.Context(W, H) as ctx:
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        assert ctx._clear_pending is not None
        _triangles(G.GL_SMOOTH)
        G.glFinish()
        assert ctx._clear_pending is None


def test_clear_then_other_draw_buffer():
    """A clear of the back buffer stays the back buffer's when drawing moves to the front."""
    with G.Context(W, H, double_buffer=True) as ctx:
        G.glClearColor(1.0, 0.0, 0.0, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)       # the back buffer
        G.glDrawBuffer(G.GL_FRONT)
        _triangles(G.GL_SMOOTH)
        G.glFinish()
        back, _ = ctx.color_buffers[G.GL_BACK]
        front, _ = ctx.color_buffers[G.GL_FRONT]
        assert np.all(back == np.float32([1.0, 0.0, 0.0]))
        assert not np.any(np.all(front == np.float32([1.0, 0.0, 0.0]), axis=-1))


def test_scissored_and_masked_clears_are_written_at_once():
    with G.Context(W, H) as ctx:
        G.glEnable(G.GL_SCISSOR_TEST)
        G.glScissor(0, 0, 8, 8)
        G.glClearColor(0.0, 1.0, 0.0, 1.0)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        assert ctx._clear_pending is None
        assert np.all(ctx.color[:8, :8] == np.float32([0.0, 1.0, 0.0]))
        assert np.all(ctx.color[8:, 8:] == 0.0)
        G.glDisable(G.GL_SCISSOR_TEST)
        G.glColorMask(True, False, True, True)
        G.glClear(G.GL_COLOR_BUFFER_BIT)
        assert ctx._clear_pending is None
