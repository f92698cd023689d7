"""The OpenGL context: state, framebuffer, errors, display lists, primitive assembly.

A :class:`Context` holds everything OpenGL calls state, and its public
methods and attributes are the operations the ``gl*`` functions of
:mod:`shadelab.gl.api` need (setting an error, changing a matrix, starting a
``glBegin`` block, recording a call into a display list...). The ``gl*``
functions themselves live in :mod:`shadelab.gl.api`, one module per section
of the specification: they check their arguments, record errors instead of
raising, refuse calls that are not allowed between ``glBegin`` and ``glEnd``
and act on the current context.

Geometry is transformed to eye space when it is submitted (with the
modelview in force then, as OpenGL does) and kept in a pending batch; the
batch is drawn in one go (``shadelab.raster.pipeline.draw``, the one
pipeline) when state that affects drawing changes, or at ``glFinish``,
``glFlush``, ``glReadPixels`` or ``glClear``.
Consecutive primitives with the same state thus cost one pass of the
rasterizer, while pixels come out as if each had been drawn on its own.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np
from numba import prange
from numpy.typing import ArrayLike

from ..lighting.packing import (ATM_COLOR, ATM_DENSITY, ATM_END, ATM_EXP, ATM_EXP2, ATM_LINEAR,
                                ATM_MODE, ATM_START, ATM_WIDTH, CM_AMBIENT, CM_AMBIENT_AND_DIFFUSE,
                                CM_DIFFUSE, CM_EMISSION, CM_NONE, CM_SPECULAR, DIRECTIONAL, G_AMB,
                                LIGHT_WIDTH, LOCAL_VIEWER, M_ALPHA, M_AMB, M_DIF, M_EMI, M_SHINE,
                                M_SPE, MATERIAL_WIDTH, MODEL_WIDTH, OVERFLOW, OVERFLOW_CLAMP, POINT,
                                SEPARATE_SPECULAR, SPEC_BLINN, SPEC_MODE, SPOT, VIEW_DIR, light_row)
from ..jit import by_size
from ..raster.kernels import (CULL_BACK, CULL_BOTH, CULL_FRONT, CULL_NONE, VisBuffer, fill_rgb,
                              fill_rows)
from . import matrix as mx
from .constants import *  # noqa: F403  (the enumerants, by their GL names)
from .constants import (GL_COMBINE, GL_ALPHA_TEST, GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_AUTO_NORMAL, GL_BACK,
                        GL_BLEND, GL_CCW, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2,
                        GL_CLIP_PLANE3, GL_CLIP_PLANE4, GL_CLIP_PLANE5, GL_COLOR_ARRAY,
                        GL_COLOR_INDEXES, GL_COLOR_LOGIC_OP, GL_COLOR_MATERIAL, GL_COLOR_SUM,
                        GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_CULL_FACE, GL_DEPTH_TEST, GL_DIFFUSE,
                        GL_DITHER, GL_EMISSION, GL_EXP, GL_EXP2, GL_FILL, GL_FLAT, GL_FLOAT, GL_FOG,
                        GL_FRAGMENT_PROGRAM_ARB, GL_FRONT, GL_FRONT_AND_BACK, GL_INDEX_LOGIC_OP,
                        GL_INVALID_ENUM, GL_LIGHT0, GL_LIGHTING, GL_LINE, GL_LINEAR,
                        GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_LOGIC_OP_MODE,
                        GL_MODELVIEW, GL_MULTISAMPLE, GL_NONE, GL_NORMALIZE, GL_NORMAL_ARRAY,
                        GL_NO_ERROR, GL_PHONG_WIN, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_FILL,
                        GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH,
                        GL_POLYGON_STIPPLE, GL_PROGRAM_POINT_SIZE, GL_PROJECTION, GL_QUADS,
                        GL_RESCALE_NORMAL, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE,
                        GL_SAMPLE_COVERAGE, GL_SCISSOR_TEST,
                        GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS, GL_SPECULAR, GL_STACK_OVERFLOW,
                        GL_STACK_UNDERFLOW, GL_STENCIL_TEST, GL_STENCIL_TEST_TWO_SIDE_EXT,
                        GL_TEXTURE, GL_TEXTURE_1D,
                        GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_Q,
                        GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_VERTEX_ARRAY,
                        GL_VERTEX_PROGRAM_ARB)
from ..raster import lines
from ..raster.pipeline import FLAT, GOURAUD, PHONG, DrawState, Geometry, draw
from ..texture import Texture, pack
from ..texture.image import pack_units
from ..texture.image import COMBINE_DEFAULT
from .texgen import TexGen, generate
from .geometry import LINE_MODES, decompose, decompose_lines, edge_flags
from .state import (MAX_CLIP_PLANES, MAX_LIGHTS, Evaluators, Fog, FragmentOps, Light,
                    LightModel, Material, PixelTransfer, Raster, RasterPos)
from ..raster import ops as _ops
from ..raster import ordered as _ord

f32 = np.float32

__all__ = ["Context", "GLError", "current_context"]

_ENV_NAMES = {GL_MODULATE: "MODULATE", GL_REPLACE: "REPLACE", GL_DECAL: "DECAL",
              GL_BLEND: "BLEND", GL_ADD: "ADD", GL_COMBINE: "COMBINE"}

MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_TEXTURE_UNITS = 4           # GL_MAX_TEXTURE_UNITS (llvmpipe's fixed function has 8)
MAX_LIST_NESTING = 64
MAX_VIEWPORT_DIMS = 16384
MAX_SPOT_EXPONENT = 128.0
MAX_SHININESS = 128.0
MAX_POINT_SIZE = 255.0          # GL_POINT_SIZE_RANGE and GL_LINE_WIDTH_RANGE are (1, these),
MAX_LINE_WIDTH = 255.0          # as llvmpipe answers

# capabilities glEnable accepts; the ones that change drawing are implemented,
# the rest either change nothing shadelab draws (line smoothing, dithering) or
# are out of its scope and refuse to be switched on (see UNSUPPORTED_CAPS).
_LIGHTS = tuple(GL_LIGHT0 + i for i in range(MAX_LIGHTS))
_CLIP_PLANES = (GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3, GL_CLIP_PLANE4,
                GL_CLIP_PLANE5)
_DRAW_CAPS = (GL_LIGHTING, GL_COLOR_MATERIAL, GL_FOG, GL_DEPTH_TEST, GL_CULL_FACE,
              GL_SCISSOR_TEST, GL_TEXTURE_1D, GL_TEXTURE_2D, GL_LINE_STIPPLE,
              GL_POINT_SMOOTH, GL_LINE_SMOOTH, GL_BLEND, GL_ALPHA_TEST, GL_STENCIL_TEST,
              GL_STENCIL_TEST_TWO_SIDE_EXT, GL_POLYGON_OFFSET_FILL, GL_COLOR_LOGIC_OP,
              GL_POLYGON_STIPPLE) + _LIGHTS + _CLIP_PLANES
# multisampling (multisample.py): GL_MULTISAMPLE is on by default, the others off
_MULTISAMPLE_CAPS = (GL_MULTISAMPLE, GL_SAMPLE_COVERAGE, GL_SAMPLE_ALPHA_TO_COVERAGE,
                     GL_SAMPLE_ALPHA_TO_ONE)
_DRAW_CAPS += _MULTISAMPLE_CAPS
# the evaluator maps (glMap1/glMap2 targets) and GL_AUTO_NORMAL: read when glEvalCoord,
# glEvalPoint or glEvalMesh runs, so switching them changes no pending drawing
_EVAL_CAPS = tuple(range(0x0D90, 0x0D99)) + tuple(range(0x0DB0, 0x0DB9)) + (GL_AUTO_NORMAL,)
# texture coordinate generation: applied as vertices are submitted (texgen.py)
_TEXGEN_CAPS = (GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q)
_VERTEX_CAPS = (GL_NORMALIZE, GL_RESCALE_NORMAL) + _EVAL_CAPS + _TEXGEN_CAPS
_HARMLESS_CAPS = {GL_DITHER: True,         # on by default; 8-bit output is not dithered
                  GL_PROGRAM_POINT_SIZE: False}
UNSUPPORTED_CAPS = {
    GL_TEXTURE_3D: "GL_TEXTURE_3D", GL_TEXTURE_CUBE_MAP: "GL_TEXTURE_CUBE_MAP",
    GL_POLYGON_SMOOTH: "GL_POLYGON_SMOOTH",
    GL_POLYGON_OFFSET_LINE: "GL_POLYGON_OFFSET_LINE",
    GL_POLYGON_OFFSET_POINT: "GL_POLYGON_OFFSET_POINT",
    GL_INDEX_LOGIC_OP: "GL_INDEX_LOGIC_OP",
    GL_COLOR_SUM: "GL_COLOR_SUM",
    GL_VERTEX_PROGRAM_ARB: "GL_VERTEX_PROGRAM_ARB",
    GL_FRAGMENT_PROGRAM_ARB: "GL_FRAGMENT_PROGRAM_ARB",
    # 0x0BF0 is GL_LOGIC_OP_MODE, not a capability; it has always been refused under this name
    GL_LOGIC_OP_MODE: "GL_LOGIC_OP",
}

# the state of one texture unit that glActiveTexture selects (GL 2.1 table 6.15 ff.)
UNIT_CAPS = (GL_TEXTURE_1D, GL_TEXTURE_2D) + _TEXGEN_CAPS


class TextureUnit:
    """The server state of one texture unit: ``binding`` {target: name}, ``env`` (mode,
    colour, LOD bias, GL_COMBINE state), ``texgen`` (:class:`~shadelab.gl.texgen.TexGen`),
    ``enabled`` {cap: on} of :data:`UNIT_CAPS`, ``stack`` its GL_TEXTURE matrix stack.
    The context keeps the active unit's state in its own attributes (``texture_binding``,
    ``texture_env``, ``texgen``, ``enabled``, ``stacks[GL_TEXTURE]``) and these objects
    for the others (``Context.unit``)."""

    def __init__(self):
        self.binding = {GL_TEXTURE_1D: 0, GL_TEXTURE_2D: 0}
        self.env = {"mode": GL_MODULATE, "color": np.zeros(4, f32), "lod_bias": 0.0,
                    "combine": dict(COMBINE_DEFAULT)}     # GL_COMBINE's state
        self.texgen = TexGen()
        self.enabled = {c: False for c in UNIT_CAPS}
        self.stack = [mx.IDENTITY.copy()]


# the materials (0 front, 1 back) a face name selects
_FACES = {GL_FRONT: (0,), GL_BACK: (1,), GL_FRONT_AND_BACK: (0, 1)}

_CULL = {GL_FRONT: CULL_FRONT, GL_BACK: CULL_BACK, GL_FRONT_AND_BACK: CULL_BOTH}
_CM = {GL_AMBIENT: CM_AMBIENT, GL_DIFFUSE: CM_DIFFUSE, GL_AMBIENT_AND_DIFFUSE: CM_AMBIENT_AND_DIFFUSE,
       GL_SPECULAR: CM_SPECULAR, GL_EMISSION: CM_EMISSION}


POLYGON_OFFSET_R = 2.0 ** -23
"""Window depth per glPolygonOffset unit: what llvmpipe adds for a 24-bit depth buffer
(measured: 100 units move a constant-depth quad by 1.19e-5)."""

_FACTORS = {v: k for k, v in enumerate((
    GL_ZERO, GL_ONE, GL_SRC_COLOR, GL_ONE_MINUS_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_DST_COLOR,
    GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA,
    GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR, GL_CONSTANT_ALPHA,
    GL_ONE_MINUS_CONSTANT_ALPHA, GL_SRC_ALPHA_SATURATE))}    # -> shadelab.raster.ops codes
_EQUATIONS = {v: k for k, v in enumerate((GL_FUNC_ADD, GL_FUNC_SUBTRACT,
                                          GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX))}
_STENCIL_OPS = {v: k for k, v in enumerate((GL_KEEP, GL_ZERO, GL_REPLACE, GL_INCR, GL_DECR,
                                            GL_INVERT, GL_INCR_WRAP, GL_DECR_WRAP))}


class GLError(Exception):
    """Raised inside a GL call to record ``code`` for ``glGetError`` and abandon the call."""

    def __init__(self, code: int, why: str = "") -> None:
        super().__init__(f"{code:#06x} {why}")
        self.code = code


_current: Context | None = None


def current_context() -> Context | None:
    """The context GL calls act on (None before the first ``Context``)."""
    return _current


# --------------------------------------------------------------------------------------
# transform kernels
# --------------------------------------------------------------------------------------

@by_size(size_arg=3)
def _transform_clip(mv, nm, mvp, V, Nin, rescale, normalize, P, N, clip):
    """Eye-space positions (x/w, y/w, z/w of ``mv @ v``), normals (``nm @ n``, rescaled by
    ``rescale`` or normalised), both stored as float32 like a vertex program's, and float32
    clip coordinates ``mvp @ v`` (term by term, as Mesa's vertex program) in one pass."""
    for i in prange(V.shape[0]):
        x, y, z, w = V[i, 0], V[i, 1], V[i, 2], V[i, 3]
        ex = mv[0, 0] * x + mv[0, 1] * y + mv[0, 2] * z + mv[0, 3] * w
        ey = mv[1, 0] * x + mv[1, 1] * y + mv[1, 2] * z + mv[1, 3] * w
        ez = mv[2, 0] * x + mv[2, 1] * y + mv[2, 2] * z + mv[2, 3] * w
        ew = mv[3, 0] * x + mv[3, 1] * y + mv[3, 2] * z + mv[3, 3] * w
        if ew != 1.0 and ew != 0.0:
            ex, ey, ez = ex / ew, ey / ew, ez / ew
        P[i, 0], P[i, 1], P[i, 2] = ex, ey, ez
        a, b, c = Nin[i, 0], Nin[i, 1], Nin[i, 2]
        nx = nm[0, 0] * a + nm[0, 1] * b + nm[0, 2] * c
        ny = nm[1, 0] * a + nm[1, 1] * b + nm[1, 2] * c
        nz = nm[2, 0] * a + nm[2, 1] * b + nm[2, 2] * c
        if normalize:
            ln = math.sqrt(nx * nx + ny * ny + nz * nz)
            if ln > 0.0:
                nx, ny, nz = nx / ln, ny / ln, nz / ln
        else:
            nx, ny, nz = nx * rescale, ny * rescale, nz * rescale
        N[i, 0], N[i, 1], N[i, 2] = nx, ny, nz
        for r in range(4):
            acc = mvp[r, 0] * x
            acc = acc + mvp[r, 1] * y
            acc = acc + mvp[r, 2] * z
            acc = acc + mvp[r, 3] * w
            clip[i, r] = acc


# --------------------------------------------------------------------------------------
# primitives
# --------------------------------------------------------------------------------------

class Prim:
    """A compiled primitive: vertex arrays plus how to assemble them.

    V : (n, 4) float32 object coordinates; N : (n, 3) float32 normals;
    C : (n, 4) float32 colours. ``n_inherit``/``c_inherit`` : number of leading
    vertices whose normal/colour is the one current when the primitive runs
    (display lists); ``last_n``/``last_c`` : the current normal/colour after it
    (None: unchanged). faces/prov : local triangles and provoking vertices.
    ``mat_events`` : [(vertex index, face, pname, values)] for glMaterial calls
    between glBegin and glEnd. T : (n, 4) float32 texture coordinates (None: all
    the current ones), ``t_inherit``/``last_t`` as for colours. TU : (n, 4 (U - 1))
    float32 the coordinates of units 1 .. U - 1 (glMultiTexCoord, their arrays; None:
    the current ones when the primitive runs), ``last_tu`` those current after it.
    """

    __slots__ = ("V", "N", "C", "n_inherit", "c_inherit", "last_n", "last_c", "faces", "prov",
                 "mat_events", "quads02", "live", "CV", "T", "t_inherit", "last_t", "restart",
                 "edges", "edges02", "TU", "last_tu", "F", "f_inherit", "last_f")

    def __init__(self, V, N, C, faces, prov, n_inherit=0, c_inherit=0, last_n=None, last_c=None,
                 mat_events=(), quads02=None, live=False, CV=None, T=None, t_inherit=None,
                 last_t=None, restart=None, edges=None, edges02=None):
        self.V, self.N, self.C = V, N, C
        # edges (m, 3) bool: which triangle edges are polygon edges with their edge flag set
        # (glPolygonMode GL_LINE draws them; None: all); edges02 the same for quads02
        self.edges, self.edges02 = edges, edges02
        # faces (m, 3) triangles, (m, 2) line segments or (m, 1) points; restart (m,) bool:
        # the line stipple counter restarts at the segment (None: at every one)
        self.restart = restart
        self.T = np.zeros((len(V), 4), f32) if T is None else T
        self.t_inherit = (len(V) if T is None else 0) if t_inherit is None else t_inherit
        self.last_t = last_t
        # CV (n,) bool: the colour is a per-vertex attribute (set between glBegin and glEnd,
        # or a colour array) rather than the current colour for the whole draw
        self.CV = np.zeros(len(V), bool) if CV is None else CV
        self.faces, self.prov = faces, prov
        self.n_inherit, self.c_inherit = n_inherit, c_inherit
        self.last_n, self.last_c = last_n, last_c
        self.mat_events = list(mat_events)
        self.quads02 = quads02      # GL_QUADS: faces of the v0-v2 split (see geometry.py)
        self.live = live            # immediate mode: the current values were set already
        self.TU = None
        self.last_tu = None
        # F (n,) float32 fog coordinates (glFogCoord), f_inherit/last_f as for texcoords
        self.F = np.zeros(len(V), f32)
        self.f_inherit = len(V)
        self.last_f = None


class _Builder:
    """Collects one glBegin/glEnd block."""

    def __init__(self, mode, normal, color, texcoord=None):
        self.mode = mode
        self.v = []
        self.n = []
        self.c = []
        self.t = []
        self.normal = normal            # None: not known (compiling a list)
        self.color = color
        self.texcoord = texcoord
        self.n_set = normal is not None
        self.c_set = color is not None
        self.t_set = texcoord is not None
        self.n_inherit = 0
        self.c_inherit = 0
        self.t_inherit = 0
        self.c_inside = False
        self.mat_events = []
        self.edge_flag = True
        self.e = []
        self.mt = None                  # (U, 4) units' coordinates once glMultiTexCoord ran
        self.tu = []
        self.fogcoord = None            # glFogCoord in this block (None: inherited)
        self.f = []
        self.f_inherit = 0

    def multi_texcoord(self, i, v, current):
        """glMultiTexCoord of unit i >= 1 inside the block; ``current`` (U, 4) the
        context's current coordinates (what the vertices before it had)."""
        if self.mt is None:
            self.mt = np.array(current, f32)
            self.tu = [self.mt[1:].reshape(-1).copy() for _ in self.v]
        self.mt[i] = v

    def vertex(self, x, y, z, w):
        if not self.n_set:
            self.n_inherit += 1
        if not self.c_set:
            self.c_inherit += 1
        if not self.t_set:
            self.t_inherit += 1
        self.t.append(self.texcoord if self.texcoord is not None else (0.0, 0.0, 0.0, 1.0))
        if self.fogcoord is None:
            self.f_inherit += 1
        self.f.append(0.0 if self.fogcoord is None else self.fogcoord)
        self.e.append(self.edge_flag)
        if self.mt is not None:
            self.tu.append(self.mt[1:].reshape(-1).copy())
        self.v.append((x, y, z, w))
        self.n.append(self.normal if self.normal is not None else (0.0, 0.0, 1.0))
        self.c.append(self.color if self.color is not None else (1.0, 1.0, 1.0, 1.0))

    def prim(self, last_n, last_c, live, last_t=None):
        V = np.array(self.v, f32).reshape(-1, 4)
        restart = edges = edges02 = None
        if self.mode in LINE_MODES:
            faces, prov, restart = decompose_lines(self.mode, len(V))
        else:
            faces, prov = decompose(self.mode, len(V))
            edges = with_edge_flags(faces, edge_flags(self.mode, len(V)), self.e)
        q02 = decompose(self.mode, len(V), True)[0] if self.mode == GL_QUADS and live else None
        if q02 is not None:
            edges02 = with_edge_flags(q02, edge_flags(self.mode, len(V), True), self.e)
        p = Prim(V, np.array(self.n, f32).reshape(-1, 3), np.array(self.c, f32).reshape(-1, 4),
                 faces, prov, self.n_inherit, self.c_inherit, last_n, last_c,
                 self.mat_events, q02, live, np.full(len(V), self.c_inside),
                 np.array(self.t, f32).reshape(-1, 4), self.t_inherit, last_t, restart, edges,
                 edges02)
        if self.mt is not None:
            p.TU = np.array(self.tu, f32).reshape(len(V), -1)
            p.last_tu = self.mt.copy()
        p.F = np.array(self.f, f32).reshape(-1)
        p.f_inherit = self.f_inherit
        p.last_f = self.fogcoord
        return p


class _Array:
    __slots__ = ("enabled", "size", "type", "stride", "data", "buffer")

    def __init__(self, size):
        self.enabled = False
        self.size = size
        self.type = GL_FLOAT
        self.stride = 0
        self.data = None
        self.buffer = 0


class DisplayList:
    """Recorded commands: ("call", name, args) or ("prim", Prim)."""

    def __init__(self):
        self.ops = []

    def finish(self):
        """Merge runs of plain primitives into one, so a model replays as one batch."""
        out = []
        for op in self.ops:
            if (op[0] == "prim" and out and out[-1][0] == "prim" and not op[1].mat_events
                    and not out[-1][1].mat_events
                    and op[1].faces.shape[1] == out[-1][1].faces.shape[1]):
                out[-1] = ("prim", _merge(out[-1][1], op[1]))
            else:
                out.append(op)
        self.ops = out


def _joined(xa, xb, a_inh, b_inh, a_last, n0):
    """One attribute of two merged primitives: the values of a then b, b's inherited
    leading rows taken from a's last value when a set one, else still inherited (the count
    grows while a inherits all of its rows) -> (values, inherit count)."""
    x = np.concatenate([xa, xb])
    inh = a_inh
    if b_inh:
        if a_last is not None:
            x[n0:n0 + b_inh] = a_last
        elif inh == n0:
            inh = n0 + b_inh
    return x, inh


def _merge(a: Prim, b: Prim) -> Prim:
    V = np.concatenate([a.V, b.V])
    n0 = len(a.V)
    N, n_inh = _joined(a.N, b.N, a.n_inherit, b.n_inherit, a.last_n, n0)
    C, c_inh = _joined(a.C, b.C, a.c_inherit, b.c_inherit, a.last_c, n0)
    T, t_inh = _joined(a.T, b.T, a.t_inherit, b.t_inherit, a.last_t, n0)
    F, f_inh = _joined(a.F, b.F, a.f_inherit, b.f_inherit, a.last_f, n0)
    last_n = b.last_n if b.last_n is not None else a.last_n
    last_c = b.last_c if b.last_c is not None else a.last_c
    last_t = b.last_t if b.last_t is not None else a.last_t
    if (a.n_inherit < n0 and b.n_inherit and a.last_n is None) or \
            (a.c_inherit < n0 and b.c_inherit and a.last_c is None):
        raise AssertionError("inconsistent inherit state")   # cannot happen: see _Builder
    restart = edges = None
    if a.restart is not None or b.restart is not None:
        restart = np.concatenate([_restarts(a), _restarts(b)])
    if a.edges is not None or b.edges is not None:
        edges = np.concatenate([_edges(a), _edges(b)])
    p = Prim(V, N, C, np.concatenate([a.faces, b.faces + n0]),
             np.concatenate([a.prov, b.prov + n0]), n_inh, c_inh, last_n, last_c,
             CV=np.concatenate([a.CV, b.CV]), T=T, t_inherit=t_inh, last_t=last_t,
             restart=restart, edges=edges)
    p.F, p.f_inherit = F, f_inh
    p.last_f = b.last_f if b.last_f is not None else a.last_f
    return p


def _with_current(x, k, current):
    """Per-vertex values ``x`` (n, ...) whose first ``k`` rows take the context's
    ``current`` value (all of them: a broadcast view of it)."""
    if k == len(x):
        return np.broadcast_to(current, x.shape)
    if k:
        x = x.copy()
        x[:k] = current
    return x


def _restarts(p: Prim):
    return np.ones(len(p.faces), bool) if p.restart is None else p.restart


def _edges(p: Prim):
    return np.ones((len(p.faces), 3), bool) if p.edges is None else p.edges


def with_edge_flags(faces, edges, flags):
    """``edges`` (m, 3) where the edge's first vertex has its glEdgeFlag set (``flags``
    (n,) per vertex): OpenGL marks an edge by the flag of the vertex it starts at."""
    flags = np.asarray(flags, bool)
    if len(faces) == 0 or flags.all():
        return edges
    return edges & flags[faces]


# --------------------------------------------------------------------------------------
# the context
# --------------------------------------------------------------------------------------

class Context:
    """An OpenGL 1.x/2.1 fixed-function context with an RGBA8 + 24-bit depth framebuffer
    (and an 8-bit stencil buffer with ``stencil=True``).

    ``Context(width, height)`` is made current on creation; as a context
    manager it is made current on entry and the previous one restored on exit.

    The ``gl*`` functions use the methods below and these attributes (state
    that OpenGL itself names; the API reads and sets them directly):

    Attributes
    ----------
    width, height : int
    color : (height, width, 3) float32
        The colour buffer, window order (row 0 at the bottom), before the
        8-bit conversion ``glReadPixels`` does.
    alpha : (height, width) float32
    vis : shadelab.raster.kernels.VisBuffer
        Depth and the per-pixel triangle ids of the rasterizer.
    error : int
        The error ``glGetError`` returns next (GL_NO_ERROR when none).
    enabled : dict
        Capability -> on, for every capability that is not refused.
    lights, material, light_model, fog, rs : shadelab.gl.state objects
        The 8 lights, the (front, back) materials, the light model, fog and
        the rasterization state (viewport, scissor, depth, culling, shading).
    matrix_mode, stacks, stack_limits
        The current matrix mode; per mode, the matrix stack and its depth limit.
    current_color, current_normal : float32 arrays
    builder
        The glBegin/glEnd block being collected, or None outside one.
    arrays : dict
        The client vertex arrays by name (GL_VERTEX_ARRAY...): ``enabled``,
        ``size``, ``type``, ``stride``, ``data``, ``buffer``.
    buffers, next_buffer, array_buffer, element_buffer
        Buffer objects by name, the next unused name and the bound ones.
    lists, compiling, list_depth, list_base
        Display lists by name; (name, mode, DisplayList) while glNewList
        compiles one, else None; the glCallList nesting depth; glListBase's base.
    depth_bits : int
        24, or 0 for a framebuffer without a depth buffer (the depth test then
        always passes and nothing writes depth, OpenGL 2.1 section 4.1.5).
    raster_pos, pixel : shadelab.gl.state objects
        The current raster position (glRasterPos, glWindowPos, glBitmap) and the
        pixel zoom and transfer state (glPixelZoom, glPixelTransfer).
    evaluators : shadelab.gl.state.Evaluators
        The glMap1/glMap2 maps and the glMapGrid grids.
    accum : (height, width, 4) int16 or None
        The accumulation buffer (RGBA, k standing for k / 32767, ``Context(...,
        accum=True)``), None without one.
    attrib_stack, client_attrib_stack : list
        What glPushAttrib/glPushClientAttrib saved (see :mod:`shadelab.gl.api.attrib`).
    polygon_stipple : (32, 32) bool
        glPolygonStipple's mask, [window y % 32, window x % 32].
    stencil, stencil_bits : (height, width) uint8 or None, and 8 or 0
        The stencil buffer (8 bits, ``Context(..., stencil=True)``), None without one (the stencil test then always
        passes and nothing is written, section 4.1.5).
    samples, sample_buffer : 0 or 4, and shadelab.gl.multisample.SampleBuffer or None
        ``Context(..., samples=4)``: a 4-sample buffer triangles are drawn into while
        GL_MULTISAMPLE is on (made by the first such draw); the buffers above then hold
        its resolve. ``sample_coverage`` is glSampleCoverage's (value, invert).
    frag : shadelab.gl.state.FragmentOps
        Alpha test, stencil, blending, colour mask and polygon offset state.
    double_buffer, color_buffers, draw_buffer, read_buffer
        Whether there is a back buffer; ``{GL_FRONT: (color, alpha)[, GL_BACK: ...]}``;
        the ``glDrawBuffer``/``glReadBuffer`` choices (GL_BACK when double-buffered,
        else GL_FRONT). ``color``/``alpha`` are the buffer drawn into.
    """

    def __init__(self, width: int, height: int, *, depth_bits: int = 24,
                 double_buffer: bool = False, stencil: bool = False, accum: bool = False,
                 samples: int = 0) -> None:
        width, height = int(width), int(height)
        if not (1 <= width <= MAX_VIEWPORT_DIMS and 1 <= height <= MAX_VIEWPORT_DIMS):
            raise ValueError(f"Context: width and height must be 1..{MAX_VIEWPORT_DIMS}, "
                             f"got {width}x{height}")
        self.width, self.height = width, height
        from .shapes import reset_teapot
        reset_teapot()
        if depth_bits not in (0, 24):
            raise ValueError(f"Context: depth_bits must be 0 or 24, got {depth_bits}")
        self.depth_bits = int(depth_bits)
        self.double_buffer = bool(double_buffer)
        self.stencil_bits = 8 if stencil else 0
        if isinstance(samples, bool) or samples not in (0, 4):
            raise ValueError(f"Context: samples must be 0 (no multisample buffer) or 4, "
                             f"got {samples!r}")
        self.samples = int(samples)
        self.sample_coverage = (1.0, False)      # glSampleCoverage(value, invert)
        self.draw_buffer = self.read_buffer = GL_BACK if double_buffer else GL_FRONT
        self.draw_target = self.draw_buffer          # the key of color_buffers drawn into
        self._make_buffers(width, height)
        self.next_tri_id = 0
        self.error = GL_NO_ERROR
        self.enabled = {c: False for c in _DRAW_CAPS + _VERTEX_CAPS}
        self.enabled.update(_HARMLESS_CAPS)
        self.enabled[GL_MULTISAMPLE] = True
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.material = [Material(), Material()]          # front, back
        self.light_model = LightModel()
        self.fog = Fog()
        self.frag = FragmentOps()
        self.clip_planes = np.zeros((MAX_CLIP_PLANES, 4), f32)   # eye space (glClipPlane)
        self.rs = Raster(width, height)
        self.matrix_mode = GL_MODELVIEW
        self.stacks = {GL_MODELVIEW: [mx.IDENTITY.copy()], GL_PROJECTION: [mx.IDENTITY.copy()],
                       GL_TEXTURE: [mx.IDENTITY.copy()]}
        self.stack_limits = {GL_MODELVIEW: MAX_MODELVIEW_STACK_DEPTH,
                             GL_PROJECTION: MAX_PROJECTION_STACK_DEPTH,
                             GL_TEXTURE: MAX_TEXTURE_STACK_DEPTH}
        self.current_color = np.array([1, 1, 1, 1], f32)
        self.current_normal = np.array([0, 0, 1], f32)
        self.current_texcoord = np.array([0, 0, 0, 1], f32)
        self.current_fog_coord = f32(0)
        self.current_edge_flag = True
        self.textures = {}                                # name -> shadelab.texture.Texture
        self.default_textures = {GL_TEXTURE_1D: Texture(dims=1), GL_TEXTURE_2D: Texture()}
        self.texture_names = set()                        # names glGenTextures handed out
        # texture units: the active one's state lives in texture_binding, texture_env,
        # texgen, enabled and stacks[GL_TEXTURE]; units[i] holds the others' (set_active_texture)
        self.units = [TextureUnit() for _ in range(MAX_TEXTURE_UNITS)]
        self.active_texture = 0                           # glActiveTexture: unit index
        self.client_active_texture = 0                    # glClientActiveTexture
        u0 = self.units[0]
        self.texture_binding = u0.binding
        self.texture_env = u0.env
        self.texgen = u0.texgen                           # glTexGen (texgen.py)
        # the current texture coordinates of units 1.. (unit 0's: current_texcoord)
        self.multi_texcoord = np.tile(np.array([0, 0, 0, 1], f32), (MAX_TEXTURE_UNITS, 1))
        # the texture coordinate arrays of the units other than the client-active one
        self.texcoord_arrays = [_Array(4) for _ in range(MAX_TEXTURE_UNITS)]
        self.unpack = {GL_UNPACK_ALIGNMENT: 4, GL_UNPACK_ROW_LENGTH: 0, GL_UNPACK_SKIP_ROWS: 0,
                       GL_UNPACK_SKIP_PIXELS: 0, GL_UNPACK_LSB_FIRST: 0, GL_UNPACK_SWAP_BYTES: 0}
        # the pack state: gluScaleImage writes with it (glReadPixels returns arrays)
        self.pack = {GL_PACK_ALIGNMENT: 4, GL_PACK_ROW_LENGTH: 0, GL_PACK_SKIP_ROWS: 0,
                     GL_PACK_SKIP_PIXELS: 0}
        self.raster_pos = RasterPos()                     # glRasterPos, glWindowPos, glBitmap
        self.pixel = PixelTransfer()                      # glPixelZoom, glPixelTransfer
        self.evaluators = Evaluators()                    # glMap1/2, glMapGrid1/2
        self.builder = None                               # inside glBegin/glEnd
        self.list_builder = None                          # glBegin inside glNewList
        self.arrays = {GL_VERTEX_ARRAY: _Array(4), GL_NORMAL_ARRAY: _Array(3),
                       GL_COLOR_ARRAY: _Array(4), GL_TEXTURE_COORD_ARRAY: _Array(4),
                       GL_FOG_COORD_ARRAY: _Array(1)}
        self.buffers = {}
        self.next_buffer = 1
        self.array_buffer = 0
        self.element_buffer = 0
        self.lists = {}
        self.compiling = None                             # (id, mode, DisplayList)
        self.list_depth = 0
        self.pending = []
        self.pending_n = 0
        self.snapshots = []                               # material (front, back) per id
        self.snapshot_id = -1
        self._mv_cache = None
        self.version = 0                                  # bumped by every state change
        self.quad_group = []                              # immediate GL_QUADS awaiting their split
        self.list_base = 0
        self._last_normal = None                          # set inside the current glBegin/glEnd
        self._last_color = None
        self._last_texcoord = None
        self.stacks[GL_TEXTURE] = u0.stack
        self.texcoord_arrays[0] = self.arrays[GL_TEXTURE_COORD_ARRAY]
        self.render_mode = GL_RENDER                      # glRenderMode
        self.selection = None                             # GL_SELECT state (api.selection)
        self.feedback = None                              # GL_FEEDBACK state (api.feedback)
        self.attrib_stack = []                            # glPushAttrib (api.attrib)
        self.client_attrib_stack = []                     # glPushClientAttrib
        self.hints = {}                                   # glHint target -> mode (default GL_DONT_CARE)
        self.polygon_stipple = np.ones((32, 32), bool)    # [row y % 32, column x % 32]
        self.accum = np.zeros((height, width, 4), np.int16) if accum else None   # glAccum
        self.accum_clear = np.zeros(4, f32)
        self.make_current()

    # -- framebuffer ------------------------------------------------------------------
    # A glClear of the whole colour buffer (no scissor, every channel written, no
    # multisample buffer) is kept as a pending colour until the next draw, which
    # writes it to the pixels it does not cover while it resolves (one pass over the
    # buffer instead of two: ``take_clear``), or until anything else touches the colour
    # buffers: reading ``color``, ``alpha`` or ``color_buffers`` writes it first, and
    # every flush ends with none pending.
    _clear_pending = None

    @property
    def color(self) -> np.ndarray:
        """(H, W, 3) float32 colour buffer drawn into (row 0 at the bottom)."""
        if self._clear_pending is not None:
            self._apply_clear()
        return self._color

    @color.setter
    def color(self, value: np.ndarray) -> None:
        self._color = value

    @property
    def alpha(self) -> np.ndarray:
        """(H, W) float32 alpha of the colour buffer drawn into."""
        if self._clear_pending is not None:
            self._apply_clear()
        return self._alpha

    @alpha.setter
    def alpha(self, value: np.ndarray) -> None:
        self._alpha = value

    @property
    def color_buffers(self) -> dict:
        """Buffer name (GL_FRONT, GL_BACK, GL_NONE) -> (colour, alpha) arrays."""
        if self._clear_pending is not None:
            self._apply_clear()
        return self._color_buffers

    @color_buffers.setter
    def color_buffers(self, value: dict) -> None:
        self._color_buffers = value

    def discard_clear(self) -> None:
        """Forget a pending clear (a new clear of the whole buffer covers it)."""
        self._clear_pending = None

    def defer_clear(self, rgba: np.ndarray) -> None:
        """glClear of the whole colour buffer drawn into to ``rgba`` (4,) float32, written
        by the next draw or the next access to the buffers, whichever comes first."""
        self._clear_pending = (self.draw_target, np.array(rgba, np.float32).reshape(4))

    def take_clear(self) -> np.ndarray | None:
        """The pending clear colour (4,) float32 of the buffer drawn into, now the
        caller's to write to every pixel its draw does not cover; None when there is none."""
        pending = self._clear_pending
        if pending is None:
            return None
        if pending[0] != self.draw_target or self._color is not self._color_buffers[pending[0]][0]:
            self._apply_clear()         # drawing elsewhere (a multisample buffer's samples)
            return None
        self._clear_pending = None
        return pending[1]

    def _apply_clear(self) -> None:
        target, c = self._clear_pending
        self._clear_pending = None
        color, alpha = self._color_buffers[target]
        fill_rgb(color, float(c[0]), float(c[1]), float(c[2]))
        fill_rows(alpha, np.float32(c[3]))

    def _make_buffers(self, width, height):
        self._clear_pending = None
        self.color_buffers = {b: (np.zeros((height, width, 3), f32), np.zeros((height, width), f32))
                              for b in ((GL_FRONT, GL_BACK) if self.double_buffer else (GL_FRONT,))}
        self.vis = VisBuffer(width, height)
        self.stencil = np.zeros((height, width), np.uint8) if self.stencil_bits else None
        if self.draw_target == GL_NONE:
            self.color_buffers[GL_NONE] = (np.zeros((height, width, 3), f32),
                                           np.zeros((height, width), f32))
        self.color, self.alpha = self.color_buffers[self.draw_target]
        self.sample_buffer = None        # multisample.SampleBuffer, made by the first draw

    def select_draw_buffer(self, buffer: int) -> None:
        """Draw into ``buffer`` (GL_FRONT, GL_BACK, or GL_NONE: a scratch buffer nobody reads)."""
        self._flush()
        if buffer not in self.color_buffers:
            h, w = self.vis.depth.shape
            self.color_buffers[GL_NONE] = (np.zeros((h, w, 3), f32), np.zeros((h, w), f32))
        self.color, self.alpha = self.color_buffers[buffer]
        self.draw_buffer = self.draw_target = buffer

    def swap_buffers(self) -> None:
        """Draw what is pending and copy the back buffer to the front (a swap whose back
        buffer keeps its content, as Mesa's)."""
        self._flush()
        if self.double_buffer:
            for dst, src in zip(self.color_buffers[GL_FRONT], self.color_buffers[GL_BACK]):
                dst[...] = src

    def resize(self, width: int, height: int) -> None:
        """New (cleared) buffers of another size; the state, viewport included, stays."""
        self._flush()
        self.width, self.height = int(width), int(height)
        self._make_buffers(self.width, self.height)
        if self.accum is not None:
            self.accum = np.zeros((self.height, self.width, 4), np.int16)

    # -- context management -------------------------------------------------------
    def make_current(self) -> Context:
        """Make this the context GL calls act on."""
        global _current
        if _current is not None and _current is not self:
            _current._flush()
        _current = self
        return self

    def __enter__(self):
        self._previous = _current
        return self.make_current()

    def __exit__(self, *exc):
        global _current
        self._flush()
        prev = getattr(self, "_previous", None)
        _current = prev if prev is not None else self
        return False

    def __repr__(self):
        return f"<shadelab.gl.Context {self.width}x{self.height}>"

    # -- errors ---------------------------------------------------------------------
    def set_error(self, code: int) -> None:
        """Record ``code`` for ``glGetError``, unless an earlier error is still unread."""
        if self.error == GL_NO_ERROR:
            self.error = code

    def get_error(self) -> int:
        """The recorded error (GL_NO_ERROR when none), cleared."""
        e, self.error = self.error, GL_NO_ERROR
        return e

    # -- matrices ---------------------------------------------------------------------
    @property
    def modelview(self) -> np.ndarray:
        """The top of the modelview stack, M[row, col] float32."""
        return self.stacks[GL_MODELVIEW][-1]

    @property
    def projection(self) -> np.ndarray:
        """The top of the projection stack, M[row, col] float32."""
        return self.stacks[GL_PROJECTION][-1]

    @property
    def matrix(self) -> np.ndarray:
        """The top of the current (``matrix_mode``) stack, M[row, col] float32.

        Setting it replaces that matrix; a new projection is a change of drawing
        state (see ``state_change``)."""
        return self.stacks[self.matrix_mode][-1]

    @matrix.setter
    def matrix(self, m: ArrayLike) -> None:
        if self.matrix_mode == GL_PROJECTION:
            self.state_change()
        self.stacks[self.matrix_mode][-1] = np.asarray(m, f32)
        if self.matrix_mode == GL_MODELVIEW:
            self._mv_cache = None

    def push_matrix(self) -> None:
        """glPushMatrix on the current stack; GLError(GL_STACK_OVERFLOW) when it is full."""
        s = self.stacks[self.matrix_mode]
        if len(s) >= self.stack_limits[self.matrix_mode]:
            raise GLError(GL_STACK_OVERFLOW)
        s.append(s[-1].copy())

    def pop_matrix(self) -> None:
        """glPopMatrix on the current stack; GLError(GL_STACK_UNDERFLOW) at its last matrix."""
        s = self.stacks[self.matrix_mode]
        if len(s) <= 1:
            raise GLError(GL_STACK_UNDERFLOW)
        if self.matrix_mode == GL_PROJECTION:
            self.state_change()
        s.pop()
        self._mv_cache = None

    def _normal_matrix(self):
        """(normal matrix (3, 3) float64, rescale factor) of the current modelview."""
        if self._mv_cache is None:
            inv = mx.inverse(self.modelview)
            nm = inv[:3, :3].T
            # GL 2.1 eq. 2.17: f = 1 / sqrt(m31^2 + m32^2 + m33^2) of the inverse
            s = math.sqrt(inv[2, 0] ** 2 + inv[2, 1] ** 2 + inv[2, 2] ** 2)
            self._mv_cache = (np.ascontiguousarray(nm), 1.0 / s if s > 0 else 1.0)
        return self._mv_cache

    # -- drawing state ------------------------------------------------------------------
    def state_change(self) -> None:
        """State that affects drawing is about to change: draw what is pending first."""
        self._close_quads()
        if self.pending:
            self._flush()

    def flush(self) -> None:
        """Draw everything submitted so far (glFinish, glFlush, glReadPixels)."""
        self._flush()

    def bump(self) -> None:
        """A state change in Mesa's sense: it ends a run of mergeable GL_QUADS blocks."""
        if self.quad_group:
            self._close_quads()
        self.version += 1

    def state_restored(self) -> None:
        """State was replaced wholesale (glPopAttrib): forget what was derived from it."""
        self._mv_cache = None
        self._material_changed()
        self.bump()

    # -- capabilities -------------------------------------------------------------------
    def set_enabled(self, cap: int, value: bool) -> None:
        """glEnable/glDisable ``cap``. GLError(GL_INVALID_ENUM) for an unknown one;
        NotImplementedError when switching on one outside shadelab's scope."""
        cap = int(cap)
        if cap in _DRAW_CAPS:
            if self.enabled[cap] != value:
                self.state_change()
                self.enabled[cap] = value
                if cap == GL_COLOR_MATERIAL and value:
                    self.track_color_material()
            return
        if cap in _VERTEX_CAPS:
            self.enabled[cap] = value
            return
        if cap in _HARMLESS_CAPS:
            self.enabled[cap] = value
            return
        if cap in UNSUPPORTED_CAPS:
            if value:
                raise NotImplementedError(f"glEnable({UNSUPPORTED_CAPS[cap]}): outside the scope "
                                          "of shadelab.gl (fixed-function lighting only)")
            return
        raise GLError(GL_INVALID_ENUM)

    def is_enabled(self, cap: int) -> bool:
        """glIsEnabled: a capability or client array; GLError(GL_INVALID_ENUM) for others."""
        cap = int(cap)
        if cap in self.enabled:
            return bool(self.enabled[cap])
        if cap in UNSUPPORTED_CAPS:
            return False
        if cap in self.arrays:
            return bool(self.arrays[cap].enabled)
        raise GLError(GL_INVALID_ENUM)

    # -- lights and materials -----------------------------------------------------------
    def light(self, name: int) -> Light:
        """The :class:`~shadelab.gl.state.Light` of ``name`` (GL_LIGHT0..GL_LIGHT7);
        GLError(GL_INVALID_ENUM) for any other value."""
        if name not in _LIGHTS:
            raise GLError(GL_INVALID_ENUM)
        return self.lights[name - GL_LIGHT0]

    def set_material(self, face: int, pname: int, values: ArrayLike) -> None:
        """glMaterial with checked arguments: between glBegin and glEnd it takes effect
        from the next vertex on, elsewhere now."""
        b = self.builder
        if b is not None:
            b.mat_events.append((len(b.v), face, pname, np.asarray(values, np.float64).copy()))
            return
        self.bump()
        self._apply_material(face, pname, values)

    def _apply_material(self, face, pname, vals):
        vals = np.asarray(vals, np.float64).reshape(-1)
        for f in _FACES[face]:
            m = self.material[f]
            if pname == GL_SHININESS:
                m.shininess = f32(vals[0])
            elif pname == GL_AMBIENT_AND_DIFFUSE:
                m.ambient = vals[:4].astype(f32)
                m.diffuse = vals[:4].astype(f32)
            elif pname == GL_COLOR_INDEXES:
                m.color_indexes = vals[:3].astype(f32)
            else:
                setattr(m, {GL_AMBIENT: "ambient", GL_DIFFUSE: "diffuse", GL_SPECULAR: "specular",
                            GL_EMISSION: "emission"}[pname], vals[:4].astype(f32))
        self._material_changed()

    # -- immediate mode -----------------------------------------------------------------
    def begin(self, mode: int) -> None:
        """glBegin with a checked ``mode``: start collecting a block. While a display list
        is compiled the block inherits the normal and colour current when it runs."""
        if self.compiling is not None:
            self.builder = _Builder(mode, None, None)
        else:
            self.builder = _Builder(mode, tuple(self.current_normal), tuple(self.current_color),
                                    tuple(self.current_texcoord))
            self.builder.fogcoord = float(self.current_fog_coord)
        self.builder.edge_flag = bool(self.current_edge_flag)
        self._last_normal = None
        self._last_color = None
        self._last_texcoord = None

    def end(self) -> None:
        """glEnd inside a block: compile and/or draw the primitive collected."""
        b = self.builder
        self.builder = None
        if b.mode != GL_QUADS or self.compiling is not None:
            self.bump()
        self.emit(b.prim(self._last_normal, self._last_color, self.compiling is None,
                         self._last_texcoord))

    def vertex(self, x: float, y: float, z: float, w: float) -> None:
        """glVertex inside a glBegin/glEnd block: a vertex with the block's current
        normal and colour."""
        self.builder.vertex(x, y, z, w)

    def set_normal(self, v: Sequence[float]) -> None:
        """glNormal (3 floats): the normal of the following vertices and the current normal."""
        b = self.builder
        if b is not None:
            b.normal = v
            b.n_set = True
            self._last_normal = v
            if self.compiling is None:
                self.current_normal = np.array(v, f32)
            return
        self.bump()
        self.current_normal = np.array(v, f32)

    def set_color(self, v: Sequence[float]) -> None:
        """glColor (4 floats): the colour of the following vertices and the current colour,
        which GL_COLOR_MATERIAL's tracked material parameters follow."""
        b = self.builder
        if b is not None:
            b.color = v
            b.c_set = True
            b.c_inside = True
            self._last_color = v
            if self.compiling is None:
                self.current_color = np.array(v, f32)
            return
        self.current_color = np.array(v, f32)
        if self.enabled[GL_COLOR_MATERIAL]:
            self.bump()
        self.track_color_material()

    def set_texcoord(self, v: Sequence[float]) -> None:
        """glTexCoord (4 floats s, t, r, q): the texture coordinates of the following vertices
        and the current ones."""
        b = self.builder
        if b is not None:
            b.texcoord = v
            b.t_set = True
            self._last_texcoord = v
            if self.compiling is None:
                self.current_texcoord = np.array(v, f32)
            return
        self.current_texcoord = np.array(v, f32)

    def set_fog_coord(self, f: float) -> None:
        """glFogCoord: the fog coordinate of the following vertices and the current one
        (read when GL_FOG_COORDINATE_SOURCE is GL_FOG_COORDINATE)."""
        b = self.builder
        if b is not None:
            b.fogcoord = float(f)
            if self.compiling is None:
                self.current_fog_coord = f32(f)
            return
        self.current_fog_coord = f32(f)

    # -- textures -------------------------------------------------------------------------
    def bound_texture(self, target: int) -> Texture:
        """The texture object bound to GL_TEXTURE_1D or GL_TEXTURE_2D
        (a :class:`shadelab.texture.Texture`); GLError(GL_INVALID_ENUM) for other targets."""
        if target not in self.texture_binding:
            raise GLError(GL_INVALID_ENUM)
        name = self.texture_binding[target]
        return self.textures[name] if name else self.default_textures[target]

    def active_texgen(self) -> TexGen:
        """The texture coordinate generation state (:class:`~shadelab.gl.texgen.TexGen`)
        that glTexGen sets."""
        return self.texgen

    def texturing(self) -> Texture | None:
        """The texture the active unit samples (GL_TEXTURE_2D wins over GL_TEXTURE_1D), or
        None."""
        for target in (GL_TEXTURE_2D, GL_TEXTURE_1D):
            if self.enabled[target]:
                return self.bound_texture(target)
        return None

    def unit(self, i: int) -> TextureUnit:
        """The :class:`TextureUnit` state of unit ``i``: for the active unit, the
        context's live attributes (a fresh view), else the stored one."""
        if i != self.active_texture:
            return self.units[i]
        u = TextureUnit.__new__(TextureUnit)
        u.binding, u.env, u.texgen = self.texture_binding, self.texture_env, self.texgen
        u.enabled = {c: self.enabled[c] for c in UNIT_CAPS}
        u.stack = self.stacks[GL_TEXTURE]
        return u

    def unit_texture(self, i: int) -> Texture | None:
        """The texture unit ``i`` samples (GL_TEXTURE_2D wins over GL_TEXTURE_1D), or None."""
        u = self.unit(i)
        for target in (GL_TEXTURE_2D, GL_TEXTURE_1D):
            if u.enabled[target]:
                name = u.binding[target]
                return self.textures[name] if name else self.default_textures[target]
        return None

    def texture_units(self) -> list[int]:
        """The indices of the units the next draw samples, in order."""
        return [i for i in range(MAX_TEXTURE_UNITS) if self.unit_texture(i) is not None]

    def set_active_texture(self, i: int) -> None:
        """glActiveTexture(GL_TEXTURE0 + i): which unit's state the texture calls address."""
        if i == self.active_texture:
            return
        a = self.units[self.active_texture]
        a.binding, a.env, a.texgen = self.texture_binding, self.texture_env, self.texgen
        a.enabled = {c: self.enabled[c] for c in UNIT_CAPS}
        a.stack = self.stacks[GL_TEXTURE]
        u = self.units[i]
        self.texture_binding, self.texture_env, self.texgen = u.binding, u.env, u.texgen
        self.enabled.update(u.enabled)
        self.stacks[GL_TEXTURE] = u.stack
        self.active_texture = i

    def set_units(self, units: Sequence[TextureUnit], active: int) -> None:
        """Write back every unit's state (``units``: :class:`TextureUnit` per unit, as
        ``unit`` gives them) and make unit ``active`` active (glPopAttrib)."""
        self.state_change()
        for i, u in enumerate(units):
            self.units[i] = u
        self.active_texture = -1                          # load ``active`` from units
        u = self.units[active]
        self.texture_binding, self.texture_env, self.texgen = u.binding, u.env, u.texgen
        self.enabled.update(u.enabled)
        self.stacks[GL_TEXTURE] = u.stack
        self.active_texture = active

    def set_client_active_texture(self, i: int) -> None:
        """glClientActiveTexture(GL_TEXTURE0 + i): which unit's coordinate array
        glTexCoordPointer and GL_TEXTURE_COORD_ARRAY address."""
        self.texcoord_arrays[self.client_active_texture] = self.arrays[GL_TEXTURE_COORD_ARRAY]
        self.arrays[GL_TEXTURE_COORD_ARRAY] = self.texcoord_arrays[i]
        self.client_active_texture = i

    def texcoord_array(self, i: int) -> _Array:
        """The texture coordinate array (``_Array``) of unit ``i``."""
        if i == self.client_active_texture:
            return self.arrays[GL_TEXTURE_COORD_ARRAY]
        return self.texcoord_arrays[i]

    def set_multi_texcoord(self, i: int, v: Sequence[float]) -> None:
        """glMultiTexCoord(GL_TEXTURE0 + i, s, t, r, q): unit 0 is glTexCoord."""
        if i == 0:
            self.set_texcoord(v)
            return
        b = self.builder
        if b is not None:
            b.multi_texcoord(i, v, self.multi_texcoord)
            if self.compiling is not None:
                return
        self.multi_texcoord[i] = np.array(v, f32)

    # -- display lists ------------------------------------------------------------------
    @property
    def executing(self) -> bool:
        """Whether calls take effect now: no list is compiled, or it is compiled with
        GL_COMPILE_AND_EXECUTE."""
        return self.compiling is None or self.compiling[1] == GL_COMPILE_AND_EXECUTE

    def compile_call(self, name: str, args: Sequence[Any],
                     kw: dict[str, Any] | None = None) -> bool:
        """Record the call ``name(*args, **kw)`` in the display list being compiled, if any;
        return whether the call must also take effect now (see ``executing``)."""
        if self.compiling is None:
            return True
        self.compiling[2].ops.append(("call", name, args, {} if kw is None else kw))
        return self.compiling[1] != GL_COMPILE

    def _clip_inside(self, V):
        """True when llvmpipe would pass the draw straight through (its quads split along
        v0-v2): every vertex (object coordinates) inside the clip volume and the enabled
        user planes, in Mesa's float32 arithmetic (modelview-projection product, then
        MVP @ v), and both faces filled (a GL_LINE or GL_POINT polygon mode sends every
        primitive through Mesa's draw pipeline, which splits quads along v1-v3)."""
        if self.rs.polygon_mode != [GL_FILL, GL_FILL]:
            return False
        mvp = mx.matmul(self.projection, self.modelview).astype(np.float64)
        c = (np.asarray(V, np.float64) @ mvp.T).astype(f32)
        w = c[:, 3:4]
        inside = bool(np.all((c[:, :3] <= w) & (c[:, :3] >= -w)))
        planes = self.user_clip_planes()
        if inside and planes is not None:
            inside = bool(np.all(c.astype(np.float64) @ planes.T >= 0))
        return inside

    # -- user clip planes ---------------------------------------------------------------
    def set_clip_plane(self, i: int, equation: ArrayLike) -> None:
        """glClipPlane: plane ``i`` (0..5) from ``equation`` (4,) in object coordinates,
        stored in eye coordinates, p M^-1 with M the current modelview (float32)."""
        p = np.asarray(equation, np.float64) @ mx.inverse(self.modelview)
        if self.enabled[_CLIP_PLANES[i]]:
            self.state_change()
        self.clip_planes[i] = p.astype(f32)

    def user_clip_planes(self) -> np.ndarray | None:
        """The enabled user planes in clip space, (k, 4) float64, or None when none is
        enabled: each eye-space plane times the inverse of the current projection, in
        float32 as Mesa does (a point's clip-space distance p_c . c equals p_e . e)."""
        on = [i for i in range(MAX_CLIP_PLANES) if self.enabled[_CLIP_PLANES[i]]]
        if not on:
            return None
        inv = mx.inverse(self.projection).astype(f32)
        return (self.clip_planes[on] @ inv).astype(np.float64)

    def _close_quads(self):
        """Run the pending immediate-mode GL_QUADS: llvmpipe splits them along v0-v2 when
        the whole (merged) draw lies inside the clip volume, else along v1-v3."""
        group, self.quad_group = self.quad_group, []
        if not group:
            return
        # feedback reports the v1-v3 split whatever the clip volume says (as Mesa)
        inside = self.render_mode != GL_FEEDBACK and all(self._clip_inside(p.V) for p in group)
        for p in group:
            if inside:
                p.faces, p.edges = p.quads02, p.edges02
            self.run_prim(p)

    def _snapshot(self):
        if self.snapshot_id < 0:
            self.snapshots.append((self.material[0].copy(), self.material[1].copy()))
            self.snapshot_id = len(self.snapshots) - 1
        return self.snapshot_id

    def _material_changed(self):
        self.snapshot_id = -1

    def track_color_material(self) -> None:
        """COLOR_MATERIAL: the tracked material parameters follow the current colour."""
        if not self.enabled[GL_COLOR_MATERIAL]:
            return
        faces = _FACES[self.rs.color_material_face]
        mode = self.rs.color_material_mode
        names = {GL_AMBIENT: ("ambient",), GL_DIFFUSE: ("diffuse",),
                 GL_AMBIENT_AND_DIFFUSE: ("ambient", "diffuse"), GL_SPECULAR: ("specular",),
                 GL_EMISSION: ("emission",)}[mode]
        for f in faces:
            for nm in names:
                if not np.array_equal(getattr(self.material[f], nm), self.current_color):
                    setattr(self.material[f], nm, self.current_color.copy())
                    self._material_changed()

    # -- submission -----------------------------------------------------------------------
    def _submit(self, V, N, C, faces, prov, S, CV, T=None, restart=None, TU=None, F=None):
        # restart: (m,) bool for line segments (stipple restarts), or (m, 3) bool polygon
        # edges for triangles (glPolygonMode GL_LINE)
        """Queue triangles: object-space V (n, 4), N (n, 3), colours C (n, 4), material
        snapshot ids S (n,), local faces/prov, texture coordinates T (n, 4). Positions and
        normals go to eye space now, texture coordinates through the texture matrix (only
        while texturing is on: a change of it draws what is pending first)."""
        n = len(V)
        if n == 0 or len(faces) == 0:
            return
        if self.pending and self.pending[0][5].shape[1] != faces.shape[1]:
            self._flush()               # triangles, lines and points are drawn in order
        nm, rescale = self._normal_matrix()
        P = np.empty((n, 3), f32)
        Ne = np.empty((n, 3), f32)
        clip = np.empty((n, 4))
        _transform_clip(self.modelview.astype(np.float64), nm,
                        mx.matmul(self.projection, self.modelview), np.ascontiguousarray(V, f32),
                        np.ascontiguousarray(N, f32), float(rescale) if self.enabled[
                            GL_RESCALE_NORMAL] else 1.0, bool(self.enabled[GL_NORMALIZE]), P, Ne,
                        clip)
        base = self.pending_n
        Tt = None
        units = [0] if self.render_mode == GL_FEEDBACK else self.texture_units()
        if T is not None and units:
            # the coordinates of each unit drawn, side by side (n, 4 len(units))
            Tt = np.hstack([self._unit_coords(u, V, Ne, T, TU) for u in units]) \
                if len(units) > 1 else self._unit_coords(units[0], V, Ne, T, TU)
        if restart is None:
            restart = np.ones(len(faces) if faces.shape[1] != 3 else (len(faces), 3), bool)
        if F is None:                   # the current fog coordinate for every vertex
            F = np.full(n, self.current_fog_coord, f32)
        self.pending.append((P, Ne, clip, C, np.asarray(S, np.int32),
                             faces + base, prov + base, np.asarray(CV, bool), Tt, restart,
                             np.asarray(F, f32).reshape(n)))
        self.pending_n += n

    def _unit_coords(self, i, V, Ne, T, TU):
        """Unit i's texture coordinates (n, 4) float32 of vertices V (object space): its
        own (T for unit 0, else TU's columns or the current ones), generated where its
        texgen is on, through its texture matrix."""
        u = self.unit(i)
        if i == 0:
            Tt = np.asarray(T, f32)
        elif TU is not None and TU.shape[1] >= 4 * i:
            Tt = np.asarray(TU[:, 4 * (i - 1):4 * i], f32)
        else:
            Tt = np.broadcast_to(self.multi_texcoord[i], (len(V), 4))
        gen_on = [bool(u.enabled[c]) for c in _TEXGEN_CAPS]
        if any(gen_on):                 # generated coordinates, before the texture matrix
            V32 = np.asarray(V, f32)
            E = (V32 @ self.modelview.T).astype(f32)
            Tt = generate(Tt, gen_on, u.texgen, V32, E, Ne)
        m = u.stack[-1]
        if not np.array_equal(m, mx.IDENTITY):
            Tt = (np.asarray(Tt, np.float64) @ m.astype(np.float64).T).astype(f32)
        return np.ascontiguousarray(Tt, f32)

    def run_prim(self, p: Prim) -> None:
        """Draw a compiled primitive (a display list's) with the current state."""
        n = len(p.V)
        N, C = p.N, p.C
        if p.n_inherit:
            N = N.copy()
            N[:p.n_inherit] = self.current_normal
        C = _with_current(C, p.c_inherit, self.current_color)
        if p.mat_events:
            S = np.empty(n, np.int32)
            start = 0
            for idx, face, pname, vals in p.mat_events:
                S[start:idx] = self._snapshot()
                self._apply_material(face, pname, vals)
                start = idx
            S[start:] = self._snapshot()
        else:
            S = np.full(n, self._snapshot(), np.int32)
        T = _with_current(p.T, p.t_inherit, self.current_texcoord)
        F = _with_current(p.F, p.f_inherit, self.current_fog_coord)
        self._submit(p.V, N, C, p.faces, p.prov, S, p.CV, T,
                     p.restart if p.faces.shape[1] != 3 else p.edges, p.TU, F)
        if p.live:
            return
        if p.last_f is not None:
            self.current_fog_coord = f32(p.last_f)
        if p.last_tu is not None:
            self.multi_texcoord[1:] = p.last_tu[1:]
        if p.last_t is not None:
            self.current_texcoord = np.array(p.last_t, f32)
        if p.last_n is not None:
            self.current_normal = np.array(p.last_n, f32)
        if p.last_c is not None:
            self.current_color = np.array(p.last_c, f32)
            self.track_color_material()

    def emit(self, p: Prim) -> None:
        """A primitive made by a call (glEnd, glDrawArrays, GLU, GLUT): compile it into the
        open display list and/or execute it."""
        if self.compiling is not None:
            self.compiling[2].ops.append(("prim", p))
            if self.compiling[1] == GL_COMPILE:
                return
        self.execute(p)

    def execute(self, p: Prim) -> None:
        """Draw a primitive made by a call now; immediate GL_QUADS blocks wait to be split
        (see ``_close_quads``)."""
        if p.quads02 is not None and p.live:
            self.quad_group.append(p)            # may merge with the next GL_QUADS block
            return
        self._close_quads()
        if p.quads02 is not None and self.render_mode != GL_FEEDBACK and self._clip_inside(p.V):
            p.faces, p.edges = p.quads02, p.edges02   # glDrawArrays(GL_QUADS) wholly inside
        self.run_prim(p)

    def _needs_vertex_colors(self):
        """Whether the next draw reads the colour of every vertex."""
        return not self.enabled[GL_LIGHTING] or self.enabled[GL_COLOR_MATERIAL]

    def _build_draw_state(self):
        st = DrawState()
        en = self.enabled
        st.lighting = bool(en[GL_LIGHTING])
        rows = []
        if st.lighting:
            for i, L in enumerate(self.lights):
                if en[GL_LIGHT0 + i]:
                    row = _light_row(L)
                    if row is not None:
                        rows.append(row)
        st.lights = np.array(rows, np.float64).reshape(-1, LIGHT_WIDTH)
        snaps = self.snapshots or [(self.material[0], self.material[1])]
        st.mats_f = np.array([_material_row(f) for f, _ in snaps]).reshape(-1, MATERIAL_WIDTH)
        st.mats_b = np.array([_material_row(b) for _, b in snaps]).reshape(-1, MATERIAL_WIDTH)
        st.alpha_f = np.array([f.diffuse[3] for f, _ in snaps], np.float32)
        st.alpha_b = np.array([b.diffuse[3] for _, b in snaps], np.float32)
        lm = self.light_model
        model = np.zeros(MODEL_WIDTH)
        model[G_AMB:G_AMB + 3] = lm.ambient[:3]
        model[LOCAL_VIEWER] = float(lm.local_viewer)
        model[SEPARATE_SPECULAR] = float(lm.color_control == GL_SEPARATE_SPECULAR_COLOR)
        model[SPEC_MODE] = SPEC_BLINN
        model[OVERFLOW] = OVERFLOW_CLAMP
        model[VIEW_DIR:VIEW_DIR + 3] = (0.0, 0.0, 1.0)
        st.model = model
        atm = np.zeros(ATM_WIDTH)
        if en[GL_FOG]:
            fog = self.fog
            atm[ATM_MODE] = {GL_LINEAR: ATM_LINEAR, GL_EXP: ATM_EXP, GL_EXP2: ATM_EXP2}[fog.mode]
            atm[ATM_COLOR:ATM_COLOR + 3] = np.clip(fog.color[:3], 0.0, 1.0)
            atm[ATM_DENSITY] = fog.density
            atm[ATM_START], atm[ATM_END] = fog.start, fog.end
            if fog.mode == GL_LINEAR and fog.start == fog.end:
                atm[ATM_END] = float(fog.start) + 1e-30
        st.atm = atm
        cm = _CM[self.rs.color_material_mode] if en[GL_COLOR_MATERIAL] else CM_NONE
        face = self.rs.color_material_face
        st.cm_front = cm if face in (GL_FRONT, GL_FRONT_AND_BACK) else CM_NONE
        st.cm_back = cm if face in (GL_BACK, GL_FRONT_AND_BACK) else CM_NONE
        st.two_side = st.lighting and bool(lm.two_side)
        sm = self.rs.shade_model
        st.shade = FLAT if sm == GL_FLAT else (PHONG if sm == GL_PHONG_WIN and st.lighting
                                               else GOURAUD)
        st.viewport = self.rs.viewport
        st.depth_range = self.rs.depth_range
        st.cull = _CULL[self.rs.cull_face_mode] if en[GL_CULL_FACE] else CULL_NONE
        st.ccw_front = self.rs.front_face == GL_CCW
        st.depth_test = bool(en[GL_DEPTH_TEST]) and self.depth_bits > 0
        st.depth_func = int(self.rs.depth_func) - 0x0200
        st.depth_write = st.depth_test and bool(self.rs.depth_mask)
        st.scissor = self.rs.scissor if en[GL_SCISSOR_TEST] else None
        f = self.frag
        if en[GL_POLYGON_OFFSET_FILL] and (f.offset_factor or f.offset_units):
            st.polygon_offset = (f.offset_factor, f.offset_units * POLYGON_OFFSET_R)
        st.ops = _ops.pack(
            alpha_test=en[GL_ALPHA_TEST], alpha_func=f.alpha_func - GL_NEVER,
            alpha_ref=f.alpha_ref, stencil_test=en[GL_STENCIL_TEST] and self.stencil_bits > 0,
            stencil_func=f.stencil_func - GL_NEVER, stencil_ref=f.stencil_ref,
            stencil_value_mask=f.stencil_value_mask, stencil_fail=_STENCIL_OPS[f.stencil_fail],
            stencil_zfail=_STENCIL_OPS[f.stencil_zfail],
            stencil_zpass=_STENCIL_OPS[f.stencil_zpass], stencil_writemask=f.stencil_writemask,
            blend=en[GL_BLEND], eq_rgb=_EQUATIONS[f.blend_eq_rgb],
            eq_alpha=_EQUATIONS[f.blend_eq_alpha], src_rgb=_FACTORS[f.blend_src_rgb],
            dst_rgb=_FACTORS[f.blend_dst_rgb], src_alpha=_FACTORS[f.blend_src_alpha],
            dst_alpha=_FACTORS[f.blend_dst_alpha], blend_color=f.blend_color,
            color_mask=f.color_mask, logic_op=en[GL_COLOR_LOGIC_OP],
            logic_code=f.logic_op - GL_CLEAR, stencil_back=self._stencil_back())
        st.clip_planes = self.user_clip_planes()
        packs = []
        for i in self.texture_units():
            env = self.unit(i).env
            packs.append(pack(self.unit_texture(i), _ENV_NAMES[env["mode"]], env["color"],
                              env["lod_bias"], env["combine"]))
        if len(packs) == 1:
            st.texture = packs[0]
        elif packs:                     # the units in order: Geometry.T has 4 columns each
            st.texture = pack_units(packs)
        return st

    def draw_state(self) -> DrawState:
        """The :class:`~shadelab.raster.pipeline.DrawState` of the current state (what is
        pending is drawn first): lights, materials and light model for lighting one point
        (the raster position), depth, scissor and viewport for pixel fragments."""
        self.state_change()
        snapshots, self.snapshots = self.snapshots, []       # the current material only
        try:
            return self._build_draw_state()
        finally:
            self.snapshots = snapshots

    def _flush(self):
        depth_only = False
        try:
            depth_only = self._flush_draws()
        finally:
            # no draw took it; a flush that drew only depth leaves it for the next one
            if self._clear_pending is not None and not depth_only:
                self._apply_clear()

    def _flush_draws(self):
        """Draw what is pending; True when it drew triangles that write depth only
        (``ordered.depth_only``: the colour buffers untouched)."""
        self._close_quads()
        if not self.pending:
            return False
        chunks, self.pending = self.pending, []
        self.pending_n = 0
        Ts = [c[8] for c in chunks]
        restart = np.concatenate([c[9] for c in chunks])
        fogc = np.concatenate([c[10] for c in chunks])
        chunks = [c[:8] for c in chunks]
        if len(chunks) == 1:
            P, N, K, C, S, F, R, CV = chunks[0]
        else:
            P, N, K, C, S, F, R, CV = (np.concatenate(a) for a in zip(*chunks))
        T = None
        if all(t is not None for t in Ts):
            T = Ts[0] if len(Ts) == 1 else np.concatenate(Ts)
        if C.strides[0] == 0 and not self._needs_vertex_colors():
            C = C[:1]                   # one uniform colour (a broadcast view)
        st = self._build_draw_state()
        self.snapshots = []
        self.snapshot_id = -1
        geo = Geometry(P, N, K, C, S, F, R, CV, T)
        if self.enabled[GL_FOG] and self.fog.coord_src == GL_FOG_COORDINATE:
            geo.fog = fogc              # glFogCoord's values in place of the eye distance
        if F.shape[1] != 3:
            self._draw_points_lines(geo, st, restart)
            return False
        if self.rs.polygon_mode != [GL_FILL, GL_FILL]:
            self._draw_polygon_modes(geo, st, restart)
            return False
        self._draw_triangles(geo, st)
        return _ord.depth_only(_ops.fragment_state(st), self.stencil is not None)

    def vertex_colors(self, geo: Geometry, st: DrawState) -> np.ndarray:
        """(n, 4) float32: the colours ``geo``'s vertices are drawn with (lit, front side,
        when ``st`` lights), for feedback."""
        n = len(geo.P)
        if not st.lighting:
            return np.broadcast_to(np.asarray(geo.C, f32), (n, 4)) if len(geo.C) != n else geo.C
        from ..raster import pipeline as _p
        cols = np.ascontiguousarray(geo.C[:, :3], f32) if len(geo.C) == n else None
        vp, vs = _p._light(geo.P, geo.N, geo.vmat, cols, int(st.cm_front), _p._lights(st),
                           st.mats_f, st.model, np.ones(n, np.uint8))
        return np.column_stack([vp + vs, _p._alphas(geo, st)[0]]).astype(f32)

    def _stencil_back(self):
        """Back faces' stencil state as ``ops.pack`` takes it: GL_EXT_stencil_two_side's
        while GL_STENCIL_TEST_TWO_SIDE_EXT is on, else GL 2.0's (glStencil*Separate)."""
        f = self.frag
        b = f.stencil_back_ext if self.enabled[GL_STENCIL_TEST_TWO_SIDE_EXT] else f.stencil_back
        return (b[0] - GL_NEVER, b[1], b[2], _STENCIL_OPS[b[3]], _STENCIL_OPS[b[4]],
                _STENCIL_OPS[b[5]], b[6])

    def _raster(self, geo, st):
        """Draw triangles: once per sample into the multisample buffer with one
        (``Context(samples=4)``, GL_MULTISAMPLE on), else into the buffers themselves."""
        if not (self.samples and self.enabled[GL_MULTISAMPLE]):
            draw(self, geo, st)
            return
        from . import multisample
        if self.sample_buffer is None:
            self.sample_buffer = multisample.SampleBuffer(self)
        value, invert = self.sample_coverage
        mask = multisample.coverage_mask(self.enabled[GL_SAMPLE_COVERAGE], value, invert)
        self.sample_buffer.draw(self, geo, st, lambda g, s: draw(self, g, s), mask,
                                self.enabled[GL_SAMPLE_ALPHA_TO_COVERAGE],
                                self.enabled[GL_SAMPLE_ALPHA_TO_ONE])

    def _draw_triangles(self, geo, st):
        if self.render_mode == GL_FEEDBACK:
            from .api.feedback import feedback_primitives
            feedback_primitives(self, geo, st, self.vertex_colors(geo, st))
            return
        if self.render_mode != GL_RENDER:       # GL_SELECT: hits only, no pixels
            from .api.selection import select_primitives
            select_primitives(self, geo, st)
            return
        if not self.enabled[GL_POLYGON_STIPPLE] or self.polygon_stipple.all():
            self._raster(geo, st)
            return
        # the stipple discards fragments before any test or write: the masked pixels keep
        # what they held before the draw
        from .api.stipple import window_mask
        off = ~window_mask(self.polygon_stipple, self.height, self.width)
        bufs = [self.color, self.alpha, self.vis.depth, self.vis.tri]
        if self.stencil is not None:
            bufs.append(self.stencil)
        saved = [b[off] for b in bufs]
        self._raster(geo, st)
        for b, v in zip(bufs, saved):
            b[off] = v

    def _draw_polygon_modes(self, geo, st, edges):
        """glPolygonMode other than GL_FILL: each triangle faces front or back (culled as
        GL_CULL_FACE says), then is filled, or drawn as its polygon edges (``edges`` (m, 3)
        bool) or its vertices with the line and point state, lit with the side it faces."""
        c = np.asarray(geo.clip, np.float64)[geo.faces]          # (m, 3, 4)
        det = np.linalg.det(c[:, :, (0, 1, 3)])                   # sign of the window area
        front = (det > 0) == bool(st.ccw_front)
        keep = np.ones(len(det), bool)
        if st.cull in (CULL_BACK, CULL_BOTH):
            keep &= front
        if st.cull in (CULL_FRONT, CULL_BOTH):
            keep &= ~front
        rs = self.rs
        # runs of triangles facing one way, in submission order (llvmpipe draws each
        # triangle's fill, edges or vertices in turn: where they meet at one depth, the
        # first wins); with one mode for both sides, one run each way is the same picture
        runs = [(True, keep & front), (False, keep & ~front)]
        if rs.polygon_mode[0] != rs.polygon_mode[1]:
            idx = np.flatnonzero(keep)
            cut = np.flatnonzero(np.diff(front[idx].astype(np.int8))) + 1
            runs = []
            for part in np.split(idx, cut):
                if len(part):
                    sel = np.zeros(len(det), bool)
                    sel[part] = True
                    runs.append((bool(front[part[0]]), sel))
        for side, sel in runs:
            mode = rs.polygon_mode[0 if side else 1]
            if not sel.any():
                continue
            faces, prov = geo.faces[sel], geo.prov[sel]
            sst, sgeo = st, geo
            if not side and st.two_side:         # back faces: the back material and -N
                sst = self._build_draw_state()
                sst.mats_f, sst.alpha_f, sst.cm_front = st.mats_b, st.alpha_b, st.cm_back
                sgeo = Geometry(geo.P, -geo.N, geo.clip, geo.C, geo.vmat, geo.faces, geo.prov,
                                geo.CV, geo.T)
                sgeo.fog = geo.fog
            if mode == GL_FILL:
                g = Geometry(geo.P, geo.N, geo.clip, geo.C, geo.vmat, faces, prov, geo.CV, geo.T)
                g.fog = geo.fog
                self._draw_triangles(g, st)
            elif mode == GL_LINE and st.clip_planes is not None:
                g, lst = _clipped_polygon_edges(sgeo, sst, faces, prov, edges[sel],
                                                self.width, self.height)
                self._draw_points_lines(g, lst, np.ones(len(g.faces), bool))
            elif mode == GL_LINE:
                # each triangle's edges in the order of Mesa's unfilled stage: f2 -> f0,
                # f0 -> f1, f1 -> f2 (where fragments meet at one depth the first wins)
                e = edges[sel][:, _EDGE_ORDER]
                segs = np.stack([faces[:, _EDGE_ORDER], faces], -1)[e]   # (k, 2)
                lprov = np.repeat(prov, 3)[e.reshape(-1)]
                g = Geometry(sgeo.P, sgeo.N, sgeo.clip, sgeo.C, sgeo.vmat, segs, lprov,
                             sgeo.CV, sgeo.T)
                g.fog = sgeo.fog
                self._draw_points_lines(g, sst, np.ones(len(segs), bool))
            else:
                pts = faces[edges[sel]]
                g = Geometry(sgeo.P, sgeo.N, sgeo.clip, sgeo.C, sgeo.vmat, pts[:, None], pts,
                             sgeo.CV, sgeo.T)
                g.fog = sgeo.fog
                self._draw_points_lines(g, sst, None)

    def _draw_points_lines(self, geo, st, restart):
        """Points (faces (m, 1)) or line segments (m, 2) with the point and line state."""
        if self.render_mode == GL_FEEDBACK:
            from .api.feedback import feedback_primitives
            feedback_primitives(self, geo, st, self.vertex_colors(geo, st), restart)
            return
        if self.render_mode != GL_RENDER:       # GL_SELECT: hits only, no pixels
            from .api.selection import select_primitives
            select_primitives(self, geo, st)
            return
        rs = self.rs
        if geo.faces.shape[1] == 1:
            lines.draw(self, geo, st, lines.POINTS, rs.point_size,
                       smooth=bool(self.enabled[GL_POINT_SMOOTH]))
            return
        stipple = rs.line_stipple if self.enabled[GL_LINE_STIPPLE] else None
        counters = None
        if stipple is not None:
            counters = lines.stipple_counters(geo, st, restart, self.width, self.height)
        lines.draw(self, geo, st, lines.LINES, rs.line_width, stipple, counters,
                   smooth=bool(self.enabled[GL_LINE_SMOOTH]))


_EDGE_ORDER = [2, 0, 1]      # edge k of a triangle joins vertex _EDGE_ORDER[k] to vertex k


def _clipped_polygon_edges(geo, st, faces, prov, edges, width, height):
    """glPolygonMode(GL_LINE) under user clip planes, as llvmpipe draws it: the triangles
    ``faces`` (m, 3) are clipped first and the edges of what is left drawn, the flagged
    (``edges`` (m, 3) bool) original edges cut at the planes and the new edges along the
    planes. Returns (Geometry of the segments, the DrawState to draw them with: no user
    planes, the segments being clipped already)."""
    from ..raster.clip import clip_triangles
    faces = np.ascontiguousarray(faces, np.int64)
    cr = clip_triangles(np.asarray(geo.clip, np.float64), faces, width, height,
                        st.clip_planes)
    n0 = cr.n_orig
    segs, sprov = [], []
    whole = cr.faces.max(axis=1) < n0 if len(cr.faces) else np.zeros(0, bool)
    src = cr.face_src[whole]
    e = edges[src]
    f = faces[src]
    segs.append(np.stack([f, np.roll(f, -1, axis=1)], -1)[e])
    sprov.append(np.repeat(prov[src], 3)[e.reshape(-1)])
    ns = cr.new_src
    starts = np.flatnonzero(np.r_[True, ns[1:] != ns[:-1]]) if len(ns) else np.zeros(0, int)
    ends = np.r_[starts[1:], len(ns)].astype(int)
    for a, b in zip(starts, ends):
        t = int(ns[a])
        w = cr.new_w[a:b]
        m = b - a
        for i in range(m):
            j = (i + 1) % m
            flag = True                 # an edge along a plane: drawn
            for k in range(3):          # on original edge k (corner k to k + 1)?
                third = (k + 2) % 3
                if w[i, third] == 0.0 and w[j, third] == 0.0:
                    flag = bool(edges[t, k])
                    break
            if flag:
                segs.append(np.array([[n0 + a + i, n0 + a + j]], np.int64))
                sprov.append(np.array([prov[t]], np.int64))
    segs = np.concatenate(segs).astype(np.int64).reshape(-1, 2)
    sprov = np.concatenate(sprov).astype(np.int64)
    first = faces[ns, 0] if len(ns) else np.zeros(0, np.int64)
    lst = DrawState(**{k: getattr(st, k) for k in DrawState.__slots__})
    lst.clip_planes = None
    n = len(geo.P)
    C, CV = geo.C, geo.CV
    if st.lighting and len(ns) and st.model[SEPARATE_SPECULAR] == 0.0:
        # OpenGL lights the vertices before clipping: the new vertices get the lit
        # colours interpolated (not lit at an interpolated normal), drawn unlit
        from ..raster import pipeline as _p
        cols = np.ascontiguousarray(geo.C[:, :3], f32) if len(geo.C) == n else None
        vp, vs = _p._light(geo.P, geo.N, geo.vmat, cols, int(st.cm_front), _p._lights(st),
                           st.mats_f, st.model, np.ones(n, np.uint8))
        C = np.column_stack([vp + vs, _p._alphas(geo, st)[0]]).astype(f32)
        CV = np.ones(n, bool)
        lst.lighting = False
    C = C if len(C) != n else cr.extend(np.ascontiguousarray(C), faces)
    P, N = cr.extend(geo.P, faces), cr.extend(geo.N, faces)
    T = None if geo.T is None else cr.extend(geo.T, faces)
    vmat = np.concatenate([geo.vmat, np.asarray(geo.vmat)[first]]).astype(geo.vmat.dtype)
    CV = np.concatenate([CV, np.asarray(CV)[first]])
    g = Geometry(P, N, cr.clip, C, vmat, segs, sprov, CV, T)
    if geo.fog is not None:
        g.fog = cr.extend(np.ascontiguousarray(geo.fog, f32), faces)
    return g, lst


def _light_row(L: Light):
    """One enabled GL light as a packed light row (eye space)."""
    amb, dif, spe = (np.asarray(a[:3], np.float64) for a in (L.ambient, L.diffuse, L.specular))
    pos = L.position
    cutoff = float(L.spot_cutoff)
    sdir = np.asarray(L.spot_direction, np.float64)
    from ..lighting.packing import COS_CUT, COS_INNER
    if pos[3] == 0.0:
        d = np.asarray(pos[:3], np.float64)
        if cutoff == 180.0:
            return light_row(DIRECTIONAL, d, amb, dif, spe)
        # OpenGL applies the spot cone to w = 0 lights too; the lighting kernel
        # honours a cone on a directional row
        row = light_row(DIRECTIONAL, d, amb, dif, spe, sdir, cutoff, float(L.spot_exponent))
        row[COS_CUT] = row[COS_INNER] = L.cos_cutoff
        return row
    p = np.asarray(pos[:3], np.float64) / float(pos[3])
    att = (float(L.constant), float(L.linear), float(L.quadratic))
    if cutoff == 180.0:
        return light_row(POINT, p, amb, dif, spe, attenuation=att)
    row = light_row(SPOT, p, amb, dif, spe, sdir, cutoff, float(L.spot_exponent), 0.0, att)
    row[COS_CUT] = row[COS_INNER] = L.cos_cutoff
    return row


def _material_row(m: Material) -> np.ndarray:
    row = np.zeros(MATERIAL_WIDTH)
    row[M_AMB:M_AMB + 3] = m.ambient[:3]
    row[M_DIF:M_DIF + 3] = m.diffuse[:3]
    row[M_SPE:M_SPE + 3] = m.specular[:3]
    row[M_EMI:M_EMI + 3] = m.emission[:3]
    row[M_SHINE] = m.shininess
    row[M_ALPHA] = m.diffuse[3]
    return row
