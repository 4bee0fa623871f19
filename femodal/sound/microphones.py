"""Microphones beside the track, and where they are in a wheel's (r, z, θ) frame.

Track frame: the microphone stands ``distance_m`` from the track centre on the wheel's field
side, ``height_m`` above the rail head and ``along_m`` along the track from the wheel's centre.
The wheel's tape circle runs ``wheel_lateral_m`` from the track centre (0.75 m for standard
gauge); its axis is horizontal and lateral, z positive towards the field side; θ is measured
from the contact point (straight down).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError

__all__ = [
    "ISO_3095_PASS_BY",
    "Microphone",
    "TRACKSIDE_2_5M",
    "WHEEL_LATERAL_M",
    "check_microphones",
    "wheel_coordinates",
]

WHEEL_LATERAL_M = 0.75


@dataclass(frozen=True)
class Microphone:
    """A microphone beside the track.

    Attributes
    ----------
    name
        Name in tables and figures.
    distance_m
        Lateral distance from the track centre, m (on the wheel's field side).
    height_m
        Height above the rail head, m.
    along_m
        Distance along the track from the wheel's centre, m.
    """

    name: str = "microphone"
    distance_m: float = 2.5
    height_m: float = 1.2
    along_m: float = 0.0


TRACKSIDE_2_5M = Microphone("trackside 2.5 m", 2.5, 1.2)
ISO_3095_PASS_BY = Microphone("pass-by 7.5 m", 7.5, 1.2)


def wheel_coordinates(
    microphone: Microphone, rolling_radius_m: float, wheel_lateral_m: float = WHEEL_LATERAL_M
) -> tuple[float, float, float]:
    """The microphone's (r, z, θ) in the wheel's frame, m, m, rad.

    Parameters
    ----------
    microphone
        The microphone.
    rolling_radius_m
        The wheel's rolling radius (its centre's height above the rail head), m.
    wheel_lateral_m
        Lateral distance of the wheel's tape circle from the track centre, m.

    Returns
    -------
    tuple of float
        Radius from the axle's axis, axial position (z > 0 towards the field side) and angle
        from the contact point.
    """
    vertical = microphone.height_m - rolling_radius_m
    r = float(np.hypot(microphone.along_m, vertical))
    theta = float(np.arctan2(microphone.along_m, -vertical))
    return r, float(microphone.distance_m - wheel_lateral_m), theta


def check_microphones(microphones, inside) -> None:
    """An InputError for the first microphone that is not in the air.

    Parameters
    ----------
    microphones : iterable of tuple
        Pairs (microphone, (r, z) in m).
    inside : callable
        True where a point (r, z), m, lies in the body (or its axle baffle).
    """
    for mic, (r, z) in microphones:
        values = (mic.distance_m, mic.height_m, mic.along_m)
        if not all(np.isfinite(values)):
            raise InputError(f"sound microphone '{mic.name}': {values} must be finite, m.")
        if inside(np.array([[r, z]]))[0]:
            raise InputError(
                f"sound microphone '{mic.name}' at {mic.distance_m} m from the track centre, "
                f"{mic.height_m} m high lies inside the wheel or its axle; move it into the air."
            )
