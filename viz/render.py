"""Offscreen pyvista renders of mode shapes to PNG (no display needed), lengths in metres."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.files import atomic_write

from .surface import revolved_surface, surface_displacement

__all__ = ["render_mode", "render_surface_pressure"]


def render_mode(
    basis: ModalBasis,
    label: str,
    path: str | Path,
    *,
    window_size: tuple[int, int] = (800, 600),
    n_theta: int = 72,
    amplitude: float = 0.04,
) -> Path:
    """Render one mode of a wheel (S member) off screen with pyvista.

    The revolved surface is warped by ``amplitude`` times the wheel radius and coloured by the
    displacement magnitude.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m).
    label : str
        The mode's label, e.g. ``"(3,0)"``.
    path : str or Path
        The PNG to write.
    window_size : tuple of 2 int
        Picture size, pixels.
    n_theta : int
        Angles of the revolved surface.
    amplitude : float
        Largest displacement as a share of the wheel radius (dimensionless).

    Returns
    -------
    Path
        The PNG written.
    """
    import pyvista as pv  # lazy: pyvista loads only when this runs (start-up time)

    i = basis.index(label)
    surface, loops = revolved_surface(basis, n_theta)
    U = surface_displacement(basis, i, loops, n_theta)
    radius = float(basis.nodes[:, 0].max())
    peak = np.abs(U).max()
    X = np.asarray(surface.vertices) + (amplitude * radius / peak if peak > 0 else 0.0) * U
    faces = np.hstack([np.full((len(surface.faces), 1), 3), surface.faces]).ravel()
    mesh = pv.PolyData(X, faces)
    mesh.point_data["|u|"] = np.linalg.norm(U, axis=1)
    plotter = _plotter(window_size)
    plotter.add_mesh(
        mesh,
        scalars="|u|",
        cmap="viridis",
        smooth_shading=True,
        scalar_bar_args={"title": "displacement [m/sqrt(kg)], mass-normalised", **SCALAR_BAR},
    )
    return _save_view(plotter, f"{label}  {basis.f_hz[i]:.1f} Hz", 1.5, path)


SCALAR_BAR = {
    "color": "black",
    "vertical": False,
    "position_x": 0.25,
    "position_y": 0.04,
    "width": 0.5,
    "height": 0.08,
    "title_font_size": 14,
    "label_font_size": 12,
}


def _plotter(window_size):
    """An off-screen pyvista plotter; without an X display VTK's own fallback warning (bad X
    server connection) is silenced, as off-screen rendering needs no display."""
    import pyvista as pv  # lazy: pyvista loads only when this runs (start-up time)

    if not os.environ.get("DISPLAY"):
        from vtkmodules.vtkCommonCore import vtkLogger

        vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_ERROR)
    return pv.Plotter(off_screen=True, window_size=list(window_size))


def _save_view(plotter, title: str, zoom: float, path: str | Path) -> Path:
    """Title, isometric view, white background; the screenshot written as PNG, atomically."""
    plotter.add_text(title, font_size=12)
    plotter.view_isometric()
    plotter.camera.zoom(zoom)
    plotter.set_background("white")
    image = plotter.screenshot(None, return_img=True)
    plotter.close()
    from matplotlib.image import imsave  # lazy: matplotlib loads only when this runs

    out = Path(path)
    atomic_write(out, lambda tmp: imsave(tmp, image, format="png"))
    return out


def render_surface_pressure(
    surface,
    pressure: np.ndarray,
    n: int,
    title: str,
    path: str | Path,
    *,
    window_size: tuple[int, int] = (800, 600),
    n_theta: int = 96,
) -> Path:
    """Render a mode's surface pressure, Re(p) cos nθ, on the revolved wetted surface.

    Parameters
    ----------
    surface : femodal.sound.AcousticSurface
        The panels (m).
    pressure : numpy.ndarray
        Complex pressure amplitude of each panel, Pa, shape (P,).
    n : int
        The harmonic.
    title : str
        Text in the picture.
    path : str or Path
        The PNG to write.
    window_size : tuple of 2 int
        Picture size, pixels.
    n_theta : int
        Angles of the revolved surface.

    Returns
    -------
    Path
        The PNG written.
    """
    import pyvista as pv  # lazy: pyvista loads only when this runs (start-up time)

    theta = np.linspace(0.0, 2 * np.pi, n_theta + 1)
    ring = lambda points: np.stack(
        [
            points[:, None, 0] * np.cos(theta),
            points[:, None, 0] * np.sin(theta),
            np.broadcast_to(points[:, None, 1], (len(points), len(theta))),
        ],
        axis=-1,
    )
    a, b = ring(surface.start), ring(surface.end)  # (P, T + 1, 3)
    P, T = surface.n_panels, n_theta
    vertices = np.concatenate([a.reshape(-1, 3), b.reshape(-1, 3)])
    index = np.arange(P * (T + 1)).reshape(P, T + 1)
    quads = np.stack(
        [index[:, :-1], index[:, 1:], P * (T + 1) + index[:, 1:], P * (T + 1) + index[:, :-1]],
        axis=-1,
    ).reshape(-1, 4)
    faces = np.hstack([np.full((len(quads), 1), 4), quads]).ravel()
    mesh = pv.PolyData(vertices, faces)
    mid = 0.5 * (theta[:-1] + theta[1:])
    mesh.cell_data["p [Pa]"] = (np.real(pressure)[:, None] * np.cos(n * mid)[None, :]).ravel()
    peak = float(np.abs(mesh.cell_data["p [Pa]"]).max()) or 1.0
    plotter = _plotter(window_size)
    plotter.add_mesh(
        mesh,
        scalars="p [Pa]",
        cmap="RdBu_r",
        clim=[-peak, peak],
        scalar_bar_args={"title": "p [Pa]", **SCALAR_BAR},
    )
    return _save_view(plotter, title, 1.3, path)
