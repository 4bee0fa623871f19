"""The ``femodal rail`` job file: TOML tables to a checked :class:`~femodal.rail.job.RailJob`
(SI units; schema in ``femodal rail --help``)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

from ...fe.mesh import MeshSpec
from ...rail import (
    RAIL_MESH,
    RAIL_STEEL,
    SHIPPED_RAILS,
    PadSpec,
    RailSolve,
    RailSpec,
    check_rail_solve,
    check_rail_spec,
)
from ...rail.job import RailJob
from .tables import (
    build_from_table,
    check_keys,
    load_job_file,
    material_from_table,
    number_list,
    shipped_or_path,
)

__all__ = ["parse_rail_job", "load_rail_job", "EXAMPLE_RAIL_CONFIG"]

EXAMPLE_RAIL_CONFIG = Path(__file__).resolve().parents[3] / "examples" / "rail_60e1_pads.toml"
"""The example's TOML twin in a source checkout (not installed;
:func:`femodal.rail.job.example_rail_job` is
the built-in job)."""


def parse_rail_job(data, base: Path = Path(".")) -> RailJob:
    """A :class:`RailJob` from a parsed TOML mapping (paths relative to ``base``), every value
    checked."""
    check_keys(data, ["rail", "pad", "mesh", "solve"], "top level")
    table = dict(data.get("rail", {}))
    material = (
        material_from_table(table.pop("material"), "rail_steel", "rail.material")
        if "material" in table
        else RAIL_STEEL
    )
    if "outline" in table:
        table["outline"] = shipped_or_path(table["outline"], SHIPPED_RAILS, base, "[rail] outline")
    if "response_y_m" in table:
        table["response_y_m"] = number_list(table["response_y_m"], None, "[rail] response_y_m")
    pad = build_from_table(PadSpec, data["pad"], "pad") if "pad" in data else None
    spec = dataclasses.replace(
        build_from_table(RailSpec, table, "rail", skip=("material", "pad")),
        material=material,
        pad=pad,
    )
    mesh = build_from_table(
        MeshSpec, {**dataclasses.asdict(RAIL_MESH), **data.get("mesh", {})}, "mesh"
    ).check()
    solve = check_rail_solve(build_from_table(RailSolve, data.get("solve", {}), "solve"))
    return RailJob(spec=check_rail_spec(spec), mesh=mesh, solve=solve)


def load_rail_job(path: str | Path) -> RailJob:
    """Read and parse a rail job TOML file (paths relative to the file)."""
    return load_job_file(parse_rail_job, path)
