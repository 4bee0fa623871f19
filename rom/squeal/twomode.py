"""Wheel mode-coupling model on a rigid rail (docs/theory/squeal.md#two-mode; Ding 2018 Ch. 6).

N mass-normalised wheel modes (usually two) touch a rigid rail through a Hertz spring with
friction mu (signed, docs/theory/conventions.md#frame) and friction slope mu' = d mu / d gamma:

    q'' + (C_q - C_qF) q' + (K_q - K_qF) q = 0,
    (C_qF)_ij = N0/V0 mu' phi_ti phi_tj,     (K_qF)_ij = -k_H phi_nj (mu phi_ti + phi_ni),

with contact-plane shapes from the 6-DOF shape: phi_3' = phi_3 + phi_4 l_2 (lateral offset l_2,
metres), then phi_t = phi_2 cos a + phi_3' sin a, phi_n = -phi_2 sin a + phi_3' cos a. Every
parameter broadcasts, so stability maps are single vectorised calls.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Literal, Sequence

import numpy as np

from femodal.basis.mobility import contact_shapes
from femodal.basis.modal import ModalBasis
from femodal.errors import InputError
from femodal.fe.contact_point import Side
from femodal.frames import rotate_in_plane

from .criteria import CriticalFriction, hurwitz_quartic
from .results import TwoModeStudy

__all__ = [
    "WheelMode",
    "TwoModeModel",
    "CriticalFriction",
    "modes_from_basis",
    "hurwitz_quartic",
    "two_mode_study",
]


@dataclass(frozen=True, kw_only=True)
class WheelMode:
    """One wheel mode at the nominal contact point.

    Attributes
    ----------
    f_hz : float
        Frequency, Hz.
    modal_mass : float
        Modal mass, kg.
    lateral, vertical : float
        Shape components in directions 2 and 3 (docs/theory/conventions.md#directions), m.
    roll : float
        Component in direction 4, rad.
    damping : float
        Viscous damping ratio, dimensionless.
    label : str
        Its label.
    side : str
        The wheel the components are for (:meth:`on_side` converts).
    """

    f_hz: float
    modal_mass: float = 1.0
    lateral: float
    vertical: float
    roll: float = 0.0
    damping: float
    label: str = ""
    side: Literal["right", "left"] = "right"

    def on_side(self, side: str) -> "WheelMode":
        """The mode seen on wheel ``side``: the lateral and roll components change sign between the
        right and the left wheel (docs/theory/conventions.md#directions: e_2 points to the field
        side), vertical not."""
        if side == self.side:
            return self
        if side not in ("right", "left"):
            raise InputError(f"side = {side!r} must be 'right' or 'left'.")
        return dataclasses.replace(self, lateral=-self.lateral, roll=-self.roll, side=side)

    def __post_init__(self):
        if self.side not in ("right", "left"):
            raise InputError(
                f"mode {self.label!r}: side = {self.side!r} must be 'right' or 'left'."
            )
        if not self.f_hz > 0:
            raise InputError(f"mode {self.label!r}: f_hz = {self.f_hz} must be positive (Hz).")
        if not self.modal_mass > 0:
            raise InputError(
                f"mode {self.label!r}: modal_mass = {self.modal_mass} must be positive (kg)."
            )
        if self.damping < 0:
            raise InputError(
                f"mode {self.label!r}: damping = {self.damping} must be a non-negative ratio."
            )


def modes_from_basis(
    basis: ModalBasis, labels: Sequence[str], side: Side = "right", psi: np.ndarray | None = None
) -> tuple[WheelMode, ...]:
    """Wheel modes picked by label from a femodal basis (S-family member at the nominal point,
    or at the point whose cylindrical shapes ``psi`` (n_modes, 6) are, e.g.
    :func:`femodal.basis.boundary.boundary_psi`).

    Parameters
    ----------
    basis : ModalBasis
        The basis (Hz, kg^-1/2).
    labels : sequence of str
        The modes' labels.
    side : str
        The wheel.
    psi : numpy.ndarray, optional
        Cylindrical shapes (n_modes, 6) at another point, kg^-1/2.

    Returns
    -------
    tuple of WheelMode
        The modes (Hz, kg, m).
    """
    psi = contact_shapes(basis, side, psi=psi)
    out = []
    for label in labels:
        i = basis.index(label)
        out.append(
            WheelMode(
                f_hz=float(basis.f_hz[i]),
                modal_mass=float(basis.modal_mass_kg[i]),
                lateral=float(psi[i, 1]),
                vertical=float(psi[i, 2]),
                roll=float(psi[i, 3]),
                damping=float(basis.damping_ratio[i]),
                label=label,
                side=side,
            )
        )
    return tuple(out)


@dataclass(frozen=True)
class TwoModeModel:
    """Wheel modes on a rigid rail with a Hertz spring.

    Parameters
    ----------
    modes : sequence of WheelMode
        The two modes (Hz, kg, m).
    k_hertz : float
        Contact stiffness, N/m.
    normal_load_n : float, optional
        Normal load, N (needed only for a friction slope).
    speed_m_s : float, optional
        Rolling speed, m/s (likewise).
    """

    modes: Sequence[WheelMode]
    k_hertz: float
    normal_load_n: float | None = None
    speed_m_s: float | None = None

    def __post_init__(self):
        if not self.k_hertz > 0:
            raise InputError(f"k_hertz = {self.k_hertz} must be positive (N/m).")
        if len(self.modes) < 1:
            raise InputError("TwoModeModel needs at least one mode.")
        sides = {m.side for m in self.modes}
        if len(sides) > 1:
            raise InputError(
                f"TwoModeModel modes are for different wheel sides {sorted(sides)}; convert with "
                f"WheelMode.on_side."
            )

    def contact_plane_shapes(
        self, contact_angle_deg, lateral_offset_m=0.0
    ) -> tuple[np.ndarray, np.ndarray]:
        """(phi_t, phi_n), mass-normalised, shape (..., n_modes); contact angle in degrees, lateral
        offset in metres (both broadcast)."""
        a = np.asarray(contact_angle_deg, dtype=float)[..., None]
        l2 = np.asarray(lateral_offset_m, dtype=float)[..., None]
        scale = 1.0 / np.sqrt([m.modal_mass for m in self.modes])
        p2 = np.array([m.lateral for m in self.modes]) * scale
        vertical = np.array([m.vertical for m in self.modes])
        p3 = (vertical + np.array([m.roll for m in self.modes]) * l2) * scale
        return rotate_in_plane(p2, p3, a)

    def matrices(
        self, mu, contact_angle_deg, lateral_offset_m=0.0, friction_slope=0.0, damping_ratio=None
    ):
        """Coupled (K, C), shape (..., n_modes, n_modes), broadcast over all parameters: mu
        (signed),
        contact angle (degrees), lateral offset (m), friction slope, damping ratio."""
        pt, pn = self.contact_plane_shapes(contact_angle_deg, lateral_offset_m)
        mu = np.asarray(mu, dtype=float)[..., None]
        wn = 2 * np.pi * np.array([m.f_hz for m in self.modes])
        zeta = (
            np.array([m.damping for m in self.modes])
            if damping_ratio is None
            else np.asarray(damping_ratio, dtype=float)[..., None]
        )
        K = np.eye(len(wn)) * wn**2 + self.k_hertz * (mu * pt + pn)[..., :, None] * pn[..., None, :]
        slope = np.asarray(friction_slope, dtype=float)
        C = np.eye(len(wn)) * (2 * zeta * wn)[..., None, :]
        if np.any(slope != 0):
            if self.normal_load_n is None or self.speed_m_s is None:
                raise InputError(
                    "a friction slope needs normal_load_n (N) and speed_m_s (m/s) on the "
                    "TwoModeModel."
                )
            C = C - (
                (self.normal_load_n / self.speed_m_s)
                * slope[..., None, None]
                * pt[..., :, None]
                * pt[..., None, :]
            )
        shape = np.broadcast_shapes(K.shape, C.shape)
        return np.broadcast_to(K, shape), np.broadcast_to(C, shape)

    def eigenvalues(
        self, mu, contact_angle_deg, lateral_offset_m=0.0, friction_slope=0.0, damping_ratio=None
    ) -> np.ndarray:
        """Eigenvalues s (1/s) of the coupled system, shape (..., 2 n_modes) (parameters as
        :meth:`matrices`)."""
        K, C = self.matrices(mu, contact_angle_deg, lateral_offset_m, friction_slope, damping_ratio)
        n = K.shape[-1]
        A = np.zeros(K.shape[:-2] + (2 * n, 2 * n))
        A[..., :n, :n] = -C
        A[..., :n, n:] = -K
        A[..., n:, :n] = np.eye(n)
        return np.linalg.eigvals(A)

    def routh_hurwitz(
        self, mu, contact_angle_deg, lateral_offset_m=0.0, friction_slope=0.0, damping_ratio=None
    ):
        """Hurwitz determinants (H1, H2, H3, H4) of the two-mode characteristic quartic
        (docs/theory/squeal.md#two-mode, general damping matrix); stable iff all are positive."""
        return hurwitz_quartic(
            *self._quartic(mu, contact_angle_deg, lateral_offset_m, friction_slope, damping_ratio)
        )

    def _quartic(
        self, mu, contact_angle_deg, lateral_offset_m=0.0, friction_slope=0.0, damping_ratio=None
    ):
        """Coefficients (a3, a2, a1, a0) of the two-mode characteristic quartic."""
        if len(self.modes) != 2:
            raise InputError(
                f"routh_hurwitz is for two modes; this model has {len(self.modes)} (use "
                f"eigenvalues)."
            )
        K, C = self.matrices(mu, contact_angle_deg, lateral_offset_m, friction_slope, damping_ratio)
        k11, k12, k21, k22 = K[..., 0, 0], K[..., 0, 1], K[..., 1, 0], K[..., 1, 1]
        c11, c12, c21, c22 = C[..., 0, 0], C[..., 0, 1], C[..., 1, 0], C[..., 1, 1]
        a3 = c11 + c22
        a2 = k11 + k22 + c11 * c22 - c12 * c21
        a1 = c11 * k22 + c22 * k11 - c12 * k21 - c21 * k12
        a0 = k11 * k22 - k12 * k21
        return a3, a2, a1, a0

    def is_unstable(
        self, mu, contact_angle_deg, lateral_offset_m=0.0, friction_slope=0.0, damping_ratio=None
    ) -> np.ndarray:
        """Boolean stability map (True: unstable); Routh-Hurwitz for two modes, eigenvalues
        otherwise.

        Without damping (a3 = a1 = 0) Routh-Hurwitz's H1 = 0 marks only marginal stability: the
        quartic is then s^4 + a2 s^2 + a0, whose roots are imaginary (marginal, not unstable) while
        a2 > 0, a0 > 0 and a2^2 >= 4 a0; it flutters (a root in the right half plane) when they
        coalesce."""
        if len(self.modes) == 2:
            a3, a2, a1, a0 = self._quartic(
                mu, contact_angle_deg, lateral_offset_m, friction_slope, damping_ratio
            )
            H = hurwitz_quartic(a3, a2, a1, a0)
            damped_unstable = ~((H[0] > 0) & (H[1] > 0) & (H[2] > 0) & (H[3] > 0))
            undamped = (a3 == 0) & (a1 == 0)
            marginal = (a2 > 0) & (a0 > 0) & (a2**2 - 4 * a0 >= 0)
            return np.where(undamped, ~marginal, damped_unstable)
        s = self.eigenvalues(mu, contact_angle_deg, lateral_offset_m, friction_slope, damping_ratio)
        return np.any(s.real > 1e-9 * np.abs(s), axis=-1)

    def growth_rate(
        self, mu, contact_angle_deg, lateral_offset_m=0.0, friction_slope=0.0, damping_ratio=None
    ):
        """(largest real part of s in 1/s, frequency of that root in Hz), each of the broadcast
        shape."""
        s = self.eigenvalues(mu, contact_angle_deg, lateral_offset_m, friction_slope, damping_ratio)
        k = np.argmax(s.real + 0 * s.imag, axis=-1)
        top = np.take_along_axis(s, k[..., None], axis=-1)[..., 0]
        return top.real, np.abs(top.imag) / (2 * np.pi)

    def critical_friction(
        self,
        contact_angle_deg: float,
        lateral_offset_m: float = 0.0,
        friction_slope: float = 0.0,
        mu_max: float = 1.0,
        mu_sign: float | None = None,
        n_grid: int = 2001,
    ) -> CriticalFriction | None:
        """Lowest |mu| <= ``mu_max`` at which the system is unstable, or None if it is stable for
        both signs (contact angle in degrees, lateral offset in metres). ``mu_sign`` (+1 or -1)
        searches one sign of mu only; by default both are searched and the result's ``sign`` says
        which one destabilises first."""
        if mu_sign is None:
            found = [
                c
                for c in (
                    self.critical_friction(
                        contact_angle_deg, lateral_offset_m, friction_slope, mu_max, s, n_grid
                    )
                    for s in (1.0, -1.0)
                )
                if c is not None
            ]
            return min(found, key=lambda c: c.mu) if found else None
        sign = float(np.sign(mu_sign))
        if sign == 0:
            raise InputError(f"mu_sign = {mu_sign!r} must be +1 or -1 (or None for both signs).")
        grid = np.linspace(0.0, mu_max, n_grid) * sign
        unstable = self.is_unstable(grid, contact_angle_deg, lateral_offset_m, friction_slope)
        if not np.any(unstable):
            return None
        k = int(np.argmax(unstable))
        if k == 0:
            lo = hi = grid[0]
        else:
            lo, hi = grid[k - 1], grid[k]
            for _ in range(50):
                mid = 0.5 * (lo + hi)
                if self.is_unstable(mid, contact_angle_deg, lateral_offset_m, friction_slope):
                    hi = mid
                else:
                    lo = mid
        _, f = self.growth_rate(hi, contact_angle_deg, lateral_offset_m, friction_slope)
        return CriticalFriction(mu=float(abs(hi)), f_hz=float(f), sign=sign)


def two_mode_study(
    labels: Sequence[str],
    modes: Sequence[WheelMode],
    k_hertz_n_per_m: float,
    contact_angle_deg: float,
    offset_m: float,
    n_mu: int = 401,
    n_offset: int = 201,
) -> TwoModeStudy:
    """The two-mode model's critical friction and its stability map over friction and offset.

    Parameters
    ----------
    labels : sequence of two str
        The modes' labels as asked for, e.g. ``("(6,0)", "(3,2)")``.
    modes : sequence of two WheelMode
        The two wheel modes at the contact.
    k_hertz_n_per_m : float
        The contact stiffness, N/m.
    contact_angle_deg : float
        The contact angle, degrees.
    offset_m : float
        The contact's lateral offset from the nominal point, m (for the critical friction).
    n_mu, n_offset : int
        Grid sizes of the map over friction (-1 to 1) and lateral offset (+-10 mm).

    Returns
    -------
    TwoModeStudy
        Critical friction (dimensionless) and frequency (Hz) for both signs of mu, and the map.
    """
    model = TwoModeModel(modes, k_hertz_n_per_m)
    mu = np.linspace(-1.0, 1.0, n_mu)
    offset = np.linspace(-0.01, 0.01, n_offset)
    unstable = model.is_unstable(mu[:, None], contact_angle_deg, offset[None])
    crit = {
        sign: model.critical_friction(contact_angle_deg, offset_m, mu_sign=s)
        for sign, s in (("positive", 1.0), ("negative", -1.0))
    }
    critical = {k: (None if v is None else {"mu": v.mu, "f_hz": v.f_hz}) for k, v in crit.items()}
    return TwoModeStudy(
        labels=tuple(labels),
        contact_angle_deg=contact_angle_deg,
        mu=mu,
        offset_m=offset,
        unstable=unstable,
        critical=critical,
    )
