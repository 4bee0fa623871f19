"""Experimental (EMA) modes on an FE basis: read a UFF 55 or CSV file, pair the measured modes
with the basis's by MAC and frequency, and give the basis the measured frequencies and damping of
the paired modes (docs/guide/export.md)."""

from __future__ import annotations

import csv
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Sequence

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.errors import FileFormatError, InputError
from femodal.modes.tracking import assign

from .uff import fe_member_shapes, uff_points

__all__ = [
    "MeasuredModes",
    "read_uff_modes",
    "read_modes_csv",
    "ModePair",
    "pair_modes",
    "calibrate_basis",
    "calibrate_with_file",
]


@dataclass(frozen=True)
class MeasuredModes:
    """Experimental modes.

    Attributes
    ----------
    f_hz : numpy.ndarray
        Frequencies, Hz.
    damping_ratio : numpy.ndarray
        Viscous damping ratios, dimensionless.
    labels : tuple of str
        Optional labels, e.g. ``"(2,0)"``.
    shapes : numpy.ndarray or None
        Shapes (n_modes, n_points, 3), m per unit modal coordinate (any scale).
    node_nums : numpy.ndarray or None
        The UFF node numbers of the points.
    """

    f_hz: np.ndarray
    damping_ratio: np.ndarray
    labels: tuple[str, ...] = ()
    shapes: np.ndarray | None = None
    node_nums: np.ndarray | None = None


def read_uff_modes(path: str | Path) -> MeasuredModes:
    """Normal modes (dataset 55, analysis type 2) from a universal file.

    Parameters
    ----------
    path : str or Path
        The universal file.

    Returns
    -------
    MeasuredModes
        Frequencies (Hz), damping ratios and shapes.
    """
    import pyuff  # lazy: pyuff (and its pandas) only when a universal file is read

    sets = [
        s
        for s in pyuff.UFF(str(path)).read_sets()
        if s.get("type") == 55 and s.get("analysis_type") == 2
    ]
    if not sets:
        raise FileFormatError(f"'{path}': no dataset 55 with normal modes (analysis type 2).")
    node_nums = np.asarray(sets[0]["node_nums"], dtype=int)
    shapes = np.stack(
        [np.column_stack([np.real(s["r1"]), np.real(s["r2"]), np.real(s["r3"])]) for s in sets]
    )
    f_hz, zeta = _checked(
        path,
        np.array([s["freq"] for s in sets], dtype=float),
        np.array([s.get("modal_damp_vis", 0.0) for s in sets], dtype=float),
    )
    return MeasuredModes(
        f_hz=f_hz,
        damping_ratio=zeta,
        labels=tuple(str(s.get("id1", "")) for s in sets),
        shapes=shapes,
        node_nums=node_nums,
    )


def read_modes_csv(path: str | Path) -> MeasuredModes:
    """Measured modes from a CSV with columns ``f_hz``, ``damping_ratio`` and optionally ``label``
    (e.g. ``(2,0)``); damping may instead be given in percent as ``damping_percent``.

    Parameters
    ----------
    path : str or Path
        The CSV file.

    Returns
    -------
    MeasuredModes
        Frequencies (Hz), damping ratios (dimensionless) and labels.
    """
    with open(path, newline="") as fh:
        reader = csv.DictReader(fh)
        rows = list(reader)
        header = reader.fieldnames or []
    if "f_hz" not in header:
        raise FileFormatError(
            f"'{path}': needs a header with f_hz and damping_ratio (or damping_percent)."
        )
    if not rows:
        raise FileFormatError(f"'{path}': has a header but no modes; add one row per mode.")
    if "damping_ratio" in rows[0]:
        zeta = [_cell(r, "damping_ratio", path, k) for k, r in enumerate(rows)]
    elif "damping_percent" in rows[0]:
        zeta = [_cell(r, "damping_percent", path, k) / 100 for k, r in enumerate(rows)]
    else:
        raise FileFormatError(f"'{path}': missing column damping_ratio (or damping_percent).")
    f_hz, zeta = _checked(
        path, np.array([_cell(r, "f_hz", path, k) for k, r in enumerate(rows)]), np.array(zeta)
    )
    return MeasuredModes(
        f_hz=f_hz,
        damping_ratio=zeta,
        labels=tuple(r.get("label", "") or "" for r in rows),
    )


MAX_MEASURED_DAMPING = 0.2
"""The largest viscous damping ratio a measured wheel mode may have (steel wheels: 1e-4 to 1e-2;
resilient and damped wheels a few per cent); above it the value is a unit slip."""


def _checked(path, f_hz: np.ndarray, zeta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The measured frequencies (Hz) and damping ratios, or a FileFormatError naming the row."""
    for k, (f, z) in enumerate(zip(f_hz, zeta)):
        if not (np.isfinite(f) and f > 0):
            raise FileFormatError(
                f"'{path}', mode {k + 1}: f_hz = {f} must be a positive frequency in Hz."
            )
        if not 0 < z <= MAX_MEASURED_DAMPING:
            raise FileFormatError(
                f"'{path}', mode {k + 1}: damping ratio {z} must be in (0, "
                f"{MAX_MEASURED_DAMPING}] (a ratio, not per cent: 0.001 is 0.1 %; "
                "damping_percent takes per cent)."
            )
    return f_hz, zeta


def _cell(row: dict, column: str, path, k: int) -> float:
    try:
        return float(row[column])
    except (TypeError, ValueError):
        raise FileFormatError(
            f"'{path}', row {k + 1}: {column} = {row[column]!r} is not a number."
        ) from None


@dataclass(frozen=True)
class ModePair:
    """An FE mode paired with a measured mode.

    Attributes
    ----------
    fe_mode : int
        The basis's mode index.
    measured : int
        The measured mode's index.
    mac : float
        Their MAC (1 without shapes), dimensionless.
    df : float
        Relative frequency difference, measured / FE - 1, dimensionless.
    """

    fe_mode: int
    measured: int
    mac: float
    df: float


def _subspace_mac(e: np.ndarray, members: np.ndarray) -> float:
    """MAC of a measured shape with the span of an FE pair's members (a measured n >= 1 mode is
    any combination of the degenerate pair)."""
    Q, _ = np.linalg.qr(members.reshape(len(members), -1).T)
    e = e.ravel()
    return float(np.sum((Q.T @ e) ** 2) / (e @ e))


def pair_modes(
    basis: ModalBasis,
    measured: MeasuredModes,
    *,
    n_theta: int = 16,
    max_section_points: int = 40,
    min_mac: float = 0.8,
    max_df: float = 0.15,
) -> list[ModePair]:
    """Pair measured modes with FE modes: by MAC on the common UFF points (subspace MAC for
    pairs) and frequency when shapes are given, by label or else frequency when not; a
    one-to-one assignment maximising MAC minus |df|. Pairs below ``min_mac`` or beyond
    ``max_df`` are dropped.

    Parameters
    ----------
    basis : ModalBasis
        The FE basis (Hz, kg^-1/2).
    measured : MeasuredModes
        The measured modes.
    n_theta : int
        Angles of the UFF grid.
    max_section_points : int
        Section points of the UFF grid.
    min_mac : float
        Least MAC kept, dimensionless.
    max_df : float
        Largest relative frequency difference kept, dimensionless.

    Returns
    -------
    list of ModePair
        The pairs.
    """
    fe_f = basis.f_hz
    n_fe, n_ex = basis.n_modes, len(measured.f_hz)
    df = measured.f_hz[None, :] / fe_f[:, None] - 1.0
    M = np.ones((n_fe, n_ex))
    if measured.shapes is not None:
        nodes, theta, pts = uff_points(basis, n_theta, max_section_points)
        if measured.node_nums is None or len(measured.node_nums) != len(pts):
            raise InputError(
                "measured shapes must be at the exported UFF nodes (same node numbers and count)."
            )
        members, shapes = fe_member_shapes(basis, nodes, theta)
        order = np.asarray(measured.node_nums) - 1
        for i in range(n_fe):
            group = shapes[[k for k, (j, _) in enumerate(members) if j == i]]
            for e in range(n_ex):
                M[i, e] = _subspace_mac(measured.shapes[e], group[:, order])
    elif any(measured.labels):
        M = np.array(
            [
                [1.0 if lab == basis.label[i] else 0.0 for lab in measured.labels]
                for i in range(n_fe)
            ]
        )
    pairs = [
        ModePair(i, e, float(M[i, e]), float(df[i, e]))
        for i, e in assign(M - np.abs(df))
        if M[i, e] >= min_mac and abs(df[i, e]) <= max_df
    ]
    return sorted(pairs, key=lambda p: p.fe_mode)


def calibrate_basis(
    basis: ModalBasis, measured: MeasuredModes, pairs: Sequence[ModePair]
) -> ModalBasis:
    """The basis with measured frequencies and damping on the paired modes and FE shapes
    everywhere (the practice of calibrated squeal studies), re-sorted by frequency.

    Parameters
    ----------
    basis : ModalBasis
        The FE basis (Hz).
    measured : MeasuredModes
        The measured modes (Hz, dimensionless damping).
    pairs : sequence of ModePair
        Their pairs.

    Returns
    -------
    ModalBasis
        The calibrated basis (Hz, kg^-1/2).
    """
    f = basis.f_hz.astype(float).copy()
    z = basis.damping_ratio.astype(float).copy()
    for p in pairs:
        f[p.fe_mode] = measured.f_hz[p.measured]
        z[p.fe_mode] = measured.damping_ratio[p.measured]
    return replace(basis, f_hz=f, damping_ratio=z).take(np.argsort(f, kind="stable"))


def calibrate_with_file(
    basis: ModalBasis, path: str | Path, where: str = "--ema"
) -> tuple[ModalBasis, list[dict]]:
    """The calibrated basis and one dict per pair (fe_mode, label, measured, mac, df); an
    InputError naming ``where`` if the file cannot be read or no measured mode pairs.

    Parameters
    ----------
    basis : ModalBasis
        The FE basis (Hz).
    path : str or Path
        A UFF or CSV file of measured modes.
    where : str
        The option or key that named the file, for the message.

    Returns
    -------
    tuple of (ModalBasis, list of dict)
        The calibrated basis and the pairs (MAC and df dimensionless).
    """
    path = Path(path)
    if not path.is_file():
        raise InputError(
            f"{where} '{path}': no such file; give a UFF (dataset 55) or a CSV of measured modes."
        )
    try:
        measured = read_modes_csv(path) if path.suffix.lower() == ".csv" else read_uff_modes(path)
    except FileFormatError as exc:
        raise InputError(f"{where}: {exc}") from exc
    pairs = pair_modes(basis, measured)
    if not pairs:
        raise InputError(
            f"{where} '{path}': none of its {len(measured.f_hz)} modes pairs with a mode of the "
            f"basis "
            "(MAC >= 0.8, |df| <= 15 %); are the shapes at the exported UFF nodes of "
            "this basis?"
        )
    report = [
        {
            "fe_mode": p.fe_mode,
            "label": basis.label[p.fe_mode],
            "measured": p.measured,
            "mac": p.mac,
            "df": p.df,
        }
        for p in pairs
    ]
    return calibrate_basis(basis, measured, pairs), report
