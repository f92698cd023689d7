"""Write ``src/shadelab/gl/__init__.pyi``: the type hints of ``shadelab.gl``, from one place.

The ~700 ``gl*``/``glu*``/``glut*`` functions are wrappers (``@gl()`` in
``gl/api/calls.py`` passes the current context as ``ctx``; the GLUT functions
forward to :class:`~shadelab.gl.glut.window.Glut`'s methods), so their hints are
not written beside each function but derived here from the runtime exports and
OpenGL's type conventions:

* the parameter names are the runtime ones (``ctx`` and the bound internals
  ``_n``, ``_name``... left out), so a call by keyword that type-checks runs;
* a type suffix (``glVertex3f``: ``f``/``d`` float, ``b s i ub us ui`` int,
  ``v`` an array) types the values; enum parameters (``target``, ``pname``,
  ``mode``, ``cap``, ``face``, ``light``, ``type``, ``format``...) are ``int``;
  pointers and arrays are ``_Array`` (anything NumPy converts, bytes, a ctypes
  array; ``_Pointer`` adds a buffer offset and ``None``);
* returns: ``None`` when the function returns no value (read from its source),
  otherwise the table ``RETURNS`` (glGet*, glGen*, glIs*, gluNew*, glutGet...).

``tests/gl/test_stub.py`` checks that the stub is what this script writes now and
that it lists exactly the runtime exports with their parameter names, so the
two cannot drift apart. Regenerate after adding a GL function::

    python -m tests.tools.gl_stub            # rewrites src/shadelab/gl/__init__.pyi
"""

from __future__ import annotations

import ast
import ctypes
import inspect
import re
import sys
import textwrap
from collections.abc import Callable
from pathlib import Path

import shadelab.gl as gl
from shadelab.gl.glut.window import FUNCTIONS as GLUT_FUNCTIONS
from shadelab.gl.glut.window import Glut

STUB = Path(gl.__file__).resolve().parent / "__init__.pyi"

HEADER = '''\
# Type hints of shadelab.gl, written by tests/tools/gl_stub.py from the runtime
# exports: do not edit by hand (tests/gl/test_stub.py checks it is up to date).
import ctypes
from collections.abc import Callable
from typing import Any, NoReturn, TypeAlias

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .api.nurbs import GLUnurbs as GLUnurbs
from .api.quadrics import GLUquadric as GLUquadric
from .api.selection import GLSelectRecord as GLSelectRecord
from .api.tess import GLUtesselator as GLUtesselator
from .context import Context as Context
from .context import GLError as GLError
from .context import current_context as current_context

# what PyOpenGL takes for a GL array: a NumPy array or anything it converts, bytes, ctypes
_Array: TypeAlias = ArrayLike | bytes | bytearray | memoryview | ctypes.Array[Any]
# a pointer argument: an array, an offset into the bound buffer object, or None
_Pointer: TypeAlias = _Array | int | ctypes.c_void_p | None
# a GLboolean: GL_TRUE/GL_FALSE or a Python bool
_Bool: TypeAlias = bool | int
# what a glGet* returns: one value (a NumPy scalar) or an array of the state's length
_Got: TypeAlias = NDArray[Any] | np.generic
'''

# classes and functions the header imports from their own modules
IMPORTED = {"Context", "GLError", "current_context", "GLUnurbs", "GLUquadric", "GLSelectRecord",
            "GLUtesselator"}

SUFFIX = {"f": "float", "d": "float", "b": "int", "s": "int", "i": "int", "ub": "int",
          "us": "int", "ui": "int"}

ENUMS = {"target", "pname", "mode", "cap", "face", "light", "type", "format", "internalformat",
         "internalFormat", "func", "usage", "access", "opcode", "sfail", "dpfail", "dppass",
         "sfactor", "dfactor", "srcRGB", "dstRGB", "srcAlpha", "dstAlpha", "modeRGB",
         "modeAlpha", "query", "which", "plane", "coord", "property", "name", "errorCode",
         "orientation", "normal", "draw", "op", "outputType", "what", "profile", "flags",
         "cursor", "button", "component", "font", "layer", "token", "cap"}

INTS = {"width", "height", "level", "border", "xoffset", "yoffset", "count", "first", "start",
        "end", "stride", "drawcount", "slices", "stacks", "loops", "rings", "nsides", "list",
        "base", "mask", "n", "i", "j", "i1", "i2", "j1", "j2", "un", "vn", "range", "buffer",
        "texture", "size", "offset", "value", "index", "wid", "mid", "item",
        "submenu", "parent", "msecs", "major", "minor", "ignore", "character", "num_levels",
        "pattern", "uorder", "vorder", "order", "s", "key"}

FLOATS = {"red", "green", "blue", "alpha", "depth", "angle", "factor", "units", "ref", "left",
          "right", "bottom", "top", "near", "far", "zNear", "zFar", "fovy", "aspect", "eyeX",
          "eyeY", "eyeZ", "centerX", "centerY", "centerZ", "upX", "upY", "upZ", "radius",
          "innerRadius", "outerRadius", "inner", "outer", "u", "u1", "u2", "v1", "v2", "xorig",
          "yorig", "xmove", "ymove", "xfactor", "yfactor", "delx", "dely", "scale", "winX",
          "winY", "winZ", "x", "y", "objX", "objY", "objZ", "clipW", "sweep", "z", "w", "r", "g",
          "b",
          "param", "t", "q", "x1", "y1", "x2", "y2"}

ARRAYS = {"v", "params", "array", "data", "pointer", "pixels", "indices", "bitmap", "m",
          "lists", "textures", "buffers", "equation", "control", "sKnots", "tKnots", "uv"}

OPTIONAL_ARRAYS = {"model", "proj", "view"}

# the integers that say how many or which, even in a function with a float suffix
STRUCTURAL = {"level", "n", "count", "size", "stride", "order", "uorder", "vorder", "un", "vn",
              "i", "j", "first"}

# window coordinates: x and y are pixels (GLint) in these, object coordinates elsewhere
PIXEL_XY = {"glViewport", "glScissor", "glCopyPixels", "glReadPixels", "glCopyTexImage1D",
            "glCopyTexImage2D", "glCopyTexSubImage1D", "glCopyTexSubImage2D",
            "glutInitWindowPosition", "glutPositionWindow", "glutWarpPointer",
            "glutCreateSubWindow"}

# per function: the exceptions to the tables above
OVERRIDES: dict[str, dict[str, str]] = {
    "glDepthMask": {"flag": "_Bool"}, "glEdgeFlag": {"flag": "_Bool"},
    "glEdgeFlagv": {"flag": "_Array"},
    "glSelectBuffer": {"buffer": "_Array | None"},
    "glSampleCoverage": {"invert": "_Bool"}, "gluNurbsCurve": {"knots": "_Array"},
    "gluLoadSamplingMatrices": {"perspective": "_Array"},
    "glFeedbackBuffer": {"buffer": "_Array | None"},
    "glPointSize": {"size": "float"}, "glLineWidth": {"width": "float"},
    "glutSolidCube": {"size": "float"}, "glutWireCube": {"size": "float"},
    "glutSolidTeapot": {"size": "float"}, "glutWireTeapot": {"size": "float"},
    "glutSolidCone": {"base": "float", "height": "float"},
    "glutWireCone": {"base": "float", "height": "float"},
    "glutSolidCylinder": {"height": "float"}, "glutWireCylinder": {"height": "float"},
    "gluCylinder": {"base": "float", "top": "float", "height": "float"},
    "gluPartialDisk": {"start": "float"},
    "glutSolidSierpinskiSponge": {"offset": "_Array"},
    "glutWireSierpinskiSponge": {"offset": "_Array"},
    "glStencilFunc": {"ref": "int"}, "glStencilOp": {"fail": "int", "zfail": "int",
                                                     "zpass": "int"},
    "glClearStencil": {"s": "int"}, "glClearIndex": {"c": "float"},
    "gluLookAt": {},
    "glutSetOption": {"value": "int"}, "glutSetColor": {"r": "float", "g": "float",
                                                        "b": "float"},
    "glutInitDisplayString": {"string": "str | bytes"},
    "glutSetWindowTitle": {"title": "str | bytes"}, "glutSetIconTitle": {"title": "str | bytes"},
    "glutCreateWindow": {"title": "str | bytes"},
    "glutAddMenuEntry": {"label": "str | bytes"}, "glutAddSubMenu": {"label": "str | bytes"},
    "glutChangeToMenuEntry": {"label": "str | bytes"},
    "glutChangeToSubMenu": {"label": "str | bytes"},
    "glutExtensionSupported": {"name": "str | bytes"},
    "glutGetProcAddress": {"name": "str | bytes"},
    "glutInit": {"argv": "str | bytes"},
    "glGetBufferSubData": {"data": "_Array | None"},
    "glReadPixels": {"array": "_Array | None", "outputType": "type | None"},
    **{f"glReadPixels{s}": {"array": "_Array | None", "outputType": "type | None"}
       for s in ("b", "ub", "s", "us", "i", "ui", "f", "d")},
    "glGetTexImage": {"array": "_Array | None", "outputType": "type | None"},
    "glGetMapdv": {"v": "_Array | None"}, "glGetMapfv": {"v": "_Array | None"},
    "glGetMapiv": {"v": "_Array | None"},
    "gluUnProject4": {"near": "float", "far": "float"},
    "glTexCoordPointer": {"pointer": "_Pointer"}, "glVertexPointer": {"pointer": "_Pointer"},
    "glNormalPointer": {"pointer": "_Pointer"}, "glColorPointer": {"pointer": "_Pointer"},
    "glEdgeFlagPointer": {"pointer": "_Pointer"},
    "glInterleavedArrays": {"pointer": "_Pointer"},
    "glDrawElements": {"indices": "_Pointer"}, "glDrawRangeElements": {"indices": "_Pointer"},
    "glBufferData": {"data": "_Array | int | None", "size": "int | _Array | None",
                     "usage": "int | None"},
    "glBufferSubData": {"size": "int | _Array", "data": "_Array | None"},
    "as_8_bit": {"x": "str | bytes", "encoding": "str"},
    "glGetString": {"name": "int"},
    "glEnableClientState": {"array": "int"}, "glDisableClientState": {"array": "int"},
    "glLineStipple": {"factor": "int"}, "glAccum": {"value": "float"},
    "gluTessProperty": {"value": "float"}, "gluNurbsProperty": {"value": "float"},
    "gluTessBeginPolygon": {"data": "Any"},
    **{f"glMap{k}{t}": {"rest": "_Array"} for k in "12" for t in "fd"},
    "glColorMask": dict.fromkeys(("r", "g", "b", "a"), "_Bool"),
    "glDrawPixels": {"unpacked": "NDArray[Any] | None"},
    "glBitmap": {"unpacked": "NDArray[Any] | None"},
    "glPolygonStipple": {"mask": "_Array", "unpacked": "NDArray[Any] | None"},
    "glTexCoordPointerf": {"p": "_Array"},
    "gluPickMatrix": {"x": "float", "y": "float", "viewport": "_Array"},
    "gluQuadricCallback": {"callback": "Callable[..., Any] | None"},
    "gluTessVertex": {"location": "_Array", "data": "Any"},
    "gluScaleImage": {"widthin": "int", "heightin": "int", "typein": "int", "datain": "_Array",
                      "widthout": "int", "heightout": "int", "typeout": "int",
                      "dataout": "_Array"},
}

# callback parameters of GLUT (and GLU's callbacks): any callable; their own arguments vary
CALLBACKS = {"func", "fn"}

RETURNS: dict[str, str] = {
    "glGetError": "int", "glIsEnabled": "bool", "glGetString": "bytes | None",
    "glGenBuffers": "int | NDArray[np.uint32]", "glGenTextures": "np.uint32 | NDArray[np.uint32]",
    "glGenLists": "int", "glIsBuffer": "bool", "glIsList": "bool", "glIsTexture": "bool",
    "glAreTexturesResident": "bool",
    "glGetBufferParameteriv": "int", "glGetBufferPointerv": "int | None",
    "glGetBufferSubData": "NDArray[np.uint8]", "glMapBuffer": "int", "glUnmapBuffer": "bool",
    "glReadPixels": "NDArray[Any] | bytes", "glGetTexImage": "NDArray[Any] | bytes",
    **{f"glReadPixels{s}": "NDArray[Any] | bytes" for s in ("b", "ub", "s", "us", "i", "ui", "f",
                                                             "d")},
    "glRenderMode": "int | list[GLSelectRecord]"
    " | list[Any]", "glSelectBuffer": "Any", "glFeedbackBuffer": "Any",
    "glGetClipPlane": "NDArray[np.float64]", "glGetPolygonStipple": "NDArray[np.uint8]",
    "gluGetNurbsProperty": "float", "gluGetTessProperty": "float",
    "gluNewNurbsRenderer": "GLUnurbs", "gluNewQuadric": "GLUquadric", "gluNewTess":
    "GLUtesselator", "gluErrorString": "bytes | None",
    "gluProject": "tuple[float, float, float]", "gluUnProject": "tuple[float, ...]",
    "gluUnProject4": "tuple[float, ...]", "gluBuild2DMipmaps": "int", "gluBuild1DMipmaps": "int", "gluScaleImage": "int",
    **{f"glGetPixelMap{t}v": "NDArray[Any]" for t in ("f", "ui", "us")},
    "as_8_bit": "bytes", "buffer_offset": "ctypes.c_void_p",
    **{f"gl{a}Pointer{t}": "None" for a in ("Vertex", "Normal", "Color", "TexCoord")
       for t in ("b", "d", "f", "i", "s", "ub", "ui", "us")},
    "glColor": "None", "glMaterial": "None", "glRasterPos": "None", "glVertex": "None",
    "glutBitmapHeight": "int", "glutBitmapLength": "int", "glutBitmapWidth": "int",
    "glutCreateMenu": "int", "glutCreateWindow": "int", "glutCreateSubWindow": "int",
    "glutDeviceGet": "int", "glutExtensionSupported": "int", "glutGet": "int",
    "glutGetColor": "float", "glutGetMenu": "int", "glutGetModifiers": "int",
    "glutGetWindow": "int", "glutInit": "list[str]", "glutLayerGet": "int",
    "glutStrokeHeight": "float", "glutStrokeLength": "int", "glutStrokeLengthf": "float",
    "glutStrokeWidth": "int", "glutStrokeWidthf": "float", "glutGetProcAddress": "None",
}
# glGet*v and friends: a NumPy scalar or array (PyOpenGL's convention)
GOT = re.compile(r"^gl(Get(Boolean|Double|Float|Integer)v?|GetLight|GetMaterial|GetMap|GetTex)")


def runtime_target(name: str, fn: Callable) -> Callable:
    """The function whose parameters ``shadelab.gl.<name>`` takes."""
    if name in GLUT_FUNCTIONS:
        return getattr(Glut, name)
    return inspect.unwrap(fn)


def runtime_parameters(name: str, fn: Callable) -> list[inspect.Parameter]:
    """The parameters a caller of ``shadelab.gl.<name>`` passes (no ctx/self, no _internals)."""
    params = list(inspect.signature(runtime_target(name, fn)).parameters.values())
    if params and params[0].name in ("ctx", "self"):
        params = params[1:]
    return [p for p in params if not p.name.startswith("_")]


def _returns_value(fn: Callable) -> bool:
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(fn)))
    except (OSError, TypeError, SyntaxError):
        return True
    body = tree.body[0]
    nested = {id(n) for f in ast.walk(body) if f is not body
              and isinstance(f, (ast.FunctionDef, ast.Lambda)) for n in ast.walk(f)}
    return any(isinstance(r, ast.Return) and r.value is not None and id(r) not in nested
               and not (isinstance(r.value, ast.Constant) and r.value.value is None)
               for r in ast.walk(body))


def _suffix(name: str, names: set[str]) -> tuple[str | None, bool]:
    """(value type from the GL type suffix or None, whether it ends in v)."""
    m = re.match(r"^(gl[A-Za-z]+?[1-4]?)(ub|us|ui|b|s|i|f|d)(v?)$", name)
    if m:
        stem, suf, vec = m.groups()
        siblings = {stem + s + vec for s in SUFFIX} - {name}
        if siblings & names or re.search(r"[1-4]$", stem) or vec:
            return SUFFIX[suf], bool(vec)
    return None, name.endswith("v") and name[:-1] in names


def param_type(fname: str, p: inspect.Parameter, suffix: str | None, vec: bool) -> str | None:
    """The annotation of one parameter, or None when no rule knows it."""
    over = OVERRIDES.get(fname, {})
    n = p.name
    if n in over:
        t = over[n]
    elif n in CALLBACKS and fname.startswith(("glu", "glut")):
        t = "Callable[..., Any] | None"
    elif n in ENUMS:
        t = "int"
    elif n in ("x", "y") and fname in PIXEL_XY:
        t = "int"
    elif suffix is not None and n in STRUCTURAL:
        t = "int"
    elif vec or (n in ARRAYS and not (suffix and n == "v")) or (n == "p" and "Pointer" in fname):
        t = "_Array"
    elif n in OPTIONAL_ARRAYS:
        t = "_Array | None"
    elif suffix is not None:
        t = suffix
    elif n in FLOATS:
        t = "float"
    elif n in INTS:
        t = "int"
    elif n in ("label", "string", "title", "argv"):
        t = "str | bytes"
    elif n in ("nurb",):
        t = "GLUnurbs"
    elif n in ("quad",):
        t = "GLUquadric"
    elif n in ("tess",):
        t = "GLUtesselator"
    elif n in ("flag",):
        t = "_Bool"
    elif p.kind is p.VAR_POSITIONAL and n in ("args", "a", "rest"):
        t = "float"
    else:
        return None
    if p.default is None and "None" not in t:
        t += " | None"
    return t


def _default(p: inspect.Parameter) -> str:
    return "" if p.default is p.empty else " = ..."


def function_stub(name: str, fn: Callable, names: set[str]) -> tuple[str, list[str]]:
    """(the stub's ``def`` line, the parameters no rule typed)."""
    if getattr(fn, "__module__", "") == "shadelab.gl.unsupported":
        return f"def {name}(*args: Any, **kwargs: Any) -> NoReturn: ...", []
    suffix, vec = _suffix(name, names)
    unknown = []
    parts = []
    star = False
    for p in runtime_parameters(name, fn):
        t = param_type(name, p, suffix, vec)
        if t is None:
            unknown.append(p.name)
            t = "Any"
        if p.kind is p.VAR_POSITIONAL:
            parts.append(f"*{p.name}: {t}")
            star = True
        elif p.kind is p.VAR_KEYWORD:
            parts.append(f"**{p.name}: {t}")
        elif p.kind is p.KEYWORD_ONLY:
            if not star:
                parts.append("*")
                star = True
            parts.append(f"{p.name}: {t}{_default(p)}")
        else:
            parts.append(f"{p.name}: {t}{_default(p)}")
    target = runtime_target(name, fn)
    if name in RETURNS:
        ret = RETURNS[name]
    elif GOT.match(name):
        ret = "_Got"
    elif not _returns_value(target):
        ret = "None"
    else:
        unknown.append("return")
        ret = "Any"
    return f"def {name}({', '.join(parts)}) -> {ret}: ...", unknown


def _value_stub(name: str, value: object) -> str:
    if isinstance(value, type) and issubclass(value, ctypes.Array):
        return f"{name}: type[ctypes.Array[ctypes.{value._type_.__name__}]]"
    if isinstance(value, type) and value.__module__ == "ctypes":
        return f"{name} = ctypes.{value.__name__}"
    if value is None:
        return f"{name}: None"
    return f"{name}: {type(value).__name__}"


def render() -> tuple[str, dict[str, list[str]]]:
    """(the stub's text, function -> parameters no rule typed)."""
    names = set(gl.__all__)
    lines = [HEADER, "__all__ = ["]
    lines += [f"    {n!r}," for n in sorted(gl.__all__)]
    lines += ["]", ""]
    unknown: dict[str, list[str]] = {}
    values, funcs = [], []
    for n in sorted(gl.__all__):
        if n in IMPORTED:
            continue
        obj = getattr(gl, n)
        if inspect.isfunction(obj):
            line, miss = function_stub(n, obj, names)
            funcs.append(line)
            if miss:
                unknown[n] = miss
        else:
            values.append(_value_stub(n, obj))
    text = "\n".join(lines + values + [""] + funcs) + "\n"
    return text, unknown



def main(argv: list[str] | None = None) -> int:
    """Rewrite the stub; ``--check`` only says whether it is up to date (exit 1 if not)."""
    argv = sys.argv[1:] if argv is None else argv
    text, unknown = render()
    for n, miss in sorted(unknown.items()):
        print(f"no rule for {n}: {', '.join(miss)} (typed Any)", file=sys.stderr)
    if "--check" in argv:
        same = STUB.is_file() and STUB.read_text() == text
        print("up to date" if same else f"{STUB} is out of date: run python -m tests.tools.gl_stub")
        return 0 if same else 1
    STUB.write_text(text)
    print(f"wrote {STUB} ({text.count('def ')} functions)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
