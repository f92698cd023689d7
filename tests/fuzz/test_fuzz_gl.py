"""Random OpenGL call sequences on ``shadelab.gl``: every call either works, records
a GL error, or raises TypeError/ValueError (as PyOpenGL does for arguments it cannot
convert) or NotImplementedError (outside shadelab.gl's scope); never another
exception, never a hang; the colour buffer never holds NaN and reads back in [0, 1]."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

import shadelab.gl as G

from .strategies import FUZZ, NASTY_FLOATS, NASTY_INTS

ENUMS = [v for k, v in sorted(vars(G).items()) if k.startswith("GL_") and isinstance(v, int)
         and 0 <= v < 2 ** 20][::7] + [G.GL_LIGHT0, G.GL_LIGHTING, G.GL_DEPTH_TEST,
                                       G.GL_TRIANGLES, G.GL_QUADS, G.GL_FRONT_AND_BACK,
                                       G.GL_POSITION, G.GL_DIFFUSE, G.GL_FOG, -1, 2 ** 31]

enum = st.sampled_from(ENUMS)
f = st.sampled_from(NASTY_FLOATS) | st.floats(-10, 10)
i = st.sampled_from(NASTY_INTS) | st.integers(-5, 40)
vec = st.lists(f, min_size=0, max_size=5)
small_array = st.lists(f, min_size=0, max_size=24).map(lambda v: np.array(v, np.float32))

CALLS = {
    "glEnable": st.tuples(enum), "glDisable": st.tuples(enum), "glIsEnabled": st.tuples(enum),
    "glBegin": st.tuples(enum), "glEnd": st.tuples(),
    "glVertex3f": st.tuples(f, f, f), "glNormal3f": st.tuples(f, f, f),
    "glColor4f": st.tuples(f, f, f, f), "glTexCoord2f": st.tuples(f, f),
    "glLightfv": st.tuples(enum, enum, vec), "glLightf": st.tuples(enum, enum, f),
    "glMaterialfv": st.tuples(enum, enum, vec), "glMaterialf": st.tuples(enum, enum, f),
    "glLightModelfv": st.tuples(enum, vec), "glFogf": st.tuples(enum, f),
    "glFogi": st.tuples(enum, i),
    "glMatrixMode": st.tuples(enum), "glLoadIdentity": st.tuples(),
    "glPushMatrix": st.tuples(), "glPopMatrix": st.tuples(),
    "glTranslatef": st.tuples(f, f, f), "glRotatef": st.tuples(f, f, f, f),
    "glScalef": st.tuples(f, f, f), "glFrustum": st.tuples(f, f, f, f, f, f),
    "glOrtho": st.tuples(f, f, f, f, f, f), "gluPerspective": st.tuples(f, f, f, f),
    "glViewport": st.tuples(i, i, i, i), "glDepthRange": st.tuples(f, f),
    "glShadeModel": st.tuples(enum), "glCullFace": st.tuples(enum),
    "glFrontFace": st.tuples(enum), "glDepthFunc": st.tuples(enum),
    "glClearColor": st.tuples(f, f, f, f), "glClear": st.tuples(i),
    "glGenLists": st.tuples(i), "glNewList": st.tuples(i, enum), "glEndList": st.tuples(),
    "glCallList": st.tuples(i), "glDeleteLists": st.tuples(i, i),
    "glVertexPointer": st.tuples(i, enum, i, small_array),
    "glNormalPointer": st.tuples(enum, i, small_array),
    "glEnableClientState": st.tuples(enum), "glDisableClientState": st.tuples(enum),
    "glDrawArrays": st.tuples(enum, i, i),
    "glDrawElements": st.tuples(enum, i, enum, st.lists(i, max_size=12)),
    "glGetFloatv": st.tuples(enum), "glGetIntegerv": st.tuples(enum),
    "glGenTextures": st.tuples(i), "glBindTexture": st.tuples(enum, i),
    "glTexParameteri": st.tuples(enum, enum, i),
    "glutSolidSphere": st.tuples(f, i, i), "glutSolidCube": st.tuples(f),
    "glutSolidTeapot": st.tuples(f), "glutSolidTorus": st.tuples(f, f, i, i),
    "glReadPixels": st.tuples(i, i, i, i, enum, enum),
    "glGetError": st.tuples(),
    "glFogfv": st.tuples(enum, vec), "glLoadMatrixf": st.tuples(st.lists(f, min_size=16,
                                                                          max_size=16)),
    "glBlendColor": st.tuples(f, f, f, f), "glBlendFunc": st.tuples(enum, enum),
    "glColorPointer": st.tuples(i, enum, i, small_array),
    "glDrawRangeElements": st.tuples(enum, i, i, i, enum, st.lists(i, max_size=12)),
    "glTexEnvfv": st.tuples(enum, enum, vec),
}
call = st.sampled_from(sorted(CALLS)).flatmap(lambda name: CALLS[name].map(lambda a: (name, a)))

ALLOWED = (TypeError, ValueError, NotImplementedError)
W, H = 12, 10


@FUZZ
@given(calls=st.lists(call, min_size=1, max_size=30))
def test_random_gl_call_sequences(calls):
    G.Context(W, H)
    G.glMatrixMode(G.GL_PROJECTION)
    G.gluPerspective(40, W / H, 1, 10)
    G.glMatrixMode(G.GL_MODELVIEW)
    G.glTranslatef(0, 0, -4)
    for name, args in calls:
        try:
            getattr(G, name)(*args)
        except ALLOWED:
            pass
    G.glEnd()                                     # a glBegin left open: an error, no more
    G.glutSolidSphere(1.0, 8, 6)
    G.glFinish()
    rgba = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_FLOAT), np.float32)
    assert np.all(np.isfinite(rgba)) and rgba.min() >= 0.0 and rgba.max() <= 1.0
    ctx = G.current_context()
    assert np.all(np.isfinite(ctx.color)), "NaN or inf in the colour buffer"


# every public function of shadelab.gl, called with one argument of a wrong type
_NEVER = {"glutMainLoop", "glutMainLoopEvent", "glutLeaveMainLoop"}   # they wait for events


def _arity(fn):
    import inspect
    try:
        ps = list(inspect.signature(fn.__wrapped__ if hasattr(fn, "__wrapped__") else fn)
                  .parameters.values())
    except (TypeError, ValueError):
        return 0
    ps = [p for p in ps if p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)]
    if hasattr(fn, "__wrapped__") and ps and ps[0].name == "ctx":
        ps = ps[1:]
    return len(ps)


PUBLIC = sorted(n for n in G.__all__ if n.startswith("gl") and n not in _NEVER
                and callable(getattr(G, n)) and not isinstance(getattr(G, n), type)
                and _arity(getattr(G, n)) > 0)
WRONG = (st.sampled_from([None, "x", "", b"\x00", object(), 2 ** 70, -2 ** 70, 2 ** 64,
                          float("nan"), float("inf"), -float("inf"), 1.5, -1, [], {},
                          [float("nan")] * 4, [None], ()]) | st.text(max_size=4))


@FUZZ
@given(name=st.sampled_from(PUBLIC), data=st.data())
def test_wrong_argument_types_raise_type_or_value_errors(name, data):
    """Like PyOpenGL (whose ctypes layer says ``TypeError: wrong type``): a call that
    cannot convert an argument raises TypeError or ValueError, or records a GL error;
    never KeyError, IndexError, AttributeError, OverflowError or MemoryError, never a
    hang; and the next valid draw still draws a finite picture."""
    fn = getattr(G, name)
    n = _arity(fn)
    args = [1] * n
    for pos in data.draw(st.lists(st.integers(0, n - 1), min_size=1, max_size=n, unique=True)):
        args[pos] = data.draw(WRONG)
    G.Context(W, H)
    try:
        fn(*args)
    except (TypeError, ValueError, NotImplementedError, G.GLError):
        pass
    if G.current_context() is None:
        G.Context(W, H)
    G.glEnd()
    G.glGetError()
    G.glutSolidCube(1.0)
    G.glFinish()
    rgba = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_FLOAT), np.float32)
    assert np.all(np.isfinite(rgba)) and rgba.min() >= 0.0 and rgba.max() <= 1.0
