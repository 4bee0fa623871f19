"""Equivalent modal track fitted to the analytical track mobilities
(docs/theory/track.md#equivalent-track)."""

import numpy as np
import pytest

from femodal.errors import InputError
from femodal.rail.track import track_point_mobilities
from femodal.rom.rail_rom import (
    DING_TRACK_MODES,
    fit_rail_mobility,
    fractional_parameters,
    modal_mobility,
    track_rom,
)
from femodal.rom.squeal import fractional_mobility
from femodal.rom.statespace import passivity_margin, state_space

F = np.geomspace(50.0, 5000.0, 400)


@pytest.fixture(scope="module")
def fits():
    return {d: fit_rail_mobility(F, Y, direction=d) for d, Y in track_point_mobilities(F).items()}


@pytest.mark.parametrize("direction", ["1", "2", "3"])
def test_fit_within_one_db_rms(fits, direction):
    fit = fits[direction]
    assert fit.rms_error_db < 1.0
    assert fit.passive and fit.stable


def test_vertical_fit_recovers_the_two_cut_on_peaks(fits):
    """The analytical two-layer model peaks at 116 and 307 Hz (docs/theory/track.md#beam-models);
    the fitted
    natural frequencies land within 15 % (viscous modes peak off their natural frequency)."""
    f = np.array(fits["3"].modes.f_hz[:2])
    assert f[0] == pytest.approx(116.0, rel=0.15) and f[1] == pytest.approx(307.0, rel=0.15)
    assert fits["3"].modes.f_hz[-1] == 20e3


def test_spin_fit_reports_its_error(fits):
    """The spin target has no peak; the fit says so in its notes and reports its error."""
    spin = fits["6"]
    assert any("no peak" in n for n in spin.notes)
    assert np.isfinite(spin.rms_error_db) and spin.report()["rms_error_db"] == spin.rms_error_db


def test_published_static_stiffnesses(validation):
    """docs/theory/track.md#equivalent-track sanity values: 97 MN/m vertical, 6.2 lateral, 210
    longitudinal, 3.8 MN m/rad spin."""
    expected = {"3": 97e6, "2": 6.2e6, "1": 210e6, "6": 3.8e6}
    for d, k in expected.items():
        m = DING_TRACK_MODES[d]
        flex = sum(p**2 / (2 * np.pi * f) ** 2 for f, p in zip(m.f_hz, m.phi))
        validation(
            "track-models",
            f"equivalent track static stiffness, direction {d}",
            k,
            1 / flex,
            0.03,
            "Ding (2018), Tables 4-3 to 4-6",
        )
        assert 1 / flex == pytest.approx(k, rel=0.03)


def test_track_rom_is_passive_and_block_diagonal():
    rom = track_rom()
    assert rom.outputs == ("1", "2", "3", "6")
    Y = rom.mobility(np.geomspace(1, 3e4, 3000))
    assert passivity_margin(Y) >= 0
    np.testing.assert_allclose(Y[:, 1, 2], 0)
    assert state_space(rom).is_stable()
    np.testing.assert_allclose(
        Y[:, 2, 2],
        modal_mobility(
            np.geomspace(1, 3e4, 3000),
            *[DING_TRACK_MODES["3"].__getattribute__(k) for k in ("f_hz", "phi", "zeta")],
        ),
    )


def test_fractional_parameters_round_trip():
    Y = fractional_mobility(F, 4e-6, 2000.0, -0.4)
    Y0, alpha = fractional_parameters(F, Y, 2000.0)
    assert Y0 == pytest.approx(4e-6, rel=1e-3) and alpha == pytest.approx(-0.4, abs=1e-3)


def test_fit_rejects_bad_arrays():
    with pytest.raises(InputError, match="f_hz and Y"):
        fit_rail_mobility(F[:5], np.ones(5), direction="3")
