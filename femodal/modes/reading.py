"""The reading of a solved wheel: one pass over every harmonic's modes, after the solve, that
classifies each from its measurements, settles each harmonic's family ladder in n order (with
continuity to the harmonic below) and follows the families down from n + 1 (SI units;
docs/guide/labels.md). It reads plain data (frequencies, shapes, measurements) and calls no solver.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np
import scipy.sparse as sp

from .classify import FamilyRule, classify_mode
from .ladder import fill_ladder, follow_families_down
from .tracking import mac_matrix

__all__ = ["read_modes"]


def read_modes(
    harmonics: Sequence,
    mass: sp.spmatrix,
    *,
    rule: FamilyRule = "energy",
    soft: tuple[str, ...] = (),
    centre: tuple[str, ...] = (),
) -> list:
    """Classify and label every mode of a solved section, in one pass after its solve.

    Parameters
    ----------
    harmonics : sequence of HarmonicModes
        Harmonic n at index n, each with its modes (frequency in Hz, n, section shape in
        kg^-1/2 and :class:`~femodal.fe.measures.ModeMeasures`), as
        :func:`femodal.fe.harmonics.solve_harmonics` returns them.
    mass : scipy.sparse matrix
        The mass matrix (kg) with the dofs stacked component by component, as the shapes are:
        the weight of the continuity MAC.
    rule : {"energy", "contact"}
        The family rule (:func:`~femodal.modes.classify.family_rule_for`).
    soft, centre : tuple of str
        The soft-layer regions and the stiff regions that do not carry the contact point.

    Returns
    -------
    list of Mode
        Every mode in harmonic order, each with its ``cls`` (a
        :class:`~femodal.modes.classify.ModeClass`, dimensionless shares) filled in.
    """

    def read(m):
        cls = classify_mode(m.measures, m.n, m.f_hz, rule=rule, soft=soft, centre=centre)
        return m._replace(cls=cls)

    classified = [[read(m) for m in h.modes] for h in harmonics]
    return _follow_families(_settle_ladders(harmonics, classified, mass), mass)


def _shape_columns(rows: Sequence, n_dofs: int) -> np.ndarray:
    """The rows' shapes as columns (n_dofs, len(rows)), stacked component by component."""
    return np.array([row.shape.T.ravel() for row in rows]).reshape(len(rows), n_dofs).T


def _settle_ladders(harmonics: Sequence, classified: list[list], mass) -> list:
    """Each harmonic's family ladder settled in n order, with continuity (mass-weighted MAC) to
    the axial modes of the harmonic below."""
    rows: list = []
    previous: tuple[list[int], np.ndarray] = ([], np.zeros((mass.shape[0], 0)))
    for h, modes in zip(harmonics, classified):
        vectors = _shape_columns(modes, mass.shape[0])
        continuity = mac_matrix(vectors, previous[1], mass) if previous[0] and modes else None
        settled = fill_ladder(
            h.n, [m.f_hz for m in modes], [m.cls for m in modes], continuity, previous[0]
        )
        rows += [m._replace(cls=cls) for m, cls in zip(modes, settled)]
        axial = [j for j, cls in enumerate(settled) if cls.family == "axial"]
        previous = ([settled[j].m for j in axial], vectors[:, axial])
    return rows


def _follow_families(rows: list, mass) -> list:
    """:func:`follow_families_down` on the settled rows, with mass-weighted MAC of their shapes."""

    def mac_with_next(here, above):
        return mac_matrix(
            *(_shape_columns([rows[i] for i in ids], mass.shape[0]) for ids in (here, above)),
            mass,
        )

    classes = follow_families_down(
        [row.cls for row in rows],
        np.array([row.n for row in rows]),
        np.array([row.f_hz for row in rows]),
        mac_with_next,
    )
    return [row._replace(cls=cls) for row, cls in zip(rows, classes)]
