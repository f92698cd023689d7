"""The ray tracer's figures: the lecture's local versus global comparison,
area-light shadows, glass and Fresnel, MTL illumination models, supersampling."""

from __future__ import annotations

import numpy as np
from PIL import ImageDraw

from ..raster.scene import render as raster
from ..raytrace import render
from ..raytrace.scenes import glass, reflective, spheres_on_checker
from ..scene import Camera, LightModel, Material, PointLight, Scene
from ..scene.shapes import (
    Checker,
    DiscLight,
    Plane,
    RectLight,
    Sphere,
    SphereLight,
    expand_checkers,
)
from .figure import Figure, row

__all__ = ["FIGURES"]


def local_vs_global(options=None, width=400, height=300):
    """The same scene, materials and illumination model, rasterized with Phong
    shading (local: no shadows, no mirrors, no glass) and ray traced."""
    s = spheres_on_checker(aspect=width / height)
    s.light_model.local_viewer = True
    local = raster(expand_checkers(s), width, height, shading="phong")
    ray = render(s, width, height, samples=2)
    return row([local, ray], ["local model (Phong raster)", "global: ray traced"])


def soft_shadows(options=None, width=260, height=195):
    """A point light and the three area lights of the same size, 64 samples each
    (16 and no supersampling when ``options.quick``)."""
    quick = bool(options is not None and options.quick)
    n = 16 if quick else 64

    def scene(light):
        s = Scene(Camera(eye=(0, 3.2, 5.5), target=(0, 0.4, 0), fov=40, aspect=width / height),
                  [light], light_model=LightModel(ambient=0.15, specular="phong"),
                  background=(0.05, 0.05, 0.08))
        s.add(Plane(checker=Checker(Material.from_coefficients(0.35, k_a=1, k_d=0.8), 1.0)),
              Material.from_coefficients(0.9, k_a=1, k_d=0.8))
        s.add(Sphere((0, 0.7, 0), 0.7),
              Material.from_coefficients((0.9, 0.5, 0.2), k_a=1, k_d=0.8, k_s=0.4, n=40))
        return s
    p = (1.5, 3.0, 1.0)
    lights = [PointLight(p),
              RectLight(p, edge_u=(1.2, 0, 0), edge_v=(0, 0, 1.2), samples=n, visible=False),
              DiscLight(p, radius=0.6, samples=n, visible=False),
              SphereLight(p, radius=0.6, samples=n, visible=False)]
    names = ["point light", "rectangle light", "disc light", "sphere light"]
    return row([render(scene(lt), width, height, samples=1 if quick else 2) for lt in lights],
               names)


def glass_and_fresnel(options=None, width=260, height=195):
    """Refraction by Snell's law with and without the Fresnel split, and a mirror."""
    def scene(m):
        s = Scene(Camera(eye=(0, 1.6, 5), target=(0, 0.8, 0), fov=40, aspect=width / height),
                  [PointLight((-3, 5, 4), intensity=0.8), PointLight((4, 3, 2), intensity=0.4)],
                  light_model=LightModel(ambient=0.3, specular="phong"),
                  background=(0.3, 0.4, 0.6))
        s.add(Plane(checker=Checker(Material.from_coefficients((0.1, 0.1, 0.4), k_a=0.4,
                                                               k_d=0.7))),
              Material.from_coefficients(0.95, k_a=0.4, k_d=0.7))
        s.add(Sphere((0, 0.9, 0), 0.9), m)
        return s
    plain = glass(1.5)
    fresnel = plain.replace(fresnel=True)
    water = glass(1.33).replace(fresnel=True)
    mirror = reflective((0.9, 0.9, 0.9), k_a=0.0, k_d=0.05, k_r=0.9)
    images = [render(scene(m), width, height, samples=2) for m in (plain, fresnel, water, mirror)]
    return row(images, ["glass n=1.5", "+ Fresnel", "water n=1.33 + Fresnel", "mirror"])


def mtl_illum(options=None, width=640, height=150):
    """Spheres with MTL illum 0..7 (the same Kd, Ks, Ni on each), each labelled above."""
    cam = Camera(eye=(0, 1.0, 9), target=(0, 0.5, 0), fov=16, aspect=width / height)
    s = Scene(cam, [PointLight((-4, 6, 6), intensity=0.9)],
              light_model=LightModel(ambient=0.3, specular="blinn"), background=(0.25, 0.3, 0.4))
    s.add(Plane(checker=Checker(Material(ambient=0.05, diffuse=0.15), 0.5)),
          Material(ambient=0.25, diffuse=0.75))
    centres = [((i - 3.5) * 1.2, 0.5, 0.0) for i in range(8)]
    for i, c in enumerate(centres):
        m = Material(ambient=(0.1, 0.05, 0.02), diffuse=(0.5, 0.25, 0.1), specular=0.5,
                     shininess=60, transmission=0.85, ior=1.5, alpha=0.4, illum=i,
                     name=f"illum {i}")
        s.add(Sphere(c, 0.5), m)
    img = render(s, width, height, samples=2).to_pil()
    d = ImageDraw.Draw(img)
    clip = cam.projection_matrix() @ cam.view_matrix()
    for i, c in enumerate(centres):
        x_clip = clip @ np.array([*c, 1.0])
        x = int((x_clip[0] / x_clip[3] + 1) / 2 * width) - 18     # label centred over the ball
        d.text((x, 4), f"illum {i}", fill=(255, 255, 255))
    return img


def antialiasing(options=None, width=160, height=120):
    """One ray per pixel against 4 x 4 stratified supersamples (shown enlarged 2x)."""
    s = spheres_on_checker(aspect=width / height)
    one, sixteen = (render(s, width, height, **opts).to_pil().resize((2 * width, 2 * height), 0)
                    for opts in ({}, {"samples": 4}))
    return row([one, sixteen], ["1 ray / pixel", "16 rays / pixel"])


FIGURES = [
    Figure("raytrace_local_vs_global", "Local versus global models",
           "Local vs global models: the same scene, materials and illumination model, rasterized "
           "with Phong shading (left) and ray traced (right) with shadow feelers, mirror "
           "reflection and refraction through the glass ball (index 1.5), depth 5.",
           local_vs_global),
    Figure("raytrace_soft_shadows", "Hard and soft shadows",
           "A point light's hard shadow against rectangle, disc and sphere area lights of the "
           "same size, each sampled by 64 stratified point lights with a shadow feeler each.",
           soft_shadows),
    Figure("raytrace_glass_fresnel", "Transmission and Fresnel",
           "Transmission by Snell's law (glass 1.5), with the Fresnel split between reflected "
           "and refracted rays, water (1.33) with Fresnel, and a mirror.",
           glass_and_fresnel),
    Figure("raytrace_mtl_illum", "MTL illumination models",
           "MTL illumination models 0 to 7 on one material: constant colour, ambient+diffuse, "
           "highlights, ray-traced reflection, glass (dissolve), Fresnel reflection, "
           "refraction, refraction with Fresnel.",
           mtl_illum),
    Figure("raytrace_antialiasing", "Supersampling",
           "Supersampling: one ray per pixel against 4x4 stratified, seeded samples per pixel.",
           antialiasing),
]
