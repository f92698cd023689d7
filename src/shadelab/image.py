"""The rendered image: float colour, the depth buffer, and ways to look at them."""

from __future__ import annotations

import io
from dataclasses import dataclass, field

import numpy as np

__all__ = ["Image", "to_uint8", "check_image_path"]


def check_image_path(path) -> None:
    """Raise ValueError unless Pillow can write an image to ``path`` (by its
    extension), naming the extension and the ones it can write: for commands to
    call before their work, so that a long render is not lost to a bad name."""
    from pathlib import Path

    from PIL import Image as PILImage
    ext = Path(str(path)).suffix.lower()
    writable = {e: f for e, f in PILImage.registered_extensions().items() if f in PILImage.SAVE}
    if ext not in writable:
        common = [e for e in (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp", ".gif")
                  if e in writable]
        raise ValueError(f"{path}: cannot write {ext or 'a file without an extension'} images; "
                         f"expected one of {', '.join(common)} (or another format Pillow writes)")


def to_uint8(color: np.ndarray) -> np.ndarray:
    """Float colour in [0, 1] -> uint8 as OpenGL implementations (Mesa) write it:
    ``rint(float32(c) * 255)``, rounding to nearest with ties to even. Values
    outside [0, 1] are clamped; NaN becomes 0."""
    c = np.nan_to_num(np.asarray(color, dtype=np.float32), nan=0.0)
    return np.rint(np.clip(c, 0.0, 1.0) * np.float32(255.0)).astype(np.uint8)


@dataclass
class Image:
    """A rendered frame.

    Attributes
    ----------
    color : (H, W, 3) float32, top row first
        Linear intensities; in [0, 1] unless the overflow policy is ``none``.
    depth : (H, W) float32, top row first
        Window depth in [0, 1] (0 at the near plane); 1 where nothing was drawn.
    coverage : (H, W) bool
        Pixels some surface covers.
    info : dict
        Timing and counts of the render that made it.
    """

    color: np.ndarray
    depth: np.ndarray
    coverage: np.ndarray | None = None
    info: dict = field(default_factory=dict)

    @property
    def width(self) -> int:
        return self.color.shape[1]

    @property
    def height(self) -> int:
        return self.color.shape[0]

    def to_uint8(self) -> np.ndarray:
        """(H, W, 3) uint8 for display: clamped and rounded."""
        return to_uint8(self.color)

    def to_pil(self):
        from PIL import Image as PILImage
        return PILImage.fromarray(self.to_uint8(), "RGB")

    def save(self, path) -> None:
        """Write the colour as PNG/JPEG/... (by extension), with Pillow; ValueError
        for an extension Pillow cannot write (:func:`check_image_path`)."""
        if isinstance(path, (str, bytes)) or hasattr(path, "__fspath__"):
            check_image_path(path)
        self.to_pil().save(path)

    def _repr_png_(self) -> bytes:
        buf = io.BytesIO()
        self.to_pil().save(buf, "PNG")
        return buf.getvalue()

    def __array__(self, dtype=None, copy=None):
        return self.color if dtype is None else self.color.astype(dtype)
