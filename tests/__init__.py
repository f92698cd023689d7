"""shadelab's test suite; ``tests.oracles`` holds the outside references it compares with."""
