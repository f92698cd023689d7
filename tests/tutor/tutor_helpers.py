"""Helpers for the tutor tests: a blocking protocol client and frame decoding."""

import json
import time


class Client:
    """A blocking WebSocket client speaking the tutor protocol."""

    def __init__(self, url, origin=None):
        from websockets.sync.client import connect

        kw = {"max_size": None, "open_timeout": 30}
        if origin is not None:
            kw["origin"] = origin
        self.ws = connect(url.replace("http://", "ws://") + "ws", **kw).__enter__()
        self.seq = 0
        self.texts = []
        self.backlog = []                 # received, not yet asked for (oldest first)

    def send(self, msg: dict) -> int:
        self.seq += 1
        msg = dict(msg, seq=self.seq)
        self.ws.send(json.dumps(msg))
        return self.seq

    def send_raw(self, data):
        self.ws.send(data)

    def recv(self, timeout=120.0):
        from shadelab.tutor.protocol import read_frame

        m = self.ws.recv(timeout=timeout)
        if isinstance(m, bytes):
            return ("frame",) + read_frame(m)
        msg = json.loads(m)
        self.texts.append(msg)
        return ("text", msg, None)

    def until(self, pred, timeout=180.0):
        """The first message (already received, or still to come) with pred(kind, a, b)."""
        for i, item in enumerate(self.backlog):
            if pred(*item):
                del self.backlog[i]
                return item
        end = time.monotonic() + timeout
        while True:
            left = end - time.monotonic()
            if left <= 0:
                raise TimeoutError("no matching message")
            item = self.recv(left)
            if pred(*item):
                return item
            self.backlog.append(item)
            if len(self.backlog) > 200:
                del self.backlog[:100]

    def frame(self, view, min_seq=0, timeout=180.0):
        _, head, data = self.until(lambda k, a, b: k == "frame" and a["view"] == view
                                   and a["seq"] >= min_seq, timeout)
        return head, data

    def text(self, type_, min_seq=None, timeout=60.0):
        _, msg, _ = self.until(lambda k, a, b: k == "text" and a["type"] == type_
                               and (min_seq is None or (a.get("seq") or 0) >= min_seq), timeout)
        return msg

    def hello(self, tutor):
        seq = self.send({"type": "hello", "tutor": tutor})
        return self.text("hello", seq)

    def drop(self):
        """Forget what was received so far."""
        self.backlog.clear()

    def close(self):
        self.ws.close()


def decode(data):
    """A frame's picture as (H, W, 3) uint8."""
    import io

    import numpy as np
    from PIL import Image

    return np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))
