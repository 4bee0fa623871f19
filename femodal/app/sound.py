"""Sound radiation of a basis's modes: the axisymmetric BEM per harmonic (docs/theory/sound.md).

For every mode below --modes-below, the radiation efficiency σ at --count log-spaced frequencies
between --f-min and --f-max, and its sound power for a unit mean-square surface velocity; beside
each mode, σ at its own frequency from the engineering estimates (axial modes as a disc, radial
modes as a cylinder). The hub bore is taken as filled by a rigid axle (--axle rigid, from the
track centre to the axle end) or left open (--axle none).

Writes DIR/radiation.csv (mode, label, n, f_hz, sigma, lw_per_velocity_db, note, one row per mode
and frequency), DIR/radiation_modes.csv (each mode solved at its own frequency, with the
estimate; a torsional mode's sigma is empty, the note says why), DIR/radiation.json, and
DIR/figures/radiation.png|svg (σ curves) and directivity.png|svg;
with --pressure LABEL, DIR/figures/pressure_LABEL.png, the mode's surface pressure Re(p) cos nθ
at its own frequency for a unit modal velocity.

Examples
--------
  femodal wheel --example --out out/example
  femodal sound out/example/basis.h5 --out out/sound
  femodal sound out/example/basis.h5 --axle none --f-max 3000 --out out/sound_no_axle
  femodal sound out/example/basis.h5 --pressure "(3,0)" --out out/sound
"""

from __future__ import annotations

import argparse
import csv
import json
from pathlib import Path

import numpy as np
from rich.table import Table

from .. import __version__
from ..basis.files import load_basis
from ..errors import InputError
from ..limits import require_band
from ..sound import (
    AIR,
    NO_AXLE,
    PANELS_PER_WAVELENGTH,
    RIGID_AXLE,
    mode_estimate,
    mode_far_field,
    mode_radiation,
    solve_mode,
    sound_power_level_db,
)
from ..sound.resample import MAX_PANELS, estimated_panels, surface_at
from .common import (
    add_command,
    check_output,
    positive,
    positive_int,
    progress_bar,
    report_written,
    staged_output,
    stderr_console,
    stdout_console,
)

__all__ = ["add_parser", "run"]

DIRECTIVITY_MODES = 4


def add_parser(subparsers) -> None:
    p = add_command(subparsers, "sound", "sound radiation of a basis's modes (BEM)", __doc__)
    p.add_argument("basis", type=Path, help="basis.h5 written by femodal wheel or wheelset")
    p.add_argument("--out", type=Path, default=Path("out/sound"), help="output folder")
    p.add_argument("--f-min", type=float, default=100.0, help="lowest frequency [Hz]")
    p.add_argument("--f-max", type=float, default=5000.0, help="highest frequency [Hz]")
    p.add_argument("--count", type=int, default=40, help="log-spaced frequencies of the sweep")
    p.add_argument(
        "--modes-below", type=float, default=None, help="modes radiated [Hz; default: --f-max]"
    )
    p.add_argument("--axle", choices=("rigid", "none"), default="rigid", help="what fills the bore")
    p.add_argument(
        "--panels-per-wavelength",
        type=float,
        default=PANELS_PER_WAVELENGTH,
        help="BEM panels per acoustic wavelength (at each frequency)",
    )
    p.add_argument(
        "--pressure",
        action="append",
        default=[],
        metavar="LABEL",
        help="render the surface pressure of this mode at its frequency (pyvista; repeatable)",
    )


MAX_SWEEP = 2_000
"""The most frequencies of one sweep (each is a BEM solve of every mode)."""


def _check(args) -> None:
    positive("--f-min", args.f_min)
    positive("--f-max", args.f_max)
    positive("--modes-below", args.modes_below)
    positive("--panels-per-wavelength", args.panels_per_wavelength)
    positive_int("--count", args.count, minimum=2)
    if not args.f_max > args.f_min:
        raise InputError(f"--f-max {args.f_max} must be above --f-min {args.f_min} (Hz).")
    if not args.basis.is_file():
        raise InputError(f"basis {args.basis}: no such file; give a basis.h5 of femodal wheel.")
    require_band(args.f_max, "--f-max")
    if args.count > MAX_SWEEP:
        raise InputError(
            f"--count {args.count}: at most {MAX_SWEEP} frequencies (each is a BEM solve of every "
            "mode); give fewer."
        )


def _check_work(args, basis) -> None:
    """Refuse a surface too fine to solve (the panels grow with --f-max and
    --panels-per-wavelength), before any BEM."""
    panels = estimated_panels(basis, args.f_max, args.panels_per_wavelength, AIR.speed_m_s)
    if panels > MAX_PANELS:
        raise InputError(
            f"--f-max {args.f_max:g} with --panels-per-wavelength {args.panels_per_wavelength:g} "
            f"would need about {panels:.3g} panels, more than {MAX_PANELS:,}; lower either "
            "(8 panels per wavelength resolve sigma within about 1 %)."
        )


def _directivity(basis, radiation, index, surface_at_f, theta):
    """Far-field level (dB re its maximum) of a few modes at their own frequencies."""
    axial = [i for i, j in enumerate(index) if basis.family[j] == "axial"]
    chosen = (axial or list(range(len(index))))[:DIRECTIVITY_MODES]
    levels = {}
    for i in chosen:
        f = radiation.f_mode_hz[i]
        shape = basis.shapes[index[i]]
        far, _ = mode_far_field(surface_at_f(f), shape, int(basis.n[index[i]]), f, theta)
        level = 20.0 * np.log10(np.maximum(np.abs(far), 1e-300))
        levels[f"{radiation.label[i]} {radiation.f_mode_hz[i]:.0f} Hz"] = level - level.max()
    return levels


def _pressure_picture(basis, label, surface_at_f, folder: Path) -> Path:
    from ..viz.render import render_surface_pressure  # lazy: pyvista loads only here

    i = basis.index(label)
    f = float(basis.f_hz[i])
    surface = surface_at_f(f)
    solution = solve_mode(surface, basis.shapes[i], int(basis.n[i]), f)
    name = "pressure_" + "".join(c for c in label if c.isalnum() or c == ",").replace(",", "_")
    title = f"{label} {basis.f_hz[i]:.0f} Hz: Re p cos(n theta) [Pa per m/s kg^1/2]"
    return render_surface_pressure(
        surface, solution.pressure, int(basis.n[i]), title, folder / f"{name}.png"
    )


SILENT = "silent: no normal motion (torsional)"
"""The note of a mode that moves no air (sigma is undefined: no normal surface velocity)."""


def _sigma_cells(sigma: float, lw_db: float, estimate: float | None = None) -> tuple:
    """CSV cells of sigma (and the estimate), the level and the note: empty cells and the
    reason where the mode has no normal motion, never "nan"."""
    est = () if estimate is None else ("" if not np.isfinite(estimate) else f"{estimate:.6g}",)
    if not np.isfinite(sigma):
        return ("", *est, "", SILENT)
    return (f"{sigma:.6g}", *est, f"{lw_db:.3f}", "")


def _mode_json(r) -> dict:
    """One mode of radiation.json: sigma solved at its own frequency, null where it is silent."""
    finite = bool(np.isfinite(r[5]))
    return {
        "mode": int(r[0]),
        "label": r[1],
        "n": r[2],
        "family": r[3],
        "f_hz": float(r[4]),
        "sigma_bem": float(r[5]) if finite else None,
        "sigma_estimate": float(r[6]) if np.isfinite(r[6]) else None,
        "lw_per_velocity_db": float(r[7]) if finite else None,
        "note": "" if finite else SILENT,
    }


def _write_csv(path: Path, header, rows) -> None:
    with open(path, "w", newline="") as fh:
        writer = csv.writer(fh)
        writer.writerow(header)
        writer.writerows(rows)


def _mode_rows(basis, radiation, index):
    sigma0 = radiation.sigma_mode  # solved at each mode's own frequency
    power = radiation.medium.impedance * radiation.area_m2 * sigma0
    lw0 = sound_power_level_db(np.maximum(power, 1e-300))
    rows = []
    for i, j in enumerate(index):
        estimate = mode_estimate(
            basis.family[j],
            int(basis.n[j]),
            radiation.f_mode_hz[i],
            basis.nominal_radius_m,
            radiation.medium.speed_m_s,
        )
        rows.append(
            (
                j,
                basis.label[j],
                int(basis.n[j]),
                basis.family[j],
                radiation.f_mode_hz[i],
                sigma0[i],
                float(estimate),
                lw0[i],
            )
        )
    return rows


def run(args: argparse.Namespace) -> int:
    """Run ``femodal sound``: validate, compute, write into a staging folder, print."""
    from ..viz.plots import save_figure  # lazy: plotting loads only when a command draws
    from ..viz.sound_plots import directivity_figure, radiation_figure

    _check(args)
    check_output(args.out)
    basis = load_basis(args.basis)
    _check_work(args, basis)
    below = args.modes_below if args.modes_below is not None else args.f_max
    index = np.flatnonzero((basis.f_hz > 1.0) & (basis.f_hz <= below))
    if index.size == 0:
        raise InputError(
            f"--modes-below {below}: the basis has no elastic mode below it; raise it."
        )
    for label in args.pressure:
        if label not in basis.label:
            raise InputError(
                f"--pressure {label}: no such mode; the basis has {basis.label[:6]}..."
            )
    axle = RIGID_AXLE if args.axle == "rigid" else NO_AXLE
    f = np.geomspace(args.f_min, args.f_max, args.count)
    console = stderr_console()
    with progress_bar(console) as progress:
        bar = progress.add_task("BEM frequencies", total=len(f) + len(index))
        radiation = mode_radiation(
            basis,
            f,
            index,
            axle,
            panels_per_wavelength=args.panels_per_wavelength,
            progress=lambda done, _total: progress.update(bar, completed=done),
        )
    theta = np.linspace(0.0, np.pi, 181)
    at = lambda f: surface_at(basis, f, axle, args.panels_per_wavelength)
    with console.status("directivity"):
        levels = _directivity(basis, radiation, index, at, theta)
    rows = _mode_rows(basis, radiation, index)
    figures = Path("figures")
    with staged_output(args.out) as tmp:
        lw = radiation.lw_per_velocity_db
        _write_csv(
            tmp / "radiation.csv",
            ("mode", "label", "n", "f_hz", "sigma", "lw_per_velocity_db", "note"),
            [
                (
                    j,
                    radiation.label[i],
                    int(radiation.n[i]),
                    f"{fk:.6g}",
                    *_sigma_cells(radiation.sigma[i, k], lw[i, k]),
                )
                for i, j in enumerate(index)
                for k, fk in enumerate(radiation.f_hz)
            ],
        )
        _write_csv(
            tmp / "radiation_modes.csv",
            (
                "mode",
                "label",
                "n",
                "family",
                "f_hz",
                "sigma_bem",
                "sigma_estimate",
                "lw_per_velocity_db",
                "note",
            ),
            [(*r[:4], f"{r[4]:.6g}", *_sigma_cells(r[5], r[7], estimate=r[6])) for r in rows],
        )
        meta = {
            "femodal": __version__,
            "basis": str(args.basis),
            "axle": args.axle,
            "axle_inboard_m": axle.inboard_m if axle.present else None,
            "axle_outboard_m": axle.outboard_m if axle.present else None,
            "density_kg_m3": AIR.density_kg_m3,
            "speed_m_s": AIR.speed_m_s,
            "area_m2": radiation.area_m2,
            "panels": radiation.n_panels,
            "f_hz": [float(v) for v in radiation.f_hz],
            "convention": "e^{i omega t}; sigma = W / (rho c S <v^2>), S the wetted area",
            "modes": [_mode_json(r) for r in rows],
        }
        (tmp / "radiation.json").write_text(json.dumps(meta, indent=2))
        families = [basis.family[j] for j in index]
        files = save_figure(radiation_figure(radiation, families), tmp / figures / "radiation")
        files += save_figure(
            directivity_figure(theta, levels, "far-field directivity (0° = field-side axis)"),
            tmp / figures / "directivity",
        )
        for label in args.pressure:
            files.append(_pressure_picture(basis, label, at, tmp / figures))
    if not args.quiet:
        table = Table(title=f"radiation of {len(index)} modes ({args.axle} axle)")
        for name in ("mode", "f [Hz]", "σ BEM", "σ estimate", "Lw/<v²> [dB]"):
            table.add_column(name, justify="right")
        for r in rows:
            estimate = "" if not np.isfinite(r[6]) else f"{r[6]:.3g}"
            if not np.isfinite(r[5]):  # no normal motion: a torsional mode
                table.add_row(r[1], f"{r[4]:.1f}", "silent", estimate, "")
                continue
            table.add_row(r[1], f"{r[4]:.1f}", f"{r[5]:.3g}", estimate, f"{r[7]:.1f}")
        stdout_console().print(table)
    written = [args.out / n for n in ("radiation.csv", "radiation_modes.csv", "radiation.json")]
    report_written(console, written + [args.out / figures / Path(f).name for f in files])
    return 0
