"""Wheel job configuration from TOML (SI units, metres); unknown keys are errors.

Schema (every table optional except one of ``[wheel]`` or ``[section]``)::

    [wheel]                       # parametric wheel, fields of femodal.wheel.WheelDesign
    nominal_radius_m = 0.46
    profile = "S1002"             # or a path to a .prw file (relative to the config file)
    ...
    [wheel.material]              # name, E (Pa), nu, rho (kg/m^3); default steel
    [section]                     # or: an arbitrary outline
    outline_csv = "wheel.csv"     # or outline = [[r, z], ...] in metres
    material = "steel"            # key into [materials]
    contact_point = [0.46, 0.0]   # (r, z) in metres, on the outline
    [[section.regions]]           # or several regions (multi-material): name, material, outline/outline_csv
    [[section.parts]]             # named boundary chains: name, points = [[r, z], ...]
    [materials.NAME]              # E, nu, rho
    [mesh]                        # size_m, tread_size_m, tread_band_m
    [solve]                       # f_max_hz, n_max, boundary ("clamped" | "free"), rotation_method,
                                  # fit_radius_m, family_rule ("auto" | "energy" | "contact")
    [damping]                     # "(2,0)" = 1e-4, or family = zeta
"""

from __future__ import annotations

import dataclasses
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from .errors import InputError
from .geometry import BoundaryPart, Region, Section, read_outline_csv, validate_outline, validate_section
from .materials import STEEL, Material
from .mesh import MeshSpec
from .wheel import EXAMPLE_WHEEL, SHIPPED_PROFILES, WheelDesign, build_wheel_section

__all__ = ["SolveOptions", "WheelJob", "load_job", "parse_job", "read_toml", "example_job", "EXAMPLE_CONFIG"]

EXAMPLE_CONFIG = Path(__file__).resolve().parent.parent / "examples" / "wheel_920_s1002.toml"
"""The example's TOML twin in a source checkout (not installed; :func:`example_job` is the built-in job)."""


@dataclass(frozen=True, kw_only=True)
class SolveOptions:
    """Eigen-solution options: frequency limit (Hz), harmonics, boundary, rotation method."""

    f_max_hz: float = 10000.0
    n_max: int = 12
    boundary: str = "clamped"
    rotation_method: str = "fit"
    fit_radius_m: float = 0.02
    family_rule: str = "auto"


@dataclass(frozen=True, kw_only=True)
class WheelJob:
    """A parsed wheel job: the section, mesh sizes, solve options and damping overrides."""

    section: Section
    mesh: MeshSpec = MeshSpec()
    solve: SolveOptions = SolveOptions()
    damping: Mapping[str, float] = field(default_factory=dict)
    design: WheelDesign | None = None


def _fields(cls) -> dict[str, dataclasses.Field]:
    return {f.name: f for f in dataclasses.fields(cls)}


def check_keys(table: Mapping[str, Any], allowed, where: str) -> None:
    """Refuse keys of ``table`` not in ``allowed``, naming the table ``where`` and the allowed keys."""
    unknown = sorted(set(table) - set(allowed))
    if unknown:
        raise InputError(f"[{where}]: unknown key(s) {unknown}; allowed keys: {sorted(allowed)}.")


def build_from_table(cls, table: Mapping[str, Any], where: str, skip=()):
    """A dataclass ``cls`` from a TOML table: unknown keys refused, numbers checked against defaults."""
    allowed = [k for k in _fields(cls) if k not in skip]
    check_keys(table, allowed, where)
    values = {}
    for key, value in table.items():
        default = _fields(cls)[key].default
        if isinstance(default, (int, float)) and not isinstance(default, bool):
            if not isinstance(value, (int, float)) or isinstance(value, bool):
                raise InputError(f"[{where}] {key} = {value!r} must be a number.")
            value = type(default)(value) if isinstance(default, float) or float(value).is_integer() else value
        values[key] = value
    return cls(**values)


def _material(table: Mapping[str, Any], name: str, where: str) -> Material:
    check_keys(table, ["name", "E", "nu", "rho"], where)
    missing = [k for k in ("E", "nu", "rho") if k not in table]
    if missing:
        raise InputError(f"[{where}]: missing key(s) {missing} (E in Pa, nu, rho in kg/m^3).")
    return Material(name=str(table.get("name", name)), E=float(table["E"]), nu=float(table["nu"]), rho=float(table["rho"]))


def _outline(table: Mapping[str, Any], base: Path, where: str) -> np.ndarray:
    if ("outline" in table) == ("outline_csv" in table):
        raise InputError(f"[{where}]: give exactly one of 'outline' (list of [r, z] in metres) or 'outline_csv'.")
    if "outline_csv" in table:
        return read_outline_csv(base / table["outline_csv"])
    return validate_outline(table["outline"], where=f"[{where}] outline")


def _section(table: Mapping[str, Any], materials: dict[str, Material], base: Path) -> Section:
    check_keys(table, ["outline", "outline_csv", "material", "regions", "parts", "contact_point", "refine_parts"], "section")
    if "regions" in table:
        regions = []
        for i, reg in enumerate(table["regions"]):
            where = f"section.regions[{i}]"
            check_keys(reg, ["name", "material", "outline", "outline_csv"], where)
            if "name" not in reg or "material" not in reg:
                raise InputError(f"[{where}]: needs 'name' and 'material'.")
            regions.append(Region(name=str(reg["name"]), outline=_outline(reg, base, where), material=str(reg["material"])))
    else:
        material = str(table.get("material", STEEL.name))
        regions = [Region(name="section", outline=_outline(table, base, "section"), material=material)]
    parts = []
    for i, part in enumerate(table.get("parts", [])):
        check_keys(part, ["name", "points"], f"section.parts[{i}]")
        parts.append(BoundaryPart(name=str(part["name"]), points=np.asarray(part["points"], dtype=float)))
    outline_all = np.vstack([r.outline for r in regions])
    if not any(p.name == "hub_bore" for p in parts):
        r_min = outline_all[:, 0].min()
        bore = outline_all[np.abs(outline_all[:, 0] - r_min) < 1e-9]
        if len(bore) >= 2:
            parts.append(BoundaryPart(name="hub_bore", points=bore[np.argsort(bore[:, 1])]))
    if "contact_point" not in table:
        raise InputError("[section]: missing 'contact_point' = [r, z] in metres (a point of the tread outline).")
    used = {r.material for r in regions}
    mats = {k: v for k, v in materials.items() if k in used}
    section = Section(
        regions=tuple(regions), materials=mats, parts=tuple(parts),
        contact_point=tuple(float(v) for v in table["contact_point"]),
        refine_parts=tuple(table.get("refine_parts", ("tread", "flange"))),
    )
    return validate_section(section)


def parse_job(data: Mapping[str, Any], base: Path = Path(".")) -> WheelJob:
    """Build a :class:`WheelJob` from a parsed TOML mapping; paths are relative to ``base``."""
    check_keys(data, ["wheel", "section", "materials", "mesh", "solve", "damping"], "top level")
    if ("wheel" in data) == ("section" in data):
        raise InputError("config: give exactly one of [wheel] (parametric wheel) or [section] (outline).")
    materials = {STEEL.name: STEEL}
    for key, table in data.get("materials", {}).items():
        materials[key] = _material(table, key, f"materials.{key}")
    design = None
    if "wheel" in data:
        table = dict(data["wheel"])
        material = _material(table.pop("material"), "wheel", "wheel.material") if "material" in table else STEEL
        if "profile" in table and table["profile"] not in SHIPPED_PROFILES:
            table["profile"] = str((base / table["profile"]).resolve())
        design = dataclasses.replace(build_from_table(WheelDesign, table, "wheel", skip=("material",)), material=material)
        section = build_wheel_section(design)
    else:
        section = _section(data["section"], materials, base)
    mesh = build_from_table(MeshSpec, data.get("mesh", {}), "mesh")
    solve = build_from_table(SolveOptions, data.get("solve", {}), "solve")
    damping = {}
    for key, value in data.get("damping", {}).items():
        if not isinstance(value, (int, float)) or not (0 <= value < 1):
            raise InputError(f"[damping] '{key}' = {value!r} must be a viscous damping ratio between 0 and 1.")
        damping[key] = float(value)
    return WheelJob(section=section, mesh=mesh, solve=solve, damping=damping, design=design)


def example_job() -> WheelJob:
    """The built-in example: the 920 mm S1002 wheel with default mesh and solve options."""
    return WheelJob(section=build_wheel_section(EXAMPLE_WHEEL), design=EXAMPLE_WHEEL)


def read_toml(path: str | Path) -> dict:
    """Parse a TOML config file, turning read and syntax errors into :class:`InputError`."""
    path = Path(path)
    try:
        return tomllib.loads(path.read_text())
    except OSError as exc:
        raise InputError(f"config file '{path}': cannot be read ({exc.strerror}).") from exc
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"config file '{path}': not valid TOML ({exc}).") from exc


def load_job(path: str | Path) -> WheelJob:
    """Read and parse a wheel job TOML file."""
    return parse_job(read_toml(path), base=Path(path).parent)
