"""σ(f) of the example wheel's modes: convergence, the axle in the bore, bounds, repeatability;
the engineering estimates' limits."""

import numpy as np
import pytest

from femodal.errors import InputError
from femodal.sound import (
    KA_DISC,
    NO_AXLE,
    RIGID_AXLE,
    axial_mode_estimate,
    cylinder_efficiency,
    mode_estimate,
    mode_radiation,
    wetted_surface,
)

F = [300.0, 1500.0, 3000.0]


@pytest.fixture(scope="module")
def picked(example_basis):
    labels = ["(0,0)", "(2,0)", "(1,1)", "(5,0)", "(2,r)"]
    return [example_basis.index(label) for label in labels]


@pytest.fixture(scope="module")
def radiation(example_basis, picked):
    return mode_radiation(example_basis, F, picked)


@pytest.mark.slow
def test_sigma_is_near_a_converged_surface(example_basis, picked, radiation, validation):
    # the default: the FE boundary resampled to 8 panels per wavelength (10 mm at most on the
    # wheel, 20 mm on the axle); the reference: every FE boundary edge split to 3 mm, 833
    # panels. Within 3 % (measured 2.0 %)
    reference = mode_radiation(
        example_basis, F, picked, surface=wetted_surface(example_basis, 0.003)
    )
    change = np.abs(radiation.sigma / reference.sigma - 1)
    assert change.max() < 0.03
    validation(
        "sound-wheel",
        "σ of five modes at 0.3, 1.5, 3 kHz: default panels vs the FE boundary in 3 mm, worst",
        1.0,
        1.0 + float(change.max()),
        0.03,
        "the same BEM on a surface of 833 panels",
    )


def test_sigma_is_bounded_and_grows_to_one(radiation):
    assert np.all(radiation.sigma > 0)
    assert np.all(radiation.sigma < 2.0)  # σ > 2 would be a bug (docs/theory/sound.md)
    assert np.all(radiation.sigma[:, -1] > 0.3)  # every mode radiates well at 3 kHz
    # the low-order axial modes are compact sources at 300 Hz: a monopole-like (0,0) and the
    # (2,0), a quadrupole, far below it
    assert radiation.sigma[1, 0] < 0.3 * radiation.sigma[0, 0]


def test_the_axle_in_the_bore_matters_for_the_lowest_modes(example_basis, validation):
    mode = [example_basis.index("(1,0)")]
    open_bore = mode_radiation(example_basis, [300.0], mode, NO_AXLE)
    with_axle = mode_radiation(example_basis, [300.0], mode, RIGID_AXLE)
    ratio = with_axle.sigma[:, 0] / open_bore.sigma[:, 0]
    # the (1,0) rocks the wheel about a diameter: through an open bore the air short-circuits
    # the two faces; the axle's baffle blocks that path and σ rises (measured +33 %)
    assert ratio[0] > 1.1
    validation(
        "sound-wheel",
        "(1,0) at 300 Hz: σ with a rigid axle over σ with an open bore",
        1.0,
        float(ratio[0]),
        "reported",
        "the same wheel, two baffles",
    )


def test_the_same_input_gives_the_same_numbers(example_basis, picked, radiation):
    again = mode_radiation(example_basis, F[:1], picked)
    assert np.array_equal(again.sigma, radiation.sigma[:, :1])


def test_bad_frequencies_are_refused(example_basis):
    for f in ([-100.0], [0.0], [np.nan], []):
        with pytest.raises(InputError, match="frequencies"):
            mode_radiation(example_basis, f)


def test_estimates_meet_their_limits():
    ka = np.array([1e-2, 100.0])
    assert cylinder_efficiency(0, ka)[1] == pytest.approx(1.0, rel=0.01)
    # the infinite cylinder's monopole: σ → (π/2) ka at small ka
    assert cylinder_efficiency(0, ka)[0] == pytest.approx(np.pi / 2 * 1e-2, rel=0.01)
    assert axial_mode_estimate(0, ka)[0] == pytest.approx(8e-8 / (27 * np.pi**2), rel=1e-3)
    assert axial_mode_estimate(3, np.array([KA_DISC + 3]))[0] == pytest.approx(0.5)
    assert np.isnan(mode_estimate("circumferential", 1, 1000.0, 0.46, 343.0))


@pytest.mark.slow
def test_the_coarse_outline_of_the_cross_check_is_the_same_wheel(example_basis):
    # the 3D cross-check's resampled outline (tests/bem3d.py) gives the FE-based surface's σ
    # within 3 %: it tests the wheel, not another body
    from bem3d import axisymmetric_sigma, coarse_section, mode_velocity

    i = example_basis.index("(1,1)")
    f = float(example_basis.f_hz[i])
    surface = coarse_section(example_basis, 0.025)
    coarse = axisymmetric_sigma(surface, 1, mode_velocity(example_basis, i, surface, f), f)
    assert coarse == pytest.approx(
        mode_radiation(example_basis, [f], [i], NO_AXLE).sigma[0, 0], rel=0.03
    )


def test_each_mode_is_solved_at_its_own_frequency(example_basis, picked, radiation):
    """σ of a mode at its own frequency is a BEM solve there, not read off the sweep: the σ(f)
    curves oscillate between the sweep's points (by 13 % for (1,1) on the default sweep)."""
    k = 2  # (1,1)
    j = picked[k]
    f_own = float(example_basis.f_hz[j])
    direct = mode_radiation(example_basis, [f_own], [j])
    assert radiation.sigma_mode[k] == direct.sigma[0, 0]
    assert radiation.sigma_mode.shape == (len(picked),)
    interpolated = radiation.sigma_at(radiation.f_mode_hz)[k]
    assert abs(interpolated / radiation.sigma_mode[k] - 1) > 1e-3  # the sweep is no stand-in
