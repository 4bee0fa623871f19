"""A wheelset's profiles placed on track: rails inclined and zeroed at their top, placed by their
gauge points at u = G/2, wheels by their tape circles at u = B/2 + tape offset, each side in its
own lateral coordinate u = s Y (s = +1 right, -1 left), and the rail's upper envelope sampled on
a fixed 0.1 mm grid once (SI units; docs/theory/contact-geometry.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from femodal.errors import InputError

from .profiles import ContactProfile, incline
from .setup import TrackSetup, check_setup

__all__ = ["SIDES", "GRID_M", "PlacedSide", "PlacedPair", "gauge_point", "place", "envelope"]

SIDES = {"right": 1, "left": -1}


GRID_M = 1e-4


@dataclass(frozen=True)
class PlacedSide:
    """One side's wheel and rail placed on the track.

    Attributes
    ----------
    wheel, rail : ContactProfile
        The profiles in the contact frame, m.
    b_w, b_r : float
        Lateral offsets of the tape circle and of the rail profile's origin, m.
    r0 : float
        Rolling radius, m.
    grid : numpy.ndarray
        The fixed lateral grid, m.
    rail_z : numpy.ndarray
        The rail's envelope on the grid, m.
    rail_pts : numpy.ndarray
        The rail points carried along (y_p, z_p, s), m.
    wheel_runs : tuple
        Index runs of the wheel curve monotonic in u.
    steepest_y : float
        Lateral position of the wheel's steepest point, m.
    """

    wheel: ContactProfile
    rail: ContactProfile
    b_w: float
    b_r: float
    r0: float
    grid: np.ndarray  # lateral grid u over the rail, fixed: the rail's envelope is computed once
    rail_z: np.ndarray
    rail_pts: np.ndarray  # (n, 2): y_p, s of the rail point under each grid point
    wheel_runs: tuple  # index runs of the wheel profile monotonic in y_p (so in u at small roll)
    steepest_y: float  # y_p of the flank's steepest point (nan: no flange)


@dataclass(frozen=True)
class PlacedPair:
    """Both sides' profiles placed on the track.

    Attributes
    ----------
    setup : TrackSetup
        Gauge, flange-back distance and the other track defaults (m, N).
    sides : dict
        ``right`` and ``left`` -> PlacedSide (m).
    """

    setup: TrackSetup
    sides: dict = field(repr=False)

    def wheel(self, side: str) -> ContactProfile:
        """The placed wheel profile of ``side`` (m)."""
        return self.sides[side].wheel

    def rail(self, side: str) -> ContactProfile:
        """The placed rail profile of ``side`` (m)."""
        return self.sides[side].rail

    def offsets(self, side: str) -> tuple[float, float]:
        """(b_w, b_r) of ``side``, m."""
        return self.sides[side].b_w, self.sides[side].b_r


def gauge_point(rail: ContactProfile, depth_m: float) -> float:
    """Lateral position y_p of the gauge point: the gauge-side (y_p below the top) point nearest the
    track centre within ``depth_m`` of the top.

    Parameters
    ----------
    rail : ContactProfile
        The rail head, m.
    depth_m : float
        Depth below the top, m.

    Returns
    -------
    float
        y_p, m.
    """
    top = rail.y_m[np.argmin(rail.z_m)]
    band = (rail.z_m >= 0) & (rail.z_m <= depth_m) & (rail.y_m < top)
    if not np.any(band):
        raise InputError(
            f"rail profile '{rail.name}': no gauge face within {1e3 * depth_m:g} mm of the top."
        )
    return float(rail.y_m[band].min())


def _monotonic_runs(y: np.ndarray) -> list[np.ndarray]:
    step = np.sign(np.diff(y))
    cuts = np.flatnonzero(step[1:] * step[:-1] < 0) + 1
    return [idx for idx in np.split(np.arange(len(y)), cuts) if len(idx) > 1]


def place(
    setup: TrackSetup, wheels: dict[str, ContactProfile], rails: dict[str, ContactProfile]
) -> PlacedPair:
    """Incline the rails (by what their files do not already hold), zero them at the top and put
    their gauge points at u = G/2; put the tape circles at u = B/2 + tape offset.

    Parameters
    ----------
    setup : TrackSetup
        The track (m).
    wheels, rails : dict of str to ContactProfile
        Each side's profiles, m.

    Returns
    -------
    PlacedPair
        The placed profiles (m).
    """
    check_setup(setup)
    sides = {}
    for side in ("right", "left"):
        rail = rails[side]
        extra = setup.inclination_rad - rail.inclination_rad
        if extra < -1e-9:
            raise InputError(
                f"rail profile '{rail.name}' is canted {rail.inclination_rad:.4f} rad, more than "
                f"the track's "
                f"{setup.inclination_rad:.4f} rad; give an upright profile or a "
                f"matching inclination."
            )
        rail = incline(rail, extra) if abs(extra) > 1e-12 else rail
        b_r = setup.gauge_m / 2 - gauge_point(rail, setup.gauge_depth_m)
        wheel = wheels[side]
        b_w = setup.flange_back_m / 2 + setup.tape_offset_m
        ur = b_r + rail.y_m
        grid = np.arange(np.ceil(ur.min() / GRID_M), np.floor(ur.max() / GRID_M) + 1) * GRID_M
        rail_z, rail_pts = envelope(
            ur, rail.z_m, np.column_stack([rail.y_m, rail.s_m]), grid, upper=True
        )
        sides[side] = PlacedSide(
            wheel=wheel,
            rail=rail,
            b_w=b_w,
            b_r=b_r,
            r0=setup.radius(side),
            grid=grid,
            rail_z=rail_z,
            rail_pts=rail_pts,
            wheel_runs=tuple(_monotonic_runs(wheel.y_m)),
            steepest_y=_steepest(wheel),
        )
    pair = PlacedPair(setup=setup, sides=sides)
    for side in ("right", "left"):
        s = sides[side]
        lo = max(s.b_w + s.wheel.y_m.min(), s.b_r + s.rail.y_m.min())
        hi = min(s.b_w + s.wheel.y_m.max(), s.b_r + s.rail.y_m.max())
        if hi - lo < 0.01:
            raise InputError(
                f"{side} wheel and rail profiles overlap laterally by {1e3 * max(hi - lo, 0):.1f} "
                f"mm only; "
                f"check gauge_m = {setup.gauge_m} and flange_back_m = "
                f"{setup.flange_back_m} (metres)."
            )
    return pair


def envelope(
    u: np.ndarray, z: np.ndarray, extra: np.ndarray | None, grid: np.ndarray, upper: bool, runs=None
):
    """Upper (min z, rail seen from above) or lower (max z, wheel seen from below) envelope of a
    curve on ``grid``; the columns of ``extra`` (n, k) (profile y_p, z_p, s) are carried along
    from the run that wins at each grid point (None: the envelope only). ``runs``: index runs of
    the curve monotonic in u, when known.

    Parameters
    ----------
    u : numpy.ndarray
        The curve's lateral positions, m.
    z : numpy.ndarray
        Its heights, m.
    extra : numpy.ndarray or None
        Columns carried along.
    grid : numpy.ndarray
        The grid, m.
    upper : bool
        Upper (min z) or lower (max z) envelope.
    runs : sequence, optional
        Monotonic index runs.

    Returns
    -------
    numpy.ndarray or tuple
        The envelope on the grid (m), with the carried columns.
    """
    best = np.full(len(grid), np.inf if upper else -np.inf)
    carried = None if extra is None else np.full((len(grid), extra.shape[1]), np.nan)
    for run in runs if runs is not None else _monotonic_runs(u):
        uu, zz = u[run], z[run]
        ee = None if extra is None else extra[run]
        if uu[0] > uu[-1]:
            uu, zz = uu[::-1], zz[::-1]
            ee = None if ee is None else ee[::-1]
        i0, i1 = np.searchsorted(grid, [uu[0], uu[-1]])
        if i1 <= i0:
            continue
        g = grid[i0:i1]
        zi = np.interp(g, uu, zz)
        better = zi < best[i0:i1] if upper else zi > best[i0:i1]
        idx = np.flatnonzero(better) + i0
        best[idx] = zi[better]
        if ee is not None:
            for c in range(ee.shape[1]):
                carried[idx, c] = np.interp(grid[idx], uu, ee[:, c])
    return best, carried


def _steepest(wheel: ContactProfile) -> float:
    """y_p of the flange flank's steepest point (between the flange tip and the tape circle); NaN
    for a profile without a flange (no point 10 mm or more below the tape circle's level)."""
    if wheel.z_m.max() < 0.01:
        return float("nan")
    dy, dz = wheel.tangent
    flank = (wheel.y_m > wheel.y_m[np.argmax(wheel.z_m)]) & (wheel.y_m < 0)
    if not np.any(flank):
        return float("nan")  # no flange (a cone or arc test wheel)
    return float(
        wheel.y_m[flank][np.argmax(np.abs(dz[flank]) / np.maximum(np.abs(dy[flank]), 1e-12))]
    )
