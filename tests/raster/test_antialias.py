"""Anti-aliasing in the rasterizer: supersampling against the ray tracer's.

The scene is the one the raster / ray tracer agreement test uses (matte and
glossy lit objects, no shadows, no recursion), where both renderers agree
without anti-aliasing. The rasterizer's ``samples=n*n`` draws the n x n cell
centres of each pixel; the ray tracer's ``samples=n, jitter=False`` traces the
same points (issue 13, section 6: within 2/255 on 99 % of pixels).
"""

import numpy as np
import pytest

from shadelab import render
from shadelab.raster import scene as raster_scene
from shadelab.raster.scene import render as raster
from shadelab.raytrace import render as trace
from tests.raytrace.test_agreement import _local_scene

W, H = 96, 72


def _within(a, b, tol=2):
    d = np.abs(a.to_uint8().astype(int) - b.to_uint8().astype(int)).max(-1)
    return (d <= tol).mean()


@pytest.mark.parametrize("n", [2, 3])
def test_supersampling_agrees_with_the_ray_tracer(n, record_property):
    s = _local_scene()
    rt = trace(s, W, H, shadows=False, max_depth=1, samples=n, jitter=False)
    ra = raster(s, W, H, shading="phong", samples=n * n)
    within = _within(ra, rt)
    aliased = raster(s, W, H, shading="phong")
    edges = _within(aliased, rt, 0)
    record_property(f"within_2_of_{n * n}", float(within))
    print(f"samples={n * n}: {within:.4f} of pixels within 2/255 of the ray tracer's "
          f"{n}x{n} (the aliased raster: {_within(aliased, rt):.4f})")
    assert ra.info["samples"] == n * n
    assert within >= 0.99
    assert edges < 0.97          # anti-aliasing changed the edges: the test can fail


def test_bands_draw_the_same_picture(monkeypatch):
    """Memory stays bounded: the supersampled picture drawn in bands of a few rows."""
    s = _local_scene()
    whole = raster(s, W, H, samples=4)
    monkeypatch.setattr(raster_scene, "AA_BAND_SAMPLES", 2 * W * 2 * 5)   # 5 output rows
    bands = raster(s, W, H, samples=4)
    assert _within(whole, bands, 1) >= 0.999
    assert (whole.coverage == bands.coverage).mean() >= 0.999


def test_one_sample_is_the_plain_render():
    s = _local_scene()
    assert np.array_equal(raster(s, W, H, samples=1).color, raster(s, W, H).color)


def test_edge_pixels_average_their_samples():
    """A pixel the silhouette crosses gets a colour between the object's and the
    background's; pixels wholly inside or outside keep theirs."""
    s = _local_scene()
    one = raster(s, W, H).color
    aa = raster(s, W, H, samples=16)
    inside = aa.coverage & raster(s, W, H).coverage
    bg = np.asarray(s.background, np.float32)
    outside = ~aa.coverage
    assert np.allclose(aa.color[outside], bg, atol=1e-6)
    partial = (np.abs(aa.color - one).max(-1) > 0.05) & inside
    assert partial.sum() > 10


def test_bad_sample_counts():
    s = _local_scene()
    for bad in (0, 2, 3, 5, -4, 2.5, True):
        with pytest.raises(ValueError, match="samples"):
            raster(s, 8, 6, samples=bad)
    with pytest.raises(ValueError, match="samples"):
        raster(s, 8, 6, samples=81)
    assert render(s, 8, 6, samples=4).info["samples"] == 4
