"""A wheelset as one axisymmetric body: the axle and two wheels pressed on, down to the axis.

The section lies in (r, z) with z along the axle from its mid-plane (+z: the right wheel) and
reaches r = 0, where the harmonic FE applies each harmonic's axis conditions
(docs/theory/harmonic-fe.md#axis). The wheels are :class:`~femodal.wheel.design.WheelDesign`
sections
placed at the back-to-back distance, the left one mirrored; their bores and the axle's wheel
seats share their boundary, so the mesh is conforming there: the press fits are tied.

The default axle is a plausible standard-gauge passenger axle, not a drawing: 130 mm journals
with the bearing centres 2.0 m apart, 165 mm dust-guard seats, wheel seats of the wheels' bore
(190 mm for the example wheel), a 160 mm body, and 25 mm fillets at every step (the steps of
EN 13103 designs lie within these proportions).
"""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import box

from ..errors import InputError
from ..geometry.outlines import validate_outline
from ..geometry.section import BoundaryPart, Region, Section, validate_section
from ..wheel.design import build_wheel_section
from .checks import (
    AXLE_RANGES_M,
    HUB_LENGTH_M,
    WHEEL_RADIUS_M,
    _check_disc_lengths,
    check_axle,
    check_wheels,
)
from .parts import (
    BACK_TO_BACK_M,
    EXAMPLE_WHEELSET,
    GREY_CAST_IRON,
    AxleDesign,
    BrakeDisc,
    WheelsetDesign,
)

__all__ = [
    "check_axle",
    "check_wheels",
    "check_discs",
    "AXLE_RANGES_M",
    "WHEEL_RADIUS_M",
    "HUB_LENGTH_M",
    "disc_outline",
    "AxleDesign",
    "BrakeDisc",
    "GREY_CAST_IRON",
    "WheelsetDesign",
    "EXAMPLE_WHEELSET",
    "BACK_TO_BACK_M",
    "build_wheelset_section",
    "axle_outline",
    "wheel_placement",
]


def wheel_placement(design: WheelsetDesign, side: str):
    """The map of a wheel's own (r, z) into the wheelset's: its flange back at +-B/2, the left
    wheel mirrored (the wheel frame's -z is inboard).

    Parameters
    ----------
    design : WheelsetDesign
        The wheelset.
    side : {"right", "left"}
        The wheel.

    Returns
    -------
    callable
        ``move(points)``: (n, 2) wheel-frame points to wheelset-frame points, m.
    """
    wheel = design.right if side == "right" else design.left
    return _placement(build_wheel_section(wheel), side, design.back_to_back_m)


def _placement(section: Section, side: str, back_to_back_m: float):
    """:func:`wheel_placement` of a wheel whose section is built already."""
    shift = back_to_back_m / 2 - float(section.part("flange").points[:, 1].min())
    sign = 1.0 if side == "right" else -1.0

    def move(points):
        p = np.atleast_2d(np.asarray(points, dtype=float))
        return np.column_stack([p[:, 0], sign * (p[:, 1] + shift)])

    return move


def _placed_wheel(design: WheelsetDesign, side: str) -> Section:
    """The wheel's section in the wheelset's frame (:func:`wheel_placement`)."""
    wheel = design.right if side == "right" else design.left
    section = build_wheel_section(wheel)
    move = _placement(section, side, design.back_to_back_m)
    outline = move(section.regions[0].outline)
    if side == "left":  # mirrored: the same counter-clockwise order
        outline = outline[::-1]
    return Section(
        regions=(Region(name=f"wheel_{side}", outline=outline, material=wheel.material.name),),
        materials=dict(section.materials),
        parts=tuple(
            BoundaryPart(name=f"{p.name}_{side}", points=move(p.points)) for p in section.parts
        ),
        contact_point=tuple(move([section.contact_point])[0]),
    )


def axle_outline(design: WheelsetDesign) -> np.ndarray:
    """The axle's (r, z) outline: journals, dust-guard seats, wheel seats under each hub, the
    body, filleted steps; from the axis r = 0 (m).

    Parameters
    ----------
    design : WheelsetDesign
        The wheelset, m.

    Returns
    -------
    numpy.ndarray
        (n, 2), (r, z) in m, round the axle's half-section.
    """
    a = check_axle(design.axle)
    half = a.bearing_centres_m / 2 + a.journal_length_m / 2
    inner_journal = a.bearing_centres_m / 2 - a.journal_length_m / 2
    pieces = [box(0.0, -half, a.journal_radius_m, half)]
    inboard = []
    for side, wheel in (("right", design.right), ("left", design.left)):
        bore = _placed_wheel(design, side).part(f"hub_bore_{side}").points
        # the seat reaches a fillet radius past the hub at both ends: the steps' fillets lie
        # outside the press fit
        z0, z1 = np.sort(bore[:, 1]) + np.array([-1.0, 1.0]) * a.fillet_radius_m
        sign = 1.0 if side == "right" else -1.0
        outboard = z1 if sign > 0 else z0
        if not sign * (z0 if sign > 0 else z1) > 0:
            raise InputError(
                f"[wheelset] back_to_back_m = {design.back_to_back_m} puts the {side} wheel's hub "
                "across the mid-plane (the wheels overlap); give the distance between the flange "
                f"backs, {BACK_TO_BACK_M} m for standard gauge."
            )
        if not a.body_radius_m < wheel.hub_bore_radius_m:
            raise InputError(
                f"axle.body_radius_m = {a.body_radius_m} must be below the {side} wheel's bore "
                f"radius {wheel.hub_bore_radius_m} m (the wheel seat is the larger step)."
            )
        if not a.dust_guard_radius_m < wheel.hub_bore_radius_m:
            raise InputError(
                f"axle.dust_guard_radius_m = {a.dust_guard_radius_m} must be below the {side} "
                f"wheel's bore radius {wheel.hub_bore_radius_m} m (the wheel seat is the larger "
                "step)."
            )
        if not abs(outboard) < inner_journal - a.dust_guard_length_m:
            raise InputError(
                f"the {side} wheel's hub reaches the dust-guard seat; move the bearings out "
                "(axle.bearing_centres_m) or the wheels in."
            )
        pieces.append(box(0.0, z0, wheel.hub_bore_radius_m, z1))  # the wheel seat
        # the dust-guard seat, from the wheel seat out to the journal
        lo, hi = sorted((outboard, sign * inner_journal))
        pieces.append(box(0.0, lo, a.dust_guard_radius_m, hi))
        inboard.append(z0 if sign > 0 else z1)
    pieces.append(box(0.0, min(inboard), a.body_radius_m, max(inboard)))  # the body
    body = shapely.union_all(pieces)
    r = a.fillet_radius_m
    body = body.buffer(r, join_style="mitre", mitre_limit=100.0).buffer(
        -r, join_style="round", quad_segs=8
    )
    body = body.intersection(box(0.0, -half, 1.0, half)).simplify(1e-7)
    return validate_outline(np.asarray(body.exterior.coords), where="axle outline")


def _journal_part(axle: np.ndarray, a: AxleDesign, side: str) -> BoundaryPart:
    """The bearing seat: the axle outline's straight run at the journal radius on ``side`` (the
    fillet to the dust-guard seat is not part of it)."""
    sign = 1.0 if side == "right" else -1.0
    on = np.abs(axle[:, 0] - a.journal_radius_m) < 1e-9
    on &= sign * axle[:, 1] > a.bearing_centres_m / 2 - a.journal_length_m
    z = np.sort(axle[on, 1])
    if len(z) < 2:
        raise InputError(
            f"axle: the {side} journal has no straight seat; shorten axle.fillet_radius_m or "
            "lengthen axle.journal_length_m."
        )
    return BoundaryPart(
        name=f"journal_{side}",
        points=np.array([[a.journal_radius_m, z[0]], [a.journal_radius_m, z[-1]]]),
    )


def disc_outline(disc: BrakeDisc, axle: AxleDesign) -> np.ndarray:
    """A brake disc's (r, z) outline: hub on the axle body, web, friction ring (m).

    Parameters
    ----------
    disc : BrakeDisc
        The disc, m.
    axle : AxleDesign
        The axle it sits on, m.

    Returns
    -------
    numpy.ndarray
        (n, 2), (r, z) in m.
    """
    r0, z = axle.body_radius_m, disc.z_m
    pieces = [
        box(r0, z - disc.hub_length_m / 2, disc.hub_outer_radius_m, z + disc.hub_length_m / 2),
        box(
            disc.hub_outer_radius_m - 1e-9,
            z - disc.web_thickness_m / 2,
            disc.ring_inner_radius_m + 1e-9,
            z + disc.web_thickness_m / 2,
        ),
        box(
            disc.ring_inner_radius_m,
            z - disc.ring_width_m / 2,
            disc.ring_outer_radius_m,
            z + disc.ring_width_m / 2,
        ),
    ]
    body = shapely.union_all(pieces).simplify(1e-7)
    return validate_outline(np.asarray(body.exterior.coords), where="brake disc outline")


def check_discs(design: WheelsetDesign) -> None:
    """An InputError naming the disc and the field unless every disc sits on the axle body,
    between the wheels' seats, apart from the others and shaped hub < web < ring.

    Parameters
    ----------
    design : WheelsetDesign
        The wheelset with its discs, m.
    """
    a = design.axle
    seats = []
    for side in ("right", "left"):
        bore = _placed_wheel(design, side).part(f"hub_bore_{side}").points[:, 1]
        seats.append(np.min(np.abs(bore)) - a.fillet_radius_m)  # the body ends a fillet short
    reach = min(seats)
    spans = []
    for k, d in enumerate(design.discs):
        where = f"[[discs]] {k}"
        _check_disc_lengths(d, where)
        if d.hub_length_m > 2 * reach:
            raise InputError(
                f"{where}: hub_length_m = {d.hub_length_m:g} is longer than the axle body between "
                f"the wheel seats ({2 * reach:.3f} m); give a shorter hub."
            )
        rim = min(w.nominal_radius_m - w.rim_depth_m for w in (design.right, design.left))
        if not d.ring_outer_radius_m < rim:
            raise InputError(
                f"{where}: ring_outer_radius_m = {d.ring_outer_radius_m:g} reaches beyond the "
                f"wheels' rims (below {rim:.3f} m) and would strike the rail; give a smaller ring."
            )
        if (
            not a.body_radius_m
            < d.hub_outer_radius_m
            < d.ring_inner_radius_m
            < d.ring_outer_radius_m
        ):
            raise InputError(
                f"{where}: radii must grow from the axle body ({a.body_radius_m} m) through "
                "hub_outer_radius_m and ring_inner_radius_m to ring_outer_radius_m."
            )
        if not 0 < d.web_thickness_m <= min(d.hub_length_m, d.ring_width_m):
            raise InputError(
                f"{where}: web_thickness_m = {d.web_thickness_m} must be positive and no more than "
                "the hub's length and the ring's width."
            )
        half = max(d.hub_length_m, d.ring_width_m) / 2
        if not abs(d.z_m) + d.hub_length_m / 2 <= reach:
            raise InputError(
                f"{where}: z_m = {d.z_m} puts the disc's hub off the axle body (it runs to +-"
                f"{reach:.3f} m between the wheel seats); move the disc towards the mid-plane."
            )
        spans.append((d.z_m - half, d.z_m + half, k))
    spans.sort()
    for (_, hi, j), (lo, _, k) in zip(spans, spans[1:]):
        if lo < hi:
            raise InputError(f"[[discs]] {j} and {k} overlap; space their z_m further apart.")


def build_wheelset_section(design: WheelsetDesign = EXAMPLE_WHEELSET) -> Section:
    """The validated section of a wheelset: regions ``axle``, ``wheel_right``, ``wheel_left`` and
    ``disc_1``, ``disc_2``, ... (the brake discs, in the order given).

    Parameters
    ----------
    design : WheelsetDesign
        The axle, the wheels and their spacing (m).

    Returns
    -------
    Section
        Reaching the axis; parts ``tread_right``, ``flange_right``, ``hub_bore_right`` (and the
        ``_left`` ones) and ``journal_right``, ``journal_left`` (the bearing seats); the contact
        point is the right wheel's.
    """
    check_axle(design.axle)
    check_wheels(design)
    wheels = [_placed_wheel(design, side) for side in ("right", "left")]
    a = design.axle
    axle = axle_outline(design)
    check_discs(design)
    journals = tuple(_journal_part(axle, a, side) for side in ("right", "left"))
    materials = {a.material.name: a.material}
    for w in wheels:
        materials.update(w.materials)
    discs = []
    for k, disc in enumerate(design.discs):
        materials[disc.material.name] = disc.material
        discs.append(
            Region(name=f"disc_{k + 1}", outline=disc_outline(disc, a), material=disc.material.name)
        )
    section = Section(
        regions=(
            Region(name="axle", outline=axle, material=a.material.name),
            *(w.regions[0] for w in wheels),
            *discs,
        ),
        materials=materials,
        parts=tuple(p for w in wheels for p in w.parts) + journals,
        contact_point=wheels[0].contact_point,
        refine_parts=tuple(
            f"{part}_{side}" for side in ("right", "left") for part in ("tread", "flange")
        ),
    )
    return validate_section(section)
