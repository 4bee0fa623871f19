"""The wheel, rail and profile-contact inputs of a squeal scenario, with their checks (SI units).

Each is one table of a ``femodal squeal`` job file (``[wheel]``, ``[rail]``, ``[contact]``);
:class:`~femodal.rom.squeal.scenario.SquealScenario` gathers them with the friction and contact
inputs of :mod:`femodal.rom.contact.inputs`.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from femodal.errors import InputError
from femodal.limits import require_band
from femodal.rail.section import SHIPPED_RAILS
from femodal.wheel.design import SHIPPED_PROFILES

from ..wheelrail.job import ContactGeometryJob
from ..wheelrail.setup import (
    FLANGE_BACK_M,
    GAUGE_M,
    INCLINATIONS,
    TAPE_OFFSET_M,
    WHEEL_LOAD_N,
    TrackSetup,
    check_setup,
)

__all__ = ["WheelInput", "RailInput", "ProfileContactInput", "RAIL_MODELS", "Side"]

Side = Literal["right", "left"]
RAIL_MODELS = ("ding", "fit", "safe", "rigid")


@dataclass(frozen=True, kw_only=True)
class WheelInput:
    """The wheel of a squeal scenario (``[wheel]``).

    Parameters
    ----------
    basis : str or None
        Path of a basis.h5 (``femodal wheel`` writes one); None: the basis is passed to
        :meth:`SquealScenario.run`, or the wheel is a mode table.
    modes_csv : str or None
        Path of a mode table (CSV) describing the wheel instead of a basis.
    ema : str or None
        Measured modes (UFF 55 or CSV) that calibrate the basis's paired modes.
    side : {"right", "left"}
        Which wheel of the axle runs on the rail.
    speed_m_s : float
        Rolling speed V, m/s (0 < V < 150).
    f_min_hz, f_max_hz : float
        Frequency band of the wheel ROM and the stability analysis, Hz.
    min_participation : float
        Modes whose contact participation is below this share are dropped (0 to 1).
    """

    basis: str | None = None
    modes_csv: str | None = None
    ema: str | None = None
    side: Side = "right"
    speed_m_s: float = 10.0
    f_min_hz: float = 200.0
    f_max_hz: float = 6000.0
    min_participation: float = 0.0

    def check(self) -> "WheelInput":
        """Check every field; returns ``self`` or raises an InputError naming ``[wheel] field``."""
        if self.side not in ("right", "left"):
            raise InputError(f"[wheel] side = {self.side!r} must be 'right' or 'left'.")
        if not 0 <= self.f_min_hz < self.f_max_hz:
            raise InputError(
                f"[wheel] need 0 <= f_min_hz < f_max_hz, got {self.f_min_hz} and {self.f_max_hz} "
                f"Hz."
            )
        require_band(self.f_max_hz, "[wheel] f_max_hz")
        if not 0 < self.speed_m_s < 150:
            raise InputError(
                f"[wheel] speed_m_s = {self.speed_m_s!r} must be a rolling speed in m/s (0 < V < "
                f"150)."
            )
        if not 0 <= self.min_participation < 1:
            raise InputError(
                f"[wheel] min_participation = {self.min_participation!r} must be in [0, 1)."
            )
        return self


@dataclass(frozen=True, kw_only=True)
class RailInput:
    """The rail of a squeal scenario (``[rail]``).

    Parameters
    ----------
    model : {"ding", "fit", "safe", "rigid"}
        "ding": the published equivalent track; "fit": fitted to the analytical track models;
        "safe": the waveguide rail of ``file`` at the contacts' positions; "rigid": no rail.
    file : str or None
        The rail.h5 written by ``femodal rail`` (with ``model = "safe"`` only).
    cross_terms : bool
        With "safe": keep the cross and transfer mobilities (m/(s N)) between the contacts.
    """

    model: Literal["ding", "fit", "safe", "rigid"] = "ding"
    file: str | None = None
    cross_terms: bool = True

    def check(self) -> "RailInput":
        """Check every field; returns ``self`` or raises an InputError naming ``[rail] field``."""
        if self.model not in RAIL_MODELS:
            raise InputError(
                f"[rail] model = {self.model!r} must be 'ding', 'fit', 'safe' or 'rigid'."
            )
        if (self.model == "safe") != bool(self.file):
            raise InputError(
                "[rail] file (a rail.h5 written by femodal rail) goes with model = 'safe'."
                if self.file
                else "[rail] model = 'safe' needs file = the rail.h5 written by femodal rail."
            )
        return self


@dataclass(frozen=True, kw_only=True)
class ProfileContactInput:
    """Contact points derived from the wheel and rail profiles (``[contact]``).

    With ``from_profiles`` the scenario's contacts are the closed points of its side at the
    wheelset's lateral shift, with the load split between them and Hertz at each; ``profile``
    and ``profile_reference_y_m`` must be those the basis's wheel was meshed with.

    Parameters
    ----------
    from_profiles : bool
        Derive the contacts from the profiles instead of ``[[contacts]]``.
    profile : str
        Wheel profile: a shipped name or a .prw/.ban path.
    profile_reference_y_m : float
        Tape circle's lateral position in the profile file's frame, m.
    rail : str
        Rail head: a shipped name ("60E1") or a .prr/.ban path.
    rail_canted : {"auto", "yes", "no"}
        Whether the rail file already holds the inclination.
    inclination : {"1:40", "1:20", "0"}
        Rail inclination.
    gauge_m, flange_back_m, tape_offset_m : float
        Track gauge, flange-back distance and tape-circle offset, m.
    lateral_shift_m : float
        Lateral shift of the wheelset, m (within +-0.05).
    normal_load_n : float
        Vertical wheel load, N.
    hollow_depth_m, hollow_half_width_m : float
        Hollow wear of the tread (as in :class:`~femodal.wheel.design.WheelDesign`), m.
    """

    from_profiles: bool = False
    profile: str = "S1002"
    profile_reference_y_m: float = 0.0
    rail: str = "60E1"
    rail_canted: Literal["auto", "yes", "no"] = "auto"
    inclination: Literal["1:40", "1:20", "0"] = "1:40"
    gauge_m: float = GAUGE_M
    flange_back_m: float = FLANGE_BACK_M
    tape_offset_m: float = TAPE_OFFSET_M
    lateral_shift_m: float = 0.0
    normal_load_n: float = WHEEL_LOAD_N
    hollow_depth_m: float = 0.0
    hollow_half_width_m: float = 0.035

    def check(self) -> "ProfileContactInput":
        """Check every field; returns ``self`` or raises an InputError naming ``[contact]
        field``."""
        if not self.from_profiles:
            unused = [
                f.name
                for f in dataclasses.fields(self)
                if f.name != "from_profiles" and getattr(self, f.name) != f.default
            ]
            if unused:
                raise InputError(
                    f"[contact] {', '.join(unused)}: used only with from_profiles = true (the "
                    "contacts then come from the profiles); set it, or drop the field."
                )
            return self
        if self.inclination not in INCLINATIONS:
            raise InputError(
                f"[contact] inclination = {self.inclination!r} must be one of "
                f"{', '.join(INCLINATIONS)}."
            )
        if self.rail_canted not in ("auto", "yes", "no"):
            raise InputError(
                f"[contact] rail_canted = {self.rail_canted!r} must be 'auto', 'yes' or 'no'."
            )
        if not abs(self.lateral_shift_m) < 0.05:
            raise InputError(
                f"[contact] lateral_shift_m = {self.lateral_shift_m!r} must be a shift in metres "
                "within +-0.05."
            )
        if not self.normal_load_n > 0:
            raise InputError(
                f"[contact] normal_load_n = {self.normal_load_n!r} must be a positive vertical "
                f"wheel "
                "load in N."
            )
        for name, shipped in (("profile", SHIPPED_PROFILES), ("rail", SHIPPED_RAILS)):
            value = getattr(self, name)
            if value not in shipped and not Path(value).is_file():
                raise InputError(
                    f"[contact] {name} = {value!r}: no such file; give a shipped name "
                    f"{sorted(shipped)} "
                    "or a profile file."
                )
        check_setup(self._setup(TrackSetup().radius_right_m), where="contact")
        return self

    def _setup(self, radius_m: float) -> TrackSetup:
        return TrackSetup(
            gauge_m=self.gauge_m,
            inclination_rad=INCLINATIONS[self.inclination],
            flange_back_m=self.flange_back_m,
            tape_offset_m=self.tape_offset_m,
            radius_right_m=radius_m,
            radius_left_m=radius_m,
        )

    def geometry_job(self, radius_m: float) -> ContactGeometryJob:
        """The contact-geometry job of both wheels alike at the lateral shift.

        Parameters
        ----------
        radius_m : float
            Nominal rolling radius of the wheels (the basis's), m.

        Returns
        -------
        ContactGeometryJob
            Three shifts 0.1 mm apart about ``lateral_shift_m``.
        """
        return ContactGeometryJob(
            wheel_profiles={"right": self.profile, "left": self.profile},
            wheel_references_m={
                "right": self.profile_reference_y_m,
                "left": self.profile_reference_y_m,
            },
            rails={"right": self.rail, "left": self.rail},
            rail_canted=self.rail_canted,
            setup=self._setup(radius_m),
            y_min_m=self.lateral_shift_m - 1e-4,
            y_max_m=self.lateral_shift_m + 1e-4,
            n=3,
        )
