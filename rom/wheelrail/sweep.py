"""Contact geometry as a function of the lateral shift: rolling-radius difference, contact
angles and positions, roll, flange-contact onset, and Hertz at each contact point."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from femodal.errors import InputError

from ..contact.hertz import HertzContact, hertz_contact
from .profiles import curvature
from .search import ContactPointGeometry, PlacedPair, WheelsetContact, contact_at

__all__ = [
    "ContactTable",
    "contact_table",
    "flange_onset",
    "linear_parameters",
    "point_curvatures",
    "point_hertz",
    "CURVATURE_FILTER_M",
]

CURVATURE_FILTER_M = 0.004
"""Arc length over which profile curvatures are averaged at a contact point (4 mm: about a
contact semi-axis, enough to average measured profiles' sampling noise)."""


@dataclass(frozen=True)
class ContactTable:
    """The contact of every lateral shift, in order.

    Attributes
    ----------
    y_m : numpy.ndarray
        Lateral shifts, increasing, m.
    contacts : tuple of WheelsetContact
        The contact at each.
    """

    y_m: np.ndarray
    contacts: tuple[WheelsetContact, ...]

    @property
    def delta_r_m(self) -> np.ndarray:
        """Rolling-radius difference r_R - r_L of the main contacts, m."""
        return np.array([c.rolling_radius_difference_m for c in self.contacts])

    def angle_deg(self, side: str) -> np.ndarray:
        """Contact angle of the side's main contact (track axes, towards the field side),
        degrees."""
        return np.array([c.main(side).contact_angle_deg for c in self.contacts])

    @property
    def roll_rad(self) -> np.ndarray:
        """Roll angle of the wheelset at each shift, rad."""
        return np.array([c.roll_rad for c in self.contacts])

    def rows(self) -> list[dict]:
        """One row per (y, side, point) for contact.csv."""
        out = []
        for c in self.contacts:
            for p in c.points:
                out.append(
                    {
                        "y_m": c.y_m,
                        "side": p.side,
                        "point": p.point,
                        "y_wheel_m": p.y_wheel_m,
                        "y_rail_m": p.y_rail_m,
                        "contact_angle_deg": p.contact_angle_deg,
                        "alpha_deg": p.alpha_deg,
                        "rolling_radius_m": p.rolling_radius_m,
                        "gap_m": p.gap_m,
                        "gap_next_m": c.gap_next_m[p.side],
                        "x_m": p.x_m,
                        "theta_rad": p.theta_rad,
                        "roll_rad": c.roll_rad,
                        "z_m": c.z_m,
                    }
                )
        return out


def contact_table(
    pair: PlacedPair, y_m, *, roll: bool = True, yaw_rad: float = 0.0
) -> ContactTable:
    """The contact at every lateral shift ``y_m`` (m, increasing), at yaw ``yaw_rad``.

    Parameters
    ----------
    pair : PlacedPair
        Both sides' profiles placed on the track (m).
    y_m : array_like
        Lateral shifts, m.
    roll : bool
        With the axle's roll.
    yaw_rad : float
        Yaw, rad.

    Returns
    -------
    ContactTable
        The contacts (m, rad).
    """
    y = np.asarray(y_m, dtype=float)
    if np.any(np.diff(y) <= 0):
        raise InputError("lateral shifts must increase.")
    contacts: list[WheelsetContact] = []
    for v in y:  # each shift starts its roll search round its neighbour's
        guess = contacts[-1].roll_rad if contacts and roll else None
        contacts.append(
            contact_at(
                pair,
                float(v),
                roll=roll,
                roll_guess_rad=guess,
                yaw_rad=yaw_rad,
                shift_field="[sweep] y_min_m / y_max_m",
            )
        )
    return ContactTable(y_m=y, contacts=tuple(contacts))


def linear_parameters(table: ContactTable) -> dict:
    """Slopes at the running position (y = 0) for linear wheelset models: Delta r / 2y, the
    contact-angle difference d(tan delta_R - tan delta_L)/dy (1/m) and the roll parameter d phi/dy
    (rad/m), from the two shifts nearest 0 on either side.

    Parameters
    ----------
    table : ContactTable
        A contact table (m, rad).

    Returns
    -------
    dict
        The slopes (dimensionless, 1/m, rad/m).
    """
    y = table.y_m
    i, j = int(np.argmin(np.where(y < 0, -y, np.inf))), int(np.argmin(np.where(y > 0, y, np.inf)))
    if not (y[i] < 0 < y[j]):
        return {}
    tan = lambda k: (
        np.tan(np.radians(table.contacts[k].main("right").contact_angle_deg))
        - np.tan(np.radians(table.contacts[k].main("left").contact_angle_deg))
    )  # noqa: E731
    dy = y[j] - y[i]
    return {
        "delta_r_over_2y": float((table.delta_r_m[j] - table.delta_r_m[i]) / (2 * dy)),
        "contact_angle_difference_per_m": float((tan(j) - tan(i)) / dy),
        "roll_parameter_rad_per_m": float((table.roll_rad[j] - table.roll_rad[i]) / dy),
    }


def flange_onset(table: ContactTable, side: str) -> float:
    """The smallest shift towards ``side`` (right: y > 0, left: y < 0) at which that wheel has a
    flange contact (point 1), m; NaN if none in the table.

    Parameters
    ----------
    table : ContactTable
        A contact table (m).
    side : str
        The wheel.

    Returns
    -------
    float
        The shift, m.
    """
    sign = 1.0 if side == "right" else -1.0
    hits = [
        sign * c.y_m
        for c in table.contacts
        if sign * c.y_m >= 0 and any(p.point == 1 for p in c.closed(side))
    ]
    return float(sign * min(hits)) if hits else float("nan")


def point_curvatures(
    pair: PlacedPair, p: ContactPointGeometry, filter_m: float = CURVATURE_FILTER_M
) -> dict:
    """Principal curvatures at a contact point, 1/m, convex positive: wheel rolling cos(delta_w)/r_c
    (Meusnier), wheel lateral and rail lateral from the profiles (averaged over ``filter_m``).

    Parameters
    ----------
    pair : PlacedPair
        Both sides' profiles placed on the track (m).
    p : ContactPointGeometry
        A contact point (m, rad).
    filter_m : float
        Arc length averaged over, m.

    Returns
    -------
    dict
        The curvatures, 1/m.
    """
    wheel, rail = pair.wheel(p.side), pair.rail(p.side)
    # both profiles run with y_p increasing and z_p down, so curvature() is z''/(1 + z'^2)^(3/2):
    # convex-positive is +that for the rail (a crown) and -that for the wheel (a hollow is negative)
    k_wheel = -curvature(wheel, p.s_wheel_m, filter_m)
    k_rail = curvature(rail, p.s_rail_m, filter_m)
    return {
        "wheel_rolling": float(np.cos(np.radians(p.wheel_angle_deg)) / p.rolling_radius_m),
        "wheel_lateral": k_wheel,
        "rail_lateral": k_rail,
    }


def point_hertz(
    pair: PlacedPair,
    p: ContactPointGeometry,
    normal_load_n: float,
    E: float = 2.1e11,
    nu: float = 0.3,
    filter_m: float = CURVATURE_FILTER_M,
) -> HertzContact:
    """Hertz contact at a point from its curvatures (conformal contact, B <= 0, is an error).

    Parameters
    ----------
    pair : PlacedPair
        Both sides' profiles placed on the track (m).
    p : ContactPointGeometry
        A contact point (m, rad).
    normal_load_n : float
        Normal load, N.
    E : float
        Young's modulus, Pa.
    nu : float
        Poisson's ratio, dimensionless.
    filter_m : float
        Arc length of the curvatures, m.

    Returns
    -------
    HertzContact
        Semi-axes (m) and stiffness (N/m).
    """
    k = point_curvatures(pair, p, filter_m)
    if k["wheel_lateral"] + k["rail_lateral"] <= 0:
        raise InputError(
            f"{p.side} contact at y_wheel = {1e3 * p.y_wheel_m:.2f} mm is conformal (lateral "
            f"curvature sum "
            f"{k['wheel_lateral'] + k['rail_lateral']:.3g} 1/m <= 0): not a Hertz "
            f"contact."
        )
    inv = lambda c: np.inf if abs(c) < 1e-12 else 1.0 / c  # noqa: E731
    return hertz_contact(
        normal_load_n,
        inv(k["wheel_rolling"]),
        inv(k["rail_lateral"]),
        wheel_transverse_radius_m=inv(k["wheel_lateral"]),
        E=E,
        nu=nu,
    )
