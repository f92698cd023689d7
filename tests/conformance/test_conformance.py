"""shadelab.gl against Mesa's llvmpipe, case by case (see gl_cases.py).

Every case is one GL program drawn by both; the references are rendered live
by Mesa (``tests.oracles.mesa``), never stored. Targets for every case:
the same covered pixels, at least 99.5 % of them identical in RGBA and at
least 99.95 % within 1/255 in every channel.
"""

import pytest

from tests.conformance.compare import (
    TARGET_IDENTICAL,
    TARGET_WITHIN_1,
    agreement,
    render_mesa,
    render_shadelab,
)
from tests.conformance.gl_cases import CASES, TIE_CASES
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


def test_enough_cases():
    assert len(CASES) >= 40
    assert len({name for name, *_ in CASES}) == len(CASES)


@pytest.mark.parametrize("name,program,width,height", CASES, ids=[c[0] for c in CASES])
def test_case_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    a = agreement(name, ours, theirs)
    assert errors == 0, f"{name}: the program raised GL error {errors:#x} on shadelab.gl"
    assert a.covered_mesa > 500, f"{name}: the reference drew almost nothing"
    assert a.coverage_mismatch == 0, f"{name}: {a.coverage_mismatch} pixels covered by one only"
    assert a.identical >= TARGET_IDENTICAL, f"{name}: {a}"
    assert a.within_1 >= TARGET_WITHIN_1, f"{name}: {a}"


@pytest.mark.parametrize("name,program,width,height", TIE_CASES, ids=[c[0] for c in TIE_CASES])
def test_exact_halfway_colours_differ_by_one_level_at_most(name, program, width, height):
    """Where a colour lies exactly halfway between two levels, only the last bit of the
    interpolation decides; we still cover the same pixels and stay within 1/255."""
    ours, _ = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    a = agreement(name, ours, theirs)
    assert a.coverage_mismatch == 0
    assert a.within_1 == 1.0


def test_mesa_reports_its_version():
    info = mesa.info()
    assert "Mesa" in info["version"] and "llvmpipe" in info["renderer"]
