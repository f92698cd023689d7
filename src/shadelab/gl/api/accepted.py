"""Calls accepted and ignored: hints, and state that only features outside shadelab's scope
read (``glEnable`` refuses those features, so the state can never matter)."""

from __future__ import annotations

from .calls import gl

__all__ = ["glHint"]      # and the names of the loop below


@gl()
def glHint(ctx, target, mode):
    """Accepted; hints do not change shadelab's output."""


for _n in ("glLineWidth", "glPointSize"):
    def _accept(*a, _n=_n):
        """Accepted: state that only matters for features outside shadelab's scope, which
        cannot be enabled here."""
    _accept.__name__ = _n
    globals()[_n] = _accept
    __all__.append(_n)
