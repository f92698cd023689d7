"""A material's map_Ks, map_Ns, map_Ke and map_d in the rasterizer: closed forms.

A constant map is the scalar coefficient it multiplies, so the picture must equal
that of the map-free material with the product; map_d's zero texels show what
is behind; a checker map_Ks lights the highlight only on its white squares.
"""

import numpy as np
import pytest

from shadelab.raster.scene import render as raster
from shadelab.scene import Camera, Material, Scene
from shadelab.scene import primitives as P
from shadelab.scene.lights import DirectionalLight, PointLight
from shadelab.texture import Texture

W, H = 64, 48
FACE_Z = np.array([[1.0, 0, 0, 0], [0, 0, -1, 0], [0, 1, 0, 0], [0, 0, 0, 1]])   # +y -> +z
BG = (0.1, 0.2, 0.3)


def _scene(material, shading_light=None):
    s = Scene(camera=Camera(eye=(0.0, 0.0, 3.0), fov=45),
              lights=[shading_light or PointLight(position=(0.3, 0.2, 1.5))])
    s.background = BG
    s.add(P.plane(size=2.0), material, transform=FACE_Z)
    return s


def _const(value, channels=3):
    return Texture.from_array(np.full((4, 4, channels), value, np.float32))


def _checker(n=4, lo=0.0, hi=1.0):
    k = (np.indices((n, n)).sum(0) % 2).astype(bool)
    return np.where(k, hi, lo).astype(np.float32), k


BASE = {"diffuse": (0.6, 0.4, 0.2), "specular": (0.9, 0.8, 0.7), "shininess": 30.0,
        "emission": (0.1, 0.05, 0.0)}


@pytest.mark.parametrize("maps, scalars", [
    ({"map_Ks": 0.5}, {"specular": (0.45, 0.4, 0.35)}),
    ({"map_Ns": 0.25}, {"shininess": 7.5}),
    ({"map_Ke": 0.5}, {"emission": (0.05, 0.025, 0.0)}),
    ({"map_d": 0.5}, {"alpha": 0.5}),
])
def test_a_constant_map_is_the_scalar_coefficient(maps, scalars):
    # float maps: the texels are 0.5 and 0.25 exactly, so are the products
    mapped = _scene(Material(**BASE, **{k: _const(v) for k, v in maps.items()}))
    plain = _scene(Material(**{**BASE, **scalars}))
    a, b = raster(mapped, W, H, "phong"), raster(plain, W, H, "phong")
    assert (a.coverage == b.coverage).all() and a.coverage.sum() > 500
    np.testing.assert_allclose(a.color, b.color, atol=2e-6)


def test_map_d_zero_shows_the_background_and_cuts_coverage():
    d, _ = _checker()
    s = _scene(Material(**BASE, map_d=Texture.from_array(d, mag_filter="NEAREST",
                                                        min_filter="NEAREST")))
    im = raster(s, W, H, "phong")
    full = raster(_scene(Material(**BASE)), W, H, "phong")
    inside = full.coverage
    # which checker square each covered pixel is in, from the texel the pixel centre reads
    cut = inside & ~im.coverage
    kept = inside & im.coverage
    assert 0.4 < cut.sum() / inside.sum() < 0.6
    np.testing.assert_array_equal(im.color[cut], np.broadcast_to(np.float32(BG), (cut.sum(), 3)))
    # the opaque squares are the material unblended
    np.testing.assert_allclose(im.color[kept], full.color[kept], atol=2e-6)


def test_a_cut_out_shows_what_is_behind_it():
    d, _ = _checker()
    s = _scene(Material(**BASE, map_d=Texture.from_array(d, mag_filter="NEAREST",
                                                        min_filter="NEAREST")))
    back = np.array([[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -1.0], [0, 0, 0, 1]]) @ FACE_Z
    s.add(P.plane(size=6.0), Material(diffuse=(0.0, 0.9, 0.0), ambient=0.0), transform=back)
    im = raster(s, W, H, "phong")
    front_only = raster(_scene(Material(**BASE, map_d=Texture.from_array(
        d, mag_filter="NEAREST", min_filter="NEAREST"))), W, H, "phong")
    cut = raster(_scene(Material(**BASE)), W, H, "phong").coverage & ~front_only.coverage
    # green (the plane behind) through every cut-out pixel, none of the sheet's red
    assert cut.sum() > 200
    assert (im.color[cut][:, 1] > 0.3).all() and (im.color[cut][:, 0] == 0).all()


def test_a_checker_map_ks_lights_the_highlight_only_on_white_squares():
    ks, _ = _checker(lo=0.0, hi=1.0)
    tex = Texture.from_array(np.repeat(ks[..., None], 3, axis=2), mag_filter="NEAREST",
                             min_filter="NEAREST")
    light = DirectionalLight(direction=(0.0, 0.0, -1.0))     # highlight over the whole sheet
    m = {"diffuse": (0.3, 0.3, 0.3), "specular": (0.7, 0.7, 0.7), "shininess": 2.0, "ambient": 0.0}
    im = raster(_scene(Material(**m, map_Ks=tex), light), W, H, "phong")
    lit = raster(_scene(Material(**m), light), W, H, "phong")
    dull = raster(_scene(Material(**{**m, "specular": 0.0}), light), W, H, "phong")
    inside = lit.coverage
    same_lit = np.abs(im.color - lit.color).max(axis=2) <= 2e-6
    same_dull = np.abs(im.color - dull.color).max(axis=2) <= 2e-6
    # every pixel is one or the other, about half each, and the two differ everywhere
    assert (np.abs(lit.color - dull.color).max(axis=2)[inside] > 0.1).all()
    assert (same_lit | same_dull)[inside].mean() > 0.97     # texel edges filtered NEAREST
    assert 0.4 < same_lit[inside].mean() < 0.6


@pytest.mark.parametrize("shading", ["flat", "gouraud"])
@pytest.mark.parametrize("maps, scalars", [
    ({"map_Ks": 0.5}, {"specular": (0.45, 0.4, 0.35)}),
    ({"map_Ns": 0.25}, {"shininess": 7.5}),
    ({"map_Ke": 0.5}, {"emission": (0.05, 0.025, 0.0)}),
    ({"map_d": 0.5}, {"alpha": 0.5}),
])
def test_flat_and_gouraud_constant_maps_are_the_scalar_coefficient(shading, maps, scalars):
    # map_Ks, map_Ns and map_Ke per vertex (flat: per face centroid), map_d per pixel
    mapped = _scene(Material(**BASE, **{k: _const(v) for k, v in maps.items()}))
    plain = _scene(Material(**{**BASE, **scalars}))
    a, b = raster(mapped, W, H, shading), raster(plain, W, H, shading)
    assert (a.coverage == b.coverage).all() and a.coverage.sum() > 500
    np.testing.assert_allclose(a.color, b.color, atol=2e-6)


@pytest.mark.parametrize("shading", ["flat", "gouraud"])
def test_flat_and_gouraud_cut_out_per_pixel_as_phong(shading):
    # the opacity unit modulates each fragment's alpha: the holes are those of Phong shading
    d, _ = _checker()
    m = Material(**BASE, map_d=Texture.from_array(d, mag_filter="NEAREST", min_filter="NEAREST"))
    a, b = raster(_scene(m), W, H, shading), raster(_scene(m), W, H, "phong")
    full = raster(_scene(Material(**BASE)), W, H, shading)
    assert (a.coverage == b.coverage).all()
    assert 0.4 < (full.coverage & ~a.coverage).sum() / full.coverage.sum() < 0.6
    np.testing.assert_array_equal(a.color[~a.coverage],
                                  np.broadcast_to(np.float32(BG), ((~a.coverage).sum(), 3)))


def test_an_obj_with_all_four_maps_loads_and_renders(tmp_path):
    # an OBJ/MTL as other tools write it: PNG maps (map_d an RGBA image's alpha), Ke set
    from PIL import Image as PILImage

    from shadelab.raytrace import render as trace
    from shadelab.scene.io import load_mesh

    k = (np.indices((4, 4)).sum(0) % 2).astype(bool)
    grey = np.where(k, 255, 0).astype(np.uint8)
    rgba = np.zeros((4, 4, 4), np.uint8)
    rgba[..., :3] = 200
    rgba[..., 3] = np.where(k, 255, 0)                  # see-through squares
    PILImage.fromarray(np.stack([grey] * 3, -1)).save(tmp_path / "ks.png")
    PILImage.fromarray(np.full((4, 4), 128, np.uint8)).save(tmp_path / "ns.png")
    PILImage.fromarray(np.full((4, 4, 3), 255, np.uint8)).save(tmp_path / "ke.png")
    PILImage.fromarray(rgba, "RGBA").save(tmp_path / "d.png")
    (tmp_path / "q.mtl").write_text(
        "newmtl q\nKa 0 0 0\nKd 0.6 0.4 0.2\nKs 0.8 0.8 0.8\nNs 40\nKe 0.1 0.1 0.1\nillum 2\n"
        "map_Ks ks.png\nmap_Ns ns.png\nmap_Ke ke.png\nmap_d -clamp on d.png\n")
    (tmp_path / "q.obj").write_text(
        "mtllib q.mtl\nv -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\nusemtl q\nf 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n")
    (mesh, mat), = load_mesh(tmp_path / "q.obj")
    assert set(mat.maps) == {"map_Ks", "map_Ns", "map_Ke", "map_d"}
    for tex in (mat.map_Ks, mat.map_d):                 # sharp squares: no filtering across
        tex.mag_filter = tex.min_filter = "NEAREST"
    a = raster(_scene_obj(mesh, mat), W, H, "phong")
    b = trace(_scene_obj(mesh, mat), W, H, shadows=False)
    # half the quad cut out, in both renderers, the background there
    opaque = raster(_scene_obj(mesh, Material(diffuse=mat.diffuse)), W, H, "phong")
    holes = opaque.coverage & ~a.coverage
    assert 0.4 < holes.sum() / opaque.coverage.sum() < 0.6
    assert (b.coverage != a.coverage).sum() <= 4
    np.testing.assert_array_equal(a.color[holes], np.broadcast_to(np.float32(BG), (holes.sum(), 3)))
    # where drawn, map_Ks and map_d are 1, map_Ke white, map_Ns 128/255: the scalar material
    n = float(np.float32(128 / 255)) * 40.0
    plain = raster(_scene_obj(mesh, mat.replace(map_Ks=None, map_Ns=None, map_Ke=None,
                                                map_d=None, shininess=n)), W, H, "phong")
    np.testing.assert_allclose(a.color[a.coverage], plain.color[a.coverage], atol=1e-5)


def _scene_obj(mesh, material):
    s = Scene(camera=Camera(eye=(0.0, 0.0, 3.0), fov=45),
              lights=[PointLight(position=(0.3, 0.2, 1.5))])
    s.background = BG
    s.add(mesh, material)
    return s


def test_transparent_objects_of_different_maps_are_sorted_together():
    # two half-transparent sheets, the far one with a map_d (another draw group): drawn in
    # one back-to-front order, the near sheet's colour lies over the far one's
    near = np.array([[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]]) @ FACE_Z
    far = np.array([[1.0, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -0.5], [0, 0, 0, 1]]) @ FACE_Z
    red = {"diffuse": (1.0, 0.0, 0.0), "ambient": 0.0}
    blue = {"diffuse": (0.0, 0.0, 1.0), "ambient": 0.0}

    def picture(far_material, first):
        s = Scene(camera=Camera(eye=(0.0, 0.0, 3.0), fov=45),
                  lights=[DirectionalLight(direction=(0.0, 0.0, -1.0))])
        s.background = (0.0, 0.0, 0.0)
        objs = [(P.plane(size=1.0), Material(**red, alpha=0.5), near),
                (P.plane(size=1.0), far_material, far)]
        for mesh, m, T in (objs if first == "near" else objs[::-1]):
            s.add(mesh, m, transform=T)
        return raster(s, W, H, "phong").color[H // 2, W // 2]

    mapped = Material(**blue, map_d=_const(0.5, 1))
    plain = Material(**blue, alpha=0.5)
    expect = picture(plain, "near")              # one group: sorted back to front
    for first in ("near", "far"):
        np.testing.assert_allclose(picture(mapped, first), expect, atol=1.5 / 255)
    assert expect[0] > expect[2] > 0.1           # red (near) over blue (far)


def _shadow_scene(sheet):
    # the floor y = 0 seen from above; a sheet at y = 2 over x in [3, 5], out of view,
    # casts its shadow along the light (-1, -1, 0) onto x in [1, 3]
    from shadelab.scene import LightModel

    s = Scene(camera=Camera(eye=(1.0, 3.0, 0.0), target=(1.0, 0.0, 0.0), up=(0, 0, -1)),
              lights=[DirectionalLight(direction=(-1.0, -1.0, 0.0))],
              light_model=LightModel(ambient=0.2))
    s.add(P.plane(size=8.0), Material(diffuse=(0.7, 0.7, 0.7), ambient=(1, 1, 1)))
    if sheet is not None:
        s.add(P.plane(size=2.0), sheet, transform=np.array(
            [[1.0, 0, 0, 4.0], [0, 1, 0, 2.0], [0, 0, 1, 0], [0, 0, 0, 1]]))
    return s


def test_shadow_maps_let_light_through_map_d_holes():
    # the depth passes alpha-test the cut-out: under it each floor pixel is lit or dark
    d = Texture.from_array(_checker(4)[0], mag_filter="NEAREST", min_filter="NEAREST")
    kw = {"shading": "phong", "shadows": True, "shadow_size": 256}
    lit = raster(_shadow_scene(None), 64, 64, **kw).color
    dark = raster(_shadow_scene(Material()), 64, 64, **kw).color
    cut = raster(_shadow_scene(Material(map_d=d)), 64, 64, **kw).color
    shade = np.abs(lit - dark).max(-1) > 0.1
    assert 0.2 < shade.mean() < 0.8
    as_lit = np.abs(cut - lit).max(-1) < 1e-6
    as_dark = np.abs(cut - dark).max(-1) < 1e-6
    assert as_lit[~shade].all()
    assert (as_lit | as_dark)[shade].mean() > 0.97
    assert 0.35 < as_lit[shade].mean() < 0.65
