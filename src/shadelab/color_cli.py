"""``shadelab color``'s parser and handler, kept importable here; they live in
:mod:`shadelab.cli.color`."""

from .cli.color import add_parser, main, run

__all__ = ["add_parser", "main", "run"]
