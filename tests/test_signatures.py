"""Every journey (shadelab.warmup.JOURNEYS) in one process: each kernel compiled for
exactly one signature, so render, GL, the tutors, the ray tracer and radiosity share
their compiled code and a warm-up of one serves the others.

LLVM-inlined helpers (``kernel(inline="llvm")``: scalar functions such as a blend factor)
are left out: each is compiled for the argument types of its callers, as a part of
them, and is never called on its own."""

import json
import subprocess
import sys

from shadelab.warmup import JOURNEYS

PROBE = """
import gc, json, sys
from numba.core.registry import CPUDispatcher
from shadelab.warmup import run_journey
used = {}
for name in sys.argv[1:]:
    before = {id(o) for o in gc.get_objects() if isinstance(o, CPUDispatcher) and o.signatures}
    run_journey(name)
    used[name] = sorted(f"{o.py_func.__module__}.{o.py_func.__qualname__}" for o in gc.get_objects()
                        if isinstance(o, CPUDispatcher) and o.signatures and id(o) not in before
                        and o.py_func.__module__.startswith("shadelab"))
sigs = {f"{o.py_func.__module__}.{o.py_func.__qualname__}": [str(s) for s in o.signatures]
        for o in gc.get_objects() if isinstance(o, CPUDispatcher) and o.signatures
        and o.py_func.__module__.startswith("shadelab")
        and not o.targetoptions.get("forceinline")}
print(json.dumps({"used": used, "sigs": sigs}))
"""


def test_every_journey_shares_one_signature_per_kernel():
    out = subprocess.run([sys.executable, "-c", PROBE, *JOURNEYS], capture_output=True,
                         text=True, timeout=1500)
    assert out.returncode == 0, out.stderr[-3000:]
    result = json.loads(out.stdout.strip().splitlines()[-1])
    several = {k: v for k, v in result["sigs"].items() if len(v) != 1}
    assert not several, f"kernels compiled for more than one signature: {several}"
    for name in ("render", "raytrace", "radiosity", "gl"):
        assert result["used"][name], f"journey {name} ran no kernel"
    assert len(result["sigs"]) > 40
