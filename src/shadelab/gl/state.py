"""The lighting state of an OpenGL 2.1 context, with every default of the specification.

Values are stored as OpenGL stores them: float32, light positions and spot
directions in eye coordinates (transformed by the modelview matrix in force
when ``glLight`` was called).
"""

from __future__ import annotations

import math

import numpy as np

from .constants import (GL_ALWAYS, GL_AMBIENT_AND_DIFFUSE, GL_BACK, GL_CCW, GL_COPY, GL_EXP,
                        GL_FRONT_AND_BACK, GL_FUNC_ADD, GL_KEEP, GL_LESS, GL_ONE,
                        GL_SINGLE_COLOR, GL_SMOOTH, GL_ZERO)

f32 = np.float32
MAX_LIGHTS = 8


def vec4(*v) -> np.ndarray:
    return np.array(v, dtype=f32)


class Light:
    """One of GL_LIGHT0..7 (OpenGL 2.1, table 6.9/6.10 defaults)."""

    __slots__ = ("ambient", "diffuse", "specular", "position", "spot_direction",
                 "spot_exponent", "spot_cutoff", "constant", "linear", "quadratic")

    def __init__(self, index: int):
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

    def __init__(self):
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

    def __init__(self):
        self.ambient = vec4(0.2, 0.2, 0.2, 1)
        self.local_viewer = False
        self.two_side = False
        self.color_control = GL_SINGLE_COLOR


class Fog:
    __slots__ = ("mode", "density", "start", "end", "color", "index")

    def __init__(self):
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
                 "color_material_face", "color_material_mode")

    def __init__(self, width, height):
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


class FragmentOps:
    """The per-fragment operations' state (OpenGL 2.1 tables 6.20-6.21 defaults): the alpha
    test, the stencil test and its operations, blending, the logic op, the colour write
    mask, the stencil clear value and polygon offset. Enumerants are GL's values."""

    __slots__ = ("alpha_func", "alpha_ref", "stencil_func", "stencil_ref", "stencil_value_mask",
                 "stencil_fail", "stencil_zfail", "stencil_zpass", "stencil_writemask",
                 "clear_stencil", "blend_src_rgb", "blend_dst_rgb", "blend_src_alpha",
                 "blend_dst_alpha", "blend_eq_rgb", "blend_eq_alpha", "blend_color",
                 "color_mask", "offset_factor", "offset_units", "logic_op")

    def __init__(self):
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
