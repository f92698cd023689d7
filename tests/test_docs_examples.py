"""Every example of README.md and docs/ runs as written (issue 17).

The Python blocks of one page run in order in one namespace; every
``shadelab`` command of a shell block runs through :func:`shadelab.cli.main`
(in this process, so that the compiled kernels load once). Both run in an
empty temporary folder, as a reader outside the repository would; the only
files put there first are the ones the docs ask the reader for: ``model.obj``
(a small mesh, "any mesh file") and ``path.json`` (radiosity.md's camera
path keyframes). A file of the repository that a command names outside
``examples/`` (README's gl-run of a test program, as a reader with a clone
runs it) is copied in at the same relative path; ``examples/`` is not, since
those scenes are installed and found by name. ``shadelab tutor`` serves forever, so it runs in a
subprocess that must print its address and answer a request. A block is left
out only with ``<!-- no-test: reason -->`` before it (see tests/docs_harness.py).
docs/gl.md's Python blocks run in tests/gl/test_docs.py, which checks their output.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import subprocess
import sys
import time
import urllib.request

import pytest

from tests.docs_harness import ROOT, Block, blocks, commands, pages, python_blocks

_PAGES = [p for p in pages() if python_blocks(p) and p.name != "gl.md"]
_COMMANDS = [(b, argv) for p in pages() for b, argv in commands(p)]
_COMMAND_PAGES = [p for p in pages() if commands(p)]


def _id(block: Block, argv=None) -> str:
    return f"{block.page}:{block.line}" + (f":{' '.join(argv[:2])}" if argv else "")


@pytest.fixture
def reader_folder(tmp_path, monkeypatch):
    """An empty folder outside the repository, with ``model.obj`` and ``path.json`` in it."""
    from shadelab.scene import Material
    from shadelab.scene.io import save_obj
    from shadelab.scene.primitives import uv_sphere
    save_obj(tmp_path / "model.obj", [(uv_sphere(1.0, 16, 8),
                                       Material.from_coefficients((0.8, 0.5, 0.2)))])
    (tmp_path / "path.json").write_text('[{"eye": [0, 0, 3], "target": [0, 0, 0]}, '
                                        '{"eye": [0.5, 0.2, 2], "target": [0, 0, 0]}]')
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    return tmp_path


def test_the_harness_finds_the_examples():
    assert len(_PAGES) >= 4 and len(_COMMANDS) >= 10
    for page in pages():
        for b in blocks(page):
            assert b.skip is None or len(b.skip) > 3, f"{_id(b)}: no-test needs a reason"
    assert any(argv[:1] == ["render"] for _, argv in _COMMANDS)


@pytest.mark.parametrize("page", _PAGES, ids=[str(p.relative_to(ROOT)) for p in _PAGES])
def test_python_blocks_run(page, reader_folder):
    ns: dict = {"__name__": f"doc:{page.name}"}
    for b in python_blocks(page):
        with contextlib.redirect_stdout(io.StringIO()):
            exec(compile(b.text, _id(b), "exec"), ns)


@pytest.mark.parametrize("page", _COMMAND_PAGES, ids=[str(p.relative_to(ROOT))
                                                      for p in _COMMAND_PAGES])
def test_commands_run(page, reader_folder, capsys):
    """A page's commands, in order, in one folder (a later one may read what an
    earlier one wrote, as radiosity.md's --load box.npz does)."""
    from shadelab.cli import main
    from shadelab.warmup import CompileProgress
    for block, argv in commands(page):
        _copy_repository_files(argv, reader_folder)
        if argv[:1] in (["tutor"], ["view"]):
            _serve(argv, reader_folder)
            continue
        t0 = time.process_time()
        with CompileProgress(report=lambda line: None) as compiling:
            try:
                status = main(argv)
            except SystemExit as exc:       # --help and argparse errors exit
                status = exc.code
        out = capsys.readouterr()
        where = f"{_id(block)}: shadelab {' '.join(argv)}"
        assert status == 0, f"{where}\n{out.err}"
        # the doc's sizes keep a command short once compiled (warmup only compiles): the
        # CPU seconds of this process, which a busy machine does not stretch as it does
        # wall time, less the compile's (wall) seconds
        work = time.process_time() - t0 - compiling.seconds
        assert argv[:1] == ["warmup"] or work < 60, f"{where}: give it a smaller size in the doc"
        for name in re.findall(r"(?:-o|--output|--save|--walk)\s+(\S+)", " ".join(argv)):
            assert (reader_folder / name).exists(), f"{where}: wrote no {name}"


def _copy_repository_files(argv, folder):
    import shutil
    for arg in argv:
        source = ROOT / arg
        if arg.startswith(("examples/", "-")) or not source.is_file():
            continue
        target = folder / arg
        if not target.exists():
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, target)


def _serve(argv, folder):
    """``shadelab tutor ...`` on a free port: it prints its address and serves the page."""
    if "--port" not in argv:
        argv = [*argv, "--port", "0"]
    env = {**os.environ, "BROWSER": "true",             # --open opens nothing here
           "PYTHONPATH": os.pathsep.join([str(ROOT / "src"), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen([sys.executable, "-m", "shadelab", *argv], cwd=folder, env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        line = ""
        deadline = time.monotonic() + 60
        while "serving on" not in line and time.monotonic() < deadline:
            line = proc.stdout.readline()
            if not line and proc.poll() is not None:
                break
        url = re.search(r"http://\S+", line)
        assert url, f"shadelab {' '.join(argv)} printed no address: {line!r}"
        with urllib.request.urlopen(url.group(0), timeout=10) as r:
            assert r.status == 200 and b"shadelab" in r.read()
        if argv[:1] == ["view"]:                        # the model the page will load
            with urllib.request.urlopen(url.group(0) + "api/model", timeout=10) as r:
                assert b'"text"' in r.read()
    finally:
        proc.terminate()
        proc.wait(timeout=10)
