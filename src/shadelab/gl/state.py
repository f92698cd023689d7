"""The lighting state of an OpenGL 2.1 context, with every default of the specification.

Values are stored as OpenGL stores them: float32, light positions and spot
directions in eye coordinates (transformed by the modelview matrix in force
when ``glLight`` was called).
"""

from __future__ import annotations

import copy
import math

import numpy as np

from .constants import (GL_ALWAYS, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_CCW, GL_COPY, GL_EXP,
                        GL_FILL, GL_FRONT, GL_FRONT_AND_BACK, GL_FUNC_ADD, GL_KEEP, GL_LESS, GL_ONE,
                        GL_SINGLE_COLOR, GL_SMOOTH, GL_ZERO)

__all__ = [
    "MAX_CLIP_PLANES",
    "MAX_LIGHTS",
    "Evaluators",
    "Fog",
    "FragmentOps",
    "Light",
    "LightModel",
    "Material",
    "PixelTransfer",
    "Raster",
    "RasterPos",
    "f32",
    "vec4",
]

f32 = np.float32
MAX_LIGHTS = 8
MAX_CLIP_PLANES = 6      # user clip planes, GL_CLIP_PLANE0..5 (the context keeps them, eye space)


def vec4(*v: float) -> np.ndarray:
    return np.array(v, dtype=f32)


class Light:
    """One of GL_LIGHT0..7 (OpenGL 2.1, table 6.9/6.10 defaults)."""

    __slots__ = ("ambient", "diffuse", "specular", "position", "spot_direction",
                 "spot_exponent", "spot_cutoff", "constant", "linear", "quadratic")

    def __init__(self, index: int) -> None:
        on = 1.0 if index == 0 else 0.0
        self.ambient = vec4(0, 0, 0, 1)
        self.diffuse = vec4(on, on, on, 1)
        self.specular = vec4(on, on, on, 1)
        self.position = vec4(0, 0, 1, 0)
        self.spot_direction = np.array([0, 0, -1], f32)
        self.spot_exponent = f32(0)
        self.spot_cutoff = f32(180)
        self.constant = f32(1)
        self.linear = f32(0)
        self.quadratic = f32(0)

    def copy(self) -> "Light":
        c = Light.__new__(Light)
        for k in Light.__slots__:
            v = getattr(self, k)
            setattr(c, k, v.copy() if isinstance(v, np.ndarray) else v)
        return c

    @property
    def cos_cutoff(self) -> float:
        """Mesa's ``_CosCutoff``: cos of the cutoff in float32."""
        return float(f32(math.cos(float(self.spot_cutoff) * math.pi / 180.0)))


class Material:
    """One face's material (OpenGL 2.1, table 6.8 defaults)."""

    __slots__ = ("ambient", "diffuse", "specular", "emission", "shininess", "color_indexes")

    def __init__(self) -> None:
        self.ambient = vec4(0.2, 0.2, 0.2, 1)
        self.diffuse = vec4(0.8, 0.8, 0.8, 1)
        self.specular = vec4(0, 0, 0, 1)
        self.emission = vec4(0, 0, 0, 1)
        self.shininess = f32(0)
        # ambient, diffuse, specular indexes of colour-index lighting: kept and
        # returned as OpenGL does, with no effect in RGBA mode
        self.color_indexes = np.array([0, 1, 1], f32)

    def copy(self) -> "Material":
        c = Material.__new__(Material)
        c.ambient, c.diffuse = self.ambient.copy(), self.diffuse.copy()
        c.specular, c.emission = self.specular.copy(), self.emission.copy()
        c.shininess = self.shininess
        c.color_indexes = self.color_indexes.copy()
        return c

    def key(self) -> bytes:
        return (self.ambient.tobytes() + self.diffuse.tobytes() + self.specular.tobytes()
                + self.emission.tobytes() + f32(self.shininess).tobytes())


class LightModel:
    __slots__ = ("ambient", "local_viewer", "two_side", "color_control")

    def __init__(self) -> None:
        self.ambient = vec4(0.2, 0.2, 0.2, 1)
        self.local_viewer = False
        self.two_side = False
        self.color_control = GL_SINGLE_COLOR


class Fog:
    __slots__ = ("mode", "density", "start", "end", "color", "index", "coord_src")

    def __init__(self) -> None:
        self.coord_src = 0x8452            # GL_FRAGMENT_DEPTH (or GL_FOG_COORDINATE 0x8451)
        self.mode = GL_EXP
        self.density = f32(1)
        self.start = f32(0)
        self.end = f32(1)
        self.color = vec4(0, 0, 0, 0)
        self.index = f32(0)


class Raster:
    """Rasterization and per-fragment state."""

    __slots__ = ("shade_model", "front_face", "cull_face_mode", "depth_func", "depth_mask",
                 "depth_range", "clear_color", "clear_depth", "viewport", "scissor",
                 "color_material_face", "color_material_mode", "point_size", "line_width",
                 "line_stipple", "polygon_mode")

    def __init__(self, width: int, height: int) -> None:
        self.shade_model = GL_SMOOTH
        self.front_face = GL_CCW
        self.cull_face_mode = GL_BACK
        self.depth_func = GL_LESS
        self.depth_mask = True
        self.depth_range = (0.0, 1.0)
        self.clear_color = vec4(0, 0, 0, 0)
        self.clear_depth = 1.0
        self.viewport = (0, 0, int(width), int(height))
        self.scissor = (0, 0, int(width), int(height))
        self.color_material_face = GL_FRONT_AND_BACK
        self.color_material_mode = GL_AMBIENT_AND_DIFFUSE
        self.point_size = 1.0
        self.line_width = 1.0
        self.line_stipple = (1, 0xFFFF)             # (factor, pattern)
        self.polygon_mode = [GL_FILL, GL_FILL]      # front, back


class RasterPos:
    """The current raster position (section 2.13, table 6.5 defaults).

    ``window`` (x, y, z, w) float32: window x, y, z and the clip w; ``valid``;
    ``color``, ``secondary`` (4,) float32 in [0, 1]; ``texcoord`` (s, t, r, q);
    ``distance`` from the eye (fog); ``index`` (colour index mode, kept for queries).
    """

    __slots__ = ("window", "valid", "color", "secondary", "texcoord", "distance", "index")

    def __init__(self) -> None:
        self.window = vec4(0, 0, 0, 1)
        self.valid = True
        self.color = vec4(1, 1, 1, 1)
        self.secondary = vec4(0, 0, 0, 1)
        self.texcoord = vec4(0, 0, 0, 1)
        self.distance = f32(0)
        self.index = f32(1)


class PixelTransfer:
    """glPixelZoom and glPixelTransfer state (sections 3.6.3-3.6.5, tables 6.17, 6.18).

    ``zoom`` (x, y); ``scale``, ``bias`` (4,) float32 for R, G, B, A;
    ``depth_scale``, ``depth_bias``; ``map_color``, ``map_stencil`` (bool: the
    RGBA-to-RGBA and stencil-to-stencil lookups on); ``index_shift``, ``index_offset``;
    ``maps`` {GL_PIXEL_MAP_I_TO_I + k: (size,) float64} the ten pixel maps of
    glPixelMap (section 3.6.3, table 6.19: one entry 0 each by default), colour maps
    in [0, 1], index maps integers (not saved by glPushAttrib).
    """

    __slots__ = ("zoom", "scale", "bias", "depth_scale", "depth_bias", "map_color",
                 "map_stencil", "index_shift", "index_offset", "maps")

    def __init__(self) -> None:
        self.zoom = (f32(1), f32(1))
        self.scale = vec4(1, 1, 1, 1)
        self.bias = vec4(0, 0, 0, 0)
        self.depth_scale = f32(1)
        self.depth_bias = f32(0)
        self.map_color = False
        self.map_stencil = False
        self.index_shift = 0
        self.index_offset = 0
        self.maps = {0x0C70 + k: np.zeros(1) for k in range(10)}

    def __deepcopy__(self, memo):
        # glPushAttrib(GL_PIXEL_MODE_BIT) saves all but the pixel maps, which belong to no
        # attribute group (table 6.19; Mesa's neither): the copy shares their dict
        new = PixelTransfer.__new__(PixelTransfer)
        for name in self.__slots__:
            v = getattr(self, name)
            setattr(new, name, v if name == "maps" else copy.deepcopy(v, memo))
        return new


class Evaluators:
    """Evaluator maps and grids (section 5.1, table 6.26 defaults).

    ``maps1[target]`` = (u1, u2, points (order, k) float32) and ``maps2[target]`` =
    (u1, u2, v1, v2, points (uorder, vorder, k) float32), k the target's number of
    components; a target never given a map has its default (order 1, the component
    defaults: (0, 0, 0, 1), normal (0, 0, 1), colour (1, 1, 1, 1), index 1) on [0, 1].
    ``grid1`` = (n, u1, u2), ``grid2`` = (nu, u1, u2, nv, v1, v2).
    """

    __slots__ = ("maps1", "maps2", "grid1", "grid2")

    def __init__(self) -> None:
        self.maps1 = {}
        self.maps2 = {}
        self.grid1 = (1, f32(0), f32(1))
        self.grid2 = (1, f32(0), f32(1), 1, f32(0), f32(1))


class FragmentOps:
    """The per-fragment operations' state (OpenGL 2.1 tables 6.20-6.21 defaults): the alpha
    test, the stencil test and its operations, blending, the logic op, the colour write
    mask, the stencil clear value and polygon offset. Enumerants are GL's values."""

    __slots__ = ("alpha_func", "alpha_ref", "stencil_func", "stencil_ref", "stencil_value_mask",
                 "stencil_fail", "stencil_zfail", "stencil_zpass", "stencil_writemask",
                 "clear_stencil", "blend_src_rgb", "blend_dst_rgb", "blend_src_alpha",
                 "blend_dst_alpha", "blend_eq_rgb", "blend_eq_alpha", "blend_color",
                 "color_mask", "offset_factor", "offset_units", "logic_op", "stencil_back",
                 "stencil_back_ext", "stencil_face")

    def __init__(self) -> None:
        self.alpha_func = GL_ALWAYS
        self.alpha_ref = 0.0
        self.stencil_func = GL_ALWAYS
        self.stencil_ref = 0
        self.stencil_value_mask = 0xFF          # all ones of the 8 stencil bits
        self.stencil_fail = self.stencil_zfail = self.stencil_zpass = GL_KEEP
        self.stencil_writemask = 0xFF
        self.clear_stencil = 0
        self.blend_src_rgb = self.blend_src_alpha = GL_ONE
        self.blend_dst_rgb = self.blend_dst_alpha = GL_ZERO
        self.blend_eq_rgb = self.blend_eq_alpha = GL_FUNC_ADD
        self.blend_color = vec4(0, 0, 0, 0)
        self.color_mask = (True, True, True, True)
        self.offset_factor = 0.0
        self.offset_units = 0.0
        self.logic_op = GL_COPY
        # back faces' stencil state (func, ref, value_mask, fail, zfail, zpass, writemask):
        # GL 2.0's (glStencil*Separate) and GL_EXT_stencil_two_side's, which back faces use
        # while GL_STENCIL_TEST_TWO_SIDE_EXT is on; stencil_face is glActiveStencilFaceEXT's
        self.stencil_back = self.stencil_back_ext = (GL_ALWAYS, 0, 0xFF, GL_KEEP, GL_KEEP,
                                                     GL_KEEP, 0xFF)
        self.stencil_face = GL_FRONT
