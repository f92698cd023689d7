"""The raster position and the pixel state: queries, errors and lighting against Mesa,
and the zoom rule against its closed form (OpenGL 2.1 sections 2.13, 3.6, 3.7)."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.raster.pixels import zoom_indices
from tests.conformance.gl_cases import camera, clear, light, material, ortho2d

RASTER = ("GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_POSITION_VALID",
          "GL_CURRENT_RASTER_COLOR", "GL_CURRENT_RASTER_TEXTURE_COORDS",
          "GL_CURRENT_RASTER_DISTANCE")
PIXEL = ("GL_ZOOM_X", "GL_ZOOM_Y", "GL_RED_SCALE", "GL_GREEN_BIAS", "GL_ALPHA_SCALE",
         "GL_DEPTH_SCALE", "GL_DEPTH_BIAS", "GL_UNPACK_LSB_FIRST", "GL_MAP_COLOR")


def _state(gl, names=RASTER):
    return [np.asarray(gl.glGetFloatv(getattr(gl, n)), np.float64).reshape(-1).tolist()
            for n in names]


def raster_states(gl):
    """The raster state after each of a series of calls."""
    out = []
    clear(gl)
    out.append(_state(gl))                               # the defaults (table 6.5)
    ortho2d(gl)
    gl.glColor4f(0.9, 0.4, 0.95, 0.5)
    gl.glTexCoord4f(0.25, 0.5, 0.0, 2.0)
    gl.glRasterPos2f(10.25, 20.5)
    out.append(_state(gl))
    gl.glBitmap(0, 0, 0.0, 0.0, 7.5, -3.25, None)       # moves the valid position
    out.append(_state(gl))
    gl.glRasterPos3f(-3.0, 5.0, 0.0)                    # outside: invalid
    out.append(_state(gl))
    gl.glBitmap(0, 0, 0.0, 0.0, 7.5, -3.25, None)       # an invalid position does not move
    out.append(_state(gl))
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glScalef(2.0, 3.0, 1.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glRasterPos4f(30.0, 40.0, 0.5, 2.0)              # w = 2 and the texture matrix
    out.append(_state(gl))
    gl.glDepthRange(0.2, 0.6)
    gl.glWindowPos3f(5.5, 6.5, 0.25)                    # window coordinates, unlit
    out.append(_state(gl))
    gl.glWindowPos2i(-4, 300)                           # valid even off the window
    out.append(_state(gl))
    camera(gl)
    gl.glRasterPos3f(0.5, -0.25, 1.0)                   # perspective: w and distance
    out.append(_state(gl))
    return out


def pixel_states(gl):
    out = [_state(gl, PIXEL)]
    gl.glPixelZoom(-1.5, 2.0)
    gl.glPixelTransferf(gl.GL_RED_SCALE, 0.5)
    gl.glPixelTransferi(gl.GL_GREEN_BIAS, 1)
    gl.glPixelTransferf(gl.GL_ALPHA_SCALE, -2.0)
    gl.glPixelTransferf(gl.GL_DEPTH_SCALE, 0.25)
    gl.glPixelTransferf(gl.GL_DEPTH_BIAS, 0.125)
    gl.glPixelStorei(gl.GL_UNPACK_LSB_FIRST, 1)
    out.append(_state(gl, PIXEL))
    return out


def lit_raster_colors(gl):
    """Raster colours lit by a local spot light and a directional light (the spec: the
    raster position is lit as a vertex, in eye coordinates)."""
    clear(gl)
    camera(gl)
    gl.glEnable(gl.GL_LIGHTING)
    light(gl, 0, position=(0.0, 2.0, 3.0, 1.0), diffuse=(0.9, 0.9, 0.6, 1.0),
          specular=(1.0, 1.0, 1.0, 1.0), direction=(0.0, -0.5, -1.0), cutoff=60.0,
          exponent=2.0, att=(1.0, 0.05, 0.01))
    light(gl, 1, position=(-1.0, 0.0, 1.0, 0.0), diffuse=(0.2, 0.3, 0.9, 1.0))
    material(gl, ambient=(0.3, 0.1, 0.1, 0.6), diffuse=(0.3, 0.8, 0.9, 0.6),
             specular=(0.6, 0.6, 0.6, 1.0), shininess=12.0)
    out = []
    for p, n in (((-1.5, -0.8, 0.0), (0.0, 0.0, 1.0)), ((0.4, 0.6, -1.0), (0.2, 0.5, 0.8)),
                 ((1.0, -0.2, 1.5), (-0.6, 0.0, 0.8))):
        gl.glNormal3f(*n)
        gl.glRasterPos3f(*p)
        out.append(np.asarray(gl.glGetFloatv(gl.GL_CURRENT_RASTER_COLOR)).tolist())
    return out


def vertex_colors(gl):
    """The same points lit as vertices by Mesa: a tiny flat-shaded triangle at each point
    (its provoking vertex), its colour read back."""
    out = []
    for p, n in (((-1.5, -0.8, 0.0), (0.0, 0.0, 1.0)), ((0.4, 0.6, -1.0), (0.2, 0.5, 0.8)),
                 ((1.0, -0.2, 1.5), (-0.6, 0.0, 0.8))):
        clear(gl)
        camera(gl)
        gl.glEnable(gl.GL_LIGHTING)
        light(gl, 0, position=(0.0, 2.0, 3.0, 1.0), diffuse=(0.9, 0.9, 0.6, 1.0),
              specular=(1.0, 1.0, 1.0, 1.0), direction=(0.0, -0.5, -1.0), cutoff=60.0,
              exponent=2.0, att=(1.0, 0.05, 0.01))
        light(gl, 1, position=(-1.0, 0.0, 1.0, 0.0), diffuse=(0.2, 0.3, 0.9, 1.0))
        material(gl, ambient=(0.3, 0.1, 0.1, 0.6), diffuse=(0.3, 0.8, 0.9, 0.6),
                 specular=(0.6, 0.6, 0.6, 1.0), shininess=12.0)
        gl.glShadeModel(gl.GL_FLAT)
        gl.glNormal3f(*n)
        gl.glBegin(gl.GL_TRIANGLES)
        gl.glVertex3f(p[0] + 0.2, p[1] - 0.2, p[2])
        gl.glVertex3f(p[0] + 0.2, p[1] + 0.2, p[2])
        gl.glVertex3f(*p)                                # the provoking vertex
        gl.glEnd()
        data = gl.glReadPixels(0, 0, 128, 96, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
        img = (np.frombuffer(data, np.uint8) if isinstance(data, bytes) else
               np.asarray(data, np.uint8)).reshape(96, 128, 4)
        covered = img[img[..., 3] > 0]
        out.append(covered[0].tolist())
    return out


def pixel_errors(gl):
    out = []
    img = np.zeros((4, 4, 4), np.uint8)
    calls = [
        lambda: gl.glDrawPixels(-1, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glDrawPixels(4, 4, 0x1234, gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glDrawPixels(4, 4, gl.GL_STENCIL_INDEX, gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img),
        lambda: gl.glBitmap(-1, 2, 0.0, 0.0, 0.0, 0.0, img),
        lambda: gl.glCopyPixels(0, 0, -2, 2, gl.GL_COLOR),
        lambda: gl.glCopyPixels(0, 0, 2, 2, 0x1234),
        lambda: gl.glCopyPixels(0, 0, 2, 2, gl.GL_STENCIL),
        lambda: gl.glCopyPixels(0, 0, 2, 2, gl.GL_DEPTH),
        lambda: gl.glPixelTransferf(0x1234, 1.0),
        lambda: gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 3),
        lambda: gl.glPixelZoom(2.0, 2.0),
    ]
    for call in calls:
        call()
        out.append(int(gl.glGetError()))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glRasterPos2f(0.0, 0.0)
    gl.glWindowPos2f(0.0, 0.0)
    gl.glEnd()
    out.append(int(gl.glGetError()))
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glEnd()
    out.append(int(gl.glGetError()))
    out.append(_state(gl, PIXEL))                        # unchanged by the errors
    return out


def _ours(fn, *args):
    with G.Context(128, 96):
        return fn(G, *args)


@pytest.mark.mesa
@pytest.mark.parametrize("fn", [raster_states, pixel_states, pixel_errors])
def test_state_and_errors_match_mesa(fn):
    from tests.oracles import mesa
    ours, theirs = _ours(fn), mesa.call(fn, width=128, height=96)
    assert len(ours) == len(theirs)
    for i, (a, b) in enumerate(zip(ours, theirs)):
        if isinstance(a, list):
            for name, x, y in zip(RASTER if fn is raster_states else PIXEL, a, b):
                np.testing.assert_allclose(x, y, rtol=1e-5, atol=1e-5, err_msg=f"{i} {name}")
        else:
            assert a == b, (i, hex(a), hex(b))


@pytest.mark.mesa
def test_raster_colour_is_lit_as_mesa_lights_a_vertex():
    """Mesa 22.3.6 lights the raster position itself with its object coordinates against
    eye-space lights (rastpos.c); the specification lights it as a vertex, which is what
    Mesa's vertex lighting of a triangle at the same point shows."""
    from tests.oracles import mesa
    ours = np.asarray(_ours(lit_raster_colors))
    theirs = np.asarray(mesa.call(vertex_colors, width=128, height=96), np.float64)
    assert np.abs(np.rint(ours * 255) - theirs).max() <= 1, (ours * 255, theirs)
    assert len({tuple(c) for c in theirs.tolist()}) == 3          # three different colours


@pytest.mark.parametrize("origin,zoom,n", [(10, 1.0, 5), (10, 2.0, 4), (10, 0.5, 7),
                                           (20, -1.0, 4), (20, -1.5, 5), (3, 2.5, 3),
                                           (5, 0.0, 4), (0, 1.0, 0)])
def test_zoom_covers_the_pixel_centres_in_each_span(origin, zoom, n):
    first, idx = zoom_indices(origin, zoom, n)
    # closed form: window pixel x belongs to image pixel i when x + 0.5 lies in the span
    # from origin + zoom i (included) to origin + zoom (i + 1) (excluded)
    expect = []
    for x in range(-50, 100):
        c = x + 0.5
        for i in range(n):
            a, b = origin + zoom * i, origin + zoom * (i + 1)
            if (a <= c < b) or (b < c <= a):
                expect.append((x, i))
    got = [(first + k, int(i)) for k, i in enumerate(idx)]
    assert got == expect


def test_bitmap_advances_and_glyph_metrics():
    with G.Context(64, 32):
        ortho2d(G, 64, 32)
        G.glRasterPos2i(3, 4)
        for c in "ab":
            G.glutBitmapCharacter(G.GLUT_BITMAP_9_BY_15, ord(c))
        x, y = G.glGetFloatv(G.GL_CURRENT_RASTER_POSITION)[:2]
        assert (x, y) == (3 + 2 * 9, 4)
        assert G.glGetIntegerv(G.GL_UNPACK_ALIGNMENT) == 4     # the program's, restored
        assert G.glutBitmapLength(G.GLUT_BITMAP_9_BY_15, b"ab") == 18


def test_pixels_of_a_wrong_size_raise_a_clear_error():
    with G.Context(16, 16):
        with pytest.raises(ValueError, match="glDrawPixels: 4x4 pixels of 4 components need"):
            G.glDrawPixels(4, 4, G.GL_RGBA, G.GL_UNSIGNED_BYTE, np.zeros(10, np.uint8))
        with pytest.raises(ValueError, match="glBitmap: a 8x8 bitmap needs"):
            G.glBitmap(8, 8, 0, 0, 0, 0, np.zeros(3, np.uint8))
        # (PyOpenGL cannot pass these to Mesa: its image converter refuses the type first)
        for bad_type in (0x1234, G.GL_BITMAP, G.GL_DOUBLE):
            G.glDrawPixels(4, 4, G.GL_RGBA, bad_type, np.zeros(64, np.uint8))
            assert G.glGetError() == G.GL_INVALID_ENUM


class _FB:
    def __init__(self, rng, H=23, W=31):
        self.color = rng.uniform(0, 1, (H, W, 3)).astype(np.float32)
        self.alpha = rng.uniform(0, 1, (H, W)).astype(np.float32)

        class vis:
            depth = rng.uniform(0, 1, (H, W)).astype(np.float32)
            tri = rng.integers(-1, 50, (H, W)).astype(np.int32)
        self.vis = vis


def _fragment_case(seed):
    """Arguments of a random write_fragments call (after the framebuffer)."""
    from shadelab.raster.pipeline import DrawState
    rng = np.random.default_rng(seed)
    h, w = rng.integers(1, 12, 2)
    rgba = rng.uniform(0, 1, (h, w, 4)).astype(np.float32)
    z = rng.uniform(-0.2, 1.2, (h, w)).astype(np.float32) if seed % 2 else 0.4
    mask = rng.uniform(size=(h, w)) < 0.6 if seed % 3 else None
    x0, y0 = (int(v) for v in rng.integers(-4, 18, 2))
    _, ix = zoom_indices(x0, [1.0, 2.0, -1.5, 0.5][seed % 4], w)
    _, iy = zoom_indices(y0, [1.0, -1.0, 3.0][seed % 3], h)
    # 6 and 9: every fragment passes (no test, no mask): write_fragments copies the block
    st = DrawState(depth_test=seed not in (4, 6, 9), depth_func=(1, 3, 4, 6, 7, 5)[seed % 6],
                   depth_write=seed != 2, scissor=(3, 2, 20, 15) if seed % 2 else None)
    return x0, y0, iy, ix, None if seed == 5 else rgba, z, mask, st


@pytest.mark.parametrize("seed", [0, 1, 2, 3, 4, 5, 6, 9])
def test_fragment_kernel_equals_its_reference(seed):
    from shadelab.raster.pixels import write_fragments, write_fragments_reference
    a, b = _FB(np.random.default_rng(99)), _FB(np.random.default_rng(99))
    na = write_fragments(a, *_fragment_case(seed))
    nb = write_fragments_reference(b, *_fragment_case(seed))
    assert na == nb
    for u, v in ((a.color, b.color), (a.alpha, b.alpha), (a.vis.depth, b.vis.depth),
                 (a.vis.tri, b.vis.tri)):
        np.testing.assert_array_equal(u, v)


@pytest.mark.parametrize("seed", range(6, 9))
def test_fragment_kernel_equals_its_reference_with_blending_alpha_and_stencil(seed):
    from shadelab.raster import ops
    from shadelab.raster.pipeline import DrawState
    from shadelab.raster.pixels import write_fragments, write_fragments_reference
    rng = np.random.default_rng(seed)
    h, w = rng.integers(2, 12, 2)
    rgba = rng.uniform(0, 1, (h, w, 4)).astype(np.float32)
    x0, y0 = (int(v) for v in rng.integers(0, 12, 2))
    _, ix = zoom_indices(x0, [1.0, 2.0, -1.5][seed % 3], w)
    _, iy = zoom_indices(y0, [1.0, -1.0, 3.0][seed % 3], h)
    fs = ops.pack(blend=True, src_rgb=ops.SRC_ALPHA, dst_rgb=ops.ONE_MINUS_SRC_ALPHA,
                  alpha_test=seed != 7, alpha_func=ops.GREATER, alpha_ref=0.3,
                  stencil_test=True, stencil_func=ops.NOTEQUAL, stencil_ref=1,
                  stencil_zpass=ops.REPLACE, color_mask=(True, seed != 8, True, True))
    st = DrawState(depth_test=True, depth_func=(1, 3, 7)[seed % 3], ops=fs)
    a, b = _FB(np.random.default_rng(99)), _FB(np.random.default_rng(99))
    for fb in (a, b):
        fb.stencil = np.random.default_rng(5).integers(0, 2, fb.alpha.shape).astype(np.uint8)
    na = write_fragments(a, x0, y0, iy, ix, rgba, 0.4, None, st)
    nb = write_fragments_reference(b, x0, y0, iy, ix, rgba, 0.4, None, st)
    assert na == nb and na > 0
    for u, v in ((a.color, b.color), (a.alpha, b.alpha), (a.vis.depth, b.vis.depth),
                 (a.vis.tri, b.vis.tri), (a.stencil, b.stencil)):
        np.testing.assert_array_equal(u, v)


@pytest.mark.parametrize("seed", range(8))
def test_8bit_copy_equals_the_float_path(seed):
    """write_unorm8 (glDrawPixels' 8-bit copy) stores what write_fragments stores for the
    same image as floats k / 255, for every component order, zoom and clip, with and
    without an alpha buffer; None (nothing written) when a fragment operation applies."""
    from shadelab.gl.api.pixels import _UNORM8_ORDER
    from shadelab.raster.pipeline import DrawState
    from shadelab.raster.pixels import write_fragments, write_unorm8
    rng = np.random.default_rng(seed)
    order = list(_UNORM8_ORDER.values())[seed % len(_UNORM8_ORDER)]
    h, w = (int(v) for v in rng.integers(1, 14, 2))
    img8 = rng.integers(0, 256, (h, w, 1 + max(order)), dtype=np.uint8)
    rgba = np.zeros((h, w, 4), np.float32)
    rgba[..., 3] = 1.0
    for c, k in enumerate(order):
        if k >= 0:
            rgba[..., c] = img8[..., k].astype(np.float32) / np.float32(255)
    x0, y0 = (int(v) for v in rng.integers(-4, 18, 2))
    _, ix = zoom_indices(x0, [1.0, 2.0, -1.5, 0.5][seed % 4], w)
    _, iy = zoom_indices(y0, [1.0, -1.0, 3.0][seed % 3], h)
    st = DrawState(depth_test=False, scissor=(3, 2, 20, 15) if seed % 2 else None)
    a, b = _FB(np.random.default_rng(99)), _FB(np.random.default_rng(99))
    if seed % 4 == 3:
        a.alpha = b.alpha = np.zeros((0, 0), np.float32)      # no alpha buffer
    na = write_unorm8(a, x0, y0, iy, ix, img8, order, st)
    nb = write_fragments(b, x0, y0, iy, ix, rgba, 0.4, None, st)
    assert na == nb
    for u, v in ((a.color, b.color), (a.alpha, b.alpha), (a.vis.depth, b.vis.depth),
                 (a.vis.tri, b.vis.tri)):
        np.testing.assert_array_equal(u, v)
    assert write_unorm8(a, x0, y0, iy, ix, img8, order,
                        DrawState(depth_test=True, scissor=st.scissor)) in (None, 0)


def test_8bit_copy_cases_wrote_fragments():
    from shadelab.raster.pipeline import DrawState
    from shadelab.raster.pixels import write_unorm8
    img8 = np.full((5, 6, 4), 7, np.uint8)
    fb = _FB(np.random.default_rng(1))
    assert write_unorm8(fb, 2, 3, np.arange(5), np.arange(6), img8, (0, 1, 2, 3),
                        DrawState(depth_test=False)) == 30
    np.testing.assert_array_equal(fb.color[3:8, 2:8], np.float32(7) / np.float32(255))


def test_fragment_kernel_cases_wrote_fragments():
    """The random cases above are not vacuous: most of them write fragments."""
    from shadelab.raster.pixels import write_fragments_reference
    written = [write_fragments_reference(_FB(np.random.default_rng(99)), *_fragment_case(seed))
               for seed in range(6)]
    assert sum(n > 0 for n in written) >= 4, written


def test_shipped_fonts_are_freeglut_s():
    """fonts.json is what make_fonts.py reads from libglut.so (freeglut's own tables)."""
    import ctypes
    import ctypes.util
    import json
    import pathlib

    from shadelab.gl.glut import make_fonts
    name = ctypes.util.find_library("glut")
    if name is None:
        pytest.skip("freeglut (libglut.so) is not installed")
    data = make_fonts.read(ctypes.CDLL(name))
    shipped = json.loads(pathlib.Path(make_fonts.__file__).with_name("fonts.json").read_text())
    assert data["bitmap"] == shipped["bitmap"]
    for h, f in data["stroke"].items():
        g = shipped["stroke"][h]
        assert f["name"] == g["name"] and f["height"] == pytest.approx(g["height"])
        assert [x and x[1] for x in f["glyphs"]] == [x and x[1] for x in g["glyphs"]]
        assert [x and x[0] for x in f["glyphs"]] == pytest.approx([x and x[0]
                                                                   for x in g["glyphs"]])
