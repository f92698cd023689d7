from tests.tutor.conftest import server  # noqa: F401  (the live tutor server fixture)
