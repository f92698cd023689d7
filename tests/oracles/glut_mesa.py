"""Run an unmodified PyOpenGL GLUT program on Mesa: PyOpenGL's real GL and GLU over OSMesa,
with shadelab's headless GLUT (:mod:`shadelab.gl.glut`) as ``OpenGL.GLUT``.

OSMesa has no windows, so the GLUT is the same state machine and loop that
``shadelab gl-run`` uses, over a back end whose windows are OSMesa contexts
(colour RGBA8; depth, stencil and accumulation buffers as the display mode
asks; with GLUT_MULTISAMPLE a 4-sample framebuffer object drawn into and resolved
by ``glBlitFramebuffer``) read with ``glReadPixels`` at each ``glutSwapBuffers``. The GLUT solids
are freeglut's geometry drawn with vertex arrays (the worker's namespace).
Runs inside the Mesa worker::

    from tests.oracles import glut_mesa
    frames = glut_mesa.run(path, frames=10, size=(160, 120))   # [(h, w, 4) uint8]
"""

from __future__ import annotations

from tests.oracles import mesa


class _MesaBackend:
    def __init__(self, W):
        self.W = W
        self.GL = W.GL
        self.gl = W.GL
        ns = W._namespace(W._Phong())
        self.shapes = {n: getattr(ns, n) for n in dir(ns) if n.startswith("glutSolid")}
        from shadelab.gl import shapes
        self.shapes["glutSolidCylinder"] = lambda r, h, sl, st: self._emit(
            shapes.glut_cylinder(r, h, sl, st))

    def _emit(self, batches):
        """freeglut's batches through client vertex arrays, as the worker draws its solids."""
        import numpy as np
        GL = self.GL
        GL.glPushClientAttrib(GL.GL_CLIENT_VERTEX_ARRAY_BIT)
        GL.glEnableClientState(GL.GL_VERTEX_ARRAY)
        GL.glEnableClientState(GL.GL_NORMAL_ARRAY)
        for b in batches:
            v = np.ascontiguousarray(b.positions, np.float32)
            GL.glVertexPointer(3, GL.GL_FLOAT, 0, v)
            GL.glNormalPointer(GL.GL_FLOAT, 0, np.ascontiguousarray(b.normals, np.float32))
            if b.indices is None:
                GL.glDrawArrays(b.mode, 0, len(v))
            else:
                idx = np.ascontiguousarray(b.indices, np.uint32)
                GL.glDrawElements(b.mode, len(idx), GL.GL_UNSIGNED_INT, idx)
        GL.glPopClientAttrib()

    def open(self, width, height, mode):
        from shadelab.gl.glut import constants as K
        osmesa = self.W.osmesa
        from shadelab.gl.shapes import reset_teapot
        reset_teapot()
        ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24 if mode & K.GLUT_DEPTH else 0,
                                            8 if mode & K.GLUT_STENCIL else 0,
                                            16 if mode & K.GLUT_ACCUM else 0, None)
        if not ctx:
            raise RuntimeError("OSMesaCreateContextExt failed")
        h = {"ctx": ctx, "w": width, "h": height,
             "bits": {"red": 8, "green": 8, "blue": 8, "alpha": 8,
                      "depth": 24 * bool(mode & K.GLUT_DEPTH),
                      "stencil": 8 * bool(mode & K.GLUT_STENCIL),
                      "accum": 16 * bool(mode & K.GLUT_ACCUM),
                      "samples": 4 * bool(mode & K.GLUT_MULTISAMPLE)}}
        self._buffer(h)
        if mode & K.GLUT_MULTISAMPLE:
            self._multisample(h)
        return h

    def _multisample(self, h):
        """Draw into a 4-sample framebuffer object of the window's size (colour RGBA8,
        24-bit depth and 8-bit stencil)."""
        GL = self.GL
        if "fbo" not in h:
            h["fbo"] = GL.glGenFramebuffers(1)
            h["rb"] = GL.glGenRenderbuffers(2)
        GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, h["fbo"])
        for rb, fmt, at in ((h["rb"][0], GL.GL_RGBA8, GL.GL_COLOR_ATTACHMENT0),
                            (h["rb"][1], GL.GL_DEPTH24_STENCIL8, GL.GL_DEPTH_STENCIL_ATTACHMENT)):
            GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, rb)
            GL.glRenderbufferStorageMultisample(GL.GL_RENDERBUFFER, 4, fmt, h["w"], h["h"])
            GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, at, GL.GL_RENDERBUFFER, rb)
        GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT | GL.GL_STENCIL_BUFFER_BIT)

    def bits(self, h):
        return h["bits"]

    def _buffer(self, h):
        h["buf"] = (self.GL.GLubyte * (h["w"] * h["h"] * 4))()
        self.make_current(h)

    def make_current(self, h):
        if not self.W.osmesa.OSMesaMakeCurrent(h["ctx"], h["buf"], self.GL.GL_UNSIGNED_BYTE,
                                               h["w"], h["h"]):
            raise RuntimeError("OSMesaMakeCurrent failed")

    def resize(self, h, width, height):
        h["w"], h["h"] = width, height
        self._buffer(h)
        if "fbo" in h:
            self._multisample(h)

    def read(self, h):
        import numpy as np
        GL = self.GL
        self.make_current(h)
        GL.glFinish()
        if "fbo" in h:                  # resolve into the window's buffer, then read that
            GL.glBindFramebuffer(GL.GL_READ_FRAMEBUFFER, h["fbo"])
            GL.glBindFramebuffer(GL.GL_DRAW_FRAMEBUFFER, 0)
            GL.glBlitFramebuffer(0, 0, h["w"], h["h"], 0, 0, h["w"], h["h"],
                                 GL.GL_COLOR_BUFFER_BIT, GL.GL_NEAREST)
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, 0)
        GL.glPixelStorei(GL.GL_PACK_ALIGNMENT, 1)
        data = GL.glReadPixels(0, 0, h["w"], h["h"], GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
        if "fbo" in h:
            GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, h["fbo"])
        return np.frombuffer(bytes(data), np.uint8).reshape(h["h"], h["w"], 4).copy()

    def close(self, h):
        self.W.osmesa.OSMesaDestroyContext(h["ctx"])


def _run_in_worker(gl_ns, path, args, frames, size, events, chdir=False):
    """In the worker (through :func:`mesa.call`): the frames, or the ProgramError line;
    with ``chdir`` run in the program's folder (programs that load images by bare name)."""
    import os
    import sys

    from shadelab.gl.glut import Glut, constants
    from shadelab.gl.run import ProgramError, execute
    W = sys.modules["__main__"]          # the worker runs as __main__: its GL is imported there
    backend = _MesaBackend(W)
    g = Glut(backend, frames=frames, size=size, events=events, exit_at_end=True)
    ns = {n: getattr(constants, n) for n in constants.__all__}
    ns.update((n, getattr(g, n)) for n in dir(g) if n.startswith("glut"))
    ns.update(backend.shapes)
    # the standard modules PyOpenGL's GLUT star import leaks (programs use its sys)
    import logging
    import traceback
    ns.update(sys=sys, os=os, logging=logging, traceback=traceback)
    modules = {m: ns for m in ("OpenGL.GLUT", "OpenGL.GLUT.freeglut", "OpenGL.GLUT.special",
                               "OpenGL.GLUT.fonts")}
    cwd = os.getcwd()
    try:
        if chdir:
            os.chdir(os.path.dirname(os.path.abspath(path)))
        execute(path, args, modules, prefixes=("OpenGL.GLUT",), clock=lambda: g.tick * g.dt)
        if not g.frames and g.windows:
            g._capture(g.windows[min(g.windows)])
    except ProgramError as exc:
        return {"error": str(exc), "frames": [f.rgba for f in g.frames]}
    finally:
        os.chdir(cwd)
        for h in [w.handle for w in g.windows.values()]:
            backend.close(h)
    return {"error": None, "frames": [f.rgba for f in g.frames]}


def run(path, args=(), *, frames=60, size=None, events=None, chdir=False,
        timeout=600.0) -> dict:
    """``{"error": None or the one-line message, "frames": [(h, w, 4) uint8, bottom row
    first]}`` of the program at ``path`` on Mesa (``chdir``: in the program's folder)."""
    return mesa.call(_run_in_worker, str(path), tuple(args), int(frames), size, events,
                     bool(chdir), timeout=timeout)
