"""The examples in the colour docstrings run and print what they say."""

import doctest
import importlib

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
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0
    assert result.attempted > 0
