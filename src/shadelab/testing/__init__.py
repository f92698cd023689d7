"""Test oracles shared by the test suite and the benchmarks.

``shadelab.testing.mesa`` renders GL programs with Mesa's llvmpipe through
OSMesa and PyOpenGL in a worker process; importing it needs neither.
"""
