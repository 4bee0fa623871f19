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
    [sweep]    y_min_m (-0.01), y_max_m (0.01), n (401), roll (true), yaw_rad (0: + nose to the
    right),
               conicity_amplitudes_m (default 1-6 mm, those inside the sweep)
    [contact]  two_point_gap_m (1e-5), normal_load_n (Hertz at the central position; 0: none)

Examples
--------
  femodal contact --example --out out/contact
  femodal contact my_pair.toml --out out/my_pair
"""

from __future__ import annotations

import argparse
import csv
import io
import json
from pathlib import Path

import numpy as np
from rich.table import Table

from ..rom.wheelrail.job import ContactGeometryResult, example_contact_job
from .common import (
    add_command,
    add_job_arguments,
    check_output,
    job_from_args,
    report_written,
    staged_output,
    stderr_console,
    stdout_console,
)
from .jobs.contact import load_contact_job
from .jobs.schema_flags import add_schema_flags

__all__ = ["write_contact", "add_parser", "run"]


def _csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=list(rows[0]))
    w.writeheader()
    for r in rows:
        w.writerow({k: (f"{v:.9g}" if isinstance(v, float) else v) for k, v in r.items()})
    return buf.getvalue()


def write_contact(result: ContactGeometryResult, folder: Path) -> list[str]:
    """contact.csv, conicity.csv, contact.json and the figures into ``folder``; returns the
    names."""
    # lazy: matplotlib only when a command writes figures (start-up time of femodal --help)
    from ..viz.contact_plots import (
        conicity_figure,
        contact_angle_figure,
        contact_map_figure,
        delta_r_figure,
    )
    from ..viz.plots import save_figure  # lazy: plotting loads only when a command draws

    table, pair = result.table, result.pair
    (folder / "contact.csv").write_text(_csv(table.rows()))
    (folder / "conicity.csv").write_text(_csv(result.conicity))
    (folder / "contact.json").write_text(json.dumps(result.summary(), indent=1, default=float))
    figs = folder / "figures"
    names = ["contact.csv", "conicity.csv", "contact.json"]
    main = {side: [c.main(side) for c in table.contacts] for side in ("right", "left")}
    out = [
        delta_r_figure(table.y_m, table.delta_r_m),
        contact_angle_figure(table.y_m, {s: table.angle_deg(s) for s in main}),
        conicity_figure(result.conicity),
    ]
    stems = ["delta_r", "contact_angle", "conicity"]
    for side in ("right", "left"):
        w, r = pair.wheel(side), pair.rail(side)
        out.append(
            contact_map_figure(
                np.column_stack([w.y_m, w.z_m]),
                np.column_stack([r.y_m, r.z_m]),
                table.y_m,
                [p.y_wheel_m for p in main[side]],
                [p.y_rail_m for p in main[side]],
                side,
            )
        )
        stems.append(f"contact_points_{side}")
    for fig, stem in zip(out, stems):
        names += [f"figures/{p.name}" for p in save_figure(fig, figs / stem)]
    return names


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers,
        "contact",
        "wheel-rail contact geometry and equivalent conicity from profiles",
        __doc__,
    )
    add_job_arguments(p, "S1002 on 60E1 at 1:40, 1435/1360, both wheels", "out/contact")
    add_schema_flags(p, "contact")


def run(args: argparse.Namespace) -> int:
    job, name = job_from_args(args, example_contact_job, load_contact_job)
    check_output(args.out)
    console = stderr_console()
    with console.status(f"{name}: contact search over {job.n} shifts"):
        result = job.run()
    with staged_output(args.out) as tmp:
        names = write_contact(result, tmp)
    if not args.quiet:
        table = Table(title=f"{name}: contact geometry")
        for col in ("quantity", "right", "left"):
            table.add_column(col)
        onset = result.flange_onset_y_m
        table.add_row(
            "flange contact from y [mm]",
            f"{1e3 * onset['right']:.2f}",
            f"{1e3 * onset['left']:.2f}",
        )
        centre = result.centre()
        table.add_row(
            "contact angle at y = 0 [deg]",
            f"{centre.main('right').contact_angle_deg:.2f}",
            f"{centre.main('left').contact_angle_deg:.2f}",
        )
        table.add_row(
            "rolling radius at y = 0 [m]",
            f"{centre.main('right').rolling_radius_m:.5f}",
            f"{centre.main('left').rolling_radius_m:.5f}",
        )
        stdout_console().print(table)
        lam = result.lambda_eq_3mm
        if lam:
            stdout_console().print(
                f"equivalent conicity at 3 mm: {lam.get('harmonic', float('nan')):.3f} (harmonic), "
                f"{lam.get('regression', float('nan')):.3f} (regression)"
            )
    report_written(console, [args.out / n for n in names])
    return 0
