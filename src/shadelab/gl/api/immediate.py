"""Immediate mode (OpenGL 2.1 section 2.6 and 2.7): ``glBegin``/``glEnd`` and the vertex
attributes set inside or outside them (``glVertex``, ``glNormal``, ``glColor``)."""

from __future__ import annotations

import numpy as np

from ..constants import GL_INVALID_ENUM, GL_INVALID_OPERATION
from ..geometry import ALL_MODES
from .calls import current
from .values import finite_scalar, round_f32

__all__ = ["glBegin", "glEnd"]      # and the glVertex/glNormal/glColor/glTexCoord variants below

f32 = np.float32


def glBegin(mode):
    """Start a primitive: GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_TRIANGLES,
    GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP or GL_POLYGON."""
    ctx = current()
    if ctx.builder is not None:
        ctx.set_error(GL_INVALID_OPERATION)
        return
    mode = int(mode)
    if mode not in ALL_MODES:
        ctx.set_error(GL_INVALID_ENUM)
        return
    ctx.begin(mode)


def glEnd():
    """Finish the primitive begun by glBegin and draw (or compile) it."""
    ctx = current()
    if ctx.builder is None:
        ctx.set_error(GL_INVALID_OPERATION)
        return
    ctx.end()


def _set_normal(x, y, z):
    ctx = current()
    v = (round_f32(x), round_f32(y), round_f32(z))
    # inside glBegin/glEnd the normal belongs to the block (compiled with it)
    if ctx.builder is None and not ctx.compile_call("glNormal3f", v):
        return
    ctx.set_normal(v)


def _set_color(r, g, b, a):
    ctx = current()
    v = (round_f32(finite_scalar(r)), round_f32(finite_scalar(g)),
         round_f32(finite_scalar(b)), round_f32(finite_scalar(a)))
    if ctx.builder is None and not ctx.compile_call("glColor4f", v):
        return
    ctx.set_color(v)


def _vertex(x, y, z=0.0, w=1.0):
    ctx = current()
    if ctx.builder is None:
        return                      # outside glBegin/glEnd: undefined, ignored
    ctx.vertex(round_f32(x), round_f32(y), round_f32(z), round_f32(w))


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
    if t in ("f", "d"):
        return a                      # floats as they are (_set_color converts them)
    a = np.asarray(a, np.float64)
    if t == "ub":
        return a / 255.0
    if t == "us":
        return a / 65535.0
    if t == "ui":
        return a / 4294967295.0
    return _norm_int(t, a)            # signed: GL's (2c + 1) / (2^b - 1)


_make_vertex_functions()


def _set_texcoord(s, t=0.0, r=0.0, q=1.0):
    ctx = current()
    v = (round_f32(s), round_f32(t), round_f32(r), round_f32(q))
    if ctx.builder is None and not ctx.compile_call("glTexCoord4f", v):
        return
    ctx.set_texcoord(v)


def _make_texcoord_functions():
    g = globals()
    for n in (1, 2, 3, 4):
        for t in ("f", "d", "i", "s"):
            def tf(*a, _n=n):
                if len(a) != _n:
                    raise TypeError(f"glTexCoord{_n}: expected {_n} coordinates, got {len(a)}")
                _set_texcoord(*a)

            def tfv(v, _n=n):
                a = np.asarray(v, np.float64).reshape(-1)
                if a.size < _n:
                    raise ValueError(f"glTexCoord{_n}v: expected {_n} coordinates, got {a.size}")
                _set_texcoord(*a[:_n])
            for fn, nm in ((tf, f"glTexCoord{n}{t}"), (tfv, f"glTexCoord{n}{t}v")):
                fn.__name__ = nm
                fn.__doc__ = ("Set the current texture coordinates (s, t, r, q; missing ones "
                              "t = r = 0, q = 1).")
                g[nm] = fn
                __all__.append(nm)


_make_texcoord_functions()


def glEdgeFlag(flag):
    """Whether the following vertices start boundary edges (GL_TRUE, the default): an edge
    whose first vertex has the flag off is not drawn by glPolygonMode GL_LINE (nor its
    vertex by GL_POINT). Allowed between glBegin and glEnd; compiled into display lists."""
    ctx = current()
    v = bool(np.asarray(flag).reshape(-1)[0]) if np.ndim(flag) else bool(flag)
    if ctx.builder is None and not ctx.compile_call("glEdgeFlag", (v,)):
        return
    ctx.current_edge_flag = v
    if ctx.builder is not None:
        ctx.builder.edge_flag = v


def glEdgeFlagv(flag):
    """glEdgeFlag from a one-element array."""
    glEdgeFlag(np.asarray(flag).reshape(-1)[0])


__all__ += ["glEdgeFlag", "glEdgeFlagv"]


def _set_fog_coord(f):
    ctx = current()
    v = round_f32(f)
    if ctx.builder is None and not ctx.compile_call("glFogCoordf", (v,)):
        return
    ctx.set_fog_coord(v)


def _make_fog_coord_functions():
    """glFogCoord{f,d}[v] and their EXT_fog_coord names: the fog coordinate fog reads
    under ``glFog(GL_FOG_COORDINATE_SOURCE, GL_FOG_COORDINATE)`` (GL 1.4 section 3.10)."""
    g = globals()
    for t in ("f", "d"):
        def ff(coord):
            _set_fog_coord(coord)

        def ffv(v):
            a = np.asarray(v, np.float64).reshape(-1)
            if a.size < 1:
                raise ValueError("glFogCoordv: expected 1 coordinate, got 0")
            _set_fog_coord(a[0])
        for fn, base in ((ff, f"glFogCoord{t}"), (ffv, f"glFogCoord{t}v")):
            for nm in (base, base + "EXT"):
                h = (lambda f: lambda *a: f(*a))(fn)
                h.__name__ = nm
                h.__doc__ = "Set the current fog coordinate (GL_FOG_COORDINATE source)."
                g[nm] = h
                __all__.append(nm)


_make_fog_coord_functions()
