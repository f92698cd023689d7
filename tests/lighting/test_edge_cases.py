"""Lighting's edge cases give one answer through every implementation: the NumPy
reference, the per-point kernel (rasterizer per vertex, shadelab.gl), the vectorised
kernel (per pixel) and the copy the ray tracer inlines. Every kernel is compiled with
NumPy's error model (shadelab.jit), so a division by zero is inf, never an exception."""

import warnings

import numpy as np
import pytest

from shadelab.jit import kernel
from shadelab.lighting import pack_lights, pack_materials, pack_model, shade, shade_reference
from shadelab.lighting.kernels import shade_fast
from shadelab.raytrace.kernels import _shade as traced_shade
from shadelab.scene import Attenuation, LightModel, Material, PointLight, SpotLight


@kernel
def _through_tracer(P, N, mid, lights, materials, model, out):
    vis = np.zeros((0, lights.shape[0], 3), np.float32)
    for i in range(P.shape[0]):
        p1, p2, p3, q1, q2, q3 = traced_shade(P[i, 0], P[i, 1], P[i, 2], N[i, 0], N[i, 1],
                                              N[i, 2], materials, mid, 0.0, 0.0, 0.0, 0,
                                              lights, model, vis, -1)
        out[i, 0], out[i, 1], out[i, 2] = p1, p2, p3
        out[i, 3], out[i, 4], out[i, 5] = q1, q2, q3


CASES = {
    # a point on the light itself: d = 0 under the inverse-square law, 1 / 0
    "light at the point": (PointLight((0, 0, 0), attenuation=Attenuation(0, 0, 1)),
                           (0, 0, 0), (0, 0, 1)),
    "zero normal": (PointLight((0, 0, 2)), (0, 0, 0), (0, 0, 0)),
    "spot at the point": (SpotLight((0, 0, 0), direction=(0, 0, -1), cutoff=30, exponent=2,
                                    attenuation=Attenuation(0, 1, 0)), (0, 0, 0), (0, 0, 1)),
}


@pytest.mark.parametrize("overflow", ["clamp", "normalize", "none"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_edge_case_agrees_everywhere(case, overflow):
    light, P, N = CASES[case]
    L = pack_lights([light])
    M = pack_materials([Material(diffuse=(0.8, 0.5, 0.2), specular=(1, 1, 1), shininess=20)])
    model = pack_model(LightModel(ambient=0.1, local_viewer=True, overflow=overflow))
    P = np.array([P], np.float64)
    N = np.array([N], np.float64)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)         # NumPy's 1 / 0 and inf - inf
        ref_p, ref_s = shade_reference(P, N, [0], L, M, model)
    k_p, k_s = shade(P, N, 0, L, M, model)
    f_p, f_s = shade_fast(P, N, 0, L, M, model)
    out = np.empty((1, 6))
    _through_tracer(P, N, 0, np.ascontiguousarray(L, np.float64),
                    np.ascontiguousarray(M, np.float64), np.ascontiguousarray(model, np.float64),
                    out)
    ref = np.hstack([ref_p, ref_s])
    for name, got in (("kernel", np.hstack([k_p, k_s])), ("vectorised", np.hstack([f_p, f_s])),
                      ("ray tracer", out)):
        np.testing.assert_allclose(np.nan_to_num(got, nan=-1), np.nan_to_num(ref, nan=-1),
                                   atol=1e-5, err_msg=f"{case}: {name}")
