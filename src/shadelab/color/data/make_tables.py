"""Write the CIE tables shipped in this folder.

Run once, by hand, from the repository root::

    python src/shadelab/color/data/make_tables.py

The numbers are the CIE's published tables; this script reads the
transcription of them distributed with colour-science (a test-only
dependency of shadelab) and writes them as plain CSV so that the package
needs neither colour-science nor a network at run time.  It is not imported
by the package.

Sources (the CIE publications):

* CIE 1931 2° and CIE 1964 10° standard colorimetric observers, 360-830 nm
  at 1 nm: CIE S 014-1/E:2006 (ISO 11664-1:2007), "Colorimetry - Part 1:
  CIE Standard Colorimetric Observers"; also CIE 015:2018, "Colorimetry",
  4th edition, Tables 1 and 2 (data files CIE_xyz_1931_2deg, CIE_xyz_1964_10deg).
* CIE 1951 scotopic luminous efficiency V'(λ), 380-780 nm at 1 nm:
  ISO 23539:2005 / CIE S 010/E:2004, "Photometry - The CIE system of
  physical photometry"; CIE 018:2019.
* CIE standard illuminants A and D65, 300-780 nm at 5 nm: CIE S 014-2/E:2006
  (ISO 11664-2:2007), "Colorimetry - Part 2: CIE Standard Illuminants";
  CIE 015:2018 Table 5.
* CIE illuminant C, 300-780 nm at 5 nm: CIE 015:2004, "Colorimetry", 3rd
  edition, Table T.1 (C is no longer a CIE standard illuminant; it is the
  white of the lecture's chromaticity diagram and of NTSC 1953).
* White-point chromaticities of A, C, D65 and E for both observers:
  CIE 015:2018 Table 11.3 / CIE 015:2004 Table T.3.
"""

from __future__ import annotations

import json
from pathlib import Path

HERE = Path(__file__).resolve().parent


def _write_csv(path: Path, header: list[str], rows, note: str) -> None:
    with path.open("w", encoding="ascii", newline="\n") as f:
        f.write(f"# {note}\n")
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(f"{v:.10g}" for v in row) + "\n")


def main() -> None:
    import colour
    import numpy as np

    observers = {
        "cie1931_2deg.csv": (
            "CIE 1931 2 Degree Standard Observer",
            "CIE 1931 2 degree standard colorimetric observer, 1 nm; CIE S 014-1/E:2006, CIE 015:2018 Table 1",
        ),
        "cie1964_10deg.csv": (
            "CIE 1964 10 Degree Standard Observer",
            "CIE 1964 10 degree standard colorimetric observer, 1 nm; CIE S 014-1/E:2006, CIE 015:2018 Table 2",
        ),
    }
    for filename, (key, note) in observers.items():
        cmfs = colour.MSDS_CMFS[key]
        rows = np.column_stack([cmfs.wavelengths, cmfs.values])
        _write_csv(HERE / filename, ["wavelength", "x_bar", "y_bar", "z_bar"], rows, note)

    scotopic = colour.colorimetry.SDS_LEFS_SCOTOPIC["CIE 1951 Scotopic Standard Observer"]
    _write_csv(HERE / "cie1951_scotopic.csv", ["wavelength", "V_prime"],
               np.column_stack([scotopic.wavelengths, scotopic.values]),
               "CIE 1951 scotopic luminous efficiency V'(lambda), 380-780 nm at 1 nm; "
               "CIE 018:2019 / ISO 23539:2005 (CIE S 010/E:2004)")

    names = ["A", "C", "D65"]
    sds = [colour.SDS_ILLUMINANTS[n] for n in names]
    wavelengths = sds[0].wavelengths
    for sd in sds:
        assert np.array_equal(sd.wavelengths, wavelengths)
    rows = np.column_stack([wavelengths] + [sd.values for sd in sds])
    _write_csv(
        HERE / "illuminants.csv",
        ["wavelength", *names],
        rows,
        "CIE illuminants A and D65 (CIE S 014-2/E:2006, CIE 015:2018 Table 5) "
        "and C (CIE 015:2004 Table T.1), relative spectral power, 5 nm",
    )

    whites = {}
    for observer, key in (
        ("CIE 1931 2", "CIE 1931 2 Degree Standard Observer"),
        ("CIE 1964 10", "CIE 1964 10 Degree Standard Observer"),
    ):
        table = colour.CCS_ILLUMINANTS[key]
        whites[observer] = {n: [float(v) for v in table[n]] for n in ("A", "C", "D65")}
        whites[observer]["E"] = [1 / 3, 1 / 3]
    payload = {
        "about": "CIE xy chromaticity of the illuminants' white points, as tabulated in "
        "CIE 015:2018 Table 11.3 (A, D65) and CIE 015:2004 Table T.3 (C); E is (1/3, 1/3).",
        "white_points": whites,
    }
    (HERE / "white_points.json").write_text(json.dumps(payload, indent=2) + "\n")


if __name__ == "__main__":
    main()
