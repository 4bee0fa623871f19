"""The rail's frequency sweep on the reduced waveguide (SI units): frequencies solved a chunk at a
time on threads, each wave checked against the full model, the reduced basis enriched where a
check fails, the serial sweep's result bit for bit (docs/theory/rail-waveguide.md)."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor
from typing import Callable

import numpy as np
from threadpoolctl import threadpool_limits

from .labels import physical_receptance
from .operators import WaveguideOperators
from .reduction import ReducedWaveguide, all_waves, enrich_waveguide
from .waves import WaveSet, decay_rate_db_per_m, nearest_waves, wave_residuals

__all__ = ["sweep_waves", "WAVE_RESIDUAL_TOLERANCE", "SWEEP_CHUNK"]

WAVE_RESIDUAL_TOLERANCE = 1e-2
"""Largest backward error (:func:`~femodal.rail.waves.wave_residuals`) of a reduced-model wave in
the
full model before the full model's waves at that frequency join the reduced basis. Eigenvalue
errors are of its square (complex-symmetric Rayleigh quotient): 1e-2 keeps kappa to about 1e-4."""

SWEEP_CHUNK = 8
"""Frequencies handed to the threads at a time: an enrichment re-solves at most this many."""


def sweep_waves(
    ops: WaveguideOperators,
    reduced: ReducedWaveguide,
    loads: np.ndarray,
    axial_all: np.ndarray,
    n_points: int,
    f: np.ndarray,
    *,
    n_waves: int,
    max_decay_db_per_m: float,
    progress: Callable[[int], None] | None,
    workers: int,
) -> tuple[list[WaveSet], np.ndarray, np.ndarray, ReducedWaveguide, list[float], float]:
    """Every frequency on the reduced model, enriched where a tracked wave fails the full-model
    check: the nearest waves, their wavenumbers, the transfer mobilities between the points.

    The frequencies are solved ``workers`` at a time on threads, each on one BLAS thread, in
    chunks of :data:`SWEEP_CHUNK` on the current reduced model. Where one fails the check the
    basis is enriched there, and the sweep goes on from that frequency on the enriched model, so
    the result is the serial sweep's, bit for bit.

    Parameters
    ----------
    ops : WaveguideOperators
        The full model's operators (SI).
    reduced : ReducedWaveguide
        The reduced model to start from.
    loads : numpy.ndarray
        Unit point loads (n_dofs, 3 n_points), N.
    axial_all : numpy.ndarray
        The axial patterns of every load.
    n_points : int
        Load points.
    f : numpy.ndarray
        Frequencies, Hz.
    n_waves : int
        Waves kept per frequency (the nearest to the real axis).
    max_decay_db_per_m : float
        Waves decaying faster than this (dB/m) are not tracked or checked.
    progress : callable or None
        Called with each frequency's index as it completes, in order.
    workers : int
        Threads.

    Returns
    -------
    tuple
        The wave sets, wavenumbers (n_f, n_waves) in rad/m, transfer mobilities
        (n_f, 3 n_points, 3 n_points) in m/(s N), the final reduced model, the frequencies (Hz)
        where it was enriched and the largest wave residual (dimensionless).
    """
    wavesets, enriched, max_residual = [], [], 0.0
    kappa = np.full((len(f), n_waves), np.nan + 0j)
    n = 3 * n_points
    transfer = np.zeros((len(f), n, n), dtype=complex)

    def solve_at(fr, red, projected):
        everything = all_waves(red, fr, expand=False)
        near = nearest_waves(everything, n_waves)
        near = WaveSet(f_hz=near.f_hz, kappa=near.kappa, shapes=red.V @ near.shapes)
        tracked = decay_rate_db_per_m(near.kappa) <= max_decay_db_per_m
        worst = float(np.max(wave_residuals(ops, near)[tracked], initial=0.0))
        # every point's loads at once, in the reduced coordinates (no shape expansion): the
        # point mobilities and the transfer mobilities between the points
        Y = 2j * np.pi * fr * physical_receptance(ops, everything, projected, axial=axial_all)
        return near, worst, Y

    i = 0
    with threadpool_limits(1), ThreadPoolExecutor(max_workers=workers) as pool:
        while i < len(f):
            red, projected = reduced, reduced.V.T @ loads
            chunk = range(i, min(i + max(SWEEP_CHUNK, workers), len(f)))
            for j, (near, worst, Y) in zip(
                chunk, pool.map(lambda j: solve_at(f[j], red, projected), chunk)
            ):
                i = j + 1
                if worst > WAVE_RESIDUAL_TOLERANCE:
                    reduced = enrich_waveguide(ops, reduced, f[j], n_waves + 4)
                    enriched.append(float(f[j]))
                    near, worst, Y = solve_at(f[j], reduced, reduced.V.T @ loads)
                max_residual = max(max_residual, worst)
                wavesets.append(near)
                kappa[j, : len(near.kappa)] = near.kappa
                transfer[j] = Y
                if progress is not None:
                    progress(j)
                if reduced is not red:  # the rest of the chunk was solved on the old basis
                    break
    return wavesets, kappa, transfer, reduced, enriched, max_residual
