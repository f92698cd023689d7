"""The 8 x 2 SIMD blocks of raster_bands: bit-identical to the NumPy twin and to
the pixel loop they replace for small triangles under GL_LESS."""

import numpy as np
import pytest

from shadelab.jit import kernel
from shadelab.raster.blocks import (
    BLOCK_H,
    BLOCK_MAX_EXTENT,
    BLOCK_W,
    block_less,
    block_less_reference,
)
from shadelab.raster.kernels import rasterize


@kernel
def _one_block(depth, tri_id, q, w, s, t, bias, f):
    block_less(depth, tri_id, q[0], q[1], w[0], w[1], w[2], s[0], s[1], s[2], t[0], t[1], t[2],
               bias[0], bias[1], f[0], f[1], f[2], f[3], f[4], np.int32(q[2]))


def test_block_matches_its_numpy_twin(rng):
    h, w = 6, 24
    for _ in range(300):
        depth0 = rng.uniform(0.0, 1.0, (h, w)).astype(np.float32)
        depth0[rng.random((h, w)) < 0.1] = 1.0
        tri0 = rng.integers(-1, 50, (h, w)).astype(np.int32)
        q = np.array([BLOCK_W * rng.integers(0, w // BLOCK_W), rng.integers(0, h - BLOCK_H + 1),
                      rng.integers(0, 1000)], np.int64)
        s, t = rng.integers(-3000, 3000, (2, 3)) * 256   # edge steps, 1/256 pixel
        we = rng.integers(-20000, 20000, 3) * 64 + rng.integers(-1, 1, 3)
        bias = rng.integers(-1, 1, 2)
        inv_area = 1.0 / rng.uniform(1e6, 1e8)
        f = np.array([inv_area, rng.uniform(-0.2, 1.2), rng.uniform(-1, 1), rng.uniform(-1, 1),
                      rng.choice([0.0, rng.uniform(-0.01, 0.01)])])
        d1, t1 = depth0.copy(), tri0.copy()
        _one_block(d1, t1, q, we, s, t, bias, f)
        d2, t2 = depth0.copy(), tri0.copy()
        block_less_reference(d2, t2, *q[:2], *we, *s, *t, *bias, *f, q[2])
        np.testing.assert_array_equal(d1.view(np.uint32), d2.view(np.uint32))
        np.testing.assert_array_equal(t1, t2)


def _small_tris(rng, n, w, h, most):
    """n triangles of at most ``most`` pixels across, anywhere on (and past) a w x h frame."""
    centre = rng.uniform(-0.1, 1.1, (n, 1, 2)) * [w, h]
    size = rng.uniform(1.0, most, (n, 1, 1))
    xy = centre + rng.uniform(-0.5, 0.5, (n, 3, 2)) * size
    ndc = xy / [w, h] * 2 - 1
    z = rng.uniform(-0.9, 0.9, (n, 3, 1))
    clip = np.concatenate([ndc, z, np.ones((n, 3, 1))], 2).reshape(-1, 4)
    return clip, np.arange(3 * n).reshape(n, 3)


@pytest.mark.parametrize("w, h, opts", [
    (64, 48, {}),
    (37, 29, {"top_is_ymax": True}),
    (203, 300, {"polygon_offset": (1.5, 2e-5)}),
    (96, 80, {"scissor": (5, 7, 61, 50)}),
    (130, 270, {"viewport": (3, 5, 120, 260), "depth_range": (0.2, 0.9)}),
])
def test_blocks_match_the_pixel_loop(rng, w, h, opts):
    """The same draw with barycentrics (the pixel loop) and without (blocks for the
    small triangles): depth bits and ids the same, triangles up to 1.3 times
    BLOCK_MAX_EXTENT across (both paths in one draw), crossing bands and the frame's
    edges, with depth ties (every triangle twice)."""
    clip, faces = _small_tris(rng, 400, w, h, 1.3 * BLOCK_MAX_EXTENT)
    faces = np.vstack([faces, faces[::3]])
    loop, _ = rasterize(clip, faces, w, h, barycentrics=True, **opts)
    blocks, _ = rasterize(clip, faces, w, h, barycentrics=False, **opts)
    assert (loop.tri >= 0).mean() > 0.3
    np.testing.assert_array_equal(blocks.tri, loop.tri)
    np.testing.assert_array_equal(blocks.depth.view(np.uint32), loop.depth.view(np.uint32))
