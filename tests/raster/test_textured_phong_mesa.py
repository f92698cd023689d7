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
    checker,
    clear,
    floor_camera,
    floor_quad,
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


# (ours, Mesa's, identical at least, within 1/255 at least); measured against Mesa 22.3.6
# llvmpipe: 99.96 %, 99.98 %, 99.96 % and 99.96 % identical, every pixel within 1/255
CASES = [
    ("quad_modulate_separate_specular", quad_phong_modulate, quad_smooth_modulate, 0.999, 1.0),
    ("quad_modulate", quad_phong_modulate_single, quad_smooth_modulate_single, 0.999, 1.0),
    ("quad_decal", quad_phong_decal, quad_smooth_decal, 0.999, 1.0),
    ("floor_linear_mipmap_nearest", floor_phong_mipmap, floor_smooth_mipmap, 0.999, 1.0),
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
