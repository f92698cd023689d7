"""Display lists (OpenGL 2.1 section 5.4).

A list holds the calls made while it was compiled, by name, and the
primitives they made; ``glCallList`` replays the calls through the public
functions of those names (:data:`.calls.FUNCTIONS`) and draws the primitives
with the state current then.
"""

from __future__ import annotations

import builtins

import numpy as np

from ...budget import LIMITS
from ..constants import (GL_COMPILE, GL_COMPILE_AND_EXECUTE, GL_INVALID_ENUM,
                         GL_INVALID_OPERATION, GL_INVALID_VALUE, GL_OUT_OF_MEMORY)
from ..context import MAX_LIST_NESTING, DisplayList, GLError
from .calls import FUNCTIONS, current, gl

__all__ = ["glCallList", "glCallLists", "glDeleteLists", "glEndList", "glGenLists", "glIsList",
           "glListBase", "glNewList"]


@gl(compiled=False, default=0)
def glGenLists(ctx, range):
    """``range`` consecutive unused list names; returns the first (0 for range 0)."""
    range = int(range)
    if range < 0:
        raise GLError(GL_INVALID_VALUE)
    if range == 0:
        return 0
    if range > LIMITS["display_lists"]:
        raise GLError(GL_OUT_OF_MEMORY)           # the budget: never allocate 10**9 lists
    first = 1
    taken = sorted(ctx.lists)
    for name in taken:                            # the first gap of ``range`` free names
        if name >= first + range:
            break
        if name >= first:
            first = name + 1
    for i in builtins.range(first, first + range):
        ctx.lists[i] = DisplayList()
    return first


@gl(compiled=False)
def glNewList(ctx, list, mode):
    """Start compiling list ``list`` (GL_COMPILE, or GL_COMPILE_AND_EXECUTE to draw as well)."""
    list, mode = int(list), int(mode)
    if ctx.compiling is not None:
        raise GLError(GL_INVALID_OPERATION)
    if list == 0:
        raise GLError(GL_INVALID_VALUE)
    if mode not in (GL_COMPILE, GL_COMPILE_AND_EXECUTE):
        raise GLError(GL_INVALID_ENUM)
    ctx.compiling = (list, mode, DisplayList())


@gl(compiled=False)
def glEndList(ctx):
    if ctx.compiling is None:
        raise GLError(GL_INVALID_OPERATION)
    list, _, dl = ctx.compiling
    ctx.compiling = None
    dl.finish()
    ctx.lists[list] = dl


def _call_list(ctx, n):
    dl = ctx.lists.get(int(n))
    if dl is None or not dl.ops:
        return
    ctx.bump()
    if ctx.list_depth >= MAX_LIST_NESTING:
        return
    ctx.list_depth += 1
    try:
        for op in dl.ops:
            if op[0] == "prim":
                ctx.run_prim(op[1])
            else:
                FUNCTIONS[op[1]](*op[2], **op[3])
    finally:
        ctx.list_depth -= 1


def glCallList(list):
    """Execute display list ``list`` (allowed between glBegin and glEnd)."""
    ctx = current()
    if not ctx.compile_call("glCallList", (list,)):
        return
    if ctx.builder is not None:
        # a list called inside glBegin/glEnd may only hold vertex attribute commands
        saved = ctx.builder
        _call_list(ctx, list)
        ctx.builder = saved
        return
    _call_list(ctx, list)


def glCallLists(n, type, lists):
    ctx = current()
    arr = np.asarray(lists).reshape(-1)[:int(n)]
    for k in arr:
        glCallList(int(k) + ctx.list_base)


@gl()
def glListBase(ctx, base):
    ctx.list_base = int(base)


@gl(compiled=False)
def glDeleteLists(ctx, list, range):
    list, range = int(list), int(range)
    if range < 0:
        raise GLError(GL_INVALID_VALUE)
    if range > len(ctx.lists):                    # glDeleteLists(1, 10**12): look at what exists
        for i in [k for k in ctx.lists if list <= k < list + range]:
            del ctx.lists[i]
        return
    for i in builtins.range(list, list + range):
        ctx.lists.pop(i, None)


@gl(compiled=False, default=False)
def glIsList(ctx, list):
    return int(list) in ctx.lists
