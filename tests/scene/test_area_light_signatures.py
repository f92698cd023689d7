"""Area lights as docs/raytrace.md writes them: geometry first, the rest by keyword."""

import dataclasses

import pytest

from shadelab.scene.shapes import DiscLight, RectLight, SphereLight


def test_documented_positional_geometry():
    s = SphereLight((0, 0, 0), 2.0)
    assert s.radius == 2.0 and s.color == (1.0, 1.0, 1.0)
    r = RectLight((0, 2, 0), (1, 0, 0), (0, 0, 1))
    assert r.edge_u == (1.0, 0.0, 0.0) and r.edge_v == (0.0, 0.0, 1.0)
    d = DiscLight((0, 1, 0), (0, 1, 0), 0.3)
    assert d.normal == (0.0, 1.0, 0.0) and d.radius == 0.3
    assert all(x.samples == 16 and x.visible for x in (s, r, d))


def test_colour_and_the_rest_are_keywords():
    d = DiscLight((0, 1, 0), (0, 1, 0), 0.3, color=(1, 0.5, 0), intensity=2.0, samples=4)
    assert d.color == (1, 0.5, 0) and d.intensity == 2.0 and d.samples == 4
    with pytest.raises(TypeError):
        SphereLight((0, 0, 0), 2.0, (1, 0, 0))          # a colour cannot slip in by position
    with pytest.raises(TypeError, match="colour"):
        RectLight((0, 0, 0), colour=(1, 0, 0))          # unknown keywords are refused


def test_checks_and_replace_still_work():
    with pytest.raises(ValueError, match="radius"):
        SphereLight((0, 0, 0), -1.0)
    with pytest.raises(ValueError, match="edge_u"):
        RectLight((0, 0, 0), (1, 0, 0), (2, 0, 0))
    d = DiscLight((0, 1, 0), (0, 1, 0), 0.3, color=(1, 0, 0))
    e = dataclasses.replace(d, radius=0.7)
    assert e.radius == 0.7 and e.color == (1, 0, 0) and e.normal == d.normal
    assert RectLight((0, 2, 0), (1, 0, 0), (0, 0, 1)) == RectLight((0, 2, 0), (1, 0, 0), (0, 0, 1))
