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

shadelab and llvmpipe are timed in alternating rounds and each side's best
round counts, so that load from other processes hits both alike;
``--under-load`` measures the table again with one busy process per core.

The textured row (``--no-textured`` leaves it out): the sphere Gouraud-shaded with
a 256x256 mipmapped ``map_Kd`` (8-bit, ``LINEAR_MIPMAP_LINEAR``, the texel
modulating ambient and diffuse, specular added after), coordinates from its
longitude and latitude; llvmpipe draws the ``benchmarks.gl`` textured program
(``GL_MODULATE`` of the whole lit colour, so the pictures differ where there is a
highlight: the "same px" column says by how much).

Shadowed rows (``--no-shadows`` leaves them out): the same sphere over a floor
with ``shadows=True`` (a map for each of the three lights: 1024^2 for the
directional and the spot, six 512^2 faces for the point light), printing the
shadow pass (``Image.info["shadow_s"]``: the depth passes) against the main
pass (setup and draw) and the frame rate with and without shadows. llvmpipe
has no shadow maps of its own: these rows have no anchor, their ratio is the
shadow pass over the main pass.

Run: python -m benchmarks.raster [--frames N] [--rounds R] [--sizes ...] [--under-load]
     [--no-shadows] [--no-textured]
     [--no-shadows]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

import shadelab
from shadelab.scene.primitives import sphere_with_triangles
from benchmarks.load import cpu_load, load_average
from tests.oracles import mesa
from tests.oracles.scenes import bench_scene


def time_shadelab(scene, opts, frames, w=1024, h=768):
    """Frames per second of ``frames`` warm renders, and the last image."""
    t0 = time.perf_counter()
    for _ in range(frames):
        img = shadelab.render(scene, w, h, **opts)
    return frames / (time.perf_counter() - t0), img


def textured_scene(mesh):
    """The benchmark scene with ``benchmarks.gl``'s texture as the sphere's ``map_Kd``."""
    import dataclasses

    from shadelab.texture.image import Texture
    from benchmarks.gl import sphere_uv, texture_image
    uv = sphere_uv(np.asarray(mesh.vertices, np.float32)).astype(np.float64)
    scene = bench_scene(dataclasses.replace(mesh, uv=uv))
    tex = Texture.from_array(texture_image(), mipmaps=True, min_filter="LINEAR_MIPMAP_LINEAR")
    obj = scene.objects[0]
    obj.material = obj.material.replace(map_Kd=tex)
    return scene


def _llvmpipe_textured(mesh, frames, rounds, ours):
    """llvmpipe's frame rate of ``benchmarks.gl``'s textured program, in rounds
    alternating with ``ours()`` (which returns our frame rate and image); the best
    round of each, and the two last images (ours top-down, llvmpipe's flipped to match)."""
    from benchmarks import gl as bgl
    pos = np.ascontiguousarray(mesh.vertices, np.float32)
    nrm = np.ascontiguousarray(mesh.normals, np.float32)
    idx = np.ascontiguousarray(mesh.faces, np.uint32).reshape(-1)
    fps, ref_fps = [], []
    with mesa.Session(1024, 768, threads=2) as m:
        m.call(bgl._mesa_setup, pos, nrm, idx, "textured", timeout=1200)
        for _ in range(rounds):
            r, img = ours()
            fps.append(r)
            ref_fps.append(1.0 / m.call(bgl._mesa_time, max(2, frames // 2), timeout=1200))
        ref = m.read()
    return max(fps), max(ref_fps), img.to_uint8(), ref[::-1, :, :3]


def run_table(sizes, frames, rounds, label, textured=True):
    """One table: every size and shading, shadelab and llvmpipe in alternating
    rounds, the best round of each counting."""
    cells = [("flat", "flat"), ("gouraud", "smooth"), ("phong", "perpixel")]
    rows = []
    print(f"\n{label}")
    print(f"{'triangles':>10} {'shading':>8} {'shadelab fps':>13} {'llvmpipe fps':>13} "
          f"{'ratio':>6} {'same px':>8}")
    ref = None
    for n in sizes:
        mesh = sphere_with_triangles(n)
        scene = bench_scene(mesh)
        f = frames if n < 1_000_000 else max(2, frames // 3)
        for ours, theirs in cells:
            opts = (dict(shading="flat", flat_mode="provoking") if ours == "flat"
                    else dict(shading=ours))
            for _ in range(2):
                img = shadelab.render(scene, 1024, 768, **opts)       # warm
            fps, ref_fps = [], []
            for _ in range(rounds):
                r, img = time_shadelab(scene, opts, f)
                fps.append(r)
                ref = mesa.time_frames(mesh.vertices, mesh.normals, mesh.faces, theirs,
                                       frames=max(2, f // 2), threads=2)
                ref_fps.append(ref["fps"])
            a = img.to_uint8().astype(int)
            b = ref["image"][::-1, :, :3].astype(int)
            same = np.mean(np.abs(a - b).max(axis=2) <= 1)
            ratio = max(fps) / max(ref_fps)
            rows.append((len(mesh.faces), ours, max(fps), max(ref_fps), ratio, same))
            print(f"{len(mesh.faces):>10} {ours:>8} {max(fps):>13.1f} {max(ref_fps):>13.1f} "
                  f"{ratio:>6.2f} {same:>8.2%}", flush=True)
        if textured:
            tscene = textured_scene(mesh)
            opts = dict(shading="gouraud")
            for _ in range(2):
                shadelab.render(tscene, 1024, 768, **opts)       # warm
            fps, ref_fps, a, b = _llvmpipe_textured(
                mesh, f, rounds, lambda: time_shadelab(tscene, opts, f))
            same = np.mean(np.abs(a.astype(int) - b.astype(int)).max(axis=2) <= 1)
            rows.append((len(mesh.faces), "textured", fps, ref_fps, fps / ref_fps, same))
            print(f"{len(mesh.faces):>10} {'textured':>8} {fps:>13.1f} {ref_fps:>13.1f} "
                  f"{fps / ref_fps:>6.2f} {same:>8.2%}", flush=True)
    import numba
    print(f"reference: {ref['renderer']}, {ref['version']}, LP_NUM_THREADS={ref['threads']}; "
          f"shadelab with {numba.get_num_threads()} Numba threads "
          f"({numba.threading_layer()} layer); load average {load_average()}")
    print(f"target: ratio >= 1.5 in every cell; met in {sum(r[4] >= 1.5 for r in rows)}/{len(rows)}")
    return rows


def shadow_table(sizes, frames, label):
    """Shadowed rows: shadow pass against main pass per size and shading."""
    from shadelab.scene import Material
    from shadelab.scene.primitives import plane
    print(f"\n{label}: shadows=True, sphere over a floor")
    print(f"{'triangles':>10} {'shading':>8} {'fps':>7} {'fps shad':>9} {'shadow ms':>10} "
          f"{'main ms':>8} {'shadow/main':>12}")
    rows = []
    for n in sizes:
        mesh = sphere_with_triangles(n)
        scene = bench_scene(mesh)
        floor = np.identity(4)
        floor[1, 3] = -1.2
        scene.add(plane(6.0, 4), Material(diffuse=0.7), transform=floor)
        f = frames if n < 1_000_000 else max(2, frames // 3)
        for shading in ("gouraud", "phong"):
            for _ in range(2):
                shadelab.render(scene, 1024, 768, shading=shading, shadows=True)   # warm
            plain, _ = time_shadelab(scene, {"shading": shading}, f)
            shad, img = time_shadelab(scene, {"shading": shading, "shadows": True}, f)
            sh = img.info["shadow_s"] * 1e3
            main = (img.info["setup_s"] + img.info["draw_s"]) * 1e3
            rows.append((len(mesh.faces), shading, plain, shad, sh, main))
            print(f"{len(mesh.faces):>10} {shading:>8} {plain:>7.1f} {shad:>9.1f} {sh:>10.1f} "
                  f"{main:>8.1f} {sh / main:>12.2f}", flush=True)
    print(f"target: the shadow pass costs less than the main pass; met in "
          f"{sum(r[4] < r[5] for r in rows)}/{len(rows)}")
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=10, help="frames per timed round")
    ap.add_argument("--rounds", type=int, default=3, help="alternating rounds per cell")
    ap.add_argument("--sizes", type=int, nargs="*", default=[20_000, 200_000, 2_000_000])
    ap.add_argument("--under-load", action="store_true",
                    help="measure the table again with one busy process per core")
    ap.add_argument("--no-shadows", action="store_true", help="leave out the shadowed rows")
    ap.add_argument("--no-textured", action="store_true", help="leave out the textured row")
    args = ap.parse_args(argv)
    if not mesa.available():
        raise SystemExit(f"Mesa is not available: {mesa.unavailable_reason()}")
    rows = run_table(args.sizes, args.frames, args.rounds, "quiet (as the machine is)",
                     not args.no_textured)
    if not args.no_shadows:
        shadow_table(args.sizes, args.frames, "quiet (as the machine is)")
    if args.under_load:
        with cpu_load() as n:
            rows += run_table(args.sizes, args.frames, args.rounds,
                              f"under load ({n} busy processes)", not args.no_textured)
    return rows


if __name__ == "__main__":
    main()
