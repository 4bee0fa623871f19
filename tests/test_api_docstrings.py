"""Every public callable of femodal, femodal.rom and femodal.viz (their ``__all__``) has a
numpy-style docstring: a Parameters section when it takes arguments, a Returns section when a
function returns something, Attributes or Parameters for a class, and the units of what it takes
or gives (SI unit names, or "SI" where every field is a plain number or an object)."""

import inspect
import re

import pytest

import femodal
import femodal.rom
import femodal.viz

UNITS = re.compile(
    r"\b(SI|m|mm|m\^\d|m/s|m/\(s N\)|1/s|1/m|Hz|N|N/m|N s/m|kg|kg\^-1/2|s|Pa|rad|degrees?|dB|"
    r"dimensionless|no units?)\b"
)
PACKAGES = (femodal, femodal.rom, femodal.viz)


def _public():
    for package in PACKAGES:
        for name in package.__all__:
            obj = getattr(package, name)
            if callable(obj):
                yield f"{package.__name__}.{name}", obj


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
