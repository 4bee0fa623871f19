"""Contact points of a wheel on a rail: where they are and their linearised forces, SI units.

One wheel may touch the rail at several points (tread and flange; flange back on a check
rail). Each :class:`ContactPoint` carries its own position (offset from the nominal tread
point, metres, nominal contact frame), contact angle, Hertz stiffness, normal load and the
steady adhesion coefficients with their derivatives, in the frame of
docs/theory/conventions.md#frame:
directions 1 (longitudinal), 2 (lateral), 6 (spin; mu_6 = M_6 / N in metres) and the normal 3.
The solvers sum over a sequence of these; one contact is the special case of a 1-sequence.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, NamedTuple, Sequence

import numpy as np

from femodal.errors import InputError
from femodal.frames import Direction

from .creep import CreepContact, huang_creep, huang_falling, vermeulen_johnson

__all__ = [
    "ContactOutput",
    "ContactPoint",
    "TANGENTIAL",
    "constant_friction",
    "linearise_law",
    "vj_huang_contact",
    "tangential_matrices",
    "output_names",
]

TANGENTIAL = (1, 2, 6)
"""Creep directions, in the order of ``mu`` and ``dmu_dgamma``."""


@dataclass(frozen=True, kw_only=True)
class ContactPoint:
    """One wheel/rail contact point, linearised about its steady state.

    Attributes
    ----------
    name
        Prefix of this contact's outputs, e.g. ``"tread"`` gives ``tread.1 ... tread.6``.
    offset_m
        (l1, l2, l3) from the nominal contact point, metres, nominal contact frame.
    contact_angle_deg
        Rotation of the contact frame about e1, degrees (docs/theory/mobility.md#contact-point
        signs).
    k_hertz_n_per_m
        Linearised normal contact stiffness, N/m.
    normal_load_n
        Steady normal load N0, N.
    speed_m_s
        Rolling speed V0, m/s.
    mu
        Steady adhesion coefficients (mu_1, mu_2, mu_6), signed (force on the rail over N; mu_6 in
        m).
    dmu_dgamma
        d mu_i / d gamma_j for i, j in (1, 2, 6), shape (3, 3) (spin entries in m and 1/m units).
    dmu_dN
        d mu_i / d N, shape (3,), 1/N.
    point_rz
        The contact's point (r, z) on the FE section's boundary when it was found from the profiles
        (the wheel's shapes are then taken there, :func:`femodal.basis.boundary.boundary_psi`);
        None: the
        nominal contact point with ``offset_m``.
    wheel
        The wheel of a wheelset the contact is on (``right``, ``left``; empty: a lone wheel's).
    """

    name: str = "tread"
    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    contact_angle_deg: float = 0.0
    k_hertz_n_per_m: float
    normal_load_n: float
    speed_m_s: float
    mu: np.ndarray = field(default_factory=lambda: np.zeros(3))
    dmu_dgamma: np.ndarray = field(default_factory=lambda: np.zeros((3, 3)))
    dmu_dN: np.ndarray = field(default_factory=lambda: np.zeros(3))
    point_rz: tuple[float, float] | None = None
    wheel: str = ""

    def __post_init__(self):
        if not self.k_hertz_n_per_m > 0:
            raise InputError(
                f"contact '{self.name}': k_hertz_n_per_m = {self.k_hertz_n_per_m} must be positive "
                f"(N/m)."
            )
        if not self.normal_load_n > 0:
            raise InputError(
                f"contact '{self.name}': normal_load_n = {self.normal_load_n} must be positive (N, "
                f"compressive)."
            )
        if not self.speed_m_s > 0:
            raise InputError(
                f"contact '{self.name}': speed_m_s = {self.speed_m_s} must be positive (m/s)."
            )
        if (
            np.shape(self.mu) != (3,)
            or np.shape(self.dmu_dgamma) != (3, 3)
            or np.shape(self.dmu_dN) != (3,)
        ):
            raise InputError(
                f"contact '{self.name}': mu, dmu_dN need shape (3,) and dmu_dgamma (3, 3) for "
                f"directions 1, 2, 6."
            )

    @property
    def r(self) -> np.ndarray:
        """r_i = mu_i + N0 d mu_i / dN (docs/theory/squeal.md#frequency-domain), shape (3,)."""
        return np.asarray(self.mu) + self.normal_load_n * np.asarray(self.dmu_dN)

    def outputs(self, directions: Sequence[int] = (1, 2, 3, 6)) -> tuple[str, ...]:
        """Output names of this contact: ``name.d`` for each direction."""
        return output_names(self.name, directions)


class ContactOutput(NamedTuple):
    """One signal of a contact point: the contact's name and a direction (``"tread.3"``).

    Attributes
    ----------
    contact : str
        The contact point's name.
    direction : Direction
        The contact direction (1, 2, 3 translations, 4, 5, 6 rotations).
    """

    contact: str
    direction: Direction

    def __str__(self) -> str:
        return f"{self.contact}.{int(self.direction)}"

    @classmethod
    def parse(cls, name: str) -> "ContactOutput":
        """Read a signal name such as ``"tread.3"``.

        Parameters
        ----------
        name : str
            The signal name of a ROM's input or output.

        Returns
        -------
        ContactOutput
            Contact name and direction; an InputError if ``name`` is not ``contact.d`` with
            d in 1..6.
        """
        contact, _, code = name.rpartition(".")
        if not contact or code not in ("1", "2", "3", "4", "5", "6"):
            raise InputError(f"'{name}' is not a contact signal 'contact.d' with d in 1..6.")
        return cls(contact, Direction(int(code)))


def output_names(name: str, directions: Sequence[int] = (1, 2, 3, 6)) -> tuple[str, ...]:
    """The signal names of contact ``name`` in ``directions``.

    Parameters
    ----------
    name : str
        The contact point's name.
    directions : sequence of int
        Contact directions 1..6.

    Returns
    -------
    tuple of str
        ``("name.1", "name.2", ...)``, one :class:`ContactOutput` each.
    """
    return tuple(str(ContactOutput(name, Direction(d))) for d in directions)


def constant_friction(
    mu_lateral: float,
    *,
    k_hertz_n_per_m: float,
    normal_load_n: float,
    speed_m_s: float,
    friction_slope: float = 0.0,
    **geometry,
) -> ContactPoint:
    """A contact point with saturated lateral friction and a given friction slope.

    mu_2 = ``mu_lateral`` (signed), d mu_2 / d gamma_2 = ``friction_slope`` (> 0 on a falling
    branch), nothing longitudinal or in spin.

    Parameters
    ----------
    mu_lateral : float
        Lateral adhesion coefficient (dimensionless, signed).
    k_hertz_n_per_m : float
        Hertz normal stiffness, N/m.
    normal_load_n : float
        Normal load, N.
    speed_m_s : float
        Rolling speed, m/s.
    friction_slope : float
        d mu_2 / d gamma_2 (dimensionless).
    **geometry
        Further :class:`ContactPoint` fields (name, offset_m in m, contact_angle_deg).

    Returns
    -------
    ContactPoint
        The linearised contact.
    """
    dmu = np.zeros((3, 3))
    dmu[1, 1] = friction_slope
    return ContactPoint(
        k_hertz_n_per_m=k_hertz_n_per_m,
        normal_load_n=normal_load_n,
        speed_m_s=speed_m_s,
        mu=np.array([0.0, mu_lateral, 0.0]),
        dmu_dgamma=dmu,
        **geometry,
    )


def linearise_law(
    law: Callable[[np.ndarray, float], np.ndarray],
    gamma0,
    normal_load_n: float,
    rel_step: float = 1e-4,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Central-difference linearisation of any creep law ``law(gamma (3,), N) -> mu (3,)``.

    The step is ``rel_step`` times the largest creepage (at least 1e-7), as
    docs/theory/contact.md#creep advises for FASTSIM.

    Parameters
    ----------
    law : callable
        The creep law: creepages (dimensionless; spin in 1/m) and load (N) to adhesion coefficients.
    gamma0 : array_like
        Steady creepages (3,).
    normal_load_n : float
        Steady normal load, N.
    rel_step : float
        Relative step of the differences (dimensionless).

    Returns
    -------
    tuple of ndarray
        (mu (3,), dmu_dgamma (3, 3), dmu_dN (3,) in 1/N).
    """
    g0 = np.asarray(gamma0, dtype=float)
    h = max(rel_step * np.max(np.abs(g0[:2])), 1e-7)
    mu = np.asarray(law(g0, normal_load_n), dtype=float)
    jac = np.empty((3, 3))
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        jac[:, j] = (
            np.asarray(law(g0 + e, normal_load_n)) - np.asarray(law(g0 - e, normal_load_n))
        ) / (2 * h)
    dN = rel_step * normal_load_n
    dmu_dN = (np.asarray(law(g0, normal_load_n + dN)) - np.asarray(law(g0, normal_load_n - dN))) / (
        2 * dN
    )
    return mu, jac, dmu_dN


def vj_huang_contact(
    gamma2: float,
    creep: CreepContact,
    *,
    k_hertz_n_per_m: float,
    speed_m_s: float,
    lambda_f: float = 0.0,
    kappa: float = 0.005,
    **geometry,
) -> ContactPoint:
    """A contact in pure lateral creepage with Vermeulen-Johnson times Huang's falling factor.

    Analytic slope; load sensitivity of the VJ part (docs/theory/contact.md#creep).

    Parameters
    ----------
    gamma2 : float
        Steady lateral creepage (dimensionless).
    creep : CreepContact
        The patch (m, Pa, N).
    k_hertz_n_per_m : float
        Hertz normal stiffness, N/m.
    speed_m_s : float
        Rolling speed, m/s.
    lambda_f, kappa : float
        Huang's parameters (dimensionless).
    **geometry
        Further :class:`ContactPoint` fields (name, offset_m in m, contact_angle_deg).

    Returns
    -------
    ContactPoint
        The linearised contact.
    """
    mu2, slope = huang_creep(gamma2, creep, lambda_f, kappa)
    _, _, dmu_dN = vermeulen_johnson(0.0, gamma2, creep)
    tau, _ = huang_falling(gamma2, lambda_f, kappa)
    dmu = np.zeros((3, 3))
    dmu[1, 1] = float(slope)
    return ContactPoint(
        k_hertz_n_per_m=k_hertz_n_per_m,
        normal_load_n=creep.normal_load_n,
        speed_m_s=speed_m_s,
        mu=np.array([0.0, float(mu2), 0.0]),
        dmu_dgamma=dmu,
        dmu_dN=np.array([0.0, float(tau * dmu_dN[1]), 0.0]),
        **geometry,
    )


def tangential_matrices(contact: ContactPoint) -> tuple[np.ndarray, np.ndarray]:
    """Contact stiffness and damping in directions (1, 2, 3, 6), docs/theory/squeal.md#cea.

    ``F = Kc du + Cc du'`` with ``du = u_wheel - u_rail``: ``Kc[:, 3] = k_H (r1, r2, 1, r6)``,
    ``Cc[i, j] = -N0 / V0 d mu_i / d gamma_j`` on the tangential rows and columns.

    Parameters
    ----------
    contact : ContactPoint
        The linearised contact (N/m, N, m/s).

    Returns
    -------
    tuple of numpy.ndarray
        Kc (4, 4) in N/m (N/rad) and Cc (4, 4) in N s/m.
    """
    Kc = np.zeros((4, 4))
    r = contact.r
    Kc[:, 2] = contact.k_hertz_n_per_m * np.array([r[0], r[1], 1.0, r[2]])
    Cc = np.zeros((4, 4))
    t = [0, 1, 3]
    Cc[np.ix_(t, t)] = -contact.normal_load_n / contact.speed_m_s * np.asarray(contact.dmu_dgamma)
    return Kc, Cc
