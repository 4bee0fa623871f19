"""Parametric railway wheel cross-sections (SI units, metres).

The section lies in the (r, z) half-plane with z along the axle, positive towards
the field side, and z = 0 at the profile's reference point (the tape circle), which
sits at the nominal rolling radius. The rim is a block under the tread profile, the
web a band of constant thickness along a (possibly curved) mid-line from the hub to
the rim, the hub a block around the bore; the concave corners between them are
rounded with ``fillet_radius_m``.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon, box

from ..errors import InputError
from ..geometry.profiles import read_profile, tread_on_wheel
from ..geometry.section import BoundaryPart, Region, Section, validate_outline, validate_section
from .parameters import EXAMPLE_WHEEL, WheelDesign

__all__ = [
    "hollow_worn",
    "reprofiled",
    "tread_curve",
    "WheelDesign",
    "EXAMPLE_WHEEL",
    "build_wheel_section",
    "profile_path",
    "SHIPPED_PROFILES",
    "matched_reference_y_m",
    "rim_faces_z",
    "web_midline",
]

_PROFILE_DIR = Path(__file__).resolve().parents[1] / "meshes" / "profiles"
SHIPPED_PROFILES = {"S1002": "MBench_S1002_v3.prw", "worn_high_mileage": "worn_high_mileage.prw"}
TREAD_SIMPLIFY_M = 2e-5
FLANGE_HEIGHT_SHARE = 0.1


def matched_reference_y_m(path: str | Path, base: WheelDesign | None = None) -> float:
    """Tape-circle position of a measured (worn) profile, matched to a base design.

    The tape circle is put at the same distance from the flange tip (the profile's highest
    point) as in the base design's profile.

    Parameters
    ----------
    path : str or Path
        The measured profile (.prw or .ban).
    base : WheelDesign, optional
        The design whose profile and ``profile_reference_y_m`` set the distance (default
        :class:`WheelDesign`'s S1002).

    Returns
    -------
    float
        ``profile_reference_y_m`` for the measured profile, in its file's frame, m.
    """
    base = base or WheelDesign()
    ref_profile = read_profile(profile_path(base.profile))
    tip = ref_profile.y_m[np.argmax(ref_profile.z_m)] - base.profile_reference_y_m
    worn = read_profile(path)
    worn_tip = worn.y_m[np.argmax(worn.z_m)]
    inward = np.sign(np.median(worn.y_m) - worn_tip)  # from the flange towards the field side
    return float(worn_tip + inward * abs(tip))


def profile_path(profile: str) -> Path:
    """Path of a shipped profile name, or the given path.

    Parameters
    ----------
    profile : str
        A shipped profile's name (:data:`SHIPPED_PROFILES`) or a file's path.

    Returns
    -------
    Path
        The profile file (its coordinates in the file's own units, read as m by the readers).
    """
    if profile in SHIPPED_PROFILES:
        return _PROFILE_DIR / SHIPPED_PROFILES[profile]
    path = Path(profile)
    if not path.exists():
        raise InputError(
            f"wheel.profile = '{profile}': no such file and not a shipped profile; "
            f"shipped: {sorted(SHIPPED_PROFILES)}."
        )
    return path


def _check_design(d: WheelDesign) -> None:
    signed = {
        "profile_reference_y_m",
        "web_offset_m",
        "web_curvature_m",
        "hub_offset_m",
        "hollow_depth_m",
    }
    lengths = {k: v for k, v in vars(d).items() if k.endswith("_m") and k not in signed}
    for key, value in lengths.items():
        if not (value > 0):
            raise InputError(f"wheel.{key} = {value!r} must be a positive length in metres.")
        if value > 5:
            raise InputError(
                f"wheel.{key} = {value!r} looks like millimetres; femodal uses metres."
            )
    if not 0.0 <= d.hollow_depth_m < 0.5 * d.rim_depth_m:
        raise InputError(
            f"wheel.hollow_depth_m = {d.hollow_depth_m!r} must be >= 0 and well inside the rim "
            f"(metres)."
        )
    if not d.hub_bore_radius_m < d.hub_outer_radius_m < d.nominal_radius_m - d.rim_depth_m:
        raise InputError(
            "wheel: need hub_bore_radius_m < hub_outer_radius_m < nominal_radius_m - rim_depth_m, "
            "got "
            f"{d.hub_bore_radius_m} < {d.hub_outer_radius_m} < "
            f"{d.nominal_radius_m - d.rim_depth_m:.4g}."
        )
    if d.web_thickness_m >= min(d.rim_width_m, d.hub_length_m):
        raise InputError(
            f"wheel.web_thickness_m = {d.web_thickness_m} must be smaller than the rim width and "
            f"hub length."
        )


def hollow_worn(curve: np.ndarray, depth_m: float, half_width_m: float) -> np.ndarray:
    """Tread curve (r, z) with hollow wear: r minus depth cos^2(pi z / (2 w)) for |z| < w,
    metres.

    Parameters
    ----------
    curve : numpy.ndarray
        The tread curve (n, 2), (r, z) in m.
    depth_m : float
        Hollow depth at z = 0, m.
    half_width_m : float
        Half-width w of the hollow, m.

    Returns
    -------
    numpy.ndarray
        The worn curve (n, 2), m.
    """
    z = curve[:, 1]
    fine_z = np.union1d(z, np.linspace(-half_width_m, half_width_m, 41))
    fine_z = fine_z[(fine_z >= z.min()) & (fine_z <= z.max())]
    r = np.interp(fine_z, z, curve[:, 0])
    bell = np.where(
        np.abs(fine_z) < half_width_m, np.cos(0.5 * np.pi * fine_z / half_width_m) ** 2, 0.0
    )
    return np.column_stack([r - depth_m * bell, fine_z])


def reprofiled(design: WheelDesign, radius_loss_m: float) -> WheelDesign:
    """The wheel after re-profiling (turning) that removes ``radius_loss_m`` (m) of radius: the
    same profile at a smaller rolling radius, the rim thinner by as much, the body unchanged.

    Parameters
    ----------
    design : WheelDesign
        The wheel, m.
    radius_loss_m : float
        Radius removed, m.

    Returns
    -------
    WheelDesign
        The turned wheel, m.
    """
    if not 0.0 <= radius_loss_m < design.rim_depth_m - 0.01:
        raise InputError(
            f"radius_loss_m = {radius_loss_m} must be >= 0 and leave at least 10 mm of rim "
            f"(rim_depth_m = {design.rim_depth_m})."
        )
    return replace(
        design,
        nominal_radius_m=design.nominal_radius_m - radius_loss_m,
        rim_depth_m=design.rim_depth_m - radius_loss_m,
    )


def _insert_point(chain: np.ndarray, point: np.ndarray) -> np.ndarray:
    """Insert ``point`` into the (r, z) chain ordered by increasing z."""
    i = int(np.searchsorted(chain[:, 1], point[1]))
    if i < len(chain) and np.allclose(chain[i], point, atol=1e-12):
        return chain
    return np.insert(chain, i, point, axis=0)


def tread_curve(d: WheelDesign) -> np.ndarray:
    """The design's whole tread and flange curve (r, z), m, ordered by z (flange first), hollow wear
    applied: the curve the section is meshed from (before its 20 um simplification) and the one
    the contact search uses, so that contacts lie on the meshed boundary.

    Parameters
    ----------
    d : WheelDesign
        The wheel, m.

    Returns
    -------
    numpy.ndarray
        (n, 2), (r, z) in m.
    """
    curve = tread_on_wheel(
        read_profile(profile_path(d.profile)), d.nominal_radius_m, d.profile_reference_y_m
    )
    return (
        hollow_worn(curve, d.hollow_depth_m, d.hollow_half_width_m)
        if d.hollow_depth_m > 0
        else curve
    )


def _tread_chain(d: WheelDesign) -> tuple[np.ndarray, np.ndarray]:
    """Tread curve (r, z) across the rim width, and the contact point."""
    curve = tread_curve(d)
    z0 = curve[0, 1]
    z1 = z0 + d.rim_width_m
    inside = curve[curve[:, 1] <= z1]
    if z1 > inside[-1, 1] + 1e-9:
        inside = np.vstack([inside, [inside[-1, 0], z1]])
    else:
        r_end = np.interp(z1, curve[:, 1], curve[:, 0])
        inside = np.vstack([inside[inside[:, 1] < z1 - 1e-9], [r_end, z1]])
    simplified = np.asarray(LineString(inside).simplify(TREAD_SIMPLIFY_M).coords)
    contact = np.array([d.nominal_radius_m - d.hollow_depth_m, 0.0])
    if not (simplified[0, 1] < 0.0 < simplified[-1, 1]):
        raise InputError(
            "wheel: the rim does not cover the profile reference point; widen rim_width_m."
        )
    return _insert_point(simplified, contact), contact


WEB_ROOT_CLEARANCE_M = 0.012
"""The web reaches into the rim by one web thickness, but stops this far below the rim's outer
radius (a re-profiled, thin rim would otherwise let the web through the tread)."""


def rim_faces_z(d: WheelDesign) -> tuple[float, float]:
    """Axial positions of the rim's flange-back face and field-side face, m (z = 0 at the tape
    circle); the rim centre plane lies halfway.

    Parameters
    ----------
    d : WheelDesign
        The wheel, m.

    Returns
    -------
    tuple of 2 float
        z of the flange-back face and of the field-side face, m.
    """
    z_back = float(tread_curve(d)[0, 1])
    return z_back, z_back + d.rim_width_m


def web_midline(d: WheelDesign, s: np.ndarray, z_rim_centre: float | None = None) -> np.ndarray:
    """Points (r, z) of the web's mid-line at parameters ``s`` (0 at the hub, 1 inside the rim),
    m: a parabola from ``web_offset_m`` off the rim centre plane at the hub to the plane in the
    rim, bulging by ``web_curvature_m`` halfway. ``z_rim_centre`` (m), where the caller has it,
    saves reading the profile again (:func:`rim_faces_z`).

    Parameters
    ----------
    d : WheelDesign
        The wheel, m.
    s : numpy.ndarray
        Parameters along the web, 0 at the hub and 1 inside the rim (dimensionless).
    z_rim_centre : float, optional
        The rim centre plane's z, m.

    Returns
    -------
    numpy.ndarray
        (len(s), 2), (r, z) in m.
    """
    s = np.asarray(s, dtype=float)
    if z_rim_centre is None:
        z_rim_centre = 0.5 * sum(rim_faces_z(d))
    r_rim = d.nominal_radius_m - d.rim_depth_m
    reach = min(d.web_thickness_m, d.rim_depth_m - WEB_ROOT_CLEARANCE_M)
    r = (d.hub_outer_radius_m - d.web_thickness_m) + s * (
        r_rim + reach - d.hub_outer_radius_m + d.web_thickness_m
    )
    z = z_rim_centre + d.web_offset_m * (1 - s) + 4 * d.web_curvature_m * s * (1 - s)
    return np.column_stack([r, z])


def _web_band(d: WheelDesign, z_rim_centre: float) -> Polygon:
    return LineString(web_midline(d, np.linspace(0.0, 1.0, 41), z_rim_centre)).buffer(
        d.web_thickness_m / 2, cap_style="flat", quad_segs=16
    )


def build_wheel_section(design: WheelDesign = EXAMPLE_WHEEL) -> Section:
    """Build the validated cross-section of a parametric wheel.

    Parameters
    ----------
    design
        The wheel's design parameters (metres).

    Returns
    -------
    Section
        One region ``"wheel"`` and the boundary parts ``hub_bore``, ``tread`` and ``flange``
        (the rest is ``faces``), with the contact point at (nominal radius, 0).
    """
    d = design
    _check_design(d)
    tread, contact = _tread_chain(d)
    z_h = 0.5 * (tread[0, 1] + tread[-1, 1]) + d.hub_offset_m
    outline = validate_outline(_body(d, tread), where="wheel outline")
    z_lo, z_hi = z_h - d.hub_length_m / 2, z_h + d.hub_length_m / 2
    bore = np.array([[d.hub_bore_radius_m, z_lo], [d.hub_bore_radius_m, z_hi]])
    section = Section(
        regions=(Region(name="wheel", outline=outline, material=d.material.name),),
        materials={d.material.name: d.material},
        parts=(*_tread_parts(d, tread), BoundaryPart(name="hub_bore", points=bore)),
        contact_point=(float(contact[0]), float(contact[1])),
    )
    return validate_section(section)


def _body(d: WheelDesign, tread: np.ndarray) -> np.ndarray:
    """The outline of rim, web and hub joined with fillets and capped by the tread (m)."""
    z_fb, z_fs = tread[0, 1], tread[-1, 1]
    z_rc = 0.5 * (z_fb + z_fs)
    r_rim = d.nominal_radius_m - d.rim_depth_m
    r_top = float(tread[:, 0].min()) - 1e-3
    if r_top <= r_rim:
        raise InputError(
            f"wheel.rim_depth_m = {d.rim_depth_m} is shallower than the tread profile; increase it."
        )
    z_h = z_rc + d.hub_offset_m
    hub = box(
        d.hub_bore_radius_m,
        z_h - d.hub_length_m / 2,
        d.hub_outer_radius_m,
        z_h + d.hub_length_m / 2,
    )
    body = shapely.union_all([box(r_rim, z_fb, r_top, z_fs), _web_band(d, z_rc), hub])
    radius = d.fillet_radius_m
    # closing: a mitred dilation keeps convex corners exact, the round erosion fillets the
    # concave ones
    body = body.buffer(radius, join_style="mitre", mitre_limit=100.0).buffer(
        -radius, join_style="round", quad_segs=12
    )
    # the closing may grow the hub block axially where the web meets it; cut back to its length
    body = body.intersection(
        box(
            d.hub_bore_radius_m,
            min(z_fb, z_h - d.hub_length_m / 2),
            r_top + 1.0,
            max(z_fs, z_h + d.hub_length_m / 2),
        )
    )
    cap = Polygon(np.vstack([tread, [[r_top, z_fs], [r_top, z_fb]]]))
    body = shapely.union_all([body, cap]).simplify(1e-7)
    if body.geom_type != "Polygon" or len(body.interiors):
        raise InputError(
            "wheel: rim, web and hub do not join into one section; check web_offset_m, "
            "hub_offset_m and the thicknesses ([wheel] table)."
        )
    return np.asarray(body.exterior.coords)


def _tread_parts(d: WheelDesign, tread: np.ndarray) -> tuple[BoundaryPart, BoundaryPart]:
    """The flange (tip down to ``FLANGE_HEIGHT_SHARE`` of its height) and the tread."""
    height = tread[:, 0] - d.nominal_radius_m
    flange_side = tread[:, 1] < 0
    tip = int(np.argmax(np.where(flange_side, height, -np.inf)))
    root = tip + int(np.argmax(height[tip:] < FLANGE_HEIGHT_SHARE * height[tip]))
    return (
        BoundaryPart(name="flange", points=tread[: root + 1]),
        BoundaryPart(name="tread", points=tread[root:]),
    )
