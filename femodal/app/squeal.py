"""Squeal stability of a wheel on a rail: complex eigenvalues and the Nyquist loop.

Builds a wheel ROM from a modal basis (femodal wheel writes basis.h5), a rail ROM, and the
linearised contact points of the job, then prints every unstable frequency with its growth
rate, mechanism and the wheel modes responsible (the Nyquist crossings whose removal test
names them). Writes DIR/squeal.json. The job schema (TOML, SI units) is in the README; the
built-in example is Ding's (2018) reference case on the example wheel.

Examples:
  femodal squeal --example --basis out/example/basis.h5 --out out/squeal
  femodal squeal my_case.toml --out out/my_case

Job schema (TOML, every key optional; defaults are Ding's (2018) reference input set, docs/theory/squeal.md#frequency-domain: right wheel, 10 m/s, 62 kN, a = 6.1 mm, b = 4.1 mm, k_H = 1.12e9 N/m, contact angle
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
"""

from __future__ import annotations

import argparse
import dataclasses
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np
from rich.console import Console
from rich.table import Table

from ..basis import ModalBasis, load_basis
from ..errors import InputError
from ..files import atomic_write
from ..rom.contacts import ContactPoint
from ..rom.scenario import LAWS, ContactInput, FrictionInput, check_contact, check_friction, constant_law, creep_law, linear_contact
from ..rom.rail_rom import fit_rail_mobility, track_rom
from ..rom.squeal.cea import CEAResult, complex_eigenvalues
from ..rom.squeal.nyquist import NyquistResult, nyquist, responsible_modes
from ..rom.squeal.sources import rail_at_contacts
from ..rom.squeal.timedomain import NonlinearContact, limit_cycle, simulate
from ..rom.squeal.twomode import TwoModeModel, modes_from_basis
from ..rom.statespace import combine
from ..rom.tabulated import tabulated_model, tabulated_two_mode
from ..rom.wheel_rom import wheel_rom
from ..track import track_point_mobilities
from .common import add_job_arguments, check_output, job_from_args, positive, progress_bar, staged_output, stderr_console
from .config import build_from_table, check_keys, number_list, read_toml
from .measured import calibrate_with_measured
from .modes_table import parse_modes_table, read_modes_csv

__all__ = ["LAWS", "WheelInput", "RailInput", "FrictionInput", "ContactInput", "SquealJob", "SquealResult", "parse_squeal_job",
           "load_squeal_job", "linear_contact", "run_squeal", "write_squeal_result", "two_mode_study", "rail_model_for",
           "creep_law", "constant_law", "time_domain", "coupled_models", "add_parser", "run"]


@dataclass(frozen=True, kw_only=True)
class WheelInput:
    basis: str = ""
    modes_csv: str = ""
    ema: str = ""
    side: str = "right"
    speed_m_s: float = 10.0
    f_min_hz: float = 200.0
    f_max_hz: float = 6000.0
    min_participation: float = 0.0


@dataclass(frozen=True, kw_only=True)
class RailInput:
    model: str = "ding"
    file: str = ""
    cross_terms: bool = True


@dataclass(frozen=True, kw_only=True)
class ProfileContactInput:
    """``[contact]``: derive the contact points from the wheel and rail profiles (``femodal contact``)
    at a lateral shift of the wheelset instead of typing them. ``profile`` and
    ``profile_reference_y_m`` must be the ones the basis's wheel was meshed with."""

    from_profiles: bool = False
    profile: str = "S1002"
    profile_reference_y_m: float = 0.0
    rail: str = "60E1"
    rail_canted: str = "auto"
    inclination: str = "1:40"
    gauge_m: float = 1.435
    flange_back_m: float = 1.360
    tape_offset_m: float = 0.070
    lateral_shift_m: float = 0.0
    normal_load_n: float = 62e3
    hollow_depth_m: float = 0.0
    hollow_half_width_m: float = 0.035


@dataclass(frozen=True, kw_only=True)
class SquealJob:
    wheel: WheelInput = WheelInput()
    rail: RailInput = RailInput()
    friction: FrictionInput = FrictionInput()
    contacts: tuple[ContactInput, ...] = (ContactInput(),)
    contact: ProfileContactInput = ProfileContactInput()
    wheel_modes: tuple = ()  # TabulatedMode: the wheel as a mode table instead of a basis


@dataclass(frozen=True)
class SquealResult:
    """What a squeal job found: linearised contacts, CEA and Nyquist results, and the job."""

    job: SquealJob
    contacts: tuple[ContactPoint, ...]
    cea: CEAResult
    nyquist: NyquistResult
    rail_fit_notes: tuple[str, ...] = field(default=())

    def to_dict(self) -> dict:
        """Plain values for JSON."""
        return {"job": asdict(self.job),
                "contacts": [{"name": c.name, "mu": list(map(float, c.mu)), "dmu_dgamma": np.asarray(c.dmu_dgamma).tolist(),
                              "dmu_dN": list(map(float, c.dmu_dN))} for c in self.contacts],
                "cea": self.cea.to_dict(), "nyquist": self.nyquist.to_dict(), "rail_fit_notes": list(self.rail_fit_notes)}


def _tuple_fields(table: Mapping[str, Any], names, where: str) -> dict:
    out = dict(table)
    for name, length in names:
        if name in out:
            out[name] = number_list(out[name], length, f"[{where}] {name}")
    return out


def parse_squeal_job(data: Mapping[str, Any], base: Path = Path(".")) -> SquealJob:
    """A :class:`SquealJob` from a parsed TOML mapping (paths relative to ``base``)."""
    check_keys(data, ["wheel", "rail", "friction", "contacts", "contact"], "top level")
    wheel_table = dict(data.get("wheel", {}))
    tables = wheel_table.pop("modes", None)
    wheel = build_from_table(WheelInput, wheel_table, "wheel")
    if wheel.basis:
        wheel = WheelInput(**{**asdict(wheel), "basis": str((base / wheel.basis).resolve())})
    for key in ("modes_csv", "ema"):
        if getattr(wheel, key):
            wheel = WheelInput(**{**asdict(wheel), key: str((base / getattr(wheel, key)).resolve())})
    if wheel.ema and (wheel.modes_csv or tables):
        raise InputError("[wheel] ema calibrates a basis (its measured modes pair with the basis's modes); "
                         "a mode table is already the measured wheel: drop ema or give a basis.")
    if sum(bool(x) for x in (wheel.basis, wheel.modes_csv, tables)) > 1:
        raise InputError("[wheel]: give one of basis, modes_csv or [[wheel.modes]].")
    wheel_modes = parse_modes_table(tables) if tables else read_modes_csv(wheel.modes_csv) if wheel.modes_csv else ()
    _check_wheel_input(wheel)
    rail = build_from_table(RailInput, data.get("rail", {}), "rail")
    if rail.model not in ("ding", "fit", "rigid", "safe"):
        raise InputError(f"[rail] model = {rail.model!r} must be 'ding', 'fit', 'safe' or 'rigid'.")
    if (rail.model == "safe") != bool(rail.file):
        raise InputError("[rail] file (a rail.h5 written by femodal rail) goes with model = 'safe'." if rail.file else
                         "[rail] model = 'safe' needs file = the rail.h5 written by femodal rail.")
    if rail.file:
        rail = RailInput(model=rail.model, file=str((base / rail.file).resolve()), cross_terms=rail.cross_terms)
    friction = build_from_table(FrictionInput, data.get("friction", {}), "friction")
    check_friction(friction)
    contacts = []
    for i, table in enumerate(data.get("contacts", [{}])):
        where = f"contacts[{i}]"
        t = _tuple_fields(table, [("offset_m", 3), ("semi_axes_m", 2), ("creepage", 3), ("point_rz", 2)], where)
        contacts.append(check_contact(build_from_table(ContactInput, t, where)))
    if not contacts:
        raise InputError("[[contacts]]: give at least one contact point.")
    contact = build_from_table(ProfileContactInput, data.get("contact", {}), "contact")
    if contact.from_profiles:
        contact = _check_profile_contact(contact, base)
    if wheel_modes and contact.from_profiles:
        raise InputError("[contact] from_profiles needs a basis (the contact's point on the FE section), not a mode table.")
    return SquealJob(wheel=wheel, rail=rail, friction=friction, contacts=tuple(contacts), contact=contact,
                     wheel_modes=wheel_modes)


def _profile_contact_job(c: ProfileContactInput, radius_m: float):
    """The ``femodal contact`` job of a squeal job's ``[contact]`` table (both wheels alike)."""
    from .contact import parse_contact_job

    return parse_contact_job({"wheels": {"profile": c.profile, "profile_reference_y_m": c.profile_reference_y_m,
                                         "nominal_radius_m": radius_m, "flange_back_m": c.flange_back_m,
                                         "tape_offset_m": c.tape_offset_m},
                              "track": {"rail": c.rail, "rail_canted": c.rail_canted, "inclination": c.inclination,
                                        "gauge_m": c.gauge_m},
                              "sweep": {"y_min_m": c.lateral_shift_m - 1e-4, "y_max_m": c.lateral_shift_m + 1e-4, "n": 3}})


def _check_profile_contact(c: ProfileContactInput, base: Path) -> ProfileContactInput:
    """Paths resolved against the job file, every value checked (through the contact job's parser)."""
    from ..rail.section import SHIPPED_RAILS
    from ..wheel import SHIPPED_PROFILES

    c = dataclasses.replace(c, profile=c.profile if c.profile in SHIPPED_PROFILES else str((base / c.profile).resolve()),
                            rail=c.rail if c.rail in SHIPPED_RAILS else str((base / c.rail).resolve()))
    if not c.normal_load_n > 0:
        raise InputError(f"[contact] normal_load_n = {c.normal_load_n!r} must be a positive vertical wheel load in N.")
    _profile_contact_job(c, 0.46)
    return c


def resolve_contacts(job: SquealJob, basis: ModalBasis) -> SquealJob:
    """The job with its contacts derived from the profiles when ``[contact] from_profiles``: the
    closed points of the job's side at the lateral shift, the load split between them, Hertz at
    each, the wheel's shapes at each point of the section's boundary; the first ``[[contacts]]``
    table gives the creepage. Otherwise the job as it is."""
    if not job.contact.from_profiles:
        return job
    from ..rom.wheelrail import contact_at, wheel_profile_from_tread
    from ..rom.wheelrail.loads import scenario_contacts
    from ..wheel import WheelDesign, tread_curve
    from .contact import placed_pair

    c = job.contact
    design = WheelDesign(profile=c.profile, profile_reference_y_m=c.profile_reference_y_m, nominal_radius_m=basis.nominal_radius_m,
                         hollow_depth_m=c.hollow_depth_m, hollow_half_width_m=c.hollow_half_width_m)
    wheel = wheel_profile_from_tread(tread_curve(design), basis.nominal_radius_m, Path(c.profile).name)
    pair = placed_pair(_profile_contact_job(c, basis.nominal_radius_m), wheels={"right": wheel, "left": wheel})
    at = contact_at(pair, c.lateral_shift_m)
    contacts = scenario_contacts(pair, at, job.wheel.side, job.contact.normal_load_n, template=job.contacts[0])
    return dataclasses.replace(job, contacts=contacts)


def load_squeal_job(path: str | Path) -> SquealJob:
    """Read and parse a squeal job TOML file."""
    return parse_squeal_job(read_toml(path), base=Path(path).parent)


def _check_wheel_input(w: WheelInput) -> None:
    if w.side not in ("right", "left"):
        raise InputError(f"[wheel] side = {w.side!r} must be 'right' or 'left'.")
    if not 0 <= w.f_min_hz < w.f_max_hz:
        raise InputError(f"[wheel] need 0 <= f_min_hz < f_max_hz, got {w.f_min_hz} and {w.f_max_hz} Hz.")
    if not 0 < w.speed_m_s < 150:
        raise InputError(f"[wheel] speed_m_s = {w.speed_m_s!r} must be a rolling speed in m/s (0 < V < 150).")
    if not 0 <= w.min_participation < 1:
        raise InputError(f"[wheel] min_participation = {w.min_participation!r} must be in [0, 1).")


def time_domain(job: SquealJob, basis: ModalBasis, t_end_s: float, initial_velocity: float = 1e-4, progress=None):
    """Nonlinear time integration of the job (wheel ROM, rail ROM, every contact with its law):
    returns (TimeHistory, LimitCycle at the first contact over the last third)."""

    job = resolve_contacts(job, basis)
    w = job.wheel
    contacts, wheel, rail, _ = coupled_models(job, basis)
    nonlinear = [NonlinearContact(cp, creep_law(c, job.friction, w.speed_m_s) or constant_law(c, job.friction), c.creepage)
                 for cp, c in zip(contacts, job.contacts)]
    history = simulate(wheel, rail, nonlinear, t_end_s, initial_velocity=initial_velocity, progress=progress)
    return history, limit_cycle(history, t_end_s / 3)


def rail_model_for(job: SquealJob):
    """The job's one-point rail model (None for a rigid rail) and notes on its fit."""
    if job.rail.model == "rigid":
        return None, ()
    if job.rail.model == "ding":
        return track_rom(), ()
    f = np.geomspace(50.0, max(job.wheel.f_max_hz, 5000.0), 400)
    fits = {d: fit_rail_mobility(f, Y, direction=d) for d, Y in track_point_mobilities(f).items()}
    notes = tuple(f"direction {d}: {fit.rms_error_db:.2f} dB rms" for d, fit in fits.items())
    return combine([fits[d].model() for d in ("1", "2", "3", "6")]), notes


def coupled_models(job: SquealJob, basis: ModalBasis):
    """The job's linearised contacts, wheel ROM and rail model at those contacts (None: rigid
    rail), and notes on the rail fit; the job's contacts as given (see :func:`resolve_contacts`)."""
    w = job.wheel
    contacts = tuple(linear_contact(c, job.friction, w.speed_m_s) for c in job.contacts)
    if job.wheel_modes:
        wheel = tabulated_model(job.wheel_modes, [c.name for c in contacts], w.side)
    else:
        wheel = wheel_rom(basis, f_min_hz=w.f_min_hz, f_max_hz=w.f_max_hz, contacts=contacts, side=w.side,
                          speed_m_s=w.speed_m_s, min_participation=w.min_participation).model
    if job.rail.model == "safe":
        rail, notes = safe_rail_at(job, contacts)
        return contacts, wheel, rail, notes
    rail_model, notes = rail_model_for(job)
    rail = rail_at_contacts(rail_model, contacts) if rail_model is not None else None
    return contacts, wheel, rail, notes


def safe_rail_at(job: SquealJob, contacts):
    """The waveguide rail of ``[rail] file`` at the contacts (femodal.rom.rail_mimo) and notes on its fit."""
    from ..rail.store import load_rail_result
    from ..rom.rail_mimo import waveguide_rail_model

    data = load_rail_result(job.rail.file)
    if data.transfer is None:
        raise InputError(f"[rail] file '{job.rail.file}' has no mobility matrix between its points (written before femodal "
                         "stored it): run femodal rail again.")
    f = np.geomspace(50.0, 6000.0, 200)
    spin = fit_rail_mobility(f, track_point_mobilities(f)["6"], direction="6").model()
    model, (fit_x, fit_yz) = waveguide_rail_model(data.f_hz, data.transfer, data.points_m, contacts, job.wheel.side, spin=spin,
                                                  cross_terms=job.rail.cross_terms, cut_on_hz=data.cut_on_hz)
    notes = (f"waveguide rail x block: {fit_x.rms_error_db.max():.2f} dB rms (worst entry)",
             f"waveguide rail y-z block: {fit_yz.rms_error_db.max():.2f} dB rms (worst entry), passivity margin "
             f"{min(fit_x.passivity, fit_yz.passivity):.2e}")
    return model, notes


def wheel_basis(job: SquealJob, path: str | Path) -> tuple[ModalBasis, list[dict]]:
    """The job's basis from ``path``, calibrated with ``[wheel] ema`` when given, and the pairs."""
    basis = load_basis(path)
    return calibrate_with_measured(basis, job.wheel.ema, "[wheel] ema") if job.wheel.ema else (basis, [])


def run_squeal(job: SquealJob, basis: ModalBasis | None = None) -> SquealResult:
    """Linearise the contacts, build the wheel and rail ROMs, run CEA and Nyquist (with the
    responsible wheel modes of each unstable crossing)."""
    if basis is None and not job.wheel_modes:
        if not job.wheel.basis:
            raise InputError("[wheel] basis: give the path of a basis.h5 (femodal wheel writes one).")
        basis = wheel_basis(job, job.wheel.basis)[0]
    job = resolve_contacts(job, basis)
    w = job.wheel
    contacts, wheel, rail, notes = coupled_models(job, basis)
    cea = complex_eigenvalues(wheel, rail, contacts, f_max_hz=w.f_max_hz)
    nyq = responsible_modes(nyquist(wheel, rail, contacts, w.f_min_hz, w.f_max_hz), wheel, rail)
    return SquealResult(job=job, contacts=contacts, cea=cea, nyquist=nyq, rail_fit_notes=notes)


def write_squeal_result(result: SquealResult, path: str | Path, extra: Mapping[str, Any] | None = None) -> None:
    """Write the result (and ``extra`` entries, e.g. time-domain results) as JSON, atomically."""
    text = json.dumps({**result.to_dict(), **(extra or {})}, indent=1, default=float)
    atomic_write(Path(path), lambda tmp: Path(tmp).write_text(text))


def two_mode_study(basis: ModalBasis, labels, job: SquealJob, n_mu: int = 401, n_offset: int = 201) -> dict:
    """The two-mode model of two labelled modes at the job's first contact: critical friction
    for both signs of mu and the stability map over mu x lateral offset (+-10 mm)."""
    c = job.contacts[0]
    modes = tabulated_two_mode(job.wheel_modes, labels, c.name, job.wheel.side) if job.wheel_modes else \
        modes_from_basis(basis, labels, job.wheel.side)
    model = TwoModeModel(modes, c.k_hertz_n_per_m)
    mu = np.linspace(-1.0, 1.0, n_mu)
    offset = np.linspace(-0.01, 0.01, n_offset)
    unstable = model.is_unstable(mu[:, None], c.contact_angle_deg, offset[None])
    crit = {sign: model.critical_friction(c.contact_angle_deg, c.offset_m[1], mu_sign=s)
            for sign, s in (("positive", 1.0), ("negative", -1.0))}
    return {"labels": list(labels), "contact_angle_deg": c.contact_angle_deg, "mu": mu, "offset_m": offset,
            "unstable": unstable, "critical": {k: (None if v is None else {"mu": v.mu, "f_hz": v.f_hz}) for k, v in crit.items()}}


def add_parser(subparsers) -> None:
    p = subparsers.add_parser("squeal", help="squeal stability: CEA and Nyquist, unstable frequencies and modes",
                              description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_job_arguments(p, "run Ding's reference case (docs/theory/squeal.md#frequency-domain)", "out/squeal")
    p.add_argument("--basis", type=Path, help="wheel basis.h5 (overrides [wheel] basis)")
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
        modes = ", ".join(f"{k.label} {100 * v:.0f}%" for k, v in list(u.wheel_participation.items())[:3])
        table.add_row(f"{u.f_hz:.1f}", f"{u.growth_rate:.3g}", u.mechanism, modes,
                      f"{near.f_hz:.1f}" if match else "-", f"{near.loop_gain:.2f}" if match else "-",
                      ", ".join(m.label for m in near.responsible) if match else "-")
    return table


def run(args: argparse.Namespace) -> int:
    from ..viz.plots import nyquist_figure, save_figure, stability_map_figure, time_history_figure

    positive("--time-domain", args.time_domain)
    job, name = job_from_args(args, SquealJob, load_squeal_job)
    basis_path = args.basis or job.wheel.basis
    if not basis_path and not job.wheel_modes:
        raise InputError("[wheel] basis: give the path of a basis.h5 (femodal wheel writes one), --basis, or a mode table.")
    if basis_path and job.wheel_modes:
        raise InputError("--basis and a mode table ([[wheel.modes]] or modes_csv): give one wheel.")
    check_output(args.out)
    basis, calibration = wheel_basis(job, basis_path) if basis_path else (None, [])
    if args.two_mode:
        labels = basis.label if basis is not None else tuple(m.label for m in job.wheel_modes)
        missing = [label for label in args.two_mode if label not in labels]
        if missing:
            raise InputError(f"--two-mode {' '.join(args.two_mode)}: {missing} not in the wheel's modes; they are "
                             f"{sorted(set(labels))}.")
    console = stderr_console()
    extra, lines = ({"calibration": calibration}, [f"calibrated with {len(calibration)} measured modes: " + ", ".join(
        f"{c['label']} (MAC {c['mac']:.2f}, {100 * c['df']:+.1f} %)" for c in calibration)]) if calibration else ({}, [])
    with staged_output(args.out) as tmp:
        with console.status(f"{name}: CEA and Nyquist"):
            result = run_squeal(job, basis)
        figures = Path("figures")
        files = [figures / f for f in save_figure(nyquist_figure(result.nyquist), tmp / figures / "nyquist")]
        if args.time_domain:
            with progress_bar(console) as progress:
                bar = progress.add_task("time domain [ms simulated]", total=round(1e3 * args.time_domain))
                history, cycle = time_domain(job, basis, args.time_domain,
                                             progress=lambda t: progress.update(bar, completed=round(1e3 * t)))
            files += save_figure(time_history_figure(history, title="wheel contact velocity"), tmp / figures / "time_history")
            extra["time_domain"] = {"t_end_s": args.time_domain, **asdict(cycle)}
            lines.append(f"time domain: {cycle.f_hz:.1f} Hz, lateral {cycle.lateral_amplitude:.3g} m/s, normal "
                         f"{cycle.normal_amplitude:.3g} m/s, phase {cycle.phase_deg:.0f} deg, growth x{cycle.growth_ratio:.3g}")
        if args.two_mode:
            study = two_mode_study(basis, args.two_mode, job)
            fig = stability_map_figure(study["mu"], 1e3 * study["offset_m"], study["unstable"], "friction coefficient mu",
                                       "lateral offset [mm]", title=f"two-mode model {' + '.join(args.two_mode)}")
            files += save_figure(fig, tmp / figures / "two_mode_map")
            extra["two_mode"] = {"labels": study["labels"], "critical": study["critical"]}
            for sign, crit in study["critical"].items():
                text = "stable up to |mu| = 1" if crit is None else f"unstable from |mu| = {crit['mu']:.3f} at {crit['f_hz']:.1f} Hz"
                lines.append(f"two-mode {' + '.join(args.two_mode)}, mu {sign}: {text}")
        write_squeal_result(result, tmp / "squeal.json", extra)
    if not args.quiet:
        if result.cea.unstable:
            Console().print(_table(result))
        else:
            Console().print(f"{name}: stable (no unstable root between {job.wheel.f_min_hz} and {job.wheel.f_max_hz} Hz)")
    for line in lines:
        Console().print(line)
    written = [args.out / "squeal.json"] + [args.out / figures / Path(f).name for f in files]
    console.print(f"wrote {', '.join(str(f) for f in written)}")
    return 0
