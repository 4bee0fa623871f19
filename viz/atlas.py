"""The mode atlas: the deformed section of every mode below a frequency, one panel each; columns
are the nodal-diameter number n, rows the family and the number of nodal circles m ((n,0),
(n,1), ... then (n,r), (n,c), then layer and other modes), each panel labelled with its label and
frequency. The section's (r, z) shape is drawn with the in-plane amplitudes (U_z, U_r) added, the
circumferential amplitude as colour, so that axial, radial and circumferential modes read apart."""

from __future__ import annotations

import numpy as np

from femodal.basis.modal import ModalBasis

from .plots import _figure

__all__ = ["mode_atlas_figure", "atlas_layout", "deformed_section"]


def _row_key(basis: ModalBasis, i: int) -> tuple:
    family, m = basis.family[i], int(basis.m[i])
    order = {"axial": 0, "radial": 1, "circumferential": 2, "centre": 3, "layer": 4}.get(family, 5)
    return (order, m if family == "axial" else 0, "#" in basis.label[i])


def atlas_layout(basis: ModalBasis, f_max_hz: float | None = None) -> dict[tuple[int, int], int]:
    """Panel position (row, column) of each mode shown: column n, row by family and m (a repeated
    label gets its own row below the first); rigid modes are left out.

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz, kg^-1/2).
    f_max_hz : float, optional
        Modes below this frequency, Hz.

    Returns
    -------
    dict
        (row, column) -> mode index (no units).
    """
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
    displacement ``scale`` times the section's size (m).

    Parameters
    ----------
    basis : ModalBasis
        The basis (m, Hz, kg^-1/2).
    i : int
        The mode.
    scale : float
        Largest displacement as a share of the size, dimensionless.

    Returns
    -------
    tuple of numpy.ndarray
        (z, r), m.
    """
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
    from matplotlib.tri import Triangulation  # lazy: matplotlib loads with a figure

    layout = atlas_layout(basis, f_max_hz)
    n_rows = 1 + max(r for r, _ in layout)
    cols = sorted({c for _, c in layout})
    # panels fit the section, at most 2.5 in wide and 1.6 in tall (a wheel is tall, a wheelset
    # long), with room above each for its label
    r_extent, z_extent = np.ptp(basis.nodes[:, 0]), np.ptp(basis.nodes[:, 1])
    cell_z = z_extent * (1.0 + 2 * scale) * 1.15
    first = min(2.5 / cell_z, 1.5 / (1.2 * r_extent))  # inches per metre
    cell_r = r_extent * (1.0 + 2 * scale) + 0.3 / first
    inch = min(2.5 / cell_z, 1.6 / cell_r)
    fig, ax = _figure(size=(inch * cell_z * len(cols) + 0.4, inch * cell_r * (n_rows + 0.3) + 0.4))
    ax.set_axis_off()
    # every panel in one axes, each section shifted to its cell: two draw calls in all (the
    # undeformed meshes, the deformed ones), not two per panel
    tri, n_nodes = basis.triangles[:, :3], len(basis.nodes)
    z0, r0 = (
        basis.nodes[:, 1] - basis.nodes[:, 1].min(),
        basis.nodes[:, 0] - basis.nodes[:, 0].min(),
    )
    plain, moved, colour, cells = [], [], [], []
    for k, ((row, n), i) in enumerate(sorted(layout.items())):
        dz, dr = cols.index(n) * cell_z, -row * cell_r
        z, rr = deformed_section(basis, i, scale)
        z, rr = z - basis.nodes[:, 1].min(), rr - basis.nodes[:, 0].min()
        plain.append((z0 + dz, r0 + dr))
        moved.append((z + dz, rr + dr))
        U = basis.shapes[i]
        colour.append(np.abs(U[:, 1]) / (np.abs(U).max() or 1.0))
        cells.append(tri + k * n_nodes)
        ax.text(
            dz + 0.5 * z_extent,
            dr + r_extent * (1 + scale),
            f"{basis.label[i]}\n{basis.f_hz[i]:.0f} Hz",
            ha="center",
            va="bottom",
            fontsize=6,
        )
    triangles = np.concatenate(cells)
    _draw_outlines(ax, tri, plain)
    mesh = Triangulation(
        np.concatenate([p[0] for p in moved]), np.concatenate([p[1] for p in moved]), triangles
    )
    ax.tripcolor(
        mesh,
        np.concatenate(colour),
        cmap="viridis",
        vmin=0,
        vmax=1,
        shading="gouraud",
        rasterized=True,
    )
    _frame(ax, cols, n_rows, cell_z, cell_r, r_extent, z_extent, scale, title)
    return fig


def _draw_outlines(ax, tri: np.ndarray, plain: list) -> None:
    """The undeformed sections (m) as their outlines, all in one line parted by NaN."""
    # the undeformed sections as their outlines (the edges of one triangle only): a reference
    # shape in a few segments, not every mesh edge of every panel
    edges = np.sort(np.concatenate([tri[:, [0, 1]], tri[:, [1, 2]], tri[:, [2, 0]]]), axis=1)
    unique, count = np.unique(edges, axis=0, return_counts=True)
    rim = unique[count == 1]
    # all of them one line, its segments parted by NaN: one path to draw, not one per segment
    gap = np.full((len(rim), 1), np.nan)
    z_line = np.concatenate([np.hstack([z[rim], gap]).ravel() for z, _ in plain])
    r_line = np.concatenate([np.hstack([r[rim], gap]).ravel() for _, r in plain])
    ax.plot(z_line, r_line, color="0.75", linewidth=0.3, rasterized=True)


def _frame(ax, cols, n_rows, cell_z, cell_r, r_extent, z_extent, scale, title) -> None:
    """The column headers (n = ...), the limits (m) and the title."""
    label_room = cell_r - r_extent * (1.0 + 2 * scale)
    header = r_extent * (1.0 + scale) + label_room
    for c, n in enumerate(cols):
        ax.text(
            c * cell_z + 0.5 * z_extent,
            header,
            f"n = {n}",
            ha="center",
            fontsize=8,
        )
    ax.set_aspect("equal")
    ax.set_xlim(-0.05 * cell_z, len(cols) * cell_z)
    ax.set_ylim(-(n_rows - 1) * cell_r - scale * r_extent, header + 0.6 * label_room)
    ax.set_title(title, fontsize=9)
