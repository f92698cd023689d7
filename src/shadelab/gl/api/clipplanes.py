"""User clip planes (OpenGL 2.1 section 2.12): ``glClipPlane``, ``glGetClipPlane``.

A plane (p1, p2, p3, p4) given to ``glClipPlane`` is stored in eye coordinates,
(p1 p2 p3 p4) M^-1 with M the modelview matrix current at the call; an enabled
plane (``glEnable(GL_CLIP_PLANEi)``, i < GL_MAX_CLIP_PLANES = 6) keeps the
points with (p1 p2 p3 p4) . (x_e y_e z_e w_e) >= 0.
"""

from __future__ import annotations

import numpy as np

from ..constants import GL_CLIP_PLANE0, GL_INVALID_ENUM
from ..context import GLError
from ..state import MAX_CLIP_PLANES
from .calls import gl
from .values import vec_len

__all__ = ["glClipPlane", "glGetClipPlane"]


def _index(plane):
    i = int(plane) - GL_CLIP_PLANE0
    if not 0 <= i < MAX_CLIP_PLANES:
        raise GLError(GL_INVALID_ENUM)
    return i


@gl()
def glClipPlane(ctx, plane, equation):
    """Plane GL_CLIP_PLANE0..5; equation: 4 numbers (p1, p2, p3, p4) in object
    coordinates, stored in eye coordinates by the current modelview's inverse."""
    i = _index(plane)
    ctx.set_clip_plane(i, vec_len(int(plane), equation, 4)[:4])


@gl(compiled=False)
def glGetClipPlane(ctx, plane):
    """The eye-space plane GL_CLIP_PLANEi: (4,) float64."""
    return ctx.clip_planes[_index(plane)].astype(np.float64)
