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
import json
from pathlib import Path
from typing import Sequence

import numpy as np
from rich.console import Console
from rich.table import Table

from ..basis.files import load_basis
from ..basis.mobility import contact_shapes, mobility
from ..basis.modal import ModalBasis
from ..errors import InputError
from ..files import atomic_write
from ..rail import load_rail_result
from ..rail.track import track_point_mobilities
from ..rom.exchange import save_state_space
from ..rom.exchange.measured import calibrate_with_file
from ..rom.rail_rom import RailFit, fit_rail_mobility
from ..rom.squeal.reduced import equivalent_wheel
from ..rom.statespace import combine, state_space
from ..rom.wheel_rom import ContactGeometry, WheelROM, wheel_rom
from .common import (
    add_command,
    check_output,
    report_written,
    staged_output,
    stderr_console,
    stdout_console,
)

__all__ = [
    "wheel_rom_report",
    "rail_targets",
    "fit_rail_targets",
    "write_rom",
    "rail_model_of",
    "wheel_rom_for",
    "add_parser",
    "run",
]


def wheel_rom_report(
    basis: ModalBasis,
    rom: WheelROM,
    f_min_hz: float,
    f_max_hz: float,
    side: str = "right",
    contact_angle_deg: float = 0.0,
) -> dict:
    """Kept modes, their equivalent single-DOF parameters (docs/theory/squeal.md#reduced) and the
    ROM's
    error against the full modal sum of the basis (point mobilities, 200 log-spaced frequencies)."""
    f = np.geomspace(max(f_min_hz, 20.0), f_max_hz, 200)
    full = mobility(
        basis, f, side=side, speed_m_s=rom.speed_m_s, contact_angle_deg=contact_angle_deg
    )
    Y = rom.model.mobility(f)[:, :4, :4]
    err = np.abs(Y - full).max(axis=(1, 2)) / np.abs(full).max(axis=(1, 2))
    psi = contact_shapes(basis, side, contact_angle_deg=contact_angle_deg)
    modes = []
    for i in rom.basis_modes:
        row = {
            "label": basis.label[i],
            "f_hz": float(basis.f_hz[i]),
            "damping_ratio": float(basis.damping_ratio[i]),
        }
        if np.hypot(psi[i, 1], psi[i, 2]) > 1e-9:  # torsional modes do not move the contact plane
            eq = equivalent_wheel(
                basis.f_hz[i], basis.modal_mass_kg[i], psi[i, 1], psi[i, 2], basis.damping_ratio[i]
            )
            row.update(
                {
                    "equivalent_mass_kg": float(eq.mass_kg),
                    "equivalent_stiffness_n_per_m": float(eq.stiffness_n_per_m),
                    "equivalent_damping_n_s_per_m": float(eq.damping_n_s_per_m),
                    "theta_deg": float(np.degrees(eq.theta_rad)),
                }
            )
        modes.append(row)
    return {
        "outputs": list(rom.model.outputs),
        "n_states": 2 * rom.model.n_modes,
        "n_pseudo_modes": rom.n_pseudo,
        "speed_m_s": rom.speed_m_s,
        "side": side,
        "band_hz": [f_min_hz, f_max_hz],
        "max_relative_error_vs_modal_sum": float(err.max()),
        "median_relative_error": float(np.median(err)),
        "modes": modes,
    }


def rail_targets(rail_h5: str | Path | None, f_hz: np.ndarray) -> dict[str, np.ndarray]:
    """Target point mobilities by direction: the analytical track models (None) or the SAFE
    result of ``femodal rail`` (rail.h5, first response point; x, y, z -> directions 1, 2, 3)."""
    if rail_h5 is None:
        return track_point_mobilities(f_hz)
    data = load_rail_result(rail_h5)
    f, Y = data.f_hz, data.mobility[0]
    return {
        d: np.interp(f_hz, f, Y[:, k, k].real) + 1j * np.interp(f_hz, f, Y[:, k, k].imag)
        for d, k in (("1", 0), ("2", 1), ("3", 2))
    }


def fit_rail_targets(targets: dict[str, np.ndarray], f_hz: np.ndarray) -> dict[str, RailFit]:
    """One fit per direction."""
    return {d: fit_rail_mobility(f_hz, Y, direction=d) for d, Y in targets.items()}


def write_rom(model, report: dict, out_dir: str | Path, stem: str) -> tuple[Path, ...]:
    """Write ``stem.npz``, ``stem.mat`` (state space) and ``stem.json`` (report), atomically."""
    out = Path(out_dir)
    ss = state_space(model)
    paths = (out / f"{stem}.npz", out / f"{stem}.mat", out / f"{stem}.json")
    save_state_space(ss, paths[0])
    save_state_space(ss, paths[1])
    text = json.dumps(report, indent=1)
    atomic_write(paths[2], lambda tmp: Path(tmp).write_text(text))
    return paths


def rail_model_of(fits: dict[str, RailFit]):
    """The block-diagonal rail model of the fits."""
    return combine([fits[d].model() for d in ("1", "2", "3", "6") if d in fits])


def wheel_rom_for(
    basis: ModalBasis,
    f_min_hz: float,
    f_max_hz: float | None,
    side: str,
    speed_m_s: float,
    contact_angle_deg: float,
    min_participation: float,
    contacts: Sequence[ContactGeometry] | None = None,
) -> WheelROM:
    """The wheel ROM of ``femodal rom wheel``."""
    contacts = contacts or (ContactGeometry(contact_angle_deg=contact_angle_deg),)
    return wheel_rom(
        basis,
        f_min_hz=f_min_hz,
        f_max_hz=f_max_hz,
        contacts=contacts,
        side=side,
        speed_m_s=speed_m_s,
        min_participation=min_participation,
    )


OUT = (
    "--out",
    dict(type=Path, default=Path("out/rom"), help="output folder [default: %(default)s]"),
)
WHEEL_OPTIONS = (
    ("basis", dict(type=Path, help="basis.h5 written by femodal wheel")),
    ("--f-min", dict(type=float, default=0.0, help="lowest kept mode, Hz [default: %(default)s]")),
    (
        "--f-max",
        dict(type=float, default=None, help="highest kept mode, Hz [default: the basis's limit]"),
    ),
    (
        "--side",
        dict(choices=("right", "left"), default="right", help="wheel side [default: %(default)s]"),
    ),
    (
        "--speed",
        dict(
            type=float, default=0.0, help="rolling speed in m/s (doublets) [default: %(default)s]"
        ),
    ),
    (
        "--contact-angle",
        dict(type=float, default=0.0, help="contact angle, degrees [default: %(default)s]"),
    ),
    (
        "--min-participation",
        dict(
            type=float,
            default=0.0,
            help="keep modes whose peak contact mobility is at least this fraction of the largest",
        ),
    ),
    (
        "--ema",
        dict(
            type=Path,
            default=None,
            help="measured modes (UFF 55 at the exported nodes, or CSV "
            "f_hz,damping_ratio[,label]): paired modes use the measured frequency and damping "
            "with FE shapes",
        ),
    ),
    OUT,
)
RAIL_OPTIONS = (
    (
        "rail",
        dict(
            nargs="?", type=Path, help="rail.h5 written by femodal rail (default: analytical track)"
        ),
    ),
    ("--f-min", dict(type=float, default=50.0, help="fit band start, Hz [default: %(default)s]")),
    ("--f-max", dict(type=float, default=5000.0, help="fit band end, Hz [default: %(default)s]")),
    OUT,
)


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers, "rom", "wheel and rail reduced-order models (state space, fit reports)", __doc__
    )
    sub = p.add_subparsers(dest="rom_kind", required=True, metavar="KIND")
    w = add_command(sub, "wheel", "wheel ROM from a modal basis", "Wheel ROM at the contact point.")
    r = add_command(
        sub,
        "rail",
        "equivalent modal track fitted to a rail mobility",
        "Equivalent modal track (docs/theory/track.md#equivalent-track) fitted per direction.",
    )
    for parser, options in ((w, WHEEL_OPTIONS), (r, RAIL_OPTIONS)):
        for flag, kwargs in options:
            parser.add_argument(flag, **kwargs)


def _check_band(args: argparse.Namespace) -> None:
    if args.f_min < 0 or (args.f_max is not None and not args.f_max > args.f_min):
        raise InputError(
            f"--f-min {args.f_min:g} and --f-max {args.f_max}: need 0 <= f-min < f-max (Hz)."
        )


def _wheel(args: argparse.Namespace, console: Console) -> list[Path]:
    if not 0 <= args.min_participation < 1:
        raise InputError(f"--min-participation {args.min_participation:g} must be in [0, 1).")
    if not 0 <= args.speed < 150:
        raise InputError(f"--speed {args.speed:g} must be a rolling speed in m/s (0 <= V < 150).")
    if not abs(args.contact_angle) < 90:
        raise InputError(f"--contact-angle {args.contact_angle:g} must be within +-90 degrees.")
    basis = load_basis(args.basis)
    calibration = []
    if args.ema is not None:
        basis, calibration = calibrate_with_file(basis, args.ema)
    f_max = args.f_max if args.f_max is not None else basis.f_max_hz
    rom = wheel_rom_for(
        basis, args.f_min, f_max, args.side, args.speed, args.contact_angle, args.min_participation
    )
    report = wheel_rom_report(basis, rom, args.f_min, f_max, args.side, args.contact_angle)
    report["calibration"] = calibration
    with staged_output(args.out) as tmp:
        write_rom(rom.model, report, tmp, "wheel_rom")
    console.print(
        f"wheel ROM: {len(rom.basis_modes)} modes ({report['n_states']} states, {rom.n_pseudo} "
        f"residual pseudo-modes); max error against the modal sum "
        f"{100 * report['max_relative_error_vs_modal_sum']:.2f} %"
    )
    return [args.out / f"wheel_rom{s}" for s in (".npz", ".mat", ".json")]


def _rail(args: argparse.Namespace, console: Console) -> list[Path]:
    f = np.geomspace(max(args.f_min, 1.0), args.f_max, 400)
    targets = rail_targets(args.rail, f)
    with stderr_console().status("fitting the rail mobilities"):
        fits = fit_rail_targets(targets, f)
    source = (
        str(args.rail) if args.rail else "analytical track (docs/theory/track.md#equivalent-track)"
    )
    report = {"source": source, "fits": [fit.report() for fit in fits.values()]}
    with staged_output(args.out) as tmp:
        write_rom(rail_model_of(fits), report, tmp, "rail_rom")
    table = Table(title="rail ROM fit")
    for col in ("direction", "f_n [Hz]", "zeta", "rms [dB]", "max [dB]", "passive", "notes"):
        table.add_column(col)
    for d, fit in fits.items():
        table.add_row(
            d,
            ", ".join(f"{x:.0f}" for x in fit.modes.f_hz),
            ", ".join(f"{x:.2f}" for x in fit.modes.zeta),
            f"{fit.rms_error_db:.2f}",
            f"{fit.max_error_db:.2f}",
            "yes" if fit.passive and fit.stable else "NO",
            "; ".join(fit.notes),
        )
    console.print(table)
    return [args.out / f"rail_rom{s}" for s in (".npz", ".mat", ".json")]


def run(args: argparse.Namespace) -> int:
    """Run ``femodal rom wheel`` or ``femodal rom rail``."""
    _check_band(args)
    check_output(args.out)
    paths = (_wheel if args.rom_kind == "wheel" else _rail)(args, stdout_console())
    report_written(stderr_console(), paths)
    return 0
