"""Flexible bodies of a wheel for multibody and FE codes: the Craig-Bampton body of a clamped
basis with the hub bore as a rigid interface to one 6-DOF master node at the wheel centre.

Coordinates: the master node's (X, Y, Z, RX, RY, RZ) (m, rad; Z along the axle, master point on the
axle at ``z_master_m``) followed by the modal coordinates of the fixed-interface (clamped) modes,
one per 3D mode member (S and A for n >= 1). With a single rigid interface the six static constraint
modes of the Craig-Bampton basis are the wheel's rigid-body motions, and they belong to harmonics 0
(Z: U = (0, 0, 1); RZ: U = (0, r, 0)) and 1 (X on the S member and Y on the A member: U = (1, -1,
0); RY on S: U = (dz, -dz, -r); RX on A: U = (-dz, dz, r), dz = z - z_master): they are exact on the
section, nothing is computed in 3D. Hence

    K = [[0, 0], [0, diag(w_k^2)]],   M = [[M_bb, M_bq], [M_qb, I]],

with M_bb the rigid-body mass matrix about the master point (mass, static moments, inertia) and
M_qb = Phi^T M Psi the modal coupling (participation) of the clamped modes; only n = 0 and n = 1
modes couple. Every product is w_n U^T M_s V with the section mass matrix M_s per radian and the
harmonic weight w_n (2 pi for n = 0, pi for n = 1), assembled here from the basis's own mesh and
element densities (:func:`section_mass_matrix`), independently of the solver's operators.

Damping: modal, zeta_k of the basis on the modal coordinates, none on the master DOFs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

from femodal.basis.modal import ModalBasis
from femodal.basis.revolve import member_list
from femodal.deprecation import moved_names
from femodal.errors import InputError
from femodal.wheelset.journals import MASTER_DOFS, master_patterns

from .section_mass import _weight, section_inertia, section_mass_matrix

__all__ = [
    "MASTER_DOFS",
    "CraigBamptonBody",
    "craig_bampton",
    "require_hub_interface",
    "section_mass_matrix",
    "rigid_patterns",
    "section_inertia",
    "journal_body",
    "rigid_map",
    "require_journal_interface",
]


def rigid_patterns(nodes: np.ndarray, z_master_m: float) -> dict[str, tuple[int, str, np.ndarray]]:
    """Per master DOF: (harmonic, member, stacked section amplitude (3 n_nodes,)) of its rigid
    motion (:func:`femodal.wheelset.journals.master_patterns`, the same patterns as a wheelset's
    journal
    masters).

    Parameters
    ----------
    nodes : numpy.ndarray
        Section nodes (n_nodes, 2), (r, z) in m.
    z_master_m : float
        The master point's z, m.

    Returns
    -------
    dict of str to tuple
        Master DOF -> (harmonic, member, amplitudes in m per m or per rad).
    """
    return master_patterns(nodes, z_master_m)


@dataclass(frozen=True, kw_only=True)
class CraigBamptonBody:
    """A wheel as a Craig-Bampton flexible body (module docstring).

    Attributes
    ----------
    mass_matrix, stiffness_matrix, damping_matrix
        Reduced matrices, shape (6 + n_modes, 6 + n_modes): kg, kg m, kg m^2 on the master block,
        kg^1/2 (m) couplings, 1 on the modal block; N/m and 1/s^2; N s/m and 1/s.
    f_hz, damping_ratio
        Fixed-interface frequencies (Hz) and damping ratios of the modal coordinates.
    modes
        (label, member) of each modal coordinate.
    master_point_m
        The master node (0, 0, z) in metres, on the axle in the hub's mid-plane.
    mass_kg, centre_of_mass_m, inertia_kg_m2
        Rigid-body invariants from the reduced mass matrix: mass, centre of mass (3,) and inertia
        tensor about the centre of mass (3, 3).
    master_names, master_points_m
        The interfaces (``("hub",)``, or ``("journal_right", "journal_left")`` of a wheelset) and
        their master points, shape (n_masters, 3), m; the coordinates start with six per master
        in this order.
    """

    mass_matrix: np.ndarray
    stiffness_matrix: np.ndarray
    damping_matrix: np.ndarray
    f_hz: np.ndarray
    damping_ratio: np.ndarray
    modes: tuple[tuple[str, str], ...]
    master_point_m: np.ndarray
    mass_kg: float
    centre_of_mass_m: np.ndarray
    inertia_kg_m2: np.ndarray
    master_names: tuple[str, ...] = ("hub",)
    master_points_m: np.ndarray | None = None

    @property
    def n_modes(self) -> int:
        """Number of fixed-interface modal coordinates."""
        return len(self.f_hz)

    @property
    def n_boundary(self) -> int:
        """Number of master coordinates (six per master)."""
        return 6 * len(self.master_names)

    @property
    def points(self) -> np.ndarray:
        """Master points, shape (n_masters, 3), m."""
        if self.master_points_m is None:
            return np.atleast_2d(self.master_point_m)
        return np.asarray(self.master_points_m)

    @property
    def coupling(self) -> np.ndarray:
        """Modal participation of the master motions M_qb, shape (n_modes, 6 n_masters): the
        translational and rotational coupling terms of the floating-frame formulation."""
        return self.mass_matrix[self.n_boundary :, : self.n_boundary]

    def frequencies_hz(self, master: str = "free") -> np.ndarray:
        """Natural frequencies of the reduced body with the master nodes ``"free"`` (six rigid-body
        zeros first) or ``"fixed"`` (the fixed-interface frequencies)."""
        b = self.n_boundary
        if master == "fixed":
            K, M = self.stiffness_matrix[b:, b:], self.mass_matrix[b:, b:]
        elif master == "free":
            K, M = self.stiffness_matrix, self.mass_matrix
        else:
            raise InputError(f"master = {master!r} must be 'free' or 'fixed'.")
        w2 = eigh(K, M, eigvals_only=True)
        return np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)


def _rigid_invariants(rigid_mass: np.ndarray, zm: float) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, centre of mass and inertia about it from the 6 x 6 rigid-body mass matrix about
    the point (0, 0, zm) on the axis."""
    mass = rigid_mass[0, 0]
    # the X-RY static moment is m (z_G - z_master)
    com = np.array([0.0, 0.0, zm + rigid_mass[0, 4] / mass])
    d = com - np.array([0.0, 0.0, zm])
    # parallel axes, to the centre of mass
    inertia = rigid_mass[3:, 3:] - mass * (d @ d * np.eye(3) - np.outer(d, d))
    return float(mass), com, inertia


def require_hub_interface(basis: ModalBasis) -> None:
    """An InputError unless the basis is clamped at a hub bore, the interface of its flexible
    bodies.

    Parameters
    ----------
    basis : ModalBasis
        The basis (SI).
    """
    if (
        basis.boundary != "clamped"
        or basis.interface_nodes is None
        or len(basis.interface_nodes) == 0
    ):
        raise InputError(
            "--interface hub needs a basis clamped at its hub bore (femodal wheel with [solve] "
            "boundary = "
            "'clamped'); this basis is free or has no hub bore."
        )


def craig_bampton(
    basis: ModalBasis, *, f_max_hz: float | None = None, z_master_m: float | None = None
) -> CraigBamptonBody:
    """The Craig-Bampton body of a clamped basis (hub bore = the interface), modes up to
    ``f_max_hz``
    (default all). ``z_master_m`` defaults to the middle of the hub bore.

    Parameters
    ----------
    basis : ModalBasis
        A basis clamped at its hub bore (Hz, kg^-1/2).
    f_max_hz : float, optional
        Fixed-interface modes up to this frequency, Hz.
    z_master_m : float, optional
        The master point's z, m.

    Returns
    -------
    CraigBamptonBody
        Mass (kg), stiffness (N/m) and damping (N s/m) matrices on the master's six DOFs and the
        modal coordinates.
    """
    require_hub_interface(basis)
    nodes = basis.nodes
    zm = (
        float(np.mean(nodes[basis.interface_nodes, 1])) if z_master_m is None else float(z_master_m)
    )
    M = section_mass_matrix(basis)
    patterns = rigid_patterns(nodes, zm)
    members = member_list(basis, f_max_hz)
    Mbb = np.zeros((6, 6))
    for a, da in enumerate(MASTER_DOFS):
        for b, db in enumerate(MASTER_DOFS):
            (na, ma, ua), (nb, mb, ub) = patterns[da], patterns[db]
            if (na, ma) == (nb, mb):
                Mbb[a, b] = _weight(na) * ua @ (M @ ub)
    Mqb = np.zeros((len(members), 6))
    for k, (i, member) in enumerate(members):
        n = int(basis.n[i])
        U = basis.shapes[i].T.ravel()
        MU = M @ U
        for b, d in enumerate(MASTER_DOFS):
            nb, mb, ub = patterns[d]
            if nb == n and (mb == member or n == 0):
                Mqb[k, b] = _weight(n) * ub @ MU
    f = np.array([basis.f_hz[i] for i, _ in members])
    zeta = np.array([basis.damping_ratio[i] for i, _ in members])
    w = 2 * np.pi * f
    n_all = 6 + len(members)
    Mr = np.eye(n_all)
    Mr[:6, :6], Mr[6:, :6], Mr[:6, 6:] = Mbb, Mqb, Mqb.T
    Kr, Cr = np.zeros((n_all, n_all)), np.zeros((n_all, n_all))
    Kr[6:, 6:], Cr[6:, 6:] = np.diag(w**2), np.diag(2 * zeta * w)
    mass, com, inertia = _rigid_invariants(Mbb, zm)
    return CraigBamptonBody(
        mass_matrix=Mr,
        stiffness_matrix=Kr,
        damping_matrix=Cr,
        f_hz=f,
        damping_ratio=zeta,
        modes=tuple((basis.label[i], m) for i, m in members),
        master_point_m=np.array([0.0, 0.0, zm]),
        mass_kg=float(mass),
        centre_of_mass_m=com,
        inertia_kg_m2=inertia,
    )


def require_journal_interface(basis: ModalBasis) -> None:
    """An InputError unless the basis carries a wheelset's journal interface.

    Parameters
    ----------
    basis : ModalBasis
        The basis (SI).
    """
    if basis.journals is None:
        raise InputError(
            "--interface journals needs a wheelset basis with its journals (femodal wheelset "
            "writes one); this basis has none: use --interface hub for a wheel clamped at its bore."
        )


def rigid_map(points: np.ndarray) -> np.ndarray:
    """Every master's DOFs for a rigid motion of the body about the first master (translations
    pick up the rotation times the lever, here along Z only).

    Parameters
    ----------
    points : numpy.ndarray
        The master points (n_masters, 3), m.

    Returns
    -------
    numpy.ndarray
        (6 n_masters, 6): master (X, Y, Z, RX, RY, RZ) per body (X, Y, Z, RX, RY, RZ); m/m and
        m/rad.
    """
    R = []
    for p in points:
        dz = float(p[2] - points[0][2])
        block = np.eye(6)
        block[0, 4], block[1, 3] = dz, -dz  # X += RY dz, Y -= RX dz
        R.append(block)
    return np.vstack(R)


def journal_body(basis: ModalBasis, *, f_max_hz: float | None = None) -> CraigBamptonBody:
    """The Craig-Bampton body of a wheelset with both journals as 6-DOF masters.

    Parameters
    ----------
    basis : ModalBasis
        A wheelset basis with its journal interface (:mod:`femodal.wheelset.journals`).
    f_max_hz : float, optional
        Keep the fixed-interface modes up to this frequency, Hz; default all.

    Returns
    -------
    CraigBamptonBody
        Coordinates: (X, Y, Z, RX, RY, RZ) of the right, then the left journal's master (the
        bearing centres, Z along the axle), then the fixed-interface modes. The constraint modes
        are elastic: K_bb is the wheelset's stiffness between its bearings, singular only in
        the six rigid-body motions.
    """
    require_journal_interface(basis)
    j = basis.journals
    keep = np.ones(len(j.f_hz), bool) if f_max_hz is None else j.f_hz <= f_max_hz
    zeta = np.interp(j.f_hz[keep], basis.f_hz, basis.damping_ratio) if basis.n_modes else []
    nb, nq = j.n_boundary, int(keep.sum())
    w = 2 * np.pi * j.f_hz[keep]
    M, K, C = (np.zeros((nb + nq, nb + nq)) for _ in range(3))
    M[:nb, :nb], K[:nb, :nb] = j.boundary_mass, j.boundary_stiffness
    M[nb:, :nb] = j.coupling[keep]
    M[:nb, nb:] = j.coupling[keep].T
    M[nb:, nb:] = np.eye(nq)
    K[nb:, nb:] = np.diag(w**2)
    C[nb:, nb:] = np.diag(2 * np.asarray(zeta) * w)
    points = np.asarray(j.master_points_m, dtype=float)
    R = rigid_map(points)
    mass, com, inertia = _rigid_invariants(R.T @ j.boundary_mass @ R, float(points[0][2]))
    counts: dict[int, int] = {}
    modes = []
    for n, member in zip(j.n[keep], np.asarray(j.member)[keep]):
        if member == "S":
            counts[int(n)] = counts.get(int(n), 0) + 1
        modes.append((f"n={int(n)} #{counts[int(n)]}", str(member)))
    return CraigBamptonBody(
        mass_matrix=M,
        stiffness_matrix=K,
        damping_matrix=C,
        f_hz=j.f_hz[keep],
        damping_ratio=np.asarray(zeta, dtype=float),
        modes=tuple(modes),
        master_point_m=points[0],
        mass_kg=mass,
        centre_of_mass_m=com,
        inertia_kg_m2=inertia,
        master_names=tuple(j.master_names),
        master_points_m=points,
    )


# write_op4 moved to femodal.rom.exchange.op4 (which imports this module): served by name, warns
_OP4 = moved_names(__name__, ("write_op4",), "femodal.rom.exchange.op4")
# the free-interface form moved to femodal.rom.free_interface (which imports this module)
_FREE = moved_names(
    __name__, ("FreeInterfaceBody", "free_interface_body"), "femodal.rom.free_interface"
)


def __getattr__(name: str):
    try:
        return _OP4(name)
    except AttributeError:
        return _FREE(name)
