"""The parametric wheel's parameters (SI units, metres): every dimension of a solid wheel's section,
its tread profile and its hollow wear, as a frozen record, and the built-in example;
femodal.wheel.design builds the section."""

from __future__ import annotations

from dataclasses import dataclass

from ..materials import STEEL, Material

__all__ = ["WheelDesign", "EXAMPLE_WHEEL"]


@dataclass(frozen=True, kw_only=True)
class WheelDesign:
    """Design parameters of a solid wheel; every length in metres.

    Attributes
    ----------
    nominal_radius_m
        Rolling radius at the profile's reference point.
    profile
        A shipped profile name (``"S1002"``, ``"worn_high_mileage"``) or a path to a ``.prw`` file.
    profile_reference_y_m
        Lateral position of the rolling-circle point in the profile file's own frame.
    rim_width_m
        Axial width of the rim, measured from the back of the flange.
    rim_depth_m
        Radial distance from the nominal radius down to the inner surface of the rim.
    web_thickness_m
        Thickness of the web, normal to its mid-line.
    web_offset_m
        Axial position of the web mid-line at the hub, relative to the rim centre plane
        (positive towards the field side); the web meets the rim at its centre plane.
    web_curvature_m
        Sagitta of the web mid-line between hub and rim (positive bulges to the field side).
    hub_bore_radius_m, hub_outer_radius_m
        Bore radius and outer radius of the hub.
    hub_length_m
        Axial length of the hub.
    hub_offset_m
        Axial position of the hub centre plane relative to the rim centre plane.
    fillet_radius_m
        Radius of the fillets between rim, web and hub.
    hollow_depth_m, hollow_half_width_m
        Parametric hollow wear: the tread sinks by ``hollow_depth_m`` at the tape circle, fading
        as cos^2 to zero at +- ``hollow_half_width_m`` (0: a new profile).
    material
        The wheel material.
    """

    nominal_radius_m: float = 0.46
    profile: str = "S1002"
    profile_reference_y_m: float = 0.0
    rim_width_m: float = 0.135
    rim_depth_m: float = 0.065
    web_thickness_m: float = 0.025
    web_offset_m: float = -0.02
    web_curvature_m: float = 0.01
    hub_bore_radius_m: float = 0.095
    hub_outer_radius_m: float = 0.14
    hub_length_m: float = 0.175
    hub_offset_m: float = -0.03
    fillet_radius_m: float = 0.02
    hollow_depth_m: float = 0.0
    hollow_half_width_m: float = 0.035
    material: Material = STEEL


EXAMPLE_WHEEL = WheelDesign()
"""The built-in example: a 920 mm solid steel wheel with the S1002 tread."""
