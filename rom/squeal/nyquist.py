"""Frequency-domain (Nyquist) squeal model for one or several contact points
(docs/theory/squeal.md#frequency-domain).

Generalisation to C contacts (documented here and in docs/theory/squeal.md#nyquist): stack each
contact's tangential forces F_t = (F1, F2, F6) and normal forces F_n = F3 over the contacts. With
the total mobility Y = Y^w + Y^r + Y^c between all contact DOFs (wheel and rail cross mobilities
between the points included; Y^c = i w / k_H on each normal DOF), no normal sliding at any contact
gives F_n = -Y_nn^-1 Y_nt F_t, so

    V_t = G F_t,   G = Y_tt - Y_tn Y_nn^-1 Y_nt,
    F_t = H1 V_t + R F_n  =>  F_t = Q F_t,   Q = H1 G + H2,   H2 = -R Y_nn^-1 Y_nt,

with H1 = blockdiag(N0_c / V0 d mu_c / d gamma) and R = blockdiag(r_c) (3C x C). For C = 1 this is
exactly the one-contact model of docs/theory/squeal.md#frequency-domain (c^T = Y_3j / Y_33). The
system is unstable when det(I - Q(i w)) encircles the origin (generalised Nyquist; the open loop is
stable); in practice each eigenlocus q_k that crosses the real axis with Re q_k > 1 marks an
unstable frequency with loop gain Re q_k.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Sequence

import numpy as np

from femodal.errors import InputError

from ..contact.point import ContactPoint
from ..statespace import ModalModel, ModeId, first_order_matrix
from .loci import Crossing, crossings, eigenloci
from .sources import contact_outputs, in_contact_frames, mobility_at

__all__ = [
    "frequency_grid",
    "encirclements",
    "open_loop",
    "eigenloci",
    "Crossing",
    "crossings",
    "NyquistResult",
    "nyquist",
    "responsible_modes",
    "modal_frequencies_hz",
]


def frequency_grid(
    f_min_hz: float,
    f_max_hz: float,
    poles_hz=(),
    damping_ratios=(),
    n_base: int = 2000,
    n_pole: int = 41,
) -> np.ndarray:
    """Log-spaced grid refined around lightly damped poles: n_pole points within about
    +-75 half-bandwidths of each pole (docs/theory/mobility.md#standing asks for <= 1/10 of the
    bandwidth).

    Parameters
    ----------
    f_min_hz, f_max_hz : float
        The band, Hz.
    poles_hz : array_like
        Pole frequencies, Hz.
    damping_ratios : array_like
        Their damping ratios, dimensionless.
    n_base : int
        Log-spaced points.
    n_pole : int
        Points round each pole.

    Returns
    -------
    numpy.ndarray
        Sorted frequencies, Hz.
    """
    if not 0 < f_min_hz < f_max_hz:
        raise InputError(
            f"frequency range {f_min_hz}..{f_max_hz} Hz must be positive and increasing."
        )
    parts = [np.geomspace(f_min_hz, f_max_hz, n_base)]
    u = np.sinh(np.linspace(-5.0, 5.0, n_pole))
    for f, z in zip(
        np.atleast_1d(poles_hz),
        np.broadcast_to(np.atleast_1d(damping_ratios), np.shape(np.atleast_1d(poles_hz))),
    ):
        parts.append(f * (1.0 + max(float(z), 1e-6) * u))
    f = np.unique(np.concatenate(parts))
    return f[(f >= f_min_hz) & (f <= f_max_hz)]


def encirclements(det_values: np.ndarray) -> int:
    """Clockwise encirclements of 0 by det(I - Q(i w)) for w from -inf to inf, from samples over
    w > 0 (conjugate symmetry doubles the half-line phase change): the number of unstable roots.

    Parameters
    ----------
    det_values : numpy.ndarray
        det(I - Q) over w > 0, dimensionless.

    Returns
    -------
    int
        Clockwise encirclements (a count, dimensionless).
    """
    phase = np.unwrap(np.angle(np.asarray(det_values)))
    return int(np.round(-(phase[-1] - phase[0]) / np.pi))


def _contact_indices(n_contacts: int) -> tuple[np.ndarray, np.ndarray]:
    base = 4 * np.arange(n_contacts)[:, None]
    return (base + np.array([0, 1, 3])).ravel(), (base + 2).ravel()


def open_loop(Y: np.ndarray, contacts: Sequence[ContactPoint], f_hz) -> np.ndarray:
    """Q(i w) = H1 G + H2 from the wheel-plus-rail mobility ``Y`` (n_f, 4C, 4C) between the contact
    DOFs in solver order (contact-major, directions 1, 2, 3, 6); the contact springs are added
    here. Returns shape (n_f, 3C, 3C).

    Parameters
    ----------
    Y : numpy.ndarray
        Wheel-plus-rail mobility (n_f, 4C, 4C), m/(s N).
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).
    f_hz : array_like
        Frequencies, Hz.

    Returns
    -------
    numpy.ndarray
        Q (n_f, 3C, 3C), dimensionless.
    """
    C = len(contacts)
    t, n = _contact_indices(C)
    w = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
    Y = np.array(Y, dtype=complex)
    for c, contact in enumerate(contacts):
        Y[:, 4 * c + 2, 4 * c + 2] += 1j * w / contact.k_hertz_n_per_m
    Ytt, Ytn, Ynt, Ynn = Y[:, t][:, :, t], Y[:, t][:, :, n], Y[:, n][:, :, t], Y[:, n][:, :, n]
    X = np.linalg.solve(Ynn, Ynt)  # Y_nn^-1 Y_nt, (n_f, C, 3C)
    G = Ytt - Ytn @ X
    H1 = np.zeros((3 * C, 3 * C))
    R = np.zeros((3 * C, C))
    for c, contact in enumerate(contacts):
        H1[3 * c : 3 * c + 3, 3 * c : 3 * c + 3] = (
            contact.normal_load_n / contact.speed_m_s * np.asarray(contact.dmu_dgamma)
        )
        R[3 * c : 3 * c + 3, c] = contact.r
    return H1[None] @ G - R[None] @ X


@dataclass(frozen=True)
class NyquistResult:
    """Result of :func:`nyquist`.

    Attributes
    ----------
    f_hz : numpy.ndarray
        The frequency grid, Hz.
    loci : numpy.ndarray
        Eigenloci (n_f, 3C), dimensionless.
    crossings : list of Crossing
        Every crossing.
    n_unstable_roots : int
        The unstable-root count from det(I - Q) over the band.
    contacts : tuple of ContactPoint
        The contacts.
    """

    f_hz: np.ndarray
    loci: np.ndarray
    crossings: list[Crossing]
    n_unstable_roots: int
    contacts: tuple[ContactPoint, ...]

    @property
    def unstable(self) -> list[Crossing]:
        """Crossings with loop gain above one."""
        return [c for c in self.crossings if c.unstable]

    def to_dict(self) -> dict:
        """Plain values for JSON."""
        return {
            "unstable": [
                {
                    "f_hz": c.f_hz,
                    "loop_gain": c.loop_gain,
                    "locus": c.locus,
                    "responsible_modes": [m.label for m in c.responsible],
                    "responsible_basis_modes": [m.basis_index for m in c.responsible],
                }
                for c in self.unstable
            ],
            "n_unstable_roots": self.n_unstable_roots,
            "n_crossings": len(self.crossings),
            "band_hz": [float(self.f_hz[0]), float(self.f_hz[-1])],
            "contacts": [c.name for c in self.contacts],
        }


def modal_frequencies_hz(model: ModalModel) -> tuple[np.ndarray, np.ndarray]:
    """Approximate natural frequency (Hz) and damping ratio of each coordinate from the
    diagonals.

    Parameters
    ----------
    model : ModalModel
        A model (1/s^2, 1/s).

    Returns
    -------
    tuple of numpy.ndarray
        Frequencies (Hz) and damping ratios (dimensionless).
    """
    k = np.clip(np.diag(model.stiffness), 0.0, None)
    wn = np.sqrt(k)
    return wn / (2 * np.pi), np.diag(model.damping) / (2 * np.maximum(wn, 1e-12))


def _loop(wheel, rail, contacts, f):
    names = contact_outputs(contacts)
    Y = mobility_at(wheel, f, names)
    if rail is not None:
        Y = Y + mobility_at(rail, f, names)
    return open_loop(Y, contacts, f)


def nyquist(
    wheel,
    rail,
    contacts: Sequence[ContactPoint],
    f_min_hz: float,
    f_max_hz: float,
    *,
    n_base: int = 2000,
) -> NyquistResult:
    """Eigenloci, crossings and unstable-root count of the squeal loop between ``f_min_hz`` and
    ``f_max_hz``; ``wheel`` and ``rail`` are mobility sources (``rail=None``: rigid rail).

    The grid is refined round the wheel's poles (rolling doublets included) when the wheel is
    a ModalModel.

    Parameters
    ----------
    wheel : ModalModel or mobility source
        The wheel (m/(s N)).
    rail : mobility source or None
        The rail; None for a rigid rail.
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).
    f_min_hz, f_max_hz : float
        The band, Hz.
    n_base : int
        Log-spaced points of the grid.

    Returns
    -------
    NyquistResult
        Loci, crossings (Hz) and the unstable-root count.
    """
    contacts = tuple(contacts)
    if isinstance(wheel, ModalModel):
        wheel = in_contact_frames(wheel, contacts, "wheel")
    if isinstance(rail, ModalModel):
        rail = in_contact_frames(rail, contacts, "rail")
    poles, zetas = (), ()
    if isinstance(wheel, ModalModel):
        s = np.linalg.eigvals(first_order_matrix(wheel.damping, wheel.stiffness))
        s = s[s.imag > 0]
        poles, zetas = np.abs(s.imag) / (2 * np.pi), np.maximum(-s.real / np.abs(s), 1e-6)
    f = frequency_grid(f_min_hz, f_max_hz, poles, zetas, n_base=n_base)
    Q = _loop(wheel, rail, contacts, f)
    loci = eigenloci(Q)
    det = np.linalg.det(np.eye(Q.shape[1])[None] - Q)
    return NyquistResult(
        f_hz=f,
        loci=loci,
        crossings=crossings(loci, f),
        n_unstable_roots=encirclements(det),
        contacts=contacts,
    )


def responsible_modes(
    result: NyquistResult, wheel: ModalModel, rail, window: float = 0.3, tolerance: float = 0.03
) -> NyquistResult:
    """For each unstable crossing, the wheel modes whose removal removes it (the test of the
    literature): candidates are modes within +-``window`` (relative) of the crossing frequency;
    a mode is responsible when no unstable crossing stays within +-``tolerance`` of it.

    Parameters
    ----------
    result : NyquistResult
        A Nyquist result.
    wheel : ModalModel
        The wheel's modal model (1/s^2, 1/s, kg^-1/2).
    rail : mobility source or None
        The rail.
    window : float
        Relative frequency window of candidate modes, dimensionless.
    tolerance : float
        Relative distance within which a crossing stays, dimensionless.

    Returns
    -------
    NyquistResult
        The result with ``responsible`` filled in.
    """
    contacts = result.contacts
    fw, _ = modal_frequencies_hz(wheel)
    groups = wheel.mode_groups()

    def responsible(c: Crossing) -> tuple[ModeId, ...]:
        found = []
        for mode, cols in groups.items():
            if not np.any(np.abs(fw[cols] / c.f_hz - 1.0) < window):
                continue
            local = nyquist(
                wheel.without(cols),
                rail,
                contacts,
                c.f_hz * (1 - 2 * tolerance),
                c.f_hz * (1 + 2 * tolerance),
                n_base=400,
            )
            if not any(abs(x.f_hz / c.f_hz - 1) < tolerance for x in local.unstable):
                found.append(mode)
        return tuple(found)

    marked = [replace(c, responsible=responsible(c)) if c.unstable else c for c in result.crossings]
    return replace(result, crossings=marked)
