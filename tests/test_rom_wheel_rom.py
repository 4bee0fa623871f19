"""Wheel ROM from the example basis: equal to the modal sum, rolling doublets, residual
flexibility."""

import numpy as np
import pytest

from femodal.basis.mobility import doublet_frequencies, mobility
from femodal.rom.statespace import state_space
from femodal.rom.wheel_rom import ContactGeometry, wheel_rom

F = np.array([150.0, 700.0, 1300.0, 1961.0, 2400.0, 3300.0, 4100.0])


def _rel(a, b):
    return np.max(np.abs(a - b) / np.abs(b).max(axis=(1, 2), keepdims=True))


@pytest.mark.parametrize("speed", [0.0, 20.0])
@pytest.mark.parametrize("side", ["right", "left"])
def test_rom_equals_modal_sum_exactly(example_basis, speed, side):
    """Without residual, the state-space realisation (gyroscopic pairs for rolling) is eq. (4.1)."""
    g = dict(offset_m=(0.002, 0.01, -0.003), contact_angle_deg=-5.0)
    rom = wheel_rom(
        example_basis, speed_m_s=speed, side=side, contacts=[ContactGeometry(**g)], residual=False
    )
    Y = rom.model.mobility(F)
    assert (
        _rel(Y, mobility(example_basis, F, speed_m_s=speed, side=side, residual=False, **g)) < 1e-9
    )


def test_rolling_poles_are_doublets(example_basis):
    b = example_basis
    rom = wheel_rom(b, speed_m_s=10.0, f_min_hz=1700, f_max_hz=1850, residual=False)
    i = b.index("(4,0)")
    lo, hi = doublet_frequencies(b.f_hz[i], b.n[i], 10.0, b.nominal_radius_m)
    f = np.sort(np.abs(state_space(rom.model).poles().imag)) / (2 * np.pi)
    assert np.min(np.abs(f - lo)) < 1e-3 * lo and np.min(np.abs(f - hi)) < 1e-3 * hi


def test_residual_matches_full_sum_in_band_and_fixes_low_frequencies(example_basis):
    b = example_basis
    full = mobility(b, F)
    stiff = wheel_rom(b, residual_hz=2e5)  # pseudo-modes far above: static residual
    assert _rel(stiff.model.mobility(F), full) < 5e-3
    with_res = wheel_rom(b, f_max_hz=5000.0)
    without = wheel_rom(b, f_max_hz=5000.0, residual=False)
    low = F[:1]
    e_with = _rel(with_res.model.mobility(low), full[:1])
    e_without = _rel(without.model.mobility(low), full[:1])
    assert e_with < 0.01 and e_without > 5 * e_with
    assert with_res.n_pseudo > 0 and np.all(
        np.linalg.eigvalsh(with_res.residual_flexibility) > -1e-15
    )


def test_participation_filter_moves_modes_to_residual(example_basis):
    all_modes = wheel_rom(example_basis, f_max_hz=6000.0)
    few = wheel_rom(example_basis, f_max_hz=6000.0, min_participation=0.05)
    assert len(few.basis_modes) < len(all_modes.basis_modes)
    # the static flexibility of what was dropped is kept
    assert np.trace(few.residual_flexibility) > np.trace(all_modes.residual_flexibility)


def test_several_contacts_share_the_modes(example_basis):
    rom = wheel_rom(
        example_basis,
        contacts=[
            ContactGeometry(name="tread"),
            ContactGeometry(name="flange", offset_m=(0, 0.03, -0.02), contact_angle_deg=60),
        ],
    )
    assert rom.model.outputs[:4] == ("tread.1", "tread.2", "tread.3", "tread.6")
    Y = rom.model.mobility([800.0])[0]
    np.testing.assert_allclose(Y, Y.T, rtol=1e-10, atol=1e-16)  # reciprocal between the points
    one = wheel_rom(
        example_basis,
        contacts=[ContactGeometry(name="flange", offset_m=(0, 0.03, -0.02), contact_angle_deg=60)],
    )
    np.testing.assert_allclose(
        Y[4:, 4:], one.model.mobility([800.0])[0], rtol=1e-8, atol=1e-9 * np.abs(Y).max()
    )
