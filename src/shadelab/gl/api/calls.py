"""What every ``gl*`` call does around its own work.

A call acts on the current context. Between ``glBegin`` and ``glEnd`` only a
few calls are allowed; the others set GL_INVALID_OPERATION. While
``glNewList`` compiles a list, most calls are recorded instead of (or as
well as) executed. An OpenGL error never raises: it is recorded for
``glGetError`` and the call leaves the state unchanged.
"""

from __future__ import annotations

from ..constants import GL_INVALID_ENUM, GL_INVALID_OPERATION
from ..context import Context, GLError, current_context

__all__ = ["FUNCTIONS", "current", "enum_check", "gl"]

# name -> the public function of that name: what a display list replays
FUNCTIONS: dict = {}


def current() -> Context:
    """The current context; RuntimeError when none was made."""
    c = current_context()
    if c is None:
        raise RuntimeError("no current shadelab.gl context: create one with "
                           "shadelab.gl.Context(width, height)")
    return c


def gl(*, in_begin=False, compiled=True, default=None, flush=False):
    """Make ``fn(ctx, *args)`` the GL function of its name, acting on the current context.

    in_begin : allowed between glBegin and glEnd; compiled : recorded by glNewList
    (otherwise executed at once); default : what the call returns after an error;
    flush : the call changes drawing state (pending geometry is drawn first).
    """
    def deco(fn):
        fname = fn.__name__

        def wrapper(*args, **kw):
            ctx = current()
            if ctx.builder is not None and not in_begin:
                ctx.set_error(GL_INVALID_OPERATION)
                return default
            if compiled and not ctx.compile_call(fname, args, kw):
                return None
            try:
                if compiled:
                    ctx.bump()
                if flush:
                    ctx.state_change()
                return fn(ctx, *args, **kw)
            except GLError as e:
                ctx.set_error(e.code)
                return default
        wrapper.__name__ = wrapper.__qualname__ = fname
        wrapper.__doc__ = fn.__doc__
        wrapper.__wrapped__ = fn
        return wrapper
    return deco


def enum_check(value, allowed):
    """GLError(GL_INVALID_ENUM) unless ``value`` is one of ``allowed``."""
    if value not in allowed:
        raise GLError(GL_INVALID_ENUM)
