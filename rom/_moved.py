"""Old module paths of :mod:`femodal.rom` that moved in 0.2: each warns once and re-exports."""

from femodal.deprecation import warn_moved

__all__ = ["moved"]


def moved(old: str, new: str) -> None:
    """Warn that module ``old`` is now ``new`` (a DeprecationWarning; the alias goes in 0.3)."""
    warn_moved(old, new, stacklevel=4)
