"""Per-vertex colours through ``Material.color_material`` (OpenGL's
glColorMaterial) in ``shadelab.render``, against Mesa drawing the same
triangles with GL_COLOR_MATERIAL; unlit colours as they are; scene files."""

import numpy as np
import pytest

import shadelab
from shadelab.scene import Camera, LightModel, Material, Mesh, PointLight, Scene
from shadelab.scene.files import scene_from_dict, scene_to_dict
from shadelab.scene.primitives import uv_sphere
from tests.oracles import mesa

W, H = 160, 120
MODES = ["diffuse", "emission", "none", "ambient_and_diffuse", "specular"]


def _objects():
    out = []
    for k, mode in enumerate(MODES):
        s = uv_sphere(0.45, 24, 12)
        v = s.vertices + [-2.0 + 1.0 * k, 0.15 * (k % 2), 0.0]
        colors = 0.5 + 0.5 * s.normals[:, [1, 2, 0]]
        if mode == "emission":
            mat = Material.unlit()
        else:
            mat = Material(ambient=(0.2, 0.2, 0.2), diffuse=(0.6, 0.5, 0.4),
                           specular=(0.5, 0.5, 0.5), shininess=30, color_material=mode)
        out.append((Mesh(v, s.faces, s.normals, colors), mat))
    return out


def _scene():
    sc = Scene(camera=Camera(eye=(0, 0, 4), target=(0, 0, 0), fov=40, near=0.5, far=10),
               lights=[PointLight((2, 2, 3))], light_model=LightModel(ambient=(0.2, 0.2, 0.2)))
    for mesh, mat in _objects():
        sc.add(mesh, mat)
    return sc


def draw_with_color_material(gl, objects):
    """The same spheres in immediate mode, GL_SMOOTH, GL_COLOR_MATERIAL per object."""
    gl.glClearColor(0, 0, 0, 0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(40.0, W / H, 0.5, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.gluLookAt(0, 0, 4, 0, 0, 0, 0, 1, 0)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glLightfv(gl.GL_LIGHT0, gl.GL_POSITION, (2.0, 2.0, 3.0, 1.0))
    gl.glLightModelfv(gl.GL_LIGHT_MODEL_AMBIENT, (0.2, 0.2, 0.2, 1.0))
    modes = {"diffuse": gl.GL_DIFFUSE, "emission": gl.GL_EMISSION, "specular": gl.GL_SPECULAR,
             "ambient_and_diffuse": gl.GL_AMBIENT_AND_DIFFUSE, "ambient": gl.GL_AMBIENT}
    for v, n, c, f, mat, mode in objects:
        gl.glDisable(gl.GL_COLOR_MATERIAL)
        for pname, value in (("GL_AMBIENT", mat["ambient"]), ("GL_DIFFUSE", mat["diffuse"]),
                             ("GL_SPECULAR", mat["specular"]), ("GL_EMISSION", mat["emission"])):
            gl.glMaterialfv(gl.GL_FRONT_AND_BACK, getattr(gl, pname), (*value, 1.0))
        gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, mat["shininess"])
        if mode != "none":
            gl.glColorMaterial(gl.GL_FRONT_AND_BACK, modes[mode])
            gl.glEnable(gl.GL_COLOR_MATERIAL)
        gl.glBegin(gl.GL_TRIANGLES)
        for tri in f:
            for i in tri:
                gl.glColor3f(*c[i])
                gl.glNormal3f(*n[i])
                gl.glVertex3f(*v[i])
        gl.glEnd()


@pytest.mark.mesa
def test_color_material_matches_mesa():
    objects = [(m.vertices.tolist(), m.normals.tolist(), m.colors.tolist(), m.faces.tolist(),
                {k: list(getattr(mat, k)) if k != "shininess" else mat.shininess
                 for k in ("ambient", "diffuse", "specular", "emission", "shininess")},
                mat.color_material) for m, mat in _objects()]
    ref = mesa.render(draw_with_color_material, W, H, args=(objects,))[::-1, :, :3].astype(int)
    ours = shadelab.render(_scene(), W, H, shading="gouraud").to_uint8().astype(int)
    ca, cb = ours.any(axis=2), ref.any(axis=2)
    assert cb.sum() > 3000
    assert (ca != cb).sum() <= 0.002 * cb.sum()
    d = np.abs(ours - ref).max(axis=2)
    assert np.mean(d <= 1) >= 0.999


def test_each_mode_uses_the_colours():
    """Each object alone, with its colour-material mode and with colours unused:
    only "none" gives the same picture."""
    for (mesh, mat), mode in zip(_objects(), MODES):
        imgs = []
        for m in (mat, Material(**{**mat.__dict__, "color_material": "none"})):
            c = mesh.vertices.mean(axis=0)
            sc = Scene(camera=Camera(eye=tuple(c + [0, 0, 2]), target=tuple(c), fov=40),
                       lights=[PointLight(tuple(c + [1, 1, 2]))])
            sc.add(mesh, m)
            imgs.append(shadelab.render(sc, 48, 36, shading="phong").color)
        assert max(imgs[0].max(), imgs[1].max()) > 0.2     # the sphere is in view
        assert (np.abs(imgs[0] - imgs[1]).max() > 0.05) == (mode != "none"), mode


@pytest.mark.parametrize("shading", ["flat", "gouraud", "phong"])
def test_unlit_shows_the_colours_as_they_are(shading):
    """A flat-coloured quad with Material.unlit: every covered pixel is its colour,
    whatever the lights and the global ambient."""
    v = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0.0]])
    colors = np.tile([0.3, 0.6, 0.9], (4, 1))
    sc = Scene(camera=Camera(eye=(0, 0, 3), fov=60), lights=[PointLight((0, 0, 2))],
               light_model=LightModel(ambient=(0.5, 0.5, 0.5)))
    sc.add(Mesh(v, [[0, 1, 2], [0, 2, 3]], np.tile([0, 0, 1.0], (4, 1)), colors), Material.unlit())
    img = shadelab.render(sc, 40, 30, shading=shading)
    assert img.coverage.sum() > 300
    assert np.allclose(img.color[img.coverage], [0.3, 0.6, 0.9], atol=1e-6)


def test_color_material_in_scene_files():
    sc = _scene()
    d = scene_to_dict(sc)
    back = scene_from_dict(d)
    assert [o.material.color_material for o in back.objects] == MODES
    d["materials"][next(iter(d["materials"]))]["color_material"] = "emissive"
    with pytest.raises(ValueError, match="color_material.*did you mean 'emission'"):
        scene_from_dict(d)
    with pytest.raises(ValueError, match="color_material"):
        Material(color_material="glow")


def test_colours_given_to_a_primitive_survive_a_save(tmp_path):
    from shadelab.scene.files import load_scene, save_scene
    ball = uv_sphere(1.0, 8, 4)
    ball.colors = 0.5 + 0.5 * ball.normals
    sc = Scene()
    sc.add(ball, Material.unlit())
    save_scene(sc, tmp_path / "coloured.toml")
    back = load_scene(tmp_path / "coloured.toml")
    assert np.allclose(back.objects[0].mesh.colors, ball.colors)
    assert back.objects[0].material.color_material == "emission"
