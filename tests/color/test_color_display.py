"""m-bit framebuffers and palettes; median cut compared with Pillow's."""

import itertools

import numpy as np
import pytest
from PIL import Image

from shadelab.color import HSV_to_RGB, Palette, dequantize, median_cut, palette_indices, quantize


def sample_image(height=48, width=64):
    y, x = np.mgrid[0:height, 0:width]
    hsv = np.stack([x / width * 360, 0.3 + 0.7 * y / height, 0.4 + 0.6 * (1 - y / height)], axis=-1)
    return HSV_to_RGB(hsv)


class TestFramebuffer:
    @pytest.mark.parametrize("bits", [1, 2, 4, 8, 10, 16])
    def test_levels(self, bits):
        image = np.random.default_rng(0).random((20, 20, 3))
        codes = quantize(image, bits)
        assert codes.dtype == (np.uint8 if bits <= 8 else np.uint16)
        assert codes.max() <= 2**bits - 1
        back = dequantize(codes, bits)
        assert np.abs(back - image).max() <= 0.5 / (2**bits - 1) + 1e-12
        assert len(np.unique(quantize(np.linspace(0, 1, 5000), bits))) == min(2**bits, 5000)

    def test_matches_pillow_8_bit_rounding(self):
        image = np.random.default_rng(1).random((10, 10, 3))
        ours = quantize(image, 8)
        theirs = np.asarray(Image.fromarray(np.rint(image * 255).astype(np.uint8)))
        np.testing.assert_array_equal(ours, theirs)

    def test_clipping_and_nan(self):
        np.testing.assert_array_equal(quantize([-0.5, 1.5, np.nan], 4), [0, 15, 0])
        with pytest.raises(ValueError):
            quantize([0.5], 0)


class TestPalette:
    def test_lecture_table(self):
        m = 4
        full = 2**m - 1
        palette = Palette(np.array([[0, 0, 0], [full, 0, 0], [0, full, 0], [0, 0, full]]), m)
        assert palette.index_bits == 2
        lines = palette.table().splitlines()
        assert lines[0] == "Input\tRed\tGreen\tBlue"
        assert lines[2] == "1\t15\t0\t0"
        np.testing.assert_array_equal(palette.lookup([[1, 2]]), [[[1, 0, 0], [0, 1, 0]]])

    def test_few_colours_reproduced_exactly(self):
        colours = np.array([[1, 0, 0], [0, 0.5, 1], [0.2, 0.2, 0.2], [1, 1, 1], [0, 0, 0]], float)
        image = colours[np.random.default_rng(2).integers(0, 5, (16, 16))]
        palette = median_cut(image, 3, 8)
        assert len(palette.codes) == 8
        indices = palette_indices(image, palette)
        assert indices.shape == (16, 16)
        np.testing.assert_allclose(palette.lookup(indices), dequantize(quantize(image, 8), 8))

    def test_error_falls_with_more_entries(self):
        image = sample_image()
        errors = []
        for k in (1, 2, 4, 6, 8):
            palette = median_cut(image, k, 8)
            errors.append(np.mean((palette.lookup(palette_indices(image, palette)) - image) ** 2))
        assert all(a > b for a, b in itertools.pairwise(errors))

    @pytest.mark.parametrize("k", [2, 4, 6])
    def test_comparable_to_pillow_median_cut(self, k):
        image = sample_image()
        palette = median_cut(image, k, 8)
        ours = np.mean((palette.lookup(palette_indices(image, palette)) - image) ** 2)
        pil = Image.fromarray(quantize(image, 8)).quantize(
            2**k, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE
        )
        theirs_rgb = np.asarray(pil.convert("RGB")) / 255
        theirs = np.mean((theirs_rgb - image) ** 2)
        assert ours < 1.5 * theirs

    def test_entry_bits(self):
        palette = median_cut(sample_image(), 4, bits=3)
        assert palette.codes.max() <= 7
        assert palette.colors.max() <= 1
