"""Where a test run's Numba compile time goes: a pytest plugin and its report.

Run the suite (or part of it) with the plugin, on an empty kernel cache to see
the cold run::

    NUMBA_CACHE_DIR=$(mktemp -d) SHADELAB_COMPILE_PROFILE=/tmp/cprof \\
        python -m pytest -p tests.tools.compile_profile tests/raster
    python -m tests.tools.compile_profile /tmp/cprof

Every ``numba:compile`` event (one per dispatcher and signature, nested when a
kernel compiles the functions it calls) is recorded with the test that
triggered it, its wall time and the compiling thread's CPU time (the figure to
trust on a loaded machine: wall time counts the other processes too). Each
pytest worker writes one JSON file into the folder; the report sums them:
top-level compiles by kernel (the cost a user waits for), and self time (a
compile's own CPU time less that of the compiles nested in it) by function,
which shows what is compiled often or inlined expensively.
"""

from __future__ import annotations

import atexit
import collections
import json
import os
import sys
import threading
import time

_current = {"test": "<collection>"}
_records: list[dict] = []
_stack = threading.local()


def _name(data) -> str:
    disp = (data or {}).get("dispatcher")
    fn = getattr(disp, "py_func", None)
    if fn is None:
        return str(disp)
    return f"{fn.__module__}.{fn.__qualname__}"


def _install() -> None:
    """Listen to Numba's compile events (once per process)."""
    if _current.get("installed"):
        return
    _current["installed"] = True
    from numba.core import event

    class Listener(event.Listener):
        def on_start(self, ev):
            frames = getattr(_stack, "frames", None)
            if frames is None:
                frames = _stack.frames = []
            frames.append([time.perf_counter(), time.thread_time(), 0.0])

        def on_end(self, ev):
            frames = _stack.frames
            wall0, cpu0, nested = frames.pop()
            cpu = time.thread_time() - cpu0
            if frames:
                frames[-1][2] += cpu
            _records.append({"test": _current["test"], "name": _name(ev.data),
                             "args": str((ev.data or {}).get("args")),
                             "wall": time.perf_counter() - wall0, "cpu": cpu,
                             "self_cpu": cpu - nested, "depth": len(frames)})

    event.register("numba:compile", Listener())

    def dump():
        out = os.environ.get("SHADELAB_COMPILE_PROFILE")
        if out and _records:
            os.makedirs(out, exist_ok=True)
            with open(os.path.join(out, f"compile-{os.getpid()}.json"), "w") as f:
                json.dump(_records, f)

    atexit.register(dump)


def pytest_configure(config):
    _install()


def pytest_runtest_protocol(item, nextitem):
    _current["test"] = item.nodeid


def report(records: list[dict], top: int = 25) -> str:
    """The text report of ``records`` (as the plugin writes them)."""
    lines = []
    roots = [r for r in records if r["depth"] == 0]
    total_wall = sum(r["wall"] for r in roots)
    total_cpu = sum(r["cpu"] for r in roots)
    lines.append(f"{len(records)} compiles, {len(roots)} top-level: "
                 f"{total_wall:.1f} s wall, {total_cpu:.1f} s CPU")
    by_kernel = collections.defaultdict(lambda: [0, 0.0, 0.0, ""])
    for r in roots:
        k = by_kernel[r["name"]]
        k[0] += 1
        k[1] += r["cpu"]
        k[2] += r["wall"]
        k[3] = k[3] or r["test"]
    lines.append("\ntop-level compiles by kernel (CPU s, wall s, count, first test):")
    for name, (n, cpu, wall, test) in sorted(by_kernel.items(), key=lambda kv: -kv[1][1])[:top]:
        lines.append(f"{cpu:8.1f} {wall:8.1f} {n:4d}  {name}  [{test}]")
    by_self = collections.defaultdict(lambda: [0, 0.0])
    for r in records:
        s = by_self[r["name"]]
        s[0] += 1
        s[1] += r["self_cpu"]
    lines.append("\nself CPU time by function (s, compiles):")
    for name, (n, cpu) in sorted(by_self.items(), key=lambda kv: -kv[1][1])[:top]:
        lines.append(f"{cpu:8.1f} {n:4d}  {name}")
    return "\n".join(lines)


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1 or not os.path.isdir(argv[0]):
        print("usage: python -m tests.tools.compile_profile FOLDER", file=sys.stderr)
        return 2
    records = []
    for f in sorted(os.listdir(argv[0])):
        if f.startswith("compile-") and f.endswith(".json"):
            with open(os.path.join(argv[0], f)) as fh:
                records += json.load(fh)
    print(report(records))
    return 0


if __name__ == "__main__":
    sys.exit(main())
