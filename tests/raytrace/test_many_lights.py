"""A scene with hundreds of thousands of light rows traces without crashing (issue 15):
the ray tracer's working copies must outlive the borrowed views its kernels read."""

import subprocess
import sys
import textwrap


def test_two_hundred_thousand_lights_trace_in_a_child_process():
    # in a child process: a use-after-free is a segfault, which must fail this test,
    # not end the test run
    code = textwrap.dedent("""
        import numpy as np
        import shadelab
        from shadelab.scene import PointLight
        from shadelab.scene.shapes import RectLight
        sc = shadelab.default_scene()
        sc.lights = [PointLight((0, 2, 2), intensity=1e-5)] * 200_000
        a = shadelab.render(sc, 8, 6, method="raytrace", shadows=False)
        sc.lights = [RectLight((0, 2, 0), edge_u=(1, 0, 0), edge_v=(0, 0, 1), samples=200_000)]
        b = shadelab.render(sc, 8, 6, method="raytrace")
        assert np.isfinite(a.color).all() and np.isfinite(b.color).all()
        print("ok", float(a.color.mean()), float(b.color.mean()))
        """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=1200)
    assert out.returncode == 0, f"exit {out.returncode}: {out.stderr[-2000:]}"
    assert out.stdout.startswith("ok")
