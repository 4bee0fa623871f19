"""Moved names keep working for one release and warn (femodal.deprecation)."""

import importlib
import subprocess
import sys
import warnings

import pytest

from femodal.deprecation import MOVED_MODULES


@pytest.mark.parametrize(
    "old, new, name",
    [
        ("femodal.rom.contacts", "femodal.rom.contact.point", "ContactPoint"),
        ("femodal.rom.creep", "femodal.rom.contact.creep", "kalker_coefficients"),
        ("femodal.rom.fastsim", "femodal.rom.contact.fastsim", "fastsim"),
        ("femodal.rom.scenario", "femodal.rom.contact.inputs", "ContactInput"),
        ("femodal.rom.nastran", "femodal.rom.exchange.nastran", "write_nastran_dmig"),
        ("femodal.rom.exudyn_body", "femodal.rom.exchange.exudyn", "write_exudyn_body"),
    ],
)
def test_a_moved_module_warns_and_serves_the_same_objects(old, new, name):
    sys.modules.pop(old, None)
    with pytest.warns(DeprecationWarning, match=new):
        module = importlib.import_module(old)
    assert getattr(module, name) is getattr(importlib.import_module(new), name)


@pytest.mark.parametrize(
    "old, new, name",
    [
        ("femodal.basis.modal", "femodal.basis.files", "save_basis"),
        ("femodal.classify", "femodal.modes.ladder", "fill_ladder"),
        ("femodal.modes.classify", "femodal.fe.measures", "rim_motion"),
        ("femodal.evidence", "femodal.fe.measures", "component_shares"),
        ("femodal.rom.craig_bampton", "femodal.rom.exchange.op4", "write_op4"),
    ],
)
def test_a_moved_name_warns_and_is_the_same_object(old, new, name):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)  # the old module path itself
        importlib.import_module(old)
    with pytest.warns(DeprecationWarning, match=f"{new}.{name}"):
        value = getattr(importlib.import_module(old), name)
    assert value is getattr(importlib.import_module(new), name)
    with pytest.raises(AttributeError):
        importlib.import_module(old).no_such_name


@pytest.mark.parametrize("old, new", sorted(MOVED_MODULES.items()))
def test_every_old_core_module_path_warns_and_is_the_new_module(old, new):
    """The 0.2 concept folders: each old flat module path imports, warns naming the new path, and
    is the new module itself (its private names too)."""
    code = (
        "import importlib, warnings\n"
        "warnings.simplefilter('error', DeprecationWarning)\n"
        f"try:\n    importlib.import_module({old!r})\nexcept DeprecationWarning as w:\n"
        "    print(w)\n"
        "warnings.simplefilter('ignore', DeprecationWarning)\n"
        f"print(importlib.import_module({old!r}) is importlib.import_module({new!r}))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True
    ).stdout.splitlines()
    assert out[0] == f"{old} moved to {new}; the old name is removed in femodal 0.3"
    assert out[1] == "True"


@pytest.mark.parametrize(
    "package, name",
    [
        ("femodal.geometry", "DEFAULT_PART"),
        ("femodal.basis", "MODE_FIELDS"),
        ("femodal.wheel", "SHIPPED_PROFILES"),
        ("femodal.wheelset", "EXAMPLE_WHEELSET"),
    ],
)
def test_a_module_that_became_a_package_serves_its_names(package, name):
    inner = {"geometry": "section", "basis": "modal", "wheel": "design", "wheelset": "design"}
    module = importlib.import_module(package)
    home = importlib.import_module(f"{package}.{inner[package.split('.')[1]]}")
    assert getattr(module, name) is getattr(home, name)
