"""shadelab.background and `shadelab render --engine`: telling a cold kernel cache from a
warm one without compiling, one background compile at a time, and which path draws."""

import hashlib
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from PIL import Image

from shadelab import background
from shadelab.cli import main


@pytest.fixture
def cache(tmp_path, monkeypatch):
    """An empty kernel cache of this test's own."""
    monkeypatch.setenv("SHADELAB_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("NUMBA_CACHE_DIR", raising=False)
    from shadelab.kernel_cache import cache_dir
    return cache_dir()


def _fake_index(cache_dir, relpath="raster/kernels.py"):
    """An index file where kernel_cache files the kernels of the module at ``relpath``."""
    from shadelab.kernel_cache import _package_root, closure_hash
    f = background._PACKAGE / relpath
    _, parts = _package_root(f)
    where = hashlib.sha1(str(f.parent).encode()).hexdigest()[:8]
    folder = cache_dir / f"{'.'.join(parts)}-{where}-{closure_hash(f)[:16]}"
    folder.mkdir(parents=True, exist_ok=True)
    index = folder / "rasterize-1.py311.nbi"
    index.write_bytes(b"x")
    return index


def test_an_empty_cache_is_cold_and_a_marked_one_warm(cache):
    assert not background.journey_cached("render")
    background.mark_cached("render")           # no kernel files at all: still cold
    assert not background.journey_cached("render")
    index = _fake_index(cache)
    marker = background.mark_cached("render")
    assert background.journey_cached("render")
    assert str(index.relative_to(cache)) in marker.read_text()
    index.unlink()                             # a kernel file gone: cold again
    assert not background.journey_cached("render")
    with pytest.raises(ValueError, match="journey"):
        background.journey_cached("nonsense")


def test_the_key_follows_every_source_the_journey_reaches(tmp_path, monkeypatch):
    files = [tmp_path / "a.py", tmp_path / "b.py"]
    for f in files:
        f.write_text("x = 1\n")
    monkeypatch.setattr(background, "_PACKAGE", tmp_path)
    monkeypatch.setattr(background, "_closure", lambda name: files)
    before = background.journey_key("render")
    files[1].write_text("x = 2\n")
    assert background.journey_key("render") != before
    # the real journey reaches the rasterizer, the lighting model and the texture sampler
    monkeypatch.undo()
    names = {str(f.relative_to(background._PACKAGE)) for f in background._closure("render")}
    assert {"raster/kernels.py", "raster/fragment.py", "lighting/kernels.py",
            "texture/kernels.py", "scene/presets.py"} <= names


def _hold_lock(cache):
    """A process holding the render journey's lock (as a compiling one does)."""
    code = ("import sys, time\n"
            "from shadelab import background as b\n"
            "b._folder().mkdir(parents=True, exist_ok=True)\n"
            "fd = open(b._lock_path('render'), 'a+')\n"
            "assert b._try_lock(fd)\n"
            "fd.seek(0); fd.truncate(); fd.write('%d\\n' % __import__('os').getpid()); fd.flush()\n"
            "print('held', flush=True)\n"
            "time.sleep(120)\n")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True,
                            env=dict(os.environ))
    assert proc.stdout.readline().strip() == "held"
    return proc


def test_the_lock_keeps_a_second_compile_from_starting(cache):
    assert background.compiling("render") is None
    holder = _hold_lock(cache)
    try:
        assert background.compiling("render") == holder.pid
        pid, started = background.compile_in_background("render")
        assert (pid, started) == (holder.pid, False)          # nothing new started
        out = subprocess.run([sys.executable, "-m", "shadelab.background", "render"],
                             capture_output=True, text=True, timeout=120, env=dict(os.environ),
                             check=False)
        assert out.returncode == 0 and "another process is compiling" in out.stdout
        assert not background.journey_cached("render")
    finally:
        holder.kill()
        holder.wait()
    assert background.compiling("render") is None             # released with the process


def test_the_background_compile_outlives_its_parent(cache):
    # a parent that starts the compile and exits at once
    code = ("from shadelab import background\n"
            "pid, started = background.compile_in_background('render')\n"
            "print(pid, started)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False,
                         timeout=120, env=dict(os.environ))
    assert out.returncode == 0, out.stderr
    pid, started = out.stdout.split()
    pid = int(pid)
    assert started == "True"
    try:
        t_end = time.monotonic() + 60
        while background.compiling("render") != pid and time.monotonic() < t_end:
            time.sleep(0.1)
        assert background.compiling("render") == pid          # alive, holding the lock
        if hasattr(os, "getsid"):
            assert os.getsid(pid) == pid                      # its own session: detached
        assert background.compile_in_background("render") == (pid, False)
        t_end = time.monotonic() + 30
        while "compiling the render journey" not in (background.log_path().read_text()) \
                and time.monotonic() < t_end:
            time.sleep(0.1)
        assert "compiling the render journey" in background.log_path().read_text()
    finally:
        os.kill(pid, signal.SIGKILL)           # the compile itself is not this test's
        t_end = time.monotonic() + 30
        while background.compiling("render") is not None and time.monotonic() < t_end:
            time.sleep(0.1)


def _png(path):
    return np.asarray(Image.open(path))


def test_engine_numpy_draws_without_kernels(tmp_path, capsys, monkeypatch):
    def no_kernels(*a, **k):
        raise AssertionError("the kernel path ran")
    monkeypatch.setattr("shadelab.raster.scene.render", no_kernels)
    out = tmp_path / "n.png"
    assert main(["render", "--engine", "numpy", "-o", str(out), "--size", "64x48"]) == 0
    assert _png(out).shape == (48, 64, 3) and _png(out).std() > 5
    assert "background" not in capsys.readouterr().err        # numpy: no compile started


def test_engine_auto_on_a_cold_cache_draws_with_numpy_and_compiles_behind(tmp_path, capsys,
                                                                          monkeypatch):
    started = []
    monkeypatch.setattr(background, "journey_cached", lambda name="render": False)
    monkeypatch.setattr(background, "compile_in_background",
                        lambda name="render": started.append(name) or (4242, True))
    monkeypatch.setattr("shadelab.raster.scene.render", lambda *a, **k: 1 / 0)
    out = tmp_path / "a.png"
    assert main(["render", "--engine", "auto", "-o", str(out), "--size", "64x48"]) == 0
    err = capsys.readouterr().err
    assert started == [("render",)]
    assert "first picture drawn with the NumPy path in" in err
    assert "kernels compiling in the background (pid 4242), later renders use them" in err
    # one already running: said so, none started
    monkeypatch.setattr(background, "compile_in_background", lambda name="render": (4242, False))
    assert main(["render", "--engine", "auto", "-o", str(out), "--size", "64x48"]) == 0
    assert "still compiling in the background (pid 4242" in capsys.readouterr().err


def test_engine_auto_on_a_warm_cache_changes_nothing(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(background, "journey_cached", lambda name="render": True)
    monkeypatch.setattr(background, "compile_in_background", lambda name="render": 1 / 0)
    monkeypatch.setattr("shadelab.raster.numpy_path.render", lambda *a, **k: 1 / 0)
    out = tmp_path / "k.png"
    assert main(["render", "--engine", "auto", "-o", str(out), "--size", "64x48"]) == 0
    assert "NumPy" not in capsys.readouterr().err


def test_engine_auto_leaves_what_numpy_does_not_draw_to_the_kernels(tmp_path, monkeypatch):
    monkeypatch.setattr(background, "journey_cached", lambda name="render": False)
    monkeypatch.setattr(background, "compile_in_background", lambda name="render": 1 / 0)
    out = tmp_path / "s.png"
    scene = tmp_path / "s.toml"
    import shadelab
    from shadelab.scene.files import save_scene
    s = shadelab.default_scene()
    s.render_options = {"shadows": True}
    save_scene(s, scene)
    assert main(["render", str(scene), "--engine", "auto", "-o", str(out),
                 "--size", "48x36"]) == 0
    assert out.exists()


def test_engine_choices_and_misuse(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["render", "--engine", "gpu", "-o", str(tmp_path / "x.png")])
    assert "invalid choice" in capsys.readouterr().err
    assert main(["render", "--engine", "numpy", "--method", "raytrace",
                 "-o", str(tmp_path / "x.png"), "--size", "16x12"]) == 2
    assert "--engine numpy" in capsys.readouterr().err


def test_warmup_marks_the_journeys_it_compiled(cache, monkeypatch, capsys):
    from shadelab.warmup import mark_journeys
    _fake_index(cache)
    assert not background.journey_cached("render")
    assert mark_journeys({"render": (1.0, 3), "color": (1.0, 2)}) == ["render"]
    assert background.journey_cached("render")
    asked = []
    monkeypatch.setattr("shadelab.warmup.warmup",
                        lambda journeys, processes=None: asked.append((journeys, processes)))
    assert main(["warmup", "render", "color", "--processes", "1"]) == 0
    assert asked == [(["render", "color"], 1)]


def test_a_large_mesh_needs_the_threaded_variants_too():
    import shadelab
    from shadelab.jit import PARALLEL_MIN_ITEMS
    from shadelab.scene import Camera, DirectionalLight, Material, Scene
    from shadelab.scene.primitives import uv_sphere
    assert background.journeys_for(shadelab.default_scene()) == ("render",)
    n = int((PARALLEL_MIN_ITEMS * 1.1) ** 0.5)
    scene = Scene(camera=Camera(eye=(0, 0, 4)), lights=[DirectionalLight((-1, -1, -1))])
    scene.add(uv_sphere(1.0, 2 * n, n), Material())
    assert background.journeys_for(scene) == ("render", "render-large")
    with pytest.raises(ValueError, match="journeys"):
        background.compile_in_background(["render", "nonsense"])


def test_the_background_process_skips_cached_journeys_and_refuses_unknown_ones(cache):
    _fake_index(cache)
    background.mark_cached("render")
    run = [sys.executable, "-m", "shadelab.background"]
    out = subprocess.run([*run, "render"], capture_output=True, text=True, timeout=120,
                         env=dict(os.environ), check=False)
    assert out.returncode == 0 and "compiling the render journey" not in out.stdout
    bad = subprocess.run([*run, "nonsense"], capture_output=True, text=True, timeout=120,
                         env=dict(os.environ), check=False)
    assert bad.returncode == 2 and "usage" in bad.stderr


def test_the_library_call_compiles_in_the_background_only_when_asked(monkeypatch):
    import shadelab
    calls = []
    monkeypatch.setattr(background, "journey_cached", lambda name="render": False)
    monkeypatch.setattr(background, "compile_in_background",
                        lambda names="render": calls.append(names) or (77, True))
    scene = shadelab.default_scene()
    assert shadelab.render(scene, 32, 24).info["engine"] == "kernels"     # the default
    assert calls == []
    auto = shadelab.render(scene, 32, 24, engine="auto")
    assert auto.info["engine"] == "numpy" and auto.info["compile_pid"] == 77
    assert calls == [("render",)]
    monkeypatch.setattr(background, "journey_cached", lambda name="render": True)
    assert shadelab.render(scene, 32, 24, engine="auto").info["engine"] == "kernels"
    assert len(calls) == 1
