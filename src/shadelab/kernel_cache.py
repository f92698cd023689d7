"""Where compiled kernels are kept, and why a kept kernel is never stale.

Numba's own cache (``cache=True``) files a kernel's machine code beside its
source (``__pycache__/*.nbi, *.nbc``) and checks only that one file before
reusing it. A kernel that calls or inlines a function of another module
(the rasterizer's fragment stage calls the lighting model, the ray tracer
inlines it) then keeps running the old code after that module changes. And
``pip uninstall`` leaves the files behind in site-packages.

Every :func:`shadelab.jit.kernel` is cached here instead:

``<root>/<python>-<numba>-<llvmlite>-<numpy>/<module>-<path hash>-<closure hash>/``

* ``root``: ``$SHADELAB_CACHE_DIR``; else ``$NUMBA_CACHE_DIR/shadelab`` (Numba's
  setting honoured); else the per-user cache folder
  (``$XDG_CACHE_HOME/shadelab`` or ``~/.cache/shadelab`` on Linux,
  ``~/Library/Caches/shadelab`` on macOS, ``%LOCALAPPDATA%\\shadelab`` on
  Windows). ``shadelab cache`` shows it; ``shadelab cache --clear`` empties it.
* the *closure hash* is a SHA-256 of the module's source and of every module of
  the same top-level package that it imports, directly or through others
  (the imports are read from the sources, not executed). A kernel can only call
  a function it can name, and it can only name what its module imports, so any
  edit that could change its code changes the folder it is looked up in.
* the versions of Python, Numba, llvmlite and NumPy key the whole tree: a new
  compiler never reads an old compiler's files.

Folders of the same module under an older closure hash are deleted when a
new one is made (after :data:`PRUNE_AGE_S`, so that a process still writing
to one is not disturbed).

One compile per machine, not one per process: a kernel's compile of a new
signature holds a lock file (``<cache dir>/locks/``) from the cache lookup to
the save, so a second process that needs the same kernel at the same moment
(two test workers, a background ``shadelab warmup``) waits for the first and
then loads its result instead of compiling it again. Callers lock before their
callees and the call graph has no cycles, so the locks cannot deadlock; a wait
longer than :data:`LOCK_WAIT_S` compiles anyway.
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import re
import shutil
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import llvmlite
import numba
import numpy as np
from numba.core import sigutils
from numba.core.caching import CompileResultCacheImpl, FunctionCache, _CacheLocator
from numba.core.compiler_lock import global_compiler_lock

try:
    import fcntl
except ImportError:             # Windows: no advisory locks; each process compiles its own
    fcntl = None

__all__ = ["cache_root", "cache_dir", "module_closure", "closure_hash", "clear", "KernelCache",
           "PRUNE_AGE_S", "LOCK_WAIT_S", "compile_lock"]

PRUNE_AGE_S = 600.0
"""Seconds after which a folder of an older closure hash of a module is deleted."""

LOCK_WAIT_S = 900.0
"""Longest wait, in seconds, for another process's compile of the same kernel."""


def _user_cache_home() -> Path:
    if sys.platform == "win32":
        return Path(os.environ.get("LOCALAPPDATA") or Path.home() / "AppData" / "Local")
    if sys.platform == "darwin":
        return Path.home() / "Library" / "Caches"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")


def cache_root() -> Path:
    """The folder all of shadelab's compiled kernels live under (module docstring)."""
    if os.environ.get("SHADELAB_CACHE_DIR"):
        return Path(os.environ["SHADELAB_CACHE_DIR"])
    if os.environ.get("NUMBA_CACHE_DIR"):
        return Path(os.environ["NUMBA_CACHE_DIR"]) / "shadelab"
    return _user_cache_home() / "shadelab"


def cache_dir() -> Path:
    """The folder for this Python, Numba, llvmlite and NumPy: ``cache_root()/<versions>``."""
    versions = (f"py{sys.version_info[0]}{sys.version_info[1]}-numba{numba.__version__}"
                f"-llvmlite{llvmlite.__version__}-numpy{np.__version__}")
    return cache_root() / versions


# ----------------------------------------------------------------------------- import closure
# `from X import a, b` (parenthesised over lines or not) and `import X, Y`, anywhere in a
# line's indentation (a function's lazy import counts too). Comments and strings that look
# like imports only make the closure larger, never smaller.
_FROM = re.compile(r"^[ \t]*from[ \t]+(\.*[\w.]*)[ \t]+import[ \t]+(\([^)]*\)|[^\n#;]*)", re.M)
_IMPORT = re.compile(r"^[ \t]*import[ \t]+([^\n#;]*)", re.M)


def _package_root(path: Path) -> tuple[Path, list[str]]:
    """(folder that holds the top-level package, dotted parts of the module at ``path``)."""
    parts = [path.stem] if path.name != "__init__.py" else []
    folder = path.parent
    while (folder / "__init__.py").exists():
        parts.insert(0, folder.name)
        folder = folder.parent
    return folder, parts


def _module_file(root: Path, parts: list[str]) -> Path | None:
    if not parts:
        return None
    base = root.joinpath(*parts)
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


@functools.lru_cache(maxsize=None)
def _imports_at(path: Path, stamp) -> list[Path]:
    """The files of the same top-level package that the module at ``path`` imports
    (``stamp``: its modification time and size, so an edited file is read again)."""
    root, parts = _package_root(path)
    top = parts[0] if parts else None
    package = parts if path.name == "__init__.py" else parts[:-1]
    text = path.read_text(encoding="utf-8", errors="replace")
    targets: list[list[str]] = []
    for m in _FROM.finditer(text):
        source, names = m.group(1), m.group(2).strip("() \t\n")
        level = len(source) - len(source.lstrip("."))
        dotted = [p for p in source[level:].split(".") if p]
        if level:
            base = package[:len(package) - (level - 1)] if level > 1 else list(package)
            mod = base + dotted
        elif dotted and dotted[0] == top:
            mod = dotted
        else:
            continue
        # `from P import a, b`: the submodules P.a, P.b where they are modules, and P
        # itself unless it is a package all of whose named things are submodules
        names = [n.split(" as ")[0].strip() for n in names.split(",")]
        subs = [mod + [n] for n in names if n.isidentifier() and _module_file(root, mod + [n])]
        targets += subs
        if len(subs) < len(names) or (_module_file(root, mod) or Path()).name != "__init__.py":
            targets.append(mod)
    for m in _IMPORT.finditer(text):
        for item in m.group(1).split(","):
            dotted = item.strip().split(" as ")[0].strip().split(".")
            if top and dotted and dotted[0] == top:
                targets.append(dotted)
    files = []
    for mod in targets:
        f = _module_file(root, mod)
        if f is not None:
            files.append(f)
    return files


def module_closure(path: str | os.PathLike[str]) -> list[Path]:
    """The module at ``path`` and every module of its top-level package that it
    imports, directly or through others: sorted, resolved paths."""
    start = Path(path).resolve()
    seen = {start}
    todo = [start]
    while todo:
        for f in _imports(todo.pop()):
            f = f.resolve()
            if f not in seen:
                seen.add(f)
                todo.append(f)
    return sorted(seen)


def _stamp(path: Path):
    st = path.stat()
    return st.st_mtime_ns, st.st_size


def _imports(path: Path) -> list[Path]:
    return _imports_at(path, _stamp(path))


def closure_hash(path: str | os.PathLike[str]) -> str:
    """SHA-256 (hex) of the sources of :func:`module_closure` of ``path``: it changes
    whenever any of them does. Files are read again only when their modification
    time or size changes."""
    files = module_closure(path)
    return _hash_files(tuple(files), tuple(_stamp(f) for f in files))


@functools.lru_cache(maxsize=None)
def _hash_files(files: tuple, stamps: tuple) -> str:
    h = hashlib.sha256()
    for f in files:
        root, parts = _package_root(f)
        h.update(".".join(parts).encode() + b"\0" + f.read_bytes() + b"\0")
    return h.hexdigest()


@functools.lru_cache(maxsize=None)
def _module_stamp(path: Path) -> str:
    """:func:`closure_hash` of a kernel's module, once per module and process: every
    kernel of a module is declared when the module is imported, and a process runs the
    code it imported, so walking the closure again for each of them (some hundred stat
    calls, ~15 ms a kernel on a busy machine) would find the same folder."""
    return closure_hash(path)


# ----------------------------------------------------------------------------- Numba's hooks
class _ClosureLocator(_CacheLocator):
    """Numba cache locator: the folder of :func:`cache_dir` named by the module and
    its closure hash (module docstring); the hash is the source stamp too."""

    def __init__(self, py_func, py_file):
        path = Path(py_file).resolve()
        self._lineno = py_func.__code__.co_firstlineno
        self._stamp = _module_stamp(path)
        _, parts = _package_root(path)
        name = ".".join(parts) or path.stem
        where = hashlib.sha1(str(path.parent).encode()).hexdigest()[:8]
        self._prefix = f"{name}-{where}-"
        self._cache_path = str(cache_dir() / f"{self._prefix}{self._stamp[:16]}")

    def ensure_cache_path(self):
        fresh = not os.path.isdir(self._cache_path)
        super().ensure_cache_path()
        if fresh:
            _prune(Path(self._cache_path), self._prefix)

    def get_cache_path(self):
        return self._cache_path

    def get_source_stamp(self):
        return self._stamp

    def get_disambiguator(self):
        return str(self._lineno)

    @classmethod
    def from_function(cls, py_func, py_file):
        if not os.path.isfile(py_file):          # a function typed at a prompt, or made by exec
            return None
        self = cls(py_func, py_file)
        try:
            self.ensure_cache_path()
        except OSError:                          # not writable: Numba's own locators decide
            return None
        return self


def _prune(current: Path, prefix: str) -> None:
    """Delete the folders of ``prefix`` (one module) other than ``current`` that
    have not been written for :data:`PRUNE_AGE_S`."""
    now = time.time()
    for other in current.parent.glob(prefix + "*"):
        if other == current or not other.is_dir():
            continue
        try:
            if now - other.stat().st_mtime > PRUNE_AGE_S:
                shutil.rmtree(other, ignore_errors=True)
        except OSError:
            pass


class _KernelCacheImpl(CompileResultCacheImpl):
    _locator_classes = [_ClosureLocator] + list(CompileResultCacheImpl._locator_classes)


class KernelCache(FunctionCache):
    """Numba's per-function cache with the locator of this module."""
    _impl_class = _KernelCacheImpl


def enable(dispatcher) -> None:
    """Cache the Numba ``dispatcher`` (made without ``cache=True``) here, its compiles
    of new signatures under :func:`compile_lock`."""
    dispatcher._cache = KernelCache(dispatcher.py_func)
    locator = dispatcher._cache._impl.locator
    if fcntl is None or not isinstance(locator, _ClosureLocator):
        return
    compile_unlocked = dispatcher.compile
    where = f"{locator.get_cache_path()}:{dispatcher.py_func.__qualname__}:" \
            f"{locator.get_disambiguator()}"

    def compile(sig):
        # Numba's compiler lock first: a thread of this process never waits on the
        # file while holding it (another thread of ours would wait on it forever)
        with global_compiler_lock:
            args, _ = sigutils.normalize_signature(sig)
            if tuple(args) in dispatcher.overloads:
                return compile_unlocked(sig)
            with compile_lock(f"{where}:{args}"):
                return compile_unlocked(sig)

    dispatcher.compile = compile


_held: set[str] = set()          # lock names this process holds (a compile may nest)


@contextlib.contextmanager
def compile_lock(name: str, wait_s: float | None = None) -> Iterator[None]:
    """Hold the machine-wide lock ``name`` (a file under ``<cache dir>/locks``);
    waits at most ``wait_s`` (default :data:`LOCK_WAIT_S`) seconds, then goes on
    without it. Re-entering a lock this process holds does not wait."""
    if fcntl is None or name in _held:
        yield
        return
    folder = cache_dir() / "locks"
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(folder / (hashlib.sha1(name.encode()).hexdigest()[:24] + ".lock"),
                     os.O_RDWR | os.O_CREAT, 0o644)
    except OSError:                         # a read-only cache: nothing to share
        yield
        return
    try:
        deadline = time.monotonic() + (LOCK_WAIT_S if wait_s is None else wait_s)
        locked = False
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                locked = True
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    break
                time.sleep(0.02)
        _held.add(name)
        try:
            yield
        finally:
            _held.discard(name)
            if locked:
                fcntl.flock(fd, fcntl.LOCK_UN)
    finally:
        os.close(fd)


def clear() -> int:
    """Delete :func:`cache_root` and everything in it; returns the bytes freed."""
    root = cache_root()
    if not root.exists():
        return 0
    size = sum(f.stat().st_size for f in root.rglob("*") if f.is_file())
    shutil.rmtree(root, ignore_errors=True)
    return size
