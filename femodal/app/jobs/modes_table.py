"""Tabulated wheel modes in squeal jobs: ``[[wheel.modes]]`` tables or ``[wheel] modes_csv``.

TOML, one table per mode (SI units)::

    [[wheel.modes]]
    label = "(6,0)"
    f_hz = 3611.8
    damping = 1e-4                  # viscous damping ratio
    modal_mass_kg = 1.0
    side = "right"                  # the wheel the shapes are for (converted if the job's differs)
    # per contact: directions 1 ... 6
    shapes = { tread = [0.0, 0.1038, 0.0116, -0.8912, 0.0, 0.0] }

CSV: columns ``label, f_hz, damping, modal_mass_kg`` (``side`` optional) and ``<contact>.<d>`` for
d in 1 ... 6 (missing directions are zero).
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Mapping

from ...errors import InputError
from ...rom.contact.point import ContactOutput
from ...rom.tabulated import TABLE_DIRECTIONS, TabulatedMode
from .tables import check_keys, number_list

__all__ = ["parse_modes_table", "read_modes_csv", "write_modes_table"]


def _number(value, name: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"{name} = {value!r} must be a number (SI units).")
    return float(value)


def parse_modes_table(tables, where: str = "wheel.modes") -> tuple[TabulatedMode, ...]:
    """Tabulated modes from the ``[[wheel.modes]]`` tables, every value checked."""
    out = []
    for i, t in enumerate(tables):
        w = f"{where}[{i}]"
        check_keys(t, ["label", "f_hz", "damping", "modal_mass_kg", "side", "shapes"], w)
        for key in ("f_hz", "damping", "shapes"):
            if key not in t:
                raise InputError(f"[{w}]: missing '{key}'.")
        if not isinstance(t["shapes"], Mapping) or not t["shapes"]:
            raise InputError(
                f"[{w}] shapes must be a table of contact name = [6 numbers] (directions 1 ... 6)."
            )
        shapes = {
            name: dict(
                zip(TABLE_DIRECTIONS, number_list(v, len(TABLE_DIRECTIONS), f"[{w}] shapes.{name}"))
            )
            for name, v in t["shapes"].items()
        }
        out.append(
            TabulatedMode(
                label=str(t.get("label", f"mode {i + 1}")),
                f_hz=_number(t["f_hz"], f"[{w}] f_hz"),
                damping=_number(t["damping"], f"[{w}] damping"),
                modal_mass_kg=_number(t.get("modal_mass_kg", 1.0), f"[{w}] modal_mass_kg"),
                side=str(t.get("side", "right")),
                shapes=shapes,
            )
        )
    return tuple(out)


def read_modes_csv(path: str | Path) -> tuple[TabulatedMode, ...]:
    """Tabulated modes from a CSV file (module docstring)."""
    try:
        rows = list(csv.DictReader(Path(path).open()))
    except OSError as exc:
        raise InputError(f"[wheel] modes_csv '{path}': cannot be read ({exc.strerror}).") from exc
    if not rows:
        raise InputError(f"[wheel] modes_csv '{path}': no rows.")
    contacts = sorted({ContactOutput.parse(c).contact for c in rows[0] if "." in c})
    out = []
    for k, r in enumerate(rows):

        def num(key, default=None):
            value = r.get(key, "") or default
            try:
                return float(value)
            except (TypeError, ValueError) as exc:
                raise InputError(
                    f"[wheel] modes_csv '{path}' row {k + 1}: {key} = {r.get(key)!r} must be a "
                    f"number."
                ) from exc

        shapes = {c: {d: num(f"{c}.{d}", 0.0) for d in TABLE_DIRECTIONS} for c in contacts}
        out.append(
            TabulatedMode(
                label=r.get("label") or f"mode {k + 1}",
                f_hz=num("f_hz"),
                damping=num("damping"),
                modal_mass_kg=num("modal_mass_kg", 1.0),
                side=r.get("side") or "right",
                shapes=shapes,
            )
        )
    return tuple(out)


def write_modes_table(modes, contact: str) -> str:
    """TOML text of ``[[wheel.modes]]`` tables for ``modes`` (TabulatedMode) at one contact."""
    lines = []
    for m in modes:
        comps = ", ".join(repr(float(m.shapes[contact].get(d, 0.0))) for d in TABLE_DIRECTIONS)
        lines += [
            "[[wheel.modes]]",
            f'label = "{m.label}"',
            f"f_hz = {m.f_hz!r}",
            f"damping = {m.damping!r}",
            f"modal_mass_kg = {m.modal_mass_kg!r}",
            f'side = "{m.side}"',
            f"shapes = {{ {contact} = [{comps}] }}",
            "",
        ]
    return "\n".join(lines)
