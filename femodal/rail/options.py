"""The options of a rail sweep (SI units): the band, the number of frequencies and waves, the decay
limit and the contact angle, their checks, and the frequencies whose full-model waves build the
reduced basis."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..limits import MAX_FREQUENCIES, require_band

__all__ = ["RailSolve", "SAMPLE_SPACING_HZ", "check_rail_solve", "sample_frequencies"]


@dataclass(frozen=True, kw_only=True)
class RailSolve:
    """Frequency range (Hz), number of frequencies and waves, tracking threshold (dB/m), contact
    angle (deg).

    Attributes
    ----------
    f_min_hz, f_max_hz
        The frequency range of the dispersion and the mobilities, Hz.
    n_frequencies
        Frequencies, evenly spaced over the range.
    n_waves
        Positive-going waves kept at each frequency (the least decaying).
    max_decay_db_per_m
        Waves decaying faster than this are not tracked, dB/m.
    contact_angle_deg
        Angle of the contact force on the crown from the vertical, degrees.
    """

    f_min_hz: float = 10.0
    f_max_hz: float = 6000.0
    n_frequencies: int = 400
    n_waves: int = 12
    max_decay_db_per_m: float = 30.0
    contact_angle_deg: float = 0.0


SAMPLE_SPACING_HZ = 1500.0
"""At least one full-model wave sample per this much of the frequency range (four for 10 Hz-6
kHz)."""


def check_rail_solve(s: RailSolve, where: str = "solve") -> RailSolve:
    """``s`` if valid, else an InputError naming ``[where] field`` and the fix.

    Parameters
    ----------
    s : RailSolve
        The sweep's options (Hz, dB/m, degrees).
    where : str
        The job table, for the message.

    Returns
    -------
    RailSolve
        ``s`` itself (SI units unchanged).
    """
    if not (0 < s.f_min_hz < s.f_max_hz):
        raise InputError(
            f"[{where}] need 0 < f_min_hz < f_max_hz, got {s.f_min_hz} and {s.f_max_hz} Hz."
        )
    require_band(s.f_max_hz, f"[{where}] f_max_hz")
    if not 2 <= s.n_frequencies <= MAX_FREQUENCIES:
        raise InputError(
            f"[{where}] n_frequencies = {s.n_frequencies} must be between 2 and "
            f"{MAX_FREQUENCIES:,} (one rail solve each)."
        )
    if s.n_waves < 1:
        raise InputError(f"[{where}] n_waves = {s.n_waves} must be at least 1.")
    if not s.max_decay_db_per_m > 0:
        raise InputError(
            f"[{where}] max_decay_db_per_m = {s.max_decay_db_per_m!r} must be positive (dB/m)."
        )
    if not abs(s.contact_angle_deg) < 90:
        raise InputError(
            f"[{where}] contact_angle_deg = {s.contact_angle_deg!r} must be within +-90 degrees."
        )
    return s


def sample_frequencies(solve: RailSolve) -> np.ndarray:
    """Frequencies (Hz) whose full-model waves build the reduced basis: the centres of equal
    bands.

    Parameters
    ----------
    solve : RailSolve
        The sweep's options (Hz).

    Returns
    -------
    numpy.ndarray
        The sample frequencies, Hz.
    """
    n = max(2, int(np.ceil((solve.f_max_hz - solve.f_min_hz) / SAMPLE_SPACING_HZ)))
    edges = np.linspace(solve.f_min_hz, solve.f_max_hz, n + 1)
    return 0.5 * (edges[:-1] + edges[1:])
