"""GL_FEEDBACK records on shadelab.gl against Mesa's (see feedback_cases.py): the same
tokens in the same order, every value within 2e-6 or two float32 ulps (2.4e-7 of the
value: Mesa computes clipped vertices in float32, so a window coordinate near 64 is
known to 7.6e-6), for every feedback type."""

import pytest

import shadelab.gl as G
from tests.conformance.feedback_cases import FEEDBACK_CASES, FEEDBACK_TYPES
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


@pytest.mark.parametrize("type_name", FEEDBACK_TYPES)
@pytest.mark.parametrize("name,program", FEEDBACK_CASES, ids=[c[0] for c in FEEDBACK_CASES])
def test_feedback_case_equals_mesa(name, program, type_name):
    with G.Context(64, 48):
        ours, err = program(G, type_name)
    theirs, m_err = mesa.call(program, type_name, width=64, height=48)
    assert err == m_err == 0
    assert len(theirs) > 3, f"{name}: Mesa wrote almost nothing"
    assert [t for t, _ in ours] == [t for t, _ in theirs]
    worst = 0.0
    for (t, a), (_, b) in zip(ours, theirs):
        assert len(a) == len(b)
        for va, vb in zip(a, b):
            assert va == pytest.approx(vb, abs=2e-6, rel=2.4e-7), (name, t, va, vb)
            worst = max([worst] + [abs(x - y) for x, y in zip(va, vb)])
    print(f"{name} {type_name}: {len(theirs)} records, largest difference {worst:.2g}")
