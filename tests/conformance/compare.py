"""Run a conformance case on shadelab.gl and on Mesa, and measure the agreement.

The covered pixels are those with alpha > 0 (every case clears to alpha 0 and
draws with alpha > 0). Agreement is measured over the union of the covered
pixels of the two images, the strict reading of the targets; the background
is left out because it matches trivially.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

import shadelab.gl as G
from tests.oracles import mesa

TARGET_IDENTICAL = 0.995
TARGET_WITHIN_1 = 0.9995


def render_shadelab(program, width, height):
    """(height, width, 4) uint8, bottom row first, as glReadPixels returns it."""
    with G.Context(width, height):
        program(G)
        data = G.glReadPixels(0, 0, width, height, G.GL_RGBA, G.GL_UNSIGNED_BYTE)
        errors = G.glGetError()
    return np.asarray(data).reshape(height, width, 4), errors


def render_mesa(program, width, height):
    return mesa.render(program, width, height)


@dataclass
class Agreement:
    name: str
    covered_ours: int
    covered_mesa: int
    coverage_mismatch: int      # pixels covered by one image only
    identical: float            # fraction of covered pixels equal in all four channels
    within_1: float             # fraction with every channel within 1/255
    max_diff: int

    @property
    def passed(self) -> bool:
        return (self.coverage_mismatch == 0 and self.identical >= TARGET_IDENTICAL
                and self.within_1 >= TARGET_WITHIN_1)


def agreement(name, ours, theirs) -> Agreement:
    ca, cb = ours[..., 3] > 0, theirs[..., 3] > 0
    union = ca | cb
    d = np.abs(ours.astype(np.int16) - theirs.astype(np.int16)).max(axis=-1)
    n = max(int(union.sum()), 1)
    return Agreement(name, int(ca.sum()), int(cb.sum()), int((ca != cb).sum()),
                     float((d[union] == 0).sum() / n), float((d[union] <= 1).sum() / n),
                     int(d.max()))


def run_case(name, program, width, height) -> Agreement:
    ours, _ = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    return agreement(name, ours, theirs)
