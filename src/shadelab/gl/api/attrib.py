"""Attribute stacks (OpenGL 2.1 section 6.1.14): ``glPushAttrib``/``glPopAttrib`` and
``glPushClientAttrib``/``glPopClientAttrib``.

Each attribute group of the specification's state tables (6.5 to 6.33, the "Attribute"
column) is a row of :data:`GROUPS`: the context fields it holds (dotted paths into the
:class:`~shadelab.gl.context.Context`) and the capabilities whose enables it holds.
``glPushAttrib(mask)`` saves a deep copy of the fields of every group in ``mask``;
``glPopAttrib`` writes them back. Both stacks are 16 deep (GL_MAX_ATTRIB_STACK_DEPTH,
GL_MAX_CLIENT_ATTRIB_STACK_DEPTH); pushing onto a full one sets GL_STACK_OVERFLOW, popping
an empty one GL_STACK_UNDERFLOW, and the state is unchanged. ``glPushAttrib`` and
``glPopAttrib`` are recorded in display lists; the client calls are not (client state).
"""

from __future__ import annotations

import copy

from ..constants import (
    GL_ACCUM_BUFFER_BIT,
    GL_ALPHA_TEST,
    GL_ATTRIB_STACK_DEPTH,
    GL_AUTO_NORMAL,
    GL_BLEND,
    GL_CLIENT_ATTRIB_STACK_DEPTH,
    GL_CLIENT_PIXEL_STORE_BIT,
    GL_CLIENT_VERTEX_ARRAY_BIT,
    GL_CLIP_PLANE0,
    GL_COLOR_BUFFER_BIT,
    GL_COLOR_LOGIC_OP,
    GL_COLOR_MATERIAL,
    GL_CULL_FACE,
    GL_CURRENT_BIT,
    GL_DEPTH_BUFFER_BIT,
    GL_DEPTH_TEST,
    GL_DITHER,
    GL_ENABLE_BIT,
    GL_EVAL_BIT,
    GL_FOG,
    GL_FOG_BIT,
    GL_HINT_BIT,
    GL_LIGHT0,
    GL_LIGHTING,
    GL_LIGHTING_BIT,
    GL_LINE_BIT,
    GL_LINE_SMOOTH,
    GL_LINE_STIPPLE,
    GL_LIST_BIT,
    GL_MAX_ATTRIB_STACK_DEPTH,
    GL_MAX_CLIENT_ATTRIB_STACK_DEPTH,
    GL_MULTISAMPLE,
    GL_MULTISAMPLE_BIT,
    GL_SAMPLE_ALPHA_TO_COVERAGE,
    GL_SAMPLE_ALPHA_TO_ONE,
    GL_SAMPLE_COVERAGE,
    GL_NORMALIZE,
    GL_PIXEL_MODE_BIT,
    GL_POINT_BIT,
    GL_POINT_SMOOTH,
    GL_POLYGON_BIT,
    GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_STIPPLE,
    GL_POLYGON_STIPPLE_BIT,
    GL_RESCALE_NORMAL,
    GL_SCISSOR_BIT,
    GL_SCISSOR_TEST,
    GL_STACK_OVERFLOW,
    GL_STACK_UNDERFLOW,
    GL_STENCIL_BUFFER_BIT,
    GL_STENCIL_TEST,
    GL_STENCIL_TEST_TWO_SIDE_EXT,
    GL_TEXTURE_BIT,
    GL_TRANSFORM_BIT,
    GL_VIEWPORT_BIT,
)
from ..context import MAX_TEXTURE_UNITS, UNIT_CAPS, GLError
from ..state import MAX_CLIP_PLANES, MAX_LIGHTS
from .calls import gl

__all__ = ["glPopAttrib", "glPopClientAttrib", "glPushAttrib", "glPushClientAttrib"]

MAX_ATTRIB_STACK_DEPTH = 16
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16

_LIGHTS = tuple(GL_LIGHT0 + i for i in range(MAX_LIGHTS))
_CLIP_PLANES = tuple(GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES))
# GL_MAP1_COLOR_4..GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4..GL_MAP2_VERTEX_4
_MAPS = tuple(range(0x0D90, 0x0D99)) + tuple(range(0x0DB0, 0x0DB9))
_STENCIL = ("frag.stencil_func", "frag.stencil_ref", "frag.stencil_value_mask",
            "frag.stencil_fail", "frag.stencil_zfail", "frag.stencil_zpass",
            "frag.stencil_writemask", "frag.clear_stencil", "frag.stencil_back",
            "frag.stencil_back_ext", "frag.stencil_face")
_BLEND = ("frag.blend_src_rgb", "frag.blend_dst_rgb", "frag.blend_src_alpha",
          "frag.blend_dst_alpha", "frag.blend_eq_rgb", "frag.blend_eq_alpha", "frag.blend_color")

# group bit -> (context fields, capabilities); GL_ENABLE_BIT holds every capability
GROUPS = {
    GL_CURRENT_BIT: (("current_color", "current_normal", "current_texcoord", "multi_texcoord",
                      "current_edge_flag", "raster_pos"), ()),
    GL_POINT_BIT: (("rs.point_size",), (GL_POINT_SMOOTH,)),
    GL_LINE_BIT: (("rs.line_width", "rs.line_stipple"), (GL_LINE_SMOOTH, GL_LINE_STIPPLE)),
    GL_POLYGON_BIT: (("rs.cull_face_mode", "rs.front_face", "rs.polygon_mode",
                      "frag.offset_factor", "frag.offset_units"),
                     (GL_CULL_FACE, GL_POLYGON_STIPPLE, GL_POLYGON_OFFSET_FILL)),
    GL_POLYGON_STIPPLE_BIT: (("polygon_stipple",), ()),
    GL_PIXEL_MODE_BIT: (("read_buffer", "pixel"), ()),
    GL_LIGHTING_BIT: (("rs.color_material_face", "rs.color_material_mode", "light_model",
                       "lights", "material", "rs.shade_model"),
                      (GL_COLOR_MATERIAL, GL_LIGHTING) + _LIGHTS),
    GL_FOG_BIT: (("fog",), (GL_FOG,)),
    GL_DEPTH_BUFFER_BIT: (("rs.depth_func", "rs.clear_depth", "rs.depth_mask"),
                          (GL_DEPTH_TEST,)),
    GL_ACCUM_BUFFER_BIT: (("accum_clear",), ()),
    GL_STENCIL_BUFFER_BIT: (_STENCIL, (GL_STENCIL_TEST, GL_STENCIL_TEST_TWO_SIDE_EXT)),
    GL_VIEWPORT_BIT: (("rs.depth_range", "rs.viewport"), ()),
    GL_TRANSFORM_BIT: (("matrix_mode", "clip_planes"),
                       (GL_NORMALIZE, GL_RESCALE_NORMAL) + _CLIP_PLANES),
    GL_ENABLE_BIT: ((), None),
    GL_COLOR_BUFFER_BIT: (("frag.alpha_func", "frag.alpha_ref") + _BLEND
                          + ("frag.logic_op", "draw_buffer", "frag.color_mask",
                             "rs.clear_color"),
                          (GL_ALPHA_TEST, GL_BLEND, GL_DITHER, GL_COLOR_LOGIC_OP)),
    GL_HINT_BIT: (("hints",), ()),
    GL_EVAL_BIT: (("evaluators.grid1", "evaluators.grid2"), _MAPS + (GL_AUTO_NORMAL,)),
    GL_LIST_BIT: (("list_base",), ()),
    # every unit's binding, environment, texgen and enables, and the active unit (_save)
    GL_TEXTURE_BIT: ((), ()),
    GL_SCISSOR_BIT: (("rs.scissor",), (GL_SCISSOR_TEST,)),
    GL_MULTISAMPLE_BIT: (("sample_coverage",), (GL_MULTISAMPLE, GL_SAMPLE_ALPHA_TO_COVERAGE,
                                               GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE)),
}

# the parameters of a texture object that GL_TEXTURE_BIT saves for the bound textures
_TEXTURE_PARAMS = ("wrap_s", "wrap_t", "wrap_r", "min_filter", "mag_filter", "min_lod",
                   "max_lod", "lod_bias", "base_level", "max_level", "border_color",
                   "priority", "generate_mipmap")

CLIENT_GROUPS = {
    GL_CLIENT_PIXEL_STORE_BIT: ("unpack", "pack"),
    GL_CLIENT_VERTEX_ARRAY_BIT: ("arrays", "texcoord_arrays", "client_active_texture",
                                 "array_buffer", "element_buffer"),
}


def _get(ctx, path):
    obj = ctx
    for part in path.split("."):
        obj = getattr(obj, part)
    return obj


def _set(ctx, path, value):
    *head, last = path.split(".")
    obj = ctx
    for part in head:
        obj = getattr(obj, part)
    setattr(obj, last, value)


def _save(ctx, mask):
    """{path: copy} and {cap: on} of the groups in ``mask``, and the bound textures'
    parameters."""
    fields, caps, textures = {}, {}, []
    units = None
    for bit, (paths, group_caps) in GROUPS.items():
        if not mask & bit:
            continue
        for path in paths:
            fields[path] = copy.deepcopy(_get(ctx, path))
        for cap in (ctx.enabled if group_caps is None else group_caps):
            if cap in ctx.enabled and cap not in UNIT_CAPS:
                caps[cap] = ctx.enabled[cap]
        if bit in (GL_TEXTURE_BIT, GL_ENABLE_BIT) and units is None:
            # every texture unit (GL 2.1 table 6.15 ff.): the enable bit saves their enables,
            # the texture bit the rest too
            units = ([ctx.unit(i) for i in range(MAX_TEXTURE_UNITS)], ctx.active_texture,
                     bool(mask & GL_TEXTURE_BIT))
            units = (copy.deepcopy(units[0]), units[1], units[2])
        if bit == GL_TEXTURE_BIT:
            units = (units[0], units[1], True)
            for i in range(MAX_TEXTURE_UNITS):
                u = ctx.unit(i)
                for target, name in u.binding.items():
                    tex = ctx.textures[name] if name else ctx.default_textures[target]
                    textures.append((tex, {k: copy.deepcopy(getattr(tex, k))
                                           for k in _TEXTURE_PARAMS if hasattr(tex, k)}))
    return fields, caps, textures, units


def _restore(ctx, saved):
    fields, caps, textures, units = saved
    for path, value in fields.items():
        if path == "draw_buffer":
            ctx.select_draw_buffer(value)
        else:
            _set(ctx, path, value)
    ctx.enabled.update(caps)
    if units is not None:
        saved_units, active, whole = units
        now = [ctx.unit(i) for i in range(MAX_TEXTURE_UNITS)]
        for i, u in enumerate(saved_units):
            if whole:                   # GL_TEXTURE_BIT; the stacks are no attribute
                u.stack = now[i].stack
                now[i] = u
            else:                       # GL_ENABLE_BIT alone: the enables
                now[i].enabled = u.enabled
        ctx.set_units(now, active if whole else ctx.active_texture)
    for tex, params in textures:
        for k, v in params.items():
            setattr(tex, k, v)
    ctx.state_restored()


@gl()
def glPushAttrib(ctx, mask):
    """Save the attribute groups of ``mask`` (GL_CURRENT_BIT | GL_LIGHTING_BIT | ...,
    GL_ALL_ATTRIB_BITS) on the attribute stack (16 deep)."""
    mask = int(mask) & 0xFFFFFFFF
    if len(ctx.attrib_stack) >= MAX_ATTRIB_STACK_DEPTH:
        raise GLError(GL_STACK_OVERFLOW)
    ctx.attrib_stack.append(_save(ctx, mask))


@gl(flush=True)
def glPopAttrib(ctx):
    """Restore the groups the matching glPushAttrib saved; the others keep their values."""
    if not ctx.attrib_stack:
        raise GLError(GL_STACK_UNDERFLOW)
    _restore(ctx, ctx.attrib_stack.pop())


def _save_client(ctx, mask):
    out = {}
    for bit, paths in CLIENT_GROUPS.items():
        if mask & bit:
            for path in paths:
                v = _get(ctx, path)
                if path == "arrays":        # the pointers, not the client's data
                    v = {k: copy.copy(a) for k, a in v.items()}
                elif path == "texcoord_arrays":
                    v = [copy.copy(a) for a in v]
                elif isinstance(v, dict):
                    v = dict(v)
                out[path] = v
    return out


@gl(compiled=False)
def glPushClientAttrib(ctx, mask):
    """Save the client groups of ``mask`` (GL_CLIENT_PIXEL_STORE_BIT: the pack and unpack state;
    GL_CLIENT_VERTEX_ARRAY_BIT: the array enables, pointers and buffer bindings;
    GL_CLIENT_ALL_ATTRIB_BITS) on the client attribute stack (16 deep)."""
    mask = int(mask) & 0xFFFFFFFF
    if len(ctx.client_attrib_stack) >= MAX_CLIENT_ATTRIB_STACK_DEPTH:
        raise GLError(GL_STACK_OVERFLOW)
    ctx.client_attrib_stack.append(_save_client(ctx, mask))


@gl(compiled=False)
def glPopClientAttrib(ctx):
    if not ctx.client_attrib_stack:
        raise GLError(GL_STACK_UNDERFLOW)
    ctx.state_change()
    for path, value in ctx.client_attrib_stack.pop().items():
        _set(ctx, path, value)


def attrib_queries(ctx):
    """The attribute stack values for ``glGet*`` (table 6.43)."""
    return {GL_ATTRIB_STACK_DEPTH: len(ctx.attrib_stack),
            GL_CLIENT_ATTRIB_STACK_DEPTH: len(ctx.client_attrib_stack),
            GL_MAX_ATTRIB_STACK_DEPTH: MAX_ATTRIB_STACK_DEPTH,
            GL_MAX_CLIENT_ATTRIB_STACK_DEPTH: MAX_CLIENT_ATTRIB_STACK_DEPTH}
