"""The ``gl*``/``glu*``/``glut*`` functions, with PyOpenGL's names and calling conventions.

Each function acts on the current :class:`~shadelab.gl.context.Context`
through its public methods and attributes. OpenGL errors never raise: an
invalid enum, value or operation sets the error ``glGetError`` returns (the
first one since the last read) and leaves the state unchanged, exactly as the
OpenGL 2.1 specification says. Python arguments of the wrong kind (a string
for a float, too few numbers for a vector) raise ``TypeError``/``ValueError``
as PyOpenGL does; functions beyond shadelab's lighting scope raise
``NotImplementedError`` naming themselves.

One module per section of the specification:

=================  ==============================================================
``calls``          what every call does: current context, errors, glBegin/glEnd
                   rule, display-list recording
``values``         argument conversions shared by the sections
``errors``         glGetError
``capabilities``   glEnable, glDisable, glIsEnabled
``clipplanes``     glClipPlane, glGetClipPlane
``queries``        glGet*v, glGetString
``matrices``       matrix stacks and transforms, gluPerspective/LookAt/Ortho2D
``immediate``      glBegin/glEnd, glVertex, glNormal, glColor
``arrays``         vertex arrays, glDrawArrays, glDrawElements
``buffers``        buffer objects
``lighting``       lights, light model, glShadeModel
``materials``      glMaterial, glColorMaterial
``fog``            glFog
``rasterization``  viewport, depth range, scissor, culling, depth test, masks
``accepted``       calls accepted and ignored (hints, out-of-scope state)
``framebuffer``    glClear*, glFinish, glFlush
``fragments``      alpha test, stencil, blending, polygon offset
``rasterpos``      glRasterPos, glWindowPos: the current raster position
``pixels``         glReadPixels, glPixelStore, glDrawPixels, glBitmap, glCopyPixels,
                   glPixelZoom, glPixelTransfer
``textures``       texture objects, images, parameters, environment, gluBuild2DMipmaps
``texgen``         glTexGen: texture coordinate generation
``evaluators``     glMap1/2, glMapGrid, glEvalCoord, glEvalPoint, glEvalMesh
``nurbs``          GLU NURBS surfaces, curves and trimming over the evaluators
``lists``          display lists
``quadrics``       GLU quadrics and GLUT solids
``pyopengl``       PyOpenGL's conventions: ctypes types, suffix-less spellings, glRect
``projection``     gluProject, gluUnProject, gluErrorString
``selection``      glRenderMode(GL_SELECT), glSelectBuffer, the name stack, gluPickMatrix
``stipple``        glPolygonStipple, glGetPolygonStipple
``accum``          glAccum, glClearAccum: the accumulation buffer
``tess``           the GLU tessellator (gluNewTess, gluTessCallback, gluTessVertex...)
``feedback``       glFeedbackBuffer, glPassThrough, glRenderMode(GL_FEEDBACK)'s records
``attrib``         glPushAttrib, glPopAttrib, glPushClientAttrib, glPopClientAttrib
``multisample``    glSampleCoverage and the multisample buffer's queries
=================  ==============================================================
"""

from __future__ import annotations

from . import (accepted, arrays, buffers, capabilities, errors, evaluators, fog, fragments,
               framebuffer, immediate, lighting, lists, materials, matrices, nurbs, pixels,
               projection, pyopengl, quadrics, queries, rasterization, rasterpos, selection,
               texgen, textures)
from . import (accum, attrib, clipplanes, feedback, gluimage, multisample, multitexture, stipple,
               tess)
from .multisample import *  # noqa: F403
from .feedback import *  # noqa: F403
from .tess import *  # noqa: F403
from .accum import *  # noqa: F403
from .stipple import *  # noqa: F403
from .attrib import *  # noqa: F403
from .accepted import *  # noqa: F403
from .arrays import *  # noqa: F403
from .buffers import *  # noqa: F403
from .calls import FUNCTIONS, guarded
from .capabilities import *  # noqa: F403
from .clipplanes import *  # noqa: F403
from .errors import *  # noqa: F403
from .evaluators import *  # noqa: F403
from .fog import *  # noqa: F403
from .fragments import *  # noqa: F403
from .gluimage import *  # noqa: F403
from .framebuffer import *  # noqa: F403
from .immediate import *  # noqa: F403
from .lighting import *  # noqa: F403
from .lists import *  # noqa: F403
from .materials import *  # noqa: F403
from .matrices import *  # noqa: F403
from .multitexture import *  # noqa: F403
from .nurbs import *  # noqa: F403
from .pixels import *  # noqa: F403
from .projection import *  # noqa: F403
from .pyopengl import *  # noqa: F403
from .quadrics import *  # noqa: F403
from .queries import *  # noqa: F403
from .rasterization import *  # noqa: F403
from .rasterpos import *  # noqa: F403
from .selection import *  # noqa: F403
from .texgen import *  # noqa: F403
from .textures import *  # noqa: F403

# The names that make up ``from shadelab.gl import *`` (with the constants).
__all__ = [name for m in (errors, capabilities, queries, matrices, immediate, arrays, buffers,
                          lighting, materials, fog, rasterization, fragments, accepted,
                          framebuffer, pixels, rasterpos, evaluators, nurbs, lists, quadrics,
                          pyopengl, projection, textures, texgen, selection) for name in m.__all__]

__all__ += clipplanes.__all__ + multitexture.__all__
__all__ += accum.__all__ + attrib.__all__ + feedback.__all__ + stipple.__all__ + tess.__all__
__all__ += multisample.__all__ + gluimage.__all__

# every public function raises TypeError/ValueError for arguments it cannot convert
# (never KeyError, IndexError, AttributeError or OverflowError) and sets
# GL_OUT_OF_MEMORY when memory runs out; gl()'s calls already do
for _name in __all__:
    _fn = globals()[_name]
    if callable(_fn) and not isinstance(_fn, type) and _name.startswith("gl"):
        globals()[_name] = guarded(_fn)
del _name, _fn

# display lists replay recorded calls through the functions user code calls
FUNCTIONS.update((name, globals()[name]) for name in __all__)
