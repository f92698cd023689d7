"""shadelab.distributed benchmark: a ray-traced walkthrough and one large tiled
ray trace on a LocalCluster of 1 and 2 workers, against the plain render.

Part 1 renders a 120-frame walkthrough of ``spheres_on_checker`` (an orbit of
the camera, 320 x 240, depth 5) with :func:`shadelab.distributed.render_frames`;
part 2 one 4096 x 4096 image with :func:`shadelab.distributed.render_tiled`
(256 x 256 tiles). Each runs in this process (the plain render, on one thread
and on ``--threads``), then on a LocalCluster of 1 worker and of 2 workers
(one thread each). Targets: 1 worker within 10 % of the plain one-thread
render; 2 workers at least 1.7x one worker on 2 free cores.

    python -m benchmarks.distributed [--quick] [--part frames|tiles|all] [--threads 2]

Cluster start-up is not timed; each worker loads its kernels and builds the
scene's BVH on a small job first (a long job pays those once per worker).
Results are checked: the tiled image is the plain render byte for byte.
Beside the wall times, the CPU seconds of the job (this process, plus every
worker process on a cluster: user + system) compare the work done when the
machine is busy and wall times say little.
"""

from __future__ import annotations

import argparse
import os
import resource
import time


def _args():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--quick", action="store_true", help="12 frames of 64x48, a 512x512 image")
    p.add_argument("--part", choices=("all", "frames", "tiles"), default="all")
    p.add_argument("--threads", type=int, default=2, help="threads of the plain render")
    p.add_argument("--samples", type=int, default=1, help="supersamples per pixel side")
    return p.parse_args()


ARGS = _args()
os.environ.setdefault("NUMBA_NUM_THREADS", str(max(ARGS.threads, 2)))

import numba
import numpy as np

import shadelab.distributed as sd
from shadelab.raytrace import compile_scene, render
from shadelab.raytrace.scenes import spheres_on_checker
from shadelab.scene import Camera


def cameras(n):
    return [Camera(eye=(7 * np.sin(a), 2.5, 7 * np.cos(a)), target=(0, 0.5, 0), fov=45)
            for a in np.linspace(0, 2 * np.pi, n, endpoint=False)]


def cpu_seconds() -> float:
    """User + system CPU seconds of this process so far (all its threads)."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def plain_frames(scene, cams, w, h, threads):
    numba.set_num_threads(threads)
    cs = compile_scene(scene)
    t, c = time.perf_counter(), cpu_seconds()
    out = []
    for cam in cams:
        scene.camera = cam
        out.append(render(scene, w, h, compiled=cs, samples=ARGS.samples))
    return time.perf_counter() - t, cpu_seconds() - c, out


def warmed(client):
    """Whether every worker has built a BVH (its kernels loaded, the scene compiled)."""
    from shadelab.distributed import _worker
    return all(any(k.startswith("bvh:") for k in st)
               for st in client.run(_worker.stats).values())


def on_cluster(n_workers, job, warm):
    """(wall s, CPU s of this process and the workers, result, (CPU s of this
    process, of the workers)) of ``job``."""
    with sd.connect(workers=n_workers, threads_per_worker=1) as client:
        for _ in range(5):                  # a worker the warm-up missed would pay it in the job
            warm(client)
            if warmed(client):
                break
        c0, w0 = cpu_seconds(), sum(client.run(cpu_seconds).values())
        t = time.perf_counter()
        out = job(client)
        wall = time.perf_counter() - t
        c, w = cpu_seconds() - c0, sum(client.run(cpu_seconds).values()) - w0
        return wall, c + w, out, (c, w)


def report(title, plain1, plainN, one, two, bytes_equal, n_items=None, item="frame"):
    """Each run as (wall s, CPU s) (a cluster's with its (client, workers) CPU s)."""
    print(f"\n## {title}")
    print("| run | seconds | against plain, 1 thread | CPU seconds | CPU against plain |")
    print("|---|---:|---:|---:|---:|")
    p1, c1 = plain1
    for name, (t, c, *_) in (("plain render, 1 thread", plain1),
                             (f"plain render, {ARGS.threads} threads", plainN),
                             ("LocalCluster, 1 worker", one), ("LocalCluster, 2 workers", two)):
        print(f"| {name} | {t:.2f} | {p1 / t:.2f}x | {c:.2f} | {100 * (c / c1 - 1):+.1f} % |")
    print(f"2 workers / 1 worker: {one[0] / two[0]:.2f}x (target >= 1.7 on 2 free cores); "
          f"1 worker against plain: {100 * (one[0] / p1 - 1):+.1f} % wall, "
          f"{100 * (one[1] / c1 - 1):+.1f} % CPU (target within 10 %); "
          f"load average {os.getloadavg()[0]:.1f}; "
          f"results equal to the plain render byte for byte: {bytes_equal}")
    if n_items:
        for name, run in (("1 worker", one), ("2 workers", two)):
            c, w = run[2]
            print(f"CPU per {item}, {name}: this process (client, scheduler, nannies) "
                  f"{1e3 * c / n_items:.1f} ms, workers {1e3 * w / n_items:.1f} ms "
                  f"(plain render {1e3 * c1 / n_items:.1f} ms)")


def frames_part():
    n, (w, h) = (12, (64, 48)) if ARGS.quick else (120, (320, 240))
    scene = spheres_on_checker(aspect=w / h)
    cams = cameras(n)
    plain_frames(scene, cams[:1], 32, 24, 1)                 # kernels loaded
    *p1, ref = plain_frames(scene, cams, w, h, 1)
    *pN, _ = plain_frames(scene, cams, w, h, ARGS.threads)
    jobs = sd.frames_along(scene, cams, (w, h), "raytrace", samples=ARGS.samples)

    def warm(c):
        sd.render_frames(sd.frames_along(scene, cams[:8], (16, 12), "raytrace"), client=c)
    t1, c1, a, s1 = on_cluster(1, lambda c: sd.render_frames(jobs, client=c), warm)
    t2, c2, b, s2 = on_cluster(2, lambda c: sd.render_frames(jobs, client=c), warm)
    same = all(x.color.tobytes() == y.color.tobytes() == z.color.tobytes()
               and x.depth.tobytes() == y.depth.tobytes() == z.depth.tobytes()
               for x, y, z in zip(ref, a, b))
    report(f"Walkthrough: {n} ray-traced frames of {w}x{h}, samples {ARGS.samples}", p1, pN,
           (t1, c1, s1), (t2, c2, s2), same, n, "frame")


def tiles_part():
    size = 512 if ARGS.quick else 4096
    scene = spheres_on_checker(aspect=1.0)
    cs = compile_scene(scene)
    render(scene, 32, 32, compiled=cs)
    times = {}
    for threads in (1, ARGS.threads):
        numba.set_num_threads(threads)
        t, c = time.perf_counter(), cpu_seconds()
        ref = render(scene, size, size, compiled=cs, samples=ARGS.samples)
        times[threads] = (time.perf_counter() - t, cpu_seconds() - c)

    def warm(c):
        sd.render_tiled(scene, 64, 64, client=c, tile=16)

    def job(c):
        return sd.render_tiled(scene, size, size, client=c, tile=256, samples=ARGS.samples)
    t1, c1, a, s1 = on_cluster(1, job, warm)
    t2, c2, b, s2 = on_cluster(2, job, warm)
    same = ref.color.tobytes() == a.color.tobytes() == b.color.tobytes()
    tiles = (-(-size // 256)) ** 2
    report(f"Tiled ray trace: {size}x{size}, {tiles} tiles of 256x256, "
           f"samples {ARGS.samples}", times[1], times[ARGS.threads], (t1, c1, s1),
           (t2, c2, s2), same, tiles, "tile")


if __name__ == "__main__":
    print(f"cores: {os.cpu_count()}, load average: {os.getloadavg()[0]:.1f}")
    if ARGS.part in ("all", "frames"):
        frames_part()
    if ARGS.part in ("all", "tiles"):
        tiles_part()
