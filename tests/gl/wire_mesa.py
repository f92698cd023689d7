"""Run a GLUT program on Mesa with freeglut's wire shapes and polyhedra as well.

``tests.oracles.glut_mesa`` gives Mesa's GLUT the round ``glutSolid*`` shapes only; this
runs the same thing with ``glutWire*`` and the polyhedra added, drawn like the solids: freeglut's
batches (:mod:`shadelab.gl.shapes`, tested bit for bit against freeglut by
``test_shapes_oracle.py``) through client vertex arrays on Mesa.
"""

from __future__ import annotations

from tests.oracles import glut_mesa, mesa

WIRE = {"glutWireSphere": "glut_wire_sphere", "glutWireCube": "glut_wire_cube",
        "glutWireCone": "glut_wire_cone", "glutWireTorus": "glut_wire_torus",
        "glutWireCylinder": "glut_wire_cylinder", "glutWireTeapot": "glut_wire_teapot"}


POLYHEDRA = {"Tetrahedron": "tetrahedron", "Octahedron": "octahedron",
             "Icosahedron": "icosahedron", "Dodecahedron": "dodecahedron",
             "RhombicDodecahedron": "rhombic_dodecahedron"}


def _run_in_worker(gl_ns, path, args, frames, size, events, chdir=False):
    from shadelab.gl import shapes
    original = glut_mesa._MesaBackend.__init__

    def init(self, W):
        original(self, W)
        for name, fn in WIRE.items():
            self.shapes[name] = _drawer(self, getattr(shapes, fn))
        for kind, wire in (("Solid", False), ("Wire", True)):
            self.shapes[f"glut{kind}SierpinskiSponge"] = _drawer(
                self, lambda n, o, s, w=wire: shapes.glut_sierpinski_sponge(n, o, s, w))
        for name, solid in POLYHEDRA.items():
            for kind, wire in (("Solid", False), ("Wire", True)):
                self.shapes[f"glut{kind}{name}"] = _drawer(
                    self, lambda s=solid, w=wire: shapes.glut_polyhedron(s, w))

    glut_mesa._MesaBackend.__init__ = init
    try:
        return glut_mesa._run_in_worker(gl_ns, path, args, frames, size, events, chdir)
    finally:
        glut_mesa._MesaBackend.__init__ = original


def _drawer(backend, make):
    """``glutWire*(...)``: freeglut's batches drawn through the back end's vertex arrays."""
    return lambda *args: backend._emit(make(*args))


def run(path, args=(), *, frames=60, size=None, events=None, chdir=False,
        timeout=600.0) -> dict:
    """As ``glut_mesa.run``, with the wire shapes."""
    return mesa.call(_run_in_worker, str(path), tuple(args), int(frames), size, events,
                     bool(chdir), timeout=timeout)
