"""shadelab.gl against Mesa's llvmpipe: one GL program, timed on both in the same run.

The raster benchmark's scene (``benchmarks.raster``): 1024x768, a UV sphere
of about 20k, 200k and 2M triangles, lit by a directional light, a point light
with quadratic attenuation and a spotlight (cutoff 30, exponent 20),
shininess 50 (``tests.oracles.mesa.BENCH_LIGHTS``/``BENCH_MATERIAL``);
flat (``GL_FLAT``), smooth (``GL_SMOOTH``) and per-pixel (``GL_PHONG_WIN``;
Mesa runs its GLSL per-pixel program); textured (smooth with a 256x256 mipmapped
texture, ``GL_MODULATE``, ``GL_LINEAR_MIPMAP_LINEAR``; coordinates from the
sphere's longitude and latitude); shadowed (smooth, the sphere over a floor
quad, a two-pass shadow map each frame: depth from the light into a 512x512
corner of the window with polygon offset, ``glCopyTexSubImage2D`` into a
``GL_DEPTH_COMPONENT24`` texture, then the camera's view with ``EYE_LINEAR``
texgen, ``GL_COMPARE_R_TO_TEXTURE`` and LINEAR filtering). The mesh goes into a display list
built from vertex arrays (``glDrawElements``); each frame is ``glClear``,
``glCallList``, ``glFinish``. llvmpipe runs with LP_NUM_THREADS=2 in a worker
process; shadelab.gl in this one (Numba threads as configured, 2 on the
reference machine). Both are warm when timed; the two are timed in
alternating rounds and each side's best round counts, so that load from other
processes on a shared machine hits both alike. Also prints how many pixels of
the two last frames agree within 1/255.

Numba's threads use its ``workqueue`` layer unless ``NUMBA_THREADING_LAYER``
says otherwise: the OpenMP layer's threads spin between parallel regions,
which on a shared 2-core machine made frames 3-5x slower and erratic (a
frame has a few dozen short parallel regions).

``--under-load`` measures the table again with one busy process per core.

A line-heavy row follows the table: the edges of a sphere (about 200k,
``--wire-edges``) as lit, smooth ``GL_LINES`` from a display list.

The pixel row: each frame is ``glClear``, ``glRasterPos2i``, ``glDrawPixels`` of a
1024x768 RGBA ``GL_UNSIGNED_BYTE`` image (the whole window), ``glFinish``, timed the
same way (``--pixel-frames``; 0 leaves the row out).

Run: python -m benchmarks.gl [--frames N] [--rounds R] [--sizes ...] [--wire-edges E]
     [--pixel-frames F] [--under-load]
"""

from __future__ import annotations

import os

os.environ.setdefault("NUMBA_THREADING_LAYER", "workqueue")   # before Numba is imported

import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

import shadelab.gl as G  # noqa: E402
from shadelab.scene.primitives import sphere_with_triangles  # noqa: E402
from benchmarks.load import cpu_load, load_average  # noqa: E402
from tests.oracles import mesa  # noqa: E402

W, H = 1024, 768
SHADE = {"flat": "GL_FLAT", "smooth": "GL_SMOOTH", "perpixel": "GL_PHONG_WIN",
         "wire": "GL_SMOOTH",        # wire: the mesh's edges as lit GL_LINES
         "textured": "GL_SMOOTH",    # smooth, a mipmapped texture (MODULATE, trilinear)
         "shadowed": "GL_SMOOTH"}    # smooth over a floor, a two-pass shadow map
TEX_SIZE = 256
SHADOW_SIZE = 512
LIGHT_EYE = (2.0, 4.0, 1.0)          # the shadow map's light, in the sphere's frame


def sphere_uv(pos):
    """(n, 2) float32 texture coordinates from a sphere's positions: longitude, latitude."""
    u = np.arctan2(pos[:, 0], pos[:, 2]) / (2 * np.pi) + 0.5
    v = np.arccos(np.clip(pos[:, 1] / np.linalg.norm(pos, axis=1), -1, 1)) / np.pi
    return np.ascontiguousarray(np.stack([u, v], axis=1), np.float32)


def texture_image():
    """(TEX_SIZE, TEX_SIZE, 3) uint8: an 8 x 8 checker over a colour gradient."""
    i, j = np.indices((TEX_SIZE, TEX_SIZE))
    check = ((i // 32 + j // 32) % 2).astype(np.float32)
    img = np.empty((TEX_SIZE, TEX_SIZE, 3), np.uint8)
    img[..., 0] = 80 + 175 * check
    img[..., 1] = (j * 255) // (TEX_SIZE - 1)
    img[..., 2] = 255 - (i * 255) // (TEX_SIZE - 1)
    return img


def setup(gl, pos, nrm, idx, shading):
    """The scene's state and a display list of the mesh; returns the list name."""
    gl.glViewport(0, 0, W, H)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    gl.gluPerspective(45.0, W / H, 0.1, 100.0)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()
    gl.glEnable(gl.GL_LIGHTING)
    for i, L in enumerate(mesa.BENCH_LIGHTS):
        light = gl.GL_LIGHT0 + i
        gl.glEnable(light)
        for key, pname in (("ambient", gl.GL_AMBIENT), ("diffuse", gl.GL_DIFFUSE),
                           ("specular", gl.GL_SPECULAR), ("position", gl.GL_POSITION),
                           ("spot_direction", gl.GL_SPOT_DIRECTION)):
            if key in L:
                gl.glLightfv(light, pname, L[key])
        for key, pname in (("cutoff", gl.GL_SPOT_CUTOFF), ("exponent", gl.GL_SPOT_EXPONENT),
                           ("constant", gl.GL_CONSTANT_ATTENUATION),
                           ("linear", gl.GL_LINEAR_ATTENUATION),
                           ("quadratic", gl.GL_QUADRATIC_ATTENUATION)):
            if key in L:
                gl.glLightf(light, pname, L[key])
    M = mesa.BENCH_MATERIAL
    for key, pname in (("ambient", gl.GL_AMBIENT), ("diffuse", gl.GL_DIFFUSE),
                       ("specular", gl.GL_SPECULAR)):
        gl.glMaterialfv(gl.GL_FRONT_AND_BACK, pname, M[key])
    gl.glMaterialf(gl.GL_FRONT_AND_BACK, gl.GL_SHININESS, M["shininess"])
    gl.glTranslatef(0.0, 0.0, -3.0)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glEnable(gl.GL_NORMALIZE)
    gl.glShadeModel(getattr(gl, SHADE[shading]))
    gl.glClearColor(0.0, 0.0, 0.0, 1.0)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_NORMAL_ARRAY)
    gl.glVertexPointer(3, gl.GL_FLOAT, 0, pos)
    gl.glNormalPointer(gl.GL_FLOAT, 0, nrm)
    if shading == "textured":
        gl.glEnableClientState(gl.GL_TEXTURE_COORD_ARRAY)
        gl.glTexCoordPointer(2, gl.GL_FLOAT, 0, sphere_uv(pos))
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    mode = gl.GL_LINES if shading == "wire" else gl.GL_TRIANGLES
    gl.glDrawElements(mode, len(idx), gl.GL_UNSIGNED_INT, idx)
    if shading == "shadowed":                       # the floor the sphere's shadow falls on
        gl.glBegin(gl.GL_QUADS)
        gl.glNormal3f(0.0, 1.0, 0.0)
        for x, z in ((-3.0, 3.0), (3.0, 3.0), (3.0, -3.0), (-3.0, -3.0)):
            gl.glVertex3f(x, -1.2, z)
        gl.glEnd()
    gl.glEndList()
    gl.glDisableClientState(gl.GL_VERTEX_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    if shading == "textured":
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.gluBuild2DMipmaps(gl.GL_TEXTURE_2D, gl.GL_RGB, TEX_SIZE, TEX_SIZE, gl.GL_RGB,
                             gl.GL_UNSIGNED_BYTE, texture_image())
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR_MIPMAP_LINEAR)
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
        gl.glEnable(gl.GL_TEXTURE_2D)
    if shading == "shadowed":
        tex = gl.glGenTextures(1)
        gl.glBindTexture(gl.GL_TEXTURE_2D, tex)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_DEPTH_COMPONENT24, SHADOW_SIZE, SHADOW_SIZE, 0,
                        gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT, None)
        for pname, value in ((gl.GL_TEXTURE_MIN_FILTER, gl.GL_LINEAR),
                             (gl.GL_TEXTURE_MAG_FILTER, gl.GL_LINEAR),
                             (gl.GL_TEXTURE_WRAP_S, gl.GL_CLAMP_TO_EDGE),
                             (gl.GL_TEXTURE_WRAP_T, gl.GL_CLAMP_TO_EDGE),
                             (gl.GL_TEXTURE_COMPARE_MODE, gl.GL_COMPARE_R_TO_TEXTURE),
                             (gl.GL_TEXTURE_COMPARE_FUNC, gl.GL_LEQUAL),
                             (gl.GL_DEPTH_TEXTURE_MODE, gl.GL_LUMINANCE)):
            gl.glTexParameteri(gl.GL_TEXTURE_2D, pname, value)
        gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_MODULATE)
    return lst


def _light_view(gl):
    gl.gluPerspective(50.0, 1.0, 2.0, 10.0)
    gl.gluLookAt(*LIGHT_EYE, 0.0, -0.5, 0.0, 0.0, 1.0, 0.0)


def shadow_frame(gl, lst):
    """One frame of the shadow map: the depth from the light (a SHADOW_SIZE square of the
    window, polygon offset against self-shadowing) copied into the bound depth texture,
    then the camera's view with EYE_LINEAR texgen and the light's bias x projection x view
    in the texture matrix (GL_COMPARE_R_TO_TEXTURE, LINEAR: percentage closer)."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glDisable(gl.GL_TEXTURE_2D)
    gl.glViewport(0, 0, SHADOW_SIZE, SHADOW_SIZE)
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    _light_view(gl)
    gl.glColorMask(gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE, gl.GL_FALSE)
    gl.glEnable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glPolygonOffset(2.0, 4.0)
    gl.glCallList(lst)
    gl.glDisable(gl.GL_POLYGON_OFFSET_FILL)
    gl.glColorMask(gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE, gl.GL_TRUE)
    gl.glCopyTexSubImage2D(gl.GL_TEXTURE_2D, 0, 0, 0, 0, 0, SHADOW_SIZE, SHADOW_SIZE)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPopMatrix()
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glViewport(0, 0, W, H)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glPushMatrix()
    gl.glLoadIdentity()
    gl.gluLookAt(0.0, 1.5, 3.5, 0.0, -0.4, 0.0, 0.0, 1.0, 0.0)
    for c, plane in ((gl.GL_S, (1, 0, 0, 0)), (gl.GL_T, (0, 1, 0, 0)), (gl.GL_R, (0, 0, 1, 0)),
                     (gl.GL_Q, (0, 0, 0, 1))):       # world coordinates: given under the view
        gl.glTexGeni(c, gl.GL_TEXTURE_GEN_MODE, gl.GL_EYE_LINEAR)
        gl.glTexGenfv(c, gl.GL_EYE_PLANE, plane)
    for cap in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R,
                gl.GL_TEXTURE_GEN_Q, gl.GL_TEXTURE_2D):
        gl.glEnable(cap)
    gl.glMatrixMode(gl.GL_TEXTURE)
    gl.glLoadIdentity()
    gl.glTranslatef(0.5, 0.5, 0.5)
    gl.glScalef(0.5, 0.5, 0.5)
    _light_view(gl)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glCallList(lst)
    for cap in (gl.GL_TEXTURE_GEN_S, gl.GL_TEXTURE_GEN_T, gl.GL_TEXTURE_GEN_R,
                gl.GL_TEXTURE_GEN_Q):
        gl.glDisable(cap)
    gl.glPopMatrix()
    gl.glFinish()


def frame(gl, lst, shading=None):
    if shading == "shadowed":
        shadow_frame(gl, lst)
        return
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glCallList(lst)
    gl.glFinish()


def timed_frames(gl, lst, frames, shading=None):
    """Seconds per frame over ``frames`` frames."""
    t0 = time.perf_counter()
    for _ in range(frames):
        frame(gl, lst, shading)
    return (time.perf_counter() - t0) / frames


def _mesa_setup(gl, state, pos, nrm, idx, shading):
    state["list"] = setup(gl, pos, nrm, idx, shading)
    state["shading"] = shading
    frame(gl, state["list"], shading)


def _mesa_time(gl, state, frames):
    return timed_frames(gl, state["list"], frames, state["shading"])


def _strings(gl):
    return gl.glGetString(gl.GL_VERSION).decode(), gl.glGetString(gl.GL_RENDERER).decode()


def read(gl):
    img = np.asarray(gl.glReadPixels(0, 0, W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, outputType=None))
    return np.frombuffer(img.tobytes(), np.uint8).reshape(H, W, 4).copy()


def run_cell(pos, nrm, idx, shading, frames, rounds):
    """Both renderers set up, then ``rounds`` alternating rounds of ``frames`` frames
    each; the best round of each side counts (the machine may be shared)."""
    with G.Context(W, H), mesa.Session(W, H, threads=2) as m:
        lst = setup(G, pos, nrm, idx, shading)
        frame(G, lst, shading)
        frame(G, lst, shading)              # warm: kernels compiled
        m.call(_mesa_setup, pos, nrm, idx, shading, timeout=1200)
        ours, theirs = [], []
        for _ in range(rounds):
            ours.append(timed_frames(G, lst, frames, shading))
            theirs.append(m.call(_mesa_time, frames, timeout=1200))
        a = read(G)
        b = m.read()
    return 1.0 / min(ours), 1.0 / min(theirs), a, b


def mesh_edges(faces):
    """The unique edges (k, 2) of triangles (m, 3), as GL_LINES indices."""
    e = np.sort(np.concatenate([faces[:, (0, 1)], faces[:, (1, 2)], faces[:, (2, 0)]]), axis=1)
    return np.unique(e, axis=0)


def run_wire(edges, frames, rounds, label):
    """The line-heavy row: a lit wire frame of about ``edges`` edges (a sphere's)."""
    mesh = sphere_with_triangles(int(edges / 1.5))
    pos = np.ascontiguousarray(mesh.vertices, np.float32)
    nrm = np.ascontiguousarray(mesh.normals, np.float32)
    e = mesh_edges(np.asarray(mesh.faces, np.int64))
    idx = np.ascontiguousarray(e, np.uint32).reshape(-1)
    fps, ref_fps, a, b = run_cell(pos, nrm, idx, "wire", frames, rounds)
    same = np.mean(np.abs(a.astype(int) - b.astype(int)).max(axis=2) <= 1)
    print(f"{len(e):>10} {'wire':>8} {fps:>16.1f} {ref_fps:>13.1f} {fps / ref_fps:>6.2f} "
          f"{same:>12.4%}   ({label}: edges as lit GL_LINES)", flush=True)
    return (len(e), "wire", fps, ref_fps, fps / ref_fps, same)


def pixel_image():
    """(768, 1024, 4) uint8: a gradient with a pattern, alpha 255."""
    i, j = np.indices((H, W))
    img = np.empty((H, W, 4), np.uint8)
    img[..., 0], img[..., 1] = (j * 255) // (W - 1), (i * 255) // (H - 1)
    img[..., 2], img[..., 3] = ((i ^ j) & 0xFF), 255
    return img


def pixel_frame(gl, img):
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glRasterPos2i(-1, -1)                 # identity matrices: the window's corner
    gl.glDrawPixels(W, H, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, img)
    gl.glFinish()


def pixel_frames(gl, img, frames):
    t0 = time.perf_counter()
    for _ in range(frames):
        pixel_frame(gl, img)
    return (time.perf_counter() - t0) / frames


def _mesa_pixel_setup(gl, state, img):
    state["img"] = img
    pixel_frame(gl, img)


def _mesa_pixel_time(gl, state, frames):
    return pixel_frames(gl, state["img"], frames)


def run_pixels(frames, rounds, label):
    """The pixel row: glDrawPixels of the whole 1024x768 window each frame."""
    img = pixel_image()
    with G.Context(W, H), mesa.Session(W, H, threads=2) as m:
        pixel_frame(G, img)
        m.call(_mesa_pixel_setup, img, timeout=1200)
        ours, theirs = [], []
        for _ in range(rounds):
            ours.append(pixel_frames(G, img, frames))
            theirs.append(m.call(_mesa_pixel_time, frames, timeout=1200))
        a, b = read(G), m.read()
    fps, ref_fps = 1.0 / min(ours), 1.0 / min(theirs)
    same = np.mean(np.abs(a.astype(int) - b.astype(int)).max(axis=2) == 0)
    print(f"\n{label}: glDrawPixels {W}x{H} RGBA8 each frame")
    print(f"{'shadelab.gl fps':>16} {'llvmpipe fps':>13} {'ratio':>6} {'px identical':>13}")
    print(f"{fps:>16.1f} {ref_fps:>13.1f} {fps / ref_fps:>6.2f} {same:>13.4%}", flush=True)
    return ("drawpixels", fps, ref_fps, fps / ref_fps, same)


def run_table(sizes, shadings, frames, rounds, label):
    import numba
    info = mesa.call(_strings, threads=2)
    rows = []
    print(f"\n{label}")
    print(f"{'triangles':>10} {'shading':>8} {'shadelab.gl fps':>16} {'llvmpipe fps':>13} "
          f"{'ratio':>6} {'px within 1':>12}")
    for n in sizes:
        mesh = sphere_with_triangles(n)
        pos = np.ascontiguousarray(mesh.vertices, np.float32)
        nrm = np.ascontiguousarray(mesh.normals, np.float32)
        idx = np.ascontiguousarray(mesh.faces, np.uint32).reshape(-1)
        f = max(1, frames if n < 1_000_000 else frames // 2)
        for shading in shadings:
            fps, ref_fps, a, b = run_cell(pos, nrm, idx, shading, f, rounds)
            d = np.abs(a.astype(int) - b.astype(int)).max(axis=2)
            same = np.mean(d <= 1)
            rows.append((len(mesh.faces), shading, fps, ref_fps, fps / ref_fps, same))
            print(f"{len(mesh.faces):>10} {shading:>8} {fps:>16.1f} {ref_fps:>13.1f} "
                  f"{fps / ref_fps:>6.2f} {same:>12.4%}", flush=True)
    print(f"reference: {info[1]}, {info[0]}, LP_NUM_THREADS=2; shadelab.gl with "
          f"{numba.get_num_threads()} Numba threads ({numba.threading_layer()} layer); {W}x{H}; "
          f"load average {load_average()} at the end")
    print(f"target: ratio >= 1.5 in every cell; met in {sum(r[4] >= 1.5 for r in rows)}/{len(rows)}")
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=4, help="frames per timed round")
    ap.add_argument("--rounds", type=int, default=5, help="alternating rounds per cell")
    ap.add_argument("--sizes", type=int, nargs="*", default=[20_000, 200_000, 2_000_000])
    ap.add_argument("--shadings", nargs="*", choices=sorted(SHADE.keys() - {"wire"}),
                    default=["flat", "smooth", "perpixel", "textured", "shadowed"])
    ap.add_argument("--wire-edges", type=int, default=200_000,
                    help="edges of the wire-frame row (0: none)")
    ap.add_argument("--under-load", action="store_true",
                    help="measure the table again with one busy process per core")
    ap.add_argument("--pixel-frames", type=int, default=8,
                    help="frames per timed round of the pixel row (0: no pixel row)")
    args = ap.parse_args(argv)
    reason = mesa.unavailable_reason()
    if reason:
        raise SystemExit(f"Mesa is not available: {reason}")
    rows = run_table(args.sizes, args.shadings, args.frames, args.rounds,
                     "quiet (as the machine is)")
    if args.wire_edges:
        rows.append(run_wire(args.wire_edges, args.frames, args.rounds, "quiet"))


    if args.pixel_frames:
        rows.append(run_pixels(args.pixel_frames, args.rounds, "quiet (as the machine is)"))
    if args.under_load:
        with cpu_load() as n:
            rows += run_table(args.sizes, args.shadings, args.frames, args.rounds,
                              f"under load ({n} busy processes)")
            if args.wire_edges:
                rows.append(run_wire(args.wire_edges, args.frames, args.rounds, "under load"))


            if args.pixel_frames:
                rows.append(run_pixels(args.pixel_frames, args.rounds,
                                       f"under load ({n} busy processes)"))
    return rows


if __name__ == "__main__":
    main()
