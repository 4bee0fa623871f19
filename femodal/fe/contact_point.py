"""Six-DOF mode-shape vectors at a tread point and contact-frame transforms.

Amplitude vectors ``psi`` are S-family amplitudes in cylindrical order
(u_r, u_theta, u_z, beta_r, beta_theta, beta_z): type I entries (u_r, u_z, beta_theta)
multiply cos(n theta), type II entries (u_theta, beta_r, beta_z) multiply sin(n theta)
(docs/theory/harmonic-fe.md#formulation). :func:`cylindrical_to_contact` maps them to the contact
indices
1..6 of docs/theory/conventions.md#directions, and :func:`contact_transform` moves them to an offset
point and rotates them to a contact angle (docs/theory/mobility.md#contact-point).
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from skfem import CellBasis

from ..errors import InputError
from ..frames import axial_rotation
from .assemble import HarmonicOperators

__all__ = [
    "observation_operator",
    "cylindrical_to_contact",
    "contact_transform",
    "TYPE_I",
    "TYPE_II",
    "RotationMethod",
    "Side",
]

RotationMethod = Literal["fit", "curl"]
Side = Literal["right", "left"]
TYPE_I = np.array([False, True, True, True, False, False])
"""Contact indices 1..6 (positions 0..5) of type I: u2, u3, beta4."""
TYPE_II = ~TYPE_I
DEFAULT_FIT_RADIUS_M = 0.02
MIN_FIT_NODES = 12


def fit_rows(
    nodes: np.ndarray, point: np.ndarray, radius_m: float
) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray]]:
    """The nodes of the rigid-section fit round a point and its least-squares rows.

    Parameters
    ----------
    nodes : numpy.ndarray
        Mesh nodes (n_nodes, 2), (r, z) in m.
    point : numpy.ndarray
        The point (r, z), m.
    radius_m : float
        Fit radius, m (at least ``MIN_FIT_NODES`` nearest nodes are taken).

    Returns
    -------
    tuple
        The fitted nodes' indices, and the pseudo-inverse rows that give (t_r, t_z, beta_theta)
        from (U_r, U_z) and (t_theta, beta_r, beta_z) from U_theta at those nodes (m/m and rad/m).
    """
    offsets = nodes - np.asarray(point, dtype=float)
    distance = np.hypot(offsets[:, 0], offsets[:, 1])
    near = np.nonzero(distance <= radius_m)[0]
    if len(near) < MIN_FIT_NODES:  # coarse mesh or large body: use the closest patch instead
        near = np.argsort(distance)[:MIN_FIT_NODES]
    dr, dz = offsets[near, 0], offsets[near, 1]
    k = len(near)
    # u_r = t_r + b_theta dz ; u_z = t_z - b_theta dr  -> unknowns (t_r, t_z, b_theta)
    A1 = np.zeros((2 * k, 3))
    A1[:k, 0], A1[:k, 2] = 1.0, dz
    A1[k:, 1], A1[k:, 2] = 1.0, -dr
    # u_theta = t_theta - b_r dz + b_z dr  -> unknowns (t_theta, b_r, b_z)
    A2 = np.column_stack([np.ones(k), -dz, dr])
    return near, (np.linalg.pinv(A1), np.linalg.pinv(A2))


def _curl_rows(ops: HarmonicOperators, point: np.ndarray, n: int) -> np.ndarray:
    """Rows (3, n_dofs) giving (beta_r, beta_theta, beta_z) from nodal derivatives at ``point``."""
    twin = ops.probe_basis
    mesh = twin.mesh
    element = int(mesh.element_finder()(np.array([point[0]]), np.array([point[1]]))[0])
    X = twin.mapping.invF(point.reshape(2, 1, 1), tind=np.array([element]))[:, 0, :]
    local = CellBasis(mesh, twin.elem, quadrature=(X, np.ones(1)), elements=np.array([element]))
    rows = np.zeros((3, ops.basis.N))
    ur, ut, uz = (d[local.element_dofs[:, 0]] for d in ops.component_dofs)
    r = point[0]
    for j in range(local.element_dofs.shape[0]):
        phi = local.basis[j][0]
        value, (d_r, d_z) = np.asarray(phi)[0, 0], phi.grad[:, 0, 0]
        rows[0, ut[j]] += -0.5 * d_z  # beta_r = -(U_t,z + n U_z / r) / 2
        rows[0, uz[j]] += -0.5 * n * value / r
        rows[1, ur[j]] += 0.5 * d_z  # beta_t = (U_r,z - U_z,r) / 2
        rows[1, uz[j]] += -0.5 * d_r
        rows[2, ut[j]] += 0.5 * (d_r + value / r)  # beta_z = (U_t,r + U_t / r + n U_r / r) / 2
        rows[2, ur[j]] += 0.5 * n * value / r
    return rows


def observation_operator(
    ops: HarmonicOperators,
    node: int,
    n: int,
    method: RotationMethod = "fit",
    fit_radius_m: float = DEFAULT_FIT_RADIUS_M,
) -> np.ndarray:
    """Operator O, shape (6, n_dofs), with psi = O @ vector at mesh node ``node``.

    Translations are the nodal amplitudes; rotations come from a rigid-section
    least-squares fit over the nodes within ``fit_radius_m`` (metres) of the node, at
    least the ``MIN_FIT_NODES`` nearest (``"fit"``), or from the curl of the field at the node
    (``"curl"``).

    Parameters
    ----------
    ops : HarmonicOperators
        The section's operators.
    node : int
        The mesh node (the contact point).
    n : int
        The harmonic: the curl's circumferential derivatives carry n.
    method : {"fit", "curl"}
        How rotations are found.
    fit_radius_m : float
        Radius of the rotation fit, m.

    Returns
    -------
    numpy.ndarray
        O (6, n_dofs) in cylindrical order (u_r, u_theta, u_z, beta_r, beta_theta, beta_z):
        translations in m and rotations in rad per m of the vector's amplitude.
    """
    nodes = ops.basis.mesh.doflocs.T
    ur, ut, uz = ops.component_dofs
    O = np.zeros((6, ops.basis.N))
    O[0, ur[node]] = O[1, ut[node]] = O[2, uz[node]] = 1.0
    if method == "fit":
        near, (p1, p2) = fit_rows(nodes, nodes[node], fit_radius_m)
        k = len(near)
        O[4, ur[near]] = p1[2, :k]
        O[4, uz[near]] = p1[2, k:]
        O[3, ut[near]] = p2[1]
        O[5, ut[near]] = p2[2]
    elif method == "curl":
        O[3:6] = _curl_rows(ops, nodes[node], n)
    else:
        raise InputError(f"rotation method '{method}' is not known; use 'fit' or 'curl'.")
    return O


def cylindrical_to_contact(side: Side = "right") -> np.ndarray:
    """Matrix (6, 6) from cylindrical (u_r, u_t, u_z, b_r, b_t, b_z) to contact indices 1..6.

    Right wheel: u1 = u_t, u2 = u_z, u3 = u_r, b4 = b_t, b5 = b_z, b6 = b_r; the left wheel
    flips the signs of u1, u2, b4, b5 (docs/theory/conventions.md#directions, e_z towards the field
    side).

    Parameters
    ----------
    side : {"right", "left"}
        The wheel.

    Returns
    -------
    numpy.ndarray
        The signed permutation (6, 6), dimensionless.
    """
    if side not in ("right", "left"):
        raise InputError(f"side = '{side}' is not known; use 'right' or 'left'.")
    T = np.zeros((6, 6))
    for row, col in enumerate((1, 2, 0, 4, 5, 3)):
        T[row, col] = 1.0
    if side == "left":
        T[[0, 1, 3, 4]] *= -1.0
    return T


def contact_transform(offset_m=(0.0, 0.0, 0.0), contact_angle_deg: float = 0.0) -> np.ndarray:
    """T_tot = T_rot T_off (6, 6) of docs/theory/mobility.md#contact-point.

    Parameters
    ----------
    offset_m : sequence of 3 float
        (l1, l2, l3) in metres, components in the nominal contact frame.
    contact_angle_deg : float
        Rotation of the contact frame about e_1, degrees (from e_2 towards e_3).

    Returns
    -------
    numpy.ndarray
        T_tot (6, 6): translations at the offset point (m per m and m per rad of the nominal
        point's motion) and rotations, in the rotated frame.
    """
    l1, l2, l3 = (float(v) for v in offset_m)
    L = np.array([[0.0, l3, -l2], [-l3, 0.0, l1], [l2, -l1, 0.0]])
    T_off = np.eye(6)
    T_off[:3, 3:] = L
    R1 = axial_rotation(contact_angle_deg)
    T_rot = np.zeros((6, 6))
    T_rot[:3, :3] = T_rot[3:, 3:] = R1
    return T_rot @ T_off
