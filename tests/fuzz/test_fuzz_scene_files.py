"""Mutated scene files: loaded, or refused with a SceneError/BudgetError naming the
file; a scene that loads renders (tiny) or is refused the same way."""

from __future__ import annotations

import json
import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

import shadelab
from shadelab.budget import BudgetError
from shadelab.scene.files import SceneError, builtin_scenes, load_scene, scene_to_dict

from .strategies import FUZZ, junk, mutated

ALLOWED = (SceneError, BudgetError)


def _paths(data, prefix=()):
    """Every (path of keys/indices) inside nested dicts and lists."""
    yield prefix
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _paths(v, prefix + (i,))


def _set(data, path, value, delete=False):
    node = data
    for k in path[:-1]:
        node = node[k]
    if delete:
        del node[path[-1]]
    else:
        node[path[-1]] = value


def _default_dict():
    return scene_to_dict(shadelab.default_scene())


def _check_loads_or_refuses(path):
    try:
        scene = load_scene(path)
    except ALLOWED as e:
        assert str(path.name) in str(e) or "<" in str(e), f"the error does not name the file: {e}"
        return
    try:
        img = shadelab.render(scene, 8, 6)
    except ALLOWED:
        return
    assert np.all(np.isfinite(img.color)), "a loaded scene rendered non-finite colours"


@FUZZ
@given(data=st.data())
def test_a_scene_with_junk_in_one_place_loads_or_is_refused(tmp_path_factory, data):
    doc = _default_dict()
    paths = [p for p in _paths(doc) if p]
    for _ in range(data.draw(st.integers(1, 3))):
        paths = [p for p in _paths(doc) if p]
        p = data.draw(st.sampled_from(paths))
        action = data.draw(st.sampled_from(("replace", "delete", "add")))
        if action == "add":
            parent = doc
            for k in p[:-1]:
                parent = parent[k]
            if isinstance(parent, dict):
                parent[data.draw(st.text(min_size=1, max_size=10))] = data.draw(junk)
        else:
            _set(doc, p, data.draw(junk), delete=action == "delete")
    path = tmp_path_factory.mktemp("scene") / "fuzzed.json"
    path.write_text(json.dumps(doc, allow_nan=True, default=str))
    _check_loads_or_refuses(path)


@FUZZ
@given(name=st.sampled_from(sorted(builtin_scenes())), data=st.data())
def test_mutated_bytes_of_a_built_in_toml_scene_load_or_are_refused(tmp_path_factory, name,
                                                                    data):
    src = load_scene_text(name)
    path = tmp_path_factory.mktemp("scene") / "fuzzed.toml"
    path.write_bytes(data.draw(mutated(src)))
    _check_loads_or_refuses(path)


def load_scene_text(name) -> bytes:
    from pathlib import Path

    from shadelab.scene.files import _builtin
    return Path(_builtin(Path(name))).read_bytes()


NASTY = (math.nan, math.inf, -math.inf, -1, 0, 1e13, -1e300, 10 ** 30, "x", None, [], {})


def test_every_number_of_the_default_scene_refuses_nasty_values_or_uses_them(tmp_path):
    """Every numeric leaf, set to one nasty value (the values taken in turn)."""
    base = _default_dict()
    leaves = [p for p in _paths(base) if p and isinstance(_get(base, p), (int, float))
              and not isinstance(_get(base, p), bool)]
    assert len(leaves) > 50
    for k, p in enumerate(leaves):
        doc = _default_dict()
        _set(doc, p, NASTY[k % len(NASTY)])
        path = tmp_path / "leaf.json"
        path.write_text(json.dumps(doc, allow_nan=True))
        _check_loads_or_refuses(path)


def _get(data, path):
    for k in path:
        data = data[k]
    return data
