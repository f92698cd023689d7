"""Buffer objects (OpenGL 2.1 section 2.9): ``glGenBuffers``, ``glBindBuffer``,
``glBufferData``, ``glDeleteBuffers``. Vertex arrays and indices read from the bound ones."""

from __future__ import annotations

import numpy as np

from ..constants import (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER, GL_INVALID_ENUM,
                         GL_INVALID_OPERATION, GL_INVALID_VALUE)
from ..context import GLError
from .calls import gl

__all__ = ["glBindBuffer", "glBufferData", "glDeleteBuffers", "glGenBuffers"]


class _BufferObject:
    __slots__ = ("data",)

    def __init__(self):
        self.data = np.zeros(0, np.uint8)


@gl(compiled=False)
def glGenBuffers(ctx, n):
    """Names for buffer objects (returns one int for n = 1, else an array, as PyOpenGL)."""
    n = int(n)
    if n < 0:
        raise GLError(GL_INVALID_VALUE)
    ids = list(range(ctx.next_buffer, ctx.next_buffer + n))
    ctx.next_buffer += n
    for i in ids:
        ctx.buffers[i] = _BufferObject()
    return ids[0] if n == 1 else np.array(ids, np.uint32)


@gl(compiled=False)
def glBindBuffer(ctx, target, buffer):
    target, buffer = int(target), int(buffer)
    if target not in (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER):
        raise GLError(GL_INVALID_ENUM)
    if buffer and buffer not in ctx.buffers:
        ctx.buffers[buffer] = _BufferObject()
    if target == GL_ARRAY_BUFFER:
        ctx.array_buffer = buffer
    else:
        ctx.element_buffer = buffer


@gl(compiled=False)
def glBufferData(ctx, target, size, data, usage):
    target = int(target)
    if target not in (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER):
        raise GLError(GL_INVALID_ENUM)
    bound = ctx.array_buffer if target == GL_ARRAY_BUFFER else ctx.element_buffer
    if not bound:
        raise GLError(GL_INVALID_OPERATION)
    size = int(size)
    if size < 0:
        raise GLError(GL_INVALID_VALUE)
    if data is None:
        buf = np.zeros(size, np.uint8)
    else:
        buf = np.frombuffer(np.ascontiguousarray(data).tobytes(), np.uint8)[:size].copy()
    ctx.buffers[bound].data = buf


@gl(compiled=False)
def glDeleteBuffers(ctx, n, buffers):
    for b in np.atleast_1d(buffers)[:int(n)]:
        ctx.buffers.pop(int(b), None)
