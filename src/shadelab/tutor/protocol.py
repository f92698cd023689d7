"""The tutor's WebSocket protocol: small JSON messages up, frames and state down.

Page -> server (text frames, JSON objects, at most :data:`MAX_MESSAGE` bytes;
an ``obj`` message may be up to :data:`MAX_OBJ_MESSAGE`). Every message may
carry ``"seq"``, a non-negative integer the server echoes in the frames it
renders from that message (the page uses it to time drag-to-frame)::

    {"type": "hello", "tutor": "light_material"}          choose a tutor (first message)
    {"type": "set", "params": {"material_Kd[1]": 0.5,      change values; "name[i]" is one
                               "shininess": 20}}           component of a vector
    {"type": "rotate", "view": "screen", "dx": 4, "dy": -2}   a drag over a picture, in pixels
    {"type": "click", "view": "diagram", "u": 0.4, "v": 0.7}  a click, 0..1 across and down
    {"type": "model", "name": "teapot"}                    model menu
    {"type": "preset", "name": "brass"}                    material presets
    {"type": "page", "name": "spotlight"}                  which lines the code window shows
    {"type": "reset"}
    {"type": "obj", "name": "bunny.obj", "text": "v ..."}  an OBJ file's text
    {"type": "script"}                                     ask for the frame's script
    {"type": "format", "value": "png"}                     frames as PNG (exact) or JPEG
    {"type": "ping"}

Server -> page: text frames ``{"type": "state" | "script" | "error" | "pong" |
"hello", ...}`` and binary frames, each a picture::

    4 bytes   big-endian length n of the header
    n bytes   UTF-8 JSON header {"view": "screen", "seq": 12, "mime": "image/jpeg",
                                 "width": 512, "height": 512, "render_ms": 9.1,
                                 "reduced": false, "scale": 1.0}
    rest      the JPEG or PNG file

``"reduced": true`` marks a frame drawn smaller because the server is busy;
``"scale"`` is its width over the view's full width (0.5, 0.25). A view whose
picture did not change is not sent again; a ``format`` message asks for every
view again.

A message that is not valid gets ``{"type": "error", "message": ..., "seq": ...}``
and changes nothing; the connection stays open.
"""

from __future__ import annotations

import json
import math
import struct

__all__ = ["ProtocolError", "parse", "frame", "MAX_MESSAGE", "MAX_OBJ_MESSAGE", "TUTORS",
           "UPLOAD_BYTES_SESSION", "UPLOAD_BYTES_TOTAL"]

MAX_MESSAGE = 16 * 1024
"""Largest text message accepted, in bytes (``obj`` messages excepted)."""
MAX_OBJ_MESSAGE = 8 * 1024 * 1024
"""Largest ``obj`` message, in bytes."""
UPLOAD_BYTES_SESSION = MAX_OBJ_MESSAGE
"""Most bytes of uploaded OBJ files one session keeps on disk (its one upload; while a
replacement is checked, the old file counts too)."""
UPLOAD_BYTES_TOTAL = 64 * 1024 * 1024
"""Most bytes of uploaded OBJ files all sessions together keep on disk; an upload that
would pass it is refused with a message until other sessions close."""
MAX_PARAMS = 64
"""Most values one ``set`` message may change."""
MAX_DRAG = 10000.0
"""Largest |dx| or |dy| of one ``rotate`` message, in pixels."""

TUTORS = ("light_material", "light_position", "shading", "color")
VIEWS = ("screen", "world", "shading", "mach", "diagram")


class ProtocolError(ValueError):
    """A message the server refuses; ``str()`` is the reply's ``message``."""

    def __init__(self, message: str, seq: int | None = None) -> None:
        super().__init__(message)
        self.seq = seq


def _str(limit):
    def check(v):
        return isinstance(v, str) and 0 < len(v) <= limit
    check.what = f"a string of 1..{limit} characters"
    return check


def _num(lo, hi):
    def check(v):
        return (isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
                and lo <= v <= hi)
    check.what = f"a number in [{lo:g}, {hi:g}]"
    return check


def _one_of(*names):
    def check(v):
        return v in names
    check.what = "one of " + ", ".join(names)
    return check


def _params(v):
    return isinstance(v, dict) and 0 < len(v) <= MAX_PARAMS and all(
        isinstance(k, str) and 0 < len(k) <= 64 for k in v)


_params.what = f"an object of 1..{MAX_PARAMS} values"

# type -> {field: (check, required)}
SCHEMA = {
    "hello": {"tutor": (_one_of(*TUTORS), True)},
    "set": {"params": (_params, True)},
    "rotate": {"view": (_one_of(*VIEWS), True), "dx": (_num(-MAX_DRAG, MAX_DRAG), True),
               "dy": (_num(-MAX_DRAG, MAX_DRAG), True)},
    "click": {"view": (_one_of(*VIEWS), True), "u": (_num(0.0, 1.0), True),
              "v": (_num(0.0, 1.0), True)},
    "model": {"name": (_str(64), True)},
    "preset": {"name": (_str(64), True)},
    "page": {"name": (_str(64), True)},
    "reset": {},
    "obj": {"name": (_str(255), True), "text": (lambda v: isinstance(v, str), True)},
    "script": {},
    "format": {"value": (_one_of("jpeg", "png"), True)},
    "ping": {},
}
_seq_check = _num(0, 2 ** 53)


def parse(data: str | bytes) -> dict:
    """Check one text message; returns it as a dict or raises :class:`ProtocolError`."""
    if isinstance(data, bytes):
        raise ProtocolError("binary messages are not accepted; send JSON text")
    size = len(data.encode("utf-8", "surrogatepass"))
    if size > MAX_OBJ_MESSAGE:
        raise ProtocolError(f"message too large: {size} bytes (at most {MAX_OBJ_MESSAGE})")
    try:
        msg = json.loads(data)
    except (ValueError, RecursionError) as e:
        raise ProtocolError(f"not JSON: {e}") from None
    if not isinstance(msg, dict):
        raise ProtocolError("expected a JSON object")
    seq = msg.get("seq")
    if seq is not None and not (_seq_check(seq) and float(seq).is_integer()):
        raise ProtocolError("seq: expected a non-negative integer")
    kind = msg.get("type")
    if not isinstance(kind, str) or kind not in SCHEMA:
        raise ProtocolError(f"type: expected one of {', '.join(SCHEMA)}, got {kind!r}", seq)
    if kind != "obj" and size > MAX_MESSAGE:
        raise ProtocolError(f"message too large: {size} bytes (at most {MAX_MESSAGE})", seq)
    fields = SCHEMA[kind]
    for name in msg:
        if name not in fields and name not in ("type", "seq"):
            raise ProtocolError(f"{kind}: unknown field {name!r}", seq)
    for name, (check, required) in fields.items():
        if name not in msg:
            if required:
                raise ProtocolError(f"{kind}: missing field {name!r}", seq)
            continue
        if not check(msg[name]):
            raise ProtocolError(f"{kind}.{name}: expected {check.what}", seq)
    if seq is not None:
        msg["seq"] = int(seq)
    return msg


def frame(header: dict, payload: bytes) -> bytes:
    """A binary frame: length-prefixed JSON header, then the picture."""
    head = json.dumps(header, separators=(",", ":")).encode()
    return struct.pack(">I", len(head)) + head + payload


def read_frame(data: bytes) -> tuple[dict, bytes]:
    """Split a binary frame into (header, payload) (for tests and scripts)."""
    (n,) = struct.unpack(">I", data[:4])
    return json.loads(data[4:4 + n]), data[4 + n:]
