"""shadelab.render against Mesa's llvmpipe on the same lit mesh (an outside oracle
for rasterization rules, interpolation and the lighting equation together)."""

import numpy as np
import pytest

import shadelab
from shadelab.scene.primitives import teapot, uv_sphere
from tests.oracles import mesa
from tests.oracles.scenes import bench_scene

pytestmark = pytest.mark.mesa

W, H = 200, 150


def _compare(mesh, ours, theirs):
    scene = bench_scene(mesh)
    opts = dict(shading="flat", flat_mode="provoking") if ours == "flat" else dict(shading=ours)
    a = shadelab.render(scene, W, H, **opts).to_uint8().astype(int)
    ref = mesa.time_frames(mesh.vertices, mesh.normals, mesh.faces, theirs, width=W, height=H,
                           frames=1, warmup=0, threads=1)
    b = ref["image"][::-1, :, :3].astype(int)
    covered_a = a.any(axis=2)
    covered_b = b.any(axis=2)
    diff = np.abs(a - b).max(axis=2)
    return covered_a, covered_b, diff


@pytest.mark.parametrize("ours,theirs", [("flat", "flat"), ("gouraud", "smooth"), ("phong", "perpixel")])
@pytest.mark.parametrize("mesh", [uv_sphere(1.0, 48, 24), teapot(6)], ids=["sphere", "teapot"])
def test_render_matches_llvmpipe(mesh, ours, theirs):
    ca, cb, diff = _compare(mesh, ours, theirs)
    assert cb.sum() > 3000                      # the reference drew something
    assert (ca != cb).sum() <= 0.001 * cb.sum()  # the same covered pixels
    # interpolation as llvmpipe's float32 planes; lighting differs in the last bits,
    # so a colour at a rounding boundary can land one step apart (measured: 99.95-100 %
    # of covered pixels identical, every pixel within 1/255)
    covered = cb.sum()
    assert (diff[cb] == 0).sum() >= 0.999 * covered
    assert np.mean(diff <= 1) >= 0.9995
