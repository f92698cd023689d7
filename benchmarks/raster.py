"""Rasterizer speed against Mesa's llvmpipe, measured in the same run.

The scene: 1024x768, a UV sphere of about 20k, 200k and 2M triangles, lit by
a directional light, a point light with quadratic attenuation and a spotlight
(cutoff 30, exponent 20), shininess 50; flat, Gouraud (smooth) and per-pixel
Phong. Mesa draws it from vertex buffer objects with GL_FLAT, GL_SMOOTH and a
GLSL per-pixel shader of the same equation (``tests.oracles.mesa``), with
LP_NUM_THREADS=2; shadelab renders the same scene with ``shadelab.render``
(warm: kernels compiled, the mesh's world-space copy cached). Also prints
how many pixels of the two images agree, as a check that the scenes match.

Numba's default threading layer (OpenMP here) is the fastest on a quiet
machine; on a shared one its threads spin between a frame's short parallel
regions and make frames several times slower and erratic: there, run with
``NUMBA_THREADING_LAYER=workqueue``.

Run: python -m benchmarks.raster [--frames N] [--sizes 20000 200000 2000000]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import shadelab
from shadelab.scene.primitives import sphere_with_triangles
from tests.oracles import mesa
from tests.oracles.scenes import bench_scene


def time_shadelab(scene, shading, frames, w=1024, h=768):
    opts = dict(shading="flat", flat_mode="provoking") if shading == "flat" else dict(shading=shading)
    for _ in range(2):
        img = shadelab.render(scene, w, h, **opts)
    t0 = time.perf_counter()
    for _ in range(frames):
        img = shadelab.render(scene, w, h, **opts)
    return frames / (time.perf_counter() - t0), img


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=10)
    ap.add_argument("--sizes", type=int, nargs="*", default=[20_000, 200_000, 2_000_000])
    args = ap.parse_args(argv)
    if not mesa.available():
        raise SystemExit(f"Mesa is not available: {mesa.unavailable_reason()}")
    cells = [("flat", "flat"), ("gouraud", "smooth"), ("phong", "perpixel")]
    rows = []
    print(f"{'triangles':>10} {'shading':>8} {'shadelab fps':>13} {'llvmpipe fps':>13} {'ratio':>6} {'same px':>8}")
    for n in args.sizes:
        mesh = sphere_with_triangles(n)
        scene = bench_scene(mesh)
        for ours, theirs in cells:
            fps, img = time_shadelab(scene, ours, args.frames)
            ref = mesa.time_frames(mesh.vertices, mesh.normals, mesh.faces, theirs,
                                   frames=max(3, args.frames // 2), threads=2)
            a = img.to_uint8().astype(int)
            b = ref["image"][::-1, :, :3].astype(int)
            same = np.mean(np.abs(a - b).max(axis=2) <= 1)
            ratio = fps / ref["fps"]
            rows.append((len(mesh.faces), ours, fps, ref["fps"], ratio, same))
            print(f"{len(mesh.faces):>10} {ours:>8} {fps:>13.1f} {ref['fps']:>13.1f} {ratio:>6.2f} {same:>8.2%}",
                  flush=True)
    print(f"\nreference: {ref['renderer']}, {ref['version']}, LP_NUM_THREADS={ref['threads']}")
    print(f"target: ratio >= 1.5 in every cell; met in {sum(r[4] >= 1.5 for r in rows)}/{len(rows)}")


if __name__ == "__main__":
    main()
