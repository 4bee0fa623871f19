"""The rail over frequency (femodal.rail.solve): enrichment, and the example's mobility peaks
against the published UIC60-on-pads results."""

import numpy as np
import pytest
from reference_helpers import COARSE_RAIL_MESH as COARSE
from reference_helpers import RAIL_PAD as PAD

from femodal.rail import (
    RailSpec,
    free_waves,
)


def test_rail_job_enriches_where_the_check_fails(monkeypatch):
    """With a tolerance no reduced wave can meet, every frequency adds its full-model waves, and
    the job's dispersion is the full model's."""
    import femodal.rail.solve as rail_solve
    import femodal.rail.sweep as rail_sweep

    monkeypatch.setattr(rail_sweep, "WAVE_RESIDUAL_TOLERANCE", 1e-12)
    result = rail_solve.solve_rail(
        RailSpec(pad=PAD),
        COARSE,
        rail_solve.RailSolve(f_min_hz=200.0, f_max_hz=3000.0, n_frequencies=4),
    )
    assert len(result.enriched_hz) == 4
    for i, f_hz in enumerate(result.f_hz):
        full = free_waves(result.model.operators, f_hz, 12)
        near = full.kappa[np.abs(full.kappa.imag) < 0.5 * np.abs(full.kappa.real)]
        assert all(np.nanmin(np.abs(result.kappa[i] - q)) < 1e-7 * abs(q) for q in near)


def _peaks_hz(result, point, i, j, contact=False):
    from scipy.signal import find_peaks

    Y = (result.mobility_contact if contact else result.mobility)[point, :, i, j]
    found, _ = find_peaks(20 * np.log10(np.abs(Y)), prominence=1.0)
    return result.f_hz[found]


@pytest.mark.parametrize(
    "where, component, published_hz, rel",
    [
        ("B", "lateral", 70.0, 0.05),
        ("B", "lateral", 220.0, 0.10),
        ("B", "lateral", 1360.0, 0.05),
        ("B", "lateral", 3910.0, 0.05),
        ("A", "vertical", 270.0, 0.05),
        ("A", "vertical", 5400.0, 0.10),
    ],
)
def test_example_mobility_peaks_match_the_published_uic60_on_pads(
    example_result, where, component, published_hz, rel, validation
):
    """docs/theory/rail-waveguide.md#formulation (Ding 2018, ch. 7, UIC60 on 100 MN/m pads):
    vertical at the head centre A
    peaks at about 270 Hz and 5.4 kHz (foot flapping); lateral at B (18.5 mm off centre, contact
    angle 3.5 degrees) at about 70, 220, 1360 and 3910 Hz. Found: 265, 5159; 70, 205, 1361, 3928 Hz.
    5 % for the rail's own waves, 10 % for the pad rocking peak and foot flapping, which depend on
    the pad layer (the published pad modulus is marked ambiguous there)."""
    point, axis = {"A": 0, "B": 1}[where], {"lateral": 1, "vertical": 2}[component]
    peaks = _peaks_hz(example_result, point, axis, axis, contact=where == "B")
    nearest = float(peaks[np.argmin(np.abs(peaks / published_hz - 1))])
    validation(
        "rail-waveguide",
        f"{component} mobility peak at {where} near {published_hz:g} Hz [Hz]",
        published_hz,
        nearest,
        rel,
        "Ding (2018), ch. 7: UIC60 on 100 MN/m pads",
    )
    assert np.min(np.abs(peaks / published_hz - 1)) < rel, peaks


def test_off_centre_point_sees_the_lateral_waves(example_result):
    """At the head centre the vertical-lateral cross mobility vanishes by symmetry (the symmetric
    rail is meshed mirror-symmetrically: below 1e-4 of the vertical point mobility, 5e-6 found) and
    the vertical mobility shows no web bending; 18.5 mm off centre both appear
    (docs/theory/rail-waveguide.md#formulation: 'the off-centre vertical mobility also shows lateral
    cut-ons')."""
    Y = example_result.mobility
    assert np.abs(Y[0, :, 1, 2]).max() < 1e-4 * np.abs(Y[0, :, 2, 2]).max()
    assert np.abs(Y[1, :, 1, 2]).max() > 0.3 * np.abs(Y[1, :, 2, 2]).max()
    web = [1355.0, 3930.0]  # the cut-ons
    at_a, at_b = _peaks_hz(example_result, 0, 2, 2), _peaks_hz(example_result, 1, 2, 2)
    for f in web:
        assert np.min(np.abs(at_b / f - 1)) < 0.02 and np.min(np.abs(at_a / f - 1)) > 0.05


def test_rail_results_are_reproducible():
    """Two solves of the same rail give the same numbers (ARPACK's starting vectors are fixed)."""
    from reference_helpers import COARSE_RAIL_MESH, RAIL_PAD

    from femodal.rail import RailSolve, RailSpec, solve_rail

    spec = RailSpec(pad=RAIL_PAD, response_y_m=(0.0, 0.0185))
    options = RailSolve(f_min_hz=100.0, f_max_hz=3000.0, n_frequencies=12)
    a, b = (solve_rail(spec, COARSE_RAIL_MESH, options) for _ in range(2))
    assert np.array_equal(a.transfer, b.transfer) and np.array_equal(a.cut_on_hz, b.cut_on_hz)
    assert np.array_equal(a.kappa, b.kappa, equal_nan=True)
    assert a.max_wave_residual == b.max_wave_residual


def test_the_threaded_sweep_is_the_serial_one_bit_for_bit(monkeypatch):
    """Frequencies solved on threads give the serial sweep's numbers, also where the basis is
    enriched part-way: the tolerance is put below the worst residual of a first solve, so some
    frequencies (not all) fail the check and the sweep goes on from each on the enriched model."""
    import femodal.rail.solve as rail_solve
    import femodal.rail.sweep as rail_sweep

    spec = RailSpec(pad=PAD, response_y_m=(0.0, 0.0185))
    options = rail_solve.RailSolve(f_min_hz=100.0, f_max_hz=3000.0, n_frequencies=20)
    first = rail_solve.solve_rail(spec, COARSE, options, workers=1)
    monkeypatch.setattr(rail_sweep, "WAVE_RESIDUAL_TOLERANCE", 0.3 * first.max_wave_residual)
    monkeypatch.setattr(rail_sweep, "SWEEP_CHUNK", 3)  # several chunks in 20 frequencies
    seen = {w: [] for w in (1, 3)}
    serial, threaded = (
        rail_solve.solve_rail(spec, COARSE, options, progress=seen[w].append, workers=w)
        for w in (1, 3)
    )
    assert 0 < len(serial.enriched_hz) < options.n_frequencies
    assert serial.enriched_hz == threaded.enriched_hz
    assert np.array_equal(serial.transfer, threaded.transfer)
    assert np.array_equal(serial.kappa, threaded.kappa, equal_nan=True)
    assert serial.max_wave_residual == threaded.max_wave_residual
    assert seen[1] == seen[3] == list(range(options.n_frequencies))  # progress in order
