"""The eigenloci of an open loop over frequency and their crossings of the real axis (SI units: Hz;
the loop is dimensionless)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from femodal.modes.tracking import assign

from ..statespace import ModeId

__all__ = ["eigenloci", "Crossing", "crossings"]


def eigenloci(Q: np.ndarray) -> np.ndarray:
    """Eigenvalues of Q over frequency, each column one locus followed by eigenvector continuity
    (branches are not sorted by value, so they do not jump where they pass each other).

    Parameters
    ----------
    Q : numpy.ndarray
        The open loop (n_f, m, m), dimensionless.

    Returns
    -------
    numpy.ndarray
        (n_f, m) eigenvalues, dimensionless.
    """
    vals, vecs = np.linalg.eig(Q)
    vecs = vecs / np.linalg.norm(vecs, axis=1, keepdims=True)
    # |MAC| of each step's eigenvectors with the previous step's, all steps at once
    score = np.abs(np.einsum("fji,fjk->fik", vecs[:-1].conj(), vecs[1:]))
    best = score.argmax(axis=2)
    ranked = np.sort(best, axis=1)
    clear = np.all(ranked[:, 1:] != ranked[:, :-1], axis=1)  # every row has its own column
    m = vals.shape[1]
    perm = np.empty((len(Q), m), dtype=int)
    perm[0] = np.arange(m)
    for i in range(1, len(Q)):
        p = perm[i - 1]
        # where each locus wants its own column that is the optimal assignment; else solve it
        perm[i] = best[i - 1][p] if clear[i - 1] else [c for _, c in assign(score[i - 1][p])]
    out = np.take_along_axis(vals, perm, axis=1)
    return out


@dataclass(frozen=True)
class Crossing:
    """A real-axis crossing of an eigenlocus.

    Attributes
    ----------
    f_hz : float
        Frequency, Hz.
    loop_gain : float
        Re q at the crossing, dimensionless.
    locus : int
        The locus index.
    upward : bool
        Im q goes from negative to positive.
    responsible : tuple of ModeId
        The wheel modes whose removal removes it
        (:func:`~femodal.rom.squeal.nyquist.responsible_modes`).
    """

    f_hz: float
    loop_gain: float
    locus: int
    upward: bool
    responsible: tuple[ModeId, ...] = ()

    @property
    def unstable(self) -> bool:
        """Loop gain above one at zero phase (positive feedback)."""
        return self.loop_gain > 1.0


def crossings(loci: np.ndarray, f_hz: np.ndarray, floor: float = 1e-9) -> list[Crossing]:
    """All sign changes of Im q_k, linearly interpolated in frequency; loci smaller than ``floor``
    on both samples (the null eigenvalues of a rank-deficient loop, e.g. constant friction) are
    rounding noise and skipped.

    Parameters
    ----------
    loci : numpy.ndarray
        Eigenloci (n_f, m), dimensionless.
    f_hz : numpy.ndarray
        Frequencies, Hz.
    floor : float
        Loci below this are noise, dimensionless.

    Returns
    -------
    list of Crossing
        Every crossing (Hz).
    """
    out = []
    for k in range(loci.shape[1]):
        q = loci[:, k]
        im = q.imag
        big = np.maximum(np.abs(q[:-1]), np.abs(q[1:])) > floor
        idx = np.flatnonzero(big & ((im[:-1] == 0) | (np.sign(im[:-1]) * np.sign(im[1:]) < 0)))
        for i in idx:
            s = im[i] / (im[i] - im[i + 1]) if im[i] != im[i + 1] else 0.0
            out.append(
                Crossing(
                    f_hz=float(f_hz[i] + s * (f_hz[i + 1] - f_hz[i])),
                    loop_gain=float(q[i].real + s * (q[i + 1].real - q[i].real)),
                    locus=k,
                    upward=bool(im[i + 1] > im[i]),
                )
            )
    return sorted(out, key=lambda c: c.f_hz)
