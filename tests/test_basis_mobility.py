import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from femodal.basis.mobility import (
    direct_mobility,
    doublet_frequencies,
    mobility,
    rotation_rate,
)
from femodal.fe.assemble import assemble_operators
from femodal.fe.contact_point import observation_operator

F_CHECK = np.array([150.0, 700.0, 1300.0, 2400.0])  # between resonances of the example wheel


def test_standing_mobility_is_reciprocal(example_basis):
    Y = mobility(example_basis, np.linspace(100, 5000, 50))
    np.testing.assert_allclose(Y, np.swapaxes(Y, 1, 2), atol=1e-12 * np.abs(Y).max())


def test_passive_point_mobilities(example_basis):
    Y = mobility(example_basis, np.linspace(50, 8000, 400))
    for j in range(4):
        assert np.all(Y[:, j, j].real >= -1e-15)


@pytest.fixture(scope="module")
def direct(example_section, example_mesh, example_basis):
    ops = assemble_operators(example_mesh, example_section.materials)
    obs = lambda n: observation_operator(ops, example_basis.contact_node, n)
    return direct_mobility(ops, obs, F_CHECK, example_basis.n_max)


def test_modal_sum_agrees_with_direct_harmonic_solve(example_basis, direct):
    """Within 2 % (the issue's tolerance) with residual flexibility; undamped on both sides."""
    Y = mobility(example_basis, F_CHECK, damping_ratio=np.zeros(example_basis.n_modes))
    for i in range(len(F_CHECK)):
        for j in range(4):
            for k in range(4):
                if abs(direct[i, j, k]) > 1e-3 * abs(direct[i]).max():
                    assert Y[i, j, k] == pytest.approx(direct[i, j, k], rel=0.02), (
                        F_CHECK[i],
                        j,
                        k,
                    )


def test_residual_flexibility_reduces_the_low_frequency_error(example_basis, direct):
    zeta0 = np.zeros(example_basis.n_modes)
    with_res = mobility(example_basis, F_CHECK[:1], damping_ratio=zeta0)
    without = mobility(example_basis, F_CHECK[:1], damping_ratio=zeta0, residual=False)
    for j in range(3):  # translations 1, 2, 3
        err_with = abs(with_res[0, j, j] / direct[0, j, j] - 1)
        err_without = abs(without[0, j, j] / direct[0, j, j] - 1)
        assert err_with < 0.2 * err_without


def test_standing_wheel_has_no_type_I_II_cross_terms(example_basis):
    Y = mobility(example_basis, [500.0, 1500.0], directions=(1, 2, 3, 6))
    # 1 and 6 are type II, 2 and 3 type I
    assert np.abs(Y[:, 0, 1:3]).max() < 1e-12 * np.abs(Y).max()
    assert np.abs(Y[:, 3, 1:3]).max() < 1e-12 * np.abs(Y).max()


@settings(deadline=None, max_examples=50)
@given(st.floats(100, 6000), st.integers(1, 12), st.floats(0.1, 60), st.floats(0.2, 0.6))
def test_doublets_are_the_poles_of_the_rolling_pair(f, n, speed, radius):
    """doublet_frequencies against an independent route: the eigenvalues of the rolling pair's
    equations (coordinates w = p_I - i p_II seen from the travelling contact, gyroscopic 2 n Omega J
    and (n Omega)^2 terms, docs/theory/mobility.md#rolling) in first-order form, undamped."""
    from femodal.rom.statespace import first_order_matrix

    wn, n_omega = 2 * np.pi * f, n * speed / radius
    J = np.array([[0.0, 1.0], [-1.0, 0.0]])
    K, C = (wn**2 - n_omega**2) * np.eye(2), 2 * n_omega * J
    poles = np.sort(np.abs(np.linalg.eigvals(first_order_matrix(C, K)).imag))[::2] / (2 * np.pi)
    lo, hi = doublet_frequencies(f, n, speed, radius)
    # lo < 0 once n Omega > omega
    np.testing.assert_allclose(poles, np.sort(np.abs([lo, hi])), rtol=1e-9)


def test_published_doublet(validation):
    # docs/validation.md#rolling-doublets: r0 = 0.42 m, 10 m/s, (4,0) at 1976.2 Hz -> 1961 and 1991
    # Hz
    lo, hi = doublet_frequencies(1976.2, 4, 10.0, 0.42)
    validation(
        "rolling-doublets",
        "(4,0) backward doublet [Hz]",
        1961.0,
        lo,
        "0.1 Hz abs",
        "Thompson (2009), Ding (2018)",
    )
    validation(
        "rolling-doublets",
        "(4,0) forward doublet [Hz]",
        1991.4,
        hi,
        "0.1 Hz abs",
        "Thompson (2009), Ding (2018)",
    )
    assert lo == pytest.approx(1961.0, abs=0.1) and hi == pytest.approx(1991.4, abs=0.1)


def test_rolling_mobility_peaks_at_the_doublets(example_basis):
    b = example_basis
    i = b.index("(4,0)")
    V = 10.0
    lo, hi = doublet_frequencies(b.f_hz[i], 4, V, b.nominal_radius_m)
    for centre in (lo, hi):
        f = np.linspace(centre - 2.0, centre + 2.0, 4001)
        Y = mobility(b, f, directions=(2,), speed_m_s=V)[:, 0, 0]
        assert f[np.argmax(np.abs(Y))] == pytest.approx(centre, abs=2e-3)
    f = np.linspace(b.f_hz[i] - 2.0, b.f_hz[i] + 2.0, 401)  # no peak left at the standing frequency
    rolling = np.abs(mobility(b, f, directions=(2,), speed_m_s=V)[:, 0, 0]).max()
    standing = np.abs(mobility(b, f, directions=(2,))[:, 0, 0]).max()
    assert rolling < 0.05 * standing


def test_rolling_reduces_to_standing_at_zero_speed_and_is_not_reciprocal(example_basis):
    f = np.linspace(200, 3000, 300)
    standing = mobility(example_basis, f)
    np.testing.assert_allclose(
        mobility(example_basis, f, speed_m_s=1e-12),
        standing,
        rtol=1e-6,
        atol=1e-9 * np.abs(standing).max(),
    )
    Yr = mobility(example_basis, f, speed_m_s=15.0)
    Yl = mobility(example_basis, f, speed_m_s=-15.0)
    # docs/theory/mobility.md#rolling: Y_jk(Omega) = Y_kj(-Omega); cross terms differ from their
    # transpose
    np.testing.assert_allclose(Yr, np.swapaxes(Yl, 1, 2), atol=1e-12 * np.abs(Yr).max())
    assert np.abs(Yr - np.swapaxes(Yr, 1, 2)).max() > 1e-6 * np.abs(Yr).max()


def test_rotation_rate_sign():
    assert rotation_rate(10.0, 0.42, "right") == pytest.approx(23.81, abs=0.01)
    assert rotation_rate(10.0, 0.42, "left") == pytest.approx(-23.81, abs=0.01)


def test_left_wheel_flips_cross_mobility_sign(example_basis):
    f = [800.0]
    R = mobility(example_basis, f, directions=(2, 3), side="right")
    L = mobility(example_basis, f, directions=(2, 3), side="left")
    np.testing.assert_allclose(np.diagonal(L, axis1=1, axis2=2), np.diagonal(R, axis1=1, axis2=2))
    np.testing.assert_allclose(L[:, 0, 1], -R[:, 0, 1])
