"""The work budget and the reproducers of inputs that used to hang or run without end:
each must now be refused (or finish) within seconds, with an error naming the key."""

import os
import subprocess
import sys
import threading

import numpy as np
import pytest

import shadelab
from shadelab import budget
from shadelab.budget import BudgetError


def _within(seconds, fn, *args, **kw):
    """fn(*args, **kw), failing the test if it takes longer than ``seconds``."""
    out = {}

    def run():
        try:
            out["value"] = fn(*args, **kw)
        except BaseException as e:          # noqa: BLE001 - handed to the test
            out["error"] = e
    t = threading.Thread(target=run, daemon=True)
    t.start()
    t.join(seconds)
    assert not t.is_alive(), f"{fn.__name__} still running after {seconds} s"
    if "error" in out:
        raise out["error"]
    return out.get("value")


def test_check_names_the_key_and_the_limit():
    with pytest.raises(BudgetError, match=r"samples: 65536 is over the limit of 64 .*LIMITS\['samples'\]"):
        budget.check("samples", 65536)
    for bad in (float("nan"), float("inf"), 10 ** 400):
        with pytest.raises(BudgetError):
            budget.check("triangles", bad)
    budget.check("triangles", 10)


def test_icosphere_subdivisions_14_is_refused_before_building():
    from shadelab.scene.primitives import icosphere, uv_sphere
    with pytest.raises(BudgetError, match=r"icosphere: triangles \(20 x 4\^14"):
        _within(5, icosphere, subdivisions=14)
    with pytest.raises(BudgetError, match="uv_sphere"):
        _within(5, uv_sphere, segments=10 ** 6, rings=10 ** 6)
    assert len(icosphere(subdivisions=3).faces) == 20 * 4 ** 3


@pytest.mark.parametrize("samples", [65536, 10 ** 6, 2 ** 62, 3037000500])
def test_ray_tracer_samples_over_budget(samples, tmp_path):
    """Used to run without end, or (2^62, 3037000500) overflow into an all-white or
    all-black PNG with exit 0."""
    from shadelab.cli import main
    assert main(["render", "--method", "raytrace", "--samples", str(samples), "--size", "8x6",
                 "-o", str(tmp_path / "x.png")]) == 2
    assert not (tmp_path / "x.png").exists()


def test_radiosity_patch_counts_over_budget():
    from shadelab.radiosity.patches import subdivide, surfaces_from_scene
    from shadelab.radiosity.solution import form_factors
    from shadelab.scene.cornell import cornell_box
    surf = surfaces_from_scene(cornell_box())
    with pytest.raises(BudgetError, match="patches"):
        _within(5, subdivide, surf, count=10 ** 7)
    with pytest.raises(BudgetError, match="max_size"):
        _within(5, subdivide, surf, max_size=0.01)        # millimetres: 10^10 patches
    P = subdivide(surf, count=100)

    class Big:                                             # only its length is asked
        def __len__(self):
            return budget.LIMITS["dense_patches"] + 1
    with pytest.raises(BudgetError, match="hierarchical"):
        form_factors(Big())
    assert form_factors(P).shape == (len(P), len(P))


def test_display_lists_of_any_range_answer_at_once():
    import shadelab.gl as gl
    gl.Context(8, 8)                                        # made current
    if True:
        first = gl.glGenLists(3)
        assert first == 1 and gl.glIsList(2)
        _within(5, gl.glDeleteLists, 1, 10 ** 12)          # used to loop 10^12 times
        assert not gl.glIsList(1) and not gl.glIsList(3)
        assert gl.glGetError() == gl.GL_NO_ERROR
        assert _within(5, gl.glGenLists, 10 ** 9) == 0      # used to exhaust memory
        assert gl.glGetError() == gl.GL_OUT_OF_MEMORY
        a = gl.glGenLists(2)
        gl.glDeleteLists(a, 1)
        assert gl.glGenLists(1) == a                        # the first free name again
        assert gl.glGenLists(2) == a + 2


def test_lateral_inhibition_of_a_huge_surround_finishes():
    from scipy.ndimage import gaussian_filter

    from shadelab.color.perception import _blur, lateral_inhibition
    rng = np.random.default_rng(0)
    im = rng.random((30, 40))
    for sigma in (20.0, 300.0):                             # wider than the image
        np.testing.assert_allclose(_blur(im, sigma, (0, 1)),
                                   gaussian_filter(im, sigma, mode="nearest"), atol=1e-12)
    out = _within(10, lateral_inhibition, im, sigma_surround=1e6)
    assert np.all(np.isfinite(out))
    with pytest.raises(ValueError, match="sigma"):
        lateral_inhibition(im, sigma_surround=float("inf"))


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_a_fifo_as_scene_or_mesh_file_is_refused(tmp_path):
    """Reading a FIFO blocks for ever; run in a child so that a regression fails
    instead of hanging the suite."""
    fifo = tmp_path / "scene.toml"
    os.mkfifo(fifo)
    mesh = tmp_path / "model.obj"
    os.mkfifo(mesh)
    for name in (fifo, mesh):
        r = subprocess.run([sys.executable, "-m", "shadelab", "render", str(name), "-o",
                            str(tmp_path / "x.png")], capture_output=True, text=True, timeout=120)
        assert r.returncode == 2, r.stderr
        assert "not a regular file" in r.stderr and name.name in r.stderr


def test_scene_file_that_is_not_utf8_names_the_file(tmp_path):
    from shadelab import load_scene
    from shadelab.scene.files import SceneError
    p = tmp_path / "bad.toml"
    p.write_bytes(b'[camera]\nname = "caf\xe9"\n')
    with pytest.raises(SceneError, match="bad.toml: not UTF-8"):
        load_scene(p)


def _bad_calls():
    import json

    from shadelab import color as C
    from shadelab import default_scene, render
    from shadelab.radiosity.solution import solve
    from shadelab.scene.camera import Camera
    from shadelab.scene.cornell import cornell_box
    from shadelab.scene.files import loads_scene
    deep = "[" * 100_000 + "]" * 100_000
    big_face = json.dumps({"objects": [{"mesh": {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                                                 "faces": [[0, 1, 2 ** 63]]}}]})
    nan = float("nan")
    return {
        "threshold": lambda: render(default_scene(), 8, 6, method="raytrace", threshold=nan),
        "epsilon": lambda: render(default_scene(), 8, 6, method="raytrace", epsilon=-1.0),
        "rounds": lambda: solve(cornell_box(), patches=50, solver="jacobi", rounds=-1),
        "tol": lambda: solve(cornell_box(), patches=50, tol=nan),
        "ortho_height": lambda: Camera(projection="orthographic", ortho_height=0),
        "wavelength_grid": lambda: C.wavelength_grid(360, 830, 0),
        "wavelengths": lambda: C.wavelength_grid(360, 830, 1e-9),
        "nested": lambda: loads_scene('{"objects": ' + deep + "}", "json"),
        "an index": lambda: loads_scene(big_face, "json"),
    }


@pytest.mark.parametrize("key", list(_bad_calls()))
def test_bad_numbers_are_one_clear_value_error(key):
    """Each used to be accepted (NaN threshold, negative rounds), or to raise
    ZeroDivisionError, MemoryError, RecursionError or OverflowError."""
    with pytest.raises(ValueError, match=key):
        _within(60, _bad_calls()[key])


def test_orthographic_height_set_after_construction_is_checked():
    from shadelab.scene.camera import Camera
    cam = Camera(projection="orthographic")
    cam.ortho_height = 0
    with pytest.raises(ValueError, match="ortho_height"):
        cam.projection_matrix(1.0)


def test_crafted_radiosity_files_name_the_file(tmp_path):
    from shadelab.radiosity.solution import Solution
    cases = {"nometa.npz": {"foo": np.zeros(3)},
             "badmeta.npz": {"meta": np.array('{"format": "shadelab.radiosity", "surfaces": 3}')},
             "notjson.npz": {"meta": np.array("{")}}
    for name, arrays in cases.items():
        np.savez(tmp_path / name, **arrays)
        with pytest.raises(ValueError, match=f"{name}: not a shadelab radiosity solution"):
            Solution.load(tmp_path / name)
    (tmp_path / "junk.npz").write_bytes(b"PK\x03\x04 not a zip")
    with pytest.raises(ValueError, match="junk.npz"):
        Solution.load(tmp_path / "junk.npz")


@pytest.mark.parametrize("ext,data", [
    ("off", b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n# caf\xe9\n"),
    ("stl", b"solid caf\xe9\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
            b"vertex 0 1 0\nendloop\nendfacet\nendsolid\n")])
def test_text_mesh_files_with_a_non_utf8_byte_load(tmp_path, ext, data):
    """They failed with "No module named 'charset_normalizer'" (not a dependency)."""
    from shadelab.scene.io import load_mesh
    path = tmp_path / f"tri.{ext}"
    path.write_bytes(data)
    (mesh, _), = load_mesh(path)
    assert len(mesh.faces) == 1


def test_a_scene_number_past_the_magnitude_budget_is_refused_by_name():
    """1e308 as a colour or 1e30 as a light position overflowed float32 lighting
    to NaN pixels (found by tests/fuzz)."""
    import json

    from shadelab.scene.files import SceneError, loads_scene, scene_to_dict
    doc = scene_to_dict(shadelab.default_scene())
    doc["lights"][1]["position"][0] = 1e30
    with pytest.raises(SceneError, match=r"lights\[1\]\.position\[0\].*magnitude"):
        loads_scene(json.dumps(doc), "json")
    doc["lights"][1]["position"][0] = 1e12               # at the limit: drawn, finite
    img = shadelab.render(loads_scene(json.dumps(doc), "json"), 8, 6)
    assert np.isfinite(img.color).all()


def test_a_vertex_only_degenerate_faces_use_still_gets_a_unit_normal(tmp_path):
    from shadelab.scene.io import load_mesh
    path = tmp_path / "mixed.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nvn 0 0 1\n"
                    "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\nf 5//1 5//1 5//1\n")
    for mesh, _ in load_mesh(path):
        if mesh.normals is not None:
            np.testing.assert_allclose(np.linalg.norm(mesh.normals, axis=1), 1.0, atol=1e-6)
