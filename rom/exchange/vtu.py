"""The revolved wheel with its mode shapes as a VTU file (meshio), for ParaView and pyvista."""

from __future__ import annotations

from pathlib import Path

import meshio
import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.basis.revolve import member_list, mode_displacement, revolved_points, revolved_wedges
from femodal.errors import InputError
from femodal.files import atomic_write

__all__ = ["write_vtu"]


def write_vtu(basis: ModalBasis, path: str | Path, n_theta: int = 28) -> None:
    """The revolved 3D wheel with one point-data vector field per 3D mode member, named by its
    index, label, member and frequency (``mode012_(4,0)_S_1772.9Hz``, kg^-1/2), atomically.

    Wedges join the section's corner triangles at ``n_theta`` angles, so only the corner nodes are
    written (the midside nodes would be unused points); coordinates (m) and shapes are single
    precision and the appended binary data is zlib-compressed (shapes hardly compress: 4 bytes per
    value is the floor). Point k * n_corner + j is corner node j at angle 2 pi k / n_theta.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, kg^-1/2).
    path : str or Path
        The .vtu file.
    n_theta : int
        Angles round the ring.
    """
    if n_theta < 3:
        raise InputError(f"n_theta = {n_theta} must be at least 3 for a closed ring.")
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    corners = np.unique(basis.triangles[:, :3])
    renumber = np.full(len(basis.nodes), -1)
    renumber[corners] = np.arange(len(corners))
    points = revolved_points(basis.nodes[corners], theta).astype(np.float32)
    cells = revolved_wedges(renumber[basis.triangles[:, :3]], len(corners), n_theta)
    data = {
        f"mode{i:03d}_{basis.label[i]}_{m}_{basis.f_hz[i]:.1f}Hz": mode_displacement(
            basis, i, theta, m, nodes=corners
        ).astype(np.float32)
        for i, m in member_list(basis)
    }
    mesh = meshio.Mesh(points, [("wedge", cells)], point_data=data)
    atomic_write(
        Path(path),
        lambda tmp: meshio.write(tmp, mesh, file_format="vtu", binary=True, compression="zlib"),
    )
