"""Reduced-order models for squeal solvers and other tools.

  femodal rom wheel BASIS.h5 --out DIR   wheel ROM at the contact point (state space with named
                                         signals) and its report: kept modes, equivalent
                                         single-DOF parameters, error against the full modal sum
  femodal rom rail [RAIL.h5] --out DIR   equivalent modal track fitted per direction to the
                                         analytical track models (default) or to the SAFE
                                         mobilities of `femodal rail`; fit errors in dB

Each writes STEM.npz and STEM.mat (A, B, C, D, signal names) and STEM.json.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from rom.exchange import calibrate_basis, pair_modes, read_modes_csv, read_uff_modes
from rom.jobs import fit_rail_targets, rail_model_of, rail_targets, wheel_rom_for, wheel_rom_report, write_rom

from ..basis import load_basis

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("rom", help="wheel and rail reduced-order models (state space, fit reports)",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="rom_kind", required=True, metavar="KIND")
    w = sub.add_parser("wheel", help="wheel ROM from a modal basis", description="Wheel ROM at the contact point.")
    w.add_argument("basis", type=Path, help="basis.h5 written by femodal wheel")
    w.add_argument("--f-min", type=float, default=0.0, help="lowest kept mode, Hz [default: %(default)s]")
    w.add_argument("--f-max", type=float, default=None, help="highest kept mode, Hz [default: the basis's limit]")
    w.add_argument("--side", choices=("right", "left"), default="right", help="wheel side [default: %(default)s]")
    w.add_argument("--speed", type=float, default=0.0, help="rolling speed in m/s (doublets) [default: %(default)s]")
    w.add_argument("--contact-angle", type=float, default=0.0, help="contact angle, degrees [default: %(default)s]")
    w.add_argument("--min-participation", type=float, default=0.0,
                   help="keep modes whose peak contact mobility is at least this fraction of the largest")
    w.add_argument("--ema", type=Path, default=None,
                   help="measured modes (UFF 55 at the exported nodes, or CSV f_hz,damping_ratio[,label]): paired "
                        "modes use the measured frequency and damping with FE shapes")
    w.add_argument("--out", type=Path, default=Path("out/rom"), help="output folder [default: %(default)s]")
    r = sub.add_parser("rail", help="equivalent modal track fitted to a rail mobility",
                       description="Equivalent modal track (physics.md section 11) fitted per direction.")
    r.add_argument("rail", nargs="?", type=Path, help="rail.h5 written by femodal rail (default: analytical track)")
    r.add_argument("--f-min", type=float, default=50.0, help="fit band start, Hz [default: %(default)s]")
    r.add_argument("--f-max", type=float, default=5000.0, help="fit band end, Hz [default: %(default)s]")
    r.add_argument("--out", type=Path, default=Path("out/rom"), help="output folder [default: %(default)s]")


def run(args: argparse.Namespace) -> int:
    console = Console()
    if args.rom_kind == "wheel":
        basis = load_basis(args.basis)
        pairs = []
        if args.ema is not None:
            measured = read_modes_csv(args.ema) if args.ema.suffix.lower() == ".csv" else read_uff_modes(args.ema)
            pairs = pair_modes(basis, measured)
            basis = calibrate_basis(basis, measured, pairs)
        f_max = args.f_max if args.f_max is not None else basis.f_max_hz
        rom = wheel_rom_for(basis, args.f_min, f_max, args.side, args.speed, args.contact_angle, args.min_participation)
        report = wheel_rom_report(basis, rom, args.f_min, f_max, args.side, args.contact_angle)
        report["calibration"] = [{"fe_mode": p.fe_mode, "measured": p.measured, "mac": p.mac, "df": p.df} for p in pairs]
        paths = write_rom(rom.model, report, args.out, "wheel_rom")
        console.print(f"wheel ROM: {len(rom.basis_modes)} modes ({report['n_states']} states, {rom.n_pseudo} residual "
                      f"pseudo-modes); max error against the modal sum {100 * report['max_relative_error_vs_modal_sum']:.2f} %")
    else:
        f = np.geomspace(args.f_min, args.f_max, 400)
        fits = fit_rail_targets(rail_targets(args.rail, f), f)
        report = {"source": str(args.rail) if args.rail else "analytical track (physics.md sections 11-12)",
                  "fits": [fit.report() for fit in fits.values()]}
        paths = write_rom(rail_model_of(fits), report, args.out, "rail_rom")
        table = Table(title="rail ROM fit")
        for col in ("direction", "f_n [Hz]", "zeta", "rms [dB]", "max [dB]", "passive", "notes"):
            table.add_column(col)
        for d, fit in fits.items():
            table.add_row(d, ", ".join(f"{x:.0f}" for x in fit.modes.f_hz), ", ".join(f"{x:.2f}" for x in fit.modes.zeta),
                          f"{fit.rms_error_db:.2f}", f"{fit.max_error_db:.2f}", "yes" if fit.passive and fit.stable else "NO",
                          "; ".join(fit.notes))
        console.print(table)
    Console(stderr=True).print(f"wrote {', '.join(str(p) for p in paths)}")
    return 0
