"""The one display transform (shadelab.display), the Image that carries it, and
HDR output (.hdr, .pfm, .exr)."""

import importlib.util
import warnings

import numpy as np
import pytest

import shadelab
from shadelab.display import Display, auto_exposure, encode, percentile_exposure, reinhard
from shadelab.image import Image, check_image_path, read_hdr, read_pfm, to_uint8, write_hdr

RNG = np.random.default_rng(17)


def _hdr_image(h=9, w=13):
    """Linear colours over eight decades, with black, a NaN and an inf."""
    c = RNG.random((h, w, 3)) * 10.0 ** RNG.integers(-4, 4, size=(h, w, 1))
    c[0, 0] = 0.0
    return c.astype(np.float32)


# --------------------------------------------------------------- the transform
def test_bad_display_options_are_refused_naming_them():
    for kw, word in (({"transfer": "gamma"}, "transfer"), ({"exposure": 0}, "exposure"),
                     ({"exposure": "bright"}, "exposure"), ({"exposure": float("nan")}, "exposure"),
                     ({"tonemap": "aces"}, "tonemap"), ({"white": -1.0}, "white")):
        with pytest.raises(ValueError, match=word):
            Display(**kw)
    assert Display(tonemap="none").tonemap is None and Display(exposure=2).exposure == 2.0


def test_the_default_is_opengl_clamping_byte_for_byte():
    c = RNG.normal(0.5, 0.6, (31, 17, 3)).astype(np.float32)
    c[0, 0] = (np.nan, np.inf, -np.inf)
    out = encode(c)
    assert out.dtype == np.float32 and out.min() >= 0 and out.max() <= 1
    want = np.rint(np.clip(np.nan_to_num(c, nan=0.0), 0, 1) * np.float32(255)).astype(np.uint8)
    assert np.array_equal(to_uint8(out), want)
    assert np.array_equal(Image(c, np.ones(c.shape[:2], np.float32)).to_uint8(), want)


def test_srgb_is_the_iec_formula():
    # closed forms of IEC 61966-2-1: the linear toe and the power segment
    L = np.array([0.0, 0.002, 0.0031308, 0.18, 0.5, 1.0, 2.0])
    want = np.where(L <= 0.0031308, 12.92 * L, 1.055 * np.minimum(L, 1) ** (1 / 2.4) - 0.055)
    np.testing.assert_allclose(encode(L, Display(transfer="srgb")), want, atol=2e-7)
    assert encode(0.18, Display(transfer="srgb")) == pytest.approx(0.461356, abs=1e-5)


def test_reinhard_closed_forms_monotone_and_hue():
    grey = np.array([1.0, 1.0, 1.0])
    np.testing.assert_allclose(reinhard(grey), 0.5)            # L / (1 + L) at L = 1
    np.testing.assert_allclose(reinhard(3 * grey), 0.75)
    np.testing.assert_allclose(reinhard(4 * grey, white=4.0), 1.0)   # the white point maps to 1
    np.testing.assert_allclose(reinhard(np.zeros(3)), 0.0)
    L = np.geomspace(1e-4, 1e4, 200)[:, None] * grey
    y = reinhard(L)[:, 0]
    assert np.all(np.diff(y) > 0) and y.max() < 1
    c = np.array([[0.9, 0.3, 0.05], [4.0, 2.0, 1.0]])
    out = reinhard(c)
    np.testing.assert_allclose(out / out.sum(axis=1, keepdims=True),
                               c / c.sum(axis=1, keepdims=True), rtol=1e-12)
    with pytest.raises(ValueError, match="shape"):
        reinhard(np.ones((4, 2)))


def test_the_order_is_exposure_tonemap_clamp_transfer():
    # 0.25 exposed by 4 is L = 1, Reinhard 0.5, sRGB 1.055 * 0.5^(1/2.4) - 0.055
    d = Display(transfer="srgb", exposure=4.0, tonemap="reinhard")
    v = encode(np.full((1, 1, 3), 0.25), d)
    np.testing.assert_allclose(v, 1.055 * 0.5 ** (1 / 2.4) - 0.055, rtol=1e-6)
    # without the tone map the same exposure clamps at 1
    np.testing.assert_allclose(encode(np.full((1, 1, 3), 0.3), Display(exposure=4.0)), 1.0)


def test_auto_exposure_is_the_percentile_rule():
    v = np.arange(1.0, 101.0)                       # the 97th percentile of 1..100 is 97
    assert percentile_exposure(v) == pytest.approx(0.85 / 97)
    assert percentile_exposure(v, key=1.0, percentile=50) == pytest.approx(1 / 50)
    assert percentile_exposure(np.zeros(5)) == 1.0 and percentile_exposure([]) == 1.0
    img = np.zeros((10, 10, 3))
    img[..., 1] = v.reshape(10, 10)                 # the largest channel counts
    assert auto_exposure(img) == pytest.approx(0.85 / 97)
    cov = np.zeros((10, 10), bool)
    cov[:5] = True                                  # only 1..50 are looked at
    assert auto_exposure(img, cov) == pytest.approx(0.85 / 49)
    out = encode(img, Display(exposure="auto"), cov)
    np.testing.assert_allclose(out[4, 8, 1], 49 * 0.85 / 49, rtol=1e-6)


def test_radiosity_auto_exposure_is_the_same_rule_on_patches():
    from types import SimpleNamespace

    from shadelab.radiosity.display import auto_exposure as patch_exposure
    B = RNG.random((50, 3))
    area = RNG.random(50) + 0.1
    patches = SimpleNamespace(emission=np.zeros((50, 3)), area=area)
    assert patch_exposure(patches, B) == percentile_exposure(B.max(axis=1), area)


# ---------------------------------------------------------------- the renderers
@pytest.fixture(scope="module")
def scene():
    return shadelab.default_scene()


def test_raster_and_raytrace_8_bits_unchanged_and_options_of_every_method(scene, tmp_path):
    from PIL import Image as PILImage
    for method in ("raster", "raytrace"):
        img = shadelab.render(scene, 40, 30, method=method)
        assert img.display == Display()
        want = np.rint(np.clip(img.color, 0, 1) * np.float32(255)).astype(np.uint8)
        assert np.array_equal(img.to_uint8(), want)
        img.save(tmp_path / f"{method}.png")
        assert np.array_equal(np.asarray(PILImage.open(tmp_path / f"{method}.png")), want)
        shown = shadelab.render(scene, 40, 30, method=method, transfer="srgb", exposure=1.5,
                                tonemap="reinhard")
        assert shown.display == Display("srgb", 1.5, "reinhard")
        np.testing.assert_array_equal(shown.color, img.color)     # the colour stays linear
        np.testing.assert_allclose(shown.encoded(), encode(img.color, shown.display))
        over = shadelab.render(scene, 8, 6, method=method, display=Display("srgb"), exposure=2)
        assert over.display == Display("srgb", 2.0)
    with pytest.raises(ValueError, match="transfer"):
        shadelab.render(scene, 8, 6, transfer="gamma")
    with pytest.raises(TypeError, match="display"):
        shadelab.render(scene, 8, 6, display="srgb")


def test_radiosity_goes_through_the_same_transform():
    from shadelab.radiosity import solve
    from shadelab.scene.cornell import cornell_box
    box = cornell_box()
    sol = solve(box, patches=120)
    img = sol.render(width=24, height=24)
    assert img.display == Display("srgb", sol.exposure)           # its default look
    lin = sol.render(width=24, height=24, transfer="linear", exposure=2.0, tonemap="reinhard")
    np.testing.assert_array_equal(lin.color, img.color)
    assert lin.display == Display("linear", 2.0, "reinhard")
    via = shadelab.render(box, 24, 24, method="radiosity", patches=120, exposure="auto",
                          transfer="srgb")
    assert via.display.exposure == pytest.approx(sol.exposure)
    np.testing.assert_allclose(via.color, img.color, rtol=1e-6, atol=1e-7)
    with pytest.raises(ValueError, match="tonemap"):
        shadelab.render(box, 8, 8, method="radiosity", patches=60, tonemap="filmic")


# -------------------------------------------------------------------- HDR files
@pytest.mark.parametrize("w", [5, 13, 300])        # flat scanlines; run-length with 1 and 3 runs
def test_hdr_round_trip_within_rgbe_precision(tmp_path, w):
    c = _hdr_image(7, w)
    write_hdr(tmp_path / "a.hdr", c)
    back = read_hdr(tmp_path / "a.hdr")
    assert back.shape == c.shape and back.dtype == np.float32
    peak = c.max(axis=2, keepdims=True)
    assert np.all(np.abs(back - c) <= peak / 128)
    assert np.all(back[0, 0] == 0)


def test_hdr_reader_takes_runs_and_refuses_other_files(tmp_path):
    # one scanline of 8 pixels, each plane one run: R = 128 (2^(e-8) (128 + 0.5)), G = B = 0
    head = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X 8\n"
    planes = bytes([2, 2, 0, 8, 136, 128, 136, 0, 136, 0, 136, 129])
    (tmp_path / "r.hdr").write_bytes(head + planes)
    np.testing.assert_allclose(read_hdr(tmp_path / "r.hdr")[0, :, 0], 128.5 * 2.0 ** (129 - 136))
    (tmp_path / "bad.hdr").write_bytes(b"P6\n1 1\n255\n\0\0\0")
    with pytest.raises(ValueError, match="bad.hdr"):
        read_hdr(tmp_path / "bad.hdr")


def test_image_save_writes_linear_hdr_pfm_and_exr(tmp_path):
    c = _hdr_image()
    img = Image(c, np.ones(c.shape[:2], np.float32), display=Display("srgb", 4.0))
    img.save(tmp_path / "a.hdr")
    assert np.all(np.abs(read_hdr(tmp_path / "a.hdr") - c) <= c.max(axis=2, keepdims=True) / 128)
    img.save(tmp_path / "a.pfm")
    assert np.array_equal(read_pfm(tmp_path / "a.pfm"), c)                 # float32 exactly
    if importlib.util.find_spec("OpenEXR") is not None:
        import OpenEXR
        img.save(tmp_path / "a.exr")
        with OpenEXR.File(str(tmp_path / "a.exr")) as f:
            assert np.array_equal(f.channels()["RGB"].pixels, c)
    imageio = pytest.importorskip("imageio.v3")
    try:
        with warnings.catch_warnings():             # its plugins' deprecation notices
            warnings.simplefilter("ignore")
            other = imageio.imread(tmp_path / "a.hdr")
    except Exception as e:  # noqa: BLE001 (imageio without a Radiance backend raises its own)
        pytest.skip(f"imageio cannot read .hdr here ({type(e).__name__})")
    np.testing.assert_allclose(other, read_hdr(tmp_path / "a.hdr"), rtol=1e-6)


def test_exr_without_openexr_is_refused_naming_the_extra(monkeypatch):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "OpenEXR" else real(name, *a))
    with pytest.raises(ValueError, match=r"shadelab\[exr\]"):
        check_image_path("out.exr")
    check_image_path("out.hdr")
    check_image_path("out.pfm")
    with pytest.raises(ValueError, match=r"\.xyz.*\.hdr"):
        check_image_path("out.xyz")


# ------------------------------------------------------------- the command line
def test_cli_checks_the_output_and_options_before_rendering(monkeypatch, tmp_path, capsys):
    from shadelab.cli import main

    def no_render(*a, **kw):
        raise AssertionError("rendered before the output was checked")
    monkeypatch.setattr(shadelab, "render", no_render)
    assert main(["render", "-o", str(tmp_path / "out.xyz")]) != 0
    assert ".xyz" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["render", "--exposure", "bright", "-o", str(tmp_path / "a.png")])
    with pytest.raises(SystemExit):
        main(["radiosity", "--tonemap", "filmic", "-o", str(tmp_path / "a.png")])


def test_cli_render_writes_hdr_and_applies_the_display(scene, tmp_path):
    from PIL import Image as PILImage

    from shadelab.cli import main
    assert main(["render", "--size", "32x24", "-o", str(tmp_path / "a.hdr"), "--quiet"]) == 0
    want = shadelab.render(scene, 32, 24)
    back = read_hdr(tmp_path / "a.hdr")
    assert np.all(np.abs(back - want.color) <= want.color.max(axis=2, keepdims=True) / 128)
    assert main(["render", "--size", "32x24", "-o", str(tmp_path / "s.png"), "--transfer", "srgb",
                 "--exposure", "auto", "--tonemap", "reinhard", "--quiet"]) == 0
    shown = want.with_display(transfer="srgb", exposure="auto", tonemap="reinhard")
    assert np.array_equal(np.asarray(PILImage.open(tmp_path / "s.png")), shown.to_uint8())


def test_local_versus_global_panels_share_one_display(monkeypatch):
    from shadelab.figures import radiosity as fig
    from shadelab.figures.figure import Options
    seen = {}
    monkeypatch.setattr(fig, "row", lambda images, labels: seen.setdefault("images", images))
    fig.local_vs_global(Options(size=(24, 24), quick=True))
    assert [im.display for im in seen["images"]] == [fig.LOCAL_VS_GLOBAL_DISPLAY] * 3
    assert fig.LOCAL_VS_GLOBAL_DISPLAY == Display(transfer="srgb", exposure="auto")
