"""Waveguide (SAFE) model of a rail on resilient pads.

Meshes the rail cross-section (and the pad layer under its foot), finds the positive-going
waves at every frequency, tracks them across frequency by eigenvector similarity, labels them
(vertical/lateral bending, torsion, longitudinal, web bending, foot flapping, vertical
shear-rotation), and computes point and cross mobilities at the response points. Writes DIR/rail.h5, DIR/dispersion.csv,
DIR/cut_ons.csv and DIR/mobility.csv, and prints the cut-on frequencies.

Examples:
  femodal rail --example --out out/rail
  femodal rail my_rail.toml --out out/my_rail
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console
from rich.progress import Progress
from rich.table import Table

from .common import job_from_args
from ..rail_job import WAVE_RESIDUAL_TOLERANCE, example_rail_job, load_rail_job, solve_rail, write_rail_results

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("rail", help="waveguide model of a rail: dispersion, cut-ons, mobilities",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("config", nargs="?", type=Path, help="job file (TOML, SI units); see the README for the schema")
    p.add_argument("--example", action="store_true", help="run the built-in 60E1-on-pads example")
    p.add_argument("--out", type=Path, default=Path("out/rail"), help="output folder [default: %(default)s]")
    p.add_argument("--quiet", action="store_true", help="print no cut-on table")
    p.add_argument("--view", type=float, default=None, metavar="F_HZ",
                   help="also write DIR/rail.rrd with the propagating waves at F_HZ animated on a rail segment")


def run(args: argparse.Namespace) -> int:
    job, name = job_from_args(args, example_rail_job, load_rail_job)
    console = Console(stderr=True)
    with Progress(console=console, transient=True, disable=args.quiet) as progress:
        task = progress.add_task("solving frequencies", total=job.solve.n_frequencies)
        result = solve_rail(job, progress=lambda i: progress.update(task, advance=1))
    args.out.parent.mkdir(parents=True, exist_ok=True)
    files = write_rail_results(result, args.out)
    if not args.quiet:
        table = Table(title=f"{name}: cut-on frequencies (kappa = 0)")
        table.add_column("f [Hz]", justify="right")
        table.add_column("wave")
        for f, label in zip(result.cut_on_hz, result.cut_on_labels):
            table.add_row(f"{f:.1f}", label)
        Console().print(table)
        enriched = f", basis enriched at {len(result.enriched_hz)} frequencies" if result.enriched_hz else ""
        console.print(f"solved on a reduced model of {result.basis_size} unknowns{enriched}; largest backward error "
                      f"of a tracked wave in the full model {result.max_wave_residual:.1e} (limit {WAVE_RESIDUAL_TOLERANCE:.0e})")
    console.print(f"wrote {', '.join(str(f) for f in files)}")
    if args.view is not None:
        from viz.views import view_rail

        console.print(f"wrote {view_rail(result, args.out, args.view)}")
    return 0
