"""Every Python block of docs/gl.md runs, in order, in one namespace."""

from __future__ import annotations

import contextlib
import io
import pathlib
import re

DOC = pathlib.Path(__file__).resolve().parents[2] / "docs" / "gl.md"


def blocks():
    return re.findall(r"```python\n(.*?)```", DOC.read_text(), flags=re.S)


def test_doc_has_examples():
    assert len(blocks()) >= 20


def test_doc_examples_run():
    ns: dict = {"__name__": "gl_doc"}
    out = io.StringIO()
    for i, code in enumerate(blocks()):
        with contextlib.redirect_stdout(out):
            exec(compile(code, f"docs/gl.md block {i}", "exec"), ns)
    text = out.getvalue()
    assert "glTexGeni" in text                       # the NotImplementedError names itself
    assert "[122  46  31 255]" in text               # the ambient-only example
