"""State queries (OpenGL 2.1 section 6.1): ``glGet*v`` and ``glGetString``.

The light and material queries (``glGetLight*``, ``glGetMaterial*``) are with
their setters in :mod:`.lighting` and :mod:`.materials`; ``glIsEnabled`` is in
:mod:`.capabilities`.
"""

from __future__ import annotations

import numpy as np

from ..constants import (GL_ACCUM_CLEAR_VALUE, GL_ALPHA_BITS, GL_AUX_BUFFERS, GL_DRAW_BUFFER, GL_READ_BUFFER,
                         GL_STEREO, GL_BLUE_BITS, GL_COLOR_ARRAY, GL_COLOR_ARRAY_SIZE,
                         GL_COLOR_ARRAY_STRIDE, GL_COLOR_ARRAY_TYPE, GL_COLOR_CLEAR_VALUE,
                         GL_COLOR_MATERIAL_FACE, GL_COLOR_MATERIAL_PARAMETER, GL_CULL_FACE_MODE,
                         GL_CURRENT_COLOR, GL_CURRENT_NORMAL, GL_DEPTH_BITS, GL_DEPTH_CLEAR_VALUE,
                         GL_DEPTH_FUNC, GL_DEPTH_RANGE, GL_DEPTH_WRITEMASK, GL_DOUBLEBUFFER,
                         GL_EXTENSIONS, GL_FOG_COLOR, GL_FOG_DENSITY, GL_FOG_END, GL_FOG_INDEX,
                         GL_FOG_MODE, GL_FOG_START, GL_FRONT_FACE, GL_GREEN_BITS, GL_INDEX_MODE,
                         GL_INVALID_ENUM, GL_LIGHT_MODEL_AMBIENT, GL_LIGHT_MODEL_COLOR_CONTROL,
                         GL_LIGHT_MODEL_LOCAL_VIEWER, GL_LIGHT_MODEL_TWO_SIDE, GL_LIST_BASE,
                         GL_LIST_INDEX, GL_LIST_MODE, GL_MATRIX_MODE,
                         GL_MAX_CLIP_PLANES, GL_MAX_ELEMENTS_INDICES, GL_MAX_ELEMENTS_VERTICES,
                         GL_MAX_LIGHTS, GL_MAX_LIST_NESTING, GL_MAX_MODELVIEW_STACK_DEPTH,
                         GL_MAX_PROJECTION_STACK_DEPTH, GL_MAX_TEXTURE_STACK_DEPTH,
                         GL_MAX_VIEWPORT_DIMS, GL_MODELVIEW, GL_MODELVIEW_MATRIX,
                         GL_MODELVIEW_STACK_DEPTH, GL_NORMAL_ARRAY, GL_NORMAL_ARRAY_STRIDE,
                         GL_NORMAL_ARRAY_TYPE, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH,
                         GL_PACK_SKIP_PIXELS, GL_PACK_SKIP_ROWS, GL_PROJECTION,
                         GL_PROJECTION_MATRIX, GL_PROJECTION_STACK_DEPTH, GL_RED_BITS, GL_RENDERER, GL_RGBA_MODE, GL_SCISSOR_BOX, GL_SHADE_MODEL,
                         GL_STENCIL_BITS, GL_SUBPIXEL_BITS, GL_TEXTURE, GL_TEXTURE_MATRIX,
                         GL_TEXTURE_STACK_DEPTH, GL_UNPACK_ALIGNMENT, GL_VENDOR, GL_VERSION,
                         GL_VERTEX_ARRAY, GL_VERTEX_ARRAY_SIZE, GL_VERTEX_ARRAY_STRIDE,
                         GL_VERTEX_ARRAY_TYPE, GL_VIEWPORT)
from ..constants import (GL_CURRENT_TEXTURE_COORDS, GL_MAX_TEXTURE_LOD_BIAS, GL_MAX_TEXTURE_SIZE,
                         GL_MAX_TEXTURE_UNITS, GL_TEXTURE0, GL_ACTIVE_TEXTURE,
                         GL_CLIENT_ACTIVE_TEXTURE, GL_TEXTURE_1D, GL_TEXTURE_2D,
                         GL_TEXTURE_BINDING_1D, GL_TEXTURE_BINDING_2D, GL_TEXTURE_COORD_ARRAY,
                         GL_TEXTURE_COORD_ARRAY_SIZE, GL_TEXTURE_COORD_ARRAY_STRIDE,
                         GL_TEXTURE_COORD_ARRAY_TYPE, GL_UNPACK_ROW_LENGTH,
                         GL_UNPACK_SKIP_PIXELS, GL_UNPACK_SKIP_ROWS)
from ..constants import (GL_ALIASED_LINE_WIDTH_RANGE, GL_ALIASED_POINT_SIZE_RANGE, GL_EDGE_FLAG,
                         GL_LINE_STIPPLE_PATTERN, GL_LINE_STIPPLE_REPEAT, GL_LINE_WIDTH,
                         GL_LINE_WIDTH_GRANULARITY, GL_LINE_WIDTH_RANGE, GL_POINT_SIZE,
                         GL_POINT_SIZE_GRANULARITY, GL_POINT_SIZE_RANGE, GL_POLYGON_MODE)
from ..constants import (GL_ALPHA_TEST_FUNC, GL_ALPHA_TEST_REF, GL_BLEND_COLOR, GL_BLEND_DST,
                         GL_BLEND_DST_ALPHA, GL_BLEND_DST_RGB, GL_BLEND_EQUATION_ALPHA,
                         GL_BLEND_EQUATION_RGB, GL_BLEND_SRC, GL_BLEND_SRC_ALPHA,
                         GL_BLEND_SRC_RGB, GL_COLOR_WRITEMASK, GL_POLYGON_OFFSET_FACTOR,
                         GL_POLYGON_OFFSET_UNITS, GL_STENCIL_CLEAR_VALUE, GL_STENCIL_FAIL,
                         GL_STENCIL_FUNC, GL_STENCIL_PASS_DEPTH_FAIL,
                         GL_STENCIL_PASS_DEPTH_PASS, GL_STENCIL_REF, GL_STENCIL_VALUE_MASK,
                         GL_STENCIL_WRITEMASK, GL_LOGIC_OP_MODE)
from ..context import MAX_LINE_WIDTH, MAX_POINT_SIZE
from ..context import MAX_LIST_NESTING, MAX_TEXTURE_UNITS, MAX_VIEWPORT_DIMS, GLError
from ..state import MAX_CLIP_PLANES, MAX_LIGHTS
from .accepted import hint_queries
from .accum import accum_queries
from .fragments import stencil_queries
from .multisample import multisample_queries
from .attrib import attrib_queries
from .buffers import buffer_queries
from .calls import gl
from .evaluators import eval_queries
from .feedback import feedback_queries
from .pixels import pixel_queries
from .rasterpos import raster_queries
from .selection import selection_queries
from .textures import MAX_TEXTURE_SIZE
from .values import float_to_int_color

__all__ = ["glGetBoolean", "glGetBooleanv", "glGetDouble", "glGetDoublev", "glGetFloat",
           "glGetFloatv", "glGetInteger", "glGetIntegerv", "glGetString"]


_COLORISH = {GL_ACCUM_CLEAR_VALUE, GL_CURRENT_COLOR, GL_COLOR_CLEAR_VALUE, GL_LIGHT_MODEL_AMBIENT, GL_FOG_COLOR,
             GL_DEPTH_RANGE, GL_DEPTH_CLEAR_VALUE, GL_CURRENT_NORMAL, GL_ALPHA_TEST_REF,
             GL_BLEND_COLOR}


def _query(ctx, pname):
    """The value of a state variable: a number or a tuple/array (float data)."""
    p = int(pname)
    rs, lm, fog, fr = ctx.rs, ctx.light_model, ctx.fog, ctx.frag
    if p in ctx.enabled:
        return float(ctx.enabled[p])
    if p in ctx.arrays:
        return float(ctx.arrays[p].enabled)
    table = {
        GL_MAX_LIGHTS: MAX_LIGHTS, GL_MAX_MODELVIEW_STACK_DEPTH: ctx.stack_limits[GL_MODELVIEW],
        GL_MAX_PROJECTION_STACK_DEPTH: ctx.stack_limits[GL_PROJECTION],
        GL_MAX_TEXTURE_STACK_DEPTH: ctx.stack_limits[GL_TEXTURE],
        GL_MAX_LIST_NESTING: MAX_LIST_NESTING,
        GL_MAX_CLIP_PLANES: MAX_CLIP_PLANES, GL_SUBPIXEL_BITS: 8,
        GL_MAX_VIEWPORT_DIMS: (MAX_VIEWPORT_DIMS, MAX_VIEWPORT_DIMS),
        GL_RED_BITS: 8, GL_GREEN_BITS: 8, GL_BLUE_BITS: 8, GL_ALPHA_BITS: 8,
        GL_DEPTH_BITS: ctx.depth_bits, GL_STENCIL_BITS: ctx.stencil_bits,
        GL_DOUBLEBUFFER: float(ctx.double_buffer), GL_RGBA_MODE: 1, GL_INDEX_MODE: 0,
        GL_DRAW_BUFFER: ctx.draw_buffer, GL_READ_BUFFER: ctx.read_buffer, GL_AUX_BUFFERS: 0,
        GL_STEREO: 0.0,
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
        0x8450: fog.coord_src, 0x8453: float(ctx.current_fog_coord),   # GL_FOG_COORD_SRC, _CURRENT_FOG_COORD
        GL_CURRENT_COLOR: tuple(ctx.current_color), GL_CURRENT_NORMAL: tuple(ctx.current_normal),
        GL_LIST_INDEX: ctx.compiling[0] if ctx.compiling else 0,
        GL_LIST_MODE: ctx.compiling[1] if ctx.compiling else 0,
        GL_LIST_BASE: ctx.list_base,
        GL_VERTEX_ARRAY_SIZE: ctx.arrays[GL_VERTEX_ARRAY].size,
        GL_VERTEX_ARRAY_TYPE: ctx.arrays[GL_VERTEX_ARRAY].type,
        GL_VERTEX_ARRAY_STRIDE: ctx.arrays[GL_VERTEX_ARRAY].stride,
        GL_NORMAL_ARRAY_TYPE: ctx.arrays[GL_NORMAL_ARRAY].type,
        GL_NORMAL_ARRAY_STRIDE: ctx.arrays[GL_NORMAL_ARRAY].stride,
        0x8454: ctx.arrays[0x8457].type, 0x8455: ctx.arrays[0x8457].stride,  # GL_FOG_COORD_ARRAY_*
        GL_COLOR_ARRAY_SIZE: ctx.arrays[GL_COLOR_ARRAY].size,
        GL_COLOR_ARRAY_TYPE: ctx.arrays[GL_COLOR_ARRAY].type,
        GL_COLOR_ARRAY_STRIDE: ctx.arrays[GL_COLOR_ARRAY].stride,
        GL_PACK_ALIGNMENT: ctx.pack[GL_PACK_ALIGNMENT],
        GL_PACK_ROW_LENGTH: ctx.pack[GL_PACK_ROW_LENGTH],
        GL_PACK_SKIP_ROWS: ctx.pack[GL_PACK_SKIP_ROWS],
        GL_PACK_SKIP_PIXELS: ctx.pack[GL_PACK_SKIP_PIXELS],
        GL_UNPACK_ALIGNMENT: ctx.unpack[GL_UNPACK_ALIGNMENT],
        GL_UNPACK_ROW_LENGTH: ctx.unpack[GL_UNPACK_ROW_LENGTH],
        GL_UNPACK_SKIP_ROWS: ctx.unpack[GL_UNPACK_SKIP_ROWS],
        GL_UNPACK_SKIP_PIXELS: ctx.unpack[GL_UNPACK_SKIP_PIXELS],
        GL_MAX_TEXTURE_SIZE: MAX_TEXTURE_SIZE, GL_MAX_TEXTURE_UNITS: MAX_TEXTURE_UNITS,
        GL_ACTIVE_TEXTURE: GL_TEXTURE0 + ctx.active_texture,
        GL_CLIENT_ACTIVE_TEXTURE: GL_TEXTURE0 + ctx.client_active_texture,
        GL_MAX_TEXTURE_LOD_BIAS: 16.0,
        GL_TEXTURE_BINDING_1D: ctx.texture_binding[GL_TEXTURE_1D],
        GL_TEXTURE_BINDING_2D: ctx.texture_binding[GL_TEXTURE_2D],
        GL_CURRENT_TEXTURE_COORDS: tuple(ctx.current_texcoord if ctx.active_texture == 0
                                          else ctx.multi_texcoord[ctx.active_texture]),
        GL_TEXTURE_COORD_ARRAY_SIZE: ctx.arrays[GL_TEXTURE_COORD_ARRAY].size,
        GL_TEXTURE_COORD_ARRAY_TYPE: ctx.arrays[GL_TEXTURE_COORD_ARRAY].type,
        GL_TEXTURE_COORD_ARRAY_STRIDE: ctx.arrays[GL_TEXTURE_COORD_ARRAY].stride,
        GL_MAX_ELEMENTS_VERTICES: 3000, GL_MAX_ELEMENTS_INDICES: 3000,
        GL_POINT_SIZE: rs.point_size, GL_LINE_WIDTH: rs.line_width,
        GL_POINT_SIZE_RANGE: (1.0, MAX_POINT_SIZE), GL_LINE_WIDTH_RANGE: (1.0, MAX_LINE_WIDTH),
        GL_ALIASED_POINT_SIZE_RANGE: (1.0, MAX_POINT_SIZE),
        GL_ALIASED_LINE_WIDTH_RANGE: (1.0, MAX_LINE_WIDTH),
        GL_POINT_SIZE_GRANULARITY: 0.1, GL_LINE_WIDTH_GRANULARITY: 0.1,
        GL_LINE_STIPPLE_REPEAT: rs.line_stipple[0], GL_LINE_STIPPLE_PATTERN: rs.line_stipple[1],
        GL_POLYGON_MODE: tuple(rs.polygon_mode), GL_EDGE_FLAG: float(ctx.current_edge_flag),
        GL_ALPHA_TEST_FUNC: fr.alpha_func, GL_ALPHA_TEST_REF: fr.alpha_ref,
        GL_STENCIL_FUNC: fr.stencil_func, GL_STENCIL_REF: fr.stencil_ref,
        GL_STENCIL_VALUE_MASK: fr.stencil_value_mask, GL_STENCIL_FAIL: fr.stencil_fail,
        GL_STENCIL_PASS_DEPTH_FAIL: fr.stencil_zfail,
        GL_STENCIL_PASS_DEPTH_PASS: fr.stencil_zpass,
        GL_STENCIL_WRITEMASK: fr.stencil_writemask, GL_STENCIL_CLEAR_VALUE: fr.clear_stencil,
        GL_BLEND_SRC: fr.blend_src_rgb, GL_BLEND_DST: fr.blend_dst_rgb,
        GL_BLEND_SRC_RGB: fr.blend_src_rgb, GL_BLEND_DST_RGB: fr.blend_dst_rgb,
        GL_BLEND_SRC_ALPHA: fr.blend_src_alpha, GL_BLEND_DST_ALPHA: fr.blend_dst_alpha,
        GL_BLEND_EQUATION_RGB: fr.blend_eq_rgb, GL_BLEND_EQUATION_ALPHA: fr.blend_eq_alpha,
        GL_BLEND_COLOR: tuple(float(v) for v in fr.blend_color),
        GL_COLOR_WRITEMASK: tuple(float(m) for m in fr.color_mask),
        GL_POLYGON_OFFSET_FACTOR: fr.offset_factor, GL_POLYGON_OFFSET_UNITS: fr.offset_units,
        GL_LOGIC_OP_MODE: fr.logic_op,
    }
    if p in (GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX):
        mode = {GL_MODELVIEW_MATRIX: GL_MODELVIEW, GL_PROJECTION_MATRIX: GL_PROJECTION,
                GL_TEXTURE_MATRIX: GL_TEXTURE}[p]
        return ctx.stacks[mode][-1].T.copy()           # column-major, as OpenGL returns it
    table.update(raster_queries(ctx))
    table.update(pixel_queries(ctx))
    table.update(eval_queries(ctx))
    table.update(selection_queries(ctx))
    table.update(buffer_queries(ctx))
    table.update(attrib_queries(ctx))
    table.update(hint_queries(ctx))
    table.update(accum_queries(ctx))
    table.update(stencil_queries(ctx))
    table.update(multisample_queries(ctx))
    table.update(feedback_queries(ctx))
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
        return float_to_int_color(np.asarray(v, np.float64)) if isinstance(v, tuple) else \
            np.int32(float_to_int_color(np.array([v]))[0])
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


@gl(compiled=False)
def glGetString(ctx, name):
    """GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS (bytes, as PyOpenGL returns)."""
    from ... import __version__ as v
    table = {GL_VENDOR: b"shadelab", GL_RENDERER: b"shadelab.gl (NumPy/Numba rasterizer)",
             GL_VERSION: f"2.1 shadelab {v}".encode(),
             GL_EXTENSIONS: b"GL_WIN_phong_shading GL_EXT_separate_specular_color "
                            b"GL_EXT_rescale_normal"}
    n = int(name)
    if n not in table:
        raise GLError(GL_INVALID_ENUM)
    return table[n]
