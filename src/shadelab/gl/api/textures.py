"""Texturing (OpenGL 2.1 section 3.8): texture objects, images, parameters, the environment.

Texture objects are :class:`shadelab.texture.Texture` values (the one sampler
of every renderer), named and bound as OpenGL does; ``glEnable(GL_TEXTURE_2D)``
(or ``GL_TEXTURE_1D``) makes every following draw sample the bound one. Images
are stored with 8 bits per component whatever the internal format asks (as
Mesa's ``GL_RGB``/``GL_RGBA``/``GL_LUMINANCE``... are), read from the client
memory with the unpack state of ``glPixelStore`` (alignment, row length, skips).
Depth textures (GL_DEPTH_COMPONENT*, with the GL_ARB_shadow compare) and
copies from the framebuffer (glCopyTexImage*) are here, texture coordinate
generation in ``texgen.py``. One texture unit: multitexture, 3D and cube map
textures are not supported (``NotImplementedError`` naming the call).
"""

from __future__ import annotations

import math

import numpy as np

from ...jit import kernel
from ...texture.image import expand, quantize8
from ..constants import (GL_ADD, GL_ALPHA, GL_BGR, GL_BGRA, GL_BLEND, GL_BLUE, GL_BYTE, GL_CLAMP,
                         GL_CLAMP_TO_BORDER, GL_CLAMP_TO_EDGE, GL_COMBINE, GL_DECAL, GL_DOUBLE,
                         GL_FLOAT, GL_GENERATE_MIPMAP, GL_GREEN, GL_INT, GL_INTENSITY,
                         GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LINEAR,
                         GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_NEAREST, GL_LUMINANCE,
                         GL_LUMINANCE_ALPHA, GL_MIRRORED_REPEAT, GL_MODULATE, GL_NEAREST,
                         GL_NEAREST_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_RED, GL_REPEAT,
                         GL_REPLACE, GL_RGB, GL_RGBA, GL_SHORT, GL_TEXTURE_1D, GL_TEXTURE_2D,
                         GL_TEXTURE_3D, GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_BORDER,
                         GL_TEXTURE_BORDER_COLOR, GL_TEXTURE_COMPONENTS, GL_TEXTURE_COORD_ARRAY,
                         GL_TEXTURE_CUBE_MAP, GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR,
                         GL_TEXTURE_ENV_MODE, GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_HEIGHT,
                         GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_LOD_BIAS, GL_TEXTURE_MAG_FILTER,
                         GL_TEXTURE_MAX_LEVEL, GL_TEXTURE_MAX_LOD, GL_TEXTURE_MIN_FILTER,
                         GL_TEXTURE_MIN_LOD, GL_TEXTURE_PRIORITY, GL_TEXTURE_RESIDENT,
                         GL_TEXTURE_WIDTH, GL_TEXTURE_WRAP_R, GL_TEXTURE_WRAP_S,
                         GL_TEXTURE_WRAP_T, GL_UNPACK_ALIGNMENT, GL_UNPACK_ROW_LENGTH,
                         GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS, GL_UNSIGNED_BYTE,
                         GL_UNSIGNED_INT, GL_UNSIGNED_SHORT)
from ..constants import (GL_COMPARE_R_TO_TEXTURE, GL_DEPTH_COMPONENT,
                         GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32, GL_DEPTH_TEXTURE_MODE,
                         GL_NEVER, GL_NONE, GL_TEXTURE_COMPARE_FUNC, GL_TEXTURE_COMPARE_MODE)
from ..constants import (GL_ADD_SIGNED, GL_ALPHA_SCALE, GL_COMBINE_ALPHA, GL_COMBINE_RGB,
                         GL_CONSTANT, GL_DOT3_RGB, GL_DOT3_RGBA, GL_INTERPOLATE,
                         GL_ONE_MINUS_SRC_ALPHA, GL_ONE_MINUS_SRC_COLOR, GL_OPERAND0_ALPHA,
                         GL_OPERAND0_RGB, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_RGB_SCALE,
                         GL_SOURCE0_ALPHA, GL_SOURCE0_RGB, GL_SRC_ALPHA, GL_SRC_COLOR,
                         GL_SUBTRACT, GL_TEXTURE, GL_TEXTURE0)
from ..constants import GL_BITMAP, GL_COLOR_INDEX, GL_OUT_OF_MEMORY
from ..constants import __all__ as ALL_CONSTANTS
from ..context import GLError
from . import arrays as _arrays
from .calls import current, gl
from .values import DTYPES, clamp01, vec_len

__all__ = ["glAreTexturesResident", "glBindTexture", "glCopyTexImage1D", "glCopyTexImage2D",
           "glCopyTexSubImage1D", "glCopyTexSubImage2D", "glDeleteTextures", "glGenTextures", "glGenerateMipmap",
           "glGetTexEnvfv", "glGetTexEnviv", "glGetTexLevelParameterfv",
           "glGetTexLevelParameteriv", "glGetTexParameterfv", "glGetTexParameteriv",
           "glPrioritizeTextures",
           "glIsTexture", "glTexCoordPointer", "glTexCoordPointerf", "glTexEnvf", "glTexEnvfv",
           "glTexEnvi", "glTexEnviv", "glTexImage1D", "glTexImage2D", "glTexParameterf",
           "glTexParameterfv", "glTexParameteri", "glTexParameteriv", "glTexSubImage1D",
           "glTexSubImage2D", "gluBuild1DMipmaps", "gluBuild2DMipmaps"]

f32 = np.float32

MAX_TEXTURE_SIZE = 8192
MAX_LEVELS = 14                        # log2(MAX_TEXTURE_SIZE) + 1

_WRAP = {GL_REPEAT: "REPEAT", GL_CLAMP: "CLAMP", GL_CLAMP_TO_EDGE: "CLAMP_TO_EDGE",
         GL_MIRRORED_REPEAT: "MIRRORED_REPEAT", GL_CLAMP_TO_BORDER: "CLAMP_TO_BORDER"}
_FILTER = {GL_NEAREST: "NEAREST", GL_LINEAR: "LINEAR",
           GL_NEAREST_MIPMAP_NEAREST: "NEAREST_MIPMAP_NEAREST",
           GL_LINEAR_MIPMAP_NEAREST: "LINEAR_MIPMAP_NEAREST",
           GL_NEAREST_MIPMAP_LINEAR: "NEAREST_MIPMAP_LINEAR",
           GL_LINEAR_MIPMAP_LINEAR: "LINEAR_MIPMAP_LINEAR"}
_ENV = (GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND, GL_ADD, GL_COMBINE)
# GL_COMBINE's state: enum <-> the names shadelab.texture.pack takes
_COMBINE = {GL_REPLACE: "REPLACE", GL_MODULATE: "MODULATE", GL_ADD: "ADD",
            GL_ADD_SIGNED: "ADD_SIGNED", GL_INTERPOLATE: "INTERPOLATE", GL_SUBTRACT: "SUBTRACT",
            GL_DOT3_RGB: "DOT3_RGB", GL_DOT3_RGBA: "DOT3_RGBA"}
_SOURCES = {GL_TEXTURE: "TEXTURE", GL_CONSTANT: "CONSTANT", GL_PRIMARY_COLOR: "PRIMARY_COLOR",
            GL_PREVIOUS: "PREVIOUS"}
_OPERANDS = {GL_SRC_COLOR: "SRC_COLOR", GL_ONE_MINUS_SRC_COLOR: "ONE_MINUS_SRC_COLOR",
             GL_SRC_ALPHA: "SRC_ALPHA", GL_ONE_MINUS_SRC_ALPHA: "ONE_MINUS_SRC_ALPHA"}
_BASE_ENUM = {"ALPHA": GL_ALPHA, "LUMINANCE": GL_LUMINANCE, "LUMINANCE_ALPHA": GL_LUMINANCE_ALPHA,
              "INTENSITY": GL_INTENSITY, "RGB": GL_RGB, "RGBA": GL_RGBA,
              "DEPTH_COMPONENT": GL_DEPTH_COMPONENT}
_DEPTH_MODES = {GL_LUMINANCE: "LUMINANCE", GL_INTENSITY: "INTENSITY", GL_ALPHA: "ALPHA"}
_COMPARE_FUNCS = {GL_NEVER + k: name for k, name in enumerate(
    ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"))}


def _internal_formats():
    """Internal format (an enum, or 1-4 components) -> base format (GL 2.1 tables 3.15, 3.16)."""
    import shadelab.gl.constants as C
    table = {1: "LUMINANCE", 2: "LUMINANCE_ALPHA", 3: "RGB", 4: "RGBA"}
    sized = {"ALPHA": "ALPHA ALPHA4 ALPHA8 ALPHA12 ALPHA16",
             "LUMINANCE": "LUMINANCE LUMINANCE4 LUMINANCE8 LUMINANCE12 LUMINANCE16",
             "LUMINANCE_ALPHA": """LUMINANCE_ALPHA LUMINANCE4_ALPHA4 LUMINANCE6_ALPHA2
                 LUMINANCE8_ALPHA8 LUMINANCE12_ALPHA4 LUMINANCE12_ALPHA12 LUMINANCE16_ALPHA16""",
             "INTENSITY": "INTENSITY INTENSITY4 INTENSITY8 INTENSITY12 INTENSITY16",
             "RGB": "RGB R3_G3_B2 RGB4 RGB5 RGB8 RGB10 RGB12 RGB16",
             "RGBA": "RGBA RGBA2 RGBA4 RGB5_A1 RGBA8 RGB10_A2 RGBA12 RGBA16",
             "DEPTH_COMPONENT": "DEPTH_COMPONENT DEPTH_COMPONENT16 DEPTH_COMPONENT24 "
                                "DEPTH_COMPONENT32"}
    for base, names in sized.items():
        for n in names.split():
            table[getattr(C, "GL_" + n)] = base
    return table


_INTERNAL = _internal_formats()
# client formats: components per group
_FORMATS = {GL_RED: 1, GL_GREEN: 1, GL_BLUE: 1, GL_ALPHA: 1, GL_RGB: 3, GL_RGBA: 4, GL_BGR: 3,
            GL_BGRA: 4, GL_LUMINANCE: 1, GL_LUMINANCE_ALPHA: 2}
_TYPES = (GL_UNSIGNED_BYTE, GL_BYTE, GL_UNSIGNED_SHORT, GL_SHORT, GL_UNSIGNED_INT, GL_INT,
          GL_FLOAT)


def check_target(target, allowed, call):
    """``target`` as an int when it is one of ``allowed``; GL_INVALID_ENUM otherwise, and a
    clear NotImplementedError naming ``call`` for 3D and cube map targets."""
    target = int(target)
    if target in (GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP):
        raise NotImplementedError(f"{call}: 3D and cube map textures are outside the scope of "
                                  "shadelab.gl (1D and 2D textures); see docs/gl.md")
    if target not in allowed:
        raise GLError(GL_INVALID_ENUM)
    return target


# -- texture objects ----------------------------------------------------------------------------

MAX_GEN_TEXTURES = 1 << 20
"""Most names one ``glGenTextures`` returns (GL_OUT_OF_MEMORY beyond)."""


@gl(compiled=False)
def glGenTextures(ctx, n):
    """``n`` unused texture names: one name (n = 1) or an array of them, as PyOpenGL returns."""
    n = int(n)
    if n < 0:
        raise GLError(GL_INVALID_VALUE)
    if n > MAX_GEN_TEXTURES:
        raise GLError(GL_OUT_OF_MEMORY)           # never loop over 2**70 names
    names = []
    k = 1
    while len(names) < n:
        if k not in ctx.texture_names and k not in ctx.textures:
            names.append(k)
        k += 1
    ctx.texture_names.update(names)
    out = np.array(names, np.uint32)
    return out[0] if n == 1 else out


@gl(compiled=False, flush=True)
def glDeleteTextures(ctx, textures, n=None):
    """Delete the named texture objects (0 and unknown names are ignored); a bound one
    reverts its target, on every texture unit, to the default texture. ``glDeleteTextures(n, names)`` works too."""
    if n is not None:                       # the C signature: (n, names)
        textures, n = n, int(textures)
    names = np.asarray(textures).reshape(-1).astype(np.int64)
    if n is not None:
        if n < 0:
            raise GLError(GL_INVALID_VALUE)
        names = names[:n]
    for name in names:
        name = int(name)
        if name == 0:
            continue
        for i in range(len(ctx.units)):     # unbound from every texture unit
            binding = ctx.unit(i).binding
            for target, bound in binding.items():
                if bound == name:
                    binding[target] = 0
        ctx.textures.pop(name, None)
        ctx.texture_names.discard(name)


@gl(flush=True)
def glBindTexture(ctx, target, texture):
    """Bind texture object ``texture`` to GL_TEXTURE_1D or GL_TEXTURE_2D, creating it on
    first bind; GL_INVALID_OPERATION when it exists with the other dimensionality."""
    target = check_target(target, (GL_TEXTURE_1D, GL_TEXTURE_2D), "glBindTexture")
    name = int(texture)
    if name < 0:
        raise GLError(GL_INVALID_VALUE)
    from ...texture import Texture
    if name:
        tex = ctx.textures.get(name)
        dims = 1 if target == GL_TEXTURE_1D else 2
        if tex is None:
            ctx.textures[name] = Texture(dims=dims)
            ctx.texture_names.add(name)
        elif tex.dims != dims:
            raise GLError(GL_INVALID_OPERATION)
    ctx.texture_binding[target] = name


def _names_of(call, args):
    """The texture names of ``glX(textures, ...)`` or the C form ``glX(n, textures, ...)``,
    and the arguments after them."""
    if args and np.ndim(args[0]) == 0 and len(args) >= 2 and np.ndim(args[1]) > 0:
        n = int(args[0])
        if n < 0:
            raise GLError(GL_INVALID_VALUE)
        return np.asarray(args[1]).reshape(-1).astype(np.int64)[:n], args[2:]
    if not args:
        raise TypeError(f"{call}: expected the texture names")
    return np.asarray(args[0]).reshape(-1).astype(np.int64), args[1:]


@gl(compiled=False, default=False)
def glAreTexturesResident(ctx, *args):
    """GL_TRUE: every texture is resident (one memory here); GL_INVALID_VALUE for a name
    that is no texture object. Takes ``(textures)`` or the C form ``(n, textures,
    residences)`` (``residences`` untouched when all are resident, as GL says)."""
    names, _ = _names_of("glAreTexturesResident", args)
    if any(int(k) == 0 or int(k) not in ctx.textures for k in names):
        raise GLError(GL_INVALID_VALUE)
    return True


@gl(compiled=False)
def glPrioritizeTextures(ctx, *args):
    """Set GL_TEXTURE_PRIORITY (clamped to [0, 1]) of each named texture object:
    ``(textures, priorities)`` or the C form ``(n, textures, priorities)``; names of no
    texture object and 0 are ignored."""
    names, rest = _names_of("glPrioritizeTextures", args)
    if not rest:
        raise TypeError("glPrioritizeTextures: expected the priorities")
    prio = np.asarray(rest[0], np.float64).reshape(-1)
    if len(prio) < len(names):
        raise ValueError(f"glPrioritizeTextures: {len(names)} names, {len(prio)} priorities")
    for k, v in zip(names, prio):
        tex = ctx.textures.get(int(k))
        if int(k) and tex is not None:
            tex.priority = float(min(max(v, 0.0), 1.0))


@gl(compiled=False, default=False)
def glIsTexture(ctx, texture):
    """Whether ``texture`` names a texture object (bound at least once, not deleted)."""
    return int(texture) in ctx.textures


# -- images -------------------------------------------------------------------------------------

def unpack_values(ctx, pixels, width, height, nc, type_, call="glTexImage", normalized=True,
                  copy=True):
    """Client pixels -> (height, width, nc) float32 components (GL 2.1 section 3.6.4):
    read with the unpack state (alignment, row length, skips), unsigned integers mapped
    to [0, 1] and signed ones to [-1, 1], floats as they are; None for ``pixels=None``.
    ``type_`` a GL data type of ``DTYPES``; ValueError when ``pixels`` is too short.
    ``normalized=False``: the values as stored, in ``type_``'s own dtype (indices), a
    view of the client's memory where it can be with ``copy=False``."""
    dt = np.dtype(DTYPES[type_])
    if pixels is None:
        return None
    if width == 0 or height == 0:
        return np.zeros((height, width, nc), f32)
    if isinstance(pixels, str):             # PyOpenGL takes a str as its UTF-8 bytes
        pixels = pixels.encode("utf-8")
    if isinstance(pixels, (bytes, bytearray, memoryview)):
        raw = np.frombuffer(bytes(pixels), np.uint8)
    else:
        raw = np.ascontiguousarray(np.asarray(pixels).astype(dt, copy=False)).view(np.uint8)
        raw = raw.reshape(-1)
    up = ctx.unpack
    row_len = up[GL_UNPACK_ROW_LENGTH] or width
    group = nc * dt.itemsize
    align = up[GL_UNPACK_ALIGNMENT]
    row_bytes = row_len * group
    if dt.itemsize < align:
        row_bytes = align * math.ceil(row_bytes / align)
    start = up[GL_UNPACK_SKIP_ROWS] * row_bytes + up[GL_UNPACK_SKIP_PIXELS] * group
    need = start + (height - 1) * row_bytes + width * group
    if raw.size < need:
        raise ValueError(f"{call}: {width}x{height} pixels of {nc} components need "
                         f"{need} bytes with this unpack state, got {raw.size}")
    if row_bytes == width * group:          # rows without padding: no copy
        vals = raw[start:start + height * row_bytes]
    else:
        vals = np.ascontiguousarray(np.lib.stride_tricks.as_strided(
            raw[start:], shape=(height, width * group), strides=(row_bytes, 1)))
    if start % dt.itemsize:
        vals = vals.copy()                  # aligned for the view below
    vals = vals.view(dt).reshape(height, width, nc)
    if not normalized:
        return np.array(vals) if copy else vals     # vals may view the client's memory
    if type_ in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT):
        # float32 k / max is the float64 quotient rounded to float32 for every k < 2^16
        return vals.astype(f32) / f32(np.iinfo(dt).max)
    vals = vals.astype(np.float64)
    if type_ == GL_UNSIGNED_INT:
        vals = vals / np.iinfo(dt).max
    elif type_ in (GL_BYTE, GL_SHORT, GL_INT):
        vals = (2.0 * vals + 1.0) / (2.0 ** (8 * dt.itemsize) - 1.0)
    return vals.astype(f32)


def _transferred(ctx, rgba):
    """Texture images go through the pixel transfer (scale, bias, colour maps)."""
    from .pixels import transfer_rgba       # pixels imports this module
    return rgba if rgba is None else transfer_rgba(ctx, rgba)


def _image_rgba(ctx, pixels, width, height, format, type_, call):
    """A texture image's (height, width, 4) float32 RGBA after pixel transfer: component
    formats scaled, biased and mapped (``_transferred``), GL_COLOR_INDEX images (any
    integer type, GL_FLOAT or GL_BITMAP) shifted, offset and looked up in the I_TO_R ...
    I_TO_A maps (``pixels.index_to_rgba``)."""
    if int(format) == GL_COLOR_INDEX:
        from .pixels import index_image_rgba
        if int(type_) not in _TYPES + (GL_BITMAP,):
            raise GLError(GL_INVALID_ENUM)
        return index_image_rgba(ctx, pixels, width, height, int(type_), call)
    return _transferred(ctx, unpack_rgba(ctx, pixels, width, height, format, type_, call))


def unpack_rgba(ctx, pixels, width, height, format, type_, call="glTexImage"):
    """Client pixels -> (height, width, 4) float32 RGBA (GL 2.1 sections 3.6.4 and 3.8.1:
    unpacked with the unpack state, converted to floats, L/LA spread to RGB); the one
    unpacker of texture images and pixel rectangles."""
    format, type_ = int(format), int(type_)
    if format not in _FORMATS or type_ == GL_BITMAP:    # bitmaps hold indices only
        raise GLError(GL_INVALID_ENUM)
    if type_ not in _TYPES:
        import shadelab.gl.constants as C
        names = [n for n in ALL_CONSTANTS if getattr(C, n) == type_]
        if names and names[0].startswith(("GL_UNSIGNED_BYTE_", "GL_UNSIGNED_SHORT_",
                                          "GL_UNSIGNED_INT_")):
            raise NotImplementedError(f"{call}: packed pixel type {names[0]} is not "
                                      "supported by shadelab.gl")
        raise GLError(GL_INVALID_ENUM)
    nc = _FORMATS[format]
    vals = None if width == 0 or height == 0 else unpack_values(ctx, pixels, width, height,
                                                                  nc, type_, call)
    if vals is not None and format == GL_RGBA:
        return vals                         # RGBA as unpacked
    rgba = np.zeros((height, width, 4), f32)
    rgba[..., 3] = 1.0
    if vals is None:
        return rgba                         # empty, or undefined texels (GL allocates them)
    if format == GL_LUMINANCE:
        rgba[..., :3] = vals
    elif format == GL_LUMINANCE_ALPHA:
        rgba[..., :3] = vals[..., :1]
        rgba[..., 3] = vals[..., 1]
    elif format in (GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA):
        rgba[..., :3] = 0.0
        rgba[..., {GL_RED: 0, GL_GREEN: 1, GL_BLUE: 2, GL_ALPHA: 3}[format]] = vals[..., 0]
    elif format in (GL_BGR, GL_BGRA):
        rgba[..., :3] = vals[..., 2::-1]
        if format == GL_BGRA:
            rgba[..., 3] = vals[..., 3]
    elif nc == 4:
        return vals                         # RGBA as unpacked
    else:
        rgba[..., :nc] = vals
    return rgba


def _texels(rgba, base):
    """RGBA -> the internal base format's components (table 3.15), 8-bit, expanded as the
    lookup sees them (table 3.21)."""
    comp = {"ALPHA": rgba[..., 3:], "LUMINANCE": rgba[..., :1], "INTENSITY": rgba[..., :1],
            "LUMINANCE_ALPHA": rgba[..., (0, 3)], "RGB": rgba[..., :3], "RGBA": rgba}[base]
    return expand(quantize8(comp), base)


def _check_image(level, internalformat, width, height, border, dims):
    level, width, height, border = int(level), int(width), int(height), int(border)
    if level < 0 or level >= MAX_LEVELS:
        raise GLError(GL_INVALID_VALUE)
    base = _INTERNAL.get(int(internalformat))
    if base is None:
        raise GLError(GL_INVALID_VALUE)
    if border not in (0, 1):
        raise GLError(GL_INVALID_VALUE)
    if border == 1:
        raise NotImplementedError("glTexImage: texture borders (border = 1) are not supported "
                                  "by shadelab.gl; use GL_CLAMP_TO_BORDER and "
                                  "GL_TEXTURE_BORDER_COLOR")
    limit = MAX_TEXTURE_SIZE >> level
    if not (0 <= width <= limit and 0 <= height <= (limit if dims == 2 else 1)):
        raise GLError(GL_INVALID_VALUE)
    return level, base, width, height


def _is_depth_image(base, format):
    """Whether an image is depth (internal format DEPTH_COMPONENT*, client format
    GL_DEPTH_COMPONENT); GL_INVALID_OPERATION when only one of the two is."""
    depth = base == "DEPTH_COMPONENT"
    if depth != (int(format) == GL_DEPTH_COMPONENT):
        raise GLError(GL_INVALID_OPERATION)
    return depth


def _unpack_depth(ctx, pixels, width, height, type_):
    """Client depth values (GL_DEPTH_COMPONENT of ``type_``) -> (height, width) float32."""
    type_ = int(type_)
    if type_ not in _TYPES:
        raise GLError(GL_INVALID_ENUM)
    vals = unpack_values(ctx, pixels, width, height, 1, type_)
    if vals is None:
        return np.zeros((height, width), f32)
    return vals[..., 0]


def depth_texels(D, internalformat):
    """Depth values (h, w) -> (h, w, 4) float32 texels (D, D, D, D) clamped to [0, 1] and
    rounded to the internal format's bits (16, 32; 24 for GL_DEPTH_COMPONENT and _24),
    as an unsigned normalised depth texture stores them."""
    m = 2.0 ** _depth_bits(internalformat) - 1.0
    d = (np.rint(np.clip(np.asarray(D, np.float64), 0.0, 1.0) * m) / m).astype(f32)
    return np.repeat(d[..., None], 4, -1)


def _depth_bits(internalformat):
    return {GL_DEPTH_COMPONENT16: 16, GL_DEPTH_COMPONENT32: 32}.get(int(internalformat), 24)


def _depth_format(tex):
    """The sized internal format of a depth texture (its texels' precision)."""
    return {16: GL_DEPTH_COMPONENT16, 32: GL_DEPTH_COMPONENT32}.get(tex.depth_bits,
                                                                   GL_DEPTH_COMPONENT24)


@kernel
def _depth_block(depth, x, y, width, height, scale, bias, m, out, x_out, y_out):
    """The depth texels of the ``width`` x ``height`` window block at (x, y) into ``out``
    (h, w, 4) float32 at (x_out, y_out), as ``depth_texels`` of ``glReadPixels(...,
    GL_DEPTH_COMPONENT, GL_FLOAT)`` makes them: the float32 depth through the depth
    transfer (``scale``, ``bias`` float32; clamped to [0, 1]), rounded to ``m`` = 2^bits - 1
    steps in float64, stored (D, D, D, D); 0 outside the window. depth : (H, W) float32,
    window order."""
    H, W = depth.shape[0], depth.shape[1]
    zero, one = np.float32(0.0), np.float32(1.0)
    for i in range(height):
        yy = y + i
        for j in range(width):
            xx = x + j
            t = zero
            if yy >= 0 and yy < H and xx >= 0 and xx < W:
                v = depth[yy, xx] * scale + bias
                if v < zero:                # as np.clip: NaN stays NaN
                    v = zero
                elif v > one:
                    v = one
                t = np.float32(np.rint(np.float64(v) * m) / m)
            for c in range(4):
                out[y_out + i, x_out + j, c] = t


def _read_depth(ctx, x, y, width, height, internalformat, out=None, xoffset=0, yoffset=0):
    """Depth texels of the framebuffer's ``width`` x ``height`` block at window (x, y), as
    ``depth_texels(glReadPixels(..., GL_DEPTH_COMPONENT, GL_FLOAT))`` reads them (the depth
    transfer included; 0 outside the window) but by one kernel from the depth buffer:
    a new (height, width, 4) float32 array, or written into ``out`` (h, w, 4) float32,
    C-contiguous, at (xoffset, yoffset)."""
    if out is None:
        out = np.empty((height, width, 4), f32)
        xoffset = yoffset = 0
    px = ctx.pixel
    _depth_block(ctx.vis.depth, int(x), int(y), int(width), int(height), f32(px.depth_scale),
                 f32(px.depth_bias), 2.0 ** _depth_bits(internalformat) - 1.0, out,
                 int(xoffset), int(yoffset))
    return out


def _store_depth(tex, level, D, internalformat):
    tex.eight_bit = False
    tex.depth_bits = _depth_bits(internalformat)
    tex.set_level(level, depth_texels(D, internalformat), "DEPTH_COMPONENT")
    if tex.generate_mipmap and level == tex.base_level:
        _regenerate(tex)


def _store(ctx, tex, level, base, rgba):
    tex.eight_bit = True
    tex.set_level(level, _texels(rgba, base), base)
    if tex.generate_mipmap and level == tex.base_level:
        _regenerate(tex)


def _regenerate(tex):
    b = tex.levels[tex.base_level]
    if b is not None and b.size:
        tex.generate_mipmaps()


@gl(flush=True)
def glTexImage2D(ctx, target, level, internalformat, width, height, border, format, type,
                 pixels):
    """Specify level ``level`` of the bound 2D texture from ``pixels`` (an array, bytes or
    None) of ``format``/``type``; internal formats 1-4, GL_RGB, GL_RGBA, GL_LUMINANCE,
    GL_LUMINANCE_ALPHA, GL_ALPHA, GL_INTENSITY and their sized variants (stored 8-bit)."""
    check_target(target, (GL_TEXTURE_2D,), "glTexImage2D")
    level, base, width, height = _check_image(level, internalformat, width, height, border, 2)
    tex = ctx.bound_texture(GL_TEXTURE_2D)
    if _is_depth_image(base, format):
        _store_depth(tex, level, _unpack_depth(ctx, pixels, width, height, type), internalformat)
        return
    _store(ctx, tex, level, base, _image_rgba(ctx, pixels, width, height, format, type,
                                              "glTexImage2D"))


@gl(flush=True)
def glTexImage1D(ctx, target, level, internalformat, width, border, format, type, pixels):
    """Specify level ``level`` of the bound 1D texture (a 2D texture one texel high)."""
    check_target(target, (GL_TEXTURE_1D,), "glTexImage1D")
    level, base, width, _ = _check_image(level, internalformat, width, 1, border, 1)
    tex = ctx.bound_texture(GL_TEXTURE_1D)
    if _is_depth_image(base, format):
        _store_depth(tex, level, _unpack_depth(ctx, pixels, width, 1, type), internalformat)
        return
    _store(ctx, tex, level, base, _image_rgba(ctx, pixels, width, 1, format, type,
                                              "glTexImage1D"))


def _sub_region(tex, level, xoffset, yoffset, width, height):
    """The checked (level, xoffset, yoffset, width, height, base format) of a sub-image:
    GL_INVALID_VALUE for a level or rectangle outside the image, GL_INVALID_OPERATION
    for a level never specified."""
    level, xoffset, yoffset = int(level), int(xoffset), int(yoffset)
    width, height = int(width), int(height)
    if level < 0 or level >= MAX_LEVELS:
        raise GLError(GL_INVALID_VALUE)
    if level >= len(tex.levels) or tex.levels[level] is None:
        raise GLError(GL_INVALID_OPERATION)
    h, w = tex.levels[level].shape[:2]
    if (width < 0 or height < 0 or xoffset < 0 or yoffset < 0 or xoffset + width > w
            or yoffset + height > h):
        raise GLError(GL_INVALID_VALUE)
    return level, xoffset, yoffset, width, height, tex.level_formats[level]


def _replace(tex, level, xoffset, yoffset, block):
    """Texels (h, w, 4) ``block`` into level ``level`` at (xoffset, yoffset)."""
    img = tex.levels[level].copy()
    img[yoffset:yoffset + block.shape[0], xoffset:xoffset + block.shape[1]] = block
    tex.set_level(level, img, tex.level_formats[level])
    if tex.generate_mipmap and level == tex.base_level:
        _regenerate(tex)


def _sub_image(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels):
    tex = ctx.bound_texture(target)
    level, xoffset, yoffset, width, height, fmt = _sub_region(tex, level, xoffset, yoffset,
                                                              width, height)
    if _is_depth_image(fmt, format):
        block = depth_texels(_unpack_depth(ctx, pixels, width, height, type),
                             _depth_format(tex))
    else:
        block = _texels(_image_rgba(ctx, pixels, width, height, format, type,
                                    "glTexSubImage"), fmt)
    _replace(tex, level, xoffset, yoffset, block)


@gl(flush=True)
def glTexSubImage2D(ctx, target, level, xoffset, yoffset, width, height, format, type, pixels):
    """Replace a rectangle of level ``level`` of the bound 2D texture."""
    check_target(target, (GL_TEXTURE_2D,), "glTexSubImage2D")
    _sub_image(ctx, GL_TEXTURE_2D, level, xoffset, yoffset, width, height, format, type, pixels)


@gl(flush=True)
def glTexSubImage1D(ctx, target, level, xoffset, width, format, type, pixels):
    """Replace a span of level ``level`` of the bound 1D texture."""
    check_target(target, (GL_TEXTURE_1D,), "glTexSubImage1D")
    _sub_image(ctx, GL_TEXTURE_1D, level, xoffset, 0, width, 1, format, type, pixels)


# -- copies from the framebuffer (GL 2.1 section 3.8.2) ------------------------------------------

def _read_block(ctx, x, y, width, height, depth, internalformat):
    """Texels (height, width, 4) read from the framebuffer as glReadPixels reads it, pixel
    transfer included (scale, bias, GL_MAP_COLOR; depth scale and bias): the depth buffer
    for a depth texture (GL_INVALID_OPERATION without one), else the colour of the read
    buffer (8-bit, k / 255); outside the window 0."""
    from .pixels import glReadPixels             # pixels.py imports this module
    if depth:
        if not ctx.depth_bits:
            raise GLError(GL_INVALID_OPERATION)
        return _read_depth(ctx, x, y, width, height, internalformat)
    # through the pixel transfer (section 3.8.2: as glCopyPixels reads, up to the end of
    # the transfer) and held with 8 bits, as glReadPixels(GL_UNSIGNED_BYTE) computes it
    rgba = glReadPixels.__wrapped__(ctx, x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE)
    return np.asarray(rgba, np.uint8).reshape(height, width, 4).astype(f32) / f32(255)


def _copy_image(ctx, target, dims, level, internalformat, x, y, width, height, border):
    if int(internalformat) in (1, 2, 3, 4):          # allowed by glTexImage only
        raise GLError(GL_INVALID_VALUE)
    level, base, width, height = _check_image(level, internalformat, width, height, border,
                                              dims)
    tex = ctx.bound_texture(target)
    depth = base == "DEPTH_COMPONENT"
    block = _read_block(ctx, int(x), int(y), width, height, depth, internalformat)
    if depth:
        tex.eight_bit = False
        tex.depth_bits = _depth_bits(internalformat)
        tex.set_level(level, block, base)
        if tex.generate_mipmap and level == tex.base_level:
            _regenerate(tex)
    else:
        _store(ctx, tex, level, base, block)


def _copy_sub_image(ctx, target, level, xoffset, yoffset, x, y, width, height):
    tex = ctx.bound_texture(target)
    level, xoffset, yoffset, width, height, fmt = _sub_region(tex, level, xoffset, yoffset,
                                                              width, height)
    if fmt == "DEPTH_COMPONENT":
        _copy_depth(ctx, tex, level, xoffset, yoffset, int(x), int(y), width, height)
        return
    block = _read_block(ctx, int(x), int(y), width, height, False, GL_DEPTH_COMPONENT)
    _replace(tex, level, xoffset, yoffset, _texels(block, fmt))


def _copy_depth(ctx, tex, level, xoffset, yoffset, x, y, width, height):
    """glCopyTexSubImage of a depth texture: the depth buffer's block written straight into
    the new level (a copy of the old one where the block does not cover it all; texture
    levels are replaced, never changed in place)."""
    if not ctx.depth_bits:
        raise GLError(GL_INVALID_OPERATION)
    old = tex.levels[level]
    if (xoffset, yoffset, width, height) == (0, 0, old.shape[1], old.shape[0]):
        img = np.empty(old.shape, f32)
    else:
        img = np.array(old, f32, order="C")
    _read_depth(ctx, x, y, width, height, _depth_format(tex), img, xoffset, yoffset)
    tex.set_level(level, img, tex.level_formats[level])
    if tex.generate_mipmap and level == tex.base_level:
        _regenerate(tex)


@gl(flush=True)
def glCopyTexImage2D(ctx, target, level, internalformat, x, y, width, height, border):
    """Level ``level`` of the bound 2D texture from the ``width`` x ``height`` block of the
    framebuffer at window (x, y): the read buffer's colour, or the depth buffer for a
    GL_DEPTH_COMPONENT(16/24/32) internal format (GL_INVALID_OPERATION without one).
    Internal formats as glTexImage2D's except 1-4 (GL_INVALID_VALUE)."""
    check_target(target, (GL_TEXTURE_2D,), "glCopyTexImage2D")
    _copy_image(ctx, GL_TEXTURE_2D, 2, level, internalformat, x, y, width, height, border)


@gl(flush=True)
def glCopyTexImage1D(ctx, target, level, internalformat, x, y, width, border):
    """Level ``level`` of the bound 1D texture from one row of the framebuffer."""
    check_target(target, (GL_TEXTURE_1D,), "glCopyTexImage1D")
    _copy_image(ctx, GL_TEXTURE_1D, 1, level, internalformat, x, y, width, 1, border)


@gl(flush=True)
def glCopyTexSubImage2D(ctx, target, level, xoffset, yoffset, x, y, width, height):
    """Replace a rectangle of level ``level`` of the bound 2D texture by a block of the
    framebuffer (colour, or depth for a depth texture)."""
    check_target(target, (GL_TEXTURE_2D,), "glCopyTexSubImage2D")
    _copy_sub_image(ctx, GL_TEXTURE_2D, level, xoffset, yoffset, x, y, width, height)


@gl(flush=True)
def glCopyTexSubImage1D(ctx, target, level, xoffset, x, y, width):
    """Replace a span of level ``level`` of the bound 1D texture by a row of the framebuffer."""
    check_target(target, (GL_TEXTURE_1D,), "glCopyTexSubImage1D")
    _copy_sub_image(ctx, GL_TEXTURE_1D, level, xoffset, 0, x, y, width, 1)


def gluBuild2DMipmaps(target, internalFormat, width, height, format, type, data):
    """Level 0 from ``data`` and every smaller level by GLU's 2x2 box filter; returns 0.
    A size that is not a power of two (or over GL_MAX_TEXTURE_SIZE) is first rescaled to
    libGLU's nearest power of two by its filter (``gluimage.scale_ubyte``; 8-bit images:
    GL_UNSIGNED_BYTE)."""
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        return GL_INVALID_VALUE
    size = _glu_size(width), _glu_size(height)
    while max(size) > MAX_TEXTURE_SIZE:
        size = max(1, size[0] // 2), max(1, size[1] // 2)
    if size != (width, height) and int(format) in _FORMATS and int(type) in _TYPES:
        from . import gluimage
        data, width, height = _glu_rescaled(format, type, data, width, height, size,
                                            gluimage.scale_ubyte, "gluBuild2DMipmaps")
        return _build_mipmaps(target, internalFormat, width, height, format, type, data,
                              tight=True)
    return _build_mipmaps(target, internalFormat, width, height, format, type, data)


def gluBuild1DMipmaps(target, internalFormat, width, format, type, data):
    """The 1D twin of :func:`gluBuild2DMipmaps` (target GL_TEXTURE_1D); returns 0. As
    libGLU: 16-bit components, rescaled to its nearest power of two and halved by
    gluScaleImage's filter (``_glu_levels_1d``)."""
    width = int(width)
    if width < 1:
        return GL_INVALID_VALUE
    size = _glu_size(width)
    while size > MAX_TEXTURE_SIZE:
        size //= 2
    return _build_mipmaps(target, internalFormat, width, 1, format, type, data, dims=1,
                          pot=size)


def _glu_size(n):
    from .gluimage import nearest_power
    return nearest_power(n)


def _glu_rescaled(format, type, data, width, height, size, scale, call):
    """``data`` (read with the unpack state) rescaled by ``scale`` to ``size``: the new
    pixels ((h, w, components) uint8, rows tight), their width and height."""
    if int(type) != GL_UNSIGNED_BYTE:
        raise NotImplementedError(f"{call}: a {width}x{height} image is rescaled to a power "
                                  "of two only from GL_UNSIGNED_BYTE pixels")
    vals = unpack_values(current(), data, width, height, _FORMATS[int(format)],
                         GL_UNSIGNED_BYTE, call, normalized=False)
    if vals is None:
        raise TypeError(f"{call}: data: expected the image's pixels, got None")
    return scale(vals, size[0], size[1]), size[0], size[1]


@gl(compiled=False, flush=True, default=GL_INVALID_VALUE)
def _build_mipmaps(ctx, target, internalFormat, width, height, format, type, data, dims=2,
                   tight=False, pot=None):
    """``tight``: ``data`` is rows of pixels without padding or skips (a rescaled image),
    whatever the unpack state says; ``pot``: the width 1D levels start from."""
    want = GL_TEXTURE_2D if dims == 2 else GL_TEXTURE_1D
    check_target(target, (want,), f"gluBuild{dims}DMipmaps")
    base = _INTERNAL.get(int(internalFormat))
    if base is None:
        raise GLError(GL_INVALID_VALUE)
    tex = ctx.bound_texture(want)
    saved = dict(ctx.unpack)
    if tight:
        ctx.unpack.update({GL_UNPACK_ALIGNMENT: 1, GL_UNPACK_ROW_LENGTH: 0,
                           GL_UNPACK_SKIP_ROWS: 0, GL_UNPACK_SKIP_PIXELS: 0})
    try:
        rgba = unpack_rgba(ctx, data, width, height, format, type)
    finally:
        ctx.unpack.update(saved)
    tex.eight_bit = True
    if dims == 1:
        _glu_levels_1d(tex, rgba, int(type), pot, base)
    else:
        _glu_levels_2d(tex, rgba, base)
    return 0


def _glu_levels_2d(tex, rgba, base):
    """gluBuild2DMipmaps' levels in 8 bits: 2x2 means rounded while both sides are
    over 1, then pairs truncated (libGLU's halveImage_ubyte / halve1Dimage_ubyte)."""
    from .gluimage import halve
    lev = np.rint(rgba * 255.0).astype(np.int64)
    k = 0
    tex.set_level(0, _texels(rgba, base), base)
    while lev.shape[0] > 1 or lev.shape[1] > 1:
        if lev.shape[0] > 1 and lev.shape[1] > 1:
            lev = halve(lev)
        elif lev.shape[1] > 1:
            lev = (lev[:, 0::2] + lev[:, 1::2]) // 2
        else:
            lev = (lev[0::2] + lev[1::2]) // 2
        k += 1
        tex.set_level(k, _texels((lev / 255.0).astype(f32), base), base)
    del tex.levels[k + 1:], tex.level_formats[k + 1:]


def _glu_levels_1d(tex, rgba, type_, width, base):
    """gluBuild1DMipmaps' levels: libGLU keeps 16-bit components (8-bit k -> 257 k),
    rescales to ``width`` and halves by gluScaleImage's filter, and loads each level as
    GL_UNSIGNED_SHORT, which GL rounds to 8 bits."""
    from .gluimage import scale_ushort
    u = (np.rint(rgba * 255.0).astype(np.uint16) * 257 if type_ == GL_UNSIGNED_BYTE else
         np.clip(np.nan_to_num(rgba * f32(65535)), 0, 65535).astype(np.uint16))
    k = 0
    while True:
        if u.shape[1] != width:
            u = scale_ushort(u, width, 1)
        lev = (u.astype(np.int64) * 255 + 32767) // 65535
        tex.set_level(k, _texels((lev / 255.0).astype(f32), base), base)
        if width == 1:
            break
        width, k = width // 2, k + 1
    del tex.levels[k + 1:], tex.level_formats[k + 1:]


@gl(flush=True)
def glGenerateMipmap(ctx, target):
    """Levels base+1 ... of the bound texture from its base level (2x2 box filter)."""
    target = check_target(target, (GL_TEXTURE_1D, GL_TEXTURE_2D), "glGenerateMipmap")
    tex = ctx.bound_texture(target)
    if tex.base_level >= len(tex.levels) or tex.levels[tex.base_level] is None:
        raise GLError(GL_INVALID_OPERATION)
    _regenerate(tex)


# -- parameters ---------------------------------------------------------------------------------

def _set_param(ctx, target, pname, values):
    target = check_target(target, (GL_TEXTURE_1D, GL_TEXTURE_2D), "glTexParameter")
    tex = ctx.bound_texture(target)
    pname = int(pname)
    v = np.asarray(values, np.float64).reshape(-1)
    if pname == GL_TEXTURE_BORDER_COLOR:
        if v.size < 4:
            raise ValueError(f"glTexParameter: GL_TEXTURE_BORDER_COLOR needs 4 values, "
                             f"got {v.size}")
        tex.border_color = tuple(float(x) for x in clamp01(v[:4]))
        return
    x = float(v[0])
    if pname in (GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R):
        if int(x) not in _WRAP or x != int(x):
            raise GLError(GL_INVALID_ENUM)
        if pname == GL_TEXTURE_WRAP_S:
            tex.wrap_s = _WRAP[int(x)]
        elif pname == GL_TEXTURE_WRAP_T:
            tex.wrap_t = _WRAP[int(x)]
        else:
            tex.wrap_r = _WRAP[int(x)]
    elif pname == GL_TEXTURE_MIN_FILTER:
        if int(x) not in _FILTER or x != int(x):
            raise GLError(GL_INVALID_ENUM)
        tex.min_filter = _FILTER[int(x)]
    elif pname == GL_TEXTURE_MAG_FILTER:
        if int(x) not in (GL_NEAREST, GL_LINEAR) or x != int(x):
            raise GLError(GL_INVALID_ENUM)
        tex.mag_filter = _FILTER[int(x)]
    elif pname == GL_TEXTURE_MIN_LOD:
        tex.min_lod = x
    elif pname == GL_TEXTURE_MAX_LOD:
        tex.max_lod = x
    elif pname == GL_TEXTURE_LOD_BIAS:
        tex.lod_bias = x
    elif pname in (GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL):
        if x < 0:
            raise GLError(GL_INVALID_VALUE)
        if pname == GL_TEXTURE_BASE_LEVEL:
            tex.base_level = int(x)
        else:
            tex.max_level = int(x)
    elif pname == GL_GENERATE_MIPMAP:       # takes effect at the next change of the base level
        tex.generate_mipmap = x != 0.0
    elif pname == GL_TEXTURE_PRIORITY:
        tex.priority = min(max(x, 0.0), 1.0)
    elif pname == GL_TEXTURE_COMPARE_MODE:
        if x not in (GL_NONE, GL_COMPARE_R_TO_TEXTURE):
            raise GLError(GL_INVALID_ENUM)
        tex.compare_mode = x == GL_COMPARE_R_TO_TEXTURE
    elif pname == GL_TEXTURE_COMPARE_FUNC:
        if x != int(x) or int(x) not in _COMPARE_FUNCS:
            raise GLError(GL_INVALID_ENUM)
        tex.compare_func = _COMPARE_FUNCS[int(x)]
    elif pname == GL_DEPTH_TEXTURE_MODE:
        if x != int(x) or int(x) not in _DEPTH_MODES:
            raise GLError(GL_INVALID_ENUM)
        tex.depth_mode = _DEPTH_MODES[int(x)]
    else:
        raise GLError(GL_INVALID_ENUM)


@gl(flush=True)
def glTexParameteri(ctx, target, pname, param):
    """Set a parameter of the bound texture: GL_TEXTURE_WRAP_S/T (GL_REPEAT, GL_CLAMP,
    GL_CLAMP_TO_EDGE, GL_MIRRORED_REPEAT, GL_CLAMP_TO_BORDER), GL_TEXTURE_MIN_FILTER,
    GL_TEXTURE_MAG_FILTER, GL_TEXTURE_MIN_LOD/MAX_LOD/LOD_BIAS, GL_TEXTURE_BASE_LEVEL/
    MAX_LEVEL, GL_GENERATE_MIPMAP, GL_TEXTURE_PRIORITY."""
    _set_param(ctx, target, pname, [param])


@gl(flush=True)
def glTexParameterf(ctx, target, pname, param):
    _set_param(ctx, target, pname, [param])


@gl(flush=True)
def glTexParameteriv(ctx, target, pname, params):
    """As glTexParameteri, and GL_TEXTURE_BORDER_COLOR (4 integers, [-2^31, 2^31) -> [-1, 1])."""
    v = np.asarray(params, np.float64).reshape(-1)
    if int(pname) == GL_TEXTURE_BORDER_COLOR:
        v = (2.0 * v + 1.0) / (2.0 ** 32 - 1.0)
    _set_param(ctx, target, pname, v)


@gl(flush=True)
def glTexParameterfv(ctx, target, pname, params):
    """As glTexParameterf, and GL_TEXTURE_BORDER_COLOR (4 floats)."""
    _set_param(ctx, target, pname, vec_len(pname, params, 1))


def _get_param(ctx, target, pname):
    target = check_target(target, (GL_TEXTURE_1D, GL_TEXTURE_2D), "glGetTexParameter")
    tex = ctx.bound_texture(target)
    pname = int(pname)
    inv_wrap = {v: k for k, v in _WRAP.items()}
    inv_filter = {v: k for k, v in _FILTER.items()}
    table = {GL_TEXTURE_WRAP_S: inv_wrap[tex.wrap_s], GL_TEXTURE_WRAP_T: inv_wrap[tex.wrap_t],
             GL_TEXTURE_WRAP_R: inv_wrap[tex.wrap_r],
             GL_TEXTURE_MIN_FILTER: inv_filter[tex.min_filter],
             GL_TEXTURE_MAG_FILTER: inv_filter[tex.mag_filter],
             GL_TEXTURE_MIN_LOD: tex.min_lod, GL_TEXTURE_MAX_LOD: tex.max_lod,
             GL_TEXTURE_LOD_BIAS: tex.lod_bias, GL_TEXTURE_BASE_LEVEL: tex.base_level,
             GL_TEXTURE_MAX_LEVEL: tex.max_level,
             GL_GENERATE_MIPMAP: float(tex.generate_mipmap),
             GL_TEXTURE_PRIORITY: tex.priority, GL_TEXTURE_RESIDENT: 1.0,
             GL_TEXTURE_COMPARE_MODE: GL_COMPARE_R_TO_TEXTURE if tex.compare_mode else GL_NONE,
             GL_TEXTURE_COMPARE_FUNC: {v: k for k, v in _COMPARE_FUNCS.items()}[
                 tex.compare_func],
             GL_DEPTH_TEXTURE_MODE: {v: k for k, v in _DEPTH_MODES.items()}[tex.depth_mode]}
    if pname == GL_TEXTURE_BORDER_COLOR:
        return np.array(tex.border_color, np.float64), True
    if pname not in table:
        raise GLError(GL_INVALID_ENUM)
    return float(table[pname]), False


@gl(compiled=False)
def glGetTexParameterfv(ctx, target, pname):
    """A parameter of the bound texture (float32; the border colour as (4,))."""
    v, vec = _get_param(ctx, target, pname)
    return v.astype(f32) if vec else f32(v)


@gl(compiled=False)
def glGetTexParameteriv(ctx, target, pname):
    """A parameter of the bound texture as int32 (the border colour mapped to the int range)."""
    v, vec = _get_param(ctx, target, pname)
    if vec:
        return np.clip(np.trunc(v * 2147483647.0), -2147483648, 2147483647).astype(np.int32)
    return np.int32(round(v))


def _level_param(ctx, target, level, pname):
    target = check_target(target, (GL_TEXTURE_1D, GL_TEXTURE_2D), "glGetTexLevelParameter")
    tex = ctx.bound_texture(target)
    level = int(level)
    if level < 0 or level >= MAX_LEVELS:
        raise GLError(GL_INVALID_VALUE)
    img = tex.levels[level] if level < len(tex.levels) else None
    fmt = tex.level_formats[level] if img is not None else None
    table = {GL_TEXTURE_WIDTH: 0 if img is None else img.shape[1],
             GL_TEXTURE_HEIGHT: 0 if img is None else img.shape[0],
             GL_TEXTURE_BORDER: 0,
             GL_TEXTURE_INTERNAL_FORMAT: 1 if fmt is None else _BASE_ENUM[fmt],
             GL_TEXTURE_COMPONENTS: 1 if fmt is None else _BASE_ENUM[fmt]}
    if int(pname) not in table:
        raise GLError(GL_INVALID_ENUM)
    return table[int(pname)]


@gl(compiled=False)
def glGetTexLevelParameteriv(ctx, target, level, pname):
    """GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER, GL_TEXTURE_INTERNAL_FORMAT of a
    level of the bound texture (the base format: images are stored 8-bit)."""
    return np.int32(_level_param(ctx, target, level, pname))


@gl(compiled=False)
def glGetTexLevelParameterfv(ctx, target, level, pname):
    return f32(_level_param(ctx, target, level, pname))


# -- the texture environment ----------------------------------------------------------------------

def _set_env(ctx, target, pname, values):
    target, pname = int(target), int(pname)
    v = np.asarray(values, np.float64).reshape(-1)
    env = ctx.texture_env
    if target == GL_TEXTURE_FILTER_CONTROL:
        if pname != GL_TEXTURE_LOD_BIAS:
            raise GLError(GL_INVALID_ENUM)
        env["lod_bias"] = float(v[0])
        return
    if target != GL_TEXTURE_ENV:
        raise GLError(GL_INVALID_ENUM)
    if pname == GL_TEXTURE_ENV_MODE:
        mode = int(v[0])
        if mode not in _ENV or mode != v[0]:
            raise GLError(GL_INVALID_ENUM)
        env["mode"] = mode
    elif pname in _COMBINE_PNAMES:
        _set_combine(env["combine"], pname, float(v[0]))
    elif pname == GL_TEXTURE_ENV_COLOR:
        if v.size < 4:
            raise ValueError(f"glTexEnv: GL_TEXTURE_ENV_COLOR needs 4 values, got {v.size}")
        env["color"] = clamp01(v[:4]).astype(f32)
    else:
        raise GLError(GL_INVALID_ENUM)


_COMBINE_PNAMES = ((GL_COMBINE_RGB, GL_COMBINE_ALPHA, GL_RGB_SCALE, GL_ALPHA_SCALE)
                   + tuple(range(GL_SOURCE0_RGB, GL_SOURCE0_RGB + 3))
                   + tuple(range(GL_SOURCE0_ALPHA, GL_SOURCE0_ALPHA + 3))
                   + tuple(range(GL_OPERAND0_RGB, GL_OPERAND0_RGB + 3))
                   + tuple(range(GL_OPERAND0_ALPHA, GL_OPERAND0_ALPHA + 3)))


def _set_combine(c, pname, x):
    """One GL_COMBINE parameter into ``c`` (names as :data:`shadelab.texture.image.
    COMBINE_DEFAULT`); GL_INVALID_ENUM / GL_INVALID_VALUE (scales other than 1, 2, 4)."""
    if pname in (GL_RGB_SCALE, GL_ALPHA_SCALE):
        if x not in (1.0, 2.0, 4.0):
            raise GLError(GL_INVALID_VALUE)
        c["rgb_scale" if pname == GL_RGB_SCALE else "alpha_scale"] = x
        return
    e = int(x)
    if e != x:
        raise GLError(GL_INVALID_ENUM)
    if pname in (GL_COMBINE_RGB, GL_COMBINE_ALPHA):
        if e not in _COMBINE or (pname == GL_COMBINE_ALPHA and e in (GL_DOT3_RGB, GL_DOT3_RGBA)):
            raise GLError(GL_INVALID_ENUM)
        c["rgb" if pname == GL_COMBINE_RGB else "alpha"] = _COMBINE[e]
        return
    if pname < GL_OPERAND0_RGB:                                   # GL_SOURCEi_RGB/ALPHA
        if e == GL_TEXTURE0:                 # the crossbar's unit 0: the one unit there is
            e = GL_TEXTURE
        if e not in _SOURCES:
            raise GLError(GL_INVALID_ENUM)
        key, i = ("source_rgb", pname - GL_SOURCE0_RGB) if pname < GL_SOURCE0_ALPHA else \
            ("source_alpha", pname - GL_SOURCE0_ALPHA)
        value = _SOURCES[e]
    else:                                                         # GL_OPERANDi_RGB/ALPHA
        alpha = pname >= GL_OPERAND0_ALPHA
        if e not in _OPERANDS or (alpha and e not in (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)):
            raise GLError(GL_INVALID_ENUM)
        key, i = ("operand_alpha", pname - GL_OPERAND0_ALPHA) if alpha else \
            ("operand_rgb", pname - GL_OPERAND0_RGB)
        value = _OPERANDS[e]
    t = list(c[key])
    t[i] = value
    c[key] = tuple(t)


def _get_combine(c, pname):
    inv = {}
    for table in (_COMBINE, _SOURCES, _OPERANDS):
        inv.update({v: k for k, v in table.items()})
    if pname in (GL_RGB_SCALE, GL_ALPHA_SCALE):
        return c["rgb_scale" if pname == GL_RGB_SCALE else "alpha_scale"]
    if pname in (GL_COMBINE_RGB, GL_COMBINE_ALPHA):
        return inv[c["rgb" if pname == GL_COMBINE_RGB else "alpha"]]
    for key, first in (("source_rgb", GL_SOURCE0_RGB), ("source_alpha", GL_SOURCE0_ALPHA),
                       ("operand_rgb", GL_OPERAND0_RGB), ("operand_alpha", GL_OPERAND0_ALPHA)):
        if first <= pname < first + 3:
            return inv[c[key][pname - first]]
    raise GLError(GL_INVALID_ENUM)


@gl(flush=True)
def glTexEnvi(ctx, target, pname, param):
    """GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE: GL_MODULATE, GL_REPLACE, GL_DECAL, GL_BLEND,
    GL_ADD or GL_COMBINE, and GL_COMBINE's GL_COMBINE_RGB/ALPHA, GL_SOURCEn_RGB/ALPHA,
    GL_OPERANDn_RGB/ALPHA, GL_RGB_SCALE/GL_ALPHA_SCALE (1, 2, 4); GL_TEXTURE_FILTER_CONTROL,
    GL_TEXTURE_LOD_BIAS: a bias added to every LOD."""
    _set_env(ctx, target, pname, [param])


@gl(flush=True)
def glTexEnvf(ctx, target, pname, param):
    _set_env(ctx, target, pname, [param])


@gl(flush=True)
def glTexEnviv(ctx, target, pname, params):
    v = np.asarray(params, np.float64).reshape(-1)
    if int(pname) == GL_TEXTURE_ENV_COLOR:
        v = (2.0 * v + 1.0) / (2.0 ** 32 - 1.0)
    _set_env(ctx, target, pname, v)


@gl(flush=True)
def glTexEnvfv(ctx, target, pname, params):
    """As glTexEnvf, and GL_TEXTURE_ENV_COLOR (4 floats, the colour GL_BLEND blends to)."""
    _set_env(ctx, target, pname, vec_len(pname, params, 1))


def _get_env(ctx, target, pname):
    target, pname = int(target), int(pname)
    env = ctx.texture_env
    if target == GL_TEXTURE_FILTER_CONTROL and pname == GL_TEXTURE_LOD_BIAS:
        return env["lod_bias"]
    if target != GL_TEXTURE_ENV:
        raise GLError(GL_INVALID_ENUM)
    if pname == GL_TEXTURE_ENV_MODE:
        return env["mode"]
    if pname == GL_TEXTURE_ENV_COLOR:
        return np.asarray(env["color"], np.float64)
    if pname in _COMBINE_PNAMES:
        return _get_combine(env["combine"], pname)
    raise GLError(GL_INVALID_ENUM)


@gl(compiled=False)
def glGetTexEnvfv(ctx, target, pname):
    v = _get_env(ctx, target, pname)
    return v.astype(f32) if isinstance(v, np.ndarray) else f32(v)


@gl(compiled=False)
def glGetTexEnviv(ctx, target, pname):
    v = _get_env(ctx, target, pname)
    if isinstance(v, np.ndarray):
        return np.clip(np.trunc(v * 2147483647.0), -2147483648, 2147483647).astype(np.int32)
    return np.int32(v)


# -- texture coordinate arrays --------------------------------------------------------------------

@gl(compiled=False)
def glTexCoordPointer(ctx, size, type, stride, pointer):
    """Texture coordinates: ``size`` 1-4 of GL_SHORT/INT/FLOAT/DOUBLE (not normalised),
    ``stride`` bytes apart; ``pointer`` an array or a byte offset into GL_ARRAY_BUFFER."""
    _arrays.set_pointer(ctx, GL_TEXTURE_COORD_ARRAY, int(size), int(type), int(stride), pointer,
                        (1, 2, 3, 4), (GL_SHORT, GL_INT, GL_FLOAT, GL_DOUBLE))


def glTexCoordPointerf(p):
    a = np.asarray(p, np.float32)
    glTexCoordPointer(a.shape[-1], GL_FLOAT, 0, a)

