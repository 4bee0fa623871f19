"""The mode atlas: the deformed section of every mode below a frequency, one panel each; columns
are the nodal-diameter number n, rows the family and the number of nodal circles m ((n,0),
(n,1), ... then (n,r), (n,c), then layer and other modes), each panel labelled with its label and
frequency. The section's (r, z) shape is drawn with the in-plane amplitudes (U_z, U_r) added, the
circumferential amplitude as colour, so that axial, radial and circumferential modes read apart."""

from __future__ import annotations

import numpy as np

from femodal.basis import ModalBasis

from .plots import _figure

__all__ = ["mode_atlas_figure", "atlas_layout", "deformed_section"]


def _row_key(basis: ModalBasis, i: int) -> tuple:
    family, m = basis.family[i], int(basis.m[i])
    order = {"axial": 0, "radial": 1, "circumferential": 2, "centre": 3, "layer": 4}.get(family, 5)
    return (order, m if family == "axial" else 0, "#" in basis.label[i])


def atlas_layout(basis: ModalBasis, f_max_hz: float | None = None) -> dict[tuple[int, int], int]:
    """Panel position (row, column) of each mode shown: column n, row by family and m (a repeated
    label gets its own row below the first); rigid modes are left out."""
    f_max = basis.f_max_hz if f_max_hz is None else f_max_hz
    shown = [
        i for i in range(basis.n_modes) if basis.f_hz[i] <= f_max and basis.family[i] != "rigid"
    ]
    keys = sorted(
        {
            (_row_key(basis, i), k)
            for i in shown
            for k in range(
                sum(
                    1
                    for j in shown
                    if basis.n[j] == basis.n[i] and _row_key(basis, j) == _row_key(basis, i)
                )
            )
        }
    )
    rows = {key: r for r, key in enumerate(sorted({k for k in keys}))}
    layout, used = {}, {}
    for i in sorted(shown, key=lambda i: basis.f_hz[i]):
        key = _row_key(basis, i)
        slot = used.get((key, int(basis.n[i])), 0)
        used[(key, int(basis.n[i]))] = slot + 1
        layout[(rows[(key, slot)], int(basis.n[i]))] = i
    return layout


def deformed_section(
    basis: ModalBasis, i: int, scale: float = 0.08
) -> tuple[np.ndarray, np.ndarray]:
    """(z, r) of every node of the section deformed by mode ``i``'s in-plane amplitudes, the largest
    displacement ``scale`` times the section's size (m)."""
    U = basis.shapes[i]
    d = scale * float(np.ptp(basis.nodes, axis=0).max()) / (np.abs(U).max() or 1.0)
    return basis.nodes[:, 1] + d * U[:, 2], basis.nodes[:, 0] + d * U[:, 0]


def mode_atlas_figure(
    basis: ModalBasis, f_max_hz: float | None = None, title: str = "mode atlas", scale: float = 0.08
):
    """The mode atlas (module docstring) as one figure.

    Parameters
    ----------
    basis : ModalBasis
        The basis (frequencies in Hz, section in m).
    f_max_hz : float, optional
        Show the modes below this frequency, Hz (default all).
    title : str
        Figure title.
    scale : float
        Largest displacement as a share of the section's size (dimensionless).

    Returns
    -------
    matplotlib.figure.Figure
        One panel per mode, by family and nodal diameters.
    """
    layout = atlas_layout(basis, f_max_hz)
    n_rows = 1 + max(r for r, _ in layout)
    cols = sorted({c for _, c in layout})
    # panels fit the section: a wheel is tall, a wheelset long
    r_extent, z_extent = np.ptp(basis.nodes[:, 0]), np.ptp(basis.nodes[:, 1])
    width = 1.25 if r_extent >= z_extent else 2.5
    height = float(np.clip(width * r_extent / z_extent + 0.5, 0.9, 1.5))
    fig, axes = _figure(
        n_rows, len(cols), size=(width * len(cols) + 0.6, height * n_rows + 0.6), squeeze=False
    )
    for ax in axes.ravel():
        ax.set_axis_off()
    tri = basis.triangles[:, :3]
    for (r, n), i in layout.items():
        ax = axes[r, cols.index(n)]
        U = basis.shapes[i]
        peak = np.abs(U).max() or 1.0
        z, rr = deformed_section(basis, i, scale)
        # the undeformed mesh
        ax.triplot(basis.nodes[:, 1], basis.nodes[:, 0], tri, color="0.85", lw=0.2, rasterized=True)
        ax.tripcolor(
            z,
            rr,
            tri,
            np.abs(U[:, 1]) / peak,
            cmap="viridis",
            vmin=0,
            vmax=1,
            shading="gouraud",
            rasterized=True,
        )
        ax.set_aspect("equal")
        ax.set_title(f"{basis.label[i]}\n{basis.f_hz[i]:.0f} Hz", fontsize=6)
    for c, n in enumerate(cols):
        axes[0, c].text(
            0.5, 1.45, f"n = {n}", transform=axes[0, c].transAxes, ha="center", fontsize=8
        )
    fig.suptitle(title, fontsize=9)
    return fig
