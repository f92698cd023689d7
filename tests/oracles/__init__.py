"""Outside references the test suite and the benchmarks compare shadelab with.

``tests.oracles.mesa`` renders GL programs with Mesa's llvmpipe through
OSMesa and PyOpenGL in a worker process; importing it needs neither.
``tests.oracles.scenes`` holds the benchmark scene as a shadelab scene.

:data:`ORACLES` names each outside program a test may need and the marker
such a test carries (``@pytest.mark.mesa``); :func:`missing` says why one
cannot run here, with what installs it. The plugin
:mod:`tests.oracles.plugin` skips a marked test with that reason, and fails
it instead when the oracle is listed in ``SHADELAB_REQUIRE_ORACLES``.
"""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from typing import Callable

__all__ = ["CHROMIUM", "ORACLES", "REQUIRE_ENV", "Oracle", "missing", "required"]

REQUIRE_ENV = "SHADELAB_REQUIRE_ORACLES"
"""Comma-separated oracle names whose tests must run (CI sets it after installing them)."""

CHROMIUM = "/usr/bin/chromium"
"""Debian's Chromium, the browser the tutors are tested in."""


def _mesa() -> str | None:
    from . import mesa
    reason = mesa.unavailable_reason()
    if reason is None:
        return None
    return (f"Mesa OSMesa cannot render here ({reason}): apt-get install libosmesa6 "
            f"and pip install PyOpenGL")


def _povray() -> str | None:
    if shutil.which("povray") is None:
        return "POV-Ray not found (no povray on PATH): apt-get install povray"
    return None


def _chromium() -> str | None:
    if not os.path.exists(CHROMIUM):
        return f"Debian's chromium not found at {CHROMIUM}: apt-get install chromium"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError as exc:
        return f"Playwright cannot be imported ({exc}): pip install playwright"
    return None


def _glu() -> str | None:
    # the recorder also needs the headers; a failed build skips with the compiler's message
    if shutil.which("cc") is None and shutil.which("gcc") is None:
        return ("no C compiler to build the GLU/freeglut recorder: "
                "apt-get install gcc libc6-dev libglu1-mesa-dev freeglut3-dev")
    return None


@dataclass(frozen=True)
class Oracle:
    marker: str
    description: str
    check: Callable[[], str | None]


ORACLES = {
    "mesa": Oracle("mesa", "compares against Mesa llvmpipe through OSMesa", _mesa),
    "povray": Oracle("povray", "compares against POV-Ray 3.7", _povray),
    "chromium": Oracle("browser", "drives Debian's chromium with Playwright", _chromium),
    "glu": Oracle("glu", "compares against the geometry of libGLU and freeglut", _glu),
}

_missing: dict = {}


def required() -> list[str]:
    """The oracles named in ``SHADELAB_REQUIRE_ORACLES``; ValueError for an unknown name."""
    names = [n.strip() for n in os.environ.get(REQUIRE_ENV, "").split(",") if n.strip()]
    unknown = [n for n in names if n not in ORACLES]
    if unknown:
        raise ValueError(f"{REQUIRE_ENV}: unknown oracle {', '.join(map(repr, unknown))}; "
                         f"expected names from {', '.join(ORACLES)}")
    return names


def missing(name: str) -> str | None:
    """None when oracle ``name`` can run here, else why not and what installs it
    (checked once per process)."""
    if name not in ORACLES:
        raise KeyError(f"unknown oracle {name!r}; expected one of {', '.join(ORACLES)}")
    if name not in _missing:
        _missing[name] = ORACLES[name].check()
    return _missing[name]
