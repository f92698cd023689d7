"""The code is real: the command window's text runs, and the copied script reproduces the frame.

The frame comes from the server over the WebSocket as PNG; the script the
"copy" button gets is run as a program (and, for the other cases, with
runpy in a fresh namespace) and its glReadPixels pixels must equal the
frame's exactly.
"""

import os
import runpy
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from tests.tutor.tutor_helpers import decode

OBJ = """# an octahedron with its own normals
v 1 0 0
v -1 0 0
v 0 1.4 0
v 0 -1.4 0
v 0 0 1
v 0 0 -1
vn 0.577 0.577 0.577
vn -0.577 0.577 0.577
vn 0.577 -0.577 0.577
vn -0.577 -0.577 0.577
vn 0.577 0.577 -0.577
vn -0.577 0.577 -0.577
vn 0.577 -0.577 -0.577
vn -0.577 -0.577 -0.577
f 1//1 3//1 5//1
f 3//2 2//2 5//2
f 4//3 1//3 5//3
f 2//4 4//4 5//4
f 3//5 1//5 6//5
f 2//6 3//6 6//6
f 1//7 4//7 6//7
f 4//8 2//8 6//8
"""


def _frame_and_script(client, tutor, messages):
    client.hello(tutor)
    seq = client.send({"type": "format", "value": "png"})
    for m in messages:
        seq = client.send(m)
    head, data = client.frame("screen", seq)
    assert head["mime"] == "image/png"
    sseq = client.send({"type": "script"})
    script = client.text("script", sseq)["text"]
    return decode(data), script


def _compare(script_pixels, frame):
    assert script_pixels.shape == frame.shape == (512, 512, 3)
    diff = np.abs(script_pixels.astype(int) - frame.astype(int))
    assert diff.max() == 0, f"{np.count_nonzero(diff.any(-1))} pixels differ, by up to {diff.max()}"
    assert frame.std() > 5                          # a picture, not a blank


def test_copied_script_reproduces_the_frame_when_run(server, client, tmp_path):
    frame, script = _frame_and_script(client, "light_material", [
        {"type": "preset", "name": "polished_gold"},
        {"type": "set", "params": {"light_pos": [1.5, 2.25, 3.0, 1.0], "material_Se": 64.5,
                                   "spot_cutoff": 35.5, "spot_direction": [-0.4, -0.5, -1.0],
                                   "local_viewer": 1, "linear_attenuation": 0.12}},
        {"type": "rotate", "view": "screen", "dx": 37, "dy": -11},
        {"type": "model", "name": "teapot"},
    ])
    compile(script, "script.py", "exec")
    path = tmp_path / "script.py"
    path.write_text(script)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([os.path.join(os.path.dirname(__file__), "..", "..", "src"),
                                         env.get("PYTHONPATH", "")])
    r = subprocess.run([sys.executable, str(path)], cwd=tmp_path, env=env, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "wrote light_material.png" in r.stdout
    _compare(np.asarray(Image.open(tmp_path / "light_material.png").convert("RGB")), frame)


def _run_in_process(script, cwd):
    """Run the script in this process, on the tutor's render thread: shadelab.gl has one
    current context per process, and the server in this process draws on that thread."""
    from shadelab.tutor.session import RENDERER

    def run():
        old = os.getcwd()
        os.chdir(cwd)
        try:
            return runpy.run_path(_write(cwd, script), run_name="tutor_script")
        finally:
            os.chdir(old)
    ns = RENDERER.submit(run).result(timeout=600)
    return ns["pixels"].reshape(512, 512, 3)[::-1]


def _write(cwd, script):
    p = os.path.join(cwd, "script.py")
    with open(p, "w") as f:
        f.write(script)
    return p


@pytest.mark.parametrize("case", ["light_model_two_side_plane", "eye_fixed_light", "spot_torus",
                                  "directional_sphere"])
def test_scripts_reproduce_frames(server, client, tmp_path, case):
    tutor, msgs = {
        "light_model_two_side_plane": ("light_material", [
            {"type": "model", "name": "plane"},
            {"type": "set", "params": {"two_side": 1, "lmodel_Ka": [0.4, 0.1, 0.1, 1.0]}},
            {"type": "rotate", "view": "screen", "dx": 250, "dy": 40}]),
        "eye_fixed_light": ("light_position", [
            {"type": "set", "params": {"light_first": 1, "eye": [1.5, 1.0, 2.5],
                                       "light_pos": [0.5, 0.8, 1.0, 1.0]}}]),
        "spot_torus": ("light_material", [
            {"type": "set", "params": {"spot_cutoff": 12.0, "spot_exponent": 4.0,
                                       "light_pos": [0.0, 0.0, 3.0, 1.0],
                                       "spot_direction": [0.0, 0.1, -1.0]}}]),
        "directional_sphere": ("light_position", [
            {"type": "model", "name": "sphere"},
            {"type": "set", "params": {"light_pos": [-1.0, 0.5, 0.25, 0.0],
                                       "up": [0.3, 1.0, 0.0]}}]),
    }[case]
    frame, script = _frame_and_script(client, tutor, msgs)
    _compare(_run_in_process(script, tmp_path), frame)


def test_obj_model_script_reproduces_the_frame(server, client, tmp_path):
    frame, script = _frame_and_script(client, "light_material", [
        {"type": "obj", "name": "octahedron.obj", "text": OBJ},
        {"type": "preset", "name": "emerald"}])
    assert 'load_merged_mesh("octahedron.obj")' in script or \
        "load_merged_mesh('octahedron.obj')" in script
    (tmp_path / "octahedron.obj").write_text(OBJ)
    _compare(_run_in_process(script, tmp_path), frame)


def test_code_window_is_the_program_that_runs(server, client):
    """Every page's lines are Python that compiles, and each number is a value it holds."""
    client.hello("light_material")
    code = client.text("state")["code"]
    for page in ("material", "light model", "spotlight"):
        seq = client.send({"type": "page", "name": page})
        st = client.text("state", seq)
        code = st.get("code", code)        # sent only when the lines around the numbers change
        text = "".join("".join(p if isinstance(p, str) else p[2] for p in line) + "\n"
                       for line in code)
        compile(text, page, "exec")
        for line in code:
            for p in line:
                if isinstance(p, list):
                    key, idx, shown = p
                    v = st["values"][key] if idx is None else st["values"][key][idx]
                    if shown in ("GL_TRUE", "GL_FALSE"):
                        assert (shown == "GL_TRUE") == bool(v)
                    else:
                        assert float(shown) == v
    assert any("GL_SPOT_CUTOFF" in "".join(map(str, line)) for line in code)


def test_framebuffer_conversion_matches_glReadPixels():
    from shadelab.tutor.session import RENDERER

    RENDERER.submit(_framebuffer_conversion).result(timeout=600)   # the GL thread here


def _framebuffer_conversion():
    from shadelab import gl
    from shadelab.tutor.gltutor import framebuffer_rgb8

    ctx = gl.Context(64, 48)
    rng = np.random.default_rng(3)
    ctx.color[:] = rng.uniform(-0.3, 1.3, ctx.color.shape).astype(np.float32)
    k = np.arange(255, dtype=np.float32)
    halves = ((k + np.float32(0.5)) / np.float32(255)).astype(np.float32)
    flat = ctx.color.reshape(-1)
    flat[:255] = halves
    flat[255:510] = np.nextafter(halves, np.float32(2))
    flat[510:514] = [np.nan, np.inf, -np.inf, -0.0]
    ref = gl.glReadPixels(0, 0, 64, 48, gl.GL_RGB, gl.GL_UNSIGNED_BYTE).reshape(48, 64, 3)[::-1]
    assert np.array_equal(framebuffer_rgb8(ctx), ref)


def test_light_in_world_follows_the_modelview():
    from shadelab.scene.camera import look_at
    from shadelab.tutor.worldview import light_in_world

    v = {"light_pos": [0.0, 0.0, 1.0, 0.0], "spot_direction": [0.0, 0.0, -1.0],
         "eye": [3.0, 0.0, 0.0], "center": [0.0, 0.0, 0.0], "up": [0.0, 1.0, 0.0],
         "light_first": 0}
    assert light_in_world(v)["position"] == [0.0, 0.0, 1.0, 0.0]
    v["light_first"] = 1                    # eye coordinates: +z of the eye is +x of the world
    w = light_in_world(v)
    assert np.allclose(w["position"], [1.0, 0.0, 0.0, 0.0])
    assert np.allclose(w["spot_direction"], [-1.0, 0.0, 0.0])
    v["light_pos"] = [0.0, 0.0, 0.0, 1.0]    # a light at the eye
    assert np.allclose(light_in_world(v)["position"], [3.0, 0.0, 0.0, 1.0])
    V = look_at(v["eye"], v["center"], v["up"])
    assert np.allclose(V @ np.array(light_in_world(v)["position"]), [0, 0, 0, 1])


def test_presets_are_the_classic_table():
    from shadelab.scene.presets import MATERIALS
    from shadelab.tutor.gltutor import PRESETS, GLTutor

    t = GLTutor("light_material")
    for name in ("brass", "bronze", "chrome", "copper", "gold", "pewter", "silver", "emerald",
                 "jade", "obsidian", "pearl", "ruby", "turquoise", "black_plastic",
                 "white_rubber"):
        assert name in PRESETS
        t.preset(name)
        m = MATERIALS[name]
        assert t.ps.values["material_Kd"][:3] == [round(c, 2) for c in m.diffuse]
        assert t.ps.values["material_Se"] == round(m.shininess, 2)


def test_cutoff_and_ranges_in_the_gl_tutor():
    from shadelab.tutor.gltutor import GLTutor

    t = GLTutor("light_material")
    with pytest.raises(ValueError, match="0..90 or 180"):
        t.set({"spot_cutoff": 91})
    t.set({"spot_cutoff": 180})
    t.set({"spot_cutoff": 90})
    assert t.ps.values["spot_cutoff"] == 90.0
    with pytest.raises(ValueError, match=r"\[0, 128\]"):
        t.set({"material_Se": 129})
    assert "GL_SPOT_CUTOFF, 90.00" in t.script()
    t.rotate("screen", 720, 0)
    assert -180 < t.ps.values["spin"][1] <= 180


def test_degenerate_values_are_refused_or_explained():
    from shadelab.tutor.gltutor import GLTutor

    t = GLTutor("light_material")
    with pytest.raises(ValueError, match="cannot all be 0"):
        t.set({"constant_attenuation": 0.0})
    assert t.ps.values["constant_attenuation"] == 1.0
    t.set({"constant_attenuation": 0.0, "quadratic_attenuation": 0.5})
    t = GLTutor("light_position")
    t.set({"eye": [0.0, 0.0, 0.0]})
    assert "no view" in t.info(t.ps.snapshot())["frame"]
    job = t.job({"screen", "world"})
    from shadelab.tutor.session import RENDERER
    assert RENDERER.submit(t.render, job, "screen").result().shape == (512, 512, 3)
    assert RENDERER.submit(t.render, job, "world").result().std() > 5


def test_mach_view_uses_the_colour_modules_model():
    from shadelab.color import mach_bands
    from shadelab.tutor import shading

    step = shading.staircase(64, 8, steps=4)
    seen = {}
    real = shading.lateral_inhibition

    def spy(image, *a):
        seen["perceived"] = real(image, *a)
        return seen["perceived"]
    shading.lateral_inhibition = spy
    try:
        img = shading.mach_view(step, 0.5, 4.0, 0.6)
    finally:
        shading.lateral_inhibition = real
    assert img.shape == (shading.MACH_H, shading.MACH_W, 3)
    assert np.allclose(seen["perceived"] - step, mach_bands(step, 1.0, 4.0, 0.6))
    row = (seen["perceived"] - step)[4]
    edge = 16                                  # first step edge: dark band left, light band right
    assert row[edge - 4:edge - 1].min() < -0.05 and row[edge + 1:edge + 4].max() > 0.05


@pytest.mark.parametrize("model", ["cube", "cylinder"])
def test_crease_slider_changes_the_normals(model):
    """The lecture's crease example: below the edge angle (90 degrees for both) the
    edges stay sharp, above it they are smoothed; the slider's ends differ."""
    from shadelab.tutor.shading import _mesh
    sharp, _ = _mesh(model, 8, 45.0)
    smooth, _ = _mesh(model, 8, 180.0)
    faceted, _ = _mesh(model, 8, 0.0)
    assert len(smooth.vertices) < len(sharp.vertices) <= len(faceted.vertices)
    # a cube's corner normal: (1, 1, 1)/sqrt(3) smoothed, an axis when sharp
    corner = np.argmax(smooth.vertices @ [1.0, 1.0, 1.0])
    if model == "cube":
        np.testing.assert_allclose(np.abs(smooth.normals[corner]), np.full(3, 3 ** -0.5), atol=1e-9)
        assert np.all(np.isclose(np.abs(sharp.normals).max(axis=1), 1.0))
    # the sharp mesh draws the same faces, the rim/edges split into separate normals
    assert len(sharp.faces) == len(smooth.faces)


def test_colour_tutor_keeps_a_picked_chromaticity_apart_from_the_displayed_colour():
    """A click outside sRGB at (0.191, 0.527): the XYZ, xyY and xy rows describe the
    colour on screen (one colour), the picked chromaticity has its own row and fact."""
    from shadelab import color as C
    from shadelab.tutor.colortutor import H, W, ColorTutor, pixel_of_xy
    t = ColorTutor()
    px, py = pixel_of_xy(0.191, 0.527)
    t.click("diagram", px / W, py / H)
    st = t.state()
    rows = {r["model"]: [float(x) for x in r["values"]] for r in st["table"]}
    assert rows["pick"] == pytest.approx([0.191, 0.527], abs=2e-3)
    shown_xy = C.XYZ_to_xy(np.asarray(rows["xyz"]))
    assert rows["xy"] == pytest.approx(shown_xy, abs=2e-3)        # the same colour as XYZ
    assert rows["xyy"][:2] == pytest.approx(rows["xy"], abs=2e-3)
    assert abs(rows["xy"][0] - 0.191) > 0.02                        # clipped: not the pick
    facts = dict(map(tuple, st["facts"]))
    assert "(0.19" in facts["Picked chromaticity xy"]
    assert facts["Displayed chromaticity xy"].startswith(f"({rows['xy'][0]:.3f}"[:6])
    t.set({"rgb": [0.2, 0.5, 0.3]})                                 # a colour inside: one xy
    assert "pick" not in {r["model"] for r in t.state()["table"]}
