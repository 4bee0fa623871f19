"""Studies at scale: design screening, worn-profile studies, statistical squeal occurrence.

Runs every task of the study (modal bases, cached by geometry + mesh + material; occurrence
variants analysed with the Nyquist loop) on a local dask cluster sized to this machine, on an
existing cluster (--scheduler), or in this process (--serial). Each task's result is stored
as it finishes; running the same command again skips finished tasks, so an interrupted study
resumes. Writes DIR/modes.csv (frequencies tracked across states by MAC), DIR/occurrence.csv,
DIR/ranking.csv, DIR/study.json, DIR/figures/ and DIR/report.html.

Every design and state is validated before any task runs (a bad one: exit 2, nothing run). A task
that fails at run time does not stop the others: the tables, figures and report are written for
the states whose tasks all succeeded, the failed ones are listed (study.json, report, the
console), and the command exits 3. DIR/tasks/ and DIR/cache/ are the resumable task store
(written as tasks finish); the tables, figures and report are replaced only when complete.

Examples
--------
  femodal study examples/study_wear.toml --out out/wear
  femodal study examples/study_occurrence.toml --out out/occurrence --workers 2
  femodal study examples/study_screening.toml --out out/screening --scheduler tcp://10.0.0.5:8786
"""

from __future__ import annotations

import argparse
import socket
from pathlib import Path
from urllib.parse import urlsplit

from rich.table import Table

from ...errors import InputError
from ..common import (
    add_command,
    add_wide_flag,
    check_output,
    positive_int,
    print_table,
    progress_bar,
    refuse_overwriting_inputs,
    report_written,
    staged_output,
    stderr_console,
)
from ..jobs.schema_flags import add_schema_flags
from .config import load_study
from .results import collect, write_results
from .runner import run_study

__all__ = ["add_parser", "run", "EXIT_PARTIAL"]

EXIT_PARTIAL = 3
"""Exit code of a study some of whose tasks failed (the others' results are written)."""


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers, "study", "design screening, wear and squeal-occurrence studies (dask)", __doc__
    )
    p.add_argument(
        "config",
        type=Path,
        help="study file (TOML, SI units); its tables: femodal study --help-schema",
    )
    add_schema_flags(p, "study")
    add_wide_flag(p, "the headers in full and each design's parameters")
    p.add_argument(
        "--out", type=Path, default=Path("out/study"), help="results folder [default: %(default)s]"
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="local dask worker processes [default: cores, at most 4]",
    )
    p.add_argument(
        "--scheduler", default=None, metavar="ADDRESS", help="run on an existing dask cluster"
    )
    p.add_argument("--serial", action="store_true", help="run in this process, without dask")


def check_scheduler(address: str, timeout_s: float = 5.0) -> None:
    """Refuse a --scheduler address where nothing answers, before the output folder is made.

    Parameters
    ----------
    address : str
        ``tcp://host:port`` (the scheme may be left out).
    timeout_s : float
        How long to wait for the connection, s.
    """
    parsed = urlsplit(address if "://" in address else f"tcp://{address}")
    try:
        host, port = parsed.hostname, parsed.port
    except ValueError:
        host = port = None
    if parsed.scheme not in ("tcp", "tls") or not host or port is None:
        raise InputError(
            f"--scheduler {address}: give the dask scheduler's address as tcp://HOST:PORT."
        )
    try:
        socket.create_connection((host, port), timeout=timeout_s).close()
    except OSError as exc:
        raise InputError(
            f"--scheduler {address}: no scheduler answers there ({exc.strerror or exc}); start "
            "one (dask scheduler) or leave --scheduler out to run on this machine."
        ) from None


STUDY_WRITES = (
    "manifest.json",
    "tasks/",
    "cache/",
    "study.json",
    "ranking.csv",
    "modes.csv",
    "occurrence.csv",
    "report.html",
    "figures/",
)
"""What a study writes into its --out folder (a name ending in / : a folder of files)."""


def _ranking_table(study, results, wide: bool = False) -> Table:
    """The ranking, one line per wheel within 80 columns (short headers, a design by its number;
    ``wide``: the headers in full and each design's parameters)."""
    title = f"{study.name}: ranking (propensity score, higher squeals more)"
    table = Table(title=title)
    long = ("rank", "wheel", "score", "squealing bands / variant", "coupling-prone pairs")
    short = ("rank", "wheel", "score", "bands/var", "pairs")
    for col in (long if wide else short) + ("squeal (est.)", "dB(A) at 2.5 m" if wide else "dB(A)"):
        table.add_column(col, no_wrap=not wide)
    for r, k in enumerate(results.ranking):
        level = results.levels[k]
        name = results.names[k] if wide else results.names[k].split(":")[0]
        table.add_row(
            str(r + 1),
            name,
            f"{results.scores[k]:.3f}",
            f"{results.occurrence[k].sum() / 100:.3f}",
            str(len(results.pairs[k])),
            f"{level['mode']} {level['f_hz']:.0f} Hz" if level else "-",
            f"{level['spl_dba_2_5m']:.0f}" if level else "-",
        )
    return table


def run(args: argparse.Namespace) -> int:
    from ...viz.report import write_report  # lazy: plotting loads only when a command draws

    positive_int("--workers", args.workers)
    study = load_study(args.config)
    check_output(args.out)
    # the store writes into --out as the tasks finish, before the results are staged
    refuse_overwriting_inputs(args.out, STUDY_WRITES)
    if args.scheduler is not None:
        check_scheduler(args.scheduler)
    console = stderr_console()
    with progress_bar(console) as progress:
        bar = progress.add_task(f"{study.name}: tasks", total=None)
        stats = run_study(
            study,
            args.out,
            workers=args.workers,
            scheduler=args.scheduler,
            serial=args.serial,
            progress=lambda done, total: progress.update(bar, completed=done, total=total),
        )
    console.print(
        f"{stats.executed} task(s) run, {stats.skipped} already done, {stats.failed} failed"
    )
    results = collect(study, args.out, partial=True)
    with staged_output(args.out) as tmp:
        write_results(study, results, tmp)
        write_report(tmp, title=f"femodal study: {study.name}")
    if not args.quiet:
        print_table(_ranking_table(study, results, args.wide), wide=args.wide)
    report_written(
        console,
        [args.out / n for n in ("ranking.csv", "modes.csv", "occurrence.csv", "report.html")],
    )
    if results.failed:
        for failure in results.failed:
            console.print(f"failed: {failure['name']} ({failure['task']}): {failure['error']}")
        console.print(
            f"{len({f['state'] for f in results.failed})} of {len(study.states)} states failed; "
            f"the others are written (exit {EXIT_PARTIAL})"
        )
        return EXIT_PARTIAL
    return 0
