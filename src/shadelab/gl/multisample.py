"""Multisampling (OpenGL 2.1 section 3.2.1): ``Context(samples=4)``.

The multisample buffer is four sample planes, each a whole colour, alpha, depth and
stencil buffer. A triangle draw with GL_MULTISAMPLE on is drawn once per sample by
the one raster pipeline, the window moved so that the sample's position lands on
the pixel centre the pipeline samples (the clip coordinates moved by the sample's
offset; clipping is unaffected, as no sample lies within half a pixel of the
window's edge outside it). Sample positions are llvmpipe's (Gallium's standard 4x
pattern), in pixel units from the pixel's lower-left corner: :data:`POSITIONS`.
Every plane runs the per-fragment operations of its own samples (depth, stencil,
blending), so edges are exact per sample.

What the context's single-sample buffers hold (what glReadPixels, glCopyPixels,
glAccum and a window after swap show) is the resolve: each pixel the mean of its
four samples, rounded to the 8-bit value as llvmpipe rounds it (:func:`resolve_8bit`);
the depth and stencil read back are sample 0's. glClear clears every sample. Whatever else writes those buffers (points,
lines, bitmaps and pixel rectangles, glAccum's return) writes single-sample values;
before the next multisampled draw the pixels it changed are copied to every sample.

Shading is llvmpipe's: once per pixel, at its centre (each plane's attribute planes are
set up from the unmoved vertices, ``DrawState.shade_offset``), so a pixel whose four
samples one triangle covers resolves to the single-sample colour.
"""

from __future__ import annotations

import copy
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import numpy as np

from ..raster.kernels import VisBuffer

if TYPE_CHECKING:
    from .context import Context

__all__ = ["POSITIONS", "SAMPLES", "MAX_SAMPLES", "SampleBuffer", "coverage_mask",
           "resolve_8bit", "sample_ops"]

SAMPLES = 4
MAX_SAMPLES = 4
POSITIONS = ((0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875))
"""llvmpipe's 4x sample positions (x, y) inside a pixel, y up (GL window order)."""


def coverage_mask(enabled: bool, value: float, invert: bool, samples: int = SAMPLES) -> int:
    """The samples (bit k = sample k) glSampleCoverage lets a fragment write: the first
    floor(value * samples) samples, or the others with ``invert`` (what Mesa's state
    tracker hands llvmpipe); all samples when GL_SAMPLE_COVERAGE is off."""
    full = (1 << samples) - 1
    if not enabled:
        return full
    m = (1 << int(np.float32(value) * np.float32(samples))) - 1
    return (~m & full) if invert else m


def resolve_8bit(planes: np.ndarray) -> np.ndarray:
    """The resolve of (4, ...) float32 8-bit values k / 255 -> (...) float32 k' / 255, in
    llvmpipe's float32 arithmetic: each sample k * float32(1 / 255), summed in sample
    order, times 0.25, times 255, rounded to nearest even (matches Mesa's glBlitFramebuffer
    resolve on every pixel of the conformance cases; the exact quotient k / 255 or an
    integer mean differ from it on 1-5 % of the edge pixels by 1/255)."""
    f32 = np.float32
    k = np.rint(planes * f32(255)).astype(f32) * (f32(1) / f32(255))
    s = k[0]
    for i in range(1, k.shape[0]):
        s = s + k[i]
    return np.rint(s * f32(0.25) * f32(255)) / f32(255)


def sample_ops(st: Any, k: int, alpha_to_coverage: bool, alpha_to_one: bool) -> np.ndarray:
    """The packed per-fragment state of sample k's pass (GL 2.1 section 4.1.3): with
    GL_SAMPLE_ALPHA_TO_COVERAGE a fragment reaches sample k only if its alpha > k / 4 (the
    coverage llvmpipe derives from alpha: floor-like, no dither), then with
    GL_SAMPLE_ALPHA_TO_ONE its alpha is 1, both before the alpha test (``ops.FS_A2C``,
    ``ops.FS_A2ONE``; the alpha test is switched on, ALWAYS if it was off, so that every
    path runs them)."""
    from ..raster import ops
    fs = ops.fragment_state(st)
    if not fs[ops.FS_ALPHA_TEST]:
        fs[ops.FS_ALPHA_TEST], fs[ops.FS_ALPHA_FUNC] = 1.0, ops.ALWAYS
    fs[ops.FS_A2C] = k / SAMPLES if alpha_to_coverage else -1.0
    fs[ops.FS_A2ONE] = float(alpha_to_one)
    return fs


class SampleBuffer:
    """The four sample planes of a (height, width) framebuffer: color (4, H, W, 3) and
    alpha (4, H, W) float32 in [0, 1], vis (4 VisBuffer: depth in [0, 1] and triangle
    ids), stencil (4, H, W) uint8 or None; ``seen`` the single-sample buffers as the
    last resolve left them (to find what else changed since)."""

    def __init__(self, ctx: Context) -> None:
        H, W = ctx.height, ctx.width
        self.color = np.repeat(ctx.color[None], SAMPLES, 0)
        self.alpha = np.repeat(ctx.alpha[None], SAMPLES, 0)
        self.vis = []
        for _ in range(SAMPLES):
            v = VisBuffer(W, H)
            v.depth[...] = ctx.vis.depth
            self.vis.append(v)
        self.stencil = None if ctx.stencil is None else np.repeat(ctx.stencil[None], SAMPLES, 0)
        self.seen = self._single(ctx)

    @staticmethod
    def _single(ctx):
        return (ctx.color.copy(), ctx.alpha.copy(), ctx.vis.depth.copy(),
                None if ctx.stencil is None else ctx.stencil.copy())

    def take_changes(self, ctx: Context) -> None:
        """Copy the pixels the single-sample buffers changed since the last resolve (a
        clear, pixel rectangles, lines...) into every sample."""
        c0, a0, d0, s0 = self.seen
        changed = (ctx.color != c0).any(axis=-1) | (ctx.alpha != a0) | (ctx.vis.depth != d0)
        if s0 is not None:
            changed |= ctx.stencil != s0
        if not changed.any():
            return
        for k in range(SAMPLES):
            self.color[k][changed] = ctx.color[changed]
            self.alpha[k][changed] = ctx.alpha[changed]
            self.vis[k].depth[changed] = ctx.vis.depth[changed]
            if self.stencil is not None:
                self.stencil[k][changed] = ctx.stencil[changed]

    def resolve(self, ctx: Context) -> None:
        """The single-sample buffers from the samples: colour and alpha the mean as
        llvmpipe's resolve computes it (:func:`resolve_8bit`), depth and stencil sample 0's."""
        ctx.color[...] = resolve_8bit(self.color)
        ctx.alpha[...] = resolve_8bit(self.alpha)
        ctx.vis.depth[...] = self.vis[0].depth
        if self.stencil is not None:
            ctx.stencil[...] = self.stencil[0]
        self.seen = self._single(ctx)

    def for_each_sample(self, ctx: Context, fn: Callable[[], Any]) -> None:
        """``fn()`` once per sample with the context's buffers that sample's plane (after
        taking the single-sample changes not yet taken): glClear clears every sample."""
        self.take_changes(ctx)
        saved = ctx.color, ctx.alpha, ctx.vis, ctx.stencil
        try:
            for k in range(SAMPLES):
                ctx.color, ctx.alpha, ctx.vis = self.color[k], self.alpha[k], self.vis[k]
                if self.stencil is not None:
                    ctx.stencil = self.stencil[k]
                fn()
        finally:
            ctx.color, ctx.alpha, ctx.vis, ctx.stencil = saved

    def mark_resolved(self, ctx: Context) -> None:
        """The single-sample buffers agree with the samples again (after a clear of both)."""
        self.seen = self._single(ctx)

    def draw(self, ctx: Context, geo: Any, st: Any, draw_one: Callable[..., Any],
             mask: int, alpha_to_coverage: bool = False, alpha_to_one: bool = False) -> None:
        """``draw_one(geo, st)`` once per sample in ``mask`` (bits), each into its plane with
        the geometry moved by the sample's offset from the pixel centre; then resolve.
        ``alpha_to_coverage``: sample k takes a fragment only when its alpha > k / 4
        (llvmpipe's rule); ``alpha_to_one``: the fragment's alpha is then 1
        (:func:`sample_ops`)."""
        self.take_changes(ctx)
        vx, vy, vw, vh = st.viewport if st.viewport is not None else (0, 0, ctx.width,
                                                                      ctx.height)
        saved = ctx.color, ctx.alpha, ctx.vis, ctx.stencil
        try:
            for k, (sx, sy) in enumerate(POSITIONS):
                if not mask >> k & 1:
                    continue
                g = copy.copy(geo)
                clip = np.array(geo.clip, np.float64)
                # window x' = x - (sx - 0.5): the sample lands on the centre the pipeline samples
                clip[:, 0] -= 2.0 * (sx - 0.5) / vw * clip[:, 3]
                clip[:, 1] -= 2.0 * (sy - 0.5) / vh * clip[:, 3]
                g.clip = clip
                s = copy.copy(st)
                s.shade_offset = (sx - 0.5, sy - 0.5)      # shaded at the pixel centre
                if alpha_to_coverage or alpha_to_one:
                    s.ops = sample_ops(st, k, alpha_to_coverage, alpha_to_one)
                ctx.color, ctx.alpha, ctx.vis = self.color[k], self.alpha[k], self.vis[k]
                if self.stencil is not None:
                    ctx.stencil = self.stencil[k]
                draw_one(g, s)
        finally:
            ctx.color, ctx.alpha, ctx.vis, ctx.stencil = saved
        self.resolve(ctx)
