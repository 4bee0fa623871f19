"""The ``femodal wheel`` job file: TOML tables to a :class:`WheelJob` (the section, mesh sizes,
solve options and damping overrides), checked by the library's own checks (SI units)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ...basis.solve import SolveOptions, check_damping, check_solve_options
from ...errors import InputError
from ...fe.mesh import MeshSpec
from ...geometry.section import (
    BoundaryPart,
    Region,
    Section,
    hub_bore_part,
    outline_chain,
    read_outline_csv,
    validate_outline,
    validate_section,
)
from ...materials import STEEL, Material
from ...wheel.design import SHIPPED_PROFILES, WheelDesign, build_wheel_section
from ...wheel.job import WheelJob
from .tables import (
    build_from_table,
    check_keys,
    load_job_file,
    material_from_table,
    number_list,
    point_list,
    shipped_or_path,
)

__all__ = ["parse_job", "load_job", "wheel_design", "EXAMPLE_CONFIG"]

EXAMPLE_CONFIG = Path(__file__).resolve().parents[3] / "examples" / "wheel_920_s1002.toml"
"""The example's TOML twin in a source checkout (not installed;
:func:`femodal.wheel.job.example_job` is the
built-in job)."""


def _outline(table: Mapping[str, Any], base: Path, where: str) -> np.ndarray:
    if ("outline" in table) == ("outline_csv" in table):
        raise InputError(
            f"[{where}]: give exactly one of 'outline' (list of [r, z] in metres) or 'outline_csv'."
        )
    if "outline_csv" in table:
        return read_outline_csv(base / table["outline_csv"])
    return validate_outline(table["outline"], where=f"[{where}] outline")


def _section(table: Mapping[str, Any], materials: dict[str, Material], base: Path) -> Section:
    check_keys(
        table,
        ["outline", "outline_csv", "material", "regions", "parts", "contact_point", "refine_parts"],
        "section",
    )
    if "regions" in table:
        regions = []
        for i, reg in enumerate(table["regions"]):
            where = f"section.regions[{i}]"
            check_keys(reg, ["name", "material", "outline", "outline_csv"], where)
            if "name" not in reg or "material" not in reg:
                raise InputError(f"[{where}]: needs 'name' and 'material'.")
            regions.append(
                Region(
                    name=str(reg["name"]),
                    outline=_outline(reg, base, where),
                    material=str(reg["material"]),
                )
            )
    else:
        material = str(table.get("material", STEEL.name))
        regions = [
            Region(name="section", outline=_outline(table, base, "section"), material=material)
        ]
    parts = []
    for i, part in enumerate(table.get("parts", [])):
        where = f"section.parts[{i}]"
        check_keys(part, ["name", "points", "between"], where)
        if ("points" in part) == ("between" in part):
            raise InputError(
                f"[{where}]: give 'points' (the part's chain) or 'between' (its two ends), "
                "[r, z] in metres."
            )
        if "between" in part:
            ends = point_list(part["between"], f"[{where}] between")
            if len(ends) != 2:
                raise InputError(f"[{where}] between must be two [r, z] points (the part's ends).")
            outline = max((r.outline for r in regions), key=lambda o: np.ptp(o[:, 0]))
            points = outline_chain(outline, ends[0], ends[1])
        else:
            points = point_list(part["points"], f"[{where}] points")
        parts.append(BoundaryPart(name=str(part["name"]), points=points))
    if not any(p.name == "hub_bore" for p in parts):
        parts += [bore for bore in [hub_bore_part(regions)] if bore is not None]
    if "contact_point" not in table:
        raise InputError(
            "[section]: missing 'contact_point' = [r, z] in metres (a point of the tread outline)."
        )
    used = {r.material for r in regions}
    mats = {k: v for k, v in materials.items() if k in used}
    section = Section(
        regions=tuple(regions),
        materials=mats,
        parts=tuple(parts),
        contact_point=number_list(table["contact_point"], 2, "[section] contact_point"),
        refine_parts=tuple(table.get("refine_parts", ("tread", "flange"))),
    )
    return validate_section(section)


def wheel_design(table: Mapping[str, Any], base: Path, where: str = "wheel") -> WheelDesign:
    """A :class:`WheelDesign` from a ``[wheel]``-like table (its profile path relative to
    ``base``), every value checked; an InputError naming ``[where] field`` otherwise."""
    table = dict(table)
    material = (
        material_from_table(table.pop("material"), where, f"{where}.material")
        if "material" in table
        else STEEL
    )
    if "profile" in table:
        table["profile"] = shipped_or_path(
            table["profile"], SHIPPED_PROFILES, base, f"[{where}] profile"
        )
    return dataclasses.replace(
        build_from_table(WheelDesign, table, where, skip=("material",)), material=material
    )


def parse_job(data: Mapping[str, Any], base: Path = Path(".")) -> WheelJob:
    """Build a :class:`WheelJob` from a parsed TOML mapping; paths are relative to ``base``."""
    check_keys(data, ["wheel", "section", "materials", "mesh", "solve", "damping"], "top level")
    if ("wheel" in data) == ("section" in data):
        raise InputError(
            "config: give exactly one of [wheel] (parametric wheel) or [section] (outline)."
        )
    materials = {STEEL.name: STEEL}
    for key, table in data.get("materials", {}).items():
        materials[key] = material_from_table(table, key, f"materials.{key}")
    design = None
    if "wheel" in data:
        design = wheel_design(data["wheel"], base)
        section = build_wheel_section(design)
    else:
        section = _section(data["section"], materials, base)
    mesh = build_from_table(MeshSpec, data.get("mesh", {}), "mesh").check()
    solve = check_solve_options(build_from_table(SolveOptions, data.get("solve", {}), "solve"))
    damping = check_damping(data.get("damping", {}))
    return WheelJob(section=section, mesh=mesh, solve=solve, damping=damping, design=design)


def load_job(path: str | Path) -> WheelJob:
    """Read and parse a wheel job TOML file (paths relative to the file)."""
    return load_job_file(parse_job, path)
