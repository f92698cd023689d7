"""Compile ahead of time, and say so while compiling.

A *journey* is what one kind of first use runs: :data:`JOURNEYS` maps each
name to a function that does it on a small picture, so that it compiles
exactly the kernels (and signatures) the full-size use needs. ``shadelab
warmup`` runs them in parallel processes (:func:`warmup`), each writing into
the shared kernel cache (:mod:`shadelab.kernel_cache`), for CI images and
classrooms; ``tests/test_signatures.py`` runs them all in one process and
checks that every kernel was compiled for exactly one signature, so the
journeys share their compiled code.

:class:`CompileProgress` reports Numba compiles as they happen (what is being
compiled, how many so far, the seconds spent): the command line shows it on
stderr whenever a command has to compile, and stays silent when all is cached.
Library calls (a ``shadelab.gl`` program, ``shadelab.render`` from a script or a
notebook) get a plainer report of their own (:func:`report_library_compiles`,
set up when the first kernel is declared): a line on stderr at most every few
seconds while kernels compile, so that a first use on a new machine is never a
silent wait; ``SHADELAB_COMPILE_PROGRESS=0`` turns it off.
"""

from __future__ import annotations

import sys
import threading
import time
from collections.abc import Callable
from collections.abc import Sequence

__all__ = ["JOURNEYS", "GROUPS", "CompileProgress", "mark_journeys", "report_library_compiles",
           "run_journey", "warmup"]


# ----------------------------------------------------------------------------- the journeys
def _render():
    import shadelab
    scene = shadelab.default_scene()
    for shading in ("phong", "gouraud", "flat"):
        shadelab.render(scene, 64, 48, shading=shading)
    shadelab.render(scene, 64, 48, shading="flat", flat_mode="provoking")


def _render_large():
    """A mesh past :data:`shadelab.jit.PARALLEL_MIN_ITEMS` vertices: the threaded
    variants of the per-vertex and per-triangle passes."""
    import shadelab
    from shadelab.jit import PARALLEL_MIN_ITEMS
    from shadelab.scene import Camera, DirectionalLight, Material, Scene
    from shadelab.scene.primitives import uv_sphere
    n = int((PARALLEL_MIN_ITEMS * 1.1) ** 0.5)
    scene = Scene(camera=Camera(eye=(0, 0, 4)), lights=[DirectionalLight((-1, -1, -1))])
    scene.add(uv_sphere(1.0, 2 * n, n), Material.from_coefficients((1, 0.5, 0.2)))
    for shading in ("phong", "gouraud", "flat"):
        shadelab.render(scene, 64, 48, shading=shading)


def _raytrace():
    import shadelab
    shadelab.render(shadelab.default_scene(), 32, 24, method="raytrace")


def _radiosity():
    from shadelab.radiosity.solution import solve
    from shadelab.scene.cornell import cornell_box
    sol = solve(cornell_box(), patches=200, progress=False)
    for shading in ("gouraud", "flat"):
        sol.render(width=64, height=64, shading=shading)
    # the ray-cast form factors (--form-factor raycast): their kernel is 15 s of compile
    solve(cornell_box(), patches=30, form_factor="raycast", ff_options={"rays": 64},
          progress=False)


def _gl():
    from shadelab import gl
    gl.Context(64, 64)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.gluPerspective(40, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0)
    for lit, model in ((True, gl.GL_SMOOTH), (True, gl.GL_FLAT), (False, gl.GL_SMOOTH)):
        (gl.glEnable if lit else gl.glDisable)(gl.GL_LIGHTING)
        gl.glEnable(gl.GL_LIGHT0)
        gl.glShadeModel(model)
        gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
        gl.glutSolidTeapot(1.0)
        gl.glReadPixels(0, 0, 64, 64, gl.GL_RGB, gl.GL_UNSIGNED_BYTE)
    # what shadelab gl-run does at each glutSwapBuffers and with the frames it returns
    from shadelab.gl.glut.capture import capture_rgba8, rgba8_to_color
    ctx = gl.current_context()
    rgba8_to_color(capture_rgba8(ctx.color, ctx.alpha))


def _tutor():
    from shadelab.tutor.session import make_tutor
    for kind in ("light_material", "shading", "color"):
        t = make_tutor(kind)
        job = t.job(set(t.VIEWS))
        for view in t.VIEWS:
            t.render(job, view)
        t.close()


def _color():
    import numpy as np

    from shadelab import color
    from shadelab.color._arrays import KERNEL_MIN_PIXELS
    rgb = np.random.default_rng(0).random((KERNEL_MIN_PIXELS, 3))   # large enough for kernels
    for model in ("hsv", "hls", "yiq"):
        color.convert(color.convert(rgb, "rgb", model), model, "rgb")


JOURNEYS: dict[str, Callable[[], None]] = {
    "render": _render, "gl": _gl, "tutor": _tutor, "raytrace": _raytrace,
    "radiosity": _radiosity, "color": _color, "render-large": _render_large,
}
"""Journey name -> the function that runs it (small pictures, same kernels)."""

GROUPS: tuple[tuple[str, ...], ...] = (("render", "gl", "tutor", "radiosity", "render-large"),
                                       ("raytrace", "color"))
"""Journeys run one after another in one process: those of a group share kernels
(radiosity draws through the rasterizer), so running them side by side would compile
the same kernels twice. The two groups take about as long (the ray tracer's kernels
alone are over a minute)."""


def run_journey(name: str) -> float:
    """Run journey ``name`` in this process; returns its wall seconds. Raises
    KeyError for an unknown name."""
    fn = JOURNEYS[name]
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


# ----------------------------------------------------------------------------- progress
class CompileProgress:
    """While active, reports each kernel Numba compiles: ``report(line)`` gets
    ``"compiling kernels (once; cached afterwards): 12 done, 31.4 s, now
    raster.kernels.raster_bands"``; nothing at all when everything is cached.

    ``report`` defaults to rewriting one line of stderr (a new line per
    report when stderr is not a terminal, at most one every ``every`` seconds).
    Only kernels of modules whose names start with ``modules`` count. Thread-safe;
    use as a context manager."""

    _command = 1                  # counted in _ACTIVE: the library's report then waits

    def __init__(self, report: Callable[[str], None] | None = None, every: float = 2.0,
                 modules: str = "shadelab.") -> None:
        self._report = report or self._stderr
        self.modules = modules
        self.every = every
        self.done = 0
        self.seconds = 0.0
        self._depth = threading.local()
        self._lock = threading.Lock()
        self._t0 = None
        self._last = -1e9
        self._listener = None
        self._tty = sys.stderr.isatty()
        self._shown = False

    def _stderr(self, line):
        if self._tty:
            print("\r" + line[:160].ljust(100), end="", file=sys.stderr, flush=True)
        else:
            print(line, file=sys.stderr, flush=True)
        self._shown = True

    def _line(self, name):
        return (f"compiling kernels (once; cached afterwards): {self.done} done, "
                f"{time.perf_counter() - self._t0:.1f} s" + (f", now {name}" if name else ""))

    def _start(self, name):
        with self._lock:
            if self._t0 is None:
                self._t0 = time.perf_counter()
            now = time.perf_counter()
            if now - self._last >= self.every:
                self._last = now
                self._report(self._line(name))

    def _end(self):
        with self._lock:
            self.done += 1

    def __enter__(self):
        from numba.core import event

        progress = self
        with _ACTIVE_LOCK:
            _ACTIVE[0] += self._command

        class Listener(event.Listener):
            def on_start(self, ev):
                disp = ev.data.get("dispatcher")
                fn = getattr(disp, "py_func", None)
                module = getattr(fn, "__module__", "") or ""
                if module.startswith(progress.modules):
                    progress._start(f"{module[len(progress.modules):]}.{fn.__qualname__}")

            def on_end(self, ev):
                disp = ev.data.get("dispatcher")
                fn = getattr(disp, "py_func", None)
                if (getattr(fn, "__module__", "") or "").startswith(progress.modules):
                    progress._end()

        self._listener = Listener()
        event.register("numba:compile", self._listener)
        return self

    def __exit__(self, *exc):
        from numba.core import event
        event.unregister("numba:compile", self._listener)
        with _ACTIVE_LOCK:
            _ACTIVE[0] -= self._command
        if self._t0 is not None:
            self.seconds = time.perf_counter() - self._t0
            if self._report == self._stderr:
                end = "\r" if self._tty else ""
                print(f"{end}compiled {self.done} kernels in {self.seconds:.1f} s "
                      "(cached for later runs)".ljust(100 if self._tty else 0),
                      file=sys.stderr, flush=True)


_ACTIVE = [0]                 # commands' CompileProgress reporters entered and not left
_ACTIVE_LOCK = threading.Lock()
_LIBRARY: list = []


class _LibraryProgress(CompileProgress):
    """The process-wide report of :func:`report_library_compiles`: one plain line on
    stderr (never rewritten: a notebook or a log shows each) at most every
    ``every`` seconds, saying that kernels compile for a first use; silent while a
    :class:`CompileProgress` of a command reports them itself."""

    _command = 0

    def __init__(self, every: float) -> None:
        super().__init__(report=self._plain, every=every)
        self._last_end = -1e9

    def _plain(self, line):
        print("shadelab: " + line, file=sys.stderr, flush=True)

    def _start(self, name):
        if _ACTIVE[0]:                # a command's reporter says it
            return
        with self._lock:              # a later first use: counted afresh
            if time.perf_counter() - self._last_end > 2 * self.every:
                self._t0, self.done = None, 0
        super()._start(name)

    def _end(self):
        super()._end()
        self._last_end = time.perf_counter()


def report_library_compiles(every: float = 5.0) -> None:
    """Report Numba compiles of shadelab's kernels on stderr for the rest of the process
    (at most one line every ``every`` seconds; nothing when everything is cached), unless
    ``SHADELAB_COMPILE_PROGRESS`` is ``0``. Idempotent; :mod:`shadelab.jit` calls it
    when it is imported, so that every use of the library is covered."""
    import os
    if _LIBRARY or os.environ.get("SHADELAB_COMPILE_PROGRESS", "1").strip() == "0":
        return
    _LIBRARY.append(_LibraryProgress(every).__enter__())


# ----------------------------------------------------------------------------- shadelab warmup
def _exit_with_parent(parent: int) -> None:
    """Worker initializer: leave when the ``shadelab warmup`` process that started
    this worker is gone (killed or interrupted), instead of compiling on for no one."""
    import os

    def watch():
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(1)
    threading.Thread(target=watch, daemon=True).start()


def _run_group(names):
    """Worker process: run the journeys ``names`` in turn; [(name, seconds, kernels compiled)]."""
    out = []
    for name in names:
        progress = CompileProgress(report=lambda line: None)
        with progress:
            seconds = run_journey(name)
        out.append((name, seconds, progress.done))
    return out


def mark_journeys(done: Sequence[str] | dict) -> list[str]:
    """Write the marker of each journey in ``done`` that ``shadelab render`` checks
    (``background.JOURNEY_ROOTS``), so that it draws with the kernels from then on;
    returns their names."""
    from . import background
    marked = [name for name in done if name in background.JOURNEY_ROOTS]
    for name in marked:
        background.mark_cached(name)
    return marked


def warmup(journeys: Sequence[str] | None = None, processes: int | None = None,
           report: Callable[[str], None] = print) -> dict[str, tuple[float, int]]:
    """Compile the kernels of ``journeys`` (names of :data:`JOURNEYS`; default all)
    in up to ``processes`` worker processes (default: one per group of
    :data:`GROUPS`, at most the CPUs), into the shared kernel cache.

    Returns {journey: (seconds, kernels compiled)}; ``report`` gets a line per
    finished journey and a total. Journeys ``shadelab render`` checks
    (``background.JOURNEY_ROOTS``) get their marker, so that it draws with the
    kernels from then on. Raises ValueError for an unknown journey."""
    import concurrent.futures as cf
    import multiprocessing as mp
    import os

    names = list(JOURNEYS) if journeys is None else list(journeys)
    unknown = [n for n in names if n not in JOURNEYS]
    if unknown:
        raise ValueError(f"warmup: unknown journeys {unknown}; expected some of {list(JOURNEYS)}")
    groups = [tuple(n for n in g if n in names) for g in GROUPS]
    groups = [g for g in groups if g]
    workers = max(1, min(processes or len(groups), os.cpu_count() or 1, len(groups)))
    if workers == 1:                       # one process: the journeys in the order asked
        groups = [tuple(names)]
    t0 = time.perf_counter()
    results: dict[str, tuple[float, int]] = {}
    # spawn: a fresh interpreter per worker (no forked Numba or thread state)
    with cf.ProcessPoolExecutor(workers, mp_context=mp.get_context("spawn"),
                                initializer=_exit_with_parent, initargs=(os.getpid(),)) as pool:
        futures = [pool.submit(_run_group, g) for g in groups]
        for fut in cf.as_completed(futures):
            for name, seconds, compiled in fut.result():
                results[name] = (seconds, compiled)
                report(f"  {name:<13} {seconds:6.1f} s  {compiled:3d} kernels compiled")
    mark_journeys(results)
    n = len(results)
    report(f"warmed up {n} journey{'s' if n != 1 else ''} in {time.perf_counter() - t0:.1f} s "
           f"with {workers} processes")
    return results
