"""The per-fragment operations: the kernel (ops.apply_fragments) against the readable
reference (ops.apply_reference) on random states and fragments, and closed forms."""

import numpy as np
import pytest

from shadelab.raster import ops


def _buffers(rng, H=6, W=5, stencil=True):
    color = rng.integers(0, 256, (H, W, 3)).astype(np.float32) / np.float32(255)
    alpha = rng.integers(0, 256, (H, W)).astype(np.float32) / np.float32(255)
    depth = rng.random((H, W)).astype(np.float32)
    st = rng.integers(0, 256, (H, W) if stencil else (0, 0)).astype(np.uint8)
    return color, alpha, depth, st


def _random_state(rng):
    return ops.pack(
        alpha_test=rng.random() < 0.5, alpha_func=rng.integers(8), alpha_ref=rng.random(),
        stencil_test=rng.random() < 0.6, stencil_func=rng.integers(8),
        stencil_ref=rng.integers(256), stencil_value_mask=rng.integers(256),
        stencil_fail=rng.integers(8), stencil_zfail=rng.integers(8),
        stencil_zpass=rng.integers(8), stencil_writemask=rng.integers(256),
        depth_test=rng.random() < 0.7, depth_func=rng.integers(8), depth_write=rng.random() < 0.7,
        blend=rng.random() < 0.8, eq_rgb=rng.integers(5), eq_alpha=rng.integers(5),
        src_rgb=rng.integers(15), dst_rgb=rng.integers(14), src_alpha=rng.integers(15),
        dst_alpha=rng.integers(14), blend_color=rng.random(4),
        color_mask=rng.random(4) < 0.8, logic_op=rng.random() < 0.25,
        logic_code=rng.integers(16),
        stencil_back=None if rng.random() < 0.2 else (
            rng.integers(8), rng.integers(256), rng.integers(256), rng.integers(8),
            rng.integers(8), rng.integers(8), rng.integers(256)))


@pytest.mark.parametrize("seed", range(40))
def test_kernel_matches_reference(seed):
    rng = np.random.default_rng(seed)
    fs = _random_state(rng)
    if seed % 4 == 1:           # a multisample pass: alpha-to-coverage and alpha-to-one
        fs[ops.FS_ALPHA_TEST] = 1.0
        fs[ops.FS_A2C] = (seed // 4 % 4) / 4
        fs[ops.FS_A2ONE] = float(seed % 8 == 1)
    n = 60
    xy = np.stack([rng.integers(0, 5, n), rng.integers(0, 6, n)], 1).astype(np.int64)
    rgba = rng.random((n, 4)).astype(np.float32)
    z = rng.random(n).astype(np.float32)
    a = _buffers(rng, stencil=seed % 5 != 0)
    b = tuple(x.copy() for x in a)
    passed = np.empty(n, np.uint8)
    back = (rng.random(n) < 0.5).astype(np.uint8)
    ops.apply_fragments(xy, rgba, z, fs, *a, passed, back)
    ref = ops.apply_reference(xy, rgba, z, fs, *b, back=back)
    np.testing.assert_array_equal(passed, ref)
    for got, want in zip(a, b):
        np.testing.assert_allclose(got, want, rtol=0, atol=2e-7)


def test_one_zero_is_a_copy():
    rng = np.random.default_rng(1)
    color, alpha, depth, st = _buffers(rng)
    n = 30
    xy = np.stack([np.arange(n) % 5, np.arange(n) // 5], 1).astype(np.int64)
    rgba = (rng.integers(0, 256, (n, 4)) / 255).astype(np.float32)
    fs = ops.pack(blend=True, src_rgb=ops.ONE, dst_rgb=ops.ZERO)
    ops.apply_fragments(xy, rgba, np.zeros(n, np.float32), fs, color, alpha, depth, st,
                        np.empty(n, np.uint8), np.zeros(n, np.uint8))
    np.testing.assert_allclose(color[xy[:, 1], xy[:, 0]], rgba[:, :3], atol=1e-7)
    np.testing.assert_allclose(alpha[xy[:, 1], xy[:, 0]], rgba[:, 3], atol=1e-7)


def test_src_alpha_closed_form_and_stencil_counts():
    color = np.zeros((1, 1, 3), np.float32)
    alpha = np.zeros((1, 1), np.float32)
    depth = np.ones((1, 1), np.float32)
    st = np.zeros((1, 1), np.uint8)
    fs = ops.pack(blend=True, src_rgb=ops.SRC_ALPHA, dst_rgb=ops.ONE_MINUS_SRC_ALPHA,
                  src_alpha=ops.SRC_ALPHA, dst_alpha=ops.ONE_MINUS_SRC_ALPHA,
                  stencil_test=True, stencil_zpass=ops.INCR)
    xy = np.zeros((3, 2), np.int64)
    rgba = np.array([[1, 0, 0, 0.6]] * 3, np.float32)
    ops.apply_fragments(xy, rgba, np.zeros(3, np.float32), fs, color, alpha, depth, st,
                        np.empty(3, np.uint8), np.zeros(3, np.uint8))
    a8 = 153 / 255                       # 0.6 as the 8-bit buffer holds it
    r = 0.0
    for _ in range(3):
        r = a8 * 1.0 + (1 - a8) * round(r * 255) / 255
    assert abs(color[0, 0, 0] - r) < 1.5 / 255
    assert st[0, 0] == 3


def test_two_sided_stencil_counts():
    """Front fragments incr-wrap, back fragments decr-wrap (the one-pass shadow volume):
    a pixel crossed by one front and two back fragments ends at 255, one at 0 at 0."""
    color, alpha = np.zeros((1, 2, 3), np.float32), np.zeros((1, 2), np.float32)
    depth, st = np.ones((1, 2), np.float32), np.zeros((1, 2), np.uint8)
    fs = ops.pack(stencil_test=True, stencil_zpass=ops.INCR_WRAP,
                  stencil_back=(ops.ALWAYS, 0, 255, ops.KEEP, ops.KEEP, ops.DECR_WRAP, 255))
    xy = np.array([[0, 0], [0, 0], [0, 0], [1, 0], [1, 0]], np.int64)
    back = np.array([0, 1, 1, 1, 0], np.uint8)
    ops.apply_fragments(xy, np.zeros((5, 4), np.float32), np.zeros(5, np.float32), fs, color,
                        alpha, depth, st, np.empty(5, np.uint8), back)
    assert st.tolist() == [[255, 0]]


def test_pack_rejects_bad_codes():
    with pytest.raises(ValueError):
        ops.pack(src_rgb=15)
    with pytest.raises(ValueError):
        ops.pack(stencil_zpass=-1)
    with pytest.raises(ValueError):
        ops.pack(stencil_back=(0, 0, 255, 9, 0, 0, 255))
