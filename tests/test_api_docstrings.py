"""Every public callable of femodal, femodal.rom and femodal.viz has a numpy-style docstring: a
Parameters section when it takes arguments, a Returns section when a function returns something,
Attributes or Parameters for a class, and the units of what it takes or gives (SI unit names, or
"SI" where every field is a plain number or an object). "Public" is every class and function
without a leading underscore defined in a module whose dotted name has no part with one, in every
module of the library (the application layer ``femodal.app`` and the deprecated aliases of moved
modules aside), and the packages' ``__all__``."""

import importlib
import inspect
import pkgutil
import re
import warnings

import pytest

import femodal
import femodal.rom
import femodal.viz

UNITS = re.compile(
    r"\b(SI|m|mm|m\^\d|m/s|m/\(s N\)|1/s|1/m|Hz|N|N/m|N s/m|kg|kg\^-1/2|s|Pa|rad|degrees?|dB|"
    r"dimensionless|no units?)\b"
)
PACKAGES = (femodal, femodal.rom, femodal.viz)


def _library_modules() -> list[str]:
    """Every module of the library (not femodal.app, not the data folder, no private part)."""
    names = []
    for info in pkgutil.walk_packages(femodal.__path__, "femodal."):
        parts = info.name.split(".")
        if parts[1] in ("app", "meshes") or any(p.startswith("_") for p in parts[1:]):
            continue
        names.append(info.name)
    return names


def _public():
    seen = set()
    for package in PACKAGES:
        for name in package.__all__:
            obj = getattr(package, name)
            if callable(obj):
                seen.add(id(obj))
                yield f"{package.__name__}.{name}", obj
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # the old rom module aliases
        modules = [importlib.import_module(name) for name in _library_modules()]
    for module in modules:
        if "Deprecated alias" in (module.__doc__ or "").split("\n", 1)[0]:
            continue
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
                continue
            if (inspect.isfunction(obj) or inspect.isclass(obj)) and id(obj) not in seen:
                seen.add(id(obj))
                yield f"{module.__name__}.{name}", obj


def _takes_arguments(obj) -> bool:
    try:
        signature = inspect.signature(obj)
    except (TypeError, ValueError):
        return False
    return any(p.name not in ("self", "cls") for p in signature.parameters.values())


def _problems(obj) -> list[str]:
    doc = inspect.getdoc(obj) or ""
    if not doc:
        return ["no docstring"]
    out = []
    if isinstance(obj, type) and issubclass(obj, BaseException):
        return out  # an error class: its message names the field and the fix
    if isinstance(obj, type):
        if _takes_arguments(obj) and not re.search(r"^(Parameters|Attributes)\n-{5,}", doc, re.M):
            out.append("no Parameters or Attributes section")
    else:
        if _takes_arguments(obj) and not re.search(r"^Parameters\n-{5,}", doc, re.M):
            out.append("no Parameters section")
        returns = inspect.signature(obj).return_annotation
        if returns not in (None, "None", inspect.Signature.empty) and not re.search(
            r"^(Returns|Yields)\n-{5,}", doc, re.M
        ):
            out.append("no Returns section")
    if not UNITS.search(doc):
        out.append("no units")
    return out


@pytest.mark.parametrize("name, obj", list(_public()), ids=[n for n, _ in _public()])
def test_public_callable_has_a_numpy_docstring_with_units(name, obj):
    assert not _problems(obj), f"{name}: {', '.join(_problems(obj))}"


def test_the_check_catches_a_bare_docstring():
    def bare(x: float) -> float:
        """Twice x."""
        return 2 * x

    assert _problems(bare) == ["no Parameters section", "no Returns section", "no units"]


def test_every_library_module_is_covered():
    """The walk reaches the concept folders' modules, not only the packages' ``__all__``."""
    covered = {name.rsplit(".", 1)[0] for name, _ in _public()}
    for module in ("femodal.fe.measures", "femodal.modes.reading", "femodal.rail.sweep"):
        assert module in covered
    assert "femodal.rom.squeal.cea" in covered and "femodal.viz.rerun_log" in covered
