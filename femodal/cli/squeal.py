"""Squeal stability of a wheel on a rail: complex eigenvalues and the Nyquist loop.

Builds a wheel ROM from a modal basis (femodal wheel writes basis.h5), a rail ROM, and the
linearised contact points of the job, then prints every unstable frequency with its growth
rate, mechanism and the wheel modes responsible (the Nyquist crossings whose removal test
names them). Writes DIR/squeal.json. The job schema (TOML, SI units) is in the README; the
built-in example is Ding's (2018) reference case on the example wheel.

Examples:
  femodal squeal --example --basis out/example/basis.h5 --out out/squeal
  femodal squeal my_case.toml --out out/my_case
"""

from __future__ import annotations

import argparse
from dataclasses import asdict
from pathlib import Path

from rich.console import Console
from rich.table import Table

from rom.squeal.job import SquealJob, load_squeal_job, run_squeal, time_domain, two_mode_study, write_squeal_result

from ..basis import load_basis
from .common import job_from_args

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("squeal", help="squeal stability: CEA and Nyquist, unstable frequencies and modes",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("config", nargs="?", type=Path, help="squeal job (TOML, SI units); see the README for the schema")
    p.add_argument("--example", action="store_true", help="run Ding's reference case (physics.md section 9)")
    p.add_argument("--basis", type=Path, help="wheel basis.h5 (overrides [wheel] basis)")
    p.add_argument("--out", type=Path, default=Path("out/squeal"), help="output folder [default: %(default)s]")
    p.add_argument("--quiet", action="store_true", help="print no table")
    p.add_argument("--time-domain", type=float, default=None, metavar="SECONDS",
                   help="also integrate the nonlinear model for SECONDS (s): limit-cycle frequency, amplitudes and "
                        "lateral/normal phase, and a time-history figure")
    p.add_argument("--two-mode", nargs=2, metavar="LABEL", help="also run the two-mode model of two wheel modes "
                   "(e.g. '(6,0)' '(3,2)') at the first contact: critical friction and a mu x offset map")


def _table(result) -> Table:
    table = Table(title="unstable frequencies")
    for col in ("f [Hz]", "growth [1/s]", "mechanism", "wheel modes (CEA)", "Nyquist f [Hz]", "loop gain", "responsible"):
        table.add_column(col)
    crossings = result.nyquist.unstable
    for u in sorted(result.cea.unstable, key=lambda u: u.f_hz):
        near = min(crossings, key=lambda c: abs(c.f_hz - u.f_hz), default=None)
        match = near is not None and abs(near.f_hz / u.f_hz - 1) < 0.02
        modes = ", ".join(f"{k} {100 * v:.0f}%" for k, v in list(u.wheel_participation.items())[:3])
        table.add_row(f"{u.f_hz:.1f}", f"{u.growth_rate:.3g}", u.mechanism, modes,
                      f"{near.f_hz:.1f}" if match else "-", f"{near.loop_gain:.2f}" if match else "-",
                      ", ".join(result.nyquist.responsible.get(round(near.f_hz, 6), [])) if match else "-")
    return table


def run(args: argparse.Namespace) -> int:
    from viz.plots import nyquist_figure, save_figure, stability_map_figure, time_history_figure

    job, name = job_from_args(args, SquealJob, load_squeal_job)
    console = Console(stderr=True)
    basis_path = args.basis or job.wheel.basis
    basis = load_basis(basis_path) if basis_path else None
    with console.status(f"{name}: CEA and Nyquist"):
        result = run_squeal(job, basis)
    figures = args.out / "figures"
    extra, lines, files = {}, [], save_figure(nyquist_figure(result.nyquist), figures / "nyquist")
    if args.time_domain:
        with console.status(f"time domain, {args.time_domain} s"):
            history, cycle = time_domain(job, basis, args.time_domain)
        files += save_figure(time_history_figure(history, title="wheel contact velocity"), figures / "time_history")
        extra["time_domain"] = {"t_end_s": args.time_domain, **asdict(cycle)}
        lines.append(f"time domain: {cycle.f_hz:.1f} Hz, lateral {cycle.lateral_amplitude:.3g} m/s, normal "
                     f"{cycle.normal_amplitude:.3g} m/s, phase {cycle.phase_deg:.0f} deg, growth x{cycle.growth_ratio:.3g}")
    if args.two_mode:
        study = two_mode_study(basis, args.two_mode, job)
        fig = stability_map_figure(study["mu"], 1e3 * study["offset_m"], study["unstable"], "friction coefficient mu",
                                   "lateral offset [mm]", title=f"two-mode model {' + '.join(args.two_mode)}")
        files += save_figure(fig, figures / "two_mode_map")
        extra["two_mode"] = {"labels": study["labels"], "critical": study["critical"]}
        for sign, crit in study["critical"].items():
            text = "stable up to |mu| = 1" if crit is None else f"unstable from |mu| = {crit['mu']:.3f} at {crit['f_hz']:.1f} Hz"
            lines.append(f"two-mode {' + '.join(args.two_mode)}, mu {sign}: {text}")
    path = args.out / "squeal.json"
    write_squeal_result(result, path, extra)
    if not args.quiet:
        if result.cea.unstable:
            Console().print(_table(result))
        else:
            Console().print(f"{name}: stable (no unstable root between {job.wheel.f_min_hz} and {job.wheel.f_max_hz} Hz)")
    for line in lines:
        Console().print(line)
    console.print(f"wrote {', '.join(str(f) for f in [path, *files])}")
    return 0
