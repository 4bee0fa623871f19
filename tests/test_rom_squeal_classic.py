"""Classic models (femodal.rom.squeal.classic): Hoffmann's model against its closed-form flutter
threshold and the destabilisation paradox; the mass on a belt against the closed-form stick-slip
cycle and against an independent (regularised, event-free) integration."""

from dataclasses import replace

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from femodal.rom.squeal.classic import HoffmannModel, MassOnBelt, stick_slip_closed_form, stribeck


def test_undamped_hoffmann_threshold_is_the_closed_form():
    m = HoffmannModel()
    crit = m.critical_friction()
    assert crit.mu == pytest.approx(abs(m.undamped_critical_mu()), rel=1e-9)
    s_below, s_above = (
        m.eigenvalues(0.99 * crit.sign * crit.mu),
        m.eigenvalues(1.01 * crit.sign * crit.mu),
    )
    assert np.abs(s_below.real).max() < 1e-9 and s_above.real.max() > 1e-3


def _scan(model, mu_max=2.0, n=200001):
    mu = np.linspace(0.0, mu_max, n)
    for sign in (1.0, -1.0):
        s = model.eigenvalues(sign * mu)
        unstable = np.any(s.real > 1e-9 * np.abs(s), axis=-1)
        if unstable.any():
            yield mu[np.argmax(unstable)]


def test_damping_in_one_direction_lowers_the_threshold_equal_damping_raises_it():
    """The destabilisation paradox: damping the tangential direction only lowers the threshold
    below the undamped one, and it stays lower as the damping vanishes; equal damping raises it.
    Both against a direct eigenvalue scan (step 1e-5)."""
    undamped = abs(HoffmannModel().undamped_critical_mu())
    one = [HoffmannModel(c1_n_s_per_m=c).critical_friction().mu for c in (1e-2, 1e-3, 1e-4)]
    # 0.650 against 0.674 for these springs: 3.6 % lower
    assert all(mu < 0.99 * undamped for mu in one)
    # a limit below the undamped value, not a jump to it
    assert abs(one[-1] - one[-2]) < 0.02 * undamped
    equal = HoffmannModel(c1_n_s_per_m=0.05, c2_n_s_per_m=0.05).critical_friction().mu
    assert equal > undamped
    for model, mu in (
        (HoffmannModel(c1_n_s_per_m=1e-2), one[0]),
        (HoffmannModel(c1_n_s_per_m=0.05, c2_n_s_per_m=0.05), equal),
    ):
        assert min(_scan(model)) == pytest.approx(mu, abs=2e-5)


def test_coulomb_stick_slip_cycle_is_the_closed_form():
    model = MassOnBelt(v_stribeck_m_s=0.0)
    history = model.simulate(0.5)
    cycle, exact = history.last_cycle(), stick_slip_closed_form(model)
    assert cycle["stick_s"] == pytest.approx(exact["stick_s"], rel=1e-4)
    assert cycle["period_s"] == pytest.approx(exact["period_s"], rel=1e-3)
    assert cycle["x_peak_to_peak_m"] == pytest.approx(exact["x_peak_to_peak_m"], rel=1e-3)


def test_stribeck_stick_slip_agrees_with_an_independent_integration():
    """Falling friction: the event-driven solution's limit cycle (stick phase, amplitude) against
    a regularised model (friction mu(v_r) tanh(v_r / 1e-5), stiff solver, no events): within 2 %."""
    model = MassOnBelt(damping_n_s_per_m=0.5)
    cycle = model.simulate(0.6).last_cycle()
    mu = stribeck(model.mu_static, model.mu_dynamic, model.v_stribeck_m_s)
    k, c, m, N, vb = (
        model.stiffness_n_per_m,
        model.damping_n_s_per_m,
        model.mass_kg,
        model.normal_load_n,
        model.belt_speed_m_s,
    )

    def rhs(_t, y):
        vr = vb - y[1]
        return [y[1], (mu(vr) * np.tanh(vr / 1e-5) * N - k * y[0] - c * y[1]) / m]

    t = np.arange(0.0, 0.6, 2e-5)
    sol = solve_ivp(rhs, (0.0, 0.6), [0.0, 0.0], method="LSODA", t_eval=t, rtol=1e-9, atol=1e-12)
    x, v = sol.y
    late = t > 0.35
    sticking = late & (np.abs(vb - v) < 1e-4)  # the regularised stick creeps at |v_r| ~ 1e-5
    edges = np.flatnonzero(np.diff(sticking.astype(int)) == 1)
    ends = np.flatnonzero(np.diff(sticking.astype(int)) == -1)
    durations = [(t[e] - t[s]) for s in edges for e in ends[ends > s][:1]]
    assert durations and np.median(durations) == pytest.approx(cycle["stick_s"], rel=0.02)
    assert np.ptp(x[late]) == pytest.approx(cycle["x_peak_to_peak_m"], rel=0.02)


def test_hoffmann_map_is_positive_exactly_where_the_model_is_unstable():
    from femodal.rom.squeal import hoffmann_map

    model = HoffmannModel()  # its default geometry flutters for negative mu (critical mu = -0.674)
    mu = -np.linspace(0.0, 1.5, 151)
    c2 = np.array([0.0, 0.01, 0.05])
    growth = hoffmann_map(model, mu, "c2_n_s_per_m", c2)
    assert growth.shape == (3, 151)
    for row, c in zip(growth, c2):
        damped = HoffmannModel(c2_n_s_per_m=float(c))
        unstable = damped.is_unstable(mu)
        clear = np.abs(row) > 1e-9  # leave out the marginal undamped roots below flutter
        assert np.array_equal(row[clear] > 0, unstable[clear])
    # damping the normal direction alone lowers the threshold (destabilisation paradox)
    first = [abs(mu[np.argmax(row > 1e-9)]) for row in growth]
    assert first[0] == pytest.approx(abs(model.undamped_critical_mu()), abs=0.01)
    assert 0 < first[1] < first[0] and 0 < first[2] < first[0]


def test_mass_on_belt_steady_sliding_threshold_is_the_closed_form_and_grows_into_stick_slip():
    """Negative damping of a falling law: steady sliding is unstable below v_crit = v_s ln(N dmu /
    (v_s c)); the map's boundary is there, and an independent integration started next to steady
    sliding decays above it and grows (to stick-slip) below it."""
    from femodal.rom.squeal import mass_on_belt_map

    base = MassOnBelt(damping_n_s_per_m=20.0, v_stribeck_m_s=0.05)
    v_crit = base.critical_belt_speed_m_s()
    assert v_crit == pytest.approx(0.05 * np.log(100 * 0.15 / (0.05 * 20.0)))
    speeds = np.linspace(0.02, 0.3, 57)
    growth = mass_on_belt_map(base, speeds, [20.0])[0]
    boundary = speeds[np.argmax(growth < 0)]
    assert boundary == pytest.approx(v_crit, abs=speeds[1] - speeds[0])
    at = replace(base, belt_speed_m_s=v_crit)
    assert abs(at.growth_rate()) < 1e-9 and at.critical_damping_n_s_per_m() == pytest.approx(20.0)

    def amplitude_ratio(v):
        m = replace(base, belt_speed_m_s=v)
        x0 = (
            m.mu_dynamic * m.normal_load_n / m.stiffness_n_per_m
            + (m.mu_static - m.mu_dynamic)
            * np.exp(-v / 0.05)
            * m.normal_load_n
            / m.stiffness_n_per_m
        )
        h = m.simulate(0.4, sample_hz=5e3, x0=x0 + 1e-5, v0=0.0)
        early, late = h.x[(h.t > 0.0) & (h.t < 0.05)], h.x[h.t > 0.35]
        return np.ptp(late) / np.ptp(early)

    assert amplitude_ratio(1.3 * v_crit) < 0.5
    assert amplitude_ratio(0.6 * v_crit) > 2.0
