"""Labels of rail waves from their section shapes, and point mobilities in physical units.

A shape is split into a rigid cross-section motion (mass-weighted least-squares fit of
translations and rotations) and the rest, and sorted by its symmetry in y (vertical family:
U_z even; lateral family: U_z odd). A rigid shape mostly rotating about the lateral axis is the
vertical shear-rotation wave (Timoshenko's second spectrum); other axial shapes are longitudinal;
rigid vertical-family
shapes are vertical bending, rigid lateral-family shapes lateral bending or torsion;
deforming vertical-family shapes are foot flapping when the foot's vertical motion holds
most of the kinetic energy, deforming lateral-family shapes are web bending.
"""

from __future__ import annotations

import numpy as np
from shapely import contains_xy
from shapely.geometry import Polygon
from skfem import Basis, ElementTriP2, MeshTri1

from .operators import WaveguideOperators
from .waves import WaveSet, point_receptance

__all__ = ["label_shapes", "RIGID_SHARE", "physical_receptance", "nodal_shapes"]

RIGID_SHARE = 0.7


def nodal_shapes(ops: WaveguideOperators, shapes: np.ndarray) -> np.ndarray:
    """Shapes on the free DOFs -> array (n_nodes, 3, n_shapes) of (U_x, U_y, U_z), fixed DOFs
    zero.

    Parameters
    ----------
    ops : WaveguideOperators
        The operators (their free DOFs).
    shapes : numpy.ndarray
        Shapes (n_free, n_shapes), residue-normalised (m/N^1/2).

    Returns
    -------
    numpy.ndarray
        (n_nodes, 3, n_shapes), same unit as ``shapes``.
    """
    full = ops.to_full(shapes.astype(complex))
    out = np.stack([full[d] for d in ops.component_dofs], axis=1)
    out[:, 0] *= -1j  # U_x = -i U~_x
    return out


def _lumped_mass(ops: WaveguideOperators) -> np.ndarray:
    """Diagonal (HRZ) lumped mass per mesh node, shape (n_nodes,); P2 row sums vanish at
    vertices."""
    return ops.to_full(ops.M.diagonal())[ops.component_dofs[1]]


def _parity(
    ops: WaveguideOperators, shapes: np.ndarray, rail_nodes: np.ndarray, outline: np.ndarray
) -> np.ndarray:
    """Parity in y of U_z for each shape: +1 even (vertical family), -1 odd (lateral family)."""
    mesh = ops.basis.mesh
    twin = Basis(MeshTri1(mesh.p, mesh.t), ElementTriP2())
    yz = mesh.doflocs.T[rail_nodes]
    inner = Polygon(outline).buffer(-0.003)
    keep = (
        contains_xy(inner, yz[:, 0], yz[:, 1])
        & contains_xy(inner, -yz[:, 0], yz[:, 1])
        & (np.abs(yz[:, 0]) > 1e-3)
    )
    pts, mirrored = yz[keep], yz[keep] * np.array([-1.0, 1.0])
    P, Pm = twin.probes(pts.T), twin.probes(mirrored.T)
    uz = ops.to_full(shapes.astype(complex))[ops.component_dofs[2]]
    a, b = P @ uz, Pm @ uz
    return np.real(np.sum(a * b.conj(), axis=0)) / np.maximum(
        np.sum(np.abs(a) ** 2, axis=0), 1e-300
    )


def label_shapes(
    ops: WaveguideOperators, shapes: np.ndarray, rail_nodes: np.ndarray, outline: np.ndarray
) -> list[str]:
    """A wave-type label for each section shape (columns of ``shapes``, free-DOF vectors).

    ``rail_nodes`` are the mesh nodes of the rail (not the pad); ``outline`` its (y, z) outline.

    Parameters
    ----------
    ops : WaveguideOperators
        The operators.
    shapes : numpy.ndarray
        Shapes (n_free, n_shapes), any scale.
    rail_nodes : numpy.ndarray
        The rail's mesh nodes.
    outline : numpy.ndarray
        The rail's outline (n, 2), (y, z) in m.

    Returns
    -------
    list of str
        One label per shape: vertical or lateral bending, torsion, longitudinal, foot flapping, web
        bending, vertical shear-rotation or higher order (no units).
    """
    yz = ops.basis.mesh.doflocs.T[rail_nodes]
    w = _lumped_mass(ops)[rail_nodes]
    A, dy, dz = _rigid_motions(yz, w)
    n = len(yz)
    W = np.tile(w, 3)
    sqrt_w = np.sqrt(W)
    pinv = np.linalg.pinv(A * sqrt_w[:, None])
    z = yz[:, 1]
    foot = z < z.min() + 0.2 * np.ptp(z)
    parity = _parity(ops, shapes, rail_nodes, outline)
    U = nodal_shapes(ops, shapes)[rail_nodes]
    labels = []
    for j in range(shapes.shape[1]):
        vec = np.concatenate([U[:, 0, j], U[:, 1, j], U[:, 2, j]])
        p = pinv @ (sqrt_w * vec)
        fit = A @ p
        energy = W * np.abs(vec) ** 2
        total = energy.sum()
        rigid = float(np.sum(W * np.abs(fit) ** 2) / total)
        shares = energy.reshape(3, n).sum(axis=1) / total
        # share of the rotation about y (u_x = th_y dz)
        pitch = abs(p[4]) ** 2 * np.sum(w * dz**2) / total
        if pitch >= 0.5:
            # Timoshenko's second spectrum, cut-on sqrt(k G A / rho I)
            labels.append("vertical shear-rotation")
        elif shares[0] >= 0.8:
            labels.append("longitudinal" if rigid >= RIGID_SHARE else "longitudinal (higher order)")
        elif parity[j] >= 0:  # vertical family
            if rigid >= RIGID_SHARE:
                labels.append("vertical bending")
            else:
                foot_vertical = energy.reshape(3, n)[2, foot].sum() / total
                labels.append(
                    "foot flapping" if foot_vertical >= 0.5 else "higher order (vertical)"
                )
        elif rigid >= RIGID_SHARE:
            lateral = abs(p[1]) ** 2 * w.sum() + abs(p[5]) ** 2 * np.sum(w * dy**2)
            torsion = abs(p[3]) ** 2 * np.sum(w * (dy**2 + dz**2))
            labels.append("lateral bending" if lateral >= torsion else "torsion")
        else:
            labels.append("web bending")
    return labels


def _rigid_motions(yz: np.ndarray, w: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The rigid section motions (t_x, t_y, t_z, th_x, th_y, th_z) at the nodes (y, z): the map A
    (3 n, 6) of u = t + th x (0, dy, dz), with dy, dz from the mass-weighted centre."""
    c = (w[:, None] * yz).sum(axis=0) / w.sum()
    dy, dz = yz[:, 0] - c[0], yz[:, 1] - c[1]
    n = len(yz)
    one, zero = np.ones(n), np.zeros(n)
    # unknowns (t_x, t_y, t_z, th_x, th_y, th_z): u = t + th x (0, dy, dz)
    A = np.block(
        [
            [one[:, None], zero[:, None], zero[:, None], zero[:, None], dz[:, None], -dy[:, None]],
            [
                zero[:, None],
                one[:, None],
                zero[:, None],
                -dz[:, None],
                zero[:, None],
                zero[:, None],
            ],
            [zero[:, None], zero[:, None], one[:, None], dy[:, None], zero[:, None], zero[:, None]],
        ]
    )
    return A, dy, dz


def physical_receptance(
    ops: WaveguideOperators, waves: WaveSet, loads: np.ndarray, x_m: float = 0.0, axial=None
) -> np.ndarray:
    """Receptance (3 P, 3 P), m/N, in rail axes (x along the rail, y lateral, z up) between the load
    patterns ``loads`` (n_dofs, 3 P: x, y, z at each of P points) at distance ``x_m`` (m).

    Undoes U~_x = i U_x and F~_x = i F_x (docs/theory/rail-waveguide.md#formulation). ``axial`` as
    in
    :func:`~femodal.rail.waves.point_receptance` (for reduced waves and projected loads).

    Parameters
    ----------
    ops : WaveguideOperators
        The operators.
    waves : WaveSet
        The positive-going waves (kappa in rad/m).
    loads : numpy.ndarray
        Load patterns (n_dofs, 3 P), N.
    x_m : float
        Distance from the loads, m.
    axial : numpy.ndarray, optional
        Which load columns are axial.

    Returns
    -------
    numpy.ndarray
        (3 P, 3 P) receptance, m/N.
    """
    tilde = point_receptance(ops, waves, loads, x_m, axial)
    # U = s U~ ; F~ = conj(s) F, so alpha = s alpha~ conj(s)
    s = np.tile([-1j, 1.0, 1.0], np.shape(loads)[1] // 3)
    return s[:, None] * tilde * np.conj(s)[None, :]
