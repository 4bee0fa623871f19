"""From a wheelset's rigid contact to a squeal scenario's contact points: the elastic load split
between tread and flange, Hertz at each point, and the point on the FE section's boundary.

Load sharing (point-contact penetration): let the wheel approach the rail vertically by d_Z from
the touching position; point j (vertical gap g_j, angle delta_j) is compressed by
d_j = max(0, (d_Z - g_j) cos delta_j) along its normal and carries N_j = C_j d_j^(3/2) with its
Hertz constant C_j (N = C d^(3/2)); d_Z solves sum_j N_j cos delta_j = Q, the vertical wheel load.

The FE point: the wheel section's axial z points to the field side with the tape circle at
z = 0 and r = r0 (``femodal.geometry.profiles.tread_on_wheel``), so a wheel contact at profile
position
(y_p, z_p) is (r, z) = (r0 + z_p, y_p). The contact angle given to the wheel's shapes is the one
in wheel axes, alpha = -s delta_w (docs/theory/mobility.md#contact-point; roll and rail inclination
enter the rail
side, which the one-angle contact model here also rotates by it: the difference is the roll, a few
mrad, and the 1:40 inclination on the rail only).
"""

from __future__ import annotations

import dataclasses

import numpy as np
from scipy.optimize import brentq

from femodal.errors import InputError

from ..contact.inputs import ContactInput
from .search import SIDES, ContactPointGeometry, PlacedPair, WheelsetContact
from .sweep import point_hertz

__all__ = ["share_load", "scenario_contacts", "fe_point"]


def share_load(
    pair: PlacedPair,
    points: list[ContactPointGeometry],
    wheel_load_n: float,
    reference_load_n: float = 62e3,
) -> list[float]:
    """Normal loads N_j (N) of a side's closed contact points carrying the vertical load
    ``wheel_load_n``.

    Parameters
    ----------
    pair : PlacedPair
        Both sides' profiles placed on the track (m).
    points : list of ContactPointGeometry
        A side's closed contact points.
    wheel_load_n : float
        The vertical wheel load, N.
    reference_load_n : float
        The load of the nominal stiffness, N.

    Returns
    -------
    list of float
        Normal loads, N.
    """
    if not wheel_load_n > 0:
        raise InputError(
            f"normal_load_n = {wheel_load_n!r} must be a positive vertical wheel load in N."
        )
    consts, cosines, gaps = [], [], []
    for p in points:
        h = point_hertz(pair, p, reference_load_n)
        consts.append(reference_load_n / h.approach_m**1.5)
        cosines.append(np.cos(np.radians(p.contact_angle_deg)))
        gaps.append(p.gap_m)
    C, c, g = np.array(consts), np.array(cosines), np.array(gaps)

    def loads(dz):
        d = np.maximum(0.0, (dz - g) * c)
        return C * d**1.5

    hi = g.min() + 1e-3
    while np.sum(loads(hi) * c) < wheel_load_n:
        hi *= 2
    dz = brentq(lambda x: np.sum(loads(x) * c) - wheel_load_n, g.min(), hi, xtol=1e-15, rtol=1e-14)
    return [float(v) for v in loads(dz)]


def fe_point(p: ContactPointGeometry) -> tuple[float, float]:
    """The point (r, z) of the wheel section's boundary where contact ``p`` lies, m: the rolling
    radius r0 + z_p there, and z = y_p (towards the field side from the tape circle).

    Parameters
    ----------
    p : ContactPointGeometry
        A contact point (m, rad).

    Returns
    -------
    tuple of 2 float
        (r, z), m.
    """
    return (float(p.rolling_radius_m), float(p.y_wheel_m))


def scenario_contacts(
    pair: PlacedPair,
    contact: WheelsetContact,
    side: str,
    wheel_load_n: float,
    template: ContactInput = ContactInput(),
) -> tuple[ContactInput, ...]:
    """The side's closed contact points as squeal contact inputs: named ``tread``/``flange``
    (``flange2``... if more), the wheel-axes contact angle, the load share, Hertz semi-axes and
    stiffness at that load, the FE boundary point; creepage and offset from ``template``.

    Parameters
    ----------
    pair : PlacedPair
        Both sides' profiles placed on the track (m).
    contact : WheelsetContact
        The wheelset's contact at one shift.
    side : str
        The wheel.
    wheel_load_n : float
        The vertical wheel load, N.
    template : ContactInput
        Creepage and offset to copy (dimensionless, m).

    Returns
    -------
    tuple of ContactInput
        The contacts (m, degrees, N, N/m).
    """
    points = contact.closed(side)
    loads = share_load(pair, points, wheel_load_n)
    out, names = [], {}
    for p, load in zip(points, loads):
        if load <= 0:
            continue
        base = "flange" if p.point == 1 else "tread"
        names[base] = names.get(base, 0) + 1
        h = point_hertz(pair, p, load)
        out.append(
            dataclasses.replace(
                template,
                name=base if names[base] == 1 else f"{base}{names[base]}",
                contact_angle_deg=float(-SIDES[side] * p.wheel_angle_deg),
                normal_load_n=load,
                semi_axes_m=(float(h.a_m), float(h.b_m)),
                k_hertz_n_per_m=float(h.normal_stiffness_n_per_m),
                point_rz=fe_point(p),
            )
        )
    return tuple(out)
