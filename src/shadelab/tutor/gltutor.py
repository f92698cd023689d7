"""The Light & Material and Light Position tutors: GL code that runs, and two views of it.

The screen-space view is made by running the program text the command
window shows through :mod:`shadelab.gl` (the model is compiled once into a
display list). The copy button's script is the same text with a header and
a ``glReadPixels`` at the end, so it reproduces the frame pixel for pixel.

The world-space view draws the same model with the same light and material
from an orbiting camera (again through :mod:`shadelab.gl`), then overlays
the axes, the light, its spot cone and the eye with its frustum
(:mod:`shadelab.tutor.worldview`).
"""

from __future__ import annotations

import math
import os
import re
import tempfile
import threading

import numpy as np

from ..scene.presets import MATERIALS
from . import worldview
from .base import Tutor
from .code import Code, number, vector
from .params import CUTOFF, Param, ParamSet

__all__ = ["GLTutor", "MODELS", "PRESETS", "SCREEN_SIZE", "WORLD_SIZE"]

SCREEN_SIZE = 512
WORLD_SIZE = 512
REDUCED_MIN = 128
"""The smallest side the screen view is drawn at under overload (pixels): a torus and its
highlight still read at this size, enlarged 4x by the page."""
FOVY, NEAR, FAR = 60.0, 1.0, 256.0

MODELS = ("torus", "sphere", "teapot", "plane")
"""The model menu (plus any OBJ file the page sends)."""
PRESETS = tuple(MATERIALS)
"""The classic material table, by name."""

_MODEL_CODE = {
    "torus": ["glutSolidTorus(0.275, 0.85, 24, 48)"],
    "sphere": ["glutSolidSphere(1.0, 48, 32)"],
    "teapot": ["glutSolidTeapot(0.8)"],
    "plane": ["glNormal3f(0.0, 0.0, 1.0)",
              "for i in range(32):",
              "    glBegin(GL_QUAD_STRIP)",
              "    for j in range(33):",
              "        glVertex3f(-1.2 + 0.075 * j, -1.2 + 0.075 * (i + 1), 0.0)",
              "        glVertex3f(-1.2 + 0.075 * j, -1.2 + 0.075 * i, 0.0)",
              "    glEnd()"],
}

_COLOR_HELP = ("red", "green", "blue", "alpha (not used by lighting; diffuse alpha is the "
               "vertex alpha)")


def _color(name, default, what):
    return Param(name, 4, 0.0, 1.0, step=0.005, digits=2, default=default,
                 help=tuple(f"{what}: {c}" for c in _COLOR_HELP))


def _params(kind: str) -> ParamSet:
    lm = kind == "light_material"
    ps = ParamSet()
    ps.add(Param("light_pos", 4, (-5.0, -5.0, -5.0, 0.0), (5.0, 5.0, 5.0, 1.0), step=0.02,
                 default=[-2.0, 2.0, 2.0, 1.0] if lm else [1.5, 1.0, 1.0, 0.0],
                 help=("GL_POSITION x (transformed by the modelview matrix in force at the call)",
                       "GL_POSITION y", "GL_POSITION z",
                       "GL_POSITION w: 0 = a directional light shining along -(x, y, z); "
                       "otherwise a point light at (x/w, y/w, z/w)")))
    ps.add(_color("light_Ka", [0.0, 0.0, 0.0, 1.0], "light GL_AMBIENT (Ia)"))
    ps.add(_color("light_Kd", [1.0, 1.0, 1.0, 1.0], "light GL_DIFFUSE (Ip, diffuse)"))
    ps.add(_color("light_Ks", [1.0, 1.0, 1.0, 1.0], "light GL_SPECULAR (Ip, specular)"))
    ps.add(Param("spot_direction", 3, -2.0, 2.0, step=0.01, default=[1.0, -1.0, -1.0],
                 help=tuple(f"GL_SPOT_DIRECTION {c} (transformed like a normal by the modelview)"
                            for c in "xyz")))
    ps.add(Param("spot_exponent", 1, 0.0, 128.0, step=0.25, default=30.0,
                 help="GL_SPOT_EXPONENT: the spot factor is cos(angle from the axis)^exponent"))
    ps.add(Param("spot_cutoff", 1, 0.0, 180.0, step=0.25, kind=CUTOFF, default=180.0,
                 help="GL_SPOT_CUTOFF: half-angle of the cone in degrees, 0..90, or 180 for no "
                      "cone "
                      "(drag past 90 to switch it off)"))
    ps.add(Param("constant_attenuation", 1, 0.0, 5.0, step=0.01, default=1.0,
                 help="kc in 1 / (kc + kl d + kq d^2): the light's distance attenuation"))
    ps.add(Param("linear_attenuation", 1, 0.0, 5.0, step=0.01, default=0.0,
                 help="kl in 1 / (kc + kl d + kq d^2), d the distance to the light"))
    ps.add(Param("quadratic_attenuation", 1, 0.0, 5.0, step=0.01, default=0.0,
                 help="kq in 1 / (kc + kl d + kq d^2) (physically, light falls off as 1/d^2)"))
    ps.add(_color("lmodel_Ka", [0.2, 0.2, 0.2, 1.0], "GL_LIGHT_MODEL_AMBIENT, the global ambient"))
    ps.add(Param("local_viewer", 1, 0, 1, step=0.05, digits=0, kind="bool", default=0,
                 help="GL_LIGHT_MODEL_LOCAL_VIEWER: GL_TRUE computes the view vector per vertex; "
                      "GL_FALSE takes it as (0, 0, 1)"))
    ps.add(Param("two_side", 1, 0, 1, step=0.05, digits=0, kind="bool", default=0,
                 help="GL_LIGHT_MODEL_TWO_SIDE: GL_TRUE lights back faces with the back material "
                      "and the flipped normal"))
    ps.add(_color("material_Ka", [0.11, 0.06, 0.11, 1.0], "material GL_AMBIENT (ka Od)"))
    ps.add(_color("material_Kd", [0.43, 0.47, 0.54, 1.0], "material GL_DIFFUSE (kd Od)"))
    ps.add(_color("material_Ks", [0.33, 0.33, 0.52, 1.0], "material GL_SPECULAR (ks Os)"))
    ps.add(_color("material_Ke", [0.0, 0.0, 0.0, 0.0], "material GL_EMISSION (glow)"))
    ps.add(Param("material_Se", 1, 0.0, 128.0, step=0.25, default=10.0,
                 help="material GL_SHININESS: the specular exponent n, 0..128"))
    ps.add(Param("eye", 3, -10.0, 10.0, step=0.02, default=[0.0, 0.0, 3.0],
                 help=tuple(f"gluLookAt eye {c}: where the camera is" for c in "xyz")))
    ps.add(Param("center", 3, -5.0, 5.0, step=0.02, default=[0.0, 0.0, 0.0],
                 help=tuple(f"gluLookAt center {c}: the point looked at" for c in "xyz")))
    ps.add(Param("up", 3, -2.0, 2.0, step=0.01, default=[0.0, 1.0, 0.0],
                 help=tuple(f"gluLookAt up {c}: which way is up in the picture" for c in "xyz")))
    ps.add(Param("spin", 2, -180.0, 180.0, step=0.5, default=[20.0, -30.0] if lm else [0.0, 0.0],
                 help=("rotation of the model about x, degrees (drag the screen-space view)",
                       "rotation of the model about y, degrees")))
    ps.add(Param("light_first", 1, 0, 1, step=0.05, digits=0, kind="bool", default=0,
                 help="1: glLightfv(GL_POSITION) before gluLookAt (a light fixed to the eye); "
                      "0: after it (a light fixed in the world)"))
    ps.add(Param("world", 3, (-180.0, -89.0, 4.0), (180.0, 89.0, 40.0), step=0.5,
                 default=[35.0, 25.0, 10.0] if lm else [-60.0, 28.0, 10.0],
                 help=("world-space camera azimuth, degrees (drag the world-space view)",
                       "world-space camera elevation, degrees",
                       "world-space camera distance from the origin (mouse wheel)")))
    return ps


PAGES = {
    "light_material": {
        "material": ("light_pos", "light_color", "material", "draw"),
        "light model": ("light_pos", "light_color", "lmodel", "draw"),
        "spotlight": ("light_pos", "spot", "draw"),
    },
    "light_position": {
        "position": ("light_pos", "lookat", "draw"),
    },
}


UPLOAD_SECONDS = 30.0
"""The time an uploaded OBJ may take to check and load (in its own process)."""

_MTLLIB = re.compile(r"^[ \t]*mtllib\b[^\n]*", re.M)
_MESHES = {}              # upload path -> (Mesh, Material), while its session lasts
_DISK = {}                # session upload folder -> bytes of uploads it holds on disk
_DISK_LOCK = threading.Lock()


def upload_bytes() -> int:
    """Bytes of uploaded OBJ files on disk, all sessions together."""
    with _DISK_LOCK:
        return sum(_DISK.values())


def _reserve(folder: str, size: int, fname: str) -> int:
    """Count ``size`` more bytes for ``folder`` (ValueError past the caps); returns what
    the folder held before."""
    from . import protocol
    if size > protocol.UPLOAD_BYTES_SESSION:
        raise ValueError(f"{fname}: {size} bytes; an upload may have at most "
                         f"{protocol.UPLOAD_BYTES_SESSION} bytes")
    with _DISK_LOCK:
        held = _DISK.get(folder, 0)
        if sum(_DISK.values()) + size > protocol.UPLOAD_BYTES_TOTAL:
            raise ValueError(f"{fname}: the server's space for uploads is full "
                             f"({protocol.UPLOAD_BYTES_TOTAL} bytes for all pages); "
                             "try again when other pages have closed")
        _DISK[folder] = held + size
    return held


def _load_child(path, conn):
    try:
        from ..scene.io import load_merged_mesh
        conn.send(("ok", load_merged_mesh(path)))
    except ValueError as e:
        conn.send(("error", str(e)))
    except Exception as e:                            # noqa: BLE001 - reported, not raised here
        conn.send(("error", f"{type(e).__name__}: {e}"))
    finally:
        conn.close()


def _load_isolated(path: str, fname: str):
    """``load_merged_mesh(path)`` in a child process, killed after UPLOAD_SECONDS."""
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    recv, send = ctx.Pipe(duplex=False)
    proc = ctx.Process(target=_load_child, args=(path, send), daemon=True)
    proc.start()
    send.close()
    try:
        if not recv.poll(UPLOAD_SECONDS):
            raise ValueError(f"{fname}: checking and loading took more than {UPLOAD_SECONDS:g} s "
                             "(the upload budget); try a smaller mesh")
        status, value = recv.recv()
    except EOFError:
        raise ValueError(f"{fname}: the loader stopped without an answer") from None
    finally:
        recv.close()
        if proc.is_alive():
            proc.kill()
        proc.join()
    if status != "ok":
        raise ValueError(value)
    return value


def _safe_obj_name(name: str) -> str:
    base = os.path.basename(name.replace("\\", "/"))
    base = re.sub(r"[^A-Za-z0-9._-]", "_", base)[:100] or "model.obj"
    if not base.lower().endswith(".obj") or base.startswith("."):
        raise ValueError(f"model file: expected a .obj file name, got {name!r}")
    return base


class GLTutor(Tutor):
    """State, code and pictures of one page's Light & Material or Light Position tutor."""

    VIEWS = ("screen", "world")
    REDUCED = ("screen",)

    def __init__(self, kind: str) -> None:
        if kind not in PAGES:
            raise ValueError(f"unknown GL tutor {kind!r}")
        self.kind = kind
        self.NAME = kind.replace("_", " ")
        self.ps = _params(kind)
        self.model = "torus"
        self.page = next(iter(PAGES[kind]))
        self.obj = None             # (file name, path on disk, centre, scale)
        self.uploads = 0            # OBJ files loaded: a new one under an old name is new
        self._tmp = None
        self.views = None           # render-thread state (contexts, display lists)

    def meta(self) -> dict:
        return {"views": list(self.VIEWS), "models": list(MODELS), "presets": list(PRESETS),
                "pages": list(PAGES[self.kind]), "size": SCREEN_SIZE}

    # -- messages ------------------------------------------------------------------------
    def set(self, params: dict) -> set:
        """Check every change first, then apply all (a bad one changes nothing)."""
        changes = [self.ps.set(k, v) for k, v in params.items()]
        before = self.ps.snapshot()
        self.ps.apply(changes)
        v = self.ps.values
        if v["constant_attenuation"] == v["linear_attenuation"] == v["quadratic_attenuation"] == 0:
            self.ps.values = before
            raise ValueError("attenuation: kc, kl and kq cannot all be 0 "
                             "(1 / (kc + kl d + kq d^2) would be infinite)")
        if all(name == "world" for name, _, _ in changes):
            return {"world"}
        return {"screen", "world"}

    def rotate(self, view: str, dx: float, dy: float) -> set:
        if view == "world":
            az, el, dist = self.ps.values["world"]
            self.ps.values["world"] = [_wrap(round(az - 0.5 * dx, 2)),
                                       round(min(max(el + 0.5 * dy, -89.0), 89.0), 2), dist]
            return {"world"}
        if view != "screen":
            raise ValueError(f"rotate: view {view!r} does not turn in this tutor")
        sx, sy = self.ps.values["spin"]
        self.ps.values["spin"] = [_wrap(round(sx + 0.5 * dy, 2)), _wrap(round(sy + 0.5 * dx, 2))]
        return {"screen", "world"}

    def set_model(self, name: str) -> set:
        if name not in MODELS and not (name == "obj" and self.obj):
            raise ValueError(f"model: expected one of {', '.join(MODELS)}"
                             + (" or obj" if self.obj else "") + f", got {name!r}")
        self.model = name
        return {"screen", "world"}

    def preset(self, name: str) -> set:
        m = MATERIALS.get(name)
        if m is None:
            raise ValueError(f"preset: unknown material {name!r}")
        v = self.ps.values
        v["material_Ka"] = [round(float(c), 2) for c in m.ambient] + [1.0]
        v["material_Kd"] = [round(float(c), 2) for c in m.diffuse] + [1.0]
        v["material_Ks"] = [round(float(c), 2) for c in m.specular] + [1.0]
        v["material_Ke"] = [0.0, 0.0, 0.0, 0.0]
        v["material_Se"] = round(float(m.shininess), 2)
        return {"screen", "world"}

    def set_page(self, name: str) -> set:
        if name not in PAGES[self.kind]:
            raise ValueError(f"page: expected one of {', '.join(PAGES[self.kind])}, got {name!r}")
        self.page = name
        return set()

    def reset(self) -> set:
        self.ps.reset()
        self.model = "torus"
        return {"screen", "world"}

    def load_obj(self, name: str, text: str) -> set:
        """Check and load an uploaded OBJ file's text, in a process of its own with a
        time budget (:data:`UPLOAD_SECONDS`), so that no upload can stall the frames
        of other sessions or read a file the client did not send: ``mtllib`` lines
        are dropped (an upload is one file, so they could only name the server's)."""
        fname = _safe_obj_name(name)
        if self._tmp is None:
            self._tmp = tempfile.mkdtemp(prefix="shadelab-tutor-")
        path = os.path.join(self._tmp, "upload-" + fname)
        data = _MTLLIB.sub("", text).encode("utf-8", "surrogatepass")
        held = _reserve(self._tmp, len(data), fname)      # the old file and the new one
        try:
            with open(path, "wb") as f:
                f.write(data)
            mesh = _load_isolated(path, fname)
        except (ValueError, OSError) as e:
            with _DISK_LOCK:
                _DISK[self._tmp] = held
            if os.path.exists(path):
                os.remove(path)
            raise ValueError(str(e).replace(path, fname)) from None
        final = os.path.join(self._tmp, fname)
        for old in os.listdir(self._tmp):                 # one upload per session on disk
            if old != os.path.basename(path):
                _MESHES.pop(os.path.join(self._tmp, old), None)
                os.remove(os.path.join(self._tmp, old))
        os.replace(path, final)
        with _DISK_LOCK:
            _DISK[self._tmp] = len(data)                  # the old one is gone
        path = final
        _MESHES[path] = mesh
        v = mesh[0].vertices
        centre = (v.min(0) + v.max(0)) / 2
        radius = float(np.linalg.norm(v - centre, axis=1).max()) or 1.0
        self.obj = (fname, path, [float(f"{c:.6g}") for c in centre], float(f"{1.0 / radius:.6g}"))
        self.model = "obj"
        self.uploads += 1
        return {"screen", "world"}

    def close(self) -> None:
        if self.obj:
            _MESHES.pop(self.obj[1], None)
        if self._tmp:
            import shutil
            shutil.rmtree(self._tmp, ignore_errors=True)
            with _DISK_LOCK:
                _DISK.pop(self._tmp, None)
            self._tmp = None
        # the contexts go now, by reference count, not at the cyclic collector's next
        # full pass (which a server that allocates little can put off for many sessions)
        self.views = None

    # -- code ------------------------------------------------------------------------------
    def model_code(self, model: str | None = None, obj: str | None = None) -> list[str]:
        model = model or self.model
        if model == "obj":
            fname, _, c, s = obj or self.obj
            return [f"mesh, _ = load_merged_mesh({fname!r})   # the OBJ file, beside this script",
                    f"glScalef({s!r}, {s!r}, {s!r})",
                    f"glTranslatef({-c[0]!r}, {-c[1]!r}, {-c[2]!r})",
                    "glEnableClientState(GL_VERTEX_ARRAY)",
                    "glEnableClientState(GL_NORMAL_ARRAY)",
                    "glVertexPointer(3, GL_DOUBLE, 0, mesh.vertices)",
                    "glNormalPointer(GL_DOUBLE, 0, mesh.normals)",
                    "glDrawElements(GL_TRIANGLES, mesh.faces.size, GL_UNSIGNED_INT, "
                    "mesh.faces.astype('uint32'))",
                    "glDisableClientState(GL_VERTEX_ARRAY)",
                    "glDisableClientState(GL_NORMAL_ARRAY)"]
        return list(_MODEL_CODE[model])

    def frame_code(self, v: dict, model: str) -> Code:
        """The per-frame program: values, state, the model's display list. ``v`` : values."""
        c = Code()
        d = self.ps.params
        c.line("light_pos", "light_pos = ", *vector("light_pos", v["light_pos"]))
        for k in ("light_Ka", "light_Kd", "light_Ks"):
            c.line("light_color", f"{k} = ", *vector(k, v[k]))
        c.line("spot", "spot_direction = ", *vector("spot_direction", v["spot_direction"]))
        c.line("lmodel", "lmodel_Ka = ", *vector("lmodel_Ka", v["lmodel_Ka"]))
        for k in ("material_Ka", "material_Kd", "material_Ks", "material_Ke"):
            c.line("material", f"{k} = ", *vector(k, v[k]))
        c.line("material", "material_Se = ", number("material_Se", None, v["material_Se"]))
        for t in ("light_pos", "light_color", "spot", "lmodel", "material"):
            c.blank(t)
        S = SCREEN_SIZE
        for text in (f"glViewport(0, 0, {S}, {S})", "glClearColor(0.0, 0.0, 0.0, 1.0)",
                     "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)",
                     "glEnable(GL_DEPTH_TEST)", "glEnable(GL_NORMALIZE)", "glEnable(GL_LIGHTING)",
                     "glEnable(GL_LIGHT0)", "glShadeModel(GL_SMOOTH)", "",
                     "glMatrixMode(GL_PROJECTION)", "glLoadIdentity()",
                     f"gluPerspective({FOVY!r}, 1.0, {NEAR!r}, {FAR!r})",
                     "glMatrixMode(GL_MODELVIEW)", "glLoadIdentity()"):
            c.line("setup", text)

        def position():
            c.line("light_pos", "glLightfv(GL_LIGHT0, GL_POSITION, light_pos)")
            c.line("spot", "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_direction)")

        first = bool(v["light_first"])
        if first:
            position()
            c.blank("lookat")
        e, ce, u = v["eye"], v["center"], v["up"]
        c.line("lookat", "gluLookAt(", number("eye", 0, e[0]), ", ", number("eye", 1, e[1]), ", ",
               number("eye", 2, e[2]), ",     # eye")
        c.line("lookat", "          ", number("center", 0, ce[0]), ", ", number("center", 1, ce[1]),
               ", ", number("center", 2, ce[2]), ",     # center")
        c.line("lookat", "          ", number("up", 0, u[0]), ", ", number("up", 1, u[1]), ", ",
               number("up", 2, u[2]), ")     # up")
        if not first:
            c.blank("lookat")
            position()
        c.blank("light_pos")
        c.line("light_color", "glLightfv(GL_LIGHT0, GL_AMBIENT, light_Ka)")
        c.line("light_color", "glLightfv(GL_LIGHT0, GL_DIFFUSE, light_Kd)")
        c.line("light_color", "glLightfv(GL_LIGHT0, GL_SPECULAR, light_Ks)")
        c.blank("light_color")
        c.line("spot", "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, ",
               number("spot_exponent", None, v["spot_exponent"]), ")")
        c.line("spot", "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, ",
               number("spot_cutoff", None, v["spot_cutoff"]), ")")
        for k, gl_name in (("constant_attenuation", "GL_CONSTANT_ATTENUATION"),
                           ("linear_attenuation", "GL_LINEAR_ATTENUATION"),
                           ("quadratic_attenuation", "GL_QUADRATIC_ATTENUATION")):
            c.line("spot", f"glLightf(GL_LIGHT0, {gl_name}, ", number(k, None, v[k]), ")")
        c.blank("spot")
        c.line("lmodel", "glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_Ka)")
        for k, gl_name in (("local_viewer", "GL_LIGHT_MODEL_LOCAL_VIEWER"),
                           ("two_side", "GL_LIGHT_MODEL_TWO_SIDE")):
            c.line("lmodel", f"glLightModeli({gl_name}, ",
                   [k, None, "GL_TRUE" if v[k] else "GL_FALSE"], ")")
        c.blank("lmodel")
        for k, gl_name in (("material_Ka", "GL_AMBIENT"), ("material_Kd", "GL_DIFFUSE"),
                           ("material_Ks", "GL_SPECULAR"), ("material_Ke", "GL_EMISSION")):
            c.line("material", f"glMaterialfv(GL_FRONT, {gl_name}, {k})")
        c.line("material", "glMaterialf(GL_FRONT, GL_SHININESS, material_Se)")
        c.blank("material")
        sx, sy = v["spin"]
        c.line("draw", "glPushMatrix()")
        c.line("draw", "glRotatef(", number("spin", 0, sx), ", 1.0, 0.0, 0.0)")
        c.line("draw", "glRotatef(", number("spin", 1, sy), ", 0.0, 1.0, 0.0)")
        c.line("draw", f"glCallList(MODEL)     # {model if model != 'obj' else self.obj[0]}")
        c.line("draw", "glPopMatrix()")
        del d
        return c

    def script(self, values: dict | None = None, model: str | None = None) -> str:
        """A complete Python script that draws the screen-space frame and saves it as PNG."""
        v = values or self.ps.snapshot()
        model = model or self.model
        title = "Light & Material" if self.kind == "light_material" else "Light Position"
        out = [f'"""shadelab tutor, {title}: the screen-space view as a script.',
               "",
               f"Run it to draw the same {SCREEN_SIZE}x{SCREEN_SIZE} frame and save it as "
               f"{self.kind}.png.", '"""', ""]
        out.append("from shadelab.gl import *")
        if model == "obj":
            out.append("from shadelab.scene.io import load_merged_mesh")
        out += ["", f"ctx = Context({SCREEN_SIZE}, {SCREEN_SIZE})", "",
                "# the model, compiled once into a display list",
                "MODEL = glGenLists(1)", "glNewList(MODEL, GL_COMPILE)"]
        out += self.model_code(model)
        out += ["glEndList()", "", "# the frame"]
        out.append(self.frame_code(v, model).text().rstrip("\n"))
        S = SCREEN_SIZE
        out += ["", f"pixels = glReadPixels(0, 0, {S}, {S}, GL_RGB, GL_UNSIGNED_BYTE)  "
                "# bottom row first", "",
                'if __name__ == "__main__":',
                "    from PIL import Image",
                f"    Image.fromarray(pixels.reshape({S}, {S}, 3)[::-1])"
                f".save({self.kind + '.png'!r})",
                f"    print('wrote {self.kind}.png')", ""]
        return "\n".join(out)

    def state(self) -> dict:
        """What the page shows besides the pictures."""
        v = self.ps.snapshot()
        code = self.frame_code(v, self.model)
        tags = PAGES[self.kind][self.page]
        return {"values": v, "model": self.model, "page": self.page,
                "pages": list(PAGES[self.kind]), "models": list(MODELS),
                "obj": self.obj[0] if self.obj else None,
                "code": code.view(tags), "info": self.info(v)}

    def info(self, v: dict) -> dict:
        p = v["light_pos"]
        kind = ("directional light along -({:.2f}, {:.2f}, {:.2f})".format(*p[:3]) if p[3] == 0
                else "point light at ({:.2f}, {:.2f}, {:.2f})".format(*(c / p[3] for c in p[:3])))
        if p[3] != 0 and v["spot_cutoff"] != 180.0:
            kind = "spot" + kind[5:] + f", cone {v['spot_cutoff']:g} deg"
        if worldview.view_matrix(v) is None:
            return {"light": kind, "frame": "nowhere: gluLookAt has no view (the eye is at the "
                                            "center, or up points along the line of sight)"}
        frame = ("eye coordinates (fixed to the eye)" if v["light_first"]
                 else "world coordinates (fixed in the scene)")
        if v["light_first"]:
            w = worldview.light_in_world(v)["position"]
            if w is not None:
                frame += ("; in the world it is " + (
                    "the direction ({:.2f}, {:.2f}, {:.2f})".format(*w[:3]) if w[3] == 0 else
                    "at ({:.2f}, {:.2f}, {:.2f})".format(*(c / w[3] for c in w[:3]))))
        return {"light": kind, "frame": frame}

    # -- pictures (render thread only) ---------------------------------------------------------
    def job(self, views: set) -> dict:
        """An immutable description of the frames to draw, taken on the event loop."""
        return {"values": self.ps.snapshot(), "model": self.model, "obj": self.obj,
                "upload": self.uploads, "views": set(views)}

    def full_width(self, view: str) -> int:
        return SCREEN_SIZE if view == "screen" else WORLD_SIZE

    def view_key(self, job: dict, view: str) -> tuple:
        """The values ``view`` depends on (the screen: all but the world camera), the
        model and its side."""
        v = job["values"]
        items = tuple((k, tuple(x) if isinstance(x, list) else x) for k, x in sorted(v.items())
                      if view != "screen" or k != "world")
        return (view, items, job["model"], repr(job["obj"]), job.get("upload"),
                screen_side(job) if view == "screen" else WORLD_SIZE)

    def render(self, job: dict, view: str) -> np.ndarray:
        """(H, W, 3) uint8, top row first."""
        views = self.views            # read once: close() may drop it from the event loop
        if views is None:
            views = self.views = _Views()
        if view == "screen":
            return views.screen(self, job)
        return views.world(self, job)


def screen_side(job: dict) -> int:
    """The side the screen view of ``job`` is drawn at: SCREEN_SIZE over ``job["scale"]``
    when reduced, never below REDUCED_MIN."""
    if not job.get("reduced"):
        return SCREEN_SIZE
    d = int(job.get("scale") or 2)
    return max(SCREEN_SIZE // max(d, 1), min(REDUCED_MIN, SCREEN_SIZE))


def _wrap(a: float) -> float:
    a = (a + 180.0) % 360.0 - 180.0
    return 180.0 if a == -180.0 else a + 0.0


class _Views:
    """The two GL contexts of a page and their display lists (used on the render thread).

    No reference back to the tutor (it is passed to each call): a cycle would keep
    a closed page's framebuffers until the cyclic garbage collector runs."""

    def __init__(self):
        from .. import gl
        self.gl = gl
        self.ns_base = {k: getattr(gl, k) for k in gl.__all__}
        self.screen_ctx = gl.Context(SCREEN_SIZE, SCREEN_SIZE)
        self.small = {}             # side -> the screen at that side, made when first overloaded
        self.world_ctx = gl.Context(WORLD_SIZE, WORLD_SIZE)
        self.lists = {}             # context id -> (model key, list id)
        self._compiled = {}

    def _namespace(self, obj):
        ns = dict(self.ns_base)
        if obj is not None:
            from ..scene.io import load_merged_mesh
            fname, path = obj[0], obj[1]

            def load(name, *a, **k):
                if name == fname and path in _MESHES and not a and not k:
                    return _MESHES[path]              # loaded once, by the upload's worker
                return load_merged_mesh(path if name == fname else name, *a, **k)
            ns["load_merged_mesh"] = load
        return ns

    def _model_list(self, tutor, ctx, job):
        # an upload that replaces one of the same name is another mesh
        key = (job["model"], (job["obj"][0], job.get("upload")) if job["model"] == "obj" else None)
        have = self.lists.get(id(ctx))
        if have and have[0] == key:
            return have[1]
        gl = self.gl
        if have:
            gl.glDeleteLists(have[1], 1)
        n = gl.glGenLists(1)
        ns = self._namespace(job["obj"])
        ns["MODEL"] = n
        text = "glNewList(MODEL, GL_COMPILE)\n" + "\n".join(
            tutor.model_code(job["model"], job["obj"])) + "\nglEndList()\n"
        exec(compile(text, "<model>", "exec"), ns)
        self.lists[id(ctx)] = (key, n)
        return n

    def screen(self, tutor, job) -> np.ndarray:
        gl = self.gl
        side = screen_side(job)
        if side == SCREEN_SIZE:
            ctx = self.screen_ctx
        else:
            ctx = self.small.get(side)
            if ctx is None:
                ctx = self.small[side] = gl.Context(side, side)
        ctx.make_current()
        n = self._model_list(tutor, ctx, job)
        text, numbers = tutor.frame_code(job["values"], job["model"]).template()
        code = self._compiled.get(text)
        if code is None:
            code = compile(text, "<frame>", "exec")
            self._compiled = {text: code}
        ns = self._namespace(job["obj"])
        ns.update(numbers)
        ns["MODEL"] = n
        ns["ctx"] = ctx
        if side != SCREEN_SIZE:                    # the same program, a smaller framebuffer
            S = SCREEN_SIZE
            ns["glViewport"] = lambda x, y, w, h: gl.glViewport(x * side // S, y * side // S,
                                                                w * side // S, h * side // S)
        exec(code, ns)
        gl.glFinish()
        return framebuffer_rgb8(ctx)

    def world(self, tutor, job) -> np.ndarray:
        gl = self.gl
        ctx = self.world_ctx
        ctx.make_current()
        n = self._model_list(tutor, ctx, job)
        v = job["values"]
        W = WORLD_SIZE
        az, el = (math.radians(a) for a in v["world"][:2])
        dist = v["world"][2]
        weye = (dist * math.cos(el) * math.sin(az), dist * math.sin(el),
                dist * math.cos(el) * math.cos(az))
        geo = worldview.light_in_world(v)
        g = gl
        g.glViewport(0, 0, W, W)
        g.glClearColor(0.09, 0.10, 0.12, 1.0)
        g.glClear(g.GL_COLOR_BUFFER_BIT | g.GL_DEPTH_BUFFER_BIT)
        g.glEnable(g.GL_DEPTH_TEST)
        g.glEnable(g.GL_NORMALIZE)
        g.glEnable(g.GL_LIGHTING)
        g.glEnable(g.GL_LIGHT0)
        g.glShadeModel(g.GL_SMOOTH)
        g.glMatrixMode(g.GL_PROJECTION)
        g.glLoadIdentity()
        g.gluPerspective(worldview.WORLD_FOVY, 1.0, 0.5, 100.0)
        g.glMatrixMode(g.GL_MODELVIEW)
        g.glLoadIdentity()
        g.gluLookAt(*weye, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        if geo["position"] is not None:
            g.glLightfv(g.GL_LIGHT0, g.GL_POSITION, geo["position"])
            g.glLightfv(g.GL_LIGHT0, g.GL_SPOT_DIRECTION, geo["spot_direction"])
        else:                        # no valid gluLookAt: the light cannot be placed
            g.glDisable(g.GL_LIGHT0)
        g.glLightfv(g.GL_LIGHT0, g.GL_AMBIENT, v["light_Ka"])
        g.glLightfv(g.GL_LIGHT0, g.GL_DIFFUSE, v["light_Kd"])
        g.glLightfv(g.GL_LIGHT0, g.GL_SPECULAR, v["light_Ks"])
        g.glLightf(g.GL_LIGHT0, g.GL_SPOT_EXPONENT, v["spot_exponent"])
        g.glLightf(g.GL_LIGHT0, g.GL_SPOT_CUTOFF, v["spot_cutoff"])
        g.glLightf(g.GL_LIGHT0, g.GL_CONSTANT_ATTENUATION, v["constant_attenuation"])
        g.glLightf(g.GL_LIGHT0, g.GL_LINEAR_ATTENUATION, v["linear_attenuation"])
        g.glLightf(g.GL_LIGHT0, g.GL_QUADRATIC_ATTENUATION, v["quadratic_attenuation"])
        g.glLightModelfv(g.GL_LIGHT_MODEL_AMBIENT, v["lmodel_Ka"])
        g.glLightModeli(g.GL_LIGHT_MODEL_LOCAL_VIEWER, int(v["local_viewer"]))
        g.glLightModeli(g.GL_LIGHT_MODEL_TWO_SIDE, int(v["two_side"]))
        g.glMaterialfv(g.GL_FRONT, g.GL_AMBIENT, v["material_Ka"])
        g.glMaterialfv(g.GL_FRONT, g.GL_DIFFUSE, v["material_Kd"])
        g.glMaterialfv(g.GL_FRONT, g.GL_SPECULAR, v["material_Ks"])
        g.glMaterialfv(g.GL_FRONT, g.GL_EMISSION, v["material_Ke"])
        g.glMaterialf(g.GL_FRONT, g.GL_SHININESS, v["material_Se"])
        g.glPushMatrix()
        g.glRotatef(v["spin"][0], 1.0, 0.0, 0.0)
        g.glRotatef(v["spin"][1], 0.0, 1.0, 0.0)
        g.glCallList(n)
        g.glPopMatrix()
        g.glEnable(g.GL_LIGHT0)
        g.glFinish()
        rgb = framebuffer_rgb8(ctx)
        return worldview.overlay(rgb, v, weye, geo, ctx.vis.depth)


def framebuffer_rgb8(ctx) -> np.ndarray:
    """The context's colour buffer as (H, W, 3) uint8, top row first.

    The same numbers ``glReadPixels(..., GL_RGB, GL_UNSIGNED_BYTE)`` returns
    (clamped to [0, 1], NaN as 0, times 255 rounded to nearest even), without
    its general sub-rectangle path; ``tests/tutor`` checks that they agree.
    """
    c = ctx.color
    buf = np.empty_like(c)
    np.clip(c, np.float32(0.0), np.float32(1.0), out=buf)
    if np.isnan(buf).any():                         # NaN -> 0, as glReadPixels
        np.nan_to_num(buf, copy=False, nan=0.0)
    np.multiply(buf, np.float32(255.0), out=buf)
    np.rint(buf, out=buf)
    out = np.empty(c.shape, np.uint8)
    np.copyto(out, buf[::-1], casting="unsafe")
    return out
