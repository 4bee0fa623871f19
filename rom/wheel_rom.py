"""Wheel reduced-order model from a femodal modal basis (docs/theory/roms.md#wheel-rom).

Modes are kept by band and by participation at the contact points; each n >= 1 pair gives two
coordinates, the standing waves seen from the contact point with shapes psi_I and psi_II. For a
rolling wheel (contact point travelling round the wheel at Omega) the pair's coordinates ``w = p_I -
i p_II`` obey ``(d/dt - i n Omega)^2 w + 2 zeta w_n (d/dt - i n Omega) w + w_n^2 w = Q``, i.e. a
real 2-DOF system with gyroscopic ``2 n Omega J`` and circulatory ``2 zeta w_n n Omega J`` terms (J
= [[0, 1], [-1, 0]]); its mobility is exactly that of docs/theory/mobility.md#rolling and its poles
the doublets f -+ n Omega / 2 pi. Truncated modes and the basis's residual flexibility become
pseudo-modes above the band whose static flexibility equals the residual, so the ROM stays a proper
state-space model.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
from scipy.linalg import block_diag

from femodal.basis.boundary import CHORD_SHARE, boundary_psi
from femodal.basis.mobility import contact_frame, direction_indices, rotation_rate, wave_shapes
from femodal.basis.modal import ModalBasis
from femodal.errors import InputError
from femodal.fe.contact_point import Side
from femodal.frames import Direction
from femodal.wheel.design import TREAD_SIMPLIFY_M

from .contact.point import ContactOutput, output_names
from .statespace import ContactFrame, ModalModel, ModeId

__all__ = ["ContactGeometry", "WheelROM", "wheel_rom", "NOMINAL"]

_J = np.array([[0.0, 1.0], [-1.0, 0.0]])


@dataclass(frozen=True, kw_only=True)
class ContactGeometry:
    """Where a wheel is observed.

    Attributes
    ----------
    name : str
        Output prefix: outputs are ``name.d``.
    offset_m : tuple of 3 float
        Offset (l1, l2, l3) from the nominal contact point in the nominal contact frame, m.
    contact_angle_deg : float
        Contact angle, degrees (docs/theory/mobility.md#contact-point).
    point_rz : tuple of 2 float or None
        With a point (r, z) of the section's boundary (m), the shapes there
        (:func:`femodal.basis.boundary.boundary_psi`), the offset then from that point.
    """

    name: str = "tread"
    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    contact_angle_deg: float = 0.0
    point_rz: tuple[float, float] | None = None


NOMINAL = (ContactGeometry(),)


@dataclass(frozen=True, kw_only=True)
class WheelROM:
    """A wheel ROM: the modal model plus where it came from.

    Attributes
    ----------
    model
        The :class:`~rom.statespace.ModalModel` (outputs ``name.d`` per contact and direction).
    basis_modes
        Index into the basis of each kept mode (a pair counts once).
    residual_flexibility
        Static flexibility carried by the pseudo-modes, shape (n_outputs, n_outputs), m/N.
    n_pseudo
        Number of pseudo-modes (the last coordinates of ``model``).
    speed_m_s, side
        Rolling speed (m/s) and wheel side the model was built for.
    """

    model: ModalModel
    basis_modes: tuple[int, ...]
    residual_flexibility: np.ndarray
    n_pseudo: int
    speed_m_s: float
    side: str


def _pair_blocks(wn: float, zeta: float, nOmega: float) -> tuple[np.ndarray, np.ndarray]:
    K = (wn**2 - nOmega**2) * np.eye(2) + 2 * zeta * wn * nOmega * _J
    C = 2 * zeta * wn * np.eye(2) + 2 * nOmega * _J
    return K, C


def _member_shapes(
    basis: ModalBasis, contacts: Sequence[ContactGeometry], side: Side, idx: np.ndarray
) -> np.ndarray:
    """Shapes of the type-I and type-II members, shape (n_modes, 2, n_outputs), mass-normalised."""
    a = np.concatenate(
        [
            wave_shapes(basis, side, c.offset_m, c.contact_angle_deg, psi=point_shapes(basis, c))[
                :, idx
            ]
            for c in contacts
        ],
        axis=1,
    )
    a = a / np.sqrt(basis.modal_mass_kg)[:, None]
    single = basis.n == 0
    members = np.stack([a.real, a.imag], axis=1)
    members[single, 0] = a[single].real + a[single].imag  # n = 0 modes carry one type only
    members[single, 1] = 0.0
    return members


def point_shapes(basis: ModalBasis, contact) -> np.ndarray | None:
    """Cylindrical shapes at the contact's own boundary point, or None (the basis's contact
    node).

    Parameters
    ----------
    basis : ModalBasis
        The basis (kg^-1/2).
    contact : ContactPoint
        The contact, with its point (r, z) in m where given.

    Returns
    -------
    numpy.ndarray or None
        (n_modes, 6), kg^-1/2 (rotations kg^-1/2 m^-1).
    """
    point = getattr(contact, "point_rz", None)
    if point is None:
        return None
    # the wheel's tread is simplified to TREAD_SIMPLIFY_M before meshing, and meshed with straight
    # edges
    try:
        return boundary_psi(
            basis, point, tolerance_m=1.25 * TREAD_SIMPLIFY_M, chord_share=CHORD_SHARE
        )
    except InputError as exc:
        name = getattr(contact, "name", "")
        raise InputError(f"[[contacts]] {name} point_rz: {exc}") from None


def residual_offset(basis: ModalBasis, contact, side: Side) -> tuple[float, float, float]:
    """Offset (l1, l2, l3) of the contact from the basis's contact node, nominal contact frame, m:
    the residual flexibility (known at that node) is carried rigidly to a boundary point.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m).
    contact : ContactPoint
        The contact.
    side : {"right", "left"}
        The wheel.

    Returns
    -------
    tuple of 3 float
        (l1, l2, l3), m.
    """
    l1, l2, l3 = contact.offset_m
    point = getattr(contact, "point_rz", None)
    if point is None:
        return (l1, l2, l3)
    dr, dz = np.asarray(point, dtype=float) - basis.contact_point
    # u2 = u_z on the right wheel, -u_z on the left; u3 = u_r
    sign = 1.0 if side == "right" else -1.0
    return (l1, l2 + sign * dz, l3 + dr)


def _participation(members: np.ndarray, basis: ModalBasis, translational: np.ndarray) -> np.ndarray:
    """Peak point-mobility magnitude of each mode over the translational outputs, s/kg."""
    wn = 2 * np.pi * np.maximum(basis.f_hz, 1e-9)
    zeta = np.maximum(basis.damping_ratio, 1e-6)
    peak = (members[:, :, translational] ** 2).sum(axis=1).max(axis=1)
    return peak / (2 * zeta * wn)


def _selection(basis, members, outputs, f_min_hz, f_max, min_participation):
    """The modes kept (band and participation) and the truncated ones (residual), as masks."""
    translational = np.array(
        [i for i, o in enumerate(outputs) if ContactOutput.parse(o).direction <= Direction.NORMAL]
    )
    rigid = np.array(basis.family) == "rigid"
    band = (basis.f_hz >= f_min_hz) & (basis.f_hz <= f_max) & ~rigid
    part = (
        _participation(members, basis, translational)
        if len(translational)
        else np.ones(basis.n_modes)
    )
    keep = band & (part >= min_participation * (part[band].max() if np.any(band) else 0.0))
    if not np.any(keep):
        raise InputError(
            f"no wheel mode between {f_min_hz:g} and {f_max:g} Hz passes the selection (the basis "
            f"has {int(band.sum())} in the band); widen the band or lower min_participation."
        )
    return keep, ~keep & (basis.f_hz > f_min_hz) & ~rigid


def _mode_blocks(basis, members, keep, Omega):
    """Per kept mode its stiffness and damping block, output shapes and ids: one coordinate for
    n = 0, the pair's two rotating-frame coordinates for n >= 1 (gyroscopic at rate Omega)."""
    Ks, Cs, cols, labels = [], [], [], []
    for i in np.flatnonzero(keep):
        wn, zeta = 2 * np.pi * basis.f_hz[i], basis.damping_ratio[i]
        if basis.n[i] == 0:
            Ks.append(np.array([[wn**2]]))
            Cs.append(np.array([[2 * zeta * wn]]))
            cols.append(members[i, :1].T)
            labels.append(ModeId(basis.label[i], int(i)))
        else:
            K, C = _pair_blocks(wn, zeta, basis.n[i] * Omega)
            Ks.append(K)
            Cs.append(C)
            cols.append(members[i].T)
            labels += [ModeId(basis.label[i], int(i), "I"), ModeId(basis.label[i], int(i), "II")]
    return [Ks, Cs, cols, labels]


def _residual_flexibility(basis, members, truncated, contacts, side, idx) -> np.ndarray:
    """Static flexibility at the outputs of the truncated modes and of the basis's residual, m/N."""
    R = np.zeros((members.shape[2], members.shape[2]))
    for i in np.flatnonzero(truncated):
        R += members[i].T @ members[i] / (2 * np.pi * basis.f_hz[i]) ** 2
    if basis.residual_flexibility is not None:
        T = np.vstack(
            [
                contact_frame(side, residual_offset(basis, c, side), c.contact_angle_deg)[idx]
                for c in contacts
            ]
        )
        R += T @ basis.residual_flexibility @ T.T
    return 0.5 * (R + R.T)


def _pseudo_modes(R: np.ndarray, wr: float, zeta: float):
    """Pseudo-modes at ``wr`` (rad/s) whose static flexibility is ``R``: one per significant
    eigenvalue."""
    lam, V = np.linalg.eigh(R)
    significant = lam > 1e-9 * max(lam.max(), 0.0) if lam.size else np.zeros(0, bool)
    blocks = [[], [], [], []]
    for n, k in enumerate(np.flatnonzero(significant)):
        blocks[0].append(np.array([[wr**2]]))
        blocks[1].append(np.array([[2 * zeta * wr]]))
        blocks[2].append((V[:, k] * np.sqrt(lam[k]) * wr)[:, None])
        blocks[3].append(ModeId(f"residual {n + 1}"))
    return blocks


def wheel_rom(
    basis: ModalBasis,
    *,
    f_min_hz: float = 0.0,
    f_max_hz: float | None = None,
    contacts: Sequence[ContactGeometry] = NOMINAL,
    directions: Sequence[int] = (1, 2, 3, 6),
    side: Side = "right",
    speed_m_s: float = 0.0,
    min_participation: float = 0.0,
    residual: bool = True,
    residual_hz: float | None = None,
    pseudo_damping_ratio: float = 0.05,
) -> WheelROM:
    """Build a wheel ROM from a modal basis.

    Parameters
    ----------
    basis
        The wheel's modal basis.
    f_min_hz, f_max_hz
        Band of kept modes, Hz (``f_max_hz`` defaults to the basis's limit). Rigid modes below
        ``f_min_hz`` are dropped (their inertance is not represented).
    contacts
        Contact points (offsets in metres, angles in degrees); outputs are named ``name.d``.
    directions
        Contact directions of each contact's outputs (1, 2, 3 translations, 6 spin).
    side, speed_m_s
        Wheel side and rolling speed (m/s); a rolling wheel's pairs split into doublets.
    min_participation
        Keep a mode only if its peak point mobility at the contact outputs is at least this
        fraction of the largest in the band; the others go into the residual.
    residual
        Represent truncated modes and the basis's residual flexibility by pseudo-modes.
    residual_hz
        Frequency of the pseudo-modes, Hz; default 4 times ``f_max_hz`` (their dynamic
        amplification at ``f_max_hz`` is then 1/(1 - 1/16), 6 %).
    pseudo_damping_ratio
        Damping ratio of the pseudo-modes.

    Returns
    -------
    WheelROM
        The modal model (forces in N in, velocities in m/s out) and its fit notes.
    """
    idx = direction_indices(directions)
    f_max = float(basis.f_max_hz if f_max_hz is None else f_max_hz)
    if f_max <= f_min_hz:
        raise InputError(f"f_max_hz = {f_max} must exceed f_min_hz = {f_min_hz} (Hz).")
    if len({c.name for c in contacts}) != len(contacts):
        raise InputError("contact names must be distinct; they prefix the ROM's outputs.")
    members = _member_shapes(basis, contacts, side, idx)
    outputs = tuple(o for c in contacts for o in output_names(c.name, directions))
    keep, truncated = _selection(basis, members, outputs, f_min_hz, f_max, min_participation)
    blocks = _mode_blocks(
        basis, members, keep, rotation_rate(speed_m_s, basis.nominal_radius_m, side)
    )
    R, n_pseudo = np.zeros((len(outputs), len(outputs))), 0
    if residual:
        R = _residual_flexibility(basis, members, truncated, contacts, side, idx)
        wr = 2 * np.pi * (residual_hz if residual_hz is not None else 4.0 * f_max)
        pseudo = _pseudo_modes(R, wr, pseudo_damping_ratio)
        blocks, n_pseudo = [b + p for b, p in zip(blocks, pseudo)], len(pseudo[0])
    Ks, Cs, cols, labels = blocks
    model = ModalModel(
        stiffness=block_diag(*Ks),
        damping=block_diag(*Cs),
        shapes=np.hstack(cols),
        outputs=outputs,
        modes=tuple(labels),
        frames=tuple(ContactFrame.of(c) for c in contacts),
    )
    return WheelROM(
        model=model,
        basis_modes=tuple(int(i) for i in np.flatnonzero(keep)),
        residual_flexibility=R,
        n_pseudo=n_pseudo,
        speed_m_s=float(speed_m_s),
        side=side,
    )
