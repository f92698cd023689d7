"""Texture images: texels in a base format, the mipmap chain, the sampler state.

A :class:`Texture` is what OpenGL calls a texture object and what a scene's
material map will be: an image per mipmap level, each stored as RGBA float32
texels expanded from its base format as OpenGL's texture lookup does (GL 2.1
table 3.21: LUMINANCE L -> (L, L, L, 1), INTENSITY I -> (I, I, I, I), ALPHA A
-> (0, 0, 0, A)), plus the sampler state (wrap modes, filters, border colour,
level-of-detail clamps and bias). Images with 8 bits per component
(``np.uint8`` data, or ``quantize=True``) keep exactly the 256 values k/255 an
8-bit texture stores; float images keep their float32 values.

:func:`pack` turns a texture and its texture environment into the three
arrays the sampling kernels read (``kernels.py``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

__all__ = ["Texture", "FORMATS", "COMPARE_FUNCS", "DEPTH_MODES", "WRAPS", "FILTERS", "ENVS",
           "MIPMAP_FILTERS", "COMBINE_FUNCS", "COMBINE_SOURCES", "COMBINE_OPERANDS",
           "COMBINE_DEFAULT", "expand", "quantize8", "halve", "pack", "pack_many", "pack_units", "TP", "TP_WIDTH",
           "NO_TEXTURE"]

# base formats (GL 2.1 table 3.15), wrap modes, filters and environment modes, by code
FORMATS = ("ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY", "RGB", "RGBA",
           "DEPTH_COMPONENT")
WRAPS = ("REPEAT", "CLAMP", "CLAMP_TO_EDGE", "MIRRORED_REPEAT", "CLAMP_TO_BORDER")
FILTERS = ("NEAREST", "LINEAR", "NEAREST_MIPMAP_NEAREST", "LINEAR_MIPMAP_NEAREST",
           "NEAREST_MIPMAP_LINEAR", "LINEAR_MIPMAP_LINEAR")
MIPMAP_FILTERS = FILTERS[2:]
ENVS = ("MODULATE", "REPLACE", "DECAL", "BLEND", "ADD", "COMBINE")
COMBINE_FUNCS = ("REPLACE", "MODULATE", "ADD", "ADD_SIGNED", "INTERPOLATE", "SUBTRACT",
                 "DOT3_RGB", "DOT3_RGBA")
COMBINE_SOURCES = ("TEXTURE", "CONSTANT", "PRIMARY_COLOR", "PREVIOUS")
COMBINE_OPERANDS = ("SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA")
_CHANNELS = {"ALPHA": 1, "LUMINANCE": 1, "LUMINANCE_ALPHA": 2, "INTENSITY": 1, "RGB": 3,
             "RGBA": 4, "DEPTH_COMPONENT": 1}
COMPARE_FUNCS = ("NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS")
DEPTH_MODES = ("LUMINANCE", "INTENSITY", "ALPHA")
_DEFAULT_FORMAT = {1: "LUMINANCE", 2: "LUMINANCE_ALPHA", 3: "RGB", 4: "RGBA"}


def quantize8(a: ArrayLike) -> np.ndarray:
    """Float components -> the nearest of the 256 values k/255 an 8-bit texel stores
    (clamped to [0, 1], ties to even as ``rint``), float32."""
    return (np.rint(np.clip(np.asarray(a, np.float32), 0.0, 1.0) * np.float32(255.0))
            / np.float32(255.0)).astype(np.float32)


def expand(data: np.ndarray, fmt: str) -> np.ndarray:
    """(h, w, c) float32 components of base format ``fmt`` -> (h, w, 4) RGBA float32 as
    the texture lookup sees them (GL 2.1 table 3.21)."""
    h, w, c = data.shape
    if c != _CHANNELS[fmt]:
        raise ValueError(f"{fmt} texels have {_CHANNELS[fmt]} components, got {c}")
    out = np.empty((h, w, 4), np.float32)
    if fmt == "ALPHA":
        out[..., :3] = 0.0
        out[..., 3] = data[..., 0]
    elif fmt == "LUMINANCE":
        out[..., :3] = data[..., :1]
        out[..., 3] = 1.0
    elif fmt == "LUMINANCE_ALPHA":
        out[..., :3] = data[..., :1]
        out[..., 3] = data[..., 1]
    elif fmt == "INTENSITY" or fmt == "DEPTH_COMPONENT":   # depth: D in every component
        out[...] = data[..., :1]
    elif fmt == "RGB":
        out[..., :3] = data
        out[..., 3] = 1.0
    else:
        out[...] = data
    return out


def halve(level: np.ndarray, eight_bit: bool) -> np.ndarray:
    """The next mipmap level of (h, w, 4) texels by the 2x2 box filter of
    ``gluBuild2DMipmaps``; a side of 1 is averaged in the other direction only.
    8-bit levels are averaged as integers with rounding ((a + b + c + d + 2) / 4)."""
    h, w = level.shape[:2]
    a = level.astype(np.float64) * (255.0 if eight_bit else 1.0)
    if eight_bit:
        a = np.rint(a)
    if h > 1:
        a = a[0:h - h % 2:2] + a[1:h:2]
    else:
        a = a * 2.0
    if w > 1:
        a = a[:, 0:w - w % 2:2] + a[:, 1:w:2]
    else:
        a = a * 2.0
    if eight_bit:
        return (np.floor((a + 2.0) / 4.0) / 255.0).astype(np.float32)
    return (a / 4.0).astype(np.float32)


@dataclass
class Texture:
    """A texture: levels of RGBA texels and the sampler state (OpenGL's defaults).

    levels : list of (h, w, 4) float32 arrays or None (a level not specified yet),
        level 0 first, texels in [0, 1] as the lookup sees them (see :func:`expand`),
        row 0 at t = 0 (the bottom of an image as OpenGL stores it);
    format : the base format of level 0, one of :data:`FORMATS`;
    eight_bit : texels hold 8-bit values (k / 255); dims : 1 or 2;
    wrap_s, wrap_t : one of :data:`WRAPS`; min_filter, mag_filter : one of
    :data:`FILTERS` (mag: NEAREST or LINEAR); border_color : (4,) RGBA in [0, 1];
    min_lod, max_lod, lod_bias : level-of-detail clamps and bias (levels);
    base_level, max_level : the levels a mipmap filter may use; generate_mipmap :
    rebuild the levels below the base level whenever it changes (GL_GENERATE_MIPMAP);
    wrap_r, priority : kept for queries (no 3D textures, no residency); source : the
    image file it was read from as given (a scene file names it), or "".
    Depth textures (format DEPTH_COMPONENT, texels (D, D, D, D) in [0, 1]):
    compare_mode : compare the r coordinate with the texels (GL_COMPARE_R_TO_TEXTURE);
    compare_func : one of :data:`COMPARE_FUNCS`; depth_mode : one of
    :data:`DEPTH_MODES`, how the result is returned (GL_DEPTH_TEXTURE_MODE); depth_bits :
    the precision its texels hold (16, 24 or 32: the sized internal format it was
    given), to which copies and sub-images are rounded too.
    """

    levels: list = field(default_factory=list)
    format: str = "RGBA"
    eight_bit: bool = True
    dims: int = 2
    wrap_s: str = "REPEAT"
    wrap_t: str = "REPEAT"
    min_filter: str = "NEAREST_MIPMAP_LINEAR"
    mag_filter: str = "LINEAR"
    border_color: tuple = (0.0, 0.0, 0.0, 0.0)
    min_lod: float = -1000.0
    max_lod: float = 1000.0
    lod_bias: float = 0.0
    base_level: int = 0
    max_level: int = 1000
    generate_mipmap: bool = False
    wrap_r: str = "REPEAT"
    priority: float = 1.0
    level_formats: list = field(default_factory=list)
    source: str = ""
    compare_mode: bool = False
    compare_func: str = "LEQUAL"
    depth_mode: str = "LUMINANCE"
    depth_bits: int = 24

    @classmethod
    def from_array(cls, data: ArrayLike, format: str | None = None, *,
                   quantize: bool | None = None, mipmaps: bool = False,
                   **sampler: Any) -> Texture:
        """A texture from (h, w) or (h, w, c) data, row 0 at t = 0.

        data : uint8 (0-255) or float (nominally [0, 1]); format : a base format
        (default by the channel count: 1 LUMINANCE, 2 LUMINANCE_ALPHA, 3 RGB,
        4 RGBA); quantize : store 8-bit texels (default: for uint8 data);
        mipmaps : build the whole chain by the box filter; ``sampler`` : any of the
        sampler fields (``wrap_s="CLAMP_TO_EDGE"``, ``min_filter="LINEAR"``...)."""
        a = np.asarray(data)
        if a.ndim == 2:
            a = a[..., None]
        if a.ndim != 3 or a.shape[0] < 1 or a.shape[1] < 1:
            raise ValueError(f"texture data must be (h, w) or (h, w, c), got shape {a.shape}")
        fmt = format or _DEFAULT_FORMAT.get(a.shape[2])
        if fmt not in FORMATS:
            raise ValueError(f"unknown texture format {format!r}; expected one of {FORMATS}")
        eight = a.dtype == np.uint8 if quantize is None else bool(quantize)
        f = a.astype(np.float32) / np.float32(255.0) if a.dtype == np.uint8 else \
            a.astype(np.float32)
        if eight:
            f = quantize8(f)
        tex = cls(levels=[expand(f, fmt)], format=fmt, eight_bit=eight, level_formats=[fmt])
        if "min_filter" not in sampler and not mipmaps:
            sampler["min_filter"] = "LINEAR"      # a lone image is complete as a scene map
        for k, v in sampler.items():
            if not hasattr(tex, k) or k in ("levels", "format", "eight_bit", "level_formats",
                                            "source"):
                raise TypeError(f"Texture: unknown sampler field {k!r}")
            setattr(tex, k, v)
        if mipmaps:
            tex.generate_mipmaps()
        tex.check()
        return tex

    @classmethod
    def from_file(cls, path: str | Path, format: str | None = None, **kw: Any) -> Texture:
        """A texture from an image file (PNG, JPEG, ... through Pillow), 8-bit, its top row
        at t = 1 as an image is seen."""
        from PIL import Image
        with Image.open(path) as im:
            mode = {"L": "L", "LA": "LA", "RGB": "RGB", "RGBA": "RGBA"}.get(im.mode)
            if mode is None:
                im = im.convert("RGBA" if "A" in im.mode or "transparency" in im.info else "RGB")
            a = np.asarray(im, np.uint8)
        return cls.from_array(a[::-1].copy(), format, **kw)

    # -- levels -----------------------------------------------------------------------------
    @property
    def width(self) -> int:
        return 0 if not self.levels or self.levels[0] is None else self.levels[0].shape[1]

    @property
    def height(self) -> int:
        return 0 if not self.levels or self.levels[0] is None else self.levels[0].shape[0]

    def set_level(self, level: int, texels: np.ndarray, fmt: str) -> None:
        """Level ``level`` := (h, w, 4) texels of base format ``fmt``."""
        while len(self.levels) <= level:
            self.levels.append(None)
            self.level_formats.append(None)
        self.levels[level] = texels
        self.level_formats[level] = fmt
        if level == 0:
            self.format = fmt

    def generate_mipmaps(self, start: int | None = None) -> None:
        """Levels base+1 .. down to 1 x 1 from the base level by the box filter."""
        b = self.base_level if start is None else start
        lev = self.levels[b]
        k = b
        while lev.shape[0] > 1 or lev.shape[1] > 1:
            lev = halve(lev, self.eight_bit)
            k += 1
            self.set_level(k, lev, self.level_formats[b])
        del self.levels[k + 1:], self.level_formats[k + 1:]

    def last_level(self) -> int:
        """q of GL 2.1 section 3.8.10: the last level a mipmap filter reads."""
        b = self.levels[self.base_level]
        p = self.base_level + int(math.floor(math.log2(max(b.shape[0], b.shape[1]))))
        return min(p, self.max_level)

    def complete(self) -> bool:
        """Whether the texture can be sampled (GL 2.1 section 3.8.10): a non-empty base
        level and, for a mipmap minification filter, every level down to q with the
        halved sizes and the base level's format."""
        b = self.base_level
        if b >= len(self.levels) or self.levels[b] is None or self.base_level > self.max_level:
            return False
        if self.min_filter not in MIPMAP_FILTERS:
            return True
        h, w = self.levels[b].shape[:2]
        for k in range(b + 1, self.last_level() + 1):
            h, w = max(1, h // 2), max(1, w // 2)
            if (k >= len(self.levels) or self.levels[k] is None
                    or self.levels[k].shape[:2] != (h, w)
                    or self.level_formats[k] != self.level_formats[b]):
                return False
        return True

    def check(self) -> None:
        """ValueError naming the field when the sampler state holds an unknown value."""
        for name, allowed in (("wrap_s", WRAPS), ("wrap_t", WRAPS), ("min_filter", FILTERS),
                              ("mag_filter", FILTERS[:2]), ("compare_func", COMPARE_FUNCS),
                              ("depth_mode", DEPTH_MODES)):
            if getattr(self, name) not in allowed:
                raise ValueError(f"Texture.{name}: {getattr(self, name)!r} is not one of "
                                 f"{allowed}")


# -- packing for the kernels --------------------------------------------------------------------
TP = dict(ENABLED=0, WRAP_S=1, WRAP_T=2, MIN=3, MAG=4, BORDER=5, MIN_LOD=9, MAX_LOD=10, BIAS=11,
          BASE=12, LAST=13, FORMAT=14, ENV=15, ENV_COLOR=16, DIMS=20, FIXED=21, COMPARE=22,
          DEPTH=23, COMBINE_RGB=24, COMBINE_ALPHA=25, SRC_RGB=26, OP_RGB=29, SRC_ALPHA=32,
          OP_ALPHA=35, RGB_SCALE=38, ALPHA_SCALE=39, PROJ=40)
"""Indices into the packed sampler parameters (float64). A depth texture: DEPTH 1 + its
index in :data:`DEPTH_MODES` (FORMAT then that mode's base format, as the environment
sees it); COMPARE 1 + the index of its function in :data:`COMPARE_FUNCS` when compare
mode is on, else 0. GL_COMBINE (ENV 5): COMBINE_RGB/ALPHA index :data:`COMBINE_FUNCS`,
SRC_RGB..+2 and SRC_ALPHA..+2 :data:`COMBINE_SOURCES`, OP_RGB..+2 and OP_ALPHA..+2
:data:`COMBINE_OPERANDS`, RGB_SCALE and ALPHA_SCALE 1, 2 or 4. PROJ: a property of the
draw, not of the texture, set by the pipeline: 1 when this unit's q coordinates are not
all 1 (the texture coordinates are then divided by q)."""
TP_WIDTH = 41
COMBINE_DEFAULT = dict(rgb="MODULATE", alpha="MODULATE",
                       source_rgb=("TEXTURE", "PREVIOUS", "CONSTANT"),
                       operand_rgb=("SRC_COLOR", "SRC_COLOR", "SRC_ALPHA"),
                       source_alpha=("TEXTURE", "PREVIOUS", "CONSTANT"),
                       operand_alpha=("SRC_ALPHA", "SRC_ALPHA", "SRC_ALPHA"),
                       rgb_scale=1.0, alpha_scale=1.0)
"""GL's initial combiner state (GL 2.1 table 6.22)."""

FIXED_POINT_WRAPS = ("REPEAT", "CLAMP_TO_EDGE")
"""With these wrap modes in s and t, 8-bit textures are filtered in 8-bit fixed point
(llvmpipe's AoS sampling path; see ``reference.py``)."""


def pack(tex: Texture | None, env: str = "MODULATE",
         env_color: Sequence[float] = (0.0, 0.0, 0.0, 0.0), lod_bias: float = 0.0,
         combine: dict | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(texels (N, 4) float32, levels (L, 3) int64 rows (offset, width, height),
    params (TP_WIDTH,) float64) for the kernels; ``tex`` None or incomplete packs
    "no texture" (GL: texturing is then disabled). ``lod_bias`` is added to the
    texture's own (GL_TEXTURE_FILTER_CONTROL's bias). ``combine``: the GL_COMBINE state
    for env "COMBINE", keys as :data:`COMBINE_DEFAULT` (missing ones take its values)."""
    p = np.zeros(TP_WIDTH)
    if tex is None or not tex.complete():
        return NO_TEXTURE[0], NO_TEXTURE[1], p
    tex.check()
    if env not in ENVS:
        raise ValueError(f"texture environment {env!r} is not one of {ENVS}")
    b = tex.base_level
    last = tex.last_level() if tex.min_filter in MIPMAP_FILTERS else b
    levels = tex.levels[:last + 1]
    rows = np.zeros((len(levels), 3), np.int64)
    off = 0
    for k, lev in enumerate(levels):
        if k >= b:
            rows[k] = (off, lev.shape[1], lev.shape[0])
            off += lev.shape[0] * lev.shape[1]
    lev = levels[b]
    if len(levels) == b + 1 and lev.dtype == np.float32 and lev.flags.c_contiguous \
            and lev.flags.writeable:
        texels = lev.reshape(-1, 4)     # one level read: its texels as they are, no copy
    else:
        texels = np.empty((off, 4), np.float32)
        for k in range(b, len(levels)):
            o, w, h = rows[k]
            texels[o:o + w * h] = levels[k].reshape(-1, 4)
    p[TP["ENABLED"]] = 1.0
    p[TP["WRAP_S"]] = WRAPS.index(tex.wrap_s)
    p[TP["WRAP_T"]] = WRAPS.index(tex.wrap_t) if tex.dims == 2 else WRAPS.index("CLAMP_TO_EDGE")
    p[TP["MIN"]] = FILTERS.index(tex.min_filter)
    p[TP["MAG"]] = FILTERS.index(tex.mag_filter)
    p[TP["BORDER"]:TP["BORDER"] + 4] = np.clip(np.asarray(tex.border_color, np.float64), 0, 1)
    p[TP["MIN_LOD"]] = tex.min_lod
    p[TP["MAX_LOD"]] = tex.max_lod
    p[TP["BIAS"]] = tex.lod_bias + lod_bias
    p[TP["BASE"]] = b
    p[TP["LAST"]] = last
    fmt = tex.level_formats[b] or tex.format
    if fmt == "DEPTH_COMPONENT":
        p[TP["DEPTH"]] = 1 + DEPTH_MODES.index(tex.depth_mode)
        if tex.compare_mode:
            p[TP["COMPARE"]] = 1 + COMPARE_FUNCS.index(tex.compare_func)
        fmt = tex.depth_mode
    p[TP["FORMAT"]] = FORMATS.index(fmt)
    p[TP["ENV"]] = ENVS.index(env)
    p[TP["ENV_COLOR"]:TP["ENV_COLOR"] + 4] = np.clip(np.asarray(env_color, np.float64), 0, 1)
    c = dict(COMBINE_DEFAULT, **(combine or {}))
    p[TP["COMBINE_RGB"]] = COMBINE_FUNCS.index(c["rgb"])
    p[TP["COMBINE_ALPHA"]] = COMBINE_FUNCS.index(c["alpha"])
    for i in range(3):
        p[TP["SRC_RGB"] + i] = COMBINE_SOURCES.index(c["source_rgb"][i])
        p[TP["OP_RGB"] + i] = COMBINE_OPERANDS.index(c["operand_rgb"][i])
        p[TP["SRC_ALPHA"] + i] = COMBINE_SOURCES.index(c["source_alpha"][i])
        p[TP["OP_ALPHA"] + i] = COMBINE_OPERANDS.index(c["operand_alpha"][i])
    p[TP["RGB_SCALE"]], p[TP["ALPHA_SCALE"]] = c["rgb_scale"], c["alpha_scale"]
    p[TP["DIMS"]] = tex.dims
    p[TP["FIXED"]] = float(tex.eight_bit and p[TP["DEPTH"]] == 0.0 and tex.wrap_s in FIXED_POINT_WRAPS
                           and (tex.dims == 1 or tex.wrap_t in FIXED_POINT_WRAPS))
    return texels, rows, p


NO_TEXTURE = (np.zeros((1, 4), np.float32), np.zeros((1, 3), np.int64))
"""The texels and levels passed when nothing is textured (one signature for all)."""


def pack_units(packs: Sequence[tuple[np.ndarray, np.ndarray, np.ndarray]]
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Several packed textures (each ``pack(...)``'s (texels, levels, params)) as one set of
    kernel arrays: (texels (N, 4) float32, levels (L, 3) int64, params (K, TP_WIDTH)
    float64), texture k sampled as ``sample(texels, levels, params[k], ...)``: its texels
    and level rows are appended to those before it, and its base and last level indices
    shifted to its rows (the sampler reads levels relative to them). No textures: one row
    of "no texture" (one signature for all)."""
    if not packs:
        return NO_TEXTURE[0], NO_TEXTURE[1], np.zeros((1, TP_WIDTH))
    all_t, all_l, params = [], [], []
    n_texels = n_levels = 0
    for texels, levels, p in packs:
        levels = levels.copy()
        levels[:, 0] += n_texels
        p = np.array(p, np.float64)
        p[TP["BASE"]] += n_levels
        p[TP["LAST"]] += n_levels
        all_t.append(texels)
        all_l.append(levels)
        params.append(p)
        n_texels += len(texels)
        n_levels += len(levels)
    return (np.ascontiguousarray(np.vstack(all_t), np.float32),
            np.ascontiguousarray(np.vstack(all_l), np.int64), np.ascontiguousarray(params))


def pack_many(textures: Sequence[Texture | None],
              env: str = "MODULATE") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Several textures, each packed with environment ``env``, as :func:`pack_units` joins
    them (the ray tracer's per-material textures)."""
    return pack_units([pack(tex, env) for tex in textures])
