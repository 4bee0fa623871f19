"""Ritz-reduced waveguide: one small dense eigen solution per frequency gives every wave.

The basis holds full-model waves at a few sample frequencies, section modes and the static
responses of the loads over a range of wavenumbers; its axial and in-plane columns are kept
apart, so that the reduced model keeps the kappa^2 form of :mod:`femodal.rail.operators`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Sequence

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from .operators import WaveguideOperators
from .waves import WaveSet, _least_decaying_first, free_waves, unit_loads, waves_from_pencil

__all__ = [
    "ReducedWaveguide",
    "reduce_waveguide",
    "enrich_waveguide",
    "all_waves",
    "NEAR_FIELD_KAPPAS",
    "POINT_FORCE_KAPPAS",
]


@dataclass(frozen=True, kw_only=True)
class ReducedWaveguide:
    """A Ritz-reduced waveguide: operators V^T K V on a basis V of section modes, wave shapes and
    static load responses, whose every wave (near field included) comes from one small dense
    eigen solution per frequency.

    The first ``n_axial`` columns of V act on the axial unknowns only, the others on the in-plane
    ones, so that the reduced model keeps the lambda = kappa^2 form (module docstring).

    Attributes
    ----------
    V
        Basis, shape (n_dofs, m), real, orthonormal columns.
    n_axial
        Number of axial columns of V.
    K0, K1, K2, M
        Reduced dense matrices, shape (m, m).
    """

    V: np.ndarray
    n_axial: int
    K0: np.ndarray
    K1: np.ndarray
    K2: np.ndarray
    M: np.ndarray

    @property
    def axial_rows(self) -> np.ndarray:
        """True for the reduced coordinates that are axial, shape (m,)."""
        return np.arange(self.V.shape[1]) < self.n_axial

    @cached_property
    def pencil_blocks(self) -> tuple[np.ndarray, np.ndarray]:
        """G0 = B^-1 (K0 + K1_pa) and GM = B^-1 M: the eigenvalues of w^2 GM - G0 are lambda =
        kappa^2."""
        a = self.axial_rows
        B = self.K2 + np.where(a[:, None] & ~a[None, :], self.K1, 0.0)
        lower = np.where(~a[:, None] & a[None, :], self.K1, 0.0)
        lu = la.lu_factor(B)
        return la.lu_solve(lu, self.K0 + lower), la.lu_solve(lu, self.M)


NEAR_FIELD_KAPPAS = (0.0, 30.0, 100.0, 300.0, 1e3, 1e4, 1e5)
"""Wavenumbers (rad/m) of the static load responses in the reduced basis, for loads spread over a
contact patch (the rail job's): up to 1e5 rad/m, so that the near field (decaying over an element
or two) is represented. Point receptances within 0.1 % of the full model
(tests/test_rail_reduction.py)."""

POINT_FORCE_KAPPAS = (0.0,) + tuple(np.geomspace(1.0, 1e5, 12))
"""The denser set a nodal point force needs (its near field is sharper): 0.5 % up to 5 kHz."""


def _orthonormal(Y: np.ndarray, rtol: float) -> np.ndarray:
    """Orthonormal basis of the columns of Y (each scaled to unit norm first), singular values
    below ``rtol`` times the largest dropped."""
    norms = np.linalg.norm(Y, axis=0)
    Y = Y[:, norms > 0] / norms[norms > 0]
    if Y.shape[1] == 0:
        return Y
    Q, sigma, _ = np.linalg.svd(Y, full_matrices=False)
    return Q[:, sigma > rtol * sigma[0]]


def _extend(V: np.ndarray, Y: np.ndarray, rtol: float, rows: np.ndarray) -> np.ndarray:
    """V with what the columns of Y add to its span, both supported on ``rows`` only (columns of
    which less than ``rtol`` of their norm is new are dropped; projected out twice, so the result
    stays orthonormal)."""
    Y = np.where(rows[:, None], Y, 0.0)
    norms = np.linalg.norm(Y, axis=0)
    for _ in range(2):
        Y = Y - V @ (V.T @ Y)
    keep = np.linalg.norm(Y, axis=0) > rtol * np.maximum(norms, 1e-300)
    Q = _orthonormal(Y[:, keep], rtol)
    Q[~rows] = 0.0  # the SVD leaves round-off where Y is zero
    for _ in range(2):
        Q = Q - V @ (V.T @ Q)
    return np.hstack([V, np.linalg.qr(Q)[0]]) if Q.shape[1] else V


def _split_basis(
    ops: WaveguideOperators, leading: np.ndarray, rest: np.ndarray, rtol: float, leading_rtol: float
) -> tuple[np.ndarray, np.ndarray]:
    """Axial and in-plane bases: ``leading`` columns compressed to ``leading_rtol``, then what
    ``rest`` adds to them, compressed to ``rtol``."""
    empty = np.zeros((ops.n_dofs, 0))
    blocks = [
        _extend(_extend(empty, leading, leading_rtol, rows), rest, rtol, rows)
        for rows in (ops.axial_mask, ~ops.axial_mask)
    ]
    return blocks[0], blocks[1]


def _reduced(ops: WaveguideOperators, Va: np.ndarray, Vp: np.ndarray) -> ReducedWaveguide:
    V = np.hstack([Va, Vp])
    red = lambda A: V.T @ (A @ V)
    return ReducedWaveguide(
        V=V, n_axial=Va.shape[1], K0=red(ops.K0), K1=red(ops.K1), K2=red(ops.K2), M=red(ops.M)
    )


def _wave_columns(waves: Sequence[WaveSet]) -> np.ndarray:
    return np.hstack([np.hstack([ws.shapes.real, ws.shapes.imag]) for ws in waves])


def reduce_waveguide(
    ops: WaveguideOperators,
    loads,
    sample_hz: Sequence[float],
    n_waves: int = 16,
    n_modes: int = 10,
    kappas: Sequence[float] = NEAR_FIELD_KAPPAS,
    rtol: float = 1e-6,
    wave_rtol: float = 1e-4,
) -> ReducedWaveguide:
    """Reduced model on the shapes (real and imaginary parts) of the ``n_waves`` full-model waves
    (:func:`free_waves`) at each of the frequencies ``sample_hz`` (Hz), ``n_modes`` section modes
    (kappa = 0) and the static responses to the loads ``loads`` (a load matrix (n_dofs, k) or
    free-DOF indices) at the wavenumbers ``kappas`` (rad/m).

    A sample every 1.5 kHz or so keeps the reduced dispersion within about 1e-6 of the full model's
    between them; the static responses carry the near field of the loads, so that the point
    receptance from all reduced waves agrees with the full model
    (tests/test_rail_reduction.py states how well).

    Parameters
    ----------
    ops : WaveguideOperators
        The full model's operators (SI).
    loads : numpy.ndarray or sequence of int
        Load matrix (n_dofs, k), N, or free-DOF indices.
    sample_hz : sequence of float
        Frequencies of the wave samples, Hz.
    n_waves : int
        Waves per sample.
    n_modes : int
        Section modes at kappa = 0.
    kappas : sequence of float
        Wavenumbers of the static responses, rad/m.
    rtol : float
        Relative tolerance of the basis's orthogonalisation (dimensionless).
    wave_rtol : float
        The same for the wave shapes (dimensionless).

    Returns
    -------
    ReducedWaveguide
        The reduced operators and their basis V (n_dofs, n_red).
    """
    waves = [free_waves(ops, f, n_waves) for f in sample_hz]
    K0r, K1r, K2r = ops.K0.real, ops.K1.real, ops.K2.real
    diag = ops.M.diagonal()
    M_reg = (ops.M + sp.diags(np.where(diag == 0, 1e-6 * diag.max(), 0.0))).tocsc()
    # a fixed starting vector: ARPACK's random one made the rail's results differ between runs
    _, modes = sla.eigsh(
        K0r.tocsc(),
        k=min(n_modes, ops.n_dofs - 2),
        M=M_reg,
        sigma=-1.0,
        which="LM",
        v0=np.ones(ops.n_dofs),
    )
    E = np.asarray(loads, dtype=float)
    E = unit_loads(ops, E.astype(int)) if E.ndim == 1 else E
    shift = (2 * np.pi) ** 2 * M_reg  # keeps K(0) regular for free rails
    statics = [
        sla.spsolve((K0r + k * K1r + k * k * K2r + shift).tocsc(), E).reshape(ops.n_dofs, -1)
        for k in kappas
    ]
    leading = _wave_columns(waves) if waves else np.zeros((ops.n_dofs, 0))
    Va, Vp = _split_basis(ops, leading, np.hstack([modes] + statics), rtol, wave_rtol)
    return _reduced(ops, Va, Vp)


def enrich_waveguide(
    ops: WaveguideOperators,
    red: ReducedWaveguide,
    f_hz: float,
    n_waves: int = 16,
    rtol: float = 1e-6,
) -> ReducedWaveguide:
    """``red`` with the shapes of the ``n_waves`` full-model waves at ``f_hz`` (Hz) added (what they
    add to its basis, to ``rtol``).

    Parameters
    ----------
    ops : WaveguideOperators
        The full model's operators (SI).
    red : ReducedWaveguide
        The reduced model.
    f_hz : float
        Frequency of the added waves, Hz.
    n_waves : int
        Waves added.
    rtol : float
        Relative tolerance of what counts as new (dimensionless).

    Returns
    -------
    ReducedWaveguide
        The enriched model.
    """
    a, shapes = red.n_axial, _wave_columns([free_waves(ops, f_hz, n_waves)])
    return _reduced(
        ops,
        _extend(red.V[:, :a], shapes, rtol, ops.axial_mask),
        _extend(red.V[:, a:], shapes, rtol, ~ops.axial_mask),
    )


def all_waves(red: ReducedWaveguide, f_hz: float, expand: bool = True) -> WaveSet:
    """Every positive-going wave of the reduced model at ``f_hz`` (Hz), shapes on the full free DOFs
    (``expand=False``: in the reduced coordinates, for loads projected with ``red.V.T``).

    Parameters
    ----------
    red : ReducedWaveguide
        The reduced model.
    f_hz : float
        Frequency, Hz.
    expand : bool
        Shapes on the full free DOFs (True) or in the reduced coordinates.

    Returns
    -------
    WaveSet
        Wavenumbers (rad/m) and residue-normalised shapes.
    """
    G0, GM = red.pencil_blocks
    # numpy's eig, not scipy's: the same LAPACK driver (zgeev), but it lets go of the GIL, so
    # that frequencies solved on threads run side by side
    lam, W = np.linalg.eig((2 * np.pi * f_hz) ** 2 * GM - G0)
    kappa, U = waves_from_pencil(lam, W, red.axial_rows, red.K1, red.K2, red.M)
    order = _least_decaying_first(kappa)
    return WaveSet(
        f_hz=float(f_hz), kappa=kappa[order], shapes=red.V @ U[:, order] if expand else U[:, order]
    )
