"""Pair the modes of two wheel bases by their shapes: design variants, wear states, meshes.

Modes are matched within each nodal-diameter number n by MAC at common material points (A's
vertex nodes inside B's section, B's shapes interpolated there) together with frequency, one to
one. Prints each pair with its frequency change, MAC and label A -> label B, and writes
DIR/pairs.csv; with --inherit-labels also DIR/basis.h5, basis B labelled with A's labels.
A and B are basis.h5 files or folders holding one (the output of femodal wheel).

Examples
--------
  femodal compare out/new out/worn --out out/compare
  femodal compare out/new/basis.h5 out/refined/basis.h5 --out out/mesh --inherit-labels
"""

from __future__ import annotations

import argparse
import csv
import io
from pathlib import Path

from rich.table import Table

from ..basis.compare import inherit_labels, pair_bases
from ..basis.files import load_basis, save_basis
from ..errors import InputError
from .common import (
    add_command,
    check_output,
    report_written,
    staged_output,
    stderr_console,
    stdout_console,
)

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers, "compare", "pair the modes of two bases by MAC (designs, wear, meshes)", __doc__
    )
    p.add_argument("a", type=Path, help="reference basis.h5 (or its folder)")
    p.add_argument("b", type=Path, help="basis.h5 to compare (or its folder)")
    p.add_argument(
        "--out", type=Path, default=Path("out/compare"), help="output folder [default: %(default)s]"
    )
    p.add_argument(
        "--min-mac", type=float, default=0.5, help="smallest MAC of a pair [default: %(default)s]"
    )
    p.add_argument(
        "--inherit-labels", action="store_true", help="also write DIR/basis.h5: B with A's labels"
    )


def _basis_path(path: Path) -> Path:
    return path / "basis.h5" if path.is_dir() else path


COLUMNS = ("index_a", "index_b", "label_a", "label_b", "n", "f_a_hz", "f_b_hz", "df_percent", "mac")


def _pairs_csv(pairs) -> str:
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(COLUMNS))
    writer.writeheader()
    for p in pairs:
        writer.writerow(
            {
                "index_a": p.index_a,
                "index_b": p.index_b,
                "label_a": p.label_a,
                "label_b": p.label_b,
                "n": p.n,
                "f_a_hz": f"{p.f_a_hz:.6g}",
                "f_b_hz": f"{p.f_b_hz:.6g}",
                "df_percent": f"{p.df_percent:.4g}",
                "mac": f"{p.mac:.5f}",
            }
        )
    return buf.getvalue()


def run(args: argparse.Namespace) -> int:
    """Run ``femodal compare``: pair the modes of A and B, write pairs.csv (and B relabelled)."""
    if not 0 < args.min_mac <= 1:
        raise InputError(f"--min-mac {args.min_mac:g} must be in (0, 1].")
    check_output(args.out)
    a, b = load_basis(_basis_path(args.a)), load_basis(_basis_path(args.b))
    console = stderr_console()
    with console.status("pairing modes"):
        pairs = pair_bases(a, b, min_mac=args.min_mac)
    with staged_output(args.out) as tmp:
        (tmp / "pairs.csv").write_text(_pairs_csv(pairs))
        if args.inherit_labels:
            save_basis(inherit_labels(b, pairs), tmp / "basis.h5")
    if not args.quiet:
        table = Table(title=f"{len(pairs)} of {a.n_modes} modes of A paired with {b.n_modes} of B")
        for col in ("label A", "label B", "f A [Hz]", "f B [Hz]", "df [%]", "MAC"):
            table.add_column(col)
        for p in pairs:
            table.add_row(
                p.label_a,
                p.label_b,
                f"{p.f_a_hz:.1f}",
                f"{p.f_b_hz:.1f}",
                f"{p.df_percent:+.2f}",
                f"{p.mac:.3f}",
            )
        stdout_console().print(table)
    written = [args.out / "pairs.csv"] + ([args.out / "basis.h5"] if args.inherit_labels else [])
    report_written(console, written)
    return 0
