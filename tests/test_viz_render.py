"""pyvista renders (femodal.viz.render), offscreen."""

import pytest
from reference_helpers import png_stats as _png_stats


def test_pyvista_render_has_the_requested_size_and_is_not_blank(example_basis, tmp_path):
    pytest.importorskip("pyvista")
    from femodal.viz.render import render_mode

    path = render_mode(
        example_basis, "(3,0)", tmp_path / "m.png", window_size=(320, 240), n_theta=32
    )
    shape, spread = _png_stats(path)
    assert shape[:2] == (240, 320) and spread > 0.05
