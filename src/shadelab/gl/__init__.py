"""OpenGL 1.x fixed-function lighting with PyOpenGL's names, on shadelab's pipeline.

Course code written for PyOpenGL runs unchanged with one import changed::

    from shadelab.gl import *          # instead of OpenGL.GL, OpenGL.GLU, OpenGL.GLUT

    ctx = Context(400, 300)            # an RGBA8 + 24-bit depth framebuffer, made current
    glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION); gluPerspective(40, 4 / 3, 1, 20)
    glMatrixMode(GL_MODELVIEW); gluLookAt(0, 0, 5, 0, 0, 0, 0, 1, 0)
    glutSolidTeapot(1.0)
    img = glReadPixels(0, 0, 400, 300, GL_RGBA, GL_UNSIGNED_BYTE)   # bottom row first

The state machine, its defaults and its errors are OpenGL 2.1's (section
2.14 for lighting); lighting is :mod:`shadelab.lighting`'s one illumination
model and drawing is :mod:`shadelab.raster`'s rasterizer, so pictures match
Mesa's llvmpipe pixel for pixel (``tests/conformance``). ``glShadeModel
(GL_PHONG_WIN)`` adds per-pixel (Phong) shading. See ``docs/gl.md``.
"""

from . import api as _api
from . import constants as _constants
from . import glut as _glut
from . import unsupported as _unsupported
from .api import *  # noqa: F401,F403
from .constants import *  # noqa: F401,F403
from .context import Context, GLError, current_context
from .glut import *  # noqa: F401,F403  (the headless GLUT: glut* and GLUT_*)
from .run import ProgramError, run_program  # noqa: F401  (public, outside the star-import surface)
from .unsupported import *  # noqa: F401,F403

__all__ = (["Context", "GLError", "current_context"] + list(_constants.__all__) + list(_api.__all__)
           + list(_unsupported.__all__) + list(_glut.__all__))
