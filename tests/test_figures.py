"""The gallery's one list of figures."""

import pytest

from shadelab import figures
from shadelab.color import plots
from shadelab.figures import Figure, Options, select, write_figures
from shadelab.figures import color as color_figures


def test_names_are_unique_and_topics_select_their_figures():
    names = [f.name for f in figures.FIGURES]
    assert len(names) == len(set(names))
    assert select(["raytrace"]) == figures.TOPICS["raytrace"]
    assert [f.name for f in select(["terms", "lecture"])] == [f.name for f in figures.lecture.FIGURES]
    with pytest.raises(ValueError, match="nosuch.*specular_exponent"):
        select(["nosuch"])


def test_every_colour_picture_is_in_the_gallery():
    assert sorted(key for _, key, _, _ in color_figures._TEXT) == sorted(plots.PICTURES)


def test_a_missing_extra_leaves_the_figure_out_with_the_install_command(tmp_path, monkeypatch,
                                                                        capsys):
    monkeypatch.setitem(figures.figure.EXTRAS, "plot", "no_such_module_for_the_test")
    fig = Figure("needs_plot", "t", "c", lambda options: None, extras=("plot",))
    assert write_figures(tmp_path, [fig], Options(), progress=False) == []
    assert "pip install no_such_module_for_the_test" in capsys.readouterr().err


def test_a_failing_figure_leaves_an_index_of_those_written(tmp_path, monkeypatch):
    from PIL import Image
    good = Figure("good", "Good", "c", lambda options: Image.new("RGB", (4, 4)))

    def fail(options):
        raise RuntimeError("broken figure")
    monkeypatch.setattr(figures, "FIGURES", [good, Figure("bad", "Bad", "c", fail)])
    monkeypatch.setattr(figures, "_names", ["good", "bad"])
    with pytest.raises(RuntimeError, match="broken figure"):
        figures.write_gallery(tmp_path, progress=False)
    html = (tmp_path / "index.html").read_text()
    assert "good.png" in html and "bad.png" not in html


def test_progress_callback_is_called_per_figure(tmp_path):
    from PIL import Image
    figs = [Figure(f"f{k}", "t", "c", lambda options: Image.new("RGB", (4, 4))) for k in range(3)]
    seen = []
    write_figures(tmp_path, figs, progress=lambda done, total: seen.append((done, total)))
    assert seen == [(1, 3), (2, 3), (3, 3)]


def test_captions_take_the_facts_a_drawing_returns(tmp_path):
    from PIL import Image
    fig = Figure("facts", "t", "{n} patches in {s:.1f} s",
                 lambda options: (Image.new("RGB", (4, 4)), {"n": 3, "s": 0.25}))
    [(_, path, caption)] = write_figures(tmp_path, [fig], progress=False)
    assert caption == "3 patches in 0.2 s" and path.name == "facts.png" and path.exists()
