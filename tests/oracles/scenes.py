"""Scenes shared by tests and benchmarks that compare shadelab with Mesa."""

from __future__ import annotations

import numpy as np

from shadelab.scene import (
    Attenuation,
    Camera,
    DirectionalLight,
    LightModel,
    Material,
    PointLight,
    Scene,
    SpotLight,
)

from . import mesa

EYE_Z = 3.0     # the Mesa side's modelview translates the mesh by (0, 0, -3)


def _rgb(c):
    return tuple(c[:3])


def bench_scene(mesh) -> Scene:
    """``mesa.BENCH_LIGHTS`` and ``mesa.BENCH_MATERIAL`` (eye space, mesh at z = -3)
    as a shadelab scene in world space: the camera at (0, 0, 3) looking at the origin,
    ``gluPerspective(45, aspect, 0.1, 100)``."""
    L0, L1, L2 = mesa.BENCH_LIGHTS
    lights = [
        DirectionalLight(tuple(-np.asarray(L0["position"][:3])), ambient=_rgb(L0["ambient"]),
                         diffuse=_rgb(L0["diffuse"]), specular=_rgb(L0["specular"])),
        PointLight(tuple(np.add(L1["position"][:3], (0, 0, EYE_Z))), ambient=0,
                   diffuse=_rgb(L1["diffuse"]), specular=_rgb(L1["specular"]),
                   attenuation=Attenuation(L1["constant"], L1["linear"], L1["quadratic"])),
        SpotLight(tuple(np.add(L2["position"][:3], (0, 0, EYE_Z))), L2["spot_direction"],
                  cutoff=L2["cutoff"], exponent=L2["exponent"], ambient=0,
                  diffuse=_rgb(L2["diffuse"]), specular=_rgb(L2["specular"])),
    ]
    m = mesa.BENCH_MATERIAL
    scene = Scene(camera=Camera(eye=(0, 0, EYE_Z), target=(0, 0, 0), fov=45, near=0.1, far=100),
                  lights=lights, light_model=LightModel(ambient=(0.2, 0.2, 0.2), specular="blinn"))
    scene.add(mesh, Material(ambient=_rgb(m["ambient"]), diffuse=_rgb(m["diffuse"]),
                             specular=_rgb(m["specular"]), shininess=m["shininess"]))
    return scene
