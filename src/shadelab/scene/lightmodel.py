"""Scene-wide lighting options and the atmosphere (depth cueing and fog).

These are the switches of the one illumination model in ``shadelab.lighting``;
they are data, never forks in the code.
"""

from __future__ import annotations

from dataclasses import dataclass


from .material import as_rgb

__all__ = ["LightModel", "Fog", "DepthCue", "SPECULAR_MODES", "OVERFLOW_POLICIES"]

SPECULAR_MODES = ("phong", "blinn")
OVERFLOW_POLICIES = ("clamp", "normalize", "none")


@dataclass
class LightModel:
    """Global switches of the illumination model.

    Attributes
    ----------
    ambient : RGB >= 0
        Global ambient light (``GL_LIGHT_MODEL_AMBIENT``, default 0.2); the
        scene's :class:`AmbientLight` objects add to it.
    two_sided : bool
        Back faces are lit with the back material and the negated normal.
    local_viewer : bool
        ``V`` points to the eye from each point; otherwise ``V = (0, 0, 1)`` in
        eye space (an infinite viewer, OpenGL's default).
    separate_specular : bool
        The specular term is kept apart from the rest and added after it
        (``GL_SEPARATE_SPECULAR_COLOR``); interpolated separately in Gouraud.
    specular : "phong" or "blinn"
        ``(R.V)^n`` as in the lecture, or OpenGL's ``(N.H)^n``.
    overflow : "clamp", "normalize" or "none"
        What to do with intensities above 1: clamp each channel; scale all
        three channels of the colour by the same factor so the largest is 1
        (this keeps the ratio of the terms and so the hue); or keep floats.
    """

    ambient: tuple = (0.2, 0.2, 0.2)
    two_sided: bool = False
    local_viewer: bool = False
    separate_specular: bool = False
    specular: str = "blinn"
    overflow: str = "clamp"

    def __post_init__(self):
        self.ambient = as_rgb(self.ambient, "ambient")
        if min(self.ambient) < 0:
            raise ValueError(f"ambient: expected values >= 0, got {self.ambient}")
        if self.specular not in SPECULAR_MODES:
            raise ValueError(f"specular: expected one of {SPECULAR_MODES}, got {self.specular!r}")
        if self.overflow not in OVERFLOW_POLICIES:
            raise ValueError(f"overflow: expected one of {OVERFLOW_POLICIES}, got {self.overflow!r}")


@dataclass
class Fog:
    """OpenGL fog: ``C' = f C + (1 - f) C_fog``, f clamped to [0, 1].

    mode ``linear``: ``f = (end - c) / (end - start)``; ``exp``: ``f = exp(-density c)``;
    ``exp2``: ``f = exp(-(density c)^2)``. ``c`` is the eye-plane distance ``|z_eye|``
    (what OpenGL does) or, with ``distance="radial"``, the distance to the eye.
    """

    mode: str = "linear"
    color: tuple = (0.0, 0.0, 0.0)
    density: float = 1.0
    start: float = 0.0
    end: float = 1.0
    distance: str = "eye_plane"

    def __post_init__(self):
        if self.mode not in ("linear", "exp", "exp2"):
            raise ValueError(f"mode: expected 'linear', 'exp' or 'exp2', got {self.mode!r}")
        if self.distance not in ("eye_plane", "radial"):
            raise ValueError(f"distance: expected 'eye_plane' or 'radial', got {self.distance!r}")
        self.color = as_rgb(self.color, "color")
        if self.density < 0:
            raise ValueError(f"density: expected a number >= 0, got {self.density}")
        if self.mode == "linear" and self.start == self.end:
            raise ValueError("start, end: linear fog needs start != end")


@dataclass
class DepthCue:
    """The lecture's depth cueing: ``I' = s I + (1 - s) I_dc``.

    ``s = s_f`` in front of the front plane (distance ``front`` from the eye),
    ``s = s_b`` behind the back plane (``back``), linear between them. The
    slide states the end values the other way round (s = 0 in front), which
    would paint near objects in the cue colour; we follow Foley et al., whose
    model the slide shows, with ``s_f = 1`` and ``s_b = 0`` by default.
    """

    front: float = 1.0
    back: float = 10.0
    s_f: float = 1.0
    s_b: float = 0.0
    color: tuple = (0.0, 0.0, 0.0)
    distance: str = "eye_plane"

    def __post_init__(self):
        self.color = as_rgb(self.color, "color")
        if not self.front < self.back:
            raise ValueError(f"front, back: expected front < back, got {self.front}, {self.back}")
        for k in ("s_f", "s_b"):
            if not 0.0 <= getattr(self, k) <= 1.0:
                raise ValueError(f"{k}: expected 0..1, got {getattr(self, k)}")
        if self.distance not in ("eye_plane", "radial"):
            raise ValueError(f"distance: expected 'eye_plane' or 'radial', got {self.distance!r}")
