"""The built-in Cornell box against the published numbers."""

import hashlib
import json
import re
from importlib import resources

import numpy as np
import pytest

from shadelab.radiosity.patches import subdivide, surfaces_from_scene
from shadelab.radiosity.raycast import raycast_form_factors
from shadelab.scene.cornell import CORNELL_SURFACES, cornell_box, cornell_box_data


def test_package_data_is_the_published_file():
    data = resources.files("shadelab.scene").joinpath("data")
    raw = data.joinpath("cornell_box.json").read_bytes()
    src = data.joinpath("cornell_box.SOURCE.txt").read_text()
    assert "graphics.cornell.edu" in src
    # the repository's copy is the file as received: its digest is recorded beside it
    recorded = re.search(r"SHA-256\s+([0-9a-f]{64})", src)
    assert recorded and hashlib.sha256(raw).hexdigest() == recorded.group(1)
    d = cornell_box_data()
    assert d == json.loads(raw)
    assert set(d) >= {"camera", "surfaces", "blocks", "materials_rgb_approx"}


def _objects(scene):
    return {o.name: o for o in scene.objects}


def test_geometry_is_the_published_geometry():
    d = cornell_box_data()
    objs = _objects(cornell_box())
    for name in CORNELL_SURFACES:
        if name == "ceiling":
            continue
        quad = np.array(d["surfaces"][name]["quad"])
        v = objs[name].mesh.vertices
        # the same four corners (in either winding)
        assert sorted(map(tuple, np.round(v, 9))) == sorted(map(tuple, np.round(quad, 9)))
    # the ceiling: the published quad minus the lamp
    ceil = np.array(d["surfaces"]["ceiling"]["quad"])
    lamp = np.array(d["surfaces"]["light"]["quad"])
    area = lambda q: 0.5 * np.linalg.norm(np.cross(q[2] - q[0], q[1] - q[0]) +
                                          np.cross(q[3] - q[0], q[2] - q[0]))
    assert objs["ceiling"].mesh.areas.sum() == pytest.approx(area(ceil) - area(lamp), rel=1e-12)
    for name, blk in d["blocks"].items():
        m = objs[name].mesh
        top = np.array(blk["top"])
        ys = np.unique(np.round(m.vertices[:, 1], 9))
        assert list(ys) == [0.0, top[0, 1]] and top[0, 1] == blk["height"]
        assert len(m.faces) == 10                       # top + four sides, two triangles each


def test_surfaces_face_into_the_room():
    scene = cornell_box(closed=True)
    centre = np.array([278.0, 274.4, 279.6])
    for o in scene.objects:
        m = o.mesh
        c = m.vertices[m.faces].mean(axis=1)
        n = m.face_normals
        if o.name.endswith("block"):
            inside = m.vertices.mean(axis=0) * [1, 0, 1] + [0, m.vertices[:, 1].max() / 2, 0]
            assert np.all(np.einsum("ij,ij->i", n, c - inside) > 0), o.name
        else:
            assert np.all(np.einsum("ij,ij->i", n, centre - c) > 0), o.name


def test_materials_and_camera():
    d = cornell_box_data()
    rgb = d["materials_rgb_approx"]
    objs = _objects(cornell_box())
    assert objs["left_wall_red"].material.diffuse == tuple(rgb["red"])
    assert objs["right_wall_green"].material.diffuse == tuple(rgb["green"])
    assert objs["floor"].material.diffuse == tuple(rgb["white"])
    assert objs["light"].material.emission == tuple(rgb["light_emission"])
    cam = cornell_box().camera
    assert cam.eye == tuple(d["camera"]["position"])
    assert cam.fov == pytest.approx(2 * np.degrees(np.arctan(0.0125 / 0.035)))
    # x = 0 (green) is on the camera's right: the view matrix maps it to +x
    p = cam.view_matrix() @ np.array([0.0, 273.0, 279.6, 1.0])
    assert p[0] > 0
    local = cornell_box(local_light=True)
    assert len(local.lights) == 1


def test_closed_box_is_an_enclosure():
    """With the front wall every ray from a patch lands on the front of some
    patch: rows of ray-cast form factors sum to 1 (the floor is left out: under
    the blocks it looks into their open bottoms)."""
    P = subdivide(surfaces_from_scene(cornell_box(closed=True)), count=80)
    F = raycast_form_factors(P, rays=1024)
    off_floor = ~P.surface_mask("floor")
    assert np.abs(F.sum(axis=1)[off_floor] - 1).max() < 1e-9
    open_box = subdivide(surfaces_from_scene(cornell_box()), count=80)
    Fo = raycast_form_factors(open_box, rays=1024)
    assert Fo.sum(axis=1).min() < 0.9            # the open front lets light out


def test_lamp_spectrum_samples_through_the_colour_module():
    from shadelab.scene.cornell import lamp_rgb_from_samples
    rgb = lamp_rgb_from_samples()
    stand_in = np.array(cornell_box_data()["materials_rgb_approx"]["light_emission"]) / 17.0
    assert rgb[0] == 1.0 and rgb[0] > rgb[1] > rgb[2] > 0          # orange, as the stand-in
    assert np.all(np.abs(rgb - stand_in) < 0.25)
