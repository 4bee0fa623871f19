"""Engineering plots (matplotlib, no display): mobilities, rail dispersion and decay, ROM fits,
Nyquist eigenloci, stability maps, time histories. Each function returns a Figure;
:func:`save_figure` writes PNG and SVG atomically. Frequencies in Hz, SI units on every axis.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from femodal.basis.mobility import mobility
from femodal.files import atomic_write

__all__ = [
    "save_figure",
    "mobility_figure",
    "wheel_mobility_figure",
    "dispersion_figure",
    "rom_fit_figure",
    "nyquist_figure",
    "stability_map_figure",
    "time_history_figure",
]


def _figure(rows: int = 1, cols: int = 1, size=(7.0, 4.5), **kw):
    import matplotlib  # lazy: matplotlib loads only when this runs (start-up time)

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt  # lazy: matplotlib loads only when this runs (start-up time)

    fig, ax = plt.subplots(rows, cols, figsize=size, constrained_layout=True, **kw)
    return fig, ax


def _finish(axes, labels, title: str, legend_size: int = 8):
    """Axis labels ((x, y) per axis), legend on the first axis, title, light grid."""
    for ax, (x, y) in zip(axes, labels):
        if x:
            ax.set_xlabel(x)
        ax.set_ylabel(y)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=legend_size)
    axes[0].set_title(title)


SVG_SALT = "femodal"
"""The salt of matplotlib's SVG element ids (clip paths, glyphs): fixed, so that two runs write
the same SVG (random by default)."""


def save_figure(
    fig, stem: str | Path, formats: Sequence[str] = ("png", "svg"), dpi: int = 150
) -> list[Path]:
    """Write ``stem.png`` and ``stem.svg`` (atomically) and close the figure.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure (axes in SI units).
    stem : str or Path
        Path without the suffix.
    formats : sequence of str
        File types to write.
    dpi : int
        Resolution of the raster formats, dots per inch.

    Returns
    -------
    list of Path
        The files written.
    """
    import matplotlib.pyplot as plt  # lazy: matplotlib loads only when this runs (start-up time)

    paths = []
    for fmt in formats:
        path = Path(f"{stem}.{fmt}")
        # zlib level 3, not 6: a third of the encode time of a large atlas for a few per cent
        extra = {"pil_kwargs": {"compress_level": 3}} if fmt == "png" else {}
        if fmt == "svg":  # the same input gives the same file: no date, fixed clip-path ids
            extra = {"metadata": {"Date": None}}
        with plt.rc_context({"svg.hashsalt": SVG_SALT}):
            atomic_write(
                path,
                lambda tmp, fmt=fmt, extra=extra: fig.savefig(tmp, format=fmt, dpi=dpi, **extra),
            )
        paths.append(path)
    plt.close(fig)
    return paths


def mobility_figure(f_hz, curves: Mapping[str, np.ndarray], title: str = "", unit: str = "m/(s N)"):
    """Magnitude (log) and phase (degrees) of mobilities against frequency (log, Hz).

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    curves : mapping of str to ndarray
        Complex mobilities by legend label.
    title : str
        Figure title.
    unit : str
        Unit of the mobilities, e.g. m/(s N).

    Returns
    -------
    matplotlib.figure.Figure
        Magnitude and phase panels.
    """
    fig, (top, bottom) = _figure(2, 1, size=(7.0, 5.5), sharex=True)
    for name, Y in curves.items():
        top.loglog(f_hz, np.abs(Y), label=name, lw=1)
        bottom.semilogx(f_hz, np.degrees(np.angle(Y)), lw=1)
    bottom.set_ylim(-180, 180)
    _finish([top, bottom], [("", f"|Y| [{unit}]"), ("frequency [Hz]", "phase [deg]")], title)
    return fig


def wheel_mobility_figure(basis, f_min_hz: float = 50.0, n: int = 3000):
    """Standing-wheel contact-point mobility of a basis: lateral, normal and their cross term.

    Parameters
    ----------
    basis : ModalBasis
        The basis.
    f_min_hz : float
        Lowest frequency, Hz (up to the basis's limit).
    n : int
        Number of frequencies.

    Returns
    -------
    matplotlib.figure.Figure
        Mobilities in m/(s N) against frequency in Hz.
    """
    f = np.geomspace(f_min_hz, basis.f_max_hz, n)
    Y = mobility(basis, f, directions=(2, 3))
    return mobility_figure(
        f,
        {"Y22 lateral": Y[:, 0, 0], "Y33 normal": Y[:, 1, 1], "Y23 cross": Y[:, 0, 1]},
        title="wheel contact-point mobility (standing)",
    )


def dispersion_figure(branches, title: str = "rail dispersion"):
    """Re kappa (rad/m) and decay rate (dB/m) of tracked rail branches against frequency (Hz).

    Parameters
    ----------
    branches : sequence of Branch
        The tracked branches of a rail result.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Wavenumber and decay panels.
    """
    fig, (left, right) = _figure(1, 2, size=(10.0, 4.5))
    for b in branches:
        left.plot(b.f_hz, np.abs(b.kappa.real), lw=1, label=b.label)
        right.semilogy(b.f_hz, np.maximum(b.decay_db_per_m, 1e-3), lw=1, label=b.label)
    _finish(
        [left, right],
        [("frequency [Hz]", "wavenumber Re κ [rad/m]"), ("frequency [Hz]", "decay rate [dB/m]")],
        title,
        legend_size=7,
    )
    return fig


def rom_fit_figure(f_hz, target: np.ndarray, fitted: np.ndarray, direction: str, rms_db: float):
    """Target mobility against the fitted equivalent modal model of one direction.

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    target, fitted : numpy.ndarray
        Mobilities, m/(s N).
    direction : str
        The direction.
    rms_db : float
        The fit's rms error, dB.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig = mobility_figure(
        f_hz,
        {"target": target, f"fit ({rms_db:.2f} dB rms)": fitted},
        title=f"rail ROM, direction {direction}",
        unit="rad/(s N m)" if direction == "6" else "m/(s N)",
    )
    return fig


def nyquist_figure(result, title: str = "Nyquist eigenloci"):
    """Eigenloci of the open loop Q(i w) with the +1 point and the unstable crossings marked.

    Parameters
    ----------
    result : NyquistResult
        The Nyquist analysis (frequencies in Hz; the loci are dimensionless).
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        The loci in the complex plane.
    """
    fig, ax = _figure(size=(6.0, 6.0))
    for k in range(result.loci.shape[1]):
        q = result.loci[:, k]
        if np.abs(q).max() > 1e-9:
            ax.plot(q.real, q.imag, lw=0.8, label=f"locus {k}")
    ax.plot([1.0], [0.0], "r+", ms=14, mew=2, label="+1")
    for c in result.unstable:
        ax.plot([c.loop_gain], [0.0], "ko", ms=5)
        ax.annotate(
            f"{c.f_hz:.0f} Hz",
            (c.loop_gain, 0.0),
            textcoords="offset points",
            xytext=(4, 6),
            fontsize=8,
        )
    ax.set_xscale("symlog", linthresh=1.0)
    ax.set_yscale("symlog", linthresh=1.0)
    _finish([ax], [("Re q", "Im q")], title)
    return fig


def stability_map_figure(
    x, y, values, xlabel: str, ylabel: str, title: str = "", cbar: str = "unstable"
):
    """A map over two parameters (e.g. mu x lateral offset): boolean (unstable) or growth rates.

    Parameters
    ----------
    x, y : array_like
        The parameter grids (in their SI units, e.g. mm shown as given).
    values : ndarray
        Shape (len(x), len(y)): booleans, or growth rates in 1/s.
    xlabel, ylabel : str
        Axis labels with units.
    title, cbar : str
        Figure title and colour-bar label.

    Returns
    -------
    matplotlib.figure.Figure
        The map.
    """
    fig, ax = _figure(size=(6.5, 4.8))
    v = np.asarray(values, dtype=float)
    mesh = ax.pcolormesh(
        x,
        y,
        v.T if v.shape == (len(x), len(y)) else v,
        shading="auto",
        cmap="RdYlBu_r",
        rasterized=True,
    )
    fig.colorbar(mesh, ax=ax, label=cbar)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    return fig


def time_history_figure(history, contact: int = 0, title: str = "time history"):
    """Wheel contact velocities against time (s) and their spectrum (limit cycles, Hz).

    Parameters
    ----------
    history : TimeHistory
        The integrated history (velocities in m/s).
    contact : int
        Which contact to show.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        Time and spectrum panels.
    """
    fig, (top, bottom) = _figure(2, 1, size=(7.0, 5.5))
    t = history.t
    for j, name in ((1, "lateral"), (2, "normal")):
        v = history.wheel_velocity[:, 4 * contact + j]
        top.plot(t, v, lw=0.6, label=name)
        n = len(v)
        spec = np.abs(np.fft.rfft(v * np.hanning(n))) * 2 / n
        bottom.semilogy(
            np.fft.rfftfreq(n, t[1] - t[0]), np.maximum(spec, 1e-30), lw=0.8, label=name
        )
    _finish(
        [top, bottom],
        [("time [s]", "velocity [m/s]"), ("frequency [Hz]", "amplitude [m/s]")],
        title,
    )
    return fig
