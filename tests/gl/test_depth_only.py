"""Draws that write depth only (every colour channel masked off, no alpha or stencil test:
a shadow map's depth pass) take the rasterizer's depth path (``pipeline._depth_only``)
instead of the ordered per-fragment path. They must write the depth the ordered path
writes, bit for bit, leave the colour, alpha and stencil buffers as they were (and a
pending glClear pending), and agree with Mesa's llvmpipe; the copy of the depth buffer
into a depth texture (``textures._read_depth``, one kernel) must give the texels of
``depth_texels(glReadPixels(GL_DEPTH_COMPONENT, GL_FLOAT))``."""

import numpy as np
import pytest

import shadelab.gl as G
from shadelab.gl.api import textures as T
from shadelab.raster import ordered as _ord
from shadelab.raster import pipeline as _pl
from shadelab.texture import Texture, pack
from tests.oracles import mesa

W, H = 64, 48


def masked_scene(gl, func=None, offset=None, cull=False, scissor=None, near=0.5,
                 depth_mask=True, depth_test=True, viewport=None, stencil=False):
    """A coloured triangle drawn normally, then a teapot and overlapping quads (one
    crossing the near plane, a fan clipping makes) with every colour channel masked."""
    gl.glClearColor(0.1, 0.2, 0.3, 0.4)
    gl.glClearDepth(0.75)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(60.0, W / H, near, 10.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glTranslatef(0.0, 0.0, -2.5)
    if depth_test:
        gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor4f(0.8, 0.6, 0.2, 1.0)          # k / 255: no rounding ties
    gl.glVertex3f(-1.5, -1.2, -0.3)
    gl.glVertex3f(1.4, -1.0, 0.2)
    gl.glVertex3f(0.0, 1.3, -0.1)
    gl.glEnd()
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    if func is not None:
        gl.glDepthFunc(func)
    if not depth_mask:
        gl.glDepthMask(gl.GL_FALSE)
    if offset is not None:
        gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
        gl.glPolygonOffset(*offset)
    if cull:
        gl.glEnable(gl.GL_CULL_FACE)
    if scissor is not None:
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(*scissor)
    if viewport is not None:
        gl.glViewport(*viewport)
    if stencil:                 # the stencil test on: the ordered path, whatever the mask
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 255)
        gl.glStencilOp(gl.GL_KEEP, gl.GL_INCR, gl.GL_INCR)
    gl.glEnable(gl.GL_LIGHTING)
    gl.glEnable(gl.GL_LIGHT0)
    gl.glPushMatrix()
    gl.glRotatef(35.0, 1.0, 1.0, 0.0)
    gl.glutSolidTeapot(0.9)
    gl.glPopMatrix()
    gl.glBegin(gl.GL_QUADS)
    for z in (-0.5, 0.0, 0.4):
        gl.glVertex3f(-1.0, -0.8, z)
        gl.glVertex3f(0.9, -0.8, z + 0.6)
        gl.glVertex3f(0.9, 0.7, z + 0.6)
        gl.glVertex3f(-1.0, 0.7, z)
    gl.glVertex3f(-0.5, -0.5, 1.6)
    gl.glVertex3f(-0.5, 0.5, 1.6)
    gl.glVertex3f(0.5, 0.5, -1.0)
    gl.glVertex3f(0.5, -0.5, -1.0)
    gl.glEnd()
    gl.glFinish()


CASES = {
    "less": {},
    "lequal": {"func": G.GL_LEQUAL},
    "greater": {"func": G.GL_GREATER},
    "gequal": {"func": G.GL_GEQUAL},
    "equal": {"func": G.GL_EQUAL},
    "notequal": {"func": G.GL_NOTEQUAL},       # the last fragment in order wins
    "always": {"func": G.GL_ALWAYS},
    "never": {"func": G.GL_NEVER},
    "offset": {"offset": (2.0, 4.0)},
    "offset negative": {"offset": (-1.5, -3.0), "func": G.GL_LEQUAL},
    "cull": {"cull": True},
    "scissor": {"scissor": (5, 7, 30, 20)},
    "viewport": {"viewport": (4, 3, 40, 32)},
    "near plane, less": {"near": 1.8},
    "near plane, always": {"near": 1.8, "func": G.GL_ALWAYS},
    "depth mask off": {"depth_mask": False},
    "depth test off": {"depth_test": False},
}


def _buffers(ctx):
    out = [ctx.color.copy(), ctx.alpha.copy(), ctx.vis.depth.copy()]
    if ctx.stencil is not None:
        out.append(ctx.stencil.copy())
    return out


def _render(kw, ordered=False, stencil_bits=False, monkeypatch=None, count=None):
    """The buffers after ``masked_scene(**kw)``; ``ordered`` forces the ordered path."""
    if ordered:
        monkeypatch.setattr(_ord, "depth_only", lambda fs, has_stencil=True: False)
    with G.Context(W, H, stencil=stencil_bits) as ctx:
        masked_scene(G, **kw)
        out = _buffers(ctx)
    if ordered:
        monkeypatch.undo()
    return out


def _before_masked(kw, stencil_bits=False):
    """The buffers after the unmasked triangle only: what the masked draws must keep."""
    with G.Context(W, H, stencil=stencil_bits) as ctx:
        calls = []

        def stop(*a):
            calls.append(a)
            raise StopIteration

        orig = G.glColorMask
        G.glColorMask = stop
        try:
            masked_scene(G, **kw)
        except StopIteration:
            pass
        finally:
            G.glColorMask = orig
        G.glFinish()
        return _buffers(ctx)


@pytest.mark.parametrize("name", list(CASES))
def test_depth_as_the_ordered_path_writes_it_colour_untouched(name, monkeypatch):
    kw = CASES[name]
    drawn = []
    orig = _pl._depth_only
    monkeypatch.setattr(_pl, "_depth_only", lambda *a: drawn.append(1) or orig(*a))
    fast = _render(kw)
    assert drawn, "the masked draws did not take the depth-only path"
    monkeypatch.undo()
    slow = _render(kw, ordered=True, monkeypatch=monkeypatch)
    for a, b, what in zip(fast, slow, ("colour", "alpha", "depth")):
        assert a.tobytes() == b.tobytes(), f"{name}: {what} differs from the ordered path"
    color, alpha, depth = _before_masked(kw)
    assert fast[0].tobytes() == color.tobytes() and fast[1].tobytes() == alpha.tobytes()
    if kw.get("depth_mask", True) and kw.get("depth_test", True) and \
            kw.get("func") not in (G.GL_NEVER, G.GL_EQUAL):
        assert (fast[2] != depth).sum() > 100, f"{name}: the masked draws wrote no depth"
    else:
        assert fast[2].tobytes() == depth.tobytes()


def test_stencil_test_keeps_the_ordered_path(monkeypatch):
    """With the stencil test on a stencil buffer every fragment counts: not depth only."""
    drawn = []
    orig = _pl._depth_only
    monkeypatch.setattr(_pl, "_depth_only", lambda *a: drawn.append(1) or orig(*a))
    kw = {"stencil": True}
    got = _render(kw, stencil_bits=True)
    assert not drawn
    assert got[3].max() > 1                      # overlapping fragments counted
    # without a stencil buffer the test passes and writes nothing: depth only again
    _render(kw)
    assert drawn


def test_depth_only_state():
    from shadelab.raster import ops
    masked = dict(color_mask=(False,) * 4, depth_test=True)
    assert _ord.depth_only(ops.pack(**masked))
    assert _ord.depth_only(ops.pack(blend=True, logic_op=True, **masked))
    assert not _ord.depth_only(ops.pack(alpha_test=True, **masked))
    assert not _ord.depth_only(ops.pack(stencil_test=True, **masked))
    assert _ord.depth_only(ops.pack(stencil_test=True, **masked), has_stencil=False)
    for keep in range(4):                        # one channel written: not depth only
        mask = [False] * 4
        mask[keep] = True
        assert not _ord.depth_only(ops.pack(color_mask=mask, depth_test=True))


def test_pending_clear_stays_pending_through_a_depth_pass():
    with G.Context(W, H) as ctx:
        G.glClearColor(0.2, 0.3, 0.4, 0.25)
        G.glClear(G.GL_COLOR_BUFFER_BIT | G.GL_DEPTH_BUFFER_BIT)
        G.glEnable(G.GL_DEPTH_TEST)
        G.glColorMask(False, False, False, False)
        G.glRectf(-0.5, -0.5, 0.5, 0.5)
        G.glColorMask(True, True, True, True)       # flushes the rectangle
        assert ctx._clear_pending is not None
        assert (ctx.vis.depth < 1).sum() > 100
        assert np.all(ctx.color == np.float32([0.2, 0.3, 0.4]))   # reading writes it
        assert np.all(ctx.alpha == np.float32(0.25))


# -- against Mesa ---------------------------------------------------------------------------

def masked_depth_program(gl, case):
    masked_scene(gl, **MESA_CASES[case])


MESA_CASES = {k: CASES[k] for k in ("less", "offset", "cull", "near plane, less", "greater")}
# the largest depth difference from llvmpipe's (its own float32 depth setup and 24-bit
# buffer; the same as before the depth-only path, which writes the ordered path's depth):
# largest where the far ends of the quads clipped at the near plane win (measured 1.3e-4
# under GREATER, 4.0e-4 with the near plane at 1.8; elsewhere 7.7e-6 at most)
DEPTH_TOL = {"greater": 2.0 ** -12, "near plane, less": 2.0 ** -11}


@pytest.mark.mesa
@pytest.mark.parametrize("case", list(MESA_CASES))
def test_masked_depth_matches_mesa(case):
    if not mesa.available():
        pytest.skip(mesa.unavailable_reason())
    theirs, their_depth = mesa.render(masked_depth_program, W, H, args=(case,), depth=True)
    with G.Context(W, H):
        masked_depth_program(G, case)
        ours = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_RGBA, G.GL_UNSIGNED_BYTE))
        our_depth = np.asarray(G.glReadPixels(0, 0, W, H, G.GL_DEPTH_COMPONENT, G.GL_FLOAT))
    ours = ours.reshape(H, W, 4)
    our_depth = our_depth.reshape(H, W)
    assert ours.tobytes() == theirs.tobytes()        # the colour is the unmasked draw's only
    # the same pixels written (llvmpipe's depth buffer has 24 bits: values within 2^-22)
    cleared = np.float32(0.75)
    written_ours = np.abs(our_depth - cleared) > 2.0 ** -22
    written_theirs = np.abs(their_depth - cleared) > 2.0 ** -22
    assert (written_ours != written_theirs).sum() == 0, case
    both = written_ours & written_theirs
    assert both.sum() > 300
    assert np.abs(our_depth[both] - their_depth[both]).max() <= DEPTH_TOL.get(case, 2.0 ** -16)


# -- the depth copy kernel against the readable path ---------------------------------------

@pytest.mark.parametrize("fmt", [G.GL_DEPTH_COMPONENT, G.GL_DEPTH_COMPONENT16,
                                 G.GL_DEPTH_COMPONENT24, G.GL_DEPTH_COMPONENT32])
@pytest.mark.parametrize("transfer", [(1.0, 0.0), (0.5, 0.25), (-2.0, 1.5), (3.0, -0.7)])
@pytest.mark.parametrize("rect", [(0, 0, 20, 16), (3, 2, 9, 7), (-4, 10, 15, 12),
                                  (15, -3, 10, 9), (0, 0, 0, 5)])
def test_depth_copy_kernel_equals_read_pixels(fmt, transfer, rect):
    rng = np.random.default_rng(5)
    with G.Context(20, 16) as ctx:
        d = rng.random((16, 20)).astype(np.float32)
        d[0, :4] = (0.0, 1.0, -0.0, np.float32(0.5))      # ends and a tie of the rounding
        ctx.vis.depth[...] = d
        G.glPixelTransferf(G.GL_DEPTH_SCALE, transfer[0])
        G.glPixelTransferf(G.GL_DEPTH_BIAS, transfer[1])
        x, y, w, h = rect
        D = np.asarray(G.glReadPixels(x, y, w, h, G.GL_DEPTH_COMPONENT, G.GL_FLOAT))
        want = T.depth_texels(D.reshape(h, w), fmt)
        got = T._read_depth(ctx, x, y, w, h, fmt)
        assert got.dtype == np.float32 and got.shape == (h, w, 4)
        assert got.tobytes() == want.tobytes()
        # into a level at an offset: the rest of it kept
        level = rng.random((h + 3, w + 2, 4)).astype(np.float32)
        keep = level.copy()
        T._read_depth(ctx, x, y, w, h, fmt, level, 2, 3)
        keep[3:3 + h, 2:2 + w] = want
        assert level.tobytes() == keep.tobytes()


def test_copy_sub_image_replaces_the_level():
    """glCopyTexSubImage2D of a depth texture: a new level array, the old one untouched."""
    with G.Context(20, 16) as ctx:
        ctx.vis.depth[...] = np.linspace(0, 1, 320, dtype=np.float32).reshape(16, 20)
        G.glBindTexture(G.GL_TEXTURE_2D, 1)
        G.glTexImage2D(G.GL_TEXTURE_2D, 0, G.GL_DEPTH_COMPONENT24, 16, 16, 0,
                       G.GL_DEPTH_COMPONENT, G.GL_FLOAT, np.full(256, 0.5, np.float32))
        tex = ctx.bound_texture(G.GL_TEXTURE_2D)
        old = tex.levels[0]
        before = old.copy()
        G.glCopyTexSubImage2D(G.GL_TEXTURE_2D, 0, 0, 0, 2, 0, 16, 16)
        assert tex.levels[0] is not old and old.tobytes() == before.tobytes()
        D = np.asarray(G.glReadPixels(2, 0, 16, 16, G.GL_DEPTH_COMPONENT, G.GL_FLOAT))
        assert tex.levels[0].tobytes() == T.depth_texels(D.reshape(16, 16),
                                                         G.GL_DEPTH_COMPONENT).tobytes()
        G.glCopyTexSubImage2D(G.GL_TEXTURE_2D, 0, 4, 5, 0, 0, 6, 3)
        assert G.glGetError() == G.GL_NO_ERROR
        part = T.depth_texels(np.asarray(G.glReadPixels(0, 0, 6, 3, G.GL_DEPTH_COMPONENT,
                                                        G.GL_FLOAT)).reshape(3, 6),
                              G.GL_DEPTH_COMPONENT)
        assert tex.levels[0][5:8, 4:10].tobytes() == part.tobytes()


def test_pack_of_one_level_reads_it_without_a_copy():
    base = np.random.default_rng(2).random((8, 16, 4)).astype(np.float32)
    tex = Texture.from_array(base, "RGBA", min_filter="LINEAR")
    texels, levels, p = pack(tex)
    assert np.shares_memory(texels, tex.levels[0])
    assert texels.tobytes() == tex.levels[0].tobytes()
    mip = Texture.from_array(base, "RGBA", mipmaps=True)
    texels, levels, p = pack(mip)
    want = np.concatenate([lev.reshape(-1, 4) for lev in mip.levels])
    assert texels.tobytes() == want.tobytes()
