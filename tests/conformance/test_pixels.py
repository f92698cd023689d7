"""Pixel rectangles on shadelab.gl against Mesa's llvmpipe (see pixel_cases.py).

Every case: the same covered pixels, at least 99.5 % identical and 99.95 % within
1/255 (the project's targets); against Mesa 22.3.6 llvmpipe every case is identical
on all of its pixels.
"""

import pytest

from tests.conformance.compare import (
    TARGET_IDENTICAL,
    TARGET_WITHIN_1,
    agreement,
    render_mesa,
    render_shadelab,
)
from tests.conformance.pixel_cases import PIXEL_CASES

pytestmark = pytest.mark.mesa


def test_enough_pixel_cases():
    assert len(PIXEL_CASES) >= 15


@pytest.mark.parametrize("name,program,width,height", PIXEL_CASES,
                         ids=[c[0] for c in PIXEL_CASES])
def test_pixel_case_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    a = agreement(name, ours, theirs)
    assert errors == 0, f"{name}: the program raised GL error {errors:#x} on shadelab.gl"
    assert a.covered_mesa > 50, f"{name}: the reference drew almost nothing"
    assert a.coverage_mismatch == 0, f"{name}: {a.coverage_mismatch} pixels covered by one only"
    assert a.within_1 >= TARGET_WITHIN_1, f"{name}: {a}"
    assert a.identical >= TARGET_IDENTICAL, f"{name}: {a}"
