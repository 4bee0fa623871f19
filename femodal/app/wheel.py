"""Compute the modal basis of a wheel cross-section.

Meshes the section (gmsh, quadratic triangles), solves every harmonic n = 0..n_max for all
modes below f_max_hz, classifies them ((n,m) axial, (n,r) radial, (n,c) circumferential) and
writes DIR/basis.h5, DIR/modes.json, DIR/section.msh and DIR/outline.csv.

Examples
--------
  femodal wheel --example --out out/example
  femodal wheel my_wheel.toml --out out/my_wheel
"""

from __future__ import annotations

import argparse
import logging
from pathlib import Path
from typing import Callable

import numpy as np
from rich import box
from rich.console import Console
from rich.table import Table

from ..basis import ModalBasis
from ..basis_files import save_basis, write_modes_json
from ..errors import InputError
from ..wheel_job import WheelJob, example_job, plausibility, refuse_unusual
from .common import (
    add_command,
    add_job_arguments,
    check_output,
    job_from_args,
    positive_int,
    progress_bar,
    refuse_overwriting_inputs,
    report_written,
    staged_output,
    stderr_console,
)
from .jobs.tables import job_files
from .jobs.wheel import load_job

__all__ = ["run_wheel", "mode_table", "low_confidence_note", "OUTPUT_FILES", "add_parser", "run"]

log = logging.getLogger(__name__)

OUTPUT_FILES = ("basis.h5", "modes.json", "section.msh", "outline.csv")


def _write_outline(job: WheelJob, path: Path) -> None:
    lines = ["region,r_m,z_m"]
    for region in job.section.regions:
        closed = np.vstack([region.outline, region.outline[:1]])
        lines += [f"{region.name},{r:.9g},{z:.9g}" for r, z in closed]
    path.write_text("\n".join(lines) + "\n")


def run_wheel(
    job: WheelJob,
    folder: str | Path,
    progress: Callable[[int], None] | None = None,
    workers: int | None = None,
) -> ModalBasis:
    """Run ``job`` and write ``basis.h5``, ``modes.json``, ``section.msh`` and ``outline.csv``
    into ``folder`` (the command's staging folder)."""
    folder = Path(folder)
    basis = job.run(progress=progress, msh_path=folder / "section.msh", workers=workers)
    save_basis(basis, folder / "basis.h5")
    write_modes_json(basis, folder / "modes.json")
    _write_outline(job, folder / "outline.csv")
    return basis


def add_parser(subparsers) -> None:
    p = add_command(subparsers, "wheel", "modal basis of a wheel cross-section", __doc__)
    add_job_arguments(
        p, "run the built-in 920 mm S1002 example wheel", "out/wheel", "print no mode table"
    )
    p.add_argument(
        "--view", action="store_true", help="also write DIR/wheel.rrd (every mode animated)"
    )
    p.add_argument("--spawn", action="store_true", help="with --view: open the rerun viewer")
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="harmonics solved at the same time (threads; the result is the same for any number) "
        "[default: the cores available]",
    )
    p.add_argument(
        "--allow-unusual",
        action="store_true",
        help="solve a wheel outside the railway range (rolling radius 0.15-0.7 m) anyway",
    )


def mode_table(basis: ModalBasis, title: str) -> Table:
    """The mode table printed by ``femodal wheel``: one line per mode within 80 columns (the
    multiplicity is n's, 1 for n = 0 and 2 above; modes.json has it)."""
    table = Table(title=title, box=box.SIMPLE_HEAD, pad_edge=False)
    for col in ("label", "n", "m", "family", "f [Hz]", "contact r/c/z", "confidence"):
        table.add_column(
            col, justify="right" if col in ("n", "m", "f [Hz]") else "left", no_wrap=True
        )
    for row in basis.mode_table():
        share = row["contact_share"]
        confidence = (
            ""
            if "confidence" not in row
            else f"{row['confidence']:.2f} {row['reason']}"
            + (" LOW" if row["low_confidence"] else "")
        )
        table.add_row(
            row["label"],
            str(row["n"]),
            "" if row["m"] < 0 else str(row["m"]),
            row["family"],
            f"{row['f_hz']:.1f}",
            f"{share['radial']:.2f} {share['circumferential']:.2f} {share['axial']:.2f}",
            confidence,
        )
    return table


def low_confidence_note(basis: ModalBasis) -> str | None:
    """A warning naming the labels of mixed modes (confidence below LOW_CONFIDENCE), or None."""
    low = [row["label"] for row in basis.mode_table() if row.get("low_confidence")]
    if not low:
        return None
    return (
        f"{len(low)} label(s) are low-confidence (mixed modes, marked LOW in the table and "
        f"low_confidence in modes.json): {', '.join(low)}"
    )


def run(args: argparse.Namespace) -> int:
    if args.spawn and not args.view:
        raise InputError("--spawn needs --view (it opens the recording --view writes).")
    positive_int("--workers", args.workers)
    job, name = job_from_args(args, example_job, load_job)
    check_output(args.out)
    refuse_overwriting_inputs(args.out, (*OUTPUT_FILES, "wheel.rrd"), job_files(args.config))
    if not args.allow_unusual:
        refuse_unusual(job)
    for note in plausibility(job):
        log.warning(note)
    console = stderr_console()
    with staged_output(args.out) as tmp:
        with progress_bar(console) as progress:
            task = progress.add_task("solving harmonics", total=job.solve.n_max + 1)
            basis = run_wheel(
                job, tmp, progress=lambda n: progress.update(task, advance=1), workers=args.workers
            )
        files = [args.out / f for f in OUTPUT_FILES]
        if args.view:
            from ..viz.views import view_wheel  # lazy: plotting loads only when a command draws

            with console.status("recording modes"):
                view_wheel(basis, tmp)
            files.append(args.out / "wheel.rrd")
    if not args.quiet:
        Console().print(
            mode_table(basis, f"{name}: {basis.n_modes} modes below {job.solve.f_max_hz:g} Hz")
        )
    note = low_confidence_note(basis)
    if note:
        log.warning(note)
    report_written(console, files)
    if args.spawn:
        from ..viz.views import spawn_viewer  # lazy: plotting loads only when a command draws

        spawn_viewer(args.out / "wheel.rrd")
    return 0
