"""Pytest plugin: tests marked with an oracle skip with the reason when it is missing,
and fail instead when ``SHADELAB_REQUIRE_ORACLES`` names it.

``tests/conftest.py`` loads it. A skip of a test that carries a required
oracle's marker, whatever raised it (a fixture's ``pytest.skip``, an
``importorskip``), is reported as a failure, so a CI machine that installed
an oracle cannot pass with that oracle's tests skipped.
"""

from __future__ import annotations

import pytest

from tests.oracles import ORACLES, REQUIRE_ENV, missing, required


def pytest_configure(config):
    for oracle in ORACLES.values():
        config.addinivalue_line("markers", f"{oracle.marker}: {oracle.description}")
    try:
        required()
    except ValueError as exc:
        raise pytest.UsageError(str(exc)) from None


def pytest_report_header(config):
    names = required()
    if names:
        return f"required oracles ({REQUIRE_ENV}): {', '.join(names)}"
    return None


def _oracles_of(item):
    return [name for name, oracle in ORACLES.items() if item.get_closest_marker(oracle.marker)]


def pytest_runtest_setup(item):
    for name in _oracles_of(item):
        reason = missing(name)
        if reason is not None:
            pytest.skip(reason)


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item, call):
    report = yield
    if report.skipped and not hasattr(report, "wasxfail"):
        needed = [name for name in _oracles_of(item) if name in required()]
        if needed:
            longrepr = report.longrepr
            reason = longrepr[2] if isinstance(longrepr, tuple) else str(longrepr)
            reason = reason.removeprefix("Skipped: ")
            report.outcome = "failed"
            report.longrepr = (f"{REQUIRE_ENV} requires {', '.join(needed)}, "
                               f"but this test was skipped: {reason}")
    return report
