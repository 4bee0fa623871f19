"""Complex eigenvalue analysis of wheel + rail + contacts (docs/theory/squeal.md#cea), SI units.

With wheel and rail modal models seen at every contact (outputs ``contact.d``), the relative
displacement at contact c is ``du_c = P_c q``, ``P_c = [Phi_w,c, -Phi_r,c]``; the linearised
contact force on the rail is ``F_c = Kc_c du_c + Cc_c du_c'`` (rom.contacts.tangential_matrices);
the wheel receives -F_c. Summing over the contacts:

    q'' + (C + sum P_c^T Cc_c P_c) q' + (K + sum P_c^T Kc_c P_c) q = 0.

With a rigid rail and two wheel modes this is the two-mode model of
docs/theory/squeal.md#two-mode.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Sequence

import numpy as np
from scipy.linalg import block_diag

from ..contact.point import ContactPoint, output_names, tangential_matrices
from ..statespace import ModalModel, first_order_matrix
from .sources import DIRECTIONS, in_contact_frames, shapes_at

__all__ = [
    "Instability",
    "CEAResult",
    "body_shapes",
    "coupled_matrices",
    "coupled_state_matrix",
    "complex_eigenvalues",
    "max_growth_rates",
]


@dataclass(frozen=True)
class Instability:
    """One unstable root of the coupled system.

    Its mechanism: ``"falling friction"`` when the root is stable once the friction slopes are set
    to zero; else ``"mode coupling"`` when the wheel alone on a rigid rail (constant friction) is
    unstable at that frequency (always so without a rail): wheel modes couple among themselves;
    else ``"wheel-rail coupling"``: the instability needs the rail's dynamics.

    Attributes
    ----------
    f_hz : float
        Frequency, Hz.
    growth_rate : float
        Growth rate sigma, 1/s.
    damping_ratio : float
        Equivalent damping ratio -sigma/|s|, dimensionless.
    wheel_participation : dict
        ModeId -> share of the root (dimensionless).
    rail_share : float
        The rail's share, dimensionless.
    mechanism : str
        As above.
    """

    f_hz: float
    growth_rate: float
    damping_ratio: float
    wheel_participation: dict
    rail_share: float
    mechanism: str = ""


@dataclass(frozen=True)
class CEAResult:
    """Eigenvalues of the coupled system and its unstable roots.

    Attributes
    ----------
    eigenvalues : numpy.ndarray
        Every root s, 1/s (complex).
    unstable : list of Instability
        The unstable roots.
    contacts : tuple of ContactPoint
        The contacts they were found with.
    """

    eigenvalues: np.ndarray
    unstable: list[Instability]
    contacts: tuple[ContactPoint, ...] = field(default=())

    def to_dict(self) -> dict:
        """Plain values for JSON."""
        return {
            "unstable": [
                {
                    "f_hz": u.f_hz,
                    "growth_rate_per_s": u.growth_rate,
                    "damping_ratio": u.damping_ratio,
                    "mechanism": u.mechanism,
                    "wheel_participation": {
                        str(m.label): share for m, share in u.wheel_participation.items()
                    },
                    "wheel_participation_basis_modes": [
                        m.basis_index for m in u.wheel_participation
                    ],
                    "rail_share": u.rail_share,
                }
                for u in self.unstable
            ],
            "contacts": [c.name for c in self.contacts],
        }


def body_shapes(model: ModalModel | None, contact: ContactPoint, n: int) -> np.ndarray:
    """Shapes (4, n) of a body at a contact in directions (1, 2, 3, 6); zeros for a rigid (None)
    body.

    Parameters
    ----------
    model : ModalModel or None
        The body (kg^-1/2 shapes); None for a rigid one.
    contact : ContactPoint
        The contact.
    n : int
        The body's coordinates.

    Returns
    -------
    numpy.ndarray
        (4, n), kg^-1/2 (rad kg^-1/2 for spin).
    """
    if model is None:
        return np.zeros((4, n))
    return shapes_at(model, output_names(contact.name, DIRECTIONS))


def _framed(wheel: ModalModel, rail: ModalModel | None, contacts):
    """Both bodies in the contacts' frames (checked where they were built for them)."""
    return (
        in_contact_frames(wheel, contacts, "wheel"),
        (None if rail is None else in_contact_frames(rail, contacts, "rail")),
    )


def uncoupled_system(wheel: ModalModel, rail: ModalModel | None, contacts: Sequence[ContactPoint]):
    """The bodies side by side, and how each contact sees them (the one home of this assembly).

    Parameters
    ----------
    wheel, rail : ModalModel
        The wheel and the rail (None: rigid) in the contacts' frames.
    contacts : sequence of ContactPoint
        The contact points.

    Returns
    -------
    K, C : ndarray
        Block-diagonal modal stiffness (N/m per kg) and damping of q = [q_wheel; q_rail].
    P : list of ndarray
        Per contact, the relative motion wheel minus rail in directions (1, 2, 3, 6) per unit
        q, shape (4, n).
    """
    nw, nr = wheel.n_modes, (rail.n_modes if rail is not None else 0)
    K = block_diag(wheel.stiffness, rail.stiffness) if rail is not None else wheel.stiffness.copy()
    C = block_diag(wheel.damping, rail.damping) if rail is not None else wheel.damping.copy()
    P = [np.hstack([body_shapes(wheel, c, nw), -body_shapes(rail, c, nr)]) for c in contacts]
    return K, C, P


def coupled_matrices(wheel: ModalModel, rail: ModalModel | None, contacts: Sequence[ContactPoint]):
    """(K, C) of the coupled second-order system in q = [q_wheel; q_rail].

    Parameters
    ----------
    wheel : ModalModel
        The wheel's modal model (1/s^2, 1/s, kg^-1/2).
    rail : ModalModel or None
        The rail's; None for a rigid rail.
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).

    Returns
    -------
    tuple of numpy.ndarray
        Stiffness (1/s^2) and damping (1/s) of the coupled system.
    """
    K, C, projections = uncoupled_system(wheel, rail, contacts)
    for contact, P in zip(contacts, projections):
        Kc, Cc = tangential_matrices(contact)
        K = K + P.T @ Kc @ P
        C = C + P.T @ Cc @ P
    return K, C


def coupled_state_matrix(
    wheel: ModalModel, rail: ModalModel | None, contacts: Sequence[ContactPoint]
) -> np.ndarray:
    """State matrix A for x = [q'; q].

    Parameters
    ----------
    wheel : ModalModel
        The wheel's modal model (1/s^2, 1/s, kg^-1/2).
    rail : ModalModel or None
        The rail's; None for a rigid rail.
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).

    Returns
    -------
    numpy.ndarray
        A (2n, 2n), 1/s.
    """
    K, C = coupled_matrices(wheel, rail, contacts)
    return first_order_matrix(C, K)


def _unstable(s: np.ndarray, tolerance: float, f_max_hz: float | None) -> np.ndarray:
    keep = (s.real > tolerance * np.abs(s)) & (s.imag > 0)
    if f_max_hz is not None:
        keep &= s.imag <= 2 * np.pi * f_max_hz
    return np.flatnonzero(keep)


def _mode_coupling_alone(
    wheel: ModalModel, constant_contacts, f_hz: float, tolerance: float
) -> bool:
    """Whether the wheel on a rigid rail (constant friction) is unstable within 1 % of ``f_hz``:
    the wheel's modes then couple by themselves."""
    s = np.linalg.eigvals(coupled_state_matrix(wheel, None, constant_contacts))
    s = s[_unstable(s, tolerance, None)]
    return bool(np.any(np.abs(s.imag / (2 * np.pi * f_hz) - 1) < 0.01))


def complex_eigenvalues(
    wheel: ModalModel,
    rail: ModalModel | None,
    contacts: Sequence[ContactPoint],
    tolerance: float = 1e-9,
    f_max_hz: float | None = None,
) -> CEAResult:
    """Eigenvalues of the coupled system; roots with sigma > ``tolerance`` |s| and a positive
    frequency up to ``f_max_hz`` (e.g. the ROM's band, leaving out pseudo-modes) are reported
    with their modal participation (displacement part of the right eigenvector,
    docs/theory/squeal.md#cea) and mechanism (re-solved without friction slopes, as
    docs/theory/squeal.md#cea advises).
    Models without contact frames are rotated to the contacts
    (:func:`~.sources.in_contact_frames`).

    Parameters
    ----------
    wheel : ModalModel
        The wheel's modal model (1/s^2, 1/s, kg^-1/2).
    rail : ModalModel or None
        The rail's; None for a rigid rail.
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).
    tolerance : float
        Relative growth rate below which a root counts as stable, dimensionless.
    f_max_hz : float, optional
        Highest frequency reported, Hz.

    Returns
    -------
    CEAResult
        Roots (1/s) and the unstable ones.
    """
    wheel, rail = _framed(wheel, rail, contacts)
    A = coupled_state_matrix(wheel, rail, contacts)
    s, V = np.linalg.eig(A)
    n = A.shape[0] // 2
    nw = wheel.n_modes
    constant = None
    flat = [replace(c, dmu_dgamma=np.zeros((3, 3))) for c in contacts]
    if any(np.any(np.asarray(c.dmu_dgamma) != 0) for c in contacts):
        s0 = np.linalg.eigvals(coupled_state_matrix(wheel, rail, flat))
        constant = s0[_unstable(s0, tolerance, f_max_hz)]
    unstable = []
    for k in _unstable(s, tolerance, f_max_hz):
        q = np.abs(V[n:, k]) ** 2
        q = q / q.sum()
        share = {mode: float(q[cols].sum()) for mode, cols in wheel.mode_groups().items()}
        share = {k_: v for k_, v in sorted(share.items(), key=lambda kv: -kv[1]) if v >= 0.01}
        f_k = float(s[k].imag / (2 * np.pi))
        if constant is not None and not np.any(np.abs(constant.imag / s[k].imag - 1) < 0.01):
            mechanism = "falling friction"
        elif rail is None or _mode_coupling_alone(wheel, flat, f_k, tolerance):
            mechanism = "mode coupling"
        else:
            mechanism = "wheel-rail coupling"
        unstable.append(
            Instability(
                f_hz=float(s[k].imag / (2 * np.pi)),
                growth_rate=float(s[k].real),
                damping_ratio=float(-s[k].real / abs(s[k])),
                wheel_participation=share,
                rail_share=float(q[nw:].sum()),
                mechanism=mechanism,
            )
        )
    unstable.sort(key=lambda u: -u.growth_rate)
    return CEAResult(eigenvalues=s, unstable=unstable, contacts=tuple(contacts))


def max_growth_rates(
    wheel: ModalModel,
    rail: ModalModel | None,
    contact_sets: Sequence[Sequence[ContactPoint]],
    f_max_hz: float | None = None,
    progress: Callable[[int], None] | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Largest growth rate (1/s) and its frequency (Hz) for each set of contacts (a parameter
    sweep), from eigenvalues only; shape (n_sets,) each. ``progress(i)`` after each set.

    Parameters
    ----------
    wheel : ModalModel
        The wheel's modal model (1/s^2, 1/s, kg^-1/2).
    rail : ModalModel or None
        The rail's; None for a rigid rail.
    contact_sets : sequence of sequence of ContactPoint
        One set per sweep point.
    f_max_hz : float, optional
        Highest frequency looked at, Hz.
    progress : callable, optional
        Called with each set's index.

    Returns
    -------
    tuple of numpy.ndarray
        Growth rates (1/s) and frequencies (Hz).
    """
    growth = np.empty(len(contact_sets))
    freq = np.empty(len(contact_sets))
    for i, contacts in enumerate(contact_sets):
        s = np.linalg.eigvals(coupled_state_matrix(*_framed(wheel, rail, contacts), contacts))
        s = s[(s.imag > 0) & ((s.imag <= 2 * np.pi * f_max_hz) if f_max_hz is not None else True)]
        k = int(np.argmax(s.real))
        growth[i], freq[i] = s[k].real, s[k].imag / (2 * np.pi)
        if progress is not None:
            progress(i)
    return growth, freq
