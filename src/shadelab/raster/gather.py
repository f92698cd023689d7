"""A scene's objects as one triangle list in world space: what every raster path draws.

Kept apart from ``scene.py`` (the kernels' front end) so that the NumPy path
(``numpy_path.py``) gathers a scene without importing the pipeline's kernels.
"""

from __future__ import annotations

import numpy as np

from ..budget import LIMITS
from ..scene.scene import Scene

__all__ = ["SceneGeometry", "check_frame", "gather"]


def check_frame(width: int, height: int, shading: str, flat_mode: str,
                cull: str) -> tuple[int, int]:
    """The arguments every raster path of ``render`` takes, checked (ValueError naming the
    bad one); returns (width, height) as ints."""
    width, height = int(width), int(height)
    if width < 1 or height < 1:
        raise ValueError(f"size: expected positive width and height, got {width}x{height}")
    if width * height > LIMITS["pixels"]:
        raise ValueError(f"size: {width}x{height} is {width * height} pixels, over the budget of "
                         f"{LIMITS['pixels']} (shadelab.raster.pipeline.MAX_PIXELS)")
    shadings, flat_modes, culls = ("flat", "gouraud", "phong"), ("centroid", "provoking"), \
        ("back", "front", "none")
    if shading not in shadings:
        raise ValueError(f"shading: expected one of {list(shadings)}, got {shading!r}")
    if flat_mode not in flat_modes:
        raise ValueError(f"flat_mode: expected one of {flat_modes}, got {flat_mode!r}")
    if cull not in culls:
        raise ValueError(f"cull: expected one of {list(culls)}, got {cull!r}")
    return width, height


class SceneGeometry:
    """All objects of a scene as one triangle list in world space.

    vertices, normals : (n, 3) float64; faces : (m, 3) int64; fmat : (m,) int32
    object (= material row) of each face; vmat : (n,) int32 that of each vertex
    (objects share no vertices); colors : (n, 3) float32 or None; uv : (n, 2)
    float64 or None (zeros for the meshes without texture coordinates).
    """

    def __init__(self, vertices: np.ndarray, normals: np.ndarray, faces: np.ndarray,
                 fmat: np.ndarray, vmat: np.ndarray, colors: np.ndarray | None = None,
                 uv: np.ndarray | None = None) -> None:
        self.vertices, self.normals, self.faces, self.fmat, self.vmat, self.colors = (
            vertices, normals, faces, fmat, vmat, colors)
        self.uv = uv


_world_cache: dict = {}


def _world_mesh(obj):
    key = (id(obj.mesh), obj.transform.tobytes(), obj.crease_angle)
    hit = _world_cache.get(id(obj))
    if hit is not None and hit[0] == key and hit[1] is obj.mesh:
        return hit[2]
    mesh = obj.world_mesh()
    if len(_world_cache) > 256:
        _world_cache.clear()
    _world_cache[id(obj)] = (key, obj.mesh, mesh)
    return mesh


def gather(scene: Scene) -> SceneGeometry:
    """Concatenate the scene's objects (world space, with normals)."""
    meshes = [_world_mesh(o) for o in scene.objects]
    if len(meshes) == 1:
        m = meshes[0]
        return SceneGeometry(m.vertices, m.normals, m.faces, np.zeros(len(m.faces), np.int32),
                             np.zeros(len(m.vertices), np.int32),
                             None if m.colors is None else m.colors.astype(np.float32), m.uv)
    if not meshes:
        z = np.zeros((0, 3))
        return SceneGeometry(z, z, np.zeros((0, 3), np.int64), np.zeros(0, np.int32),
                             np.zeros(0, np.int32))
    offsets = np.cumsum([0] + [len(m.vertices) for m in meshes])
    faces = np.vstack([m.faces + o for m, o in zip(meshes, offsets)])
    fmat = np.concatenate([np.full(len(m.faces), i, np.int32) for i, m in enumerate(meshes)])
    vmat = np.repeat(np.arange(len(meshes), dtype=np.int32), [len(m.vertices) for m in meshes])
    colors = None
    if any(m.colors is not None for m in meshes):
        colors = np.vstack([m.colors if m.colors is not None else np.ones((len(m.vertices), 3))
                            for m in meshes]).astype(np.float32)
    uv = None
    if any(m.uv is not None for m in meshes):
        uv = np.vstack([m.uv if m.uv is not None else np.zeros((len(m.vertices), 2))
                        for m in meshes])
    return SceneGeometry(np.vstack([m.vertices for m in meshes]),
                         np.vstack([m.normals for m in meshes]), faces, fmat, vmat, colors, uv)
