"""The acoustic surface for one frequency (SI units, metres): the FE boundary resampled in panels of
a fraction of the wavelength in air, no longer than the geometry's own scale."""

from __future__ import annotations

import numpy as np
import shapely

from .surface import RIGID_AXLE, AcousticSurface, AxleBaffle, _boundary_edges, wetted_surface

__all__ = [
    "resampled_surface",
    "surface_at",
    "estimated_panels",
    "MAX_PANELS",
    "GEOMETRY_PANEL_M",
    "RIGID_PANEL_M",
    "CORNER_DEG",
]

MAX_PANELS = 20_000
"""The most panels of one BEM surface: its dense matrices then take about 6 GiB each, and a
frequency minutes; the example wheel has about 300 at 5 kHz."""


GEOMETRY_PANEL_M = 0.01
"""Longest panel on the moving surface of a resampled wheel, m: below the geometry's own scale
(a wheel's web is about 25 mm thick, its fillets 15-25 mm in radius)."""

RIGID_PANEL_M = 0.02
"""Longest panel on a rigid baffle, m: its pressure varies fastest where it meets the hub."""

CORNER_DEG = 20.0


def resampled_surface(
    fine: AcousticSurface, panel_m: float, geometry_m: float = GEOMETRY_PANEL_M
) -> AcousticSurface:
    """The surface of ``fine`` in fewer, longer panels: an acoustic mesh over a structural one.

    The generating curve's runs between corners (turns above 20°) are resampled in equal
    panels no longer than ``panel_m``, ``geometry_m`` where the surface moves and
    :data:`RIGID_PANEL_M` on a baffle; each new
    panel takes its displacement from the point of ``fine`` nearest its midpoint, so the FE's
    own interpolation carries over.

    Parameters
    ----------
    fine
        A surface on the FE boundary (:func:`wetted_surface`).
    panel_m
        Longest panel, m (a sixth of the wavelength).
    geometry_m
        Longest panel where the surface moves, m.

    Returns
    -------
    AcousticSurface
        The resampled surface, its CHIEF points those of ``fine``.
    """
    lines = shapely.line_merge(
        shapely.MultiLineString([[tuple(a), tuple(b)] for a, b in zip(fine.start, fine.end)])
    )
    runs = []
    for line in getattr(lines, "geoms", [lines]):
        points = np.asarray(line.coords)
        d = np.diff(points, axis=0)
        heading = np.arctan2(d[:, 1], d[:, 0])
        turn = np.abs((np.diff(heading) + np.pi) % (2 * np.pi) - np.pi)
        cuts = np.concatenate([[0], 1 + np.flatnonzero(turn > np.radians(CORNER_DEG)), [len(d)]])
        runs += [points[a : b + 1] for a, b in zip(cuts[:-1], cuts[1:])]
    starts, ends = [], []
    for run in runs:
        line = shapely.LineString(run)
        probe = shapely.Point(line.interpolate(0.5, normalized=True))
        moving = not fine.rigid[np.argmin(shapely.distance(probe, _segments(fine)))]
        longest = min(panel_m, geometry_m if moving else RIGID_PANEL_M)
        count = max(1, int(np.ceil(line.length / longest)))
        at = [line.interpolate(t, normalized=True).coords[0] for t in np.linspace(0, 1, count + 1)]
        at = np.asarray(at)
        at[0], at[-1] = run[0], run[-1]
        starts.append(at[:-1])
        ends.append(at[1:])
    start, end = np.vstack(starts), np.vstack(ends)
    mid = 0.5 * (start + end)
    nearest, t = _nearest_panel(fine, mid)
    tangent = end - start
    normal = np.column_stack([tangent[:, 1], -tangent[:, 0]])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    flip = np.einsum("ij,ij->i", normal, fine.normal[nearest]) < 0
    normal[flip] *= -1.0
    s0, s1 = fine.span[nearest, 0], fine.span[nearest, 1]
    s = s0 + t * (s1 - s0)
    return AcousticSurface(
        start=start,
        end=end,
        normal=normal,
        chief=fine.chief,
        edge_nodes=fine.edge_nodes[nearest],
        span=np.column_stack([s, s]),
    )


def _segments(surface: AcousticSurface):
    return shapely.linestrings(np.stack([surface.start, surface.end], axis=1))


def _nearest_panel(surface: AcousticSurface, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For each point the nearest panel of ``surface`` and where along it (0..1) it projects."""
    a, d = surface.start[None], (surface.end - surface.start)[None]
    t = np.clip(
        np.einsum("tpi,tpi->tp", points[:, None] - a, d) / np.einsum("tpi,tpi->tp", d, d), 0, 1
    )
    gap = np.linalg.norm(points[:, None] - (a + t[..., None] * d), axis=-1)
    nearest = np.argmin(gap, axis=1)
    return nearest, t[np.arange(len(points)), nearest]


def surface_at(
    basis,
    f_hz: float,
    axle: AxleBaffle = RIGID_AXLE,
    panels_per_wavelength: float = 8.0,
    speed_m_s: float = 343.2,
) -> AcousticSurface:
    """The acoustic surface of a basis for frequency ``f_hz``: its FE boundary resampled in
    panels of a ``panels_per_wavelength``-th of the wavelength in air, no longer than the
    geometry's own scale.

    Parameters
    ----------
    basis
        A wheel or wheelset basis.
    f_hz
        Frequency, Hz.
    axle
        What fills a wheel's hub bore.
    panels_per_wavelength
        Panels per wavelength.
    speed_m_s
        Speed of sound, m/s.

    Returns
    -------
    AcousticSurface
        The resampled surface (:func:`resampled_surface`).
    """
    panel = speed_m_s / f_hz / panels_per_wavelength
    return resampled_surface(wetted_surface(basis, min(panel, RIGID_PANEL_M), axle), panel)


def estimated_panels(
    basis, f_hz: float, panels_per_wavelength: float = 8.0, speed_m_s: float = 343.2
) -> float:
    """The panels of :func:`surface_at` at ``f_hz``, estimated before any surface is made.

    Parameters
    ----------
    basis : ModalBasis
        A wheel or wheelset basis (its mesh, m).
    f_hz : float
        Frequency, Hz.
    panels_per_wavelength : float
        Panels per wavelength in air.
    speed_m_s : float
        Speed of sound, m/s.

    Returns
    -------
    float
        About the panel count of the moving surface (a count, dimensionless).
    """
    outline, _ = _boundary_edges(np.asarray(basis.triangles))  # (corner, mid, corner) rows
    nodes = np.asarray(basis.nodes)
    length = float(np.linalg.norm(nodes[outline[:, 2]] - nodes[outline[:, 0]], axis=1).sum())
    panel = min(speed_m_s / f_hz / panels_per_wavelength, GEOMETRY_PANEL_M)
    return length / panel
