"""Nonlinear time integration (femodal.rom.squeal.timedomain): growth where CEA is unstable, loss of
contact."""

import numpy as np
import pytest

from femodal.rom.contact.creep import CreepContact, vj_huang_law
from femodal.rom.contact.point import vj_huang_contact
from femodal.rom.squeal import (
    NonlinearContact,
    complex_eigenvalues,
    limit_cycle,
    simulate,
)
from femodal.rom.statespace import modal_model

D1 = CreepContact(a_m=5e-3, b_m=5e-3, G=8.1e10, normal_load_n=42e3, mu0=0.4, C11=4.12, C22=3.699)


@pytest.mark.parametrize("zeta,grows", [(0.02, True), (0.05, False)])
def test_time_domain_grows_where_cea_is_unstable(zeta, grows, validation):
    """Ding's single mode (78 kg at 1102 Hz) on the falling branch at gamma0 = 0.01: zeta_min =
    0.033."""
    law = vj_huang_law(D1, lambda_f=0.7, kappa=0.005)
    c = vj_huang_contact(-0.01, D1, k_hertz_n_per_m=1e9, speed_m_s=10.0, lambda_f=0.7, kappa=0.005)
    w = modal_model([1102.0], [zeta], [[1 / np.sqrt(78.0)], [0.0]], ("tread.2", "tread.3"))
    assert bool(complex_eigenvalues(w, None, [c]).unstable) is grows
    h = simulate(
        w, None, [NonlinearContact(c, law, (0.0, -0.01, 0.0))], 0.12, initial_velocity=1e-3
    )
    lc = limit_cycle(h, 0.03)
    assert (lc.growth_ratio > 3.0) is grows and (lc.growth_ratio < 0.3) is not grows
    if grows:
        validation(
            "squeal-models",
            "time-domain limit cycle of the single mode [Hz]",
            1102.0,
            lc.f_hz,
            0.01,
            "Ding (2018): falling friction at the natural frequency",
        )
        assert lc.f_hz == pytest.approx(1102.0, rel=0.01)


def test_loss_of_contact_zeroes_the_forces():
    from femodal.rom.squeal.timedomain import _force

    c = vj_huang_contact(-0.01, D1, k_hertz_n_per_m=1e9, speed_m_s=10.0)
    nc = NonlinearContact(c, vj_huang_law(D1), (0.0, -0.01, 0.0))
    mu0N0 = vj_huang_law(D1)(np.array([0.0, -0.01, 0.0]), 42e3) * 42e3
    F = _force(nc, np.array([0.0, 0.0, -1e-3, 0.0]), np.zeros(4), mu0N0[[0, 1, 2]])
    assert F[2] == pytest.approx(-42e3) and F[1] + mu0N0[1] == pytest.approx(0.0)
