import pytest

from shadelab.radiosity.patches import subdivide
from tests.radiosity.surfaces import box_polys, surfaces_of


@pytest.fixture(scope="session")
def closed_box():
    """A closed 1 x 1.5 x 2 box, each face in 3 x 3 patches."""
    return subdivide(surfaces_of(box_polys()), max_size=0.7)


@pytest.fixture(scope="session")
def small_cornell():
    from shadelab.radiosity.patches import surfaces_from_scene
    from shadelab.scene.cornell import cornell_box
    return subdivide(surfaces_from_scene(cornell_box()), count=160)


@pytest.fixture(scope="session")
def small_cornell_F(small_cornell):
    from shadelab.radiosity.point import point_form_factors
    return point_form_factors(small_cornell)
