"""Errors (OpenGL 2.1 section 2.5): ``glGetError``."""

from __future__ import annotations

from ..constants import GL_INVALID_OPERATION
from .calls import current, gl

__all__ = ["glGetError"]


@gl(compiled=False, default=GL_INVALID_OPERATION)
def glGetError(ctx):
    """The first error recorded since the last call (and clear it), or GL_NO_ERROR."""
    return ctx.get_error()


def _get_error_in_begin(fn):
    # glGetError inside glBegin/glEnd is itself an error and returns 0
    def wrapper():
        ctx = current()
        if ctx.builder is not None:
            ctx.set_error(GL_INVALID_OPERATION)
            return 0
        return fn()
    wrapper.__name__ = "glGetError"
    wrapper.__doc__ = fn.__doc__
    return wrapper


glGetError = _get_error_in_begin(glGetError)
