"""Figures (femodal.viz.plots) for every result type, headless; map SVGs stay small."""

from types import SimpleNamespace

import numpy as np
from reference_helpers import png_stats as _png_stats

from femodal.viz.plots import (
    dispersion_figure,
    mobility_figure,
    nyquist_figure,
    rom_fit_figure,
    save_figure,
    stability_map_figure,
    time_history_figure,
)


def test_plots_for_every_result_type(tmp_path):
    f = np.geomspace(50, 5000, 200)
    Y = 1j * 2 * np.pi * f / (1e8 - (2 * np.pi * f) ** 2 * 10 + 1j * 2 * np.pi * f * 1e3)
    branch = SimpleNamespace(
        label="vertical bending",
        f_hz=f,
        kappa=np.sqrt(f) * (1 - 0.01j),
        decay_db_per_m=0.1 * np.ones_like(f),
    )
    nyq = SimpleNamespace(
        loci=np.stack([np.exp(1j * np.linspace(0, 6, 200)) * 2, np.zeros(200)], axis=1),
        unstable=[SimpleNamespace(f_hz=1000.0, loop_gain=2.0)],
    )
    history = SimpleNamespace(
        t=np.arange(0, 0.05, 1e-4),
        wheel_velocity=np.sin(2 * np.pi * 1e3 * np.arange(0, 0.05, 1e-4))[:, None] * np.ones(4),
    )
    figures = {
        "mobility": mobility_figure(f, {"Y33": Y}),
        "dispersion": dispersion_figure([branch]),
        "rom": rom_fit_figure(f, Y, 1.1 * Y, "3", 0.8),
        "nyquist": nyquist_figure(nyq),
        "map": stability_map_figure(
            np.linspace(0, 1, 20),
            np.linspace(-1, 1, 30),
            np.random.default_rng(0).random((20, 30)) > 0.5,
            "mu",
            "offset [m]",
        ),
        "time": time_history_figure(history),
    }
    for name, fig in figures.items():
        png, svg = save_figure(fig, tmp_path / name, dpi=100)
        shape, spread = _png_stats(png)
        assert shape[0] > 300 and spread > 0.02, name
        assert svg.read_text().lstrip().startswith("<?xml")


def test_map_svg_stays_small(tmp_path):
    """A two-mode map of the CLI's size (401 x 201 cells) is rasterised inside the SVG: under 1 MB
    (vector cells made it 15 MB)."""
    rng = np.random.default_rng(1)
    fig = stability_map_figure(
        np.linspace(-1, 1, 401),
        np.linspace(-10, 10, 201),
        rng.random((401, 201)) > 0.5,
        "mu",
        "offset [mm]",
    )
    _, svg = save_figure(fig, tmp_path / "map")
    assert svg.stat().st_size < 1e6


def test_the_same_figure_writes_the_same_svg(tmp_path):
    """No date and no random clip-path or glyph ids: two writes of one figure are identical."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def svg(name):
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        ax.set_title("σ(f)")
        (path,) = save_figure(fig, tmp_path / name, formats=("svg",))
        return path.read_text()

    first, second = svg("a"), svg("b")
    assert first == second
    assert "<dc:date>" not in first and "clip" in first
