"""Contact-point mobilities of a standing or rolling wheel from its modal basis.

Standing wheel: docs/theory/mobility.md#standing, both members of each n >= 1 pair summed.
Rolling wheel, seen from the fixed contact point (docs/theory/mobility.md#rolling): with the
complex wave shape a = psi_I + i psi_II of each n >= 1 pair (contact indices),
``eps_jk psi_j psi_k = (a a^H)_jk`` so

    Y = i w sum_pairs [ a a^H / d_+  +  conj(a) a^T / d_- ] / (2 m) + n = 0 terms,
    d_+- = w_n^2 - (w +- n Omega)^2 + 2 i zeta w_n (w +- n Omega),

which reduces to (3.1) for Omega = 0; the doublets sit at f -+ n Omega / 2 pi.
Offsets and contact angles act linearly on a (docs/theory/mobility.md#contact-point).
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import scipy.sparse.linalg as sla

from ..errors import InputError
from ..fe.assemble import HarmonicOperators
from ..fe.contact_point import TYPE_I, TYPE_II, Side, contact_transform, cylindrical_to_contact
from .modal import ModalBasis
from .solve import type_mask

__all__ = [
    "contact_shapes",
    "wave_shapes",
    "mobility",
    "rotation_rate",
    "doublet_frequencies",
    "direct_mobility",
    "DIRECTIONS",
    "contact_frame",
    "direction_indices",
]

DIRECTIONS = (1, 2, 3, 6)


def contact_frame(side: Side, offset_m, contact_angle_deg: float) -> np.ndarray:
    """6 x 6 map from cylindrical (u_r, u_theta, u_z, beta_r, beta_theta, beta_z) to contact indices
    1..6 at a point offset by ``offset_m`` (metres) and rotated by ``contact_angle_deg``.

    Parameters
    ----------
    side : {"right", "left"}
        The wheel.
    offset_m : sequence of 3 float
        Offset of the point in the nominal contact frame, m.
    contact_angle_deg : float
        Rotation of the contact frame, degrees.

    Returns
    -------
    numpy.ndarray
        (6, 6): m per m and m per rad (translations), rad per rad (rotations).
    """
    return contact_transform(offset_m, contact_angle_deg) @ cylindrical_to_contact(side)


def contact_shapes(
    basis: ModalBasis,
    side: Side = "right",
    offset_m=(0.0, 0.0, 0.0),
    contact_angle_deg: float = 0.0,
    psi: np.ndarray | None = None,
) -> np.ndarray:
    """S-family amplitude vectors psi in contact indices 1..6, shape (n_modes, 6).

    Parameters
    ----------
    basis : ModalBasis
        The wheel's basis.
    side : {"right", "left"}
        The wheel of the axle the contact frame belongs to.
    offset_m : tuple of 3 float
        Offset (l1, l2, l3) in m in the nominal contact frame
        (docs/theory/mobility.md#contact-point).
    contact_angle_deg : float
        Contact angle, degrees.
    psi : ndarray, optional
        Cylindrical shapes (n_modes, 6) at another point (e.g.
        :func:`femodal.basis.boundary.boundary_psi` at a contact found from the profiles) in place
        of the
        basis's contact-node shapes; the offset is then from that point.

    Returns
    -------
    ndarray
        Shape (n_modes, 6): translations in kg^-1/2, rotations in kg^-1/2 m^-1.
    """
    base = basis.contact_psi if psi is None else psi
    return base @ contact_frame(side, offset_m, contact_angle_deg).T


def wave_shapes(
    basis: ModalBasis,
    side: Side = "right",
    offset_m=(0.0, 0.0, 0.0),
    contact_angle_deg: float = 0.0,
    psi: np.ndarray | None = None,
) -> np.ndarray:
    """Complex wave shapes a = T (psi_I + i psi_II) of the modes at the contact point.

    Parameters
    ----------
    basis, side, offset_m, contact_angle_deg, psi
        As in :func:`contact_shapes` (m, degrees).

    Returns
    -------
    ndarray
        Complex, shape (n_modes, 6), kg^-1/2 (translations) and kg^-1/2 m^-1 (rotations).
    """
    C = cylindrical_to_contact(side)
    psi = (basis.contact_psi if psi is None else psi) @ C.T
    a = psi * TYPE_I + 1j * psi * TYPE_II
    return (a @ C) @ contact_frame(side, offset_m, contact_angle_deg).T


def rotation_rate(speed_m_s: float, radius_m: float, side: Side = "right") -> float:
    """Rate Omega (rad/s) at which the contact point travels round the wheel: +V/r0 right, -V/r0
    left.

    Parameters
    ----------
    speed_m_s : float
        Rolling speed V, m/s.
    radius_m : float
        Rolling radius r0, m.
    side : {"right", "left"}
        The wheel.

    Returns
    -------
    float
        Omega, rad/s.
    """
    if radius_m <= 0:
        raise InputError(f"radius_m = {radius_m} must be positive (metres).")
    return (1.0 if side == "right" else -1.0) * speed_m_s / radius_m


def doublet_frequencies(
    f_hz, n, speed_m_s: float, radius_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Doublet frequencies of a rolling wheel, f -+ n V / (2 pi r0).

    Parameters
    ----------
    f_hz : array_like
        Standing-wheel frequencies, Hz.
    n : array_like
        Nodal diameters of each mode.
    speed_m_s : float
        Rolling speed V, m/s.
    radius_m : float
        Rolling radius r0, m.

    Returns
    -------
    tuple of ndarray
        The backward and forward doublet frequencies, Hz.
    """
    split = np.asarray(n) * speed_m_s / (2 * np.pi * radius_m)
    f = np.asarray(f_hz, dtype=float)
    return f - split, f + split


def direction_indices(directions: Sequence[int]) -> np.ndarray:
    """Zero-based positions of contact directions 1..6 (checked).

    Parameters
    ----------
    directions : sequence of int
        Contact directions, each in 1..6.

    Returns
    -------
    numpy.ndarray
        Their zero-based positions (no units); an InputError for a direction outside 1..6.
    """
    bad = [d for d in directions if d not in (1, 2, 3, 4, 5, 6)]
    if bad:
        raise InputError(
            f"directions {bad} are not contact indices; use 1..6 (1, 2, 3 translations, 6 spin)."
        )
    return np.asarray(directions) - 1


def mobility(
    basis: ModalBasis,
    f_hz,
    *,
    directions: Sequence[int] = DIRECTIONS,
    side: Side = "right",
    speed_m_s: float = 0.0,
    offset_m=(0.0, 0.0, 0.0),
    contact_angle_deg: float = 0.0,
    residual: bool = True,
    damping_ratio: np.ndarray | None = None,
) -> np.ndarray:
    """Mobility matrix Y_jk = v_j / F_k at the contact point.

    Parameters
    ----------
    basis
        The wheel's modal basis.
    f_hz
        Frequencies in Hz, shape (n_freq,).
    directions
        Contact indices of the rows and columns (1, 2, 3 translations; 4, 5, 6 rotations).
    side
        ``"right"`` or ``"left"`` wheel (frame maps of docs/theory/conventions.md#directions).
    speed_m_s
        Rolling speed V0 in m/s; 0 for a standing wheel.
    offset_m, contact_angle_deg
        Contact point offset (l1, l2, l3) in metres and contact angle in degrees.
    residual
        Add the residual flexibility of the modes above ``f_max_hz`` (clamped bases).
    damping_ratio
        Viscous damping ratio per mode, shape (n_modes,); defaults to the basis's.

    Returns
    -------
    numpy.ndarray
        Complex, shape (n_freq, len(directions), len(directions)); m/(s N), rad/(s N m)
        for spin, 1/(s N) for the mixed terms.
    """
    idx = direction_indices(directions)
    omega = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
    zeta = basis.damping_ratio if damping_ratio is None else np.asarray(damping_ratio, dtype=float)
    wn = 2 * np.pi * basis.f_hz
    mass = basis.modal_mass_kg
    Omega = rotation_rate(speed_m_s, basis.nominal_radius_m, side)
    A = wave_shapes(basis, side, offset_m, contact_angle_deg)[:, idx]
    w = omega[:, None]

    def inverse_d(shift):
        x = w + shift
        return 1.0 / (wn**2 - x**2 + 2j * zeta * wn * x)

    pair = basis.n >= 1
    nOm = basis.n * Omega
    Y = np.zeros((len(omega), len(idx), len(idx)), dtype=complex)
    if np.any(pair):
        Ap = A[pair]
        plus = inverse_d(nOm)[:, pair] / (2 * mass[pair])
        minus = inverse_d(-nOm)[:, pair] / (2 * mass[pair])
        Y += np.einsum("fk,kj,kl->fjl", plus, Ap, Ap.conj())
        Y += np.einsum("fk,kj,kl->fjl", minus, Ap.conj(), Ap)
    if np.any(~pair):
        A0 = A[~pair].real + A[~pair].imag  # n = 0 modes carry one type only
        Y += np.einsum("fk,kj,kl->fjl", inverse_d(0.0)[:, ~pair] / mass[~pair], A0, A0)
    if residual and basis.residual_flexibility is not None:
        T = contact_frame(side, offset_m, contact_angle_deg)
        Y += (T @ basis.residual_flexibility @ T.T)[np.ix_(idx, idx)][None]
    return 1j * w[:, :, None] * Y


def direct_mobility(
    ops: HarmonicOperators,
    observation,
    f_hz,
    n_max: int,
    *,
    directions: Sequence[int] = DIRECTIONS,
    side: Side = "right",
    loss_factor: float = 0.0,
) -> np.ndarray:
    """Reference mobility of the standing wheel by direct harmonic solves (no modes).

    Sums (K_n (1 + i eta) - w^2 M_n)^-1 over n = 0..n_max, observed and loaded through
    ``observation(n)`` (the (6, n_dofs) operator of :func:`observation_operator`), same-type
    pairs only (type I loads excite the S family, type II the A family). Shape as :func:`mobility`.

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators (N/m, kg).
    observation : callable
        ``observation(n)`` -> the (6, n_dofs) operator at the contact point.
    f_hz : array_like
        Frequencies, Hz.
    n_max : int
        Highest harmonic summed.
    directions : sequence of int
        Contact directions 1..6.
    side : {"right", "left"}
        The wheel.
    loss_factor : float
        Structural loss factor eta, dimensionless.

    Returns
    -------
    numpy.ndarray
        (n_freq, n_dir, n_dir) mobility, m/(s N) (rad/(s N m) for rotations).
    """
    idx = direction_indices(directions)
    omega = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
    C = cylindrical_to_contact(side)
    out = np.zeros((len(omega), len(idx), len(idx)), dtype=complex)
    for n in range(n_max + 1):
        T = ops.constraint(n)  # the free degrees of freedom, with the axis conditions if any
        K, M = ((T.T @ A @ T).tocsc() for A in (ops.stiffness(n), ops.mass(n)))
        O = (T.T @ observation(n).T).T
        for i, w in enumerate(omega):
            X = sla.splu(((1 + 1j * loss_factor) * K - w**2 * M).tocsc()).solve(
                np.ascontiguousarray(O.T, dtype=complex)
            )
            alpha = (O @ X) * type_mask()
            out[i] += 1j * w * (C @ alpha @ C.T)[np.ix_(idx, idx)]
    return out
