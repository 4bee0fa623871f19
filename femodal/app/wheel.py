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
from rich.markup import escape
from rich.table import Table

from ..basis.files import save_basis, write_modes_json
from ..basis.modal import ModalBasis
from ..errors import InputError
from ..wheel.job import WheelJob, example_job, plausibility, refuse_unusual
from .common import (
    Stages,
    add_command,
    add_job_arguments,
    add_wide_flag,
    check_output,
    job_from_args,
    positive_int,
    print_table,
    progress_bar,
    refuse_overwriting_inputs,
    report_written,
    staged_output,
    stderr_console,
)
from .jobs.schema_flags import add_schema_flags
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
    stage: Callable[[str], None] | None = None,
) -> ModalBasis:
    """Run ``job`` and write ``basis.h5``, ``modes.json``, ``section.msh`` and ``outline.csv``
    into ``folder`` (the command's staging folder); ``stage`` is called with "meshed" and then
    with each file's name as it is written."""
    folder = Path(folder)
    stage = stage or (lambda name: None)
    basis = job.run(
        progress=progress,
        msh_path=folder / "section.msh",
        workers=workers,
        meshed=lambda nodes: stage("meshed"),
    )
    for name, write in (
        ("basis.h5", lambda path: save_basis(basis, path)),
        ("modes.json", lambda path: write_modes_json(basis, path)),
        ("outline.csv", lambda path: _write_outline(job, path)),
    ):
        write(folder / name)
        stage(name)
    return basis


def add_parser(subparsers) -> None:
    p = add_command(subparsers, "wheel", "modal basis of a wheel cross-section", __doc__)
    add_job_arguments(p, "run the built-in 920 mm S1002 example wheel", "out/wheel")
    p.add_argument(
        "--view", action="store_true", help="also write DIR/wheel.rrd (every mode animated)"
    )
    add_schema_flags(p, "wheel")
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
    add_wide_flag(p, "multiplicity, damping ratio and modal mass")


WIDE = ("mult", "damping", "modal mass [kg]")
RIGHT = ("n", "m", "f [Hz]", *WIDE)


def mode_table(basis: ModalBasis, title: str, wide: bool = False) -> Table:
    """The mode table printed by ``femodal wheel``: one line per mode within 80 columns (the
    multiplicity is n's, 1 for n = 0 and 2 above; modes.json has it); ``wide`` adds the
    multiplicity, the damping ratio and the modal mass."""
    table = Table(title=title, box=box.SIMPLE_HEAD, pad_edge=False)
    columns = ("label", "n", "m", "family", "f [Hz]", *(WIDE if wide else ()))
    for col in (*columns, "contact r/c/z", "confidence"):
        table.add_column(escape(col), justify="right" if col in RIGHT else "left", no_wrap=True)
    for row in basis.mode_table():
        share = row["contact_share"]
        confidence = (
            ""
            if "confidence" not in row
            else f"{row['confidence']:.2f} {row['reason']}"
            + (" LOW" if row["low_confidence"] else "")
        )
        extra = (
            (str(row["multiplicity"]), f"{row['damping_ratio']:.4f}", f"{row['modal_mass_kg']:.3g}")
            if wide
            else ()
        )
        table.add_row(
            row["label"],
            str(row["n"]),
            "" if row["m"] < 0 else str(row["m"]),
            row["family"],
            f"{row['f_hz']:.1f}",
            *extra,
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
    refuse_overwriting_inputs(args.out, (*OUTPUT_FILES, "wheel.rrd"))
    if not args.allow_unusual:
        refuse_unusual(job)
    for note in plausibility(job):
        log.warning(note)
    console = stderr_console()
    with staged_output(args.out) as tmp:
        with progress_bar(console) as progress:
            stages = Stages(
                progress,
                [("meshing", 1), ("solving harmonics", job.solve.n_max + 1), ("writing", 3)],
            )
            basis = run_wheel(
                job,
                tmp,
                progress=lambda n: stages.advance("solving harmonics"),
                workers=args.workers,
                stage=lambda name: stages.advance("meshing" if name == "meshed" else "writing"),
            )
        files = [args.out / f for f in OUTPUT_FILES]
        if args.view:
            from ..viz.views import view_wheel  # lazy: plotting loads only when a command draws

            with console.status("recording modes"):
                view_wheel(basis, tmp)
            files.append(args.out / "wheel.rrd")
    if not args.quiet:
        title = f"{name}: {basis.n_modes} modes below {job.solve.f_max_hz:g} Hz"
        print_table(mode_table(basis, title, wide=args.wide), wide=args.wide)
    note = low_confidence_note(basis)
    if note:
        log.warning(note)
    report_written(console, files)
    if args.spawn:
        from ..viz.views import spawn_viewer  # lazy: plotting loads only when a command draws

        spawn_viewer(args.out / "wheel.rrd")
    return 0
