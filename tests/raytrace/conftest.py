import numpy as np
import pytest

from shadelab.scene import Camera, LightModel, Scene


@pytest.fixture
def top_view():
    """An orthographic camera looking straight down on the floor y = 0 from y = 5,
    4 x 4 world units in 64 x 64 pixels; returns (scene, floor_xz) where floor_xz
    (64, 64, 2) holds the floor point under each pixel centre."""
    W = 64
    cam = Camera(eye=(0, 5, 0), target=(0, 0, 0), up=(0, 0, -1), projection="orthographic",
                 ortho_height=4.0, near=0.5, far=20)
    s = Scene(cam, [], light_model=LightModel(ambient=0.0))
    c = (np.arange(W) + 0.5) / W * 4 - 2
    X, Z = np.meshgrid(c, c)          # image row 0 is z = -2 (up = -z)
    return s, np.stack([X, Z], -1)
