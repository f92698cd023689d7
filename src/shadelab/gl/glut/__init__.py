"""A headless GLUT over :mod:`shadelab.gl`: GLUT programs run without a display.

``from shadelab.gl import *`` (or ``OpenGL.GLUT`` under :func:`shadelab.gl.run_program`)
gives GLUT's functions and every ``GLUT_*`` constant (freeglut 3's values).
Windows are :class:`~shadelab.gl.Context` framebuffers; ``glutMainLoop`` runs
the program on a simulated clock (1/60 s a tick) with scripted input and
keeps the frames (see :mod:`shadelab.gl.glut.window`)::

    from shadelab.gl import *
    from shadelab.gl import glut

    glut.configure(frames=3)                       # before glutInit: a fresh GLUT
    glutInit(); glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH)
    glutInitWindowSize(64, 48); glutCreateWindow(b"demo")
    def display():
        glClearColor(0.1 * len(glut.frames()), 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT)
        glutSwapBuffers()
    glutDisplayFunc(display); glutIdleFunc(glutPostRedisplay)
    glutMainLoop()                                 # returns after 3 frames
    [f.tick for f in glut.frames()]                # [0, 1, 2]

``glut.configure`` takes what :class:`~shadelab.gl.glut.window.Glut` takes
(``frames``, ``size``, ``events``, ``dt``).
"""

from __future__ import annotations

from . import constants as _constants
from .constants import *
from .window import FUNCTIONS, Frame, Glut, LeaveProgram, parse_events  # noqa: F401

__all__ = list(_constants.__all__) + list(FUNCTIONS)

_active: Glut | None = None


def active() -> Glut:
    """The GLUT the ``glut*`` functions act on (made on first use, over shadelab.gl)."""
    return _active if _active is not None else configure()


def configure(backend=None, **options) -> Glut:
    """Start a fresh GLUT (windows, callbacks, clock, frames) with ``options`` (see
    :class:`Glut`) over ``backend`` (default: shadelab.gl); returns it."""
    global _active
    if backend is None:
        from .backend import ShadelabBackend
        backend = ShadelabBackend()
    _active = Glut(backend, **options)
    return _active


def use(glut: Glut | None) -> Glut | None:
    """Make ``glut`` the active GLUT; returns the previous one (for run_program)."""
    global _active
    prev, _active = _active, glut
    return prev


def frames() -> list:
    """The frames the active GLUT captured so far (:class:`Frame` objects)."""
    return active().frames


def _delegate(name):
    def fn(*args, **kwargs):
        return getattr(active(), name)(*args, **kwargs)
    fn.__name__ = fn.__qualname__ = name
    fn.__doc__ = getattr(Glut, name).__doc__
    return fn


for _name in FUNCTIONS:
    globals()[_name] = _delegate(_name)
