"""Animated mode shapes recorded to a rerun ``.rrd`` file (rerun-sdk 0.41), lengths in metres.

Entity paths: ``wheel/modes/<label> <f> Hz`` (one per mode, S member, animated over one period),
``wheel/rolling/<label> forward|backward`` (travelling waves of a rolling wheel's doublets),
``wheel/section`` (undeformed outline in the theta = 0 plane), ``wheel/contact`` (contact point),
``wheel/mode_table`` (markdown), ``atlas/<label> <f> Hz`` (the mode atlas: every mode's deformed
section outline, static, on a grid of columns n and rows family and m as in
:func:`femodal.viz.atlas.atlas_layout`, drawn in a 2D view with its label), and
``rail/waves/<label> <f> Hz`` for rail waveguide waves.

The animations follow one another on the ``frame`` timeline (mode 0 on frames 0 .. n-1, mode 1
on n .. 2n-1, ...), each entity cleared when its turn ends, so scrubbing the timeline walks
through every mode, one at a time, in the same view.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.errors import InputError
from femodal.limits import require_memory

from .atlas import atlas_layout, deformed_section
from .rerun_rail import log_rail_waves
from .rrd import rrd_entities, write_rrd
from .surface import outline_loops, revolved_surface, surface_displacement

__all__ = [
    "mode_entity",
    "mode_frames",
    "colours",
    "log_wheel_modes",
    "log_travelling_waves",
    "log_rail_waves",
    "log_mode_atlas",
    "write_rrd",
    "rrd_entities",
]


def mode_entity(label: str, f_hz: float, root: str = "wheel/modes") -> str:
    """Entity path of a mode, e.g. ``wheel/modes/(4,0) 1976 Hz`` (escaped for rerun).

    Parameters
    ----------
    label : str
        The label.
    f_hz : float
        Frequency, Hz.
    root : str
        The parent path.

    Returns
    -------
    str
        The path.
    """
    import rerun as rr  # lazy: rerun loads only when this runs (start-up time)

    return f"{root}/{rr.escape_entity_path_part(f'{label} {f_hz:.0f} Hz')}"


def mode_frames(X: np.ndarray, U: np.ndarray, n_frames: int, scale: float) -> np.ndarray:
    """Vertex positions over one period: X + scale cos(2 pi k / n_frames) U, shape (n_frames, n,
    3).

    Parameters
    ----------
    X : numpy.ndarray
        Vertices (n, 3), m.
    U : numpy.ndarray
        Displacements (n, 3), m.
    n_frames : int
        Frames per period.
    scale : float
        Scale of U, dimensionless.

    Returns
    -------
    numpy.ndarray
        (n_frames, n, 3), m.
    """
    phase = np.cos(2 * np.pi * np.arange(n_frames) / n_frames)
    return X[None] + scale * phase[:, None, None] * U[None]


def colours(magnitude: np.ndarray) -> np.ndarray:
    """RGBA uint8 colours of a displacement magnitude (viridis, 0 to its maximum).

    Parameters
    ----------
    magnitude : numpy.ndarray
        Displacement magnitudes, m.

    Returns
    -------
    numpy.ndarray
        (n, 4) RGBA uint8 (no units).
    """
    from matplotlib import colormaps  # lazy: matplotlib loads only when this runs (start-up time)

    m = np.asarray(magnitude, dtype=float)
    top = m.max() if m.size and m.max() > 0 else 1.0
    return (colormaps["viridis"](m / top) * 255).astype(np.uint8)


def _animate(
    rec,
    path: str,
    start: int,
    positions: np.ndarray,
    faces: np.ndarray | None,
    colors: Sequence[np.ndarray],
) -> int:
    """Log ``positions`` (n_frames, n, 3) on frames start.. of the ``frame`` timeline (the full mesh
    on the first frame, then positions and colours), clear the entity after; returns the next
    frame."""
    import rerun as rr  # lazy: rerun loads only when this runs (start-up time)

    for k, pos in enumerate(positions):
        rec.set_time("frame", sequence=start + k)
        c = colors[k] if len(colors) > 1 else colors[0]
        if faces is not None and k == 0:
            rec.log(path, rr.Mesh3D(vertex_positions=pos, triangle_indices=faces, vertex_colors=c))
        else:
            rec.log(path, rr.Mesh3D.from_fields(vertex_positions=pos, vertex_colors=c))
    rec.set_time("frame", sequence=start + len(positions))
    rec.log(path, rr.Clear(recursive=False))
    rec.reset_time()
    return start + len(positions)


def _scale(U: np.ndarray, size_m: float, fraction: float) -> float:
    peak = np.abs(U).max()
    return fraction * size_m / peak if peak > 0 else 0.0


def check_recording_size(basis: ModalBasis, n_frames: int, field: str, n_theta: int = 40) -> None:
    """Refuse an animation of every mode whose frames would not fit in memory.

    Parameters
    ----------
    basis : ModalBasis
        The basis whose modes are animated (m).
    n_frames : int
        Frames per period.
    field : str
        The option named in the message, e.g. ``"--frames 100000"``.
    n_theta : int
        Angles of the revolved surface.
    """
    points = n_theta * sum(min(len(l), 80) for l in outline_loops(basis.triangles))
    # float32 positions in the recording for every mode, float64 frames of the mode being logged
    require_memory(
        n_frames * points * 3 * (4 * basis.n_modes + 8), field, "give fewer frames per period"
    )


def log_wheel_modes(
    basis: ModalBasis,
    rec,
    *,
    modes: Sequence[int] | None = None,
    n_frames: int = 12,
    n_theta: int = 40,
    max_loop_points: int = 80,
    amplitude: float = 0.04,
    start: int = 0,
) -> tuple[list[str], int]:
    """Log the section, the contact point, the mode table and each mode's animated surface.

    ``amplitude`` is the largest displacement drawn, as a fraction of the wheel radius; the
    animations start at frame ``start``. Returns the mode entity paths and the next free frame.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz, kg^-1/2).
    rec : rerun.RecordingStream
        The recording.
    modes : sequence of int, optional
        The modes logged.
    n_frames : int
        Frames per period.
    n_theta : int
        Angles of the surface.
    max_loop_points : int
        Points per outline loop.
    amplitude : float
        Largest displacement as a share of the wheel radius, dimensionless.
    start : int
        First frame.

    Returns
    -------
    tuple of (list of str, int)
        The entity paths and the next free frame.
    """
    import rerun as rr  # lazy: rerun loads only when this runs (start-up time)

    surface, loops = revolved_surface(basis, n_theta, max_loop_points)
    X = np.asarray(surface.vertices)
    faces = np.asarray(surface.faces, dtype=np.uint32)
    radius = float(basis.nodes[:, 0].max())
    outline = np.column_stack(
        [basis.nodes[loops[0], 0], np.zeros(len(loops[0])), basis.nodes[loops[0], 1]]
    )
    rec.log("wheel/section", rr.LineStrips3D([np.vstack([outline, outline[:1]])]), static=True)
    r, z = basis.contact_point
    rec.log(
        "wheel/contact",
        rr.Points3D([[r, 0.0, z]], radii=[0.006], colors=[[230, 30, 30]]),
        static=True,
    )
    rows = ["| # | label | f [Hz] | n | family |", "|---|---|---|---|---|"]
    rows += [
        f"| {i} | {basis.label[i]} | {basis.f_hz[i]:.1f} | {basis.n[i]} | {basis.family[i]} |"
        for i in range(basis.n_modes)
    ]
    rec.log(
        "wheel/mode_table",
        rr.TextDocument("\n".join(rows), media_type="text/markdown"),
        static=True,
    )
    paths = []
    for i in range(basis.n_modes) if modes is None else modes:
        U = surface_displacement(basis, i, loops, n_theta)
        path = mode_entity(basis.label[i], basis.f_hz[i])
        start = _animate(
            rec,
            path,
            start,
            mode_frames(X, U, n_frames, _scale(U, radius, amplitude)),
            faces,
            [colours(np.linalg.norm(U, axis=1))],
        )
        paths.append(path)
    return paths, start


def _closed_loops(loops, z: np.ndarray, r: np.ndarray, offset: np.ndarray) -> list[np.ndarray]:
    """The outline ``loops`` (node index arrays) as closed (z, r) polylines moved by ``offset``."""
    return [np.vstack([c, c[:1]]) for c in (np.column_stack([z[l], r[l]]) + offset for l in loops)]


def log_mode_atlas(
    basis: ModalBasis, rec, *, f_max_hz: float | None = None, scale: float = 0.08
) -> list[str]:
    """Log the mode atlas as static 2D line strips: per mode the undeformed outline (grey) and the
    outline deformed by its in-plane amplitudes (U_z across, U_r up; ``scale`` is the largest
    displacement as a share of the section's size), placed at its atlas panel. Returns the paths.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz, kg^-1/2).
    rec : rerun.RecordingStream
        The recording.
    f_max_hz : float, optional
        Modes below this frequency, Hz.
    scale : float
        Largest displacement as a share of the size, dimensionless.

    Returns
    -------
    list of str
        The entity paths.
    """
    import rerun as rr  # lazy: rerun loads only when this runs (start-up time)

    loops = outline_loops(basis.triangles)
    size = float(np.ptp(basis.nodes, axis=0).max())
    pitch = 1.6 * size
    rmin, zmin = basis.nodes[:, 0].min(), basis.nodes[:, 1].min()
    paths = []
    for (row, n), i in atlas_layout(basis, f_max_hz).items():
        offset = np.array([n * pitch - zmin, -row * pitch - rmin])
        path = mode_entity(basis.label[i], basis.f_hz[i], root="atlas")
        rec.log(
            f"{path}/section",
            rr.LineStrips2D(
                _closed_loops(loops, basis.nodes[:, 1], basis.nodes[:, 0], offset),
                colors=[[190, 190, 190]],
            ),
            static=True,
        )
        rec.log(
            path,
            rr.LineStrips2D(
                _closed_loops(loops, *deformed_section(basis, i, scale), offset),
                colors=[[40, 90, 200]],
                labels=[f"{basis.label[i]} {basis.f_hz[i]:.0f} Hz"],
            ),
            static=True,
        )
        paths.append(path)
    return paths


def log_travelling_waves(
    basis: ModalBasis,
    rec,
    labels: Sequence[str],
    *,
    n_frames: int = 24,
    n_theta: int = 40,
    max_loop_points: int = 80,
    amplitude: float = 0.04,
    start: int = 0,
) -> tuple[list[str], int]:
    """The rolling wheel's doublets as travelling waves S cos(phi) +- A sin(phi)
    (docs/theory/mobility.md#rolling),
    from frame ``start``; returns the entity paths and the next free frame.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz, kg^-1/2).
    rec : rerun.RecordingStream
        The recording.
    labels : sequence of str
        The doublets.
    n_frames : int
        Frames per period.
    n_theta : int
        Angles.
    max_loop_points : int
        Points per loop.
    amplitude : float
        Largest displacement as a share of the radius, dimensionless.
    start : int
        First frame.

    Returns
    -------
    tuple of (list of str, int)
        The entity paths and the next free frame.
    """
    import rerun as rr  # lazy: rerun loads only when this runs (start-up time)

    surface, loops = revolved_surface(basis, n_theta, max_loop_points)
    X = np.asarray(surface.vertices)
    faces = np.asarray(surface.faces, dtype=np.uint32)
    radius = float(basis.nodes[:, 0].max())
    phi = 2 * np.pi * np.arange(n_frames) / n_frames
    paths = []
    for label in labels:
        i = basis.index(label)
        if basis.n[i] == 0:
            raise InputError(f"mode {label} has n = 0: no doublet, no travelling wave.")
        S = surface_displacement(basis, i, loops, n_theta, "S")
        A = surface_displacement(basis, i, loops, n_theta, "A")
        scale = _scale(S, radius, amplitude)
        for name, sign in (("forward", 1.0), ("backward", -1.0)):
            path = f"wheel/rolling/{rr.escape_entity_path_part(f'{label} {name}')}"
            U = [np.cos(p) * S + sign * np.sin(p) * A for p in phi]
            start = _animate(
                rec,
                path,
                start,
                np.array([X + scale * u for u in U]),
                faces,
                [colours(np.linalg.norm(u, axis=1)) for u in U],
            )
            paths.append(path)
    return paths, start
