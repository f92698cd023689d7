"""Texture coordinates on meshes and primitives, material maps, OBJ/MTL maps, scene-file maps."""

from pathlib import Path

import numpy as np
import pytest

from shadelab.scene import Material, Mesh, Scene
from shadelab.scene import primitives as P
from shadelab.scene.files import SceneError, dumps_toml, loads_scene, scene_to_dict
from shadelab.scene.io import MeshFileError, load_mesh, save_obj
from shadelab.scene.shapes import Plane, Sphere
from shadelab.texture import Texture

DATA = Path(__file__).parent / "data"


def _uv_frames(m):
    """Per face: dP/ds x dP/dt . face normal (> 0: the UVs are not mirrored)."""
    v, f, uv = m.vertices, m.faces, m.uv
    e1, e2 = v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]]
    d1, d2 = uv[f[:, 1]] - uv[f[:, 0]], uv[f[:, 2]] - uv[f[:, 0]]
    det = d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]
    T = (e1 * d2[:, 1:] - e2 * d1[:, 1:]) / det[:, None]
    B = (e2 * d1[:, :1] - e1 * d2[:, :1]) / det[:, None]
    return np.einsum("ij,ij->i", np.cross(T, B), m.face_normals), det


@pytest.mark.parametrize("make", [
    lambda: P.uv_sphere(segments=12, rings=7, uv=True), lambda: P.torus(uv=True),
    lambda: P.cube(), lambda: P.plane(divisions=3), lambda: P.cylinder(segments=9, uv=True),
    lambda: P.cone(segments=9, uv=True), lambda: P.teapot(3, uv=True)])
def test_primitive_uvs_are_in_the_unit_square_and_not_mirrored(make):
    m = make()
    assert m.uv.shape == (len(m.vertices), 2)
    assert m.uv.min() >= 0.0 and m.uv.max() <= 1.0
    s, det = _uv_frames(m)
    assert np.all(np.abs(det) > 1e-12)                # no triangle collapses in texture space
    assert np.all(s > 0)                              # the texture is seen unmirrored from outside


def test_uv_sphere_keeps_its_triangles_and_matches_the_analytic_longitude_latitude():
    a, b = P.uv_sphere(segments=10, rings=7), P.uv_sphere(segments=10, rings=7, uv=True)
    assert len(a) == len(b) and len(b.vertices) == 11 * 8 and a.uv is None
    n = b.vertices
    inner = np.abs(n[:, 1]) < 1 - 1e-9
    expect = Sphere.uv_at(n[inner])
    got = b.uv[inner]
    du = np.mod(got[:, 0] - expect[:, 0] + 0.5, 1.0) - 0.5   # the seam: u = 1 is u = 0
    np.testing.assert_allclose(du, 0.0, atol=1e-12)
    np.testing.assert_allclose(got[:, 1], expect[:, 1], atol=1e-12)


def test_plane_uv_at_matches_its_mesh():
    p = Plane(point=(1, 2, 3), normal=(0, 1, 0), size=(4, 2))
    m = p.to_mesh(uv=True)
    assert m.uv.min() >= -1e-12 and m.uv.max() <= 1 + 1e-12
    s, _ = _uv_frames(m)
    assert np.all(s > 0)


def test_uv_is_kept_through_normals_transforms_welding_and_merging():
    m = P.cube()
    split = m.welded().with_normals(30.0)
    assert len(split.vertices) == 24
    # every corner keeps its texture coordinate (the welded cube keeps its seams)
    key = {tuple(np.round(p, 9)) + tuple(t) for p, t in zip(m.vertices, m.uv)}
    assert {tuple(np.round(p, 9)) + tuple(t) for p, t in zip(split.vertices, split.uv)} == key
    t = np.diag([2.0, 1.0, 1.0, 1.0])
    np.testing.assert_array_equal(m.transformed(t).uv, m.uv)
    both = m.merged(P.plane())
    assert both.uv.shape == (24 + 4, 2)
    assert m.merged(P.uv_sphere()).uv is None        # only when both have them
    assert m.copy().uv is not m.uv


def test_bad_uv_is_a_clear_error():
    with pytest.raises(ValueError, match=r"uv: expected shape \(3, 2\)"):
        Mesh(np.eye(3), [[0, 1, 2]], uv=np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"uv\[1\]: expected finite"):
        Mesh(np.eye(3), [[0, 1, 2]], uv=[[0, 0], [np.nan, 0], [1, 1]])


def test_material_maps_from_arrays_paths_and_textures():
    m = Material(map_Kd=np.full((4, 4, 3), 0.5), map_bump=str(DATA / "quad.png"), bump_scale=0.1)
    assert set(m.maps) == {"map_Kd", "map_bump"}
    assert isinstance(m.map_Kd, Texture) and m.map_Kd.min_filter == "LINEAR_MIPMAP_LINEAR"
    assert m.map_bump.source == str(DATA / "quad.png") and m.bump_scale == 0.1
    t = Texture.from_array(np.zeros((2, 2), np.uint8))
    assert Material(map_Ks=t).map_Ks is t
    with pytest.raises(ValueError, match="map_Kd: no such image file"):
        Material(map_Kd="nowhere.png")
    with pytest.raises(ValueError, match="map_d: expected a Texture"):
        Material(map_d=["x", "y"])


def test_obj_keeps_uvs_and_map_kd_upright():
    (mesh, mat), = load_mesh(DATA / "quad.obj")
    np.testing.assert_array_equal(mesh.uv[np.argsort(mesh.vertices[:, 0] + 3 * mesh.vertices[:, 1])],
                                  [[0, 0], [1, 0], [0, 1], [1, 1]])
    tex = mat.map_Kd
    assert tex.width == tex.height == 16 and tex.source == str(DATA / "quad.png")
    top_left = tex.levels[0][12, 3]                   # row 0 at t = 0: t = 0.8 is the image's top
    bottom_right = tex.levels[0][3, 12]
    np.testing.assert_allclose(top_left[:3], np.array([220, 30, 30]) / 255, atol=1e-6)
    np.testing.assert_allclose(bottom_right[:3], np.array([240, 240, 240]) / 255, atol=1e-6)


def _write_obj(tmp_path, mtl_lines):
    (tmp_path / "m.obj").write_text((DATA / "quad.obj").read_text().replace("quad.mtl", "m.mtl"))
    (tmp_path / "m.mtl").write_text("newmtl quad\nKd 1 1 1\n" + mtl_lines)
    return tmp_path / "m.obj"


def test_a_missing_map_file_names_the_mtl_line(tmp_path):
    path = _write_obj(tmp_path, "Ks 0 0 0\nmap_Kd -s 1 1 1 missing.png\n")
    with pytest.raises(MeshFileError, match=r"m\.mtl:4: map_Kd: no such image file .*missing\.png"):
        load_mesh(path)


def test_mtl_map_options_bump_scale_clamp_and_all_maps(tmp_path):
    png = DATA / "quad.png"
    lines = (f"map_Kd -clamp on {png}\nmap_Ks {png}\nmap_Ns {png}\nmap_d {png}\n"
             f"bump -bm 0.25 {png}\nnorm {png}\nmap_Ke {png}\n")
    (_, mat), = load_mesh(_write_obj(tmp_path, lines))
    assert set(mat.maps) == {"map_Kd", "map_Ks", "map_Ns", "map_d", "map_bump", "map_normal",
                             "map_Ke"}
    assert mat.map_Kd.wrap_s == mat.map_Kd.wrap_t == "CLAMP_TO_EDGE"
    assert mat.map_Ks.wrap_s == "REPEAT" and mat.bump_scale == 0.25
    with pytest.raises(MeshFileError, match=r"m\.mtl:3: bump -bm: expected a number"):
        load_mesh(_write_obj(tmp_path, f"bump -bm x {png}\n"))


def test_save_obj_round_trip_keeps_uvs_and_maps(tmp_path):
    (mesh, mat), = load_mesh(DATA / "quad.obj")
    save_obj(tmp_path / "out.obj", [(mesh, mat)])
    (back, bmat), = load_mesh(tmp_path / "out.obj")
    np.testing.assert_allclose(back.uv, mesh.uv)
    np.testing.assert_array_equal(bmat.map_Kd.levels[0], mat.map_Kd.levels[0])


def test_scene_file_names_maps_relative_to_itself_with_sampler_settings(tmp_path):
    (tmp_path / "img").mkdir()
    (tmp_path / "img" / "q.png").write_bytes((DATA / "quad.png").read_bytes())
    text = """
[materials.wood]
map_Kd = "img/q.png"
map_bump = {file = "img/q.png", wrap_s = "CLAMP_TO_EDGE", mag_filter = "NEAREST"}
bump_scale = 0.5

[[objects]]
mesh = "uv_sphere"
uv = true
material = "wood"
"""
    s = loads_scene(text, filename=str(tmp_path / "s.toml"), base_dir=tmp_path)
    m = s.objects[0].material
    assert m.map_Kd.wrap_s == "REPEAT" and m.map_bump.wrap_s == "CLAMP_TO_EDGE"
    assert m.map_bump.mag_filter == "NEAREST" and m.bump_scale == 0.5
    assert s.objects[0].mesh.uv is not None
    out = dumps_toml(scene_to_dict(s, base_dir=tmp_path))
    assert 'map_Kd = "img/q.png"' in out and 'wrap_s = "CLAMP_TO_EDGE"' in out
    again = loads_scene(out, base_dir=tmp_path).objects[0].material
    assert again.map_bump.mag_filter == "NEAREST" and again.map_Kd.source == m.map_Kd.source
    with pytest.raises(SceneError, match=r"materials\.wood\.map_Kd\.file: no such image file"):
        loads_scene(text.replace("img/q.png", "img/none.png"), base_dir=tmp_path)
    with pytest.raises(SceneError, match=r"map_bump\.wrap_s: expected one of"):
        loads_scene(text.replace('"CLAMP_TO_EDGE"', '"CLAMP_TO"'), base_dir=tmp_path)


def test_a_map_from_an_array_cannot_be_saved_silently():
    s = Scene()
    s.add(P.cube(), Material(map_Kd=np.ones((2, 2))))
    with pytest.raises(SceneError, match="map_Kd: a map made from an array"):
        scene_to_dict(s)


def test_inline_mesh_data_carries_uv():
    s = Scene()
    s.add(Mesh(np.eye(3), [[0, 1, 2]], uv=[[0, 0], [1, 0], [0, 1]]))
    back = loads_scene(dumps_toml(scene_to_dict(s)))
    np.testing.assert_array_equal(back.objects[0].mesh.uv, [[0, 0], [1, 0], [0, 1]])


@pytest.mark.parametrize("method", ["raster", "raytrace"])
def test_shadelab_render_shows_an_obj_texture_upright(tmp_path, method):
    from PIL import Image

    from shadelab.cli import main
    out = tmp_path / "q.png"
    assert main(["render", str(DATA / "quad.obj"), "-o", str(out), "--size", "80x60",
                 "--method", method, "--quiet"]) == 0
    a = np.asarray(Image.open(out)).astype(int)[..., :3]
    ys, xs = np.nonzero(a.sum(axis=2) > 30)
    cy, cx = int(ys.mean()), int(xs.mean())
    top_left, bottom_right = a[cy - 6, cx - 6], a[cy + 6, cx + 6]
    assert top_left[0] > 2 * max(top_left[1], top_left[2])         # the red quadrant
    assert bottom_right.min() > 0.6 * bottom_right.max()            # the white one


def test_a_missing_map_kd_is_reported_by_shadelab_render(tmp_path, capsys):
    from shadelab.cli import main
    path = _write_obj(tmp_path, "map_Kd gone.png\n")
    assert main(["render", str(path), "-o", str(tmp_path / "x.png"), "--size", "8x8"]) != 0
    assert "m.mtl:3: map_Kd: no such image file" in capsys.readouterr().err


def test_gltf_and_trimesh_materials_keep_their_textures(tmp_path):
    import trimesh
    tm = trimesh.load(DATA / "quad.obj", process=False)
    (_, direct), = load_mesh(tm)                      # a trimesh given directly: its image
    tm.export(tmp_path / "quad.glb")
    (mesh, mat), = load_mesh(tmp_path / "quad.glb")   # glTF's baseColorTexture
    assert mesh.uv is not None
    for m in (direct, mat):
        np.testing.assert_allclose(m.map_Kd.levels[0][12, 3, :3], np.array([220, 30, 30]) / 255,
                                   atol=2 / 255)


def test_maps_without_texture_coordinates_are_reported():
    s = Scene()
    s.add(P.uv_sphere(), Material(map_Kd=np.ones((2, 2))))
    with pytest.warns(UserWarning, match="no texture coordinates.*uv=True"):
        s.objects[0].world_mesh()
