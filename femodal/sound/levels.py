"""Levels: sound power level, sound pressure level, ⅓-octave bands (IEC 61260-1) and
A-weighting (IEC 61672-1), the bands and weights taken from acoustic-toolbox.

Tones (a squeal limit cycle, a mode at its frequency) fall into the ⅓-octave band whose exact
edges hold them; a band's level sums the mean-square pressures (or powers) of its tones; its
A-weighted level adds the standard A-weight of its nominal centre, as a ⅓-octave analyser does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

__all__ = [
    "P_REF",
    "W_REF",
    "BandSpectrum",
    "band_spectrum",
    "level_db",
    "pressure_level_db",
    "sound_power_level_db",
    "third_octave_edges",
]

P_REF = 2e-5  # Pa
W_REF = 1e-12  # W


def level_db(ratio: np.ndarray) -> np.ndarray:
    """10 log10 of a power ratio; -inf where it is zero.

    Parameters
    ----------
    ratio : numpy.ndarray
        Power ratios, dimensionless.

    Returns
    -------
    numpy.ndarray
        Levels, dB.
    """
    ratio = np.asarray(ratio, float)
    with np.errstate(divide="ignore"):
        return 10.0 * np.log10(ratio)


def sound_power_level_db(power_w: np.ndarray) -> np.ndarray:
    """Lw = 10 log10(W / 1e-12 W), dB.

    Parameters
    ----------
    power_w : numpy.ndarray
        Sound powers, W.

    Returns
    -------
    numpy.ndarray
        Lw, dB re 1 pW.
    """
    return level_db(np.asarray(power_w, float) / W_REF)


def pressure_level_db(amplitude_pa: np.ndarray) -> np.ndarray:
    """Lp = 20 log10(|p| / (√2 · 2e-5 Pa)) of a harmonic amplitude |p|, dB.

    Parameters
    ----------
    amplitude_pa : numpy.ndarray
        Pressure amplitudes |p|, Pa.

    Returns
    -------
    numpy.ndarray
        Lp, dB re 20 uPa (rms).
    """
    return level_db(np.abs(amplitude_pa) ** 2 / (2.0 * P_REF**2))


@dataclass(frozen=True)
class BandSpectrum:
    """A ⅓-octave spectrum.

    Attributes
    ----------
    nominal_hz, lower_hz, upper_hz
        Nominal centres and exact band edges (IEC 61260-1, base 10), Hz, shape (B,).
    level_db
        Unweighted band levels, dB (re 2e-5 Pa for pressure, re 1e-12 W for power), shape
        (..., B); -inf in bands without a tone.
    a_weighted_db
        The same, A-weighted, dB(A).
    """

    nominal_hz: np.ndarray
    lower_hz: np.ndarray
    upper_hz: np.ndarray
    level_db: np.ndarray
    a_weighted_db: np.ndarray

    @property
    def total_db(self) -> np.ndarray:
        """Overall level (energetic sum of the bands), dB."""
        return level_db(np.sum(10.0 ** (self.level_db / 10.0), axis=-1))

    @property
    def total_dba(self) -> np.ndarray:
        """Overall A-weighted level, dB(A)."""
        return level_db(np.sum(10.0 ** (self.a_weighted_db / 10.0), axis=-1))


def _bands():
    # lazy: acoustic-toolbox loads matplotlib and pandas
    from acoustic_toolbox.standards import iec_61260_1_2014

    return iec_61260_1_2014


def third_octave_edges(f_min: float = 50.0, f_max: float = 10_000.0) -> np.ndarray:
    """⅓-octave bands (IEC 61260-1, base 10) from the band nearest ``f_min`` to the one
    nearest ``f_max``.

    Parameters
    ----------
    f_min, f_max
        Frequencies in the first and last bands, Hz (12.5 Hz .. 20 kHz).

    Returns
    -------
    numpy.ndarray
        (lower edge, exact centre, upper edge) of each band, shape (B, 3), Hz.
    """
    if not 12.5 <= f_min <= f_max <= 20_000.0:
        raise InputError(
            f"sound bands: f_min {f_min} and f_max {f_max} Hz must satisfy "
            "12.5 <= f_min <= f_max <= 20000 (the A-weighting table's range)."
        )
    bands = _bands()
    index = np.arange(
        bands.index_of_frequency(f_min, fraction=3), bands.index_of_frequency(f_max, fraction=3) + 1
    )
    centre = bands.exact_center_frequency(index, fraction=3)
    return np.column_stack(
        [
            bands.lower_frequency(centre, fraction=3),
            centre,
            bands.upper_frequency(centre, fraction=3),
        ]
    )


def band_spectrum(
    f_hz: np.ndarray,
    mean_square: np.ndarray,
    reference: float,
    f_min: float = 50.0,
    f_max: float = 10_000.0,
) -> BandSpectrum:
    """⅓-octave band levels of tones.

    Parameters
    ----------
    f_hz
        Tone frequencies, shape (K,), Hz.
    mean_square
        Each tone's mean square (p_rms² in Pa², or power in W), shape (..., K).
    reference
        The reference of the level: P_REF**2 for pressure, W_REF for power.
    f_min, f_max
        The spectrum's first and last nominal band centres, Hz (12.5 Hz .. 20 kHz).

    Returns
    -------
    BandSpectrum
        Band levels, unweighted and A-weighted.
    """
    from acoustic_toolbox.weighting import z2a  # lazy: acoustic-toolbox loads matplotlib

    f_hz = np.atleast_1d(np.asarray(f_hz, float))
    lower, centre, upper = third_octave_edges(f_min, f_max).T
    nominal = np.asarray(_bands().nominal_center_frequency(centre, 3), float)
    index = _bands().index_of_frequency(centre, fraction=3)
    tone_band = _bands().index_of_frequency(f_hz, fraction=3) - index[0]
    mean_square = np.asarray(mean_square, float)
    energy = np.zeros(mean_square.shape[:-1] + (len(index),))
    inside = (tone_band >= 0) & (tone_band < len(index))
    np.add.at(
        np.moveaxis(energy, -1, 0), tone_band[inside], np.moveaxis(mean_square[..., inside], -1, 0)
    )
    levels = level_db(energy / reference)
    return BandSpectrum(
        nominal_hz=nominal,
        lower_hz=lower,
        upper_hz=upper,
        level_db=levels,
        a_weighted_db=z2a(levels, nominal[0], nominal[-1]),
    )
