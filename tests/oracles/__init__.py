"""Outside references the test suite and the benchmarks compare shadelab with.

``tests.oracles.mesa`` renders GL programs with Mesa's llvmpipe through
OSMesa and PyOpenGL in a worker process; importing it needs neither.
``tests.oracles.scenes`` holds the benchmark scene as a shadelab scene.
"""
