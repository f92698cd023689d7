"""run_program: what an unmodified program sees (argv, __main__, the OpenGL modules, the
clock), its one-line errors, and extension modules drawn as on Mesa."""

import json
import sys
import time

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl.run import ProgramError

PROBE = '''
import sys, json, time
import OpenGL
OpenGL.ERROR_CHECKING = False
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
from OpenGL.constants import GLfloat
from OpenGL.error import GLError, NullFunctionError
from OpenGL._bytes import as_8_bit
seen = {"argv": sys.argv[1:], "name": __name__, "times": [], "elapsed": []}
def display():
    glClearColor(0.5, 0.25, 1.0, 1.0)
    glClear(GL_COLOR_BUFFER_BIT)
    seen["times"].append(time.time() - 1.7e9)
    seen["elapsed"].append(glutGet(GLUT_ELAPSED_TIME))
    data = glReadPixels(0, 0, 2, 1, GL_RGB, GL_UNSIGNED_BYTE)
    seen["read"] = [type(data).__name__, list(data)]
    glutSwapBuffers()
    if len(seen["times"]) == 3:
        json.dump(seen, open(sys.argv[1], "w"))
glutInit(sys.argv)
glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE)
glutCreateWindow(as_8_bit("probe"))
glutDisplayFunc(display)
glutIdleFunc(glutPostRedisplay)
glutMainLoop()
print("not reached: glutMainLoop does not return")
'''


def test_what_the_program_sees(tmp_path, capsys):
    prog = tmp_path / "probe.py"
    prog.write_text(PROBE)
    out = tmp_path / "seen.json"
    argv, real_time = list(sys.argv), sys.modules["time"]
    frames = G.run_program(prog, [str(out), "--flag"], frames=3, size=(8, 4))
    seen = json.loads(out.read_text())
    assert seen["argv"] == [str(out), "--flag"] and seen["name"] == "__main__"
    assert seen["elapsed"] == [0, 16, 33]
    assert seen["times"] == pytest.approx([0.0, 1 / 60, 2 / 60], abs=1e-6)
    assert seen["read"] == ["bytes", [128, 64, 255, 128, 64, 255]]
    assert len(frames) == 3 and frames[0].color.shape == (4, 8, 3)
    assert "not reached" not in capsys.readouterr().out
    assert sys.argv == argv and sys.modules["time"] is real_time is time
    assert "OpenGL.GLUT" not in sys.modules or "shadelab" not in str(
        getattr(sys.modules["OpenGL.GLUT"], "glutInit", ""))


ONE_LINERS = {
    "from OpenGL.GL import *\nglClampColor(1, 2)\n":
        r"bad\.py:2: glClampColor: not provided by shadelab\.gl",
    "from OpenGL.GL import *\nglIndexi(1)\n":
        r"bad\.py:2: glIndexi: colour index mode is outside the scope",
    "import OpenGL.Tk\n": r"bad\.py:1: OpenGL\.Tk: not provided by shadelab\.gl",
    "from OpenGL.GL.shaders import compileShader\ncompileShader('x', 1)\n":
        r"bad\.py:2: OpenGL\.GL\.shaders\.compileShader: GLSL shaders are out of scope",
    "from OpenGL.GL import *\nglCreateShader(GL_VERTEX_SHADER)\n":
        r"bad\.py:2: GL_VERTEX_SHADER: GLSL shaders are out of scope",
    "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nglutInit()\nglutCreateWindow('x')\n"
    "glTexImage3D(GL_TEXTURE_3D, 0, GL_RGB, 1, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, b'abc')\n":
        r"bad\.py:5: glTexImage3D: 3D textures",
    "import OpenGL.GL as GL\nGL.glFancyThing()\n": r"bad\.py:2: glFancyThing: not provided",
    "x = 1 / 0\n": r"bad\.py:1: ZeroDivisionError: division by zero",
    "import sys\nsys.exit(3)\n": r"bad\.py: exited with status 3",
}


@pytest.mark.parametrize("src", list(ONE_LINERS))
def test_one_line_errors(tmp_path, src):
    prog = tmp_path / "bad.py"
    prog.write_text(src)
    with pytest.raises(ProgramError) as info:
        G.run_program(prog, frames=1)
    msg = str(info.value)
    assert "\n" not in msg
    import re
    assert re.search(ONE_LINERS[src], msg), msg


def test_hasattr_sees_missing_names(tmp_path):
    prog = tmp_path / "probe.py"
    out = tmp_path / "o.json"
    prog.write_text("import sys, json\nimport OpenGL.GL as GL\n"
                    "json.dump([hasattr(GL, 'glBegin'), hasattr(GL, 'glFancyThing')], "
                    "open(sys.argv[1], 'w'))\n")
    G.run_program(prog, [str(out)])
    assert json.loads(out.read_text()) == [True, False]


VBO = '''
from OpenGL.GL import *
from OpenGL.GLUT import *
from OpenGL.GL.ARB.vertex_buffer_object import *
from OpenGL.GL.ARB.multitexture import *
from OpenGL.GL.EXT.fog_coord import *
import numpy
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    buf = glGenBuffersARB(1)
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, buf)
    v = numpy.array([[-0.8, -0.8], [0.8, -0.6], [0.1, 0.9]], "f")
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, v.nbytes, v, GL_STATIC_DRAW_ARB)
    glEnableClientState(GL_VERTEX_ARRAY)
    glVertexPointer(2, GL_FLOAT, 0, None)
    glColor3f(0.9, 0.6, 0.2)
    glDrawArrays(GL_TRIANGLES, 0, 3)
    glFlush()
glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE)
glutInitWindowSize(32, 24)
glutCreateWindow(b"vbo")
assert glInitVertexBufferObjectARB()
glutDisplayFunc(display)
glutMainLoop()
'''


@pytest.mark.mesa
def test_extension_modules_draw_as_on_mesa(tmp_path):
    from tests.oracles import glut_mesa
    prog = tmp_path / "vbo.py"
    prog.write_text(VBO)
    ours = G.run_program(prog, frames=1)
    ref = glut_mesa.run(prog, frames=1)
    assert ref["error"] is None, ref["error"]
    np.testing.assert_array_equal(ours[0].info["rgba"][::-1], ref["frames"][0])
    assert (ref["frames"][0][..., 0] > 200).sum() > 100      # the triangle is there


def test_cli_passes_program_arguments(tmp_path, capsys):
    from shadelab.cli import main
    prog = tmp_path / "argv.py"
    seen = tmp_path / "argv.json"
    prog.write_text("import sys, json\nfrom OpenGL.GL import *\nfrom OpenGL.GLUT import *\n"
                    f"json.dump(sys.argv[1:], open({str(seen)!r}, 'w'))\n"
                    "glutInit(); glutCreateWindow(b'a')\nglutDisplayFunc(lambda: glFlush())\n"
                    "glutMainLoop()\n")
    assert main(["gl-run", str(prog), "a", "b", "-o", str(tmp_path / "a.png"), "--arg=-v",
                 "--size", "8x8"]) == 0
    assert json.loads(seen.read_text()) == ["a", "b", "-v"]
    assert "wrote" in capsys.readouterr().out


SOLIDS = '''
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
def display():
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    for i, draw in enumerate([lambda: glutSolidSphere(0.4, 16, 8), lambda: glutSolidCube(0.6),
                              lambda: glutSolidTorus(0.1, 0.3, 8, 16),
                              lambda: glutSolidCone(0.3, 0.6, 12, 4),
                              lambda: glutSolidCylinder(0.3, 0.6, 12, 3),
                              lambda: glutSolidTeapot(0.3)]):
        glPushMatrix()
        glTranslatef(-1.0 + 1.0 * (i % 3), 0.5 - 1.0 * (i // 3), 0.0)
        glRotatef(30, 1, 1, 0)
        draw()
        glPopMatrix()
    glutSwapBuffers()
glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH)
glutInitWindowSize(96, 64)
glutCreateWindow(b"solids")
glEnable(GL_LIGHTING); glEnable(GL_LIGHT0); glEnable(GL_DEPTH_TEST); glEnable(GL_NORMALIZE)
glMatrixMode(GL_PROJECTION); glOrtho(-1.5, 1.5, -1, 1, -2, 2); glMatrixMode(GL_MODELVIEW)
glutDisplayFunc(display)
glutMainLoop()
'''


@pytest.mark.mesa
def test_every_glut_solid_as_on_mesa(tmp_path):
    from tests.oracles import glut_mesa
    from tests.gl.test_glut_programs import agreement
    prog = tmp_path / "solids.py"
    prog.write_text(SOLIDS)
    ours = G.run_program(prog, frames=1)
    ref = glut_mesa.run(prog, frames=1)
    assert ref["error"] is None, ref["error"]
    same, near = agreement([ours[0].info["rgba"][::-1]], ref["frames"])
    assert same >= 0.995 and near >= 0.9995, (same, near)


@pytest.mark.mesa
@pytest.mark.parametrize("name, events", [
    # a left click starts the spin (idle callback), a right click stops it
    ("redbook_double", [{"frame": 1, "mouse": "left", "x": 10, "y": 10},
                        {"frame": 6, "mouse": "right", "state": "down"}]),
    # the window is resized mid-run: the reshape callback sets viewport and projection
    ("nehe_lesson4", [{"frame": 2, "reshape": [100, 70]}]),
])
def test_scripted_input_on_real_programs_as_on_mesa(name, events):
    from tests.gl.test_glut_programs import HERE, agreement
    from tests.oracles import glut_mesa
    path = HERE / f"{name}.py"
    ours = G.run_program(path, frames=8, size=(80, 60), events=events)
    ref = glut_mesa.run(path, frames=8, size=(80, 60), events=events)
    assert ref["error"] is None, ref["error"]
    assert [im.info["rgba"].shape for im in ours] == [f.shape for f in ref["frames"]]
    same, near = agreement([im.info["rgba"][::-1] for im in ours], ref["frames"])
    assert same >= 0.995 and near >= 0.9995, (same, near)
    if name == "nehe_lesson4":
        assert ours[-1].width == 100 and ours[0].width == 80
    else:
        assert len(ours) > 2 and len({im.info["rgba"].tobytes() for im in ours}) > 2   # it spun


def test_two_windows():
    from shadelab.gl import glut
    g = glut.configure(frames=4)
    G.glutInit()
    G.glutInitDisplayMode(G.GLUT_RGB | G.GLUT_DOUBLE)
    colours = {}
    for i, (w, h) in enumerate([(8, 6), (5, 4)]):
        G.glutInitWindowSize(w, h)
        wid = G.glutCreateWindow(f"w{i}")
        colours[wid] = (0.2 + 0.6 * i, 0.4, 0.0)

        def display(wid=wid):
            assert G.glutGetWindow() == wid
            G.glClearColor(*colours[wid], 1.0)
            G.glClear(G.GL_COLOR_BUFFER_BIT)
            G.glutSwapBuffers()
        G.glutDisplayFunc(display)
    assert G.glutGetWindow() == 2
    G.glutMainLoop()
    assert [(f.window, f.rgba.shape[:2], int(f.rgba[0, 0, 0])) for f in g.frames] == \
        [(1, (6, 8), 51), (2, (4, 5), 204)]


VBO_CLASS = '''
import numpy
from OpenGL.GL import *
from OpenGL.GLUT import *
from OpenGL.arrays import vbo
def display():
    glClear(GL_COLOR_BUFFER_BIT)
    # interleaved x, y, r, g, b as float32: 20 bytes a vertex
    data = numpy.array([[-0.9, -0.8, 1, 0, 0], [0.7, -0.9, 0, 1, 0], [0.0, 0.9, 0, 0, 1],
                        [0.5, 0.5, 1, 1, 0], [0.95, 0.6, 1, 1, 0], [0.7, 0.95, 1, 1, 0]], "f")
    buf = vbo.VBO(data)
    buf.bind()
    glEnableClientState(GL_VERTEX_ARRAY)
    glEnableClientState(GL_COLOR_ARRAY)
    glVertexPointer(2, GL_FLOAT, 20, buf)
    glColorPointer(3, GL_FLOAT, 20, buf + 8)
    glDrawArrays(GL_TRIANGLES, 0, 6)
    buf.unbind()
    glDisableClientState(GL_COLOR_ARRAY)
    glDisableClientState(GL_VERTEX_ARRAY)
    glFlush()
glutInit()
glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE)
glutInitWindowSize(40, 30)
glutCreateWindow(b"vbo")
glutDisplayFunc(display)
glutMainLoop()
'''


@pytest.mark.mesa
def test_vbo_class_as_on_mesa(tmp_path):
    from tests.oracles import glut_mesa
    prog = tmp_path / "vboclass.py"
    prog.write_text(VBO_CLASS)
    ours = G.run_program(prog, frames=1)
    ref = glut_mesa.run(prog, frames=1)
    assert ref["error"] is None, ref["error"]
    from tests.gl.test_glut_programs import agreement
    same, near = agreement([ours[0].info["rgba"][::-1]], ref["frames"])
    assert same >= 0.995 and near == 1.0, (same, near)      # one interpolation tie in 1200
    assert len(np.unique(ref["frames"][0].reshape(-1, 4), axis=0)) > 20    # interpolated colours


def test_chdir_runs_in_the_program_folder(tmp_path, monkeypatch):
    folder = tmp_path / "prog"
    folder.mkdir()
    (folder / "data.txt").write_text("0.5")
    (folder / "p.py").write_text(
        "from OpenGL.GL import *\nfrom OpenGL.GLUT import *\nv = float(open('data.txt').read())\n"
        "glutInit(); glutInitWindowSize(4, 4); glutCreateWindow(b'd')\n"
        "def display():\n    glClearColor(v, 0, 0, 1); glClear(GL_COLOR_BUFFER_BIT); glFlush()\n"
        "glutDisplayFunc(display)\nglutMainLoop()\n")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ProgramError, match="FileNotFoundError"):
        G.run_program(folder / "p.py")
    frames = G.run_program(folder / "p.py", chdir=True)
    assert frames[0].info["rgba"][0, 0, 0] == 128
    import os
    assert os.getcwd() == str(tmp_path)


def test_libraries_imported_during_a_run_get_the_real_clock_back(tmp_path, monkeypatch):
    lib = tmp_path / "lib"
    lib.mkdir()
    (lib / "clocklib_for_test.py").write_text(
        "import time\nfrom time import perf_counter\ndef now():\n    return time.time()\n")
    monkeypatch.syspath_prepend(str(lib))
    prog = tmp_path / "p.py"
    prog.write_text("import clocklib_for_test\nassert clocklib_for_test.now() == 1.7e9\n")
    G.run_program(prog)
    import clocklib_for_test
    assert clocklib_for_test.time is time
    assert clocklib_for_test.perf_counter is time.perf_counter
    assert abs(clocklib_for_test.now() - time.time()) < 5
