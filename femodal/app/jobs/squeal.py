"""The ``femodal squeal`` job file: TOML tables to a checked
:class:`~femodal.rom.squeal.scenario.SquealScenario` (SI units; schema in ``femodal squeal
--help``)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Mapping

from ...errors import InputError
from ...rail.section import SHIPPED_RAILS
from ...rom.contact.inputs import ContactInput, FrictionInput
from ...rom.squeal.inputs import ProfileContactInput, RailInput, WheelInput
from ...rom.squeal.scenario import SquealScenario
from ...wheel.design import SHIPPED_PROFILES
from .modes_table import parse_modes_table, read_modes_csv
from .sound import parse_sound_table
from .tables import (
    build_from_table,
    check_keys,
    load_job_file,
    number_list,
    shipped_or_path,
    table_array,
)

__all__ = ["parse_squeal_job", "load_squeal_job"]

CONTACT_LISTS = [("offset_m", 3), ("semi_axes_m", 2), ("creepage", 3), ("point_rz", 2)]


def _resolved(value: str | None, base: Path) -> str | None:
    return str((base / value).resolve()) if value else None


def _wheel(table: Mapping[str, Any], base: Path) -> WheelInput:
    wheel = build_from_table(WheelInput, table, "wheel")
    return dataclasses.replace(
        wheel,
        **{key: _resolved(getattr(wheel, key), base) for key in ("basis", "modes_csv", "ema")},
    )


def _contacts(tables) -> tuple[ContactInput, ...]:
    contacts = []
    for where, t in table_array(tables, "contacts", "contact"):
        for name, length in CONTACT_LISTS:
            if name in t:
                t[name] = number_list(t[name], length, f"[{where}] {name}")
        contacts.append(build_from_table(ContactInput, t, where).check())
    return tuple(contacts)


def _profile_contact(table: Mapping[str, Any], base: Path) -> ProfileContactInput:
    c = build_from_table(ProfileContactInput, table, "contact")
    if not c.from_profiles:
        return c.check()  # refuses profile fields that would go unused
    return dataclasses.replace(
        c,
        profile=shipped_or_path(c.profile, SHIPPED_PROFILES, base, "[contact] profile"),
        rail=shipped_or_path(c.rail, SHIPPED_RAILS, base, "[contact] rail"),
    ).check()


def parse_squeal_job(data: Mapping[str, Any], base: Path = Path(".")) -> SquealScenario:
    """A checked squeal scenario from a parsed TOML mapping.

    Parameters
    ----------
    data : mapping
        The TOML tables ``[wheel]`` (with ``[[wheel.modes]]``), ``[rail]``, ``[friction]``,
        ``[[contacts]]``, ``[contact]`` and ``[sound]``.
    base : Path
        Folder that relative paths are resolved against.

    Returns
    -------
    SquealScenario
        The scenario; an :class:`~femodal.errors.InputError` naming the field otherwise.
    """
    check_keys(data, ["wheel", "rail", "friction", "contacts", "contact", "sound"], "top level")
    wheel_table = dict(data.get("wheel", {}))
    tables = wheel_table.pop("modes", None)
    wheel = _wheel(wheel_table, base)
    if sum(bool(x) for x in (wheel.basis, wheel.modes_csv, tables)) > 1:
        raise InputError("[wheel]: give one of basis, modes_csv or [[wheel.modes]].")
    if wheel.ema and (wheel.modes_csv or tables):
        raise InputError(
            "[wheel] ema calibrates a basis (its measured modes pair with the basis's modes); "
            "a mode table is already the measured wheel: drop ema or give a basis."
        )
    wheel_modes = (
        parse_modes_table(tables)
        if tables
        else read_modes_csv(wheel.modes_csv)
        if wheel.modes_csv
        else ()
    )
    rail = build_from_table(RailInput, data.get("rail", {}), "rail").check()
    rail = dataclasses.replace(rail, file=_resolved(rail.file, base))
    scenario = SquealScenario(
        wheel=wheel.check(),
        rail=rail,
        friction=build_from_table(FrictionInput, data.get("friction", {}), "friction").check(),
        contacts=_contacts(data.get("contacts", [{}])),
        contact=_profile_contact(data.get("contact", {}), base),
        wheel_modes=wheel_modes,
        sound=parse_sound_table(data["sound"]) if "sound" in data else None,
    )
    return scenario.check()


def load_squeal_job(path: str | Path) -> SquealScenario:
    """Read and parse a squeal job TOML file (paths relative to the file)."""
    return load_job_file(parse_squeal_job, path)
