"""shadelab.kernel_cache: compiled kernels are looked up by the sources of every module
their module imports, so an edit in another module is never answered by stale code."""

import os
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from shadelab import kernel_cache

SRC = str(Path(__file__).resolve().parents[1] / "src")


def _write(path: Path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text))


def _run(tmp_path, code):
    """Run ``code`` in a fresh process with the cache under tmp_path; its stdout lines."""
    env = dict(os.environ, SHADELAB_CACHE_DIR=str(tmp_path / "cache"),
               PYTHONPATH=os.pathsep.join([str(tmp_path), SRC]))
    out = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], env=env,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    return out.stdout.split()


@pytest.fixture
def two_modules(tmp_path):
    """A package whose caller kernels use an inlined and a called kernel of another module."""
    _write(tmp_path / "kpkg" / "__init__.py", "")
    _write(tmp_path / "kpkg" / "callee.py", """
        from shadelab.jit import kernel

        @kernel(inline=True)
        def inlined(x):
            return x + 1

        @kernel
        def called(x):
            return x * 10
        """)
    _write(tmp_path / "kpkg" / "caller.py", """
        from shadelab.jit import kernel
        from .callee import (called,
                             inlined)

        @kernel
        def use_inlined(x):
            return inlined(x)

        @kernel
        def use_called(x):
            return called(x)
        """)
    return tmp_path


PROBE = """
    from kpkg.caller import use_called, use_inlined
    print(use_inlined(1), use_called(1))
    print(use_inlined.stats.cache_hits.get(use_inlined.signatures[0], 0),
          use_called.stats.cache_hits.get(use_called.signatures[0], 0))
    """


def test_editing_a_callee_in_another_module_recompiles_its_callers(two_modules):
    tmp = two_modules
    assert _run(tmp, PROBE) == ["2", "10", "0", "0"]             # compiled, saved
    assert _run(tmp, PROBE) == ["2", "10", "1", "1"]             # loaded from the cache
    callee = tmp / "kpkg" / "callee.py"
    callee.write_text(callee.read_text().replace("x + 1", "x + 2").replace("x * 10", "x * 20"))
    assert _run(tmp, PROBE) == ["3", "20", "0", "0"]             # not the stale code
    assert _run(tmp, PROBE) == ["3", "20", "1", "1"]


def test_module_closure_follows_relative_absolute_and_lazy_imports(tmp_path):
    _write(tmp_path / "p" / "__init__.py", "from .a import f\n")
    _write(tmp_path / "p" / "a.py", "from . import b\nfrom .sub.c import (\n    g,\n    h)\n")
    _write(tmp_path / "p" / "b.py", "def f():\n    import p.d as d\n")
    _write(tmp_path / "p" / "d.py", "import numpy\n")
    _write(tmp_path / "p" / "sub" / "__init__.py", "")
    _write(tmp_path / "p" / "sub" / "c.py", "from ..e import x  # comment\n")
    _write(tmp_path / "p" / "e.py", "")
    _write(tmp_path / "p" / "unused.py", "")
    names = {f.relative_to(tmp_path).as_posix() for f in kernel_cache.module_closure(tmp_path / "p" / "a.py")}
    # `from . import b` names a submodule, so p/__init__.py is not part of a's closure
    assert names == {"p/a.py", "p/b.py", "p/d.py", "p/sub/c.py", "p/e.py"}


def test_closure_hash_changes_with_any_imported_source(tmp_path):
    _write(tmp_path / "q" / "__init__.py", "")
    _write(tmp_path / "q" / "a.py", "from .b import y\n")
    _write(tmp_path / "q" / "b.py", "y = 1\n")
    _write(tmp_path / "q" / "c.py", "z = 1\n")
    before = kernel_cache.closure_hash(tmp_path / "q" / "a.py")
    (tmp_path / "q" / "c.py").write_text("z = 2\n")                  # not imported by a
    assert kernel_cache.closure_hash(tmp_path / "q" / "a.py") == before
    (tmp_path / "q" / "b.py").write_text("y = 22\n")
    assert kernel_cache.closure_hash(tmp_path / "q" / "a.py") != before


def test_cache_root_honours_the_environment(monkeypatch, tmp_path):
    monkeypatch.delenv("SHADELAB_CACHE_DIR", raising=False)
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(tmp_path / "numba"))
    assert kernel_cache.cache_root() == tmp_path / "numba" / "shadelab"
    monkeypatch.setenv("SHADELAB_CACHE_DIR", str(tmp_path / "own"))
    assert kernel_cache.cache_root() == tmp_path / "own"
    monkeypatch.delenv("SHADELAB_CACHE_DIR")
    monkeypatch.delenv("NUMBA_CACHE_DIR")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    if sys.platform.startswith("linux"):
        assert kernel_cache.cache_root() == tmp_path / "xdg" / "shadelab"
    assert "numba" in kernel_cache.cache_dir().name


def test_old_closures_of_a_module_are_pruned(monkeypatch, tmp_path):
    monkeypatch.setenv("SHADELAB_CACHE_DIR", str(tmp_path / "cache"))
    base = kernel_cache.cache_dir()
    old = base / "m-0000-aaaa"
    recent = base / "m-0000-bbbb"
    other = base / "n-0000-cccc"
    for d in (old, recent, other):
        d.mkdir(parents=True)
    week = time.time() - 7 * 86400
    os.utime(old, (week, week))
    os.utime(other, (week, week))
    kernel_cache._prune(base / "m-0000-dddd", "m-0000-")
    assert not old.exists()            # an older closure of the same module
    assert recent.exists()             # perhaps still being written by another process
    assert other.exists()              # another module


def test_clear_empties_the_cache(monkeypatch, tmp_path):
    monkeypatch.setenv("SHADELAB_CACHE_DIR", str(tmp_path / "cache"))
    f = kernel_cache.cache_dir() / "m-0-0" / "k.nbc"
    f.parent.mkdir(parents=True)
    f.write_bytes(b"x" * 100)
    assert kernel_cache.clear() == 100
    assert not (tmp_path / "cache").exists()
    assert kernel_cache.clear() == 0


def test_two_processes_compiling_one_kernel_compile_it_once(tmp_path):
    """Two processes that need the same new kernels (a caller and its callee) at the same
    moment (both wait for a signal after importing): one compiles them, the other waits
    and loads them from the cache."""
    _write(tmp_path / "lpkg" / "__init__.py", "")
    _write(tmp_path / "lpkg" / "slow.py", """
        import numpy as np
        from shadelab.jit import kernel

        @kernel
        def stats(a):          # NumPy's sort and median: a compile of a second or two
            return np.median(np.sort(a))

        @kernel
        def outer(a):
            return stats(a) * 2.0
        """)
    go = tmp_path / "go"
    code = textwrap.dedent(f"""
        import os, time
        import numpy as np
        from lpkg.slow import outer, stats
        print("ready", flush=True)
        while not os.path.exists({str(go)!r}):
            time.sleep(0.005)
        print(outer(np.arange(10.0)))
        print(sum(stats.stats.cache_hits.values()) + sum(outer.stats.cache_hits.values()),
              sum(stats.stats.cache_misses.values()) + sum(outer.stats.cache_misses.values()))
        """)
    env = dict(os.environ, SHADELAB_CACHE_DIR=str(tmp_path / "cache"),
               PYTHONPATH=os.pathsep.join([str(tmp_path), SRC]))
    procs = [subprocess.Popen([sys.executable, "-c", code], env=env, stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for _ in range(2)]
    for p in procs:
        assert p.stdout.readline().strip() == "ready"
    go.touch()                                               # both start at once
    outs = [p.communicate(timeout=300) for p in procs]
    for p, (out, err) in zip(procs, outs):
        assert p.returncode == 0, err
    lines = [out.split("\n") for out, _ in outs]
    assert lines[0][0] == lines[1][0]                        # the same result
    counts = sorted(tuple(map(int, ls[1].split())) for ls in lines)
    # (hits, misses): one compiled both; the other compiled nothing and loaded the caller
    # (whose machine code holds the callee's)
    assert counts[0] == (0, 2) and counts[1][1] == 0 and counts[1][0] >= 1


def test_compile_lock_waits_for_its_holder_then_gives_up(monkeypatch, tmp_path):
    monkeypatch.setenv("SHADELAB_CACHE_DIR", str(tmp_path))
    holder = subprocess.Popen([sys.executable, "-c", textwrap.dedent("""
        import sys, time
        from shadelab.kernel_cache import compile_lock
        with compile_lock("k"):
            print("held", flush=True)
            time.sleep(1.5)
        """)], env=dict(os.environ, PYTHONPATH=SRC), stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "held"
    t0 = time.monotonic()
    with kernel_cache.compile_lock("k", wait_s=0.3):          # gives up: goes on without it
        pass
    assert 0.25 < time.monotonic() - t0 < 1.4
    t0 = time.monotonic()
    with kernel_cache.compile_lock("k"):                      # waits for the holder
        assert time.monotonic() - t0 > 0.5
    holder.wait(10)
    t0 = time.monotonic()
    with kernel_cache.compile_lock("k"):                      # free: no wait
        with kernel_cache.compile_lock("k"):                  # re-entered: no wait
            pass
    assert time.monotonic() - t0 < 0.2
