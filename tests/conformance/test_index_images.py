"""Colour-index and bitmap images on shadelab.gl against Mesa's llvmpipe (see
index_image_cases.py).

Indices, maps and bits are exact: every case asks every pixel identical, the same
covered pixels, and at least 500 pixels drawn by the reference.
"""

import pytest

from tests.conformance.compare import agreement
from tests.conformance.index_image_cases import INDEX_IMAGE_CASES, REFERENCE_BY_GLBITMAP
from tests.conformance.test_fragments import render_shadelab
from tests.oracles import mesa

pytestmark = pytest.mark.mesa


@pytest.mark.parametrize("name,program,width,height", INDEX_IMAGE_CASES,
                         ids=[c[0] for c in INDEX_IMAGE_CASES])
def test_index_image_case_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    kwargs = {"reference": True} if name in REFERENCE_BY_GLBITMAP else {}
    theirs, _ = mesa.render(program, width, height, kwargs=kwargs, stencil=True)
    a = agreement(name, ours, theirs)
    print(a)
    assert errors == 0, f"{name}: the program raised GL error {errors:#x} on shadelab.gl"
    assert a.covered_mesa > 500, f"{name}: the reference drew almost nothing"
    assert a.coverage_mismatch == 0, f"{name}: {a.coverage_mismatch} pixels covered by one only"
    assert a.identical == 1.0, f"{name}: {a}"
