"""Old home of :class:`shadelab.image.Image` (kept so existing imports work)."""

from ..image import Image, to_uint8

__all__ = ["Image", "to_uint8"]
