"""The rail's mobility matrix between response points in one cross-section (rail.h5 transfer)."""

import numpy as np
from reference_helpers import COARSE_RAIL_MESH, RAIL_PAD

from femodal.rail import RailSolve, solve_rail
from femodal.rail.section import RailSpec


def test_transfer_matrix_is_reciprocal_keeps_point_mobilities_and_decouples_at_head_centre():
    spec = RailSpec(pad=RAIL_PAD, response_y_m=(0.0, 0.0185))
    result = solve_rail(
        spec, COARSE_RAIL_MESH, RailSolve(f_min_hz=100.0, f_max_hz=3000.0, n_frequencies=30)
    )
    T = result.transfer
    assert T.shape == (30, 6, 6)
    scale = np.abs(T).max()
    # reciprocity: Y_ab = Y_ba
    np.testing.assert_allclose(T, np.swapaxes(T, 1, 2), atol=1e-12 * scale)
    for p in range(2):
        np.testing.assert_allclose(
            T[:, 3 * p : 3 * p + 3, 3 * p : 3 * p + 3], result.mobility[p], atol=1e-14 * scale
        )
    vertical = np.abs(T[:, 2, 2]).max()
    # symmetric rail: no lateral-vertical coupling at the centre
    assert np.abs(T[:, 1, 2]).max() < 1e-4 * vertical
    # 18.5 mm off centre it is strong
    assert np.abs(T[:, 4, 5]).max() > 0.1 * np.abs(T[:, 5, 5]).max()
    # the two points move together: a transfer term the diagonal lacks
    assert np.abs(T[:, 2, 5]).min() > 0
    # along-rail and cross-section motions decouple at x = 0
    assert np.all(T[:, [0, 0, 3, 3], [1, 2, 4, 5]] == 0)
