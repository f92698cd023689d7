"""Crease-angle normals: the kernel against its NumPy twin, and against closed forms
at high-valence vertices (a fan of coplanar triangles, a cone's apex)."""

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from shadelab.scene.mesh import Mesh, _BRUTE_GROUP, _corner_normals, _corner_normals_reference


def _groups(rng, sizes, spread):
    """Distinct unit normals in groups (one group = the normals around one vertex),
    scattered about a random axis by ``spread`` radians, with random weights."""
    units, S = [], []
    for d in sizes:
        axis = rng.normal(size=3)
        u = axis / np.linalg.norm(axis) + spread * rng.normal(size=(d, 3))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        units.append(u)
        S.append(u * rng.uniform(0.01, 3.0, size=(d, 1)))
    start = np.cumsum([0] + list(sizes))[:-1]
    return start, start + np.asarray(sizes), np.vstack(units), np.vstack(S)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), crease=st.floats(0.0, 179.0),
       spread=st.sampled_from([0.05, 0.4, 2.0]))
def test_kernel_matches_reference(seed, crease, spread):
    rng = np.random.default_rng(seed)
    sizes = [1, 3, _BRUTE_GROUP, _BRUTE_GROUP + 1, 300, 1000]   # both of the kernel's paths
    start, end, unit, S = _groups(rng, sizes, spread)
    cos_c = np.cos(np.radians(crease)) - 1e-12
    got = np.zeros_like(S)
    _corner_normals(start, end, unit, S, cos_c, got)
    want = _corner_normals_reference(start, end, unit, S, cos_c)
    assert np.allclose(got, want, rtol=1e-9, atol=1e-9)


def test_zero_normals_of_degenerate_faces_add_nothing():
    unit = np.vstack([np.zeros((10, 3)), np.tile([0.0, 0.0, 1.0], (60, 1))])
    S = unit * 2.0
    start, end = np.array([0]), np.array([70])
    for cos_c in (0.5, -0.5):
        got = np.zeros_like(S)
        _corner_normals(start, end, unit, S, cos_c, got)
        assert np.allclose(got, _corner_normals_reference(start, end, unit, S, cos_c))


def _fan(k, apex_z):
    """k triangles around vertex 0 at (0, 0, apex_z) over a unit circle at z = 0."""
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    v = np.vstack([[0.0, 0.0, apex_z], np.c_[np.cos(t), np.sin(t), np.zeros(k)]])
    i = np.arange(k)
    return Mesh(v, np.c_[np.zeros(k, int), 1 + i, 1 + (i + 1) % k])


def test_a_flat_fan_of_many_triangles_keeps_one_vertex_per_corner():
    m = _fan(20_000, 0.0).with_normals(30.0)
    assert len(m.vertices) == 20_001
    assert np.allclose(m.normals, [0.0, 0.0, 1.0])


@pytest.mark.parametrize("crease", [20.0, 45.0])
def test_cone_apex_normal_is_the_mean_over_the_crease_cone(crease):
    """A 45-degree cone of k sides: face normals (cos t, sin t, 1)/sqrt(2) around the
    apex, all apex corners of equal angle. Two faces dt apart are within the crease
    angle c when (cos dt + 1)/2 >= cos c, so the apex normal of the face at t is the
    mean of those normals over |dt| <= D: proportional to
    (sin(D)/D cos t, sin(D)/D sin t, 1)."""
    k = 4000
    m = _fan(k, 1.0).with_normals(crease)
    D = np.arccos(2 * np.cos(np.radians(crease)) - 1)
    apex = np.flatnonzero(np.all(m.vertices == [0.0, 0.0, 1.0], axis=1))
    assert len(apex) == k                         # every face has its own apex normal
    n = m.normals[apex]
    t = np.arctan2(n[:, 1], n[:, 0])
    s = np.sinc(D / np.pi)
    want = np.c_[s * np.cos(t), s * np.sin(t), np.ones(k)]
    want /= np.linalg.norm(want, axis=1, keepdims=True)
    assert np.abs(n - want).max() < 1e-3         # the sum over k sides against the integral
