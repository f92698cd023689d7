"""The compile profiler (tests/tools/compile_profile.py) sees nested compiles and their times."""

import numba

from tests.tools import compile_profile as cp


def test_nested_compiles_are_recorded_with_self_time():
    cp._install()
    before = len(cp._records)

    @numba.njit(cache=False)
    def inner(x):
        return x * 2.0 + 1.0

    @numba.njit(cache=False)
    def outer(x):
        return inner(x) - 1.0

    assert outer(2.0) == 4.0
    new = cp._records[before:]
    names = {r["name"].rsplit(".", 1)[-1]: r for r in new}
    assert {"inner", "outer"} <= set(names)
    assert names["outer"]["depth"] == 0 and names["inner"]["depth"] == 1
    assert names["outer"]["cpu"] >= names["inner"]["cpu"] > 0
    assert 0 <= names["outer"]["self_cpu"] <= names["outer"]["cpu"] - names["inner"]["cpu"] + 1e-9
    text = cp.report(new)
    assert "top-level" in text and "outer" in text and "inner" in text
