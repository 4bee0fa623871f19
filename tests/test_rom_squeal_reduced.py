"""Reduced wheel-rail model (docs/theory/squeal.md#reduced) and its cross-checks."""

import numpy as np
import pytest

from femodal.rom.contact.point import constant_friction
from femodal.rom.squeal import (
    complex_eigenvalues,
    equivalent_wheel,
    equivalent_wheel_model,
    fractional_stability_map,
    rail_at_contacts,
    rail_element,
    reduced_eigenvalues,
    reduced_is_unstable,
)
from femodal.rom.statespace import modal_model

THETA = np.deg2rad(30.0)
WHEEL = equivalent_wheel(2000.0, 1.0, np.cos(THETA) / 10, np.sin(THETA) / 10, 1e-3)
K_H = 1.12e9
Y_RAIL = 4e-6  # |Y_r| at 2 kHz, s/kg (docs/theory/track.md#beam-models check values)
MU = np.linspace(-1.5, 1.5, 301)


def test_equivalent_wheel_is_normalisation_independent():
    a = equivalent_wheel(2000.0, 1.0, 0.05, 0.02, 1e-3)
    b = equivalent_wheel(2000.0, 4.0, 0.10, 0.04, 1e-3)  # same mode, shapes for a 4 kg modal mass
    assert a.mass_kg == pytest.approx(b.mass_kg) and a.theta_rad == pytest.approx(b.theta_rad)
    assert a.stiffness_n_per_m == pytest.approx((2 * np.pi * 2000) ** 2 * a.mass_kg)


def test_spring_rail_is_stable_for_every_mu():
    assert not reduced_is_unstable(WHEEL, rail_element("spring", Y_RAIL, 2000.0), K_H, MU).any()
    assert all(
        len(r) == 2
        for r in reduced_eigenvalues(WHEEL, rail_element("spring", Y_RAIL, 2000.0), K_H, [0.3])
    )


def test_mass_rail_needs_mu_beyond_tan_theta():
    U = reduced_is_unstable(WHEEL, rail_element("mass", Y_RAIL, 2000.0), K_H, MU)
    assert U.any()
    assert not U[np.abs(MU) <= np.tan(THETA)].any()
    # friction must oppose the mode's tilt: mu tan(theta) < -tan(theta)^2
    assert np.all(MU[U] * np.tan(THETA) < -(np.tan(THETA) ** 2))


def test_damper_rail_is_cubic_and_can_couple():
    rail = rail_element("damper", Y_RAIL, 2000.0)
    assert len(reduced_eigenvalues(WHEEL, rail, K_H, [0.0])[0]) == 3
    assert reduced_is_unstable(WHEEL, rail, K_H, MU).any()


@pytest.mark.parametrize("kind,alpha", [("mass", -1.0), ("damper", 0.0), ("spring", 1.0)])
def test_fractional_map_matches_the_eigenvalues_at_integer_alpha(kind, alpha):
    rail = rail_element(kind, Y_RAIL, 2000.0)
    roots = reduced_eigenvalues(WHEEL, rail, K_H, MU)
    sigma = np.array([r.real.max() for r in roots])
    Z = fractional_stability_map(WHEEL, K_H, Y_RAIL, 2000.0, [alpha], MU)[0]
    clear = np.abs(sigma) > 0.5  # leave out marginal, undamped roots the grid cannot resolve
    np.testing.assert_array_equal((Z > 0)[clear], (sigma > 0)[clear])
    np.testing.assert_array_equal(
        Z[clear & (sigma > 0)],
        2 * np.array([np.sum(r.real > 0) // 2 for r in roots])[clear & (sigma > 0)],
    )


def test_fractional_map_over_alpha_is_monotone_towards_the_spring():
    Z = fractional_stability_map(WHEEL, K_H, Y_RAIL, 2000.0, [-1.0, -0.5, 0.0, 0.5, 1.0], MU)
    assert Z[-1].max() == 0 and Z[0].max() > 0


def test_cea_with_rail_mass_equals_reduced_model():
    """The equivalent wheel through the general CEA with a rail mass (a zero-frequency mode)."""
    rail = rail_element("mass", Y_RAIL, 2000.0)
    rail_model = modal_model([0.0], [0.0], [[0.0], [1 / np.sqrt(rail.mass_kg)]], ("2", "3"))
    for mu in (-0.9, -0.3, 0.4):
        c = constant_friction(mu, k_hertz_n_per_m=K_H, normal_load_n=62e3, speed_m_s=10.0)
        s = complex_eigenvalues(
            equivalent_wheel_model(WHEEL), rail_at_contacts(rail_model, [c]), [c]
        ).eigenvalues
        r = reduced_eigenvalues(WHEEL, rail, K_H, mu)[0]
        np.testing.assert_allclose(
            np.sort_complex(s[np.abs(s) > 1.0]), np.sort_complex(r), rtol=1e-7
        )


def test_reduced_critical_friction_is_the_map_boundary():
    """The reduced model's critical friction (the two-mode API) is the edge of its stability map,
    to the map's step; a spring rail is stable for both signs (None)."""
    from femodal.rom.squeal import reduced_critical_friction, reduced_stability_map

    rail = rail_element("mass", Y_RAIL, 2000.0)
    crit = reduced_critical_friction(WHEEL, rail, K_H, mu_max=1.5)
    assert crit is not None and crit.f_hz > 0
    mu = crit.sign * np.linspace(0.0, 1.5, 15001)
    edge = abs(mu[np.argmax(reduced_stability_map(WHEEL, rail, K_H, mu))])
    assert edge == pytest.approx(crit.mu, abs=1e-4)
    assert (
        reduced_critical_friction(WHEEL, rail_element("spring", Y_RAIL, 2000.0), K_H, mu_max=1.5)
        is None
    )
