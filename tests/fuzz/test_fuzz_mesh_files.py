"""Mutated mesh files (OBJ+MTL, OFF, PLY, STL): a valid mesh (finite vertices, faces
in range, unit normals) or a MeshFileError/BudgetError that starts with the file name;
never another exception, never a hang."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from shadelab.budget import BudgetError
from shadelab.scene.io import MeshFileError, load_mesh

from .strategies import FUZZ, mutated

OBJ = b"""# a unit quad and a triangle
mtllib fuzz.mtl
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0.5 0.5 1
vn 0 0 1
vt 0 0
vt 1 0
vt 1 1
usemtl red
f 1/1/1 2/2/1 3/3/1 4/1/1
usemtl blue
f 1 2 5
f -1 -2 -3
"""
MTL = b"""newmtl red
Ka 0.1 0 0
Kd 0.8 0.1 0.1
Ks 0.5 0.5 0.5
Ns 40
d 1
newmtl blue
Kd 0.1 0.1 0.8
illum 2
"""
OFF = b"""OFF
5 3 0
0 0 0
1 0 0
1 1 0
0 1 0
0.5 0.5 1
4 0 1 2 3
3 0 1 4
3 1 2 4
"""
PLY = b"""ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
element face 2
property list uchar int vertex_indices
end_header
0 0 0
1 0 0
1 1 0
0 1 0
3 0 1 2
3 0 2 3
"""
STL = b"""solid fuzz
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 0 1 0
 endloop
endfacet
endsolid fuzz
"""
FILES = {"obj": OBJ, "off": OFF, "ply": PLY, "stl": STL}


def _check(path):
    try:
        parts = load_mesh(path)
    except (MeshFileError, BudgetError) as e:
        assert path.name in str(e) or "fuzz.mtl" in str(e), \
            f"the error names neither the mesh file nor its MTL: {e}"
        return
    assert parts, "load_mesh returned no parts without an error"
    for mesh, _ in parts:
        V, F = np.asarray(mesh.vertices), np.asarray(mesh.faces)
        assert V.ndim == 2 and V.shape[1] == 3 and np.all(np.isfinite(V))
        assert F.ndim == 2 and F.shape[1] == 3 and len(F)
        assert F.min() >= 0 and F.max() < len(V)
        if mesh.normals is not None:
            n = np.linalg.norm(np.asarray(mesh.normals), axis=1)
            assert np.all(np.isfinite(n)) and np.allclose(n, 1, atol=1e-4)


@pytest.mark.parametrize("kind", sorted(FILES))
def test_the_unmutated_files_load(tmp_path, kind):
    (tmp_path / "fuzz.mtl").write_bytes(MTL)
    path = tmp_path / f"mesh.{kind}"
    path.write_bytes(FILES[kind])
    assert load_mesh(path)


@FUZZ
@given(kind=st.sampled_from(sorted(FILES)), data=st.data())
def test_a_mutated_mesh_file_loads_valid_or_is_refused(tmp_path_factory, kind, data):
    d = tmp_path_factory.mktemp("mesh")
    (d / "fuzz.mtl").write_bytes(MTL)
    path = d / f"mesh.{kind}"
    path.write_bytes(data.draw(mutated(FILES[kind])))
    _check(path)


@FUZZ
@given(data=st.data())
def test_a_mutated_mtl_beside_a_valid_obj_loads_or_is_refused(tmp_path_factory, data):
    d = tmp_path_factory.mktemp("mtl")
    (d / "fuzz.mtl").write_bytes(data.draw(mutated(MTL)))
    path = d / "mesh.obj"
    path.write_bytes(OBJ)
    _check(path)
