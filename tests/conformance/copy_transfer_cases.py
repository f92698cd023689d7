"""glCopyTexImage2D / glCopyTexSubImage2D through the pixel transfer (scale, bias,
GL_MAP_COLOR; GL_DEPTH_SCALE/BIAS for depth textures), run on shadelab.gl and Mesa.

The specification takes the copied image "exactly as if" glCopyPixels read it, stopping
after the pixel transfer (OpenGL 2.1 section 3.8.2). Mesa 22.3.6's glCopyTexImage2D with
a transfer that is not the identity returns scrambled texels (green and blue from the
wrong components, most alphas 0: docs/dev/llvmpipe.md), while its glReadPixels applies
the same transfer as the specification says; so on Mesa (``reference=True``) each copy
is glReadPixels under the transfer followed by glTexImage2D / glTexSubImage2D of what it
read with the transfer off, which is the specification's definition. ``COPY_TRANSFER_CASES``
lists (name, program, width, height).
"""

from __future__ import annotations

import numpy as np

from tests.conformance.fragment_cases import _clear_all
from tests.conformance.gl_cases import H, W, ortho2d
from tests.conformance.pixel_cases import image

_MAPS = ("GL_PIXEL_MAP_R_TO_R", "GL_PIXEL_MAP_G_TO_G", "GL_PIXEL_MAP_B_TO_B",
         "GL_PIXEL_MAP_A_TO_A")


def _transfer(gl, on, maps):
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5 if on else 1.0)
    gl.glPixelTransferf(gl.GL_GREEN_BIAS, 0.25 if on else 0.0)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, 1.2 if on else 1.0)
    gl.glPixelTransferi(gl.GL_MAP_COLOR, int(on and maps))


def _copy(gl, reference, sub, x, y, w, h, xoff=0, yoff=0):
    if not reference:
        if sub:
            gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, xoff, yoff, x, y, w, h)
        else:
            gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, x, y, w, h, 0)
        return
    gl.glPixelStorei(gl.GL_PACK_ALIGNMENT, 1)
    px = gl.glReadPixels(x, y, w, h, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    px = np.frombuffer(px, np.uint8) if isinstance(px, bytes) else np.asarray(px, np.uint8)
    return px.reshape(h, w, 4).copy()


def copy_with_transfer(gl, maps=False, reference=False):
    """An image drawn, then copied into a texture under red scale 0.5, green bias 0.25,
    alpha scale 1.2 (and with ``maps`` inverted 32-entry colour maps): the whole 32 x 32
    block with glCopyTexImage2D, a 12 x 6 block with glCopyTexSubImage2D; the texture
    drawn with GL_REPLACE and GL_NEAREST."""
    _clear_all(gl)
    ortho2d(gl)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glRasterPos2i(0, 0)
    gl.glDrawPixels(32, 32, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, image(32, 32, alpha=180))
    inv = np.linspace(1.0, 0.0, 32).astype(np.float32)
    for m in _MAPS:
        gl.glPixelMapfv(getattr(gl, m), 32, inv)
    tex = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
    _transfer(gl, True, maps)
    whole = _copy(gl, reference, False, 0, 0, 32, 32)
    block = _copy(gl, reference, True, 4, 20, 12, 6, 8, 8)
    _transfer(gl, False, maps)
    if reference:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 32, 32, 0, gl.GL_RGBA,
                        gl.GL_UNSIGNED_BYTE, whole)
        gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 8, 8, 12, 6, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                           block)
    for p in (gl.GL_TEXTURE_MIN_FILTER, gl.GL_TEXTURE_MAG_FILTER):
        gl.glTexParameteri(gl.GL_TEXTURE_2D, p, gl.GL_NEAREST)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glBegin(gl.GL_QUADS)
    for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                              ((40, 8), (104, 8), (104, 72), (40, 72))):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()
    gl.glDisable(gl.GL_TEXTURE_2D)


def copy_with_maps(gl, reference=False):
    """``copy_with_transfer`` with the inverted colour maps after scale and bias."""
    copy_with_transfer(gl, True, reference)


COPY_TRANSFER_CASES = [(f.__name__, f, W, H) for f in (copy_with_transfer, copy_with_maps)]
