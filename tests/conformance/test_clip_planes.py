"""User clip planes on shadelab.gl against Mesa's llvmpipe, case by case (clip_cases.py).

Targets as for the other conformance cases: at least 99.5 % of the covered pixels
identical and 99.95 % within 1/255, and fewer than 0.5 % of them covered by one image
only. Each case is also drawn on Mesa with its ``glEnable(GL_CLIP_PLANEi)`` calls left
out, to show that its planes cut away a good part of the picture (else agreement would
say nothing about clipping).
"""

import numpy as np
import pytest

import shadelab.gl as G
from tests.conformance.clip_cases import CLIP_CASES, clip_plane_state, without_planes
from tests.conformance.compare import (
    TARGET_IDENTICAL,
    TARGET_WITHIN_1,
    agreement,
    render_mesa,
    render_shadelab,
)
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


def test_enough_clip_cases():
    assert len(CLIP_CASES) >= 5
    assert len({name for name, *_ in CLIP_CASES}) == len(CLIP_CASES)


@pytest.mark.parametrize("name,program,width,height", CLIP_CASES, ids=[c[0] for c in CLIP_CASES])
def test_clip_case_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    a = agreement(name, ours, theirs)
    assert errors == 0, f"{name}: the program raised GL error {errors:#x} on shadelab.gl"
    assert a.covered_mesa > 200, f"{name}: the reference drew almost nothing"
    assert a.coverage_mismatch < 0.005 * a.covered_mesa, f"{name}: {a}"
    assert a.identical >= TARGET_IDENTICAL, f"{name}: {a}"
    assert a.within_1 >= TARGET_WITHIN_1, f"{name}: {a}"


@pytest.mark.parametrize("name,program,width,height", CLIP_CASES, ids=[c[0] for c in CLIP_CASES])
def test_clip_case_planes_cut(name, program, width, height):
    clipped = render_mesa(program, width, height)
    whole = mesa.render(without_planes, width, height, args=(name,))
    a = agreement(name, clipped, whole)
    assert a.covered_ours < 0.85 * a.covered_mesa, f"{name}: the planes cut little: {a}"


def test_clip_plane_state_and_errors_match_mesa():
    with G.Context(16, 16):
        ours = clip_plane_state(G)
    theirs = mesa.call(clip_plane_state)
    assert len(ours) == len(theirs)
    for a, b in zip(ours, theirs):
        if isinstance(a, list):             # planes: float32 inverses, a few ulps apart
            assert np.allclose(a, b, rtol=1e-6, atol=1e-6), (ours, theirs)
        else:
            assert a == b, (ours, theirs)
