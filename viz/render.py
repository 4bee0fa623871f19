"""Offscreen pyvista renders of mode shapes to PNG (no display needed), lengths in metres."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from femodal.basis import ModalBasis
from femodal.files import atomic_write

from .surface import revolved_surface, surface_displacement

__all__ = ["render_mode"]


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
    plotter = pv.Plotter(off_screen=True, window_size=list(window_size))
    plotter.add_mesh(
        mesh, scalars="|u|", cmap="viridis", smooth_shading=True, show_scalar_bar=False
    )
    plotter.add_text(f"{label}  {basis.f_hz[i]:.1f} Hz", font_size=12)
    plotter.view_isometric()
    plotter.camera.zoom(1.5)
    plotter.set_background("white")
    image = plotter.screenshot(None, return_img=True)
    plotter.close()
    from matplotlib.image import (
        imsave,  # lazy: matplotlib loads only when this runs (start-up time)
    )

    out = Path(path)
    atomic_write(out, lambda tmp: imsave(tmp, image, format="png"))
    return out
