"""Buffer objects (OpenGL 2.1 section 2.9): ``glGenBuffers``, ``glBindBuffer``,
``glBufferData``, ``glBufferSubData``, ``glGetBufferSubData``, ``glMapBuffer`` /
``glUnmapBuffer``, ``glGetBufferParameteriv``, ``glGetBufferPointerv``, ``glIsBuffer``,
``glDeleteBuffers`` (and, through the extension modules, their ARB spellings).
Vertex arrays and indices read from the bound ones.

A mapped buffer is its own memory: ``glMapBuffer`` returns the address of the
buffer's bytes, as PyOpenGL returns the driver's pointer, so a program writes
through ``ctypes`` (``(GLfloat * n).from_address(p)``, ``ctypes.memmove``) and
the next draw sees it. Access is not enforced (writing through a
``GL_READ_ONLY`` mapping is undefined in GL too).
"""

from __future__ import annotations

import ctypes

import numpy as np

from ..constants import (
    GL_ARRAY_BUFFER,
    GL_ARRAY_BUFFER_BINDING,
    GL_BUFFER_ACCESS,
    GL_BUFFER_MAP_POINTER,
    GL_BUFFER_MAPPED,
    GL_BUFFER_SIZE,
    GL_BUFFER_USAGE,
    GL_COLOR_ARRAY,
    GL_COLOR_ARRAY_BUFFER_BINDING,
    GL_DYNAMIC_COPY,
    GL_DYNAMIC_DRAW,
    GL_DYNAMIC_READ,
    GL_ELEMENT_ARRAY_BUFFER,
    GL_ELEMENT_ARRAY_BUFFER_BINDING,
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_NORMAL_ARRAY,
    GL_NORMAL_ARRAY_BUFFER_BINDING,
    GL_READ_ONLY,
    GL_READ_WRITE,
    GL_STATIC_COPY,
    GL_STATIC_DRAW,
    GL_STATIC_READ,
    GL_STREAM_COPY,
    GL_STREAM_DRAW,
    GL_STREAM_READ,
    GL_TEXTURE_COORD_ARRAY,
    GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
    GL_VERTEX_ARRAY,
    GL_VERTEX_ARRAY_BUFFER_BINDING,
    GL_WRITE_ONLY,
)
from ..context import GLError
from .calls import gl

__all__ = ["glBindBuffer", "glBufferData", "glBufferSubData", "glDeleteBuffers", "glGenBuffers",
           "glGetBufferParameteriv", "glGetBufferPointerv", "glGetBufferSubData", "glIsBuffer",
           "glMapBuffer", "glUnmapBuffer"]

USAGES = (GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY, GL_STATIC_DRAW, GL_STATIC_READ,
          GL_STATIC_COPY, GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY)
ACCESSES = (GL_READ_ONLY, GL_WRITE_ONLY, GL_READ_WRITE)


class _BufferObject:
    """A buffer's bytes (uint8, C-contiguous), usage, and mapping state (table 2.6's initial values)."""
    __slots__ = ("access", "data", "made", "mapped", "usage")

    def __init__(self):
        self.made = False               # glGenBuffers reserves a name, the first bind makes the object
        self.data = np.zeros(0, np.uint8)
        self.usage = GL_STATIC_DRAW
        self.access = GL_READ_WRITE
        self.mapped = False


def buffer_queries(ctx) -> dict:
    """glGet* values of the buffer bindings: the targets' and each vertex array's."""
    arrays = {GL_VERTEX_ARRAY_BUFFER_BINDING: GL_VERTEX_ARRAY,
              GL_NORMAL_ARRAY_BUFFER_BINDING: GL_NORMAL_ARRAY,
              GL_COLOR_ARRAY_BUFFER_BINDING: GL_COLOR_ARRAY,
              GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING: GL_TEXTURE_COORD_ARRAY}
    out = {GL_ARRAY_BUFFER_BINDING: ctx.array_buffer,
           GL_ELEMENT_ARRAY_BUFFER_BINDING: ctx.element_buffer}
    out.update({p: int(getattr(ctx.arrays[a], "buffer", 0) or 0) for p, a in arrays.items()})
    return out


def _bound(ctx, target) -> _BufferObject:
    """The buffer object bound to ``target``: GL_INVALID_ENUM for another target,
    GL_INVALID_OPERATION when buffer 0 is bound."""
    target = int(target)
    if target not in (GL_ARRAY_BUFFER, GL_ELEMENT_ARRAY_BUFFER):
        raise GLError(GL_INVALID_ENUM)
    name = ctx.array_buffer if target == GL_ARRAY_BUFFER else ctx.element_buffer
    if not name:
        raise GLError(GL_INVALID_OPERATION)
    return ctx.buffers[name]


def _range(ctx, target, offset, size):
    """(buffer, offset, size) of a sub-data call on the bound buffer: GL_INVALID_VALUE
    outside the buffer, GL_INVALID_OPERATION while it is mapped."""
    buf = _bound(ctx, target)
    offset, size = int(offset), int(size)
    if offset < 0 or size < 0 or offset + size > buf.data.size:
        raise GLError(GL_INVALID_VALUE)
    if buf.mapped:
        raise GLError(GL_INVALID_OPERATION)
    return buf, offset, size


def _raw(data) -> np.ndarray:
    """Every byte of ``data`` (an array, bytes, a ctypes array...) as uint8."""
    if isinstance(data, np.ndarray):
        return np.ascontiguousarray(data).reshape(-1).view(np.uint8)
    if isinstance(data, (bytes, bytearray, memoryview, ctypes.Array)) or hasattr(data, "buffer_info"):
        return np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
    return np.ascontiguousarray(np.asarray(data)).reshape(-1).view(np.uint8)


def _bytes(data, size: int) -> np.ndarray:
    """The first ``size`` bytes of ``data`` (an array, bytes, a ctypes array...) as uint8;
    GL_INVALID_VALUE when ``data`` holds fewer (the driver would read past its end)."""
    raw = _raw(data)
    if raw.size < size:
        raise GLError(GL_INVALID_VALUE)
    return raw[:size]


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
    if buffer:
        ctx.buffers[buffer].made = True
    if target == GL_ARRAY_BUFFER:
        ctx.array_buffer = buffer
    else:
        ctx.element_buffer = buffer


@gl(compiled=False)
def glBufferData(ctx, target, size, data=None, usage=None):
    """New storage of ``size`` bytes for the bound buffer, copied from ``data`` (None:
    uninitialised, zeros here); a mapped buffer is unmapped first. As PyOpenGL,
    ``glBufferData(target, data, usage)`` takes the size from the data."""
    if usage is None:                    # PyOpenGL's three-argument form
        if data is None:
            raise TypeError("glBufferData(target, size, data, usage) or "
                            "glBufferData(target, data, usage): usage missing")
        size, data, usage = None, size, data
    if size is None:
        data = _raw(data)
        size = data.size
    buf = _bound(ctx, target)
    size, usage = int(size), int(usage)
    if usage not in USAGES:
        raise GLError(GL_INVALID_ENUM)
    if size < 0:
        raise GLError(GL_INVALID_VALUE)
    buf.data = np.zeros(size, np.uint8) if data is None else _bytes(data, size).copy()
    buf.usage = usage
    buf.mapped = False
    buf.access = GL_READ_WRITE


@gl(compiled=False)
def glBufferSubData(ctx, target, offset, size, data=None):
    """Replace bytes ``offset`` .. ``offset + size`` of the bound buffer with ``data``'s first
    ``size`` bytes; GL_INVALID_VALUE outside the buffer, GL_INVALID_OPERATION while mapped.
    As PyOpenGL, ``glBufferSubData(target, offset, data)`` takes the size from the data."""
    if data is None:                     # PyOpenGL's three-argument form
        data = _raw(size)
        size = data.size
    buf, offset, size = _range(ctx, target, offset, size)
    buf.data[offset:offset + size] = _bytes(data, size)


@gl(compiled=False)
def glGetBufferSubData(ctx, target, offset, size, data=None):
    """Bytes ``offset`` .. ``offset + size`` of the bound buffer: written into ``data`` when
    it is a writable array or buffer, and returned as a uint8 array."""
    buf, offset, size = _range(ctx, target, offset, size)
    out = buf.data[offset:offset + size].copy()
    if data is not None:
        view = memoryview(data).cast("B")
        if view.readonly or view.nbytes < size:
            raise GLError(GL_INVALID_VALUE)
        view[:size] = out.tobytes()
    return out


@gl(compiled=False, default=None)
def glMapBuffer(ctx, target, access):
    """The address of the bound buffer's bytes (an int, as PyOpenGL returns a pointer),
    valid until ``glUnmapBuffer``; None after an error (GL returns NULL)."""
    buf = _bound(ctx, target)
    access = int(access)
    if access not in ACCESSES:
        raise GLError(GL_INVALID_ENUM)
    if buf.mapped:
        raise GLError(GL_INVALID_OPERATION)
    if buf.data.size == 0:
        buf.data = np.zeros(1, np.uint8)[:0]
    buf.mapped, buf.access = True, access
    return buf.data.ctypes.data


@gl(compiled=False, default=False)
def glUnmapBuffer(ctx, target):
    """End the mapping; True (the contents are intact: nothing here corrupts them)."""
    buf = _bound(ctx, target)
    if not buf.mapped:
        raise GLError(GL_INVALID_OPERATION)
    buf.mapped = False
    return True


@gl(compiled=False, default=0)
def glGetBufferParameteriv(ctx, target, pname):
    """GL_BUFFER_SIZE, GL_BUFFER_USAGE, GL_BUFFER_ACCESS or GL_BUFFER_MAPPED of the bound buffer."""
    buf = _bound(ctx, target)
    pname = int(pname)
    values = {GL_BUFFER_SIZE: int(buf.data.size), GL_BUFFER_USAGE: buf.usage,
              GL_BUFFER_ACCESS: buf.access, GL_BUFFER_MAPPED: int(buf.mapped)}
    if pname not in values:
        raise GLError(GL_INVALID_ENUM)
    return values[pname]


@gl(compiled=False, default=None)
def glGetBufferPointerv(ctx, target, pname):
    """GL_BUFFER_MAP_POINTER: the mapped address, None (NULL) when not mapped."""
    buf = _bound(ctx, target)
    if int(pname) != GL_BUFFER_MAP_POINTER:
        raise GLError(GL_INVALID_ENUM)
    return buf.data.ctypes.data if buf.mapped else None


@gl(compiled=False, default=False)
def glIsBuffer(ctx, buffer):
    """Whether ``buffer`` names a buffer object (made by glBindBuffer; glGenBuffers only
    reserves the name, as in GL 2.1)."""
    b = ctx.buffers.get(int(buffer))
    return b is not None and b.made


@gl(compiled=False)
def glDeleteBuffers(ctx, n, buffers):
    """Delete the first ``n`` of ``buffers`` (unknown names and 0 are ignored); bindings to a
    deleted buffer, of the targets and of the vertex arrays, revert to 0 (section 2.9)."""
    n = int(n)
    if n < 0:
        raise GLError(GL_INVALID_VALUE)
    for b in np.atleast_1d(np.asarray(buffers, dtype=np.int64))[:n]:
        b = int(b)
        if not b or ctx.buffers.pop(b, None) is None:
            continue
        if ctx.array_buffer == b:
            ctx.array_buffer = 0
        if ctx.element_buffer == b:
            ctx.element_buffer = 0
        for a in ctx.arrays.values():
            if getattr(a, "buffer", 0) == b:
                a.buffer, a.data = 0, np.zeros(0, np.uint8)
