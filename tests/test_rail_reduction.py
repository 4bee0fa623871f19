"""The Ritz-reduced waveguide (femodal.rail.reduction) against the full model."""

import numpy as np
import pytest
from reference_helpers import dense_waves

from femodal.rail import (
    all_waves,
    decay_rate_db_per_m,
    enrich_waveguide,
    free_waves,
    nearest_waves,
    physical_receptance,
    reduce_waveguide,
    wave_residuals,
)


@pytest.mark.parametrize("f_hz", [40.0, 300.0, 3000.0, 5500.0])
@pytest.mark.slow  # dense reference solution: run by .ci/run's second step and `pytest -m slow`
def test_reduced_model_on_wave_samples_matches_the_full_model(coarse, f_hz):
    """The rail job's reduced model (waves of four full-model samples, section modes, near-field
    statics of the crown patches): its eight least-decaying waves equal the full model's within 1e-5
    (the samples are elsewhere in frequency) and pass the residual check (below 3e-3, the job asks
    1e-2); the point
    and cross receptances from all its waves are within 1 % of all waves of the full model."""
    from femodal.rail import patch_loads

    ops = coarse.operators
    patches = [patch_loads(ops, coarse.section_mesh, y, 0.015) for y, _ in coarse.points_m]
    red = reduce_waveguide(ops, np.hstack(patches), (759.0, 2256.0, 3754.0, 5251.0))
    near = nearest_waves(all_waves(red, f_hz), 12)
    full = free_waves(ops, f_hz, 12)
    for q in full.kappa[:8]:
        assert np.min(np.abs(near.kappa - q)) < 1e-5 * abs(q)
    tracked = decay_rate_db_per_m(near.kappa) <= 30.0
    assert wave_residuals(ops, near)[tracked].max() < 3e-3  # the job checks 1e-2
    dense = dense_waves(ops, f_hz)
    for L in patches:
        exact = physical_receptance(ops, dense, L)
        np.testing.assert_allclose(
            physical_receptance(ops, all_waves(red, f_hz), L),
            exact,
            atol=0.01 * np.abs(exact).max(),
        )


def test_a_reduced_model_without_wave_samples_fails_the_check_until_enriched(coarse):
    """Section modes and statics alone miss the high-frequency wave shapes; the residual check sees
    it, and adding the full model's waves at that frequency repairs it."""
    from femodal.rail import patch_loads

    ops = coarse.operators
    L = patch_loads(ops, coarse.section_mesh, 0.0, 0.015)
    red = reduce_waveguide(ops, L, (), n_modes=6)
    f_hz = 5500.0
    before = wave_residuals(ops, nearest_waves(all_waves(red, f_hz), 12))
    assert before.max() > 1e-2
    richer = enrich_waveguide(ops, red, f_hz)
    assert richer.V.shape[1] > red.V.shape[1]
    np.testing.assert_allclose(richer.V.T @ richer.V, np.eye(richer.V.shape[1]), atol=1e-10)
    assert wave_residuals(ops, nearest_waves(all_waves(richer, f_hz), 12)).max() < 1e-4


def test_projected_loads_give_the_same_receptance(on_pads):
    """solve_rail projects the loads on the reduced basis instead of expanding every wave shape."""
    from femodal.rail import axial_patterns, patch_loads

    ops = on_pads.operators
    L = patch_loads(ops, on_pads.section_mesh, 0.0, 0.015)
    red = reduce_waveguide(ops, L, (1000.0, 2000.0))
    for f in (300.0, 2500.0):
        full = physical_receptance(ops, all_waves(red, f), L)
        fast = physical_receptance(
            ops, all_waves(red, f, expand=False), red.V.T @ L, axial=axial_patterns(ops, L)
        )
        np.testing.assert_allclose(fast, full, rtol=1e-9, atol=1e-12 * np.abs(full).max())
