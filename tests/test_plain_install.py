"""What the README's ``pip install .`` gives is enough: the commands that need
more than numpy (pictures, GIFs, the gallery) run with every package that is
only a test or optional extra made unimportable (issue 17)."""

import importlib.metadata
import subprocess
import sys
import tomllib

from tests.docs_harness import ROOT

# distribution name -> module, where they differ
_MODULE = {"colour-science": "colour", "PyOpenGL": "OpenGL", "pillow": "PIL",
           "imageio-ffmpeg": "imageio_ffmpeg", "embreex": "embreex",
           "pytest-xdist": "xdist"}


def _name(requirement: str) -> str:
    for stop in "<>=!~[; ":
        requirement = requirement.split(stop)[0]
    return requirement


def _closure(names: set[str]) -> set[str]:
    """``names`` and every distribution they require, as installed here
    (lower case, ``_`` as ``-``; requirements under an extra's marker left out)."""
    seen, todo = set(), [n.lower().replace("_", "-") for n in names]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        try:
            requires = importlib.metadata.requires(name) or []
        except importlib.metadata.PackageNotFoundError:
            continue
        todo += [_name(r).lower().replace("_", "-") for r in requires if "extra ==" not in r]
    return seen


def extras_only() -> set[str]:
    """Modules of the optional extras that the default install does not bring,
    directly or through what its dependencies require (``six`` comes with
    matplotlib's python-dateutil)."""
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    default = _closure({_name(r) for r in project["dependencies"]})
    extra = {_name(r) for reqs in project["optional-dependencies"].values() for r in reqs}
    return {_MODULE.get(d, d) for d in extra
            if d.lower().replace("_", "-") not in default} - {"pytest"}


_SCRIPT = """
import importlib.abc, sys, tempfile, os
BLOCKED = set({blocked!r})
class Blocked(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
sys.meta_path.insert(0, Blocked())
os.chdir(tempfile.mkdtemp())
from shadelab.cli import main
for argv in {commands!r}:
    status = main(argv)
    assert status == 0, (argv, status)
    print("ok", " ".join(argv), flush=True)
assert not BLOCKED & set(m.split(".")[0] for m in sys.modules), BLOCKED & set(sys.modules)
"""

COMMANDS = [
    ["render", "--size", "48x36", "-o", "a.png"],
    ["color", "diagram", "-o", "d.png"],
    ["radiosity", "cornell", "--patches", "120", "--size", "48x48", "--walk", "w.gif",
     "--frames", "3", "--quiet"],
    ["gallery", "g", "--only", "afterimage", "radiosity_walkthrough", "--quick", "--quiet"],
    ["examples"],
]


def test_the_extras_are_what_the_default_install_lacks():
    blocked = extras_only()
    assert {"imageio", "scipy", "colour", "OpenGL", "playwright"} <= blocked
    assert not {"matplotlib", "PIL", "tqdm", "numba"} & blocked


def test_documented_commands_run_without_the_extras():
    script = _SCRIPT.format(blocked=sorted(extras_only()), commands=COMMANDS)
    r = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                       timeout=600, check=False)
    assert r.returncode == 0, r.stdout[-1500:] + r.stderr[-3000:]
    assert r.stdout.count("ok ") == len(COMMANDS)
