"""A Craig-Bampton body's reduced matrices as a binary Nastran OP4 file (pyyeti)."""

from __future__ import annotations

from pathlib import Path

from femodal.files import atomic_write

from ..craig_bampton import CraigBamptonBody

__all__ = ["write_op4"]


def write_op4(body: CraigBamptonBody, path: str | Path) -> None:
    """Write the reduced KAAX, MAAX and BAAX as a binary OP4 file, atomically.

    Parameters
    ----------
    body : CraigBamptonBody
        The reduced body; coordinates as in :class:`~femodal.rom.craig_bampton.CraigBamptonBody`
        (master X, Y, Z, RX, RY, RZ, then the modal coordinates).
    path : str or Path
        The .op4 file to write. Units: N/m, kg and N s/m (rotations: N m/rad, kg m^2).
    """
    from pyyeti.nastran import op4  # lazy: pyyeti loads only when this runs (start-up time)

    matrices = {
        "KAAX": body.stiffness_matrix,
        "MAAX": body.mass_matrix,
        "BAAX": body.damping_matrix,
    }
    atomic_write(Path(path), lambda tmp: op4.write(str(tmp), matrices, binary=True))
