"""Shape similarity (MAC) and one-to-one assignment: the one place modes, waves and eigenloci
are paired.

MAC(a, b) = |a^H W b|^2 / ((a^H W a)(b^H W b)) with an optional weight W (a mass matrix); columns
are shapes. :func:`assign` pairs the columns of two sets by the assignment that maximises the total
score (scipy's Hungarian solver) and keeps the pairs at or above a threshold.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import linear_sum_assignment

__all__ = ["mac_matrix", "mac", "assign"]


def mac_matrix(A: np.ndarray, B: np.ndarray, weight=None) -> np.ndarray:
    """MAC between every column of ``A`` (n, n_a) and of ``B`` (n, n_b), shape (n_a, n_b).

    ``weight`` is an (n, n) matrix (dense or sparse), e.g. a mass matrix; None is the identity.
    Rows where either set has a non-finite entry are left out (shapes sampled off a mesh).

    Parameters
    ----------
    A, B : numpy.ndarray
        Shapes as columns (n, n_a) and (n, n_b), any unit (the MAC is dimensionless).
    weight : numpy.ndarray or scipy.sparse matrix, optional
        The weight (n, n), e.g. a mass matrix in kg.

    Returns
    -------
    numpy.ndarray
        MAC (n_a, n_b), dimensionless, in [0, 1].
    """
    A, B = np.asarray(A), np.asarray(B)
    if A.ndim == 1:
        A = A[:, None]
    if B.ndim == 1:
        B = B[:, None]
    if weight is None:
        ok = np.isfinite(A).all(axis=1) & np.isfinite(B).all(axis=1)
        A, B = A[ok], B[ok]
        WA, WB = A, B
    else:
        WA, WB = weight @ A, weight @ B
    cross = np.abs(A.conj().T @ WB) ** 2
    return cross / np.outer(
        np.einsum("ij,ij->j", A.conj(), WA).real, np.einsum("ij,ij->j", B.conj(), WB).real
    )


def mac(a: np.ndarray, b: np.ndarray) -> float:
    """MAC of two shapes (flattened).

    Parameters
    ----------
    a, b : numpy.ndarray
        The two shapes, same size, any unit.

    Returns
    -------
    float
        The MAC, dimensionless, in [0, 1].
    """
    return float(mac_matrix(np.ravel(a), np.ravel(b))[0, 0])


def assign(score: np.ndarray, min_score: float = -np.inf) -> list[tuple[int, int]]:
    """Pairs (row, column) of the one-to-one assignment maximising the summed ``score``
    (shape (n_rows, n_cols)); pairs scoring below ``min_score`` are dropped. Sorted by row.

    Parameters
    ----------
    score : numpy.ndarray
        Scores (n_rows, n_cols), e.g. a MAC matrix (dimensionless).
    min_score : float
        Pairs scoring below this are dropped.

    Returns
    -------
    list of tuple of int
        (row, column) pairs, sorted by row (no units).
    """
    score = np.asarray(score, dtype=float)
    if score.size == 0:
        return []
    rows, cols = linear_sum_assignment(-score)
    return [(int(r), int(c)) for r, c in zip(rows, cols) if score[r, c] >= min_score]
