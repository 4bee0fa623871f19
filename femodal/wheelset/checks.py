"""The plausibility of a wheelset's design (SI units, metres): its axle's lengths within the ranges
of standard-gauge axles, its wheels' radii and hubs within the railway range, and its brake
discs' lengths, each refused naming the key."""

from __future__ import annotations

import math
from dataclasses import fields

from ..errors import InputError
from .parts import (
    AxleDesign,
    BrakeDisc,
    WheelsetDesign,
)

__all__ = ["AXLE_RANGES_M", "WHEEL_RADIUS_M", "HUB_LENGTH_M", "check_wheels", "check_axle"]


AXLE_RANGES_M = {
    "bearing_centres_m": (1.0, 3.0),
    "journal_radius_m": (0.03, 0.15),
    "journal_length_m": (0.05, 0.5),
    "dust_guard_radius_m": (0.04, 0.2),
    "dust_guard_length_m": (0.005, 0.3),
    "body_radius_m": (0.04, 0.2),
    "fillet_radius_m": (0.0, 0.1),
}
"""The lengths of a standard-gauge axle, m (EN 13103 designs lie well within them): outside,
a slip of units is likelier than a design."""


WHEEL_RADIUS_M = (0.15, 0.7)
"""Rolling radii of the wheels of a wheelset, m (railway and tram wheels)."""


HUB_LENGTH_M = (0.05, 0.4)
"""Hub lengths of the wheels of a wheelset, m."""


def check_wheels(design: WheelsetDesign) -> None:
    """An InputError naming the wheel and its key unless both wheels are plausible on the axle:
    a railway radius and hub length.

    Parameters
    ----------
    design : WheelsetDesign
        The wheelset (m).
    """
    for side, wheel in (("right", design.right), ("left", design.left)):
        where = f"the {side} wheel's ([wheels] or [{side}_wheel])"
        lo, hi = WHEEL_RADIUS_M
        if not lo <= wheel.nominal_radius_m <= hi:
            raise InputError(
                f"{where} nominal_radius_m = {wheel.nominal_radius_m:g} m is outside "
                f"{lo:g}-{hi:g} m (railway and tram wheels); check the units (metres)."
            )
        lo, hi = HUB_LENGTH_M
        if not lo <= wheel.hub_length_m <= hi:
            raise InputError(
                f"{where} hub_length_m = {wheel.hub_length_m:g} m is outside {lo:g}-{hi:g} m "
                "(the hubs of railway wheels); check the units (metres)."
            )


def check_axle(a: AxleDesign) -> AxleDesign:
    """``a`` if every length is positive (the fillet radius may be 0) and the dust-guard seat is
    a step up from the journal; else an InputError naming ``axle.<field>``.

    Parameters
    ----------
    a : AxleDesign
        The axle, m.

    Returns
    -------
    AxleDesign
        ``a`` itself (m).
    """
    for f in fields(a):
        if f.name == "material":
            continue
        value = getattr(a, f.name)
        ok = value >= 0 if f.name == "fillet_radius_m" else value > 0
        if not (ok and math.isfinite(value)):
            need = ">= 0" if f.name == "fillet_radius_m" else "a positive length"
            raise InputError(f"axle.{f.name} = {value!r} must be {need} in metres.")
        lo, hi = AXLE_RANGES_M[f.name]
        if not lo <= value <= hi:
            raise InputError(
                f"axle.{f.name} = {value:g} m is outside {lo:g}-{hi:g} m (standard-gauge "
                "axles); check the units (metres)."
            )
    if not a.journal_radius_m < a.dust_guard_radius_m:
        raise InputError(
            f"axle.dust_guard_radius_m = {a.dust_guard_radius_m} must exceed axle.journal_radius_m "
            f"= {a.journal_radius_m} (the seats step up from the journal to the wheel seat)."
        )
    return a


def _check_disc_lengths(d: BrakeDisc, where: str) -> None:
    """Every length of a disc positive and finite, named by its key."""
    for f in fields(d):
        value = getattr(d, f.name)
        if f.name in ("material", "z_m") or not isinstance(value, float | int):
            continue
        if not (math.isfinite(value) and value > 0):
            raise InputError(f"{where}: {f.name} = {value!r} must be a positive length in metres.")
