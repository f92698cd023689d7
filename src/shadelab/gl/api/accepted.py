"""Calls accepted and ignored: hints, which do not change shadelab's output."""

from __future__ import annotations

from .calls import gl

__all__ = ["glHint"]


@gl()
def glHint(ctx, target, mode):
    """Accepted; hints do not change shadelab's output."""

