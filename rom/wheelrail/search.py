"""Rigid wheel-rail contact search for a wheelset on track, without yaw (SI units).

Track frame: X along the track, Y to the right, Z down; side s = +1 right, -1 left. Each side is
solved in its own lateral coordinate u = s Y (towards that side's field side), so one profile
file serves both sides. Rails are inclined towards the track centre, zeroed at their top and
placed by the gauge point (the gauge-side point nearest the track centre within ``gauge_depth_m``
of the top) at u = G/2; wheels by their tape circles at u = B/2 + tape offset.

For a pose (y_ws, z_ws, roll phi) the wheel's meridian in the plane X = 0 is, per side,
u = s y_ws + (b_w + y_p) cos phi - s rho sin phi, Z = z_ws + s (b_w + y_p) sin phi + rho cos phi
with
rho = r0 + z_p. The vertical gap g(u) = Z_rail(u) - Z_wheel(u) between the rail's upper and the
wheel's lower envelope (vertical faces and overhangs drop out) is evaluated on a 0.1 mm grid and
each local minimum refined by a parabola through its three grid points. The roll and height that
put both wheels on their rails solve h_R(phi) = h_L(phi) (h_s: the closing height of side s),
bracketed and solved with Brent's method. Minima separated by a gap maximum under
``merge_gap_m`` are one patch; a further minimum whose normal gap g cos(delta) is below
``two_point_gap_m`` is a second contact point (reported with its gap either way).

Yaw psi is a proper 3D search for a prismatic rail: the wheel's contact locus (the points whose
normal has no X component) replaces the meridian, so a steep flange's contact leads the axle plane
by about rho tan(delta) psi and its gap closes by psi^2 sin(delta) (rho tan(delta) - eta) / 2 (about
29 um at 10 mrad on a 70 degree flange). Left out: the rail's curvature in plan (about x_c^2 / 2R,
1 um at R = 100 m), and, in the ROM hand-over, the angular position theta_c of a yawed contact on
the wheel (the shapes are taken at theta = 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from femodal.errors import InputError

from .placement import GRID_M, SIDES, PlacedPair, PlacedSide, envelope, place
from .profiles import ContactProfile
from .setup import TrackSetup, check_setup

__all__ = [
    "TrackSetup",
    "check_setup",
    "PlacedPair",
    "ContactPointGeometry",
    "WheelsetContact",
    "place",
    "contact_at",
    "SIDES",
    "FLANGE_ANGLE_DEG",
]

FLANGE_ANGLE_DEG = 40.0
"""A contact whose angle from the horizontal exceeds this is on the flange (point 1), else the tread
(point 0)."""


@dataclass(frozen=True)
class _Gap:
    grid: np.ndarray
    gap: np.ndarray
    rail_z: np.ndarray
    wheel: np.ndarray  # (n, 5): y_p, z_p, s, X, theta of the wheel point at each grid point
    rail: np.ndarray  # (n, 2): y_p, s


def _wheel_locus(s: PlacedSide, side: str, y_ws: float, z_ws: float, phi: float, psi: float = 0.0):
    """The wheel's contact locus in track axes, per profile sample: (u = s Y, Z, x, theta), x the
    lead ahead of the axle plane (rho sin theta, wheelset axes).

    Without yaw it is the meridian in the plane X = 0 (theta = 0). With yaw psi the contact of a
    prismatic rail lies where the wheel's normal has no X component: A cos(theta) + B sin(theta) = C
    with A = sin(psi) sin(phi), B = cos(psi), C = -rho'(eta) sin(psi) cos(phi), the root near the
    bottom (Vollebregt's planar contact locus); then P = c + Rz(psi) Rx(phi) p(eta, theta)."""
    sign = SIDES[side]
    eta = sign * (s.b_w + s.wheel.y_m)  # along the axle, + right
    rho = s.r0 + s.wheel.z_m
    if psi == 0.0:
        Y = y_ws + eta * np.cos(phi) - rho * np.sin(phi)
        Z = z_ws + eta * np.sin(phi) + rho * np.cos(phi)
        zero = np.zeros_like(Y)
        return sign * Y, Z, zero, zero
    ty, tz = s.wheel.tangent
    rho_prime = sign * tz / np.where(np.abs(ty) > 1e-9, ty, np.copysign(1e-9, ty))  # d rho / d eta
    A, B = np.sin(psi) * np.sin(phi), np.cos(psi)
    C = -rho_prime * np.sin(psi) * np.cos(phi)
    theta = np.arctan2(B, A) - np.arccos(np.clip(C / np.hypot(A, B), -1.0, 1.0))
    p1, p2, p3 = rho * np.sin(theta), eta, rho * np.cos(theta)
    cps, sps, cph, sph = np.cos(psi), np.sin(psi), np.cos(phi), np.sin(phi)
    Y = y_ws + sps * p1 + cps * cph * p2 - cps * sph * p3
    Z = z_ws + sph * p2 + cph * p3
    return sign * Y, Z, p1, theta


def _side_gap(
    s: PlacedSide,
    side: str,
    y_ws: float,
    z_ws: float,
    phi: float,
    detail: bool = True,
    psi: float = 0.0,
) -> _Gap:
    """The vertical gap on the side's fixed grid where wheel and rail overlap; with ``detail`` the
    wheel and rail points under each grid point too (wheel: y_p, z_p, s, X, theta)."""
    uw, zw, xw, theta = _wheel_locus(s, side, y_ws, z_ws, phi, psi)
    lo, hi = np.searchsorted(s.grid, [uw.min(), uw.max()])
    grid = s.grid[lo:hi]
    extra = np.column_stack([s.wheel.y_m, s.wheel.z_m, s.wheel.s_m, xw, theta]) if detail else None
    runs = s.wheel_runs if abs(phi) < 0.2 and psi == 0.0 else None
    wheel_z, wheel_pts = envelope(uw, zw, extra, grid, upper=False, runs=runs)
    rail_z = s.rail_z[lo:hi]
    ok = np.isfinite(rail_z) & np.isfinite(wheel_z)
    if ok.sum() < 3:
        raise InputError(
            f"{side} wheel and rail do not overlap laterally at y = {1e3 * y_ws:.2f} mm; check the "
            f"gauge, the flange-back distance and the profiles' units."
        )
    return _Gap(
        grid=grid[ok],
        gap=(rail_z - wheel_z)[ok],
        rail_z=rail_z[ok],
        wheel=wheel_pts[ok] if detail else None,
        rail=s.rail_pts[lo:hi][ok] if detail else None,
    )


def _refine(g: np.ndarray, k: int) -> tuple[float, float]:
    """Sub-grid position (in grid steps from k) and value of a minimum: the parabola through k-1, k,
    k+1."""
    if k == 0 or k == len(g) - 1:
        return 0.0, float(g[k])
    a, b, c = g[k - 1], g[k], g[k + 1]
    den = a - 2 * b + c
    if den <= 0:
        return 0.0, float(b)
    x = 0.5 * (a - c) / den
    return float(x), float(b - 0.25 * (a - c) * x)


def _minima(gap: _Gap, merge_m: float) -> list[int]:
    g = gap.gap
    k = np.flatnonzero((g[1:-1] <= g[:-2]) & (g[1:-1] < g[2:])) + 1
    if g[0] < g[1]:
        k = np.concatenate([[0], k])
    kept: list[int] = []
    for j in k:
        if kept and g[kept[-1] : j + 1].max() - max(g[kept[-1]], g[j]) < merge_m:
            if g[j] < g[kept[-1]]:
                kept[-1] = int(j)
            continue
        kept.append(int(j))
    return kept


@dataclass(frozen=True, kw_only=True)
class ContactPointGeometry:
    """One contact point (or candidate) of one side.

    Attributes
    ----------
    side, point
        ``"right"``/``"left"``; 0 tread, 1 flange (contact angle above :data:`FLANGE_ANGLE_DEG`).
    y_wheel_m, y_rail_m
        Lateral position on the wheel (from the tape circle) and on the rail profile (from its
        origin), y_p towards the field side, m.
    u_m
        Lateral track position towards this side's field side (|Y|), m.
    contact_angle_deg
        Angle of the wheel-to-rail normal from the vertical in track axes, positive when it tilts to
        the field side (a flange contact is about +60 to +70 degrees), degrees.
    wheel_angle_deg, rail_angle_deg
        The same in wheel axes (roll removed) and in upright rail axes (inclination removed).
    alpha_deg
        docs/theory/mobility.md#contact-point's signed contact angle in track axes: -s delta.
    rolling_radius_m
        Wheel radius at the contact, m.
    gap_m
        Vertical gap (0 for the closed contact), m; ``normal_gap_m`` = gap cos(delta).
    s_wheel_m, s_rail_m
        Arc length on each resampled profile, m (to find the point on the FE boundary).
    x_m, theta_rad
        With yaw: the contact's lead ahead of the axle plane (rho sin theta, m) and its angle on the
        wheel from the bottom (0 without yaw).
    """

    side: str
    point: int
    y_wheel_m: float
    y_rail_m: float
    u_m: float
    contact_angle_deg: float
    wheel_angle_deg: float
    rail_angle_deg: float
    alpha_deg: float
    rolling_radius_m: float
    gap_m: float
    normal_gap_m: float
    s_wheel_m: float
    s_rail_m: float
    x_m: float = 0.0
    theta_rad: float = 0.0


@dataclass(frozen=True, kw_only=True)
class WheelsetContact:
    """The wheelset's pose and every side's contact points.

    Attributes
    ----------
    y_m : float
        Lateral shift, m.
    z_m : float
        Vertical position, m.
    roll_rad : float
        Roll, rad.
    points : tuple of ContactPointGeometry
        Closed points first, then the nearest other candidate.
    gap_next_m : dict
        Side -> gap of that candidate, m.
    """

    y_m: float
    z_m: float
    roll_rad: float
    points: tuple[ContactPointGeometry, ...]
    gap_next_m: dict

    def closed(self, side: str) -> list[ContactPointGeometry]:
        """The side's points in contact (gap within the two-point threshold), tread first."""
        return sorted([p for p in self.points if p.side == side], key=lambda p: p.point)

    def main(self, side: str) -> ContactPointGeometry:
        """The side's closed contact with the smallest gap."""
        return min(self.closed(side), key=lambda p: p.gap_m)

    @property
    def rolling_radius_difference_m(self) -> float:
        """r_R - r_L of the main contacts, m."""
        return self.main("right").rolling_radius_m - self.main("left").rolling_radius_m


def _point(
    pair: PlacedPair, side: str, gap: _Gap, k: int, z_shift: float, phi: float
) -> ContactPointGeometry:
    s = pair.sides[side]
    x, g = _refine(gap.gap, k)
    j = int(np.clip(k + int(np.sign(x)), 0, len(gap.grid) - 1))
    frac = abs(x)
    wheel = gap.wheel[k] + frac * (gap.wheel[j] - gap.wheel[k])
    rail = gap.rail[k] + frac * (gap.rail[j] - gap.rail[k])
    delta = _tangent_angle(s.rail, float(rail[1]))
    sign = SIDES[side]
    y_w, y_r, rho = float(wheel[0]), float(rail[0]), s.r0 + float(wheel[1])
    deg = np.degrees
    return ContactPointGeometry(
        side=side,
        point=int(deg(delta) > FLANGE_ANGLE_DEG),
        y_wheel_m=y_w,
        y_rail_m=y_r,
        u_m=float(gap.grid[k] + x * GRID_M),
        contact_angle_deg=float(deg(delta)),
        wheel_angle_deg=float(deg(delta + sign * phi)),
        rail_angle_deg=float(deg(delta - s.rail.inclination_rad)),
        alpha_deg=float(-sign * deg(delta)),
        rolling_radius_m=rho,
        gap_m=max(g - z_shift, 0.0),
        normal_gap_m=max(g - z_shift, 0.0) * float(np.cos(delta)),
        s_wheel_m=float(wheel[2]),
        s_rail_m=float(rail[1]),
        x_m=float(wheel[3]),
        theta_rad=float(wheel[4]),
    )


def _tangent_angle(profile: ContactProfile, s_m: float) -> float:
    """Angle of the surface from the horizontal at arc length ``s_m``, positive when it falls to
    the field side (the wheel-to-rail normal tilts that way), rad: atan(-dz_p/dy_p)."""
    ty, tz = profile.tangent
    dy, dz = np.interp(s_m, profile.s_m, ty), np.interp(s_m, profile.s_m, tz)
    return float(np.arctan2(-dz * np.sign(dy), abs(dy)))


def _closing(
    pair: PlacedPair, side: str, y_ws: float, phi: float, z0: float, psi: float = 0.0
) -> float:
    gap = _side_gap(pair.sides[side], side, y_ws, z0, phi, detail=False, psi=psi)
    return float(gap.gap.min())


def contact_at(
    pair: PlacedPair,
    y_ws: float,
    *,
    roll: bool = True,
    roll_bracket_rad: float = 0.05,
    roll_guess_rad: float | None = None,
    yaw_rad: float = 0.0,
    shift_field: str = "the lateral shift range",
) -> WheelsetContact:
    """Contact of the wheelset at lateral shift ``y_ws`` (m, + right): with the rigid axle's roll
    (``roll``: both wheels touch) or each wheel closed on its own (roll-free, for closed-form
    checks).
    ``roll_guess_rad`` (a neighbouring shift's roll) narrows the first bracket to +-1 mrad round it.
    ``yaw_rad`` (+: nose to the right) puts the contacts on the wheels' contact loci (the rail is
    prismatic along X; its plan curvature, about x_c^2 / 2R, is left out). ``shift_field`` is the
    job field that set the shift, named in the error beyond flange climb.

    Parameters
    ----------
    pair : PlacedPair
        Both sides' profiles placed on the track (m).
    y_ws : float
        Lateral shift, m (+ right).
    roll : bool
        With the rigid axle's roll.
    roll_bracket_rad : float
        First roll bracket, rad.
    roll_guess_rad : float, optional
        A neighbouring shift's roll, rad.
    yaw_rad : float
        Yaw, rad.
    shift_field : str
        The job field that set the shift, for the message.

    Returns
    -------
    WheelsetContact
        The pose (m, rad) and the contact points.
    """
    if not abs(yaw_rad) < 0.05:
        raise InputError(
            f"yaw = {yaw_rad!r} rad: the contact locus is for small yaw, below 0.05 rad."
        )
    z0 = -0.5 * (pair.setup.radius_right_m + pair.setup.radius_left_m)
    if roll:
        f = lambda phi: (
            _closing(pair, "right", y_ws, phi, z0, yaw_rad)
            - _closing(pair, "left", y_ws, phi, z0, yaw_rad)
        )  # noqa: E731
        a, b = -roll_bracket_rad, roll_bracket_rad
        if roll_guess_rad is not None:
            lo, hi = roll_guess_rad - 1e-3, roll_guess_rad + 1e-3
            f_lo, f_hi = f(lo), f(hi)
            if f_lo * f_hi <= 0:
                a, b = lo, hi
        if (a, b) == (-roll_bracket_rad, roll_bracket_rad) and f(a) * f(b) > 0:
            raise InputError(
                f"lateral shift y = {1e3 * y_ws:.2f} mm: no roll within +-{roll_bracket_rad} rad "
                f"puts both "
                f"wheels on their rails (beyond flange climb, or profiles that do not "
                f"meet)."
            )
        phi = brentq(f, a, b, xtol=1e-9)
    else:
        phi = 0.0
    points, gap_next, heights = [], {}, {}
    for side in ("right", "left"):
        gap = _side_gap(pair.sides[side], side, y_ws, z0, phi, psi=yaw_rad)
        minima = _minima(gap, pair.setup.merge_gap_m)
        heights[side] = min(_refine(gap.gap, k)[1] for k in minima)
        cands = sorted(
            (_point(pair, side, gap, k, heights[side], phi) for k in minima), key=lambda p: p.gap_m
        )
        closed = [c for c in cands if c.normal_gap_m <= pair.setup.two_point_gap_m]
        others = [c for c in cands if c.normal_gap_m > pair.setup.two_point_gap_m]
        if not closed:  # the global minimum always closes; numerical guard only
            closed, others = cands[:1], cands[1:]
        points += closed
        gap_next[side] = others[0].normal_gap_m if others else float("nan")
        _check_climb(pair, side, closed, y_ws, shift_field)
    return WheelsetContact(
        y_m=float(y_ws),
        z_m=float(z0 + heights["right"]),
        roll_rad=float(phi),
        points=tuple(points),
        gap_next_m=gap_next,
    )


def _check_climb(
    pair: PlacedPair, side: str, closed: list[ContactPointGeometry], y_ws: float, field: str
) -> None:
    """Past the flange's steepest point the rigid wheelset climbs; once the contact angle there has
    fallen below :data:`FLANGE_ANGLE_DEG` the flange no longer guides: the shift is beyond flange
    climb (an error, not a table row)."""
    steepest = pair.sides[side].steepest_y
    for p in closed:
        if p.y_wheel_m < steepest and p.contact_angle_deg < FLANGE_ANGLE_DEG:
            raise InputError(
                f"lateral shift y = {1e3 * y_ws:.2f} mm is beyond flange climb on the {side} wheel "
                f"(contact "
                f"{1e3 * (steepest - p.y_wheel_m):.1f} mm past the steepest flange "
                f"point at "
                f"{p.contact_angle_deg:.0f} degrees); reduce {field}."
            )
