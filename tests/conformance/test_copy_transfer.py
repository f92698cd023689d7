"""glCopyTexImage2D / glCopyTexSubImage2D through the pixel transfer on shadelab.gl
against Mesa's glReadPixels + glTexImage2D of the same block (see
copy_transfer_cases.py): every pixel identical, the same covered pixels."""

import pytest

from tests.conformance.compare import agreement
from tests.conformance.copy_transfer_cases import COPY_TRANSFER_CASES
from tests.conformance.test_fragments import render_shadelab
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


@pytest.mark.parametrize("name,program,width,height", COPY_TRANSFER_CASES,
                         ids=[c[0] for c in COPY_TRANSFER_CASES])
def test_copy_transfer_case_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs, _ = mesa.render(program, width, height, kwargs={"reference": True}, stencil=True)
    a = agreement(name, ours, theirs)
    print(a)
    assert errors == 0, f"{name}: the program raised GL error {errors:#x} on shadelab.gl"
    assert a.covered_mesa > 500, f"{name}: the reference drew almost nothing"
    assert a.coverage_mismatch == 0, f"{name}: {a.coverage_mismatch} pixels covered by one only"
    assert a.identical == 1.0, f"{name}: {a}"
