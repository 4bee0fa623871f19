"""Moved names keep working for one release and warn (femodal.deprecation)."""

import importlib
import sys

import pytest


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
        ("femodal.basis", "femodal.basis_files", "save_basis"),
        ("femodal.classify", "femodal.ladder", "fill_ladder"),
    ],
)
def test_a_moved_name_warns_and_is_the_same_object(old, new, name):
    with pytest.warns(DeprecationWarning, match=f"{new}.{name}"):
        value = getattr(importlib.import_module(old), name)
    assert value is getattr(importlib.import_module(new), name)
    with pytest.raises(AttributeError):
        importlib.import_module(old).no_such_name
