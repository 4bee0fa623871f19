"""Squeal stability of a wheel on a rail: complex eigenvalues and the Nyquist loop.

Builds a wheel ROM from a modal basis (femodal wheel writes basis.h5), a rail ROM, and the
linearised contact points of the job, then prints every unstable frequency with its growth
rate, mechanism and the wheel modes responsible (the Nyquist crossings whose removal test
names them). Writes DIR/squeal.json. The job schema (TOML, SI units) is below; the built-in
example is Ding's (2018) reference case on the example wheel. The same job from Python:
femodal.rom.SquealScenario(...).run(basis).

Examples
--------
  femodal squeal --example --basis out/example/basis.h5 --out out/squeal
  femodal squeal my_case.toml --out out/my_case

Job schema (TOML, every key optional; defaults are Ding's (2018) reference input set,
docs/theory/squeal.md#frequency-domain: right wheel, 10 m/s, 62 kN, a = 6.1 mm, b = 4.1 mm, k_H =
1.12e9 N/m, contact angle
-1.5 degrees, lateral creepage -0.025 (right-hand curve, leading axle), mu0 = 0.3, Huang
lambda_f = 0.1, kappa = 0.005, soft-pad track)::

    [wheel]    basis (path to basis.h5; empty: the built-in example wheel), side, speed_m_s,
               f_min_hz, f_max_hz, min_participation; ema (measured modes, UFF 55 or CSV: the
               paired basis modes take their frequencies and damping); or the wheel as a
               mode table: [[wheel.modes]] or modes_csv
    [rail]     model = "ding" (published equivalent track), "fit" (fitted to the analytical
               track models), "safe" (the waveguide rail of ``file`` = rail.h5: a passive model of
               its mobility matrix at the contacts' positions on the head, cross and transfer terms
               included, or only the point mobilities with cross_terms = false; spin from the
               analytical beam) or "rigid"
    [friction] law = "constant" | "vj_huang" | "fastsim" | "polach", mu0, lambda_f, kappa
               (Huang, for vj_huang and fastsim), polach_A, polach_B_s_per_m, polach_kA,
               polach_kS (Polach), shear_modulus_pa, poisson
    [[contacts]] name, offset_m = [l1, l2, l3], contact_angle_deg, normal_load_n,
               semi_axes_m = [a, b], k_hertz_n_per_m, creepage = [gamma1, gamma2, gamma6 (1/m)]
    [sound]    f_min_hz, f_max_hz (first and last nominal 1/3-octave bands), harmonics
               (overtones of the limit cycle counted), axle = "rigid" | "none" (what fills
               the hub bore), axle_inboard_m, axle_outboard_m (the rigid axle's ends, z),
               wheel_lateral_m, density_kg_m3, speed_m_s; needs --time-domain; writes
               sound.csv (each tone's Lw and SPL), spectrum.csv (1/3-octave bands, dB and
               dB(A)) and figures/spectrum
    [[sound.microphones]] name, distance_m (from the track centre), height_m (above the
               rail head), along_m (default: one microphone 2.5 m away, 1.2 m high)
"""

from __future__ import annotations

import argparse
import csv
import json
from dataclasses import asdict
from pathlib import Path
from typing import Any, Mapping

from rich.table import Table

from ..errors import InputError
from ..files import atomic_write
from ..limits import require_memory
from ..rom.squeal.preflight import check_scenario_files
from ..rom.squeal.scenario import SquealResult, SquealScenario
from ..rom.squeal.timedomain import history_bytes
from .common import (
    add_command,
    add_job_arguments,
    add_wide_flag,
    check_output,
    job_from_args,
    positive,
    print_table,
    progress_bar,
    report_written,
    staged_output,
    stderr_console,
    stdout_console,
)
from .jobs.schema_flags import add_schema_flags
from .jobs.squeal import load_squeal_job

__all__ = ["write_squeal_result", "add_parser", "run"]


def write_squeal_result(
    result: SquealResult, path: str | Path, extra: Mapping[str, Any] | None = None
) -> None:
    """Write the result (and ``extra`` entries, e.g. time-domain results) as JSON, atomically."""
    text = json.dumps({**result.to_dict(), **(extra or {})}, indent=1, default=float)
    atomic_write(Path(path), lambda tmp: Path(tmp).write_text(text))


def add_parser(subparsers) -> None:
    p = add_command(
        subparsers,
        "squeal",
        "squeal stability: CEA and Nyquist, unstable frequencies and modes",
        __doc__,
    )
    add_job_arguments(
        p, "run Ding's reference case (docs/theory/squeal.md#frequency-domain)", "out/squeal"
    )
    add_schema_flags(p, "squeal")
    add_wide_flag(p, "the Nyquist frequency, the mechanisms in full and every participating mode")
    p.add_argument("--basis", type=Path, help="wheel basis.h5 (overrides [wheel] basis)")
    p.add_argument(
        "--time-domain",
        type=float,
        default=None,
        metavar="SECONDS",
        help="also integrate the nonlinear model for SECONDS (s): limit-cycle "
        "frequency, amplitudes and "
        "lateral/normal phase, and a time-history figure",
    )
    p.add_argument(
        "--two-mode",
        nargs=2,
        metavar="LABEL",
        help="also run the two-mode model of two wheel modes "
        "(e.g. '(6,0)' '(3,2)') at the first contact: critical friction and a mu x "
        "offset map",
    )


MECHANISM = {
    "falling friction": "falling",
    "mode coupling": "coupling",
    "wheel-rail coupling": "wheel-rail",
}
"""The mechanisms as the 80-column table names them (--wide: in full)."""


def _table(result, wide: bool = False) -> Table:
    """One line per unstable root within 80 columns: frequency, growth, mechanism, the leading
    wheel mode, the Nyquist loop gain and the responsible modes; ``wide`` adds the Nyquist
    frequency and every participating mode."""
    table = Table(title="unstable frequencies")
    columns = ["f [Hz]", "growth [1/s]", "mechanism", "wheel modes (CEA)" if wide else "mode (CEA)"]
    columns += ["Nyquist f [Hz]"] if wide else []
    columns += ["loop gain" if wide else "gain", "responsible"]
    for col in columns:
        table.add_column(col, no_wrap=not wide)
    crossings = result.nyquist.unstable
    for u in sorted(result.cea.unstable, key=lambda u: u.f_hz):
        near = min(crossings, key=lambda c: abs(c.f_hz - u.f_hz), default=None)
        match = near is not None and abs(near.f_hz / u.f_hz - 1) < 0.02
        shares = list(u.wheel_participation.items())[: 3 if wide else 1]
        modes = ", ".join(f"{k.label} {100 * v:.0f}%" for k, v in shares)
        responsible = [m.label for m in near.responsible] if match else []
        if not wide and len(responsible) > 2:
            responsible = responsible[:2] + [f"+{len(responsible) - 2}"]
        row = [
            f"{u.f_hz:.1f}",
            f"{u.growth_rate:.3g}",
            u.mechanism if wide else MECHANISM.get(u.mechanism, u.mechanism),
            modes,
        ]
        row += [f"{near.f_hz:.1f}" if match else "-"] if wide else []
        row += [f"{near.loop_gain:.2f}" if match else "-", ", ".join(responsible) or "-"]
        table.add_row(*row)
    return table


def _wheel(args: argparse.Namespace, job: SquealScenario):
    """The job's basis (calibrated when asked) and the calibration pairs, checked against the
    command line."""
    basis_path = args.basis or job.wheel.basis
    if not basis_path and not job.wheel_modes:
        raise InputError(
            "[wheel] basis: give the path of a basis.h5 (femodal wheel writes one), --basis, or a "
            "mode table."
        )
    if basis_path and job.wheel_modes:
        raise InputError("--basis and a mode table ([[wheel.modes]] or modes_csv): give one wheel.")
    check_output(args.out)
    basis, calibration = job.load_basis(basis_path) if basis_path else (None, [])
    if args.two_mode and args.two_mode[0] == args.two_mode[1]:
        raise InputError(f"--two-mode {' '.join(args.two_mode)}: give two different modes.")
    if args.two_mode:
        labels = basis.label if basis is not None else tuple(m.label for m in job.wheel_modes)
        missing = [label for label in args.two_mode if label not in labels]
        if missing:
            raise InputError(
                f"--two-mode {' '.join(args.two_mode)}: {missing} not in the wheel's modes; they "
                f"are {sorted(set(labels))}."
            )
    return basis, calibration


def _time_domain(job, basis, t_end_s: float, console, folder: Path, extra: dict, lines: list):
    """Integrate, draw the history and record the limit cycle; returns the figure files."""
    from ..viz.plots import save_figure, time_history_figure  # lazy: plotting loads only here

    with progress_bar(console) as progress:
        bar = progress.add_task("time domain [ms simulated]", total=round(1e3 * t_end_s))
        history, cycle = job.time_domain(
            basis, t_end_s, progress=lambda t: progress.update(bar, completed=round(1e3 * t))
        )
    extra["time_domain"] = {"t_end_s": t_end_s, **asdict(cycle)}
    lines.append(
        f"time domain: {cycle.f_hz:.1f} Hz, lateral {cycle.lateral_amplitude:.3g} m/s, normal "
        f"{cycle.normal_amplitude:.3g} m/s, phase {cycle.phase_deg:.0f} deg, "
        f"growth x{cycle.growth_ratio:.3g}"
    )
    figure = time_history_figure(history, title="wheel contact velocity")
    files = save_figure(figure, folder / "time_history")
    if job.sound is not None:
        files += _sound(job, basis, history, cycle, console, folder, extra, lines)
    return files


def _sound(job, basis, history, cycle, console, figures: Path, extra: dict, lines: list):
    """The limit cycle's sound: sound.csv, spectrum.csv and the spectrum figure."""
    from ..rom.squeal.sound import squeal_sound
    from ..viz.plots import save_figure
    from ..viz.sound_plots import spectrum_figure

    with console.status("sound: BEM of the limit cycle's tones"):
        sound = squeal_sound(basis, history, cycle, job.sound)
    folder = figures.parent
    rows = sound.rows()
    with open(folder / "sound.csv", "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    spectra = sound.spectra
    with open(folder / "spectrum.csv", "w", newline="") as fh:
        writer = csv.writer(fh)
        names = sound.microphones
        writer.writerow(
            ["band_hz", "lower_hz", "upper_hz", "lw_db", "lw_dba"]
            + [f"spl_db {m}" for m in names]
            + [f"spl_dba {m}" for m in names]
        )
        for b, centre in enumerate(spectra.nominal_hz):
            writer.writerow(
                [f"{centre:g}", f"{spectra.lower_hz[b]:.2f}", f"{spectra.upper_hz[b]:.2f}"]
                + [f"{sound.power_spectrum.level_db[b]:.2f}"]
                + [f"{sound.power_spectrum.a_weighted_db[b]:.2f}"]
                + [f"{spectra.level_db[i, b]:.2f}" for i in range(len(names))]
                + [f"{spectra.a_weighted_db[i, b]:.2f}" for i in range(len(names))]
            )
    extra["sound"] = {
        "lw_db": sound.lw_db,
        "lw_dba": float(sound.power_spectrum.total_dba),
        "microphones": {
            m: {"spl_db": float(spectra.total_db[i]), "spl_dba": float(spectra.total_dba[i])}
            for i, m in enumerate(sound.microphones)
        },
    }
    for i, m in enumerate(sound.microphones):
        lines.append(
            f"sound: Lw {sound.lw_db:.1f} dB; {m}: {spectra.total_dba[i]:.1f} dB(A) "
            f"({spectra.total_db[i]:.1f} dB)"
        )
    title = f"squeal at {cycle.f_hz:.0f} Hz: 1/3-octave spectrum"
    return save_figure(spectrum_figure(spectra, sound.microphones, title), figures / "spectrum")


def _two_mode(job, basis, labels, folder: Path, extra: dict, lines: list):
    """The two-mode map and critical friction of two modes; returns the figure files."""
    from ..viz.plots import save_figure, stability_map_figure  # lazy: plotting loads only here

    study = job.two_mode(basis, labels)
    title = f"two-mode model {' + '.join(labels)}"
    fig = stability_map_figure(
        study.mu,
        1e3 * study.offset_m,
        study.unstable,
        "friction coefficient mu",
        "lateral offset [mm]",
        title=title,
    )
    extra["two_mode"] = {"labels": list(study.labels), "critical": study.critical}
    for sign, crit in study.critical.items():
        text = (
            "stable up to |mu| = 1"
            if crit is None
            else f"unstable from |mu| = {crit['mu']:.3f} at {crit['f_hz']:.1f} Hz"
        )
        lines.append(f"two-mode {' + '.join(labels)}, mu {sign}: {text}")
    return save_figure(fig, folder / "two_mode_map")


def run(args: argparse.Namespace) -> int:
    """Run ``femodal squeal``: validate, compute, write into a staging folder, print."""
    from ..viz.plots import nyquist_figure, save_figure  # lazy: plotting loads only when run

    positive("--time-domain", args.time_domain)
    job, name = job_from_args(args, SquealScenario, load_squeal_job)
    if job.sound is not None and not args.time_domain:
        raise InputError(
            "[sound] radiates the limit cycle: add --time-domain T (e.g. 0.3 s) or drop [sound]."
        )
    basis, calibration = _wheel(args, job)
    # the checks femodal validate makes too: the basis, the contacts' points, the rail file, the
    # microphones, before anything is computed
    check_scenario_files(job, basis)
    if args.time_domain:
        # at least the wheel's modes are integrated (the rail's add to them)
        modes = len(basis.f_hz) if basis is not None else 1
        require_memory(
            history_bytes(modes, len(job.contacts), args.time_domain),
            f"--time-domain {args.time_domain:g}",
            "simulate a shorter time (a limit cycle settles in well under a second)",
        )
    console = stderr_console()
    extra, lines = {}, []
    if calibration:
        extra["calibration"] = calibration
        pairs = ", ".join(
            f"{c['label']} (MAC {c['mac']:.2f}, {100 * c['df']:+.1f} %)" for c in calibration
        )
        lines.append(f"calibrated with {len(calibration)} measured modes: {pairs}")
    figures = Path("figures")
    with staged_output(args.out) as tmp:
        with console.status(f"{name}: CEA and Nyquist"):
            result = job.run(basis)
        files = save_figure(nyquist_figure(result.nyquist), tmp / figures / "nyquist")
        if args.time_domain:
            files += _time_domain(
                job, basis, args.time_domain, console, tmp / figures, extra, lines
            )
        if args.two_mode:
            files += _two_mode(job, basis, args.two_mode, tmp / figures, extra, lines)
        write_squeal_result(result, tmp / "squeal.json", extra)
    if not args.quiet:
        if result.cea.unstable:
            print_table(_table(result, wide=args.wide), wide=args.wide)
        else:
            stdout_console().print(
                f"{name}: stable (no unstable root between {job.wheel.f_min_hz} and "
                f"{job.wheel.f_max_hz} Hz)"
            )
    for line in lines:
        stdout_console().print(line)
    written = [args.out / "squeal.json"] + [args.out / figures / Path(f).name for f in files]
    if job.sound is not None:
        written[1:1] = [args.out / "sound.csv", args.out / "spectrum.csv"]
    report_written(console, written)
    return 0
