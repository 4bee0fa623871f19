"""The tables of each job file (wheel, wheelset, rail here; contact, squeal and study in
:mod:`.schema_rom`), made from the dataclasses their parsers build
(:mod:`femodal.app.jobs.schema`); keys that no dataclass holds are listed with the parsers'
defaults."""

from __future__ import annotations

import dataclasses

from ...basis.solve import SolveOptions
from ...fe.bearings import MAX_STIFFNESS, BearingSprings
from ...fe.mesh import MeshSpec
from ...materials import Material
from ...rail.job import RAIL_MESH, PadSpec, RailSolve, RailSpec
from ...wheel.design import WheelDesign
from ...wheelset.design import (
    AXLE_RANGES_M,
    HUB_LENGTH_M,
    WHEEL_RADIUS_M,
    AxleDesign,
    BrakeDisc,
    WheelsetDesign,
)
from ...wheelset.job import WheelsetJob
from ...wheelset.journals import SEATS
from .schema import (
    NON_NEGATIVE,
    POSITIVE,
    WILDCARD,
    Key,
    Range,
    Table,
    dataclass_keys,
)

__all__ = ["wheel_tables", "wheelset_tables", "rail_tables"]

FRACTION = Range(0.0, 1.0, high_open=True)
POISSON = Range(-1.0, 0.5, low_open=True, high_open=True)

MATERIAL = dataclass_keys(
    Material,
    ranges={"E": POSITIVE, "nu": POISSON, "rho": POSITIVE},
    required=("E", "nu", "rho"),
)
WHEEL_RANGES = {
    "nominal_radius_m": Range(0.15, 0.7),
    "rim_width_m": POSITIVE,
    "rim_depth_m": POSITIVE,
    "web_thickness_m": POSITIVE,
    "hub_bore_radius_m": POSITIVE,
    "hub_outer_radius_m": POSITIVE,
    "hub_length_m": POSITIVE,
    "fillet_radius_m": POSITIVE,
    "hollow_depth_m": NON_NEGATIVE,
    "hollow_half_width_m": POSITIVE,
}
MESH = dataclass_keys(MeshSpec, ranges={k: POSITIVE for k in ("size_m", "tread_size_m")})


def wheel_tables(prefix: str = "") -> tuple[Table, ...]:
    p = prefix
    point = "a list of [r, z] pairs in metres (a closed outline)"
    region = (
        Key("name", "string", "The region's name.", required=True),
        Key("material", "string", "A name of [materials] (or steel).", required=True),
        Key("outline", "points", f"The region's outline, {point}.", unit="m"),
        Key("outline_csv", "string", "Or a CSV file of r, z in metres (relative to the job)."),
    )
    return (
        Table(
            f"{p}wheel",
            "A parametric wheel (give [wheel] or [section]).",
            dataclass_keys(WheelDesign, skip=("material",), ranges=WHEEL_RANGES),
        ),
        Table(f"{p}wheel.material", "The wheel's material (default steel).", MATERIAL),
        Table(
            f"{p}section",
            "A section drawn as an outline instead of [wheel].",
            (
                Key("outline", "points", f"The section's outline, {point}.", unit="m"),
                Key("outline_csv", "string", "Or a CSV file of r, z in metres (relative)."),
                Key("material", "string", "A name of [materials].", default="steel"),
                Key(
                    "contact_point",
                    "numbers",
                    "[r, z] of the tread's contact point.",
                    unit="m",
                    length=2,
                    required=True,
                ),
                Key(
                    "refine_parts",
                    "strings",
                    "Boundary parts meshed at tread_size_m.",
                    default=["tread", "flange"],
                ),
            ),
        ),
        Table(f"{p}section.regions", "Regions of several materials.", region, array=True),
        Table(
            f"{p}section.parts",
            "Named boundary parts (a hub_bore part is found from the outline if not given).",
            (
                Key(
                    "name",
                    "string",
                    "The part's name (hub_bore, tread, flange, ...).",
                    required=True,
                ),
                Key("points", "points", "The part's boundary points, [r, z] pairs.", unit="m"),
                Key(
                    "between",
                    "points",
                    "Or its two ends, [[r, z], [r, z]]: the outline's points between them.",
                    unit="m",
                ),
            ),
            array=True,
        ),
        Table(f"{p}materials.{WILDCARD}", "A named material for [section].", MATERIAL),
        Table(f"{p}mesh", "Element sizes.", MESH),
        Table(
            f"{p}solve",
            "The band and the bore.",
            dataclass_keys(
                SolveOptions,
                ranges={"f_max_hz": POSITIVE, "n_max": NON_NEGATIVE, "fit_radius_m": POSITIVE},
            ),
        ),
        Table(
            f"{p}damping",
            "Viscous damping ratios by family or mode label.",
            open_keys=Key(
                '"(n,m)" or family',
                "number",
                'A family (axial, radial, circumferential) or a label such as "(2,0)".',
                range=FRACTION,
            ),
        ),
    )


def wheelset_tables() -> tuple[Table, ...]:
    """The tables of the wheelset job (``femodal wheelset``)."""
    job, design = WheelsetJob(), WheelsetDesign()
    wheel_ranges = {
        **WHEEL_RANGES,
        "nominal_radius_m": Range(*WHEEL_RADIUS_M),
        "hub_length_m": Range(*HUB_LENGTH_M),
    }
    wheel = dataclass_keys(WheelDesign, skip=("material",), ranges=wheel_ranges)
    axle_ranges = {name: Range(*bounds) for name, bounds in AXLE_RANGES_M.items()}
    return (
        Table(
            "wheelset",
            "The wheels on the axle.",
            (
                Key(
                    "back_to_back_m",
                    "number",
                    "Distance between the wheels' flange backs.",
                    default=design.back_to_back_m,
                    unit="m",
                    range=POSITIVE,
                ),
            ),
        ),
        Table(
            "axle", "The axle.", dataclass_keys(AxleDesign, skip=("material",), ranges=axle_ranges)
        ),
        Table("wheels", "Both wheels.", wheel),
        Table("wheels.material", "Both wheels' material.", MATERIAL),
        Table("right_wheel", "The right wheel: overrides [wheels].", wheel),
        Table("right_wheel.material", "The right wheel's material.", MATERIAL),
        Table("left_wheel", "The left wheel: overrides [wheels].", wheel),
        Table("left_wheel.material", "The left wheel's material.", MATERIAL),
        Table("mesh", "Element sizes.", MESH),
        Table(
            "solve",
            "The band.",
            (
                Key("f_max_hz", "number", "Frequency limit.", job.f_max_hz, "Hz", POSITIVE),
                Key("n_max", "integer", "Highest harmonic.", job.n_max, "1", Range(0.0, 30.0)),
            ),
        ),
        Table(
            "bearings",
            "Axle-box springs (without this table: free-free).",
            dataclass_keys(
                BearingSprings,
                ranges={
                    f.name: Range(0.0, MAX_STIFFNESS) for f in dataclasses.fields(BearingSprings)
                },
            ),
        ),
        Table(
            "flexible_body",
            "The Craig-Bampton reduction.",
            (
                Key("journals", "boolean", "Reduce to the two journals too.", job.journals),
                Key(
                    "seat",
                    "string",
                    "Each bearing seat on its master: rigid (RBE2) or distributing (RBE3).",
                    job.seat,
                    choices=SEATS,
                ),
            ),
        ),
        Table(
            "discs",
            "Axle-mounted brake discs.",
            dataclass_keys(BrakeDisc, skip=("material",)),
            array=True,
        ),
        Table("discs.material", "The disc's material.", MATERIAL),
    )


def rail_tables() -> tuple[Table, ...]:
    return (
        Table(
            "rail",
            "The rail outline and material.",
            dataclass_keys(
                RailSpec,
                skip=("material", "pad"),
                texts={"loss_factor": "Hysteretic loss factor of the rail steel."},
                ranges={"loss_factor": NON_NEGATIVE, "load_half_width_m": POSITIVE},
            ),
        ),
        Table("rail.material", "The rail's material.", MATERIAL),
        Table(
            "pad",
            "The resilient pad (without this table: a free rail).",
            dataclass_keys(
                PadSpec,
                texts={
                    "stiffness_per_pad_n_per_m": "Vertical stiffness of one pad (with spacing_m).",
                    "spacing_m": "Sleeper spacing, with the per-pad stiffnesses.",
                },
                ranges={"thickness_m": POSITIVE, "loss_factor": NON_NEGATIVE},
            ),
        ),
        Table(
            "mesh",
            f"Element sizes (rail defaults: {RAIL_MESH.size_m:g} m, {RAIL_MESH.tread_size_m:g} m "
            "on the crown).",
            MESH,
        ),
        Table(
            "solve",
            "Frequencies and waves.",
            dataclass_keys(
                RailSolve,
                ranges={
                    "f_min_hz": POSITIVE,
                    "n_frequencies": Range(2.0),
                    "n_waves": Range(1.0),
                    "max_decay_db_per_m": POSITIVE,
                    "contact_angle_deg": Range(-90.0, 90.0, True, True),
                },
            ),
        ),
    )
