"""The examples in the colour docstrings run and print what they say."""

import doctest
import importlib

import numpy as np
import pytest

MODULES = [
    "spectrum",
    "datasets",
    "tristimulus",
    "models",
    "conversion",
    "chromaticity",
    "matching",
    "perception",
]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(f"shadelab.color.{name}")
    # colour-science switches NumPy to its 1.13 print style on import; the
    # examples are written in NumPy's own style.
    with np.printoptions(legacy=False):
        result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
    assert result.attempted > 0
