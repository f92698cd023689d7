"""The Numba clipper equals its readable twin (a Python Sutherland-Hodgman loop)
on random triangles that cross the near plane and the guard band."""

import numpy as np
import pytest

from shadelab.raster.clip import GUARD_BAND_PX, clip_triangles, clip_triangles_reference


def _same(a, b):
    assert np.array_equal(a.faces, b.faces)
    assert np.array_equal(a.face_src, b.face_src)
    assert np.array_equal(a.new_src, b.new_src)
    assert a.n_orig == b.n_orig
    assert np.allclose(a.clip, b.clip, rtol=1e-12, atol=1e-12, equal_nan=True)
    assert np.allclose(a.new_w, b.new_w, rtol=1e-12, atol=1e-12, equal_nan=True)


@pytest.mark.parametrize("seed", range(6))
def test_kernel_matches_reference(seed):
    rng = np.random.default_rng(seed)
    n = 300
    w = rng.uniform(-1.0, 3.0, n)                     # some vertices behind the eye
    xy = rng.normal(size=(n, 2)) * w[:, None] * rng.choice([1.0, 3e3], (n, 1))  # some past the band
    z = rng.uniform(-1.5, 1.5, n) * np.abs(w)
    clip = np.column_stack([xy, z, w])
    faces = rng.integers(0, n, (500, 3))
    W, H = 640 if seed % 2 else 64, 480 if seed % 2 else 64
    a = clip_triangles(clip, faces, W, H)
    b = clip_triangles_reference(clip, faces, W, H)
    assert len(a.new_src) > 50                        # the clipper had work
    _same(a, b)
    # the new vertices are the weights' blend of their triangle's corners
    corners = clip[faces[a.new_src]]
    assert np.allclose((corners * a.new_w[:, :, None]).sum(1), a.clip[a.n_orig:], atol=1e-9)
    # and every output vertex is inside the near plane (z >= -w)
    used = a.clip[np.unique(a.faces)]
    assert np.all(used[:, 2] + used[:, 3] >= -1e-9)
    new = a.clip[a.n_orig:]
    assert np.all(np.abs(new[:, 0]) <= new[:, 3] * GUARD_BAND_PX / W * 2 + 1e-6)


def test_nothing_to_clip_and_non_finite_input():
    clip = np.array([[0, 0, 0, 1.0], [0.5, 0, 0, 1], [0, 0.5, 0, 1], [0, 0, np.nan, 1]])
    a = clip_triangles(clip, [[0, 1, 2]], 64, 64)
    assert a.faces.tolist() == [[0, 1, 2]] and len(a.new_src) == 0
    a, b = (f(clip, [[0, 1, 3], [0, 1, 2]], 64, 64)
            for f in (clip_triangles, clip_triangles_reference))
    _same(a, b)


@pytest.mark.parametrize("face", [[0, 1, 3], [0, -1, 2]])
def test_faces_naming_missing_vertices_are_refused(face):
    from shadelab.raster.kernels import rasterize
    clip = np.array([[0, 0, 0, 1.0], [0.5, 0, 0, 1], [0, 0.5, 0, 1]])
    faces = np.array([[0, 1, 2], face])
    for fn in (clip_triangles, clip_triangles_reference):
        with pytest.raises(ValueError, match=r"face 1 is .*\[0, 3\)"):
            fn(clip, faces, 64, 64)
    with pytest.raises(ValueError, match=r"face 1 is .*\[0, 3\)"):
        rasterize(clip, faces, 64, 64)


def test_rasterize_on_one_thread_gives_the_same_buffers():
    from numba import get_num_threads

    from shadelab.raster.kernels import rasterize
    rng = np.random.default_rng(3)
    clip = np.column_stack([rng.uniform(-1, 1, (60, 3)) * [1, 1, 0.5], np.ones(60)])
    faces = rng.integers(0, 60, (80, 3))
    before = get_num_threads()
    a, _ = rasterize(clip, faces, 48, 40)
    b, _ = rasterize(clip, faces, 48, 40, threads=1)
    assert get_num_threads() == before                 # restored
    assert np.array_equal(a.tri, b.tri) and np.array_equal(a.depth, b.depth)
    assert (a.tri >= 0).sum() > 200
    for bad in (0, 1.5, True, 10 ** 6):
        with pytest.raises(ValueError, match="threads"):
            rasterize(clip, faces, 48, 40, threads=bad)
