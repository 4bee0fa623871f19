"""Wheel and rail profiles in the contact frame, sampled on arc length, with their curvature.

Contact frame of one side (the same for both): y_p towards that side's field side, z_p
downwards; wheel origin at the tape circle, rail origin at the top of the placed head. One file
serves both sides: the track's Y = s (b + y_p) mirrors it (``placement``). Lengths in metres.

A profile is resampled on a uniform arc length (cubic spline through the points, after points
closer than 0.1 um are dropped): vertical faces, back-steps and overhangs stay representable, and
the contact search refines minima between samples.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

from femodal.errors import InputError
from femodal.geometry.profiles import Profile, read_ban_points, read_simpack
from femodal.rail.head import RailHead, head_points

__all__ = [
    "ContactProfile",
    "wheel_contact_profile",
    "wheel_profile_from_tread",
    "rail_contact_profile",
    "rail_head_from_outline",
    "design_rail_head",
    "incline",
    "curvature",
    "read_rail_ban",
    "CANTED_WORDS",
]

SAMPLE_M = 1e-4
"""Arc-length spacing of the resampled profiles (0.1 mm): linear interpolation between samples of
the cubic spline is within 0.1 um of it on a 13 mm corner radius."""
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
CANTED_WORDS = ("canted", "inclined")
"""A rail file whose comment holds one of these is taken as already inclined (not inclined
again)."""


@dataclass(frozen=True, kw_only=True)
class ContactProfile:
    """A profile in the contact frame.

    Attributes
    ----------
    body
        ``"wheel"`` or ``"rail"``.
    y_m, z_m
        Points, shape (n,), metres (y_p towards the field side, z_p down), uniform in arc length.
    s_m
        Arc length of each point from the first, shape (n,), m.
    name
        File or shape name.
    inclination_rad
        For a rail: the inclination already in the points (0: upright).
    """

    body: str
    y_m: np.ndarray
    z_m: np.ndarray
    s_m: np.ndarray
    name: str = ""
    inclination_rad: float = 0.0

    @cached_property
    def tangent(self) -> tuple[np.ndarray, np.ndarray]:
        """Unit tangent (dy_p/ds, dz_p/ds) at every sample."""
        return np.gradient(self.y_m, self.s_m), np.gradient(self.z_m, self.s_m)


def _dedupe(y: np.ndarray, z: np.ndarray, tol: float = 1e-7) -> tuple[np.ndarray, np.ndarray]:
    keep = np.concatenate([[True], np.hypot(np.diff(y), np.diff(z)) > tol])
    return y[keep], z[keep]


def _resampled(
    body: str, y, z, name: str, inclination_rad: float = 0.0, step: float = SAMPLE_M
) -> ContactProfile:
    y, z = _dedupe(np.asarray(y, dtype=float), np.asarray(z, dtype=float))
    if len(y) < 4:
        raise InputError(f"profile '{name}': fewer than 4 distinct points.")
    if np.ptp(y) > 0.4 or np.abs(z).max() > 0.2:
        raise InputError(
            f"profile '{name}': spans {np.ptp(y):.3g} m laterally; it looks like millimetres given "
            f"as "
            f"metres (profiles are converted to metres by their reader)."
        )
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(y), np.diff(z)))])
    n = max(int(np.ceil(s[-1] / step)) + 1, 8)
    t = np.linspace(0.0, s[-1], n)
    zs = CubicSpline(s, z)(t)
    if body == "rail":
        zs = zs - zs.min()  # the top of the head at z_p = 0 on the resampled curve itself
    return ContactProfile(
        body=body,
        y_m=CubicSpline(s, y)(t),
        z_m=zs,
        s_m=t,
        name=name,
        inclination_rad=inclination_rad,
    )


def wheel_contact_profile(profile: Profile, reference_y_m: float = 0.0) -> ContactProfile:
    """A wheel profile in the contact frame: origin at the tape circle ``reference_y_m`` (in the
    file's frame, m), y_p towards the field side (the flange, the highest point of the file's z, at
    negative y_p), z_p down (larger z_p: larger radius), ordered from the flange to the field
    side.

    Parameters
    ----------
    profile : Profile
        The wheel profile (m).
    reference_y_m : float
        The tape circle in the file's frame, m.

    Returns
    -------
    ContactProfile
        In the contact frame, m.
    """
    y, z = np.asarray(profile.y_m, dtype=float), np.asarray(profile.z_m, dtype=float)
    if not y.min() <= reference_y_m <= y.max():
        raise InputError(
            f"wheel profile '{profile.name}': reference_y_m = {reference_y_m} m is outside its "
            f"lateral "
            f"range {y.min():.4f} .. {y.max():.4f} m."
        )
    order = np.argsort(y)
    z0 = float(np.interp(reference_y_m, y[order], z[order]))
    direction = -1.0 if y[np.argmax(z)] > reference_y_m else 1.0
    yp, zp = direction * (y - reference_y_m), z - z0
    order = np.argsort(yp, kind="stable")
    return _resampled("wheel", yp[order], zp[order], profile.name)


def wheel_profile_from_tread(
    curve_rz: np.ndarray, nominal_radius_m: float, name: str = "tread"
) -> ContactProfile:
    """A wheel profile in the contact frame from the section's tread curve (r, z) (z to the field
    side, tape circle at z = 0, ``femodal.wheel.design.tread_curve``): y_p = z, z_p = r - r0.

    Parameters
    ----------
    curve_rz : numpy.ndarray
        The tread curve (n, 2), m.
    nominal_radius_m : float
        r0, m.
    name : str
        The profile's name.

    Returns
    -------
    ContactProfile
        In the contact frame, m.
    """
    curve = np.asarray(curve_rz, dtype=float)
    order = np.argsort(curve[:, 1], kind="stable")
    return _resampled("wheel", curve[order, 1], curve[order, 0] - nominal_radius_m, name)


def incline(profile: ContactProfile, angle_rad: float) -> ContactProfile:
    """The rail head turned towards the track centre by ``angle_rad`` (1:40 is atan(1/40)),
    re-zeroed at its new top: y' = y cos b + z sin b, z' = -y sin b + z cos b.

    Parameters
    ----------
    profile : ContactProfile
        The rail head, m.
    angle_rad : float
        The inclination, rad.

    Returns
    -------
    ContactProfile
        The inclined head, m.
    """
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    y, z = profile.y_m * c + profile.z_m * s, -profile.y_m * s + profile.z_m * c
    return _resampled("rail", y, z - z.min(), profile.name, profile.inclination_rad + angle_rad)


def _rail(y, z, name: str, canted_rad: float) -> ContactProfile:
    y, z = np.asarray(y, dtype=float), np.asarray(z, dtype=float)
    order = np.arange(len(y)) if y[-1] > y[0] else np.arange(len(y))[::-1]
    y, z = y[order], z[order]
    top = int(np.argmin(z))
    return _resampled("rail", y, z - z[top], name, canted_rad)


def rail_contact_profile(
    path: str | Path,
    gauge_side: str = "auto",
    canted: str = "auto",
    inclination_rad: float = np.arctan(1 / 40),
) -> ContactProfile:
    """A rail head from a SIMPACK ``.prr`` or MiniProf ``.ban`` file, in the contact frame.

    ``gauge_side`` is the file's y side of the gauge face (``"auto"``: SIMPACK's convention,
    negative
    y, and MiniProf's, positive X); the result has it at negative y_p. ``canted`` (``"yes"``,
    ``"no"`` or
    ``"auto"``: the comment names it canted or inclined) says whether the points already hold the
    track's inclination ``inclination_rad``, so that a canted file is not inclined twice.

    Parameters
    ----------
    path : str or Path
        A ``.prr`` or ``.ban`` file.
    gauge_side : str
        The file's side of the gauge face.
    canted : str
        Whether the points hold the inclination.
    inclination_rad : float
        The track's rail inclination, rad.

    Returns
    -------
    ContactProfile
        In the contact frame, m.
    """
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix == ".prr":
        p = read_simpack(path)
        y, z = p.y_m, p.z_m
        already = (
            any(w in p.comment.lower() for w in CANTED_WORDS)
            if canted == "auto"
            else canted == "yes"
        )
    elif suffix == ".ban":
        y, z = read_rail_ban(path)
        already = canted == "yes"
        if gauge_side == "auto":
            gauge_side = "positive"  # MiniProf: the gauge face at +X
    else:
        raise InputError(
            f"rail profile '{path}': unknown ending '{suffix}'; give a .prr, .ban or '60E1'."
        )
    if gauge_side not in ("auto", "negative", "positive"):
        raise InputError(f"gauge_side = {gauge_side!r} must be 'auto', 'negative' or 'positive'.")
    if gauge_side == "auto":
        gauge_side = "negative"  # SIMPACK: flange and gauge flank at negative y
    if gauge_side == "positive":
        y = -y
    return _rail(y, z, path.name, inclination_rad if already else 0.0)


def read_rail_ban(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """MiniProf rail points in file order, metres, with z downwards (the file's Y is up): (X,
    -Y).

    Parameters
    ----------
    path : str or Path
        The ``.ban`` file.

    Returns
    -------
    tuple of numpy.ndarray
        (X, -Y), m.
    """
    raw = read_ban_points(path)
    return raw[:, 0], -raw[:, 1]


def rail_head_from_outline(
    outline: np.ndarray, name: str = "60E1", depth_m: float = 0.02
) -> ContactProfile:
    """The running surface of a rail outline (y lateral, z up, as in ``meshes/rails``): the upper
    boundary within ``depth_m`` of the top, in the contact frame (z_p = top - z, gauge at -y_p by
    symmetry), upright. The SAFE rail and the contact then use the same rail.

    Parameters
    ----------
    outline : numpy.ndarray
        The rail outline (n, 2), (y, z) in m.
    name : str
        Its name.
    depth_m : float
        Depth of the running surface kept, m.

    Returns
    -------
    ContactProfile
        In the contact frame, m.
    """
    pts = np.asarray(outline, dtype=float)
    top = pts[:, 1].max()
    keep = pts[:, 1] > top - depth_m
    idx = np.flatnonzero(keep)
    # the closed outline's head part as one run of consecutive points
    runs = np.split(idx, np.flatnonzero(np.diff(idx) > 1) + 1)
    if len(runs) > 1 and runs[0][0] == 0 and runs[-1][-1] == len(pts) - 1:
        runs = [np.concatenate([runs[-1], runs[0]])] + runs[1:-1]
    head = max(runs, key=len)
    return _rail(pts[head, 0], top - pts[head, 1], name, 0.0)


def design_rail_head(
    head: RailHead, depth_m: float = 0.02, spacing_m: float = 5e-5
) -> ContactProfile:
    """A design head (:mod:`femodal.rail.head`) as a contact profile, upright, sampled every
    ``spacing_m`` (m) down to ``depth_m`` (m) below the top: the exact arcs, not the SAFE
    outline's polyline.

    Parameters
    ----------
    head : RailHead
        A design head (m).
    depth_m : float
        Depth kept, m.
    spacing_m : float
        Sample spacing, m.

    Returns
    -------
    ContactProfile
        In the contact frame, m.
    """
    points = head_points(head, depth_m, spacing_m)
    return _rail(points[:, 0], points[:, 1], head.name, 0.0)


def curvature(profile: ContactProfile, s_m: float, filter_m: float) -> float:
    """Curvature of the profile at arc length ``s_m``: the change of tangent angle over an arc
    length ``filter_m`` centred there, 1/m, positive where the curve turns counter-clockwise in
    (y_p, z_p). Exact for a circular arc; over ``filter_m`` it averages sampling noise.

    Parameters
    ----------
    profile : ContactProfile
        The profile, m.
    s_m : float
        Arc length, m.
    filter_m : float
        Arc length averaged over, m.

    Returns
    -------
    float
        Curvature, 1/m.
    """
    s0, s1 = max(s_m - filter_m / 2, profile.s_m[0]), min(s_m + filter_m / 2, profile.s_m[-1])
    dy, dz = profile.tangent
    angle = np.unwrap(np.arctan2(dz, dy))
    a0, a1 = np.interp([s0, s1], profile.s_m, angle)
    return float((a1 - a0) / (s1 - s0))
