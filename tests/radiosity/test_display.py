"""Display, solutions, walkthroughs and the command line."""

import argparse

import numpy as np
import pytest

from shadelab.radiosity.cli import add_parser, run
from shadelab.radiosity.display import auto_exposure, draw, encode, vertex_radiosity
from shadelab.radiosity.patches import subdivide
from shadelab.radiosity.solution import Solution, solve
from shadelab.radiosity.walk import camera_path, load_path, walk_frames, write_walk
from shadelab.scene.camera import Camera
from shadelab.scene.cornell import cornell_box
from tests.radiosity.closed_forms import rect
from tests.radiosity.surfaces import surfaces_of


@pytest.fixture(scope="module")
def quad_patches():
    """A 2 x 1 strip of patches in z = 0 facing +z (a single surface)."""
    return subdivide(surfaces_of([rect((-1, -0.5, 0), (2, 0, 0), (0, 1, 0))]), max_size=1.0)


@pytest.fixture(scope="module")
def solution():
    return solve(cornell_box(), patches=150)


CAM = Camera(eye=(0, 0, 3), target=(0, 0, 0), fov=40.0)


def test_vertex_radiosity_is_the_area_weighted_mean(quad_patches):
    P = quad_patches
    assert len(P) == 2 and len(P.vertices) == 6
    B = np.array([[1.0, 1.0, 1.0], [3.0, 3.0, 3.0]])
    V = vertex_radiosity(P, B)
    shared = np.intersect1d(P.corners[0], P.corners[1])
    assert len(shared) == 2
    np.testing.assert_allclose(V[shared], 2.0)
    only0 = np.setdiff1d(P.corners[0], shared)
    np.testing.assert_allclose(V[only0], 1.0)
    np.testing.assert_allclose(vertex_radiosity(P, np.full((2, 3), 0.7)), 0.7)


def test_draw_flat_and_gouraud(quad_patches):
    P = quad_patches
    B = np.array([[0.2, 0.2, 0.2], [0.8, 0.8, 0.8]])
    flat = draw(P, B, CAM, 96, 96, "flat", exposure=1.0, transfer="linear")
    gour = draw(P, B, CAM, 96, 96, "gouraud", exposure=1.0, transfer="linear")
    row = 48
    cov = flat.coverage[row]
    xs = np.flatnonzero(cov)
    left, right = flat.color[row, xs[2]], flat.color[row, xs[-3]]
    # flat: each patch its own value (patch 0 spans x < 0: the image's left)
    np.testing.assert_allclose(left, 0.2, atol=1e-6)
    np.testing.assert_allclose(right, 0.8, atol=1e-6)
    # gouraud: from 0.2 at the left edge through 0.5 in the middle to 0.8
    g = gour.color[row, xs, 0]
    assert g[0] == pytest.approx(0.2, abs=0.02) and g[-1] == pytest.approx(0.8, abs=0.02)
    assert g[len(g) // 2] == pytest.approx(0.5, abs=0.02)
    assert np.all(np.diff(g) >= -1e-6)
    # background and sRGB encoding
    assert not flat.coverage[0, 0] and np.all(flat.color[0, 0] == 0)
    srgb = draw(P, B, CAM, 96, 96, "flat", exposure=1.0)
    np.testing.assert_allclose(srgb.encoded()[row, xs[2]], encode(0.2), atol=1e-6)
    with pytest.raises(ValueError, match="shading"):
        draw(P, B, CAM, 8, 8, "phong")


def test_auto_exposure(quad_patches):
    B = np.array([[0.5, 0.1, 0.1], [0.5, 0.2, 0.1]])
    assert auto_exposure(quad_patches, B, key=1.0) == pytest.approx(2.0)
    assert auto_exposure(quad_patches, np.zeros((2, 3))) == 1.0


def test_solution_renders_from_any_camera_and_round_trips(solution, tmp_path):
    img = solution.render(width=64, height=64)
    assert img.color.shape == (64, 64, 3) and img.coverage.mean() > 0.9
    other = Camera(eye=(278, 300, 100), target=(278, 200, 500), fov=60)
    img2 = solution.render(other, 48, 32, shading="flat")
    assert img2.color.shape == (32, 48, 3)
    f = tmp_path / "sol.npz"
    solution.save(f)
    back = Solution.load(f)
    np.testing.assert_array_equal(back.B, solution.B)
    np.testing.assert_array_equal(back.patches.verts, solution.patches.verts)
    np.testing.assert_array_equal(back.patches.corners, solution.patches.corners)
    assert back.exposure == solution.exposure and back.camera == solution.camera
    assert back.info["solver"] == "gauss_seidel"
    np.testing.assert_array_equal(back.render(width=64, height=64).color, img.color)
    assert [s.name for s in back.patches.surfaces] == [s.name for s in solution.patches.surfaces]
    np.savez(tmp_path / "bad.npz", meta=np.array('{"format": "other"}'))
    with pytest.raises(ValueError, match="not a shadelab radiosity"):
        Solution.load(tmp_path / "bad.npz")


def test_solve_options(solution):
    assert solution.info["patches"] == len(solution) and len(solution) > 100
    red = solution.surface_mean("left_wall_red")
    assert red[0] > 3 * red[1]
    one = solve(cornell_box(), patches=150, solver="jacobi", rounds=1)
    assert one.info["iterations"] == 1
    hr = solve(cornell_box(), patches=300, solver="hierarchical")
    assert hr.info["links"] > 0 and len(hr) >= 300
    with pytest.raises(ValueError, match="solver"):
        solve(cornell_box(), solver="magic")
    with pytest.raises(ValueError, match="form factors"):
        solve(cornell_box(), form_factor="guess")


def test_point_lights_light_a_radiosity_scene():
    """A room lit only by a point light: its light enters as the first bounce
    (the lighting module's diffuse term, with a shadow ray)."""
    from shadelab.scene.lights import PointLight
    scene = cornell_box()
    scene.objects = [o for o in scene.objects if o.name != "light"]
    scene.lights = [PointLight(position=(278, 500, 280), intensity=1.0)]
    sol = solve(scene, patches=150)
    floor = sol.surface_mean("floor")
    assert floor.max() > 0.3
    from shadelab.radiosity.direct import direct_light
    from shadelab.radiosity.visibility import Occluders
    P = sol.patches
    d = direct_light(P, scene.lights, Occluders.from_surfaces(P.surfaces))
    f = np.flatnonzero(P.surface_mask("floor"))
    lit = f[d[f, 0] > 0][0]
    L = np.array([278, 500, 280.0]) - P.centroid[lit]
    cos = L[1] / np.linalg.norm(L)
    assert d[lit, 0] == pytest.approx(P.rho[lit, 0] * cos, rel=1e-4)
    assert (d[f, 0] == 0).any()                    # shadows of the blocks


def test_camera_path_and_walk(solution, tmp_path):
    keys = [{"eye": [0, 0, 5], "target": [0, 0, 0]}, {"eye": [5, 0, 5], "target": [0, 0, 0]},
            {"eye": [5, 0, 0], "target": [1, 0, 0]}]
    cams = camera_path(keys, 9)
    assert cams[0].eye == (0, 0, 5) and cams[-1].eye == (5, 0, 0) and cams[4].eye == (5, 0, 5)
    with pytest.raises(ValueError):
        camera_path([], 3)
    frames = write_walk(solution, tmp_path / "frames", frames=3, width=32, height=32)
    assert len(frames) == 3 and all((tmp_path / "frames" / f"frame_000{k}.png").exists()
                                    for k in range(3))
    seen = []
    gif = write_walk(solution, tmp_path / "walk.gif", frames=4, width=32, height=32,
                     progress=lambda done, total: seen.append((done, total)))
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]
    from PIL import Image, ImageSequence
    with Image.open(gif[0]) as im:                 # Pillow wrote it, Pillow reads it back
        assert im.format == "GIF" and im.size == (32, 32) and im.n_frames == 4
        assert im.info["loop"] == 0 and abs(im.info["duration"] - 1000 / 12) < 10   # 1/100 s
        first = np.asarray(next(iter(ImageSequence.Iterator(im))).convert("RGB"), float)
    direct = walk_frames(solution, frames=4, width=32, height=32)[0].astype(float)
    assert np.abs(first - direct).mean() < 8           # the palette quantizes, little else
    p = tmp_path / "path.json"
    p.write_text('{"keyframes": [{"eye": [1, 2, 3], "target": [0, 0, 0]}]}')
    assert load_path(p)[0]["eye"] == [1, 2, 3]
    p.write_text('[{"eye": [1, 2, 3]}]')
    with pytest.raises(ValueError, match="keyframes"):
        load_path(p)


def _parse(argv):
    parser = argparse.ArgumentParser(prog="shadelab")
    add_parser(parser.add_subparsers(dest="command"))
    return parser.parse_args(argv)


def test_cli(tmp_path, capsys):
    out, sol = tmp_path / "box.png", tmp_path / "box.npz"
    args = _parse(["radiosity", "cornell", "--patches", "120", "-o", str(out), "--size", "48x40",
                   "--save", str(sol), "--quiet"])
    assert run(args) == 0
    from PIL import Image
    assert Image.open(out).size == (48, 40) and sol.exists()
    walk = tmp_path / "walk.gif"
    assert run(_parse(["radiosity", "--load", str(sol), "--walk", str(walk), "--frames", "3",
                       "--size", "32x32", "--shading", "flat"])) == 0
    assert walk.exists()
    text = capsys.readouterr().out
    assert "loaded" in text and "wrote" in text
    first = tmp_path / "first.png"
    assert run(_parse(["radiosity", "cornell", "--solver", "jacobi", "--rounds", "1",
                       "--patches", "100", "-o", str(first), "--size", "32x32", "--quiet"])) == 0
    assert first.exists()
    with pytest.raises(SystemExit):
        _parse(["radiosity", "--solver", "nope"])


def test_cli_is_wired_into_shadelab():
    from shadelab.cli import build_parser
    args = build_parser().parse_args(["radiosity", "cornell", "--patches", "50"])
    assert args.command == "radiosity" and args.patches == 50


def test_gallery_figures(tmp_path):
    from PIL import Image

    from shadelab.figures import Options, select, write_figures
    figs = write_figures(tmp_path, select(["radiosity"]), Options(size=(96, 96), quick=True),
                         progress=False)
    names = [p.name for _, p, _ in figs]
    assert names == ["radiosity_cornell_flat.png", "radiosity_cornell_gouraud.png",
                     "radiosity_rounds.png", "radiosity_local_vs_global.png",
                     "radiosity_walkthrough.gif"]
    for _, path, caption in figs:
        assert path.stat().st_size > 0 and len(caption) > 40 and "{" not in caption
    flat = np.asarray(Image.open(tmp_path / "radiosity_cornell_flat.png"))
    assert flat.shape == (96, 96, 3) and flat.mean() > 20
    strip = Image.open(tmp_path / "radiosity_rounds.png")
    assert strip.width > 3 * 96


def test_mp4_goes_through_imageio_with_its_ffmpeg_plugin(tmp_path, monkeypatch):
    import importlib.util
    import sys
    import types

    from shadelab.radiosity.walk import check_output, write_frames
    real = importlib.util.find_spec
    calls = []
    fake = types.ModuleType("imageio.v3")
    fake.imwrite = lambda path, frames, **kw: calls.append((path, frames.shape, kw))
    package = types.ModuleType("imageio")
    package.v3 = fake
    monkeypatch.setitem(sys.modules, "imageio", package)
    monkeypatch.setitem(sys.modules, "imageio.v3", fake)
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: object()
                        if name in ("imageio", "imageio_ffmpeg") else real(name, *a))
    frames = np.zeros((5, 8, 10, 3), np.uint8)
    assert write_frames(frames, tmp_path / "w.mp4", fps=24) == [str(tmp_path / "w.mp4")]
    assert calls == [(str(tmp_path / "w.mp4"), (5, 8, 10, 3), {"fps": 24, "codec": "libx264"})]
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None
                        if name == "imageio_ffmpeg" else object())
    with pytest.raises(ValueError, match="pip install imageio imageio-ffmpeg"):
        check_output("walk.MP4")
    check_output("walk.gif")                                # needs nothing more
