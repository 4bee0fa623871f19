"""Animated mode shapes recorded to a rerun ``.rrd`` file (rerun-sdk 0.41), lengths in metres.

Entity paths: ``wheel/modes/<label> <f> Hz`` (one per mode, S member, animated over one period
on the ``phase`` timeline), ``wheel/rolling/<label> forward|backward`` (travelling waves of
a rolling wheel's doublets), ``wheel/section`` (undeformed outline in the theta = 0 plane),
``wheel/contact`` (contact point), ``wheel/mode_table`` (markdown), and
``rail/waves/<label> <f> Hz`` for rail waveguide waves.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from femodal.basis import ModalBasis
from femodal.errors import InputError
from femodal.files import atomic_write

from .surface import revolved_surface, surface_displacement

__all__ = ["mode_entity", "mode_frames", "colours", "log_wheel_modes", "log_travelling_waves", "log_rail_waves",
           "write_rrd", "rrd_entities"]


def mode_entity(label: str, f_hz: float, root: str = "wheel/modes") -> str:
    """Entity path of a mode, e.g. ``wheel/modes/(4,0) 1976 Hz`` (escaped for rerun)."""
    import rerun as rr

    return f"{root}/{rr.escape_entity_path_part(f'{label} {f_hz:.0f} Hz')}"


def mode_frames(X: np.ndarray, U: np.ndarray, n_frames: int, scale: float) -> np.ndarray:
    """Vertex positions over one period: X + scale cos(2 pi k / n_frames) U, shape (n_frames, n, 3)."""
    phase = np.cos(2 * np.pi * np.arange(n_frames) / n_frames)
    return X[None] + scale * phase[:, None, None] * U[None]


def colours(magnitude: np.ndarray) -> np.ndarray:
    """RGBA uint8 colours of a displacement magnitude (viridis, 0 to its maximum)."""
    from matplotlib import colormaps

    m = np.asarray(magnitude, dtype=float)
    top = m.max() if m.size and m.max() > 0 else 1.0
    return (colormaps["viridis"](m / top) * 255).astype(np.uint8)


def _scale(U: np.ndarray, size_m: float, fraction: float) -> float:
    peak = np.abs(U).max()
    return fraction * size_m / peak if peak > 0 else 0.0


def log_wheel_modes(basis: ModalBasis, rec, *, modes: Sequence[int] | None = None, n_frames: int = 12,
                    n_theta: int = 40, max_loop_points: int = 80, amplitude: float = 0.04) -> list[str]:
    """Log the section, the contact point, the mode table and each mode's animated surface.

    ``amplitude`` is the largest displacement drawn, as a fraction of the wheel radius.
    Returns the mode entity paths.
    """
    import rerun as rr

    surface, loops = revolved_surface(basis, n_theta, max_loop_points)
    X = np.asarray(surface.vertices)
    faces = np.asarray(surface.faces, dtype=np.uint32)
    radius = float(basis.nodes[:, 0].max())
    outline = np.column_stack([basis.nodes[loops[0], 0], np.zeros(len(loops[0])), basis.nodes[loops[0], 1]])
    rec.log("wheel/section", rr.LineStrips3D([np.vstack([outline, outline[:1]])]), static=True)
    r, z = basis.contact_point
    rec.log("wheel/contact", rr.Points3D([[r, 0.0, z]], radii=[0.006], colors=[[230, 30, 30]]), static=True)
    rows = ["| # | label | f [Hz] | n | family |", "|---|---|---|---|---|"]
    rows += [f"| {i} | {basis.label[i]} | {basis.f_hz[i]:.1f} | {basis.n[i]} | {basis.family[i]} |" for i in range(basis.n_modes)]
    rec.log("wheel/mode_table", rr.TextDocument("\n".join(rows), media_type="text/markdown"), static=True)
    paths = []
    for i in (range(basis.n_modes) if modes is None else modes):
        U = surface_displacement(basis, i, loops, n_theta)
        path = mode_entity(basis.label[i], basis.f_hz[i])
        rec.log(path, rr.Mesh3D(vertex_positions=X, triangle_indices=faces, vertex_colors=colours(np.linalg.norm(U, axis=1))),
                static=True)
        for k, pos in enumerate(mode_frames(X, U, n_frames, _scale(U, radius, amplitude))):
            rec.set_time("phase", sequence=k)
            rec.log(path, rr.Mesh3D.from_fields(vertex_positions=pos))
        rec.reset_time()
        paths.append(path)
    return paths


def log_travelling_waves(basis: ModalBasis, rec, labels: Sequence[str], *, n_frames: int = 24, n_theta: int = 40,
                         max_loop_points: int = 80, amplitude: float = 0.04) -> list[str]:
    """The rolling wheel's doublets as travelling waves S cos(phi) +- A sin(phi) (physics.md section 4)."""
    import rerun as rr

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
            rec.log(path, rr.Mesh3D(vertex_positions=X, triangle_indices=faces), static=True)
            for k, p in enumerate(phi):
                U = np.cos(p) * S + sign * np.sin(p) * A
                rec.set_time("phase", sequence=k)
                rec.log(path, rr.Mesh3D.from_fields(vertex_positions=X + scale * U,
                                                    vertex_colors=colours(np.linalg.norm(U, axis=1))))
            rec.reset_time()
            paths.append(path)
    return paths


def log_rail_waves(result, rec, f_hz: float, *, n_wavelengths: float = 3.0, n_frames: int = 12, n_x: int = 60,
                   amplitude: float = 0.15) -> list[str]:
    """Each propagating wave of a rail result at ``f_hz`` (Hz) on a rail segment of a few
    wavelengths: the section outline nodes displaced by Re(U e^{i(phase - kappa x)})."""
    import rerun as rr

    from femodal.rail_waves import label_shapes, nodal_shapes
    from femodal.waveguide import free_waves

    model = result.model
    ops = model.operators
    waves = free_waves(ops, f_hz, n_waves=8)
    keep = np.abs(waves.kappa.imag) < 0.1 * np.abs(waves.kappa.real)
    if not np.any(keep):
        raise InputError(f"no propagating rail wave at {f_hz} Hz.")
    kappa, shapes = waves.kappa[keep], waves.shapes[:, keep]
    labels = label_shapes(ops, shapes, model.rail_nodes, model.outline)
    yz = ops.basis.mesh.doflocs.T
    ring = np.array([int(np.argmin(np.hypot(*(yz - p).T))) for p in model.outline])
    U = nodal_shapes(ops, shapes)[ring]  # (n_ring, 3, n_waves)
    height = float(np.ptp(model.outline[:, 1]))
    paths = []
    for j, (k, label) in enumerate(zip(kappa, labels)):
        length = n_wavelengths * 2 * np.pi / abs(k.real)
        x = np.linspace(0.0, length, n_x)
        scale = amplitude * height / np.abs(U[:, :, j]).max()
        path = f"rail/waves/{rr.escape_entity_path_part(f'{label} {f_hz:.0f} Hz')}"
        for frame in range(n_frames):
            wave = np.exp(1j * (2 * np.pi * frame / n_frames - k * x))  # (n_x,)
            u = np.real(U[None, :, :, j] * wave[:, None, None]) * scale  # (n_x, n_ring, 3)
            strips = [np.column_stack([np.full(len(ring), xi) + u[i, :, 0], yz[ring, 0] + u[i, :, 1], yz[ring, 1] + u[i, :, 2]])
                      for i, xi in enumerate(x[::6])]
            rec.set_time("phase", sequence=frame)
            rec.log(path, rr.LineStrips3D([np.vstack([s, s[:1]]) for s in strips]))
        rec.reset_time()
        paths.append(path)
    return paths


def write_rrd(path: str | Path, log: Callable, application_id: str = "femodal") -> None:
    """Record ``log(rec)`` into ``path`` atomically (a failed recording leaves no file)."""
    import rerun as rr

    def write(tmp):
        rec = rr.RecordingStream(application_id)
        rec.save(tmp)
        log(rec)
        rec.flush()
        rec.disconnect()

    atomic_write(Path(path), write)


def rrd_entities(path: str | Path) -> dict[str, int]:
    """Temporal rows per entity path of an ``.rrd`` file (read back with rerun's own reader)."""
    from rerun.chunk import RrdReader

    rows: dict[str, int] = {}
    for chunk in RrdReader(str(path)).stream():
        if not chunk.is_static:
            rows[chunk.entity_path] = rows.get(chunk.entity_path, 0) + chunk.num_rows
    return rows
