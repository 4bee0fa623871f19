"""Package attributes that load on first use (PEP 562), so that importing a package stays light:
``femodal.fe.mesh_section`` imports gmsh only when it is first touched."""

from __future__ import annotations

import importlib
import sys
from typing import Callable, Mapping


def lazy_exports(
    package: str, where: Mapping[str, str], fallback: str | None = None
) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """The ``__getattr__`` and ``__dir__`` of a package whose names live in its modules.

    Parameters
    ----------
    package : str
        The package (its ``__name__``).
    where : mapping of str to str
        Each exported name and the submodule (relative, e.g. ``"mesh"``) that holds it.
    fallback : str, optional
        A submodule that serves any other name: the module a package of the same name replaced,
        so that its old names keep working.

    Returns
    -------
    tuple of callable
        ``__getattr__(name)`` and ``__dir__()`` to assign in the package.
    """

    def __getattr__(name: str):
        module = where.get(name, fallback)
        if module is None or name.startswith("__"):
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        try:
            value = getattr(importlib.import_module(f"{package}.{module}"), name)
        except AttributeError:
            raise AttributeError(f"module {package!r} has no attribute {name!r}") from None
        if name in where:  # later lookups skip this function
            setattr(sys.modules[package], name, value)
        return value

    def __dir__() -> list[str]:
        return sorted(set(where) | set(importlib.import_module(package).__dict__))

    return __getattr__, __dir__
