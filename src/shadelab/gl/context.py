"""The OpenGL context: state, framebuffer, errors, display lists, primitive assembly.

Every ``gl*`` name of :mod:`shadelab.gl` is a method here (``Context.glEnable``)
wrapped by :mod:`shadelab.gl.api` into a module function that acts on the
current context, records errors instead of raising, refuses calls that are
not allowed between ``glBegin`` and ``glEnd`` and compiles display lists.

Geometry is transformed to eye space when it is submitted (with the
modelview in force then, as OpenGL does) and kept in a pending batch; the
batch is drawn in one go (``shadelab.raster.pipeline.draw``, the one pipeline) when state that affects drawing
changes, or at ``glFinish``/``glFlush``/``glReadPixels``/``glClear``.
Consecutive primitives with the same state thus cost one pass of the
rasterizer, while pixels come out as if each had been drawn on its own.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..lighting.packing import (AMB, ATM_COLOR, ATM_DENSITY, ATM_END, ATM_EXP, ATM_EXP2,
                                ATM_LINEAR, ATM_MODE, ATM_START, ATM_WIDTH, CM_AMBIENT,
                                CM_AMBIENT_AND_DIFFUSE, CM_DIFFUSE, CM_EMISSION, CM_NONE,
                                CM_SPECULAR, DIF, DIRECTIONAL, G_AMB, LIGHT_WIDTH, LOCAL_VIEWER,
                                M_ALPHA, M_AMB, M_DIF, M_EMI, M_SHINE, M_SPE, MATERIAL_WIDTH,
                                MODEL_WIDTH, OVERFLOW, OVERFLOW_CLAMP, POINT, SEPARATE_SPECULAR,
                                SPE, SPEC_BLINN, SPEC_MODE, SPOT, VIEW_DIR, light_row)
from ..raster.kernels import CULL_BACK, CULL_BOTH, CULL_FRONT, CULL_NONE, VisBuffer
from . import matrix as mx
from .constants import *  # noqa: F401,F403  (the enumerants, by their GL names)
from .constants import (GL_QUADS, GL_ALPHA, GL_AMBIENT, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_BLUE,
                        GL_BYTE, GL_CCW, GL_COLOR_ARRAY, GL_COLOR_BUFFER_BIT,
                        GL_COLOR_MATERIAL, GL_COMPILE, GL_COMPILE_AND_EXECUTE,
                        GL_CONSTANT_ATTENUATION, GL_CULL_FACE, GL_CW, GL_DEPTH_BUFFER_BIT,
                        GL_DEPTH_COMPONENT, GL_DEPTH_TEST, GL_DIFFUSE, GL_DOUBLE, GL_EMISSION,
                        GL_EXP, GL_EXP2, GL_FLAT, GL_FLOAT, GL_FOG, GL_FOG_COLOR, GL_FOG_DENSITY,
                        GL_FOG_END, GL_FOG_INDEX, GL_FOG_MODE, GL_FOG_START, GL_FRONT,
                        GL_FRONT_AND_BACK, GL_GREEN, GL_INT, GL_INVALID_ENUM,
                        GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_LIGHT0, GL_LIGHT_MODEL_AMBIENT,
                        GL_LIGHT_MODEL_COLOR_CONTROL, GL_LIGHT_MODEL_LOCAL_VIEWER,
                        GL_LIGHT_MODEL_TWO_SIDE, GL_LIGHTING, GL_LINEAR, GL_LINEAR_ATTENUATION,
                        GL_LUMINANCE, GL_MODELVIEW, GL_NO_ERROR, GL_NORMAL_ARRAY, GL_NORMALIZE,
                        GL_PHONG_WIN, GL_POSITION, GL_PROJECTION, GL_QUADRATIC_ATTENUATION,
                        GL_RED, GL_RESCALE_NORMAL, GL_RGB, GL_RGBA, GL_SCISSOR_TEST,
                        GL_SEPARATE_SPECULAR_COLOR, GL_SHININESS, GL_SHORT, GL_SINGLE_COLOR,
                        GL_SMOOTH, GL_SPECULAR, GL_SPOT_CUTOFF, GL_SPOT_DIRECTION,
                        GL_SPOT_EXPONENT, GL_STACK_OVERFLOW, GL_STACK_UNDERFLOW, GL_TEXTURE,
                        GL_UNSIGNED_BYTE, GL_UNSIGNED_INT, GL_UNSIGNED_SHORT, GL_VERTEX_ARRAY,
                        GL_ACCUM_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_COLOR_INDEXES,
                        GL_BGRA, GL_BGR, GL_LUMINANCE_ALPHA)
from ..raster.pipeline import FLAT, GOURAUD, PHONG, DrawState, Geometry, draw
from .geometry import TRIANGLE_MODES, decompose
from .state import MAX_LIGHTS, Fog, Light, LightModel, Material, Raster

f32 = np.float32

__all__ = ["Context", "GLError", "current_context"]

MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 32
MAX_TEXTURE_STACK_DEPTH = 10
MAX_LIST_NESTING = 64
MAX_VIEWPORT_DIMS = 16384
MAX_SPOT_EXPONENT = 128.0
MAX_SHININESS = 128.0

# capabilities glEnable accepts; the ones that change drawing are implemented,
# the rest either change nothing shadelab draws (points, lines, dithering) or
# are out of its scope and refuse to be switched on (see UNSUPPORTED_CAPS).
_LIGHTS = tuple(GL_LIGHT0 + i for i in range(MAX_LIGHTS))
_DRAW_CAPS = (GL_LIGHTING, GL_COLOR_MATERIAL, GL_FOG, GL_DEPTH_TEST, GL_CULL_FACE,
              GL_SCISSOR_TEST) + _LIGHTS
_VERTEX_CAPS = (GL_NORMALIZE, GL_RESCALE_NORMAL)
_HARMLESS_CAPS = {0x0BD0: True,     # GL_DITHER (on by default; 8-bit output is not dithered)
                  0x0B10: False,    # GL_POINT_SMOOTH
                  0x0B20: False,    # GL_LINE_SMOOTH
                  0x0B24: False,    # GL_LINE_STIPPLE
                  0x809D: True,     # GL_MULTISAMPLE (no multisample buffer: no effect)
                  0x0D80: False,    # GL_AUTO_NORMAL (evaluators are not supported)
                  0x8642: False}    # GL_PROGRAM_POINT_SIZE / GL_VERTEX_PROGRAM_POINT_SIZE
UNSUPPORTED_CAPS = {
    0x0BE2: "GL_BLEND", 0x0DE1: "GL_TEXTURE_2D", 0x0DE0: "GL_TEXTURE_1D", 0x806F: "GL_TEXTURE_3D",
    0x8513: "GL_TEXTURE_CUBE_MAP", 0x0BC0: "GL_ALPHA_TEST", 0x0B90: "GL_STENCIL_TEST",
    0x0B41: "GL_POLYGON_SMOOTH", 0x8037: "GL_POLYGON_OFFSET_FILL", 0x2A02: "GL_POLYGON_OFFSET_LINE",
    0x2A01: "GL_POLYGON_OFFSET_POINT", 0x0B42: "GL_POLYGON_STIPPLE", 0x0C60: "GL_TEXTURE_GEN_S",
    0x0C61: "GL_TEXTURE_GEN_T", 0x0C62: "GL_TEXTURE_GEN_R", 0x0C63: "GL_TEXTURE_GEN_Q",
    0x0BF2: "GL_COLOR_LOGIC_OP", 0x0BF1: "GL_INDEX_LOGIC_OP", 0x809E: "GL_SAMPLE_ALPHA_TO_COVERAGE",
    0x3000: "GL_CLIP_PLANE0", 0x3001: "GL_CLIP_PLANE1", 0x3002: "GL_CLIP_PLANE2",
    0x3003: "GL_CLIP_PLANE3", 0x3004: "GL_CLIP_PLANE4", 0x3005: "GL_CLIP_PLANE5",
    0x8458: "GL_COLOR_SUM", 0x8620: "GL_VERTEX_PROGRAM_ARB", 0x8804: "GL_FRAGMENT_PROGRAM_ARB",
    0x0D90: "GL_MAP1_COLOR_4", 0x0DB0: "GL_MAP2_COLOR_4", 0x0DB7: "GL_MAP2_VERTEX_3",
    0x0D97: "GL_MAP1_VERTEX_3", 0x0BF0: "GL_LOGIC_OP",
}

_CULL = {GL_FRONT: CULL_FRONT, GL_BACK: CULL_BACK, GL_FRONT_AND_BACK: CULL_BOTH}
_CM = {GL_AMBIENT: CM_AMBIENT, GL_DIFFUSE: CM_DIFFUSE, GL_AMBIENT_AND_DIFFUSE: CM_AMBIENT_AND_DIFFUSE,
       GL_SPECULAR: CM_SPECULAR, GL_EMISSION: CM_EMISSION}
_TYPES = {GL_BYTE: np.int8, GL_UNSIGNED_BYTE: np.uint8, GL_SHORT: np.int16,
          GL_UNSIGNED_SHORT: np.uint16, GL_INT: np.int32, GL_UNSIGNED_INT: np.uint32,
          GL_FLOAT: np.float32, GL_DOUBLE: np.float64}


class GLError(Exception):
    """Raised inside a GL call to record ``code`` for ``glGetError`` and abandon the call."""

    def __init__(self, code: int, why: str = ""):
        super().__init__(f"{code:#06x} {why}")
        self.code = code


_current: "Context | None" = None


def current_context() -> "Context | None":
    """The context GL calls act on (None before the first ``Context``)."""
    return _current


def _vec(values, n, what, dtype=f32):
    """A Python sequence or array of exactly ``n`` numbers (more are ignored, like C)."""
    a = np.asarray(values, dtype=np.float64).reshape(-1)
    if a.size < n:
        raise ValueError(f"{what}: expected {n} values, got {a.size}")
    return a[:n].astype(dtype)


def _int_color(v):
    """Integer colour components to floats: [-2^31, 2^31 - 1] -> [-1, 1] (GL 2.1 table 2.9)."""
    return ((2.0 * np.asarray(v, np.float64) + 1.0) / (2.0 ** 32 - 1.0)).astype(f32)


# --------------------------------------------------------------------------------------
# transform kernels
# --------------------------------------------------------------------------------------

@njit(parallel=True, cache=True)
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


@njit(parallel=True, cache=True)
def _clear(color, alpha, depth, x0, y0, x1, y1, do_color, do_depth, r, g, b, a, d):
    for y in prange(y0, y1):
        for x in range(x0, x1):
            if do_color:
                color[y, x, 0] = r
                color[y, x, 1] = g
                color[y, x, 2] = b
                alpha[y, x] = a
            if do_depth:
                depth[y, x] = d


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
    between glBegin and glEnd.
    """

    __slots__ = ("V", "N", "C", "n_inherit", "c_inherit", "last_n", "last_c", "faces", "prov",
                 "mat_events", "quads02", "live", "CV")

    def __init__(self, V, N, C, faces, prov, n_inherit=0, c_inherit=0, last_n=None, last_c=None,
                 mat_events=(), quads02=None, live=False, CV=None):
        self.V, self.N, self.C = V, N, C
        # CV (n,) bool: the colour is a per-vertex attribute (set between glBegin and glEnd,
        # or a colour array) rather than the current colour for the whole draw
        self.CV = np.zeros(len(V), bool) if CV is None else CV
        self.faces, self.prov = faces, prov
        self.n_inherit, self.c_inherit = n_inherit, c_inherit
        self.last_n, self.last_c = last_n, last_c
        self.mat_events = list(mat_events)
        self.quads02 = quads02      # GL_QUADS: faces of the v0-v2 split (see geometry.py)
        self.live = live            # immediate mode: the current values were set already


class _Builder:
    """Collects one glBegin/glEnd block."""

    def __init__(self, mode, normal, color):
        self.mode = mode
        self.v = []
        self.n = []
        self.c = []
        self.normal = normal            # None: not known (compiling a list)
        self.color = color
        self.n_set = normal is not None
        self.c_set = color is not None
        self.n_inherit = 0
        self.c_inherit = 0
        self.c_inside = False
        self.mat_events = []

    def vertex(self, x, y, z, w):
        if not self.n_set:
            self.n_inherit += 1
        if not self.c_set:
            self.c_inherit += 1
        self.v.append((x, y, z, w))
        self.n.append(self.normal if self.normal is not None else (0.0, 0.0, 1.0))
        self.c.append(self.color if self.color is not None else (1.0, 1.0, 1.0, 1.0))

    def prim(self, last_n, last_c, live):
        V = np.array(self.v, f32).reshape(-1, 4)
        faces, prov = decompose(self.mode, len(V))
        q02 = decompose(self.mode, len(V), True)[0] if self.mode == GL_QUADS and live else None
        return Prim(V, np.array(self.n, f32).reshape(-1, 3), np.array(self.c, f32).reshape(-1, 4),
                    faces, prov, self.n_inherit, self.c_inherit, last_n, last_c,
                    self.mat_events, q02, live, np.full(len(V), self.c_inside))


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
                    and not out[-1][1].mat_events):
                out[-1] = ("prim", _merge(out[-1][1], op[1]))
            else:
                out.append(op)
        self.ops = out


def _merge(a: Prim, b: Prim) -> Prim:
    V = np.concatenate([a.V, b.V])
    N = np.concatenate([a.N, b.N])
    C = np.concatenate([a.C, b.C])
    n0 = len(a.V)
    n_inh, c_inh = a.n_inherit, a.c_inherit
    # b's inherited leading attributes come from a's last value when a set one
    if b.n_inherit:
        if a.last_n is not None:
            N[n0:n0 + b.n_inherit] = a.last_n
        elif n_inh == n0:
            n_inh = n0 + b.n_inherit
    if b.c_inherit:
        if a.last_c is not None:
            C[n0:n0 + b.c_inherit] = a.last_c
        elif c_inh == n0:
            c_inh = n0 + b.c_inherit
    last_n = b.last_n if b.last_n is not None else a.last_n
    last_c = b.last_c if b.last_c is not None else a.last_c
    if (a.n_inherit < n0 and b.n_inherit and a.last_n is None) or \
            (a.c_inherit < n0 and b.c_inherit and a.last_c is None):
        raise AssertionError("inconsistent inherit state")   # cannot happen: see _Builder
    return Prim(V, N, C, np.concatenate([a.faces, b.faces + n0]),
                np.concatenate([a.prov, b.prov + n0]), n_inh, c_inh, last_n, last_c,
                CV=np.concatenate([a.CV, b.CV]))


# --------------------------------------------------------------------------------------
# the context
# --------------------------------------------------------------------------------------

class Context:
    """An OpenGL 1.x/2.1 fixed-function context with an RGBA8 + 24-bit depth framebuffer.

    ``Context(width, height)`` is made current on creation; as a context
    manager it is made current on entry and the previous one restored on exit.

    Attributes
    ----------
    color : (height, width, 3) float32
        The colour buffer, window order (row 0 at the bottom), before the
        8-bit conversion ``glReadPixels`` does.
    alpha : (height, width) float32
    vis : shadelab.raster.kernels.VisBuffer
        Depth and the per-pixel triangle ids of the rasterizer.
    """

    def __init__(self, width: int, height: int):
        width, height = int(width), int(height)
        if not (1 <= width <= MAX_VIEWPORT_DIMS and 1 <= height <= MAX_VIEWPORT_DIMS):
            raise ValueError(f"Context: width and height must be 1..{MAX_VIEWPORT_DIMS}, "
                             f"got {width}x{height}")
        self.width, self.height = width, height
        from .shapes import reset_teapot
        reset_teapot()
        self.color = np.zeros((height, width, 3), f32)
        self.alpha = np.zeros((height, width), f32)
        self.vis = VisBuffer(width, height)
        self.next_tri_id = 0
        self.error = GL_NO_ERROR
        self.enabled = {c: False for c in _DRAW_CAPS + _VERTEX_CAPS}
        self.enabled.update(_HARMLESS_CAPS)
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.material = [Material(), Material()]          # front, back
        self.light_model = LightModel()
        self.fog = Fog()
        self.rs = Raster(width, height)
        self.matrix_mode = GL_MODELVIEW
        self.stacks = {GL_MODELVIEW: [mx.IDENTITY.copy()], GL_PROJECTION: [mx.IDENTITY.copy()],
                       GL_TEXTURE: [mx.IDENTITY.copy()]}
        self.stack_limits = {GL_MODELVIEW: MAX_MODELVIEW_STACK_DEPTH,
                             GL_PROJECTION: MAX_PROJECTION_STACK_DEPTH,
                             GL_TEXTURE: MAX_TEXTURE_STACK_DEPTH}
        self.current_color = np.array([1, 1, 1, 1], f32)
        self.current_normal = np.array([0, 0, 1], f32)
        self.builder = None                               # inside glBegin/glEnd
        self.list_builder = None                          # glBegin inside glNewList
        self.arrays = {GL_VERTEX_ARRAY: _Array(4), GL_NORMAL_ARRAY: _Array(3),
                       GL_COLOR_ARRAY: _Array(4)}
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
        self.make_current()

    # -- context management -------------------------------------------------------
    def make_current(self):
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
    def set_error(self, code):
        if self.error == GL_NO_ERROR:
            self.error = code

    # -- matrices ---------------------------------------------------------------------
    @property
    def modelview(self):
        return self.stacks[GL_MODELVIEW][-1]

    @property
    def projection(self):
        return self.stacks[GL_PROJECTION][-1]

    def _top(self):
        return self.stacks[self.matrix_mode]

    def _set_top(self, m):
        if self.matrix_mode == GL_PROJECTION:
            self._state_change()
        self._top()[-1] = np.asarray(m, f32)
        if self.matrix_mode == GL_MODELVIEW:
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
    def _state_change(self):
        self._close_quads()
        if self.pending:
            self._flush()

    def bump(self):
        """A state change in Mesa's sense: it ends a run of mergeable GL_QUADS blocks."""
        if self.quad_group:
            self._close_quads()
        self.version += 1

    def _clip_inside(self, V):
        """True when every vertex (object coordinates) is inside the clip volume, in
        Mesa's float32 arithmetic (modelview-projection product, then MVP @ v)."""
        mvp = mx.matmul(self.projection, self.modelview).astype(np.float64)
        c = (np.asarray(V, np.float64) @ mvp.T).astype(f32)
        w = c[:, 3:4]
        return bool(np.all((c[:, :3] <= w) & (c[:, :3] >= -w)))

    def _close_quads(self):
        """Run the pending immediate-mode GL_QUADS: llvmpipe splits them along v0-v2 when
        the whole (merged) draw lies inside the clip volume, else along v1-v3."""
        group, self.quad_group = self.quad_group, []
        if not group:
            return
        inside = all(self._clip_inside(p.V) for p in group)
        for p in group:
            if inside:
                p.faces = p.quads02
            self._run_prim(p)

    def _snapshot(self):
        if self.snapshot_id < 0:
            self.snapshots.append((self.material[0].copy(), self.material[1].copy()))
            self.snapshot_id = len(self.snapshots) - 1
        return self.snapshot_id

    def _material_changed(self):
        self.snapshot_id = -1

    def _track_color_material(self):
        """COLOR_MATERIAL: the tracked material parameters follow the current colour."""
        if not self.enabled[GL_COLOR_MATERIAL]:
            return
        faces = {GL_FRONT: (0,), GL_BACK: (1,), GL_FRONT_AND_BACK: (0, 1)}[
            self.rs.color_material_face]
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
    def _submit(self, V, N, C, faces, prov, S, CV):
        """Queue triangles: object-space V (n, 4), N (n, 3), colours C (n, 4), material
        snapshot ids S (n,), local faces/prov. Positions and normals go to eye space now."""
        n = len(V)
        if n == 0 or len(faces) == 0:
            return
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
        self.pending.append((P, Ne, clip, C, np.asarray(S, np.int32),
                             faces + base, prov + base, np.asarray(CV, bool)))
        self.pending_n += n

    def _run_prim(self, p: Prim):
        """Execute a compiled primitive with the current state."""
        n = len(p.V)
        N, C = p.N, p.C
        if p.n_inherit:
            N = N.copy()
            N[:p.n_inherit] = self.current_normal
        if p.c_inherit == n:
            C = np.broadcast_to(self.current_color, (n, 4))
        elif p.c_inherit:
            C = C.copy()
            C[:p.c_inherit] = self.current_color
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
        self._submit(p.V, N, C, p.faces, p.prov, S, p.CV)
        if p.live:
            return
        if p.last_n is not None:
            self.current_normal = np.array(p.last_n, f32)
        if p.last_c is not None:
            self.current_color = np.array(p.last_c, f32)
            self._track_color_material()

    def _emit(self, p: Prim):
        """A primitive made by a call (glEnd, glDrawArrays, GLU, GLUT): compile it into the
        open display list and/or execute it."""
        if self.compiling is not None:
            self.compiling[2].ops.append(("prim", p))
            if self.compiling[1] == GL_COMPILE:
                return
        self._execute(p)

    def _execute(self, p: Prim):
        if p.quads02 is not None and p.live:
            self.quad_group.append(p)            # may merge with the next GL_QUADS block
            return
        self._close_quads()
        if p.quads02 is not None and self._clip_inside(p.V):
            p.faces = p.quads02                  # glDrawArrays(GL_QUADS) wholly inside
        self._run_prim(p)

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
        st.depth_test = bool(en[GL_DEPTH_TEST])
        st.depth_func = int(self.rs.depth_func) - 0x0200
        st.depth_write = bool(en[GL_DEPTH_TEST]) and bool(self.rs.depth_mask)
        st.scissor = self.rs.scissor if en[GL_SCISSOR_TEST] else None
        return st

    def _flush(self):
        self._close_quads()
        if not self.pending:
            return
        chunks, self.pending = self.pending, []
        self.pending_n = 0
        if len(chunks) == 1:
            P, N, K, C, S, F, R, CV = chunks[0]
        else:
            P, N, K, C, S, F, R, CV = (np.concatenate(a) for a in zip(*chunks))
        if C.strides[0] == 0 and not self._needs_vertex_colors():
            C = C[:1]                   # one uniform colour (a broadcast view)
        st = self._build_draw_state()
        self.snapshots = []
        self.snapshot_id = -1
        draw(self, Geometry(P, N, K, C, S, F, R, CV), st)

    # -- pixels ------------------------------------------------------------------------------
    def rgba8(self) -> np.ndarray:
        """The framebuffer as (height, width, 4) uint8, bottom row first: float
        colour clamped and rounded to nearest even, as Mesa converts."""
        self._flush()
        out = np.empty((self.height, self.width, 4), np.uint8)
        out[..., :3] = _to_unorm8(self.color)
        out[..., 3] = _to_unorm8(self.alpha)
        return out


def _to_unorm8(c):
    c = np.clip(np.nan_to_num(c, nan=0.0), 0.0, 1.0).astype(f32)
    return np.rint(c * f32(255.0)).astype(np.uint8)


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
