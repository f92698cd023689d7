"""What the README and the docs show, extracted so that tests can run it.

A page's examples are its fenced blocks: every ```python block, and every
line of a ```sh / ```console / ```shell block that is a ``shadelab ...`` or
``python -m shadelab ...`` command (a ``$ `` prompt and a trailing ``# ...``
comment are dropped). An HTML comment ``<!-- no-test: reason -->`` on the
line before a block leaves the block out (the reason is required).
"""

from __future__ import annotations

import re
import shlex
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_FENCE = re.compile(r"^```(\w*)[^\n]*\n(.*?)^```[ \t]*$", re.S | re.M)
_NO_TEST = re.compile(r"<!--\s*no-test:\s*(\S.*?)\s*-->\s*$")
_SHELL = {"sh", "console", "shell", "bash"}


@dataclass(frozen=True)
class Block:
    page: str          # relative to the repository root
    line: int          # 1-based line of the opening fence
    lang: str
    text: str
    skip: str | None   # the no-test reason, if any


def pages() -> list[Path]:
    """README.md and every Markdown page under docs/, in a fixed order."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md"))]


def blocks(page: Path) -> list[Block]:
    """The fenced blocks of ``page``, in order."""
    text = page.read_text()
    out = []
    for m in _FENCE.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        before = text[:m.start()].rstrip("\n").rsplit("\n", 1)[-1]
        skip = _NO_TEST.search(before)
        out.append(Block(str(page.relative_to(ROOT)), line, m.group(1).lower(), m.group(2),
                         skip.group(1) if skip else None))
    return out


def python_blocks(page: Path, include_skipped: bool = False) -> list[Block]:
    return [b for b in blocks(page) if b.lang == "python" and (include_skipped or not b.skip)]


def commands(page: Path) -> list[tuple[Block, list[str]]]:
    """``(block, argv)`` of every shadelab command in the page's shell blocks;
    argv is what follows ``shadelab`` (or ``python -m shadelab``)."""
    out = []
    for b in blocks(page):
        if b.lang not in _SHELL or b.skip:
            continue
        for raw in b.text.splitlines():
            line = raw.strip().removeprefix("$ ")
            for part in line.split("&&"):        # pip install . && shadelab render
                argv = shlex.split(part, comments=True)
                for prefix in (["shadelab"], ["python", "-m", "shadelab"],
                               ["python", "-m", "shadelab.cli"]):
                    if argv[:len(prefix)] == prefix:
                        out.append((b, argv[len(prefix):]))
                        break
    return out
