import os

import numpy as np
import pytest

# oracle markers (mesa, povray, browser, glu): skip with the reason, or fail where required
pytest_plugins = ["tests.oracles.plugin", "pytester"]

os.environ.setdefault("NUMBA_CACHE_DIR",
                      os.path.join(os.path.dirname(__file__), "..", ".numba_cache"))
# `shadelab render` in tests draws with the kernels: no background compile processes
# (tests/test_background.py asks for the other engines where it means to)
os.environ.setdefault("SHADELAB_ENGINE", "kernels")


def pytest_addoption(parser):
    parser.addoption("--fuzz", type=int, default=None, metavar="N",
                     help="examples per test of tests/fuzz (default 25, or "
                          "$SHADELAB_FUZZ_EXAMPLES)")


def pytest_configure(config):
    n = config.getoption("--fuzz")
    if n is not None:                # read by tests/fuzz/strategies.py when it is imported
        os.environ["SHADELAB_FUZZ_EXAMPLES"] = str(n)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


def pytest_xdist_auto_num_workers(config):
    # "-n auto": one worker per core, at most 4 (each starts its own Mesa and browser)
    return max(1, min(os.cpu_count() or 1, 4))


# Each test process compiles the kernels it reaches, and two workers reaching
# the same kernel at once would both compile it. A background `shadelab warmup`
# of the journeys the later test folders need (the ray tracer's kernel alone is
# over a minute) compiles them once, from the start, into the shared cache.
# SHADELAB_TEST_WARMUP=0 turns it off.
BACKGROUND_WARMUP = ("raytrace", "radiosity", "render-large")
_warmup = None


def pytest_sessionstart(session):
    global _warmup
    import subprocess
    import sys
    workers = getattr(session.config, "workerinput", None)
    if (os.environ.get("SHADELAB_TEST_WARMUP", "1") == "0" or workers is not None
            or (os.cpu_count() or 1) < 2):
        return
    # its own process group, so that the end of the session stops its worker too
    _warmup = subprocess.Popen(
        [sys.executable, "-m", "shadelab", "warmup", "--processes", "1", *BACKGROUND_WARMUP],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=dict(os.environ),
        start_new_session=True)


# Tests that start worker processes of their own (a Dask LocalCluster) go last, when the
# background warm-up has filled the kernel cache that those processes read.
LAST = ("tests/distributed/",)


def pytest_collection_modifyitems(session, config, items):
    items.sort(key=lambda item: item.nodeid.startswith(LAST))      # a stable sort


def pytest_sessionfinish(session, exitstatus):
    import signal
    if _warmup is None:
        return
    try:
        os.killpg(_warmup.pid, signal.SIGTERM)      # the warm-up and its worker process
    except ProcessLookupError:
        pass
    _warmup.wait(30)
