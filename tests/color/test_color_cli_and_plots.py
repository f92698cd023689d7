"""`shadelab color ...`, convert() between every pair of models, and the pictures."""

import argparse
from pathlib import Path

import colour
import numpy as np
import pytest
from PIL import Image

from shadelab import color_cli
from shadelab.color import MODELS, convert, eotf_sRGB, plots, white_point
from shadelab.color.conversion import _path

REPO = Path(__file__).resolve().parents[2]


def parse(*argv):
    parser = argparse.ArgumentParser(prog="shadelab")
    color_cli.add_parser(parser.add_subparsers(dest="command", required=True))
    return parser.parse_args(list(argv))


def run(*argv):
    return color_cli.run(parse(*argv))


class TestConvert:
    RGB = np.random.default_rng(0).uniform(0.05, 0.95, (50, 3))

    @pytest.mark.parametrize("model", [m for m in MODELS if m != "rgb"])
    def test_round_trip_through_every_model(self, model):
        there = convert(self.RGB, "rgb", model)
        assert there.shape == (50, MODELS[model])
        np.testing.assert_allclose(convert(there, model, "rgb"), self.RGB, atol=1e-9)

    def test_every_pair_is_the_composition_through_rgb(self):
        for source in MODELS:
            values = convert(self.RGB[:5], "rgb", source)
            for target in MODELS:
                direct = convert(values, source, target)
                via_rgb = convert(convert(values, source, "rgb"), "rgb", target)
                np.testing.assert_allclose(
                    direct, via_rgb, atol=1e-9, err_msg=f"{source} -> {target}"
                )

    def test_paths_are_shortest(self):
        assert _path("hsv", "hls") == [("hsv", "rgb"), ("rgb", "hls")]
        assert _path("cmyk", "lab")[-1] == ("xyz", "lab")
        assert _path("rgb", "rgb") == []

    def test_against_colour(self):
        np.testing.assert_allclose(convert(self.RGB, "rgb", "linear"), eotf_sRGB(self.RGB))
        lab = convert(self.RGB, "rgb", "lab")
        xyz = convert(self.RGB, "rgb", "xyz")
        np.testing.assert_allclose(lab, colour.XYZ_to_Lab(xyz, white_point("D65")), atol=1e-10)

    def test_errors(self):
        with pytest.raises(ValueError, match="unknown"):
            convert([0, 0, 0], "rgb", "hsi")
        with pytest.raises(ValueError, match="4 components"):
            convert([0, 0, 0], "cmyk", "rgb")


class TestCli:
    def test_convert(self, capsys):
        assert run("color", "convert", "0.2 0.4 0.6", "--from", "rgb", "--to", "hsv") == 0
        assert capsys.readouterr().out.strip() == "210.000000 0.666667 0.600000"

    def test_convert_to_all(self, capsys):
        assert run("color", "convert", "0.2,0.4,0.6", "--from", "RGB", "--to", "all") == 0
        lines = capsys.readouterr().out.strip().splitlines()
        assert len(lines) == len(MODELS) - 1
        assert lines[lines.index(next(l for l in lines if l.startswith("cmyk")))].split()[1:] == [
            "0.666667",
            "0.333333",
            "0.000000",
            "0.400000",
        ]

    def test_convert_error_is_a_message(self, capsys):
        assert run("color", "convert", "1 2", "--from", "rgb", "--to", "hsv") == 2
        assert "3 components" in capsys.readouterr().err

    def test_unknown_model_is_rejected_by_the_parser(self):
        with pytest.raises(SystemExit):
            parse("color", "convert", "1 2 3", "--from", "rgb", "--to", "hsi")

    def test_info_wavelength(self, capsys):
        assert run("color", "info", "520nm") == 0
        out = capsys.readouterr().out
        assert "0.074302 0.833803" in out
        assert "#00ff" in out
        assert "520.00 nm" in out
        for name in ("sRGB", "NTSC 1953", "Adobe RGB 1998", "Rec. 2020", "CIE RGB"):
            assert any(
                line.split()[:-3] == name.split() and line.endswith("out of gamut")
                for line in out.splitlines()
            )

    def test_info_chromaticity(self, capsys):
        assert run("color", "info", "0.3,0.2") == 0
        out = capsys.readouterr().out
        assert "-555.3" in out and "purple" in out
        assert "sRGB             in gamut" in out
        assert run("color", "info", "nonsense") == 2

    @pytest.mark.parametrize("suffix", ["png", "svg"])
    def test_diagram_files(self, tmp_path, suffix, monkeypatch, capsys):
        original = plots.plot_chromaticity_diagram
        monkeypatch.setattr(
            plots, "plot_chromaticity_diagram", lambda **kw: original(resolution=120, **kw)
        )
        target = tmp_path / f"diagram.{suffix}"
        assert (
            run(
                "color",
                "diagram",
                "-o",
                str(target),
                "--point",
                "0.45,0.30",
                "--line",
                "0.1,0.1,0.6,0.3",
            )
            == 0
        )
        assert target.stat().st_size > 10_000
        if suffix == "png":
            assert Image.open(target).size == (960, 1050)
        else:
            assert target.read_text().lstrip().startswith("<?xml")

    def test_pictures_command(self, tmp_path, monkeypatch, capsys):
        monkeypatch.setattr(plots, "PICTURES", {"afterimage": plots.plot_afterimage})
        assert run("color", "pictures", "-o", str(tmp_path)) == 0
        assert (tmp_path / "afterimage.png").exists()

    def test_pictures_without_matplotlib_is_a_message(self, tmp_path, monkeypatch, capsys):
        import sys

        monkeypatch.setitem(sys.modules, "matplotlib", None)
        monkeypatch.setitem(sys.modules, "matplotlib.figure", None)
        monkeypatch.setattr(plots, "PICTURES", {"afterimage": plots.plot_afterimage})
        assert run("color", "pictures", "-o", str(tmp_path)) == 2
        assert "matplotlib" in capsys.readouterr().err

    def test_main(self, capsys):
        assert color_cli.main(["color", "convert", "1 0 0", "--from", "rgb", "--to", "cmy"]) == 0
        assert capsys.readouterr().out.strip() == "0.000000 1.000000 1.000000"


def rendered(fig):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3] / 255


class TestPictures:
    def test_diagram_fill_is_the_colour_of_each_chromaticity(self):
        fig = plots.plot_chromaticity_diagram(resolution=160)
        ax = fig.axes[0]
        image = ax.images[0].get_array()
        height, width = image.shape[:2]

        def at(x, y):
            return image[int(y / 0.9 * (height - 1)), int(x / 0.8 * (width - 1))]

        assert at(0.7, 0.7)[3] == 0  # outside the horseshoe: transparent
        green, red, blue, white = at(0.2, 0.7), at(0.65, 0.32), at(0.16, 0.03), at(0.313, 0.329)
        assert green[1] > 0.9 and green[0] < 0.5
        assert red[0] > 0.9 and red[1] < 0.3
        assert blue[2] > 0.9 and blue[1] < 0.3
        assert white[:3].min() > 0.9
        labels = [t.get_text() for t in ax.get_legend().get_texts()]
        assert labels == [
            f"{n} ({w})" for n, w in zip(plots.DEFAULT_GAMUTS, ["D65", "C", "D65", "D65", "E"])
        ]
        ticks = {t.get_text() for t in ax.texts}
        assert {"460", "520", "700", "C", "D65", "E"} <= ticks

    def test_dominant_wavelength_construction_is_drawn(self):
        fig = plots.plot_chromaticity_diagram(
            gamuts=(), points=["0.45,0.30", (0.30, 0.20)], resolution=60
        )
        texts = [t.get_text() for t in fig.axes[0].texts]
        assert any(t.startswith("λd = ") for t in texts)
        assert any(t.startswith("λc = 555.3") for t in texts)

    def test_afterimage_picture_shows_the_complement(self):
        fig = plots.plot_afterimage(size=100)
        left, right = (ax.images[0].get_array() for ax in fig.axes)
        np.testing.assert_allclose(right, 1 - left)
        assert (right[50, 30] > [0.9, 0.7, -0.1]).all() and right[
            50, 30, 2
        ] < 0.1  # the blue disc comes back yellow

    def test_mach_band_picture_marks_bands(self):
        fig = plots.plot_mach_bands(steps=4, width=30, height=10)
        profile_ax = fig.axes[2]
        labels = [t.get_text() for t in profile_ax.get_legend().get_texts()]
        assert "light Mach band" in labels and "dark Mach band" in labels

    def test_cross_sections_shapes(self):
        fig = plots.plot_cross_sections(n=101)
        hexagon = fig.axes[0].images[0].get_array()
        inside = hexagon[..., 3] > 0
        # a hexagon with a vertex on the x axis fills 3√3/2 / (2.1²) of its square
        assert inside.mean() == pytest.approx(3 * np.sqrt(3) / 2 / 2.1**2, abs=0.02)
        disc = fig.axes[4].images[0].get_array()[..., 3] > 0
        assert disc.mean() == pytest.approx(np.pi / 2.1**2, abs=0.02)

    def test_write_pictures(self, tmp_path):
        paths = plots.write_pictures(tmp_path, names=["afterimage", "mach_bands"])
        assert [p.name for p in paths] == ["afterimage.png", "mach_bands.png"]
        assert rendered(plots.plot_afterimage(size=40)).shape[2] == 3

    def test_docs_pictures_are_committed(self):
        docs = REPO / "docs" / "color"
        if not docs.exists():
            pytest.skip("no docs folder in this installation")
        for name in plots.PICTURES:
            assert (docs / f"{name}.png").exists(), name


def test_the_vision_pictures_show_what_they_say():
    """Night vision, Hermann grid, simultaneous contrast and subtractive mixing draw,
    and the facts in their titles are the vision module's."""
    import matplotlib
    matplotlib.use("Agg")
    from shadelab.color import plots, vision
    titles = [ax.get_title() for ax in plots.plot_night_vision().axes]
    day, night = vision.purkinje_shift()
    assert f"peak {day:.0f} nm -> {night:.0f} nm" in titles[0] and (day, round(night)) == (555, 507)
    _, seen = vision.simultaneous_contrast(0.5)
    titles = [ax.get_title() for ax in plots.plot_simultaneous_contrast(0.5).axes]
    assert titles == [f"grey 0.50: model brightness {v:.3f}" for v in seen] and seen[0] > seen[1]
    assert len(plots.plot_hermann_grid().axes) == 2
    fig = plots.plot_subtractive_mixing()
    swatches = [p.get_facecolor()[:3] for p in fig.axes[1].patches]
    assert np.argmax(swatches[2]) == 1          # cyan x yellow: green
