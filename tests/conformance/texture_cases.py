"""Textured conformance cases: OpenGL programs run on shadelab.gl and on Mesa's llvmpipe.

Same conventions as ``gl_cases.py`` (plain PyOpenGL names from ``gl``, clear to
(0, 0, 0, 0), draw with alpha > 0). ``TEXTURE_CASES`` lists (name, program,
width, height); the agreement each reaches is in ``docs/dev/llvmpipe.md``.
"""

from __future__ import annotations

import math

import numpy as np

from tests.conformance.gl_cases import H, W, camera, clear, grid, light, material, ortho2d, sphere


def checker(n=8, c0=(230, 40, 30), c1=(30, 60, 220), alpha=255):
    """(n, n, 4) uint8 checkerboard of two colours."""
    k = (np.indices((n, n)).sum(0) % 2).astype(bool)
    img = np.empty((n, n, 4), np.uint8)
    img[~k, :3], img[k, :3] = c0, c1
    img[..., 3] = alpha
    return img


def gradient(n=16):
    """(n, n, 4) uint8: red along s, green along t, a blue stripe, alpha 255."""
    i, j = np.indices((n, n))
    img = np.empty((n, n, 4), np.uint8)
    img[..., 0] = (j * 255) // (n - 1)
    img[..., 1] = (i * 255) // (n - 1)
    img[..., 2] = np.where((i + 2 * j) % 5 == 0, 255, 40)
    img[..., 3] = 255
    return img


def texture(gl, img, fmt=None, internal=None, min_filter=None, mag_filter=None, wrap=None,
            mipmaps=False):
    """Make, bind and fill a 2D texture from (h, w, c) uint8 ``img``; returns its name."""
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    h, w, c = img.shape
    fmt = fmt if fmt is not None else {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA,
                                       3: gl.GL_RGB, 4: gl.GL_RGBA}[c]
    internal = internal if internal is not None else fmt
    data = np.ascontiguousarray(img)
    if mipmaps:
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, internal, w, h, fmt, gl.GL_UNSIGNED_BYTE, data)
    else:
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, w, h, 0, fmt, gl.GL_UNSIGNED_BYTE, data)
    if min_filter is not None:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, min_filter)
    if mag_filter is not None:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, mag_filter)
    if wrap is not None:
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, wrap)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, wrap)
    gl.glEnable(gl.GL_TEXTURE_2D)
    return name


def floor_quad(gl, size=6.0, reps=4.0, y=-1.0, depth=(-1.0, -30.0)):
    """A floor receding from the camera, texture repeated ``reps`` times across it."""
    z0, z1 = depth
    gl.glBegin(gl.GL_QUADS)
    gl.glTexCoord2f(0.0, 0.0)
    gl.glVertex3f(-size, y, z0)
    gl.glTexCoord2f(reps, 0.0)
    gl.glVertex3f(size, y, z0)
    gl.glTexCoord2f(reps, reps * 4)
    gl.glVertex3f(size, y, z1)
    gl.glTexCoord2f(0.0, reps * 4)
    gl.glVertex3f(-size, y, z1)
    gl.glEnd()


def floor_camera(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(50.0, W / H, 0.5, 50.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def tilted_quad(gl, s0=0.0, s1=1.0):
    """A square leaning back in perspective, texture coordinates s0..s1 in s and t."""
    camera(gl)
    gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    gl.glBegin(gl.GL_QUADS)
    for (s, t), (x, y) in zip(((s0, s0), (s1, s0), (s1, s1), (s0, s1)),
                              ((-1.4, -1.4), (1.4, -1.4), (1.4, 1.4), (-1.4, 1.4))):
        gl.glTexCoord2f(s, t)
        gl.glVertex3f(x, y, 0.0)
    gl.glEnd()


def uv_sphere(gl, r=1.3, slices=24, stacks=16):
    """A sphere with longitude/latitude texture coordinates, as quad strips."""
    for i in range(stacks):
        t0, t1 = i / stacks, (i + 1) / stacks
        a0, a1 = math.pi * (t0 - 0.5), math.pi * (t1 - 0.5)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            s = j / slices
            b = 2.0 * math.pi * s
            for t, a in ((t1, a1), (t0, a0)):
                n = (math.cos(a) * math.sin(b), math.sin(a), math.cos(a) * math.cos(b))
                gl.glNormal3f(*n)
                gl.glTexCoord2f(s, t)
                gl.glVertex3f(r * n[0], r * n[1], r * n[2])
        gl.glEnd()


# -- filters -----------------------------------------------------------------------------------

def checker_nearest(gl):
    """NEAREST minification and magnification on a quad in perspective."""
    clear(gl)
    texture(gl, checker(), min_filter=gl.GL_NEAREST, mag_filter=gl.GL_NEAREST)
    tilted_quad(gl, 0.0, 3.0)


def checker_linear(gl):
    """LINEAR filtering (magnified: 8 texels over ~100 pixels) in perspective."""
    clear(gl)
    texture(gl, checker(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    tilted_quad(gl, 0.0, 1.0)


def gradient_linear(gl):
    clear(gl)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    tilted_quad(gl, 0.0, 1.0)


def _floor(gl, min_filter, mipmaps=True):
    clear(gl)
    floor_camera(gl)
    texture(gl, checker(16), min_filter=min_filter, mag_filter=gl.GL_LINEAR, mipmaps=mipmaps)
    floor_quad(gl)


def floor_linear(gl):
    """No mipmaps: the far floor aliases (the lecture's picture)."""
    _floor(gl, gl.GL_LINEAR, mipmaps=False)


def floor_nearest_mipmap_nearest(gl):
    _floor(gl, gl.GL_NEAREST_MIPMAP_NEAREST)


def floor_linear_mipmap_nearest(gl):
    _floor(gl, gl.GL_LINEAR_MIPMAP_NEAREST)


def floor_nearest_mipmap_linear(gl):
    _floor(gl, gl.GL_NEAREST_MIPMAP_LINEAR)


def floor_linear_mipmap_linear(gl):
    """Trilinear filtering of a floor receding to the horizon."""
    _floor(gl, gl.GL_LINEAR_MIPMAP_LINEAR)


def floor_generate_mipmap(gl):
    """GL_GENERATE_MIPMAP builds the chain at glTexImage2D; LOD bias and clamps."""
    clear(gl)
    floor_camera(gl)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_GENERATE_MIPMAP, gl.GL_TRUE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_NEAREST)
    gl.glTexParameterf(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAX_LOD, 2.5)
    img = checker(16)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 16, 16, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE,
                    img)
    gl.glEnable(gl.GL_TEXTURE_2D)
    floor_quad(gl)


# -- wrap modes (coordinates -1 .. 2 on a screen-aligned square) ---------------------------------

def _wrap(gl, mode, filt):
    clear(gl, depth=False)
    ortho2d(gl)
    texture(gl, gradient(4), min_filter=filt, mag_filter=filt, wrap=mode)
    gl.glTexParameterfv(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_BORDER_COLOR, (0.2, 0.9, 0.4, 1.0))
    gl.glBegin(gl.GL_QUADS)
    for (s, t), (x, y) in zip(((-1, -1), (2, -1), (2, 2), (-1, 2)),
                              ((4, 3), (124, 3), (124, 93), (4, 93))):
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


def wrap_repeat(gl):
    _wrap(gl, gl.GL_REPEAT, gl.GL_LINEAR)


def wrap_clamp(gl):
    _wrap(gl, gl.GL_CLAMP, gl.GL_LINEAR)


def wrap_clamp_to_edge(gl):
    _wrap(gl, gl.GL_CLAMP_TO_EDGE, gl.GL_LINEAR)


def wrap_mirrored_repeat(gl):
    _wrap(gl, gl.GL_MIRRORED_REPEAT, gl.GL_LINEAR)


def wrap_clamp_to_border(gl):
    _wrap(gl, gl.GL_CLAMP_TO_BORDER, gl.GL_LINEAR)


def wrap_repeat_nearest(gl):
    _wrap(gl, gl.GL_REPEAT, gl.GL_NEAREST)


def wrap_mirrored_nearest(gl):
    _wrap(gl, gl.GL_MIRRORED_REPEAT, gl.GL_NEAREST)


def wrap_border_nearest(gl):
    _wrap(gl, gl.GL_CLAMP_TO_BORDER, gl.GL_NEAREST)


# -- the texture environment over a lit sphere ----------------------------------------------------

def _env_sphere(gl, mode, img=None, separate=False, fog=False):
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(2.0, 3.0, 4.0, 0.0), diffuse=(1.0, 1.0, 1.0, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, diffuse=(0.8, 0.7, 0.6, 0.9), ambient=(0.2, 0.2, 0.2, 1.0),
             specular=(0.7, 0.7, 0.7, 1.0), shininess=30.0)
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    if fog:
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 3.5)
        gl.glFogf(gl.GL_FOG_END, 7.0)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.5, 0.5, 0.6, 1.0))
    texture(gl, checker(8, alpha=180) if img is None else img, min_filter=gl.GL_LINEAR,
            mag_filter=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.8, 0.3, 0.5))
    uv_sphere(gl)


def env_modulate(gl):
    _env_sphere(gl, gl.GL_MODULATE)


def env_replace(gl):
    _env_sphere(gl, gl.GL_REPLACE)


def env_decal(gl):
    _env_sphere(gl, gl.GL_DECAL)


def env_blend(gl):
    _env_sphere(gl, gl.GL_BLEND)


def env_add(gl):
    _env_sphere(gl, gl.GL_ADD)


def env_modulate_separate_specular(gl):
    """The separate specular colour is added after texturing."""
    _env_sphere(gl, gl.GL_MODULATE, separate=True)


def env_modulate_fog(gl):
    """Fog applies to the textured colour."""
    _env_sphere(gl, gl.GL_MODULATE, fog=True)


def _format_sphere(gl, internal, nc, mode):
    img = checker(8, (220, 90, 40), (50, 160, 230), alpha=120)
    if nc == 1:
        data = img[..., 1:2].copy()
        data[data < 100] = 100                    # alpha/intensity stay > 0: coverage is alpha
    elif nc == 2:
        data = np.ascontiguousarray(img[..., (1, 3)])
    else:
        data = img
    fmt = {1: gl.GL_LUMINANCE, 2: gl.GL_LUMINANCE_ALPHA, 4: gl.GL_RGBA}[nc]
    if internal == gl.GL_ALPHA:
        fmt = gl.GL_ALPHA
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(2.0, 3.0, 4.0, 0.0))
    material(gl, diffuse=(0.8, 0.7, 0.6, 0.8), ambient=(0.2, 0.2, 0.2, 1.0))
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, internal, 8, 8, 0, fmt, gl.GL_UNSIGNED_BYTE,
                    np.ascontiguousarray(data))
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, mode)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.1, 0.8, 0.3, 0.5))
    uv_sphere(gl)


def luminance_modulate(gl):
    _format_sphere(gl, gl.GL_LUMINANCE, 1, gl.GL_MODULATE)


def luminance_alpha_blend(gl):
    _format_sphere(gl, gl.GL_LUMINANCE_ALPHA, 2, gl.GL_BLEND)


def alpha_modulate(gl):
    _format_sphere(gl, gl.GL_ALPHA, 1, gl.GL_MODULATE)


def intensity_blend(gl):
    _format_sphere(gl, gl.GL_INTENSITY, 1, gl.GL_BLEND)


def intensity_add(gl):
    _format_sphere(gl, gl.GL_INTENSITY, 1, gl.GL_ADD)


# -- how coordinates arrive: arrays, lists, the texture matrix, q -------------------------------

def texcoord_arrays(gl):
    """glTexCoordPointer with glDrawArrays, compiled into a display list and called twice."""
    clear(gl)
    camera(gl)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    V = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
    T = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, V)
    gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, T)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glEndList()
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glPushMatrix()
    gl.glTranslatef(-1.1, 0.0, 0.0)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glTranslatef(1.2, 0.0, -1.0)
    gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
    gl.glCallList(lst)


def texture_matrix(gl):
    """Texture coordinates through the texture matrix (rotated and scaled)."""
    clear(gl)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glRotatef(30.0, 0.0, 0.0, 1.0)
    gl.glScalef(2.0, 2.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    texture(gl, checker(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    tilted_quad(gl, 0.0, 1.0)


def projective_q(gl):
    """Homogeneous texture coordinates (glTexCoord4f with q != 1)."""
    clear(gl, depth=False)
    ortho2d(gl)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glBegin(gl.GL_QUADS)
    for (s, t, q), (x, y) in zip(((0, 0, 1), (3, 0, 3), (3, 3, 3), (0, 1, 1)),
                                 ((10, 8), (118, 8), (118, 88), (10, 88))):
        gl.glTexCoord4f(s, t, 0.0, q)
        gl.glVertex2f(x, y)
    gl.glEnd()


def sub_image_and_rebind(gl):
    """glTexSubImage2D into a texture, two texture objects bound in turn."""
    clear(gl, depth=False)
    ortho2d(gl)
    a = texture(gl, checker(), min_filter=gl.GL_NEAREST, mag_filter=gl.GL_NEAREST)
    patch = np.full((3, 4, 4), (250, 250, 20, 255), np.uint8)
    gl.glTexSubImage2D(gl.GL_TEXTURE_2D, 0, 2, 3, 4, 3, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, patch)
    b = texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    for name, x0 in ((a, 4), (b, 66)):
        gl.glBindTexture(gl.GL_TEXTURE_2D, name)
        gl.glBegin(gl.GL_QUADS)
        for (s, t), (x, y) in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                                  ((x0, 20), (x0 + 58, 20), (x0 + 58, 78), (x0, 78))):
            gl.glTexCoord2f(s, t)
            gl.glVertex2f(x, y)
        gl.glEnd()


# -- texture coordinate generation, copies, depth textures, multitexture --------------------------
# (the targets: 99 % of pixels within 2/255, coverage on at most 0.5 % of them differing;
# ``GENERATED_CASES``)

def stripes(n=16, c0=(240, 200, 40), c1=(40, 60, 200)):
    """(1, n, 4) uint8: bands of two colours, half a texture apart, for a 1-texel-high map."""
    img = np.empty((1, n, 4), np.uint8)
    img[0, :n // 2, :3], img[0, n // 2:, :3] = c0, c1
    img[..., 3] = 255
    return img


def _lit_sphere(gl):
    light(gl, position=(2.0, 3.0, 4.0, 0.0), diffuse=(1.0, 1.0, 1.0, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    material(gl, diffuse=(0.9, 0.9, 0.9, 1.0), ambient=(0.3, 0.3, 0.3, 1.0))


def texgen_object_linear(gl):
    """OBJECT_LINEAR s from a tilted object plane: stripes fixed to a lit sphere that turns."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    texture(gl, np.repeat(stripes(), 16, axis=0), min_filter=gl.GL_LINEAR,
            mag_filter=gl.GL_LINEAR)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.9, 0.6, 0.0, 0.5))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glRotatef(50.0, 0.0, 1.0, 0.0)
    uv_sphere(gl)


def texgen_object_linear_teapot(gl):
    """OBJECT_LINEAR s and t on the teapot: a checker fixed to the object."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    texture(gl, checker(), min_filter=gl.GL_NEAREST, mag_filter=gl.GL_NEAREST)
    for c, plane in ((gl.GL_S, (0.5, 0.0, 0.0, 0.5)), (gl.GL_T, (0.0, 0.5, 0.2, 0.5))):
        gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
        gl.glTexGenfv(c, gl.GL_OBJECT_PLANE, plane)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glRotatef(25.0, 1.0, 0.0, 0.0)
    gl.glRotatef(-30.0, 0.0, 1.0, 0.0)
    gl.glutSolidTeapot(1.1)


def texgen_eye_linear(gl):
    """EYE_LINEAR s and t, the planes given under a modelview that the object's own
    rotation does not change: the pattern stays put on the screen as the sphere turns."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR,
            wrap=gl.GL_REPEAT)
    gl.glPushMatrix()
    gl.glTranslatef(0.3, 0.0, 0.0)            # planes stored through this modelview's inverse
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_EYE_PLANE, (0.4, 0.1, 0.0, 0.5))
    gl.glTexGenfv(gl.GL_T, gl.GL_EYE_PLANE, (0.0, 0.4, 0.1, 0.5))
    gl.glPopMatrix()
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glRotatef(70.0, 0.3, 1.0, 0.0)
    uv_sphere(gl)


def texgen_sphere_map(gl):
    """SPHERE_MAP s and t on a lit sphere (an environment map): reflection vectors of the
    eye-space position and normal."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    texture(gl, gradient(32), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glTranslatef(0.4, 0.2, 0.0)
    uv_sphere(gl, slices=32, stacks=24)


def texgen_reflection_normal_map(gl):
    """REFLECTION_MAP s, NORMAL_MAP t (r unused by a 2D texture) on a torus, through a
    texture matrix that maps [-1, 1] to [0, 1]."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    texture(gl, gradient(32), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_REFLECTION_MAP)
    gl.glTexGeni(gl.GL_T, gl.GL_TEXTURE_GEN_MODE, gl.GL_NORMAL_MAP)
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glTranslatef(0.5, 0.5, 0.0)
    gl.glScalef(0.5, 0.5, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRotatef(60.0, 1.0, 0.0, 0.0)
    gl.glutSolidTorus(0.45, 1.1, 24, 32)


def copy_tex_image(gl):
    """A lit sphere rendered, copied into a texture with glCopyTexImage2D (and a patch of
    it again with glCopyTexSubImage2D), then drawn on a tilted quad."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    sphere(gl)
    gl.glDisable(gl.GL_LIGHTING)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 32, 16, 64, 64, 0)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 48, 32, 16, 16)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    tilted_quad(gl)


def _shadow_scene(gl):
    """A floor, a sphere and a cube above it (lit, white material)."""
    gl.glNormal3f(0.0, 1.0, 0.0)
    grid(gl, size=6.0, n=12, y=-1.0)
    gl.glPushMatrix()
    gl.glTranslatef(-0.5, 0.0, 0.0)
    sphere(gl, r=0.7)
    gl.glPopMatrix()
    gl.glPushMatrix()
    gl.glTranslatef(1.0, -0.3, 0.6)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glutSolidCube(0.6)
    gl.glPopMatrix()


LIGHT_EYE = (2.5, 5.0, 3.0)
SHADOW_SIZE = 64


def _light_view(gl):
    gl.gluPerspective(55.0, 1.0, 2.0, 14.0)
    gl.gluLookAt(*LIGHT_EYE, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0)


def shadow_map(gl, filt=None, compare_func=None, depth_mode=None, env=None):
    """The classic two-pass shadow map: depth from the light's view copied with
    glCopyTexSubImage2D into a depth texture, then the scene from the camera with EYE_LINEAR
    texgen (planes given under the camera's view: world coordinates), the light's bias x
    projection x view in the texture matrix and GL_COMPARE_R_TO_TEXTURE on."""
    filt = gl.GL_NEAREST if filt is None else filt
    clear(gl)
    # pass 1: depth from the light, polygon offset against self-shadowing
    gl.glViewport(0, 0, SHADOW_SIZE, SHADOW_SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    _light_view(gl)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(2.0, 4.0)
    _shadow_scene(gl)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, SHADOW_SIZE, SHADOW_SIZE, 0,
                    gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT, None)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, SHADOW_SIZE, SHADOW_SIZE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, filt)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_COMPARE_FUNC,
                       gl.GL_LEQUAL if compare_func is None else compare_func)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_DEPTH_TEXTURE_MODE,
                       gl.GL_LUMINANCE if depth_mode is None else depth_mode)
    # pass 2: the camera's view, texture coordinates = bias P_light V_light (world point)
    gl.glViewport(0, 0, W, H)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    camera(gl, eye=(0.0, 2.5, 6.0), center=(0.0, -0.5, 0.0))
    for c, plane in ((gl.GL_S, (1, 0, 0, 0)), (gl.GL_T, (0, 1, 0, 0)), (gl.GL_R, (0, 0, 1, 0)),
                     (gl.GL_Q, (0, 0, 0, 1))):
        gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
        gl.glTexGenfv(c, gl.GL_EYE_PLANE, plane)
    for cap in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R,
                gl.GL_TEXTURE_GEN_Q):
        gl.glEnable(cap)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glTranslatef(0.5, 0.5, 0.5)
    gl.glScalef(0.5, 0.5, 0.5)
    _light_view(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    light(gl, position=(*LIGHT_EYE, 1.0), diffuse=(0.9, 0.9, 0.9, 1.0),
          ambient=(0.2, 0.2, 0.2, 1.0))
    gl.glEnable(gl.GL_LIGHTING)
    material(gl, diffuse=(0.9, 0.85, 0.8, 1.0), ambient=(0.6, 0.6, 0.6, 1.0))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE,
                 gl.GL_MODULATE if env is None else env)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (1.0, 0.85, 0.3, 1.0))
    _shadow_scene(gl)


def shadow_map_nearest(gl):
    """The two-pass shadow map, NEAREST: each pixel lit or in shadow."""
    shadow_map(gl)


def shadow_map_linear(gl):
    """The two-pass shadow map, LINEAR: the four compares filtered (percentage closer)."""
    shadow_map(gl, gl.GL_LINEAR)


def shadow_map_gequal_intensity(gl):
    """GEQUAL (1 where the surface is at or behind the stored depth), the result as
    INTENSITY through GL_BLEND: the shadows tinted by the environment colour (alpha stays
    1: Af (1 - I) + Ac I with Af = Ac = 1)."""
    shadow_map(gl, gl.GL_LINEAR, gl.GL_GEQUAL, gl.GL_INTENSITY, gl.GL_BLEND)


def depth_texture_luminance(gl, reset_transfer=False):
    """A depth texture without compare, read as luminance: the light's depth image shown."""
    clear(gl)
    gl.glViewport(0, 0, SHADOW_SIZE, SHADOW_SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    _light_view(gl)
    _shadow_scene(gl)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glCopyTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT, 0, 0, SHADOW_SIZE,
                        SHADOW_SIZE, 0)
    if reset_transfer:
        gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 1.0)
        gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.0)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glViewport(0, 0, W, H)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    tilted_quad(gl)


def depth_texture_scaled(gl):
    """As depth_texture_luminance, the depth copied through GL_DEPTH_SCALE 0.5 and
    GL_DEPTH_BIAS 0.3 (the pixel transfer of glCopyTexImage2D, GL 2.1 section 3.8.2):
    the light's depth image compressed into [0.3, 0.8]."""
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.5)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.3)
    depth_texture_luminance(gl, reset_transfer=True)


def _combine(gl, rgb, sources, operands=None, alpha=None, alpha_sources=None, scale=None):
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_COMBINE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_RGB, rgb)
    for k, src in enumerate(sources):
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_RGB + k, src)
    for k, op in enumerate(operands or ()):
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND0_RGB + k, op)
    if alpha is not None:
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_COMBINE_ALPHA, alpha)
    for k, src in enumerate(alpha_sources or ()):
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_SOURCE0_ALPHA + k, src)
    if scale is not None:
        gl.glTexEnvf(gl.GL_TEXTURE_ENV, gl.GL_RGB_SCALE, scale)


def combine_interpolate(gl):
    """GL_COMBINE INTERPOLATE: the texture and the (lit) primary colour mixed by the
    constant colour's alpha, alpha REPLACEd by the primary's."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    texture(gl, checker(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_NEAREST)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.2, 0.9, 0.3, 0.35))
    _combine(gl, gl.GL_INTERPOLATE, (gl.GL_TEXTURE, gl.GL_PRIMARY_COLOR, gl.GL_CONSTANT),
             (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR, gl.GL_SRC_ALPHA), alpha=gl.GL_REPLACE,
             alpha_sources=(gl.GL_PRIMARY_COLOR,))
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    uv_sphere(gl)


def normal_map(n=32):
    """(n, n, 3) uint8 normals of a field of bumps, encoded (n + 1) / 2."""
    i, j = np.indices((n, n)) + 0.5
    hx = 0.6 * np.cos(2 * np.pi * 3 * j / n)
    hy = 0.6 * np.cos(2 * np.pi * 2 * i / n)
    N = np.stack([-hx, -hy, np.ones_like(hx)], -1)
    N /= np.linalg.norm(N, axis=-1, keepdims=True)
    return np.rint((N + 1) * 127.5).astype(np.uint8)


def combine_dot3_bump(gl):
    """DOT3_RGB bump mapping: a normal map dotted with the light vector the program encodes
    in the primary colour of each vertex ((l + 1) / 2, unlit, interpolated)."""
    clear(gl, depth=False)
    ortho2d(gl)
    texture(gl, normal_map(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    _combine(gl, gl.GL_DOT3_RGB, (gl.GL_TEXTURE, gl.GL_PRIMARY_COLOR))
    gl.glBegin(gl.GL_QUADS)
    for (s, t), (x, y), l in zip(((0, 0), (2, 0), (2, 2), (0, 2)),
                                 ((6, 6), (122, 6), (122, 90), (6, 90)),
                                 ((-0.6, -0.3), (0.6, -0.3), (0.5, 0.5), (-0.5, 0.6))):
        lz = math.sqrt(max(0.0, 1.0 - l[0] ** 2 - l[1] ** 2))
        gl.glColor4f((l[0] + 1) / 2, (l[1] + 1) / 2, (lz + 1) / 2, 1.0)
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


def combine_dot3_rgba_constant(gl):
    """DOT3_RGBA against a constant light vector, on a textured sphere (alpha from the dot
    product, so part of the sphere draws with alpha 0: the comparison covers both)."""
    clear(gl)
    camera(gl)
    texture(gl, normal_map(16), min_filter=gl.GL_NEAREST, mag_filter=gl.GL_NEAREST)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.8, 0.7, 0.9, 1.0))
    _combine(gl, gl.GL_DOT3_RGBA, (gl.GL_CONSTANT, gl.GL_TEXTURE))
    gl.glColor3f(1.0, 1.0, 1.0)
    uv_sphere(gl)


def combine_add_signed_subtract(gl):
    """ADD_SIGNED of the primary colour and one minus the texture, RGB_SCALE 2; alpha by
    SUBTRACT of the constant's and the texture's (a LUMINANCE_ALPHA texture)."""
    clear(gl, depth=False)
    ortho2d(gl)
    img = gradient()
    la = np.stack([img[..., 0], 255 - img[..., 1] // 3], -1)
    texture(gl, la, min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.0, 0.0, 0.0, 1.0))
    _combine(gl, gl.GL_ADD_SIGNED, (gl.GL_PRIMARY_COLOR, gl.GL_TEXTURE),
             (gl.GL_SRC_COLOR, gl.GL_ONE_MINUS_SRC_COLOR), alpha=gl.GL_SUBTRACT,
             alpha_sources=(gl.GL_CONSTANT, gl.GL_TEXTURE), scale=2.0)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_OPERAND1_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glBegin(gl.GL_QUADS)
    for (s, t), (x, y), c in zip(((0, 0), (1, 0), (1, 1), (0, 1)),
                                 ((8, 8), (120, 8), (120, 88), (8, 88)),
                                 ((0.9, 0.2, 0.3), (0.3, 0.8, 0.2), (0.2, 0.3, 0.9),
                                  (0.7, 0.7, 0.7))):
        gl.glColor3f(*c)
        gl.glTexCoord2f(s, t)
        gl.glVertex2f(x, y)
    gl.glEnd()


# -- multitexture: several units, each combining with the one before it -------------------------

def lightmap(n=16):
    """(n, n, 1) uint8 luminance: two soft spots of light on a dim ground."""
    i, j = np.indices((n, n)) + 0.5
    g = 50 + 200 * np.exp(-((j - 0.3 * n) ** 2 + (i - 0.35 * n) ** 2) / (0.05 * n * n))
    g += 150 * np.exp(-((j - 0.75 * n) ** 2 + (i - 0.7 * n) ** 2) / (0.03 * n * n))
    return np.clip(np.rint(g), 0, 255).astype(np.uint8)[..., None]


def detail(n=8):
    """(n, n, 3) uint8 grey noise around 128, for ADD_SIGNED detail."""
    rng = np.random.default_rng(7)
    return np.repeat(rng.integers(88, 169, (n, n, 1)), 3, -1).astype(np.uint8)


def _units_quad(gl, corners, coords):
    """A quad with glMultiTexCoord2f per unit: ``coords`` [unit][corner] = (s, t)."""
    gl.glBegin(gl.GL_QUADS)
    for k, (x, y, z) in enumerate(corners):
        for u, cs in enumerate(coords):
            gl.glMultiTexCoord2f(gl.GL_TEXTURE0 + u, *cs[k])
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def multitex_lightmap(gl):
    """A lightmap: unit 0 a repeated checker MODULATEd by the colour, unit 1 a luminance
    lightmap over the whole floor, MODULATE; a floor in perspective."""
    clear(gl)
    floor_camera(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    texture(gl, checker(), min_filter=gl.GL_LINEAR_MIPMAP_LINEAR, mag_filter=gl.GL_LINEAR,
            mipmaps=True)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    texture(gl, lightmap(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR,
            wrap=gl.GL_CLAMP_TO_EDGE)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glColor3f(0.95, 0.9, 0.8)
    _units_quad(gl, ((-4, -1, -1), (4, -1, -1), (4, -1, -16), (-4, -1, -16)),
                (((0, 0), (4, 0), (4, 8), (0, 8)), ((0, 0), (1, 0), (1, 1), (0, 1))))


def multitex_detail_add_signed(gl):
    """A detail texture: unit 0 a gradient REPLACEs the colour, unit 1 a fine grey noise
    repeated 6 times is added signed to it (GL_COMBINE ADD_SIGNED of PREVIOUS and TEXTURE)."""
    clear(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    texture(gl, detail(), min_filter=gl.GL_NEAREST, mag_filter=gl.GL_NEAREST)
    _combine(gl, gl.GL_ADD_SIGNED, (gl.GL_PREVIOUS, gl.GL_TEXTURE))
    camera(gl)
    gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    _units_quad(gl, ((-1.4, -1.4, 0), (1.4, -1.4, 0), (1.4, 1.4, 0), (-1.4, 1.4, 0)),
                (((0, 0), (1, 0), (1, 1), (0, 1)), ((0, 0), (6, 0), (6, 6), (0, 6))))


def multitex_interpolate_previous(gl):
    """GL_COMBINE INTERPOLATE on unit 1 between its texture and PREVIOUS (unit 0's checker
    MODULATEd by the lit colour), weighted by the PRIMARY_COLOR's alpha, which varies
    across the sphere (GL_COLOR_MATERIAL sets the diffuse alpha per vertex)."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    texture(gl, checker(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_NEAREST)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    _combine(gl, gl.GL_INTERPOLATE, (gl.GL_TEXTURE, gl.GL_PREVIOUS, gl.GL_PRIMARY_COLOR),
             (gl.GL_SRC_COLOR, gl.GL_SRC_COLOR, gl.GL_SRC_ALPHA), alpha=gl.GL_REPLACE,
             alpha_sources=(gl.GL_PREVIOUS,))
    gl.glColorMaterial(gl.GL_FRONT_AND_BACK, gl.GL_DIFFUSE)
    gl.glEnable(gl.GL_COLOR_MATERIAL)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    r, slices, stacks = 1.3, 24, 16
    for i in range(stacks):
        t0, t1 = i / stacks, (i + 1) / stacks
        a0, a1 = math.pi * (t0 - 0.5), math.pi * (t1 - 0.5)
        gl.glBegin(gl.GL_QUAD_STRIP)
        for j in range(slices + 1):
            s = j / slices
            b = 2.0 * math.pi * s
            for t, a in ((t1, a1), (t0, a0)):
                n = (math.cos(a) * math.sin(b), math.sin(a), math.cos(a) * math.cos(b))
                gl.glColor4f(0.9, 0.9, 0.9, 0.15 + 0.8 * t)
                gl.glNormal3f(*n)
                gl.glMultiTexCoord2f(gl.GL_TEXTURE0, 2 * s, t)
                gl.glMultiTexCoord2f(gl.GL_TEXTURE1, s, 1 - t)
                gl.glVertex3f(r * n[0], r * n[1], r * n[2])
        gl.glEnd()


def multitex_arrays(gl):
    """Texture coordinate arrays on two units (glClientActiveTexture), glDrawArrays in a
    display list called twice; unit 1 ADDs a luminance texture to unit 0's gradient."""
    clear(gl)
    camera(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    texture(gl, lightmap(8) // 2, min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
    V = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], np.float32)
    T0 = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    T1 = np.array([[0, 0], [2, 0], [2, 3], [0, 3]], np.float32)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, V)
    for u, T in ((0, T0), (1, T1)):
        gl.glClientActiveTexture(gl.GL_TEXTURE0 + u)
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, T)
    gl.glClientActiveTexture(gl.GL_TEXTURE0)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)
    gl.glEndList()
    gl.glPushMatrix()
    gl.glTranslatef(-1.1, 0.0, 0.0)
    gl.glRotatef(30.0, 0.0, 1.0, 0.0)
    gl.glCallList(lst)
    gl.glPopMatrix()
    gl.glTranslatef(1.2, 0.0, -1.0)
    gl.glRotatef(-40.0, 1.0, 0.0, 0.0)
    gl.glDrawArrays(gl.GL_QUADS, 0, 4)


def multitex_texgen_unit1(gl):
    """Texgen on unit 1 only: OBJECT_LINEAR stripes, through unit 1's texture matrix,
    MODULATE over unit 0's checker with its own coordinates, on a lit sphere."""
    clear(gl)
    camera(gl)
    _lit_sphere(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    texture(gl, checker(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    texture(gl, np.repeat(stripes(), 16, axis=0), min_filter=gl.GL_LINEAR,
            mag_filter=gl.GL_LINEAR)
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.9, 0.6, 0.0, 0.5))
    gl.glEnable(gl.GL_TEXTURE_GEN_S)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glScalef(1.5, 1.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glRotatef(25.0, 0.0, 1.0, 0.0)
    uv_sphere(gl)


# -- GLU: 1D mipmaps ------------------------------------------------------------------------------

def glu_build_1d_mipmaps(gl):
    """gluBuild1DMipmaps of 64 random colours, minified 64 -> 24 pixels across (LOD about
    1.4) on three bands: NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_LINEAR, and a 64 -> 7 band
    (LOD about 3.2); every level GLU made is read."""
    clear(gl, depth=False)
    ortho2d(gl)
    rng = np.random.default_rng(3)
    img = rng.integers(0, 256, (64, 3)).astype(np.uint8)
    name = gl.glGenTextures(1)
    gl.glBindTexture(gl.GL_TEXTURE_1D, name)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.gluBuild1DMipmaps(gl.GL_TEXTURE_1D, gl.GL_RGB, 64, gl.GL_RGB, gl.GL_UNSIGNED_BYTE, img)
    gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_NEAREST)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    for (x0, x1, y0, y1), filt in (((10, 34, 6, 40), gl.GL_NEAREST_MIPMAP_NEAREST),
                                    ((50, 74, 6, 40), gl.GL_LINEAR_MIPMAP_LINEAR),
                                    ((90, 97, 6, 90), gl.GL_NEAREST_MIPMAP_LINEAR)):
        gl.glTexParameteri(gl.GL_TEXTURE_1D, gl.GL_TEXTURE_MIN_FILTER, filt)
        gl.glBegin(gl.GL_QUADS)
        for s, x, y in ((0, x0, y0), (1, x1, y0), (1, x1, y1), (0, x0, y1)):
            gl.glTexCoord1f(s)
            gl.glVertex2f(x, y)
        gl.glEnd()


MULTITEXTURE_CASES = [(f.__name__, f, W, H) for f in (
    multitex_lightmap, multitex_detail_add_signed, multitex_interpolate_previous,
    multitex_arrays, multitex_texgen_unit1)]
GLU_CASES = [(f.__name__, f, W, H) for f in (glu_build_1d_mipmaps,)]
"""Two texture units (``test_textures.py`` holds them to the issue's targets)."""

GENERATED_CASES = [(f.__name__, f, W, H) for f in (
    texgen_object_linear, texgen_object_linear_teapot, texgen_eye_linear, texgen_sphere_map,
    texgen_reflection_normal_map, copy_tex_image, shadow_map_nearest, shadow_map_linear,
    shadow_map_gequal_intensity, depth_texture_luminance, depth_texture_scaled,
    combine_interpolate,
    combine_dot3_bump, combine_dot3_rgba_constant, combine_add_signed_subtract)] + \
    MULTITEXTURE_CASES + GLU_CASES
"""Cases held to the issue's targets (see ``test_textures.py``)."""


TEXTURE_CASES = [(f.__name__, f, W, H) for f in (
    checker_nearest, checker_linear, gradient_linear, floor_linear, floor_nearest_mipmap_nearest,
    floor_linear_mipmap_nearest, floor_nearest_mipmap_linear, floor_linear_mipmap_linear,
    floor_generate_mipmap, wrap_repeat, wrap_clamp, wrap_clamp_to_edge, wrap_mirrored_repeat,
    wrap_clamp_to_border, wrap_repeat_nearest, wrap_mirrored_nearest, wrap_border_nearest,
    env_modulate, env_replace, env_decal, env_blend, env_add, env_modulate_separate_specular,
    env_modulate_fog, luminance_modulate, luminance_alpha_blend, alpha_modulate,
    intensity_blend, intensity_add, texcoord_arrays, texture_matrix, projective_q,
    sub_image_and_rebind)]
