"""Sound pictures: radiation efficiency curves, far-field directivity, ⅓-octave spectra in
dB(A). Each function returns a matplotlib Figure (:func:`femodal.viz.plots.save_figure`
writes it).
"""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .plots import _figure, _finish

__all__ = ["directivity_figure", "radiation_figure", "spectrum_figure"]

FAMILY_STYLE = {"axial": "-", "radial": "--", "circumferential": ":"}


def radiation_figure(radiation, family: Sequence[str], title: str = "radiation efficiency"):
    """σ(f) of every mode (log-log), one colour per n, line style per family.

    Parameters
    ----------
    radiation : femodal.sound.ModeRadiation
        The modes' σ over the sweep.
    family : sequence of str
        Family of each mode (axial, radial, circumferential, ...).
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        One panel: σ against frequency in Hz, each mode marked at its own frequency.
    """
    fig, ax = _figure(size=(8.0, 5.0))
    colours = ax._get_lines  # noqa: SLF001 (matplotlib's own cycle, one colour per n)
    palette = {}
    own = (
        radiation.sigma_mode
        if radiation.sigma_mode is not None
        else radiation.sigma_at(radiation.f_mode_hz)
    )
    for row, n, f0, s0, fam in zip(radiation.sigma, radiation.n, radiation.f_mode_hz, own, family):
        colour = palette.setdefault(int(n), colours.get_next_color())
        ax.loglog(radiation.f_hz, row, FAMILY_STYLE.get(fam, "-."), color=colour, lw=0.9)
        ax.plot([f0], [s0], "o", color=colour, ms=3)
    for n, colour in sorted(palette.items()):
        ax.plot([], [], "-", color=colour, label=f"n = {n}")
    for fam, style in FAMILY_STYLE.items():
        if fam in family:
            ax.plot([], [], style, color="k", label=fam)
    ax.set_ylim(1e-4, 3.0)
    _finish([ax], [("frequency [Hz]", "radiation efficiency σ [-]")], title, legend_size=7)
    return fig


def directivity_figure(theta: np.ndarray, levels_db: Mapping[str, np.ndarray], title: str):
    """Far-field directivity in the plane of the axle (polar angle from the axle's +z axis).

    Parameters
    ----------
    theta : numpy.ndarray
        Polar angles, rad.
    levels_db : mapping of str to numpy.ndarray
        Level relative to each curve's maximum, dB, per mode label.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Polar plot, 0 dB at the rim, -40 dB at the centre.
    """
    fig, ax = _figure(size=(6.0, 6.0), subplot_kw={"projection": "polar"})
    for label, level in levels_db.items():
        ax.plot(theta, np.maximum(level, -40.0), lw=1.0, label=label)
    ax.set_theta_zero_location("N")
    ax.set_thetamin(0)
    ax.set_thetamax(180)
    ax.set_rlim(-40, 0)
    ax.set_title(title)
    ax.legend(fontsize=7, loc="lower left")
    return fig


def spectrum_figure(spectrum, names: Sequence[str], title: str, unit: str = "dB(A)"):
    """⅓-octave band levels (A-weighted) at each microphone, bars side by side.

    Parameters
    ----------
    spectrum : femodal.sound.BandSpectrum
        Band levels, shape (microphones, bands).
    names : sequence of str
        Microphone names.
    title : str
        Figure title.
    unit : str
        Axis unit.

    Returns
    -------
    matplotlib.figure.Figure
        Bars per band (nominal centres in Hz) and each microphone's overall level in the legend.
    """
    fig, ax = _figure(size=(8.0, 4.5))
    levels = np.atleast_2d(spectrum.a_weighted_db)
    x = np.arange(len(spectrum.nominal_hz))
    width = 0.8 / len(levels)
    floor = np.nanmin(np.where(np.isfinite(levels), levels, np.nan)) - 20.0
    for i, (row, name) in enumerate(zip(levels, names)):
        total = np.atleast_1d(spectrum.total_dba)[i]
        shown = np.where(np.isfinite(row), row, floor)
        ax.bar(
            x + i * width, shown - floor, width, bottom=floor, label=f"{name}: {total:.1f} {unit}"
        )
    ax.set_xticks(x + 0.4 - width / 2)
    ax.set_xticklabels([f"{f:g}" for f in spectrum.nominal_hz], rotation=90, fontsize=7)
    ax.set_ylim(floor, np.nanmax(np.where(np.isfinite(levels), levels, np.nan)) + 5.0)
    _finish([ax], [("⅓-octave band [Hz]", f"level [{unit}]")], title)
    return fig
