"""Scene -> the flat arrays the ray-tracing kernels read.

Everything is in world space. Lights and materials go through
``shadelab.lighting.packing`` (the one illumination model's layouts); this
module adds what the ray tracer alone needs:

``prims`` : (K, PRIM_WIDTH) float64, the analytic shapes
    ``P_TYPE`` (sphere, infinite plane, rectangle, disc); ``P_C`` centre or
    point; ``P_N`` unit normal; ``P_U``, ``P_V`` half-edge vectors of a
    rectangle; ``P_R`` radius; ``P_CU``, ``P_CV`` checker axes divided by the
    square size; ``P_CHECKER`` 1 for a checker; ``P_MAT``/``P_MAT_BACK`` and
    ``P_MAT_ODD``/``P_MAT_ODD_BACK`` material rows; ``P_LIGHT`` the area light
    this shape shows (-1 for none); ``P_SHADOW`` 1 if it casts shadows.
``rt_materials`` : (M, RT_WIDTH) float64, the ray tracer's view of each material
    ``R_REFL`` mirror weight RGB; ``R_TRANS`` transmitted weight RGB;
    ``R_IOR``; ``R_FRESNEL`` (0 none, 1 Schlick on ``R_REFL``, 2 dielectric);
    ``R_BEND`` 1 to refract by Snell's law, 0 to pass straight through
    (dissolve); ``R_LOCAL`` weight of the local model (``d`` for dissolve);
    ``R_CONST`` 1 for MTL ``illum 0`` (the diffuse colour, unlit); ``R_ANY``
    1 if the material spawns secondary rays at all; ``R_CM`` the colour-material
    mode (``packing.CM_*``: which reflectance the vertex colours replace);
    ``R_TEX`` the row of its ``map_Kd`` in the packed maps (-1: none); ``R_BUMP``
    that of its bump map (-1: none), ``R_BUMP_KIND`` 1 a height map (``map_bump``),
    2 a normal map (``map_normal``), ``R_BUMP_SCALE`` the height scale;
    ``R_MAP_KS``, ``R_MAP_NS``, ``R_MAP_KE``, ``R_MAP_D`` the rows of those maps (-1:
    none; ``texture.surface`` says what each does), ``R_D_ALPHA`` 1 if the ``map_d``
    has an alpha channel (else its luminance is the opacity), ``R_SURFACE`` 1 if
    any of the four is there.
``tex_texels, tex_levels, tex_params`` : the maps, ``texture.image.pack_many``.
``tri_corners`` : (T, 30) float32 per triangle: corner normals [0:9], corner
    colours [9:18], corner texture coordinates [18:24] and the tangents
    ``dP/ds`` [24:27] and ``dP/dt`` [27:30] (``texture.bump.face_tangents``);
    (T, 18) when no material has maps (the kernel reads [18:30] only for those).
    Analytic shapes: a sphere's (s, t) is the longitude and latitude of its
    world-space normal (``Sphere.uv_at``), a plane's as ``Plane.uv_at`` along its
    world axes (``P_U``, ``P_V`` hold the unit axes of an infinite plane).
``area`` : (A, AREA_WIDTH) float64, area lights
    ``A_TYPE`` (rectangle, disc, sphere); ``A_C`` centre; ``A_U``, ``A_V``
    half-edge vectors or, for a disc, unit axes in its plane; ``A_R`` radius;
    ``A_ROW`` first of its rows in the packed lights; ``A_GU``, ``A_GV`` the
    stratification grid; ``A_EMIT`` the colour its surface shows.

MTL ``illum`` (``Material.illum``), as the MTL format defines it:

====  =====================================================  ===================================
illum  MTL meaning                                            here
====  =====================================================  ===================================
0      colour on, ambient off                                 the diffuse colour ``Kd``, unlit
1      colour on, ambient on                                  ambient + diffuse, no highlight
2      highlight on                                           the full local model
3      reflection on, ray trace on                            + mirror ray weighted ``Kr``
4      glass on, reflection ray trace on                      + ``Kr`` mirror, + see-through ray
                                                              weighted ``Tf`` (or ``1 - d``), unbent
5      Fresnel reflection, ray trace on                       + mirror ray weighted Schlick(``Kr``)
6      refraction on, reflection ray trace on                 + ``Kr`` mirror, + ``Tf`` refracted
                                                              by Snell's law with ``Ni``
7      refraction and Fresnel reflection, ray trace on        as 6 with the dielectric Fresnel
                                                              split between the two rays
8, 10  reflection map, ray trace off / shadow matte           as 2 (no maps here)
9      glass on, ray trace off                                as 4 without the mirror ray
None   not from an MTL file                                   from the fields: ``reflectance``,
                                                              ``transmission`` (refracted by
                                                              ``ior``), ``fresnel``
====  =====================================================  ===================================

``Kr`` is ``Material.reflectance``, or ``Material.specular`` (MTL ``Ks``,
which the MTL formulas put in front of the reflected ray) when the
reflectance is zero; ``Tf`` is ``Material.transmission``.
"""

from __future__ import annotations

import math
import time
from typing import TYPE_CHECKING

import numpy as np

from ..budget import check
from ..lighting import packing
from ..lighting.packing import CM_MODES, LIGHT_WIDTH, POINT, light_row, pack_lights
from ..scene.lights import AmbientLight
from ..scene.shapes import DiscLight, Plane, RectLight, Sphere, SphereLight, sample_grid
from ..texture.bump import face_tangents
from ..texture.surface import SURFACE_MAPS, has_alpha
from ..texture.image import pack_many
from .bvh import build_bvh

if TYPE_CHECKING:                 # for the annotations only
    from ..scene.material import Material
    from ..scene.scene import Scene


__all__ = [
    "AREA_WIDTH",
    "A_C",
    "A_DISC",
    "A_EMIT",
    "A_GU",
    "A_GV",
    "A_R",
    "A_RECT",
    "A_ROW",
    "A_SPHERE",
    "A_TYPE",
    "A_U",
    "A_V",
    "CUT_OUT",
    "FRESNEL_DIELECTRIC",
    "FRESNEL_NONE",
    "FRESNEL_SCHLICK",
    "PRIM_WIDTH",
    "P_C",
    "P_CHECKER",
    "P_CU",
    "P_CV",
    "P_LIGHT",
    "P_MAT",
    "P_MAT_BACK",
    "P_MAT_ODD",
    "P_MAT_ODD_BACK",
    "P_N",
    "P_R",
    "P_SHADOW",
    "P_TYPE",
    "P_U",
    "P_V",
    "RT_WIDTH",
    "R_ANY",
    "R_BEND",
    "R_BUMP",
    "R_BUMP_KIND",
    "R_BUMP_SCALE",
    "R_CM",
    "R_CONST",
    "R_FRESNEL",
    "R_IOR",
    "R_LOCAL",
    "R_REFL",
    "R_MAP_D",
    "R_MAP_KE",
    "R_MAP_KS",
    "R_MAP_NS",
    "R_D_ALPHA",
    "R_SURFACE",
    "R_TEX",
    "R_TRANS",
    "T_DISC",
    "T_PLANE",
    "T_RECT",
    "T_SPHERE",
    "CompiledScene",
    "global_ambient",
    "rt_material",
]

# primitive types and columns
T_SPHERE, T_PLANE, T_RECT, T_DISC = 0, 1, 2, 3
(P_TYPE, P_C, P_N, P_U, P_V, P_R, P_CU, P_CV, P_CHECKER, P_MAT, P_MAT_BACK, P_MAT_ODD,
 P_MAT_ODD_BACK, P_LIGHT, P_SHADOW) = (0, 1, 4, 7, 10, 13, 14, 17, 20, 21, 22, 23, 24, 25, 26)
PRIM_WIDTH = 27
# ray-tracer material columns
R_REFL, R_TRANS, R_IOR, R_FRESNEL, R_BEND, R_LOCAL, R_CONST, R_ANY, R_CM = (
    0, 3, 6, 7, 8, 9, 10, 11, 12)
R_TEX, R_BUMP, R_BUMP_KIND, R_BUMP_SCALE = 13, 14, 15, 16
R_MAP_KS, R_MAP_NS, R_MAP_KE, R_MAP_D, R_D_ALPHA, R_SURFACE = 17, 18, 19, 20, 21, 22
RT_WIDTH = 23
CUT_OUT = -1.0
"""``tri_trans`` of a triangle whose material has a ``map_d``: the shadow feeler
looks its opacity up (``kernels.transmittance``)."""
FRESNEL_NONE, FRESNEL_SCHLICK, FRESNEL_DIELECTRIC = 0, 1, 2
# area lights
A_RECT, A_DISC, A_SPHERE = 0, 1, 2
A_TYPE, A_C, A_U, A_V, A_R, A_ROW, A_GU, A_GV, A_EMIT = 0, 1, 4, 7, 10, 11, 12, 13, 14
AREA_WIDTH = 17


def rt_material(m: Material) -> tuple[np.ndarray, np.ndarray]:
    """(lighting row, ray-tracer row) of one material, following the MTL
    ``illum`` table in the module docstring."""
    light = packing.material_row(m)
    rt = np.zeros(RT_WIDTH)
    R = np.asarray(m.reflectance, dtype=np.float64)
    T = np.asarray(m.transmission, dtype=np.float64)
    kr = R if R.any() else np.asarray(m.specular, dtype=np.float64)
    tf = T if T.any() else np.full(3, 1.0 - m.alpha)
    rt[R_IOR] = m.ior
    rt[R_LOCAL] = 1.0
    illum = m.illum
    refl = np.zeros(3)
    trans = np.zeros(3)
    bend, fresnel = 0.0, FRESNEL_NONE
    if illum is None:
        refl, trans = R, T
        bend = 1.0
        if not T.any() and m.alpha < 1.0:          # dissolve: see straight through
            trans, bend, rt[R_LOCAL] = tf, 0.0, m.alpha
        if m.fresnel:
            fresnel = FRESNEL_DIELECTRIC if trans.any() and bend else FRESNEL_SCHLICK
    elif illum == 0:
        rt[R_CONST] = 1.0
    elif illum == 1:
        light[packing.M_SPE:packing.M_SPE + 3] = 0.0
    elif illum in (2, 8, 10):
        pass
    elif illum in (3, 5):
        refl = kr
        fresnel = FRESNEL_SCHLICK if illum == 5 else FRESNEL_NONE
    elif illum in (4, 9):
        refl = kr if illum == 4 else np.zeros(3)
        trans = tf
        if not T.any():
            rt[R_LOCAL] = m.alpha
    elif illum in (6, 7):
        refl, trans, bend = kr, tf, 1.0
        fresnel = FRESNEL_DIELECTRIC if illum == 7 else FRESNEL_NONE
    else:
        raise ValueError(f"material {m.name!r}: illum {illum} is not an MTL illumination model (0..10)")
    rt[R_REFL:R_REFL + 3] = refl
    rt[R_TRANS:R_TRANS + 3] = trans
    rt[R_BEND] = bend
    rt[R_FRESNEL] = fresnel
    rt[R_ANY] = float(bool(np.any(refl > 0) or np.any(trans > 0)))
    rt[R_CM] = CM_MODES[m.color_material]
    rt[R_TEX] = rt[R_BUMP] = -1.0
    rt[R_MAP_KS:R_MAP_D + 1] = -1.0
    rt[R_BUMP_SCALE] = m.bump_scale
    return light, rt


def _is_similarity(a):
    """Uniform scale s of a 3x3 rotation-and-scale matrix, or None."""
    g = a.T @ a
    s2 = g[0, 0]
    if s2 <= 0 or not np.allclose(g, s2 * np.identity(3), rtol=1e-9, atol=1e-12 * s2):
        return None
    return math.sqrt(s2)


class CompiledScene:
    """The arrays of one scene for the kernels (see the module docstring)."""

    def __init__(self, scene: Scene, bvh_max_leaf: int = 8) -> None:
        t_start = time.perf_counter()
        self.scene = scene
        mats, self._mat_index = [], {}

        def mid(m):
            if m is None:
                return -1
            key = id(m)
            if key not in self._mat_index:
                self._mat_index[key] = len(mats)
                mats.append(m)
            return self._mat_index[key]

        prims = []
        verts, faces, norms, cols, uvs, tri_mat = [], [], [], [], [], []
        nverts = 0
        for obj in scene.objects:
            front = mid(obj.material)
            back = mid(obj.back_material) if obj.back_material is not None else front
            shape = obj.mesh
            M = obj.transform
            A, t = M[:3, :3], M[:3, 3]
            row = None
            if isinstance(shape, Sphere):
                s = _is_similarity(A)
                if s is not None:
                    row = np.zeros(PRIM_WIDTH)
                    row[P_TYPE] = T_SPHERE
                    row[P_C:P_C + 3] = A @ np.asarray(shape.center) + t
                    row[P_R] = shape.radius * s
            elif isinstance(shape, Plane):
                row = self._plane_row(shape, A, t, mid)
            if row is not None:
                row[P_MAT], row[P_MAT_BACK] = front, back
                if row[P_CHECKER] == 0:
                    row[P_MAT_ODD], row[P_MAT_ODD_BACK] = front, back
                row[P_LIGHT], row[P_SHADOW] = -1, 1
                prims.append(row)
                continue
            mesh = obj.world_mesh()
            if len(mesh.faces) == 0:
                continue
            verts.append(mesh.vertices)
            norms.append(mesh.normals)
            cols.append(mesh.colors if mesh.colors is not None else np.ones_like(mesh.vertices))
            uvs.append(mesh.uv if mesh.uv is not None else np.zeros((len(mesh.vertices), 2)))
            faces.append(mesh.faces + nverts)
            nverts += len(mesh.vertices)
            tri_mat.append(np.tile([front, back], (len(mesh.faces), 1)))

        # lights: ordinary ones packed as they are, area lights as a row per sample
        plain = [lt for lt in scene.lights if not isinstance(lt, (RectLight, DiscLight, SphereLight))]
        rows = [pack_lights(plain)]
        area = []
        nrows = len(rows[0])
        for lt in scene.lights:
            if not isinstance(lt, (RectLight, DiscLight, SphereLight)):
                continue
            gu, gv = sample_grid(lt.samples)
            n = gu * gv
            att = lt.attenuation
            one = light_row(POINT, lt.position, np.asarray(lt.ambient) / n, np.asarray(lt.diffuse) / n,
                            np.asarray(lt.specular) / n, attenuation=(att.c1, att.c2, att.c3),
                            cap=att.cap)
            rows.append(np.tile(one, (n, 1)))
            a = np.zeros(AREA_WIDTH)
            a[A_C:A_C + 3] = lt.position
            a[A_ROW], a[A_GU], a[A_GV] = nrows, gu, gv
            a[A_EMIT:A_EMIT + 3] = lt.diffuse
            shape = np.zeros(PRIM_WIDTH)
            shape[P_C:P_C + 3] = lt.position
            if isinstance(lt, RectLight):
                a[A_TYPE] = A_RECT
                a[A_U:A_U + 3] = np.asarray(lt.edge_u) / 2
                a[A_V:A_V + 3] = np.asarray(lt.edge_v) / 2
                nrm = np.cross(lt.edge_u, lt.edge_v)
                shape[P_TYPE] = T_RECT
                shape[P_N:P_N + 3] = nrm / np.linalg.norm(nrm)
                shape[P_U:P_U + 3] = a[A_U:A_U + 3]
                shape[P_V:P_V + 3] = a[A_V:A_V + 3]
            elif isinstance(lt, DiscLight):
                a[A_TYPE] = A_DISC
                u, v = _tangents(np.asarray(lt.normal))
                a[A_U:A_U + 3], a[A_V:A_V + 3], a[A_R] = u, v, lt.radius
                shape[P_TYPE] = T_DISC
                shape[P_N:P_N + 3] = lt.normal
                shape[P_R] = lt.radius
            else:
                a[A_TYPE] = A_SPHERE
                a[A_R] = lt.radius
                shape[P_TYPE] = T_SPHERE
                shape[P_R] = lt.radius
            shape[P_LIGHT] = len(area)
            shape[P_SHADOW] = 0
            shape[P_MAT:P_MAT_ODD_BACK + 1] = -1
            if lt.visible:
                prims.append(shape)
            area.append(a)
            nrows += n
        check("lights", nrows, "lights (area-light samples included)")
        self.lights = np.ascontiguousarray(np.vstack(rows), dtype=np.float64).reshape(-1, LIGHT_WIDTH)
        self.area = np.array(area, dtype=np.float64).reshape(-1, AREA_WIDTH)

        if not mats:
            mats.append(scene.objects[0].material if scene.objects else None)
        light_rows, rt_rows, maps = [], [], {}

        def map_row(tex):
            if id(tex) not in maps:
                maps[id(tex)] = (len(maps), tex)
            return maps[id(tex)][0]

        for m in mats:
            if m is None:
                from ..scene.material import Material
                m = Material()
            lr, rr = rt_material(m)
            if m.map_Kd is not None:
                rr[R_TEX] = map_row(m.map_Kd)
            if m.map_bump is not None:
                rr[R_BUMP], rr[R_BUMP_KIND] = map_row(m.map_bump), 1
            elif m.map_normal is not None:
                rr[R_BUMP], rr[R_BUMP_KIND] = map_row(m.map_normal), 2
            for col, name in zip((R_MAP_KS, R_MAP_NS, R_MAP_KE, R_MAP_D), SURFACE_MAPS):
                if getattr(m, name) is not None:
                    rr[col] = map_row(getattr(m, name))
                    rr[R_SURFACE] = 1.0
            if m.map_d is not None:
                rr[R_D_ALPHA] = float(has_alpha(m.map_d))
            light_rows.append(lr)
            rt_rows.append(rr)
        self.tex_texels, self.tex_levels, self.tex_params = pack_many(
            [tex for _, tex in maps.values()])
        self.materials_list = mats
        self.materials = np.array(light_rows, dtype=np.float64).reshape(-1, packing.MATERIAL_WIDTH)
        self.rt_materials = np.array(rt_rows, dtype=np.float64).reshape(-1, RT_WIDTH)
        self.prims = np.array(prims, dtype=np.float64).reshape(-1, PRIM_WIDTH)

        if verts:
            V = np.vstack(verts)
            F = np.vstack(faces)
            N = np.vstack(norms)
            C = np.vstack(cols)
            UV = np.vstack(uvs)
            TM = np.vstack(tri_mat).astype(np.int32)
        else:
            V = np.zeros((0, 3))
            F = np.zeros((0, 3), np.int64)
            N = np.zeros((0, 3))
            C = np.zeros((0, 3))
            UV = np.zeros((0, 2))
            TM = np.zeros((0, 2), np.int32)
        self.bvh = build_bvh(V, F, bvh_max_leaf)
        o = self.bvh.order.astype(np.int64)
        Fo = F[o]
        # per triangle, its corners' normals, colours (white where a mesh has none) and,
        # when some material has maps (the kernel reads them only then), texture
        # coordinates and the tangents along them
        cols = [N[Fo].reshape(-1, 9), C[Fo].reshape(-1, 9)]
        if maps:
            cols += [UV[Fo].reshape(-1, 6), *face_tangents(V, UV, Fo)]
        self.tri_corners = np.ascontiguousarray(np.hstack(cols), dtype=np.float32).reshape(
            -1, 30 if maps else 18)
        self.tri_mat = np.ascontiguousarray(TM[o], dtype=np.int32).reshape(-1, 2)
        # shadow transmittance of each triangle (front material; 0 = opaque)
        trans = self.rt_materials[:, R_TRANS:R_TRANS + 3]
        trans = np.where(self.rt_materials[:, R_MAP_D:R_MAP_D + 1] >= 0, CUT_OUT, trans)
        self.tri_trans = np.ascontiguousarray(
            trans[self.tri_mat[:, 0]] if len(o) else np.zeros((0, 3)), dtype=np.float32).reshape(-1, 3)
        # analytic shapes' map_d cut-outs are read by the feelers too (kernels.transmittance)
        pm = self.prims[:, [P_MAT, P_MAT_ODD]].astype(np.int64).reshape(-1)
        self.cut_outs = bool((len(o) and (self.tri_trans[:, 0] == CUT_OUT).any())
                             or (self.rt_materials[pm, R_MAP_D] >= 0).any())
        self.n_triangles = len(o)
        lo = [np.full(3, np.inf)]
        hi = [np.full(3, -np.inf)]
        if len(V):
            lo.append(V.min(0))
            hi.append(V.max(0))
        for p in self.prims:
            if p[P_TYPE] == T_SPHERE:
                lo.append(p[P_C:P_C + 3] - p[P_R])
                hi.append(p[P_C:P_C + 3] + p[P_R])
            else:
                lo.append(p[P_C:P_C + 3])
                hi.append(p[P_C:P_C + 3])
        lo, hi = np.min(lo, 0), np.max(hi, 0)
        self.extent = float(np.linalg.norm(hi - lo)) if np.all(np.isfinite(lo)) else 1.0
        self.compile_s = time.perf_counter() - t_start

    def _plane_row(self, shape: Plane, A, t, mid):
        row = np.zeros(PRIM_WIDTH)
        u, v = (np.asarray(a) for a in shape.axes)
        c = A @ np.asarray(shape.point) + t
        inv_t = np.linalg.inv(A).T
        n = inv_t @ np.asarray(shape.normal)
        n /= np.linalg.norm(n)
        row[P_C:P_C + 3] = c
        row[P_N:P_N + 3] = n
        if shape.size is None:
            row[P_TYPE] = T_PLANE
            row[P_U:P_U + 3] = A @ u                 # the texture axes (prim_hit reads none)
            row[P_V:P_V + 3] = A @ v
        else:
            row[P_TYPE] = T_RECT
            row[P_U:P_U + 3] = A @ (u * shape.size[0] / 2)
            row[P_V:P_V + 3] = A @ (v * shape.size[1] / 2)
        if shape.checker is not None:
            # checker index along u: (A^-T u) . (p - c) / size, i.e. the object-space coordinate
            row[P_CHECKER] = 1
            row[P_CU:P_CU + 3] = inv_t @ u / shape.checker.size
            row[P_CV:P_CV + 3] = inv_t @ v / shape.checker.size
            odd = mid(shape.checker.material)
            row[P_MAT_ODD], row[P_MAT_ODD_BACK] = odd, odd
        return row


def _tangents(n):
    a = np.zeros(3)
    a[int(np.argmin(np.abs(n)))] = 1.0
    u = a - np.dot(a, n) * n
    u /= np.linalg.norm(u)
    return u, np.cross(n, u)


def global_ambient(scene: Scene) -> np.ndarray:
    a = np.asarray(scene.light_model.ambient, dtype=np.float64)
    for lt in scene.lights:
        if isinstance(lt, AmbientLight):
            a = a + np.asarray(lt.ambient)
    return a
