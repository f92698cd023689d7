"""``from shadelab.gl import *`` keeps every name it ever gave, and the API keeps to
``Context``'s public interface."""

import ast
import pathlib

import shadelab.gl as gl
from shadelab.gl import api

HERE = pathlib.Path(__file__).resolve().parent
API = pathlib.Path(api.__file__).resolve().parent


def test_star_import_keeps_every_name():
    ns: dict = {}
    exec("from shadelab.gl import *", ns)
    before = set((HERE / "exports.txt").read_text().split())
    assert before <= set(ns), sorted(before - set(ns))
    assert set(gl.__all__) == set(ns) - {"__builtins__"}


def test_display_lists_replay_the_public_functions():
    for name in api.__all__:
        assert api.FUNCTIONS[name] is getattr(gl, name), name


def test_api_uses_no_private_context_members():
    for path in sorted(API.glob("*.py")):
        tree = ast.parse(path.read_text())
        private = [f"{path.name}:{node.lineno} .{node.attr}" for node in ast.walk(tree)
                   if isinstance(node, ast.Attribute) and node.attr.startswith("_")
                   and not node.attr.startswith("__")]
        private += [f"{path.name}:{node.lineno} import {a.name}" for node in ast.walk(tree)
                    if isinstance(node, ast.ImportFrom) and node.module != "__future__"
                    for a in node.names if a.name.startswith("_") and not a.name.startswith("__")]
        assert not private, private
