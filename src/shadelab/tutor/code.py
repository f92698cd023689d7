"""Program text with live numbers: the tutors' command windows.

A :class:`Code` is a list of lines, each a list of parts: plain text, or a
field ``[key, index, text]`` that the page shows as a number to drag (``key``
names a :class:`~shadelab.tutor.params.Param`, ``index`` its component or
None). The same lines give the text that runs (:meth:`Code.text`), so what
the window shows is what made the picture.

>>> c = Code()
>>> c.line("light", "light_pos = ", *vector("light_pos", [1.0, 2.0, 0.0, 1.0]))
>>> c.text()
'light_pos = [1.00, 2.00, 0.00, 1.00]\\n'
"""

from __future__ import annotations

from collections.abc import Collection, Sequence

__all__ = ["Code", "number", "vector", "fmt"]


def fmt(value: float, digits: int = 2) -> str:
    """A number as the code shows it: ``digits`` decimals (an int as is)."""
    if isinstance(value, int) and not isinstance(value, bool):
        return str(value)
    text = f"{float(value):.{digits}f}"
    return "0." + "0" * digits if text == "-0." + "0" * digits else text


def number(key: str, index: int | None, value: float, digits: int = 2) -> list:
    """A draggable number."""
    return [key, index, fmt(value, digits)]


def vector(key: str, values: Sequence[float], digits: int = 2) -> list:
    """``[a, b, c]`` with each component draggable."""
    parts: list = ["["]
    for i, v in enumerate(values):
        if i:
            parts.append(", ")
        parts.append(number(key, i, v, digits))
    parts.append("]")
    return parts


def _literal(text: str) -> int | float | None:
    """The number a field's text is as a Python literal, or None if it is not one."""
    t = text.strip()
    body = t[1:] if t[:1] == "-" else t
    if body.isdigit():
        return int(t)
    if body.replace(".", "", 1).isdigit():
        return float(t)
    return None


class Code:
    """Lines of code, each tagged with the section it belongs to."""

    def __init__(self) -> None:
        self.lines: list[tuple[str, list]] = []

    def line(self, tag: str, *parts: str | tuple) -> None:
        """Append one line; consecutive string parts are merged."""
        merged: list = []
        for p in parts:
            if isinstance(p, str) and merged and isinstance(merged[-1], str):
                merged[-1] += p
            else:
                merged.append(p)
        self.lines.append((tag, merged))

    def blank(self, tag: str) -> None:
        self.lines.append((tag, []))

    def extend(self, other: "Code") -> None:
        self.lines.extend(other.lines)

    @staticmethod
    def line_text(parts: Sequence[str | tuple]) -> str:
        return "".join(p if isinstance(p, str) else p[2] for p in parts)

    def text(self, tags: Collection[str] | None = None) -> str:
        """The program text (only lines whose tag is in ``tags``, if given), runs of
        blank lines folded into one."""
        out = []
        for tag, parts in self.lines:
            if tags is not None and tag not in tags:
                continue
            line = self.line_text(parts)
            if not line and (not out or not out[-1]):
                continue
            out.append(line)
        while out and not out[-1]:
            out.pop()
        return "".join(line + "\n" for line in out)

    def template(self) -> tuple[str, dict]:
        """``text()`` with each numeric field replaced by a name, and the names' values:
        ``exec`` of the template with them does what ``exec`` of the text does, and a
        program whose numbers alone changed compiles to the same code (a drag changes
        only numbers; compiling the text again cost ~1-3 ms a frame)."""
        out, values = [], {}
        for tag, parts in self.lines:
            line = []
            for p in parts:
                if isinstance(p, str):
                    line.append(p)
                    continue
                value = _literal(p[2])
                if value is None:                   # GL_TRUE and the like: part of the text
                    line.append(p[2])
                    continue
                name = f"_n{len(values)}"
                values[name] = value
                line.append(name)
            line = "".join(line)
            if not line and (not out or not out[-1]):
                continue
            out.append(line)
        while out and not out[-1]:
            out.pop()
        return "".join(line + "\n" for line in out), values

    def view(self, tags: Collection[str] | None) -> list:
        """The lines of the given sections as JSON for the page, runs of blank lines folded."""
        out = []
        for tag, parts in self.lines:
            if tag not in tags:
                continue
            if not parts and (not out or not out[-1]):
                continue
            out.append(parts)
        while out and not out[-1]:
            out.pop()
        return out
