"""Universal files (pyuff) of a wheel basis: the measurement grid, mode shapes and FRFs (SI units).

Layout written by :func:`write_uff`: dataset 2411 with the nodes (section outline points revolved
to ``n_theta`` angles, node number 1 + angle * n_section + point), one dataset 55 per 3D mode
member (normal mode, modal mass 1 kg, viscous damping ratio; pairs give an S and an A member), and
optionally datasets 58 with contact-point FRFs.
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.basis.revolve import boundary_nodes, member_list, mode_displacement, revolved_points
from femodal.errors import InputError
from femodal.files import atomic_write

__all__ = ["uff_points", "fe_member_shapes", "write_uff", "UFF_FRF"]


def uff_points(
    basis: ModalBasis, n_theta: int = 16, max_section_points: int = 40
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(section node indices, angles in rad, 3D points in metres) of the exported measurement
    grid.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m).
    n_theta : int
        Angles round the wheel.
    max_section_points : int
        Section points on its outline.

    Returns
    -------
    tuple of numpy.ndarray
        Node indices, angles (rad) and points (n, 3) in m.
    """
    if n_theta < 1:
        raise InputError(f"n_theta = {n_theta} must be at least 1.")
    nodes = boundary_nodes(basis.triangles, max_section_points)
    theta = 2 * np.pi * np.arange(n_theta) / n_theta
    return nodes, theta, revolved_points(basis.nodes[nodes], theta)


def fe_member_shapes(
    basis: ModalBasis, nodes: np.ndarray, theta: np.ndarray
) -> tuple[list[tuple[int, str]], np.ndarray]:
    """Every 3D mode member's displacement at the grid (section node indices ``nodes``, angles
    ``theta`` in rad), shape (n_members, n_points, 3), kg^-1/2.

    Parameters
    ----------
    basis : ModalBasis
        The basis (kg^-1/2).
    nodes : numpy.ndarray
        Section node indices.
    theta : numpy.ndarray
        Angles, rad.

    Returns
    -------
    tuple
        The (mode, member) list and the shapes (n_members, n_points, 3), kg^-1/2.
    """
    members = member_list(basis)
    return members, np.stack([mode_displacement(basis, i, theta, m, nodes) for i, m in members])


UFF_FRF = 4
"""UFF 58 function type of a frequency response function (1 would be a time response). Abscissa
specific data type 18 (frequency, Hz), ordinate 11 (velocity, m/s) over 13 (excitation force, N)."""


_IDS = dict(id2="NONE", id3="NONE", id4="NONE", id5="NONE")
_MODE_FIELDS = dict(
    model_type=1,
    analysis_type=2,
    data_ch=2,
    spec_data_type=8,
    data_type=2,
    n_data_per_node=3,
    load_case=1,
    modal_damp_his=0.0,
)
"""Dataset 55: a normal mode (analysis type 2) of displacements (3 per node)."""
_FRF_FIELDS = dict(
    func_type=UFF_FRF,
    rsp_node=1,
    ref_node=1,
    spec_data_type=11,
    abscissa_spec_data_type=18,
    abscissa_len_unit_exp=0,
    abscissa_force_unit_exp=0,
    abscissa_axis_units_lab="Hz",
    ordinate_spec_data_type=11,
    ordinate_len_unit_exp=1,
    ordinate_force_unit_exp=0,
    ordinate_axis_units_lab="m/s",
    orddenom_spec_data_type=13,
    orddenom_len_unit_exp=0,
    orddenom_force_unit_exp=1,
    orddenom_axis_units_lab="N",
)
"""Dataset 58: a mobility, velocity (m/s) over force (N) against frequency (Hz)."""


def write_uff(
    basis: ModalBasis,
    path: str | Path,
    *,
    n_theta: int = 16,
    max_section_points: int = 40,
    frf: tuple[np.ndarray, np.ndarray, Sequence[str]] | None = None,
) -> None:
    """Write nodes (2411), mode shapes (55) and optional FRFs (58) to a universal file, atomically.

    ``frf`` = (f_hz (n_f,), Y (n_f, n, n) mobility in m/(s N), names of the n directions); the
    FRFs are written at node 1 with direction codes 1..6 of the names' last character.

    Parameters
    ----------
    basis : ModalBasis
        The basis (Hz, kg^-1/2).
    path : str or Path
        The universal file.
    n_theta : int
        Angles of the grid.
    max_section_points : int
        Section points of the grid.
    frf : tuple, optional
        (f_hz, Y, names): Hz, m/(s N), direction names.
    """
    import pyuff  # lazy: pyuff (and its pandas) only when a universal file is written

    nodes, theta, pts = uff_points(basis, n_theta, max_section_points)
    node_nums = np.arange(1, len(pts) + 1)
    members, shapes = fe_member_shapes(basis, nodes, theta)
    zeros, ones = np.zeros(len(pts), int), np.ones(len(pts), int)
    sets = [
        pyuff.prepare_2411(
            node_nums=node_nums,
            def_cs=zeros,
            disp_cs=zeros,
            color=ones,
            x=pts[:, 0],
            y=pts[:, 1],
            z=pts[:, 2],
        )
    ]
    for k, (i, member) in enumerate(members):
        sets.append(
            pyuff.prepare_55(
                id1=f"femodal {basis.label[i]} {member}",
                **_IDS,
                **_MODE_FIELDS,
                r1=shapes[k, :, 0],
                r2=shapes[k, :, 1],
                r3=shapes[k, :, 2],
                node_nums=node_nums,
                mode_n=k + 1,
                freq=float(basis.f_hz[i]),
                modal_m=float(basis.modal_mass_kg[i]),
                modal_damp_vis=float(basis.damping_ratio[i]),
            )
        )
    if frf is not None:
        sets += _frf_sets(pyuff, *frf)

    def write(tmp):
        Path(tmp).unlink()  # pyuff appends to existing files
        pyuff.UFF(tmp).write_sets(sets, mode="add")

    atomic_write(Path(path), write)


def _frf_sets(pyuff, f: np.ndarray, Y: np.ndarray, names: Sequence[str]) -> list[dict]:
    """One 58 set per pair of directions: mobility ``Y`` (n_f, n, n) in m/(s N) at ``f`` (Hz)."""
    sets = []
    for a, ra in enumerate(names):
        for b, rb in enumerate(names):
            sets.append(
                pyuff.prepare_58(
                    id1=f"femodal mobility {ra}/{rb}",
                    **_IDS,
                    **_FRF_FIELDS,
                    rsp_dir=int(str(ra)[-1]),
                    ref_dir=int(str(rb)[-1]),
                    data=np.asarray(Y[:, a, b], dtype=complex),
                    x=np.asarray(f, dtype=float),
                )
            )

    return sets
