"""Section outlines: closed polygons of (r, z) points in metres, read from CSV, checked,
normalised (counter-clockwise, no repeated points) and simplified."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import Point, Polygon
from shapely.validation import explain_validity

from ..errors import InputError

__all__ = [
    "MAX_PLAUSIBLE_SIZE_M",
    "outline_polygon",
    "validate_outline",
    "read_outline_csv",
    "simplify_outline",
]

MAX_PLAUSIBLE_SIZE_M = 5.0


CLOSING_GAP_SEGMENTS = 2.0
"""An outline not closed explicitly is closed when its last point lies within this many median
segment lengths of its first (a polygon listed by its corners); a wider gap is a missing piece."""


def outline_polygon(outline: np.ndarray) -> Polygon:
    """A shapely polygon of an (n, 2) outline in (r, z).

    Parameters
    ----------
    outline : numpy.ndarray
        Points (n, 2), (r, z) in m, in order round the outline (not closed).

    Returns
    -------
    shapely.geometry.Polygon
        The polygon, in m.
    """
    return Polygon(np.asarray(outline, dtype=float))


def validate_outline(points, where: str = "outline", half_plane: bool = True) -> np.ndarray:
    """Check and normalise a closed outline of (r, z) points in metres.

    The outline may repeat its first point at the end; a small gap between the last
    and first points (at most :data:`CLOSING_GAP_SEGMENTS` typical segment lengths) is closed,
    a larger one is an error, and so is any other repeated point.

    Parameters
    ----------
    points
        Array-like of shape (n_points, 2), columns (r, z) in metres.
    where
        Name of the field, used in error messages.
    half_plane
        True for sections of solids of revolution (r >= 0 required); False for prismatic
        sections in the (y, z) plane (rails).

    Returns
    -------
    numpy.ndarray
        Shape (n, 2), m, counter-clockwise in the (r, z) plane, first point not repeated.
    """
    pts = _distinct_points(_coordinates(points, where, half_plane), where)
    poly = Polygon(pts)
    if not poly.is_valid:
        raise InputError(
            f"{where}: the outline is self-intersecting or otherwise invalid "
            f"({explain_validity(poly)}); fix the point order so that edges do not cross."
        )
    perimeter = poly.length
    if poly.area <= 1e-6 * perimeter**2:
        raise InputError(
            f"{where}: degenerate region (area {poly.area:.3g} m^2 for a perimeter of "
            f"{perimeter:.3g} m); the outline must enclose a finite area."
        )
    return pts[::-1] if not shapely.is_ccw(poly.exterior) else pts


def _coordinates(points, where: str, half_plane: bool) -> np.ndarray:
    """The points as an (n, 2) array of finite coordinates in metres, r >= 0 in a half-plane."""
    try:
        pts = np.asarray(points, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(
            f"{where}: points must be numbers, a list of [r, z] pairs in metres."
        ) from exc
    if pts.ndim != 2 or pts.shape[1] != 2:
        raise InputError(
            f"{where}: expected a list of [r, z] pairs (shape (n, 2)), got shape {pts.shape}."
        )
    if not np.all(np.isfinite(pts)):
        raise InputError(f"{where}: contains non-finite coordinates (NaN or inf).")
    size = float(np.abs(pts).max()) if pts.size else 0.0
    if size > MAX_PLAUSIBLE_SIZE_M:
        raise InputError(
            f"{where}: coordinates up to {size:g} look like millimetres; femodal uses metres "
            f"(divide by 1000)."
        )
    if half_plane and np.any(pts[:, 0] < 0):
        i = int(np.argmin(pts[:, 0]))
        raise InputError(
            f"{where}: point {i} has r = {pts[i, 0]:g} m < 0; the section lies in the half-plane "
            f"r >= 0 (first column is the radius)."
        )
    return pts


def _distinct_points(pts: np.ndarray, where: str) -> np.ndarray:
    """The closing point removed; a repeated point or an open outline is an error."""
    explicitly_closed = len(pts) >= 2 and np.allclose(pts[0], pts[-1], atol=1e-12)
    if explicitly_closed:
        pts = pts[:-1]
    repeated = np.flatnonzero(np.all(np.abs(np.diff(pts, axis=0)) <= 1e-12, axis=1))
    if repeated.size:
        i = int(repeated[0]) + 1
        raise InputError(
            f"{where}: point {i} {pts[i].tolist()} repeats point {i - 1}; remove it (only the "
            "first point may be repeated, at the end, to close the outline)."
        )
    if len(pts) < 3:
        raise InputError(f"{where}: needs at least 3 distinct points, got {len(pts)}.")
    segment = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    gap = float(np.linalg.norm(pts[-1] - pts[0]))
    if (
        not explicitly_closed
        and gap > CLOSING_GAP_SEGMENTS * float(np.median(segment))
        and gap > 1e-3 * float(np.ptp(pts, axis=0).max())
    ):
        raise InputError(
            f"{where}: the outline is open: its last point {pts[-1].tolist()} is {gap:.4g} m from "
            f"its first point {pts[0].tolist()}; give a closed outline (repeat the first point at "
            "the end)."
        )
    return pts


def read_outline_csv(path: str | Path, half_plane: bool = True) -> np.ndarray:
    """Read an outline from a CSV file with two coordinate columns in metres.

    A header line is allowed; columns are (r, z) for ``half_plane`` sections, (y, z) otherwise.

    Parameters
    ----------
    path : str or Path
        The CSV file.
    half_plane : bool
        True for a section of a solid of revolution (r >= 0), False for a prismatic section.

    Returns
    -------
    ndarray
        The checked outline (:func:`validate_outline`), shape (n, 2), m.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError(f"outline file '{path}': cannot be read ({exc.strerror}).") from exc
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        cells = [c.strip() for c in line.replace(";", ",").split(",") if c.strip()]
        if not cells:
            continue
        try:
            rows.append([float(c) for c in cells[:2]])
        except ValueError:
            if rows:
                raise InputError(
                    f"outline file '{path}', line {number}: '{line}' is not two numbers r, z."
                ) from None
            continue  # header
    return validate_outline(rows, where=f"outline file '{path}'", half_plane=half_plane)


def simplify_outline(
    outline: np.ndarray, tolerance_m: float, keep: np.ndarray | None = None
) -> np.ndarray:
    """Drop outline points that lie within ``tolerance_m`` (m) of the simplified outline.

    ``keep`` (shape (k, 2)) are points of the original outline that must remain vertices
    (e.g. where a pad meets the foot); each is put back into the simplified edge nearest to it.

    Parameters
    ----------
    outline : numpy.ndarray
        Points (n, 2), m.
    tolerance_m : float
        Largest distance of a dropped point from the simplified outline, m.
    keep : numpy.ndarray, optional
        Points (k, 2) of ``outline`` that must remain vertices, m.

    Returns
    -------
    numpy.ndarray
        The simplified outline (n', 2), m.
    """
    simplified = np.asarray(Polygon(outline).simplify(tolerance_m).exterior.coords)[:-1]
    for point in np.atleast_2d(keep) if keep is not None else []:
        if np.min(np.linalg.norm(simplified - point, axis=1)) < 1e-12:
            continue
        a, b = simplified, np.roll(simplified, -1, axis=0)
        d = shapely.distance(shapely.linestrings(np.stack([a, b], axis=1)), Point(point))
        i = int(np.argmin(d))
        simplified = np.insert(simplified, i + 1, point, axis=0)
    return simplified
