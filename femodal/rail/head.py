"""Design rail heads from their drawing: circular arcs and straight flanks (SI units).

A design head (EN 13674-1) is a chain of tangent-continuous arcs, crown to corner, ending on a
straight flank inclined 1:n to the vertical, symmetric about the rail axis. The chain is given
by its radii and two tangent points; everything else follows. The 60E1 head is R300, R80 and
R13 mm, with the R300/R80 tangent point 10.5 mm from the axis and the R13 arc tangent to the
1:20 flank 36.0 mm from the axis (the 72 mm head). That head is within 3 um of the exact UIC60
profile shipped in meshes/profiles (tests/test_rail_head.py).

One definition serves both users: the contact search samples it finely, and the SAFE rail's
outline (:func:`femodal.rail.section.rail_outline`) has its crown replaced by it.

Coordinates: ``y`` lateral from the rail axis, ``depth`` downwards from the top of the head, m.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["RailHead", "HEAD_60E1", "head_points", "tangent_points"]


@dataclass(frozen=True, kw_only=True)
class RailHead:
    """A symmetric design rail head: tangent arcs from the crown, then a straight flank.

    Parameters
    ----------
    radii_m : tuple of float
        Arc radii from the crown outwards, m (60E1: 0.3, 0.08, 0.013).
    first_tangent_y_m : float
        Lateral position of the tangent point between the first two arcs, m from the axis.
    flank_tangent_y_m : float
        Lateral position where the last arc meets the flank, m from the axis.
    flank_slope : float
        The flank's inclination to the vertical, lateral per vertical (60E1: 1/20).
    name : str
        The rail's name.
    """

    radii_m: tuple[float, ...] = (0.3, 0.08, 0.013)
    first_tangent_y_m: float = 0.0105
    flank_tangent_y_m: float = 0.036
    flank_slope: float = 1 / 20
    name: str = "60E1"


HEAD_60E1 = RailHead()
"""The 60E1 (UIC60) head of EN 13674-1: R300, R80, R13, 1:20 flanks, 72 mm wide."""


def _arc_chain(radii, angles) -> list[np.ndarray]:
    """Centres of the arcs that start at the crown top (0, 0) with a horizontal tangent and meet
    at the normal angles ``angles`` (from the vertical, rad)."""
    centres = [np.array([0.0, radii[0]])]
    for k, angle in enumerate(angles, start=1):
        normal = np.array([np.sin(angle), -np.cos(angle)])
        junction = centres[-1] + radii[k - 1] * normal
        centres.append(junction - radii[k] * normal)
    return centres


def _angles(head: RailHead) -> np.ndarray:
    """The normal angles (rad from the vertical) at the arc junctions and at the flank."""
    from scipy.optimize import brentq  # lazy: scipy only when a head is drawn

    r = head.radii_m
    flank = np.pi / 2 - np.arctan(head.flank_slope)
    first = np.arcsin(head.first_tangent_y_m / r[0])
    if len(r) != 3:
        raise ValueError(f"radii_m = {r}: a design head here has three arcs (crown, side, corner).")

    def flank_y(middle: float) -> float:
        # with three arcs the middle junction angle is what puts the flank tangent at its y
        centres = _arc_chain(r, [first, middle])
        return centres[-1][0] + r[-1] * np.sin(flank) - head.flank_tangent_y_m

    middle = brentq(flank_y, first + 1e-9, flank - 1e-9)
    return np.array([first, middle, flank])


def tangent_points(head: RailHead) -> np.ndarray:
    """The tangent points of the chain on the positive-y side, crown to flank.

    Parameters
    ----------
    head : RailHead
        The head.

    Returns
    -------
    ndarray
        Shape (n_arcs, 2): (y, depth) of each junction and of the flank tangent, m.
    """
    angles = _angles(head)
    centres = _arc_chain(head.radii_m, angles[:-1])
    return np.array(
        [
            c + r * np.array([np.sin(a), -np.cos(a)])
            for c, r, a in zip(centres, head.radii_m, angles)
        ]
    )


def head_points(head: RailHead, depth_m: float, spacing_m: float) -> np.ndarray:
    """The head's surface from one flank over the crown to the other, down to ``depth_m``.

    Parameters
    ----------
    head : RailHead
        The head.
    depth_m : float
        Depth below the top where the flanks end, m (below the flank tangent points).
    spacing_m : float
        Largest distance between consecutive points, m.

    Returns
    -------
    ndarray
        Shape (n, 2): (y, depth), m, from the flank at -y to the flank at +y.
    """
    angles = _angles(head)
    centres = _arc_chain(head.radii_m, angles[:-1])
    side = []
    start = 0.0
    for centre, radius, end in zip(centres, head.radii_m, angles):
        n = max(2, int(np.ceil(radius * (end - start) / spacing_m)) + 1)
        t = np.linspace(start, end, n)[:-1]
        side.append(
            np.column_stack([centre[0] + radius * np.sin(t), centre[1] - radius * np.cos(t)])
        )
        start = end
    tangent = tangent_points(head)[-1]
    if depth_m <= tangent[1]:
        raise ValueError(f"depth_m = {depth_m} must lie below the flank tangent ({tangent[1]} m).")
    n = max(2, int(np.ceil((depth_m - tangent[1]) / spacing_m)) + 1)
    d = np.linspace(tangent[1], depth_m, n)
    side.append(np.column_stack([tangent[0] + head.flank_slope * (d - tangent[1]), d]))
    right = np.vstack(side)
    left = right[:0:-1] * np.array([-1.0, 1.0])  # the crown point once
    return np.vstack([left, right])
