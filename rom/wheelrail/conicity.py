"""Equivalent conicity of a rolling-radius difference Delta r(y) (EN 15302's principle).

Harmonic linearisation (the describing function of the kinematic oscillation): with
y = y_m + A sin(tau), the centre y_m makes the mean of Delta r vanish and
lambda_e(A) = 1 / (2 pi A) * integral of Delta r(y_m + A sin tau) sin tau over a period. Linear
regression: lambda_e = half the least-squares slope of Delta r over [y_m - A, y_m + A] on a uniform
grid (the informative annex method). A cone (Delta r = 2 lambda y) gives lambda at every
amplitude with both; a stiffening Delta r = 2 (lambda y + k y^3) gives lambda + 3/4 k A^2
(harmonic) and lambda + 3/5 k A^2 (regression). Lengths in metres.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from femodal.errors import InputError

__all__ = ["harmonic_conicity", "regression_conicity", "equivalent_conicity", "AMPLITUDES_M"]

AMPLITUDES_M = tuple(1e-3 * a for a in range(1, 7))
_N_TAU = 720


def _table(y_m, delta_r_m):
    y, d = np.asarray(y_m, dtype=float), np.asarray(delta_r_m, dtype=float)
    if len(y) < 3 or np.any(np.diff(y) <= 0):
        raise InputError("Delta r table: lateral shifts must be increasing (at least three).")
    return y, d


def _centre(y, d, amplitude):
    tau = np.linspace(0.0, 2 * np.pi, _N_TAU, endpoint=False)
    mean = lambda ym: np.interp(ym + amplitude * np.sin(tau), y, d).mean()  # noqa: E731
    lo, hi = y[0] + amplitude, y[-1] - amplitude
    if lo >= hi:
        raise InputError(
            f"amplitude {1e3 * amplitude:g} mm: the Delta r table spans only "
            f"{1e3 * (y[-1] - y[0]):.1f} mm; tabulate a wider lateral range."
        )
    if mean(lo) * mean(hi) > 0:
        return None
    return brentq(mean, lo, hi, xtol=1e-12)


def harmonic_conicity(y_m, delta_r_m, amplitude_m: float) -> float:
    """lambda_e at ``amplitude_m`` by harmonic linearisation (NaN where no centre exists).

    Parameters
    ----------
    y_m : array_like
        Lateral shifts, m.
    delta_r_m : array_like
        Rolling-radius differences, m.
    amplitude_m : float
        The amplitude, m.

    Returns
    -------
    float
        lambda_e, dimensionless.
    """
    y, d = _table(y_m, delta_r_m)
    ym = _centre(y, d, amplitude_m)
    if ym is None:
        return float("nan")
    tau = np.linspace(0.0, 2 * np.pi, _N_TAU, endpoint=False)
    return float(
        np.mean(np.interp(ym + amplitude_m * np.sin(tau), y, d) * np.sin(tau)) / amplitude_m
    )


def regression_conicity(y_m, delta_r_m, amplitude_m: float) -> float:
    """lambda_e at ``amplitude_m``: half the least-squares slope of Delta r over
    [y_m - A, y_m + A] (y_m from the harmonic centre), on the table's own uniform grid.

    Parameters
    ----------
    y_m : array_like
        Lateral shifts, m.
    delta_r_m : array_like
        Rolling-radius differences, m.
    amplitude_m : float
        The amplitude, m.

    Returns
    -------
    float
        lambda_e, dimensionless.
    """
    y, d = _table(y_m, delta_r_m)
    ym = _centre(y, d, amplitude_m)
    if ym is None:
        return float("nan")
    sel = (y >= ym - amplitude_m - 1e-12) & (y <= ym + amplitude_m + 1e-12)
    ys, ds = y[sel], d[sel]
    return float(0.5 * np.sum((ys - ys.mean()) * (ds - ds.mean())) / np.sum((ys - ys.mean()) ** 2))


def equivalent_conicity(y_m, delta_r_m, amplitudes_m=AMPLITUDES_M) -> list[dict]:
    """Rows ``{amplitude_m, lambda_eq, method}`` for both methods at every amplitude.

    Parameters
    ----------
    y_m : array_like
        Lateral shifts, m.
    delta_r_m : array_like
        Rolling-radius differences, m.
    amplitudes_m : sequence of float
        Amplitudes, m.

    Returns
    -------
    list of dict
        Amplitude (m), lambda_eq (dimensionless) and method per row.
    """
    rows = []
    for a in amplitudes_m:
        rows.append(
            {
                "amplitude_m": float(a),
                "lambda_eq": harmonic_conicity(y_m, delta_r_m, a),
                "method": "harmonic",
            }
        )
        rows.append(
            {
                "amplitude_m": float(a),
                "lambda_eq": regression_conicity(y_m, delta_r_m, a),
                "method": "regression",
            }
        )
    return rows
