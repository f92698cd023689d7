"""Hypothesis strategies for hostile input: junk values, mutated files, GL call sequences.

Every fuzz test runs :data:`EXAMPLES` examples (``--fuzz N`` on the pytest command
line or ``SHADELAB_FUZZ_EXAMPLES``; 25 by default, so the suite stays quick) with a
fixed seed (``derandomize``), so a failure found in CI reproduces anywhere.
"""

from __future__ import annotations

import math
import os

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

EXAMPLES = int(os.environ.get("SHADELAB_FUZZ_EXAMPLES", "25"))

FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
                suppress_health_check=list(HealthCheck))
"""The settings of every fuzz test."""

# numbers that break naive code: signs, zero, NaN, infinities, float and integer extremes
NASTY_FLOATS = (0.0, -0.0, 1.0, -1.0, 0.5, 1e-9, -1e-9, 1e9, -1e9, 1e308, -1e308, 5e-324,
                math.nan, math.inf, -math.inf)
NASTY_INTS = (0, 1, -1, 2, 3, 7, 255, 256, 65535, 2 ** 31 - 1, 2 ** 31, -2 ** 31, 2 ** 32,
              2 ** 53, 2 ** 63 - 1, 2 ** 63, -2 ** 63, 2 ** 64, 10 ** 12, 10 ** 30)

nasty_float = st.sampled_from(NASTY_FLOATS) | st.floats(allow_nan=True, allow_infinity=True)
nasty_int = st.sampled_from(NASTY_INTS) | st.integers(-10 ** 6, 10 ** 6)
number = nasty_float | nasty_int

scalar = (st.none() | st.booleans() | number | st.text(max_size=12)
          | st.sampled_from(["", "red", "nan", "inf", "-1", "1e400", "../../etc/passwd",
                             "/dev/zero", "\x00", "phong", "gouraud", "flat", "D65"]))

junk = st.recursive(scalar, lambda inner: st.lists(inner, max_size=5)
                    | st.dictionaries(st.text(max_size=8), inner, max_size=4), max_leaves=12)
"""Any JSON-like value: scalars, lists and tables, nested a little."""

TOKENS = (b"-1", b"0", b"nan", b"inf", b"1e308", b"-1e308", b"99999999999999999999", b"f",
          b"v", b"vn", b"vt", b"/", b"//", b" ", b"\n", b"\r\n", b"\t", b"\x00", b"\xff\xfe",
          b"#", b"\\\n", b"=", b"[", b"]", b"{", b"\"", b"mtllib /etc/passwd", b"usemtl x",
          b"2147483648", b"-2147483649", b"9223372036854775808")


@st.composite
def mutated(draw, data: bytes, max_edits: int = 6) -> bytes:
    """``data`` with a few bytes replaced, inserted or deleted, or a token spliced in."""
    out = bytearray(data)
    for _ in range(draw(st.integers(1, max_edits))):
        i = draw(st.integers(0, len(out)))
        kind = draw(st.sampled_from(("replace", "insert", "delete", "token", "truncate")))
        if kind == "replace" and i < len(out):
            out[i] = draw(st.integers(0, 255))
        elif kind == "insert":
            out[i:i] = bytes([draw(st.integers(0, 255))])
        elif kind == "delete" and i < len(out):
            del out[i:i + draw(st.integers(1, 8))]
        elif kind == "token":
            out[i:i] = draw(st.sampled_from(TOKENS))
        elif kind == "truncate":
            del out[i:]
    return bytes(out)
