"""A wheel basis as an EXUDYN flexible body (floating frame of reference, reduced order).

The basis's fixed-interface (clamped) modes are expanded onto the revolved 18-node wedge ring
(:func:`femodal.basis.revolve.revolved_wedge18`, its node numbering: section node j at angle row
rho is
node rho * n_nodes + j) with the 3D mass matrix assembled on that ring (:mod:`femodal.fe.wedge`,
Lobatto rule in the angle, so that the expanded modes stay mass-orthogonal). The body carries
its outer surface (linear triangles, for EXUDYN's drawing) and EXUDYN's floating-frame invariants:
mass, centre of mass, inertia and the modal coupling terms.
The reduced stiffness is diagonal, omega_k^2 times the modal mass on the 3D mesh, so that the body
clamped at its frame has the basis's frequencies. The frame sits at the origin of the section
coordinates on the axle, with Z along the axle; the modes are clamped at the hub bore, so the frame
is the hub.

Two ways in:

- :func:`write_exudyn_body` streams: one angle row of the expanded modes at a time goes into the
  file (``ObjectFFRFreducedOrderInterface.LoadFromFile`` reads it), and every invariant is a block
  of one Gram matrix accumulated row by row; memory stays near one row plus the mass matrix.
- :func:`exudyn_body` hands the whole ring to EXUDYN's own FEM interface, which computes the same
  invariants from dense matrices (three times the mode basis): for small bodies, and as the
  independent check of the streamed file.

No stiffness matrix of the 3D mesh is assembled: EXUDYN only uses Phi^T K Phi, which the modes give.
"""

from __future__ import annotations

import dataclasses
import os
import tempfile
import zipfile
from pathlib import Path

import numpy as np
import scipy.sparse as sp

from femodal.basis.modal import ModalBasis
from femodal.basis.revolve import (
    default_angles,
    member_displacements,
    member_list,
    min_angles,
    revolved_wedge18,
    ring_angles,
    ring_surface,
)
from femodal.errors import InputError
from femodal.fe.wedge import wedge_mass_matrix
from femodal.wheelset.journals import MASTER_DOFS

from ..craig_bampton import require_hub_interface, require_journal_interface
from .exudyn_check import system_frequencies

__all__ = [
    "exudyn_body",
    "write_exudyn_body",
    "journal_modes",
    "system_frequencies",
    "skew_matrix",
    "RIGID_BODY_NODE",
]

RIGID_BODY_NODE = "NodeType.RotationRxyz"
"""The body's rigid-body node: three Cardan angles (six rigid coordinates)."""
# EXUDYN's default: reduced-mass entries below this times the largest are set to zero
_ROUND = 1e-13


def skew_matrix(v: np.ndarray) -> np.ndarray:
    """EXUDYN's ``ComputeSkewMatrix``, vectorised: for a vector of n points (3 n,) the (3 n, 3)
    stack
    of their cross-product matrices; for a matrix (3 n, m) the (3 n, 3 m) one, column by column.

    Parameters
    ----------
    v : numpy.ndarray
        (3 n,) stacked vectors, or (3 n, m), m.

    Returns
    -------
    numpy.ndarray
        (3 n, 3) or (3 n, 3 m) cross-product matrices, m.
    """
    v = np.asarray(v, dtype=float)
    single = v.ndim == 1
    V = v.reshape(-1, 3, 1) if single else v.reshape(-1, 3, v.shape[1])  # (n, 3, m)
    x, y, z = V[:, 0], V[:, 1], V[:, 2]
    zero = np.zeros_like(x)
    S = np.stack(
        [np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)], 1
    )  # (n, 3, m, 3)
    return S.reshape(-1, 3) if single else S.reshape(V.shape[0] * 3, -1)


def _ring(basis: ModalBasis, n_theta: int | None, f_max_hz: float | None):
    """Checked inputs and the ring: (n_theta, members, points, scalar 3D mass matrix)."""
    n_theta = default_angles(basis.n_max) if n_theta is None else int(n_theta)
    if n_theta < min_angles(basis.n_max):
        raise InputError(
            f"--n-theta {n_theta}: the basis has harmonics up to n = {basis.n_max}; give at least "
            f"{min_angles(basis.n_max)} angles."
        )
    members = member_list(basis, f_max_hz)
    if not members:
        raise InputError(f"--f-max {f_max_hz}: no fixed-interface mode at or below it; raise it.")
    points, cells = revolved_wedge18(basis.nodes, basis.triangles, n_theta)
    scalar, _ = wedge_mass_matrix(
        points, cells, np.tile(basis.element_properties[:, 2], n_theta), rule="lobatto"
    )
    return n_theta, members, points, scalar


def _omega(basis: ModalBasis, members) -> np.ndarray:
    return 2 * np.pi * np.array([basis.f_hz[i] for i, _ in members])


def exudyn_body(basis: ModalBasis, n_theta: int | None = None, f_max_hz: float | None = None):
    """EXUDYN's ``ObjectFFRFreducedOrderInterface`` of the basis's clamped modes built by EXUDYN's
    own FEM interface (module docstring); ``n_theta`` defaults to
    :func:`femodal.basis.revolve.default_angles`, ``f_max_hz`` (Hz) to every mode.

    Parameters
    ----------
    basis : ModalBasis
        A hub-clamped basis (Hz, kg^-1/2).
    n_theta : int, optional
        Angles of the revolved ring.
    f_max_hz : float, optional
        Modes up to this frequency, Hz.

    Returns
    -------
    exudyn.FEM.ObjectFFRFreducedOrderInterface
        The body's reduced mass (kg) and stiffness (N/m) and its mode shapes.
    """
    import exudyn.FEM  # lazy: EXUDYN loads only when this runs (start-up time)
    from exudyn.FEM import (  # lazy: EXUDYN loads only when this runs (start-up time)
        FEMinterface,
        ObjectFFRFreducedOrderInterface,
    )

    require_hub_interface(basis)
    n_theta, members, points, scalar = _ring(basis, n_theta, f_max_hz)
    fem = FEMinterface()
    fem.nodes = {"Position": points}
    # EXUDYN's coordinates: x, y, z of node 0, then node 1, ...
    fem.massMatrix = sp.kron(scalar, sp.eye(3)).tocsr()
    fem.stiffnessMatrix = sp.csr_matrix(fem.massMatrix.shape)
    rows = [member_displacements(basis, members, t) for t in ring_angles(n_theta)]
    fem.modeBasis = {"matrix": np.concatenate(rows).reshape(-1, len(members))}
    fem.surface = [{"name": "wheel", "Trigs": ring_surface(basis.nodes, basis.triangles, n_theta)}]
    fem.postProcessingModes = {}
    slow = exudyn.FEM.ComputeSkewMatrix  # loops in Python over every node and mode
    exudyn.FEM.ComputeSkewMatrix = skew_matrix
    try:
        body = ObjectFFRFreducedOrderInterface(fem, rigidBodyNodeType=RIGID_BODY_NODE)
    finally:
        exudyn.FEM.ComputeSkewMatrix = slow
    body.stiffnessMatrixReduced = np.diag(
        _omega(basis, members) ** 2 * np.diag(body.massMatrixReduced)
    )
    return body


def _reduced_stiffness(basis, members, reduced_mass, stiffness) -> np.ndarray:
    """omega_k^2 times each mode's mass on the ring (so that the frame held gives the basis's
    frequencies), with the given block of a journal body's constraint modes in front."""
    K = np.diag(_omega(basis, members) ** 2 * np.diag(reduced_mass))
    if stiffness is not None:
        b = len(stiffness)
        K[:b, :b] = stiffness
    return K


# the four constraint entries of the left journal (the second master: its DOFs follow the first's
# six) and the master DOF that each member of them carries, with its sign: Z and RZ (n = 0), X and
# RY (n = 1, whose A members are Y and -RX)
_LEFT_ENTRIES = ("Z", "RZ", "X", "RY")
_LEFT_MEMBERS = (("Z", 1.0), ("RZ", 1.0), ("X", 1.0), ("Y", 1.0), ("RY", 1.0), ("RX", -1.0))


def _left(dof: str) -> int:
    return len(MASTER_DOFS) + MASTER_DOFS.index(dof)


def journal_modes(basis: ModalBasis, f_max_hz: float | None = None):
    """A wheelset's journal body as floating-frame modes: the frame is the right journal's
    master (its seat clamped to the frame), the modes are the left journal's six constraint
    modes and the fixed-interface modes up to ``f_max_hz`` (Hz; all by default).

    The constraint modes enter as four entries, Z and RZ of n = 0 and X and RY of n = 1, whose
    A members are Y and -RX (:func:`femodal.wheelset.journals.master_patterns`).

    Returns
    -------
    tuple of (ModalBasis, ndarray)
        The entries as a basis (constraint entries first, at 0 Hz) and the constraint members'
        stiffness block (6, 6), N/m, N/rad, N m/rad, from the reduction's K_bb.

    Parameters
    ----------
    basis : ModalBasis
        A wheelset's basis with its journal reduction (Hz, kg^-1/2).
    f_max_hz : float, optional
        Fixed-interface modes up to this frequency, Hz.
    """
    require_journal_interface(basis)
    j = basis.journals
    kept = [
        e for e in dict.fromkeys(j.entry) if f_max_hz is None or j.f_hz[j.entry == e][0] <= f_max_hz
    ]
    if not kept:
        raise InputError(f"--f-max {f_max_hz}: no fixed-interface mode at or below it; raise it.")
    first = {e: int(np.flatnonzero(j.entry == e)[0]) for e in kept}
    constraint = j.constraint_shapes[[_left(d) for d in _LEFT_ENTRIES]]
    shapes = np.concatenate([constraint, j.entry_shapes[kept]])
    n = np.concatenate([[0, 0, 1, 1], [j.n[first[e]] for e in kept]]).astype(np.int64)
    f = np.concatenate([np.zeros(4), [j.f_hz[first[e]] for e in kept]])
    count = len(f)
    zeta = np.interp(f, basis.f_hz, basis.damping_ratio)
    labels = tuple(f"{d} left" for d in _LEFT_ENTRIES) + tuple(
        f"n={int(n[k])} fixed {k - 3}" for k in range(4, count)
    )
    entries = dataclasses.replace(
        basis,
        f_hz=f,
        n=n,
        m=-np.ones(count, dtype=np.int64),
        family=("constraint",) * 4 + ("fixed",) * (count - 4),
        label=labels,
        multiplicity=np.where(n == 0, 1, 2),
        modal_mass_kg=np.ones(count),
        damping_ratio=zeta,
        energy_share=np.zeros((count, 3)),
        contact_share=np.zeros((count, 3)),
        shapes=shapes,
        contact_psi=np.zeros((count, 6)),
        label_confidence=None,
        label_reason=(),
        region_kinetic_share=None,
        region_strain_share=None,
        label_evidence=None,
        evidence_names=(),
    )
    dofs = np.array([_left(d) for d, _ in _LEFT_MEMBERS])
    signs = np.array([sign for _, sign in _LEFT_MEMBERS])
    stiffness = np.outer(signs, signs) * j.boundary_stiffness[np.ix_(dofs, dofs)]
    return entries, stiffness


def _field_coefficients(n_modes: int) -> np.ndarray:
    """(3, 4 + 3 m, 6 + 4 m): component c of each of EXUDYN's fields [Phit (3), xRefTilde (3),
    Psi (m), PsiTilde (3 m)] as a combination of the scalar nodal fields [1, x, y, z, Psi_x (m),
    Psi_y (m), Psi_z (m)]; a skew matrix's column a has component c = -eps_cad v_d."""
    m = n_modes
    eps = np.zeros((3, 3, 3))
    for c, a, d in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
        eps[c, a, d], eps[c, d, a] = 1.0, -1.0
    A = np.zeros((3, 4 + 3 * m, 6 + 4 * m))
    k = np.arange(m)
    for c in range(3):
        A[c, 0, c] = 1.0
        A[c, 4 + c * m + k, 6 + k] = 1.0
        for a in range(3):
            for d in range(3):
                A[c, 1 + d, 3 + a] = -eps[c, a, d]
                A[c, 4 + d * m + k, 6 + m + 3 * k + a] = -eps[c, a, d]
    return A


def _npy(archive: zipfile.ZipFile, key: str, value) -> None:
    with archive.open(f"{key}.npy", "w", force_zip64=True) as f:
        np.lib.format.write_array(f, np.asanyarray(value), allow_pickle=True)


def write_exudyn_body(
    basis: ModalBasis,
    path: str | Path,
    n_theta: int | None = None,
    f_max_hz: float | None = None,
    interface: str = "hub",
) -> None:
    """Write the basis's clamped modes as an EXUDYN body file (``.npz``, the layout of EXUDYN's
    ``SaveToFile``; read it with ``ObjectFFRFreducedOrderInterface().LoadFromFile(path)``),
    streamed one angle row at a time (module docstring); written beside the target and renamed.
    Beside EXUDYN's arrays the file holds ``nodeSet_<part>``: the ring's node numbers on each
    boundary part of the section (hub_bore, tread, flange, faces), e.g. for
    ``MarkerSuperElementPosition`` at the tread (``np.load(path)["nodeSet_tread"]``).

    Parameters
    ----------
    basis : ModalBasis
        A clamped basis with its hub-bore nodes.
    path : str or Path
        The ``.npz`` file.
    n_theta : int, optional
        Sectors of the ring (:func:`femodal.basis.revolve.default_angles` by default).
    f_max_hz : float, optional
        Highest fixed-interface mode kept, Hz (all by default).
    interface : {"hub", "journals"}
        A wheel clamped at its hub (the frame is the hub), or a wheelset's journals (the frame is
        the right journal's master; :func:`journal_modes`).
    """
    path = Path(path)
    if path.suffix != ".npz":
        raise InputError(f"--out {path}: an EXUDYN body file ends in .npz.")
    stiffness = None
    if interface == "journals":
        require_journal_interface(basis)
        basis, stiffness = journal_modes(basis, f_max_hz)
        f_max_hz = None  # journal_modes has kept the modes
    else:
        require_hub_interface(basis)
    n_theta, members, points, scalar = _ring(basis, n_theta, f_max_hz)
    n_sec = len(basis.nodes)
    coo = scalar.tocoo()
    if np.any(coo.row // n_sec != coo.col // n_sec):
        raise AssertionError(
            "the ring's mass matrix couples angle rows; the streamed invariants need the Lobatto "
            "rule."
        )
    with tempfile.TemporaryDirectory(dir=path.parent, prefix=f".{path.name}.") as tmp:
        staged = Path(tmp) / path.name
        with zipfile.ZipFile(staged, "w", zipfile.ZIP_STORED, allowZip64=True) as archive:
            H = _stream_modes(archive, basis, members, points, scalar, n_theta)
            fields = _invariants(basis, members, points, H, n_theta, stiffness)
            for key, value in fields.items():
                _npy(archive, key, value)
        os.replace(staged, path)


def _stream_modes(archive, basis, members, points, scalar, n_theta) -> np.ndarray:
    """Write ``modeBasis.npy`` one angle row at a time and return the Gram matrix H of the
    scalar fields [1, x, y, z, Psi_x, Psi_y, Psi_z] accumulated over the rows."""
    n_sec, m = len(basis.nodes), len(members)
    H = np.zeros((4 + 3 * m, 4 + 3 * m))
    with archive.open("modeBasis.npy", "w", force_zip64=True) as f:
        np.lib.format.write_array_header_2_0(
            f, {"descr": "<f8", "fortran_order": False, "shape": (3 * len(points), m)}
        )
        for rho, theta in enumerate(ring_angles(n_theta)):
            row = slice(rho * n_sec, (rho + 1) * n_sec)
            shapes = member_displacements(basis, members, theta)  # (n_sec, 3, m)
            f.write(np.ascontiguousarray(shapes, dtype="<f8").tobytes())
            S = np.column_stack(
                [np.ones(n_sec), points[row], shapes[:, 0], shapes[:, 1], shapes[:, 2]]
            )
            H += S.T @ (scalar[row, row] @ S)
    return H


def _invariants(basis, members, points, H, n_theta, stiffness=None) -> dict:
    """EXUDYN's floating-frame invariants (blocks of one Gram matrix), the reduced matrices and
    femodal's node sets (beside EXUDYN's keys: LoadFromFile reads only its own)."""
    m, n_sec = len(members), len(basis.nodes)
    A = _field_coefficients(m)
    G = sum(A[c].T @ H @ A[c] for c in range(3))
    phit, xt, psi, psit = slice(0, 3), slice(3, 6), slice(6, 6 + m), slice(6 + m, 6 + 4 * m)
    reduced = G[psi, psi].copy()
    reduced[np.abs(reduced) < _ROUND * np.abs(reduced).max()] = 0.0
    mass = G[0, 0]
    chi = H[0, 1:4] / mass
    fields = {
        "trigList": ring_surface(basis.nodes, basis.triangles, n_theta),
        "postProcessingModes": {},
        "massMatrixReduced": reduced,
        "stiffnessMatrixReduced": _reduced_stiffness(basis, members, reduced, stiffness),
        "infoList": np.array([m, len(points), 3, 3, 6, 6 + m]),
        "rigidBodyNodeType": RIGID_BODY_NODE,
        "xRef": points.ravel(),
        "inertiaLocal": G[xt, xt],
        "Mtt": G[phit, phit],
        "totalMass": mass,
        "chiU": chi,
        "chiUtilde": skew_matrix(chi),
        "mPsiTildePsi": G[psit, psi],
        "mPsiTildePsiTilde": G[psit, psit],
        "mPhitTPsi": G[phit, psi],
        "mPhitTPsiTilde": G[phit, psit],
        "mXRefTildePsi": G[xt, psi],
        "mXRefTildePsiTilde": G[xt, psit],
        "fileVersion": 1,
        "type": "ObjectFFRFreducedOrderInterface",
    }
    rows = np.arange(2 * n_theta)[:, None] * n_sec
    for name in basis.node_set_names:
        fields[f"nodeSet_{name}"] = (rows + basis.node_set(name)[None]).ravel()
    return fields
