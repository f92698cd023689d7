"""Mesh files: OBJ/MTL round trips against trimesh and the raw numbers, other formats, bad input."""

import warnings

import numpy as np
import pytest
import trimesh

from shadelab.scene import Material, Mesh
from shadelab.scene import primitives as P
from shadelab.scene.io import (
    MeshFileError,
    check_mtl,
    check_obj,
    load_merged_mesh,
    load_mesh,
    material_from_mtl,
    save_obj,
)

OBJ = """\
# a unit square in z = 0 and a triangle standing on it
mtllib square.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0.5 0 1
vn 0 0 1
vn 0 0.6 0.8
usemtl glass
f 1//1 2//1 3//2 4//1
usemtl matte
f 1 2 5
"""

MTL = """\
newmtl glass
Ka 0.1 0.05 0.0
Kd 0.7 0.1 0.1
Ks 0.5 0.4 0.3
Ke 0 0 0.2
Ns 32
d 0.25
Ni 1.5
Tf 0.9 0.8 0.7
illum 7

newmtl matte
Kd 0.1 0.2 0.9
"""


def write(tmp_path, name, text):
    p = tmp_path / name
    p.write_text(text)
    return p


@pytest.fixture
def square(tmp_path):
    write(tmp_path, "square.mtl", MTL)
    return write(tmp_path, "square.obj", OBJ)


def test_obj_parts_materials_and_normals(square):
    parts = load_mesh(square)
    assert [m.name for _, m in parts] == ["glass", "matte"]       # order of first usemtl
    (quad, glass), (tri, matte) = parts
    assert len(quad) == 2 and len(tri) == 1                       # the quad fan-triangulated
    # normals from the file are kept, normalised, per vertex
    by_pos = {tuple(v): tuple(n) for v, n in zip(quad.vertices, quad.normals)}
    assert by_pos[(1.0, 1.0, 0.0)] == pytest.approx((0, 0.6, 0.8))
    assert by_pos[(0.0, 0.0, 0.0)] == pytest.approx((0, 0, 1))
    # the triangle had no vn: generated, its face normal
    np.testing.assert_allclose(tri.normals, np.tile(tri.face_normals[0], (3, 1)), atol=1e-12)
    # the raw MTL numbers, mapped as documented
    assert glass.ambient == (0.1, 0.05, 0.0) and glass.diffuse == (0.7, 0.1, 0.1)
    assert glass.specular == (0.5, 0.4, 0.3) and glass.emission == (0.0, 0.0, 0.2)
    assert glass.shininess == 32.0 and glass.alpha == 0.25 and glass.ior == 1.5
    assert glass.illum == 7 and glass.fresnel
    assert glass.reflectance == glass.specular                   # illum 3..8: ray-traced mirror
    assert glass.transmission == (0.9, 0.8, 0.7)                 # Tf wins over 1 - d
    assert matte.diffuse == (0.1, 0.2, 0.9)
    assert matte.ambient == Material().ambient and matte.specular == (0.0, 0.0, 0.0)


def test_obj_parse_agrees_with_trimesh_and_with_our_line_check(square):
    info = check_obj(square)
    assert info["vertices"] == 5 and info["normals"] == 2 and info["faces"] == 2
    assert info["materials"] == ["glass", "matte"]
    ours = load_mesh(square)
    scene = trimesh.load(square, process=False)
    theirs = {g.visual.material.name: g for g in scene.geometry.values()}
    for mesh, mat in ours:
        g = theirs[mat.name]
        np.testing.assert_array_equal(mesh.vertices, g.vertices)
        np.testing.assert_array_equal(mesh.faces, g.faces)
        # trimesh's 8-bit colour against our float: the same colour to 1/255
        np.testing.assert_allclose(np.asarray(mat.diffuse) * 255, g.visual.material.diffuse[:3], atol=0.5)
    raw = check_mtl(square.with_name("square.mtl"))
    assert raw["glass"]["kd"] == [0.7, 0.1, 0.1] and raw["glass"]["illum"] == 7
    # trimesh's SimpleMaterial (its raw kwargs) read into the same Material as our own parse
    from shadelab.scene.io import material_from_trimesh
    for mesh, mat in ours:
        assert material_from_trimesh(theirs[mat.name].visual.material) == mat


def test_comments_after_values_are_read(tmp_path):
    write(tmp_path, "c.mtl", "# one material\nnewmtl c\nKd 0.25 0.5 1 # blue\nNs 7 # dull\n")
    obj = write(tmp_path, "c.obj", "mtllib c.mtl\nv 0 0 0 # origin\nv 1 0 0\nv 0 1 0\n"
                                   "usemtl c\nf 1 2 3 # one face\n")
    (mesh, mat), = load_mesh(obj)
    assert mat.diffuse == (0.25, 0.5, 1.0) and mat.shininess == 7.0 and len(mesh) == 1


def test_obj_round_trip_keeps_the_numbers(tmp_path):
    parts = [(P.cube(), Material(name="red", diffuse=(1, 0, 0), specular=0.5, shininess=40, illum=2)),
             (P.uv_sphere(0.7, 9, 5), Material(name="clear", alpha=0.3, ior=1.33, illum=6,
                                                transmission=(0.6, 0.7, 0.8)))]
    path = tmp_path / "pair.obj"
    save_obj(path, parts)
    back = load_mesh(path)
    assert len(back) == 2
    for (m0, t0), (m1, t1) in zip(parts, back):
        np.testing.assert_allclose(m1.vertices, m0.vertices, atol=1e-8)
        np.testing.assert_allclose(m1.normals, m0.normals, atol=1e-8)
        np.testing.assert_array_equal(m1.faces, m0.faces)
        assert t1 == t0
    # the file holds the numbers as written
    mtl = (tmp_path / "pair.mtl").read_text().splitlines()
    assert "Kd 1 0 0" in mtl and "Ns 40" in mtl and "Ni 1.33" in mtl and "Tf 0.6 0.7 0.8" in mtl
    assert sum(line.startswith("v ") for line in path.read_text().splitlines()) == 24 + 2 + 9 * 4


def test_illum_models_map_as_documented():
    base = {"Kd": [0.5, 0.5, 0.5], "Ks": [0.3, 0.3, 0.3], "d": 0.4}
    m0 = material_from_mtl({**base, "illum": 0})
    assert m0.emission == (0.5, 0.5, 0.5) and m0.diffuse == m0.ambient == m0.specular == (0, 0, 0)
    assert material_from_mtl({**base, "illum": 1}).specular == (0, 0, 0)
    m2 = material_from_mtl({**base, "illum": 2})
    assert m2.specular == (0.3, 0.3, 0.3) and m2.reflectance == (0, 0, 0)
    assert material_from_mtl({**base, "illum": 3}).reflectance == (0.3, 0.3, 0.3)
    m4 = material_from_mtl({**base, "illum": 4})
    assert m4.transmission == pytest.approx((0.6, 0.6, 0.6)) and not m4.fresnel
    m5 = material_from_mtl({**base, "illum": 5})
    assert m5.fresnel and m5.transmission == (0, 0, 0)
    assert material_from_mtl({**base, "illum": 6}).transmission == pytest.approx((0.6,) * 3)
    assert material_from_mtl({"Tr": 0.25}).alpha == 0.75
    assert material_from_mtl({"Ni": 0.0}).ior == 1.0             # "unset", as some exporters write


def test_obj_without_normals_gets_crease_normals(tmp_path):
    v, f = trimesh.creation.box().vertices, trimesh.creation.box().faces
    path = write(tmp_path, "box.obj", "".join(f"v {a} {b} {c}\n" for a, b, c in v)
                 + "".join(f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f))
    sharp, _ = load_mesh(path)[0]
    smooth, _ = load_mesh(path, crease_angle=180)[0]
    bare, _ = load_mesh(path, crease_angle=None)[0]
    assert len(sharp.vertices) == 24 and len(smooth.vertices) == 8 and bare.normals is None
    np.testing.assert_allclose(np.abs(sharp.normals).max(1), 1.0)
    tm = trimesh.load(path, process=False)
    np.testing.assert_allclose(smooth.normals, tm.vertex_normals, atol=1e-9)  # outside oracle


PLY = """\
ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
property float nx
property float ny
property float nz
property uchar red
property uchar green
property uchar blue
element face 1
property list uchar int vertex_indices
end_header
0 0 0 0 0 1 255 0 0
1 0 0 0 0.6 0.8 0 255 0
0 1 0 0 0 2 0 0 255
3 0 1 2
"""


def test_ply_normals_and_colours(tmp_path):
    mesh, mat = load_mesh(write(tmp_path, "tri.ply", PLY))[0]
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1], [0, 0.6, 0.8], [0, 0, 1]], atol=1e-7)
    np.testing.assert_allclose(mesh.colors, np.identity(3))
    assert mat == Material(color_material="ambient_and_diffuse")   # the colours are shown


def test_ply_vertex_colours_are_drawn(tmp_path):
    """The red, green and blue corners of the PLY triangle come out red, green and blue."""
    from shadelab import render
    from shadelab.scene.io import scene_for_mesh
    scene = scene_for_mesh(write(tmp_path, "tri.ply", PLY))
    img = render(scene, 96, 96).to_uint8().astype(int)
    covered = img.sum(axis=2) > 40
    assert covered.mean() > 0.1
    for k, corner in enumerate([(0, 0, 0), (1, 0, 0), (0, 1, 0)]):
        x, y = _project(scene, corner, 96, 96)
        patch = img[max(y - 12, 0):y + 12, max(x - 12, 0):x + 12][covered[max(y - 12, 0):y + 12,
                                                                        max(x - 12, 0):x + 12]]
        mean = patch.mean(axis=0)
        assert np.argmax(mean) == k, (corner, mean)


PLY_FACES = """ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
property uchar red
property uchar green
property uchar blue
end_header
0 0 0
1 0 0
1 1 0
0 1 0
3 0 1 2 255 0 0
3 0 2 3 0 0 255
"""


def test_ply_face_colours_are_drawn(tmp_path):
    """A square of a red and a blue triangle (colours on the PLY's faces, not its
    vertices) comes out red below its diagonal and blue above it."""
    from shadelab import render
    from shadelab.scene.io import scene_for_mesh
    path = write(tmp_path, "faces.ply", PLY_FACES)
    mesh, mat = load_mesh(path)[0]
    assert len(mesh.faces) == 2 and len(mesh.vertices) == 6      # a corner per face
    np.testing.assert_allclose(mesh.colors, [[1, 0, 0]] * 3 + [[0, 0, 1]] * 3)
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1]] * 6, atol=1e-12)
    assert mat.color_material == "ambient_and_diffuse"
    scene = scene_for_mesh(path)
    img = render(scene, 96, 96).to_uint8().astype(int)
    for corner, k in (((0.8, 0.2, 0), 0), ((0.2, 0.8, 0), 2)):
        x, y = _project(scene, corner, 96, 96)
        mean = img[y - 3:y + 4, x - 3:x + 4].reshape(-1, 3).mean(axis=0)
        assert np.argmax(mean) == k and mean[k] > 60, (corner, mean)


def _project(scene, p, w, h):
    """Pixel (x, y), row 0 at the top, of world point ``p``."""
    cam = scene.camera
    clip = cam.projection_matrix(w / h) @ cam.view_matrix() @ np.r_[p, 1.0]
    ndc = clip[:3] / clip[3]
    return int((ndc[0] + 1) / 2 * w), int((1 - ndc[1]) / 2 * h)


def test_scene_add_reads_trimesh_objects_and_files(tmp_path):
    from shadelab.scene import Scene
    box = trimesh.creation.box(extents=(2, 2, 2))
    scene = Scene()
    obj = scene.add(box)
    assert len(obj.mesh.faces) == 12 and obj.mesh.normals is not None
    path = tmp_path / "box.stl"
    box.export(path)
    assert len(scene.add(str(path)).mesh.faces) == 12
    assert len(scene.add(path, Material(diffuse=(1, 0, 0))).mesh.faces) == 12
    two = trimesh.Scene([box, trimesh.creation.icosphere(1)])
    parts = scene.add(two)
    assert isinstance(parts, list) and len(parts) == 2
    merged = scene.add(two, Material())
    assert len(merged.mesh.faces) == 12 + 80
    assert len(scene.objects) == 6
    with pytest.raises(TypeError, match="expected a shadelab Mesh"):
        scene.add(np.zeros((3, 3)))
    with pytest.raises(TypeError, match="material: expected a Material"):
        scene.add(box, "red")
    with pytest.raises(MeshFileError, match="nosuch.obj"):
        scene.add(tmp_path / "nosuch.obj")
    assert len(scene.objects) == 6                        # nothing added by the refusals


@pytest.mark.parametrize("ext", ["stl", "off", "ply"])
def test_formats_without_normals_are_welded_and_creased(tmp_path, ext):
    path = tmp_path / f"box.{ext}"
    trimesh.creation.box(extents=(2, 2, 2)).export(path)
    mesh, _ = load_mesh(path)[0]
    assert len(mesh) == 12 and len(mesh.vertices) == 24
    np.testing.assert_allclose(np.abs(mesh.vertices), 1.0)
    np.testing.assert_allclose(np.abs(mesh.normals).max(1), 1.0)


def test_glb_pbr_material_and_node_transform(tmp_path):
    box = trimesh.creation.box()
    box.visual = trimesh.visual.TextureVisuals(material=trimesh.visual.material.PBRMaterial(
        baseColorFactor=[1.0, 0.5, 0.0, 1.0], metallicFactor=0.0, roughnessFactor=0.5,
        emissiveFactor=[0.1, 0.0, 0.0], name="orange"))
    scene = trimesh.Scene()
    scene.add_geometry(box, transform=trimesh.transformations.translation_matrix([5, 0, 0]))
    path = tmp_path / "box.glb"
    scene.export(path)
    mesh, mat = load_mesh(path)[0]
    np.testing.assert_allclose(mesh.vertices.mean(0), [5, 0, 0], atol=1e-6)
    assert mat.name == "orange"
    np.testing.assert_allclose(mat.diffuse, (1.0, 128 / 255, 0.0), atol=1e-9)  # stored in 8 bits
    np.testing.assert_allclose(mat.specular, (0.04,) * 3)
    assert mat.shininess == pytest.approx(2 / 0.5 ** 4 - 2)
    np.testing.assert_allclose(mat.emission, (0.1, 0, 0))


def test_trimesh_objects_are_accepted_directly():
    tm = trimesh.creation.icosphere(2)
    mesh, mat = load_mesh(tm)[0]
    assert len(mesh) == len(tm.faces) and mat == Material()
    scene = trimesh.Scene([trimesh.creation.box(), trimesh.creation.icosphere(1)])
    assert len(load_mesh(scene)) == 2
    merged, _ = load_merged_mesh(scene)
    assert len(merged) == 12 + 80


def test_file_meshes_record_their_source(square):
    parts = load_mesh(square)
    assert [m.source for m, _ in parts] == [{"file": str(square), "part": 0},
                                             {"file": str(square), "part": 1}]


# --- bad input ---------------------------------------------------------------------------------

@pytest.mark.parametrize("body, message", [
    ("v 0 0 0\nv 1 x 0\nv 0 1 0\nf 1 2 3\n", r"bad\.obj:2: v: expected 3 numbers"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", r"bad\.obj:4: f: v index 9 out of range 1\.\.3"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", r"bad\.obj:4: f: index 0 in '0'"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", r"bad\.obj:4: f: v index -4 reaches before"),
    ("v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", r"bad\.obj:2: v: expected finite numbers"),
    ("v 0 0 0\nv 1 0 0\nf 1 2\n", r"bad\.obj:3: f: expected at least 3 vertices, got 2"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3.5\n", r"bad\.obj:4: f: expected integer indices"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0\nf 1//1 2//1 3//1\n", r"bad\.obj:4: vn: expected 3 numbers"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//2\n", r"bad\.obj:5: f: vn index 2 out of range 1\.\.1"),
    ("v 0 0 0\nv 1 0 0\nv 0 1 0\n", r"bad\.obj: no faces"),
    ("", r"bad\.obj: no faces"),
])
def test_malformed_obj_names_file_and_line(tmp_path, body, message):
    with pytest.raises(MeshFileError, match=message):
        load_mesh(write(tmp_path, "bad.obj", body))


@pytest.mark.parametrize("body, message", [
    ("newmtl a\nKd 0.5 abc 0.2\n", r"bad\.mtl:2: Kd: expected 1 or 3 numbers"),
    ("newmtl a\nKd 0.5 -0.1 0.2\n", r"bad\.mtl:2: Kd: expected values >= 0"),
    ("newmtl a\nd 1.5\n", r"bad\.mtl:2: d: expected 0\.\.1, got 1\.5"),
    ("newmtl a\nillum 12\n", r"bad\.mtl:2: illum: expected an integer 0\.\.10"),
    ("Kd 1 1 1\n", r"bad\.mtl:1: Kd before any newmtl"),
])
def test_malformed_mtl_names_file_and_line(tmp_path, body, message):
    write(tmp_path, "bad.mtl", body)
    obj = write(tmp_path, "m.obj", "mtllib bad.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\n")
    with pytest.raises(MeshFileError, match=message):
        load_mesh(obj)


def test_missing_mtl_is_a_warning_and_default_materials(tmp_path):
    obj = write(tmp_path, "m.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.warns(UserWarning, match=r"m\.obj: mtllib 'gone\.mtl' not found"):
        (mesh, mat), = load_mesh(obj)
    assert mat.diffuse == Material().diffuse


@pytest.mark.parametrize("ext, data", [("ply", b"ply\nformat ascii 1.0\nelement vertex x\n"),
                                       ("stl", b"solid x\n facet normal 0 0 q\n"),
                                       ("glb", b"glTF\x02\x00\x00\x00garbage"),
                                       ("off", b"OFF\n3 1 0\n0 0 0\n1 0\n")])
def test_malformed_binary_and_text_formats_name_the_file(tmp_path, ext, data):
    path = tmp_path / f"broken.{ext}"
    path.write_bytes(data)
    with pytest.raises(MeshFileError, match=rf"broken\.{ext}"):
        load_mesh(path)


def test_unknown_format_and_missing_file(tmp_path):
    with pytest.raises(MeshFileError, match=r"x\.fbx: unknown mesh format 'fbx'; expected one of obj"):
        load_mesh(tmp_path / "x.fbx")
    with pytest.raises(MeshFileError, match=r"nothing\.obj: no such file"):
        load_mesh(tmp_path / "nothing.obj")


def test_zero_length_and_nan_normals_are_replaced_by_generated_ones(tmp_path):
    obj = write(tmp_path, "z.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 1\n"
                                   "f 1//1 2//2 3//2\n")
    mesh, _ = load_mesh(obj)[0]
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1]] * 3)
    tm = trimesh.Trimesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]],
                         vertex_normals=[[np.nan, 0, 0], [0, 0, 2], [0, 0, 1]], process=False)
    mesh, _ = load_mesh(tm)[0]
    np.testing.assert_allclose(mesh.normals, [[0, 0, 1]] * 3)


def test_nan_vertex_and_empty_mesh_from_trimesh_are_clear_errors():
    tm = trimesh.Trimesh([[0, 0, 0], [np.nan, 0, 0], [0, 1, 0]], [[0, 1, 2]], process=False)
    with pytest.raises(MeshFileError, match=r"mesh: part 0: vertices\[1\]: expected finite coordinates"):
        load_mesh(tm)
    with pytest.raises(MeshFileError, match=r"mesh: no triangles"):
        load_mesh(trimesh.Trimesh())
    with pytest.raises(MeshFileError, match=r"no triangles"):
        load_mesh(trimesh.Scene())


def test_index_out_of_range_in_a_mesh_is_a_clear_error():
    with pytest.raises(ValueError, match=r"faces\[0\]: index out of range 0\.\.2"):
        Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 3]])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        m = Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 2]], normals=[[0, 0, 0]] * 3)
    assert np.all(m.normals == 0)                     # zero normals stay zero, never NaN


@pytest.mark.parametrize("body", [
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",
    "v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\nf 1/1/1 2/2/1 3/3/1\n",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n",
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n",                    # relative indices
    "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n",                       # forward references
    "# c\r\nv 0 0 0\r\nv 1 0 0 # x\r\nv 0 \\\n 1 0\r\ng a b\r\nusemtl m n\r\nf 1 2 3\r\n",
])
def test_valid_obj_variants_pass_both_checks_alike(tmp_path, body):
    from shadelab.scene.io import _check_obj_lines
    path = write(tmp_path, "ok.obj", body)
    info = check_obj(path)
    slow = _check_obj_lines(path, path.read_text())
    assert info["vertices"] == slow["vertices"] == 3 + ("f 1 2 3 4" in body)
    assert info["faces"] == slow["faces"] == 1 and info["materials"] == slow["materials"]
    mesh, _ = load_mesh(path)[0]
    assert len(mesh) >= 1


def test_gltf_normals_are_kept(tmp_path):
    tm = trimesh.creation.icosphere(2)
    tm.vertex_normals = tm.vertices * [1.0, 1.0, -1.0]   # deliberately not the surface's own
    tm.export(tmp_path / "n.glb", include_normals=True)
    mesh, _ = load_mesh(tmp_path / "n.glb")[0]
    np.testing.assert_allclose(mesh.normals, mesh.vertices * [1.0, 1.0, -1.0], atol=1e-6)
