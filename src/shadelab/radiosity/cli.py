"""``shadelab radiosity``'s parser and handler, kept importable here; they live in
:mod:`shadelab.cli.radiosity`."""

from ..cli.radiosity import add_parser, run

__all__ = ["add_parser", "run"]
