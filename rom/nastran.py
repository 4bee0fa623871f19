"""A Craig-Bampton body as Nastran bulk data: the reduced matrices as DMIG (written with pyyeti).

The file is bulk data only (a punch-style include), meant for a superelement or a direct matrix
input run::

    $ case control of the user's run:  K2GG = KAAX   M2GG = MAAX   B2GG = BAAX
    INCLUDE 'wheel.bdf'

Contents: the master GRID (id ``MASTER_GRID``, at the wheel centre on the axle, basic system),
one SPOINT per modal coordinate (``FIRST_SPOINT`` + k, in the order of ``CraigBamptonBody.modes``,
listed in the header comments with label, member and frequency), and the symmetric DMIG matrices
KAAX (N/m, N/rad, ...), MAAX (kg, kg m, kg m^2 and the modal couplings) and BAAX (modal viscous
damping). The master DOFs are GRID components 1-6 (X, Y, Z translations, rotations about them;
Z along the axle). Geometry (GRIDs and solid elements of the revolved wheel) is not written.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from femodal.files import atomic_write

from .craig_bampton import CraigBamptonBody

__all__ = ["write_nastran_dmig", "MASTER_GRID", "FIRST_SPOINT", "dof_index"]

MASTER_GRID = 1
FIRST_SPOINT = 1001


def dof_index(body: CraigBamptonBody) -> list[tuple[int, int]]:
    """(grid or SPOINT id, component) of every coordinate of ``body`` (component 0 for SPOINTs)."""
    return [(MASTER_GRID, c) for c in range(1, 7)] + [(FIRST_SPOINT + k, 0) for k in range(body.n_modes)]


def write_nastran_dmig(body: CraigBamptonBody, path: str | Path, title: str = "femodal wheel") -> None:
    """Write ``body`` as bulk data (module docstring), atomically."""
    import pandas as pd
    from pyyeti.nastran import bulk

    index = pd.MultiIndex.from_tuples(dof_index(body))
    matrices = {name: pd.DataFrame(np.asarray(value, dtype=float), index=index, columns=index)
                for name, value in (("KAAX", body.stiffness_matrix), ("MAAX", body.mass_matrix), ("BAAX", body.damping_matrix))}

    def write(tmp):
        with open(tmp, "w") as f:
            f.write(f"$ {title}: Craig-Bampton body written by femodal (SI units: m, kg, s, N)\n")
            f.write(f"$ master GRID {MASTER_GRID} at z = {body.master_point_m[2]:.9g} m; mass {body.mass_kg:.9g} kg\n")
            f.write("$ case control: K2GG = KAAX, M2GG = MAAX, B2GG = BAAX\n")
            for k, ((label, member), f_hz) in enumerate(zip(body.modes, body.f_hz)):
                f.write(f"$ SPOINT {FIRST_SPOINT + k}: {label} {member} {f_hz:.6f} Hz (fixed interface)\n")
            bulk.wtgrids(f, [MASTER_GRID], xyz=np.atleast_2d(body.master_point_m))
            bulk.wtspoints(f, list(range(FIRST_SPOINT, FIRST_SPOINT + body.n_modes)))
            bulk.wtdmig(f, matrices)

    atomic_write(Path(path), write)
