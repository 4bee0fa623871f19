"""Study definitions: a base wheel, the wheel states to compare and the squeal scenario (TOML).

Schema (SI units; every key: ``femodal study --help-schema``; examples: ``examples/study_*.toml``)::

    [study]      kind = "screening" | "wear" | "occurrence", name, seed, n_variants,
                 variants_per_task, rank_by_occurrence (bool)
    [base]       a wheel job: the tables of ``femodal wheel`` ([base.wheel], [base.mesh],
                 [base.solve], [base.damping]); a parametric [base.wheel] for sweeps and wear
    [squeal]     a squeal job without [squeal.wheel] basis (side, speed, band, rail, friction,
                 [[squeal.contacts]]), the nominal scenario of the occurrence variants
    [[sweep]]    parameter = "web_thickness_m" (any [wheel] key), "scale" (the whole section) or a
                 contact/friction parameter of the scenario, "squeal.friction.mu0",
                 "squeal.wheel.speed_m_s", "squeal.contacts.0.contact_angle_deg" (the wheel and
                 its cached basis are shared); values = [...] or range = [lo, hi] with n (grid)
                 or samples (random, seeded)
    [wear]       radius_loss_m = [...] (re-profiling), hollow_depth_m = [...], profiles = [paths, or
                 tables {path, reference_y_m}; by default the tape circle is put at the base
                 profile's distance from the flange tip]; on a wheelset base, wheel = "right",
                 "left" or "both" (default) says which wheel wears
A wheelset base: [base] holds the tables of ``femodal wheelset`` ([base.axle], [base.wheels],
[base.right_wheel], [base.left_wheel], [[base.discs]], [base.wheelset], [base.mesh],
[base.solve], [base.bearings]); each state is solved free-free (or on its axle boxes) without
the journal reduction. Its sweep parameters name their table: "axle.body_radius_m",
"wheels.web_thickness_m" (both wheels), "right_wheel.hollow_depth_m", "left_wheel.radius_loss_m",
"discs.0.ring_width_m" (one disc), "discs.ring_width_m" (every disc), "back_to_back_m".
Screening and wear only (no occurrence variants).

Several [[sweep]] tables make a grid (their product) or, with ``samples``, joint random draws.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ...errors import InputError
from ...rom.squeal.occurrence import Variation
from ...rom.squeal.scenario import SquealScenario
from ...wheel.design import WheelDesign, build_wheel_section, matched_reference_y_m, reprofiled
from ...wheel.job import WheelJob
from ...wheelset.job import WheelsetJob
from ..jobs.squeal import parse_squeal_job
from ..jobs.tables import build_from_table, check_keys, read_toml, typed_value
from ..jobs.wheel import parse_job
from ..jobs.wheelset import TABLES as WHEELSET_TABLES
from ..jobs.wheelset import parse_wheelset_job

__all__ = ["WheelState", "Study", "parse_study", "load_study", "KINDS"]

KINDS = ("screening", "wear", "occurrence")
MAX_VARIANTS = 100_000
"""Most squeal variants per state (each is a Nyquist analysis)."""
MAX_STATES = 2_000
"""The most wheel states of one study: each solves a basis (a second or more), so more runs for
hours; split a larger sweep into several studies."""


@dataclass(frozen=True)
class WheelState:
    """One wheel state to analyse: a name, the parameters that define it, its wheel job (the
    base job with the state's design; a wheelset job on a wheelset base), its squeal scenario
    (the study's, or with swept ``squeal.*`` parameters) and a scale factor."""

    name: str
    params: Mapping[str, Any]
    wheel: WheelJob | WheelsetJob
    squeal: SquealScenario = field(default_factory=SquealScenario)
    scale: float = 1.0

    def job(self) -> WheelJob | WheelsetJob:
        """The state's :class:`~femodal.wheel.job.WheelJob` (or
        :class:`~femodal.wheelset.job.WheelsetJob`)."""
        return self.wheel


@dataclass(frozen=True)
class Study:
    """A parsed study: kind, name, the wheel states (first = reference), the squeal scenario,
    occurrence settings and the variation ranges."""

    kind: str
    name: str
    states: tuple[WheelState, ...]
    squeal: SquealScenario
    n_variants: int = 0
    variants_per_task: int = 25
    seed: int = 1
    variation: Variation = field(default_factory=Variation)
    rank_by_occurrence: bool = True


def _values(sweep: Mapping[str, Any], rng: np.random.Generator, where: str) -> list:
    check_keys(sweep, ["parameter", "values", "range", "n", "samples"], where)
    if "parameter" not in sweep:
        raise InputError(
            f"[{where}]: missing 'parameter' (a [wheel] key such as 'web_thickness_m', or 'scale')."
        )
    if "values" in sweep:
        values = sweep["values"]
        if not isinstance(values, list) or not values:
            raise InputError(
                f"[{where}] values = {values!r} must be a non-empty list of the parameter's "
                "values; give at least one, or 'range' = [lo, hi] with 'n'."
            )
        _require_count(len(values), f"[{where}] values")
        return list(values)
    if "range" not in sweep or len(sweep["range"]) != 2:
        raise InputError(
            f"[{where}]: give 'values' = [...] or 'range' = [lo, hi] with 'n' or 'samples'."
        )
    lo, hi = (float(v) for v in sweep["range"])
    if "samples" in sweep:
        return list(rng.uniform(lo, hi, _require_count(sweep["samples"], f"[{where}] samples")))
    return list(np.linspace(lo, hi, _require_count(sweep.get("n", 5), f"[{where}] n")))


def _require_count(value, field: str) -> int:
    """A count of states between 1 and :data:`MAX_STATES`, or an InputError naming ``field``."""
    if isinstance(value, bool) or not isinstance(value, (int, float)) or value != int(value):
        raise InputError(f"{field} = {value!r} must be a whole number of states.")
    if not 1 <= value <= MAX_STATES:
        raise InputError(
            f"{field} = {value!r} must be between 1 and {MAX_STATES:,} states (each solves a "
            "basis); split a larger sweep into several studies."
        )
    return int(value)


def _override(obj, path: list[str], value, where: str):
    """``obj`` with the field at ``path`` (field names, tuple indexes) set to ``value``, checked
    against the type of the value it replaces (frozen objects: a changed copy)."""
    head, rest = path[0], path[1:]
    if isinstance(obj, tuple):
        if not head.isdigit() or int(head) >= len(obj):
            raise InputError(f"{where}: '{head}' is not an index of the {len(obj)} entries there.")
        items = list(obj)
        items[int(head)] = _override(obj[int(head)], rest, value, where) if rest else value
        return tuple(items)
    names = [f.name for f in dataclasses.fields(obj)] if dataclasses.is_dataclass(obj) else []
    if head not in names:
        raise InputError(f"{where}: '{head}' is not a field here; the fields are {names}.")
    current = getattr(obj, head)
    new = _override(current, rest, value, where) if rest else typed_value(value, current, where)
    return dataclasses.replace(obj, **{head: new})


def _design(design: WheelDesign, params: Mapping[str, Any]) -> WheelDesign:
    """The base design with the state's wheel parameters (re-profiling: :func:`reprofiled`)."""
    for key, value in params.items():
        if key == "radius_loss_m":
            try:
                design = reprofiled(design, float(value))
            except InputError as exc:
                raise InputError(f"[wear] {exc}") from None
        elif key != "scale" and not key.startswith("squeal."):
            design = _override(design, [key], value, f"sweep/wear parameter {key}")
    return design


WHEELS_OF = {"right_wheel": ("right",), "left_wheel": ("left",), "wheels": ("right", "left")}
"""The wheelset tables that name wheels, and the wheels of :class:`WheelsetDesign` they set."""


def _wheelset_design(design, params: Mapping[str, Any]):
    """The base wheelset with the state's parameters, each named by its job table
    (``axle.*``, ``wheels.*``, ``right_wheel.*``, ``left_wheel.*``, ``discs.<i>.*``,
    ``back_to_back_m``; ``discs.<key>`` sets every disc); a wheel's ``radius_loss_m``
    re-profiles that wheel."""
    for key, value in params.items():
        if key.startswith("squeal."):
            continue
        head, _, rest = key.partition(".")
        where = f"sweep/wear parameter {key}"
        if head in WHEELS_OF and rest:
            for side in WHEELS_OF[head]:
                wheel = _design(getattr(design, side), {rest: value})
                design = dataclasses.replace(design, **{side: wheel})
        elif head == "discs" and rest and not rest.split(".")[0].isdigit():  # every disc
            if not design.discs:
                raise InputError(f"{where}: the wheelset has no [[discs]].")
            for i in range(len(design.discs)):
                design = _override(design, ["discs", str(i), *rest.split(".")], value, where)
        elif (head in ("axle", "discs") and rest) or key == "back_to_back_m":
            design = _override(design, key.split("."), value, where)
        else:
            raise InputError(
                f"{where}: on a wheelset base name the table: axle.<key>, wheels.<key> (both "
                "wheels), right_wheel.<key>, left_wheel.<key>, discs.<i>.<key>, back_to_back_m, "
                "or squeal.<...>."
            )
    return design


def _state(
    base: WheelJob | WheelsetJob, params: Mapping[str, Any], name: str, squeal: SquealScenario
) -> WheelState:
    """One state, built now (a bad one fails before any task runs, naming the state)."""
    try:
        if isinstance(base, WheelsetJob):
            return _wheelset_state(base, params, name, squeal)
        return _built_state(base, params, name, squeal)
    except InputError as exc:
        raise InputError(f"state '{name}': {exc}") from None


def _wheelset_state(
    base: WheelsetJob, params: Mapping[str, Any], name: str, squeal: SquealScenario
) -> WheelState:
    """A wheelset state: the base with the state's parameters, checked (its section is built)."""
    if "scale" in params:
        raise InputError("'scale' scales a wheel section; a wheelset base cannot be scaled.")
    if squeal.contact.from_profiles:
        raise InputError(
            "[squeal.contact] from_profiles places one wheel's contacts; on a wheelset base give "
            "[[squeal.contacts]] with wheel = 'right' or 'left'."
        )
    squeal = _swept_scenario(squeal, params)
    design = _wheelset_design(base.design, params)
    job = dataclasses.replace(base, design=design, journals=False).check()
    return WheelState(name=name, params=dict(params), wheel=job, squeal=squeal.check())


def _swept_scenario(squeal: SquealScenario, params: Mapping[str, Any]) -> SquealScenario:
    """The scenario with the state's ``squeal.*`` parameters."""
    for key, value in params.items():
        if key.startswith("squeal."):
            squeal = _override(squeal, key.split(".")[1:], value, f"sweep parameter {key}")
    return squeal


def _built_state(
    base: WheelJob, params: Mapping[str, Any], name: str, squeal: SquealScenario
) -> WheelState:
    """The base job and scenario with the state's parameters (the wheel's through its design,
    ``squeal.*`` ones on the scenario: same wheel, same cached basis)."""
    scale = float(params.get("scale", 1.0))
    squeal = _swept_scenario(squeal, params)
    wheel_keys = [k for k in params if k != "scale" and not k.startswith("squeal.")]
    wheel = base
    if wheel_keys:
        if base.design is None:
            raise InputError(
                f"sweep/wear parameter '{wheel_keys[0]}' needs a parametric [base.wheel] table."
            )
        design = _design(base.design, params)
        wheel = dataclasses.replace(base, design=design, section=build_wheel_section(design))
    if squeal.contact.from_profiles:  # the contact follows this state's tread
        if wheel.design is None or scale != 1.0:
            raise InputError(
                "[squeal.contact] from_profiles needs a parametric [base.wheel] and unscaled "
                "states."
            )
        d = wheel.design
        contact = dataclasses.replace(
            squeal.contact,
            profile=d.profile,
            profile_reference_y_m=d.profile_reference_y_m,
            hollow_depth_m=d.hollow_depth_m,
            hollow_half_width_m=d.hollow_half_width_m,
        )
        squeal = dataclasses.replace(squeal, contact=contact)
    return WheelState(
        name=name, params=dict(params), wheel=wheel, squeal=squeal.check(), scale=scale
    )


def _states(
    data: Mapping[str, Any],
    base: WheelJob | WheelsetJob,
    sq: SquealScenario,
    kind: str,
    rng: np.random.Generator,
    root: Path,
) -> list[WheelState]:
    states = [_state(base, {}, "reference", sq)]
    if kind == "screening":
        sweeps = data.get("sweep", [])
        if not sweeps:
            raise InputError("[[sweep]]: a screening study needs at least one sweep.")
        values = [_values(s, rng, f"sweep[{i}]") for i, s in enumerate(sweeps)]
        names = [s["parameter"] for s in sweeps]
        joint = any("samples" in s for s in sweeps)
        count = min(map(len, values)) if joint else int(np.prod([len(v) for v in values]))
        _require_count(count, "[[sweep]] (the grid of all sweeps)")
        combos = zip(*values) if joint else itertools.product(*values)
        for k, combo in enumerate(combos):
            params = dict(zip(names, combo))
            label = ", ".join(
                f"{n}={v:.4g}" if isinstance(v, float) else f"{n}={v}" for n, v in params.items()
            )
            states.append(_state(base, params, f"design {k + 1}: {label}", sq))
    elif kind == "wear":
        wear = data.get("wear", {})
        check_keys(wear, ["radius_loss_m", "hollow_depth_m", "profiles", "wheel"], "wear")
        prefix, which = _worn_wheels(wear, base)
        if not set(wear) - {"wheel"}:
            raise InputError("[wear]: give radius_loss_m, hollow_depth_m or profiles.")
        for loss in wear.get("radius_loss_m", []):
            states.append(
                _state(
                    base,
                    {f"{prefix}radius_loss_m": float(loss)},
                    f"{which}re-profiled -{1e3 * float(loss):.0f} mm",
                    sq,
                )
            )
        for depth in wear.get("hollow_depth_m", []):
            states.append(
                _state(
                    base,
                    {f"{prefix}hollow_depth_m": float(depth)},
                    f"{which}hollow {1e3 * float(depth):.1f} mm",
                    sq,
                )
            )
        design = base.design.right if isinstance(base, WheelsetJob) else base.design
        for entry in wear.get("profiles", []):
            spec = entry if isinstance(entry, dict) else {"path": entry}
            check_keys(spec, ["path", "reference_y_m"], "wear.profiles")
            path = str((root / spec["path"]).resolve())
            ref = spec.get("reference_y_m", matched_reference_y_m(path, design or WheelDesign()))
            states.append(
                _state(
                    base,
                    {f"{prefix}profile": path, f"{prefix}profile_reference_y_m": float(ref)},
                    f"{which}profile {Path(path).name}",
                    sq,
                )
            )
    return states


def _worn_wheels(wear: Mapping[str, Any], base) -> tuple[str, str]:
    """The parameter prefix and the name prefix of the wheels that wear: none for a wheel; for
    a wheelset ``[wear] wheel`` = "right", "left" or "both" (default)."""
    wheel = wear.get("wheel")
    if not isinstance(base, WheelsetJob):
        if wheel is not None:
            raise InputError("[wear] wheel: says which wheel of a wheelset base wears; remove it.")
        return "", ""
    wheel = "both" if wheel is None else wheel
    if wheel not in ("right", "left", "both"):
        raise InputError(f"[wear] wheel = {wheel!r} must be 'right', 'left' or 'both'.")
    if wheel == "both":
        return "wheels.", "both wheels "
    return f"{wheel}_wheel.", f"{wheel} wheel "


def parse_study(data: Mapping[str, Any], root: Path = Path(".")) -> Study:
    """A :class:`Study` from a parsed TOML mapping (paths relative to ``root``)."""
    check_keys(data, ["study", "base", "squeal", "sweep", "wear", "variation"], "top level")
    head = dict(data.get("study", {}))
    check_keys(
        head,
        ["kind", "name", "seed", "n_variants", "variants_per_task", "rank_by_occurrence"],
        "study",
    )
    kind = head.get("kind", "occurrence")
    if kind not in KINDS:
        raise InputError(f"[study] kind = {kind!r} must be one of {', '.join(KINDS)}.")
    if "base" not in data:
        raise InputError(
            "[base]: missing; give the base wheel job ([base.wheel] or [base.section], "
            "[base.mesh], ...)."
        )
    wheelset = any(
        table in WHEELSET_TABLES and table not in ("mesh", "solve") for table in data["base"]
    )
    base = (parse_wheelset_job if wheelset else parse_job)(data["base"], base=root)
    squeal = parse_squeal_job(data.get("squeal", {}), base=root)
    seed = int(head.get("seed", 1))
    n_variants = int(head.get("n_variants", 200 if kind == "occurrence" else 0))
    if wheelset and (kind == "occurrence" or n_variants):
        raise InputError(
            f"[study] kind = {kind!r}, n_variants = {n_variants}: a wheelset base has no "
            "occurrence variants yet; give kind = 'screening' or 'wear' with n_variants = 0 "
            "(states rank by their coupling pairs)."
        )
    if not 0 <= n_variants <= MAX_VARIANTS:
        raise InputError(
            f"[study] n_variants = {n_variants} must be from 0 to {MAX_VARIANTS} (a few hundred "
            "give the occurrence within a few per cent)."
        )
    variants_per_task = head.get("variants_per_task", 25)
    if (
        isinstance(variants_per_task, bool)
        or not isinstance(variants_per_task, int)
        or variants_per_task < 1
    ):
        raise InputError(
            f"[study] variants_per_task = {variants_per_task!r} must be a whole number >= 1."
        )
    variation = build_from_table(
        Variation,
        {k: (tuple(v) if isinstance(v, list) else v) for k, v in data.get("variation", {}).items()},
        "variation",
    )
    rng = np.random.default_rng(seed + 7919)  # design samples: a stream apart from the variants'
    states = _states(data, base, squeal, kind, rng, root)  # every state built: bad ones fail now
    return Study(
        kind=kind,
        name=str(head.get("name", kind)),
        states=tuple(states),
        squeal=squeal,
        n_variants=n_variants,
        variants_per_task=variants_per_task,
        seed=seed,
        variation=variation,
        rank_by_occurrence=bool(head.get("rank_by_occurrence", True)),
    )


def load_study(path: str | Path) -> Study:
    """Read and parse a study TOML file."""
    return parse_study(read_toml(path), root=Path(path).parent)
