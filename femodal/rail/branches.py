"""Waves followed across frequency (dispersion branches), by mass-weighted MAC and assignment."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import scipy.sparse as sp

from ..modes.tracking import assign, mac_matrix
from .operators import WaveguideOperators
from .waves import WaveSet, decay_rate_db_per_m

__all__ = ["Branch", "track_branches"]


@dataclass(frozen=True, kw_only=True)
class Branch:
    """One wave followed across frequency.

    Attributes
    ----------
    label
        Wave type from its section shape (see :func:`femodal.rail.labels.label_shapes`).
    f_hz, kappa
        Frequencies (Hz) and complex wavenumbers (rad/m) along the branch, shape (n_points,).
    """

    label: str
    f_hz: np.ndarray
    kappa: np.ndarray

    @property
    def decay_db_per_m(self) -> np.ndarray:
        """Decay rate of the branch at each frequency, dB/m."""
        return decay_rate_db_per_m(self.kappa)


def track_branches(
    ops: WaveguideOperators,
    wavesets: Sequence[WaveSet],
    labels_of,
    max_decay_db_per_m: float = 30.0,
    min_mac: float = 0.5,
) -> list[Branch]:
    """Follow the near-propagating waves across frequency by eigenvector similarity (MAC).

    Waves whose decay is below ``max_decay_db_per_m`` are matched to the branches of the previous
    frequency by a linear assignment on 1 - MAC (so crossing branches keep their identity);
    an unmatched wave starts a branch, a branch without a match ends. ``labels_of(shapes)``
    labels each branch from its section shape where it first propagates (|Im kappa| < |Re kappa| /
    2:
    just above its cut-on, not where it is still an evanescent near field, nor far above, where
    wave types mix), or where it decays least if it never does.

    Parameters
    ----------
    ops : WaveguideOperators
        The full model's operators (SI).
    wavesets : sequence of WaveSet
        The waves at each frequency of the sweep (kappa in rad/m).
    labels_of : callable
        ``labels_of(shapes)`` -> a label per shape column.
    max_decay_db_per_m : float
        Waves decaying faster are not followed, dB/m.
    min_mac : float
        Least MAC that continues a branch (dimensionless).

    Returns
    -------
    list of Branch
        The branches, each with its frequencies (Hz), wavenumbers (rad/m) and label.
    """
    M = ops.M + 1e-12 * sp.identity(ops.n_dofs)
    open_branches: list[dict] = []
    finished: list[dict] = []
    for ws in wavesets:
        near = np.nonzero(decay_rate_db_per_m(ws.kappa) <= max_decay_db_per_m)[0]
        shapes = ws.shapes[:, near]
        decay = decay_rate_db_per_m(ws.kappa[near])
        # a propagating wave outranks any evanescent one; among evanescent ones the least decaying
        rank = np.where(
            np.abs(ws.kappa[near].imag) < 0.5 * np.abs(ws.kappa[near].real), -np.inf, decay
        )
        matched = set()
        keep = []
        if open_branches and len(near):
            last = np.column_stack([b["shape"] for b in open_branches])
            for r, c in assign(mac_matrix(last, shapes, M), min_mac):
                b = open_branches[r]
                b["f"].append(ws.f_hz)
                b["k"].append(ws.kappa[near[c]])
                b["shape"] = shapes[:, c]
                if rank[c] < b["rank"]:
                    b["rank"], b["label_shape"] = rank[c], shapes[:, c]
                matched.add(c)
                keep.append(r)
        finished += [b for i, b in enumerate(open_branches) if i not in keep]
        open_branches = [open_branches[i] for i in sorted(keep)]
        for c in range(len(near)):
            if c not in matched:
                open_branches.append(
                    {
                        "f": [ws.f_hz],
                        "k": [ws.kappa[near[c]]],
                        "shape": shapes[:, c],
                        "rank": rank[c],
                        "label_shape": shapes[:, c],
                    }
                )
    finished += open_branches
    finished = [b for b in finished if len(b["f"]) >= 2]
    finished.sort(key=lambda b: b["f"][0])
    labels = labels_of(np.column_stack([b["label_shape"] for b in finished])) if finished else []
    return [
        Branch(label=l, f_hz=np.array(b["f"]), kappa=np.array(b["k"]))
        for b, l in zip(finished, labels)
    ]
