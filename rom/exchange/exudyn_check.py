"""The natural frequencies of an assembled EXUDYN system by EXUDYN's own eigenvalue analysis (Hz):
how the tests and examples check a body against femodal's basis."""

from __future__ import annotations

import numpy as np

__all__ = ["system_frequencies"]


def system_frequencies(mbs, held: tuple[int, ...] = ()) -> np.ndarray:
    """Natural frequencies (Hz, ascending) of an assembled EXUDYN system by EXUDYN's own
    eigenvalue analysis (``ComputeODE2Eigenvalues``, dense), the coordinates ``held`` fixed.

    Parameters
    ----------
    mbs : exudyn.MainSystem
        The assembled system (SI).
    held : tuple of int
        ODE2 coordinates held fixed.

    Returns
    -------
    numpy.ndarray
        Frequencies, Hz.
    """
    import exudyn as exu  # lazy: EXUDYN loads only when this runs (start-up time)

    values, _ = mbs.ComputeODE2Eigenvalues(
        exu.SimulationSettings(),
        useSparseSolver=False,
        numberOfEigenvalues=0,
        convert2Frequencies=True,
        **({"constrainedCoordinates": list(held)} if held else {}),
    )
    return np.sort(np.abs(values))
