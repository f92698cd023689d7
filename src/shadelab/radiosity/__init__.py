"""Radiosity: diffuse-diffuse interreflection by a global energy balance.

The lecture's recipe, step by step:

1. break the scene into small flat patches, each perfectly diffuse
   (:func:`make_patches`, :class:`Patches`);
2. consider the patches pairwise for their form factors, three ways:
   analytic contour integrals (:mod:`.analytic`), the hemicube on the
   rasterizer's z-buffer (:mod:`.hemicube`) and Monte Carlo ray casting on the
   ray tracer's BVH (:mod:`.raycast`), plus the fast point-to-polygon estimate
   with ray-cast visibility (:mod:`.point`);
3. balance the energy: ``B_i = E_i + rho_i sum_j F_ij B_j``, by Jacobi rounds
   (round one is the first bounce), Gauss-Seidel, progressive refinement or
   hierarchical radiosity (:mod:`.solvers`, :mod:`.hierarchy`);
4. draw the patch colours with flat shading, or Gouraud with vertex averages
   (:mod:`.display`); the solution is view-independent, so it can be walked
   through (:mod:`.walk`) and saved (:class:`Solution`).

>>> from shadelab.scene.cornell import cornell_box
>>> sol = solve(cornell_box(), patches=300)           # doctest: +SKIP
>>> sol.render(width=256, height=256).save("box.png")  # doctest: +SKIP
"""

from .analytic import form_factor_matrix, point_polygon, polygon_polygon
from .display import auto_exposure, draw, vertex_radiosity
from .hierarchy import Hierarchy, build_hierarchy, hierarchical
from .patches import Patches, Surface, make_patches, subdivide, surfaces_from_scene
from .solution import Solution, form_factors, solve
from .solvers import SolveResult, direct, gauss_seidel, jacobi, progressive
from .visibility import Occluders
from .walk import camera_path, write_walk

__all__ = [
    "Hierarchy",
    "Occluders",
    "Patches",
    "Solution",
    "SolveResult",
    "Surface",
    "auto_exposure",
    "build_hierarchy",
    "camera_path",
    "direct",
    "draw",
    "form_factor_matrix",
    "form_factors",
    "gauss_seidel",
    "hierarchical",
    "jacobi",
    "make_patches",
    "point_polygon",
    "polygon_polygon",
    "progressive",
    "solve",
    "subdivide",
    "surfaces_from_scene",
    "vertex_radiosity",
    "write_walk",
]
