"""Study definitions: a base wheel, the wheel states to compare and the squeal scenario (TOML).

Schema (SI units; see the README and ``examples/study_*.toml``)::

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
                 profile's distance from the flange tip]
    [variation]  overrides of the docs/theory/studies.md#occurrence variation table
                 (rom.squeal.occurrence.Variation)

Several [[sweep]] tables make a grid (their product) or, with ``samples``, joint random draws.
"""

from __future__ import annotations

import copy
import itertools
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from ...errors import InputError
from ...rom.squeal.occurrence import Variation
from ...rom.squeal.scenario import SquealScenario
from ...wheel import SHIPPED_PROFILES, WheelDesign, matched_reference_y_m
from ..jobs.squeal import parse_squeal_job
from ..jobs.tables import build_from_table, check_keys, read_toml
from ..jobs.wheel import parse_job

__all__ = ["WheelState", "Study", "parse_study", "load_study", "KINDS"]

KINDS = ("screening", "wear", "occurrence")


@dataclass(frozen=True)
class WheelState:
    """One wheel state to analyse: a name, the parameters that define it, its wheel-job tables,
    its squeal scenario (the study's, or swept ``squeal.*`` parameters) and a scale factor."""

    name: str
    params: Mapping[str, Any]
    job_table: Mapping[str, Any]
    squeal: SquealScenario = field(default_factory=SquealScenario)
    scale: float = 1.0

    def job(self):
        """The parsed :class:`~femodal.app.jobs.wheel.WheelJob` (section built from the tables)."""
        return parse_job(self.job_table)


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
        return list(sweep["values"])
    if "range" not in sweep or len(sweep["range"]) != 2:
        raise InputError(
            f"[{where}]: give 'values' = [...] or 'range' = [lo, hi] with 'n' or 'samples'."
        )
    lo, hi = (float(v) for v in sweep["range"])
    if "samples" in sweep:
        return list(rng.uniform(lo, hi, int(sweep["samples"])))
    return list(np.linspace(lo, hi, int(sweep.get("n", 5))))


def _set_dotted(table: dict, path: list[str], value) -> None:
    """table[a][b][0][c] = value for path "a.b.0.c" (list indices as numbers)."""
    node = table
    for i, part in enumerate(path[:-1]):
        key = int(part) if part.isdigit() else part
        if isinstance(node, list):
            node = node[key]
        else:
            node = node.setdefault(key, [{}] if path[i + 1].isdigit() else {})
    last = path[-1]
    if isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value


def _state(
    base: Mapping[str, Any],
    params: Mapping[str, Any],
    name: str,
    squeal_table: Mapping[str, Any],
    root: Path,
) -> WheelState:
    table = copy.deepcopy(dict(base))
    squeal = copy.deepcopy(dict(squeal_table))
    scale = 1.0
    for key, value in params.items():
        if key == "scale":
            scale = float(value)
            continue
        if key.startswith("squeal."):  # a contact/friction parameter: same wheel, same cached basis
            _set_dotted(squeal, key.split(".")[1:], value)
            continue
        if "wheel" not in table:
            raise InputError(f"sweep/wear parameter '{key}' needs a parametric [base.wheel] table.")
        if key == "radius_loss_m":
            loss = float(value)
            wheel = table["wheel"]
            d = WheelDesign()
            wheel["nominal_radius_m"] = (
                float(wheel.get("nominal_radius_m", d.nominal_radius_m)) - loss
            )
            wheel["rim_depth_m"] = float(wheel.get("rim_depth_m", d.rim_depth_m)) - loss
            if wheel["rim_depth_m"] < 0.01:
                raise InputError(f"[wear] radius_loss_m = {loss} leaves less than 10 mm of rim.")
        else:
            table["wheel"][key] = value
    if squeal.get("contact", {}).get("from_profiles"):  # the contact follows this state's tread
        if "wheel" not in table or scale != 1.0:
            raise InputError(
                "[squeal.contact] from_profiles needs a parametric [base.wheel] and unscaled "
                "states."
            )
        d, wheel = WheelDesign(), table["wheel"]
        squeal["contact"].update(
            {
                key: wheel.get(key, getattr(d, key))
                for key in (
                    "profile",
                    "profile_reference_y_m",
                    "hollow_depth_m",
                    "hollow_half_width_m",
                )
            }
        )
    return WheelState(
        name=name,
        params=dict(params),
        job_table=table,
        squeal=parse_squeal_job(squeal, base=root),
        scale=scale,
    )


def _base_design(base: Mapping[str, Any]) -> WheelDesign:
    wheel = base.get("wheel", {})
    d = WheelDesign()
    return WheelDesign(
        profile=wheel.get("profile", d.profile),
        profile_reference_y_m=float(wheel.get("profile_reference_y_m", d.profile_reference_y_m)),
    )


def _states(
    data: Mapping[str, Any],
    base: Mapping[str, Any],
    kind: str,
    rng: np.random.Generator,
    root: Path,
) -> list[WheelState]:
    sq = data.get("squeal", {})
    states = [_state(base, {}, "reference", sq, root)]
    if kind == "screening":
        sweeps = data.get("sweep", [])
        if not sweeps:
            raise InputError("[[sweep]]: a screening study needs at least one sweep.")
        values = [_values(s, rng, f"sweep[{i}]") for i, s in enumerate(sweeps)]
        names = [s["parameter"] for s in sweeps]
        combos = zip(*values) if any("samples" in s for s in sweeps) else itertools.product(*values)
        for k, combo in enumerate(combos):
            params = dict(zip(names, combo))
            label = ", ".join(
                f"{n}={v:.4g}" if isinstance(v, float) else f"{n}={v}" for n, v in params.items()
            )
            states.append(_state(base, params, f"design {k + 1}: {label}", sq, root))
    elif kind == "wear":
        wear = data.get("wear", {})
        check_keys(wear, ["radius_loss_m", "hollow_depth_m", "profiles"], "wear")
        if not wear:
            raise InputError("[wear]: give radius_loss_m, hollow_depth_m or profiles.")
        for loss in wear.get("radius_loss_m", []):
            states.append(
                _state(
                    base,
                    {"radius_loss_m": float(loss)},
                    f"re-profiled -{1e3 * float(loss):.0f} mm",
                    sq,
                    root,
                )
            )
        for depth in wear.get("hollow_depth_m", []):
            states.append(
                _state(
                    base,
                    {"hollow_depth_m": float(depth)},
                    f"hollow {1e3 * float(depth):.1f} mm",
                    sq,
                    root,
                )
            )
        for entry in wear.get("profiles", []):
            spec = entry if isinstance(entry, dict) else {"path": entry}
            check_keys(spec, ["path", "reference_y_m"], "wear.profiles")
            path = str((root / spec["path"]).resolve())
            ref = spec.get("reference_y_m", matched_reference_y_m(path, _base_design(base)))
            states.append(
                _state(
                    base,
                    {"profile": path, "profile_reference_y_m": float(ref)},
                    f"profile {Path(path).name}",
                    sq,
                    root,
                )
            )
    return states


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
    base = copy.deepcopy(dict(data["base"]))
    if "wheel" in base and "profile" in base["wheel"]:
        if base["wheel"]["profile"] not in SHIPPED_PROFILES:
            base["wheel"]["profile"] = str((root / base["wheel"]["profile"]).resolve())
    parse_job(base)  # validate the base wheel now: a bad key fails before any work
    squeal = parse_squeal_job(data.get("squeal", {}), base=root)
    seed = int(head.get("seed", 1))
    n_variants = int(head.get("n_variants", 200 if kind == "occurrence" else 0))
    if n_variants < 0:
        raise InputError(f"[study] n_variants = {n_variants} must be >= 0.")
    variation = build_from_table(
        Variation,
        {k: (tuple(v) if isinstance(v, list) else v) for k, v in data.get("variation", {}).items()},
        "variation",
    )
    rng = np.random.default_rng(seed + 7919)  # design samples: a stream apart from the variants'
    states = _states(data, base, kind, rng, root)
    for state in states:  # every design and state now: a bad one fails before any task runs
        try:
            state.job()
        except InputError as exc:
            raise InputError(f"state '{state.name}': {exc}") from exc
    return Study(
        kind=kind,
        name=str(head.get("name", kind)),
        states=tuple(states),
        squeal=squeal,
        n_variants=n_variants,
        variants_per_task=int(head.get("variants_per_task", 25)),
        seed=seed,
        variation=variation,
        rank_by_occurrence=bool(head.get("rank_by_occurrence", True)),
    )


def load_study(path: str | Path) -> Study:
    """Read and parse a study TOML file."""
    return parse_study(read_toml(path), root=Path(path).parent)
