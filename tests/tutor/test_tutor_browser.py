"""End to end in Debian's Chromium: every tutor through its page, as a student would use it."""

import numpy as np
import pytest

pytestmark = pytest.mark.browser

PATHS = {"light_material": "light-material", "light_position": "light-position",
         "shading": "shading", "color": "color"}

PIXELS_JS = """(view) => {
  const c = document.querySelector(`canvas[data-view="${view}"]`);
  const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
  const out = [];
  for (let i = 0; i < d.length; i += 4 * 7) out.push(d[i], d[i + 1], d[i + 2]);
  return out;
}"""


@pytest.fixture
def context(browser):
    ctx = browser.new_context(viewport={"width": 1680, "height": 1000})
    yield ctx
    ctx.close()


def open_tutor(context, server, tutor):
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(server.url + PATHS[tutor])
    page.wait_for_function("() => window.shadelab.meta.views && window.shadelab.meta.views.every("
                           "v => (window.shadelab.frames[v] || 0) > 0)", timeout=180_000)
    page.errors = errors
    return page


def pixels(page, view):
    return np.array(page.evaluate(PIXELS_JS, view), np.int16)


def settle(page, views, timeout=60_000):
    """Wait until every view shows a frame made after the page's last message."""
    page.wait_for_function(
        "(views) => { const s = window.shadelab; return views.every(v => (s.frameSeq[v] || 0)"
        " >= s.seq) && s.pending.length === 0; }", arg=list(views), timeout=timeout)
    page.wait_for_timeout(50)


def values(page):
    return page.evaluate("() => window.shadelab.state.values")


def changed(a, b, threshold=10):
    """How many sampled pixels differ by more than ``threshold``."""
    return int(np.count_nonzero(np.abs(a - b).reshape(-1, 3).max(1) > threshold))


def drag(page, selector, dx, dy, steps=12):
    box = page.locator(selector).bounding_box()
    x, y = box["x"] + box["width"] / 2, box["y"] + box["height"] / 2
    page.mouse.move(x, y)
    page.mouse.down()
    page.mouse.move(x + dx, y + dy, steps=steps)
    page.mouse.up()


@pytest.mark.parametrize("tutor", list(PATHS))
def test_each_tutor_loads(context, server, tutor):
    page = open_tutor(context, server, tutor)
    for view in page.evaluate("window.shadelab.meta.views"):
        px = pixels(page, view)
        assert px.std() > 8, f"{view} looks blank"
    assert page.evaluate("window.shadelab.errors") == [] and page.errors == []
    assert page.locator("#nav a.active").get_attribute("data-tutor") == tutor
    if tutor.startswith("light"):
        code = page.locator("#code").inner_text()
        assert "glLightfv(GL_LIGHT0, GL_POSITION, light_pos)" in code
        assert ("gluLookAt" in code) == (tutor == "light_position")
    elif tutor == "shading":
        assert page.locator("#shading-controls input[type=range]").count() >= 6
    else:
        assert "Dominant wavelength" in page.locator("#color-facts").inner_text()
        assert page.locator("#color-table tr").count() == 9


def test_dragging_a_number_changes_the_picture_and_the_code(context, server):
    page = open_tutor(context, server, "light_material")
    before = pixels(page, "screen")
    span = '#code .num[data-key="light_pos"][data-idx="0"]'
    assert page.locator(span).inner_text() == "-2.00"
    page.hover(span)
    assert "GL_POSITION x" in page.locator("#help").inner_text()
    drag(page, span, 0, -100)                       # up: larger
    settle(page, ["screen", "world"])
    v = values(page)
    assert v["light_pos"][0] == pytest.approx(-2.0 + 100 * 0.02, abs=0.05)
    assert page.locator(span).inner_text() == f"{v['light_pos'][0]:.2f}"
    assert changed(before, pixels(page, "screen")) > 100
    # clamped to the valid range
    drag(page, span, 0, -2000, steps=20)
    settle(page, ["screen"])
    assert values(page)["light_pos"][0] == 5.0
    drag(page, '#code .num[data-key="light_pos"][data-idx="3"]', 0, 300)
    settle(page, ["screen", "world"])
    assert values(page)["light_pos"][3] == 0.0
    assert "directional" in page.locator("#info").inner_text()
    assert page.evaluate("window.shadelab.errors") == []


def test_spot_cutoff_snaps_to_180_past_90(context, server):
    page = open_tutor(context, server, "light_material")
    page.click('#pages button[data-page="spotlight"]')
    span = '#code .num[data-key="spot_cutoff"]'
    page.wait_for_selector(span)
    assert page.locator(span).inner_text() == "180.00"
    drag(page, span, 0, 160)                        # down from 180: into the cone range
    settle(page, ["screen"])
    assert values(page)["spot_cutoff"] == pytest.approx(90.25 - 160 * 0.25, abs=0.3)
    assert "spot" in page.locator("#info").inner_text()
    drag(page, span, 0, -300)                       # up past 90: off again
    settle(page, ["screen"])
    assert values(page)["spot_cutoff"] == 180.0
    assert page.locator(span).inner_text() == "180.00"


def test_dragging_the_views_turns_the_model_and_the_world_camera(context, server):
    page = open_tutor(context, server, "light_material")
    screen0, world0 = pixels(page, "screen"), pixels(page, "world")
    spin0 = values(page)["spin"]
    drag(page, 'canvas[data-view="screen"]', 120, 40)
    settle(page, ["screen", "world"])
    v = values(page)
    assert v["spin"] == pytest.approx([spin0[0] + 20.0, spin0[1] + 60.0], abs=0.2)
    assert f"{v['spin'][1]:.2f}" in page.locator("#code").inner_text()
    assert changed(screen0, pixels(page, "screen")) > 100
    assert changed(world0, pixels(page, "world")) > 20       # the model turns there too
    screen1, world1 = pixels(page, "screen"), pixels(page, "world")
    drag(page, 'canvas[data-view="world"]', -150, 30)
    settle(page, ["world"])
    assert values(page)["world"][:2] != v["world"][:2]
    assert changed(world1, pixels(page, "world")) > 100
    assert changed(screen1, pixels(page, "screen")) == 0       # only the world camera moved


def test_menus_presets_pages_reset_and_obj(context, server, tmp_path):
    from tests.tutor.test_tutor_script import OBJ

    page = open_tutor(context, server, "light_material")
    torus = pixels(page, "screen")
    page.select_option("#model", "teapot")
    settle(page, ["screen", "world"])
    assert page.evaluate("window.shadelab.state.model") == "teapot"
    assert "# teapot" in page.locator("#code").inner_text()
    teapot = pixels(page, "screen")
    assert changed(torus, teapot) > 300
    page.select_option("#preset", "ruby")
    settle(page, ["screen"])
    code = page.locator("#code").inner_text()
    assert "material_Kd = [0.61, 0.04, 0.04, 1.00]" in code
    assert changed(teapot, pixels(page, "screen")) > 300
    page.click('#pages button[data-page="light model"]')
    page.wait_for_function("() => document.querySelector('#code').innerText.includes("
                           "'GL_LIGHT_MODEL_TWO_SIDE')")
    assert "glMaterialfv" not in page.locator("#code").inner_text()
    page.click('#code .bool[data-key="local_viewer"]')
    settle(page, ["screen"])
    assert values(page)["local_viewer"] == 1
    assert "GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE" in page.locator("#code").inner_text()
    obj = tmp_path / "octahedron.obj"
    obj.write_text(OBJ)
    page.set_input_files("#obj-file", str(obj))
    page.wait_for_function("() => window.shadelab.state.model === 'obj'")
    settle(page, ["screen"])
    assert page.locator("#model-obj").inner_text() == "OBJ: octahedron.obj"
    page.click("#reset")
    page.wait_for_function("() => window.shadelab.state.model === 'torus' && "
                           "window.shadelab.state.values.local_viewer === 0")
    settle(page, ["screen", "world"])
    assert changed(torus, pixels(page, "screen")) == 0
    assert page.evaluate("window.shadelab.errors") == []


def test_copy_gives_the_script_that_draws_the_canvas(context, server, tmp_path):
    from tests.tutor.test_tutor_script import _run_in_process

    page = open_tutor(context, server, "light_material")
    page.select_option("#preset", "jade")
    drag(page, 'canvas[data-view="screen"]', 40, 25)
    page.check("#png-frames")                       # exact pixels
    page.wait_for_function("() => { const s = window.shadelab, p = s.paintTimes;"
                           " return p.some(f => f.view === 'screen' && f.mime === 'image/png'"
                           " && f.seq >= s.seq); }")
    settle(page, ["screen"])
    page.click("#copy")
    page.wait_for_function("() => window.shadelab.script !== null")
    script = page.evaluate("window.shadelab.script")
    assert script.startswith('"""shadelab tutor, Light & Material')
    assert "from shadelab.gl import *" in script and "glReadPixels(0, 0, 512, 512" in script
    assert page.locator("#script-dialog").is_visible()
    assert page.locator("#script-text").input_value() == script
    canvas = np.array(page.evaluate("""() => {
        const c = document.querySelector('canvas[data-view="screen"]');
        return Array.from(c.getContext("2d").getImageData(0, 0, 512, 512).data); }"""),
        np.uint8).reshape(512, 512, 4)[..., :3]
    drawn = _run_in_process(script, tmp_path)
    assert np.array_equal(canvas, drawn), int(np.abs(canvas.astype(int) - drawn).max())


def test_two_tabs_stay_independent(context, server):
    a = open_tutor(context, server, "light_material")
    b = open_tutor(context, server, "light_material")
    b0 = pixels(b, "screen")
    a.bring_to_front()
    a.select_option("#preset", "emerald")
    drag(a, 'canvas[data-view="screen"]', 80, 0)
    settle(a, ["screen"])
    assert changed(b0, pixels(a, "screen")) > 100
    b.wait_for_timeout(300)
    assert changed(b0, pixels(b, "screen")) == 0
    assert values(b)["material_Kd"][:3] == [0.43, 0.47, 0.54]
    assert values(a)["material_Kd"][:3] == [0.08, 0.61, 0.08]
    b.bring_to_front()
    b.select_option("#model", "sphere")
    settle(b, ["screen"])
    assert values(a)["spin"] != values(b)["spin"]
    assert a.evaluate("window.shadelab.state.model") == "torus"


def test_light_position_switch_moves_the_light_between_eye_and_world(context, server):
    page = open_tutor(context, server, "light_position")
    code = page.locator("#code").inner_text()
    assert code.index("gluLookAt") < code.index("GL_POSITION")
    assert "world coordinates" in page.locator("#info").inner_text()
    # move the eye: a light fixed in the world lights the model from the same side
    eye = '#code .num[data-key="eye"][data-idx="0"]'
    drag(page, eye, 0, -100)
    settle(page, ["screen", "world"])
    assert values(page)["eye"][0] == pytest.approx(2.0, abs=0.05)
    world_light = pixels(page, "screen")
    page.check("#light-first")
    settle(page, ["screen", "world"])
    code = page.locator("#code").inner_text()
    assert code.index("GL_POSITION") < code.index("gluLookAt")
    assert "eye coordinates" in page.locator("#info").inner_text()
    # the same numbers now mean a light that moved with the eye
    assert changed(world_light, pixels(page, "screen")) > 100
    assert page.evaluate("window.shadelab.errors") == []


def test_shading_tutor_controls(context, server):
    page = open_tutor(context, server, "shading")
    views = ["flat", "gouraud", "phong", "mach"]
    before = {v: pixels(page, v) for v in views}

    def set_range(key, value):
        page.evaluate("([k, v]) => { const e = document.getElementById(`ctl-${k}`);"
                      " e.value = v; e.dispatchEvent(new Event('input')); }", [key, value])

    set_range("tessellation", 20)
    settle(page, views)
    assert values(page)["tessellation"] == 20
    after = {v: pixels(page, v) for v in views}
    assert all(changed(before[v], after[v]) > 50 for v in views[:3])
    page.select_option('[data-key="model"]', "plane")
    set_range("tessellation", 2)
    page.select_option('[data-key="light_type"]', "point")
    set_range("light_distance", 1.2)
    settle(page, views)
    correct = {v: pixels(page, v) for v in views[:3]}
    page.uncheck('[data-key="perspective_correct"]')
    settle(page, views)
    assert values(page)["perspective_correct"] == 0
    affine = {v: pixels(page, v) for v in views[:3]}
    assert changed(correct["phong"], affine["phong"]) > 20
    assert changed(correct["flat"], affine["flat"]) == 0     # one colour per face either way
    set_range("crease_angle", 0)
    page.select_option('[data-key="model"]', "sphere")
    settle(page, views)
    faceted = pixels(page, "gouraud")
    set_range("crease_angle", 180)
    settle(page, views)
    assert changed(faceted, pixels(page, "gouraud")) > 50
    mach = pixels(page, "mach")
    box = page.locator('canvas[data-view="mach"]').bounding_box()
    page.mouse.click(box["x"] + 100, box["y"] + 0.3 * box["height"])
    settle(page, ["mach"])
    assert values(page)["mach_row"] == pytest.approx(0.3, abs=0.01)
    assert changed(mach, pixels(page, "mach")) > 20
    page.select_option('[data-key="mach_source"]', "staircase")
    settle(page, ["mach"])
    drag(page, 'canvas[data-view="phong"]', 60, 0)
    settle(page, views)
    assert values(page)["spin"][1] != -25.0
    assert page.evaluate("window.shadelab.errors") == []


def test_colour_tutor(context, server):
    page = open_tutor(context, server, "color")
    diagram = pixels(page, "diagram")
    page.select_option("#color-model", "hsv")
    page.wait_for_selector("#ctl-hsv\\[0\\]")
    page.evaluate("() => { const e = document.getElementById('ctl-hsv[0]'); e.value = 200;"
                  " e.dispatchEvent(new Event('input')); }")
    settle(page, ["diagram"])
    v = values(page)
    assert v["hsv"][0] == 200 and v["rgb"][2] > v["rgb"][0]
    rows = page.locator("#color-table").inner_text()
    for name in ("RGB", "HSV", "HLS", "CMY", "CMYK", "YIQ", "XYZ", "xy", "xyY"):
        assert name in rows
    facts = page.locator("#color-facts").inner_text()
    assert "nm" in facts and "%" in facts
    assert changed(diagram, pixels(page, "diagram")) > 20
    # a click on the diagram picks a chromaticity
    from shadelab.tutor.colortutor import H, W, pixel_of_xy
    box = page.locator('canvas[data-view="diagram"]').bounding_box()
    px, py = pixel_of_xy(0.2, 0.6)
    page.mouse.click(box["x"] + px * box["width"] / W, box["y"] + py * box["height"] / H)
    settle(page, ["diagram"])
    facts = page.locator("#color-facts").inner_text()
    assert "(0.20" in facts and "0.60" in facts
    assert "Dominant wavelength" in facts
    # outside the horseshoe: refused, with a reason
    px, py = pixel_of_xy(0.7, 0.7)
    page.mouse.click(box["x"] + px * box["width"] / W, box["y"] + py * box["height"] / H)
    page.wait_for_function("() => window.shadelab.errors.length > 0")
    assert "outside the spectral locus" in page.locator("#toast").inner_text()


def test_a_view_says_the_renderer_is_being_prepared_instead_of_staying_blank(context, server,
                                                                             monkeypatch):
    import threading

    from shadelab.tutor import session
    gate = threading.Event()
    monkeypatch.setitem(session._WARM_UP, "active", True)
    monkeypatch.setitem(session._WARM_UP, "fraction", 0.4)
    session.RENDERER.submit(gate.wait, 30)             # the renderer is busy: no frame yet
    try:
        page = context.new_page()
        page.goto(server.url + PATHS["shading"])
        page.wait_for_function("() => window.shadelab.preparing", timeout=30_000)
        assert page.evaluate("() => window.shadelab.preparing") == "preparing the renderer, 40 %"
        lit = pixels(page, "flat")                      # the text is drawn on the view
        assert (lit > 100).any() and (lit < 30).mean() > 0.9
    finally:
        session._WARM_UP.update(active=False, fraction=1.0)
        gate.set()
    page.wait_for_function("() => (window.shadelab.frames.flat || 0) > 0", timeout=120_000)
    page.close()


def test_view_opens_a_mesh_file_in_the_world_view(browser, tmp_path):
    """``shadelab view model.ply``: the page opened with ?model loads the server's
    model as an upload, shows it in both views, and the world view orbits."""
    import trimesh

    from shadelab.cli.tutor import model_for_view
    from shadelab.tutor.server import TutorServer
    path = tmp_path / "capsule.ply"
    trimesh.creation.capsule(height=1.0, radius=0.4).export(path)
    model = model_for_view(path)
    assert model["name"] == "capsule.obj" and "vn " in model["text"]
    with TutorServer("127.0.0.1", 0, model=model) as srv:
        ctx = browser.new_context(viewport={"width": 1400, "height": 1000})
        try:
            page = ctx.new_page()
            page.goto(srv.url + "light-position?model")
            page.wait_for_function("() => window.shadelab.state && window.shadelab.state.obj",
                                   timeout=120_000)
            assert page.evaluate("window.shadelab.state.obj") == "capsule.obj"
            settle(page, ["screen", "world"])
            before = pixels(page, "world")
            drag(page, 'canvas[data-view="world"]', 80, 0)
            settle(page, ["world"])
            assert changed(before, pixels(page, "world")) > 5
        finally:
            ctx.close()
