"""Pixel conformance cases: raster positions, glDrawPixels, glBitmap, glCopyPixels, GLUT text.

Same conventions as ``gl_cases.py`` (plain PyOpenGL names from ``gl``, clear to
(0, 0, 0, 0), draw with alpha > 0). ``PIXEL_CASES`` lists (name, program,
width, height); ``test_pixels.py`` runs them on shadelab.gl and on Mesa.
"""

from __future__ import annotations

import numpy as np

from shadelab.gl.glut import constants as K
from tests.conformance.gl_cases import H, W, camera, clear, light, material, ortho2d


def image(w=30, h=20, alpha=200):
    """(h, w, 4) uint8: red along x, green along y, a blue diagonal band."""
    i, j = np.indices((h, w))
    img = np.empty((h, w, 4), np.uint8)
    img[..., 0] = (j * 255) // max(w - 1, 1)
    img[..., 1] = (i * 255) // max(h - 1, 1)
    img[..., 2] = np.where((i + j) % 7 < 3, 230, 40)
    img[..., 3] = alpha
    return img


SMILEY = np.array([0x3c, 0x42, 0x99, 0xa5, 0x81, 0xa5, 0x42, 0x3c], np.uint8)   # bottom row first


def quad(gl, z=0.0, color=(0.2, 0.4, 0.9, 1.0)):
    gl.glColor4f(*color)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((20, 10), (100, 10), (100, 80), (20, 80)):
        gl.glVertex3f(x, y, z)
    gl.glEnd()


# --------------------------------------------------------------------------------------
# glDrawPixels
# --------------------------------------------------------------------------------------

def draw_rgba_ubyte(gl):
    clear(gl)
    ortho2d(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2f(10.3, 12.6)
    gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image())
    gl.glRasterPos2i(70, 50)
    gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image(alpha=255).tobytes())


def draw_rgb_alignment(gl):
    """GL_RGB rows of 31 * 3 bytes padded to the default 4-byte alignment."""
    clear(gl)
    ortho2d(gl)
    img = image(31, 17)[..., :3]
    rows = np.zeros((17, 96), np.uint8)
    rows[:, :93] = img.reshape(17, 93)
    gl.glRasterPos2i(40, 30)
    gl.glDrawPixels(31, 17, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, rows)


def draw_ubyte_formats(gl):
    """Every other 8-bit colour format side by side, one of them zoomed and one over the
    whole window's width and clipped (the copy without a float image,
    ``raster.pixels.write_unorm8``), and one blended (through the fragment operations)."""
    clear(gl)
    ortho2d(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    img = image(W + 8, 12, alpha=170)
    gl.glRasterPos2i(-4, 0)
    gl.glDrawPixels(W + 8, 12, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    x = 2
    for fmt, take in ((gl.GL_BGR, [2, 1, 0]), (gl.GL_LUMINANCE, [0]),
                      (gl.GL_LUMINANCE_ALPHA, [1, 3]), (gl.GL_RED, [0]), (gl.GL_GREEN, [1]),
                      (gl.GL_BLUE, [2]), (gl.GL_ALPHA, [3])):
        gl.glRasterPos2i(x, 16)
        gl.glDrawPixels(14, 20, fmt, gl.GL_UNSIGNED_BYTE,
                        np.ascontiguousarray(image(14, 20, alpha=90)[..., take]))
        x += 16
    gl.glPixelZoom(1.5, -2.0)
    gl.glRasterPos2i(10, 90)
    gl.glDrawPixels(30, 20, gl.GL_BGRA, gl.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(image(alpha=120)[..., [2, 1, 0, 3]]))
    gl.glPixelZoom(1.0, 1.0)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glRasterPos2i(70, 50)
    gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image(alpha=100))
    gl.glDisable(gl.GL_BLEND)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)


def draw_luminance_float(gl):
    clear(gl)
    ortho2d(gl)
    lum = np.linspace(0.0, 1.0, 40 * 25, dtype=np.float32).reshape(25, 40)
    gl.glRasterPos2i(5, 5)
    gl.glDrawPixels(40, 25, gl.GL_LUMINANCE, gl.GL_FLOAT, lum)
    la = np.stack([lum, 1.0 - 0.5 * lum], -1).astype(np.float32)
    gl.glRasterPos2i(60, 50)
    gl.glDrawPixels(40, 25, gl.GL_LUMINANCE_ALPHA, gl.GL_FLOAT, la)


def draw_rgba_float(gl):
    clear(gl)
    ortho2d(gl)
    img = image(24, 24).astype(np.float32) / 255.0
    img[..., 3] = 0.75
    img[3:6, :, 0] = 1.7                     # clamped to 1
    gl.glRasterPos2i(50, 40)
    gl.glDrawPixels(24, 24, gl.GL_RGBA, gl.GL_FLOAT, img)


def draw_bgra_skip(gl):
    """GL_BGRA with row length and skipped rows and pixels."""
    clear(gl)
    ortho2d(gl)
    img = image(40, 30, alpha=255)[..., [2, 1, 0, 3]]
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 40)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 5)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 7)
    gl.glRasterPos2i(30, 20)
    gl.glDrawPixels(25, 20, gl.GL_BGRA, gl.GL_UNSIGNED_BYTE, np.ascontiguousarray(img))
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 0)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 0)


def draw_zoom(gl):
    clear(gl)
    ortho2d(gl)
    img = image(16, 10, alpha=255)
    gl.glPixelZoom(2.0, 3.0)
    gl.glRasterPos2i(4, 4)
    gl.glDrawPixels(16, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(-1.5, 2.5)
    gl.glRasterPos2i(120, 20)
    gl.glDrawPixels(16, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(1.0, -1.0)
    gl.glRasterPos2i(40, 90)
    gl.glDrawPixels(16, 10, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glPixelZoom(1.0, 1.0)


def draw_depth_test(gl):
    """A quad at depth 0 (window 0.5), then images in front of and behind it."""
    clear(gl)
    ortho2d(gl)
    quad(gl, 0.0)
    img = image(40, 30, alpha=255)
    gl.glRasterPos3f(10, 20, 0.5)           # window z 0.25: in front
    gl.glDrawPixels(40, 30, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glRasterPos3f(75, 40, -0.5)          # window z 0.75: behind
    gl.glDrawPixels(40, 30, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)


def draw_transfer(gl):
    clear(gl)
    ortho2d(gl)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25)
    gl.glPixelTransferf(gl.GL_BLUE_SCALE, 2.0)
    gl.glPixelTransferf(gl.GL_ALPHA_BIAS, -0.1)
    gl.glRasterPos2i(20, 20)
    gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image(alpha=230))
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.0)
    gl.glPixelTransferf(gl.GL_BLUE_SCALE, 1.0)
    gl.glPixelTransferf(gl.GL_ALPHA_BIAS, 0.0)
    gl.glRasterPos2i(70, 50)
    gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image(alpha=230))


def draw_depth_component(gl):
    """Depth written by glDrawPixels(GL_DEPTH_COMPONENT) then a quad tested against it."""
    clear(gl)
    ortho2d(gl)
    d = np.tile(np.linspace(0.0, 1.0, 60, dtype=np.float32), (40, 1))
    gl.glColor4f(1.0, 0.5, 0.0, 1.0)
    gl.glRasterPos2i(30, 20)                # the raster colour colours the fragments
    gl.glDrawPixels(60, 40, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, d)
    quad(gl, 0.0)                           # window z 0.5: hidden where the depth < 0.5


def draw_perspective_raster(gl):
    """Raster positions through a perspective camera, one outside the view volume."""
    clear(gl)
    camera(gl)
    img = image(20, 14, alpha=255)
    for p in ((-1.0, -0.5, 0.0), (0.5, 0.3, -2.0), (0.0, 0.0, 4.5), (3.0, 0.0, 0.0)):
        gl.glRasterPos3f(*p)
        gl.glDrawPixels(20, 14, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)


def draw_window_pos(gl):
    clear(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glColor4f(0.3, 0.9, 0.5, 1.0)
    gl.glWindowPos2i(10, 10)
    gl.glDrawPixels(30, 20, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, image(alpha=255)[..., :3].copy())
    gl.glWindowPos3f(60.0, 40.0, 0.0)
    gl.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, SMILEY)


# --------------------------------------------------------------------------------------
# raster position colour (lit, unlit) through glBitmap
# --------------------------------------------------------------------------------------

def bitmap_unlit(gl):
    clear(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    ortho2d(gl)
    gl.glColor4f(1.0, 1.0, 0.0, 1.0)
    gl.glRasterPos2f(5.5, 60.2)
    for k in range(8):
        gl.glBitmap(8, 8, 0.0, 0.0, 10.0, 1.0, SMILEY)
    gl.glColor4f(0.2, 0.8, 1.0, 1.0)        # no effect until the next glRasterPos
    gl.glBitmap(8, 8, 4.0, 4.0, 0.0, -20.0, SMILEY)
    gl.glBitmap(8, 8, 4.0, 4.0, 0.0, -20.0, SMILEY)
    gl.glRasterPos2i(20, 20)
    gl.glBitmap(16, 3, 0.0, 0.0, 0.0, 0.0, np.array([0xff, 0x0f, 0xaa, 0x55, 0xf0, 0xff],
                                                    np.uint8))


def bitmap_lit(gl):
    """The raster position is lit: its colour is the lit colour of the point."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(1.0, 1.0, 2.0, 0.0), diffuse=(1.0, 0.9, 0.7, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, ambient=(0.2, 0.1, 0.1, 1.0), diffuse=(0.8, 0.3, 0.2, 1.0),
             specular=(0.5, 0.5, 0.5, 1.0), shininess=20.0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    big = np.full(16 * 2, 0xff, np.uint8)
    for i, n in enumerate(((0, 0, 1), (1, 0, 0), (0, 1, 1), (-1, 0.5, 1), (0.3, 0.3, -1))):
        gl.glNormal3f(*n)
        gl.glRasterPos3f(-1.2 + 0.55 * i, -0.3 + 0.2 * i, 0.0)
        gl.glBitmap(16, 16, 0.0, 0.0, 0.0, 0.0, big)


def bitmap_clipped(gl):
    """An invalid raster position: glBitmap draws nothing and does not move it."""
    clear(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    ortho2d(gl)
    gl.glColor4f(1.0, 0.3, 0.3, 1.0)
    gl.glRasterPos2i(10, 10)
    gl.glBitmap(8, 8, 0.0, 0.0, 20.0, 0.0, SMILEY)
    gl.glRasterPos2i(-5, 10)                # outside: invalid
    gl.glBitmap(8, 8, 0.0, 0.0, 20.0, 0.0, SMILEY)
    gl.glBitmap(8, 8, 0.0, 0.0, 20.0, 0.0, SMILEY)
    gl.glRasterPos2i(60, 40)
    gl.glBitmap(8, 8, 20.0, 0.0, 0.0, 0.0, SMILEY)   # xorig: starts off-window at the left
    gl.glRasterPos2i(4, 40)
    gl.glBitmap(8, 8, 8.0, 0.0, 0.0, 0.0, SMILEY)    # partly left of the window


def bitmap_unpack(gl):
    """Bitmap rows read with GL_UNPACK_LSB_FIRST, row length, skipped rows and pixels,
    and alignment 2."""
    clear(gl)
    ortho2d(gl)
    rng = np.random.default_rng(5)
    bits = rng.integers(0, 256, 4 * 20, dtype=np.uint8)      # 20 rows of 32 bits
    gl.glColor4f(0.4, 1.0, 0.6, 1.0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 2)
    gl.glRasterPos2i(10, 10)
    gl.glPixelStorei(gl.GL_UNPACK_ROW_LENGTH, 32)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_ROWS, 2)
    gl.glPixelStorei(gl.GL_UNPACK_SKIP_PIXELS, 5)
    gl.glBitmap(21, 15, 0.0, 0.0, 40.0, 0.0, bits)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    gl.glBitmap(21, 15, 0.0, 0.0, 40.0, 0.0, bits)
    for pname in (gl.GL_UNPACK_ROW_LENGTH, gl.GL_UNPACK_SKIP_ROWS, gl.GL_UNPACK_SKIP_PIXELS):
        gl.glPixelStorei(pname, 0)
    gl.glBitmap(13, 9, 0.0, 0.0, 0.0, 0.0, bits)             # rows of 2 bytes, LSB first
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 0)


def bitmap_depth(gl):
    """Bitmap fragments take the raster depth and are depth tested."""
    clear(gl)
    ortho2d(gl)
    quad(gl, 0.0)
    gl.glColor4f(1.0, 1.0, 1.0, 1.0)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    bits = np.full(4 * 32, 0xa5, np.uint8)
    gl.glRasterPos3f(10, 30, 0.5)
    gl.glBitmap(32, 32, 0.0, 0.0, 0.0, 0.0, bits)
    gl.glRasterPos3f(80, 30, -0.5)
    gl.glBitmap(32, 32, 0.0, 0.0, 0.0, 0.0, bits)


# --------------------------------------------------------------------------------------
# glCopyPixels
# --------------------------------------------------------------------------------------

def copy_color(gl):
    clear(gl)
    ortho2d(gl)
    gl.glRasterPos2i(5, 5)
    gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image(alpha=255))
    gl.glRasterPos2i(50, 10)
    gl.glCopyPixels(0, 0, 40, 30, gl.GL_COLOR)
    gl.glPixelZoom(1.5, -1.0)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glRasterPos2i(60, 90)
    gl.glCopyPixels(5, 5, 30, 20, gl.GL_COLOR)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 1.0)
    gl.glPixelZoom(1.0, 1.0)


def copy_depth(gl):
    clear(gl)
    ortho2d(gl)
    gl.glDisable(gl.GL_DEPTH_TEST)
    d = np.tile(np.linspace(0.0, 1.0, 40, dtype=np.float32), (30, 1))
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(40, 30, gl.GL_DEPTH_COMPONENT, gl.GL_FLOAT, d)
    gl.glColor4f(0.0, 1.0, 0.0, 1.0)
    gl.glRasterPos2i(60, 40)
    gl.glCopyPixels(0, 0, 40, 30, gl.GL_DEPTH)     # depth copied, coloured with the raster
    gl.glEnable(gl.GL_DEPTH_TEST)
    quad(gl, 0.0)


# --------------------------------------------------------------------------------------
# display lists
# --------------------------------------------------------------------------------------

def pixels_in_list(gl):
    clear(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    ortho2d(gl)
    lst = gl.glGenLists(1)
    img, bits = image(alpha=255), SMILEY.copy()
    bits4 = np.zeros((8, 4), np.uint8)       # the same rows padded to 4-byte alignment
    bits4[:, 0] = SMILEY[::-1]
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glRasterPos2i(10, 10)
    gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glBitmap(8, 8, 0.0, 0.0, 30.0, 25.0, bits)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 4)     # client state: read when compiling
    gl.glBitmap(8, 8, 0.0, 0.0, 30.0, 25.0, bits4)
    gl.glEndList()
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    img[...] = 0                             # the list holds the pixels read at compile time
    bits[...] = 0xff
    bits4[...] = 0xff
    gl.glColor4f(1.0, 0.0, 1.0, 1.0)
    gl.glCallList(lst)
    gl.glTranslatef(60.0, 30.0, 0.0)
    gl.glCallList(lst)


def pixels_fog_texture(gl):
    """With fog and a texture on, llvmpipe draws pixel rectangles and bitmaps neither
    fogged nor textured, and so does shadelab.gl."""
    from tests.conformance.texture_cases import checker, texture
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 3.0)
    gl.glFogf(gl.GL_FOG_END, 9.0)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.2, 0.3, 0.9, 1.0))
    texture(gl, checker(8))
    gl.glTexCoord2f(0.3, 0.6)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for i, z in enumerate((1.0, -1.0, -3.0)):
        gl.glRasterPos3f(-1.5 + 1.0 * i, -0.5, z)
        gl.glDrawPixels(30, 20, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image(alpha=255))
        gl.glColor4f(1.0, 1.0, 1.0, 1.0)
        gl.glRasterPos3f(-1.5 + 1.0 * i, 0.5, z)
        gl.glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, SMILEY)


# --------------------------------------------------------------------------------------
# GLUT bitmap text
# --------------------------------------------------------------------------------------

def text(gl, font, string):
    """glutBitmapCharacter for each character: shadelab.gl's GLUT, or on Mesa's side (no
    GLUT without a display) freeglut's fg_font.c steps over the same glyph tables (read
    from libglut.so by make_fonts.py): the pixel store set for packed rows, then
    glBitmap(width, height, xorig, yorig, width, 0, rows)."""
    if hasattr(gl, "glutBitmapCharacter"):
        for c in string:
            gl.glutBitmapCharacter(font, ord(c))
        return
    from shadelab.gl.glut.window import fonts
    f = fonts()["bitmap"][int(font)]
    saved = gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    for c in string:
        g = f["glyphs"][ord(c)]
        if g is not None:
            gl.glBitmap(g[0], f["height"], f["xorig"], f["yorig"], float(g[0]), 0.0,
                        np.asarray(g[1], np.uint8))
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, int(saved))


def glut_text(gl):
    """Bitmap text in the seven GLUT bitmap fonts (handles: shadelab.gl's GLUT_* values)."""
    clear(gl)
    ortho2d(gl)
    fonts = (K.GLUT_BITMAP_8_BY_13, K.GLUT_BITMAP_9_BY_15, K.GLUT_BITMAP_TIMES_ROMAN_10,
             K.GLUT_BITMAP_TIMES_ROMAN_24, K.GLUT_BITMAP_HELVETICA_10,
             K.GLUT_BITMAP_HELVETICA_12, K.GLUT_BITMAP_HELVETICA_18)
    for i, font in enumerate(fonts):
        gl.glColor4f(1.0, 0.2 + 0.1 * i, 1.0 - 0.12 * i, 1.0)
        gl.glRasterPos2f(2.0 + i, 3.0 + 13.0 * i)
        text(gl, font, "Phong {[gj]} 3.14!")


def glut_text_lit_3d(gl):
    """Lit raster positions in perspective. The light is directional: Mesa 22.3.6 lights a
    raster position with its object coordinates against eye-space light positions
    (rastpos.c), so local lights differ from the specification there (test_rasterpos.py
    checks them against Mesa's lighting of a vertex at the same point instead)."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.3, 2.0, 3.0, 0.0), diffuse=(0.9, 0.9, 0.6, 1.0))
    material(gl, diffuse=(0.3, 0.8, 0.9, 1.0))
    for i, z in enumerate((0.0, -2.0, 2.0)):
        gl.glNormal3f(0.0, 0.3 * i, 1.0)
        gl.glRasterPos3f(-1.5, -0.8 + 0.6 * i, z)
        text(gl, K.GLUT_BITMAP_HELVETICA_18, "Gouraud")


PIXEL_CASES = [(f.__name__, f, W, H) for f in (
    draw_rgba_ubyte, draw_ubyte_formats, draw_rgb_alignment, draw_luminance_float, draw_rgba_float, draw_bgra_skip,
    draw_zoom, draw_depth_test, draw_transfer, draw_depth_component, draw_perspective_raster,
    draw_window_pos, bitmap_unlit, bitmap_lit, bitmap_clipped, bitmap_unpack, bitmap_depth,
    copy_color, copy_depth, pixels_in_list, pixels_fog_texture, glut_text, glut_text_lit_3d)]
