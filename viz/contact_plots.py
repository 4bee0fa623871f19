"""Contact-geometry figures (matplotlib, no display), from arrays only: rolling-radius difference,
contact angles, equivalent conicity, and the contact points mapped onto both profiles. Lengths in
millimetres on the axes (the profiles' own scale), SI in the arguments."""

from __future__ import annotations

from typing import Mapping, Sequence

import numpy as np

from .plots import _figure, _finish

__all__ = ["delta_r_figure", "contact_angle_figure", "conicity_figure", "contact_map_figure"]


def delta_r_figure(y_m, delta_r_m, title: str = "rolling-radius difference"):
    """Delta r = r_R - r_L against the lateral shift, mm.

    Parameters
    ----------
    y_m : array_like
        Lateral shifts, m.
    delta_r_m : array_like
        r_R - r_L, m.
    title : str
        The title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (mm on its axes).
    """
    fig, ax = _figure()
    ax.plot(1e3 * np.asarray(y_m), 1e3 * np.asarray(delta_r_m), lw=1.2, label="Delta r")
    _finish([ax], [("lateral shift y [mm]", "r_R - r_L [mm]")], title)
    return fig


def contact_angle_figure(y_m, angles_deg: Mapping[str, np.ndarray], title: str = "contact angle"):
    """Contact angle of each side's main contact (towards the field side) against the shift.

    Parameters
    ----------
    y_m : array_like
        Lateral shifts, m.
    angles_deg : mapping of str to numpy.ndarray
        Side -> contact angle, degrees.
    title : str
        The title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure.
    """
    fig, ax = _figure()
    for side, a in angles_deg.items():
        ax.plot(1e3 * np.asarray(y_m), a, lw=1.2, label=side)
    _finish([ax], [("lateral shift y [mm]", "contact angle [deg]")], title)
    return fig


def conicity_figure(rows: Sequence[Mapping], title: str = "equivalent conicity"):
    """The equivalent conicity (dimensionless) against the amplitude (mm), one curve per method.

    Parameters
    ----------
    rows : sequence of mapping
        Rows ``{amplitude_m, lambda_eq, method}`` of a contact-geometry result.
    title : str
        Figure title.

    Returns
    -------
    matplotlib.figure.Figure
        The curves.
    """
    fig, ax = _figure()
    for method in dict.fromkeys(r["method"] for r in rows):
        sel = [r for r in rows if r["method"] == method]
        ax.plot(
            [1e3 * r["amplitude_m"] for r in sel], [r["lambda_eq"] for r in sel], "o-", label=method
        )
    _finish([ax], [("amplitude [mm]", "lambda_eq [-]")], title)
    return fig


def contact_map_figure(
    wheel_yz: np.ndarray,
    rail_yz: np.ndarray,
    y_m,
    y_wheel_m,
    y_rail_m,
    side: str = "right",
    title: str = "",
):
    """Both profiles (contact frame, z down) with the contact points of every shift on them,
    coloured by the shift: where the wheel meets the rail as the wheelset moves.

    Parameters
    ----------
    wheel_yz, rail_yz : numpy.ndarray
        The profiles (n, 2), m.
    y_m : array_like
        Lateral shifts, m.
    y_wheel_m, y_rail_m : array_like
        Contact positions on each profile, m.
    side : str
        The wheel.
    title : str
        The title.

    Returns
    -------
    matplotlib.figure.Figure
        The figure (mm).
    """
    fig, (top, bottom) = _figure(2, 1, size=(7.0, 6.0))
    for ax, yz, pts, name in (
        (top, wheel_yz, y_wheel_m, "wheel"),
        (bottom, rail_yz, y_rail_m, "rail"),
    ):
        ax.plot(1e3 * yz[:, 0], 1e3 * yz[:, 1], "k-", lw=0.8, label=f"{name} profile")
        z = (
            np.interp(pts, yz[:, 0], yz[:, 1])
            if np.all(np.diff(yz[:, 0]) > 0)
            else yz[np.abs(yz[:, 0][None, :] - np.asarray(pts)[:, None]).argmin(axis=1), 1]
        )
        sc = ax.scatter(
            1e3 * np.asarray(pts),
            1e3 * z,
            c=1e3 * np.asarray(y_m),
            s=8,
            cmap="viridis",
            label="contacts",
            rasterized=True,
        )
        ax.invert_yaxis()
        ax.set_aspect("equal", adjustable="datalim")
    fig.colorbar(sc, ax=[top, bottom], label="lateral shift y [mm]")
    _finish(
        [top, bottom],
        [("", "z_p [mm] (down)"), ("y_p [mm] (towards the field side)", "z_p [mm] (down)")],
        title or f"{side} contact points",
    )
    return fig
