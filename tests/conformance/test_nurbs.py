"""GLU NURBS curves, trimming, outlines and tessellator callbacks on shadelab.gl against
Mesa's llvmpipe with libGLU (see nurbs_cases.py).

Untrimmed surfaces are tessellated as libGLU tessellates them (``redbook_surface``
identical to Mesa on every pixel, ``surface_tessellator`` on 99.97 % and within 1/255
on all: its callbacks hand over float64 vertices where libGLU's are float32, and
since the planes moved to llvmpipe's y-down frame one lit pixel rounds the other way;
16 % and 49 % with one evaluator grid per patch). For trimmed ones libGLU samples patch boundaries more finely
than its interior grid and stitches them with fans, while shadelab.gl draws the grid to
the boundary and clips the cells a trim loop crosses. So exact equality is reported, not
asked: per case, the covered pixels differ on at most the fraction below and the colours
of the covered pixels are within 2/255 on at least the fraction below (figures against
Mesa 22.3.6, libGLU 9.0.2, in docs/gl.md).
"""

import numpy as np
import pytest

import shadelab.gl as G
from tests.conformance.compare import agreement, render_mesa, render_shadelab
from tests.conformance.nurbs_cases import NURBS_CASES
from tests.oracles import mesa

pytestmark = pytest.mark.mesa

# name: (least fraction within 2/255, most coverage mismatch as a fraction of covered)
FLOORS = {"redbook_trim": (0.93, 0.005), "trim_island": (0.99, 0.005),
          "redbook_curve": (0.999, 0.0), "curve_colored_knots": (0.99, 0.0),
          "tessellator_callbacks": (0.93, 0.005), "outline_patch": (0.999, 0.0),
          "redbook_surface": (1.0, 0.0), "surface_tessellator": (1.0, 0.0)}



@pytest.mark.parametrize("name,program,width,height", NURBS_CASES,
                         ids=[c[0] for c in NURBS_CASES])
def test_nurbs_case_matches_mesa(name, program, width, height):
    ours, errors = render_shadelab(program, width, height)
    theirs = render_mesa(program, width, height)
    ca, cb = ours[..., 3] > 0, theirs[..., 3] > 0
    union = ca | cb
    d = np.abs(ours.astype(np.int16) - theirs.astype(np.int16)).max(-1)
    within_2 = float((d[union] <= 2).mean())
    mismatch = float((ca != cb).sum() / max(int(cb.sum()), 1))
    least, most = FLOORS[name]
    assert errors == 0, f"{name}: the program raised GL error {errors:#x} on shadelab.gl"
    assert cb.sum() > 250, f"{name}: the reference drew almost nothing"
    assert mismatch <= most, f"{name}: coverage differs on {mismatch:.2%} of the covered pixels"
    assert within_2 >= least, f"{name}: within 2/255 on {within_2:.4f} of the covered pixels"


CULLING_ARGS = [(culling, shift, curve) for curve in (False, True)
                for culling, shift in ((False, 0.0), (True, 0.0), (True, -5.0), (False, -5.0))]


@pytest.mark.parametrize("culling,shift,curve", CULLING_ARGS)
def test_culling_skips_the_pieces_libglu_skips(culling, shift, curve):
    """GLU_CULLING against libGLU (through GLU_NURBS_TESSELLATOR callbacks): the same
    pieces of a three-piece surface or curve hand over no vertex at all; libGLU samples
    surfaces adaptively, so only curves' vertex counts are compared exactly."""
    from tests.conformance.nurbs_cases import culling_program
    theirs = mesa.call(culling_program, culling, shift, curve, width=64, height=64)
    with G.Context(64, 64):
        ours = culling_program(G, culling, shift, curve)
    assert [n > 0 for n in ours] == [n > 0 for n in theirs], (ours, theirs)
    assert sum(n == 0 for n in theirs) == (1 if culling else 0)   # the case culls
    if curve:
        assert ours == theirs


def _dilate(mask):
    out = mask.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            out |= np.roll(np.roll(mask, dy, 0), dx, 1)
    return out


@pytest.mark.parametrize("trimmed,flip", [(False, False), (True, False), (False, True),
                                          (True, True)])
def test_outline_polygon_outlines_libglus_surface(trimmed, flip):
    """GLU_OUTLINE_POLYGON against libGLU: libGLU samples its own (finer, adaptive) grid,
    so the lines are not the same pixels; asked instead: every line pixel lies on (within
    a pixel of) libGLU's picture of the surface (GLU_FILL without culling), and the outline
    covers 50-150 % as many pixels as libGLU's, also where the surface shows its back
    under GL_CULL_FACE (outlines are lines: libGLU does not cull them)."""
    from tests.conformance.nurbs_cases import H as h
    from tests.conformance.nurbs_cases import W as w
    from tests.conformance.nurbs_cases import outline_polygon

    def prog(gl):
        outline_polygon(gl, trimmed, False, flip)
    ours, errors = render_shadelab(prog, w, h)
    theirs = mesa.render(outline_polygon, w, h, args=(trimmed, False, flip))
    # libGLU's filled surface in the same view, nothing culled
    filled = mesa.render(outline_polygon, w, h, args=(trimmed, True, flip, False))
    assert errors == 0
    ca, cb = ours[..., 3] > 0, theirs[..., 3] > 0
    surface = filled[..., 3] > 0
    outside = int((ca & ~_dilate(surface)).sum())
    print(f"trimmed={trimmed} flip={flip}: {int(ca.sum())} outline pixels "
          f"(libGLU {int(cb.sum())}), {outside} off libGLU's surface")
    assert outside == 0
    assert 0.5 * cb.sum() <= ca.sum() <= 1.5 * cb.sum()


@pytest.mark.parametrize("flip", [False, True])
def test_fill_is_culled_as_libglu_culls_it(flip):
    """GLU_FILL under GL_CULL_FACE: the grid's triangles face the way libGLU's do, so the
    surface is kept from the front (coverage within 1 % of libGLU's, unlit: one colour)
    and culled from the back (only the quad drawn after it is left, identical)."""
    from tests.conformance.nurbs_cases import H as h
    from tests.conformance.nurbs_cases import W as w
    from tests.conformance.nurbs_cases import outline_polygon

    def prog(gl):
        outline_polygon(gl, False, True, flip)
    ours, errors = render_shadelab(prog, w, h)
    theirs = mesa.render(outline_polygon, w, h, args=(False, True, flip))
    a = agreement("fill_culled", ours, theirs)
    print(a)
    assert errors == 0 and a.covered_mesa > 50
    if flip:
        assert a.coverage_mismatch == 0 and a.identical == 1.0, str(a)
    else:
        assert a.covered_mesa > 1000 and a.coverage_mismatch <= 0.01 * a.covered_mesa, str(a)
