"""Analytical track models against the computed check values of docs/theory/track.md#beam-models."""

import dataclasses

import numpy as np
import pytest
from scipy.signal import find_peaks

from femodal.rail.track import (
    DING_VERTICAL_BEAM,
    DING_VERTICAL_SUPPORT,
    Beam,
    pinned_pinned_hz,
    point_mobility,
    rod_receptance,
    timoshenko_decay_rate_db_per_m,
    timoshenko_receptance,
    timoshenko_transfer_receptance,
    timoshenko_wavenumbers,
)


def test_two_layer_vertical_mobility_check_values(validation):
    for f, magnitude, phase in (
        (500.0, 7.8e-6, -32.0),
        (1000.0, 4.7e-6, -26.0),
        (2000.0, 3.8e-6, -14.0),
    ):
        alpha, _ = timoshenko_receptance(DING_VERTICAL_BEAM, DING_VERTICAL_SUPPORT, f)
        Y = point_mobility(alpha, f)[0]
        validation(
            "track-models",
            f"|Y_33| at {f:g} Hz [m/(s N)]",
            magnitude,
            abs(Y),
            0.02,
            "Ding (2018), two-layer Timoshenko track",
        )
        assert abs(Y) == pytest.approx(magnitude, rel=0.02)  # two-digit check values
        assert np.angle(Y, deg=True) == pytest.approx(phase, abs=1.0)


def test_two_layer_peaks_and_static_stiffness(validation):
    f = np.linspace(20, 1000, 20000)
    alpha, _ = timoshenko_receptance(DING_VERTICAL_BEAM, DING_VERTICAL_SUPPORT, f)
    peaks, _ = find_peaks(np.abs(point_mobility(alpha, f)))
    np.testing.assert_allclose(f[peaks], [116.0, 307.0], rtol=0.01)
    static, _ = timoshenko_receptance(DING_VERTICAL_BEAM, DING_VERTICAL_SUPPORT, 1e-3)
    for ref, got in zip((116.0, 307.0), f[peaks]):
        validation(
            "track-models",
            f"vertical track resonance near {ref:g} Hz [Hz]",
            ref,
            got,
            0.01,
            "Ding (2018), two-layer track",
        )
    validation(
        "track-models",
        "static vertical stiffness [N/m]",
        118e6,
        (1 / static[0]).real,
        0.01,
        "Ding (2018)",
    )
    assert (1 / static[0]).real == pytest.approx(118e6, rel=0.01)


def test_decay_rates_of_the_check_are_without_rail_damping(validation):
    # the reference's 0.83 / 0.25 / 0.11 dB/m follow with no rail loss factor (its table lists 0.02)
    beam = dataclasses.replace(DING_VERTICAL_BEAM, loss_factor=0.0)
    rates = timoshenko_decay_rate_db_per_m(beam, DING_VERTICAL_SUPPORT, [500.0, 1000.0, 2000.0])
    for f, ref, got in zip((500, 1000, 2000), (0.83, 0.25, 0.11), rates):
        validation(
            "track-models",
            f"vertical decay rate at {f} Hz [dB/m], no rail loss",
            ref,
            got,
            0.03,
            "Ding (2018), two-layer track",
        )
    np.testing.assert_allclose(
        timoshenko_decay_rate_db_per_m(beam, DING_VERTICAL_SUPPORT, [500.0, 1000.0, 2000.0]),
        [0.83, 0.25, 0.11],
        rtol=0.03,
    )


def test_pinned_pinned_frequency():
    assert pinned_pinned_hz(DING_VERTICAL_BEAM, 0.6) == pytest.approx(1071.0, abs=1.0)


def test_euler_bernoulli_limit_of_a_free_beam():
    """Very stiff in shear and no rotary inertia: alpha = -(1 + i) / (4 EI k^3)."""
    beam = Beam(shear_coefficient=1e6, loss_factor=0.0, I_m4=3.05e-5, rho=7860.0)
    f = 200.0
    w = 2 * np.pi * f
    EI, rA = beam.E * beam.I_m4, beam.rho * beam.area_m2
    k = (rA * w**2 / EI) ** 0.25
    alpha, moment = timoshenko_receptance(beam, None, f)
    # rotary inertia left in: ~0.1 %
    assert alpha[0] == pytest.approx(-(1 + 1j) / (4 * EI * k**3), rel=0.01)
    assert moment[0] == pytest.approx((1 - 1j) / (4 * EI * k), rel=0.01)


def test_transfer_receptance_at_zero_is_the_point_receptance():
    f = np.array([300.0, 1500.0])
    point, _ = timoshenko_receptance(DING_VERTICAL_BEAM, DING_VERTICAL_SUPPORT, f)
    np.testing.assert_allclose(
        timoshenko_transfer_receptance(DING_VERTICAL_BEAM, DING_VERTICAL_SUPPORT, f, 0.0), point
    )


def test_rod_is_a_string_check():
    # docs/theory/rail-waveguide.md#formulation: D = T k^2 - m w^2 gives U(0) = -i F / (2 k T),
    # impedance 2 sqrt(T m)
    T, m, f = 1e8, 60.0, 500.0
    alpha = rod_receptance(T, m, None, f, loss_factor=0.0)[0]
    assert 1 / (2j * np.pi * f * alpha) == pytest.approx(2 * np.sqrt(T * m))


def test_roots_are_positive_going():
    k1, k2 = timoshenko_wavenumbers(
        DING_VERTICAL_BEAM, DING_VERTICAL_SUPPORT, np.linspace(10, 6000, 200)
    )
    assert np.all(k1.imag <= 0) and np.all(k2.imag <= 0)
    assert np.all(np.abs(k1.imag) <= np.abs(k2.imag))
