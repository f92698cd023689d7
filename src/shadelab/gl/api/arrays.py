"""Vertex arrays (OpenGL 2.1 section 2.8): client state, pointers, ``glDrawArrays`` and
``glDrawElements``. Arrays may live in buffer objects (:mod:`.buffers`)."""

from __future__ import annotations

import ctypes

import numpy as np

from ..constants import (
    GL_BYTE,
    GL_C3F_V3F,
    GL_C4F_N3F_V3F,
    GL_C4UB_V2F,
    GL_C4UB_V3F,
    GL_COLOR_ARRAY,
    GL_DOUBLE,
    GL_EDGE_FLAG_ARRAY,
    GL_FLOAT,
    GL_FOG_COORD_ARRAY,
    GL_INDEX_ARRAY,
    GL_INT,
    GL_INVALID_ENUM,
    GL_INVALID_OPERATION,
    GL_INVALID_VALUE,
    GL_N3F_V3F,
    GL_NORMAL_ARRAY,
    GL_QUADS,
    GL_SHORT,
    GL_T2F_C3F_V3F,
    GL_T2F_C4F_N3F_V3F,
    GL_T2F_C4UB_V3F,
    GL_T2F_N3F_V3F,
    GL_T2F_V3F,
    GL_T4F_C4F_N3F_V4F,
    GL_T4F_V4F,
    GL_TEXTURE_COORD_ARRAY,
    GL_UNSIGNED_BYTE,
    GL_UNSIGNED_INT,
    GL_UNSIGNED_SHORT,
    GL_V2F,
    GL_V3F,
    GL_VERTEX_ARRAY,
)
from ..context import GLError, Prim
from ..geometry import ALL_MODES, LINE_MODES, decompose, decompose_lines, edge_flags
from .calls import current, gl
from .values import DTYPES, finite

__all__ = ["glColorPointer", "glColorPointerf", "glDisableClientState", "glDrawArrays",
           "glDrawElements", "glDrawRangeElements", "glEnableClientState", "glNormalPointer",
           "glNormalPointerf", "glVertexPointer", "glVertexPointerf", "glFogCoordPointer",
           "glFogCoordPointerEXT"]

f32 = np.float32


_CLIENT_ARRAYS = (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY,
                  GL_FOG_COORD_ARRAY)
# arrays of attributes shadelab ignores: enabling them is accepted
_IGNORED_ARRAYS = (GL_INDEX_ARRAY, GL_EDGE_FLAG_ARRAY)


@gl(compiled=False)
def glEnableClientState(ctx, array):
    """Enable GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY or GL_TEXTURE_COORD_ARRAY."""
    a = int(array)
    if a not in _CLIENT_ARRAYS:
        if a in _IGNORED_ARRAYS:
            return
        raise GLError(GL_INVALID_ENUM)
    ctx.arrays[a].enabled = True


@gl(compiled=False)
def glDisableClientState(ctx, array):
    a = int(array)
    if a not in _CLIENT_ARRAYS:
        if a in _IGNORED_ARRAYS:
            return
        raise GLError(GL_INVALID_ENUM)
    ctx.arrays[a].enabled = False


def _pointer(ctx, which, size, type_, stride, pointer, sizes, types):
    if size not in sizes or stride < 0:
        raise GLError(GL_INVALID_VALUE)
    if type_ not in types:
        raise GLError(GL_INVALID_ENUM)
    a = ctx.arrays[which]
    a.size, a.type, a.stride = int(size), int(type_), int(stride)
    a.buffer = ctx.array_buffer
    if ctx.array_buffer:
        a.data = _offset(pointer)
    else:
        a.data = client_data(pointer, DTYPES[int(type_)])


def client_data(data, dtype):
    """Array data as PyOpenGL takes it: a NumPy array of another dtype or a list is
    converted to ``dtype`` by value; bytes, bytearray, memoryview, array.array and ctypes
    arrays are memory, read as ``dtype``."""
    if isinstance(data, np.ndarray):
        return data if data.dtype == dtype else data.astype(dtype)
    if isinstance(data, (bytes, bytearray, memoryview)) or hasattr(data, "buffer_info") or \
            isinstance(data, ctypes.Array):
        raw = np.frombuffer(bytes(memoryview(data).cast("B")), np.uint8)
        n = raw.size // np.dtype(dtype).itemsize
        return raw[:n * np.dtype(dtype).itemsize].view(dtype)
    return np.asarray(data, dtype)


set_pointer = _pointer       # for glTexCoordPointer (textures.py)


def _offset(p):
    if p is None:
        return 0
    v = getattr(p, "value", p)
    return int(v or 0)


@gl(compiled=False)
def glVertexPointer(ctx, size, type, stride, pointer):
    """Positions: ``size`` 2, 3 or 4 of ``type`` GL_SHORT/INT/FLOAT/DOUBLE, ``stride`` bytes
    apart (0: tightly packed); ``pointer`` an array, or a byte offset into the bound
    GL_ARRAY_BUFFER."""
    _pointer(ctx, GL_VERTEX_ARRAY, int(size), int(type), int(stride), pointer, (2, 3, 4),
             (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE))


@gl(compiled=False)
def glNormalPointer(ctx, type, stride, pointer):
    _pointer(ctx, GL_NORMAL_ARRAY, 3, int(type), int(stride), pointer, (3,),
             (GL_BYTE, GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE))


@gl(compiled=False)
def glColorPointer(ctx, size, type, stride, pointer):
    _pointer(ctx, GL_COLOR_ARRAY, int(size), int(type), int(stride), pointer, (3, 4),
             tuple(DTYPES))


@gl(compiled=False)
def glFogCoordPointer(ctx, type, stride, pointer):
    """The fog coordinate array (GL_FOG_COORD_ARRAY): one GL_FLOAT or GL_DOUBLE a vertex."""
    _pointer(ctx, GL_FOG_COORD_ARRAY, 1, int(type), int(stride), pointer, (1,),
             (GL_FLOAT, GL_DOUBLE))


glFogCoordPointerEXT = glFogCoordPointer


glVertexPointerf = lambda p: glVertexPointer(np.asarray(p).shape[-1], GL_FLOAT, 0,
                                             np.asarray(p, np.float32))
glNormalPointerf = lambda p: glNormalPointer(GL_FLOAT, 0, np.asarray(p, np.float32))
glColorPointerf = lambda p: glColorPointer(np.asarray(p).shape[-1], GL_FLOAT, 0,
                                           np.asarray(p, np.float32))


def _array_bytes(ctx, a):
    """(the bytes array ``a`` reads from, the offset of its first element)."""
    if a.buffer:
        return ctx.buffers[a.buffer].data, a.data
    return np.ascontiguousarray(a.data).view(np.uint8).reshape(-1), 0


def _elements(ctx, a) -> int:
    """How many whole elements array ``a`` holds from its first one."""
    raw, base = _array_bytes(ctx, a)
    item = np.dtype(DTYPES[a.type]).itemsize * a.size
    have = raw.size - base
    return 0 if have < item else (have - item) // (a.stride or item) + 1


def _check_range(ctx, end):
    """GLError(GL_INVALID_OPERATION) unless every enabled array holds elements
    0 .. end - 1. OpenGL leaves reads past an array undefined (Mesa reads whatever
    memory follows it); shadelab draws nothing and says so. Drawing from a mapped
    buffer is GL_INVALID_OPERATION too (section 2.9)."""
    for a in [ctx.arrays[w] for w in _CLIENT_ARRAYS] + [
            ctx.texcoord_array(u) for u in range(len(ctx.texcoord_arrays))
            if u != ctx.client_active_texture]:
        if a.enabled and a.buffer and ctx.buffers[a.buffer].mapped:
            raise GLError(GL_INVALID_OPERATION)
        if a.enabled and end > _elements(ctx, a):
            raise GLError(GL_INVALID_OPERATION)


def _fetch(ctx, a, first, count):
    """``count`` elements of client array ``a`` from ``first``: (count, size) float32."""
    dt = np.dtype(DTYPES[a.type])
    item = dt.itemsize * a.size
    stride = a.stride or item
    raw, base = _array_bytes(ctx, a)
    start = base + first * stride
    need = start + (count - 1) * stride + item if count else start
    if count and need > raw.size:
        raise ValueError(f"vertex array too short: {count} elements from {first} need "
                         f"{need} bytes, have {raw.size}")
    if count == 0:
        return np.zeros((0, a.size), f32)
    view = np.lib.stride_tricks.as_strided(raw[start:], shape=(count, item), strides=(stride, 1))
    vals = np.ascontiguousarray(view).view(dt).reshape(count, a.size)
    return vals


def _normalize_int(vals, type_):
    """Integer normals/colours to floats as OpenGL maps them (table 2.9)."""
    if type_ in (GL_FLOAT, GL_DOUBLE):
        return finite(vals).astype(f32)
    if type_ in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
        return (vals.astype(np.float64) / np.iinfo(DTYPES[type_]).max).astype(f32)
    bits = np.dtype(DTYPES[type_]).itemsize * 8
    return ((2.0 * vals.astype(np.float64) + 1.0) / (2.0 ** bits - 1.0)).astype(f32)


def _array_prim(ctx, mode, first, count, indices=None):
    va = ctx.arrays[GL_VERTEX_ARRAY]
    if not va.enabled:
        return None
    n = count
    V = np.zeros((n, 4), f32)
    V[:, 3] = 1.0
    pos = _fetch(ctx, va, first, n).astype(f32)
    V[:, :va.size] = pos
    na, ca = ctx.arrays[GL_NORMAL_ARRAY], ctx.arrays[GL_COLOR_ARRAY]
    n_inh = c_inh = 0
    if na.enabled:
        N = _normalize_int(_fetch(ctx, na, first, n), na.type)
    else:
        N = np.zeros((n, 3), f32)
        n_inh = n
    if ca.enabled:
        C = np.ones((n, 4), f32)
        C[:, :ca.size] = _normalize_int(_fetch(ctx, ca, first, n), ca.type)
    else:
        C = np.ones((n, 4), f32)
        c_inh = n
    ta = ctx.texcoord_array(0)
    T = None
    if ta.enabled:
        T = np.zeros((n, 4), f32)
        T[:, 3] = 1.0
        T[:, :ta.size] = _fetch(ctx, ta, first, n).astype(f32)
    TU = None                           # units 1..: their arrays, else their current coordinates
    for u in range(1, len(ctx.texcoord_arrays)):
        a = ctx.texcoord_array(u)
        if a.enabled:
            if TU is None:
                TU = np.tile(ctx.multi_texcoord[1:].reshape(1, -1), (n, 1)).astype(f32)
            c = 4 * (u - 1)
            TU[:, c:c + 4] = (0.0, 0.0, 0.0, 1.0)
            TU[:, c:c + a.size] = _fetch(ctx, a, first, n).astype(f32)
    q02 = None
    restart = edges = edges02 = None
    m = n if indices is None else len(indices)
    if mode in LINE_MODES:
        faces, prov, restart = decompose_lines(mode, m)
    else:
        faces, prov = decompose(mode, m)
        edges = edge_flags(mode, m)
    if indices is None:
        if mode == GL_QUADS and ctx.compiling is None:
            q02 = decompose(mode, n, True)[0]
            edges02 = edge_flags(mode, n, True)
    else:
        faces, prov = indices[faces], indices[prov]
    p = Prim(V, N, C, faces.astype(np.int64), prov.astype(np.int64), n_inh, c_inh,
             quads02=q02, CV=np.full(n, bool(ca.enabled)), T=T, restart=restart,
             edges=edges, edges02=edges02)
    p.TU = TU
    fa = ctx.arrays[GL_FOG_COORD_ARRAY]
    if fa.enabled:
        p.F = finite(_fetch(ctx, fa, first, n).astype(np.float64)).astype(f32).reshape(n)
        p.f_inherit = 0
    return p


def _check_mode(mode, call):
    mode = int(mode)
    if mode not in ALL_MODES:
        raise GLError(GL_INVALID_ENUM)
    return mode


def _arrays_prim(ctx, mode, first, count):
    """glDrawArrays' primitive (None: nothing to draw), or a GLError: GL_INVALID_ENUM
    for a bad mode, GL_INVALID_VALUE for first < 0 or count < 0, GL_INVALID_OPERATION
    for vertices past the end of an enabled array."""
    mode, first, count = _check_mode(mode, "glDrawArrays"), int(first), int(count)
    if first < 0 or count < 0:
        raise GLError(GL_INVALID_VALUE)
    if count == 0 or not ctx.arrays[GL_VERTEX_ARRAY].enabled:
        return None
    _check_range(ctx, first + count)
    return _array_prim(ctx, mode, first, count)


_INDEX_TYPES = (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT)


def _elements_prim(ctx, mode, count, type, indices, start=None, end=None):
    """glDrawElements' (glDrawRangeElements') primitive (None: nothing to draw), or a
    GLError: GL_INVALID_ENUM for a bad mode or index type, GL_INVALID_VALUE for
    count < 0 (or end < start), GL_INVALID_OPERATION for fewer than ``count`` indices
    or an index past the end of an enabled array."""
    mode, count, type = _check_mode(mode, "glDrawElements"), int(count), int(type)
    if count < 0 or (start is not None and int(end) < int(start)):
        raise GLError(GL_INVALID_VALUE)
    if type not in _INDEX_TYPES:
        raise GLError(GL_INVALID_ENUM)
    dt = np.dtype(DTYPES[type])
    if ctx.element_buffer:
        if ctx.buffers[ctx.element_buffer].mapped:
            raise GLError(GL_INVALID_OPERATION)
        raw = ctx.buffers[ctx.element_buffer].data
        off = _offset(indices)
        if off < 0:
            raise GLError(GL_INVALID_OPERATION)
        idx = np.frombuffer(raw[off:off + count * dt.itemsize].tobytes(), dt)
    else:
        if indices is None:
            raise TypeError("glDrawElements: indices is None and no "
                            "GL_ELEMENT_ARRAY_BUFFER is bound")
        idx = client_data(indices, dt).reshape(-1)
        if idx.dtype != dt:
            idx = idx.astype(dt)
    if idx.size < count:
        raise GLError(GL_INVALID_OPERATION)
    idx = idx[:count].astype(np.int64)
    if count == 0 or not ctx.arrays[GL_VERTEX_ARRAY].enabled:
        return None
    hi = int(idx.max()) + 1
    _check_range(ctx, hi)
    return _array_prim(ctx, mode, 0, hi, idx)


@gl()
def glDrawArrays(ctx, mode, first, count):
    """Draw ``count`` vertices of the enabled arrays from ``first`` as one primitive."""
    p = _arrays_prim(ctx, mode, first, count)
    if p is not None:
        ctx.execute(p)


@gl()
def glDrawElements(ctx, mode, count, type, indices):
    """Draw the vertices ``indices`` (GL_UNSIGNED_BYTE/SHORT/INT; an array, or a byte offset
    into the bound GL_ELEMENT_ARRAY_BUFFER) as one primitive."""
    p = _elements_prim(ctx, mode, count, type, indices)
    if p is not None:
        ctx.execute(p)


@gl()
def glDrawRangeElements(ctx, mode, start, end, count, type, indices):
    """glDrawElements whose indices lie in [start, end] (GL_INVALID_VALUE when
    end < start; indices outside the range are drawn, which OpenGL allows)."""
    p = _elements_prim(ctx, mode, count, type, indices, start, end)
    if p is not None:
        ctx.execute(p)


# Inside glNewList the array functions must compile the dereferenced data (not the call)
def _compiling_array_call(fn, build):
    def wrapper(*args):
        ctx = current()
        if ctx.compiling is None:
            return fn(*args)
        if ctx.builder is not None:
            ctx.set_error(GL_INVALID_OPERATION)
            return None
        try:
            p = build(ctx, *args)
        except GLError as e:
            ctx.set_error(e.code)
            return None
        if p is not None:
            ctx.emit(p)
        return None
    wrapper.__name__ = fn.__name__
    wrapper.__doc__ = fn.__doc__
    wrapper.__wrapped__ = fn.__wrapped__
    return wrapper


def _build_range_elements(ctx, mode, start, end, count, type, indices):
    return _elements_prim(ctx, mode, count, type, indices, start, end)


glDrawArrays = _compiling_array_call(glDrawArrays, _arrays_prim)
glDrawElements = _compiling_array_call(glDrawElements, _elements_prim)
glDrawRangeElements = _compiling_array_call(glDrawRangeElements, _build_range_elements)


# --------------------------------------------------------------------------------------
# glInterleavedArrays, glArrayElement, glMultiDrawArrays, glMultiDrawElements
# --------------------------------------------------------------------------------------

# OpenGL 2.1 table 2.5: format -> (texture coordinate size, colour (size, type), normal?,
# vertex size); the offsets follow from the order t, c, n, v (GL_UNSIGNED_BYTE colours
# take one float's room)
INTERLEAVED = {
    GL_V2F: (0, None, False, 2), GL_V3F: (0, None, False, 3),
    GL_C4UB_V2F: (0, (4, GL_UNSIGNED_BYTE), False, 2),
    GL_C4UB_V3F: (0, (4, GL_UNSIGNED_BYTE), False, 3),
    GL_C3F_V3F: (0, (3, GL_FLOAT), False, 3), GL_N3F_V3F: (0, None, True, 3),
    GL_C4F_N3F_V3F: (0, (4, GL_FLOAT), True, 3), GL_T2F_V3F: (2, None, False, 3),
    GL_T4F_V4F: (4, None, False, 4), GL_T2F_C4UB_V3F: (2, (4, GL_UNSIGNED_BYTE), False, 3),
    GL_T2F_C3F_V3F: (2, (3, GL_FLOAT), False, 3), GL_T2F_N3F_V3F: (2, None, True, 3),
    GL_T2F_C4F_N3F_V3F: (2, (4, GL_FLOAT), True, 3),
    GL_T4F_C4F_N3F_V4F: (4, (4, GL_FLOAT), True, 4),
}


def interleaved_layout(format):
    """{array: (size, type, byte offset)} and the packed stride in bytes of an interleaved
    ``format`` (table 2.5)."""
    tc, color, normal, vsize = INTERLEAVED[format]
    out, off = {}, 0
    if tc:
        out[GL_TEXTURE_COORD_ARRAY] = (tc, GL_FLOAT, off)
        off += 4 * tc
    if color is not None:
        out[GL_COLOR_ARRAY] = (color[0], color[1], off)
        off += 4 if color[1] == GL_UNSIGNED_BYTE else 4 * color[0]
    if normal:
        out[GL_NORMAL_ARRAY] = (3, GL_FLOAT, off)
        off += 12
    out[GL_VERTEX_ARRAY] = (vsize, GL_FLOAT, off)
    return out, off + 4 * vsize


def _raw_bytes(pointer):
    """Client memory as bytes (uint8): an array's own memory; a list is float32 values."""
    if isinstance(pointer, np.ndarray):
        return np.ascontiguousarray(pointer).view(np.uint8).reshape(-1)
    if isinstance(pointer, (list, tuple)):
        return np.asarray(pointer, np.float32).view(np.uint8).reshape(-1)
    return client_data(pointer, np.uint8)


@gl(compiled=False)
def glInterleavedArrays(ctx, format, stride, pointer):
    """Set the vertex, normal, colour and texture coordinate arrays at once from one
    interleaved array of ``format`` (GL_V2F ... GL_T4F_C4F_N3F_V4F, table 2.5) whose
    elements are ``stride`` bytes apart (0: packed); enables the arrays the format has and
    disables the others. ``pointer``: an array, bytes, or a byte offset into the bound
    GL_ARRAY_BUFFER."""
    format, stride = int(format), int(stride)
    if format not in INTERLEAVED:
        raise GLError(GL_INVALID_ENUM)
    if stride < 0:
        raise GLError(GL_INVALID_VALUE)
    layout, packed = interleaved_layout(format)
    stride = stride or packed
    raw = None if ctx.array_buffer else _raw_bytes(pointer)
    for which in _CLIENT_ARRAYS:
        a = ctx.arrays[which]
        a.enabled = which in layout
        if not a.enabled:
            continue
        size, type_, off = layout[which]
        a.size, a.type, a.stride = size, type_, stride
        a.buffer = ctx.array_buffer
        if ctx.array_buffer:
            a.data = _offset(pointer) + off
        else:
            item = np.dtype(DTYPES[type_]).itemsize
            part = raw[off:]
            a.data = part[:len(part) // item * item].view(DTYPES[type_])


def _element(ctx, i):
    """Element ``i`` of the enabled arrays: {array: (size,) float32 values as OpenGL reads
    them (normals and colours of integer types normalised)}."""
    out = {}
    for which in (GL_NORMAL_ARRAY, GL_COLOR_ARRAY, GL_TEXTURE_COORD_ARRAY, GL_VERTEX_ARRAY):
        a = ctx.arrays[which]
        if a.enabled:
            v = _fetch(ctx, a, i, 1)
            if which in (GL_NORMAL_ARRAY, GL_COLOR_ARRAY):
                v = _normalize_int(v, a.type)
            out[which] = v.astype(np.float64).reshape(-1)
    return out


def glArrayElement(i):
    """Element ``i`` of the enabled arrays as glNormal, glColor, glTexCoord and (between
    glBegin and glEnd) glVertex calls, in that order; display lists compile the values."""
    from . import immediate
    ctx = current()
    i = int(i)
    if i < 0:
        ctx.set_error(GL_INVALID_VALUE)
        return
    try:
        values = _element(ctx, i)
    except GLError as e:
        ctx.set_error(e.code)
        return
    if GL_NORMAL_ARRAY in values:
        immediate.glNormal3f(*values[GL_NORMAL_ARRAY][:3])
    if GL_COLOR_ARRAY in values:
        c = values[GL_COLOR_ARRAY]
        immediate.glColor4f(*c[:3], c[3] if len(c) > 3 else 1.0)
    if GL_TEXTURE_COORD_ARRAY in values:
        t = np.array([0.0, 0.0, 0.0, 1.0])
        v = values[GL_TEXTURE_COORD_ARRAY]
        t[:len(v)] = v
        immediate.glTexCoord4f(*t)
    if GL_VERTEX_ARRAY in values:
        v = np.array([0.0, 0.0, 0.0, 1.0])
        p = values[GL_VERTEX_ARRAY]
        v[:len(p)] = p
        immediate.glVertex4f(*v)


def glMultiDrawArrays(mode, first, count, drawcount):
    """``glDrawArrays(mode, first[i], count[i])`` for i < ``drawcount``; GL_INVALID_VALUE
    for a negative drawcount."""
    ctx = current()
    drawcount = int(drawcount)
    if drawcount < 0:
        ctx.set_error(GL_INVALID_VALUE)
        return
    first = np.asarray(first).reshape(-1)
    count = np.asarray(count).reshape(-1)
    for i in range(drawcount):
        glDrawArrays(mode, int(first[i]), int(count[i]))


def glMultiDrawElements(mode, count, type, indices, drawcount):
    """``glDrawElements(mode, count[i], type, indices[i])`` for i < ``drawcount``
    (``indices`` a sequence of index arrays, or of byte offsets into the bound
    GL_ELEMENT_ARRAY_BUFFER); GL_INVALID_VALUE for a negative drawcount."""
    ctx = current()
    drawcount = int(drawcount)
    if drawcount < 0:
        ctx.set_error(GL_INVALID_VALUE)
        return
    count = np.asarray(count).reshape(-1)
    for i in range(drawcount):
        glDrawElements(mode, int(count[i]), type, indices[i])


__all__ += ["glArrayElement", "glInterleavedArrays", "glMultiDrawArrays", "glMultiDrawElements"]
