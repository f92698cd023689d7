"""GL_TEXTUREn combiner sources (the crossbar): state, packing and errors. The pictures
are held to Mesa's in tests/conformance (crossbar_* cases)."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.texture.image import COMBINE_SOURCES, TP, Texture, pack, pack_units


def test_sources_are_kept_by_gl_unit_number_and_read_back():
    with G.Context(4, 4):
        G.glActiveTexture(G.GL_TEXTURE2)
        G.glTexEnvi(G.GL_TEXTURE_ENV, G.GL_TEXTURE_ENV_MODE, G.GL_COMBINE)
        G.glTexEnvi(G.GL_TEXTURE_ENV, G.GL_SOURCE1_RGB, G.GL_TEXTURE0)
        G.glTexEnvi(G.GL_TEXTURE_ENV, G.GL_SOURCE0_ALPHA, G.GL_TEXTURE3)
        assert G.glGetTexEnviv(G.GL_TEXTURE_ENV, G.GL_SOURCE1_RGB) == G.GL_TEXTURE0
        assert G.glGetTexEnviv(G.GL_TEXTURE_ENV, G.GL_SOURCE0_ALPHA) == G.GL_TEXTURE3
        G.glTexEnvi(G.GL_TEXTURE_ENV, G.GL_SOURCE2_RGB, G.GL_TEXTURE0 + 4)   # no 5th unit
        assert G.glGetError() == G.GL_INVALID_ENUM
        G.glActiveTexture(G.GL_TEXTURE0)
        assert G.glGetTexEnviv(G.GL_TEXTURE_ENV, G.GL_SOURCE1_RGB) == G.GL_PREVIOUS


def _combine_pack(sources):
    tex = Texture.from_array(np.full((2, 2, 4), 128, np.uint8))
    c = dict(source_rgb=sources, source_alpha=("TEXTURE", "PREVIOUS", "CONSTANT"))
    return pack(tex, "COMBINE", combine=c)


def test_pack_units_flags_the_crossbar_and_checks_the_units():
    plain = pack_units([_combine_pack(("TEXTURE", "PREVIOUS", "CONSTANT"))] * 2)[2]
    assert not plain[:, TP["CROSSBAR"]].any()
    cross = pack_units([_combine_pack(("TEXTURE1", "PREVIOUS", "CONSTANT")),
                        _combine_pack(("TEXTURE", "PREVIOUS", "CONSTANT"))])[2]
    assert cross[:, TP["CROSSBAR"]].all()
    assert cross[0, TP["SRC_RGB"]] == COMBINE_SOURCES.index("TEXTURE1")
    off = pack_units([_combine_pack(("ZERO", "PREVIOUS", "CONSTANT"))] * 2)[2]
    assert not off[:, TP["CROSSBAR"]].any()       # a disabled unit's zero reads nothing
    with pytest.raises(ValueError, match="reads TEXTURE3; 2 units are packed"):
        pack_units([_combine_pack(("TEXTURE3", "PREVIOUS", "CONSTANT"))] * 2)


def test_reference_crossbar_closed_form():
    """Unit 0 REPLACEs with unit 1's texel, unit 1 SUBTRACTs unit 0's from PREVIOUS: the
    result is t1 - t0 (clamped), alpha t0's; a ZERO source reads nothing."""
    from shadelab.texture import reference as R
    tex = Texture.from_array(np.zeros((2, 2, 4), np.uint8))
    _, _, p0 = pack(tex, "COMBINE", combine=dict(
        rgb="REPLACE", source_rgb=("TEXTURE1", "PREVIOUS", "CONSTANT"), alpha="REPLACE",
        source_alpha=("TEXTURE0", "PREVIOUS", "CONSTANT")))
    _, _, p1 = pack(tex, "COMBINE", combine=dict(
        rgb="SUBTRACT", source_rgb=("PREVIOUS", "TEXTURE0", "CONSTANT"), alpha="REPLACE",
        source_alpha=("PREVIOUS", "ZERO", "CONSTANT")))
    t0 = np.array([[0.25, 0.5, 0.0, 0.4]])
    t1 = np.array([[0.75, 0.25, 0.5, 1.0]])
    out = R.tex_units(np.array([[0.1, 0.2, 0.3, 1.0]]), [t0, t1], np.vstack([p0, p1]))
    np.testing.assert_allclose(out, [[0.5, 0.0, 0.5, 0.4]])
