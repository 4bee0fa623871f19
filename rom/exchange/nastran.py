"""A Craig-Bampton body as a Nastran deck: the reduced matrices as DMIG (written with pyyeti).

By default the file is a complete SOL 103 deck (executive and case control, BEGIN BULK ...
ENDDATA) that runs as it is and that pyNastran reads without options:

- without the solid model, its case control selects the DMIG (K2GG = KAAX, M2GG = MAAX,
  B2GG = BAAX): the run gives the body's modes on free masters;
- with the solid model (``geometry``), the case control runs the solid elements, and the DMIG
  stay in the bulk data for the user's own run.

With ``include=True`` the file is bulk data only, for the user's own deck::

    $ case control of the user's run:  K2GG = KAAX   M2GG = MAAX   B2GG = BAAX
    INCLUDE 'wheel.bdf'

Contents: the master GRID (id ``MASTER_GRID``, at the wheel centre on the axle, basic system;
a wheelset's journal body has two, ``MASTER_GRID`` at the right and ``MASTER_GRID + 1`` at the
left bearing centre),
one SPOINT per modal coordinate (``FIRST_SPOINT`` + k, in the order of ``CraigBamptonBody.modes``,
listed in the header comments with label, member and frequency), and the symmetric DMIG matrices
KAAX (N/m, N/rad, ...), MAAX (kg, kg m, kg m^2 and the modal couplings) and BAAX (modal viscous
damping). The master DOFs are GRID components 1-6 (X, Y, Z translations, rotations about them;
Z along the axle).

With ``geometry`` the deck also holds the revolved wheel as a solid model: GRID ``GEOMETRY_GRID``
+ i for node i of :func:`femodal.basis.revolve.revolved_wedge15` (its numbering: section node j at
angle
k is node k n_nodes + j, the wedges' circumferential midside nodes after them), CPENTA (15-node)
elements, one MAT1 and PSOLID per material, the RBE2 ``RBE2_ID`` that ties every hub-bore node to
GRID 1 (a wheelset: RBE2 ``RBE2_ID + k`` ties journal k's bearing seat to its master, an RBE3
with distributing seats), and
one SET1 of GRIDs per boundary part of the section (SID 1, 2, ... in the order the header
lists: e.g. faces, flange, hub_bore, tread) for the user's loads, markers and output.
That solid model and the DMIG are two descriptions of one body: a run uses either the solid
elements (e.g. for its own reduction or stress recovery) or K2GG/M2GG, not both.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.basis.revolve import revolved_wedge15
from femodal.files import atomic_write

from ..craig_bampton import CraigBamptonBody

__all__ = [
    "write_nastran_dmig",
    "MASTER_GRID",
    "FIRST_SPOINT",
    "GEOMETRY_GRID",
    "RBE2_ID",
    "dof_index",
    "RevolvedGeometry",
    "revolved_geometry",
]

MASTER_GRID = 1
FIRST_SPOINT = 1001
GEOMETRY_GRID = 1_000_001
RBE2_ID = 9_000_001


@dataclass(frozen=True)
class RevolvedGeometry:
    """The revolved solid of a basis, for the Nastran deck.

    Attributes
    ----------
    points : numpy.ndarray
        (n, 3), m.
    cells : numpy.ndarray
        CPENTA15 cells (n_cells, 15) as point indices.
    cell_material : numpy.ndarray
        Each cell's material row.
    materials : numpy.ndarray
        (n_materials, 3): E (Pa), nu, rho (kg/m^3).
    interfaces : tuple of numpy.ndarray
        Point indices of each rigid interface (the hub bore, or each journal's seat), in master
        order.
    node_sets : dict of str to numpy.ndarray
        Point indices of each boundary part of the section.
    seat : str
        ``"rigid"`` (RBE2) or ``"distributing"`` (RBE3) interfaces.
    """

    points: np.ndarray
    cells: np.ndarray
    cell_material: np.ndarray
    materials: np.ndarray
    interfaces: tuple[np.ndarray, ...]
    node_sets: dict[str, np.ndarray]
    seat: str = "rigid"
    """How the interfaces meet their masters: ``rigid`` (RBE2) or ``distributing`` (RBE3, equal
    weights on the ring's translations)."""

    @property
    def bore_points(self) -> np.ndarray:
        """The first interface's points (the hub bore of a wheel)."""
        return self.interfaces[0]


def revolved_geometry(basis: ModalBasis, n_theta: int, interface: str = "hub") -> RevolvedGeometry:
    """The basis's section revolved at ``n_theta`` angles
    (:func:`femodal.basis.revolve.revolved_wedge15`); ``interface`` ``"hub"`` (the hub bore) or
    ``"journals"`` (both bearing seats) is what the RBE2s tie to the masters.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Pa, kg/m^3).
    n_theta : int
        Sectors round the ring.
    interface : {"hub", "journals"}
        The interface the masters tie to.

    Returns
    -------
    RevolvedGeometry
        The solid (m).
    """
    points, cells, corners = revolved_wedge15(basis.nodes, basis.triangles, n_theta)
    materials, which = np.unique(basis.element_properties, axis=0, return_inverse=True)
    n_nodes = len(basis.nodes)

    # the ring's points of these section nodes: at every angle, and at the half angles
    def on_ring(section_nodes):
        on_corners = np.flatnonzero(np.isin(corners, section_nodes))
        return np.sort(
            np.concatenate(
                [k * n_nodes + section_nodes for k in range(n_theta)]
                + [n_theta * n_nodes + k * len(corners) + on_corners for k in range(n_theta)]
            )
        )

    sets = {name: on_ring(basis.node_set(name)) for name in basis.node_set_names}
    return RevolvedGeometry(
        points=points,
        cells=cells,
        cell_material=np.tile(which.ravel(), n_theta),
        materials=materials,
        interfaces=(
            tuple(on_ring(basis.node_set(name)) for name in basis.journals.master_names)
            if interface == "journals"
            else (on_ring(np.asarray(basis.interface_nodes)),)
        ),
        node_sets=sets,
        seat=basis.journals.seat if interface == "journals" else "rigid",
    )


def dof_index(body: CraigBamptonBody) -> list[tuple[int, int]]:
    """(grid or SPOINT id, component) of every coordinate of ``body`` (component 0 for SPOINTs).

    Parameters
    ----------
    body : CraigBamptonBody
        The body.

    Returns
    -------
    list of tuple of (int, int)
        (id, component) per coordinate (no units).
    """
    return [(MASTER_GRID + k, c) for k in range(body.n_boundary // 6) for c in range(1, 7)] + [
        (FIRST_SPOINT + k, 0) for k in range(body.n_modes)
    ]


def write_nastran_dmig(
    body: CraigBamptonBody,
    path: str | Path,
    title: str = "femodal wheel",
    geometry: RevolvedGeometry | None = None,
    include: bool = False,
) -> None:
    """Write ``body`` (and the solid ``geometry``) as a SOL 103 deck, or as bulk data only with
    ``include`` (module docstring), atomically.

    Parameters
    ----------
    body : CraigBamptonBody
        The reduced body (kg, N/m, N s/m).
    path : str or Path
        The .bdf file.
    title : str
        The deck's title.
    geometry : RevolvedGeometry, optional
        The solid (m), written beside the DMIG.
    include : bool
        Bulk data only, for an INCLUDE.
    """
    import pandas as pd  # lazy: pandas loads only when this runs (start-up time)
    from pyyeti.nastran import bulk  # lazy: pyyeti loads only when this runs (start-up time)

    index = pd.MultiIndex.from_tuples(dof_index(body))
    matrices = {
        name: pd.DataFrame(np.asarray(value, dtype=float), index=index, columns=index)
        for name, value in (
            ("KAAX", body.stiffness_matrix),
            ("MAAX", body.mass_matrix),
            ("BAAX", body.damping_matrix),
        )
    }

    def write(tmp):
        with open(tmp, "w") as f:
            f.write(f"$ {title}: Craig-Bampton body written by femodal (SI units: m, kg, s, N)\n")
            for k, (name, point) in enumerate(zip(body.master_names, body.points)):
                f.write(f"$ master GRID {MASTER_GRID + k} ({name}) at z = {point[2]:.9g} m\n")
            f.write(f"$ mass {body.mass_kg:.9g} kg\n")
            f.write("$ case control: K2GG = KAAX, M2GG = MAAX, B2GG = BAAX\n")
            if not include:
                _case_control(f, title, dmig=geometry is None)
            for k, ((label, member), f_hz) in enumerate(zip(body.modes, body.f_hz)):
                f.write(
                    f"$ SPOINT {FIRST_SPOINT + k}: {label} {member} {f_hz:.6f} Hz (fixed "
                    f"interface)\n"
                )
            masters = MASTER_GRID + np.arange(len(body.points))
            bulk.wtgrids(f, masters, xyz=body.points)
            bulk.wtspoints(f, list(range(FIRST_SPOINT, FIRST_SPOINT + body.n_modes)))
            bulk.wtdmig(f, matrices)
            if geometry is not None:
                _write_geometry(f, geometry, bulk)
            if not include:
                f.write(f"EIGRL,{EIGRL_ID},,,{body.n_modes + 6 * len(body.points)}\n")
                f.write("ENDDATA\n")

    atomic_write(Path(path), write)


EIGRL_ID = 1


def _case_control(f, title: str, dmig: bool) -> None:
    """Executive and case control of the SOL 103 deck, up to BEGIN BULK."""
    f.write("SOL 103\nCEND\n")
    f.write(f"TITLE = {title[:64]}\nECHO = NONE\nMETHOD = {EIGRL_ID}\n")
    if dmig:
        f.write("K2GG = KAAX\nM2GG = MAAX\nB2GG = BAAX\n")
    f.write("DISPLACEMENT(PLOT) = ALL\nBEGIN BULK\n")


def _write_geometry(f, g: RevolvedGeometry, bulk) -> None:
    f.write(
        f"$ solid model: {len(g.points)} GRIDs from {GEOMETRY_GRID}, {len(g.cells)} CPENTA (15 "
        f"nodes), {'RBE3' if g.seat == 'distributing' else 'RBE2'} {RBE2_ID}.. from each "
        "interface (hub bore or bearing seat) to its master GRID\n"
    )
    bulk.wtgrids(f, GEOMETRY_GRID + np.arange(len(g.points)), xyz=g.points)
    for k, (E, nu, rho) in enumerate(g.materials):
        bulk.wtcard8(f, ["MAT1", k + 1, float(E), "", float(nu), float(rho)])
        bulk.wtcard8(f, ["PSOLID", k + 1, k + 1])
    ids = GEOMETRY_GRID + g.cells
    for e, (nodes, pid) in enumerate(zip(ids, g.cell_material + 1)):
        f.write(
            ("CPENTA  " + "%8d" * 8 + "\n        " + "%8d" * 8 + "\n        %8d\n")
            % (e + 1, pid, *nodes)
        )
    for k, points in enumerate(g.interfaces):
        if g.seat == "distributing":  # the master is the seat's mean motion
            bulk.wtrbe3(f, RBE2_ID + k, MASTER_GRID + k, 123456, [123, GEOMETRY_GRID + points])
        else:
            bulk.wtrbe2(f, RBE2_ID + k, MASTER_GRID + k, 123456, GEOMETRY_GRID + points)
    for sid, (name, points) in enumerate(g.node_sets.items(), start=1):
        f.write(f"$ SET1 {sid}: {name} ({len(points)} GRIDs)\n")
        fields = ["SET1", sid, *(GEOMETRY_GRID + points).tolist()]
        lines = [fields[:9]] + [[""] + fields[i : i + 8] for i in range(9, len(fields), 8)]
        f.write(
            "".join(
                "".join(f"{v:<8}" if isinstance(v, str) else f"{v:8d}" for v in line).rstrip()
                + "\n"
                for line in lines
            )
        )
