"""Ray-traced gallery pictures: the lecture's local vs global comparison and friends."""

from __future__ import annotations

import os

import numpy as np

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
from . import render
from .scenes import glass, reflective, spheres_on_checker

__all__ = ["gallery_figures"]


def _label(img, text):
    from PIL import ImageDraw
    d = ImageDraw.Draw(img)
    d.rectangle([0, 0, 8 + 6 * len(text), 14], fill=(0, 0, 0))
    d.text((4, 2), text, fill=(255, 255, 255))
    return img


def _row(images, labels):
    from PIL import Image as PILImage
    tiles = [_label(im.to_pil() if hasattr(im, "to_pil") else im, t) for im, t in zip(images, labels)]
    w = sum(t.width for t in tiles)
    out = PILImage.new("RGB", (w, max(t.height for t in tiles)))
    x = 0
    for t in tiles:
        out.paste(t, (x, 0))
        x += t.width
    return out


def local_vs_global(width=400, height=300):
    """The same scene, same materials, same illumination model: rasterized
    with Phong shading (local: no shadows, no mirrors, no glass) and ray traced."""
    from ..raster.pipeline import render as raster
    s = spheres_on_checker(aspect=width / height)
    s.light_model.local_viewer = True
    local = raster(expand_checkers(s), width, height, shading="phong")
    glob = render(s, width, height, samples=2)
    return _row([local, glob], ["local model (Phong raster)", "global: ray traced"])


def soft_shadows(width=260, height=195):
    """A point light and the three area lights of the same size, 64 samples."""
    def scene(light):
        s = Scene(Camera(eye=(0, 3.2, 5.5), target=(0, 0.4, 0), fov=40, aspect=width / height),
                  [light], light_model=LightModel(ambient=0.15, specular="phong"),
                  background=(0.05, 0.05, 0.08))
        s.add(Plane(checker=Checker(Material.from_coefficients(0.35, k_a=1, k_d=0.8), 1.0)),
              Material.from_coefficients(0.9, k_a=1, k_d=0.8))
        s.add(Sphere((0, 0.7, 0), 0.7), Material.from_coefficients((0.9, 0.5, 0.2), k_a=1, k_d=0.8,
                                                                   k_s=0.4, n=40))
        return s
    p = (1.5, 3.0, 1.0)
    lights = [PointLight(p),
              RectLight(p, edge_u=(1.2, 0, 0), edge_v=(0, 0, 1.2), samples=64, visible=False),
              DiscLight(p, radius=0.6, samples=64, visible=False),
              SphereLight(p, radius=0.6, samples=64, visible=False)]
    names = ["point light", "rectangle light", "disc light", "sphere light"]
    return _row([render(scene(lt), width, height, samples=2) for lt in lights], names)


def glass_and_fresnel(width=260, height=195):
    """Refraction by Snell's law with and without the Fresnel split, and a mirror."""
    def scene(m):
        s = Scene(Camera(eye=(0, 1.6, 5), target=(0, 0.8, 0), fov=40, aspect=width / height),
                  [PointLight((-3, 5, 4), intensity=0.8), PointLight((4, 3, 2), intensity=0.4)],
                  light_model=LightModel(ambient=0.3, specular="phong"), background=(0.3, 0.4, 0.6))
        s.add(Plane(checker=Checker(Material.from_coefficients((0.1, 0.1, 0.4), k_a=0.4, k_d=0.7))),
              Material.from_coefficients(0.95, k_a=0.4, k_d=0.7))
        s.add(Sphere((0, 0.9, 0), 0.9), m)
        return s
    plain = glass(1.5)
    fres = plain.replace(fresnel=True)
    water = glass(1.33).replace(fresnel=True)
    mirror = reflective((0.9, 0.9, 0.9), k_a=0.0, k_d=0.05, k_r=0.9)
    ims = [render(scene(m), width, height, samples=2) for m in (plain, fres, water, mirror)]
    return _row(ims, ["glass n=1.5", "+ Fresnel", "water n=1.33 + Fresnel", "mirror"])


def mtl_illum(width=640, height=150):
    """Spheres with MTL illum 0..7 (the same Kd, Ks, Ni on each)."""
    cam = Camera(eye=(0, 1.0, 9), target=(0, 0.5, 0), fov=16, aspect=width / height)
    s = Scene(cam,
              [PointLight((-4, 6, 6), intensity=0.9)],
              light_model=LightModel(ambient=0.3, specular="blinn"), background=(0.25, 0.3, 0.4))
    s.add(Plane(checker=Checker(Material(ambient=0.05, diffuse=0.15), 0.5)),
          Material(ambient=0.25, diffuse=0.75))
    for i in range(8):
        m = Material(ambient=(0.1, 0.05, 0.02), diffuse=(0.5, 0.25, 0.1), specular=0.5, shininess=60,
                     transmission=0.85, ior=1.5, alpha=0.4, illum=i, name=f"illum {i}")
        s.add(Sphere(((i - 3.5) * 1.2, 0.5, 0), 0.5), m)
    im = render(s, width, height, samples=2)
    img = im.to_pil()
    from PIL import ImageDraw
    d = ImageDraw.Draw(img)
    clip = cam.projection_matrix() @ cam.view_matrix()
    for i in range(8):
        c = clip @ np.array([(i - 3.5) * 1.2, 0.5, 0.0, 1.0])
        x = int((c[0] / c[3] + 1) / 2 * width) - 18
        d.text((x, 4), f"illum {i}", fill=(255, 255, 255))
    return img


def antialiasing(width=160, height=120):
    """One ray per pixel against 4 x 4 stratified supersamples (shown enlarged 2x)."""
    s = spheres_on_checker(aspect=width / height)
    a = render(s, width, height).to_pil().resize((2 * width, 2 * height), 0)
    b = render(s, width, height, samples=4).to_pil().resize((2 * width, 2 * height), 0)
    return _row([a, b], ["1 ray / pixel", "16 rays / pixel"])


FIGURES = [
    ("raytrace_local_vs_global.png", local_vs_global,
     ("Local vs global models: the same scene, materials and illumination model, rasterized with "
      "Phong shading (left) and ray traced (right) with shadow feelers, mirror reflection and "
      "refraction through the glass ball (index 1.5), depth 5.")),
    ("raytrace_soft_shadows.png", soft_shadows,
     ("A point light's hard shadow against rectangle, disc and sphere area lights of the same "
      "size, each sampled by 64 stratified point lights with a shadow feeler each.")),
    ("raytrace_glass_fresnel.png", glass_and_fresnel,
     ("Transmission by Snell's law (glass 1.5), with the Fresnel split between reflected and "
      "refracted rays, water (1.33) with Fresnel, and a mirror.")),
    ("raytrace_mtl_illum.png", mtl_illum,
     ("MTL illumination models 0 to 7 on one material: constant colour, ambient+diffuse, "
      "highlights, ray-traced reflection, glass (dissolve), Fresnel reflection, refraction, "
      "refraction with Fresnel.")),
    ("raytrace_antialiasing.png", antialiasing,
     ("Supersampling: one ray per pixel against 4x4 stratified, seeded samples per pixel.")),
]


def gallery_figures(outdir) -> list[tuple[str, str]]:
    """Write the pictures into ``outdir``; returns ``[(filename, caption), ...]``."""
    os.makedirs(outdir, exist_ok=True)
    out = []
    for name, fn, caption in FIGURES:
        img = fn()
        img.save(os.path.join(outdir, name))
        out.append((name, caption))
    return out
