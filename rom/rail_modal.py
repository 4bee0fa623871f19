"""The modal sum of one rail direction (SI units): its modes as a record, each mode's mobility per
unit shape product, the point mobility of the sum and the peaks it is fitted from."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .statespace import ModalModel, modal_model

__all__ = ["RailModes", "modal_factors", "modal_mobility", "peak_frequencies"]


@dataclass(frozen=True)
class RailModes:
    """Modal parameters of one direction of a rail ROM.

    Attributes
    ----------
    f_hz : tuple of float
        Natural frequencies, Hz.
    phi : tuple of float
        Shapes, kg^-1/2.
    zeta : tuple of float
        Damping ratios, dimensionless.
    n_extra : int
        The last entries that are the extra high-frequency modes.
    """

    f_hz: tuple[float, ...]
    phi: tuple[float, ...]
    zeta: tuple[float, ...]
    n_extra: int = 1

    def model(self, direction: str) -> ModalModel:
        """A :class:`ModalModel` with one output named ``direction``."""
        labels = [f"rail {direction}: {f:.0f} Hz" for f in self.f_hz]
        return modal_model(self.f_hz, self.zeta, np.array([self.phi]), (direction,), labels)


def modal_factors(f_hz, f_n, zeta) -> np.ndarray:
    """Mobility of each mass-normalised mode per unit shape product, i w / (w_k^2 - w^2 + 2 i zeta_k
    w_k w) (s/kg), shape (n_f, n_modes).

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    f_n : array_like
        Natural frequencies, Hz.
    zeta : array_like
        Damping ratios, dimensionless.

    Returns
    -------
    numpy.ndarray
        (n_f, n_modes), s/kg.
    """
    w = 2 * np.pi * np.asarray(f_hz, dtype=float)[:, None]
    wn = 2 * np.pi * np.asarray(f_n, dtype=float)[None]
    return 1j * w / (wn**2 - w**2 + 2j * np.asarray(zeta)[None] * w * wn)


def modal_mobility(f_hz, f_n, phi, zeta) -> np.ndarray:
    """Point mobility of a modal sum (s/kg), shape (n_f,).

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    f_n : array_like
        Natural frequencies, Hz.
    phi : array_like
        Shapes, kg^-1/2.
    zeta : array_like
        Damping ratios, dimensionless.

    Returns
    -------
    numpy.ndarray
        (n_f,) mobility, s/kg.
    """
    return modal_factors(f_hz, f_n, zeta) @ np.asarray(phi, dtype=float) ** 2


def peak_frequencies(f_hz, Y, max_peaks: int = 4) -> np.ndarray:
    """Frequencies (Hz) of the most prominent peaks of |Y|, ascending.

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    Y : numpy.ndarray
        Mobility, s/kg.
    max_peaks : int
        Peaks kept.

    Returns
    -------
    numpy.ndarray
        Peak frequencies, Hz.
    """
    logY = np.log(np.abs(np.asarray(Y)))
    from scipy.signal import find_peaks  # lazy: scipy.signal costs 0.5 s of start-up

    idx, props = find_peaks(logY, prominence=0.02)
    if len(idx) == 0:
        return np.array([])
    best = idx[np.argsort(props["prominences"])[::-1][:max_peaks]]
    return np.sort(np.asarray(f_hz)[best])
