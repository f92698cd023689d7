"""GLU quadrics and GLUT solids against the geometry the real libraries emit.

``shape_recorder.c`` links the installed libGLU and freeglut and replaces the
GL entry points they call with recorders, so we get every vertex and normal
they send (exact float32 bits). Skipped, with the reason, where a C compiler
or the libraries are missing (the ``glu`` oracle).
"""

import os
import shutil
import subprocess

import numpy as np
import pytest

from shadelab.gl import shapes
from shadelab.gl.constants import (GLU_FLAT, GLU_INSIDE, GLU_LINE, GLU_NONE, GLU_OUTSIDE, GLU_POINT,
                                   GLU_SILHOUETTE, GLU_SMOOTH)

HERE = os.path.dirname(__file__)

pytestmark = pytest.mark.glu


@pytest.fixture(scope="module")
def recorder(tmp_path_factory):
    cc = shutil.which("cc") or shutil.which("gcc")
    out = tmp_path_factory.mktemp("rec") / "rec"
    r = subprocess.run([cc, "-O1", "-rdynamic", "-o", str(out), os.path.join(HERE, "shape_recorder.c"),
                        "-lGLU", "-lglut", "-lGL"], capture_output=True, text=True)
    if r.returncode != 0:
        pytest.skip("libGLU/freeglut development files missing (apt-get install "
                    "libglu1-mesa-dev freeglut3-dev): " + r.stderr.strip()[-200:])

    def run(spec):
        txt = subprocess.run([str(out), spec], capture_output=True, text=True, check=True).stdout
        prims = []
        for line in txt.splitlines():
            if line.startswith("B "):
                prims.append((int(line[2:]), []))
            elif line.startswith("V "):
                prims[-1][1].append([float.fromhex(t) for t in line[2:].split()])
        return [(m, np.array(v, np.float32).reshape(-1, 6)) for m, v in prims]
    return run


def flatten(batches, current=(0.0, 0.0, 1.0)):
    """Our batches as (mode, (n, 6) vertex+normal rows in draw order)."""
    out = []
    for b in batches:
        idx = np.arange(len(b.positions)) if b.indices is None else b.indices
        n = b.normals.copy()
        if b.normal_set is not None:
            n[~b.normal_set] = current
        out.append((b.mode, np.hstack([b.positions[idx], n[idx]]).astype(np.float32)))
    return out


def same(ours, theirs):
    assert [m for m, _ in ours] == [m for m, _ in theirs]
    for (_, a), (_, b) in zip(ours, theirs):
        assert a.shape == b.shape
        np.testing.assert_array_equal(a.view(np.uint32), b.view(np.uint32))


def quadric(normals="smooth", orientation="outside"):
    q = shapes.Quadric()
    q.normals = {"smooth": GLU_SMOOTH, "flat": GLU_FLAT, "none": GLU_NONE}[normals]
    q.orientation = {"outside": GLU_OUTSIDE, "inside": GLU_INSIDE}[orientation]
    return q


@pytest.mark.parametrize("normals", ["smooth", "flat", "none"])
@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("args", [(1.0, 16, 12), (0.7, 5, 9), (2.5, 32, 16)])
def test_glu_sphere_bitwise(recorder, normals, orientation, args):
    b, _ = shapes.glu_sphere(quadric(normals, orientation), *args, current_normal=(0, 0, 1))
    spec = "glu_sphere:" + ":".join(map(str, args)) + f"/{normals}/{orientation}"
    same(flatten(b), recorder(spec))


@pytest.mark.parametrize("normals", ["smooth", "flat"])
@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("args", [(1.0, 1.0, 2.0, 16, 4), (0.8, 0.2, 1.5, 7, 3), (0.0, 1.0, 1.0, 12, 1)])
def test_glu_cylinder_bitwise(recorder, normals, orientation, args):
    b, _ = shapes.glu_cylinder(quadric(normals, orientation), *args, current_normal=(0, 0, 1))
    spec = "glu_cylinder:" + ":".join(map(str, args)) + f"/{normals}/{orientation}"
    same(flatten(b), recorder(spec))


@pytest.mark.parametrize("orientation", ["outside", "inside"])
@pytest.mark.parametrize("args", [(0.0, 1.0, 16, 3), (0.3, 1.2, 9, 2)])
def test_glu_disk_bitwise(recorder, orientation, args):
    b, _ = shapes.glu_disk(quadric("smooth", orientation), *args, current_normal=(0, 0, 1))
    same(flatten(b), recorder("glu_disk:" + ":".join(map(str, args)) + f"/smooth/{orientation}"))


def test_glu_partial_disk_bitwise(recorder):
    b, _ = shapes.glu_partial_disk(quadric(), 0.2, 1.0, 10, 2, 30.0, 200.0, current_normal=(0, 0, 1))
    same(flatten(b), recorder("glu_partial_disk:0.2:1:10:2:30:200"))


@pytest.mark.parametrize("name,args", [
    ("glut_sphere", (1.0, 16, 12)), ("glut_sphere", (0.6, 7, 2)), ("glut_cube", (1.0,)),
    ("glut_cube", (1.7,)), ("glut_cone", (0.8, 1.5, 12, 4)), ("glut_cone", (1.0, 2.0, 5, 1)),
    ("glut_torus", (0.3, 1.0, 12, 24)), ("glut_torus", (0.25, 0.75, 5, 3)),
    ("glut_cylinder", (0.5, 1.0, 10, 3)),
])
def test_glut_solids_bitwise(recorder, name, args):
    same(flatten(getattr(shapes, name)(*args)), recorder(name + ":" + ":".join(map(str, args))))


def test_glut_teapot_bitwise(recorder):
    shapes.reset_teapot()               # a fresh freeglut process: normals at this size
    same(flatten(shapes.glut_teapot(1.0)), recorder("glut_teapot:1"))


STYLES = {"line": GLU_LINE, "silhouette": GLU_SILHOUETTE, "point": GLU_POINT}


def styled(style, normals="smooth", orientation="outside"):
    q = quadric(normals, orientation)
    q.draw_style = STYLES[style]
    return q


@pytest.mark.parametrize("style", sorted(STYLES))
@pytest.mark.parametrize("normals", ["smooth", "flat", "none"])
@pytest.mark.parametrize("orientation", ["outside", "inside"])
def test_glu_draw_styles_bitwise(recorder, style, normals, orientation):
    opts = f"/{normals}/{orientation}/{style}"
    # GLU_FLAT with GLU_POINT or GLU_SILHOUETTE: libGLU's sphere and cylinder read normal
    # caches it did not fill (whatever its stack held); not compared
    if not (normals == "flat" and style in ("point", "silhouette")):
        b, _ = shapes.glu_sphere(styled(style, normals, orientation), 1.0, 9, 6,
                                 current_normal=(0, 0, 1))
        same(flatten(b), recorder("glu_sphere:1:9:6" + opts))
        b, _ = shapes.glu_cylinder(styled(style, normals, orientation), 0.8, 0.3, 1.5, 7, 3,
                                   current_normal=(0, 0, 1))
        same(flatten(b), recorder("glu_cylinder:0.8:0.3:1.5:7:3" + opts))
    for args in ((0.3, 1.2, 9, 2), (0.0, 1.0, 8, 3)):
        b, _ = shapes.glu_disk(styled(style, normals, orientation), *args,
                               current_normal=(0, 0, 1))
        same(flatten(b), recorder("glu_disk:" + ":".join(map(str, args)) + opts))
    b, _ = shapes.glu_partial_disk(styled(style, normals, orientation), 0.2, 1.0, 10, 2, 30.0,
                                   200.0, current_normal=(0, 0, 1))
    same(flatten(b), recorder("glu_partial_disk:0.2:1:10:2:30:200" + opts))


@pytest.mark.parametrize("name,args", [
    ("glut_wire_sphere", (1.0, 16, 12)), ("glut_wire_sphere", (0.6, 7, 2)),
    ("glut_wire_cube", (1.0,)), ("glut_wire_cube", (1.7,)),
    ("glut_wire_cone", (0.8, 1.5, 12, 4)), ("glut_wire_torus", (0.3, 1.0, 12, 24)),
    ("glut_wire_cylinder", (0.5, 1.0, 10, 3)),
])
def test_glut_wire_shapes_bitwise(recorder, name, args):
    same(flatten(getattr(shapes, name)(*args)), recorder(name + ":" + ":".join(map(str, args))))


def test_glut_wire_teapot_bitwise(recorder):
    shapes.reset_teapot()
    same(flatten(shapes.glut_wire_teapot(1.0)), recorder("glut_wire_teapot:1"))


@pytest.mark.parametrize("wire", [False, True])
@pytest.mark.parametrize("name", shapes.POLYHEDRA)
def test_glut_polyhedra_bitwise(recorder, name, wire):
    spec = ("glut_wire_" if wire else "glut_solid_") + name
    same(flatten(shapes.glut_polyhedron(name, wire)), recorder(spec))


def recorded_texcoords(spec, exe):
    """The texture coordinates libGLU gives each vertex: (n, 2) float32 per primitive."""
    txt = subprocess.run([exe, spec], capture_output=True, text=True, check=True).stdout
    out, cur = [], None
    for line in txt.splitlines():
        if line.startswith("B "):
            out.append([])
        elif line.startswith("T "):
            cur = [float.fromhex(t) for t in line[2:].split()]
        elif line.startswith("V "):
            out[-1].append(cur)
    return [np.array(t, np.float32).reshape(-1, 2) for t in out]


@pytest.fixture(scope="module")
def recorder_path(recorder, tmp_path_factory):
    cc = shutil.which("cc") or shutil.which("gcc")
    out = tmp_path_factory.mktemp("rect") / "rec"
    subprocess.run([cc, "-O1", "-rdynamic", "-o", str(out), os.path.join(HERE, "shape_recorder.c"),
                    "-lGLU", "-lglut", "-lGL"], check=True, capture_output=True)
    return str(out)


@pytest.mark.parametrize("style", ["fill", "line", "silhouette", "point"])
@pytest.mark.parametrize("orientation", ["outside", "inside"])
def test_glu_texture_coordinates_bitwise(recorder, recorder_path, orientation, style):
    for fn, args, spec in (
            (shapes.glu_sphere, (1.0, 9, 6), "glu_sphere:1:9:6"),
            (shapes.glu_cylinder, (0.8, 0.3, 1.5, 7, 3), "glu_cylinder:0.8:0.3:1.5:7:3"),
            (shapes.glu_disk, (0.0, 1.0, 8, 3), "glu_disk:0:1:8:3"),
            (shapes.glu_partial_disk, (0.2, 1.0, 10, 2, 30.0, 200.0),
             "glu_partial_disk:0.2:1:10:2:30:200")):
        q = quadric("smooth", orientation)
        q.texture = True
        if style != "fill":
            q.draw_style = STYLES[style]
        b, _ = fn(q, *args, current_normal=(0, 0, 1))
        full = f"{spec}/smooth/{orientation}/{style}/tex"
        same(flatten(b), recorder(full))
        theirs = recorded_texcoords(full, recorder_path)
        assert len(theirs) == len(b)
        for ours, t in zip(b, theirs):
            np.testing.assert_array_equal(ours.texcoords.view(np.uint32), t.view(np.uint32))


@pytest.mark.parametrize("wire", [False, True])
@pytest.mark.parametrize("levels,offset,scale", [(0, (0, 0, 0), 1.0), (2, (0.1, -0.2, 0.3), 1.3),
                                                 (3, (0.5, 0.25, -1.0), 0.7)])
def test_glut_sierpinski_sponge_bitwise(recorder, levels, offset, scale, wire):
    spec = ("glut_wire_sponge:" if wire else "glut_solid_sponge:") + ":".join(
        map(str, (levels, *offset, scale)))
    same(flatten(shapes.glut_sierpinski_sponge(levels, offset, scale, wire)), recorder(spec))
