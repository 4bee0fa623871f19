"""Waveguide (SAFE) model of a rail on resilient pads.

Meshes the rail cross-section (and the pad layer under its foot), finds the positive-going
waves at every frequency, tracks them across frequency by eigenvector similarity, labels them
(vertical/lateral bending, torsion, longitudinal, web bending, foot flapping, vertical
shear-rotation), and computes point and cross mobilities at the response points. Writes
DIR/rail.h5, DIR/dispersion.csv, DIR/cut_ons.csv and DIR/mobility.csv, and prints the cut-on
frequencies.

Config schema (unknown keys are errors)::

    [rail]      outline ("60E1" or a CSV path of (y, z) in m), loss_factor,
                response_y_m (lateral positions on the crown, m), load_half_width_m (force patch,
                m), [rail.material] E, nu, rho
    [pad]       stiffness_n_per_m2 | (stiffness_per_pad_n_per_m, spacing_m), thickness_m,
                loss_factor, nu, rho (omit the table for a free rail)
    [mesh]      size_m, tread_size_m (on the crown), tread_band_m
    [solve]     f_min_hz, f_max_hz, n_frequencies, n_waves, max_decay_db_per_m, contact_angle_deg

Examples
--------
  femodal rail --example --out out/rail
  femodal rail my_rail.toml --out out/my_rail
  femodal rail --example --out out/rail --view 1500
"""

from __future__ import annotations

import argparse

from rich.table import Table

from ..errors import InputError
from ..rail import RAIL_FILES, WAVE_RESIDUAL_TOLERANCE, propagating_waves, save_rail_result
from ..rail.job import example_rail_job
from .common import (
    add_command,
    add_job_arguments,
    check_output,
    job_from_args,
    positive,
    positive_int,
    progress_bar,
    refuse_overwriting_inputs,
    report_written,
    staged_output,
    stderr_console,
    stdout_console,
)
from .jobs.rail import load_rail_job
from .jobs.schema_flags import add_schema_flags

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers, "rail", "waveguide model of a rail: dispersion, cut-ons, mobilities", __doc__
    )
    add_job_arguments(p, "run the built-in 60E1-on-pads example", "out/rail")
    p.add_argument(
        "--view",
        type=float,
        default=None,
        metavar="F_HZ",
        help="also write DIR/rail.rrd with the propagating waves at F_HZ animated on a "
        "rail segment",
    )
    add_schema_flags(p, "rail")
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="frequencies solved at the same time (threads; the result is the same for any "
        "number) [default: the cores available]",
    )


def run(args: argparse.Namespace) -> int:
    positive("--view", args.view)
    positive_int("--workers", args.workers)
    job, name = job_from_args(args, example_rail_job, load_rail_job)
    if args.view is not None and not job.solve.f_min_hz <= args.view <= job.solve.f_max_hz:
        raise InputError(
            f"--view {args.view:g}: pick a frequency within the job's {job.solve.f_min_hz:g}-"
            f"{job.solve.f_max_hz:g} Hz."
        )
    check_output(args.out)
    refuse_overwriting_inputs(args.out, (*RAIL_FILES, "rail.rrd"))
    console = stderr_console()
    with staged_output(args.out) as tmp:
        with progress_bar(console) as progress:
            task = progress.add_task("solving frequencies", total=job.solve.n_frequencies)
            result = job.run(
                progress=lambda i: progress.update(task, advance=1), workers=args.workers
            )
        save_rail_result(result, tmp)
        files = [args.out / f for f in RAIL_FILES]
        if args.view is not None:
            from ..viz.views import view_rail  # lazy: plotting loads only when a command draws

            with console.status(f"recording the waves at {args.view:g} Hz"):
                view_rail(propagating_waves(result.model, args.view), tmp)
            files.append(args.out / "rail.rrd")
    if not args.quiet:
        table = Table(title=f"{name}: cut-on frequencies (kappa = 0)")
        table.add_column("f [Hz]", justify="right")
        table.add_column("wave")
        for f, label in zip(result.cut_on_hz, result.cut_on_labels):
            table.add_row(f"{f:.1f}", label)
        stdout_console().print(table)
        enriched = (
            f", basis enriched at {len(result.enriched_hz)} frequencies"
            if result.enriched_hz
            else ""
        )
        console.print(
            f"solved on a reduced model of {result.basis_size} unknowns{enriched}; largest "
            f"backward error "
            f"of a tracked wave in the full model {result.max_wave_residual:.1e} (limit "
            f"{WAVE_RESIDUAL_TOLERANCE:.0e})"
        )
    report_written(console, files)
    return 0
