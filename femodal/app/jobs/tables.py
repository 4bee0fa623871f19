"""TOML job files: reading, unknown-key checks and typed fields (the schemas are in each job
module).

Every number is SI; unknown tables and keys are errors naming the table, the key and the allowed
keys.
"""

from __future__ import annotations

import dataclasses
import tomllib
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ...errors import InputError
from ...materials import Material

__all__ = [
    "check_keys",
    "build_from_table",
    "material_from_table",
    "read_toml",
    "number_list",
    "relative_path",
    "point_list",
]


def _fields(cls) -> dict[str, dataclasses.Field]:
    return {f.name: f for f in dataclasses.fields(cls)}


def check_keys(table: Mapping[str, Any], allowed, where: str) -> None:
    """Refuse keys of ``table`` not in ``allowed``, naming the table ``where`` and the allowed
    keys; refuse a ``table`` that is no table (a number, a list, an array of tables)."""
    if not isinstance(table, Mapping):
        shape = (
            "an array of tables"
            if isinstance(table, list) and table and all(isinstance(x, Mapping) for x in table)
            else repr(table)
        )
        raise InputError(
            f"[{where}] must be a table, not {shape}: write a [{where}] header and its keys "
            f"below it (allowed keys: {sorted(allowed)})."
        )
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise InputError(f"[{where}]: unknown key(s) {unknown}; allowed keys: {sorted(allowed)}.")


def build_from_table(cls, table: Mapping[str, Any], where: str, skip=()):
    """A dataclass ``cls`` from a TOML table: unknown keys refused, numbers checked against
    defaults."""
    allowed = [k for k in _fields(cls) if k not in skip]
    check_keys(table, allowed, where)
    values = {}
    for key, value in table.items():
        f = _fields(cls)[key]
        if f.default is None and "str" in str(f.type) and not isinstance(value, str):
            raise InputError(f"[{where}] {key} = {value!r} must be a string (a file path).")
        values[key] = typed_value(value, f.default, f"[{where}] {key}")
    return cls(**values)


def table_array(tables, name: str, what: str) -> list[tuple[str, dict]]:
    """The entries of an array of tables ``[[name]]`` as (``name[k]``, a copy of the table); an
    InputError naming it for anything else. ``what`` says what the tables hold."""
    if not isinstance(tables, list):
        raise InputError(f"[[{name}]] = {tables!r} must be an array of tables ([[{name}]] blocks).")
    entries = []
    for k, table in enumerate(tables):
        where = f"{name}[{k}]"
        if not isinstance(table, Mapping):
            raise InputError(f"[{where}] = {table!r} must be a table of {what} fields.")
        entries.append((where, dict(table)))
    return entries


def typed_value(value, default, name: str):
    """``value`` converted to the type of the field's ``default`` (bool, int, float, str), or an
    InputError naming the field."""
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise InputError(f"{name} = {value!r} must be true or false.")
        return value
    if isinstance(default, (int, float)):
        if not isinstance(value, (int, float)) or isinstance(value, bool):
            raise InputError(f"{name} = {value!r} must be a number.")
        if isinstance(default, int):
            if not float(value).is_integer():
                raise InputError(f"{name} = {value!r} must be a whole number.")
            return int(value)
        return float(value)
    if isinstance(default, str) and not isinstance(value, str):
        raise InputError(f"{name} = {value!r} must be a string.")
    return value


def material_from_table(table: Mapping[str, Any], name: str, where: str) -> Material:
    check_keys(table, ["name", "E", "nu", "rho"], where)
    missing = [k for k in ("E", "nu", "rho") if k not in table]
    if missing:
        raise InputError(f"[{where}]: missing key(s) {missing} (E in Pa, nu, rho in kg/m^3).")
    values = {k: typed_value(table[k], 1.0, f"[{where}] {k}") for k in ("E", "nu", "rho")}
    return Material(name=str(table.get("name", name)), **values)


def shipped_or_path(value, shipped, base: Path, name: str) -> str:
    """A shipped name (a key of ``shipped``) as it is, or a file path resolved against ``base``;
    an InputError naming ``name`` for anything else."""
    if not isinstance(value, str):
        raise InputError(
            f"{name} = {value!r} must be a shipped name {sorted(shipped)} or a file path."
        )
    return value if value in shipped else str((base / value).resolve())


def load_job_file(parse, path: str | Path):
    """Read the TOML job file ``path`` and parse it with ``parse(data, base=folder)``: relative
    paths inside it are relative to the file."""
    return parse(read_toml(path), base=Path(path).parent)


def job_files(path: str | Path | None) -> list[Path]:
    """The files a job reads: the TOML file ``path`` and every string value in it that names an
    existing file (relative to the job file's folder); none for a built-in example (None)."""
    if path is None:
        return []
    path = Path(path)
    files, stack = [path], [read_toml(path)]
    while stack:
        value = stack.pop()
        if isinstance(value, dict):
            stack.extend(value.values())
        elif isinstance(value, list):
            stack.extend(value)
        elif isinstance(value, str) and value and (path.parent / value).is_file():
            files.append(path.parent / value)
    return files


def read_toml(path: str | Path) -> dict:
    """Parse a TOML config file, turning read and syntax errors into :class:`InputError`."""
    path = Path(path)
    try:
        return tomllib.loads(path.read_text())
    except OSError as exc:
        raise InputError(f"config file '{path}': cannot be read ({exc.strerror}).") from exc
    except UnicodeDecodeError:
        raise InputError(
            f"config file '{path}': not a text file; give a TOML job file (UTF-8 text)."
        ) from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"config file '{path}': not valid TOML ({exc}).") from exc


def number_list(value, length: int | None, name: str) -> tuple[float, ...]:
    """A list of numbers (of ``length`` when given) as a tuple of floats, or an InputError."""
    ok = isinstance(value, (list, tuple)) and all(
        isinstance(v, (int, float)) and not isinstance(v, bool) for v in value
    )
    if not ok or (length is not None and len(value) != length):
        size = f"{length} numbers" if length is not None else "numbers"
        raise InputError(f"{name} = {value!r} must be a list of {size} (SI units).")
    return tuple(float(v) for v in value)


def relative_path(value, base: Path, name: str) -> str:
    """A path string from a job file, resolved against the file's folder ``base``."""
    if not isinstance(value, str) or not value:
        raise InputError(f"{name} = {value!r} must be a file path (a string).")
    return str((base / value).resolve())


def point_list(value, name: str):
    """A list of [a, b] pairs as an (n, 2) float array, or an InputError naming the field."""
    try:
        pts = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} = {value!r} must be a list of [r, z] pairs in metres.") from exc
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2 or not np.all(np.isfinite(pts)):
        raise InputError(f"{name} must be a list of at least two [r, z] pairs in metres.")
    return pts
