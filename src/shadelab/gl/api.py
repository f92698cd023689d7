"""The ``gl*``/``glu*``/``glut*`` functions, with PyOpenGL's names and calling conventions.

Each function acts on the current :class:`~shadelab.gl.context.Context`.
OpenGL errors never raise: an invalid enum, value or operation sets the
error ``glGetError`` returns (the first one since the last read) and leaves
the state unchanged, exactly as the OpenGL 2.1 specification says. Python
arguments of the wrong kind (a string for a float, too few numbers for a
vector) raise ``TypeError``/``ValueError`` as PyOpenGL does; functions beyond
shadelab's lighting scope raise ``NotImplementedError`` naming themselves.
"""

from __future__ import annotations

import math

import numpy as np

from . import matrix as mx
from . import shapes
from .constants import *  # noqa: F401,F403
from .constants import (GL_QUADS, GL_ALPHA, GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_ARRAY_BUFFER, GL_BACK,
                        GL_BGR, GL_BGRA, GL_BLUE, GL_BYTE, GL_CCW, GL_COLOR_ARRAY,
                        GL_COLOR_BUFFER_BIT, GL_COLOR_MATERIAL, GL_COMPILE, GL_COMPILE_AND_EXECUTE,
                        GL_CONSTANT_ATTENUATION, GL_CULL_FACE, GL_CW, GL_DEPTH_BUFFER_BIT,
                        GL_DEPTH_COMPONENT, GL_DEPTH_TEST, GL_DIFFUSE, GL_DOUBLE,
                        GL_ELEMENT_ARRAY_BUFFER, GL_EMISSION, GL_EQUAL, GL_EXP, GL_EXP2, GL_FLAT,
                        GL_FLOAT, GL_FOG, GL_FOG_COLOR, GL_FOG_DENSITY, GL_FOG_END, GL_FOG_INDEX,
                        GL_FOG_MODE, GL_FOG_START, GL_FRONT, GL_FRONT_AND_BACK, GL_GREEN, GL_INT,
                        GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LIGHT0,
                        GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_COLOR_CONTROL,
                        GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHTING,
                        GL_LINEAR, GL_LINEAR_ATTENUATION, GL_LUMINANCE, GL_LUMINANCE_ALPHA,
                        GL_MODELVIEW, GL_NO_ERROR, GL_NORMAL_ARRAY, GL_NORMALIZE, GL_PHONG_WIN,
                        GL_POSITION, GL_PROJECTION, GL_QUADRATIC_ATTENUATION, GL_RED,
                        GL_RESCALE_NORMAL, GL_RGB, GL_RGBA, GL_SCISSOR_TEST,
                        GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS, GL_SHORT, GL_SINGLE_COLOR,
                        GL_SMOOTH, GL_SPECULAR, GL_SPOT_CUTOFF, GL_SPOT_DIRECTION,
                        GL_SPOT_EXPONENT, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW,
                        GL_STENCIL_BUFFER_BIT, GL_ACCUM_BUFFER_BIT, GL_TEXTURE, GL_UNSIGNED_BYTE,
                        GL_UNSIGNED_INT, GL_UNSIGNED_SHORT, GL_VERTEX_ARRAY, GL_NEVER, GL_ALWAYS,
                        GL_COLOR_INDEXES, GLU_FILL, GLU_FLAT, GLU_INSIDE, GLU_NONE, GLU_OUTSIDE,
                        GLU_SMOOTH, GLU_POINT, GLU_LINE, GLU_SILHOUETTE, GLU_ERROR,
                        GLU_INVALID_ENUM, GL_TRIANGLES)
from .context import (_DRAW_CAPS, _HARMLESS_CAPS, _LIGHTS, _TYPES, _VERTEX_CAPS,
                      MAX_LIST_NESTING, MAX_SHININESS, MAX_SPOT_EXPONENT, MAX_VIEWPORT_DIMS,
                      UNSUPPORTED_CAPS, Context, DisplayList, GLError, Prim, _Builder, _clear,
                      _int_color, _to_unorm8, _vec, current_context)
from .geometry import TRIANGLE_MODES, decompose
from .state import MAX_LIGHTS, Material

f32 = np.float32

# The names of this module that make up ``from shadelab.gl import *``.
__all__ = []

_ALLOWED_IN_BEGIN = set()
_NOT_COMPILED = set()


def _ctx() -> Context:
    c = current_context()
    if c is None:
        raise RuntimeError("no current shadelab.gl context: create one with "
                           "shadelab.gl.Context(width, height)")
    return c


def gl(name=None, *, in_begin=False, compiled=True, default=None, flush=False):
    """Register ``fn`` as the GL function ``name``.

    in_begin : allowed between glBegin and glEnd; compiled : recorded by glNewList
    (otherwise executed at once); default : what the call returns after an error;
    flush : the call changes drawing state (pending geometry is drawn first).
    """
    def deco(fn):
        fname = name or fn.__name__

        def wrapper(*args, **kw):
            ctx = _ctx()
            if ctx.builder is not None and not in_begin:
                ctx.set_error(GL_INVALID_OPERATION)
                return default
            if compiled and ctx.compiling is not None:
                ctx.compiling[2].ops.append(("call", fname, args, kw))
                if ctx.compiling[1] == GL_COMPILE:
                    return None
            try:
                if compiled:
                    ctx.bump()
                if flush:
                    ctx._state_change()
                return fn(ctx, *args, **kw)
            except GLError as e:
                ctx.set_error(e.code)
                return default
        wrapper.__name__ = wrapper.__qualname__ = fname
        wrapper.__doc__ = fn.__doc__
        wrapper.__wrapped__ = fn
        globals()[fname] = wrapper
        __all__.append(fname)
        if in_begin:
            _ALLOWED_IN_BEGIN.add(fname)
        if not compiled:
            _NOT_COMPILED.add(fname)
        return wrapper
    return deco


def _enum_check(value, allowed):
    if value not in allowed:
        raise GLError(GL_INVALID_ENUM)


# ======================================================================================
# context, framebuffer, errors
# ======================================================================================

@gl(compiled=False, default=GL_INVALID_OPERATION)
def glGetError(ctx):
    """The first error recorded since the last call (and clear it), or GL_NO_ERROR."""
    e, ctx.error = ctx.error, GL_NO_ERROR
    return e


# glGetError inside glBegin/glEnd is itself an error and returns 0
def _get_error_in_begin(fn):
    def wrapper():
        ctx = _ctx()
        if ctx.builder is not None:
            ctx.set_error(GL_INVALID_OPERATION)
            return 0
        return fn()
    wrapper.__name__ = "glGetError"
    wrapper.__doc__ = fn.__doc__
    return wrapper


glGetError = _get_error_in_begin(glGetError)


@gl(flush=True)
def glViewport(ctx, x, y, width, height):
    """Map normalised device coordinates to window pixels ``[x, x+width) x [y, y+height)``."""
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    ctx.rs.viewport = (x, y, min(width, MAX_VIEWPORT_DIMS), min(height, MAX_VIEWPORT_DIMS))


@gl(flush=True)
def glScissor(ctx, x, y, width, height):
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    ctx.rs.scissor = (x, y, width, height)


@gl(flush=True)
def glDepthRange(ctx, near, far):
    ctx.rs.depth_range = (min(max(float(near), 0.0), 1.0), min(max(float(far), 0.0), 1.0))


@gl()
def glClearColor(ctx, red, green, blue, alpha):
    """The colour ``glClear`` writes (clamped to [0, 1])."""
    ctx.rs.clear_color = np.clip(np.array([red, green, blue, alpha], np.float64), 0, 1).astype(f32)


@gl()
def glClearDepth(ctx, depth):
    ctx.rs.clear_depth = min(max(float(depth), 0.0), 1.0)


glClearDepthf = glClearDepth


@gl(flush=True)
def glClear(ctx, mask):
    """Clear the colour and/or depth buffer (inside the scissor box when it is on)."""
    mask = int(mask)
    valid = GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT | GL_ACCUM_BUFFER_BIT
    if mask & ~valid:
        raise GLError(GL_INVALID_VALUE)
    x0, y0, x1, y1 = 0, 0, ctx.width, ctx.height
    if ctx.enabled[GL_SCISSOR_TEST]:
        sx, sy, sw, sh = ctx.rs.scissor
        x0, y0 = max(x0, sx), max(y0, sy)
        x1, y1 = min(x1, sx + sw), min(y1, sy + sh)
        if x1 <= x0 or y1 <= y0:
            return
    c = ctx.rs.clear_color
    _clear(ctx.color, ctx.alpha, ctx.vis.depth, x0, y0, x1, y1, bool(mask & GL_COLOR_BUFFER_BIT),
           bool(mask & GL_DEPTH_BUFFER_BIT) and ctx.rs.depth_mask, f32(c[0]), f32(c[1]),
           f32(c[2]), f32(c[3]), f32(ctx.rs.clear_depth))
    # the triangle-id buffer needs no clearing: every draw owns a fresh range of ids


@gl(compiled=False)
def glFinish(ctx):
    """Draw everything submitted so far."""
    ctx.bump()
    ctx._flush()


@gl(compiled=False)
def glFlush(ctx):
    ctx.bump()
    ctx._flush()


_FORMATS = {GL_RGBA: (0, 1, 2, 3), GL_RGB: (0, 1, 2), GL_RED: (0,), GL_GREEN: (1,), GL_BLUE: (2,),
            GL_ALPHA: (3,), GL_BGRA: (2, 1, 0, 3), GL_BGR: (2, 1, 0), GL_LUMINANCE: None,
            GL_LUMINANCE_ALPHA: None, GL_DEPTH_COMPONENT: None}


@gl(compiled=False)
def glReadPixels(ctx, x, y, width, height, format, type, array=None, outputType=None):
    """Read a block of the framebuffer, bottom row first.

    Returns what PyOpenGL returns when it returns an array: shape
    ``(width, height, components)`` (or ``(width, height)`` for one component)
    whose memory holds the rows of the block bottom first, so
    ``.reshape(height, width, -1)`` is the image. ``outputType=bytes`` gives
    the raw bytes instead. ``format``: GL_RGBA, GL_RGB, GL_BGRA, GL_BGR,
    GL_RED/GREEN/BLUE/ALPHA, GL_LUMINANCE(_ALPHA), GL_DEPTH_COMPONENT;
    ``type``: GL_UNSIGNED_BYTE or GL_FLOAT.
    """
    x, y, width, height = int(x), int(y), int(width), int(height)
    if width < 0 or height < 0:
        raise GLError(GL_INVALID_VALUE)
    if format not in _FORMATS:
        raise GLError(GL_INVALID_ENUM)
    if type not in (GL_UNSIGNED_BYTE, GL_FLOAT):
        if type in _TYPES:
            raise NotImplementedError(f"glReadPixels: type {type:#x}: only GL_UNSIGNED_BYTE and "
                                      "GL_FLOAT are supported")
        raise GLError(GL_INVALID_ENUM)
    ctx._flush()
    H, W = ctx.height, ctx.width
    ys = np.clip(np.arange(y, y + height), 0, H - 1)
    xs = np.clip(np.arange(x, x + width), 0, W - 1)
    inside = ((np.arange(y, y + height) >= 0) & (np.arange(y, y + height) < H))[:, None] & \
             ((np.arange(x, x + width) >= 0) & (np.arange(x, x + width) < W))[None, :]
    if format == GL_DEPTH_COMPONENT:
        d = ctx.vis.depth[np.ix_(ys, xs)].astype(np.float64)
        if type == GL_FLOAT:
            img = d.astype(f32)
        else:
            img = np.rint(np.clip(d, 0, 1) * 255).astype(np.uint8)
        img = np.where(inside, img, 0)[..., None]
    else:
        rgb = ctx.color[np.ix_(ys, xs)]
        a = ctx.alpha[np.ix_(ys, xs)]
        rgba = np.concatenate([rgb, a[..., None]], -1)
        if type == GL_UNSIGNED_BYTE:
            rgba = _to_unorm8(rgba)
        else:
            rgba = np.clip(rgba, 0, 1).astype(f32)
        rgba = np.where(inside[..., None], rgba, 0).astype(rgba.dtype)
        if format == GL_LUMINANCE or format == GL_LUMINANCE_ALPHA:
            lum = np.clip(rgba[..., :3].astype(np.float64).sum(-1) if type == GL_FLOAT else
                          rgba[..., :3].astype(np.int64).sum(-1), 0, 1 if type == GL_FLOAT else 255)
            parts = [lum] + ([rgba[..., 3]] if format == GL_LUMINANCE_ALPHA else [])
            img = np.stack(parts, -1).astype(rgba.dtype)
        else:
            img = rgba[..., list(_FORMATS[format])]
    img = np.ascontiguousarray(img)
    if outputType is bytes:
        return img.tobytes()
    c = img.shape[-1]
    out = img.reshape((width, height, c)) if c > 1 else img.reshape((width, height))
    if array is not None:
        np.asarray(array).reshape(-1)[:] = out.reshape(-1)
        return array
    return out


@gl(compiled=False)
def glPixelStorei(ctx, pname, param):
    """Accepted; shadelab.gl always packs rows tightly."""


glPixelStoref = glPixelStorei


# ======================================================================================
# capabilities
# ======================================================================================

def _set_cap(ctx, cap, value):
    cap = int(cap)
    if cap in _DRAW_CAPS:
        if ctx.enabled[cap] != value:
            ctx._state_change()
            ctx.enabled[cap] = value
            if cap == GL_COLOR_MATERIAL and value:
                ctx._track_color_material()
        return
    if cap in _VERTEX_CAPS:
        ctx.enabled[cap] = value
        return
    if cap in _HARMLESS_CAPS:
        ctx.enabled[cap] = value
        return
    if cap in UNSUPPORTED_CAPS:
        if value:
            raise NotImplementedError(f"glEnable({UNSUPPORTED_CAPS[cap]}): outside the scope of "
                                      "shadelab.gl (fixed-function lighting only)")
        return
    raise GLError(GL_INVALID_ENUM)


@gl()
def glEnable(ctx, cap):
    """Switch a capability on: GL_LIGHTING, GL_LIGHTi, GL_NORMALIZE, GL_RESCALE_NORMAL,
    GL_COLOR_MATERIAL, GL_FOG, GL_DEPTH_TEST, GL_CULL_FACE, GL_SCISSOR_TEST."""
    _set_cap(ctx, cap, True)


@gl()
def glDisable(ctx, cap):
    _set_cap(ctx, cap, False)


@gl(compiled=False, default=False)
def glIsEnabled(ctx, cap):
    cap = int(cap)
    if cap in ctx.enabled:
        return bool(ctx.enabled[cap])
    if cap in UNSUPPORTED_CAPS:
        return False
    if cap in ctx.arrays:
        return bool(ctx.arrays[cap].enabled)
    raise GLError(GL_INVALID_ENUM)


# ======================================================================================
# matrices
# ======================================================================================

@gl()
def glMatrixMode(ctx, mode):
    _enum_check(mode, (GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE))
    ctx.matrix_mode = int(mode)


@gl()
def glLoadIdentity(ctx):
    ctx._set_top(mx.IDENTITY.copy())


def _matrix_arg(m):
    a = np.asarray(m, dtype=np.float64).reshape(-1)
    if a.size < 16:
        raise ValueError(f"expected 16 matrix entries, got {a.size}")
    return a[:16].astype(f32).reshape(4, 4).T      # OpenGL's column-major -> M[row, col]


@gl()
def glLoadMatrixf(ctx, m):
    """Replace the current matrix by ``m`` (16 numbers, column-major as OpenGL)."""
    ctx._set_top(_matrix_arg(m))


@gl()
def glLoadMatrixd(ctx, m):
    ctx._set_top(_matrix_arg(m))


@gl()
def glMultMatrixf(ctx, m):
    """Multiply the current matrix on the right by ``m`` (column-major)."""
    ctx._set_top(mx.matmul(ctx._top()[-1], _matrix_arg(m)))


@gl()
def glMultMatrixd(ctx, m):
    ctx._set_top(mx.matmul(ctx._top()[-1], _matrix_arg(m)))


@gl()
def glLoadTransposeMatrixf(ctx, m):
    ctx._set_top(_matrix_arg(m).T)


@gl()
def glMultTransposeMatrixf(ctx, m):
    ctx._set_top(mx.matmul(ctx._top()[-1], _matrix_arg(m).T))


glLoadTransposeMatrixd = glLoadTransposeMatrixf
glMultTransposeMatrixd = glMultTransposeMatrixf


@gl()
def glPushMatrix(ctx):
    s = ctx._top()
    if len(s) >= ctx.stack_limits[ctx.matrix_mode]:
        raise GLError(GL_STACK_OVERFLOW)
    s.append(s[-1].copy())


@gl()
def glPopMatrix(ctx):
    s = ctx._top()
    if len(s) <= 1:
        raise GLError(GL_STACK_UNDERFLOW)
    if ctx.matrix_mode == GL_PROJECTION:
        ctx._state_change()
    s.pop()
    ctx._mv_cache = None


@gl()
def glTranslatef(ctx, x, y, z):
    ctx._set_top(mx.translate(ctx._top()[-1], x, y, z))


@gl()
def glTranslated(ctx, x, y, z):
    ctx._set_top(mx.translate(ctx._top()[-1], x, y, z))


@gl()
def glScalef(ctx, x, y, z):
    ctx._set_top(mx.scale(ctx._top()[-1], x, y, z))


@gl()
def glScaled(ctx, x, y, z):
    ctx._set_top(mx.scale(ctx._top()[-1], x, y, z))


@gl()
def glRotatef(ctx, angle, x, y, z):
    """Rotate by ``angle`` degrees about the axis (x, y, z), counter-clockwise seen from its tip."""
    if f32(angle) == 0:
        return
    r = mx.rotation(angle, x, y, z)
    if r is not None:
        ctx._set_top(mx.matmul(ctx._top()[-1], r))


@gl()
def glRotated(ctx, angle, x, y, z):
    if f32(angle) == 0:
        return
    r = mx.rotation(angle, x, y, z)
    if r is not None:
        ctx._set_top(mx.matmul(ctx._top()[-1], r))


@gl()
def glOrtho(ctx, left, right, bottom, top, near, far):
    if left == right or bottom == top or near == far:
        raise GLError(GL_INVALID_VALUE)
    ctx._set_top(mx.matmul(ctx._top()[-1], mx.ortho(left, right, bottom, top, near, far)))


@gl()
def glFrustum(ctx, left, right, bottom, top, near, far):
    if near <= 0 or far <= 0 or left == right or bottom == top or near == far:
        raise GLError(GL_INVALID_VALUE)
    ctx._set_top(mx.matmul(ctx._top()[-1], mx.frustum(left, right, bottom, top, near, far)))


def gluPerspective(fovy, aspect, zNear, zFar):
    """A perspective projection: ``fovy`` degrees vertically, multiplied onto the current matrix."""
    m = mx.perspective(fovy, aspect, zNear, zFar)
    if m is not None:
        glMultMatrixd(m.T)


def gluLookAt(eyeX, eyeY, eyeZ, centerX, centerY, centerZ, upX, upY, upZ):
    """A viewing transform: the eye at ``eye`` looking at ``center`` with ``up`` upwards."""
    m = mx.look_at((eyeX, eyeY, eyeZ), (centerX, centerY, centerZ), (upX, upY, upZ))
    glMultMatrixf(m.T)
    glTranslated(-eyeX, -eyeY, -eyeZ)


def gluOrtho2D(left, right, bottom, top):
    glOrtho(left, right, bottom, top, -1.0, 1.0)


__all__ += ["gluPerspective", "gluLookAt", "gluOrtho2D", "glClearDepthf", "glPixelStoref",
            "glLoadTransposeMatrixd", "glMultTransposeMatrixd"]


# ======================================================================================
# immediate mode
# ======================================================================================

def glBegin(mode):
    """Start a primitive: GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
    GL_QUAD_STRIP or GL_POLYGON (points and lines are outside shadelab's scope)."""
    ctx = _ctx()
    if ctx.builder is not None:
        ctx.set_error(GL_INVALID_OPERATION)
        return
    mode = int(mode)
    if mode not in TRIANGLE_MODES:
        if 0 <= mode <= 3:
            raise NotImplementedError("glBegin: points and lines (GL_POINTS, GL_LINES, "
                                      "GL_LINE_LOOP, GL_LINE_STRIP) are outside shadelab.gl's scope")
        ctx.set_error(GL_INVALID_ENUM)
        return
    if ctx.compiling is not None:
        ctx.builder = _Builder(mode, None, None)      # attributes inherited at execution
    else:
        ctx.builder = _Builder(mode, tuple(ctx.current_normal), tuple(ctx.current_color))
    ctx._last_n = None
    ctx._last_c = None


def glEnd():
    """Finish the primitive begun by glBegin and draw (or compile) it."""
    ctx = _ctx()
    b = ctx.builder
    if b is None:
        ctx.set_error(GL_INVALID_OPERATION)
        return
    ctx.builder = None
    if b.mode != GL_QUADS or ctx.compiling is not None:
        ctx.bump()
    p = b.prim(ctx._last_n, ctx._last_c, ctx.compiling is None)
    ctx._emit(p)


def _executing(ctx):
    return ctx.compiling is None or ctx.compiling[1] == GL_COMPILE_AND_EXECUTE


def _set_normal(x, y, z):
    ctx = _ctx()
    v = (float(f32(x)), float(f32(y)), float(f32(z)))
    b = ctx.builder
    if b is not None:
        b.normal = v
        b.n_set = True
        ctx._last_n = v
        if ctx.compiling is None:
            ctx.current_normal = np.array(v, f32)
        return
    if ctx.compiling is not None:
        ctx.compiling[2].ops.append(("call", "glNormal3f", v, {}))
        if ctx.compiling[1] == GL_COMPILE:
            return
    ctx.bump()
    ctx.current_normal = np.array(v, f32)


def _set_color(r, g, b_, a):
    ctx = _ctx()
    v = (float(f32(r)), float(f32(g)), float(f32(b_)), float(f32(a)))
    b = ctx.builder
    if b is not None:
        b.color = v
        b.c_set = True
        b.c_inside = True
        ctx._last_c = v
        if ctx.compiling is None:
            ctx.current_color = np.array(v, f32)
        return
    if ctx.compiling is not None:
        ctx.compiling[2].ops.append(("call", "glColor4f", v, {}))
        if ctx.compiling[1] == GL_COMPILE:
            return
    ctx.current_color = np.array(v, f32)
    if ctx.enabled[GL_COLOR_MATERIAL]:
        ctx.bump()
    ctx._track_color_material()


def _vertex(x, y, z=0.0, w=1.0):
    ctx = _ctx()
    b = ctx.builder
    if b is None:
        return                      # outside glBegin/glEnd: undefined, ignored
    b.vertex(float(f32(x)), float(f32(y)), float(f32(z)), float(f32(w)))


def _make_vertex_functions():
    g = globals()
    for n in (2, 3, 4):
        for t in ("f", "d", "i", "s"):
            def f(*a, _n=n):
                if len(a) != _n:
                    raise TypeError(f"glVertex{_n}: expected {_n} coordinates, got {len(a)}")
                _vertex(*a)

            def fv(v, _n=n):
                a = np.asarray(v, np.float64).reshape(-1)
                if a.size < _n:
                    raise ValueError(f"glVertex{_n}v: expected {_n} coordinates, got {a.size}")
                _vertex(*a[:_n])
            for fn, nm in ((f, f"glVertex{n}{t}"), (fv, f"glVertex{n}{t}v")):
                fn.__name__ = nm
                fn.__doc__ = "Specify a vertex (between glBegin and glEnd)."
                g[nm] = fn
                __all__.append(nm)
    for t in ("f", "d", "i", "s", "b"):
        scale = {"f": None, "d": None, "i": "i", "s": "s", "b": "b"}[t]

        def nf(x, y, z, _s=scale):
            _set_normal(*_norm_int(_s, (x, y, z)))

        def nfv(v, _s=scale):
            a = np.asarray(v).reshape(-1)
            if a.size < 3:
                raise ValueError(f"glNormal3v: expected 3 values, got {a.size}")
            _set_normal(*_norm_int(_s, a[:3]))
        for fn, nm in ((nf, f"glNormal3{t}"), (nfv, f"glNormal3{t}v")):
            fn.__name__ = nm
            fn.__doc__ = "Set the current normal (object coordinates)."
            g[nm] = fn
            __all__.append(nm)
    for n in (3, 4):
        for t in ("f", "d", "b", "s", "i", "ub", "us", "ui"):
            def cf(*a, _n=n, _t=t):
                if len(a) != _n:
                    raise TypeError(f"glColor{_n}: expected {_n} components, got {len(a)}")
                c = _color_conv(_t, a)
                _set_color(*(list(c) + [1.0] * (4 - _n)))

            def cfv(v, _n=n, _t=t):
                a = np.asarray(v).reshape(-1)
                if a.size < _n:
                    raise ValueError(f"glColor{_n}v: expected {_n} components, got {a.size}")
                c = _color_conv(_t, a[:_n])
                _set_color(*(list(c) + [1.0] * (4 - _n)))
            for fn, nm in ((cf, f"glColor{n}{t}"), (cfv, f"glColor{n}{t}v")):
                fn.__name__ = nm
                fn.__doc__ = "Set the current colour (unclamped until rasterization)."
                g[nm] = fn
                __all__.append(nm)


def _norm_int(kind, v):
    v = np.asarray(v, np.float64)
    if kind is None:
        return v
    bits = {"b": 8, "s": 16, "i": 32}[kind]
    return (2.0 * v + 1.0) / (2.0 ** bits - 1.0)


def _color_conv(t, a):
    a = np.asarray(a, np.float64)
    if t in ("f", "d"):
        return a
    if t == "ub":
        return a / 255.0
    if t == "us":
        return a / 65535.0
    if t == "ui":
        return a / 4294967295.0
    bits = {"b": 8, "s": 16, "i": 32}[t]
    return (2.0 * a + 1.0) / (2.0 ** bits - 1.0)


_make_vertex_functions()
__all__ += ["glBegin", "glEnd"]
_ALLOWED_IN_BEGIN.update(["glBegin", "glEnd"])


def glTexCoord2f(*args):
    """Accepted and ignored: texturing is outside shadelab.gl's scope."""


for _n in ("glTexCoord1f", "glTexCoord2f", "glTexCoord3f", "glTexCoord4f", "glTexCoord2d",
           "glTexCoord2fv", "glTexCoord2dv", "glTexCoord2i", "glEdgeFlag", "glEdgeFlagv"):
    globals()[_n] = glTexCoord2f
    __all__.append(_n)


# ======================================================================================
# lights
# ======================================================================================

_LIGHT_VEC = {GL_AMBIENT: 4, GL_DIFFUSE: 4, GL_SPECULAR: 4, GL_POSITION: 4, GL_SPOT_DIRECTION: 3}
_LIGHT_SCALAR = (GL_SPOT_EXPONENT, GL_SPOT_CUTOFF, GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                 GL_QUADRATIC_ATTENUATION)


def _light(ctx, light, pname, values):
    if light not in _LIGHTS:
        raise GLError(GL_INVALID_ENUM)
    L = ctx.lights[light - GL_LIGHT0]
    if pname in _LIGHT_VEC:
        v = np.asarray(values, np.float64).reshape(-1)[:_LIGHT_VEC[pname]].astype(f32)
        if pname == GL_POSITION:
            new = mx.transform_point(ctx.modelview, v)
        elif pname == GL_SPOT_DIRECTION:
            new = mx.transform_direction(ctx.modelview, v)
        else:
            new = v
        ctx._state_change()
        setattr(L, {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular",
                    GL_POSITION: "position", GL_SPOT_DIRECTION: "spot_direction"}[pname], new)
        return
    if pname not in _LIGHT_SCALAR:
        raise GLError(GL_INVALID_ENUM)
    x = f32(np.asarray(values, np.float64).reshape(-1)[0])
    if pname == GL_SPOT_EXPONENT:
        if not 0.0 <= x <= MAX_SPOT_EXPONENT:
            raise GLError(GL_INVALID_VALUE)
        ctx._state_change()
        L.spot_exponent = x
    elif pname == GL_SPOT_CUTOFF:
        if not ((0.0 <= x <= 90.0) or x == 180.0):
            raise GLError(GL_INVALID_VALUE)
        ctx._state_change()
        L.spot_cutoff = x
    else:
        if not x >= 0.0:
            raise GLError(GL_INVALID_VALUE)
        ctx._state_change()
        setattr(L, {GL_CONSTANT_ATTENUATION: "constant", GL_LINEAR_ATTENUATION: "linear",
                    GL_QUADRATIC_ATTENUATION: "quadratic"}[pname], x)


def _vec_len(pname, values, n):
    a = np.asarray(values, np.float64).reshape(-1)
    if a.size < n:
        raise ValueError(f"expected {n} values for pname {pname:#x}, got {a.size}")
    return a


@gl()
def glLightfv(ctx, light, pname, params):
    """Set a light parameter. Colours (GL_AMBIENT/DIFFUSE/SPECULAR) take 4 values;
    GL_POSITION (x, y, z, w) is moved to eye space by the current modelview (w = 0:
    a directional light towards (x, y, z)); GL_SPOT_DIRECTION by its upper 3x3;
    GL_SPOT_EXPONENT in [0, 128], GL_SPOT_CUTOFF in [0, 90] or 180, attenuations >= 0."""
    pname = int(pname)
    n = _LIGHT_VEC.get(pname, 1)
    _light(ctx, int(light), pname, _vec_len(pname, params, n))


@gl()
def glLightf(ctx, light, pname, param):
    """Set a single-valued light parameter (spot exponent/cutoff, attenuations)."""
    pname = int(pname)
    if pname not in _LIGHT_SCALAR:
        raise GLError(GL_INVALID_ENUM)
    _light(ctx, int(light), pname, [float(param)])


@gl()
def glLighti(ctx, light, pname, param):
    pname = int(pname)
    if pname not in _LIGHT_SCALAR:
        raise GLError(GL_INVALID_ENUM)
    _light(ctx, int(light), pname, [float(param)])


@gl()
def glLightiv(ctx, light, pname, params):
    pname = int(pname)
    n = _LIGHT_VEC.get(pname, 1)
    a = _vec_len(pname, params, n)
    if pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR):
        a = _int_color(a[:4])
    _light(ctx, int(light), pname, a)


@gl(compiled=False)
def glGetLightfv(ctx, light, pname):
    """A light parameter as OpenGL stores it (positions and directions in eye space)."""
    light, pname = int(light), int(pname)
    if light not in _LIGHTS:
        raise GLError(GL_INVALID_ENUM)
    L = ctx.lights[light - GL_LIGHT0]
    table = {GL_AMBIENT: L.ambient, GL_DIFFUSE: L.diffuse, GL_SPECULAR: L.specular,
             GL_POSITION: L.position, GL_SPOT_DIRECTION: L.spot_direction,
             GL_SPOT_EXPONENT: L.spot_exponent, GL_SPOT_CUTOFF: L.spot_cutoff,
             GL_CONSTANT_ATTENUATION: L.constant, GL_LINEAR_ATTENUATION: L.linear,
             GL_QUADRATIC_ATTENUATION: L.quadratic}
    if pname not in table:
        raise GLError(GL_INVALID_ENUM)
    v = table[pname]
    return v.copy() if isinstance(v, np.ndarray) else f32(v)


@gl(compiled=False)
def glGetLightiv(ctx, light, pname):
    v = glGetLightfv.__wrapped__(ctx, light, pname)
    if int(pname) in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR):
        return _float_to_int_color(v)
    return np.rint(np.asarray(v, np.float64)).astype(np.int32) if isinstance(v, np.ndarray) \
        else np.int32(round(float(v)))


def _float_to_int_color(v):
    v = np.asarray(v, np.float64)
    return np.clip(np.trunc(v * 2147483647.0), -2147483648, 2147483647).astype(np.int32)


# ======================================================================================
# materials
# ======================================================================================

_MAT_VEC = {GL_AMBIENT: 4, GL_DIFFUSE: 4, GL_SPECULAR: 4, GL_EMISSION: 4,
            GL_AMBIENT_AND_DIFFUSE: 4, GL_SHININESS: 1, GL_COLOR_INDEXES: 3}
_FACES = {GL_FRONT: (0,), GL_BACK: (1,), GL_FRONT_AND_BACK: (0, 1)}


def _check_material(face, pname, vals):
    if face not in _FACES or pname not in _MAT_VEC:
        raise GLError(GL_INVALID_ENUM)
    if pname == GL_SHININESS and not 0.0 <= f32(vals[0]) <= MAX_SHININESS:
        raise GLError(GL_INVALID_VALUE)


def _apply_material(ctx, face, pname, vals):
    vals = np.asarray(vals, np.float64).reshape(-1)
    for f in _FACES[face]:
        m = ctx.material[f]
        if pname == GL_SHININESS:
            m.shininess = f32(vals[0])
        elif pname == GL_AMBIENT_AND_DIFFUSE:
            m.ambient = vals[:4].astype(f32)
            m.diffuse = vals[:4].astype(f32)
        elif pname == GL_COLOR_INDEXES:
            pass
        else:
            setattr(m, {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular",
                        GL_EMISSION: "emission"}[pname], vals[:4].astype(f32))
    ctx._material_changed()


Context._apply_material = _apply_material


def _material(face, pname, vals):
    ctx = _ctx()
    face, pname = int(face), int(pname)
    try:
        _check_material(face, pname, vals)
    except GLError as e:
        if ctx.compiling is None or ctx.compiling[1] == GL_COMPILE_AND_EXECUTE:
            ctx.set_error(e.code)
        return
    b = ctx.builder
    if b is not None:
        b.mat_events.append((len(b.v), face, pname, np.asarray(vals, np.float64).copy()))
        return
    if ctx.compiling is not None:
        ctx.compiling[2].ops.append(("call", "glMaterialfv", (face, pname, vals), {}))
        if ctx.compiling[1] == GL_COMPILE:
            return
    ctx.bump()
    _apply_material(ctx, face, pname, vals)


def glMaterialfv(face, pname, params):
    """Set a material parameter of GL_FRONT, GL_BACK or GL_FRONT_AND_BACK: GL_AMBIENT,
    GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE (4 values each) or
    GL_SHININESS (one value in [0, 128]). Allowed between glBegin and glEnd."""
    pname = int(pname)
    _material(face, pname, _vec_len(pname, params, _MAT_VEC.get(pname, 1)))


def glMaterialf(face, pname, param):
    """Set GL_SHININESS (the only single-valued material parameter)."""
    if int(pname) != GL_SHININESS:
        ctx = _ctx()
        ctx.set_error(GL_INVALID_ENUM)
        return
    _material(face, pname, [float(param)])


def glMateriali(face, pname, param):
    glMaterialf(face, pname, float(param))


def glMaterialiv(face, pname, params):
    pname = int(pname)
    a = _vec_len(pname, params, _MAT_VEC.get(pname, 1))
    if pname in (GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE):
        a = _int_color(a[:4])
    _material(face, pname, a)


for _f in (glMaterialfv, glMaterialf, glMateriali, glMaterialiv):
    __all__.append(_f.__name__)
    _ALLOWED_IN_BEGIN.add(_f.__name__)


@gl(compiled=False)
def glGetMaterialfv(ctx, face, pname):
    """A material parameter of GL_FRONT or GL_BACK."""
    face, pname = int(face), int(pname)
    if face not in (GL_FRONT, GL_BACK):
        raise GLError(GL_INVALID_ENUM)
    m = ctx.material[0 if face == GL_FRONT else 1]
    table = {GL_AMBIENT: m.ambient, GL_DIFFUSE: m.diffuse, GL_SPECULAR: m.specular,
             GL_EMISSION: m.emission, GL_SHININESS: m.shininess,
             GL_COLOR_INDEXES: np.array([0, 1, 1], f32)}
    if pname not in table:
        raise GLError(GL_INVALID_ENUM)
    v = table[pname]
    return v.copy() if isinstance(v, np.ndarray) else f32(v)


@gl(compiled=False)
def glGetMaterialiv(ctx, face, pname):
    v = glGetMaterialfv.__wrapped__(ctx, face, pname)
    if int(pname) == GL_SHININESS:
        return np.int32(round(float(v)))
    return _float_to_int_color(v)


@gl()
def glColorMaterial(ctx, face, mode):
    """Which material parameters follow the current colour while GL_COLOR_MATERIAL is on."""
    face, mode = int(face), int(mode)
    if face not in _FACES or mode not in (GL_AMBIENT, GL_DIFFUSE, GL_AMBIENT_AND_DIFFUSE,
                                          GL_SPECULAR, GL_EMISSION):
        raise GLError(GL_INVALID_ENUM)
    ctx._state_change()
    ctx.rs.color_material_face, ctx.rs.color_material_mode = face, mode
    ctx._track_color_material()


# ======================================================================================
# light model, shading, fog, rasterization state
# ======================================================================================

def _light_model(ctx, pname, vals):
    lm = ctx.light_model
    if pname == GL_LIGHT_MODEL_AMBIENT:
        ctx._state_change()
        lm.ambient = np.asarray(vals, np.float64)[:4].astype(f32)
    elif pname == GL_LIGHT_MODEL_TWO_SIDE:
        ctx._state_change()
        lm.two_side = bool(vals[0] != 0)
    elif pname == GL_LIGHT_MODEL_LOCAL_VIEWER:
        ctx._state_change()
        lm.local_viewer = bool(vals[0] != 0)
    elif pname == GL_LIGHT_MODEL_COLOR_CONTROL:
        v = int(vals[0])
        if v not in (GL_SINGLE_COLOR, GL_SEPARATE_SPECULAR_COLOR):
            raise GLError(GL_INVALID_ENUM)
        ctx._state_change()
        lm.color_control = v
    else:
        raise GLError(GL_INVALID_ENUM)


@gl()
def glLightModelfv(ctx, pname, params):
    """GL_LIGHT_MODEL_AMBIENT (4 values), _TWO_SIDE, _LOCAL_VIEWER, _COLOR_CONTROL."""
    pname = int(pname)
    n = 4 if pname == GL_LIGHT_MODEL_AMBIENT else 1
    _light_model(ctx, pname, _vec_len(pname, params, n))


@gl()
def glLightModelf(ctx, pname, param):
    pname = int(pname)
    if pname == GL_LIGHT_MODEL_AMBIENT:
        raise GLError(GL_INVALID_ENUM)
    _light_model(ctx, pname, [param])


@gl()
def glLightModeli(ctx, pname, param):
    pname = int(pname)
    if pname == GL_LIGHT_MODEL_AMBIENT:
        raise GLError(GL_INVALID_ENUM)
    _light_model(ctx, pname, [param])


@gl()
def glLightModeliv(ctx, pname, params):
    pname = int(pname)
    n = 4 if pname == GL_LIGHT_MODEL_AMBIENT else 1
    a = _vec_len(pname, params, n)
    if pname == GL_LIGHT_MODEL_AMBIENT:
        a = _int_color(a[:4])
    _light_model(ctx, pname, a)


@gl(flush=True)
def glShadeModel(ctx, mode):
    """GL_FLAT (one colour per primitive, its provoking vertex's), GL_SMOOTH (Gouraud) or
    GL_PHONG_WIN (0x80EA: the lighting equation at every pixel with the interpolated,
    renormalised eye-space normal and position)."""
    _enum_check(int(mode), (GL_FLAT, GL_SMOOTH, GL_PHONG_WIN))
    ctx.rs.shade_model = int(mode)


def _fog(ctx, pname, vals):
    f = ctx.fog
    if pname == GL_FOG_MODE:
        v = int(vals[0])
        if v not in (GL_LINEAR, GL_EXP, GL_EXP2):
            raise GLError(GL_INVALID_ENUM)
        ctx._state_change()
        f.mode = v
    elif pname == GL_FOG_DENSITY:
        if not float(vals[0]) >= 0.0:
            raise GLError(GL_INVALID_VALUE)
        ctx._state_change()
        f.density = f32(vals[0])
    elif pname == GL_FOG_START:
        ctx._state_change()
        f.start = f32(vals[0])
    elif pname == GL_FOG_END:
        ctx._state_change()
        f.end = f32(vals[0])
    elif pname == GL_FOG_COLOR:
        ctx._state_change()
        f.color = np.asarray(vals, np.float64)[:4].astype(f32)
    elif pname == GL_FOG_INDEX:
        f.index = f32(vals[0])
    elif pname == GL_FOG_COORDINATE_SOURCE:
        if int(vals[0]) == GL_FOG_COORDINATE:
            raise NotImplementedError("glFog(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE): "
                                      "fog coordinates are not supported")
        if int(vals[0]) != GL_FRAGMENT_DEPTH:
            raise GLError(GL_INVALID_ENUM)
    else:
        raise GLError(GL_INVALID_ENUM)


@gl()
def glFogf(ctx, pname, param):
    """GL_FOG_MODE (GL_LINEAR, GL_EXP, GL_EXP2), GL_FOG_DENSITY (>= 0), GL_FOG_START, GL_FOG_END."""
    pname = int(pname)
    if pname == GL_FOG_COLOR:
        raise GLError(GL_INVALID_ENUM)
    _fog(ctx, pname, [param])


@gl()
def glFogi(ctx, pname, param):
    pname = int(pname)
    if pname == GL_FOG_COLOR:
        raise GLError(GL_INVALID_ENUM)
    _fog(ctx, pname, [param])


@gl()
def glFogfv(ctx, pname, params):
    pname = int(pname)
    _fog(ctx, pname, _vec_len(pname, params, 4 if pname == GL_FOG_COLOR else 1))


@gl()
def glFogiv(ctx, pname, params):
    pname = int(pname)
    a = _vec_len(pname, params, 4 if pname == GL_FOG_COLOR else 1)
    if pname == GL_FOG_COLOR:
        a = _int_color(a[:4])
    _fog(ctx, pname, a)


@gl(flush=True)
def glFrontFace(ctx, mode):
    """Which winding in window coordinates is front-facing: GL_CCW (default) or GL_CW."""
    _enum_check(int(mode), (GL_CW, GL_CCW))
    ctx.rs.front_face = int(mode)


@gl(flush=True)
def glCullFace(ctx, mode):
    """Which faces GL_CULL_FACE removes: GL_BACK (default), GL_FRONT or GL_FRONT_AND_BACK."""
    _enum_check(int(mode), (GL_FRONT, GL_BACK, GL_FRONT_AND_BACK))
    ctx.rs.cull_face_mode = int(mode)


@gl(flush=True)
def glDepthFunc(ctx, func):
    """The depth comparison: GL_NEVER, GL_LESS (default), GL_EQUAL, GL_LEQUAL, GL_GREATER,
    GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS."""
    _enum_check(int(func), tuple(range(GL_NEVER, GL_ALWAYS + 1)))
    ctx.rs.depth_func = int(func)


@gl(flush=True)
def glDepthMask(ctx, flag):
    ctx.rs.depth_mask = bool(flag)


@gl()
def glHint(ctx, target, mode):
    """Accepted; hints do not change shadelab's output."""


@gl()
def glPolygonMode(ctx, face, mode):
    """Only GL_FILL is supported."""
    if int(mode) != 0x1B02:
        raise NotImplementedError("glPolygonMode: only GL_FILL is supported (lines and points "
                                  "are outside shadelab.gl's scope)")


@gl()
def glColorMask(ctx, r, g, b, a):
    if not (r and g and b and a):
        raise NotImplementedError("glColorMask: masking colour channels is not supported")


for _n in ("glLineWidth", "glPointSize", "glBlendFunc", "glAlphaFunc", "glPolygonOffset",
           "glTexEnvf", "glTexEnvi", "glTexParameteri", "glTexParameterf"):
    def _accept(*a, _n=_n):
        """Accepted: state that only matters for features outside shadelab's scope, which
        cannot be enabled here."""
    _accept.__name__ = _n
    globals()[_n] = _accept
    __all__.append(_n)


# ======================================================================================
# vertex arrays and buffer objects
# ======================================================================================

_CLIENT_ARRAYS = (GL_VERTEX_ARRAY, GL_NORMAL_ARRAY, GL_COLOR_ARRAY)


@gl(compiled=False)
def glEnableClientState(ctx, array):
    """Enable GL_VERTEX_ARRAY, GL_NORMAL_ARRAY or GL_COLOR_ARRAY."""
    a = int(array)
    if a not in _CLIENT_ARRAYS:
        if a in (0x8078, 0x8077, 0x8079):     # texcoord, index, edge flag arrays
            return
        raise GLError(GL_INVALID_ENUM)
    ctx.arrays[a].enabled = True


@gl(compiled=False)
def glDisableClientState(ctx, array):
    a = int(array)
    if a not in _CLIENT_ARRAYS:
        if a in (0x8078, 0x8077, 0x8079):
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
        a.data = pointer if isinstance(pointer, np.ndarray) else np.asarray(pointer,
                                                                          _TYPES[int(type_)])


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
             tuple(_TYPES))


glVertexPointerf = lambda p: glVertexPointer(np.asarray(p).shape[-1], GL_FLOAT, 0,  # noqa: E731
                                             np.asarray(p, np.float32))
glNormalPointerf = lambda p: glNormalPointer(GL_FLOAT, 0, np.asarray(p, np.float32))  # noqa: E731
glColorPointerf = lambda p: glColorPointer(np.asarray(p).shape[-1], GL_FLOAT, 0,  # noqa: E731
                                           np.asarray(p, np.float32))
__all__ += ["glVertexPointerf", "glNormalPointerf", "glColorPointerf"]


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


def _fetch(ctx, a, first, count):
    """``count`` elements of client array ``a`` from ``first``: (count, size) float32."""
    dt = np.dtype(_TYPES[a.type])
    item = dt.itemsize * a.size
    stride = a.stride or item
    if a.buffer:
        raw = ctx.buffers[a.buffer].data
        base = a.data
    else:
        arr = np.ascontiguousarray(a.data)
        raw = arr.view(np.uint8).reshape(-1)
        base = 0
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
        return vals.astype(f32)
    if type_ in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
        return (vals.astype(np.float64) / np.iinfo(_TYPES[type_]).max).astype(f32)
    bits = np.dtype(_TYPES[type_]).itemsize * 8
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
    q02 = None
    if indices is None:
        faces, prov = decompose(mode, n)
        if mode == GL_QUADS and ctx.compiling is None:
            q02 = decompose(mode, n, True)[0]
    else:
        lf, lp = decompose(mode, len(indices))
        faces, prov = indices[lf], indices[lp]
    return Prim(V, N, C, faces.astype(np.int64), prov.astype(np.int64), n_inh, c_inh,
                quads02=q02, CV=np.full(n, bool(ca.enabled)))


def _check_mode(mode):
    mode = int(mode)
    if mode not in TRIANGLE_MODES:
        if 0 <= mode <= 3:
            raise NotImplementedError("points and lines are outside shadelab.gl's scope")
        raise GLError(GL_INVALID_ENUM)
    return mode


@gl()
def glDrawArrays(ctx, mode, first, count):
    """Draw ``count`` vertices of the enabled arrays from ``first`` as one primitive."""
    mode, first, count = _check_mode(mode), int(first), int(count)
    if count < 0:
        raise GLError(GL_INVALID_VALUE)
    p = _array_prim(ctx, mode, first, count)
    if p is not None:
        ctx._execute(p)


@gl()
def glDrawElements(ctx, mode, count, type, indices):
    """Draw the vertices ``indices`` (GL_UNSIGNED_BYTE/SHORT/INT; an array, or a byte offset
    into the bound GL_ELEMENT_ARRAY_BUFFER) as one primitive."""
    mode, count = _check_mode(mode), int(count)
    if count < 0:
        raise GLError(GL_INVALID_VALUE)
    type = int(type)
    if type not in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
        raise GLError(GL_INVALID_ENUM)
    dt = _TYPES[type]
    if ctx.element_buffer:
        raw = ctx.buffers[ctx.element_buffer].data
        off = _offset(indices)
        idx = np.frombuffer(raw[off:off + count * np.dtype(dt).itemsize].tobytes(), dt)
    else:
        idx = np.asarray(indices).reshape(-1)
        if idx.dtype != dt:
            idx = idx.astype(dt)
        idx = idx[:count]
    idx = idx.astype(np.int64)
    if len(idx) == 0:
        return
    hi = int(idx.max()) + 1
    p = _array_prim(ctx, mode, 0, hi, idx)
    if p is not None:
        ctx._execute(p)


@gl()
def glDrawRangeElements(ctx, mode, start, end, count, type, indices):
    glDrawElements.__wrapped__(ctx, mode, count, type, indices)


# Inside glNewList the array functions must compile the dereferenced data (not the call)
def _compiling_array_call(fn, build):
    def wrapper(*args):
        ctx = _ctx()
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
            ctx._emit(p)
        return None
    wrapper.__name__ = fn.__name__
    wrapper.__doc__ = fn.__doc__
    wrapper.__wrapped__ = fn.__wrapped__
    return wrapper


def _build_arrays(ctx, mode, first, count):
    mode, first, count = _check_mode(mode), int(first), int(count)
    if count < 0:
        raise GLError(GL_INVALID_VALUE)
    return _array_prim(ctx, mode, first, count)


def _build_elements(ctx, mode, count, type, indices):
    mode, count, type = _check_mode(mode), int(count), int(type)
    if type not in (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_UNSIGNED_INT):
        raise GLError(GL_INVALID_ENUM)
    idx = np.asarray(indices).reshape(-1)[:count].astype(np.int64) if not ctx.element_buffer \
        else np.frombuffer(ctx.buffers[ctx.element_buffer].data[_offset(indices):].tobytes()[
            :count * np.dtype(_TYPES[type]).itemsize], _TYPES[type]).astype(np.int64)
    if len(idx) == 0:
        return None
    return _array_prim(ctx, mode, 0, int(idx.max()) + 1, idx)


glDrawArrays = _compiling_array_call(glDrawArrays, _build_arrays)
glDrawElements = _compiling_array_call(glDrawElements, _build_elements)


# ======================================================================================
# display lists
# ======================================================================================

@gl(compiled=False, default=0)
def glGenLists(ctx, range):
    """``range`` consecutive unused list names; returns the first (0 for range 0)."""
    range = int(range)
    if range < 0:
        raise GLError(GL_INVALID_VALUE)
    if range == 0:
        return 0
    first = 1
    while any(i in ctx.lists for i in builtins_range(first, first + range)):
        first += 1
    for i in builtins_range(first, first + range):
        ctx.lists[i] = DisplayList()
    return first


builtins_range = range


@gl(compiled=False)
def glNewList(ctx, list, mode):
    """Start compiling list ``list`` (GL_COMPILE, or GL_COMPILE_AND_EXECUTE to draw as well)."""
    list, mode = int(list), int(mode)
    if ctx.compiling is not None:
        raise GLError(GL_INVALID_OPERATION)
    if list == 0:
        raise GLError(GL_INVALID_VALUE)
    if mode not in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
        raise GLError(GL_INVALID_ENUM)
    ctx.compiling = (list, mode, DisplayList())


@gl(compiled=False)
def glEndList(ctx):
    if ctx.compiling is None:
        raise GLError(GL_INVALID_OPERATION)
    list, _, dl = ctx.compiling
    ctx.compiling = None
    dl.finish()
    ctx.lists[list] = dl


def _call_list(ctx, n):
    dl = ctx.lists.get(int(n))
    if dl is None or not dl.ops:
        return
    ctx.bump()
    if ctx.list_depth >= MAX_LIST_NESTING:
        return
    ctx.list_depth += 1
    try:
        for op in dl.ops:
            if op[0] == "prim":
                ctx._run_prim(op[1])
            else:
                globals()[op[1]](*op[2], **op[3])
    finally:
        ctx.list_depth -= 1


def glCallList(list):
    """Execute display list ``list`` (allowed between glBegin and glEnd)."""
    ctx = _ctx()
    if ctx.compiling is not None:
        ctx.compiling[2].ops.append(("call", "glCallList", (list,), {}))
        if ctx.compiling[1] == GL_COMPILE:
            return
    if ctx.builder is not None:
        # a list called inside glBegin/glEnd may only hold vertex attribute commands
        saved = ctx.builder
        _call_list(ctx, list)
        ctx.builder = saved
        return
    _call_list(ctx, list)


def glCallLists(n, type, lists):
    ctx = _ctx()
    arr = np.asarray(lists).reshape(-1)[:int(n)]
    for k in arr:
        glCallList(int(k) + ctx.list_base)


Context.list_base = 0


@gl()
def glListBase(ctx, base):
    ctx.list_base = int(base)


@gl(compiled=False)
def glDeleteLists(ctx, list, range):
    if int(range) < 0:
        raise GLError(GL_INVALID_VALUE)
    for i in builtins_range(int(list), int(list) + int(range)):
        ctx.lists.pop(i, None)


@gl(compiled=False, default=False)
def glIsList(ctx, list):
    return int(list) in ctx.lists


__all__ += ["glCallList", "glCallLists"]
_ALLOWED_IN_BEGIN.update(["glCallList", "glCallLists"])


# ======================================================================================
# queries
# ======================================================================================

_COLORISH = {GL_CURRENT_COLOR, GL_COLOR_CLEAR_VALUE, GL_LIGHT_MODEL_AMBIENT, GL_FOG_COLOR,
             GL_DEPTH_RANGE, GL_DEPTH_CLEAR_VALUE, GL_CURRENT_NORMAL}


def _query(ctx, pname):
    """The value of a state variable: a number or a tuple/array (float data)."""
    p = int(pname)
    rs, lm, fog = ctx.rs, ctx.light_model, ctx.fog
    if p in ctx.enabled:
        return float(ctx.enabled[p])
    if p in ctx.arrays:
        return float(ctx.arrays[p].enabled)
    table = {
        GL_MAX_LIGHTS: MAX_LIGHTS, GL_MAX_MODELVIEW_STACK_DEPTH: ctx.stack_limits[GL_MODELVIEW],
        GL_MAX_PROJECTION_STACK_DEPTH: ctx.stack_limits[GL_PROJECTION],
        GL_MAX_TEXTURE_STACK_DEPTH: ctx.stack_limits[GL_TEXTURE],
        GL_MAX_LIST_NESTING: MAX_LIST_NESTING, GL_MAX_ATTRIB_STACK_DEPTH: 16,
        GL_MAX_CLIP_PLANES: 8, GL_SUBPIXEL_BITS: 8,
        GL_MAX_VIEWPORT_DIMS: (MAX_VIEWPORT_DIMS, MAX_VIEWPORT_DIMS),
        GL_RED_BITS: 8, GL_GREEN_BITS: 8, GL_BLUE_BITS: 8, GL_ALPHA_BITS: 8, GL_DEPTH_BITS: 24,
        GL_STENCIL_BITS: 0, GL_DOUBLEBUFFER: 0, GL_RGBA_MODE: 1, GL_INDEX_MODE: 0,
        GL_MATRIX_MODE: ctx.matrix_mode,
        GL_MODELVIEW_STACK_DEPTH: len(ctx.stacks[GL_MODELVIEW]),
        GL_PROJECTION_STACK_DEPTH: len(ctx.stacks[GL_PROJECTION]),
        GL_TEXTURE_STACK_DEPTH: len(ctx.stacks[GL_TEXTURE]),
        GL_VIEWPORT: rs.viewport, GL_SCISSOR_BOX: rs.scissor,
        GL_DEPTH_RANGE: rs.depth_range, GL_DEPTH_FUNC: rs.depth_func,
        GL_DEPTH_WRITEMASK: float(rs.depth_mask), GL_DEPTH_CLEAR_VALUE: rs.clear_depth,
        GL_COLOR_CLEAR_VALUE: tuple(rs.clear_color), GL_SHADE_MODEL: rs.shade_model,
        GL_FRONT_FACE: rs.front_face, GL_CULL_FACE_MODE: rs.cull_face_mode,
        GL_COLOR_MATERIAL_FACE: rs.color_material_face,
        GL_COLOR_MATERIAL_PARAMETER: rs.color_material_mode,
        GL_LIGHT_MODEL_AMBIENT: tuple(lm.ambient), GL_LIGHT_MODEL_TWO_SIDE: float(lm.two_side),
        GL_LIGHT_MODEL_LOCAL_VIEWER: float(lm.local_viewer),
        GL_LIGHT_MODEL_COLOR_CONTROL: lm.color_control,
        GL_FOG_MODE: fog.mode, GL_FOG_DENSITY: fog.density, GL_FOG_START: fog.start,
        GL_FOG_END: fog.end, GL_FOG_COLOR: tuple(fog.color), GL_FOG_INDEX: fog.index,
        GL_CURRENT_COLOR: tuple(ctx.current_color), GL_CURRENT_NORMAL: tuple(ctx.current_normal),
        GL_LIST_INDEX: ctx.compiling[0] if ctx.compiling else 0,
        GL_LIST_MODE: ctx.compiling[1] if ctx.compiling else 0,
        GL_LIST_BASE: ctx.list_base,
        GL_VERTEX_ARRAY_SIZE: ctx.arrays[GL_VERTEX_ARRAY].size,
        GL_VERTEX_ARRAY_TYPE: ctx.arrays[GL_VERTEX_ARRAY].type,
        GL_VERTEX_ARRAY_STRIDE: ctx.arrays[GL_VERTEX_ARRAY].stride,
        GL_NORMAL_ARRAY_TYPE: ctx.arrays[GL_NORMAL_ARRAY].type,
        GL_NORMAL_ARRAY_STRIDE: ctx.arrays[GL_NORMAL_ARRAY].stride,
        GL_COLOR_ARRAY_SIZE: ctx.arrays[GL_COLOR_ARRAY].size,
        GL_COLOR_ARRAY_TYPE: ctx.arrays[GL_COLOR_ARRAY].type,
        GL_COLOR_ARRAY_STRIDE: ctx.arrays[GL_COLOR_ARRAY].stride,
        GL_RENDER_MODE: 0x1C00, GL_PACK_ALIGNMENT: 4, GL_UNPACK_ALIGNMENT: 4,
        GL_MAX_ELEMENTS_VERTICES: 3000, GL_MAX_ELEMENTS_INDICES: 3000,
    }
    if p in (GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX):
        mode = {GL_MODELVIEW_MATRIX: GL_MODELVIEW, GL_PROJECTION_MATRIX: GL_PROJECTION,
                GL_TEXTURE_MATRIX: GL_TEXTURE}[p]
        return ctx.stacks[mode][-1].T.copy()           # column-major, as OpenGL returns it
    if p not in table:
        raise GLError(GL_INVALID_ENUM)
    return table[p]


def _shape(v, dtype):
    if isinstance(v, np.ndarray):
        return v.astype(dtype)
    if isinstance(v, tuple):
        return np.array(v, np.float64).astype(dtype)
    return dtype(v)


@gl(compiled=False)
def glGetFloatv(ctx, pname):
    """A state value as float32 (scalar or array; matrices (4, 4) column-major)."""
    return _shape(_query(ctx, pname), np.float32)


@gl(compiled=False)
def glGetDoublev(ctx, pname):
    return _shape(_query(ctx, pname), np.float64)


@gl(compiled=False)
def glGetIntegerv(ctx, pname):
    """A state value as int32; colours map [-1, 1] to the whole int range, as OpenGL."""
    v = _query(ctx, pname)
    if int(pname) in _COLORISH:
        return _float_to_int_color(np.asarray(v, np.float64)) if isinstance(v, tuple) else \
            np.int32(_float_to_int_color(np.array([v]))[0])
    if isinstance(v, (tuple, np.ndarray)):
        return np.rint(np.asarray(v, np.float64)).astype(np.int32)
    return np.int32(round(float(v)))


@gl(compiled=False)
def glGetBooleanv(ctx, pname):
    v = _query(ctx, pname)
    if isinstance(v, (tuple, np.ndarray)):
        return (np.asarray(v, np.float64) != 0).astype(np.uint8)
    return np.uint8(float(v) != 0)


glGetInteger = glGetIntegerv
glGetFloat = glGetFloatv
glGetBoolean = glGetBooleanv
glGetDouble = glGetDoublev
__all__ += ["glGetInteger", "glGetFloat", "glGetBoolean", "glGetDouble"]


@gl(compiled=False)
def glGetString(ctx, name):
    """GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS (bytes, as PyOpenGL returns)."""
    from .. import __version__ as v
    table = {GL_VENDOR: b"shadelab", GL_RENDERER: b"shadelab.gl (NumPy/Numba rasterizer)",
             GL_VERSION: f"2.1 shadelab {v}".encode(),
             GL_EXTENSIONS: b"GL_WIN_phong_shading GL_EXT_separate_specular_color "
                            b"GL_EXT_rescale_normal"}
    n = int(name)
    if n not in table:
        raise GLError(GL_INVALID_ENUM)
    return table[n]


# ======================================================================================
# GLU quadrics and GLUT solids
# ======================================================================================

def _emit_batches(batches):
    """Draw GLU/GLUT batches through the same path as glBegin/glEnd or glDrawElements."""
    ctx = _ctx()
    if ctx.builder is not None:
        ctx.set_error(GL_INVALID_OPERATION)
        return
    for b in batches:
        n = len(b.positions)
        V = np.ones((n, 4), f32)
        V[:, :3] = b.positions
        if b.indices is None:
            faces, prov = decompose(b.mode, n)
        else:
            lf, lp = decompose(b.mode, len(b.indices))
            idx = b.indices.astype(np.int64)
            faces, prov = idx[lf], idx[lp]
        C = np.ones((n, 4), f32)
        if b.normals is None:
            N = np.zeros((n, 3), f32)
            p = Prim(V, N, C, faces, prov, n, n)
        elif b.normal_set is not None:
            # immediate mode (GLU): leading vertices without glNormal inherit the current one
            unset = np.flatnonzero(~b.normal_set)
            lead = int(np.argmax(b.normal_set)) if b.normal_set.any() else n
            N = np.nan_to_num(b.normals.astype(f32), nan=0.0)
            if len(unset) and unset[-1] >= lead:
                # unset after a set one cannot happen (the emitter carries the last normal)
                pass
            last_n = tuple(float(x) for x in b.normals[np.flatnonzero(b.normal_set)[-1]]) \
                if b.normal_set.any() else None
            p = Prim(V, N, C, faces, prov, lead, n, last_n, None)
        else:
            p = Prim(V, np.asarray(b.normals, f32), C, faces, prov, 0, n)
        ctx._emit(p)


class GLUquadric(shapes.Quadric):
    """The object ``gluNewQuadric`` returns."""


def gluNewQuadric():
    """A quadric object: normals GLU_SMOOTH, orientation GLU_OUTSIDE, style GLU_FILL."""
    return GLUquadric()


def gluDeleteQuadric(quad):
    """Nothing to free."""


def gluQuadricNormals(quad, normal):
    if normal not in (GLU_SMOOTH, GLU_FLAT, GLU_NONE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.normals = int(normal)


def gluQuadricOrientation(quad, orientation):
    if orientation not in (GLU_OUTSIDE, GLU_INSIDE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.orientation = int(orientation)


def gluQuadricDrawStyle(quad, draw):
    if draw not in (GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE):
        quad.error(GLU_INVALID_ENUM)
        return
    quad.draw_style = int(draw)


def gluQuadricTexture(quad, texture):
    quad.texture = bool(texture)


def gluQuadricCallback(quad, which, callback):
    if which != GLU_ERROR:
        quad.error(GLU_INVALID_ENUM)
        return
    quad.callback = callback


def _cur_normal():
    ctx = _ctx()
    return None if ctx.compiling is not None and ctx.compiling[1] == GL_COMPILE else \
        tuple(ctx.current_normal)


def gluSphere(quad, radius, slices, stacks):
    """A sphere about the z axis, as libGLU tessellates it (fans at the poles, quad strips)."""
    batches, _ = shapes.glu_sphere(quad, radius, slices, stacks, current_normal=None)
    _emit_batches(batches)


def gluCylinder(quad, base, top, height, slices, stacks):
    """An open tube along +z from radius ``base`` at z = 0 to ``top`` at z = height."""
    batches, _ = shapes.glu_cylinder(quad, base, top, height, slices, stacks, current_normal=None)
    _emit_batches(batches)


def gluDisk(quad, inner, outer, slices, loops):
    batches, _ = shapes.glu_disk(quad, inner, outer, slices, loops, current_normal=None)
    _emit_batches(batches)


def gluPartialDisk(quad, inner, outer, slices, loops, start, sweep):
    batches, _ = shapes.glu_partial_disk(quad, inner, outer, slices, loops, start, sweep,
                                         current_normal=None)
    _emit_batches(batches)


def glutSolidSphere(radius, slices, stacks):
    """freeglut's sphere about the z axis: one triangle strip per stack."""
    _emit_batches(shapes.glut_sphere(radius, slices, stacks))


def glutSolidCube(size):
    _emit_batches(shapes.glut_cube(size))


def glutSolidTorus(innerRadius, outerRadius, nsides, rings):
    _emit_batches(shapes.glut_torus(innerRadius, outerRadius, nsides, rings))


def glutSolidCone(base, height, slices, stacks):
    _emit_batches(shapes.glut_cone(base, height, slices, stacks))


def glutSolidCylinder(radius, height, slices, stacks):
    _emit_batches(shapes.glut_cylinder(radius, height, slices, stacks))


def glutSolidTeapot(size):
    """The Utah teapot, evaluated as freeglut does (y up, spout towards +x)."""
    _emit_batches(shapes.glut_teapot(size))


__all__ += ["gluNewQuadric", "gluDeleteQuadric", "gluQuadricNormals", "gluQuadricOrientation",
            "gluQuadricDrawStyle", "gluQuadricTexture", "gluQuadricCallback", "gluSphere",
            "gluCylinder", "gluDisk", "gluPartialDisk", "glutSolidSphere", "glutSolidCube",
            "glutSolidTorus", "glutSolidCone", "glutSolidCylinder", "glutSolidTeapot",
            "GLUquadric"]
