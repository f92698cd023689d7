"""Colour-index and bitmap pixel images (OpenGL 2.1 sections 3.6.4, 3.6.5, 3.7, 4.3.2)
checked against the specification's rules where Mesa 22.3.6 departs from them or
cannot be asked (the cases against Mesa's framebuffer are in
tests/conformance/test_index_images.py)."""

import numpy as np
import pytest

import shadelab.gl as G

PALETTE = np.array([(0.0, 0.2, 1.0, 1.0), (1.0, 0.4, 0.0, 1.0), (0.5, 0.6, 0.8, 0.6),
                    (0.25, 1.0, 0.7, 0.8)], np.float32)


@pytest.fixture
def ctx():
    with G.Context(32, 8, stencil=True) as c:
        G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 1)
        for k in range(4):
            G.glPixelMapfv(G.GL_PIXEL_MAP_I_TO_R + k, 4, PALETTE[:, k])
        yield c


def _expected(indices):
    """The palette entry index & 3 of each index, as 8-bit RGBA (rint(c 255))."""
    return np.rint(PALETTE[np.asarray(indices, np.int64) & 3] * np.float32(255)).astype(np.uint8)


def _draw(w, h, type, data, x=0, y=0):
    G.glWindowPos2i(x, y)
    G.glDrawPixels(w, h, G.GL_COLOR_INDEX, type, data)
    assert G.glGetError() == G.GL_NO_ERROR


def _row(y=0, x=0, n=8):
    img = np.asarray(G.glReadPixels(0, 0, 32, 8, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
    return img.reshape(8, 32, 4)[y, x:x + n]


def test_index_shift_and_offset_apply_to_drawn_indices(ctx):
    # section 3.6.5: shift, then offset, then the lookup at index & (size - 1); llvmpipe's
    # glDrawPixels skips the first two (its glTexImage applies them)
    idx = np.arange(8, dtype=np.uint8)
    for shift, offset in ((1, 1), (-1, 0), (2, -3)):
        G.glPixelTransferi(G.GL_INDEX_SHIFT, shift)
        G.glPixelTransferi(G.GL_INDEX_OFFSET, offset)
        _draw(8, 1, G.GL_UNSIGNED_BYTE, idx)
        s = idx.astype(np.int64)
        want = ((s << shift) if shift >= 0 else (s >> -shift)) + offset
        assert (_row() == _expected(want)).all(), (shift, offset)


def test_component_transfer_does_not_touch_looked_up_colours(ctx):
    # scale, bias and R_TO_R come before the index lookup (as Mesa draws it too)
    G.glPixelTransferf(G.GL_RED_SCALE, 0.5)
    G.glPixelTransferf(G.GL_GREEN_BIAS, 0.25)
    G.glPixelMapfv(G.GL_PIXEL_MAP_R_TO_R, 2, np.array([1.0, 0.0], np.float32))
    G.glPixelTransferi(G.GL_MAP_COLOR, 1)
    _draw(4, 1, G.GL_UNSIGNED_BYTE, np.arange(4, dtype=np.uint8))
    G.glPixelTransferi(G.GL_MAP_COLOR, 0)          # glReadPixels applies them too
    G.glPixelTransferf(G.GL_RED_SCALE, 1.0)
    G.glPixelTransferf(G.GL_GREEN_BIAS, 0.0)
    assert (_row(n=4) == _expected(range(4))).all()


def test_every_type_gives_the_same_colours(ctx):
    # llvmpipe's GL_BYTE images come out one level off (0.2 -> 50, 0.5 -> 129)
    idx = np.array([0, 1, 2, 3, -1, -2, 5, 6])
    for type, dt in ((G.GL_BYTE, np.int8), (G.GL_SHORT, np.int16), (G.GL_INT, np.int32),
                     (G.GL_UNSIGNED_SHORT, np.uint16), (G.GL_UNSIGNED_INT, np.uint32)):
        _draw(8, 1, type, idx.astype(dt))
        assert (_row() == _expected(idx)).all(), type
    # floats: fixed point without fraction bits, truncated toward zero (as Mesa)
    _draw(8, 1, G.GL_FLOAT, np.array([0.4, 0.6, 1.5, 2.5, 3.7, -1.2, 5.0, 6.9], np.float32))
    assert (_row() == _expected([0, 0, 1, 2, 3, -1, 5, 6])).all()


def test_bitmap_rows_are_padded_to_the_alignment(ctx):
    # 6 bits a row take a byte, padded to 2 with GL_UNPACK_ALIGNMENT 2: the second row
    # is the third byte (Mesa's glDrawPixels reads the bits end to end instead)
    G.glPixelStorei(G.GL_UNPACK_ALIGNMENT, 2)
    _draw(6, 2, G.GL_BITMAP, bytes([0b10110000, 0xFF, 0b01001100, 0xFF]))
    assert (_row(0, n=6) == _expected([1, 0, 1, 1, 0, 0])).all()
    assert (_row(1, n=6) == _expected([0, 1, 0, 0, 1, 1])).all()
    G.glPixelStorei(G.GL_UNPACK_LSB_FIRST, 1)
    _draw(6, 1, G.GL_BITMAP, bytes([0b10110000, 0]), y=3)
    assert (_row(3, n=6) == _expected([0, 0, 0, 0, 1, 1])).all()


def test_display_list_looks_up_when_it_runs(ctx):
    # Mesa keeps the colours of the list's first run; the specification looks the
    # palette up each time the list runs
    lst = G.glGenLists(1)
    G.glNewList(lst, G.GL_COMPILE)
    _draw(4, 1, G.GL_UNSIGNED_BYTE, np.arange(4, dtype=np.uint8))
    G.glEndList()
    G.glCallList(lst)
    assert (_row(n=4) == _expected(range(4))).all()
    for k in range(4):
        G.glPixelMapfv(G.GL_PIXEL_MAP_I_TO_R + k, 4, PALETTE[::-1, k].copy())
    G.glCallList(lst)
    assert (_row(n=4) == _expected([3, 2, 1, 0])).all()


def test_stencil_bitmap_through_offset_and_map(ctx):
    # a GL_BITMAP stencil image (Mesa 22.3.6 cannot draw one): bits, offset 2, S_TO_S
    G.glClearStencil(9)
    G.glClear(G.GL_STENCIL_BUFFER_BIT)
    G.glWindowPos2i(1, 1)
    G.glDrawPixels(8, 1, G.GL_STENCIL_INDEX, G.GL_BITMAP, bytes([0b11000101]))
    G.glPixelTransferi(G.GL_INDEX_OFFSET, 2)
    G.glPixelMapfv(G.GL_PIXEL_MAP_S_TO_S, 4, np.array([10, 20, 30, 40], np.float32))
    G.glPixelTransferi(G.GL_MAP_STENCIL, 1)
    G.glWindowPos2i(1, 2)
    G.glDrawPixels(8, 1, G.GL_STENCIL_INDEX, G.GL_BITMAP, bytes([0b11000101]))
    G.glPixelTransferi(G.GL_MAP_STENCIL, 0)
    G.glPixelTransferi(G.GL_INDEX_OFFSET, 0)
    s = np.asarray(G.glReadPixels(0, 0, 32, 8, G.GL_STENCIL_INDEX, G.GL_UNSIGNED_BYTE))
    s = s.reshape(8, 32)
    bits = [1, 1, 0, 0, 0, 1, 0, 1]
    assert s[1, :10].tolist() == [9] + bits + [9]
    assert s[2, 1:9].tolist() == [(40 if b else 30) for b in bits]
    # read back as a bitmap: index & 1, most significant bit first
    packed = G.glReadPixels(1, 1, 8, 1, G.GL_STENCIL_INDEX, G.GL_BITMAP)
    assert np.asarray(packed).tolist() == [[0b11000101]]
    assert G.glGetError() == G.GL_NO_ERROR


def test_errors(ctx):
    one = np.zeros(4, np.uint8)
    for format in (G.GL_RGBA, G.GL_LUMINANCE, G.GL_DEPTH_COMPONENT):
        G.glDrawPixels(1, 1, format, G.GL_BITMAP, one)
        assert G.glGetError() == G.GL_INVALID_ENUM
    G.glReadPixels(0, 0, 1, 1, G.GL_COLOR_INDEX, G.GL_UNSIGNED_BYTE)
    assert G.glGetError() == G.GL_INVALID_OPERATION             # an RGBA framebuffer
    G.glReadPixels(0, 0, 1, 1, G.GL_RGBA, G.GL_BITMAP)
    assert G.glGetError() == G.GL_INVALID_ENUM
    G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGBA, 1, 1, 0, G.GL_RGBA, G.GL_BITMAP, one)
    assert G.glGetError() == G.GL_INVALID_ENUM
    G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_RGBA, 8, 1, 0, G.GL_COLOR_INDEX, G.GL_BITMAP, one)
    assert G.glGetError() == G.GL_NO_ERROR
    with G.Context(4, 4):                                        # no stencil buffer
        G.glDrawPixels(1, 1, G.GL_STENCIL_INDEX, G.GL_BITMAP, one)
        assert G.glGetError() == G.GL_INVALID_OPERATION
    with pytest.raises(ValueError, match="glDrawPixels"):
        G.glDrawPixels(16, 4, G.GL_COLOR_INDEX, G.GL_BITMAP, one)    # too few bytes
