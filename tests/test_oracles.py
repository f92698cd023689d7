"""The oracle markers: a missing oracle skips its tests with the reason, and fails
them where SHADELAB_REQUIRE_ORACLES names it (as .ci/run does after installing them).

Each case runs pytest in a subprocess on a small test file with the plugin
``tests.oracles.plugin`` and the oracle made really unavailable there: PyOpenGL
shadowed by a package that fails to import (the Mesa worker then cannot load
OSMesa), or PATH without povray.
"""

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

MARKED = """
import pytest

@pytest.mark.{marker}
def test_uses_the_oracle():
    pass
"""


@pytest.fixture
def run(pytester, monkeypatch):
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]))
    monkeypatch.delenv("SHADELAB_REQUIRE_ORACLES", raising=False)

    def run(source, require=None, **env):
        pytester.makepyfile(test_inner=source)
        if require is not None:
            monkeypatch.setenv("SHADELAB_REQUIRE_ORACLES", require)
        for k, v in env.items():
            monkeypatch.setenv(k, v)
        return pytester.runpytest_subprocess("-p", "tests.oracles.plugin", "-rs", "-p",
                                             "no:cacheprovider")
    return run


@pytest.fixture
def without_pyopengl(pytester):
    # found before site-packages by the Mesa worker, which gets the caller's sys.path
    pytester.mkpydir("OpenGL").joinpath("__init__.py").write_text(
        "raise ImportError('PyOpenGL shadowed for this test')\n")


def test_missing_mesa_skips_with_the_reason(run, without_pyopengl):
    r = run(MARKED.format(marker="mesa"))
    r.assert_outcomes(skipped=1)
    out = r.stdout.str()
    assert "Mesa OSMesa cannot render here" in out and "apt-get install libosmesa6" in out
    assert "PyOpenGL shadowed for this test" in out


def test_missing_mesa_fails_where_required(run, without_pyopengl):
    r = run(MARKED.format(marker="mesa"), require="mesa,povray")
    assert r.ret == pytest.ExitCode.TESTS_FAILED
    r.assert_outcomes(errors=1)
    out = r.stdout.str()
    assert "SHADELAB_REQUIRE_ORACLES requires mesa, but this test was skipped" in out
    assert "apt-get install libosmesa6" in out


def test_missing_povray_fails_where_required(run, pytester):
    empty = pytester.mkdir("empty_bin")
    r = run(MARKED.format(marker="povray"), require="povray", PATH=str(empty))
    assert r.ret == pytest.ExitCode.TESTS_FAILED
    assert "requires povray" in r.stdout.str() and "apt-get install povray" in r.stdout.str()


def test_a_skip_raised_elsewhere_in_a_required_oracle_test_fails(run):
    # a fixture's skip (the browser fixture's, an importorskip) is caught too
    r = run("""
import pytest

@pytest.fixture
def page():
    pytest.skip("no page today")

@pytest.mark.browser
def test_page(page):
    pass
""", require="chromium")
    assert r.ret == pytest.ExitCode.TESTS_FAILED
    assert "requires chromium, but this test was skipped: no page today" in r.stdout.str()


def test_other_skips_stay_skips(run, without_pyopengl):
    r = run("""
import pytest

@pytest.mark.skip(reason="not an oracle")
def test_skipped():
    pass

@pytest.mark.mesa
def test_mesa():
    pass
""", require="povray")
    r.assert_outcomes(skipped=2)
    assert r.ret == pytest.ExitCode.OK


def test_an_unknown_oracle_name_is_a_usage_error(run):
    r = run(MARKED.format(marker="mesa"), require="mesa,osmesa")
    assert r.ret == pytest.ExitCode.USAGE_ERROR
    assert "unknown oracle 'osmesa'" in r.stderr.str()
