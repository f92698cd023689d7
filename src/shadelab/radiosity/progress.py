"""A one-line progress report on stderr for long solves."""

from __future__ import annotations

import sys
import time


class Progress:
    """``Progress("form factors")(0.45)`` rewrites one stderr line,
    ``radiosity: form factors  45%  3.2 s  3.9 s left``, at most every ``interval`` seconds;
    :meth:`done` ends the line. ``enabled=False`` makes it silent."""

    def __init__(self, label: str = "", enabled: bool = True, stream=None, interval: float = 0.25):
        self.label, self.enabled = label, enabled
        self.stream = stream or sys.stderr
        self.interval = interval
        self.t0 = time.perf_counter()
        self._last = -1.0
        self._shown = False

    def stage(self, label: str) -> Progress:
        self.done()
        self.label = label
        self.t0 = time.perf_counter()
        self._last = -1.0
        return self

    def __call__(self, fraction: float) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self._last < self.interval and fraction < 1.0:
            return
        self._last = now
        f = min(max(fraction, 0.0), 1.0)
        left = f"  {(now - self.t0) * (1 - f) / f:6.1f} s left" if 0.02 < f < 1.0 else ""
        self.stream.write(f"\rradiosity: {self.label:<16s} {100 * f:3.0f}%"
                          f"  {now - self.t0:6.1f} s{left}   ")
        self.stream.flush()
        self._shown = True

    def done(self) -> None:
        if self.enabled and self._shown:
            self.stream.write("\n")
            self.stream.flush()
        self._shown = False
