"""Scene building speed: the 2M-triangle benchmark sphere and the default scene.

Targets (from the scene module's requirements): ``sphere_with_triangles(2_000_000)``
in under 1 s, ``default_scene()`` in under 0.25 s. Each is timed warm (NumPy's
paths run once before), best of ``--repeat`` runs; the times are printed
beside the target, nothing is asserted.

Run: python -m benchmarks.scene [--repeat 3] [--triangles 2000000]
"""

from __future__ import annotations

import argparse
import os
import time

from shadelab.scene import primitives as P
from shadelab.scene.presets import default_scene


def best_of(repeat, fn, *args):
    """The shortest of ``repeat`` wall times of ``fn(*args)`` in seconds, and its result."""
    best, out = float("inf"), None
    for _ in range(repeat):
        t = time.perf_counter()
        out = fn(*args)
        best = min(best, time.perf_counter() - t)
    return best, out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--triangles", type=int, default=2_000_000)
    args = ap.parse_args(argv)
    print(f"{os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.1f}")

    P.uv_sphere(segments=64, rings=32)                # warm up NumPy's paths
    dt, mesh = best_of(args.repeat, P.sphere_with_triangles, args.triangles)
    print(f"sphere_with_triangles({args.triangles}): {len(mesh)} triangles in {dt:.3f} s "
          f"(target < 1 s for 2M)")

    default_scene()
    dt, scene = best_of(args.repeat, default_scene)
    print(f"default_scene(): {len(scene.objects)} objects, {len(scene.lights)} lights "
          f"in {dt:.3f} s (target < 0.25 s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
