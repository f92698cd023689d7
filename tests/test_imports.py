"""``import shadelab`` whatever was imported before it (issue 17)."""

import subprocess
import sys

_WITHOUT_SCIPY = """
import importlib.abc, sys
class NoScipy(importlib.abc.MetaPathFinder):          # as if SciPy were not installed
    def find_spec(self, name, path, target=None):
        if name == "scipy" or name.startswith("scipy."):
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
sys.meta_path.insert(0, NoScipy())
import warnings
warnings.simplefilter("ignore")
import colour                    # leaves unittest.mock stand-ins in sys.modules["scipy"]
assert not isinstance(sys.modules.get("scipy"), type(sys))
import shadelab
from unittest.mock import MagicMock
assert isinstance(sys.modules["scipy"], MagicMock)   # colour-science's set-up is kept
print(shadelab.render(shadelab.default_scene(), 16, 12).color.shape)
"""


def test_import_after_colour_science_without_scipy():
    r = subprocess.run([sys.executable, "-c", _WITHOUT_SCIPY], capture_output=True, text=True,
                       timeout=300, check=False)
    assert r.returncode == 0, r.stderr[-2000:]
    assert r.stdout.strip() == "(12, 16, 3)"


def test_raytrace_exports_only_its_api():
    import shadelab.raytrace as rt
    assert set(rt.__all__) == {"DEFAULTS", "CompiledScene", "compile_scene", "render", "render_rect"}
    namespace: dict = {}
    exec("from shadelab.raytrace import *", namespace)
    assert not {"C_ASPECT", "np", "time", "math"} & set(namespace)


def test_the_package_says_it_is_typed():
    from importlib.resources import files
    assert files("shadelab").joinpath("py.typed").is_file()


def test_screenshots_without_chromium_is_one_line(monkeypatch, capsys):
    from shadelab.tutor import screenshots
    monkeypatch.setattr(screenshots, "CHROMIUM", "/nonexistent/chromium")
    assert screenshots.main(["out"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "apt-get install chromium" in err
