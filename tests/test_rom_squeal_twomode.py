"""Two-mode model (docs/theory/squeal.md#two-mode) and single-mode falling friction (section 8)."""

import numpy as np
import pytest

from femodal.errors import InputError
from femodal.rom.squeal import (
    TwoModeModel,
    WheelMode,
    critical_slope,
    min_damping_ratio,
    modes_from_basis,
)

# the (6,0) and (3,2) modes of the example wheel, 3 Hz apart (contact shapes from its basis)
PAIR = (
    WheelMode(
        f_hz=3611.8, lateral=0.1038, vertical=0.0116, roll=-0.8912, damping=1e-4, label="(6,0)"
    ),
    WheelMode(
        f_hz=3608.8, lateral=0.0233, vertical=-0.0083, roll=-1.5216, damping=1e-4, label="(3,2)"
    ),
)
K_H = 1.12e9


@pytest.fixture(scope="module")
def model():
    return TwoModeModel(PAIR, K_H, normal_load_n=62e3, speed_m_s=10.0)


def _agree(model, **axes):
    U = model.is_unstable(**axes)
    s = model.eigenvalues(**axes)
    E = np.any(s.real > 1e-9 * np.abs(s), axis=-1)
    return U, E


@pytest.mark.parametrize("axis", ["offset", "angle", "damping", "slope"])
def test_routh_hurwitz_agrees_with_eigenvalues_on_every_map_point(model, axis):
    mu = np.linspace(-1.0, 1.0, 201)[:, None]
    other = {
        "offset": dict(contact_angle_deg=-1.5, lateral_offset_m=np.linspace(-0.01, 0.01, 81)[None]),
        "angle": dict(contact_angle_deg=np.linspace(-30, 30, 81)[None]),
        "damping": dict(contact_angle_deg=-1.5, damping_ratio=np.geomspace(1e-5, 1e-2, 81)[None]),
        "slope": dict(contact_angle_deg=-1.5, friction_slope=np.linspace(-2, 2, 81)[None]),
    }[axis]
    U, E = _agree(model, mu=mu, **other)
    assert U.shape == (201, 81)
    assert 0 < U.mean() < 1  # the map has both regions
    np.testing.assert_array_equal(U, E)


def test_opposite_signs_of_coupling_terms_wherever_unstable(model):
    mu = np.linspace(-1, 1, 401)[:, None]
    off = np.linspace(-0.01, 0.01, 101)[None]
    U = model.is_unstable(mu, -1.5, off)
    K, _ = model.matrices(mu, -1.5, off)
    assert U.any() and np.all((K[..., 0, 1] * K[..., 1, 0])[U] < 0)


def test_mode_parallel_to_contact_plane_is_always_stable():
    flat = (PAIR[0], WheelMode(f_hz=3620.0, lateral=0.05, vertical=0.0, roll=0.0, damping=1e-4))
    m = TwoModeModel(flat, K_H)
    assert not m.is_unstable(np.linspace(-2, 2, 2001), 0.0).any()
    assert (
        m.critical_friction(0.0, mu_max=2.0, mu_sign=-1) is None
        and m.critical_friction(0.0, mu_max=2.0) is None
    )


def test_critical_friction_brackets_the_threshold(model):
    cf = model.critical_friction(-1.5, mu_sign=-1)
    assert cf is not None and 3600 < cf.f_hz < 3620
    assert model.critical_friction(-1.5, mu_sign=+1) is None  # the sign of mu phi_t matters
    assert model.is_unstable(-cf.mu * 1.001, -1.5) and not model.is_unstable(-cf.mu * 0.999, -1.5)


def test_flutter_frequency_lies_between_the_natural_frequencies(model):
    cf = model.critical_friction(-1.5, mu_sign=-1)
    growth, f = model.growth_rate(-(cf.mu + 0.05), -1.5)
    assert growth > 0 and 3608.8 < f < 3611.8


def test_single_mode_threshold_both_sides():
    """One mode with falling friction is unstable exactly when its damping is below the
    friction-induced
    negative damping (docs/theory/squeal.md#falling-friction)."""
    mode = WheelMode(
        f_hz=1102.0, modal_mass=1.0, lateral=1 / np.sqrt(78.0), vertical=0.0, damping=1e-3
    )
    m = TwoModeModel((mode,), K_H, normal_load_n=42e3, speed_m_s=10.0)
    crit = critical_slope(1102.0, 1e-3, 1 / np.sqrt(78.0), 42e3, 10.0)
    assert not m.is_unstable(0.4, 0.0, friction_slope=crit * 0.99)
    assert m.is_unstable(0.4, 0.0, friction_slope=crit * 1.01)
    assert not m.is_unstable(np.linspace(-1, 1, 101), 0.0).any()  # constant friction: never


def test_ding_single_mode_check_values(validation):
    """Class 158, 78 kg at 1102 Hz, N0 = 42 kN, V0 = 10 m/s: slope 8.49 -> zeta_min 0.033
    (docs/theory/squeal.md#falling-friction)."""
    for slope, ref in ((8.49, 0.033), (11.5, 0.045)):
        validation(
            "squeal-models",
            f"single-mode minimum damping, slope {slope}",
            ref,
            min_damping_ratio(slope, 1102.0, 78.0, 42e3, 10.0),
            "5e-4 abs",
            "Ding (2018), Class 158 wheel mode at 1102 Hz",
        )
    assert min_damping_ratio(8.49, 1102.0, 78.0, 42e3, 10.0) == pytest.approx(0.033, abs=5e-4)
    assert min_damping_ratio(11.5, 1102.0, 78.0, 42e3, 10.0) == pytest.approx(0.045, abs=5e-4)


def test_modes_from_basis_mass_normalised(example_basis):
    modes = modes_from_basis(example_basis, ["(4,0)", "(2,r)"])
    assert modes[0].f_hz == pytest.approx(example_basis.f_hz[example_basis.index("(4,0)")])
    assert modes[0].modal_mass == pytest.approx(1.0)
    assert abs(modes[0].lateral) > 10 * abs(modes[0].vertical)  # axial mode


def test_bad_input():
    with pytest.raises(InputError, match="k_hertz"):
        TwoModeModel(PAIR, -1.0)
    with pytest.raises(InputError, match="friction slope needs"):
        TwoModeModel(PAIR, K_H).is_unstable(0.3, 0.0, friction_slope=1.0)
    with pytest.raises(InputError, match="damping"):
        WheelMode(f_hz=100.0, lateral=0.1, vertical=0.1, damping=-0.1)


UNDAMPED = (
    WheelMode(f_hz=3611.8, lateral=0.1038, vertical=0.0116, roll=-0.8912, damping=0.0),
    WheelMode(f_hz=3608.8, lateral=0.0233, vertical=-0.0083, roll=-1.5216, damping=0.0),
)


def test_undamped_critical_friction_is_the_flutter_onset_not_zero():
    """Without damping Routh-Hurwitz's H1 is 0 at every mu: the model is marginally stable until
    its two modes coalesce. The critical friction is that coalescence (checked against a direct
    eigenvalue scan to the scan's step), not mu = 0 (which the old H1 > 0 test returned)."""
    tm = TwoModeModel(UNDAMPED, 1.12e9)
    crit = tm.critical_friction(-1.5, 0.0)
    assert crit is not None and crit.mu > 0.05 and crit.sign == -1.0
    mu = -np.linspace(0.0, 1.0, 20001)
    s = tm.eigenvalues(mu, -1.5, 0.0)
    flutter = np.any(s.real > 1e-7 * np.abs(s), axis=-1)
    assert abs(mu[np.argmax(flutter)]) == pytest.approx(crit.mu, abs=1e-4)
    assert not tm.is_unstable(-0.5 * crit.mu, -1.5, 0.0) and tm.is_unstable(
        -1.01 * crit.mu, -1.5, 0.0
    )


def test_critical_friction_searches_both_signs_by_default():
    """A model unstable only for negative mu: the default call finds it (it returned None for the
    default +1 sign without saying so), and names the sign; an explicit +1 says None."""
    tm = TwoModeModel(UNDAMPED, 1.12e9)
    assert tm.critical_friction(-1.5, 0.0, mu_sign=1.0) is None
    both = tm.critical_friction(-1.5, 0.0)
    assert both.sign == -1.0 and both == tm.critical_friction(-1.5, 0.0, mu_sign=-1.0)


def test_wheel_modes_carry_their_side(example_basis):
    """modes_from_basis names the side; on_side converts right to left as the basis's own left
    shapes; a model mixing sides is refused."""
    from femodal.errors import InputError
    from femodal.rom.squeal import modes_from_basis

    (right,) = modes_from_basis(example_basis, ["(4,0)"], "right")
    (left,) = modes_from_basis(example_basis, ["(4,0)"], "left")
    assert right.side == "right" and right.on_side("left") == left
    with pytest.raises(InputError, match="different wheel sides"):
        TwoModeModel((right, left), 1e9)
