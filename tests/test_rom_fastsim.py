"""FASTSIM against Kalker's linear theory, full slip and Vermeulen-Johnson
(docs/theory/contact.md#creep)."""

import numpy as np
import pytest

from femodal.rom.contact.creep import CreepContact, huang_creep, vermeulen_johnson, vj_huang_law
from femodal.rom.contact.fastsim import fastsim, fastsim_law
from femodal.rom.contact.point import linearise_law

D1 = CreepContact(
    a_m=5e-3, b_m=5e-3, G=8.1e10, normal_load_n=62e3, mu0=0.4, C11=4.12, C22=3.699, C23=1.47
)


@pytest.mark.parametrize("nx", [30, 120])
def test_linear_limit_within_discretisation(nx):
    """Small creepage: F = -G a b C gamma; the trailing node is always in slip, an O(1/nx) error."""
    g = 1e-6
    F = fastsim(g, 0.0, 0.0, D1, nx=nx, ny=40)
    assert F.F1 == pytest.approx(-D1.G * D1.a_m * D1.b_m * D1.C11 * g, rel=1.2 / nx)
    F = fastsim(0.0, g, 0.0, D1, nx=nx, ny=40)
    assert F.F2 == pytest.approx(-D1.G * D1.a_m * D1.b_m * D1.C22 * g, rel=1.2 / nx)


def test_full_slip_saturates_at_mu0_N():
    F = fastsim(0.05, -0.05, 0.0, D1)
    assert np.hypot(F.F1, F.F2) == pytest.approx(D1.mu0 * D1.normal_load_n, rel=2e-3)
    assert F.F1 < 0 < F.F2  # forces on the rail oppose the creepages


def test_fastsim_agrees_with_vermeulen_johnson_in_pure_lateral_creep():
    gam = np.linspace(1e-4, 0.02, 40)
    vj = vermeulen_johnson(np.zeros_like(gam), gam, D1)[0][1]
    fs = np.array([fastsim(0.0, g, 0.0, D1).F2 for g in gam]) / D1.normal_load_n
    assert np.max(np.abs(fs - vj)) < 0.04 * D1.mu0


def test_spin_gives_a_lateral_force_of_kalker_sign():
    F = fastsim(0.0, 0.0, 0.1, D1)
    assert F.F2 < 0 and F.M6 < 0


def test_numerical_linearisation_matches_analytic_slopes():
    law = vj_huang_law(D1, lambda_f=0.7, kappa=0.005)
    for g0 in (-0.002, -0.01, 0.006):
        mu, jac, _ = linearise_law(law, [0.0, g0, 0.0], D1.normal_load_n)
        mu_a, slope = huang_creep(g0, D1, 0.7, 0.005)
        assert mu[1] == pytest.approx(float(mu_a), rel=1e-9)
        assert jac[1, 1] == pytest.approx(float(slope), rel=1e-5)


def test_load_sensitivity_of_laws_matches_vj_analytic():
    law = vj_huang_law(D1)
    mu, jac, dN = linearise_law(law, [0.0, 0.002, 0.0], D1.normal_load_n)
    assert dN[1] == pytest.approx(float(vermeulen_johnson(0.0, 0.002, D1)[2][1]), rel=1e-5)
    fl = fastsim_law(D1, nx=60, ny=30)
    mu_f, jac_f, _ = linearise_law(fl, [0.0, 0.002, 0.0], D1.normal_load_n)
    assert jac_f[1, 1] == pytest.approx(jac[1, 1], rel=0.1)


def test_polach_creep_force_limits_and_derivatives():
    from femodal.rom.contact.creep import polach_friction, polach_law

    law = polach_law(D1, 10.0, A=0.4, B_s_per_m=0.6, k_A=1.0, k_S=1.0)
    g = 1e-7
    mu = law(np.array([0.0, g, 0.0]), D1.normal_load_n)
    assert mu[1] * D1.normal_load_n == pytest.approx(-D1.G * D1.a_m * D1.b_m * D1.C22 * g, rel=1e-4)
    big = law(np.array([0.0, 0.5, 0.0]), D1.normal_load_n)  # full slip: |F| -> mu(w) N
    assert -big[1] == pytest.approx(
        float(polach_friction(0.0, 0.5, 10.0, D1.mu0, 0.4, 0.6)[0]), rel=0.02
    )
    dry = polach_law(D1, 10.0)  # k_A = 1, k_S = 0.4: falling branch at large creepage
    mu0, jac, dN = linearise_law(dry, [0.0, -0.05, 0.0], D1.normal_load_n)
    h = 1e-6
    fd = (
        dry(np.array([0.0, -0.05 + h, 0.0]), D1.normal_load_n)[1]
        - dry(np.array([0.0, -0.05 - h, 0.0]), D1.normal_load_n)[1]
    ) / (2 * h)
    # falling: mu' > 0 in this frame
    assert jac[1, 1] == pytest.approx(fd, rel=1e-4) and jac[1, 1] > 0
    assert mu0[1] > 0 and np.isfinite(dN[1])
