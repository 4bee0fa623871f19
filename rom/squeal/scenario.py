"""A squeal scenario: the wheel, the rail, the friction law and the contacts as typed inputs, and
one :meth:`SquealScenario.run` that builds the ROMs, linearises the contacts and runs the complex
eigenvalue analysis and the Nyquist loop (SI units; docs/theory/squeal.md).

The library twin of ``femodal squeal``: a job file's tables are these dataclasses, field for
field. The defaults are the reference input set of docs/theory/squeal.md#frequency-domain (right
wheel, 10 m/s, 62 kN, a = 6.1 mm, b = 4.1 mm, k_H = 1.12e9 N/m, contact angle -1.5 degrees,
lateral creepage -0.025, mu0 = 0.3, Huang lambda_f = 0.1, kappa = 0.005, soft-pad track).

Examples
--------
>>> import femodal as fm
>>> from femodal.rom import SquealScenario
>>> basis = fm.load_basis("out/example/basis.h5")                       # doctest: +SKIP
>>> result = SquealScenario().run(basis)                                 # doctest: +SKIP
>>> [round(u.f_hz) for u in result.cea.unstable]                         # doctest: +SKIP
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from femodal.basis.files import load_basis
from femodal.basis.modal import ModalBasis
from femodal.errors import InputError
from femodal.rail.store import load_rail_result
from femodal.rail.track import track_point_mobilities
from femodal.sound.spec import SoundSpec
from femodal.wheel.design import WheelDesign, tread_curve
from femodal.wheelset.basis import frame_side, is_wheelset_basis, nominal_contact_point

from ..contact.inputs import ContactInput, FrictionInput, constant_law, creep_law, linear_contact
from ..contact.point import ContactPoint
from ..exchange.measured import calibrate_with_file
from ..rail_mimo import waveguide_rail_model
from ..rail_rom import fit_rail_mobility, track_rom
from ..statespace import ModalModel, combine
from ..tabulated import TabulatedMode, tabulated_model, tabulated_two_mode
from ..wheel_rom import wheel_rom
from ..wheelrail.job import placed_pair
from ..wheelrail.loads import scenario_contacts
from ..wheelrail.profiles import wheel_profile_from_tread
from ..wheelrail.search import contact_at
from .cea import complex_eigenvalues
from .inputs import RAIL_MODELS, ProfileContactInput, RailInput, WheelInput
from .nyquist import nyquist, responsible_modes
from .results import SquealResult, TwoModeStudy
from .sources import on_two_rails, rail_at_contacts
from .timedomain import LimitCycle, NonlinearContact, TimeHistory, limit_cycle, simulate
from .twomode import modes_from_basis, two_mode_study

__all__ = [
    "WheelInput",
    "RailInput",
    "ProfileContactInput",
    "SquealScenario",
    "SquealResult",
    "TwoModeStudy",
    "RAIL_MODELS",
]


@dataclass(frozen=True, kw_only=True)
class SquealScenario:
    """A squeal job as typed inputs (docs/theory/squeal.md).

    Parameters
    ----------
    wheel : WheelInput
        The wheel: basis or mode table, side, speed and band.
    rail : RailInput
        The rail model.
    friction : FrictionInput
        The friction law and its parameters.
    contacts : tuple of ContactInput
        The contact points (geometry, load, Hertz, steady creepage); with
        ``contact.from_profiles`` the first one's creepage and offset are the template.
    contact : ProfileContactInput
        Contact points from the profiles instead.
    wheel_modes : tuple of TabulatedMode
        The wheel as a mode table instead of a basis.
    sound : SoundSpec or None
        Microphones and bands of the limit cycle's sound (``[sound]``; None: no sound).
    """

    wheel: WheelInput = WheelInput()
    rail: RailInput = RailInput()
    friction: FrictionInput = FrictionInput()
    contacts: tuple[ContactInput, ...] = (ContactInput(),)
    contact: ProfileContactInput = ProfileContactInput()
    wheel_modes: tuple[TabulatedMode, ...] = ()
    sound: SoundSpec | None = None

    def check(self) -> "SquealScenario":
        """Check every input; returns ``self`` or raises an InputError naming the field."""
        self.wheel.check()
        self.rail.check()
        self.friction.check()
        if not self.contacts:
            raise InputError("[[contacts]]: give at least one contact point.")
        for c in self.contacts:
            c.check()
        if self.contact.from_profiles:
            self.contact.check()
        if self.wheel.ema and (self.wheel.modes_csv or self.wheel_modes):
            raise InputError(
                "[wheel] ema calibrates a basis (its measured modes pair with the basis's modes); "
                "a mode table is already the measured wheel: drop ema or give a "
                "basis."
            )
        if self.wheel.basis and self.wheel_modes:
            raise InputError("[wheel]: give one of basis, modes_csv or [[wheel.modes]].")
        if self.wheel_modes and self.contact.from_profiles:
            raise InputError(
                "[contact] from_profiles needs a basis (the contact's point on the FE section), "
                "not a mode table."
            )
        if self.sound is not None:
            self.sound.check()
            if self.wheel_modes:
                raise InputError(
                    "[sound] radiates the wheel's surface: give a basis, not a mode table."
                )
        return self

    def load_basis(self, path: str | Path | None = None) -> tuple[ModalBasis, list[dict]]:
        """The scenario's basis, calibrated with ``wheel.ema`` when given.

        Parameters
        ----------
        path : str or Path, optional
            The basis.h5; default ``wheel.basis``.

        Returns
        -------
        tuple of (ModalBasis, list of dict)
            The basis and one dict per measured pair (fe_mode, label, measured, mac, df).
        """
        path = path or self.wheel.basis
        if not path:
            raise InputError(
                "[wheel] basis: give the path of a basis.h5 (femodal wheel writes one)."
            )
        basis = load_basis(path)
        return (
            calibrate_with_file(basis, self.wheel.ema, "[wheel] ema")
            if self.wheel.ema
            else (basis, [])
        )

    def resolved(self, basis: ModalBasis | None) -> "SquealScenario":
        """The scenario with its contacts derived from the profiles when ``contact.from_profiles``.

        The closed points of the scenario's side at the lateral shift, the load split between
        them, Hertz at each, the wheel's shapes at each point of the section's boundary; the
        first contact gives the creepage. Otherwise the scenario as it is.

        Parameters
        ----------
        basis : ModalBasis or None
            The wheel's basis (its nominal radius places the wheels).

        Returns
        -------
        SquealScenario
            The scenario with concrete contacts.
        """
        if basis is not None and is_wheelset_basis(basis):
            return self._on_wheelset(basis)
        if any(c.wheel not in ("", self.wheel.side) for c in self.contacts):
            raise InputError(
                f"[[contacts]] wheel: the basis is one wheel's (the {self.wheel.side} one); "
                "contacts on another wheel need a wheelset basis (femodal wheelset)."
            )
        if not self.contact.from_profiles:
            return self
        c = self.contact
        design = WheelDesign(
            profile=c.profile,
            profile_reference_y_m=c.profile_reference_y_m,
            # the basis's contact node lies at the bottom of the hollow, the design's tape
            # circle that much higher: the tread the wheel was meshed from, not a second hollow
            nominal_radius_m=basis.nominal_radius_m + c.hollow_depth_m,
            hollow_depth_m=c.hollow_depth_m,
            hollow_half_width_m=c.hollow_half_width_m,
        )
        wheel = wheel_profile_from_tread(
            tread_curve(design), basis.nominal_radius_m, Path(c.profile).name
        )
        pair = placed_pair(
            c.geometry_job(basis.nominal_radius_m).check(), wheels={"right": wheel, "left": wheel}
        )
        at = contact_at(pair, c.lateral_shift_m, shift_field="[contact] lateral_shift_m")
        contacts = scenario_contacts(
            pair, at, self.wheel.side, c.normal_load_n, template=self.contacts[0]
        )
        return dataclasses.replace(self, contacts=contacts)

    def _on_wheelset(self, basis: ModalBasis) -> "SquealScenario":
        """Each contact on its wheel of the wheelset basis, at that wheel's nominal point unless
        it gives its own."""
        if self.contact.from_profiles:
            raise InputError(
                "[contact] from_profiles places one wheel's contacts; on a wheelset basis give "
                "[[contacts]] with wheel = 'right' or 'left' (and point_rz where not nominal)."
            )
        if self.rail.model == "safe":
            raise InputError(
                "[rail] model = 'safe' is one rail's waveguide; on a wheelset basis use 'ding', "
                "'fit' or 'rigid' (each wheel then has its own rail)."
            )
        contacts = []
        for c in self.contacts:
            wheel = c.wheel or self.wheel.side
            point = c.point_rz
            if point is None and wheel == "left":
                point = nominal_contact_point(basis, "left")
            contacts.append(dataclasses.replace(c, wheel=wheel, point_rz=point))
        return dataclasses.replace(self, contacts=tuple(contacts))

    def rail_model(self) -> tuple[ModalModel | None, tuple[str, ...]]:
        """The one-point rail model ("ding", "fit"; None for "rigid") and notes on its fit."""
        if self.rail.model == "rigid":
            return None, ()
        if self.rail.model == "ding":
            return track_rom(), ()
        f = np.geomspace(50.0, max(self.wheel.f_max_hz, 5000.0), 400)
        fits = {
            d: fit_rail_mobility(f, Y, direction=d) for d, Y in track_point_mobilities(f).items()
        }
        notes = tuple(f"direction {d}: {fit.rms_error_db:.2f} dB rms" for d, fit in fits.items())
        return combine([fits[d].model() for d in ("1", "2", "3", "6")]), notes

    def coupled_models(self, basis: ModalBasis | None):
        """Linearised contacts, wheel ROM, rail model at the contacts (None: rigid) and fit notes.

        The contacts are taken as they are (see :meth:`resolved`).
        """
        w = self.wheel
        contacts = tuple(linear_contact(c, self.friction, w.speed_m_s) for c in self.contacts)
        if self.wheel_modes:
            wheel = tabulated_model(self.wheel_modes, [c.name for c in contacts], w.side)
        else:
            wheel = wheel_rom(
                basis,
                f_min_hz=w.f_min_hz,
                f_max_hz=w.f_max_hz,
                contacts=contacts,
                side=frame_side(basis, w.side),
                speed_m_s=w.speed_m_s,
                min_participation=w.min_participation,
            ).model
        if self.rail.model == "safe":
            rail, notes = self._safe_rail(contacts)
            return contacts, wheel, rail, notes
        rail_model, notes = self.rail_model()
        rail = None
        if rail_model is not None:
            # each wheel of a wheelset on its own rail; one wheel's contacts share one
            rails = [
                rail_at_contacts(rail_model, [c for c in contacts if c.wheel == side])
                for side in dict.fromkeys(c.wheel for c in contacts)
            ]
            rail = rails[0] if len(rails) == 1 else on_two_rails(rails)
        return contacts, wheel, rail, notes

    def _safe_rail(self, contacts: Sequence[ContactPoint]):
        data = load_rail_result(self.rail.file)
        if data.transfer is None:
            raise InputError(
                f"[rail] file '{self.rail.file}' has no mobility matrix between its points "
                f"(written "
                "before femodal stored it): run femodal rail again."
            )
        f = np.geomspace(50.0, 6000.0, 200)
        spin = fit_rail_mobility(f, track_point_mobilities(f)["6"], direction="6").model()
        model, (fit_x, fit_yz) = waveguide_rail_model(
            data.f_hz,
            data.transfer,
            data.points_m,
            contacts,
            self.wheel.side,
            spin=spin,
            cross_terms=self.rail.cross_terms,
            cut_on_hz=data.cut_on_hz,
        )
        notes = (
            f"waveguide rail x block: {fit_x.rms_error_db.max():.2f} dB rms (worst entry)",
            f"waveguide rail y-z block: {fit_yz.rms_error_db.max():.2f} dB rms (worst entry), "
            f"passivity margin "
            f"{min(fit_x.passivity, fit_yz.passivity):.2e}",
        )
        return model, notes

    def _basis(self, basis: ModalBasis | None) -> ModalBasis | None:
        if basis is None and not self.wheel_modes:
            basis = self.load_basis()[0]
        return basis

    def run(self, basis: ModalBasis | None = None) -> SquealResult:
        """Linearise the contacts, build the ROMs, run CEA and Nyquist.

        Parameters
        ----------
        basis : ModalBasis, optional
            The wheel's basis; default: read from ``wheel.basis`` (not needed with a mode table).

        Returns
        -------
        SquealResult
            Unstable roots (growth rates in 1/s, frequencies in Hz) and Nyquist crossings with
            the responsible wheel modes.
        """
        self.check()  # every input before the basis file is read
        basis = self._basis(basis)
        scenario = self.resolved(basis)
        w = scenario.wheel
        contacts, wheel, rail, notes = scenario.coupled_models(basis)
        cea = complex_eigenvalues(wheel, rail, contacts, f_max_hz=w.f_max_hz)
        nyq = responsible_modes(nyquist(wheel, rail, contacts, w.f_min_hz, w.f_max_hz), wheel, rail)
        return SquealResult(
            scenario=scenario, contacts=contacts, cea=cea, nyquist=nyq, rail_fit_notes=notes
        )

    def time_domain(
        self,
        basis: ModalBasis | None,
        t_end_s: float,
        initial_velocity: float = 1e-4,
        progress: Callable[[float], None] | None = None,
    ) -> tuple[TimeHistory, LimitCycle]:
        """Nonlinear time integration of the scenario (every contact with its law).

        Parameters
        ----------
        basis : ModalBasis or None
            The wheel's basis (None: read from ``wheel.basis``, or a mode table).
        t_end_s : float
            Simulated time, s.
        initial_velocity : float
            Initial lateral velocity perturbation, m/s.
        progress : callable, optional
            Called with the simulated time (s) as the integration advances.

        Returns
        -------
        tuple of (TimeHistory, LimitCycle)
            The history and the limit cycle at the first contact over the last third.
        """
        self.check()  # every input before the basis file is read
        basis = self._basis(basis)
        scenario = self.resolved(basis)
        contacts, wheel, rail, _ = scenario.coupled_models(basis)
        laws = [
            creep_law(c, scenario.friction, scenario.wheel.speed_m_s)
            or constant_law(c, scenario.friction)
            for c in scenario.contacts
        ]
        nonlinear = [
            NonlinearContact(cp, law, c.creepage)
            for cp, law, c in zip(contacts, laws, scenario.contacts)
        ]
        history = simulate(
            wheel, rail, nonlinear, t_end_s, initial_velocity=initial_velocity, progress=progress
        )
        return history, limit_cycle(history, t_end_s / 3)

    def two_mode(
        self, basis: ModalBasis | None, labels: Sequence[str], n_mu: int = 401, n_offset: int = 201
    ) -> TwoModeStudy:
        """The two-mode model of two labelled modes at the first contact.

        Parameters
        ----------
        basis : ModalBasis or None
            The wheel's basis (None with a mode table).
        labels : sequence of two str
            Mode labels, e.g. ``("(6,0)", "(3,2)")``.
        n_mu, n_offset : int
            Grid sizes of the map over friction (-1 to 1) and lateral offset (+-10 mm).

        Returns
        -------
        TwoModeStudy
            Critical friction for both signs of mu and the stability map.
        """
        c = self.contacts[0]
        modes = (
            tabulated_two_mode(self.wheel_modes, labels, c.name, self.wheel.side)
            if self.wheel_modes
            else modes_from_basis(basis, labels, self.wheel.side)
        )
        angle, offset = c.contact_angle_deg, c.offset_m[1]
        return two_mode_study(labels, modes, c.k_hertz_n_per_m, angle, offset, n_mu, n_offset)
