"""Old module paths of :mod:`femodal.rom` that moved in 0.2: each warns once and re-exports."""

import warnings

__all__ = ["moved"]


def moved(old: str, new: str) -> None:
    """Warn that module ``old`` is now ``new`` (a DeprecationWarning; the alias goes in 0.3)."""
    warnings.warn(f"{old} moved to {new}; the old name is removed in femodal 0.3", DeprecationWarning, stacklevel=3)
