"""The command line: render and gallery, as a user runs them."""

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from shadelab.cli import main


def test_render_default_scene(tmp_path):
    out = tmp_path / "x.png"
    assert main(["render", "-o", str(out), "--size", "64x48"]) == 0
    img = np.asarray(Image.open(out))
    assert img.shape == (48, 64, 3) and img.std() > 5


@pytest.mark.parametrize("opts", [["--shading", "flat"], ["--shading", "gouraud", "--specular", "phong"],
                                  ["--affine", "--cull", "back"], ["--flat-mode", "provoking", "--shading", "flat"]])
def test_render_options(tmp_path, opts):
    out = tmp_path / "x.png"
    assert main(["render", "examples/spotlight.toml", "-o", str(out), "--size", "40x30", *opts]) == 0
    assert out.exists()


def test_render_errors_name_the_problem(tmp_path, capsys):
    assert main(["render", str(tmp_path / "missing.toml"), "-o", str(tmp_path / "x.png")]) == 2
    assert "missing.toml" in capsys.readouterr().err
    bad = tmp_path / "bad.toml"
    bad.write_text("[[lights]]\ntype = 'spot'\ncutoff = 120\n")
    assert main(["render", str(bad), "-o", str(tmp_path / "x.png")]) == 2
    err = capsys.readouterr().err
    assert "bad.toml" in err and "lights[0].cutoff" in err
    with pytest.raises(SystemExit):
        main(["render", "--size", "huge"])


def test_gallery_writes_pictures_and_index(tmp_path):
    assert main(["gallery", str(tmp_path), "--only", "shading_models", "terms", "--size", "80x60"]) == 0
    assert (tmp_path / "shading_models.png").exists() and (tmp_path / "terms.png").exists()
    html = (tmp_path / "index.html").read_text()
    assert "shading_models.png" in html and "Gouraud" in html


def test_console_script_entry_point():
    r = subprocess.run([sys.executable, "-m", "shadelab.cli", "--version"], capture_output=True,
                       text=True, check=False)
    assert r.returncode == 0 and "shadelab" in r.stdout


def test_gallery_unknown_name_is_an_error_listing_the_names(tmp_path, capsys):
    assert main(["gallery", str(tmp_path), "--only", "nosuch"]) == 2
    err = capsys.readouterr().err
    assert "'nosuch'" in err and "shading_models" in err and "radiosity" in err


def test_every_subcommand_has_help(capsys):
    from shadelab.cli import COMMANDS
    for command in COMMANDS:
        with pytest.raises(SystemExit) as exit:
            main([command.name, "--help"])
        assert exit.value.code == 0
        assert f"usage: shadelab {command.name}" in capsys.readouterr().out


@pytest.mark.parametrize("command", [["render"], ["radiosity", "cornell"]])
@pytest.mark.parametrize("name", ["out.xyz", "out"])      # .hdr, .pfm, .exr: tests/test_display.py
def test_an_unwritable_output_is_refused_before_the_work(tmp_path, capsys, monkeypatch, command,
                                                         name):
    import shadelab
    from shadelab.radiosity import solution

    def no_work(*a, **k):
        raise AssertionError("the work ran before the output name was checked")
    monkeypatch.setattr(shadelab, "render", no_work)
    monkeypatch.setattr(solution, "solve", no_work)
    assert main([*command, "-o", str(tmp_path / name)]) == 2
    err = capsys.readouterr().err
    assert name in err and ".png" in err


def test_render_a_mesh_file_by_itself(tmp_path, capsys):
    from shadelab.scene.io import save_obj, scene_for_mesh
    from shadelab.scene.primitives import uv_sphere
    from shadelab.scene import Material
    obj = tmp_path / "ball.obj"
    save_obj(obj, [(uv_sphere(3.0, 24, 12), Material.from_coefficients((0.9, 0.4, 0.1)))])
    scene = scene_for_mesh(obj)
    target = np.asarray(scene.camera.target)
    assert np.linalg.norm(target) < 1e-6                  # looks at the mesh's centre
    out = tmp_path / "ball.png"
    assert main(["render", str(obj), "-o", str(out), "--size", "64x48"]) == 0
    img = np.asarray(Image.open(out)).astype(float)
    lit = (img.sum(axis=2) > 30).mean()
    assert 0.2 < lit < 0.9                                # framed: neither lost nor cropped
    assert img[..., 0].mean() > img[..., 2].mean()        # its MTL colour, not grey
    assert main(["render", str(tmp_path / "missing.ply"), "-o", str(out)]) == 2
    assert "missing.ply" in capsys.readouterr().err


def test_render_a_textured_obj_by_itself(tmp_path, monkeypatch):
    """An OBJ whose MTL names a map_Kd image (left half red, right half green),
    rendered from its own folder: the quad shows the texture, the right way round."""
    texels = np.zeros((8, 16, 3), np.uint8)
    texels[:, :8, 0] = texels[:, 8:, 1] = 255
    Image.fromarray(texels).save(tmp_path / "halves.png")
    (tmp_path / "quad.mtl").write_text("newmtl m\nKd 1 1 1\nmap_Kd halves.png\n")
    (tmp_path / "quad.obj").write_text(
        "mtllib quad.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl m\nf 1/1 2/2 3/3 4/4\n")
    monkeypatch.chdir(tmp_path)
    assert main(["render", "quad.obj", "-o", "quad.png", "--size", "80x60", "--quiet"]) == 0
    img = np.asarray(Image.open(tmp_path / "quad.png")).astype(float)
    ys, xs = np.nonzero(img.sum(axis=2) > 30)
    mid = xs.mean()
    left, right = img[ys[xs < mid - 3], xs[xs < mid - 3]], img[ys[xs > mid + 3], xs[xs > mid + 3]]
    assert (left[:, 0] > 2 * left[:, 1]).mean() > 0.95
    assert (right[:, 1] > 2 * right[:, 0]).mean() > 0.95


@pytest.mark.parametrize("ext", ["obj", "ply", "stl", "glb"])
def test_render_any_mesh_format_well_framed(tmp_path, monkeypatch, capsys, ext):
    """An off-centre, elongated model in each format, rendered from a folder outside
    the project: its pixels are centred in the picture and fill a good part of it."""
    import trimesh
    model = trimesh.creation.capsule(height=3.0, radius=0.5)     # along z: lay it along x
    model.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, (0, 1, 0)))
    model.apply_translation((10.0, -4.0, 2.0))
    path = tmp_path / f"model.{ext}"
    model.export(path)
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "model.png"
    assert main(["render", path.name, "-o", str(out), "--size", "80x60", "--ground"]) == 0
    said = capsys.readouterr().out
    assert f"model.{ext}: 1 part" in said and "ground plane" in said
    assert main(["render", path.name, "-o", str(out), "--size", "80x60"]) == 0
    img = np.asarray(Image.open(out)).astype(float).sum(axis=2)
    ys, xs = np.nonzero(img > 30)
    assert 0.05 < len(xs) / img.size < 0.8
    assert abs(xs.mean() - 40) < 8 and abs(ys.mean() - 30) < 8     # centred
    assert 0.4 < np.ptp(xs) / 80 < 1.0                             # neither lost nor cropped


def test_mp4_without_its_packages_is_refused_before_the_solve(tmp_path, capsys, monkeypatch):
    import importlib.util

    from shadelab.radiosity import solution
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name == "imageio_ffmpeg" else real(name, *a))

    def no_work(*a, **k):
        raise AssertionError("the solve ran before the walkthrough's format was checked")
    monkeypatch.setattr(solution, "solve", no_work)
    assert main(["radiosity", "cornell", "--walk", str(tmp_path / "walk.mp4")]) == 2
    err = capsys.readouterr().err
    assert "imageio_ffmpeg" in err and "pip install imageio imageio-ffmpeg" in err


def test_color_info_outside_the_tables_says_so(capsys):
    assert main(["color", "info", "900nm"]) == 2
    err = capsys.readouterr().err
    assert "900 nm is outside the 360-830 nm tables" in err
    assert main(["color", "info", "830nm"]) == 0


def test_examples_lists_every_built_in_scene_with_its_description(capsys, tmp_path):
    from shadelab.scene.files import builtin_scenes
    assert main(["examples"]) == 0
    out = capsys.readouterr().out
    lines = {line.split()[0]: line for line in out.splitlines() if line.strip()}
    for name in builtin_scenes():
        stem = name.rsplit(".", 1)[0]
        assert stem in lines and len(lines[stem].split(None, 1)[1]) > 10, stem
    assert "Depth cueing: I' = s I + (1 - s) I_dc" in lines["depth_cue"]   # its top comment
    assert "teapots.c" in lines["teapots"]                                 # a JSON description
    # a listed name is what render takes, from any folder
    first = sorted(builtin_scenes())[0].rsplit(".", 1)[0]
    assert main(["render", first, "-o", str(tmp_path / "x.png"), "--size", "32x24"]) == 0


def _options(parser, name="shadelab"):
    import argparse
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub, p in action.choices.items():
                yield from _options(p, f"{name} {sub}")
        elif not isinstance(action, (argparse._HelpAction, argparse._VersionAction)):
            yield name, action


def test_every_option_has_help_text():
    from shadelab.cli import build_parser
    missing = [f"{name} {a.option_strings or a.dest}" for name, a in _options(build_parser())
               if not (a.help or "").strip()]
    assert not missing


def test_api_spellings_are_the_cli_spellings_with_aliases():
    from shadelab.cli import build_parser
    parser = build_parser()
    for spelling in ("gauss-seidel", "gauss_seidel", "GAUSS-SEIDEL"):
        assert parser.parse_args(["radiosity", "--solver", spelling]).solver == "gauss_seidel"
    assert parser.parse_args(["radiosity", "--form-factors", "hemicube"]).form_factors == "hemicube"
    assert parser.parse_args(["radiosity", "--form-factor", "hemicube"]).form_factors == "hemicube"
    for flag in ("--depth", "--max-depth"):
        assert parser.parse_args(["render", flag, "3"]).depth == 3


def test_an_invalid_choice_lists_the_valid_ones(capsys):
    with pytest.raises(SystemExit):
        main(["radiosity", "--solver", "newton"])
    err = capsys.readouterr().err
    assert "'newton'" in err and all(s in err for s in ("gauss_seidel", "jacobi", "hierarchical"))
    with pytest.raises(SystemExit):
        main(["render", "--shading", "toon"])
    err = capsys.readouterr().err
    assert all(s in err for s in ("flat", "gouraud", "phong")), err
