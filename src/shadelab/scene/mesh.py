"""Triangle meshes with per-vertex and per-face normals, and crease-angle normals.

A :class:`Mesh` is indexed triangles. Quads and polygons are fan-triangulated
on the way in (:func:`triangulate`). Vertex normals can be given, or generated
by :meth:`Mesh.with_normals`: angle-weighted averages of the face normals
around each vertex, where faces that meet at more than the crease angle do not
share a normal. Such a vertex is split in two, so a cylinder's caps and sides
get separate normals along the rim, as the lecture prescribes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..jit import kernel

__all__ = ["Mesh", "triangulate", "face_normals", "vertex_normals", "bad_face_error"]


def bad_face_error(faces, n):
    """The ValueError for the first of ``faces`` (m, 3) naming a vertex outside [0, n),
    raised by every consumer of faces that checks them (clipping, rasterization, the BVH)."""
    row = int(np.flatnonzero(((faces < 0) | (faces >= n)).any(axis=1))[0])
    return ValueError(f"faces: face {row} is {faces[row].tolist()}, but vertex indices must lie "
                      f"in [0, {n})")


def triangulate(polygons) -> np.ndarray:
    """Fan-triangulate polygons given as index sequences, (m, 3) int64.

    ``polygons`` is a (k, n) array (all of one size) or a list of sequences of
    three or more vertex indices. A polygon ``(a, b, c, d)`` becomes
    ``(a, b, c), (a, c, d)``: convex polygons keep their winding.
    """
    if isinstance(polygons, np.ndarray) and polygons.ndim == 2:
        p = polygons.astype(np.int64)
        if p.shape[1] < 3:
            raise ValueError(f"faces: expected at least 3 indices per face, got {p.shape[1]}")
        n = p.shape[1]
        idx = np.arange(1, n - 1)
        return np.stack([np.repeat(p[:, :1], n - 2, 1), p[:, idx], p[:, idx + 1]], -1).reshape(-1, 3)
    out = []
    for i, poly in enumerate(polygons):
        poly = list(poly)
        if len(poly) < 3:
            raise ValueError(f"faces[{i}]: expected at least 3 indices, got {len(poly)}")
        out.extend((poly[0], poly[j], poly[j + 1]) for j in range(1, len(poly) - 1))
    return np.asarray(out, dtype=np.int64).reshape(-1, 3)


def face_normals(vertices: np.ndarray, faces: np.ndarray):
    """Unit face normals (m, 3) and face areas (m,), by the right-hand rule
    (counter-clockwise faces point at the viewer). Zero-area faces get a zero
    normal and zero area."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if len(f) == 0:
        return np.zeros((0, 3)), np.zeros(0)
    c = np.cross(v[f[:, 1]] - v[f[:, 0]], v[f[:, 2]] - v[f[:, 0]])
    length = np.linalg.norm(c, axis=1)
    safe = np.where(length > 0, length, 1.0)
    return c / safe[:, None] * (length > 0)[:, None], 0.5 * length


def _corner_angles(v, f):
    """The interior angle of every face corner, (m, 3)."""
    p = v[f]
    ang = np.empty(f.shape)
    for k in range(3):
        a = p[:, (k + 1) % 3] - p[:, k]
        b = p[:, (k + 2) % 3] - p[:, k]
        na = np.linalg.norm(a, axis=1)
        nb = np.linalg.norm(b, axis=1)
        denom = np.where((na > 0) & (nb > 0), na * nb, 1.0)
        ang[:, k] = np.arccos(np.clip(np.einsum("ij,ij->i", a, b) / denom, -1, 1))
    return ang


def vertex_normals(vertices, faces) -> np.ndarray:
    """Angle-weighted vertex normals (n, 3), unit length (zero where no face has area)."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces, dtype=np.int64)
    fn, _ = face_normals(v, f)
    w = _corner_angles(v, f)
    n = np.zeros_like(v)
    for k in range(3):
        np.add.at(n, f[:, k], fn * w[:, k:k + 1])
    length = np.linalg.norm(n, axis=1)
    return n / np.where(length > 0, length, 1.0)[:, None]


@dataclass
class Mesh:
    """Indexed triangles.

    Attributes
    ----------
    vertices : (n, 3) float64, object space
    faces : (m, 3) int64, counter-clockwise seen from the front
    normals : (n, 3) float64 or None, unit length
        Per-vertex normals; ``None`` until given or generated.
    colors : (n, 3) float64 or None
        Optional per-vertex colours (used where a material asks for them).
    name : str
    source : dict or None
        How the mesh was made, so a scene file can name it instead of listing
        its triangles: ``{"mesh": "uv_sphere", "segments": 8, ...}`` for a
        primitive, ``{"file": path, "part": i}`` for a mesh file. Meshes derived
        from another (``with_normals``, ``transformed``, ``merged``) have none.
    """

    vertices: np.ndarray
    faces: np.ndarray
    normals: np.ndarray | None = None
    colors: np.ndarray | None = None
    name: str = ""
    source: dict | None = None

    def __post_init__(self):
        v = np.asarray(self.vertices, dtype=np.float64)
        if v.ndim != 2 or v.shape[1] != 3:
            raise ValueError(f"{self._label()}vertices: expected shape (n, 3), got {v.shape}")
        if not np.all(np.isfinite(v)):
            bad = int(np.argwhere(~np.isfinite(v))[0, 0])
            raise ValueError(f"{self._label()}vertices[{bad}]: expected finite coordinates, got {v[bad]}")
        f = self.faces
        if not isinstance(f, np.ndarray) or f.ndim != 2 or (f.size and f.shape[1] != 3):
            f = triangulate(f) if len(f) else np.zeros((0, 3), np.int64)
        f = np.asarray(f, dtype=np.int64).reshape(-1, 3)
        if f.size and (f.min() < 0 or f.max() >= len(v)):
            bad = int(np.argwhere((f < 0) | (f >= len(v)))[0, 0])
            raise ValueError(f"{self._label()}faces[{bad}]: index out of range 0..{len(v) - 1}: {f[bad]}")
        self.vertices, self.faces = v, f
        if self.normals is not None:
            n = np.asarray(self.normals, dtype=np.float64)
            if n.shape != v.shape:
                raise ValueError(f"{self._label()}normals: expected shape {v.shape}, got {n.shape}")
            self.normals = _repair_normals(n)
        if self.colors is not None:
            c = np.asarray(self.colors, dtype=np.float64)
            if c.shape != v.shape:
                raise ValueError(f"{self._label()}colors: expected shape {v.shape}, got {c.shape}")
            self.colors = c

    def _label(self):
        return f"mesh {self.name!r}: " if self.name else ""

    @property
    def face_normals(self) -> np.ndarray:
        """Unit face normals, (m, 3); zero for zero-area faces."""
        return face_normals(self.vertices, self.faces)[0]

    @property
    def areas(self) -> np.ndarray:
        return face_normals(self.vertices, self.faces)[1]

    def __len__(self):
        return len(self.faces)

    def copy(self) -> "Mesh":
        return Mesh(self.vertices.copy(), self.faces.copy(),
                    None if self.normals is None else self.normals.copy(),
                    None if self.colors is None else self.colors.copy(), self.name,
                    None if self.source is None else dict(self.source))

    def without_degenerate(self) -> "Mesh":
        """A copy with zero-area faces removed (they cover no pixel anyway)."""
        keep = self.areas > 0
        return Mesh(self.vertices, self.faces[keep], self.normals, self.colors, self.name)

    def with_normals(self, crease_angle: float | None = 180.0) -> "Mesh":
        """A copy with generated vertex normals.

        ``crease_angle`` in degrees: faces whose normals differ by more than it
        do not share a vertex normal (the vertex is split). 180 smooths all
        shared vertices; 0 gives every face its own three vertices (faceted);
        ``None`` keeps existing normals if present.
        """
        if crease_angle is None and self.normals is not None:
            return self.copy()
        crease = 180.0 if crease_angle is None else float(crease_angle)
        if crease >= 180.0:
            return Mesh(self.vertices, self.faces, vertex_normals(self.vertices, self.faces),
                        self.colors, self.name)
        return _split_creases(self, crease)

    def transformed(self, matrix) -> "Mesh":
        """A copy in another frame: vertices by ``matrix`` (4, 4), normals by its inverse transpose."""
        m = np.asarray(matrix, dtype=np.float64)
        v = self.vertices @ m[:3, :3].T + m[:3, 3]
        n = None
        if self.normals is not None:
            n = self.normals @ np.linalg.inv(m[:3, :3])
            n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
        f = self.faces if np.linalg.det(m[:3, :3]) > 0 else self.faces[:, ::-1].copy()
        return Mesh(v, f, n, self.colors, self.name)

    def merged(self, other: "Mesh") -> "Mesh":
        """Both meshes as one (normals and colours kept only if both have them)."""
        n = None if self.normals is None or other.normals is None else np.vstack([self.normals, other.normals])
        c = None if self.colors is None or other.colors is None else np.vstack([self.colors, other.colors])
        return Mesh(np.vstack([self.vertices, other.vertices]),
                    np.vstack([self.faces, other.faces + len(self.vertices)]), n, c, self.name)


def _repair_normals(n):
    """Non-finite or zero-length normals become (0, 0, 0): such a vertex gets
    only ambient and emission light, never NaN (documented behaviour)."""
    n = n.copy()
    bad = ~np.all(np.isfinite(n), axis=1)
    n[bad] = 0.0
    return n


@kernel
def _corner_normals(order, starts, ends, corner_face, fn, w, cos_c, out):
    """For the corners around each vertex, the angle-weighted average of the
    face normals within the crease angle of the corner's own face."""
    for g in range(starts.shape[0]):
        for a in range(starts[g], ends[g]):
            ca = order[a]
            fa = corner_face[ca]
            sx = sy = sz = 0.0
            for b in range(starts[g], ends[g]):
                cb = order[b]
                fb = corner_face[cb]
                if fn[fa, 0] * fn[fb, 0] + fn[fa, 1] * fn[fb, 1] + fn[fa, 2] * fn[fb, 2] >= cos_c:
                    sx += w[cb] * fn[fb, 0]
                    sy += w[cb] * fn[fb, 1]
                    sz += w[cb] * fn[fb, 2]
            ln = np.sqrt(sx * sx + sy * sy + sz * sz)
            if ln > 0:
                out[ca, 0], out[ca, 1], out[ca, 2] = sx / ln, sy / ln, sz / ln
            else:
                out[ca, 0], out[ca, 1], out[ca, 2] = fn[fa, 0], fn[fa, 1], fn[fa, 2]


def _split_creases(mesh: Mesh, crease: float) -> Mesh:
    """Per-corner normals: average of adjacent faces within the crease angle,
    then weld corners with equal position and normal."""
    v, f = mesh.vertices, mesh.faces
    fn, _ = face_normals(v, f)
    w = _corner_angles(v, f)
    m = len(f)
    cos_c = np.cos(np.radians(crease))
    corner_v = f.reshape(-1)
    corner_face = np.repeat(np.arange(m), 3)
    order = np.argsort(corner_v, kind="stable")
    cv = corner_v[order]
    starts = np.flatnonzero(np.r_[True, cv[1:] != cv[:-1]])
    ends = np.r_[starts[1:], len(cv)]
    corner_n = np.zeros((3 * m, 3))
    _corner_normals(order, starts, ends, corner_face, fn, w.reshape(-1), cos_c - 1e-12, corner_n)
    new_index = np.empty(3 * m, np.int64)
    first = np.empty(3 * m, np.int64)
    count = _weld(order, starts, ends, corner_n, new_index, first)
    src = corner_v[first[:count]]
    colors = None if mesh.colors is None else mesh.colors[src]
    return Mesh(v[src], new_index.reshape(-1, 3), corner_n[first[:count]], colors, mesh.name)


@kernel
def _weld(order, starts, ends, corner_n, new_index, first):
    """Give corners of one vertex with the same normal (to 1e-9) one new vertex;
    first[k] is a corner of new vertex k. Returns the number of new vertices."""
    count = 0
    for g in range(starts.shape[0]):
        base = count
        for a in range(starts[g], ends[g]):
            ca = order[a]
            found = -1
            for k in range(base, count):
                cb = first[k]
                if (abs(corner_n[ca, 0] - corner_n[cb, 0]) < 1e-9 and abs(corner_n[ca, 1] - corner_n[cb, 1]) < 1e-9
                        and abs(corner_n[ca, 2] - corner_n[cb, 2]) < 1e-9):
                    found = k
                    break
            if found < 0:
                first[count] = ca
                found = count
                count += 1
            new_index[ca] = found
    return count
