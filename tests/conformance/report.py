"""Print the per-case agreement of shadelab.gl with Mesa's llvmpipe.

Run from the repository root: ``python -m tests.conformance.report [case ...]``.
Columns: covered pixels (Mesa), pixels whose coverage differs, % of covered
pixels identical in RGBA, % within 1/255 in every channel, largest difference.
"""

from __future__ import annotations

import sys
import time

from tests.conformance.compare import TARGET_IDENTICAL, TARGET_WITHIN_1, run_case
from tests.conformance.gl_cases import CASES, TIE_CASES
from tests.oracles import mesa


def main(argv):
    reason = mesa.unavailable_reason()
    if reason:
        raise SystemExit(f"Mesa is not available: {reason}")
    info = mesa.info()
    wanted = set(argv)
    rows = []
    t0 = time.perf_counter()
    print(f"{'case':<28} {'size':>8} {'covered':>8} {'cov.diff':>8} {'identical':>10} "
          f"{'<=1/255':>9} {'max':>4}  ok")
    for name, prog, w, h in CASES:
        if wanted and name not in wanted:
            continue
        a = run_case(name, prog, w, h)
        rows.append(a)
        print(f"{name:<28} {w:>4}x{h:<3} {a.covered_mesa:>8} {a.coverage_mismatch:>8} "
              f"{100 * a.identical:>9.3f}% {100 * a.within_1:>8.3f}% {a.max_diff:>4}  "
              f"{'yes' if a.passed else 'NO'}", flush=True)
    print(f"\n{sum(r.passed for r in rows)}/{len(rows)} cases meet the targets (same covered "
          f"pixels, >= {100 * TARGET_IDENTICAL:.1f}% identical, >= {100 * TARGET_WITHIN_1:.2f}% "
          f"within 1/255) in {time.perf_counter() - t0:.1f} s")
    if not wanted:
        print("\nexact halfway colours (the level is decided by the last bit; not held to the "
              "targets):")
        for name, prog, w, h in TIE_CASES:
            a = run_case(name, prog, w, h)
            print(f"{name:<28} {w:>4}x{h:<3} {a.covered_mesa:>8} {a.coverage_mismatch:>8} "
                  f"{100 * a.identical:>9.3f}% {100 * a.within_1:>8.3f}% {a.max_diff:>4}")
    print(f"reference: {info['renderer']}, OpenGL {info['version']}, PyOpenGL {info['pyopengl']}; "
          f"{info['framebuffer']}")


if __name__ == "__main__":
    main(sys.argv[1:])
