"""Colour conversion throughput: shadelab against colour-science and colorsys, in one run.

    python -m benchmarks.color                 # 10 million pixels, 1 million spectra
    python -m benchmarks.color --pixels 1e6    # quicker

Every conversion runs on the same float64 data for shadelab and colour-science
(hue rescaled to colour-science's [0, 1] outside the timed region); colorsys
is looped in Python over a subsample and its throughput scaled per pixel.
The best of ``--repeat`` runs is reported, after a warm-up call that compiles
(or loads from cache) the Numba kernels.  Outputs are compared, so the ratios
compare the same work.

colour-science has no YIQ; its anchor for RGB <-> YIQ is ``colour.algebra.vecmul``
with the same NTSC matrix, the matrix path colour-science uses for its own
RGB <-> XYZ and YCbCr conversions.  ``sd_to_XYZ`` is compared with
colour-science's ``sd_to_XYZ(array, ..., method="Integration")`` on spectra
sampled at 5 nm from 360 to 830 nm, colour matching functions and D65 aligned
to the same grid for both.
"""

from __future__ import annotations

import argparse
import colorsys
import os
import time
import warnings

import numpy as np


def best_time(function, repeat: int) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        function()
        best = min(best, time.perf_counter() - start)
    return best


def colorsys_rate(function, triples) -> float:
    start = time.perf_counter()
    for t in triples:
        function(*t)
    return len(triples) / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--pixels", type=float, default=10e6)
    parser.add_argument("--spectra", type=float, default=1e6)
    parser.add_argument("--colorsys-pixels", type=float, default=100e3)
    parser.add_argument(
        "--repeat", type=int, default=5, help="timed runs for shadelab (best is kept)"
    )
    parser.add_argument(
        "--repeat-colour", type=int, default=2, help="timed runs for colour-science"
    )
    args = parser.parse_args()

    warnings.simplefilter("ignore")
    import colour
    import numba

    import shadelab.color as sc

    n, n_spectra, n_colorsys = int(args.pixels), int(args.spectra), int(args.colorsys_pixels)
    rng = np.random.default_rng(2024)
    RGB = rng.random((n, 3))
    HSV = sc.RGB_to_HSV(RGB)
    HLS = sc.RGB_to_HLS(RGB)
    YIQ = sc.RGB_to_YIQ(RGB)
    HSV_colour = HSV / [360, 1, 1]
    HSL_colour = np.stack([HLS[:, 0] / 360, HLS[:, 2], HLS[:, 1]], axis=-1)
    M, M_inverse = sc.MATRIX_RGB_TO_YIQ, sc.MATRIX_YIQ_TO_RGB
    sub = RGB[:n_colorsys]
    sub_hsv = HSV_colour[:n_colorsys]
    sub_hls = np.stack(
        [HLS[:n_colorsys, 0] / 360, HLS[:n_colorsys, 1], HLS[:n_colorsys, 2]], axis=-1
    )
    sub_yiq = YIQ[:n_colorsys]

    wavelengths = sc.wavelength_grid(360, 830, 5)
    spectra = rng.random((n_spectra, len(wavelengths)))
    cmfs = sc.observer().resample(wavelengths)
    sd = sc.SpectralDistribution(wavelengths, spectra)
    shape = colour.SpectralShape(360, 830, 5)
    cmfs_colour = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"].copy().align(shape)
    d65_colour = colour.SDS_ILLUMINANTS["D65"].copy().align(shape)

    rows = [
        # name, shadelab, colour-science, check(ours, theirs), colorsys (function, data)
        (
            "RGB -> HSV",
            lambda: sc.RGB_to_HSV(RGB),
            lambda: colour.RGB_to_HSV(RGB),
            lambda o, t: (
                np.abs((o[:, 0] / 360 - t[:, 0] + 0.5) % 1 - 0.5).max()
                + np.abs(o[:, 1:] - t[:, 1:]).max()
            ),
            (colorsys.rgb_to_hsv, sub),
        ),
        (
            "HSV -> RGB",
            lambda: sc.HSV_to_RGB(HSV),
            lambda: colour.HSV_to_RGB(HSV_colour),
            lambda o, t: np.abs(o - t).max(),
            (colorsys.hsv_to_rgb, sub_hsv),
        ),
        (
            "RGB -> HLS",
            lambda: sc.RGB_to_HLS(RGB),
            lambda: colour.RGB_to_HSL(RGB),
            lambda o, t: (
                np.abs((o[:, 0] / 360 - t[:, 0] + 0.5) % 1 - 0.5).max()
                + np.abs(o[:, [2, 1]] - t[:, 1:]).max()
            ),
            (colorsys.rgb_to_hls, sub),
        ),
        (
            "HLS -> RGB",
            lambda: sc.HLS_to_RGB(HLS),
            lambda: colour.HSL_to_RGB(HSL_colour),
            lambda o, t: np.abs(o - t).max(),
            (colorsys.hls_to_rgb, sub_hls),
        ),
        (
            "RGB -> YIQ",
            lambda: sc.RGB_to_YIQ(RGB),
            lambda: colour.algebra.vecmul(M, RGB),
            lambda o, t: np.abs(o - t).max(),
            (colorsys.rgb_to_yiq, sub),
        ),
        (
            "YIQ -> RGB",
            lambda: sc.YIQ_to_RGB(YIQ),
            lambda: colour.algebra.vecmul(M_inverse, YIQ),
            lambda o, t: np.abs(o - t).max(),
            (colorsys.yiq_to_rgb, sub_yiq),
        ),
        (
            "sd_to_XYZ",
            lambda: sc.sd_to_XYZ(sd, cmfs, "D65"),
            lambda: colour.sd_to_XYZ(
                spectra, cmfs_colour, d65_colour, method="Integration", shape=shape
            ),
            lambda o, t: np.abs(o - t).max() / np.abs(t).max(),
            None,
        ),
    ]

    print(
        f"shadelab colour benchmark: {n:,} pixels, {n_spectra:,} spectra of {len(wavelengths)} samples, "
        f"float64; colorsys on {n_colorsys:,} pixels"
    )
    print(
        f"numba {numba.__version__} with {numba.get_num_threads()} threads on {os.cpu_count()} CPUs; "
        f"colour-science {colour.__version__}; numpy {np.__version__}; "
        f"load average {os.getloadavg()[0]:.1f}"
    )
    print()
    header = f"{'conversion':12s} {'shadelab':>12s} {'colour-sci':>12s} {'colorsys':>12s} {'vs colour':>10s} {'vs colorsys':>12s} {'max diff':>9s}"
    print(header)
    print(f"{'':12s} {'M/s':>12s} {'M/s':>12s} {'M/s':>12s}")
    print("-" * len(header))
    ratios = []
    for name, ours, theirs, check, reference in rows:
        count = n_spectra if name == "sd_to_XYZ" else n
        ours()  # warm-up: compile or load the kernels
        t_ours = best_time(ours, args.repeat)
        t_theirs = best_time(theirs, args.repeat_colour)
        difference = check(ours(), theirs())
        rate_ours, rate_theirs = count / t_ours / 1e6, count / t_theirs / 1e6
        ratio = rate_ours / rate_theirs
        ratios.append((name, ratio))
        if reference is not None:
            function, data = reference
            rate_colorsys = colorsys_rate(function, data.tolist()) / 1e6
            cs, vs_cs = f"{rate_colorsys:12.3f}", f"{rate_ours / rate_colorsys:11.0f}x"
        else:
            cs, vs_cs = f"{'-':>12s}", f"{'-':>12s}"
        print(
            f"{name:12s} {rate_ours:12.1f} {rate_theirs:12.2f} {cs} {ratio:9.1f}x {vs_cs} {difference:9.1e}"
        )
    print()
    worst = min(ratios, key=lambda r: r[1])
    verdict = "met" if worst[1] >= 2 else "MISSED"
    print(
        f"target >= 2x colour-science on every conversion: {verdict} (lowest: {worst[0]}, {worst[1]:.1f}x)"
    )
    print("(sd_to_XYZ: M spectra/s; max diff of sd_to_XYZ is relative)")


if __name__ == "__main__":
    main()
