"""Run an unmodified PyOpenGL program on shadelab.gl: ``run_program`` and ``shadelab gl-run``.

For the run, ``import OpenGL``, ``OpenGL.GL``, ``OpenGL.GLU``, ``OpenGL.GLUT``,
``OpenGL.arrays`` (with ``vbo``), ``OpenGL.constants``, ``OpenGL.error``, ``OpenGL._bytes``,
``OpenGL.GL.shaders`` and the extension modules (``OpenGL.GL.ARB.multitexture``,
``OpenGL.GL.EXT.fog_coord``...: their suffixed names are shadelab.gl's
unsuffixed ones) resolve to modules made from :mod:`shadelab.gl`, by a finder
at the front of ``sys.meta_path``; whatever ``OpenGL`` modules were imported
before are put back afterwards, so the real PyOpenGL stays usable in the same
process. The program runs as ``__main__`` with its own ``sys.argv``, its
folder first on ``sys.path``, and the headless GLUT
(:mod:`shadelab.gl.glut`) gives its frames.

:func:`execute` is the part independent of the GL back end: the tests run
the same program on Mesa with PyOpenGL's real GL and GLU and this GLUT.
"""

from __future__ import annotations

import ctypes
import importlib.abc
import importlib.machinery
import os
import re
import runpy
import sys
import traceback
import types
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

__all__ = ["ProgramError", "execute", "frames_to_images", "pyopengl_modules", "run_program"]

_SHADER = re.compile(r"Shader|Program(?!matic)|Uniform|VertexAttrib|shaders\.|compileProgram|"
                     r"^GL_\w*(SHADER|PROGRAM|UNIFORM|GLSL)")
SHADER_MESSAGE = ("GLSL shaders are out of scope: shadelab.gl is OpenGL's fixed-function "
                  "pipeline")


class ProgramError(RuntimeError):
    """A program stopped on something shadelab.gl lacks, or raised: one line,
    ``file:line: what``, with ``path``, ``line`` and ``call`` (the GL name, if any)."""

    def __init__(self, message: str, path: str | None = None, line: int | None = None,
                 call: str | None = None) -> None:
        super().__init__(message)
        self.path, self.line, self.call = path, line, call


class Missing(AttributeError, NotImplementedError):
    """A name a PyOpenGL module has and shadelab.gl lacks (``hasattr`` sees False)."""


# ---------------------------------------------------------------------------------------
# the modules a program imports
# ---------------------------------------------------------------------------------------

class _ErrorModule:
    """OpenGL.error's exception classes."""

    class Error(Exception):
        pass

    class GLError(Error):
        pass

    class GLUError(Error):
        pass

    class GLUTError(Error):
        pass

    class NullFunctionError(Error):
        pass

    class CopyError(Error):
        pass

    class NoContext(Error):
        pass


def _errors() -> dict:
    E = _ErrorModule
    return {"Error": E.Error, "GLError": E.GLError, "GLerror": E.GLError, "GLUError": E.GLUError,
            "GLUerror": E.GLUError, "GLUTError": E.GLUTError, "GLUTerror": E.GLUTError,
            "NullFunctionError": E.NullFunctionError, "CopyError": E.CopyError,
            "NoContext": E.NoContext, "ArgumentError": ctypes.ArgumentError}


def _shader_stub(name):
    def fn(*args, **kwargs):
        raise NotImplementedError(f"{name}: {SHADER_MESSAGE}")
    fn.__name__ = fn.__qualname__ = name
    return fn


def _vbo_module():
    from . import vbo
    mod = types.ModuleType("OpenGL.arrays.vbo")
    mod.VBO, mod.VBOOffset = vbo.VBO, vbo.VBOOffset
    return mod


def _read_pixels_as_pyopengl(read, ubyte):
    """glReadPixels as PyOpenGL's: GL_UNSIGNED_BYTE images come back as bytes
    (its UNSIGNED_BYTE_IMAGES_AS_STRING), other types as arrays."""
    def glReadPixels(x, y, width, height, format, type, array=None, outputType=None):
        if type == ubyte and array is None and outputType is None:
            outputType = bytes
        return read(x, y, width, height, format, type, array, outputType)
    glReadPixels.__doc__ = read.__doc__
    return glReadPixels


def pyopengl_modules(glut_ns: dict | None = None) -> dict:
    """``{module name: namespace dict}`` for the run: shadelab.gl's names split as PyOpenGL
    splits them (gl*/GL_* and the ctypes types in OpenGL.GL, glu*/GLU_* in OpenGL.GLU,
    glut*/GLUT_* in OpenGL.GLUT), ``glut_ns`` replacing the GLUT part when given."""
    from .. import gl
    from . import vbo
    from .api import pyopengl
    names = gl.__all__
    GL = {n: getattr(gl, n) for n in names
          if (n.startswith("gl") and not n.startswith("glu")) or n.startswith("GL_")}
    GL.update((n, getattr(pyopengl, n)) for n in pyopengl.__all__)
    GL.update(_errors())
    GL["glReadPixels"] = _read_pixels_as_pyopengl(gl.glReadPixels, gl.GL_UNSIGNED_BYTE)
    GL.update(long=int, unicode=str, bytes=bytes, integer_types=(int,), sizeof=ctypes.sizeof,
              c_int=ctypes.c_int, c_char_p=ctypes.c_char_p, size_t=ctypes.c_size_t,
              int32_t=ctypes.c_int32, int64_t=ctypes.c_int64, ctypes=ctypes)
    GLU = {n: getattr(gl, n) for n in names
           if (n.startswith("glu") and not n.startswith("glut")) or n.startswith("GLU_")}
    GLU["GLUquadric"] = gl.GLUquadric
    GLU["GLUquadricObj"] = gl.GLUquadric
    GLU["GLUerror"] = _ErrorModule.GLUError
    GLU.update(GLU_VERSION_1_1=1, GLU_VERSION_1_2=1, GLU_VERSION_1_3=1, GLU_TRUE=1, GLU_FALSE=0,
               GLU_VERSION=100800, GLU_EXTENSIONS=100801)     # libGLU's, as PyOpenGL has them
    if glut_ns is None:
        glut_ns = {n: getattr(gl, n) for n in names if n.startswith(("glut", "GLUT_"))}
    GLUT = dict(glut_ns)
    # what PyOpenGL's ``from OpenGL.GLUT import *`` leaks besides glut*/GLUT_* (its modules
    # have no __all__): the standard modules it imports (programs call sys.argv through it,
    # e.g. proesch/stereo), the ctypes helpers and the GL types
    import logging
    import os
    import sys
    import traceback
    GLUT.update(sys=sys, os=os, ctypes=ctypes, logging=logging, traceback=traceback,
                c_void_p=ctypes.c_void_p, c_ubyte=ctypes.c_ubyte, HAVE_FREEGLUT=True)
    for n in ("long", "unicode", "bytes", "integer_types", "sizeof", "c_int", "c_char_p",
              "size_t", "int32_t", "int64_t"):
        GLUT[n] = GL[n]
    GLUT.update((n, getattr(pyopengl, n)) for n in pyopengl.__all__ if n.startswith("GL"))
    constants = {n: GL[n] for n in pyopengl.__all__ if n.startswith("GL")}
    constants.update((n, GL[n]) for n in ("GL_TRUE", "GL_FALSE", "GL_BYTE", "GL_SHORT", "GL_INT",
                                          "GL_FLOAT", "GL_DOUBLE", "GL_UNSIGNED_BYTE",
                                          "GL_UNSIGNED_SHORT", "GL_UNSIGNED_INT") if n in GL)
    constants["as_8_bit"] = pyopengl.as_8_bit
    shaders = {n: _shader_stub(f"OpenGL.GL.shaders.{n}") for n in (
        "compileShader", "compileProgram", "glUseProgram", "ShaderProgram", "ShaderCompilationError",
        "ShaderValidationError", "ShaderLinkError")}
    return {
        "OpenGL": {"__version__": "3.1.7", "ERROR_CHECKING": True, "ERROR_LOGGING": False,
                   "ERROR_ON_COPY": False, "ARRAY_SIZE_CHECKING": True, "CONTEXT_CHECKING": False,
                   "STORE_POINTERS": True, "FULL_LOGGING": False, "ALLOW_NUMPY_SCALARS": False,
                   "UNSIGNED_BYTE_IMAGES_AS_STRING": True, "FORWARD_COMPATIBLE_ONLY": False,
                   "SIZE_1_ARRAY_UNPACK": True, "USE_ACCELERATE": True, "MODULE_ANNOTATIONS": False,
                   "TYPE_ANNOTATIONS": False, "WARN_ON_FORMAT_UNAVAILABLE": False,
                   "ERROR_DEBUG_OUTPUT": False},
        "OpenGL.GL": GL, "OpenGL.GLU": GLU, "OpenGL.GLUT": GLUT,
        "OpenGL.GLUT.freeglut": GLUT, "OpenGL.GLUT.special": GLUT, "OpenGL.GLUT.fonts": GLUT,
        "OpenGL.error": _errors(), "OpenGL.constants": constants, "OpenGL.constant": constants,
        "OpenGL._bytes": {"as_8_bit": pyopengl.as_8_bit, "bytes": bytes, "unicode": str,
                          "integer_types": (int,), "long": int},
        "OpenGL.arrays": {"buffer_offset": pyopengl.buffer_offset, "vbo": _vbo_module()},
        "OpenGL.arrays.vbo": {"VBO": vbo.VBO, "VBOOffset": vbo.VBOOffset},
        "OpenGL.GL.shaders": shaders,
    }


# extension modules: OpenGL.GL.<VENDOR>.<name> -> the suffixed spellings of shadelab.gl's names
_VENDOR = re.compile(r"^OpenGL\.GL\.([A-Z0-9_]+)(?:\.([a-z0-9_]+))?$")
_SHADER_EXTENSIONS = ("shader", "program", "glsl")


def _extension(fullname, GL) -> dict | None:
    m = _VENDOR.match(fullname)
    if not m:
        return None
    vendor, ext = m.group(1), m.group(2)
    if ext is None:
        return {}                         # the vendor package itself
    init = "glInit" + "".join(p.capitalize() for p in ext.split("_")) + vendor
    ns: dict = {}
    if vendor != "VERSION" and any(s in ext for s in _SHADER_EXTENSIONS):
        ns[init] = _shader_stub(init)
        ns["__getattr__"] = lambda name: _shader_stub(name)
        ns["__all__"] = [init]
        return ns
    ns[init] = lambda: True
    for n, v in GL.items():
        if n.startswith("gl") and callable(v):
            ns[n + vendor] = v
        elif n.startswith("GL_"):
            ns[f"{n}_{vendor}"] = v
    if vendor == "VERSION":
        ns.update(GL)
    ns["__all__"] = sorted(ns)
    return ns


class _Finder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Serves the run's ``OpenGL`` modules from namespace dicts."""

    def __init__(self, modules: dict, prefixes):
        self.modules = modules
        self.prefixes = tuple(prefixes)

    def handles(self, fullname) -> bool:
        return any(fullname == p or fullname.startswith(p + ".") for p in self.prefixes)

    def find_spec(self, fullname, path=None, target=None):
        if not self.handles(fullname):
            return None
        if fullname not in self.modules:
            ns = _extension(fullname, self.modules.get("OpenGL.GL", {}))
            if ns is None:          # never the real module: it would mix two GLs
                raise ModuleNotFoundError(f"{fullname}: not provided by shadelab.gl "
                                          "(see docs/gl.md)", name=fullname)
            self.modules[fullname] = ns
        return importlib.machinery.ModuleSpec(fullname, self, is_package=True)

    def create_module(self, spec):
        name = spec.name
        if name not in self.modules:
            raise ModuleNotFoundError(f"{name}: not provided by shadelab.gl (see docs/gl.md)",
                                      name=name)
        mod = types.ModuleType(name)
        ns = dict(self.modules[name])
        getter = ns.pop("__getattr__", None)
        mod.__dict__.update(ns)
        if "__all__" not in ns:
            mod.__all__ = sorted(k for k in ns if not k.startswith("_"))
        mod.__path__ = []
        mod.__getattr__ = getter or _missing_getter(name)
        return mod

    def exec_module(self, module):
        pass


def _missing_getter(modname):
    def __getattr__(name):
        if name.startswith("__"):
            raise AttributeError(name)
        if _SHADER.search(name):
            raise Missing(f"{name}: {SHADER_MESSAGE}")
        raise Missing(f"{name}: not provided by shadelab.gl ({modname}; see docs/gl.md)")
    return __getattr__


# ---------------------------------------------------------------------------------------
# running a program
# ---------------------------------------------------------------------------------------

def _program_frame(tb, path):
    """The innermost traceback entry in the program's own file (else its folder)."""
    entries = traceback.extract_tb(tb)
    path = os.path.abspath(path)
    folder = os.path.dirname(path)
    for test in (lambda f: os.path.abspath(f) == path,
                 lambda f: os.path.dirname(os.path.abspath(f)) == folder):
        hits = [e for e in entries if test(e.filename)]
        if hits:
            return hits[-1]
    return None


def _message(exc) -> tuple:
    """(one line, the GL call it names or None) for an exception out of a program."""
    text = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
    if isinstance(exc, NameError) and getattr(exc, "name", None):
        name = exc.name
        if re.match(r"^(gl|GL_|glu|GLU_|glut|GLUT_)", name):
            if _SHADER.search(name):
                return f"{name}: {SHADER_MESSAGE}", name
            return f"{name}: not provided by shadelab.gl (see docs/gl.md)", name
    if isinstance(exc, ImportError) and getattr(exc, "name", None) and \
            str(exc.name).startswith("OpenGL"):
        return text, exc.name
    call = re.match(r"^([A-Za-z_.][A-Za-z0-9_.]*(?:\([A-Z0-9_]+\))?):", text)
    name = call.group(1) if call else None
    if name and _SHADER.search(name) and isinstance(exc, NotImplementedError):
        bare = name.split("(")[0]
        return f"{bare}: {SHADER_MESSAGE}", bare
    if isinstance(exc, (NotImplementedError, Missing)):
        return text, name
    return f"{type(exc).__name__}: {text}", name


EPOCH = 1.7e9
"""What the program's ``time.time()`` answers at the start of the simulated clock."""


def simulated_time(seconds) -> types.ModuleType:
    """A ``time`` module whose clocks read ``seconds()`` (the simulated clock) and whose
    ``sleep`` returns at once; everything else is the real module's."""
    import time as real
    mod = types.ModuleType("time")
    mod.__dict__.update({k: v for k, v in vars(real).items() if not k.startswith("__")})
    mod.time = lambda: EPOCH + seconds()
    mod.time_ns = lambda: int((EPOCH + seconds()) * 1e9)
    for name in ("perf_counter", "monotonic", "process_time", "thread_time"):
        setattr(mod, name, lambda: seconds())
        setattr(mod, name + "_ns", lambda: int(seconds() * 1e9))
    mod.sleep = lambda s: None
    return mod


def _unfake(fake, real, modules):
    """Libraries first imported during the run took the simulated ``time`` (or its
    functions): give them the real one back."""
    fns = {id(v): k for k, v in vars(fake).items() if callable(v)}
    for mod in modules:
        d = getattr(mod, "__dict__", None)
        if not d:
            continue
        for k, v in list(d.items()):
            if v is fake:
                d[k] = real
            elif id(v) in fns and vars(fake)[fns[id(v)]] is v:
                d[k] = getattr(real, fns[id(v)])


def _where(filename) -> str:
    rel = os.path.relpath(filename)
    return filename if rel.startswith("..") else rel


def execute(path: str | Path, args: Sequence[str] = (), modules: dict | None = None,
            prefixes: Sequence[str] = ("OpenGL",), clock: Any = None,
            chdir: bool = False) -> Any:
    """Run the program at ``path`` as ``__main__`` with ``sys.argv = [path, *args]``, the
    modules under ``prefixes`` served from ``modules`` (see :func:`pyopengl_modules`).

    Returns normally when the program ends (``sys.exit(0)``, the end of the script, or the
    headless loop's end); raises :class:`ProgramError` (one line naming the program's
    file:line) when it stops on anything else. Python's ``random`` and NumPy's global
    generator are seeded with 0 for the run (and their states restored after), and the modules imported from the program's
    folder are forgotten after it, so a second run starts afresh. ``clock``: a function giving simulated
    seconds, which the program's ``import time`` then reads (:func:`simulated_time`), so
    programs that animate by the wall clock give the same frames on every run. ``chdir``:
    run in the program's folder (for programs that open their data files by bare name).
    """
    from .glut.window import LeaveProgram
    path = os.path.abspath(os.fspath(path))
    if not os.path.isfile(path):
        raise FileNotFoundError(f"{path}: no such program")
    finder = _Finder(dict(modules or {}), prefixes)
    saved = {n: m for n, m in sys.modules.items() if finder.handles(n)}
    for n in saved:
        del sys.modules[n]
    parents = {}
    for n in saved:
        parent, _, child = n.rpartition(".")
        if parent in sys.modules and not finder.handles(parent):
            parents[(parent, child)] = getattr(sys.modules[parent], child, None)
    import random
    random_state = random.getstate()
    random.seed(0)                  # programs that draw random scenes repeat them
    np_state = np.random.get_state()
    np.random.seed(0)               # numpy's global generator too (from numpy.random import *)
    before = set(sys.modules)
    real_time = sys.modules.get("time")
    if clock is not None:
        sys.modules["time"] = simulated_time(clock)
    sys.meta_path.insert(0, finder)
    old_argv, old_path, old_cwd = sys.argv, list(sys.path), os.getcwd()
    if chdir:
        os.chdir(os.path.dirname(path))
    sys.argv = [path] + [str(a) for a in args]
    sys.path.insert(0, os.path.dirname(path))
    try:
        runpy.run_path(path, run_name="__main__")
    except LeaveProgram:
        pass
    except SystemExit as exc:
        if exc.code not in (None, 0):
            raise ProgramError(f"{os.path.basename(path)}: exited with status {exc.code}",
                               path) from None
    except BaseException as exc:
        if isinstance(exc, KeyboardInterrupt):
            raise
        where = _program_frame(exc.__traceback__, path)
        msg, call = _message(exc)
        if where is not None:
            loc = f"{_where(where.filename)}:{where.lineno}"
            raise ProgramError(f"{loc}: {msg}", where.filename, where.lineno, call) from exc
        raise ProgramError(f"{_where(path)}: {msg}", path, None, call) from exc
    finally:
        sys.meta_path.remove(finder)
        random.setstate(random_state)
        np.random.set_state(np_state)
        folder = os.path.dirname(path) + os.sep
        for n in set(sys.modules) - before:      # the program's own modules hold its GL
            f = getattr(sys.modules[n], "__file__", None) or ""
            if os.path.abspath(f).startswith(folder):
                del sys.modules[n]
        if clock is not None and real_time is not None:
            fake = sys.modules["time"]
            sys.modules["time"] = real_time
            _unfake(fake, real_time, [sys.modules[n] for n in set(sys.modules) - before])
        for n in [n for n in sys.modules if finder.handles(n)]:
            del sys.modules[n]
        sys.modules.update(saved)
        for (parent, child), value in parents.items():
            if value is None:
                if hasattr(sys.modules[parent], child):
                    delattr(sys.modules[parent], child)
            else:
                setattr(sys.modules[parent], child, value)
        sys.argv = old_argv
        sys.path[:] = old_path
        os.chdir(old_cwd)


def frames_to_images(frames: Sequence) -> list:
    """:class:`~shadelab.image.Image` per captured frame (top row first, colour in [0, 1]);
    ``info`` holds ``window``, ``tick``, ``time_ms`` and ``rgba`` ((H, W, 4) uint8, top row
    first; depth and rgba are views of the captured frame)."""
    from ..image import Image
    from .glut.capture import rgba8_to_color
    out = []
    for f in frames:
        rgba = f.rgba[::-1]
        color = rgba8_to_color(f.rgba)
        depth = np.ones(rgba.shape[:2], np.float32) if f.depth is None else f.depth[::-1]
        out.append(Image(color, depth, None, {"window": f.window, "tick": f.tick,
                                              "time_ms": f.time_ms, "rgba": rgba}))
    return out


def run_program(path: str | Path, args: Sequence[str] = (), *, frames: int = 60,
                size: tuple[int, int] | None = None, events: Sequence | None = None,
                dt: float = 1 / 60, chdir: bool = False) -> list:
    """Run an unmodified PyOpenGL GLUT program on shadelab.gl and return its frames.

    Parameters
    ----------
    path : the program (a ``.py`` file); args : its command-line arguments.
    frames : int
        Stop after this many frames (a static program gives fewer: its loop
        ends when nothing is left to happen).
    size : (width, height) or None
        The window size (None: the program's ``glutInitWindowSize``).
    events : list of dicts, the path of an ``events.toml`` or None
        Scripted input (see :func:`shadelab.gl.glut.window.parse_events`).
    dt : float
        Simulated seconds per loop tick.
    chdir : bool
        Run in the program's folder (programs that load ``NeHe.bmp`` by bare name).

    Returns
    -------
    list of :class:`~shadelab.image.Image`, one per ``glutSwapBuffers`` (or
    per display of a single-buffered window), ``info["rgba"]`` the 8-bit
    frame with alpha.

    Raises
    ------
    ProgramError
        One line ``file:line: call: why`` when the program calls something
        shadelab.gl lacks (GLSL shaders among them) or raises.
    """
    from . import glut
    from .glut.backend import ShadelabBackend
    g = glut.Glut(ShadelabBackend(), frames=frames, size=size, events=events, dt=dt,
                  exit_at_end=True)
    prev = glut.use(g)
    try:
        execute(path, args, pyopengl_modules(), clock=lambda: g.tick * g.dt, chdir=chdir)
        if not g.frames and g.windows:
            g._capture(g.windows[min(g.windows)])    # no loop ran: what the program drew
    finally:
        glut.use(prev)
    return frames_to_images(g.frames)
