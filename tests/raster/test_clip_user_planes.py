"""User clip planes in the triangle clipper: the Numba kernel equals its readable twin,
every output vertex is on the kept side, and the kept area is the closed form."""

import numpy as np
import pytest

from shadelab.raster.clip import clip_triangles, clip_triangles_reference
from tests.raster.test_clip_kernel import _same


@pytest.mark.parametrize("k", [1, 3, 6])
def test_kernel_matches_reference_with_user_planes(k):
    rng = np.random.default_rng(20 + k)
    n = 300
    w = rng.uniform(-0.5, 3.0, n)
    xy = rng.normal(size=(n, 2)) * np.abs(w)[:, None]
    z = rng.uniform(-1.2, 1.2, n) * np.abs(w)
    clip = np.column_stack([xy, z, w])
    faces = rng.integers(0, n, (400, 3))
    planes = rng.normal(size=(k, 4))
    planes[:, 3] = np.abs(planes[:, 3]) + 0.3           # every plane keeps the origin's side
    a = clip_triangles(clip, faces, 64, 64, planes)
    b = clip_triangles_reference(clip, faces, 64, 64, planes)
    assert len(a.new_src) > 50
    _same(a, b)
    corners = clip[faces[a.new_src]]
    assert np.allclose((corners * a.new_w[:, :, None]).sum(1), a.clip[a.n_orig:], atol=1e-9)
    used = a.clip[np.unique(a.faces)]
    assert np.all(used @ planes.T >= -1e-9)
    # without the planes: the same result as before they existed
    _same(clip_triangles(clip, faces, 64, 64, None), clip_triangles(clip, faces, 64, 64))


def test_kept_area_is_the_closed_form():
    # the unit right triangle (0,0), (1,0), (0,1) cut by x >= 0.25 and y >= 0.25 keeps the
    # triangle with legs 0.5: area 0.125 of 0.5
    clip = np.array([[0.0, 0, 0, 1], [1, 0, 0, 1], [0, 1, 0, 1]])
    planes = np.array([[1.0, 0, 0, -0.25], [0, 1.0, 0, -0.25]])
    r = clip_triangles(clip, [[0, 1, 2]], 64, 64, planes)
    area = 0.0
    for f in r.faces:
        (x0, y0), (x1, y1), (x2, y2) = r.clip[f, :2]
        area += 0.5 * abs((x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0))
    assert area == pytest.approx(0.125, abs=1e-12)
    # wholly outside one plane: nothing is drawn
    assert len(clip_triangles(clip, [[0, 1, 2]], 64, 64, [[1.0, 0, 0, -2.0]]).faces) == 0
    with pytest.raises(ValueError, match="at most 6"):
        clip_triangles(clip, [[0, 1, 2]], 64, 64, np.ones((7, 4)))
