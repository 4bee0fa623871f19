"""The passive multi-point rail model fitted to the waveguide's mobility matrix
(femodal.rom.rail_mimo)."""

import numpy as np
import pytest

from femodal.rail import example_rail_job
from femodal.rom.rail_mimo import default_seeds, fit_rail_matrix, matrix_mobility, symmetric_masks
from femodal.rom.statespace import passivity_margin

pytestmark = pytest.mark.slow  # the waveguide rail and its fits: about 50 s before the first test


@pytest.fixture(scope="module")
def rail():
    """The shipped 60E1-on-pads example rail (head centre and 18.5 mm off it), about 9 s."""
    return example_rail_job().run()


@pytest.fixture(scope="module")
def fits(rail):
    f, T = rail.f_hz, rail.transfer
    x = T[:, [0, 3]][:, :, [0, 3]]
    yz = T[:, [1, 2, 4, 5]][:, :, [1, 2, 4, 5]]
    cut = rail.cut_on_hz[(rail.cut_on_hz > 100.0) & (rail.cut_on_hz < 6000.0)]
    sy, sz = (np.append(np.union1d(default_seeds(f, yz[:, k, k], 6), cut), 20e3) for k in (0, 1))
    return {
        "x": (x, fit_rail_matrix(f, x, np.append(default_seeds(f, x[:, 0, 0], 4), 20e3))),
        "yz": (
            yz,
            fit_rail_matrix(
                f,
                yz,
                np.concatenate([sz, sy]),
                symmetric_masks(1, len(sz), len(sy)),
                n_fit=120,
                max_nfev=150,
            ),
        ),
    }


def test_fit_follows_the_waveguide_matrix_within_one_db(fits, rail):
    """100 Hz - 5 kHz, rms per entry, on the example rail: one contact position (the head centre,
    or 18.5 mm off it with its lateral-vertical cross term) within 1 dB, the along-rail block too,
    and both positions at once (the 4 x 4 matrix with transfer terms) within 1.1 dB. Measured on
    the 4 x 4 fit: 0.25-0.75 dB with the waveguide outline's polyline head, 0.36-1.03 dB with
    the 60E1 design head (one transfer term); the fit is a local least-squares optimum and
    sensitive to its seeds (docs/theory/roms.md)."""
    f, T = rail.f_hz, rail.transfer
    for rows in ([1, 2], [4, 5]):
        Y = T[:, rows][:, :, rows]
        sy, sz = (np.append(default_seeds(f, Y[:, k, k], 8), 20e3) for k in (0, 1))
        masks = symmetric_masks(0, len(sz), len(sy)) if rows[0] == 1 else None
        assert fit_rail_matrix(f, Y, np.concatenate([sz, sy]), masks).rms_error_db.max() < 1.0, rows
    assert fits["x"][1].rms_error_db.max() < 1.0
    assert fits["yz"][1].rms_error_db.max() < 1.1


def test_fit_is_passive_and_a_non_passive_one_is_caught(fits):
    Y_model, fit = fits["yz"][1].mobility, fits["yz"][1]
    assert fit.passivity >= 0
    f = np.geomspace(1.0, 1e5, 2000)
    # the mode with the largest resonant peak, reversed, pumps energy in
    k = int(
        np.argmax(
            np.sum(np.abs(fit.phi) ** 2, axis=tuple(range(1, fit.phi.ndim))) / (fit.zeta * fit.f_hz)
        )
    )
    bad = fit.mobility(f) - 2 * matrix_mobility(
        f, fit.f_hz[k : k + 1], fit.zeta[k : k + 1], fit.phi[k : k + 1]
    )
    assert passivity_margin(bad) < 0 and passivity_margin(Y_model(f)) >= 0


def test_cross_terms_vanish_at_the_head_centre_of_the_symmetric_rail(fits, rail):
    """Symmetric modes have no lateral motion at the centre, antisymmetric ones no vertical motion:
    the model's lateral-vertical term there is zero, as the waveguide's (below 1e-4 of vertical)."""
    Y = fits["yz"][1].mobility(rail.f_hz)
    assert (
        np.all(Y[:, 0, 1] == 0)
        and np.abs(rail.transfer[:, 1, 2]).max() < 1e-4 * np.abs(rail.transfer[:, 2, 2]).max()
    )
    # off centre the coupling is kept
    assert np.abs(Y[:, 2, 3]).max() > 0.1 * np.abs(Y[:, 3, 3]).max()


def test_bad_shapes_are_refused():
    from femodal.errors import InputError

    with pytest.raises(InputError, match="n_f, n, n"):
        fit_rail_matrix(np.arange(10.0), np.zeros((10, 2, 3)), [100.0])
