"""The texture sampler: the Numba kernel against the NumPy reference, and closed forms."""

import math

import numpy as np
import pytest

from shadelab.texture import FILTERS, FORMATS, TP, WRAPS, Texture, pack
from shadelab.texture import kernels as K
from shadelab.texture import reference as R

_NC = {"RGBA": 4, "RGB": 3, "LUMINANCE": 1, "ALPHA": 1, "INTENSITY": 1, "LUMINANCE_ALPHA": 2,
       "DEPTH_COMPONENT": 1}


def _kernel_sample(tx, lv, p, s, t, lam):
    out = np.empty((len(s), 4))
    K.sample_many(tx, lv, p, np.asarray(s, float), np.asarray(t, float),
                  np.asarray(lam, float), out)
    return out


@pytest.mark.parametrize("wrap", WRAPS)
@pytest.mark.parametrize("min_filter", FILTERS)
def test_kernel_equals_reference(wrap, min_filter):
    rng = np.random.default_rng(WRAPS.index(wrap) * 10 + FILTERS.index(min_filter))
    img = rng.integers(0, 256, (16, 8, 4), dtype=np.uint8)
    for fmt in FORMATS:
        tex = Texture.from_array(img[..., :_NC[fmt]], fmt, mipmaps=True, wrap_s=wrap,
                                 wrap_t="MIRRORED_REPEAT" if wrap == "REPEAT" else wrap,
                                 min_filter=min_filter, mag_filter="LINEAR",
                                 border_color=(0.1, 0.2, 0.3, 0.4), lod_bias=0.25)
        tx, lv, p = pack(tex)
        n = 3000
        s, t = rng.uniform(-2.5, 2.5, n), rng.uniform(-2.5, 2.5, n)
        lam = rng.uniform(-2, 6, n)
        ref = R.sample(tx, lv, p, s, t, lam)
        np.testing.assert_allclose(_kernel_sample(tx, lv, p, s, t, lam), ref, atol=1e-12)
        cf = rng.uniform(0, 1, (n, 4))
        for env in range(5):
            p[14 + 1] = env
            out = np.empty((n, 4))
            K.tex_env_many(cf, ref, p, out)
            np.testing.assert_allclose(out, R.tex_env(cf, ref, p), atol=1e-12)


def _ramp(values, **kw):
    a = np.asarray(values, np.float32).reshape(1, -1)
    return pack(Texture.from_array(a, "LUMINANCE", quantize=False, **kw))


def test_nearest_returns_the_texel_whose_centre_is_nearest():
    tx, lv, p = _ramp([0.0, 0.25, 0.5, 1.0], min_filter="NEAREST", mag_filter="NEAREST",
                      wrap_s="CLAMP_TO_EDGE")
    s = np.array([0.01, 0.24, 0.26, 0.49, 0.51, 0.74, 0.76, 0.99])
    got = R.sample(tx, lv, p, s, 0.5, -np.inf)[:, 0]
    np.testing.assert_array_equal(got, [0, 0, 0.25, 0.25, 0.5, 0.5, 1, 1])


def test_linear_of_a_two_texel_ramp_is_the_exact_lerp():
    tx, lv, p = _ramp([0.2, 0.9], min_filter="LINEAR", mag_filter="LINEAR",
                      wrap_s="CLAMP_TO_EDGE", wrap_t="CLAMP_TO_EDGE")
    s = np.linspace(0.25, 0.75, 11)                 # between the two texel centres
    want = 0.2 + (s - 0.25) / 0.5 * 0.7
    np.testing.assert_allclose(R.sample(tx, lv, p, s, 0.5, -np.inf)[:, 0], want, atol=1e-7)
    np.testing.assert_allclose(_kernel_sample(tx, lv, p, s, np.full(11, .5), np.full(11, -np.inf))
                               [:, 0], want, atol=1e-7)


def test_lod_of_a_2_to_1_minification_is_1():
    assert R.lod(2.0, 0.0, 0.0, 2.0) == 1.0
    assert K.lod(2.0, 0.0, 0.0, 2.0) == 1.0
    assert K.lod(1.0, 0.0, 0.0, 1.0) == 0.0 and K.lod(8.0, 0.0, 0.0, 0.5) == 3.0
    assert K.lod(3.0, -1.0, 0.0, 0.0) == pytest.approx(math.log2(3.0))
    assert K.lod(0.0, 0.0, 0.0, 0.0) == -math.inf


# s = -0.2 and 1.2 on 4 texels (0, 0.25, 0.75, 1): REPEAT reads s = 0.8 (texel 3) and 0.2
# (texel 0); MIRRORED_REPEAT 0.2 and 0.8; the clamps the edge texels; CLAMP_TO_BORDER the border
@pytest.mark.parametrize("wrap,want", [("REPEAT", [1.0, 0.0]), ("CLAMP_TO_EDGE", [0.0, 1.0]),
                                       ("MIRRORED_REPEAT", [0.0, 1.0]),
                                       ("CLAMP_TO_BORDER", [0.5, 0.5]),
                                       ("CLAMP", [0.0, 1.0])])
def test_wrap_modes_outside_0_1(wrap, want):
    tx, lv, p = _ramp([0.0, 0.25, 0.75, 1.0], min_filter="NEAREST", mag_filter="NEAREST",
                      wrap_s=wrap, border_color=(0.5, 0.5, 0.5, 1.0))
    got = R.sample(tx, lv, p, np.array([-0.2, 1.2]), 0.5, -np.inf)[:, 0]
    np.testing.assert_array_equal(got, want)
    np.testing.assert_array_equal(_kernel_sample(tx, lv, p, [-0.2, 1.2], [0.5, 0.5],
                                                 [-np.inf, -np.inf])[:, 0], want)


def test_box_mipmaps_of_a_checkerboard_are_grey():
    chk = ((np.indices((8, 8)).sum(0) % 2) * 255).astype(np.uint8)
    tex = Texture.from_array(chk, mipmaps=True)
    assert [lev.shape[:2] for lev in tex.levels] == [(8, 8), (4, 4), (2, 2), (1, 1)]
    assert np.all(tex.levels[1][..., 0] == np.float32(128 / 255))    # (0 + 255*2 + 0 + 2) / 4
    assert tex.complete()
    tex.levels.pop()
    assert not tex.complete()


def test_incomplete_texture_packs_no_texture():
    tex = Texture.from_array(np.zeros((4, 4, 3), np.uint8), min_filter="LINEAR_MIPMAP_LINEAR")
    assert pack(tex)[2][0] == 0.0


def test_formats_expand_as_gl_table_3_21():
    a = np.array([[[0.4, 0.8]]], np.float32)
    for fmt, want in (("LUMINANCE", (0.4, 0.4, 0.4, 1.0)), ("ALPHA", (0, 0, 0, 0.4)),
                      ("INTENSITY", (0.4,) * 4), ("LUMINANCE_ALPHA", (0.4, 0.4, 0.4, 0.8))):
        tex = Texture.from_array(a[..., :2 if fmt == "LUMINANCE_ALPHA" else 1], fmt,
                                 quantize=False)
        np.testing.assert_allclose(tex.levels[0][0, 0], want, atol=1e-7)
    with pytest.raises(ValueError, match="components"):
        Texture.from_array(np.zeros((2, 2, 3)), "LUMINANCE")
    with pytest.raises(ValueError, match="wrap_s"):
        Texture.from_array(np.zeros((2, 2, 3)), wrap_s="WRAP")


def test_from_file_reads_png_bottom_row_first(tmp_path):
    from PIL import Image
    a = np.zeros((2, 3, 3), np.uint8)
    a[0] = 255                                     # top row of the picture white
    Image.fromarray(a).save(tmp_path / "t.png")
    tex = Texture.from_file(tmp_path / "t.png")
    assert tex.format == "RGB" and tex.levels[0].shape == (2, 3, 4)
    assert tex.levels[0][1, 0, 0] == 1.0 and tex.levels[0][0, 0, 0] == 0.0


# -- depth textures and the shadow compare -------------------------------------------------------

@pytest.mark.parametrize("func", ["NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL",
                                  "GEQUAL", "ALWAYS"])
def test_depth_compare_kernel_equals_reference(func):
    rng = np.random.default_rng(len(func))
    depth = rng.integers(0, 8, (8, 16)).astype(np.float32) / 7   # ties with r below
    for filt, wrap, mode in (("NEAREST", "REPEAT", "LUMINANCE"),
                             ("LINEAR", "CLAMP_TO_EDGE", "INTENSITY"),
                             ("LINEAR_MIPMAP_LINEAR", "CLAMP_TO_BORDER", "ALPHA")):
        tex = Texture.from_array(depth, "DEPTH_COMPONENT", quantize=False,
                                 mipmaps=filt.endswith("LINEAR") and "MIPMAP" in filt,
                                 min_filter=filt,
                                 mag_filter="NEAREST" if filt == "NEAREST" else "LINEAR",
                                 wrap_s=wrap, wrap_t=wrap, border_color=(0.5, 0, 0, 0),
                                 compare_mode=True, compare_func=func, depth_mode=mode)
        tx, lv, p = pack(tex)
        n = 2000
        s, t = rng.uniform(-0.5, 1.5, n), rng.uniform(-0.5, 1.5, n)
        r = np.where(rng.uniform(size=n) < 0.3, rng.integers(0, 8, n) / 7,
                     rng.uniform(-0.2, 1.2, n))
        lam = rng.uniform(-2, 4, n)
        out = np.empty((n, 4))
        K.sample_r_many(tx, lv, p, s, t, r, lam, out)
        np.testing.assert_allclose(out, R.sample(tx, lv, p, s, t, lam, r), atol=1e-12)


def test_linear_compare_is_the_weighted_fraction_of_four_compares():
    """Depths 0 | 1 across two texels, r = 0.5 with LEQUAL: the left texel fails, the
    right passes; at u = 1 (halfway between the texel centres) half the weight passes."""
    tex = Texture.from_array(np.array([[0.0, 1.0]], np.float32), "DEPTH_COMPONENT",
                             quantize=False, min_filter="LINEAR", mag_filter="LINEAR",
                             wrap_s="CLAMP_TO_EDGE", compare_mode=True)
    tx, lv, p = pack(tex)
    s = np.array([0.25, 0.5, 0.625, 0.75])
    out = np.empty((4, 4))
    K.sample_r_many(tx, lv, p, s, np.full(4, 0.5), np.full(4, 0.5), np.full(4, -np.inf), out)
    np.testing.assert_allclose(out[:, 0], [0.0, 0.5, 0.75, 1.0])
    np.testing.assert_allclose(out[:, 3], 1.0)                  # LUMINANCE: alpha 1
    # r = 2 is clamped to 1 first: 1 <= 0 fails, 1 <= 1 passes, the same fractions
    K.sample_r_many(tx, lv, p, s, np.full(4, 0.5), np.full(4, 2.0), np.full(4, -np.inf), out)
    np.testing.assert_allclose(out[:, 0], [0.0, 0.5, 0.75, 1.0])


# -- GL_COMBINE ---------------------------------------------------------------------------------

def test_combine_kernel_equals_reference():
    from shadelab.texture.image import (COMBINE_FUNCS, COMBINE_OPERANDS, COMBINE_SOURCES,
                                        TP)
    rng = np.random.default_rng(7)
    tex = Texture.from_array(np.zeros((2, 2, 4), np.uint8))
    n = 64
    for k in range(160):
        combine = dict(rgb=COMBINE_FUNCS[k % 8], alpha=COMBINE_FUNCS[rng.integers(6)],
                       source_rgb=tuple(rng.choice(COMBINE_SOURCES, 3)),
                       operand_rgb=tuple(rng.choice(COMBINE_OPERANDS, 3)),
                       source_alpha=tuple(rng.choice(COMBINE_SOURCES, 3)),
                       operand_alpha=tuple(rng.choice(COMBINE_OPERANDS[2:], 3)),
                       rgb_scale=float(rng.choice([1, 2, 4])),
                       alpha_scale=float(rng.choice([1, 2, 4])))
        _, _, p = pack(tex, "COMBINE", rng.uniform(0, 1, 4), combine=combine)
        assert p[TP["ENV"]] == 5
        cf, ct = rng.uniform(0, 1, (n, 4)), rng.uniform(0, 1, (n, 4))
        out = np.empty((n, 4))
        K.tex_env_many(cf, ct, p, out)
        np.testing.assert_allclose(out, R.tex_env(cf, ct, p), atol=1e-12)


def test_combine_closed_forms():
    tex = Texture.from_array(np.zeros((2, 2, 4), np.uint8))
    cf = np.array([[0.2, 0.4, 0.6, 0.8]])
    ct = np.array([[1.0, 0.5, 0.0, 0.25]])
    # INTERPOLATE texture and primary by the constant's alpha 0.25
    _, _, p = pack(tex, "COMBINE", (0, 0, 0, 0.25), combine=dict(
        rgb="INTERPOLATE", source_rgb=("TEXTURE", "PRIMARY_COLOR", "CONSTANT"), alpha="REPLACE",
        source_alpha=("PRIMARY_COLOR", "TEXTURE", "CONSTANT")))
    np.testing.assert_allclose(R.tex_env(cf, ct, p), [[0.4, 0.425, 0.45, 0.8]])
    # DOT3_RGBA of the texture with itself: 4 (0.25 + 0 + 0.25) = 2, clamped to 1
    _, _, p = pack(tex, "COMBINE", combine=dict(rgb="DOT3_RGBA",
                                                source_rgb=("TEXTURE", "TEXTURE", "CONSTANT")))
    np.testing.assert_allclose(R.tex_env(cf, ct, p), [[1.0, 1.0, 1.0, 1.0]])
    # ADD_SIGNED primary + (1 - texture) - 1/2, scaled by 2
    _, _, p = pack(tex, "COMBINE", combine=dict(
        rgb="ADD_SIGNED", source_rgb=("PRIMARY_COLOR", "TEXTURE", "CONSTANT"),
        operand_rgb=("SRC_COLOR", "ONE_MINUS_SRC_COLOR", "SRC_COLOR"), rgb_scale=2.0))
    np.testing.assert_allclose(R.tex_env(cf, ct, p)[0, :3], [0.0, 0.8, 1.0])


# -- several texture units ----------------------------------------------------------------------

def test_unit_env_kernel_equals_reference_with_primary_and_previous_apart():
    """tex_env_unit (PREVIOUS = the unit before's result, PRIMARY_COLOR the fragment's
    primary colour, now two different colours) against the NumPy reference."""
    from shadelab.texture.image import (COMBINE_FUNCS, COMBINE_OPERANDS, COMBINE_SOURCES,
                                        ENVS, FORMATS)
    rng = np.random.default_rng(11)
    n = 64
    for k in range(120):
        fmt = FORMATS[k % len(FORMATS)]
        tex = Texture.from_array(np.zeros((2, 2, 4), np.uint8))
        combine = dict(rgb=COMBINE_FUNCS[k % 8], alpha=COMBINE_FUNCS[rng.integers(6)],
                       source_rgb=tuple(rng.choice(COMBINE_SOURCES, 3)),
                       operand_rgb=tuple(rng.choice(COMBINE_OPERANDS, 3)),
                       source_alpha=tuple(rng.choice(COMBINE_SOURCES, 3)),
                       operand_alpha=tuple(rng.choice(COMBINE_OPERANDS[2:], 3)),
                       rgb_scale=float(rng.choice([1, 2, 4])),
                       alpha_scale=float(rng.choice([1, 2, 4])))
        env = ENVS[k % len(ENVS)]
        _, _, p = pack(tex, env, rng.uniform(0, 1, 4), combine=combine)
        p[TP["FORMAT"]] = FORMATS.index(fmt)
        cf, cp, ct = (rng.uniform(0, 1, (n, 4)) for _ in range(3))
        out = np.empty((n, 4))
        K.tex_env_unit_many(cf, cp, ct, p, out)
        np.testing.assert_allclose(out, R.tex_env(cf, ct, p, cp), atol=1e-12)


def test_units_chain_closed_form():
    """Two units by hand: MODULATE then ADD_SIGNED(PREVIOUS, TEXTURE), then a unit that
    packs no texture passes the colour on; PRIMARY_COLOR on unit 1 reads the primary."""
    tex = Texture.from_array(np.zeros((2, 2, 4), np.uint8))
    _, _, p0 = pack(tex, "MODULATE")
    _, _, p1 = pack(tex, "COMBINE", combine=dict(rgb="ADD_SIGNED", alpha="REPLACE",
                                                 source_rgb=("PREVIOUS", "TEXTURE", "CONSTANT"),
                                                 source_alpha=("PRIMARY_COLOR", "PREVIOUS",
                                                               "CONSTANT")))
    params = np.vstack([p0, p1, np.zeros_like(p0)])
    cp = np.array([[0.8, 0.4, 1.3, 0.5]])              # primary (clamped to 1 first)
    t0 = np.array([[0.5, 0.5, 0.5, 0.6]])
    t1 = np.array([[0.7, 0.2, 0.5, 1.0]])
    out = R.tex_units(cp, [t0, t1, np.zeros((1, 4))], params)
    prev = np.array([0.4, 0.2, 0.5, 0.3])               # unit 0: MODULATE
    want = np.clip(prev[:3] + t1[0, :3] - 0.5, 0, 1)    # unit 1: ADD_SIGNED
    np.testing.assert_allclose(out[0, :3], want)
    assert out[0, 3] == 0.5                             # PRIMARY_COLOR's alpha, not PREVIOUS'
