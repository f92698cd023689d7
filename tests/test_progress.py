"""Progress of long work (shadelab.progress): callbacks, and bars only on a terminal."""

import io

import numpy as np
import pytest

from shadelab.progress import bar


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_a_bar_is_drawn_on_a_terminal_and_silent_on_a_pipe(monkeypatch):
    import sys
    for stream, drawn in ((_Terminal(), True), (io.StringIO(), False)):
        monkeypatch.setattr(sys, "stderr", stream)
        with bar(True, 4, "frames", unit="frame") as b:
            for _ in range(4):
                b.update(1)
        assert ("frames" in stream.getvalue()) == drawn
    with bar(False, 2, "nothing") as b:                 # silent, and no error
        b.update(2)
    with pytest.raises(TypeError, match="progress"):
        bar("yes", 2, "bad")


def test_raytrace_reports_every_tile_and_the_same_image():
    import shadelab
    from shadelab import raytrace
    scene = shadelab.default_scene()
    seen = []
    image = raytrace.render(scene, 70, 40, progress=lambda done, total: seen.append((done, total)))
    tiles = 5 * 3                                          # 16 x 16 tiles
    assert seen and seen[-1] == (tiles, tiles)
    assert [d for d, _ in seen] == sorted(d for d, _ in seen)
    assert np.array_equal(image.color, raytrace.render(scene, 70, 40).color)
    seen.clear()
    shadelab.render(scene, 20, 20, method="raytrace",
                    progress=lambda done, total: seen.append(done))
    assert seen[-1] == 4


def test_render_command_draws_a_bar_on_a_terminal_only(tmp_path, monkeypatch, capsys):
    import sys

    from shadelab.cli import main
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    assert main(["render", "--method", "raytrace", "-o", str(tmp_path / "t.png"),
                 "--size", "48x32"]) == 0
    assert "ray tracing" in term.getvalue() and "tile" in term.getvalue()
    term = _Terminal()
    monkeypatch.setattr(sys, "stderr", term)
    assert main(["render", "--method", "raytrace", "-o", str(tmp_path / "t.png"),
                 "--size", "48x32", "--quiet"]) == 0
    assert "ray tracing" not in term.getvalue()


def test_radiosity_stages_draw_a_bar_on_a_terminal_and_a_line_on_a_pipe():
    from shadelab.radiosity.progress import Progress
    term, pipe = _Terminal(), io.StringIO()
    for stream in (term, pipe):
        prog = Progress(stream=stream)
        prog.stage("point F")
        for k in range(5):
            prog(k / 4)
        prog.stage("gauss-seidel")
        prog(1.0)
        prog.done()
    assert "radiosity: point F" in term.getvalue() and "100%" in term.getvalue()
    assert "done in" not in term.getvalue()                 # the bar is the report
    lines = pipe.getvalue().splitlines()
    assert [line.split(" done in ")[0] for line in lines] == ["radiosity: point F",
                                                              "radiosity: gauss-seidel"]
    quiet = io.StringIO()
    prog = Progress(stream=quiet, enabled=False)
    prog(0.5)
    prog.done()
    assert quiet.getvalue() == ""
