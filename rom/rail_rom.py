"""Rail reduced-order models: equivalent modal track fitted to a rail mobility
(docs/theory/track.md#equivalent-track).

Per direction, ``Y(w) = sum_k i w phi_k^2 / (w_k^2 - w^2 + 2 i zeta_k w w_k)`` (mass-normalised
phi_k, kg^-1/2 or (kg m^2)^-1/2 for spin) plus an over-damped extra mode at ``extra_hz`` that
makes the high-frequency mobility damper-like. Natural frequencies are seeded at the peaks of
the target; phi, zeta (and optionally the frequencies within a factor two of their seeds) are
fitted by bounded least squares on log(Y_fit / Y), i.e. log-magnitude and phase together.
Every term has phi^2 > 0 and zeta > 0, so the model is passive and stable by construction;
the fit result checks both anyway and says so.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

import numpy as np
from scipy.optimize import least_squares

from femodal.errors import InputError

from .rail_modal import RailModes, modal_factors, modal_mobility, peak_frequencies
from .statespace import ModalModel, combine, passivity_margin, state_space

__all__ = [
    "RailModes",
    "RailFit",
    "DING_TRACK_MODES",
    "modal_factors",
    "modal_mobility",
    "fit_rail_mobility",
    "track_rom",
    "fractional_parameters",
    "peak_frequencies",
]


DING_TRACK_MODES: Mapping[str, RailModes] = {
    "3": RailModes((80.0, 300.0, 20e3), (0.03, 0.14, 4.48), (0.26, 0.39, 18.47)),
    "2": RailModes(
        (60.0, 160.0, 1327.0, 3630.0, 20e3),
        (0.09, 0.32, 0.18, 0.19, 6.33),
        (0.12, 1.14, 0.05, 0.03, 12.05),
    ),
    "1": RailModes((90.0, 20e3), (0.03, 5.46), (0.29, 66.11)),
    "6": RailModes((95.0, 20e3), (0.24, 40.0), (0.40, 20.0)),
}
"""Ding (2018) Tables 4-3 to 4-6: UIC60, concrete sleepers, soft pad
(docs/theory/track.md#equivalent-track)."""


@dataclass(frozen=True)
class RailFit:
    """A fitted direction of a rail ROM.

    Attributes
    ----------
    direction : str
        The direction (``"1"``, ``"2"``, ``"3"``, ``"6"``).
    modes : RailModes
        The fitted modes (Hz, kg^-1/2).
    band_hz : tuple of 2 float
        The target band, Hz.
    rms_error_db, max_error_db : float
        rms and largest error of |Y| over the band, dB.
    rms_phase_error_deg : float
        rms phase error, degrees.
    seeds_hz : tuple of float
        The peaks used as seeds, Hz.
    passive, stable : bool
        The passivity and stability checks.
    notes : tuple of str
        Notes on the fit.
    """

    direction: str
    modes: RailModes
    band_hz: tuple[float, float]
    rms_error_db: float
    max_error_db: float
    rms_phase_error_deg: float
    seeds_hz: tuple[float, ...]
    passive: bool
    stable: bool
    notes: tuple[str, ...] = field(default=())

    def model(self) -> ModalModel:
        """The fitted direction as a :class:`ModalModel`."""
        return self.modes.model(self.direction)

    def report(self) -> dict:
        """The fit as plain values (JSON)."""
        return {
            "direction": self.direction,
            "f_hz": list(self.modes.f_hz),
            "phi": list(self.modes.phi),
            "zeta": list(self.modes.zeta),
            "n_extra": self.modes.n_extra,
            "band_hz": list(self.band_hz),
            "rms_error_db": self.rms_error_db,
            "max_error_db": self.max_error_db,
            "rms_phase_error_deg": self.rms_phase_error_deg,
            "seeds_hz": list(self.seeds_hz),
            "passive": self.passive,
            "stable": self.stable,
            "notes": list(self.notes),
        }


def fit_rail_mobility(
    f_hz,
    Y,
    *,
    direction: str,
    seeds_hz: Sequence[float] | None = None,
    extra_hz: float = 20e3,
    extra: bool = True,
    free_frequencies: bool = True,
    max_peaks: int = 4,
    band_hz: tuple[float, float] | None = None,
    target_db: float | None = 1.0,
    max_modes: int = 6,
) -> RailFit:
    """Fit an equivalent modal model to a rail point mobility ``Y`` (s/kg) sampled at ``f_hz`` (Hz).

    ``seeds_hz`` defaults to the peaks of |Y| (and one mode at twice the lowest frequency when
    |Y| has no peak); ``free_frequencies`` lets each natural frequency move within a factor two
    of its seed; ``extra`` adds the over-damped mode at ``extra_hz``. While the rms error is
    above ``target_db`` and fewer than ``max_modes`` modes are used, a mode is added at the
    frequency of the largest error and the fit repeated (``target_db=None``: no additions).

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    Y : numpy.ndarray
        Point mobility, s/kg.
    direction : str
        The direction.
    seeds_hz : sequence of float, optional
        Starting frequencies, Hz.
    extra_hz : float
        Frequency of the extra mode, Hz.
    extra : bool
        Add it.
    free_frequencies : bool
        Let the natural frequencies move.
    max_peaks : int
        Peaks used as seeds.
    band_hz : tuple of 2 float, optional
        The fitted band, Hz.
    target_db : float or None
        The rms error to reach, dB.
    max_modes : int
        The most modes.

    Returns
    -------
    RailFit
        The fit and its errors (dB).
    """
    fit = _fit(f_hz, Y, direction, seeds_hz, extra_hz, extra, free_frequencies, max_peaks, band_hz)
    while target_db is not None and fit.rms_error_db > target_db and len(fit.seeds_hz) < max_modes:
        f = np.asarray(f_hz, dtype=float)
        Yf = modal_mobility(f, fit.modes.f_hz, fit.modes.phi, fit.modes.zeta)
        worst = float(f[np.argmax(np.abs(np.log(np.abs(Yf / np.asarray(Y)))))])
        kept = tuple(fit.modes.f_hz[: len(fit.seeds_hz)])
        tries = [
            _fit(
                f_hz,
                Y,
                direction,
                sorted(kept + (c,)),
                extra_hz,
                extra,
                free_frequencies,
                max_peaks,
                band_hz,
            )
            for c in (worst, *np.geomspace(2 * f[0], f[-1] / 2, 4))
        ]
        better = min(tries, key=lambda t: t.rms_error_db)
        if better.rms_error_db >= fit.rms_error_db:
            break
        fit = replace(better, notes=fit.notes + (f"mode added to approach {target_db} dB rms",))
    return fit


def _target(f_hz, Y, band_hz):
    f = np.asarray(f_hz, dtype=float)
    Y = np.asarray(Y, dtype=complex)
    if f.shape != Y.shape or f.ndim != 1 or len(f) < 10:
        raise InputError(
            "fit_rail_mobility needs matching 1D arrays f_hz and Y with at least 10 samples."
        )
    if band_hz is not None:
        keep = (f >= band_hz[0]) & (f <= band_hz[1])
        f, Y = f[keep], Y[keep]
    return f, Y


def _start(f, Y, seeds, extra_hz, n_extra, free_frequencies):
    """Starting parameters and bounds: each mode's peak mobility phi^2 / (2 zeta w) matches |Y|
    at its seed; log shapes, log dampings, then log frequency factors."""
    n = len(seeds)
    wk = 2 * np.pi * np.concatenate([seeds, [extra_hz] * n_extra])
    phi0 = np.sqrt(np.abs(np.interp(seeds, f, np.abs(Y))) * 2 * 0.3 * wk[:n])
    if n_extra:
        phi0 = np.concatenate([phi0, [np.sqrt(np.abs(Y[-1]) * 2 * 10.0 * wk[-1])]])
    zeta0 = np.concatenate([np.full(n, 0.3), [10.0] * n_extra])
    n_f = n if free_frequencies else 0
    p0 = np.concatenate([np.log(phi0), np.log(zeta0), np.zeros(n_f)])
    m = n + n_extra
    lo = np.concatenate([np.full(m, -30.0), np.log(np.full(m, 1e-3)), np.full(n_f, -np.log(2))])
    hi = np.concatenate([np.full(m, 30.0), np.log(np.full(m, 200.0)), np.full(n_f, np.log(2))])
    return p0, lo, hi


def _fit(
    f_hz, Y, direction, seeds_hz, extra_hz, extra, free_frequencies, max_peaks, band_hz
) -> RailFit:
    f, Y = _target(f_hz, Y, band_hz)
    seeds = np.asarray(
        seeds_hz if seeds_hz is not None else peak_frequencies(f, Y, max_peaks), dtype=float
    )
    notes = []
    if len(seeds) == 0:
        seeds = np.array([f[0] * 2.0])
        notes.append("no peak in the target: one mode seeded at twice the lowest frequency")
    n, n_extra = len(seeds), 1 if extra else 0

    def unpack(p):
        phi = np.exp(p[: n + n_extra])
        zeta = np.exp(p[n + n_extra : 2 * (n + n_extra)])
        moved = seeds * np.exp(p[2 * (n + n_extra) :]) if free_frequencies else seeds
        return np.concatenate([moved, [extra_hz] * n_extra]), phi, zeta

    def residual(p):
        r = np.log(modal_mobility(f, *unpack(p)) / Y)
        return np.concatenate([r.real, r.imag])

    p0, lo, hi = _start(f, Y, seeds, extra_hz, n_extra, free_frequencies)
    sol = least_squares(
        residual, np.clip(p0, lo + 1e-9, hi - 1e-9), bounds=(lo, hi), x_scale="jac", max_nfev=2000
    )
    fn, phi, zeta = unpack(sol.x)
    modes = RailModes(
        tuple(float(x) for x in fn),
        tuple(float(x) for x in phi),
        tuple(float(x) for x in zeta),
        n_extra,
    )
    return _quality(f, Y, modes, direction, extra_hz, seeds, notes)


def _quality(f, Y, modes: RailModes, direction, extra_hz, seeds, notes) -> RailFit:
    """The fit's errors against the target, its passivity and stability."""
    fn, phi, zeta = (np.array(x) for x in (modes.f_hz, modes.phi, modes.zeta))
    Yfit = modal_mobility(f, fn, phi, zeta)
    err_db = 20 * np.log10(np.abs(Yfit / Y))
    dphase = np.degrees(np.angle(Yfit / Y))
    dense = np.geomspace(max(f[0] / 10, 0.1), max(f[-1] * 10, extra_hz * 2), 4000)
    passive = passivity_margin(modal_mobility(dense, fn, phi, zeta)) >= 0
    stable = state_space(modes.model(direction)).is_stable()
    if not passive:
        notes.append("fitted model is NOT passive")
    if not stable:
        notes.append("fitted model is NOT stable")
    return RailFit(
        direction=direction,
        modes=modes,
        band_hz=(float(f[0]), float(f[-1])),
        rms_error_db=float(np.sqrt(np.mean(err_db**2))),
        max_error_db=float(np.max(np.abs(err_db))),
        rms_phase_error_deg=float(np.sqrt(np.mean(dphase**2))),
        seeds_hz=tuple(float(s) for s in seeds),
        passive=bool(passive),
        stable=bool(stable),
        notes=tuple(notes),
    )


def track_rom(modes: Mapping[str, RailModes] = DING_TRACK_MODES) -> ModalModel:
    """Block-diagonal rail ROM with outputs ``("1", "2", "3", "6")`` (those given) from
    per-direction modes.

    Parameters
    ----------
    modes : mapping of str to RailModes
        Per direction (Hz, kg^-1/2); Ding's fitted track by default.

    Returns
    -------
    ModalModel
        The rail ROM (1/s^2, 1/s, kg^-1/2).
    """
    order = [d for d in ("1", "2", "3", "6") if d in modes]
    if not order:
        raise InputError(
            "track_rom needs modes for at least one of the directions '1', '2', '3', '6'."
        )
    return combine([modes[d].model(d) for d in order])


def fractional_parameters(f_hz, Y, f0_hz: float) -> tuple[float, float]:
    """(Y0, alpha) of the fractional mobility Y0 (i w / w0)^alpha matched to ``Y`` at ``f0_hz``:
    Y0 = |Y(f0)| and alpha = 2 arg Y(f0) / pi (docs/theory/squeal.md#reduced).

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    Y : numpy.ndarray
        Mobility, s/kg.
    f0_hz : float
        The matching frequency, Hz.

    Returns
    -------
    tuple of 2 float
        Y0 (s/kg) and alpha (dimensionless).
    """
    f = np.asarray(f_hz, dtype=float)
    Yc = np.asarray(Y, dtype=complex)
    y0 = np.interp(f0_hz, f, Yc.real) + 1j * np.interp(f0_hz, f, Yc.imag)
    return float(abs(y0)), float(np.clip(2 * np.angle(y0) / np.pi, -1.0, 1.0))
