"""Hostile WebSocket messages: the protocol refuses them with a ProtocolError, and a
live tutor server answers every one (an error, or its frames) and keeps serving."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from shadelab.tutor.protocol import SCHEMA, TUTORS, ProtocolError, parse

from .strategies import EXAMPLES, FUZZ, junk

PARAMS = ("material_Kd[0]", "material_Ka[2]", "material_Se", "shininess", "light_pos",
          "light_pos[3]", "spot_cutoff", "spot_exponent", "shading", "model", "hsv[0]",
          "constant_attenuation", "crease", "lights_on", "no_such", "", "x" * 65)


@st.composite
def messages(draw):
    kind = draw(st.sampled_from(sorted(SCHEMA)) | junk)
    msg = {"type": kind}
    fields = SCHEMA.get(kind, {}) if isinstance(kind, str) else {}
    for name in fields:
        if draw(st.booleans()):
            if name == "params":
                msg[name] = draw(st.dictionaries(st.sampled_from(PARAMS) | st.text(max_size=8),
                                                 junk, max_size=4))
            elif name == "tutor":
                msg[name] = draw(st.sampled_from(TUTORS) | junk)
            else:
                msg[name] = draw(junk)
    if draw(st.booleans()):
        msg[draw(st.text(max_size=6))] = draw(junk)
    if draw(st.booleans()):
        msg["seq"] = draw(junk)
    return msg


@FUZZ
@given(msg=messages() | junk)
def test_parse_answers_a_dict_or_a_protocol_error(msg):
    try:
        out = parse(json.dumps(msg, allow_nan=True, default=str))
    except ProtocolError as e:
        assert str(e)
        return
    assert isinstance(out, dict) and out["type"] in SCHEMA


@FUZZ
@given(raw=st.text(max_size=200) | st.binary(max_size=200))
def test_parse_of_raw_text_or_bytes_never_raises_anything_else(raw):
    try:
        parse(raw)
    except ProtocolError:
        pass


@pytest.mark.slow
@settings(FUZZ, max_examples=max(2, EXAMPLES // 5))
@given(batch=st.lists(messages(), min_size=5, max_size=12),
       tutor=st.sampled_from(TUTORS))
def test_a_live_server_answers_every_message_and_keeps_serving(server, batch, tutor):
    pytest.importorskip("websockets")
    from tests.tutor.tutor_helpers import Client
    client = Client(server.url)
    try:
        client.hello(tutor)
        for msg in batch:
            client.send_raw(json.dumps(msg, allow_nan=True, default=str))
        seq = client.send({"type": "ping"})
        client.text("pong", seq, timeout=120)
    finally:
        client.close()
    # a new connection is served as well
    again = Client(server.url)
    try:
        again.hello("light_material")
        again.frame("screen", timeout=180)
    finally:
        again.close()
