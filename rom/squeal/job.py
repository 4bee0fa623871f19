"""A squeal job: wheel basis + rail model + contact points -> CEA and Nyquist results (SI units).

TOML schema (every key optional; defaults are Ding's (2018) reference input set, physics.md
section 9: right wheel, 10 m/s, 62 kN, a = 6.1 mm, b = 4.1 mm, k_H = 1.12e9 N/m, contact angle
-1.5 degrees, lateral creepage -0.025 (right-hand curve, leading axle), mu0 = 0.3, Huang
lambda_f = 0.1, kappa = 0.005, soft-pad track)::

    [wheel]    basis (path to basis.h5; empty: the built-in example wheel), side, speed_m_s,
               f_min_hz, f_max_hz, min_participation
    [rail]     model = "ding" (published equivalent track), "fit" (fitted to the analytical
               track models) or "rigid"
    [friction] law = "constant" | "vj_huang" | "fastsim" | "polach", mu0, lambda_f, kappa
               (Huang, for vj_huang and fastsim), polach_A, polach_B_s_per_m, polach_kA,
               polach_kS (Polach), shear_modulus_pa, poisson
    [[contacts]] name, offset_m = [l1, l2, l3], contact_angle_deg, normal_load_n,
               semi_axes_m = [a, b], k_hertz_n_per_m, creepage = [gamma1, gamma2, gamma6 (1/m)]
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from femodal.basis import ModalBasis, load_basis
from femodal.config import build_from_table, check_keys, read_toml
from femodal.errors import InputError
from femodal.files import atomic_write

from ..contacts import ContactPoint, linearise_law
from ..creep import CreepContact, kalker_coefficients, polach_law, vj_huang_law
from ..fastsim import fastsim_law
from ..rail_rom import fit_rail_mobility, track_rom
from ..statespace import combine
from ..wheel_rom import wheel_rom
from .cea import CEAResult, complex_eigenvalues
from .nyquist import NyquistResult, nyquist, responsible_modes
from .sources import rail_at_contacts

LAWS = ("constant", "vj_huang", "fastsim", "polach")

__all__ = ["LAWS", "WheelInput", "RailInput", "FrictionInput", "ContactInput", "SquealJob", "SquealResult", "parse_squeal_job",
           "load_squeal_job", "linear_contact", "run_squeal", "write_squeal_result", "two_mode_study", "rail_model_for",
           "creep_law", "constant_law", "time_domain"]


@dataclass(frozen=True, kw_only=True)
class WheelInput:
    basis: str = ""
    side: str = "right"
    speed_m_s: float = 10.0
    f_min_hz: float = 200.0
    f_max_hz: float = 6000.0
    min_participation: float = 0.0


@dataclass(frozen=True, kw_only=True)
class RailInput:
    model: str = "ding"


@dataclass(frozen=True, kw_only=True)
class FrictionInput:
    law: str = "vj_huang"
    mu0: float = 0.3
    lambda_f: float = 0.1
    kappa: float = 0.005
    shear_modulus_pa: float = 8.1e10
    poisson: float = 0.28
    polach_A: float = 0.4
    polach_B_s_per_m: float = 0.6
    polach_kA: float = 1.0
    polach_kS: float = 0.4


@dataclass(frozen=True, kw_only=True)
class ContactInput:
    name: str = "tread"
    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    contact_angle_deg: float = -1.5
    normal_load_n: float = 62e3
    semi_axes_m: tuple[float, float] = (6.1e-3, 4.1e-3)
    k_hertz_n_per_m: float = 1.12e9
    creepage: tuple[float, float, float] = (0.0, -0.025, 0.0)


@dataclass(frozen=True, kw_only=True)
class SquealJob:
    wheel: WheelInput = WheelInput()
    rail: RailInput = RailInput()
    friction: FrictionInput = FrictionInput()
    contacts: tuple[ContactInput, ...] = (ContactInput(),)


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
            value = out[name]
            if not isinstance(value, (list, tuple)) or len(value) != length:
                raise InputError(f"[{where}] {name} must be a list of {length} numbers (SI units).")
            out[name] = tuple(float(v) for v in value)
    return out


def parse_squeal_job(data: Mapping[str, Any], base: Path = Path(".")) -> SquealJob:
    """A :class:`SquealJob` from a parsed TOML mapping (paths relative to ``base``)."""
    check_keys(data, ["wheel", "rail", "friction", "contacts"], "top level")
    wheel = build_from_table(WheelInput, data.get("wheel", {}), "wheel")
    if wheel.basis:
        wheel = WheelInput(**{**asdict(wheel), "basis": str((base / wheel.basis).resolve())})
    if wheel.side not in ("right", "left"):
        raise InputError(f"[wheel] side = {wheel.side!r} must be 'right' or 'left'.")
    rail = build_from_table(RailInput, data.get("rail", {}), "rail")
    if rail.model not in ("ding", "fit", "rigid"):
        raise InputError(f"[rail] model = {rail.model!r} must be 'ding', 'fit' or 'rigid'.")
    friction = build_from_table(FrictionInput, data.get("friction", {}), "friction")
    if friction.law not in LAWS:
        raise InputError(f"[friction] law = {friction.law!r} must be one of {', '.join(LAWS)}.")
    contacts = []
    for i, table in enumerate(data.get("contacts", [{}])):
        where = f"contacts[{i}]"
        t = _tuple_fields(table, [("offset_m", 3), ("semi_axes_m", 2), ("creepage", 3)], where)
        check_keys(t, [f.name for f in ContactInput.__dataclass_fields__.values()], where)
        contacts.append(_check_contact(ContactInput(**{k: (float(v) if isinstance(v, int) and not isinstance(v, bool) else v) for k, v in t.items()})))
    if not contacts:
        raise InputError("[[contacts]]: give at least one contact point.")
    return SquealJob(wheel=wheel, rail=rail, friction=friction, contacts=tuple(contacts))


def load_squeal_job(path: str | Path) -> SquealJob:
    """Read and parse a squeal job TOML file."""
    return parse_squeal_job(read_toml(path), base=Path(path).parent)


def _check_contact(c: ContactInput) -> ContactInput:
    a, b = c.semi_axes_m
    if not (a > 0 and b > 0) or max(a, b) > 0.05:
        raise InputError(f"contact '{c.name}': semi_axes_m = {c.semi_axes_m} must be positive lengths in metres (mm-sized).")
    if not c.normal_load_n > 0:
        raise InputError(f"contact '{c.name}': normal_load_n = {c.normal_load_n} must be a positive load in N.")
    return c


def creep_law(c: ContactInput, friction: FrictionInput, speed_m_s: float):
    """The nonlinear creep law ``law(gamma (3,), N) -> mu (3,)`` of a contact, or None for
    constant friction."""
    a, b = _check_contact(c).semi_axes_m
    if friction.law == "constant":
        return None
    C11, C22, C23 = kalker_coefficients(a / b, friction.poisson)
    creep = CreepContact(a_m=a, b_m=b, G=friction.shear_modulus_pa, normal_load_n=c.normal_load_n, mu0=friction.mu0,
                         C11=C11, C22=C22, C23=C23)
    if friction.law == "vj_huang":
        return vj_huang_law(creep, friction.lambda_f, friction.kappa)
    if friction.law == "fastsim":
        return fastsim_law(creep, lambda_f=friction.lambda_f, kappa=friction.kappa)
    return polach_law(creep, speed_m_s, A=friction.polach_A, B_s_per_m=friction.polach_B_s_per_m,
                      k_A=friction.polach_kA, k_S=friction.polach_kS)


def constant_law(c: ContactInput, friction: FrictionInput):
    """Saturated constant friction as a law: mu_2 = -sign(gamma2) mu0 whatever the creepage."""
    mu = np.array([0.0, -np.sign(c.creepage[1]) * friction.mu0, 0.0])
    return lambda gamma, normal_load_n: mu


def linear_contact(c: ContactInput, friction: FrictionInput, speed_m_s: float) -> ContactPoint:
    """Linearise the chosen creep law about the contact's steady creepage and load."""
    geometry = dict(name=c.name, offset_m=c.offset_m, contact_angle_deg=c.contact_angle_deg,
                    k_hertz_n_per_m=c.k_hertz_n_per_m, normal_load_n=c.normal_load_n, speed_m_s=speed_m_s)
    law = creep_law(c, friction, speed_m_s)
    if law is None:
        return ContactPoint(mu=constant_law(c, friction)(None, c.normal_load_n), **geometry)
    mu, jac, dN = linearise_law(law, c.creepage, c.normal_load_n)
    return ContactPoint(mu=mu, dmu_dgamma=jac, dmu_dN=dN, **geometry)


def time_domain(job: SquealJob, basis: ModalBasis, t_end_s: float, initial_velocity: float = 1e-4):
    """Nonlinear time integration of the job (wheel ROM, rail ROM, every contact with its law):
    returns (TimeHistory, LimitCycle at the first contact over the last third)."""
    from .timedomain import NonlinearContact, limit_cycle, simulate

    w = job.wheel
    contacts = tuple(linear_contact(c, job.friction, w.speed_m_s) for c in job.contacts)
    wheel = wheel_rom(basis, f_min_hz=w.f_min_hz, f_max_hz=w.f_max_hz, contacts=contacts, side=w.side,
                      speed_m_s=w.speed_m_s, min_participation=w.min_participation).model
    rail_model, _ = rail_model_for(job)
    rail = rail_at_contacts(rail_model, contacts) if rail_model is not None else None
    nonlinear = [NonlinearContact(cp, creep_law(c, job.friction, w.speed_m_s) or constant_law(c, job.friction), c.creepage)
                 for cp, c in zip(contacts, job.contacts)]
    history = simulate(wheel, rail, nonlinear, t_end_s, initial_velocity=initial_velocity)
    return history, limit_cycle(history, t_end_s / 3)


def rail_model_for(job: SquealJob):
    """The job's one-point rail model (None for a rigid rail) and notes on its fit."""
    if job.rail.model == "rigid":
        return None, ()
    if job.rail.model == "ding":
        return track_rom(), ()
    from femodal.track import track_point_mobilities

    f = np.geomspace(50.0, max(job.wheel.f_max_hz, 5000.0), 400)
    fits = {d: fit_rail_mobility(f, Y, direction=d) for d, Y in track_point_mobilities(f).items()}
    notes = tuple(f"direction {d}: {fit.rms_error_db:.2f} dB rms" for d, fit in fits.items())
    return combine([fits[d].model() for d in ("1", "2", "3", "6")]), notes


def run_squeal(job: SquealJob, basis: ModalBasis | None = None) -> SquealResult:
    """Linearise the contacts, build the wheel and rail ROMs, run CEA and Nyquist (with the
    responsible wheel modes of each unstable crossing)."""
    if basis is None:
        if not job.wheel.basis:
            raise InputError("[wheel] basis: give the path of a basis.h5 (femodal wheel writes one).")
        basis = load_basis(job.wheel.basis)
    w = job.wheel
    contacts = tuple(linear_contact(c, job.friction, w.speed_m_s) for c in job.contacts)
    wheel = wheel_rom(basis, f_min_hz=w.f_min_hz, f_max_hz=w.f_max_hz, contacts=contacts, side=w.side,
                      speed_m_s=w.speed_m_s, min_participation=w.min_participation).model
    rail_model, notes = rail_model_for(job)
    rail = rail_at_contacts(rail_model, contacts) if rail_model is not None else None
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
    from .twomode import TwoModeModel, modes_from_basis

    c = job.contacts[0]
    model = TwoModeModel(modes_from_basis(basis, labels, job.wheel.side), c.k_hertz_n_per_m)
    mu = np.linspace(-1.0, 1.0, n_mu)
    offset = np.linspace(-0.01, 0.01, n_offset)
    unstable = model.is_unstable(mu[:, None], c.contact_angle_deg, offset[None])
    crit = {sign: model.critical_friction(c.contact_angle_deg, c.offset_m[1], mu_sign=s)
            for sign, s in (("positive", 1.0), ("negative", -1.0))}
    return {"labels": list(labels), "contact_angle_deg": c.contact_angle_deg, "mu": mu, "offset_m": offset,
            "unstable": unstable, "critical": {k: (None if v is None else {"mu": v.mu, "f_hz": v.f_hz}) for k, v in crit.items()}}
