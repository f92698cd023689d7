"""The NumPy raster path (``raster/numpy_path.py``) against the kernels' picture of the
same scene, and its stages against the kernels' twins."""

import dataclasses
import os
import subprocess
import sys

import numpy as np
import pytest

import shadelab
from shadelab.raster import numpy_path
from shadelab.raster.scene import render as kernel_render
from shadelab.scene import DepthCue, Fog, LightModel, Material

W, H = 320, 240


def agreement(a, b):
    """(identical, within 1/255, within 2/255, coverage difference): fractions of the
    pixels of two images' 8-bit colours (as PNG writes them)."""
    qa = np.rint(np.clip(a.color, 0, 1) * 255).astype(int)
    qb = np.rint(np.clip(b.color, 0, 1) * 255).astype(int)
    d = np.abs(qa - qb).max(axis=2)
    return (float(np.mean(d == 0)), float(np.mean(d <= 1)), float(np.mean(d <= 2)),
            float(np.mean(a.coverage != b.coverage)))


def _check(scene, shading, **opts):
    a = numpy_path.render(scene, W, H, shading, **opts)
    b = kernel_render(scene, W, H, shading, **opts)
    same, one, two, cov = agreement(a, b)
    print(f"{shading} {opts}: identical {same:.4%}, within 1/255 {one:.4%}, "
          f"within 2/255 {two:.4%}, coverage differs {cov:.4%}")
    assert a.info["engine"] == "numpy"
    assert two >= 0.99 and cov <= 0.005
    assert a.coverage.mean() > 0.2                       # a picture, not the background
    return a, b


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_default_scene_agrees_with_the_kernels(shading):
    # the default scene has a directional, a point light with attenuation and a smooth
    # spot light; its floor crosses the near plane (clipped)
    a, b = _check(shadelab.default_scene(), shading)
    np.testing.assert_array_equal(a.depth[a.coverage], b.depth[a.coverage])


def _foggy(atmosphere, **light_model):
    scene = shadelab.default_scene()
    scene.atmosphere = atmosphere
    scene.light_model = dataclasses.replace(scene.light_model, **light_model)
    return scene


@pytest.mark.parametrize("shading, scene, opts", [
    ("phong", _foggy(Fog("exp2", color=(0.5, 0.5, 0.6), density=0.12)), {}),
    ("gouraud", _foggy(Fog("linear", color=(0.6, 0.6, 0.7), start=3.0, end=12.0,
                           distance="radial"), separate_specular=True), {}),
    ("flat", _foggy(DepthCue(front=4.0, back=10.0, color=(0.2, 0.1, 0.0))),
     {"flat_mode": "provoking"}),
    ("phong", _foggy(Fog("exp", density=0.05), two_sided=True, local_viewer=False),
     {"cull": "front"}),
    ("gouraud", _foggy(None), {"perspective_correct": False, "cull": "back"}),
])
def test_spot_light_fog_and_options_agree_with_the_kernels(shading, scene, opts):
    _check(scene, shading, **opts)


def test_two_sided_lighting_of_back_faces_agrees():
    scene = shadelab.default_scene()
    scene.light_model = LightModel(ambient=(0.2, 0.2, 0.2), two_sided=True)
    for o in scene.objects:                # the back material shows where back faces do
        o.back_material = Material(diffuse=(0.9, 0.1, 0.1), name="back")
    for shading in ("flat", "gouraud", "phong"):
        _check(scene, shading, cull="none")


@pytest.mark.parametrize("mode", ["ambient_and_diffuse", "specular"])
def test_vertex_colours_under_colour_material_agree(mode, rng):
    scene = shadelab.default_scene()
    for o in scene.objects:
        o.mesh = dataclasses.replace(o.mesh, colors=rng.random((len(o.mesh.vertices), 3)))
        o.material = dataclasses.replace(o.material, color_material=mode)
    assert numpy_path.unsupported(scene) is None
    for shading in ("flat", "gouraud", "phong"):
        _check(scene, shading)
    scene.objects[0].material = dataclasses.replace(scene.objects[0].material,
                                                    color_material="emission")
    assert "colour-material" in numpy_path.unsupported(scene)


def test_an_empty_scene_is_its_background():
    scene = shadelab.Scene(camera=shadelab.default_scene().camera, background=(0.1, 0.2, 0.3))
    a = numpy_path.render(scene, 32, 24)
    b = kernel_render(scene, 32, 24)
    assert not a.coverage.any() and not b.coverage.any()
    np.testing.assert_array_equal(a.color, b.color)


def test_rasterizer_follows_the_readable_reference(rng):
    from shadelab.raster.readable import rasterize_reference
    w, h, m = 61, 47, 40
    clip = np.empty((3 * m, 4))
    clip[:, :2] = rng.uniform(-1.2, 1.2, (3 * m, 2))
    clip[:, 2] = np.repeat(rng.permutation(m) / m * 1.6 - 0.8, 3)    # distinct depths
    clip[:, 3] = 1.0
    faces = np.arange(3 * m).reshape(m, 3)
    X, Y, Z = numpy_path._window(clip, w, h)
    bbox, facing = numpy_path._setup(faces, X, Y, Z, w, h, 0)
    tri = np.full(w * h, -1, np.int32)
    depth = np.ones(w * h, np.float32)
    numpy_path._rasterize(faces, X, Y, Z, bbox, facing, w, h, tri, depth)
    ref_tri, ref_depth = rasterize_reference(clip, faces, w, h)
    np.testing.assert_array_equal(tri.reshape(h, w), ref_tri)
    np.testing.assert_allclose(depth.reshape(h, w), ref_depth, atol=1e-7)


def test_shared_edges_neither_overlap_nor_leave_gaps():
    # a fan of thin triangles around a centre: every covered pixel counted once
    w = h = 64
    k = 37
    ang = np.linspace(0, 2 * np.pi, k + 1)
    ring = np.stack([0.9 * np.cos(ang), 0.9 * np.sin(ang)], axis=1)
    clip = np.zeros((k + 2, 4))
    clip[1:, :2] = ring
    clip[:, 3] = 1.0
    faces = np.array([[0, i + 1, i + 2] for i in range(k)])
    X, Y, Z = numpy_path._window(clip, w, h)
    bbox, facing = numpy_path._setup(faces, X, Y, Z, w, h, 0)
    tri = np.full(w * h, -1, np.int32)
    numpy_path._rasterize(faces, X, Y, Z, bbox, facing, w, h, tri, np.ones(w * h, np.float32))
    from shadelab.raster.readable import rasterize_reference
    ref_tri, _ = rasterize_reference(clip, faces, w, h)
    np.testing.assert_array_equal(tri.reshape(h, w), ref_tri)


def test_transform_and_clip_classification_match_the_kernels(rng):
    from shadelab.raster.clip import _classify, _planes, classify_reference
    from shadelab.raster.transform import affine_points
    m = rng.normal(size=(4, 4))
    p = rng.normal(size=(500, 3)) * 10
    np.testing.assert_array_equal(numpy_path._affine(m, p, 4), affine_points(m, p, 4))
    clip = rng.normal(size=(300, 4)) * [1, 1, 1, 0.5] + [0, 0, 0, 0.4]
    clip[::17] = np.nan
    faces = rng.integers(0, 300, (400, 3))
    faces[5] = (0, 1, 300)                                    # a missing vertex
    planes = _planes(64, 48, rng.normal(size=(2, 4)))
    status = np.empty(len(faces), np.int8)
    _classify(clip, faces, planes, status)
    np.testing.assert_array_equal(classify_reference(clip, faces, planes), status)


def test_what_it_does_not_draw_is_refused_by_name():
    scene = shadelab.default_scene()
    assert numpy_path.unsupported(scene) is None
    assert "shadow" in numpy_path.unsupported(scene, shadows=True)
    assert "supersampling" in numpy_path.unsupported(scene, samples=4)
    with pytest.raises(NotImplementedError, match="shadow maps"):
        numpy_path.render(scene, 32, 24, shadows=True)
    scene.objects[0].material = dataclasses.replace(scene.objects[0].material, alpha=0.5)
    assert "transparent" in numpy_path.unsupported(scene)
    with pytest.raises(ValueError, match="shading"):
        numpy_path.render(shadelab.default_scene(), 32, 24, "toon")
    with pytest.raises(ValueError, match="size"):
        numpy_path.render(shadelab.default_scene(), 0, 24)


def test_render_engine_option_chooses_the_path():
    scene = shadelab.default_scene()
    a = shadelab.render(scene, 64, 48, engine="numpy")
    b = shadelab.render(scene, 64, 48, engine="kernels")
    assert a.info["engine"] == "numpy" and b.info["engine"] == "kernels"
    assert agreement(a, b)[2] >= 0.99
    with pytest.raises(ValueError, match="engine"):
        shadelab.render(scene, 64, 48, engine="gpu")


def test_an_empty_cache_compiles_no_kernel(tmp_path):
    # a fresh kernel cache: every kernel call would compile, and none may
    code = ("import shadelab\n"
            "from shadelab.warmup import CompileProgress\n"
            "p = CompileProgress(report=lambda line: None)\n"
            "with p:\n"
            "    im = shadelab.render(shadelab.default_scene(), 80, 60, engine='numpy')\n"
            "    im.save(r'%s')\n"
            "print(p.done, im.coverage.mean())\n" % (tmp_path / "x.png"))
    env = dict(os.environ, SHADELAB_CACHE_DIR=str(tmp_path / "cache"))
    env.pop("NUMBA_CACHE_DIR", None)
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=False, timeout=300)
    assert out.returncode == 0, out.stderr
    done, covered = out.stdout.split()
    assert int(done) == 0 and float(covered) > 0.3
    assert (tmp_path / "x.png").exists()
