"""Shadow maps in the rasterizer against the ray tracer's hard shadows, and closed forms.

The measure of the agreement (issue 13, section 5): each renderer's pixels are
classified lit or shadowed by comparing its render with shadows to its render
without (darker by more than 3/255 in every channel: shadowed); on the pixels
farther than 2 pixels from a shadow edge of the ray tracer's classification, at
least 98 % must agree.
"""

import numpy as np
import pytest

from shadelab import render
from shadelab.raster import shadow
from shadelab.raster.scene import gather
from shadelab.raster.scene import render as raster
from shadelab.raytrace import render as trace
from shadelab.scene import (Camera, DirectionalLight, LightModel, Material, PointLight, Scene,
                            SpotLight)
from shadelab.scene.files import loads_scene
from shadelab.scene.mesh import Mesh
from shadelab.scene.primitives import cube, plane, uv_sphere
from shadelab.scene.shapes import RectLight

W, H = 128, 96


def _at(x, y, z):
    T = np.identity(4)
    T[:3, 3] = (x, y, z)
    return T


def _scene(lights, eye=(0.0, 3.0, 6.0)):
    # the ray tracer always lights with a local viewer; so does this scene
    s = Scene(Camera(eye=eye, target=(0, 0, 0), fov=45), lights,
              light_model=LightModel(ambient=0.15, specular="phong", local_viewer=True),
              background=(0.1, 0.1, 0.15))
    s.add(plane(8.0, 8), Material(diffuse=0.8, specular=0.1, shininess=10), transform=_at(0, -1, 0))
    return s


def spot_scene():
    s = _scene([SpotLight((1.0, 5.0, 1.0), direction=(-0.2, -1, -0.2), cutoff=40, exponent=2)])
    s.add(uv_sphere(0.7, 48, 24), Material(diffuse=(0.8, 0.2, 0.2), specular=0.5, shininess=30))
    return s


def directional_scene():
    s = _scene([DirectionalLight((1.0, -0.8, -0.5), intensity=0.9)])
    s.add(uv_sphere(0.6, 48, 24), Material(diffuse=(0.2, 0.7, 0.3), specular=0.4, shininess=20),
          transform=_at(-0.8, -0.2, 0.3))
    s.add(cube(0.8), Material(diffuse=(0.3, 0.4, 0.9), specular=0.2, shininess=10),
          transform=_at(1.0, -0.6, -0.5))
    return s


def point_scene():
    """A point light among objects on four sides: its shadows fall on every face of the
    cube map but the top."""
    s = _scene([PointLight((0.0, 0.6, 0.0), intensity=0.9)], eye=(0.5, 6.0, 3.0))
    for i, (x, z) in enumerate([(1.6, 0.0), (-1.6, 0.3), (0.2, 1.7), (-0.3, -1.6)]):
        mesh = uv_sphere(0.4, 32, 16) if i % 2 else cube(0.6)
        s.add(mesh, Material(diffuse=(0.7, 0.6, 0.3), specular=0.3, shininess=20),
              transform=_at(x, -0.6, z))
    return s


SCENES = {"spot": spot_scene, "directional": directional_scene, "point": point_scene}


def _shadowed(lit, unlit_or_shadowed):
    a = lit.to_uint8().astype(int)
    b = unlit_or_shadowed.to_uint8().astype(int)
    return (b - a).max(-1) < -3


def _far_from_edges(mask, d=2):
    """Pixels farther than ``d`` pixels (chessboard distance) from a change of ``mask``."""
    edge = np.zeros_like(mask)
    edge[:, 1:] |= mask[:, 1:] != mask[:, :-1]
    edge[:, :-1] |= mask[:, 1:] != mask[:, :-1]
    edge[1:] |= mask[1:] != mask[:-1]
    edge[:-1] |= mask[1:] != mask[:-1]
    near = edge.copy()
    for _ in range(d):
        grown = near.copy()
        grown[1:] |= near[:-1]
        grown[:-1] |= near[1:]
        grown[:, 1:] |= grown[:, :-1]
        grown[:, :-1] |= grown[:, 1:]
        near = grown
    return ~near


def _agreement(s, shading="phong", **options):
    ra = _shadowed(raster(s, W, H, shading=shading), raster(s, W, H, shading=shading,
                                                             shadows=True, **options))
    rt = _shadowed(trace(s, W, H, shadows=False, max_depth=1),
                   trace(s, W, H, shadows=True, max_depth=1))
    far = _far_from_edges(rt)
    # and of the shadowed pixels, how many the rasterizer shadows too (a picture without
    # shadows would agree on most pixels of a scene that has few)
    return (ra == rt)[far].mean(), rt.mean(), ra.mean(), (ra & rt)[far].sum() / rt[far].sum()


@pytest.mark.parametrize("name", sorted(SCENES))
def test_agrees_with_ray_traced_hard_shadows(name, record_property):
    agree, rt_frac, ra_frac, found = _agreement(SCENES[name]())
    record_property(f"{name}_agreement", float(agree))
    print(f"{name}: {agree:.4f} of pixels > 2 px from a shadow edge agree lit/shadowed, "
          f"{found:.4f} of the shadowed ones (shadowed: ray tracer {rt_frac:.3f}, raster "
          f"{ra_frac:.3f})")
    assert rt_frac > 0.015, "the scene must have shadows to compare"
    assert agree >= 0.98
    assert found >= 0.95


def test_gouraud_shadows_are_per_vertex():
    """Gouraud shading evaluates the lights (and so the shadows) at the vertices: on a
    finely divided floor the shadow is still where the ray tracer puts it."""
    s = spot_scene()
    s.objects[0].mesh = plane(8.0, 96)
    agree, _, ra_frac, found = _agreement(s, shading="gouraud")
    assert ra_frac > 0.01
    assert agree >= 0.95 and found >= 0.8


@pytest.mark.parametrize("shading", ["phong", "gouraud", "flat"])
@pytest.mark.parametrize("mesh", ["faceted sphere", "cube"])
def test_unoccluded_scene_is_byte_identical(shading, mesh):
    """A convex object alone with faceted normals: nothing stands between a lit
    point and a light (the faces turned away from a light get none of it), so
    shadows change no byte. (A smooth-shaded sphere's terminator is another matter:
    there the interpolated normal faces a light that the facet itself turns away
    from, and the facet is in the sphere's shadow, as it is for the ray tracer.)"""
    s = Scene(Camera(eye=(0.5, 1.5, 4.0), target=(0, 0, 0)),
              [SpotLight((2.0, 3.0, 2.0), direction=(-2, -3, -2), cutoff=35, exponent=1),
               PointLight((-3, 1, 2), intensity=0.5), DirectionalLight((0.3, -1, -0.2))],
              light_model=LightModel(ambient=0.1, local_viewer=True))
    if mesh == "cube":
        s.add(cube(1.2), Material(diffuse=0.6, specular=0.3, shininess=10))
    else:
        m = uv_sphere(0.8, 40, 20)
        s.add(Mesh(m.vertices, m.faces).with_normals(0.0),
              Material(diffuse=(0.8, 0.3, 0.2), specular=0.5, shininess=30))
    a = raster(s, W, H, shading=shading)
    b = raster(s, W, H, shading=shading, shadows=True)
    assert np.array_equal(a.color, b.color)
    assert b.info["shadows"] and b.info["shadow_s"] >= 0


def test_receiver_fully_behind_an_occluder_gets_only_ambient():
    """A receiver wholly in the shadow of a larger plane: exactly the picture of the
    same scene whose light has no diffuse or specular part."""
    def scene(diffuse):
        s = Scene(Camera(eye=(0.0, 2.0, 2.5), target=(0, 0, 0), fov=40),
                  [DirectionalLight((0.0, -1.0, 0.0), ambient=(0.2, 0.2, 0.2),
                                    diffuse=(diffuse,) * 3, specular=(diffuse,) * 3)],
                  light_model=LightModel(ambient=0.05))
        s.add(plane(2.0, 4), Material(diffuse=0.9, specular=0.5, shininess=10))
        s.add(plane(6.0), Material(diffuse=0.5), transform=_at(0, 3.0, 0))   # out of view
        return s
    shadowed = raster(scene(1.0), W, H, shadows=True)
    dark = raster(scene(0.0), W, H)
    lit = raster(scene(1.0), W, H)
    seen = dark.coverage
    assert seen.mean() > 0.3
    assert np.array_equal(shadowed.color[seen], dark.color[seen])
    assert (lit.color[seen] > dark.color[seen] + 0.2).all()


def _maps(s, **kw):
    sg = gather(s)
    return shadow.build(s, sg.vertices, sg.faces, s.camera.view_matrix(), size=128,
                        cube_size=64, **kw)


def test_visibility_kernel_matches_reference():
    s = spot_scene()
    s.lights += [DirectionalLight((0.5, -1, 0.2)), PointLight((0.5, 0.8, 0.5)),
                 RectLight((-1.0, 3.0, 0.5), (0.8, 0, 0), (0, 0, 0.8))]
    maps = _maps(s, pcf=3)
    sizes = [128, 128] + [64] * 12                  # spot, directional, two cube maps
    assert maps.depth.shape == (sum(S * S for S in sizes),)
    assert [maps.face(f).shape for f in range(14)] == [(S, S) for S in sizes]
    rng = np.random.default_rng(4)
    view = s.camera.view_matrix()
    Pw = rng.uniform((-3, -1.0, -3), (3, 1, 3), (300, 3))
    Pw[::2, 1] = -1.0                       # half of them on the floor
    P = (Pw @ view[:3, :3].T + view[:3, 3]).astype(np.float32)
    N = rng.normal(size=(300, 3)).astype(np.float32)
    N[::2] = view[:3, 1]
    fast = maps.visibility(P, N)
    ref = shadow.visibility_reference(maps, P, N)
    assert fast.shape == (300, 4)
    assert (np.abs(fast - ref) < 1e-6).mean() >= 0.99
    assert ((fast > 0) & (fast < 1)).any() and (fast == 0).any() and (fast == 1).any()


def test_pcf_softens_the_edge_only():
    s = spot_scene()
    hard = raster(s, W, H, shadows=True)
    soft = raster(s, W, H, shadows=True, shadow_pcf=7)
    none = raster(s, W, H)
    h, f = _shadowed(none, hard), _shadowed(none, soft)
    far = _far_from_edges(h, 3)
    assert (h == f)[far].mean() >= 0.99
    # in between: pixels darker than lit and lighter than the hard shadow's umbra
    d = np.abs(soft.color - hard.color).max(-1)
    assert (d > 0.02).sum() > 20


def test_area_light_penumbra_follows_the_ray_tracer():
    """An area light's soft shadow, approximated by a filter as wide as the light's
    penumbra (percentage-closer soft shadows), against the ray tracer's 64 shadow rays."""
    def scene(size):
        s = _scene([RectLight((0.5, 3.0, 0.5), (size, 0, 0), (0, 0, size), samples=64,
                              visible=False, intensity=0.9)])
        s.add(uv_sphere(0.6, 48, 24), Material(diffuse=(0.8, 0.2, 0.2)), transform=_at(0, -0.2, 0))
        return s
    s = scene(1.2)
    rt = trace(s, W, H, max_depth=1, light_jitter=False).to_uint8().astype(int)
    ra = raster(s, W, H, shadows=True).to_uint8().astype(int)
    hard = raster(scene(1e-3), W, H, shadows=True).to_uint8().astype(int)
    soft_rt = np.abs(rt - hard).max(-1) > 6        # where the area light's shadow differs
    err_soft = np.abs(ra - rt).max(-1)[soft_rt].mean()
    err_hard = np.abs(hard - rt).max(-1)[soft_rt].mean()
    print(f"area light: mean |raster - ray tracer| {err_soft:.1f}/255 on the penumbra "
          f"(hard shadow map: {err_hard:.1f}/255)")
    assert soft_rt.sum() > 50
    assert err_soft < 0.6 * err_hard


def test_scene_file_render_table():
    text = """
[camera]
eye = [0.0, 3.0, 6.0]
[[lights]]
type = "spot"
position = [1.0, 5.0, 1.0]
direction = [-0.2, -1.0, -0.2]
cutoff = 40.0
[render]
shadows = true
[[objects]]
mesh = "plane"
size = 8.0
transform = {translate = [0.0, -1.0, 0.0]}
[[objects]]
mesh = "uv_sphere"
radius = 0.7
"""
    s = loads_scene(text)
    assert s.render_options == {"shadows": True}
    a = render(s, W, H)
    assert a.info["shadows"]
    assert np.array_equal(a.color, render(s, W, H, shadows=True).color)
    assert not np.array_equal(a.color, render(s, W, H, shadows=False).color)
    with pytest.raises(Exception, match="render"):
        loads_scene(text.replace("shadows = true", "shadow = true"))


def test_bad_options_are_clear_errors():
    s = spot_scene()
    with pytest.raises(ValueError, match="shadow_pcf"):
        raster(s, 16, 12, shadows=True, shadow_pcf=2)
    with pytest.raises(TypeError, match="shadows"):
        raster(s, 16, 12, shadows="yes")
    with pytest.raises(ValueError, match="size"):
        raster(s, 16, 12, shadows=True, shadow_size=4)
    from shadelab.lighting.kernels import shade_fast
    from shadelab.lighting.packing import pack_lights, pack_materials, pack_model
    with pytest.raises(ValueError, match="vis"):
        shade_fast(np.zeros((4, 3)), np.ones((4, 3)), 0, pack_lights(s.lights),
                   pack_materials([Material()]), pack_model(LightModel()),
                   vis=np.ones((4, 2), np.float32))
