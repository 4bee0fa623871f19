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


def test_a_render_without_a_display_prints_no_vtk_warning_and_has_a_colour_scale(
    example_basis, tmp_path
):
    """Off-screen rendering needs no X server: VTK's fallback warning (printed by VTK itself,
    once per process, so a fresh process renders) is silenced, and the picture carries a colour
    bar: its bottom band holds the colormap's colours."""
    pytest.importorskip("pyvista")
    import os
    import subprocess
    import sys

    import numpy as np
    from matplotlib.image import imread

    from femodal.basis.files import save_basis

    save_basis(example_basis, tmp_path / "basis.h5")
    code = (
        "from femodal.basis.files import load_basis\n"
        "from femodal.viz.render import render_mode\n"
        f"render_mode(load_basis({str(tmp_path / 'basis.h5')!r}), '(3,0)', "
        f"{str(tmp_path / 'm.png')!r}, window_size=(640, 480))\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, env=env, timeout=300
    )
    assert done.returncode == 0, done.stderr
    assert "bad X server" not in done.stderr and "WARN" not in done.stderr, done.stderr
    band = imread(tmp_path / "m.png")[-60:, :, :3]
    saturated = np.ptp(band, axis=-1) > 0.3  # coloured, not white, grey or black
    assert saturated.sum() > 2000
