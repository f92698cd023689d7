"""Buffer objects against Mesa: storage from glBufferData, glBufferSubData and a mapped
pointer written through ctypes, drawn from; and the same errors and parameters."""

import ctypes

import numpy as np
import pytest

import shadelab.gl as G
from tests.conformance.compare import agreement, render_mesa, render_shadelab
from tests.oracles import mesa

pytestmark = pytest.mark.mesa

POS = np.array([[-0.9, -0.9, 0], [0.9, -0.9, 0], [0.0, 0.9, 0],
                [-0.9, 0.9, 0], [0.9, 0.9, 0], [0.0, -0.2, 0]], np.float32)
COL = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1],
                [1, 1, 0, 1], [0, 1, 1, 1], [1, 0, 1, 1]], np.float32)


def _address(p):
    """A pointer as an int, whether the binding returns an int or a ctypes pointer."""
    return p if isinstance(p, int) else ctypes.cast(p, ctypes.c_void_p).value


def vbo_program(gl):
    """Positions by glBufferSubData into storage made with no data, colours written
    through a mapped pointer, indices from an element buffer; two triangles."""
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    vbo, cbo, ibo = (int(b) for b in gl.glGenBuffers(3))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, POS.nbytes, None, gl.GL_DYNAMIC_DRAW)
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, POS[:3].nbytes, POS[:3])
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, POS[:3].nbytes, POS[3:].nbytes, POS[3:])
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, cbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, COL.nbytes, None, gl.GL_STREAM_DRAW)
    p = _address(gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY))
    ctypes.memmove(p, COL.ctypes.data, COL.nbytes)
    assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    gl.glColorPointer(4, gl.GL_FLOAT, 0, None)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
    idx = np.array([0, 1, 2, 3, 5, 4], np.uint16)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_SHORT, None)
    gl.glDisableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)


def test_buffer_storage_subdata_and_mapping_draw_as_mesa():
    ours, errors = render_shadelab(vbo_program, 64, 48)
    assert errors == 0
    a = agreement("vbo_subdata_map", ours, render_mesa(vbo_program, 64, 48))
    assert a.covered_ours > 600 and a.coverage_mismatch == 0 and a.identical == 1.0, a


def buffer_state(gl):
    """Errors and parameters of a series of buffer calls, each followed by glGetError."""
    out = []

    def step(value=None):
        out.append((int(gl.glGetError()), value))
    b, other = (int(x) for x in gl.glGenBuffers(2))
    step(bool(gl.glIsBuffer(b)))                                   # reserved, not yet made
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, None, gl.GL_STATIC_DRAW)
    step()                                                         # nothing bound
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
    step(bool(gl.glIsBuffer(b)))
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, None, 0x1234)
    step()
    gl.glBufferData(gl.GL_ARRAY_BUFFER, -1, None, gl.GL_STATIC_DRAW)
    step()
    data = np.arange(16, dtype=np.uint8)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, 16, data, gl.GL_DYNAMIC_COPY)
    step()
    for pname in (gl.GL_BUFFER_SIZE, gl.GL_BUFFER_USAGE, gl.GL_BUFFER_ACCESS, gl.GL_BUFFER_MAPPED):
        v = gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, pname)
        step(int(np.asarray(v).reshape(-1)[0]))
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 12, 8, np.zeros(8, np.uint8))   # past the end
    step()
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, -1, 4, np.zeros(4, np.uint8))
    step()
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 4, 4, np.full(4, 200, np.uint8))
    step()
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)                           # not mapped
    step()
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, 0x1234)
    step()
    p = _address(gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_WRITE))
    step(bytes((ctypes.c_uint8 * 16).from_address(p)))
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)            # mapped twice
    step()
    v = gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_MAPPED)
    step(int(np.asarray(v).reshape(-1)[0]))
    v = gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_ACCESS)
    step(int(np.asarray(v).reshape(-1)[0]))
    (ctypes.c_uint8 * 2).from_address(p + 14)[:] = [7, 9]
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 0, 4, np.zeros(4, np.uint8))    # while mapped
    step()
    step(bool(gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)))
    back = gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 16)
    step(bytes(np.asarray(back, np.uint8).reshape(-1)[:16]))
    gl.glBindBuffer(0x1234, b)
    step()
    gl.glDeleteBuffers(1, [b])
    step(bool(gl.glIsBuffer(b)))
    v = gl.glGetIntegerv(gl.GL_ARRAY_BUFFER_BINDING)
    step(int(np.asarray(v).reshape(-1)[0]))                        # the binding reverted to 0
    gl.glDeleteBuffers(1, [other])
    step()
    return out


def test_buffer_errors_and_parameters_are_mesa_s():
    with G.Context(16, 16):
        ours = buffer_state(G)
    theirs = mesa.call(buffer_state)
    assert len(ours) == len(theirs)
    for k, (a, b) in enumerate(zip(ours, theirs)):
        assert a == b, (k, a, b)
    assert ours[-5][1] == bytes([0, 1, 2, 3, 200, 200, 200, 200, 8, 9, 10, 11, 12, 13, 7, 9])


def test_an_unknown_buffer_parameter_is_invalid_enum():
    # (PyOpenGL itself raises KeyError before calling the driver, so Mesa is not asked)
    with G.Context(8, 8):
        G.glBindBuffer(G.GL_ARRAY_BUFFER, int(G.glGenBuffers(1)))
        assert G.glGetBufferParameteriv(G.GL_ARRAY_BUFFER, 0x1234) == 0
        assert G.glGetError() == G.GL_INVALID_ENUM
        assert G.glGetBufferPointerv(G.GL_ARRAY_BUFFER, G.GL_BUFFER_MAP_POINTER) is None
        p = G.glMapBuffer(G.GL_ARRAY_BUFFER, G.GL_READ_ONLY)
        assert G.glGetBufferPointerv(G.GL_ARRAY_BUFFER, G.GL_BUFFER_MAP_POINTER) == p
        assert G.glGetError() == 0


def mapped_draw(gl):
    """Draws from a mapped vertex buffer and through a mapped element buffer: errors, nothing drawn."""
    out = []
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    vbo, ibo = (int(b) for b in gl.glGenBuffers(2))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, POS.nbytes, POS, gl.GL_STATIC_DRAW)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, None)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_READ_ONLY)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    out.append(int(gl.glGetError()))
    gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
    idx = np.array([0, 1, 2], np.uint16)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, idx.nbytes, idx, gl.GL_STATIC_DRAW)
    gl.glMapBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, gl.GL_READ_ONLY)
    gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_SHORT, None)
    out.append(int(gl.glGetError()))
    gl.glUnmapBuffer(gl.GL_ELEMENT_ARRAY_BUFFER)
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    return out


def test_drawing_from_a_mapped_buffer_is_invalid_operation():
    """The specification's rule (GL 2.1 section 2.9); Mesa's llvmpipe, which allows
    mapped buffers during drawing, sets no error here: the test keeps that recorded."""
    with G.Context(32, 24):
        ours = mapped_draw(G)
        drawn = np.asarray(G.glReadPixels(0, 0, 32, 24, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
    assert ours == [G.GL_INVALID_OPERATION] * 2 and not drawn.any()
    assert mesa.call(mapped_draw, width=32, height=24) == [0, 0]


def short_forms(gl):
    """PyOpenGL's three-argument glBufferData(target, data, usage) and
    glBufferSubData(target, offset, data): sizes taken from the data, read back."""
    out = []
    b = int(gl.glGenBuffers(1))
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, b)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, np.arange(6, dtype=np.float32), gl.GL_STATIC_DRAW)
    out.append(int(gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE)))
    gl.glBufferSubData(gl.GL_ARRAY_BUFFER, 4, np.array([9.5, 8.5], np.float32))
    back = gl.glGetBufferSubData(gl.GL_ARRAY_BUFFER, 0, 24)
    out.append(np.frombuffer(bytes(np.asarray(back, np.uint8).reshape(-1)[:24]),
                             np.float32).tolist())
    out.append(int(gl.glGetError()))
    return out


def test_three_argument_buffer_calls_are_pyopengl_s():
    with G.Context(8, 8):
        ours = short_forms(G)
    assert ours == [24, [0.0, 9.5, 8.5, 3.0, 4.0, 5.0], 0]
    assert ours == mesa.call(short_forms)
