"""Ray tracer benchmark: a Whitted scene against POV-Ray 3.7, and ray casting throughput.

Part 1 renders the scene of ``shadelab.raytrace.scenes.spheres_on_checker``
(a checkered plane, three reflective spheres with ambient 0.1, diffuse 0.6,
Phong exponent 50, reflection 0.5, a glass sphere of index 1.5, two point
lights), depth 5, 1024 x 768, no antialiasing, with shadelab and with
Debian's ``povray`` on the same number of threads in the same run.
Target: shadelab's trace time at most 0.5x POV-Ray's.

Part 2 casts coherent primary rays (a camera filling its view with a
1M-triangle mesh) and random rays (origins inside it, uniform directions)
with our BVH and, when ``embreex`` is installed, with Embree; it reports
Mrays/s and the build times. Primary rays run three ways: as ray arrays
(one ray at a time), and made inside the kernel one at a time or in 4 x 4
frustum packets (``RayCaster.cast_camera``). Target: 15 Mrays/s for primary
rays.

    python -m benchmarks.raytrace [--threads 2] [--repeat 3] [--quick] [--part casting]

Numba compiles (or loads from its cache) before anything is timed.
"""

from __future__ import annotations

import argparse
import os
import sys
import time


def _args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--quick", action="store_true", help="smaller sizes, for a smoke test")
    p.add_argument("--triangles", type=int, default=1_000_000)
    p.add_argument("--part", choices=("all", "scene", "casting"), default="all")
    return p.parse_args()


ARGS = _args()
os.environ.setdefault("NUMBA_NUM_THREADS", str(ARGS.threads))

import numpy as np

from shadelab.raytrace import compile_scene, povray, render
from shadelab.raytrace.caster import RayCaster, camera_rays, embree_available
from shadelab.raytrace.scenes import spheres_on_checker
from shadelab.scene import Camera
from shadelab.scene.primitives import sphere_with_triangles


def best(fn, n):
    out = [fn() for _ in range(n)]
    return min(out, key=lambda r: r[0]), out


def scene_part():
    W, H = (256, 192) if ARGS.quick else (1024, 768)
    s = spheres_on_checker(aspect=W / H)
    t0 = time.perf_counter()
    cs = compile_scene(s)
    render(s, 32, 24, compiled=cs)                      # compile / load the kernels
    warm = time.perf_counter() - t0

    def ours():
        t = time.perf_counter()
        im = render(s, W, H, compiled=cs)
        return im.info["trace_s"], time.perf_counter() - t, im

    def pov():
        r = povray.render_povray(s, W, H, threads=ARGS.threads)
        return r.trace_s, r.wall_s, r

    rows = []
    for _ in range(ARGS.repeat):          # interleaved, so both see the same machine
        rows.append((ours(), pov() if povray.available() else None))
    o = min((r[0] for r in rows), key=lambda x: x[0])
    im = o[2]
    print(f"\n## Scene render, {W}x{H}, depth 5, no antialiasing, {ARGS.threads} threads "
          f"(best of {ARGS.repeat}, interleaved)\n")
    print("| renderer | trace s | whole run s | ray queries (camera+secondary / shadow) |")
    print("|---|---:|---:|---:|")
    print(f"| shadelab | {o[0]:.3f} | {o[1]:.3f} (+{cs_time(cs):.3f} scene arrays, "
          f"{warm:.2f} first call) | {im.info['rays'] + im.info['shadow_rays']:,} "
          f"({im.info['rays']:,} / {im.info['shadow_rays']:,}) |")
    if povray.available():
        p = min((r[1] for r in rows), key=lambda x: x[0])
        pr = p[2]
        print(f"| POV-Ray 3.7 | {p[0]:.3f} | {p[1]:.3f} | {pr.rays:,} "
              f"({pr.traced_rays:,} / {pr.shadow_rays:,}) |")
        ratio = o[0] / p[0]
        ours_u8, pov_u8 = im.to_uint8().astype(int), pr.to_uint8().astype(int)
        d = np.abs(ours_u8 - pov_u8).max(-1)
        print(f"\ntrace-time ratio shadelab / POV-Ray: **{ratio:.2f}** (target <= 0.5)  ")
        print(f"image difference: {np.mean(d <= 2):.2%} of pixels within 2/255, "
              f"{np.mean(d <= 8):.2%} within 8/255, mean |diff| "
              f"{np.abs(ours_u8 - pov_u8).mean():.2f}/255")
        all_o = ", ".join(f"{r[0][0]:.3f}" for r in rows)
        all_p = ", ".join(f"{r[1][0]:.3f}" for r in rows)
        print(f"all runs, trace s: shadelab {all_o}; POV-Ray {all_p}")
    else:
        print("\n(povray is not installed: no comparison)")


def cs_time(cs):
    return cs.compile_s


def casting_part():
    n = 50_000 if ARGS.quick else ARGS.triangles
    mesh = sphere_with_triangles(n)
    W, H = (256, 192) if ARGS.quick else (1024, 768)
    cam = Camera(eye=(0.0, 0.0, 2.45), target=(0.0, 0.0, 0.0), fov=45.0, aspect=W / H)
    O, D = camera_rays(cam, W, H)
    rng = np.random.default_rng(1)
    m = W * H
    Or = (rng.uniform(-1, 1, (m, 3)) * 0.5).astype(np.float32)
    Dr = rng.normal(size=(m, 3))
    Dr = (Dr / np.linalg.norm(Dr, axis=1, keepdims=True)).astype(np.float32)
    engines = ["shadelab"] + (["embree"] if embree_available() else [])
    small = sphere_with_triangles(2000)               # compile / load the kernels before timing
    for eng in engines:
        w = RayCaster(small.vertices, small.faces, eng)
        w.intersect(O[:64], D[:64])
        if eng == "shadelab":
            w.cast_camera(cam, 16, 12, False)
            w.cast_camera(cam, 16, 12, True)
    casters = {eng: RayCaster(mesh.vertices, mesh.faces, eng) for eng in engines}

    def timed(fn):
        """(wall s, CPU s of this process, result)"""
        w, c = time.perf_counter(), time.process_time()
        r = fn()
        return time.perf_counter() - w, time.process_time() - c, r

    runs = {}                                         # (label, ray set) -> [(wall, cpu)]
    hit = {}
    for _ in range(ARGS.repeat):                      # interleaved: all see the same machine
        for eng, rc in casters.items():
            for name, (o, d) in (("primary", (O, D)), ("random", (Or, Dr))):
                w, c, (_, k) = timed(lambda rc=rc, o=o, d=d: rc.intersect(o, d))
                runs.setdefault((eng, name), []).append((w, c))
                if name == "primary":
                    hit[eng] = np.mean(k >= 0)
            if eng == "shadelab":
                for packets in (False, True):
                    w, c, _ = timed(lambda rc=rc, p=packets: rc.cast_camera(cam, W, H, p))
                    runs.setdefault((f"camera{int(packets)}", "primary"), []).append((w, c))

    def rate(key):
        r = np.array(runs[key])
        return m / r[:, 0].min() / 1e6, m / np.median(r[:, 1]) / 1e6

    print(f"\n## Ray casting, {len(mesh.faces):,}-triangle sphere mesh, {m:,} rays a set, "
          f"{ARGS.threads} threads for shadelab (best of {ARGS.repeat}, interleaved)\n")
    print("Mrays/s: best wall-clock rate; in brackets rays per CPU-second of this process "
          "(median), which a loaded machine disturbs less.\n")
    print("| engine | build s | primary Mrays/s | random Mrays/s | primary hit |")
    print("|---|---:|---:|---:|---:|")
    for eng, rc in casters.items():
        label = "shadelab, 4-wide BVH" if eng == "shadelab" else "Embree (embreex, 1 thread)"
        (pw, pc), (rw, rcpu) = rate((eng, "primary")), rate((eng, "random"))
        print(f"| {label} (ray arrays) | {rc.build_s:.2f} | {pw:.2f} ({pc:.2f}) | {rw:.2f} ({rcpu:.2f}) "
              f"| {hit[eng]:.1%} |")
        if eng == "shadelab":
            for packets, kind in ((False, "4-wide BVH, one ray at a time"),
                                  (True, "4-wide BVH, 4x4 frustum packets")):
                cw, cc = rate((f"camera{int(packets)}", "primary"))
                print(f"| shadelab (camera rays made in the kernel, {kind}) | | {cw:.2f} ({cc:.2f}) "
                      "| | |")
    best_w, best_c = rate(("camera1", "primary"))
    line = (f"\nprimary rays, frustum packets: **{best_w:.2f} Mrays/s** on {ARGS.threads} threads "
            f"(target 15: {'met' if best_w >= 15 else 'not met'}); "
            f"{best_w / rate(('shadelab', 'primary'))[0]:.2f}x our ray arrays")
    if "embree" in casters:
        line += (f", {best_w / rate(('embree', 'primary'))[0]:.2f}x Embree's rate and "
                 f"{best_c / rate(('embree', 'primary'))[1]:.2f}x per CPU-second")
    print(line)


if __name__ == "__main__":
    print(f"python {sys.version.split()[0]}, NUMBA_NUM_THREADS={os.environ['NUMBA_NUM_THREADS']}, "
          f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    if ARGS.part in ("all", "scene"):
        scene_part()
    if ARGS.part in ("all", "casting"):
        casting_part()
