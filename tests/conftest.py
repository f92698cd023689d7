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
