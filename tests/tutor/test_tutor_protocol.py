"""The tutor protocol and parameter checks, without a server."""

import json

import pytest

from shadelab.tutor.code import Code, fmt, vector
from shadelab.tutor.params import CUTOFF, Param, ParamSet
from shadelab.tutor.protocol import (
    MAX_MESSAGE,
    MAX_OBJ_MESSAGE,
    ProtocolError,
    frame,
    parse,
    read_frame,
)


def test_parse_accepts_each_message_type():
    good = [
        {"type": "hello", "tutor": "light_material"},
        {"type": "set", "params": {"material_Kd[1]": 0.5}, "seq": 3},
        {"type": "rotate", "view": "screen", "dx": 4, "dy": -2.5},
        {"type": "click", "view": "diagram", "u": 0.0, "v": 1.0},
        {"type": "model", "name": "teapot"},
        {"type": "preset", "name": "brass"},
        {"type": "page", "name": "spotlight"},
        {"type": "reset"}, {"type": "script"}, {"type": "ping"},
        {"type": "format", "value": "png"},
        {"type": "obj", "name": "a.obj", "text": "v 0 0 0\n"},
    ]
    for msg in good:
        assert parse(json.dumps(msg))["type"] == msg["type"]
    assert parse(json.dumps(good[1]))["seq"] == 3


@pytest.mark.parametrize("text, says", [
    ("not json", "not JSON"),
    ("[1, 2]", "expected a JSON object"),
    ('{"type": "explode"}', "type: expected one of"),
    ('{"tutor": "color"}', "type: expected one of"),
    ('{"type": "hello"}', "missing field 'tutor'"),
    ('{"type": "hello", "tutor": "nope"}', "hello.tutor: expected one of"),
    ('{"type": "set", "params": {}}', "set.params"),
    ('{"type": "set", "params": [1]}', "set.params"),
    ('{"type": "rotate", "view": "screen", "dx": "4", "dy": 0}', "rotate.dx"),
    ('{"type": "rotate", "view": "screen", "dx": 1e9, "dy": 0}', "rotate.dx"),
    ('{"type": "rotate", "view": "screen", "dx": NaN, "dy": 0}', "rotate.dx"),
    ('{"type": "rotate", "view": "screen", "dx": true, "dy": 0}', "rotate.dx"),
    ('{"type": "click", "view": "diagram", "u": 1.5, "v": 0}', "click.u"),
    ('{"type": "reset", "extra": 1}', "unknown field 'extra'"),
    ('{"type": "reset", "seq": -1}', "seq"),
    ('{"type": "reset", "seq": 1.5}', "seq"),
    ('{"type": "format", "value": "gif"}', "format.value"),
])
def test_parse_refuses_with_a_reason(text, says):
    with pytest.raises(ProtocolError, match=says.replace("[", r"\[").replace("(", r"\(")):
        parse(text)


def test_parse_refuses_oversized_and_binary():
    big = json.dumps({"type": "set", "params": {"x": "a" * MAX_MESSAGE}})
    with pytest.raises(ProtocolError, match="too large"):
        parse(big)
    huge = json.dumps({"type": "obj", "name": "a.obj", "text": "v" * MAX_OBJ_MESSAGE})
    with pytest.raises(ProtocolError, match="too large"):
        parse(huge)
    # an obj message may be larger than other messages
    assert parse(json.dumps({"type": "obj", "name": "a.obj", "text": "v" * (2 * MAX_MESSAGE)}))
    with pytest.raises(ProtocolError, match="binary"):
        parse(b"\x00\x01")
    with pytest.raises(ProtocolError, match="not JSON"):
        parse("[" * 100000 + "]" * 100000)


def test_frame_round_trip():
    head, data = read_frame(frame({"view": "screen", "seq": 7}, b"\xff\xd8jpeg"))
    assert head == {"view": "screen", "seq": 7} and data == b"\xff\xd8jpeg"


def test_param_ranges_rounding_and_kinds():
    p = Param("light_pos", 4, (-5, -5, -5, 0), (5, 5, 5, 1), digits=2)
    assert p.check([1.234, -5, 5, 0.5]) == [1.23, -5.0, 5.0, 0.5]
    assert p.check(0.25, index=3) == 0.25
    with pytest.raises(ValueError, match=r"light_pos\[3\]: 2 is out of range \[0, 1\]"):
        p.check(2, index=3)
    with pytest.raises(ValueError, match="component index"):
        p.check(1.0, index=4)
    with pytest.raises(ValueError, match="list of 4"):
        p.check([1, 2, 3])
    with pytest.raises(ValueError, match="a number"):
        p.check("1", index=0)
    with pytest.raises(ValueError, match="a number"):
        p.check(True, index=0)
    with pytest.raises(ValueError, match="finite"):
        p.check(float("inf"), index=0)
    assert p.check(-0.001, index=0) == 0.0 and str(p.check(-0.001, index=0)) == "0.0"
    cut = Param("spot_cutoff", 1, 0, 180, kind=CUTOFF)
    assert cut.check(180) == 180.0 and cut.check(45.678) == 45.68
    for bad in (90.5, 179.9, -1):
        with pytest.raises(ValueError, match="0..90 or 180"):
            cut.check(bad)
    flag = Param("two_side", 1, 0, 1, digits=0, kind="bool")
    assert flag.check(1) == 1 and flag.check(False) == 0
    with pytest.raises(ValueError, match="0 or 1"):
        flag.check(0.5)
    choice = Param("model", 1, kind="choice", choices=("a", "b"))
    assert choice.check("b") == "b"
    with pytest.raises(ValueError, match="one of a, b"):
        choice.check("c")


def test_paramset_changes_nothing_on_a_bad_message():
    ps = ParamSet()
    ps.add(Param("v", 3, 0, 1, default=[0.1, 0.2, 0.3]))
    with pytest.raises(ValueError, match="unknown parameter 'w'"):
        ps.set("w", 1)
    with pytest.raises(ValueError, match="bad component index"):
        ps.set("v[x]", 1)
    ps.apply([ps.set("v[1]", 0.9)])
    assert ps.values["v"] == [0.1, 0.9, 0.3]
    ps.reset()
    assert ps.values["v"] == [0.1, 0.2, 0.3]


def test_code_lines_and_text():
    c = Code()
    c.line("a", "x = ", *vector("x", [1.0, -0.0001]))
    c.blank("a")
    c.blank("b")
    c.line("b", "f(x)  # comment")
    assert c.text() == "x = [1.00, 0.00]\n\nf(x)  # comment\n"
    assert c.text(("b",)) == "f(x)  # comment\n"
    view = c.view(("a", "b"))
    assert view[0] == ["x = [", ["x", 0, "1.00"], ", ", ["x", 1, "0.00"], "]"]
    assert fmt(3) == "3" and fmt(2.5, 1) == "2.5"
