"""A contact-geometry job: a wheelset's profile pair swept across the track, with a typed result.

The library twin of ``femodal contact``: :class:`ContactGeometryJob` names the wheel and rail
profiles of both sides (shipped names or file paths), the track setup, the lateral sweep and the
conicity amplitudes; :meth:`ContactGeometryJob.run` returns a :class:`ContactGeometryResult`
(the contact table, equivalent conicity, flange onsets, Hertz at the central position).
Theory: docs/theory/contact-geometry.md.

Examples
--------
>>> from femodal.rom.wheelrail import ContactGeometryJob
>>> result = ContactGeometryJob(n=41).run()                      # S1002 on 60E1 at 1:40
>>> 0.05 < result.lambda_eq_3mm["harmonic"] < 0.4
True
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Literal, Mapping

import numpy as np

from femodal.errors import InputError
from femodal.geometry.profiles import read_profile
from femodal.rail.section import SHIPPED_HEADS, SHIPPED_RAILS, rail_outline
from femodal.wheel.design import profile_path

from .conicity import AMPLITUDES_M, equivalent_conicity
from .profiles import (
    ContactProfile,
    design_rail_head,
    rail_contact_profile,
    rail_head_from_outline,
    wheel_contact_profile,
)
from .search import PlacedPair, place
from .setup import WHEEL_LOAD_N, TrackSetup, check_setup
from .sweep import ContactTable, contact_table, flange_onset, linear_parameters, point_hertz

__all__ = ["ContactGeometryJob", "ContactGeometryResult", "placed_pair", "example_contact_job"]

Side = Literal["right", "left"]
BOTH = ("right", "left")
ANGLE_CONVENTION = (
    "degrees from the vertical in track axes, positive towards the field side; alpha_deg is the "
    "signed contact angle of docs/theory/conventions.md#contact-angle (-s delta)"
)


def _both(value):
    return {"right": value, "left": value}


@dataclass(frozen=True, kw_only=True)
class ContactGeometryJob:
    """A profile pair on track and the lateral sweep to run (SI units).

    Parameters
    ----------
    wheel_profiles : mapping of side to str
        Wheel profile of each side: a shipped name ("S1002", "worn_high_mileage") or a
        .prw/.ban path.
    wheel_references_m : mapping of side to float
        Lateral position of the tape circle in each wheel profile file's frame, m.
    rails : mapping of side to str
        Rail head of each side: a shipped name ("60E1") or a .prr/.ban path.
    rail_canted : {"auto", "yes", "no"}
        Whether the rail files already hold the inclination.
    setup : TrackSetup
        Gauge, inclination, flange-back distance, tape offset and rolling radii (m, rad).
    y_min_m, y_max_m : float
        Range of the wheelset's lateral shift, m (within +-0.05 m).
    n : int
        Number of shifts in the sweep (3 to 20001).
    roll : bool
        Let the axle roll so that both wheels touch.
    yaw_rad : float
        Yaw angle of the wheelset, rad (positive: nose to the right; within +-0.05).
    normal_load_n : float
        Vertical wheel load for Hertz at the central position, N (0: no Hertz).
    conicity_amplitudes_m : tuple of float or None
        Amplitudes of the equivalent conicity, m; None: 1 to 6 mm, those the sweep covers
        with a millimetre to spare.
    """

    wheel_profiles: Mapping[Side, str] = field(default_factory=lambda: _both("S1002"))
    wheel_references_m: Mapping[Side, float] = field(default_factory=lambda: _both(0.0))
    rails: Mapping[Side, str] = field(default_factory=lambda: _both("60E1"))
    rail_canted: Literal["auto", "yes", "no"] = "auto"
    setup: TrackSetup = TrackSetup()
    y_min_m: float = -0.01
    y_max_m: float = 0.01
    n: int = 401
    roll: bool = True
    yaw_rad: float = 0.0
    normal_load_n: float = 0.0
    conicity_amplitudes_m: tuple[float, ...] | None = None

    def check(self) -> "ContactGeometryJob":
        """Check every field.

        Returns
        -------
        ContactGeometryJob
            The job itself; an :class:`~femodal.errors.InputError` naming the TOML field of
            ``femodal contact`` and the fix otherwise.
        """
        check_setup(self.setup)
        if self.rail_canted not in ("auto", "yes", "no"):
            raise InputError(
                f"[track] rail_canted = {self.rail_canted!r} must be 'auto', 'yes' or 'no'."
            )
        if not -0.05 < self.y_min_m < self.y_max_m < 0.05:
            raise InputError(
                f"[sweep] need -0.05 < y_min_m < y_max_m < 0.05 m, got {self.y_min_m} and "
                f"{self.y_max_m} (metres)."
            )
        if isinstance(self.n, bool) or not isinstance(self.n, int) or not 3 <= self.n <= 20001:
            raise InputError(
                f"[sweep] n = {self.n!r} must be a whole number of shifts from 3 to 20001."
            )
        if not isinstance(self.roll, bool):
            raise InputError(f"[sweep] roll = {self.roll!r} must be true or false.")
        if not abs(self.yaw_rad) < 0.05:
            raise InputError(
                f"[sweep] yaw_rad = {self.yaw_rad} must be a small yaw angle in rad (|yaw| < 0.05)."
            )
        if not self.normal_load_n >= 0:
            raise InputError(f"[contact] normal_load_n = {self.normal_load_n} must be >= 0 (N).")
        for a in self.conicity_amplitudes_m or ():
            if not 0 < a < min(-self.y_min_m, self.y_max_m):
                raise InputError(
                    f"[sweep] conicity amplitude {a} m must be positive and inside the sweep "
                    f"({self.y_min_m} to {self.y_max_m} m)."
                )
        return self

    def amplitudes(self) -> tuple[float, ...]:
        """The conicity amplitudes this job evaluates, m."""
        if self.conicity_amplitudes_m is not None:
            return tuple(self.conicity_amplitudes_m)
        if self.y_min_m < -0.008 and self.y_max_m > 0.008:
            return AMPLITUDES_M
        return tuple(a for a in AMPLITUDES_M if a < min(-self.y_min_m, self.y_max_m) - 0.001)

    def run(self) -> "ContactGeometryResult":
        """Sweep the lateral shift.

        Returns
        -------
        ContactGeometryResult
            Contact table, conicity rows, flange onsets and Hertz at the centre.
        """
        return run_contact_geometry(self)


@dataclass(frozen=True)
class ContactGeometryResult:
    """What a contact-geometry sweep found (SI units; angles in degrees).

    Attributes
    ----------
    job : ContactGeometryJob
        The job that was run.
    pair : PlacedPair
        Both sides' profiles placed on the track.
    table : ContactTable
        The contact at every lateral shift.
    conicity : list of dict
        Rows ``{amplitude_m, lambda_eq, method}`` (harmonic and regression methods).
    flange_onset_y_m : dict
        Smallest shift towards each side with a flange contact, m (NaN: none in the sweep).
    lambda_eq_3mm : dict
        Equivalent conicity at 3 mm by method (empty if 3 mm is not evaluated).
    hertz_at_centre : dict
        Per side ``{a_m, b_m, k_hertz_n_per_m}`` at the shift nearest 0 (empty without a load).
    linear_parameters : dict
        Slopes at the running position for linear wheelset models.
    """

    job: ContactGeometryJob
    pair: PlacedPair
    table: ContactTable
    conicity: list
    flange_onset_y_m: dict
    lambda_eq_3mm: dict
    hertz_at_centre: dict
    linear_parameters: dict

    def centre(self):
        """The :class:`~femodal.rom.wheelrail.WheelsetContact` at the shift nearest 0."""
        return self.table.contacts[int(np.argmin(np.abs(self.table.y_m)))]

    def summary(self) -> dict:
        """Plain values for contact.json: the inputs and every scalar result."""
        job = asdict(self.job)
        setup = job.pop("setup")
        return {
            "inputs": {**job, "setup": setup},
            "flange_onset_y_m": self.flange_onset_y_m,
            "lambda_eq_3mm": self.lambda_eq_3mm,
            "hertz_at_centre": self.hertz_at_centre,
            "linear_parameters": self.linear_parameters,
            "contact_angle_convention": ANGLE_CONVENTION,
        }


def example_contact_job() -> ContactGeometryJob:
    """S1002 on 60E1 at 1:40, gauge 1435 mm, flange-back 1360 mm, both wheels, +-10 mm, 62 kN.

    Returns
    -------
    ContactGeometryJob
        The built-in example of ``femodal contact --example``.
    """
    return ContactGeometryJob(normal_load_n=WHEEL_LOAD_N)


def _rail(name: str, canted: str) -> ContactProfile:
    if name in SHIPPED_HEADS:
        return design_rail_head(SHIPPED_HEADS[name])
    if name in SHIPPED_RAILS:
        return rail_head_from_outline(rail_outline(name), name)
    return rail_contact_profile(name, canted=canted)


def placed_pair(
    job: ContactGeometryJob, wheels: Mapping[Side, ContactProfile] | None = None
) -> PlacedPair:
    """The job's profiles read and placed on the track.

    Parameters
    ----------
    job : ContactGeometryJob
        Profiles, rails and setup.
    wheels : mapping of side to ContactProfile, optional
        Wheel profiles by side (e.g. a section's tread curve) in place of the job's files.

    Returns
    -------
    PlacedPair
        Both sides placed on the track (m).
    """
    wheels = wheels or {
        side: wheel_contact_profile(
            read_profile(profile_path(job.wheel_profiles[side])), job.wheel_references_m[side]
        )
        for side in BOTH
    }
    rails = {side: _rail(job.rails[side], job.rail_canted) for side in BOTH}
    return place(job.setup, wheels, rails)


def run_contact_geometry(job: ContactGeometryJob) -> ContactGeometryResult:
    """Sweep the lateral shift of ``job`` (checked first).

    Parameters
    ----------
    job : ContactGeometryJob
        The job (m, N).

    Returns
    -------
    ContactGeometryResult
        Contact table (m, rad), conicity (dimensionless), flange onsets (m), Hertz at the centre.
    """
    job.check()
    pair = placed_pair(job)
    y = np.linspace(job.y_min_m, job.y_max_m, job.n)
    table = contact_table(pair, y, roll=job.roll, yaw_rad=job.yaw_rad)
    conicity = equivalent_conicity(y, table.delta_r_m, job.amplitudes())
    onset = {side: flange_onset(table, side) for side in BOTH}
    at3 = {r["method"]: r["lambda_eq"] for r in conicity if abs(r["amplitude_m"] - 0.003) < 1e-12}
    centre = table.contacts[int(np.argmin(np.abs(y)))]
    hertz = {}
    if job.normal_load_n > 0:
        for side in BOTH:
            h = point_hertz(pair, centre.main(side), job.normal_load_n)
            hertz[side] = {
                "a_m": h.a_m,
                "b_m": h.b_m,
                "k_hertz_n_per_m": h.normal_stiffness_n_per_m,
            }
    return ContactGeometryResult(
        job=job,
        pair=pair,
        table=table,
        conicity=conicity,
        flange_onset_y_m=onset,
        lambda_eq_3mm=at3,
        hertz_at_centre=hertz,
        linear_parameters=linear_parameters(table),
    )
