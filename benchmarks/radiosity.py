"""Radiosity on the Cornell box at about 1k, 4k, 16k and 64k elements.

For each size the same elements (the leaves of the hierarchy: base patches
cut into quadtrees) are solved three ways:

* **full**: the dense matrix of point form factors with ray-cast visibility
  (float32) and Gauss-Seidel, where the matrix fits in memory (at most a
  quarter of physical memory; 64k elements would need 17 GB);
* **progressive**: shooting from the base patches to the elements with form
  factors computed as it goes, until 1 % of the emitted energy is unshot;
* **hierarchical**: links refined by the error criterion (default settings).

Each run happens in a fresh process (kernels come from Numba's cache) and
reports its time, its peak memory (the rise of the process's maximum
resident set size over what it held before the run), its form factors or
links, and for progressive and hierarchical the mean relative error against
the full solution (luminance, lit elements). The growth
exponents are least-squares slopes of log(count) and log(time) against
log(elements). The anchor is the O(n^2) solver measured in the same run.

    python -m benchmarks.radiosity                 # 1k, 4k, 16k, 64k
    python -m benchmarks.radiosity --sizes 1k,4k   # quicker
    python -m benchmarks.radiosity --json out.json
"""

from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import platform
import resource
import sys
import time

import numpy as np

LUMA = np.array([0.2126, 0.7152, 0.0722])


def _size(text):
    text = text.strip().lower()
    return int(float(text[:-1]) * 1024) if text.endswith("k") else int(text)


def _mem_total():
    try:
        return os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):
        return 8 << 30


def _maxrss():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024      # KiB on Linux


def _job(kind, target, tol):
    """One run in its own process: (result dict, B)."""
    from shadelab.radiosity.hierarchy import build_hierarchy, hierarchical
    from shadelab.radiosity.patches import surfaces_from_scene
    from shadelab.radiosity.point import point_form_factors
    from shadelab.radiosity.solvers import gauss_seidel, progressive_shooters
    from shadelab.radiosity.visibility import Occluders
    from shadelab.scene.cornell import cornell_box
    surfaces = surfaces_from_scene(cornell_box())
    occ = Occluders.from_surfaces(surfaces)
    h = build_hierarchy(surfaces, elements=target)
    P = h.elements
    base_rss = _maxrss()
    t0 = time.perf_counter()
    if kind == "hr":
        res = hierarchical(h)
        out = {"links": res.info["links"], "refine_s": res.info["refine_s"],
               "solve_s": res.info["solve_s"], "candidates": res.info["candidates_evaluated"],
               "rays": res.info["visibility_rays"]}
        B = res.B
    elif kind == "pr":
        base = np.flatnonzero(h.level == 0)
        res = progressive_shooters(P, _shooters(h), h.verts[base], h.normal[base], occ, tol=tol)
        out = {"form_factors": res.info["form_factors"], "shots": res.info["shots"]}
        B = res.B_display
    else:
        F = point_form_factors(P, occluders=occ, dtype=np.float32)
        t_ff = time.perf_counter() - t0
        g = gauss_seidel(F, P.rho, P.emission, tol=1e-6)
        n = len(P)
        out = {"form_factors": n * (n - 1), "nonzero": int(np.count_nonzero(F)), "ff_s": t_ff,
               "sweeps": g.iterations}
        B = g.B
    out["time_s"] = time.perf_counter() - t0
    out["peak_rss_bytes"] = _maxrss()
    out["peak_bytes"] = max(0, out["peak_rss_bytes"] - base_rss)
    return out, B, P.emission, len(P), int((h.level == 0).sum()), h.n_levels


def _measure(pool, kind, target, tol=1e-2):
    return pool.apply(_job, (kind, target, tol))


def _mean_rel(B, ref, P):
    b, r = B @ LUMA, ref @ LUMA
    m = (r > 1e-6 * r.max()) & (P.emission.max(axis=1) == 0)
    return float(np.mean(np.abs(b[m] - r[m]) / r[m]))


def _slope(x, y):
    x, y = np.asarray(x, float), np.asarray(y, float)
    ok = (x > 0) & (y > 0)
    if ok.sum() < 2:
        return float("nan")
    return float(np.polyfit(np.log(x[ok]), np.log(y[ok]), 1)[0])


def warm_up():
    """Compile every kernel on a tiny box first, so that no run pays for it."""
    from shadelab.radiosity.hierarchy import build_hierarchy, hierarchical
    from shadelab.radiosity.patches import surfaces_from_scene
    from shadelab.radiosity.point import point_form_factors
    from shadelab.radiosity.solvers import gauss_seidel, progressive_shooters
    from shadelab.radiosity.visibility import Occluders
    from shadelab.scene.cornell import cornell_box
    S = surfaces_from_scene(cornell_box())
    h = build_hierarchy(S, elements=100)
    P = h.elements
    gauss_seidel(point_form_factors(P, dtype=np.float32), P.rho, P.emission)
    hierarchical(h)
    base = np.flatnonzero(h.level == 0)
    progressive_shooters(P, _shooters(h), h.verts[base], h.normal[base],
                         Occluders.from_surfaces(S), tol=0.5)


def _shooters(h):
    root = np.arange(len(h))
    while (h.parent[root] >= 0).any():
        m = h.parent[root] >= 0
        root[m] = h.parent[root[m]]
    base = np.flatnonzero(h.level == 0)
    index = -np.ones(len(h), np.int64)
    index[base] = np.arange(len(base))
    return index[root[h.leaves]]


def run(sizes, full_limit_bytes, verbose=True):
    ctx = mp.get_context("spawn")
    rows = []

    class _P:                      # what _mean_rel needs of the patches
        pass

    for target in sizes:
        row = {"target": target}
        results = {}
        for kind in ("hr", "pr", "full"):
            n_est = results["hr"][3] if "hr" in results else target
            if kind == "full" and 4 * n_est * n_est > full_limit_bytes:
                row["full"] = {"skipped": f"matrix {4 * n_est * n_est / 2**30:.1f} GiB > limit "
                                          f"{full_limit_bytes / 2**30:.1f} GiB"}
                continue
            with ctx.Pool(1) as pool:
                out, B, E, n, nb, lv = _measure(pool, kind, target)
            results[kind] = (out, B, E, n)
            row[kind] = out
            row.update(elements=n, base_patches=nb, levels=lv)
            if verbose:
                what = (f"{out['links']:>9d} links" if kind == "hr" else
                        f"{out.get('shots', '')} shots" if kind == "pr" else "")
                print(f"  {n:6d} elements  {kind:4s}  {out['time_s']:7.1f} s  {what}",
                      file=sys.stderr, flush=True)
        if "full" in results:
            P = _P()
            P.emission = results["full"][2]
            ref = results["full"][1]
            row["hr"]["error"] = _mean_rel(results["hr"][1], ref, P)
            row["pr"]["error"] = _mean_rel(results["pr"][1], ref, P)
        rows.append(row)
    return rows


def table(rows):
    def mb(r):
        return f"{r['peak_bytes'] / 2**20:,.0f} MB ({r['peak_rss_bytes'] / 2**20:,.0f})"
    out = [("| elements | method | time | memory: rise (peak RSS) | form factors / links | "
            "error vs full |"),
           "|---:|---|---:|---:|---:|---:|"]
    for r in rows:
        n = r["elements"]
        f = r["full"]
        if "skipped" in f:
            out.append(f"| {n:,} | full GS | not run | | {n * (n - 1):,} needed | ({f['skipped']}) |")
        else:
            out.append(f"| {n:,} | full GS | {f['time_s']:.1f} s | {mb(f)} | "
                       f"{f['form_factors']:,} ({f['nonzero']:,} nonzero) | reference |")
        p = r["pr"]
        e = f"{100 * p['error']:.1f} %" if "error" in p else "n/a"
        out.append(f"| {n:,} | progressive | {p['time_s']:.1f} s | {mb(p)} | "
                   f"{p['form_factors']:,} ({p['shots']} shots) | {e} |")
        hh = r["hr"]
        e = f"{100 * hh['error']:.2f} %" if "error" in hh else "n/a"
        out.append(f"| {n:,} | hierarchical | {hh['time_s']:.1f} s | {mb(hh)} | "
                   f"{hh['links']:,} links | {e} |")
    ns = [r["elements"] for r in rows]
    full = [r for r in rows if "skipped" not in r["full"]]
    out.append("")
    out.append("Growth exponents (least-squares slope of log count or time against log elements):")
    out.append(f"- hierarchical links: {_slope(ns, [r['hr']['links'] for r in rows]):.2f}; "
               f"time: {_slope(ns, [r['hr']['time_s'] for r in rows]):.2f}")
    out.append(f"- progressive form factors: {_slope(ns, [r['pr']['form_factors'] for r in rows]):.2f}; "
               f"time: {_slope(ns, [r['pr']['time_s'] for r in rows]):.2f}")
    if len(full) >= 2:
        out.append(f"- full matrix form factors: "
                   f"{_slope([r['elements'] for r in full], [r['full']['form_factors'] for r in full]):.2f}; "
                   f"time: {_slope([r['elements'] for r in full], [r['full']['time_s'] for r in full]):.2f}")
    for r in full:
        out.append(f"- {r['elements']:,} elements: full-matrix time / hierarchical time = "
                   f"{r['full']['time_s'] / r['hr']['time_s']:.1f}")
    return "\n".join(out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1k,4k,16k,64k")
    ap.add_argument("--full-limit", type=float, default=None,
                    help="largest full matrix in GiB (default: a quarter of physical memory)")
    ap.add_argument("--json", default=None, help="also write the results as JSON")
    args = ap.parse_args(argv)
    sizes = [_size(s) for s in args.sizes.split(",")]
    limit = (args.full_limit * 2**30) if args.full_limit else _mem_total() / 4
    import numba
    print(f"radiosity benchmark: Cornell box, {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} CPUs, numba threads {numba.get_num_threads()}, "
          f"load average {os.getloadavg()[0]:.1f}", file=sys.stderr, flush=True)
    t0 = time.perf_counter()
    warm_up()                       # fills Numba's on-disk cache for the workers
    print(f"  kernels compiled or loaded in {time.perf_counter() - t0:.1f} s", file=sys.stderr)
    rows = run(sizes, limit)
    text = table(rows)
    print(text)
    print(f"\nload average after the run: {os.getloadavg()[0]:.1f}")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"rows": rows, "cpus": os.cpu_count(), "load": os.getloadavg()}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
