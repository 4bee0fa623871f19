"""Stability criteria the squeal models share (SI units): the Hurwitz determinants of a quartic and
the record of a critical friction."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["CriticalFriction", "hurwitz_quartic"]


@dataclass(frozen=True)
class CriticalFriction:
    """The lowest |mu| at which the system is unstable.

    Attributes
    ----------
    mu : float
        The friction coefficient, dimensionless.
    f_hz : float
        The unstable root's frequency, Hz.
    sign : float
        The sign of mu (+1 or -1: the direction of the friction force) that destabilises.
    """

    mu: float
    f_hz: float
    sign: float = 1.0


def hurwitz_quartic(a3, a2, a1, a0) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Hurwitz determinants (H1, H2, H3, H4) of s^4 + a3 s^3 + a2 s^2 + a1 s + a0; stable iff all >
    0.

    Parameters
    ----------
    a3, a2, a1, a0 : array_like
        Coefficients, 1/s^k for s^(4-k).

    Returns
    -------
    tuple of numpy.ndarray
        H1 to H4 (their products' units); stable iff all > 0.
    """
    H2 = a3 * a2 - a1
    H3 = a1 * H2 - a3**2 * a0
    return np.asarray(a3), np.asarray(H2), np.asarray(H3), np.asarray(a0)
