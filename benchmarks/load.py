"""Background CPU load for the benchmarks' ``--under-load`` runs.

Users' machines are busy: the same table is measured a second time with
``n`` CPU-bound processes running (by default one per core of this 2-core
reference machine), shadelab and its reference under the same load.
"""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys

SPIN = "while True:\n    pass\n"


@contextlib.contextmanager
def cpu_load(n: int | None = None):
    """``n`` busy processes (default: the number of cores) for the ``with`` block."""
    if n is None:
        n = os.cpu_count() or 2
    procs = [subprocess.Popen([sys.executable, "-c", SPIN]) for _ in range(n)]
    try:
        yield n
    finally:
        for p in procs:
            p.kill()
        for p in procs:
            p.wait()


def load_average() -> str:
    return " ".join(f"{x:.1f}" for x in os.getloadavg())
