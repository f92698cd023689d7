"""Textured per-pixel lighting (GL_PHONG_WIN) on shadelab.gl against Mesa's llvmpipe.

The oracle's GL_PHONG_WIN program (``tests/oracles/mesa.py``) lights per fragment
but samples no texture, so it cannot be the reference for a textured draw. These
programs light a flat surface with a directional light and an infinite viewer,
where the lighting equation gives the same colour at every vertex and every
pixel: Mesa's GL_SMOOTH with the texture is then the exact reference for our
GL_PHONG_WIN with the texture (interpolated normals, renormalised per pixel,
differ from the vertex normal only in float32's last bits). Agreement is
reported as in ``tests/conformance`` (fraction identical / within 1/255).
"""

import pytest

from tests.conformance.compare import agreement, render_mesa, render_shadelab
from tests.conformance.gl_cases import H, W, light, material
from tests.conformance.texture_cases import (
    _units_quad,
    camera,
    checker,
    clear,
    floor_camera,
    floor_quad,
    gradient,
    shadow_map,
    texture,
    tilted_quad,
)

pytestmark = pytest.mark.mesa


def _lit(gl, env, separate):
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.3, 0.4, 1.0, 0.0), diffuse=(1.0, 1.0, 1.0, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0))
    material(gl, diffuse=(0.8, 0.7, 0.6, 1.0), ambient=(0.2, 0.2, 0.2, 1.0),
             specular=(0.5, 0.5, 0.5, 1.0), shininess=8.0)
    if separate:
        gl.glLightModeli(gl.GL_LIGHT_MODEL_COLOR_CONTROL, gl.GL_SEPARATE_SPECULAR_COLOR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, env)


def _quad(gl, shade, env, separate):
    clear(gl)
    texture(gl, checker(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    _lit(gl, getattr(gl, env), separate)
    gl.glShadeModel(shade)
    gl.glNormal3f(0.0, 0.0, 1.0)
    tilted_quad(gl, 0.0, 2.0)


def _floor(gl, shade, env, separate):
    clear(gl)
    floor_camera(gl)
    texture(gl, checker(16), min_filter=gl.GL_LINEAR_MIPMAP_NEAREST, mag_filter=gl.GL_LINEAR,
            mipmaps=True)
    _lit(gl, getattr(gl, env), separate)
    gl.glShadeModel(shade)
    gl.glNormal3f(0.0, 1.0, 0.0)
    floor_quad(gl)


def quad_phong_modulate(gl):
    _quad(gl, gl.GL_PHONG_WIN, "GL_MODULATE", True)


def quad_smooth_modulate(gl):
    _quad(gl, gl.GL_SMOOTH, "GL_MODULATE", True)


def quad_phong_modulate_single(gl):
    _quad(gl, gl.GL_PHONG_WIN, "GL_MODULATE", False)


def quad_smooth_modulate_single(gl):
    _quad(gl, gl.GL_SMOOTH, "GL_MODULATE", False)


def quad_phong_decal(gl):
    _quad(gl, gl.GL_PHONG_WIN, "GL_DECAL", True)


def quad_smooth_decal(gl):
    _quad(gl, gl.GL_SMOOTH, "GL_DECAL", True)


def floor_phong_mipmap(gl):
    _floor(gl, gl.GL_PHONG_WIN, "GL_MODULATE", True)


def floor_smooth_mipmap(gl):
    _floor(gl, gl.GL_SMOOTH, "GL_MODULATE", True)


def _two_units(gl, shade):
    # unit 0 a checker MODULATEd by the lit colour, unit 1 a gradient MODULATE on top, each
    # unit at its own coordinates (unit 1 repeated twice)
    clear(gl)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    texture(gl, checker(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    _lit(gl, gl.GL_MODULATE, True)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    texture(gl, gradient(), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    gl.glShadeModel(shade)
    gl.glNormal3f(0.0, 0.0, 1.0)
    camera(gl)
    gl.glRotatef(-35.0, 1.0, 0.0, 0.0)
    gl.glRotatef(20.0, 0.0, 1.0, 0.0)
    _units_quad(gl, ((-1.4, -1.4, 0), (1.4, -1.4, 0), (1.4, 1.4, 0), (-1.4, 1.4, 0)),
                (((0, 0), (1, 0), (1, 1), (0, 1)), ((0, 0), (2, 0), (2, 2), (0, 2))))


def two_units_phong(gl):
    _two_units(gl, gl.GL_PHONG_WIN)


def two_units_smooth(gl):
    _two_units(gl, gl.GL_SMOOTH)


def _blended(gl, shade):
    # lit, textured and blended: the ordered path, over a grey background quad
    clear(gl)
    gl.glEnable(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    texture(gl, checker(alpha=200), min_filter=gl.GL_LINEAR, mag_filter=gl.GL_LINEAR)
    _lit(gl, gl.GL_MODULATE, True)
    material(gl, diffuse=(0.8, 0.7, 0.6, 0.6), ambient=(0.2, 0.2, 0.2, 0.6),
             specular=(0.5, 0.5, 0.5, 1.0), shininess=8.0)
    gl.glShadeModel(shade)
    gl.glNormal3f(0.0, 0.0, 1.0)
    tilted_quad(gl, 0.0, 2.0)


def blended_phong(gl):
    _blended(gl, gl.GL_PHONG_WIN)


def blended_smooth(gl):
    _blended(gl, gl.GL_SMOOTH)


def shadow_phong(gl):
    # GL_REPLACE: the depth compare's result is the colour, the lighting drops out
    gl.glShadeModel(gl.GL_PHONG_WIN)
    shadow_map(gl, env=gl.GL_REPLACE)


def shadow_smooth(gl):
    shadow_map(gl, env=gl.GL_REPLACE)


# (ours, Mesa's, identical at least, within 1/255 at least); measured against Mesa 22.3.6
# llvmpipe: 99.96 %, 99.98 %, 99.96 % and 99.96 % identical, every pixel within 1/255; two
# units 99.96 % identical (4481 pixels), the blended (ordered) draw 100 %, the shadow map's
# depth compare 99.986 % (1 of 7250 pixels on the other side of its compare)
CASES = [
    ("quad_modulate_separate_specular", quad_phong_modulate, quad_smooth_modulate, 0.999, 1.0),
    ("quad_modulate", quad_phong_modulate_single, quad_smooth_modulate_single, 0.999, 1.0),
    ("quad_decal", quad_phong_decal, quad_smooth_decal, 0.999, 1.0),
    ("floor_linear_mipmap_nearest", floor_phong_mipmap, floor_smooth_mipmap, 0.999, 1.0),
    ("two_units_modulate", two_units_phong, two_units_smooth, 0.999, 1.0),
    ("blended_ordered_path", blended_phong, blended_smooth, 0.999, 1.0),
    ("shadow_map_compare", shadow_phong, shadow_smooth, 0.999, 0.999),
]


@pytest.mark.parametrize("name,ours,theirs,identical,within_1", CASES, ids=[c[0] for c in CASES])
def test_textured_phong_win_matches_mesa_where_lighting_is_constant(name, ours, theirs,
                                                                     identical, within_1):
    a_img, errors = render_shadelab(ours, W, H)
    b_img = render_mesa(theirs, W, H)
    a = agreement(name, a_img, b_img)
    print(a)
    assert errors == 0
    assert a.covered_mesa > 2000 and a.coverage_mismatch == 0, a
    assert a.identical >= identical and a.within_1 >= within_1, a
