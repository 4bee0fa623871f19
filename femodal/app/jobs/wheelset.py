"""The ``femodal wheelset`` job file: TOML tables to a checked
:class:`~femodal.wheelset.job.WheelsetJob` (SI units; schema in ``femodal wheelset --help``)."""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any, Mapping

from ...fe.bearings import BearingSprings
from ...fe.mesh import MeshSpec
from ...wheelset.design import AxleDesign, BrakeDisc, WheelsetDesign
from ...wheelset.job import WheelsetJob
from .tables import (
    build_from_table,
    check_keys,
    load_job_file,
    material_from_table,
    table_array,
    typed_value,
)
from .wheel import wheel_design

__all__ = ["parse_wheelset_job", "load_wheelset_job"]

TABLES = [
    "wheelset",
    "axle",
    "wheels",
    "right_wheel",
    "left_wheel",
    "mesh",
    "solve",
    "bearings",
    "flexible_body",
    "discs",
]


def parse_wheelset_job(data: Mapping[str, Any], base: Path = Path(".")) -> WheelsetJob:
    """A checked wheelset job from a parsed TOML mapping.

    Parameters
    ----------
    data : mapping
        The tables ``[wheelset]`` (``back_to_back_m``), ``[axle]``, ``[wheels]`` (both wheels),
        ``[right_wheel]`` and ``[left_wheel]`` (each overrides ``[wheels]`` for its side),
        ``[mesh]``, ``[solve]`` (``f_max_hz``, ``n_max``), ``[bearings]`` (present: on axle
        boxes), ``[flexible_body]`` (``journals``, default true; ``seat``, "rigid" or
        "distributing") and ``[[discs]]`` (brake
        discs, each a :class:`~femodal.wheelset.design.BrakeDisc` with an optional
        ``[discs.material]``).
    base : Path
        Folder that relative profile paths are resolved against.

    Returns
    -------
    WheelsetJob
        The job; an :class:`~femodal.errors.InputError` naming the field otherwise.
    """
    check_keys(data, TABLES, "top level")
    both = dict(data.get("wheels", {}))
    wheels = {
        side: wheel_design({**both, **data.get(f"{side}_wheel", {})}, base, f"{side}_wheel")
        for side in ("right", "left")
    }
    setup = data.get("wheelset", {})
    check_keys(setup, ["back_to_back_m"], "wheelset")
    default = WheelsetDesign()
    design = WheelsetDesign(
        discs=_discs(data.get("discs", [])),
        axle=build_from_table(AxleDesign, data.get("axle", {}), "axle", skip=("material",)),
        right=wheels["right"],
        left=wheels["left"],
        back_to_back_m=typed_value(
            setup.get("back_to_back_m", default.back_to_back_m),
            default.back_to_back_m,
            "[wheelset] back_to_back_m",
        ),
    )
    solve = data.get("solve", {})
    check_keys(solve, ["f_max_hz", "n_max"], "solve")
    job = WheelsetJob(
        design=design,
        mesh=build_from_table(MeshSpec, data.get("mesh", {}), "mesh").check(),
        bearings=(
            build_from_table(BearingSprings, data["bearings"], "bearings")
            if "bearings" in data
            else None
        ),
    )
    body = data.get("flexible_body", {})
    check_keys(body, ["journals", "seat"], "flexible_body")
    return dataclasses.replace(
        job,
        journals=typed_value(
            body.get("journals", job.journals), job.journals, "[flexible_body] journals"
        ),
        seat=typed_value(body.get("seat", job.seat), job.seat, "[flexible_body] seat"),
        f_max_hz=typed_value(solve.get("f_max_hz", job.f_max_hz), job.f_max_hz, "[solve] f_max_hz"),
        n_max=typed_value(solve.get("n_max", job.n_max), job.n_max, "[solve] n_max"),
    ).check()


def _discs(tables) -> tuple[BrakeDisc, ...]:
    discs = []
    for k, (where, t) in enumerate(table_array(tables, "discs", "disc")):
        material = t.pop("material", None)
        disc = build_from_table(BrakeDisc, t, where, skip=("material",))
        if material is not None:
            disc = dataclasses.replace(
                disc, material=material_from_table(material, f"disc {k + 1}", f"{where}.material")
            )
        discs.append(disc)
    return tuple(discs)


def load_wheelset_job(path: str | Path) -> WheelsetJob:
    """Read and parse a wheelset job TOML file (paths relative to the file)."""
    return load_job_file(parse_wheelset_job, path)
