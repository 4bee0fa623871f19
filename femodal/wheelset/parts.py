"""What a wheelset is made of (SI units, metres): the axle, brake discs and the two wheels' designs
with their back-to-back distance, as frozen records; femodal.wheelset.design builds their
section."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..materials import STEEL, Material
from ..wheel.design import EXAMPLE_WHEEL, WheelDesign

__all__ = [
    "BACK_TO_BACK_M",
    "AxleDesign",
    "GREY_CAST_IRON",
    "BrakeDisc",
    "WheelsetDesign",
    "EXAMPLE_WHEELSET",
]


BACK_TO_BACK_M = 1.360
"""Distance between the flange backs of standard-gauge wheelsets, m."""


@dataclass(frozen=True, kw_only=True)
class AxleDesign:
    """A solid axle, symmetric about its mid-plane (lengths in m).

    Parameters
    ----------
    bearing_centres_m : float
        Distance between the axle-box bearing centres.
    journal_radius_m, journal_length_m : float
        The journals (bearing seats), centred on the bearing centres.
    dust_guard_radius_m, dust_guard_length_m : float
        The dust-guard seats inboard of the journals.
    body_radius_m : float
        The body between the wheel seats.
    fillet_radius_m : float
        Fillets at every step.
    material : Material
        Axle steel.
    """

    bearing_centres_m: float = 2.0
    journal_radius_m: float = 0.065
    journal_length_m: float = 0.19
    dust_guard_radius_m: float = 0.0825
    dust_guard_length_m: float = 0.04
    body_radius_m: float = 0.08
    fillet_radius_m: float = 0.025
    material: Material = STEEL


GREY_CAST_IRON = Material(name="grey cast iron", E=1.1e11, nu=0.26, rho=7200.0)
"""A brake disc's material (grey cast iron, EN-GJL-250, in round figures)."""


@dataclass(frozen=True, kw_only=True)
class BrakeDisc:
    """An axle-mounted brake disc (m): a hub pressed on the axle body, a web, a friction ring.

    The ring is solid: a ventilated disc (two friction plates and cooling vanes) is given as the
    solid ring of its outer dimensions with its density scaled to its mass (the vanes add
    little stiffness out of plane; an equivalent ring, not the vanes' own modes).

    Parameters
    ----------
    z_m : float
        Position of the disc's mid-plane along the axle (wheelset frame: + towards the right
        wheel, 0 at the mid-plane).
    hub_outer_radius_m, hub_length_m : float
        The hub: from the axle body's surface out to this radius, this long.
    web_thickness_m : float
        The web joining hub and ring.
    ring_inner_radius_m, ring_outer_radius_m, ring_width_m : float
        The friction ring.
    material : Material
        The disc's material.
    """

    z_m: float = 0.0
    hub_outer_radius_m: float = 0.13
    hub_length_m: float = 0.16
    web_thickness_m: float = 0.04
    ring_inner_radius_m: float = 0.2
    ring_outer_radius_m: float = 0.32
    ring_width_m: float = 0.11
    material: Material = GREY_CAST_IRON


@dataclass(frozen=True, kw_only=True)
class WheelsetDesign:
    """An axle with a wheel on each end (lengths in m).

    Parameters
    ----------
    axle : AxleDesign
        The axle; its wheel seats take each wheel's bore radius and hub length.
    right, left : WheelDesign
        The wheels (they may differ: two designs, or a worn one).
    back_to_back_m : float
        Distance between the flange backs.
    discs : tuple of BrakeDisc
        Axle-mounted brake discs (none by default; a disc-braked passenger wheelset has two to
        four).
    """

    axle: AxleDesign = field(default_factory=AxleDesign)
    right: WheelDesign = EXAMPLE_WHEEL
    left: WheelDesign = EXAMPLE_WHEEL
    back_to_back_m: float = BACK_TO_BACK_M
    discs: tuple[BrakeDisc, ...] = ()


EXAMPLE_WHEELSET = WheelsetDesign()
"""The example wheels (920 mm, S1002) on the default passenger axle at 1360 mm."""
