"""What the mode classification reads off a mode's measurements: the nodal circles counted along
the section's radial mid-line (SI units; docs/guide/labels.md). The measurements themselves
(energies by region and part, the rim's rigid motion, the mid-line profile) are the FE solve's:
:mod:`femodal.fe.measures`.
"""

from __future__ import annotations

import numpy as np

from ..deprecation import moved_names

__all__ = ["ZERO_SHARE", "count_nodal_circles"]

ZERO_SHARE = 0.05
"""Amplitudes below this share of the mode's largest displacement count as zero."""


def count_nodal_circles(values: np.ndarray, reference: float | None = None) -> int:
    """Sign changes of ``values`` along a line, ignoring entries below ZERO_SHARE of
    ``reference`` (the mode's largest displacement; the line's own peak when None).

    Parameters
    ----------
    values : numpy.ndarray
        A displacement along a line (the axial displacement along the radial mid-line), kg^-1/2.
    reference : float, optional
        The amplitude that counts as the mode's size, kg^-1/2.

    Returns
    -------
    int
        The sign changes, a count (dimensionless).
    """
    peak = np.abs(values).max() if reference is None else reference
    if peak == 0:
        return 0
    signs = np.sign(values[np.abs(values) > ZERO_SHARE * peak])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


# the measurements moved to the FE solve's side in 0.2: their old names are served from there
__getattr__ = moved_names(__name__, None, "femodal.fe.measures")
