"""A wheel basis as an EXUDYN flexible body (floating frame of reference, reduced order).

The basis's fixed-interface (clamped) modes are expanded onto the revolved 15-node wedge mesh
(:func:`femodal.revolve.revolved_wedge15`, its node numbering) and handed to EXUDYN's FEM
interface with the 3D consistent mass matrix assembled on that mesh (:mod:`femodal.wedge`); EXUDYN
computes its floating-frame invariants (mass, centre of mass, inertia, modal coupling) from them.
The reduced stiffness is diagonal, omega_k^2 times the modal mass on the 3D mesh, so that the body
clamped at its frame has the basis's frequencies. The frame sits at the origin of the section
coordinates on the axle, with Z along the axle; the modes are clamped at the hub bore, so the frame
is the hub.

No stiffness matrix of the 3D mesh is assembled: EXUDYN only uses Phi^T K Phi, which the modes give.
EXUDYN's skew-matrix helper loops in Python over every node and mode (23 s of the example's 37);
while the body is built it is replaced by :func:`skew_matrix`, which returns the same array.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.sparse as sp

from femodal.basis import ModalBasis
from femodal.errors import InputError
from femodal.revolve import default_angles, member_list, min_angles, revolved_shape, revolved_wedge15
from femodal.wedge import wedge15_mass_matrix

from .craig_bampton import require_hub_interface

__all__ = ["exudyn_body", "write_exudyn_body", "skew_matrix"]


def skew_matrix(v: np.ndarray) -> np.ndarray:
    """EXUDYN's ``ComputeSkewMatrix``, vectorised: for a vector of n points (3 n,) the (3 n, 3) stack
    of their cross-product matrices; for a matrix (3 n, m) the (3 n, 3 m) one, column by column."""
    v = np.asarray(v, dtype=float)
    single = v.ndim == 1
    V = v.reshape(-1, 3, 1) if single else v.reshape(-1, 3, v.shape[1])  # (n, 3, m)
    x, y, z = V[:, 0], V[:, 1], V[:, 2]
    zero = np.zeros_like(x)
    S = np.stack([np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)], 1)  # (n, 3, m, 3)
    return S.reshape(-1, 3) if single else S.reshape(V.shape[0] * 3, -1)


def exudyn_body(basis: ModalBasis, n_theta: int | None = None, f_max_hz: float | None = None):
    """EXUDYN's ``ObjectFFRFreducedOrderInterface`` of the basis's clamped modes (module docstring);
    ``n_theta`` defaults to :func:`femodal.revolve.default_angles`."""
    from exudyn.FEM import FEMinterface, ObjectFFRFreducedOrderInterface

    require_hub_interface(basis)
    n_theta = default_angles(basis.n_max) if n_theta is None else int(n_theta)
    if n_theta < min_angles(basis.n_max):
        raise InputError(f"--n-theta {n_theta}: the basis has harmonics up to n = {basis.n_max}; give at least "
                         f"{min_angles(basis.n_max)} angles.")
    points, cells, corners = revolved_wedge15(basis.nodes, basis.triangles, n_theta)
    scalar, _ = wedge15_mass_matrix(points, cells, np.tile(basis.element_properties[:, 2], n_theta))
    members = [(i, m) for i, m in member_list(basis) if f_max_hz is None or basis.f_hz[i] <= f_max_hz]
    fem = FEMinterface()
    fem.nodes = {"Position": points}
    fem.massMatrix = sp.kron(scalar, sp.eye(3)).tocsr()  # EXUDYN's coordinates: x, y, z of node 0, then node 1, ...
    fem.stiffnessMatrix = sp.csr_matrix(fem.massMatrix.shape)
    fem.modeBasis = {"matrix": np.column_stack([revolved_shape(basis, i, m, n_theta, corners).ravel() for i, m in members])}
    fem.surface = []
    fem.postProcessingModes = {}
    import exudyn.FEM

    slow = exudyn.FEM.ComputeSkewMatrix
    exudyn.FEM.ComputeSkewMatrix = skew_matrix
    try:
        body = ObjectFFRFreducedOrderInterface(fem, rigidBodyNodeType="NodeType.RotationRxyz")
    finally:
        exudyn.FEM.ComputeSkewMatrix = slow
    omega = 2 * np.pi * np.array([basis.f_hz[i] for i, _ in members])
    body.stiffnessMatrixReduced = np.diag(omega**2 * np.diag(body.massMatrixReduced))
    return body


def write_exudyn_body(body, path: str | Path) -> None:
    """Save the body with EXUDYN's own ``SaveToFile`` as ``.npz`` (read it back with
    ``ObjectFFRFreducedOrderInterface().LoadFromFile(path)``); written beside the target and renamed."""
    import os
    import tempfile

    path = Path(path)
    if path.suffix != ".npz":
        raise InputError(f"--out {path}: an EXUDYN body file ends in .npz.")
    with tempfile.TemporaryDirectory(dir=path.parent, prefix=f".{path.name}.") as tmp:
        staged = Path(tmp) / path.name
        body.SaveToFile(str(staged))
        os.replace(staged, path)
