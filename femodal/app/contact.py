"""Wheel-rail contact geometry of a wheelset on track, from the wheel and rail profiles.

For every lateral shift of the wheelset it finds the roll and height that put both wheels on
their rails (rigid profiles) and reports each contact point: position on the wheel and on the
rail, contact angle, rolling radius and the gap of the next candidate (tread + flange two-point
contact below two_point_gap_m). It gives the rolling-radius difference, the flange-contact onset
of each side and the equivalent conicity (harmonic linearisation and regression, 1-6 mm).
Writes DIR/contact.csv (one row per shift, side and point), DIR/conicity.csv, DIR/contact.json
and DIR/figures/, and prints a short table.

Config schema (TOML, SI units; every key optional)::

    [wheels]   profile ("S1002", "worn_high_mileage" or a .prw/.ban path), right_profile,
               left_profile (measured pairs), profile_reference_y_m (tape circle in the file's
               frame; right_/left_ variants), nominal_radius_m (right_radius_m, left_radius_m),
               flange_back_m (1.360), tape_offset_m (0.070)
    [track]    rail ("60E1": the SAFE outline, or a .prr/.ban path; right_rail, left_rail),
               rail_canted ("auto" | "yes" | "no": a .prr that already holds the inclination),
               inclination ("1:40" | "1:20" | "0"), gauge_m (1.435), gauge_depth_m (0.014)
    [sweep]    y_min_m (-0.01), y_max_m (0.01), n (401), roll (true), yaw_rad (0: + nose to the right)
    [contact]  two_point_gap_m (1e-5), normal_load_n (Hertz at the central position; 0: none)

Examples:
  femodal contact --example --out out/contact
  femodal contact my_pair.toml --out out/my_pair
"""

from __future__ import annotations

import argparse
import csv
import io
import json
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Mapping

import numpy as np
from rich.console import Console
from rich.table import Table

from ..errors import InputError
from ..profiles import read_profile
from ..rail.section import SHIPPED_RAILS, rail_outline
from ..rom.wheelrail import (TrackSetup, contact_table, equivalent_conicity, flange_onset, place, rail_contact_profile,
                             rail_head_from_outline, wheel_contact_profile)
from ..rom.wheelrail.search import check_setup
from ..rom.wheelrail.sweep import linear_parameters, point_hertz
from ..wheel import SHIPPED_PROFILES, profile_path
from .common import add_job_arguments, check_output, job_from_args, staged_output, stderr_console
from .config import check_keys, read_toml

__all__ = ["ContactJob", "parse_contact_job", "load_contact_job", "example_contact_job", "run_contact",
           "INCLINATIONS", "add_parser", "run"]

INCLINATIONS = {"1:40": float(np.arctan(1 / 40)), "1:20": float(np.arctan(1 / 20)), "0": 0.0}


@dataclass(frozen=True, kw_only=True)
class ContactJob:
    """A parsed contact job: profiles (names or paths per side), the track setup and the sweep."""

    wheel_profiles: Mapping[str, str]
    wheel_references_m: Mapping[str, float]
    rails: Mapping[str, str]
    rail_canted: str = "auto"
    setup: TrackSetup = TrackSetup()
    y_min_m: float = -0.01
    y_max_m: float = 0.01
    n: int = 401
    roll: bool = True
    yaw_rad: float = 0.0
    normal_load_n: float = 0.0


def _number(table: Mapping, key: str, default: float, where: str) -> float:
    value = table.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InputError(f"[{where}] {key} = {value!r} must be a number (SI units).")
    return float(value)


def _path(value, base: Path, shipped, name: str) -> str:
    if not isinstance(value, str):
        raise InputError(f"{name} = {value!r} must be a shipped name {sorted(shipped)} or a file path.")
    return value if value in shipped else str((base / value).resolve())


def parse_contact_job(data: Mapping[str, Any], base: Path = Path(".")) -> ContactJob:
    """A :class:`ContactJob` from a parsed TOML mapping (paths relative to ``base``), checked."""
    check_keys(data, ["wheels", "track", "sweep", "contact"], "top level")
    w, t, s, c = (dict(data.get(k, {})) for k in ("wheels", "track", "sweep", "contact"))
    check_keys(w, ["profile", "right_profile", "left_profile", "profile_reference_y_m", "right_profile_reference_y_m",
                   "left_profile_reference_y_m", "nominal_radius_m", "right_radius_m", "left_radius_m", "flange_back_m",
                   "tape_offset_m"], "wheels")
    check_keys(t, ["rail", "right_rail", "left_rail", "rail_canted", "inclination", "gauge_m", "gauge_depth_m"], "track")
    check_keys(s, ["y_min_m", "y_max_m", "n", "roll", "yaw_rad"], "sweep")
    check_keys(c, ["two_point_gap_m", "normal_load_n"], "contact")
    both = w.get("profile", "S1002")
    profiles = {side: _path(w.get(f"{side}_profile", both), base, SHIPPED_PROFILES, f"[wheels] {side}_profile")
                for side in ("right", "left")}
    ref = _number(w, "profile_reference_y_m", 0.0, "wheels")
    refs = {side: _number(w, f"{side}_profile_reference_y_m", ref, "wheels") for side in ("right", "left")}
    radius = _number(w, "nominal_radius_m", 0.46, "wheels")
    rail = t.get("rail", "60E1")
    rails = {side: _path(t.get(f"{side}_rail", rail), base, SHIPPED_RAILS, f"[track] {side}_rail") for side in ("right", "left")}
    inclination = str(t.get("inclination", "1:40"))
    if inclination not in INCLINATIONS:
        raise InputError(f"[track] inclination = {inclination!r} must be one of {', '.join(INCLINATIONS)}.")
    canted = t.get("rail_canted", "auto")
    if canted not in ("auto", "yes", "no"):
        raise InputError(f"[track] rail_canted = {canted!r} must be 'auto', 'yes' or 'no'.")
    setup = check_setup(TrackSetup(
        gauge_m=_number(t, "gauge_m", 1.435, "track"), gauge_depth_m=_number(t, "gauge_depth_m", 0.014, "track"),
        inclination_rad=INCLINATIONS[inclination], flange_back_m=_number(w, "flange_back_m", 1.360, "wheels"),
        tape_offset_m=_number(w, "tape_offset_m", 0.070, "wheels"), radius_right_m=_number(w, "right_radius_m", radius, "wheels"),
        radius_left_m=_number(w, "left_radius_m", radius, "wheels"),
        two_point_gap_m=_number(c, "two_point_gap_m", 1e-5, "contact")))
    y_min, y_max = _number(s, "y_min_m", -0.01, "sweep"), _number(s, "y_max_m", 0.01, "sweep")
    n = s.get("n", 401)
    if not -0.05 < y_min < y_max < 0.05:
        raise InputError(f"[sweep] need -0.05 < y_min_m < y_max_m < 0.05 m, got {y_min} and {y_max} (metres).")
    if isinstance(n, bool) or not isinstance(n, int) or not 3 <= n <= 20001:
        raise InputError(f"[sweep] n = {n!r} must be a whole number of shifts from 3 to 20001.")
    roll = s.get("roll", True)
    if not isinstance(roll, bool):
        raise InputError(f"[sweep] roll = {roll!r} must be true or false.")
    yaw = _number(s, "yaw_rad", 0.0, "sweep")
    if not abs(yaw) < 0.05:
        raise InputError(f"[sweep] yaw_rad = {yaw} must be a small yaw angle in rad (|yaw| < 0.05).")
    load = _number(c, "normal_load_n", 0.0, "contact")
    if load < 0:
        raise InputError(f"[contact] normal_load_n = {load} must be >= 0 (N).")
    return ContactJob(wheel_profiles=profiles, wheel_references_m=refs, rails=rails, rail_canted=canted, setup=setup,
                      y_min_m=y_min, y_max_m=y_max, n=n, roll=roll, yaw_rad=yaw, normal_load_n=load)


def example_contact_job() -> ContactJob:
    """S1002 on 60E1 at 1:40, gauge 1435 mm, flange-back 1360 mm, both wheels, +-10 mm."""
    return ContactJob(wheel_profiles={"right": "S1002", "left": "S1002"}, wheel_references_m={"right": 0.0, "left": 0.0},
                      rails={"right": "60E1", "left": "60E1"}, normal_load_n=62e3)


def load_contact_job(path: str | Path) -> ContactJob:
    """Read and parse a contact job TOML file."""
    return parse_contact_job(read_toml(path), base=Path(path).parent)


def _rail(name: str, canted: str):
    if name in SHIPPED_RAILS:
        return rail_head_from_outline(rail_outline(name), name)
    return rail_contact_profile(name, canted=canted)


def placed_pair(job: ContactJob, wheels=None):
    """The job's profiles read and placed on the track (``wheels``: the wheel profiles by side,
    e.g. a section's tread curve, in place of the job's files)."""
    wheels = wheels or {side: wheel_contact_profile(read_profile(profile_path(job.wheel_profiles[side])),
                                                    job.wheel_references_m[side]) for side in ("right", "left")}
    rails = {side: _rail(job.rails[side], job.rail_canted) for side in ("right", "left")}
    return place(job.setup, wheels, rails)


def run_contact(job: ContactJob) -> dict:
    """Sweep the lateral shift: the contact table, conicity rows and the summary."""
    pair = placed_pair(job)
    y = np.linspace(job.y_min_m, job.y_max_m, job.n)
    table = contact_table(pair, y, roll=job.roll, yaw_rad=job.yaw_rad)
    conicity = equivalent_conicity(y, table.delta_r_m) if job.y_min_m < -0.008 and job.y_max_m > 0.008 else \
        equivalent_conicity(y, table.delta_r_m, [a for a in (0.001, 0.002, 0.003, 0.004, 0.005, 0.006)
                                                 if a < min(-job.y_min_m, job.y_max_m) - 0.001])
    onset = {side: flange_onset(table, side) for side in ("right", "left")}
    at3 = {r["method"]: r["lambda_eq"] for r in conicity if abs(r["amplitude_m"] - 0.003) < 1e-12}
    centre = table.contacts[int(np.argmin(np.abs(y)))]
    hertz = {}
    if job.normal_load_n > 0:
        for side in ("right", "left"):
            h = point_hertz(pair, centre.main(side), job.normal_load_n)
            hertz[side] = {"a_m": h.a_m, "b_m": h.b_m, "k_hertz_n_per_m": h.normal_stiffness_n_per_m}
    summary = {"inputs": {**{k: v for k, v in asdict(job).items() if k != "setup"}, "setup": asdict(job.setup)},
               "flange_onset_y_m": onset, "lambda_eq_3mm": at3, "hertz_at_centre": hertz,
               "linear_parameters": linear_parameters(table),
               "contact_angle_convention": "degrees from the vertical in track axes, positive towards the field side; "
                                           "alpha_deg is the signed contact angle of docs/theory/conventions.md#contact-angle (-s delta)"}
    return {"pair": pair, "table": table, "conicity": conicity, "summary": summary}


def _csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{v:.9g}" if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def write_contact(result: dict, folder: Path) -> list[str]:
    """contact.csv, conicity.csv, contact.json and the figures into ``folder``; returns the names."""
    from ..viz.contact_plots import conicity_figure, contact_angle_figure, contact_map_figure, delta_r_figure
    from ..viz.plots import save_figure

    table, pair = result["table"], result["pair"]
    (folder / "contact.csv").write_text(_csv(table.rows()))
    (folder / "conicity.csv").write_text(_csv(result["conicity"]))
    (folder / "contact.json").write_text(json.dumps(result["summary"], indent=1, default=float))
    figs = folder / "figures"
    names = ["contact.csv", "conicity.csv", "contact.json"]
    main = {side: [c.main(side) for c in table.contacts] for side in ("right", "left")}
    out = [delta_r_figure(table.y_m, table.delta_r_m), contact_angle_figure(table.y_m, {s: table.angle_deg(s) for s in main}),
           conicity_figure(result["conicity"])]
    stems = ["delta_r", "contact_angle", "conicity"]
    for side in ("right", "left"):
        w, r = pair.wheel(side), pair.rail(side)
        out.append(contact_map_figure(np.column_stack([w.y_m, w.z_m]), np.column_stack([r.y_m, r.z_m]), table.y_m,
                                      [p.y_wheel_m for p in main[side]], [p.y_rail_m for p in main[side]], side))
        stems.append(f"contact_points_{side}")
    for fig, stem in zip(out, stems):
        names += [f"figures/{p.name}" for p in save_figure(fig, figs / stem)]
    return names


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("contact", help="wheel-rail contact geometry and equivalent conicity from profiles",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_job_arguments(p, "S1002 on 60E1 at 1:40, 1435/1360, both wheels", "out/contact")


def run(args: argparse.Namespace) -> int:
    job, name = job_from_args(args, example_contact_job, load_contact_job)
    check_output(args.out)
    console = stderr_console()
    with console.status(f"{name}: contact search over {job.n} shifts"):
        result = run_contact(job)
    with staged_output(args.out) as tmp:
        names = write_contact(result, tmp)
    s = result["summary"]
    if not args.quiet:
        table = Table(title=f"{name}: contact geometry")
        for col in ("quantity", "right", "left"):
            table.add_column(col)
        onset = s["flange_onset_y_m"]
        table.add_row("flange contact from y [mm]", f"{1e3 * onset['right']:.2f}", f"{1e3 * onset['left']:.2f}")
        centre = result["table"].contacts[int(np.argmin(np.abs(result["table"].y_m)))]
        table.add_row("contact angle at y = 0 [deg]", f"{centre.main('right').contact_angle_deg:.2f}",
                      f"{centre.main('left').contact_angle_deg:.2f}")
        table.add_row("rolling radius at y = 0 [m]", f"{centre.main('right').rolling_radius_m:.5f}",
                      f"{centre.main('left').rolling_radius_m:.5f}")
        Console().print(table)
        lam = s["lambda_eq_3mm"]
        if lam:
            Console().print(f"equivalent conicity at 3 mm: {lam.get('harmonic', float('nan')):.3f} (harmonic), "
                            f"{lam.get('regression', float('nan')):.3f} (regression)")
    console.print(f"wrote {', '.join(str(args.out / n) for n in names)}")
    return 0
