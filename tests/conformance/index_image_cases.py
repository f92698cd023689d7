"""Colour-index and bitmap images (glDrawPixels and glTexImage2D of GL_COLOR_INDEX,
GL_STENCIL_INDEX with GL_BITMAP) run on shadelab.gl and Mesa.

Same conventions as ``pixel_map_cases.py`` (an 8-bit stencil buffer, cleared to (0, 0,
0, 0)). ``INDEX_IMAGE_CASES`` lists (name, program, width, height);
``test_index_images.py`` runs them and asks every pixel identical.

Two things Mesa 22.3.6 does not do as the specification says (docs/dev/llvmpipe.md,
"Colour-index and bitmap images"), and how the cases stay honest about them:

- llvmpipe's glDrawPixels of GL_COLOR_INDEX ignores GL_INDEX_SHIFT and GL_INDEX_OFFSET
  (its glTexImage applies them): the glDrawPixels cases leave them at 0, the texture
  case uses them, and tests/gl/test_index_images.py checks the specification's rule.
- Mesa's glDrawPixels of GL_BITMAP images reads the rows packed end to end, without the
  padding of each row to whole bytes and the alignment (and GL_STENCIL_INDEX bitmaps it
  does not draw at all: "Unsupported format/type"). Cases whose rows are whole aligned
  bytes run the same program on both; the others take ``reference=True`` on Mesa, which
  draws the same bytes with glBitmap under the same unpack state (the specification
  unpacks a bitmap exactly as glDrawPixels unpacks a GL_COLOR_INDEX / GL_BITMAP image,
  section 3.7), so the reference is still Mesa's reading of those bytes.
"""

from __future__ import annotations

import numpy as np

from tests.conformance.fragment_cases import _clear_all, _quad
from tests.conformance.gl_cases import H, W, ortho2d

_I_TO = ("GL_PIXEL_MAP_I_TO_R", "GL_PIXEL_MAP_I_TO_G", "GL_PIXEL_MAP_I_TO_B",
         "GL_PIXEL_MAP_I_TO_A")

# a 4-entry palette (entries chosen away from 8-bit ties) and a 2-entry one whose index 0
# is transparent black, so that a bitmap's 0 bits leave the cleared background as it is
PALETTE = ((0.0, 0.2, 1.0, 1.0), (1.0, 0.4, 0.0, 1.0), (0.5, 0.6, 0.8, 0.6),
           (0.25, 1.0, 0.7, 0.8))
INK = ((0.0, 0.0, 0.0, 0.0), (0.9, 0.6, 0.2, 1.0))


def _palette(gl, entries):
    for c, name in enumerate(_I_TO):
        t = np.array([e[c] for e in entries], np.float32)
        gl.glPixelMapfv(getattr(gl, name), len(t), t)


def _store(gl, lsb=0, align=1, skip_pixels=0, skip_rows=0, row_length=0):
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, lsb)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, align)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, skip_pixels)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, skip_rows)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, row_length)


def _bytes(n, seed):
    """``n`` pseudo-random bytes (no palindromic bit patterns: LSB and MSB first differ)."""
    return np.random.default_rng(seed).integers(1, 255, n).astype(np.uint8)


def index_palette(gl):
    """GL_COLOR_INDEX images of GL_UNSIGNED_BYTE, GL_SHORT, GL_UNSIGNED_INT,
    GL_UNSIGNED_SHORT and GL_FLOAT (indices 0 ... 2^32 - 1, negative ones, fractions;
    GL_BYTE, where llvmpipe's colours are a level off, is in tests/gl) through a 4-entry I_TO_R/G/B/A palette (index & 3), one of
    them zoomed (2, -2)."""
    _clear_all(gl)
    ortho2d(gl)
    _palette(gl, PALETTE)
    _store(gl)
    i, j = np.indices((20, 24))
    ramp = ((i * 24 + j) * 7) % 256
    gl.glRasterPos2i(2, 2)
    gl.glDrawPixels(24, 20, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, ramp.astype(np.uint8))
    gl.glRasterPos2i(30, 2)
    gl.glDrawPixels(24, 20, gl.GL_COLOR_INDEX, gl.GL_SHORT, (ramp - 128).astype(np.int16))
    gl.glRasterPos2i(58, 2)
    gl.glDrawPixels(24, 20, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_INT,
                    (ramp * 16777259).astype(np.uint32))
    gl.glRasterPos2i(86, 2)
    gl.glDrawPixels(24, 20, gl.GL_COLOR_INDEX, gl.GL_FLOAT,
                    ((ramp - 100) * 0.37).astype(np.float32))
    gl.glPixelZoom(2.0, -2.0)
    gl.glRasterPos2i(10, 90)
    gl.glDrawPixels(24, 20, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_SHORT,
                    (ramp * 257).astype(np.uint16))
    gl.glPixelZoom(1.0, 1.0)


def index_list_and_map(gl):
    """glDrawPixels(GL_COLOR_INDEX) compiled into a display list, the palette changed
    after compiling (the lookup happens when the list runs), run twice, the second time
    moved and blended over the first."""
    _clear_all(gl)
    ortho2d(gl)
    _palette(gl, PALETTE)
    _store(gl)
    idx = (np.indices((30, 40)).sum(0) // 3 % 4).astype(np.uint8)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glRasterPos2i(4, 4)
    gl.glDrawPixels(40, 30, gl.GL_COLOR_INDEX, gl.GL_UNSIGNED_BYTE, idx)
    gl.glEndList()
    _palette(gl, PALETTE[::-1])
    gl.glCallList(lst)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glTranslatef(30.0, 20.0, 0.0)
    gl.glCallList(lst)
    gl.glDisable(gl.GL_BLEND)


def index_bitmap_msb(gl):
    """A GL_COLOR_INDEX / GL_BITMAP image 32 bits wide (whole bytes, alignment 1), most
    significant bit first, its 0 bits through index 0 and 1 bits through index 1 of the
    4-entry palette, zoomed (2, 2)."""
    _clear_all(gl)
    ortho2d(gl)
    _palette(gl, PALETTE)
    _store(gl)
    gl.glPixelZoom(2.0, 2.0)
    gl.glRasterPos2i(8, 6)
    gl.glDrawPixels(32, 24, gl.GL_COLOR_INDEX, gl.GL_BITMAP, _bytes(4 * 24, 1))
    gl.glPixelZoom(1.0, 1.0)


def index_bitmap_lsb(gl):
    """As ``index_bitmap_msb`` with GL_UNPACK_LSB_FIRST, 48 bits wide, unzoomed."""
    _clear_all(gl)
    ortho2d(gl)
    _palette(gl, PALETTE)
    _store(gl, lsb=1)
    gl.glRasterPos2i(20, 30)
    gl.glDrawPixels(48, 40, gl.GL_COLOR_INDEX, gl.GL_BITMAP, _bytes(6 * 40, 2))
    _store(gl)


def _bitmap_or_reference(gl, reference, width, height, data, x, y):
    if reference:                   # Mesa: glBitmap of the same bytes in the INK colour
        gl.glColor4f(*INK[1])
        gl.glRasterPos2i(x, y)
        gl.glBitmap(width, height, 0.0, 0.0, 0.0, 0.0, data)
    else:
        gl.glRasterPos2i(x, y)
        gl.glDrawPixels(width, height, gl.GL_COLOR_INDEX, gl.GL_BITMAP, data)


def index_bitmap_alignment(gl, reference=False):
    """GL_COLOR_INDEX / GL_BITMAP images whose rows end inside a byte: 13 bits wide with
    alignment 4, and 21 bits from a 30-bit row length with 3 pixels and 2 rows skipped,
    LSB first and alignment 2 (the INK palette: 0 transparent)."""
    _clear_all(gl)
    ortho2d(gl)
    _palette(gl, INK)
    _store(gl, align=4)
    _bitmap_or_reference(gl, reference, 13, 30, _bytes(4 * 30, 3), 6, 10)
    _store(gl, lsb=1, align=2, skip_pixels=3, skip_rows=2, row_length=30)
    _bitmap_or_reference(gl, reference, 21, 40, _bytes(4 * 42, 4), 40, 20)
    _store(gl, align=8, skip_pixels=5)
    _bitmap_or_reference(gl, reference, 27, 16, _bytes(8 * 16, 5), 80, 60)
    _store(gl)


def _stencil_bits(gl, reference, width, height, data, x, y):
    if reference:                   # Mesa: glBitmap writes 1 through the stencil test
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_REPLACE)
        gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
        gl.glRasterPos2i(x, y)
        gl.glBitmap(width, height, 0.0, 0.0, 0.0, 0.0, data)
        gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
        gl.glDisable(gl.GL_STENCIL_TEST)
    else:
        gl.glRasterPos2i(x, y)
        gl.glDrawPixels(width, height, gl.GL_STENCIL_INDEX, gl.GL_BITMAP, data)


def stencil_bitmap_mask(gl, reference=False):
    """A GL_STENCIL_INDEX / GL_BITMAP image (40 x 36, alignment 1) written to a stencil
    buffer cleared to 0, then 19 x 20 LSB-first bits with alignment 4, then used as a
    mask: a gradient quad drawn where the stencil is 1, another where it is 0."""
    _clear_all(gl)
    ortho2d(gl)
    _store(gl)
    _stencil_bits(gl, reference, 40, 36, _bytes(5 * 36, 6), 10, 8)
    _store(gl, lsb=1, align=4)
    _stencil_bits(gl, reference, 19, 20, _bytes(4 * 20, 7), 70, 50)
    _store(gl)
    gl.glEnable(gl.GL_STENCIL_TEST)
    gl.glStencilOp(gl.GL_KEEP, gl.GL_KEEP, gl.GL_KEEP)
    gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
    _quad(gl, 0, 0, W, H, [(1, 0, 0, 1), (1, 1, 0, 1), (0, 1, 1, 1), (0, 0, 1, 1)])
    gl.glStencilFunc(gl.GL_EQUAL, 0, 0xFF)
    _quad(gl, 4, 4, W - 4, H - 4, [(0.2, 0.3, 0.4, 0.5)])
    gl.glDisable(gl.GL_STENCIL_TEST)


def texture_index(gl):
    """glTexImage2D of a GL_COLOR_INDEX image (GL_UNSIGNED_BYTE, shifted left 1 and offset
    by 1, so indices 1 and 3 of the palette) and of a GL_BITMAP one (16 x 16), drawn on
    quads with GL_REPLACE and GL_NEAREST."""
    _clear_all(gl)
    ortho2d(gl)
    _palette(gl, PALETTE)
    _store(gl)
    tex = gl.glGenTextures(2)
    idx = (np.indices((16, 16)).sum(0) % 5).astype(np.uint8)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex[0])
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 1)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_COLOR_INDEX,
                    gl.GL_UNSIGNED_BYTE, idx)
    gl.glPixelTransferi(gl.GL_INDEX_SHIFT, 0)
    gl.glPixelTransferi(gl.GL_INDEX_OFFSET, 0)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex[1])
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_COLOR_INDEX,
                    gl.GL_BITMAP, _bytes(2 * 16, 8))
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    for t, x0 in zip(tex, (8, 68)):
        gl.glBindTexture(gl.GL_TEXTURE_2D, t)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
        gl.glBegin(gl.GL_QUADS)
        for (s, u), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                                  ((x0, 8), (x0 + 48, 8), (x0 + 48, 56), (x0, 56))):
            gl.glTexCoord2f(s, u)
            gl.glVertex2f(x, y)
        gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


INDEX_IMAGE_CASES = [(f.__name__, f, W, H) for f in (
    index_palette, index_list_and_map, index_bitmap_msb, index_bitmap_lsb,
    index_bitmap_alignment, stencil_bitmap_mask, texture_index)]

REFERENCE_BY_GLBITMAP = {"index_bitmap_alignment", "stencil_bitmap_mask"}
"""Cases Mesa runs with ``reference=True`` (see the module docstring)."""
