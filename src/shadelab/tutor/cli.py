"""``shadelab tutor``'s parser and handler, kept importable here; they live in
:mod:`shadelab.cli.tutor`."""

from ..cli.tutor import DEFAULT_PORT, add_parser, run

__all__ = ["DEFAULT_PORT", "add_parser", "run"]
