"""State cases against Mesa (see state_cases.py): glPushAttrib/glPopAttrib per group, and
programs that draw after a pop."""

import numpy as np
import pytest

import shadelab.gl as G
from tests.conformance.compare import (
    TARGET_IDENTICAL,
    TARGET_WITHIN_1,
    agreement,
    render_mesa,
    render_shadelab,
)
from tests.conformance.gl_cases import H, W
from tests.conformance.state_cases import (
    ACCUM_CASES,
    ATTRIB_GROUPS,
    CASES,
    TESS_RULES,
    TIE_CASES,
    attrib_round_trip,
    case_tess,
    case_tess_boundary_and_normal,
)
from tests.oracles import mesa

pytestmark = pytest.mark.mesa

# Mesa's glPopAttrib(GL_ENABLE_BIT) leaves GL_LIGHTi enabled that was enabled after the
# push (section 6.1.14 restores every enable; GL_LIGHTING_BIT's pop restores them in Mesa
# too): the answers at these indices are compared with the specification only
MESA_DEVIATES = {"enable": {1}}


def _ours(fn, *args):
    with G.Context(64, 48, stencil=True, accum=True):
        return fn(G, *args)


@pytest.fixture(scope="module")
def mesa_round_trips():
    return mesa.call(_all_round_trips, width=64, height=48)


def _all_round_trips(gl):
    return {g: attrib_round_trip(gl, g) for g in ATTRIB_GROUPS}


@pytest.mark.parametrize("group", sorted(ATTRIB_GROUPS))
def test_pop_restores_the_group_as_mesa_does(group, mesa_round_trips):
    before, changed, after, depth, err = _ours(attrib_round_trip, group)
    assert err == 0 and depth == 1
    assert changed != before, f"{group}: the change changed nothing"
    assert after == before, f"{group}: glPopAttrib left {after}, pushed {before}"
    m_before, m_changed, m_after, m_depth, m_err = mesa_round_trips[group]
    assert (m_err, m_depth) == (0, 1)
    assert before == pytest.approx(m_before, abs=1e-6), f"{group}: defaults differ from Mesa's"
    assert changed == pytest.approx(m_changed, abs=1e-6), f"{group}: changed state differs"
    keep = [i for i in range(len(after)) if i not in MESA_DEVIATES.get(group, ())]
    assert [after[i] for i in keep] == pytest.approx([m_after[i] for i in keep], abs=1e-6)


@pytest.mark.parametrize("group", ["lighting", "viewport", "fog"])
def test_all_attrib_bits_holds_the_group(group):
    before, changed, after, _, err = _ours(attrib_round_trip, group, "GL_ALL_ATTRIB_BITS")
    assert err == 0 and after == before and changed != before


@pytest.mark.parametrize("name,program,width,height", CASES, ids=[c[0] for c in CASES])
def test_drawing_after_pop_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    a = agreement(name, ours, theirs)
    print(a)
    assert errors == 0
    assert a.covered_mesa > 500
    assert a.coverage_mismatch == 0, str(a)
    assert a.identical >= TARGET_IDENTICAL, str(a)
    assert a.within_1 >= TARGET_WITHIN_1, str(a)


@pytest.mark.parametrize("name,program,width,height", TIE_CASES, ids=[c[0] for c in TIE_CASES])
def test_halfway_colour_cases_within_one_level(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    a = agreement(name, ours, theirs)
    print(a)
    assert errors == 0 and a.covered_mesa > 500
    assert a.coverage_mismatch == 0 and a.within_1 == 1.0, str(a)


@pytest.mark.parametrize("name,program,width,height,frame_diffs", ACCUM_CASES,
                         ids=[c[0] for c in ACCUM_CASES])
def test_accumulation_buffer_programs_match_mesa(name, program, width, height, frame_diffs):
    with G.Context(width, height, accum=True):
        program(G)
        ours = np.asarray(G.glReadPixels(0, 0, width, height, G.GL_RGBA,
                                         G.GL_UNSIGNED_BYTE)).reshape(height, width, 4)
        errors = G.glGetError()
    theirs = mesa.render(program, width, height, accum=True)
    a = agreement(name, ours, theirs)
    print(a)
    assert errors == 0 and a.covered_mesa > 500
    assert a.coverage_mismatch == 0, str(a)
    n = a.covered_mesa
    # the accumulation adds nothing: at most the pixels a single frame differs at
    assert round((1.0 - a.identical) * n) <= frame_diffs, str(a)
    assert round((1.0 - a.within_1) * n) <= frame_diffs, str(a)
    if frame_diffs == 0:
        assert a.identical >= TARGET_IDENTICAL and a.within_1 >= TARGET_WITHIN_1, str(a)


@pytest.mark.parametrize("rule", TESS_RULES)
def test_tessellated_regions_cover_what_libglu_covers(rule):
    """Coverage, not triangle order: the pixels libGLU's triangles cover (flat colours)."""
    with G.Context(W, H):
        case_tess(G, rule)
        ours = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE)).reshape(H, W, 4)
        errors = G.glGetError()
    theirs = mesa.render(case_tess, W, H, args=(rule,))
    a = agreement(rule, ours, theirs)
    print(a)
    assert errors == 0
    assert a.covered_mesa > 500 if rule != "GLU_TESS_WINDING_NEGATIVE" else True
    assert a.coverage_mismatch <= 0.0005 * max(a.covered_mesa, 1), str(a)
    assert a.identical >= TARGET_IDENTICAL, str(a)


def test_tess_boundary_only_and_normal():
    ours, errors = render_shadelab(case_tess_boundary_and_normal, W, H)
    theirs = render_mesa(case_tess_boundary_and_normal, W, H)
    a = agreement("tess_boundary_and_normal", ours, theirs)
    print(a)
    assert errors == 0 and a.covered_mesa > 300      # line loops and two stars
    assert a.coverage_mismatch == 0, str(a)
    assert a.identical >= TARGET_IDENTICAL, str(a)


@pytest.mark.parametrize("type_name,lighting", [("GL_2D", False), ("GL_3D", False),
                                                ("GL_3D_COLOR", False), ("GL_3D_COLOR", True),
                                                ("GL_3D_COLOR_TEXTURE", False),
                                                ("GL_4D_COLOR_TEXTURE", False)])
def test_feedback_records_equal_mesa(type_name, lighting):
    from tests.conformance.state_cases import feedback_program
    with G.Context(64, 48):
        ours, err = feedback_program(G, type_name, lighting)
    theirs, m_err = mesa.call(feedback_program, type_name, lighting, width=64, height=48)
    assert err == m_err == 0
    assert [t for t, _ in ours] == [t for t, _ in theirs]
    for (t, a), (_, b) in zip(ours, theirs):
        assert len(a) == len(b)
        for va, vb in zip(a, b):
            assert va == pytest.approx(vb, abs=2e-6), (t, va, vb)
