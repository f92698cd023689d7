"""shadelab.distributed on a LocalCluster of two worker processes: every result
against the same work done in this one process (byte for byte, or to 1e-9),
a failing frame or program reported while the others complete, and a worker
killed in the middle of a job."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

pytest.importorskip("distributed")

import shadelab.distributed as sd
from shadelab import raytrace, render
from shadelab.distributed import _worker
from shadelab.scene import Camera, Material, PointLight, Scene
from shadelab.scene.shapes import Sphere

W, H = 32, 24
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope="module")
def client():
    # the kernels the workers run, compiled (or loaded) here first: two fresh worker
    # processes would otherwise both compile them at once, the ray tracer's for minutes
    from shadelab.warmup import run_journey
    for journey in ("render", "raytrace", "radiosity", "gl"):
        run_journey(journey)
    with sd.connect(workers=2, threads_per_worker=1, processes=True) as c:
        yield c


def make_scene():
    s = Scene(Camera(eye=(0.3, 0.5, 4)), [PointLight((2, 3, 4))])
    s.add(Sphere(), Material(diffuse=(0.9, 0.2, 0.1), specular=(0.5, 0.5, 0.5), shininess=20,
                             reflectance=(0.2, 0.2, 0.2)))
    s.add(Sphere(), Material(diffuse=(0.2, 0.3, 0.9)),
          transform=np.diag([0.4, 0.4, 0.4, 1.0]) + np.array(
              [[0, 0, 0, 0.9], [0, 0, 0, 0.9], [0, 0, 0, 1.0], [0, 0, 0, 0]]))
    return s


def same_image(a, b):
    return (a.color.tobytes() == b.color.tobytes() and a.depth.tobytes() == b.depth.tobytes())


# ----------------------------------------------------------------------------- set-up
def test_importing_shadelab_imports_no_dask():
    code = "import sys, shadelab; print(any(m.split('.')[0] in ('dask', 'distributed') " \
           "for m in sys.modules))"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "False"


def test_without_dask_the_import_error_names_the_extra():
    code = "import sys; sys.modules['distributed'] = None; import shadelab.distributed"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    assert r.returncode != 0 and "ImportError" in r.stderr
    assert 'pip install "shadelab[distributed]"' in r.stderr


def test_workers_are_processes_that_share_the_kernel_cache(client):
    pids = client.run(os.getpid)
    assert len(pids) == 2 and os.getpid() not in pids.values()
    cache = client.run(lambda: os.environ.get("NUMBA_CACHE_DIR"))
    assert set(cache.values()) == {os.environ.get("NUMBA_CACHE_DIR")}
    assert set(client.run(lambda: os.environ.get(sd.cluster.THREADS_ENV)).values()) == {"1"}


def _page_faults_of_frame_sized_arrays():
    """Minor page faults of allocating, filling and dropping 100 frame-sized
    (320x240x3 float32) arrays where this runs."""
    import resource
    a = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    for _ in range(100):
        np.ones((240, 320, 3), np.float32)
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt - a


def test_local_workers_reuse_freed_memory_as_this_process_does(client):
    """Dask's default worker environment (an explicit MALLOC_TRIM_THRESHOLD_)
    makes every frame-sized array a fresh mmap: 225 page faults per array, the
    plain process's allocator reuses them. The local workers must do as the
    plain process does, or a walkthrough pays it per frame."""
    here = _page_faults_of_frame_sized_arrays()
    there = client.run(_page_faults_of_frame_sized_arrays)
    assert len(there) == 2
    for faults in there.values():
        assert faults < 100 * 225 // 4, (faults, here)


# ----------------------------------------------------------------------------- tiles
@pytest.mark.parametrize("per_task", [None, 1, 4])
def test_tiled_ray_trace_is_the_single_process_render_byte_for_byte(client, per_task):
    s = make_scene()
    opts = {"samples": 2, "seed": 3}
    ref = raytrace.render(s, 45, 29, **opts)
    assert len(client.run(_worker.clear)) == 2         # the BVH counts below are this job's
    done = []
    img = sd.render_tiled(s, 45, 29, client=client, tile=(16, 12), tiles_per_task=per_task,
                          progress=lambda d, t: done.append((d, t)), **opts)
    assert same_image(img, ref) and np.array_equal(img.coverage, ref.coverage)
    assert img.info["tiles"] == 3 * 3 and img.info["rays"] == ref.info["rays"]
    assert done[-1] == (9, 9)
    # each worker built the scene's BVH at most once for the nine tiles
    builds = client.run(_worker.stats)
    per = [sum(v for k, v in b.items() if k.startswith("bvh:")) for b in builds.values()]
    assert sum(per) >= 1 and max(per) <= 1


def test_tiled_options_are_checked(client):
    with pytest.raises(ValueError, match="tiles_per_task"):
        sd.render_tiled(make_scene(), W, H, client=client, tiles_per_task=0)
    with pytest.raises(TypeError, match="unknown options"):
        sd.render_tiled(make_scene(), W, H, client=client, shading="flat")
    with pytest.raises(ValueError, match="transfer"):
        sd.render_tiled(make_scene(), W, H, client=client, transfer="gamma")


def test_tiled_image_carries_the_callers_display(client):
    """The display options reach the tiled image as they reach shadelab.render's."""
    from shadelab import render
    from shadelab.display import Display
    s = make_scene()
    shown = {"transfer": "srgb", "exposure": 2.5, "tonemap": "reinhard"}
    ref = render(s, 32, 24, method="raytrace", **shown)
    img = sd.render_tiled(s, 32, 24, client=client, tile=16, **shown)
    assert img.display == Display(**shown) == ref.display
    assert np.array_equal(img.to_uint8(), ref.to_uint8())
    assert not np.array_equal(img.to_uint8(), img.with_display(Display()).to_uint8())


# ----------------------------------------------------------------------------- frames
def test_a_local_cluster_gathers_from_the_workers_and_wakes_them_less(client):
    """Results through the scheduler are pickled in-band (protocol 4) and cross
    this process twice; the local workers run Dask's periodic callbacks less
    often (cluster.QUIET)."""
    import dask
    assert client.direct_to_workers is True
    for key, value in sd.cluster.QUIET.items():
        assert set(client.run(dask.config.get, key).values()) == {value}, key
    assert dask.config.get("distributed.admin.tick.interval") == "20ms"   # this process's own


def test_a_worker_freezes_its_long_lived_objects_after_a_task_and_this_process_does_not(client):
    import gc
    for addr in client.run(os.getpid):
        client.submit(_worker.task(abs), -1, workers=[addr], pure=False).result()
    frozen = client.run(gc.get_freeze_count)
    assert len(frozen) == 2 and min(frozen.values()) > 10_000
    before = gc.get_freeze_count()
    assert _worker.task(abs)(-2) == 2
    assert gc.get_freeze_count() == before


def _square_later(i):
    time.sleep(0.02)
    if i == 4:
        raise ValueError("four")
    return i * i


def test_queued_tasks_go_out_as_others_finish_and_come_back_in_order(client):
    from shadelab.distributed.cluster import gather_queued
    submitted, seen = [], []

    def submit(i):
        seen.append(sum(not f.done() for f in submitted))
        submitted.append(client.submit(_square_later, i, pure=False))
        return submitted[-1]
    done = []
    out = gather_queued(submit, 10, 3, client, progress=lambda d, t: done.append((d, t)),
                        on_error=lambda i, exc: f"{i}: {exc}", sizes=[2] * 10)
    assert out == [i * i for i in range(4)] + ["4: four"] + [i * i for i in range(5, 10)]
    assert len(submitted) == 10 and max(seen) <= 2      # never more than 3 unfinished
    assert done[-1] == (20, 20)
    with pytest.raises(ValueError, match="four"):
        gather_queued(lambda i: client.submit(_square_later, i, pure=False), 6, 2, client)


def _plus_len(shared_value, i):
    return i + len(shared_value)


def test_lost_tasks_and_lost_scattered_data_are_sent_again(client):
    """Dask cancels the dependents of scattered data whose every copy died and cannot
    recompute it (dask/distributed#3149): Shared scatters it again, gather_queued
    submits the lost tasks again, the results as if nothing was lost."""
    from shadelab.distributed.cluster import RESUBMITS, Shared, gather_queued
    shared = Shared(client, "abc")
    first = shared.future
    assert shared.future is first and first.result() == "abc"
    first.cancel()                           # as Dask reports data it lost
    again = shared.future
    assert again is not first and again.result() == "abc"
    calls = []

    def submit(i):
        calls.append(i)
        f = client.submit(_plus_len, shared.future, i, pure=False)
        if calls.count(i) == 1 and i % 2:
            f.cancel()                       # lost on its first run
        return f
    assert gather_queued(submit, 6, 3, client) == [3, 4, 5, 6, 7, 8]
    assert sorted(calls) == [0, 1, 1, 2, 3, 3, 4, 5, 5]

    def never(i):
        f = client.submit(_plus_len, "x", i, pure=False)
        f.cancel()
        return f
    errors = gather_queued(never, 2, 2, client, on_error=lambda i, exc: type(exc).__name__)
    assert errors == ["CancelledError"] * 2
    assert RESUBMITS >= 1


def test_frame_tasks_shrink_to_one_frame_and_keep_to_one_scene():
    from shadelab.distributed.frames import TASK_BYTES, Frame, _chunks
    frames = [Frame(None, (320, 240)) for _ in range(120)]
    refs = [("ref", "scene")] * 120
    for workers, first in ((1, TASK_BYTES // (17 * 320 * 240)), (2, 30), (4, 15)):
        sizes = [len(c[3]) for c in _chunks(frames, refs, None, workers)]
        assert sum(sizes) == 120 and sizes[0] == first and sizes[-1] == 1
        assert sizes == sorted(sizes, reverse=True)
        starts = [c[0] for c in _chunks(frames, refs, None, workers)]
        assert starts == [sum(sizes[:k]) for k in range(len(sizes))]
    assert [len(c[3]) for c in _chunks(frames, refs, 50, 2)] == [50, 50, 20]
    two = [("a", "A") if i < 7 else ("b", "B") for i in range(10)]
    chunks = _chunks(frames[:10], two, None, 1)
    assert [(c[2], len(c[3])) for c in chunks] == [("A", 5), ("A", 2), ("B", 2), ("B", 1)]
    big = [Frame(None, (4096, 4096))] * 3
    assert [len(c[3]) for c in _chunks(big, [("r", "k")] * 3, None, 1)] == [1, 1, 1]


def test_frames_come_back_in_order_and_the_scene_is_scattered_once(client, monkeypatch):
    from shadelab.distributed import frames as fr
    sent = []
    real = fr.scatter_once
    monkeypatch.setattr(fr, "scatter_once", lambda c, v: sent.append(v) or real(c, v))
    s = make_scene()
    cams = [Camera(eye=(4 * np.sin(a), 0.5, 4 * np.cos(a))) for a in np.linspace(0, 1.5, 5)]
    jobs = sd.frames_along(s, cams, (W, H), "raytrace", samples=2)
    jobs.append(sd.Frame(s, (W, H), "raster", {"shading": "gouraud"}))
    out = sd.render_frames(jobs, client=client)
    assert len(sent) == 1                           # one scene, one scatter, six frames
    for cam, img in zip(cams, out[:5]):
        s2 = make_scene()
        s2.camera = cam
        assert same_image(img, raytrace.render(s2, W, H, samples=2))
    assert same_image(out[5], render(s, W, H, shading="gouraud"))
    assert len({img.color.tobytes() for img in out[:5]}) == 5      # the camera moved


def test_workers_write_the_frames_to_a_folder_or_an_fsspec_url(client, tmp_path):
    from PIL import Image as PILImage
    s = make_scene()
    jobs = [(s, (W, H), "raster", {"shading": sh}) for sh in ("flat", "phong")]
    local = sd.render_frames(jobs, client=client, out=tmp_path / "walk")
    url = sd.render_frames(jobs, client=client, out=f"file://{tmp_path}/url", name="f{:02d}.png")
    assert local == [str(tmp_path / "walk" / f"frame_{i:04d}.png") for i in range(2)]
    assert url == [f"file://{tmp_path}/url/f{i:02d}.png" for i in range(2)]
    for k, (sh, path) in enumerate(zip(("flat", "phong"), local)):
        want = render(s, W, H, shading=sh).to_uint8()
        assert np.array_equal(np.asarray(PILImage.open(path)), want)
        assert np.array_equal(np.asarray(PILImage.open(tmp_path / "url" / f"f{k:02d}.png")), want)


@pytest.mark.parametrize("per_task", [None, 1, 4])
def test_a_failing_frame_is_reported_and_the_others_complete(client, tmp_path, per_task):
    s = make_scene()
    jobs = [(s, (W, H), "raster", {}), (s, (W, H), "raster", {"max_depth": 4}),
            (str(tmp_path / "missing.toml"), (W, H), "raster", {}), (s, (W, H), "raytrace", {}),
            (s, (W, H), "raster", {"shading": "flat"})]
    out = sd.render_frames(jobs, client=client, frames_per_task=per_task)
    assert same_image(out[4], render(s, W, H, shading="flat"))
    out = out[:4]
    assert [type(o).__name__ for o in out] == ["Image", "FrameError", "FrameError", "Image"]
    assert out[1].index == 1 and "max_depth" in out[1].error and "TypeError" in out[1].error
    assert out[2].index == 2 and "missing.toml" in out[2].error
    assert same_image(out[3], raytrace.render(s, W, H))
    with pytest.raises(RuntimeError, match="2 of 5 frames failed"):
        sd.render_frames(jobs, client=client, errors="raise", frames_per_task=per_task)


def test_a_scene_file_is_read_on_the_workers(client):
    import shadelab
    path = os.path.join(ROOT, "examples", min(os.listdir(os.path.join(ROOT, "examples"))))
    if not path.endswith((".toml", ".json")):
        path = next(os.path.join(ROOT, "examples", f) for f in sorted(os.listdir(
            os.path.join(ROOT, "examples"))) if f.endswith(".toml"))
    img, = sd.render_frames([(path, (W, H), "raster", {})], client=client)
    assert same_image(img, render(shadelab.load_scene(path), W, H))


# ----------------------------------------------------------------------------- sweeps
def test_a_sweep_is_a_labelled_grid_of_the_single_process_frames(client):
    from shadelab.distributed.sweep import apply
    s = make_scene()
    params = {"material.k_s": [0.0, 0.8], "material.n": [5, 60], "shading": ["gouraud", "phong"]}
    sw = sd.sweep(s, params, W, H, client=client)
    assert sw.images.shape == (2, 2, 2, H, W, 3) and not sw.errors
    assert sw.dims == ("material.k_s", "material.n", "shading", "y", "x", "channel")
    for i, ks in enumerate(params["material.k_s"]):
        for j, n in enumerate(params["material.n"]):
            for k, sh in enumerate(params["shading"]):
                want = render(apply(s, {"material.k_s": ks, "material.n": n}), W, H,
                              shading=sh)
                assert sw.images[i, j, k].tobytes() == want.color.tobytes()
    # no specular reflection: the exponent changes nothing; with it, it does
    assert np.array_equal(sw.images[0, 0], sw.images[0, 1])
    assert not np.array_equal(sw.images[1, 0, 1], sw.images[1, 1, 1])
    # k_s scales the (white) highlight colour, n is the shininess; the scene is unchanged
    m = apply(s, {"material.k_s": 0.8, "material.n": 60}).objects[0].material
    assert m.specular == pytest.approx((0.8, 0.8, 0.8)) and m.shininess == 60
    assert s.objects[0].material.shininess == 20
    grid = sw.grid
    try:
        import xarray  # noqa: F401
        assert grid.dims == sw.dims and list(grid.coords["material.n"].values) == [5, 60]
    except ImportError:
        assert grid is sw.images and sw.coords["material.n"] == [5, 60]
    sheet = sw.sheet
    cap = 11 * 3 + 1               # 5 characters a line: "k_s=0", "n=5", "shadi" (cut)
    assert sheet.size == (2 * (W + 2), 4 * (H + cap + 2))
    # the first frame is pasted as it is under its caption
    from shadelab.image import to_uint8
    assert np.array_equal(np.asarray(sheet)[1 + cap:1 + cap + H, 1:1 + W],
                          to_uint8(sw.images[0, 0, 0]))
    from shadelab.display import Display, encode
    srgb = sw.contact_sheet(display=Display(transfer="srgb"))      # the display transform
    assert np.array_equal(np.asarray(srgb)[1 + cap:1 + cap + H, 1:1 + W],
                          to_uint8(encode(sw.images[0, 0, 0], Display(transfer="srgb"))))
    assert not np.array_equal(np.asarray(srgb), np.asarray(sheet))


def test_sweep_captions_wrap_between_values_and_are_cut_only_when_one_is_too_long():
    from shadelab.distributed.sweep import _wrap
    assert _wrap(["n=5", "shading=flat"], 15) == ["n=5", "shading=flat"]
    assert _wrap(["n=5", "shading=flat"], 16) == ["n=5 shading=flat"]
    assert _wrap(["k_s=0.8", "n=5", "m=1"], 7) == ["k_s=0.8", "n=5 m=1"]
    assert _wrap(["shading=gouraud"], 5) == ["shadi"]
    assert _wrap([], 5) == []


def test_sweep_paths_are_checked():
    from shadelab.distributed.sweep import apply
    s = make_scene()
    with pytest.raises(KeyError, match="material.k_q"):
        apply(s, {"material.k_q": 1})
    with pytest.raises(KeyError, match="no \\[3\\]"):
        apply(s, {"lights[3].position": (0, 0, 0)})
    t = apply(s, {"lights[0].position": (0, 5, 0), "camera.fov": 30})
    assert tuple(t.lights[0].position)[:3] == (0, 5, 0)
    assert t.camera.fov == 30 and s.camera.fov != 30


# ----------------------------------------------------------------------------- radiosity
@pytest.fixture(scope="module")
def patches():
    from shadelab.radiosity import subdivide, surfaces_from_scene
    from shadelab.scene.cornell import cornell_box
    return subdivide(surfaces_from_scene(cornell_box()), count=40)


@pytest.mark.parametrize("method, options", [("hemicube", {"resolution": 32}),
                                             ("raycast", {"rays": 256, "seed": 2})])
def test_form_factor_rows_on_the_workers_equal_one_machines(client, patches, method, options):
    from shadelab.radiosity import form_factors
    F = sd.form_factors(patches, method, client=client, block=7, **options)
    F0 = form_factors(patches, method, **options)
    assert F.shape == F0.shape == (len(patches), len(patches))
    assert np.abs(F - F0).max() <= 1e-9
    assert (F.sum(axis=1) <= 1.05).all() and F.sum(axis=1).mean() > 0.5   # a closed room


def test_a_solve_with_distributed_form_factors_is_one_machines(client):
    from shadelab.radiosity import solve
    from shadelab.scene.cornell import cornell_box
    opts = {"patches": 40, "form_factor": "hemicube", "ff_options": {"resolution": 32}}
    a = sd.solve(cornell_box(), client=client, **opts)
    b = solve(cornell_box(), **opts)
    assert np.abs(a.B - b.B).max() <= 1e-9 and np.abs(a.B).max() > 0


def test_progressive_shooting_in_batches_is_one_machines(client, patches):
    from shadelab.radiosity import form_factors
    from shadelab.radiosity.solvers import progressive
    ff = {"resolution": 32}
    F = form_factors(patches, "hemicube", **ff)
    A = patches.area
    ref = progressive(None, patches.rho, patches.emission, A, tol=1e-4,
                      column=lambda i: sd.radiosity.shooting_column(F[i], i, A))
    got = sd.progressive(patches, client=client, batch=5, ff_options=ff, tol=1e-4)
    assert got.iterations == ref.iterations > 5
    assert np.abs(got.B - ref.B).max() <= 1e-9 and np.abs(got.B_display - ref.B_display).max() <= 1e-9
    assert got.history[-1] <= 1e-4 * got.history[0]


def test_only_row_methods_go_to_the_cluster(client, patches):
    with pytest.raises(ValueError, match="hemicube"):
        sd.form_factors(patches, "point", client=client)
    with pytest.raises(TypeError, match="unknown options"):
        sd.form_factors(patches, "raycast", client=client, resolution=8)


# ----------------------------------------------------------------------------- GL programs
PROGRAMS = {
    "raises.py": """
        from OpenGL.GLUT import *
        from OpenGL.GL import *
        glutInit()
        glutInitWindowSize(32, 24)
        glutCreateWindow(b"x")
        raise RuntimeError("student bug")
        """,
    "hangs.py": """
        while True:
            pass
        """,
    "greedy.py": """
        hog = bytearray(64 * 1024 ** 3)
        """,
}


def test_a_batch_of_programs_reports_failures_and_hangs_and_goes_on(client, tmp_path):
    from shadelab.gl.run import run_program
    for name, text in PROGRAMS.items():
        (tmp_path / name).write_text(textwrap.dedent(text))
    good = os.path.join(ROOT, "tests", "gl", "programs", "redbook_hello.py")
    # the hanging one first: it holds one worker while the other runs the rest
    progs = [{"program": tmp_path / "hangs.py", "timeout": 6}, str(tmp_path / "raises.py"),
             {"program": good, "size": (20, 16)}, str(tmp_path / "greedy.py")]
    out = sd.run_programs(progs, client=client, frames=2, size=(W, H), timeout=300,
                          memory_mb=3000)
    assert [r.ok for r in out] == [False, False, True, False]
    assert "timed out after 6 s" in out[0].error and 6 <= out[0].seconds < 30
    assert "student bug" in out[1].error and "raises.py:7" in out[1].error
    assert "out of memory" in out[3].error and "3000 MB" in out[3].error
    want = run_program(good, frames=2, size=(20, 16))     # the spec's size over the batch's
    assert len(out[2].frames) == len(want) and out[2].frames[0].color.shape == (16, 20, 3)
    assert all(same_image(a, b) for a, b in zip(out[2].frames, want))


# ----------------------------------------------------------------------------- the CLI
def test_the_cli_renders_and_sweeps_on_a_running_scheduler(client, tmp_path, capsys):
    from PIL import Image as PILImage

    from shadelab.cli import main
    address = client.scheduler.address
    png = tmp_path / "rt.png"
    assert main(["render", "--method", "raytrace", "--size", f"{W}x{H}", "--tile", "16",
                 "--scheduler", address, "-o", str(png), "--quiet"]) == 0
    import shadelab
    want = raytrace.render(shadelab.default_scene(), W, H).to_uint8()
    assert np.array_equal(np.asarray(PILImage.open(png)), want)
    sheet = tmp_path / "sheet.png"
    assert main(["render", "--size", f"{W}x{H}", "--sweep", "material.n=5,50", "--sweep",
                 "shading=flat,phong", "--scheduler", address, "-o", str(sheet)]) == 0
    captured = capsys.readouterr()
    assert "dask: 2 workers" in captured.err and "dashboard" in captured.err
    assert "2 material.n x 2 shading" in captured.out
    assert PILImage.open(sheet).size == (2 * (W + 2), 2 * (H + 11 * 2 + 1 + 2))   # 2 caption lines


def test_the_cli_grades_a_batch(client, tmp_path, capsys):
    from shadelab.cli import main
    (tmp_path / "raises.py").write_text(textwrap.dedent(PROGRAMS["raises.py"]))
    good = os.path.join(ROOT, "tests", "gl", "programs", "redbook_hello.py")
    code = main(["gl-batch", good, str(tmp_path / "raises.py"), "--frames", "1", "--size",
                 f"{W}x{H}", "-o", str(tmp_path / "graded"), "--scheduler",
                 client.scheduler.address, "--quiet"])
    out = capsys.readouterr().out.splitlines()
    assert code == 1
    assert out[0].startswith("ok      1 frame") and out[0].endswith("redbook_hello.py")
    assert out[1].startswith("FAILED  ") and "student bug" in out[1]
    assert (tmp_path / "graded" / "0-redbook_hello" / "frame_0000.png").is_file()


# ----------------------------------------------------------------------------- reliability
def test_a_worker_killed_mid_job_loses_nothing(client):
    s = make_scene()
    opts = {"samples": 3, "seed": 1}
    healthy = sd.render_tiled(s, 96, 64, client=client, tile=8, **opts)
    pids = client.run(os.getpid)
    result, killed = {}, {}

    def job():
        try:
            result["image"] = sd.render_tiled(s, 96, 64, client=client, tile=8, **opts)
        except Exception as exc:  # noqa: BLE001 - reported by the assertion below
            result["error"] = exc
    t = threading.Thread(target=job)
    t.start()
    deadline = time.monotonic() + 60
    while not killed and time.monotonic() < deadline and t.is_alive():
        for addr, tasks in client.processing().items():
            if tasks and addr in pids:             # a worker holding tasks of the job
                os.kill(pids[addr], signal.SIGKILL)
                killed[addr] = len(tasks)
                break
        time.sleep(0.005)
    t.join(300)
    assert killed, "the job ended before a worker could be killed"
    assert not t.is_alive(), "the job did not end after the kill"
    assert "image" in result, f"the job failed: {result.get('error')!r}"
    assert same_image(result["image"], healthy)
    client.wait_for_workers(2, timeout=120)         # the nanny started a new one
    assert set(client.run(os.getpid).values()) != set(pids.values())


def test_the_cli_solves_and_walks_a_radiosity_scene_on_the_cluster(client, tmp_path):
    from PIL import Image as PILImage

    from shadelab.cli import main
    from shadelab.radiosity import solve
    from shadelab.radiosity.walk import walk_frames
    from shadelab.scene.cornell import cornell_box
    walk = tmp_path / "walk"
    assert main(["radiosity", "cornell", "--patches", "24", "--form-factor", "hemicube",
                 "--walk", str(walk), "--frames", "3", "--size", "32x32", "--quiet",
                 "--scheduler", client.scheduler.address]) == 0
    here = walk_frames(solve(cornell_box(), patches=24, form_factor="hemicube"), None, 3, 32, 32)
    for k in range(3):
        assert np.array_equal(np.asarray(PILImage.open(walk / f"frame_{k:04d}.png")), here[k])
