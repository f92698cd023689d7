import os

import numpy as np
import pytest

# oracle markers (mesa, povray, browser, glu): skip with the reason, or fail where required
pytest_plugins = ["tests.oracles.plugin", "pytester"]

os.environ.setdefault("NUMBA_CACHE_DIR",
                      os.path.join(os.path.dirname(__file__), "..", ".numba_cache"))


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


# The suite runs in one process, so it compiles on one core. A background
# `shadelab warmup` of the journeys the later test folders need (the ray
# tracer's kernel alone is over a minute) compiles them on the other core
# meanwhile, into the same cache. SHADELAB_TEST_WARMUP=0 turns it off.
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


def pytest_sessionfinish(session, exitstatus):
    import signal
    if _warmup is None:
        return
    try:
        os.killpg(_warmup.pid, signal.SIGTERM)      # the warm-up and its worker process
    except ProcessLookupError:
        pass
    _warmup.wait(30)
