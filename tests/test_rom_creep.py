"""Creep-force laws (rom/creep.py) against docs/theory/contact.md#creep."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from femodal.errors import InputError
from femodal.rom.contact.creep import (
    CreepContact,
    huang_creep,
    kalker_coefficients,
    polach_friction,
    vermeulen_johnson,
)

D1 = CreepContact(a_m=0.005, b_m=0.005, G=8.1e10, normal_load_n=62e3, mu0=0.4, C11=3.699, C22=3.699)


def test_kalker_table_nodes_and_interpolation(validation):
    for name, ref, got in zip(
        ("c11", "c22", "c23"), (4.12, 3.67, 1.47), kalker_coefficients(1.0, 0.25)
    ):
        validation(
            "creep",
            f"Kalker {name} at a/b = 1, nu = 0.25",
            ref,
            got,
            1e-6,
            "Kalker (1967), table of creepage coefficients",
        )
    assert kalker_coefficients(1.0, 0.25) == pytest.approx((4.12, 3.67, 1.47))
    assert kalker_coefficients(1.0, 0.0) == pytest.approx((3.40, 3.40, 1.33))
    c22 = kalker_coefficients(1.0, 0.3)[1]
    assert 3.67 < c22 < 3.98  # Ding's 3.699 lies in this interval
    assert kalker_coefficients(0.1, 0.0) == pytest.approx((2.51, 2.51, 0.334))
    with pytest.raises(InputError, match="outside"):
        kalker_coefficients(1.0, 0.6)


def test_vj_initial_slope_is_kalker_and_saturation_creepage(validation):
    _, jac, _ = vermeulen_johnson(0.0, 1e-9, D1)
    assert jac[1, 1] == pytest.approx(-D1.G * D1.a_m * D1.b_m * D1.C22 / D1.normal_load_n, rel=1e-6)
    gamma_sat = 3 * D1.mu0 * D1.normal_load_n / (D1.G * D1.a_m * D1.b_m * D1.C22)
    validation(
        "creep",
        "saturation creepage of contact set D1",
        0.0099,
        gamma_sat,
        "1e-4 abs",
        "Ding (2018), contact set D1",
    )
    # docs/validation.md#creep: 0.0099 for set D1
    assert gamma_sat == pytest.approx(0.0099, abs=1e-4)
    mu, jac, _ = vermeulen_johnson(0.0, 1.2 * gamma_sat, D1)
    assert mu[1] == pytest.approx(-D1.mu0) and abs(jac[1, 1]) < 1e-10  # zero up to rounding


@settings(deadline=None, max_examples=60)
@given(st.floats(-0.02, 0.02), st.floats(-0.02, 0.02))
def test_vj_is_odd_opposes_creepage_and_derivatives_match_finite_differences(g1, g2):
    mu, jac, dN = vermeulen_johnson(g1, g2, D1)
    mu_neg, _, _ = vermeulen_johnson(-g1, -g2, D1)
    np.testing.assert_allclose(mu_neg, -mu, atol=1e-15)
    assert mu[0] * g1 <= 0 and mu[1] * g2 <= 0
    assert np.hypot(*mu) <= D1.mu0 + 1e-12
    h = 1e-7
    for j, (d1, d2) in enumerate(((h, 0.0), (0.0, h))):
        fd = (
            vermeulen_johnson(g1 + d1, g2 + d2, D1)[0] - vermeulen_johnson(g1 - d1, g2 - d2, D1)[0]
        ) / (2 * h)
        np.testing.assert_allclose(jac[:, j], fd, rtol=1e-4, atol=1e-3)
    from dataclasses import replace

    dn = 1.0
    up = replace(
        D1,
        normal_load_n=D1.normal_load_n + dn,
        a_m=D1.a_m * (1 + dn / D1.normal_load_n) ** (1 / 3),
        b_m=D1.b_m * (1 + dn / D1.normal_load_n) ** (1 / 3),
    )
    down = replace(
        D1,
        normal_load_n=D1.normal_load_n - dn,
        a_m=D1.a_m * (1 - dn / D1.normal_load_n) ** (1 / 3),
        b_m=D1.b_m * (1 - dn / D1.normal_load_n) ** (1 / 3),
    )
    fd_n = (vermeulen_johnson(g1, g2, up)[0] - vermeulen_johnson(g1, g2, down)[0]) / (2 * dn)
    np.testing.assert_allclose(dN, fd_n, rtol=1e-3, atol=1e-9)


def test_huang_slope_turning_point(validation):
    """docs/theory/contact.md#creep: lambda_f = 0.7, kappa = 0.005, set D1 at 42 kN peak at gamma_c
    = 0.004."""
    from dataclasses import replace

    contact = replace(D1, normal_load_n=42e3)
    g = np.linspace(1e-5, 0.02, 200001)
    mu, slope = huang_creep(g, contact, 0.7, 0.005)
    validation(
        "creep",
        "Huang law turning point, set D1 at 42 kN",
        0.0040,
        g[np.argmax(np.abs(mu))],
        "5e-5 abs",
        "Ding (2018)",
    )
    assert g[np.argmax(np.abs(mu))] == pytest.approx(0.0040, abs=5e-5)
    fd = np.gradient(mu, g)
    np.testing.assert_allclose(slope[1000:-1000:5000], fd[1000:-1000:5000], rtol=1e-3, atol=1e-6)


def test_polach_gradient():
    mu, grad = polach_friction(0.003, -0.004, 10.0, 0.55, 0.4, 0.6)
    h = 1e-7
    fd1 = (
        polach_friction(0.003 + h, -0.004, 10.0, 0.55, 0.4, 0.6)[0]
        - polach_friction(0.003 - h, -0.004, 10.0, 0.55, 0.4, 0.6)[0]
    ) / (2 * h)
    assert grad[0] == pytest.approx(fd1, rel=1e-6)
    assert polach_friction(0.0, 0.0, 10.0, 0.55, 0.4, 0.6)[0] == pytest.approx(0.55)
    assert polach_friction(10.0, 0.0, 10.0, 0.55, 0.4, 0.6)[0] == pytest.approx(
        0.55 * 0.4, rel=1e-6
    )


def test_sliding_law_opposes_the_sliding_direction_and_falls():
    """Pure sliding: |mu| = mu0 along -gamma in the (1, 2) plane, no spin, no semi-axes needed;
    with Huang's factor it falls with the sliding speed (negative slope), zero at no sliding."""
    from femodal.rom.contact.creep import sliding_law

    law = sliding_law(0.3)
    mu = law(np.array([0.003, -0.004, 0.2]))
    assert np.hypot(mu[0], mu[1]) == pytest.approx(0.3) and mu[2] == 0.0
    np.testing.assert_allclose(mu[:2] / 0.3, [-0.6, 0.8])
    assert np.all(law(np.zeros(3)) == 0)
    falling = sliding_law(0.3, lambda_f=0.5, kappa=0.005)
    a, b = (abs(falling(np.array([0.0, -g, 0.0]))[1]) for g in (0.01, 0.02))
    assert a > b and a < 0.3
