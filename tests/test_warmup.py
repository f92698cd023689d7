"""shadelab.warmup and the `warmup` / `cache` commands: compiling ahead of time, and
saying so while compiling."""

import os
import subprocess
import sys
import time

import numpy as np
import pytest

from shadelab.cli import main
from shadelab.warmup import JOURNEYS, CompileProgress, warmup


def test_compile_progress_reports_compiles_and_is_silent_when_cached():
    from shadelab.jit import kernel

    salt = float(time.time_ns())     # a closure value: a cache key no earlier run has used

    @kernel
    def _fresh_kernel(a):
        return a.sum() * salt

    lines = []
    # every=0: report each compile
    with CompileProgress(report=lines.append, every=0.0, modules=__name__) as progress:
        _fresh_kernel(np.ones(3))
    assert progress.done >= 1
    assert lines and "compiling kernels" in lines[0] and "_fresh_kernel" in lines[0]
    lines.clear()
    with CompileProgress(report=lines.append, every=0.0, modules=__name__) as progress:
        _fresh_kernel(np.ones(4))                   # same signature: compiled already
    assert progress.done == 0 and lines == []


def test_warmup_refuses_an_unknown_journey():
    with pytest.raises(ValueError, match="unknown journeys"):
        warmup(["render", "nonsense"])


def test_the_library_warmup_marks_the_journeys_render_checks(monkeypatch):
    """After ``warmup(["render", "color"])`` (the library call, not only the command),
    ``shadelab render`` knows the render journey is warm: its marker is written; color,
    which render does not check, gets none."""
    from shadelab import background
    marked = []
    monkeypatch.setattr(background, "mark_cached", marked.append)
    lines = []
    done = warmup(["render", "color"], processes=1, report=lines.append)
    assert set(done) == {"render", "color"} and marked == ["render"]
    assert lines[-1].startswith("warmed up 2 journeys")


def test_warmup_command_compiles_into_the_cache(tmp_path):
    env = dict(os.environ, SHADELAB_CACHE_DIR=str(tmp_path / "cache"))
    out = subprocess.run([sys.executable, "-m", "shadelab", "warmup", "color"],
                         env=env, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr
    assert "color" in out.stdout and "warmed up 1 journey in" in out.stdout
    assert list((tmp_path / "cache").rglob("*.nbc"))
    shown = subprocess.run([sys.executable, "-m", "shadelab", "cache"], env=env,
                           capture_output=True, text=True, timeout=120)
    assert str(tmp_path / "cache") in shown.stdout and "compiled kernels" in shown.stdout
    cleared = subprocess.run([sys.executable, "-m", "shadelab", "cache", "--clear"], env=env,
                             capture_output=True, text=True, timeout=120)
    assert cleared.returncode == 0 and not (tmp_path / "cache").exists()


def test_cli_lists_every_journey_in_warmup_help(capsys):
    with pytest.raises(SystemExit):
        main(["warmup", "--help"])
    text = capsys.readouterr().out
    assert all(name in text for name in JOURNEYS)


def test_library_compiles_are_reported_unless_a_command_reports_them(capsys):
    """A library use that compiles (no command's reporter around it) gets a line on
    stderr; inside a CompileProgress of its own the library's report stays silent."""
    from shadelab.jit import kernel
    from shadelab.warmup import _LibraryProgress

    salt = float(time.time_ns())

    @kernel
    def _fresh_library_kernel(a):
        return a.sum() * salt

    lib = _LibraryProgress(every=0.0)
    lib.modules = __name__
    with lib:
        _fresh_library_kernel(np.ones(3))
        err = capsys.readouterr().err
        assert "shadelab: compiling kernels" in err and "_fresh_library_kernel" in err
        lines = []
        with CompileProgress(report=lines.append, every=0.0, modules=__name__):
            _fresh_library_kernel(np.ones((2, 2)))        # a new signature
        assert lines and capsys.readouterr().err == ""


@pytest.mark.parametrize("setting", ["1", "0"])
def test_first_library_use_says_it_compiles(tmp_path, setting):
    """A script on an empty kernel cache: one of shadelab's kernels compiling is
    reported on stderr, and not with SHADELAB_COMPILE_PROGRESS=0."""
    import os
    import subprocess
    import sys
    env = dict(os.environ, SHADELAB_CACHE_DIR=str(tmp_path), SHADELAB_COMPILE_PROGRESS=setting)
    env.pop("NUMBA_CACHE_DIR", None)
    code = ("import numpy as np\n"
            "from shadelab.raster.kernels import fill_rows\n"
            "fill_rows(np.zeros((2, 3), np.float32), np.float32(1.0))\n")
    r = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    said = "shadelab: compiling kernels (once; cached afterwards)" in r.stderr
    assert said == (setting == "1"), r.stderr
