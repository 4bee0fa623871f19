"""Engineering estimates of a wheel mode's radiation efficiency, printed beside the BEM.

- Radial modes radiate like the surface of an infinitely long cylinder of the tread's radius a
  vibrating as cos nθ (Junger & Feit): σ_n = 2 / (π ka |H_n'(ka)|²).
- Axial modes radiate like a thin rigid disc of radius a moving with n nodal diameters: a
  multipole of order n + 1 at low frequency, σ → (ka / ka_n)^{2n+4}, and σ → 1 above
  ka_n = ka_0 + n, written σ = 1 / (1 + (ka_n/ka)^{2n+4}). ka_0 = (27π²/8)^{1/4} ≈ 2.40 makes
  n = 0 the exact low-frequency limit of an oscillating rigid disc, σ = 8 (ka)^4 / (27π²) on
  its two faces; the shift by n puts the cut-on where the circumference holds n wavelengths.

These are estimates of the kind the published wheel formulae are, with femodal's own
coefficients (docs/theory/sound.md#estimates); they are not a substitute for the BEM.
"""

from __future__ import annotations

import numpy as np
from scipy.special import h2vp

__all__ = ["KA_DISC", "axial_mode_estimate", "cylinder_efficiency", "mode_estimate"]

KA_DISC = (27.0 * np.pi**2 / 8.0) ** 0.25


def cylinder_efficiency(n: int, ka: np.ndarray) -> np.ndarray:
    """σ of an infinite cylinder's surface vibrating radially as cos nθ, at ka (-).

    Parameters
    ----------
    n : int
        Circumferential order.
    ka : numpy.ndarray
        Helmholtz number, dimensionless.

    Returns
    -------
    numpy.ndarray
        sigma, dimensionless.
    """
    ka = np.asarray(ka, float)
    return 2.0 / (np.pi * ka * np.abs(h2vp(n, ka)) ** 2)


def axial_mode_estimate(n: int, ka: np.ndarray) -> np.ndarray:
    """σ of a disc moving axially with ``n`` nodal diameters, at ka (-).

    Parameters
    ----------
    n : int
        Nodal diameters.
    ka : numpy.ndarray
        Helmholtz number of the disc, dimensionless.

    Returns
    -------
    numpy.ndarray
        sigma, dimensionless.
    """
    ka = np.asarray(ka, float)
    return 1.0 / (1.0 + ((KA_DISC + n) / ka) ** (2 * n + 4))


def mode_estimate(family: str, n: int, f_hz: np.ndarray, radius_m: float, c_m_s: float):
    """The estimate for a mode of ``family`` (axial, radial; NaN for the others).

    Parameters
    ----------
    family
        The mode's family (``axial``, ``radial``, ``circumferential``, ...).
    n
        Its nodal diameters.
    f_hz
        Frequencies, Hz.
    radius_m
        The wheel's radius, m.
    c_m_s
        Speed of sound, m/s.

    Returns
    -------
    numpy.ndarray
        σ, NaN where no formula applies.
    """
    ka = 2.0 * np.pi * np.asarray(f_hz, float) * radius_m / c_m_s
    if family == "axial":
        return axial_mode_estimate(n, ka)
    if family == "radial":
        return cylinder_efficiency(n, ka)
    return np.full(np.shape(ka), np.nan)
