"""What every tutor offers the session: state in, pictures and text out."""

from __future__ import annotations

from typing import Any

__all__ = ["Tutor"]


class Tutor:
    """A tutor's interface. Message handlers return the set of views they made stale;
    they raise ValueError (with a message for the page) to refuse a message."""

    VIEWS: tuple = ()
    """View names, in the order they are drawn."""
    REDUCED: tuple = ()
    """Views drawn smaller when ``job["reduced"]`` (the server is overloaded): their side
    divided by ``job["scale"]`` (2 or 4), never below what stays readable."""
    NAME = ""

    ps = None

    def primary(self, view: str) -> tuple:
        """The views a drag over ``view`` is about: drawn first, and the others wait."""
        return (view,) if view in self.VIEWS else ()

    def specs(self) -> dict:
        return self.ps.specs() if self.ps is not None else {}

    def meta(self) -> dict:
        """Menus and other fixed facts for the page's hello."""
        return {"views": list(self.VIEWS)}

    def state(self) -> dict:
        return {"values": self.ps.snapshot() if self.ps is not None else {}}

    def set(self, params: dict) -> set:
        changes = [self.ps.set(k, v) for k, v in params.items()]
        self.ps.apply(changes)
        return set(self.VIEWS)

    def _refuse(self, what):
        raise ValueError(f"{what}: not part of the {self.NAME} tutor")

    def rotate(self, view: str, dx: float, dy: float) -> set:
        self._refuse("rotate")

    def click(self, view: str, u: float, v: float) -> set:
        self._refuse("click")

    def set_model(self, name: str) -> set:
        self._refuse("model")

    def preset(self, name: str) -> set:
        self._refuse("preset")

    def set_page(self, name: str) -> set:
        self._refuse("page")

    def load_obj(self, name: str, text: str) -> set:
        self._refuse("obj")

    def script(self) -> str:
        self._refuse("script")

    def reset(self) -> set:
        self.ps.reset()
        return set(self.VIEWS)

    def job(self, views: set) -> dict:
        return {"values": self.ps.snapshot(), "views": set(views)}

    def view_key(self, job: dict, view: str) -> Any:
        """A hashable value that is equal for two jobs exactly when ``view`` drawn from
        them is the same picture (the session then does not draw or send it again);
        None: always draw."""
        return None

    def full_width(self, view: str) -> int | None:
        """The width of ``view`` at full size (None: not known)."""
        return None

    def render(self, job: dict, view: str) -> Any:
        raise NotImplementedError

    def close(self) -> None:
        pass
