"""The free-interface form of a Craig-Bampton body (SI units): the body's six rigid-body motions,
its kept free flexible modes and six residual attachment modes per master node, for multibody codes
that take free-interface bodies (docs/theory/roms.md)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh

from femodal.errors import InputError

from .craig_bampton import CraigBamptonBody, rigid_map

__all__ = ["FreeInterfaceBody", "free_interface_body"]


@dataclass(frozen=True, kw_only=True)
class FreeInterfaceBody:
    """The free-interface form of a body.

    Its coordinates are the body's 6 rigid-body motions, the kept free flexible modes and 6
    residual attachment modes per master node.

    Attributes
    ----------
    mass_matrix, stiffness_matrix, damping_matrix : numpy.ndarray
        (n, n): kg, N/m and N s/m (and their rotational kin).
    master : numpy.ndarray
        (6 n_masters, n): each master node's (X, Y, Z, RX, RY, RZ) from the coordinates, m and
        rad per coordinate.
    free_hz : numpy.ndarray
        The kept free modes' frequencies, Hz.
    """

    mass_matrix: np.ndarray
    stiffness_matrix: np.ndarray
    damping_matrix: np.ndarray
    master: np.ndarray
    free_hz: np.ndarray

    def receptance(self, f_hz) -> np.ndarray:
        """Receptance between the master DOFs per frequency, m/N and rad/(N m), shape
        (n_f, 6 n_masters, 6 n_masters)."""
        w = 2 * np.pi * np.atleast_1d(np.asarray(f_hz, dtype=float))
        return np.array(
            [
                self.master
                @ np.linalg.solve(
                    self.stiffness_matrix + 1j * x * self.damping_matrix - x**2 * self.mass_matrix,
                    self.master.T,
                )
                for x in w
            ]
        )


def free_interface_body(body: CraigBamptonBody, n_free: int) -> FreeInterfaceBody:
    """Free modes plus residual attachment modes at the master nodes, from a Craig-Bampton body
    (a wheel's hub, or a wheelset's two journals).

    The free modes are the body's own eigenvectors with its masters free (the wheel free in
    space with its rigid hub, the free-free wheelset); the residual attachment modes are the
    inertia-relieved static responses to unit master loads less what the ``n_free`` kept modes
    carry, so that the static flexibility between the masters stays exact. All of it lives in
    the Craig-Bampton subspace: a change of coordinates, with the same physics, for codes that
    want free-interface bodies.

    Parameters
    ----------
    body : CraigBamptonBody
        The Craig-Bampton body (kg, N/m).
    n_free : int
        Free flexible modes kept.

    Returns
    -------
    FreeInterfaceBody
        The same body in free-interface coordinates (kg, N/m, N s/m).
    """
    K, M = body.stiffness_matrix, body.mass_matrix
    nb = body.n_boundary
    w2, V = eigh(K, M)
    flexible = V[:, 6:]
    if not 0 < n_free <= flexible.shape[1] - nb:
        raise InputError(
            f"n_free = {n_free} must be between 1 and {flexible.shape[1] - nb} (the body's "
            f"flexible modes, less {nb} for the residual attachment modes)."
        )
    lam = w2[6:]
    # the masters moving together, no deformation (the constraint modes of a rigid motion of
    # the masters are that rigid motion): exact rigid-body motions
    rigid = np.zeros((len(K), 6))
    rigid[:nb] = rigid_map(body.points)
    kept, rest = flexible[:, :n_free], flexible[:, n_free:]
    residual = rest @ (rest[:nb].T / lam[n_free:, None])  # G_res e_d for unit master loads d
    T = np.hstack([rigid, kept, residual])
    zeta = (
        np.interp(
            np.sqrt(np.clip(lam[:n_free], 0, None)) / (2 * np.pi), body.f_hz, body.damping_ratio
        )
        if body.n_modes
        else []
    )
    C = T.T @ body.damping_matrix @ T
    # modal damping on the free modes
    C[6 : 6 + n_free, 6 : 6 + n_free] = np.diag(2 * np.asarray(zeta) * np.sqrt(lam[:n_free]))
    return FreeInterfaceBody(
        mass_matrix=T.T @ M @ T,
        stiffness_matrix=T.T @ K @ T,
        damping_matrix=C,
        master=T[:nb],
        free_hz=np.sqrt(np.clip(lam[:n_free], 0, None)) / (2 * np.pi),
    )
