"""Equivalent conicity (femodal.rom.wheelrail.conicity) on closed forms."""

import numpy as np
import pytest

from femodal.rom.wheelrail import harmonic_conicity, regression_conicity

Y = np.linspace(-0.012, 0.012, 4801)


@pytest.mark.parametrize("amplitude", [0.001, 0.003, 0.006])
def test_a_cone_gives_its_slope_at_every_amplitude(amplitude):
    dr = 2 * 0.15 * Y
    assert harmonic_conicity(Y, dr, amplitude) == pytest.approx(0.15, rel=1e-9)
    assert regression_conicity(Y, dr, amplitude) == pytest.approx(0.15, rel=1e-9)


@pytest.mark.parametrize("amplitude", [0.002, 0.004])
def test_a_stiffening_delta_r_follows_the_describing_function(amplitude):
    """Delta r = 2 (lambda y + k y^3): harmonic lambda + 3/4 k A^2, regression lambda + 3/5 k
    A^2."""
    lam, k = 0.1, 2000.0
    dr = 2 * (lam * Y + k * Y**3)
    assert harmonic_conicity(Y, dr, amplitude) == pytest.approx(
        lam + 0.75 * k * amplitude**2, rel=1e-6
    )
    assert regression_conicity(Y, dr, amplitude) == pytest.approx(
        lam + 0.6 * k * amplitude**2, rel=2e-3
    )


@pytest.mark.parametrize("method", [harmonic_conicity, regression_conicity])
def test_a_constant_offset_moves_the_centre_not_the_conicity(method):
    """Unequal radii add a constant to Delta r: on a cone the oscillation centre moves to -c / 2
    lambda
    and lambda_e stays (for a nonlinear Delta r it changes, as the centre sees another slope)."""
    dr = 2 * 0.15 * Y
    assert method(Y, dr + 3e-4, 0.003) == pytest.approx(0.15, rel=1e-6)
