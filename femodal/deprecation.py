"""Names that moved: the old name keeps working for one release and warns (a DeprecationWarning
naming the new place; the alias is removed in femodal 0.3, see CHANGELOG.md)."""

from __future__ import annotations

import importlib
import warnings
from typing import Callable, Iterable

__all__ = ["warn_moved", "moved_names"]

REMOVED_IN = "0.3"


def warn_moved(old: str, new: str, stacklevel: int = 3) -> None:
    """Warn that ``old`` (a dotted name) is now ``new``.

    Parameters
    ----------
    old, new : str
        The old and the new dotted names.
    stacklevel : int
        Passed to :func:`warnings.warn` (3: the caller of the function that warns).
    """
    warnings.warn(
        f"{old} moved to {new}; the old name is removed in femodal {REMOVED_IN}",
        DeprecationWarning,
        stacklevel=stacklevel,
    )


def moved_names(module: str, names: Iterable[str], target: str) -> Callable[[str], object]:
    """A module ``__getattr__`` that serves ``names`` from module ``target``, with a warning.

    Parameters
    ----------
    module : str
        The old module (``__name__`` of the caller).
    names : iterable of str
        The names that moved.
    target : str
        The dotted name of the module that holds them now (imported on first use, so that the
        two modules may import each other).

    Returns
    -------
    callable
        The ``__getattr__(name)`` to assign in the old module.
    """
    moved = frozenset(names)

    def __getattr__(name: str):
        if name not in moved:
            raise AttributeError(f"module {module!r} has no attribute {name!r}")
        warn_moved(f"{module}.{name}", f"{target}.{name}")
        return getattr(importlib.import_module(target), name)

    return __getattr__
