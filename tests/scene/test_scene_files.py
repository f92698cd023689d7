"""Scene files: every key onto the scene classes, round trips, and the error messages."""

import dataclasses
import json
import math
import tomllib
from pathlib import Path

import numpy as np
import pytest

from shadelab.scene import (
    AmbientLight,
    Camera,
    DepthCue,
    DirectionalLight,
    Fog,
    Material,
    PointLight,
    Scene,
    SpotLight,
    cube,
    cylinder,
    default_scene,
    uv_sphere,
)
from shadelab.scene.files import (
    SceneError,
    dumps_toml,
    load_scene,
    loads_scene,
    save_scene,
    scene_from_dict,
    scene_to_dict,
)
from shadelab.scene.io import save_obj
from shadelab.scene.material import MAPS

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").glob("*.*"))


def close(a, b, path="scene"):
    """Plain data equal, floats to 1e-12."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), f"{path}: keys {set(a) ^ set(b)}"
        for k in a:
            close(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths differ"
        for i, (x, y) in enumerate(zip(a, b)):
            close(x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert math.isclose(a, b, rel_tol=1e-12, abs_tol=1e-12), f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def err(text, fmt="toml"):
    with pytest.raises(SceneError) as e:
        loads_scene(text, fmt, filename="scene.toml" if fmt == "toml" else "scene.json")
    return str(e.value)


# --- the examples ------------------------------------------------------------------------------

def test_there_are_examples_for_every_figure():
    names = {p.stem for p in EXAMPLES}
    for n in ("default", "specular_n0", "specular_n10", "specular_n100", "ambient_only",
              "ambient_diffuse", "ambient_diffuse_specular", "shading_coarse_sphere",
              "mach_bands_8", "mach_bands_16", "mach_bands_32", "mach_bands_64", "attenuation",
              "attenuation_inverse_square", "spotlight", "fog", "depth_cue", "crease_cylinder",
              "teapots"):
        assert n in names


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_example_loads_and_round_trips(path, tmp_path):
    scene = load_scene(path)
    assert scene.objects and scene.lights
    for o in scene.objects:
        m = o.world_mesh()
        assert len(m) > 0 and np.all(np.isfinite(m.normals))
    d = scene_to_dict(scene)
    close(d, scene_to_dict(scene_from_dict(tomllib.loads(dumps_toml(d)))))
    close(d, scene_to_dict(scene_from_dict(json.loads(json.dumps(d)))))
    for ext in ("toml", "json"):
        save_scene(scene, tmp_path / f"again.{ext}")
        close(d, scene_to_dict(load_scene(tmp_path / f"again.{ext}")))


def test_default_example_is_the_default_scene():
    close(scene_to_dict(load_scene(next(p for p in EXAMPLES if p.name == "default.toml"))),
          scene_to_dict(default_scene()))


def test_specular_examples_differ_only_in_n():
    ns = [load_scene(next(p for p in EXAMPLES if p.stem == f"specular_n{n}")).objects[0].material.shininess
          for n in (0, 10, 100)]
    assert ns == [0.0, 10.0, 100.0]


# --- mapping keys onto the classes -------------------------------------------------------------

FULL = """
name = "full"
background = 0.25

[camera]
eye = [1, 2, 3]
target = [0, 0.5, 0]
up = [0, 1, 0]
fov = 50
aspect = 1.5
near = 0.2
far = 50
projection = "perspective"
ortho_height = 3

[light_model]
ambient = [0.1, 0.2, 0.3]
two_sided = true
local_viewer = true
separate_specular = true
specular = "phong"
overflow = "normalize"

[depth_cue]
front = 2
back = 8
s_f = 0.9
s_b = 0.2
color = [0.1, 0.1, 0.2]
distance = "radial"

[[lights]]
type = "ambient"
color = [1, 0.5, 0]
intensity = 0.3

[[lights]]
type = "directional"
direction = [0, -1, 0]
color = [1, 1, 0.9]
intensity = 0.8

[[lights]]
type = "point"
position = [1, 2, 3]
ambient = 0.05
diffuse = [1, 0, 0]
specular = [0, 1, 0]
attenuation = {c1 = 1, c2 = 0.5, c3 = 0.25, cap = true}

[[lights]]
type = "spot"
position = [0, 5, 0]
direction = [0, -1, 0]
cutoff = 40
exponent = 3
smooth = 5
attenuation = "inverse_square"

[materials.plain]
ambient = 0.1
diffuse = [0.5, 0.6, 0.7]
specular = 0.4
emission = [0, 0, 0.1]
shininess = 64
alpha = 0.5
reflectance = 0.2
transmission = 0.3
ior = 1.5
illum = 4
fresnel = true

[materials.lecture]
O_d = [1.0, 0.5, 0.0]
O_s = [1, 1, 1]
k_a = 0.1
k_d = 0.6
k_s = 0.4
n = 20

[materials.shiny_brass]
preset = "brass"
shininess = 100

[[objects]]
name = "ball"
mesh = "uv_sphere"
radius = 0.5
segments = 8
rings = 4
material = "lecture"
back_material = "plain"
transform = {translate = [1, 2, 3], rotate = [90, 0, 1, 0], scale = 2}

[[objects]]
mesh = "cube"
material = "polished gold"
transform = [[1, 0, 0, 4], [0, 1, 0, 5], [0, 0, 1, 6], [0, 0, 0, 1]]

[[objects]]
mesh = "teapot"
subdivisions = 3
material = {diffuse = [0.2, 0.9, 0.2]}
transform = {rotate = {x = 90, z = 90}}

[[objects]]
mesh = {vertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0]], faces = [[0, 1, 2]]}
material = "shiny_brass"
crease_angle = 45
"""


def test_every_key_maps_onto_the_scene_classes():
    s = loads_scene(FULL)
    assert s.name == "full" and s.background == (0.25, 0.25, 0.25)
    assert s.camera == Camera(eye=(1, 2, 3), target=(0, 0.5, 0), fov=50, aspect=1.5, near=0.2,
                              far=50, ortho_height=3)
    lm = s.light_model
    assert (lm.ambient, lm.two_sided, lm.local_viewer, lm.separate_specular, lm.specular,
            lm.overflow) == ((0.1, 0.2, 0.3), True, True, True, "phong", "normalize")
    assert s.atmosphere == DepthCue(front=2, back=8, s_f=0.9, s_b=0.2, color=(0.1, 0.1, 0.2),
                                    distance="radial")
    amb, sun, point, spot = s.lights
    assert amb == AmbientLight(color=(1, 0.5, 0), intensity=0.3)
    assert sun == DirectionalLight(direction=(0, -1, 0), color=(1, 1, 0.9), intensity=0.8)
    assert isinstance(point, PointLight) and point.diffuse == (1, 0, 0) and point.specular == (0, 1, 0)
    assert point.ambient == (0.05,) * 3
    assert (point.attenuation.c1, point.attenuation.c2, point.attenuation.c3, point.attenuation.cap) \
        == (1, 0.5, 0.25, True)
    assert isinstance(spot, SpotLight) and (spot.cutoff, spot.exponent, spot.smooth) == (40, 3, 5)
    assert (spot.attenuation.c1, spot.attenuation.c3) == (0, 1)
    ball, box, pot, tri = s.objects
    assert ball.name == "ball"
    assert ball.material == Material.from_coefficients((1, 0.5, 0), k_a=0.1, k_d=0.6, k_s=0.4, n=20,
                                                       name="lecture")
    assert ball.back_material == Material(ambient=0.1, diffuse=(0.5, 0.6, 0.7), specular=0.4,
                                          emission=(0, 0, 0.1), shininess=64, alpha=0.5,
                                          reflectance=0.2, transmission=0.3, ior=1.5, illum=4,
                                          fresnel=True, name="plain")
    # T R S: scale 2, then 90 degrees about y (x -> -z), then translate
    np.testing.assert_allclose(ball.transform @ [1, 0, 0, 1], [1, 2, 1, 1], atol=1e-12)
    assert len(ball.mesh) == 2 * 8 * 3
    np.testing.assert_array_equal(box.transform[:3, 3], [4, 5, 6])
    assert box.material.name == "polished_gold" and box.material.shininess == 83.2
    # Euler: x first, then z
    np.testing.assert_allclose(pot.transform[:3, :3] @ [0, 1, 0], [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(pot.transform[:3, :3] @ [1, 0, 0], [0, 1, 0], atol=1e-12)
    assert pot.material.diffuse == (0.2, 0.9, 0.2) and len(pot.mesh) == 64 * 9 - 24
    assert tri.material.shininess == 100 and tri.material.diffuse == (0.780392, 0.568627, 0.113725)
    assert tri.crease_angle == 45 and tri.mesh.normals is not None


def test_full_scene_round_trips_through_toml_and_json(tmp_path):
    s = loads_scene(FULL)
    d = scene_to_dict(s)
    close(d, scene_to_dict(loads_scene(dumps_toml(d))))
    close(d, scene_to_dict(loads_scene(json.dumps(d), "json")))
    back = loads_scene(dumps_toml(d))
    assert back.objects[0].back_material == s.objects[0].back_material
    assert back.objects[3].mesh.vertices.tolist() == s.objects[3].mesh.vertices.tolist()


def _other_value(name, default):
    """A valid value of a Material field that differs from its default."""
    if name in MAPS:                                  # an image file
        return str(Path(__file__).parent / "data" / "quad.png")
    if name == "color_material":
        return "diffuse"
    if isinstance(default, bool):
        return not default
    if isinstance(default, tuple):
        return (0.25, 0.5, 0.75)
    if isinstance(default, float):
        return 0.5 * default if default else 0.5
    if isinstance(default, str):
        return default + "x"
    return 2                                          # illum, int or None


@pytest.mark.parametrize("field", [f.name for f in dataclasses.fields(Material)])
def test_each_material_field_is_a_key_that_round_trips(field):
    # a new Material field is read and written without touching scene/files.py
    m = Material(**{"name": "m", field: _other_value(field, getattr(Material(), field))})
    s = Scene()
    s.add(cube(), m)
    text = dumps_toml(scene_to_dict(s))
    if field != "name":
        assert f"\n{field} = " in text
    back = loads_scene(text).objects[0].material
    assert back == m
    if field in MAPS:                                 # maps do not take part in ==
        np.testing.assert_array_equal(getattr(back, field).levels[0], getattr(m, field).levels[0])
        assert getattr(back, field).source == getattr(m, field).source


def test_python_scene_round_trip(tmp_path):
    s = Scene(camera=Camera(eye=(0, 0, 9)), atmosphere=Fog(mode="exp2", density=0.3))
    shared = Material(diffuse=(0.1, 0.2, 0.3), name="shared")
    s.add(uv_sphere(segments=10), shared)
    s.add(cube(1.5), shared, transform=np.diag([1.0, 2.0, 3.0, 1.0]))
    s.lights.append(SpotLight(position=(0, 3, 0), direction=(0, -1, 0), cutoff=180))
    save_scene(s, tmp_path / "s.toml")
    back = load_scene(tmp_path / "s.toml")
    assert back.atmosphere == s.atmosphere and back.camera == s.camera
    assert back.objects[0].material is back.objects[1].material      # still one shared material
    assert back.objects[0].mesh.source == {"mesh": "uv_sphere", "segments": 10}
    np.testing.assert_array_equal(back.objects[1].transform, s.objects[1].transform)
    assert back.lights[0].cutoff == 180


def test_crease_angle_on_a_primitive_welds_and_regenerates_normals():
    s = loads_scene('[[objects]]\nmesh = "cylinder"\nsegments = 12\ncrease_angle = 180\n'
                    '[[objects]]\nmesh = "cylinder"\nsegments = 12\n')
    shared, split = s.objects[0].mesh, s.objects[1].mesh
    assert len(shared.vertices) == 2 * 12 + 2 and len(split.vertices) == 4 * 12 + 2
    rim = np.isclose(shared.vertices[:, 1], 1) & ~np.isclose(np.linalg.norm(shared.vertices, axis=1), 1)
    assert np.all(np.abs(shared.normals[rim][:, 1]) > 0.3)   # averaged across the crease
    assert shared.source["crease_angle"] == 180


def test_file_objects_are_relative_to_the_scene_and_have_parts(tmp_path):
    (tmp_path / "models").mkdir()
    save_obj(tmp_path / "models" / "two.obj", [(cube(), Material(name="a", diffuse=0.3)),
                                               (uv_sphere(segments=6, rings=3), Material(name="b"))])
    (tmp_path / "s.toml").write_text('[[objects]]\nfile = "models/two.obj"\n'
                                     '[[objects]]\nfile = "models/two.obj"\npart = 1\n'
                                     'material = "jade"\ncrease_angle = 60\n')
    s = load_scene(tmp_path / "s.toml")
    assert len(s.objects) == 3
    assert s.objects[0].material.name == "a" and s.objects[0].material.diffuse == (0.3,) * 3
    assert s.objects[2].material.name == "jade" and s.objects[2].crease_angle == 60
    assert s.objects[0].crease_angle == 30.0
    (tmp_path / "out").mkdir()
    save_scene(s, tmp_path / "out" / "again.toml")
    text = (tmp_path / "out" / "again.toml").read_text()
    assert 'file = "../models/two.obj"' in text
    back = load_scene(tmp_path / "out" / "again.toml")
    close(scene_to_dict(back, base_dir=tmp_path), scene_to_dict(s, base_dir=tmp_path))


def test_dumps_toml_quotes_what_needs_quoting():
    d = {"a b": 1, "x": {"c\"d": [1.5, True, "s\\t"], "inf": math.inf}, "t": [{"k": -0.0}]}
    back = tomllib.loads(dumps_toml(d))
    assert back["a b"] == 1 and back["x"]["c\"d"] == [1.5, True, "s\\t"]
    assert back["x"]["inf"] == math.inf and back["t"] == [{"k": -0.0}]


# --- errors ------------------------------------------------------------------------------------

SPOTS = '[[lights]]\ntype = "point"\n[[lights]]\ntype = "point"\n'


@pytest.mark.parametrize("text, message", [
    (SPOTS + '[[lights]]\ntype = "spot"\ncutoff = 120\n',
     "scene.toml: lights[2].cutoff: expected 0..90 or 180, got 120"),
    ('[[lights]]\ntype = "spot"\ncutof = 30\n',
     "scene.toml: lights[0].cutof: unknown key; did you mean 'cutoff'?"),
    ('[[ligths]]\ntype = "spot"\n', "scene.toml: ligths: unknown key; did you mean 'lights'?"),
    ('[[lights]]\ntype = "spotlight"\n',
     "scene.toml: lights[0].type: expected one of 'point', 'spot', 'directional', 'ambient', "
     "got 'spotlight'; did you mean 'spot'?"),
    ('[[lights]]\nposition = [0, 1, 0]\n',
     "scene.toml: lights[0].type: missing (required): one of 'point', 'spot', 'directional', "
     "'ambient'"),
    ('[[lights]]\ntype = "directional"\ncutoff = 30\n',
     "scene.toml: lights[0].cutoff: not a key of a directional light (only of 'spot')"),
    ('[[lights]]\ntype = "ambient"\nspecular = 1\n',
     "scene.toml: lights[0].specular: not a key of an ambient light (only of 'point', 'spot', "
     "'directional')"),
    ('[[lights]]\ntype = "point"\nattenuation = [0, 0, 0]\n',
     "scene.toml: lights[0].attenuation: c1, c2 and c3 cannot all be 0"),
    ('[[lights]]\ntype = "point"\nattenuation = {c1 = -1}\n',
     "scene.toml: lights[0].attenuation.c1: expected a finite number >= 0, got -1.0"),
    ('[[lights]]\ntype = "point"\nattenuation = "quadratic"\n',
     "scene.toml: lights[0].attenuation: expected one of 'none', 'inverse_square', got 'quadratic'"),
    ('[[lights]]\ntype = "point"\nposition = [0, 1]\n',
     "scene.toml: lights[0].position: expected 3 numbers, got [0, 1]"),
    ('[camera]\nfov = "wide"\n', "scene.toml: camera.fov: expected a number, got 'wide'"),
    ('[camera]\nfov = 190\n', "scene.toml: camera.fov: expected 0..180 degrees (exclusive), got 190.0"),
    ('[camera]\nnear = 5\nfar = 1\n',
     "scene.toml: camera.near, far: expected 0 < near < far, got 5.0, 1.0"),
    ('[camera]\neye = [0, 0, 0]\ntarget = [0, 0, 0]\n',
     "scene.toml: camera: look_at: eye and target must be distinct finite points"),
    ('[camera]\nprojection = "ortho"\n',
     "scene.toml: camera.projection: expected one of 'perspective', 'orthographic', got 'ortho'; "
     "did you mean 'orthographic'?"),
    ('[light_model]\ntwo_sided = 1\n', "scene.toml: light_model.two_sided: expected true or false, got 1"),
    ('[light_model]\nspecular = "blin"\n',
     "scene.toml: light_model.specular: expected one of 'phong', 'blinn', got 'blin'; did you mean 'blinn'?"),
    ('[fog]\nmode = "linear"\nstart = 2\nend = 2\n',
     "scene.toml: fog.start, end: linear fog needs start != end"),
    ('[fog]\nmode = "linear"\n[depth_cue]\nfront = 1\n',
     "scene.toml: depth_cue: a scene has one atmosphere: give fog or depth_cue, not both"),
    ('[depth_cue]\ns_b = 2\n', "scene.toml: depth_cue.s_b: expected 0..1, got 2.0"),
    ('background = [1, 2]\n', "scene.toml: background: expected a number or 3 numbers (RGB), got [1, 2]"),
    ('[materials.red]\nalpha = 2\n', "scene.toml: materials.red.alpha: expected 0..1, got 2.0"),
    ('[materials.red]\ndiffuse = -1\n',
     "scene.toml: materials.red.diffuse: expected values >= 0, got (-1.0, -1.0, -1.0)"),
    ('[materials.red]\nk_d = 1.5\n', "scene.toml: materials.red.k_d: expected 0..1, got 1.5"),
    ('[materials.red]\nn = 5\nshininess = 5\n',
     "scene.toml: materials.red.n: give either n (the lecture's form) or shininess, not both"),
    ('[materials.red]\npreset = "golld"\n',
     "scene.toml: materials.red.preset: unknown material preset 'golld'; did you mean 'gold'"),
    ('[materials.red]\ndifuse = 0.5\n',
     "scene.toml: materials.red.difuse: unknown key; did you mean 'diffuse'?"),
    ('[materials.red]\n[[objects]]\nmesh = "cube"\nmaterial = "rde"\n',
     "scene.toml: objects[0].material: no material named 'rde' in [materials] or the presets; "
     "did you mean 'red'?"),
    ('[[objects]]\nmesh = "uv_spher"\n',
     "scene.toml: objects[0].mesh: unknown primitive 'uv_spher'; did you mean 'uv_sphere'?"),
    ('[[objects]]\nmesh = "uv_sphere"\nsegments = 2\n',
     "scene.toml: objects[0].segments: expected an integer >= 3, got 2"),
    ('[[objects]]\nmesh = "uv_sphere"\nsegments = 8.5\n',
     "scene.toml: objects[0].segments: expected an integer, got 8.5"),
    ('[[objects]]\nmesh = "uv_sphere"\nsegmnts = 8\n',
     "scene.toml: objects[0].segmnts: unknown key; did you mean 'segments'?"),
    ('[[objects]]\nmesh = "cube"\nsegments = 8\n',
     "scene.toml: objects[0].segments: unknown key; expected one of back_material, crease_angle, "
     "file, material, mesh, name, part, size, transform"),
    ('[[objects]]\nmesh = "sphere_with_triangles"\n',
     "scene.toml: objects[0].n: missing (required by sphere_with_triangles)"),
    ('[[objects]]\nmaterial = "gold"\n',
     "scene.toml: objects[0]: expected exactly one of 'mesh' (a primitive or mesh data) or "
     "'file' (a mesh file)"),
    ('[[objects]]\nmesh = 3\n', "scene.toml: objects[0].mesh: expected a primitive name"),
    ('[[objects]]\nmesh = "cube"\npart = 1\n', "scene.toml: objects[0].part: only an object with 'file' has parts"),
    ('[[objects]]\nmesh = "cube"\ncrease_angle = 200\n',
     "scene.toml: objects[0].crease_angle: expected 0..180, got 200"),
    ('[[objects]]\nmesh = "cube"\ntransform = {scale = 0}\n',
     "scene.toml: objects[0].transform.scale: expected non-zero scale factors, got 0"),
    ('[[objects]]\nmesh = "cube"\ntransform = {rotate = [90, 0, 1]}\n',
     "scene.toml: objects[0].transform.rotate: expected [angle, x, y, z]"),
    ('[[objects]]\nmesh = "cube"\ntransform = {rotate = [90, 0, 0, 0]}\n',
     "scene.toml: objects[0].transform.rotate: the rotation axis must not be zero"),
    ('[[objects]]\nmesh = "cube"\ntransform = {translat = [1, 0, 0]}\n',
     "scene.toml: objects[0].transform.translat: unknown key; did you mean 'translate'?"),
    ('[[objects]]\nmesh = "cube"\ntransform = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]\n',
     "scene.toml: objects[0].transform[0]: expected 4 numbers, got [1, 0, 0]"),
    ('[[objects]]\nmesh = "cube"\ntransform = [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]\n',
     "scene.toml: objects[0].transform: the 3x3 part is singular"),
    ('[[objects]]\nmesh = {vertices = [[0, 0, 0]], faces = [[0, 1, 2]]}\n',
     "scene.toml: objects[0].mesh: faces[0]: index out of range 0..0: [0 1 2]"),
    ('[[objects]]\nmesh = {vertices = [[0, 0, "x"]], faces = []}\n',
     "scene.toml: objects[0].mesh.vertices[0][2]: expected a number, got 'x'"),
    ('[[objects]]\nmesh = {vertices = [[0, 0, 0]], faces = []}\n',
     "scene.toml: objects[0].mesh.faces: expected at least one triangle"),
    ('[[objects]]\nmesh = {vertices = [[0, 0, 0]]}\n', "scene.toml: objects[0].mesh.faces: missing (required)"),
    ('camera = 3\n', "scene.toml: camera: expected a table, got 3"),
    ('lights = 3\n', "scene.toml: lights: expected a list of tables ([[lights]]), got 3"),
])
def test_error_messages_name_file_key_path_and_expectation(text, message):
    assert err(text).startswith(message)


def test_syntax_errors_name_the_file_and_line(tmp_path):
    p = tmp_path / "broken.toml"
    p.write_text('[camera]\nfov = = 3\n')
    with pytest.raises(SceneError, match=r"broken\.toml: not valid TOML: .*line 2"):
        load_scene(p)
    p = tmp_path / "broken.json"
    p.write_text('{\n  "camera": {\n    "fov": 30,\n  }\n}\n')
    with pytest.raises(SceneError, match=r"broken\.json:4: not valid JSON"):
        load_scene(p)
    with pytest.raises(SceneError, match=r"scene\.yaml: expected a \.toml or \.json scene file"):
        load_scene(tmp_path / "scene.yaml")
    with pytest.raises(SceneError, match=r"absent\.toml: cannot read"):
        load_scene(tmp_path / "absent.toml")


def test_errors_from_a_file_start_with_its_path(tmp_path):
    p = tmp_path / "scene.toml"
    p.write_text(SPOTS + '[[lights]]\ntype = "spot"\ncutoff = 120\n')
    with pytest.raises(SceneError) as e:
        load_scene(p)
    assert str(e.value) == f"{p}: lights[2].cutoff: expected 0..90 or 180, got 120"
    assert isinstance(e.value, ValueError)


def test_json_errors_use_the_same_key_paths():
    assert err('{"lights": [{"type": "spot", "cutoff": 120}]}', "json") == \
        "scene.json: lights[0].cutoff: expected 0..90 or 180, got 120"
    assert err('{"camera": {"aspect": null}}', "json") == \
        "scene.json: camera.aspect: expected a number, got None"


def test_mesh_file_errors_carry_both_the_scene_key_and_the_file_line(tmp_path):
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    (tmp_path / "s.toml").write_text('[[objects]]\nfile = "bad.obj"\n')
    with pytest.raises(SceneError, match=r"s\.toml: objects\[0\]\.file: .*bad\.obj:4: f: v index 7 "
                                         r"out of range 1\.\.3"):
        load_scene(tmp_path / "s.toml")
    (tmp_path / "t.toml").write_text('[[objects]]\nfile = "nowhere.obj"\n')
    with pytest.raises(SceneError, match=r"t\.toml: objects\[0\]\.file: .*nowhere\.obj: no such file"):
        load_scene(tmp_path / "t.toml")
    save_obj(tmp_path / "one.obj", [cube()])
    (tmp_path / "u.toml").write_text('[[objects]]\nfile = "one.obj"\npart = 3\n')
    with pytest.raises(SceneError, match=r"u\.toml: objects\[0\]\.part: expected 0\.\.0 \(one\.obj has 1 "
                                         r"parts\), got 3"):
        load_scene(tmp_path / "u.toml")


def test_scene_errors_are_value_errors_and_cylinders_round_trip():
    assert issubclass(SceneError, ValueError)
    s = Scene()
    s.add(cylinder(segments=5))
    back = loads_scene(dumps_toml(scene_to_dict(s)))
    np.testing.assert_array_equal(back.objects[0].mesh.vertices, s.objects[0].mesh.vertices)


def test_documented_example_paths_and_bare_names_load_outside_the_repository(tmp_path,
                                                                              monkeypatch):
    from shadelab.scene.files import BUILTIN_SCENES, builtin_scenes
    monkeypatch.chdir(tmp_path)                          # no examples/ folder here
    assert "spotlight.toml" in builtin_scenes()
    a = load_scene("examples/spotlight.toml")
    b = load_scene("spotlight")
    c = load_scene(BUILTIN_SCENES / "spotlight.toml")
    assert len(a.lights) == len(b.lights) == len(c.lights) > 0


def test_a_missing_scene_names_the_built_in_ones(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(SceneError, match="built-in scenes: .*spotlight.toml"):
        load_scene("examples/no_such_scene.toml")
    with pytest.raises(SceneError, match="built-in scene .*spotlight.toml"):
        load_scene("no_such_scene")
    with pytest.raises(SceneError, match="cannot read") as err:     # a real path: no fallback
        load_scene(tmp_path / "elsewhere" / "spotlight.toml")
    assert "built-in" not in str(err.value)
