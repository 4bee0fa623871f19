"""The journals of a wheelset as the interface of a flexible body: its fixed-interface modes and
its elastic constraint modes, per harmonic (SI units).

Each journal's bearing seat is rigid to a 6-DOF master node on the axle at the seat's middle
(the bearing centre): (X, Y, Z, RX, RY, RZ), Z along the axle. A rigid seat moves in harmonics
0 (Z, RZ) and 1 (X and RY on the S member, Y and RX on the A member) only, with the patterns of
:data:`MASTER_PATTERNS`. The Craig-Bampton basis of the two masters is then

- the fixed-interface modes: every mode below the limit with both seats clamped, all harmonics;
- twelve constraint modes: the static shape of the body when one master DOF moves by one unit
  (its seat rigidly with it) and the other eleven are held. With two interfaces these are
  elastic (a unit X of one journal bends the axle), not rigid-body motions.

The reduced matrices are K = [[K_bb, 0], [0, diag w_k^2]] and M = [[M_bb, M_bq], [M_qb, I]]
with K_bb = Psi^T K Psi, M_bb = Psi^T M Psi and M_qb = Phi^T M Psi, each product taken within
one harmonic and member (the others are orthogonal in theta). K_qb vanishes because the
constraint modes are statically condensed (docs/theory/harmonic-fe.md#journals).
"""

from __future__ import annotations

import dataclasses
from typing import Callable

import numpy as np

from ..basis.modal import JournalReduction
from ..errors import InputError
from ..fe.assemble import HarmonicOperators
from ..fe.bearings import surface_mean
from ..fe.eigen import HarmonicModes, solve_harmonic
from ..fe.mesh import SectionMesh

__all__ = [
    "JournalReduction",
    "reduce_journals",
    "JOURNALS",
    "MASTER_DOFS",
    "master_patterns",
    "seat_dofs",
    "distributing_rows",
    "SEATS",
]

JOURNALS = ("journal_right", "journal_left")
"""The boundary parts of a wheelset section that are the bearing seats, in master order."""
MASTER_DOFS = ("X", "Y", "Z", "RX", "RY", "RZ")


def master_patterns(nodes: np.ndarray, z_master_m: float) -> dict[str, tuple[int, str, np.ndarray]]:
    """Per master DOF: (harmonic, member, stacked amplitudes (U_r, U_theta, U_z) of every node,
    shape (3 n_nodes,)) of the unit rigid motion about the master point (0, 0, z_master_m).

    Parameters
    ----------
    nodes : numpy.ndarray
        Section nodes (n_nodes, 2), (r, z) in m.
    z_master_m : float
        The master point's z, m.

    Returns
    -------
    dict of str to tuple
        Master DOF name (X, Y, Z, RX, RY, RZ) -> (harmonic, member, amplitudes in m per m or per
        rad).
    """
    r, dz = nodes[:, 0], nodes[:, 1] - z_master_m
    one, zero = np.ones_like(r), np.zeros_like(r)
    return {
        "X": (1, "S", np.concatenate([one, -one, zero])),
        "Y": (1, "A", np.concatenate([one, -one, zero])),
        "Z": (0, "S", np.concatenate([zero, zero, one])),
        "RX": (1, "A", np.concatenate([-dz, dz, r])),
        "RY": (1, "S", np.concatenate([dz, -dz, -r])),
        "RZ": (0, "S", np.concatenate([zero, r, zero])),
    }


def seat_dofs(ops: HarmonicOperators, section_mesh: SectionMesh, part: str) -> np.ndarray:
    """Degrees of freedom (all three components) of the nodes on boundary part ``part``.

    Parameters
    ----------
    ops : HarmonicOperators
        The wheelset's operators.
    section_mesh : SectionMesh
        Its mesh.
    part : str
        The boundary part (a bearing seat).

    Returns
    -------
    numpy.ndarray
        DOF indices (no units).
    """
    if part not in section_mesh.boundaries:
        raise InputError(
            f"the section has no boundary part '{part}'; a journal interface needs the wheelset's "
            f"bearing seats (it has {sorted(section_mesh.boundaries)})."
        )
    return np.unique(ops.basis.get_dofs(section_mesh.boundaries[part]).flatten())


def _seat_nodes(ops: HarmonicOperators, dofs: np.ndarray) -> np.ndarray:
    return np.flatnonzero(np.isin(ops.component_dofs[0], dofs))


def _dof_vector(ops: HarmonicOperators, stacked: np.ndarray) -> np.ndarray:
    u = np.zeros(ops.basis.N)
    for k, d in enumerate(ops.component_dofs):
        u[np.asarray(d)] = stacked[k * len(d) : (k + 1) * len(d)]
    return u


SEATS = ("rigid", "distributing")
"""How a bearing seat meets its master: ``rigid`` (an RBE2: the seat moves as a rigid ring) or
``distributing`` (an RBE3: the master moves as the seat's weighted mean rigid motion, and the
seat keeps its own stiffness)."""


def distributing_rows(
    ops: HarmonicOperators, section_mesh: SectionMesh, part: str, z_master_m: float
) -> dict[int, np.ndarray]:
    """The distributing (RBE3) coupling of a seat: per harmonic 0 and 1, the rows G, shape
    (2, n_dofs), with G u the master's (Z, RZ) for n = 0 and (X, RY) for n = 1 (S member; the A
    member's Y and -RX take the same rows): the rigid motion of least weighted squares to the
    seat's displacements, weighted by the seat's surface (so a uniform pressure's share).

    Parameters
    ----------
    ops : HarmonicOperators
        The wheelset's operators.
    section_mesh : SectionMesh
        Its mesh, m.
    part : str
        The seat (boundary part).
    z_master_m : float
        The master point's z, m.

    Returns
    -------
    dict of int to numpy.ndarray
        Harmonic (0, 1) -> G (2, n_dofs): m per m and rad per m.
    """
    c, _, _ = surface_mean(section_mesh, part)
    w = np.zeros(ops.basis.N)
    for d in ops.component_dofs:
        w[np.asarray(d)] = c
    patterns = master_patterns(section_mesh.nodes, z_master_m)
    rows = {}
    for n, names in ((0, ("Z", "RZ")), (1, ("X", "RY"))):
        P = np.column_stack([_dof_vector(ops, patterns[name][2]) for name in names])
        WP = w[:, None] * P
        rows[n] = np.linalg.solve(P.T @ WP, WP.T)  # (P^T W P)^-1 P^T W
    return rows


def _distributing_target(rows: np.ndarray, prescribed: np.ndarray) -> np.ndarray:
    """The seat displacements of least norm whose master motion (``rows`` of both seats) is the
    one the rigid ``prescribed`` motion of one seat has."""
    e = rows @ prescribed
    return rows.T @ np.linalg.solve(rows @ rows.T, e)


def _constraint_mode(K, blocks: list[HarmonicModes], prescribed: np.ndarray):
    """The static shape with the seats at ``prescribed`` (a dof vector, zero off the seats), ``K``
    the harmonic's stiffness."""
    load = -(K @ prescribed)
    u = prescribed.copy()
    for block in blocks:  # n = 0: the axial-radial and the torsional subproblems
        u += block.static(load)[:, 0]
    return u


def reduce_journals(
    ops: HarmonicOperators,
    section_mesh: SectionMesh,
    f_max_hz: float,
    n_max: int,
    solve_all: Callable | None = None,
    master_z_m: tuple[float, float] | None = None,
    seat: str = "rigid",
) -> JournalReduction:
    """The journals' fixed-interface and constraint modes of a wheelset (module docstring).

    Parameters
    ----------
    ops : HarmonicOperators
        The free wheelset's operators (no axle-box springs: the interface is the master nodes).
    section_mesh : SectionMesh
        Its mesh, with the boundary parts of :data:`JOURNALS`.
    f_max_hz : float
        Fixed-interface modes up to this frequency, Hz.
    n_max : int
        Highest harmonic of the fixed-interface modes.
    solve_all : callable, optional
        ``solve_all(ops, n_max, f_max_hz)`` -> {n: list of HarmonicModes}, to solve the harmonics
        in parallel; default one after the other.
    master_z_m : tuple of 2 float, optional
        Axial positions of the masters (the bearing centres), m; default the middle of each
        seat.
    seat : {"rigid", "distributing"}
        How each seat meets its master (:data:`SEATS`): rigid, the fixed-interface modes clamp
        the seats; distributing, they hold each seat's mean rigid motion only, so that with the
        masters free the body tends to the free-free wheelset.

    Returns
    -------
    JournalReduction
        Both journals as masters, fixed-interface modes in frequency order.
    """
    if n_max < 1:
        raise InputError(f"n_max = {n_max}: a journal interface needs harmonics 0 and 1.")
    if seat not in SEATS:
        raise InputError(f"seat = {seat!r} must be one of {', '.join(SEATS)}.")
    seats = {part: seat_dofs(ops, section_mesh, part) for part in JOURNALS}
    nodes = section_mesh.nodes
    zs = []
    for k, dofs in enumerate(seats.values()):
        seat_z = nodes[_seat_nodes(ops, dofs), 1]
        zs.append(0.5 * float(seat_z.min() + seat_z.max()) if master_z_m is None else master_z_m[k])
    held, means = _held_operators(ops, section_mesh, seat, seats, zs)
    if solve_all is None:
        blocks = {n: solve_harmonic(held, n, f_max_hz) for n in range(n_max + 1)}
    else:
        blocks = solve_all(held, n_max, f_max_hz)
    # the masters move in harmonics 0 and 1 only: their stiffness and mass, assembled once
    K = {n: held.stiffness(n) for n in (0, 1)}
    M = {n: held.mass(n) for n in (0, 1)}
    points, columns = [], []  # columns: (n, member, constraint mode) of each master DOF
    for z, dofs in zip(zs, seats.values()):
        points.append([0.0, 0.0, z])
        mask = np.zeros(ops.basis.N)
        mask[dofs] = 1.0
        for name, (n, member, pattern) in master_patterns(nodes, z).items():
            prescribed = mask * _dof_vector(ops, pattern)
            if means is not None:
                prescribed = _distributing_target(means[n], prescribed)
            columns.append((n, member, _constraint_mode(K[n], blocks[n], prescribed)))
    nb = len(columns)
    Kbb, Mbb = _boundary_matrices(columns, K, M)
    rows, shapes = _fixed_interface_rows(ops, blocks, M, columns, n_max)
    rows.sort(key=lambda x: (x[0], x[1], x[2] != "S"))  # S before A
    order = list(dict.fromkeys(x[4] for x in rows))  # the entries in frequency order
    return JournalReduction(
        entry_shapes=np.array([shapes[e] for e in order]).reshape(len(order), len(nodes), 3),
        entry=np.array([order.index(x[4]) for x in rows], dtype=np.int64),
        constraint_shapes=np.array([ops.section_shape(u) for _, _, u in columns]),
        master_names=JOURNALS,
        master_points_m=np.array(points),
        boundary_stiffness=0.5 * (Kbb + Kbb.T),
        boundary_mass=0.5 * (Mbb + Mbb.T),
        f_hz=np.array([x[0] for x in rows]),
        n=np.array([x[1] for x in rows], dtype=np.int64),
        member=tuple(x[2] for x in rows),
        coupling=np.array([x[3] for x in rows]).reshape(len(rows), nb),
        seat=seat,
    )


def _held_operators(ops: HarmonicOperators, section_mesh: SectionMesh, seat: str, seats, zs):
    """The operators with the seats held (rigid: clamped; distributing: each seat's mean rigid
    motion held by linear constraints, returned as ``means`` per harmonic 0 and 1)."""
    if seat == "rigid":
        held = dataclasses.replace(
            ops,
            fixed_dofs=np.union1d(ops.fixed_dofs, np.concatenate(list(seats.values()))),
            boundary="clamped",
            springs={},
        )
        means = None
    else:  # both seats' mean motion held, the seats themselves free
        per_seat = [distributing_rows(ops, section_mesh, p, z) for p, z in zip(JOURNALS, zs)]
        means = {n: np.vstack([r[n] for r in per_seat]) for n in (0, 1)}
        held = dataclasses.replace(ops, boundary="clamped", springs={}, linear_constraints=means)
    return held, means


def _boundary_matrices(columns, K, M) -> tuple[np.ndarray, np.ndarray]:
    """The constraint modes' stiffness (N/m) and mass (kg) between master DOFs of one harmonic
    and member."""
    nb = len(columns)
    Kbb, Mbb = np.zeros((nb, nb)), np.zeros((nb, nb))
    for a, (na, ma, ua) in enumerate(columns):
        for b, (nb_, mb, ub) in enumerate(columns):
            if (na, ma) == (nb_, mb):
                Kbb[a, b] = ua @ (K[na] @ ub)
                Mbb[a, b] = ua @ (M[na] @ ub)
    return Kbb, Mbb


def _fixed_interface_rows(ops: HarmonicOperators, blocks, M, columns, n_max: int):
    """(f, n, member, coupling row, entry) of each fixed-interface member, and the section shapes
    (kg^-1/2) of the entries: only harmonics 0 and 1 couple to the masters."""
    nb = len(columns)
    rows, shapes = [], []  # (f, n, member, coupling row, entry) of each fixed-interface member
    for n in range(n_max + 1):
        # only harmonics 0 and 1 couple to the masters
        coupled = [(c, u) for c, (nc, _, u) in enumerate(columns) if nc == n]
        for block in blocks[n]:
            M_phi = (M[n] @ block.vectors).T if coupled else None
            for j, f in enumerate(block.f_hz):
                shapes.append(ops.section_shape(block.vectors[:, j]))
                for member in ("S",) if n == 0 else ("S", "A"):
                    row = np.zeros(nb)
                    for c, u in coupled:
                        if columns[c][1] == member:
                            row[c] = M_phi[j] @ u
                    rows.append((float(f), n, member, row, len(shapes) - 1))
    return rows, shapes
