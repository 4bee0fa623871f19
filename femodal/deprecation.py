"""Names that moved: the old name keeps working for one release and warns (a DeprecationWarning
naming the new place; the alias is removed in femodal 0.3, see CHANGELOG.md)."""

from __future__ import annotations

import importlib
import importlib.abc
import importlib.machinery
import sys
import warnings
from types import ModuleType
from typing import Callable, Iterable, Sequence

__all__ = ["warn_moved", "moved_names", "MOVED_MODULES", "install_moved_modules"]

REMOVED_IN = "0.3"


def warn_moved(old: str, new: str, stacklevel: int = 3) -> None:
    """Warn that ``old`` (a dotted name) is now ``new`` (no units).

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


def moved_names(module: str, names: Iterable[str] | None, target: str) -> Callable[[str], object]:
    """A module ``__getattr__`` that serves ``names`` from module ``target``, with a warning.

    Parameters
    ----------
    module : str
        The old module (``__name__`` of the caller).
    names : iterable of str or None
        The names that moved; None: every name of the target's ``__all__`` (a module that
        moved whole).
    target : str
        The dotted name of the module that holds them now (imported on first use, so that the
        two modules may import each other).

    Returns
    -------
    callable
        The ``__getattr__(name)`` to assign in the old module (no units).
    """
    moved = None if names is None else frozenset(names)

    def __getattr__(name: str):
        served = moved if moved is not None else importlib.import_module(target).__all__
        if name not in served:
            raise AttributeError(f"module {module!r} has no attribute {name!r}")
        warn_moved(f"{module}.{name}", f"{target}.{name}")
        return getattr(importlib.import_module(target), name)

    return __getattr__


MOVED_MODULES = {
    "femodal.outlines": "femodal.geometry.outlines",
    "femodal.profiles": "femodal.geometry.profiles",
    "femodal.forms": "femodal.fe.forms",
    "femodal.mesh": "femodal.fe.mesh",
    "femodal.assemble": "femodal.fe.assemble",
    "femodal.bearings": "femodal.fe.bearings",
    "femodal.eigen": "femodal.fe.eigen",
    "femodal.contact": "femodal.fe.contact_point",
    "femodal.harmonics": "femodal.fe.harmonics",
    "femodal.wedge": "femodal.fe.wedge",
    "femodal.classify": "femodal.modes.classify",
    "femodal.evidence": "femodal.modes.evidence",
    "femodal.labels": "femodal.modes.labels",
    "femodal.ladder": "femodal.modes.ladder",
    "femodal.tracking": "femodal.modes.tracking",
    "femodal.basis_files": "femodal.basis.files",
    "femodal.solve": "femodal.basis.solve",
    "femodal.mobility": "femodal.basis.mobility",
    "femodal.boundary": "femodal.basis.boundary",
    "femodal.revolve": "femodal.basis.revolve",
    "femodal.compare": "femodal.basis.compare",
    "femodal.track": "femodal.rail.track",
    "femodal.wheel_job": "femodal.wheel.job",
    "femodal.journals": "femodal.wheelset.journals",
    "femodal.wheelset_basis": "femodal.wheelset.basis",
    "femodal.wheelset_modes": "femodal.wheelset.modes",
    "femodal.wheelset_job": "femodal.wheelset.job",
}
"""Core modules that moved into concept folders in 0.2 (old dotted path: new one). Importing an
old path warns and gives the new module itself. ``femodal.geometry``, ``femodal.basis``,
``femodal.wheel`` and ``femodal.wheelset`` became packages of the same name that serve the old
modules' names."""


class _MovedModuleFinder(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds the old paths of :data:`MOVED_MODULES`; loading one warns and puts the new module in
    its place in ``sys.modules`` (the import system returns what ``sys.modules`` holds)."""

    def __init__(self, moved: dict[str, str]):
        self.moved = moved

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ):
        if fullname not in self.moved:
            return None
        return importlib.machinery.ModuleSpec(fullname, self)

    def create_module(self, spec):
        return None

    def exec_module(self, module: ModuleType) -> None:
        new = self.moved[module.__name__]
        # warnings skips the import system's own frames: 3 is the line of the import
        warn_moved(module.__name__, new, stacklevel=3)
        sys.modules[module.__name__] = importlib.import_module(new)


def install_moved_modules() -> None:
    """Make the old module paths of :data:`MOVED_MODULES` importable (once; no units)."""
    if not any(isinstance(f, _MovedModuleFinder) for f in sys.meta_path):
        sys.meta_path.append(_MovedModuleFinder(MOVED_MODULES))
