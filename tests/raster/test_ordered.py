"""The ordered path against the fast path: with blending ONE, ZERO (a copy) the same
triangles give the same picture, coverage and depth, clipped ones included."""

import numpy as np

from shadelab.lighting.packing import ATM_WIDTH, MODEL_WIDTH, OVERFLOW, OVERFLOW_CLAMP
from shadelab.raster import ops
from shadelab.raster import pipeline as pl


def _scene(seed, m=40):
    rng = np.random.default_rng(seed)
    n = 3 * m
    clip = np.empty((n, 4))
    clip[:, :2] = rng.uniform(-1.3, 1.3, (n, 2))
    clip[:, 2] = rng.uniform(-1.2, 0.9, n)          # some cross the near plane
    clip[:, 3] = 1.0
    C = rng.random((n, 4)).astype(np.float32)
    faces = np.arange(n).reshape(m, 3)
    geo = pl.Geometry(np.zeros((n, 3), np.float32), np.zeros((n, 3), np.float32), clip, C,
                      np.zeros(n, np.int32), faces, faces[:, 0].copy(), np.ones(n, bool))
    model = np.zeros(MODEL_WIDTH)
    model[OVERFLOW] = OVERFLOW_CLAMP
    return geo, model


def _draw(geo, model, ops_state, offset=None):
    fb = pl.Framebuffer(61, 47)
    st = pl.DrawState(lighting=False, model=model, atm=np.zeros(ATM_WIDTH), ops=ops_state,
                      polygon_offset=offset)
    pl.draw(fb, geo, st)
    return fb


def test_blend_one_zero_equals_fast_path():
    for seed in range(3):
        geo, model = _scene(seed)
        fast = _draw(geo, model, None)
        slow = _draw(geo, model, ops.pack(blend=True, src_rgb=ops.ONE, dst_rgb=ops.ZERO))
        np.testing.assert_array_equal(fast.vis.depth, slow.vis.depth)
        np.testing.assert_array_equal(fast.alpha > 0, slow.alpha > 0)
        np.testing.assert_allclose(fast.color, slow.color, atol=0.5 / 255)


def test_polygon_offset_same_on_both_paths():
    geo, model = _scene(7)
    off = (1.5, 40 * 2.0 ** -23)
    fast = _draw(geo, model, None, off)
    slow = _draw(geo, model, ops.pack(blend=True, src_rgb=ops.ONE, dst_rgb=ops.ZERO), off)
    base = _draw(geo, model, None)
    np.testing.assert_array_equal(fast.vis.depth, slow.vis.depth)
    drawn = base.vis.depth < 1
    assert (fast.vis.depth[drawn] >= base.vis.depth[drawn]).all()
    assert (fast.vis.depth[drawn] > base.vis.depth[drawn]).mean() > 0.9
