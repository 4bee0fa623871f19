"""Compute the modal basis of a wheel cross-section.

Meshes the section (gmsh, quadratic triangles), solves every harmonic n = 0..n_max for all
modes below f_max_hz, classifies them ((n,m) axial, (n,r) radial, (n,c) circumferential) and
writes DIR/basis.h5, DIR/modes.json, DIR/section.msh and DIR/outline.csv.

Examples:
  femodal wheel --example --out out/example
  femodal wheel my_wheel.toml --out out/my_wheel
"""

from __future__ import annotations

import argparse
from pathlib import Path

from rich.console import Console
from rich.progress import Progress
from rich.table import Table

from ..config import example_job, load_job
from .common import job_from_args
from ..pipeline import run_wheel

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("wheel", help="modal basis of a wheel cross-section", description=__doc__,
                              formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("config", nargs="?", type=Path, help="job file (TOML, SI units); see the README for the schema")
    p.add_argument("--example", action="store_true", help="run the built-in 920 mm S1002 example wheel")
    p.add_argument("--out", type=Path, default=Path("out/wheel"), help="output folder [default: %(default)s]")
    p.add_argument("--quiet", action="store_true", help="print no mode table")
    p.add_argument("--view", action="store_true", help="also write DIR/wheel.rrd (every mode animated) and figures")
    p.add_argument("--spawn", action="store_true", help="with --view: open the rerun viewer")


def mode_table(basis, title: str) -> Table:
    table = Table(title=title)
    for col in ("label", "n", "m", "family", "f [Hz]", "mult.", "axial/radial/circ. at contact"):
        table.add_column(col, justify="right" if col in ("n", "m", "f [Hz]", "mult.") else "left")
    for row in basis.mode_table():
        share = row["contact_share"]
        table.add_row(row["label"], str(row["n"]), "" if row["m"] < 0 else str(row["m"]), row["family"],
                      f"{row['f_hz']:.1f}", str(row["multiplicity"]),
                      f"{share['axial']:.2f} / {share['radial']:.2f} / {share['circumferential']:.2f}")
    return table


def run(args: argparse.Namespace) -> int:
    job, name = job_from_args(args, example_job, load_job)
    console = Console(stderr=True)
    with Progress(console=console, transient=True, disable=args.quiet) as progress:
        task = progress.add_task("solving harmonics", total=job.solve.n_max + 1)
        result = run_wheel(job, args.out, progress=lambda n: progress.update(task, advance=1))
    if not args.quiet:
        Console().print(mode_table(result.basis, f"{name}: {result.basis.n_modes} modes below {job.solve.f_max_hz:g} Hz"))
    console.print(f"wrote {', '.join(str(f) for f in result.files)}")
    if args.view:
        from viz.views import spawn_viewer, view_wheel

        with console.status("recording modes"):
            rrd = view_wheel(result.basis, args.out)
        console.print(f"wrote {rrd}")
        if args.spawn:
            spawn_viewer(rrd)
    return 0
