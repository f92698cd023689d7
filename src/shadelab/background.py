"""Is a journey's compiled code in the cache, and compiling it in a background process.

A first ``shadelab render`` on an empty kernel cache draws its picture with the
NumPy path (``raster/numpy_path.py``) while this module compiles the render
journey (:data:`shadelab.warmup.JOURNEYS`) in a detached process into the shared
kernel cache (:mod:`shadelab.kernel_cache`); later renders find it there.

* **Cold or warm, without compiling** (:func:`journey_cached`): when a journey
  has run to its end, a marker ``<cache_dir>/journeys/<name>-<key>.json`` lists
  the index files (``*.nbi``) of the kernel folders of every module it can reach.
  The key hashes the sources of those modules (their import closure, as the
  kernel folders are keyed): an edit to any of them makes a new key and so a
  cold journey. The journey is warm when its marker exists and every index file
  it lists still does: reading 41 sources and a few dozen ``stat`` calls, 0.05-0.1 s
  on the reference machine under load.
* **One compile at a time** (:func:`compiling`): the background process holds an
  exclusive lock on ``<name>.lock`` (``fcntl.flock``, released by the system when
  the process ends, however it ends) and writes its pid there; a second one finds
  the lock held and leaves without compiling.
* **Detached** (:func:`compile_in_background`): a new session (POSIX) or a detached
  process (Windows), its output appended to ``<name>.log`` beside the lock: what it
  compiles, how many so far, the seconds spent (``warmup.CompileProgress``).

``python -m shadelab.background render`` is the background process itself.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .scene.scene import Scene

__all__ = ["JOURNEY_ROOTS", "compile_in_background", "compiling", "journey_cached",
           "journey_key", "journeys_for", "last_progress", "log_path", "main", "mark_cached"]

_RASTER_ROOTS = ("raster/scene.py", "scene/presets.py", "image.py", "display.py")
JOURNEY_ROOTS: dict[str, tuple[str, ...]] = {"render": _RASTER_ROOTS,
                                             "render-large": _RASTER_ROOTS}
"""Journey -> the modules (paths in the package) whose import closure holds every
kernel the journey runs: for ``render`` (and ``render-large``, the threaded variants
of the per-vertex and per-triangle passes), the raster front end, the default scene
and the picture it returns."""

_PACKAGE = Path(__file__).resolve().parent
LOCK_WAIT_S = 2.0
"""How long a starting background process waits for the lock (a concurrent
:func:`compiling` probe holds it for microseconds; a compile, for minutes)."""


def _folder() -> Path:
    from .kernel_cache import cache_dir
    return cache_dir() / "journeys"


def _closure(name: str) -> list[Path]:
    from .kernel_cache import module_closure
    if name not in JOURNEY_ROOTS:
        raise ValueError(f"journey: expected one of {sorted(JOURNEY_ROOTS)}, got {name!r}")
    files: set[Path] = set()
    for root in JOURNEY_ROOTS[name]:
        files.update(module_closure(_PACKAGE / root))
    return sorted(files)


def journey_key(name: str = "render") -> str:
    """SHA-256 (hex, 16 digits) of the sources of every module journey ``name`` can
    reach: it changes whenever one of its kernels could."""
    import hashlib
    h = hashlib.sha256()
    for f in _closure(name):
        h.update(str(f.relative_to(_PACKAGE.parent)).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def _marker(name: str) -> Path:
    return _folder() / f"{name}-{journey_key(name)}.json"


def _index_files(name: str) -> list[str]:
    """The index files (``*.nbi``, relative to the kernel cache folder) now in the
    kernel folders of the modules journey ``name`` reaches, under their current
    closure hashes (the folders ``kernel_cache`` looks kernels up in)."""
    import hashlib

    from .kernel_cache import _package_root, cache_dir, closure_hash
    root = cache_dir()
    out = []
    for f in _closure(name):
        _, parts = _package_root(f)
        where = hashlib.sha1(str(f.parent).encode()).hexdigest()[:8]
        folder = root / f"{'.'.join(parts)}-{where}-{closure_hash(f)[:16]}"
        if folder.is_dir():
            out += sorted(str(p.relative_to(root)) for p in folder.glob("*.nbi"))
    return out


def journey_cached(name: str = "render") -> bool:
    """Whether journey ``name``'s kernels are all in the kernel cache (module
    docstring): its marker for the current sources exists and so does every
    index file the marker lists. Compiles nothing, imports no kernel module."""
    marker = _marker(name)                   # ValueError for an unknown journey
    try:
        data = json.loads(marker.read_text())
    except (OSError, ValueError):
        return False
    from .kernel_cache import cache_dir
    root = cache_dir()
    files = data.get("index_files", [])
    return bool(files) and all((root / f).is_file() for f in files)


def journeys_for(scene: Scene) -> tuple[str, ...]:
    """The journeys whose kernels a raster render of ``scene`` runs: ``render``, and
    ``render-large`` for meshes of at least :data:`shadelab.jit.PARALLEL_MIN_ITEMS`
    vertices or faces (their passes run threaded)."""
    from .jit import PARALLEL_MIN_ITEMS
    from .raster.gather import gather
    sg = gather(scene)                       # cached: the render gathers it again for free
    large = max(len(sg.vertices), len(sg.faces)) >= PARALLEL_MIN_ITEMS
    return ("render", "render-large") if large else ("render",)


def mark_cached(name: str = "render") -> Path:
    """Write journey ``name``'s marker (call after running the journey to its end);
    returns its path. Markers of older keys are removed."""
    folder = _folder()
    folder.mkdir(parents=True, exist_ok=True)
    marker = _marker(name)
    for old in folder.glob(f"{name}-*.json"):
        if old != marker:
            old.unlink(missing_ok=True)
    tmp = marker.with_suffix(f".{os.getpid()}.tmp")
    tmp.write_text(json.dumps({"journey": name, "index_files": _index_files(name),
                               "written": time.time()}, indent=1))
    os.replace(tmp, marker)                  # readers never see half a file
    return marker


# ----------------------------------------------------------------------------- the lock
def _lock_path(name: str) -> Path:
    return _folder() / f"{name}.lock"


def log_path(name: str = "render") -> Path:
    """Where the background compile of journey ``name`` writes what it is doing."""
    return _folder() / f"{name}.log"


def _try_lock(fd) -> bool:
    """Take an exclusive lock on the open file ``fd`` without waiting; False if held."""
    try:
        import fcntl
    except ImportError:                      # Windows
        import msvcrt
        try:
            msvcrt.locking(fd.fileno(), msvcrt.LK_NBLCK, 1)
            return True
        except OSError:
            return False
    try:
        fcntl.flock(fd.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        return True
    except OSError:
        return False


def _unlock(fd) -> None:
    try:
        import fcntl
        fcntl.flock(fd.fileno(), fcntl.LOCK_UN)
    except ImportError:
        import msvcrt
        fd.seek(0)
        msvcrt.locking(fd.fileno(), msvcrt.LK_UNLCK, 1)


def compiling(name: str = "render") -> int | None:
    """The pid of the process compiling journey ``name`` in the background now, or
    None when none is (its lock is free)."""
    path = _lock_path(name)
    if not path.exists():
        return None
    try:
        with open(path, "a+") as fd:
            if _try_lock(fd):
                _unlock(fd)
                return None
            fd.seek(0)
            text = fd.read().strip()
    except OSError:
        return None
    try:
        return int(text.split()[0])
    except (ValueError, IndexError):
        return -1                            # held, pid not written yet


def compile_in_background(names: str | Sequence[str] = "render") -> tuple[int, bool]:
    """Start compiling journey ``names`` (one name, or several run one after another)
    in a detached process (module docstring) unless one is at it already (the lock of
    the first name): returns (its pid, whether this call started it). The process
    outlives its parent; its output goes to :func:`log_path` of the first name."""
    names = [names] if isinstance(names, str) else list(names)
    unknown = [n for n in names if n not in JOURNEY_ROOTS]
    if unknown or not names:
        raise ValueError(f"journeys: expected some of {sorted(JOURNEY_ROOTS)}, got {names}")
    name = names[0]
    pid = compiling(name)
    if pid is not None:
        return pid, False
    folder = _folder()
    folder.mkdir(parents=True, exist_ok=True)
    from .kernel_cache import cache_root
    env = dict(os.environ, SHADELAB_CACHE_DIR=str(cache_root()))   # the same cache, whatever
    env["PYTHONPATH"] = os.pathsep.join(                             # moved it here
        [str(_PACKAGE.parent)] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    kw: dict = {}
    if sys.platform == "win32":
        kw["creationflags"] = (subprocess.DETACHED_PROCESS            # type: ignore[attr-defined]
                               | subprocess.CREATE_NEW_PROCESS_GROUP)  # type: ignore[attr-defined]
    else:
        kw["start_new_session"] = True       # no terminal's hang-up or Ctrl-C reaches it
    with open(log_path(name), "a") as log:
        proc = subprocess.Popen([sys.executable, "-m", "shadelab.background", *names],
                                stdin=subprocess.DEVNULL, stdout=log, stderr=subprocess.STDOUT,
                                env=env, close_fds=True, **kw)
    return proc.pid, True


def last_progress(name: str = "render") -> str | None:
    """The last line the background compile of ``name`` wrote (what it is compiling,
    how many so far), or None without a log."""
    try:
        lines = log_path(name).read_text(errors="replace").strip().splitlines()
    except OSError:
        return None
    return lines[-1] if lines else None


# ----------------------------------------------------------------------------- the process
def main(argv: list[str] | None = None) -> int:
    """The background process: take the lock of the first journey named in ``argv``,
    run each named journey not cached yet (compiling into the cache), writing its
    marker when it is done. Exit status 0 also when another process holds the lock
    (it is compiling the same)."""
    args = sys.argv[1:] if argv is None else list(argv)
    if not args or any(a not in JOURNEY_ROOTS for a in args):
        print(f"usage: python -m shadelab.background JOURNEY... (of {', '.join(JOURNEY_ROOTS)})",
              file=sys.stderr)
        return 2
    name = args[0]
    _folder().mkdir(parents=True, exist_ok=True)
    stamp = time.strftime("%Y-%m-%d %H:%M:%S")
    with open(_lock_path(name), "a+") as fd:
        t_end = time.monotonic() + LOCK_WAIT_S
        while not _try_lock(fd):
            if time.monotonic() > t_end:
                print(f"{stamp} pid {os.getpid()}: another process is compiling {name}; "
                      "leaving", flush=True)
                return 0
            time.sleep(0.05)
        fd.seek(0)
        fd.truncate()
        fd.write(f"{os.getpid()}\n")
        fd.flush()
        if hasattr(os, "nice"):
            os.nice(10)                       # the foreground picture first
        from .warmup import CompileProgress, run_journey
        for journey in args:
            if journey_cached(journey):
                continue
            print(f"{time.strftime('%Y-%m-%d %H:%M:%S')} pid {os.getpid()}: compiling the "
                  f"{journey} journey", flush=True)
            progress = CompileProgress(report=lambda line: print(line, flush=True), every=0.0)
            with progress:
                seconds = run_journey(journey)
            mark_cached(journey)
            print(f"compiled {progress.done} kernels for {journey} in {seconds:.1f} s; "
                  "later renders use them", flush=True)
        fd.seek(0)
        fd.truncate()
    return 0


if __name__ == "__main__":
    sys.exit(main())
