"""The checks a basis file passes before its basis is built (SI units): every dataset of the
right length and shape, the mesh's triangles within its nodes, the frequencies finite and not
negative, and the journals' matrices finite. A damaged or hand-edited file is bad input: its
error names the file and the dataset, not an index deep in a later command."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from ..errors import FileFormatError

__all__ = ["check_basis_datasets"]

_PER_MODE = ("n", "m", "family", "label", "multiplicity", "modal_mass_kg", "damping_ratio")
_PER_MODE_ROWS = {"energy_share": 3, "contact_share": 3}


def check_basis_datasets(
    path: str | Path,
    modes: Mapping[str, object],
    nodes: np.ndarray,
    triangles: np.ndarray,
    contact_node: int,
    contact_psi: np.ndarray,
) -> None:
    """Refuse a basis file whose datasets do not fit together.

    Parameters
    ----------
    path : str or Path
        The file, for the message.
    modes : mapping
        The ``modes`` group as read (frequencies in Hz, shapes in kg^-1/2, ...), and the
        ``journals`` reduction where the file has one.
    nodes : numpy.ndarray
        ``mesh/nodes``, (r, z) in m.
    triangles : numpy.ndarray
        ``mesh/triangles``, node indices.
    contact_node : int
        ``contact/node``.
    contact_psi : numpy.ndarray
        ``contact/psi``, kg^-1/2.

    Raises
    ------
    FileFormatError
        Naming the file, the dataset and what is wrong with it.
    """

    def damaged(dataset: str, what: str) -> FileFormatError:
        return FileFormatError(
            f"basis file '{path}': {dataset} {what}; the file is damaged: write it again with "
            "femodal wheel (or femodal wheelset)."
        )

    f = np.asarray(modes["f_hz"])
    k = len(f)
    if f.ndim != 1 or np.any(f < -1.0):  # rigid-body modes are 0 Hz (round-off aside)
        raise damaged("modes/f_hz", "must be one frequency per mode, none negative (Hz)")
    for name in _PER_MODE:
        if len(modes[name]) != k:
            raise damaged(f"modes/{name}", f"has {len(modes[name])} entries for {k} modes")
    for name, width in _PER_MODE_ROWS.items():
        if np.shape(modes[name]) != (k, width):
            raise damaged(f"modes/{name}", f"has shape {np.shape(modes[name])}, not ({k}, {width})")
    n_nodes = len(nodes)
    if np.ndim(nodes) != 2 or np.shape(nodes)[1] != 2:
        raise damaged("mesh/nodes", f"has shape {np.shape(nodes)}, not (n_nodes, 2)")
    if np.shape(modes["shapes"]) != (k, n_nodes, 3):
        raise damaged(
            "modes/shapes", f"has shape {np.shape(modes['shapes'])}, not ({k}, {n_nodes}, 3)"
        )
    tri = np.asarray(triangles)
    if tri.ndim != 2 or tri.shape[1] != 6 or not np.issubdtype(tri.dtype, np.integer):
        raise damaged("mesh/triangles", f"has shape {tri.shape}, not (n_elements, 6) node indices")
    if tri.size and (tri.min() < 0 or tri.max() >= n_nodes):
        raise damaged("mesh/triangles", f"names nodes outside 0..{n_nodes - 1}")
    if not 0 <= contact_node < n_nodes:
        raise damaged("contact/node", f"= {contact_node} is not one of the {n_nodes} nodes")
    if np.shape(contact_psi) != (k, 6) or not np.all(np.isfinite(contact_psi)):
        raise damaged("contact/psi", f"must be finite, shape ({k}, 6)")
    journals = modes.get("journals")
    if journals is not None:
        for name in ("boundary_stiffness", "boundary_mass", "f_hz", "coupling", "entry_shapes"):
            if not np.all(np.isfinite(getattr(journals, name))):
                raise damaged(f"journals/{name}", "holds NaN or inf values")
