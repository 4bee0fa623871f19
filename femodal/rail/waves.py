"""Free waves of a waveguide at one frequency, their residuals, decay rates and receptances.

The kappa^2 pencil of :mod:`femodal.rail.operators` is solved by shift-invert Arnoldi on the full
model; the positive-going wave of each +-kappa pair has Im kappa < 0 (undamped propagating waves
take the sign of positive group velocity).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from ..errors import ConvergenceError
from .operators import WaveguideOperators

__all__ = [
    "WaveSet",
    "waves_from_pencil",
    "nearest_waves",
    "free_waves",
    "wave_residuals",
    "decay_rate_db_per_m",
    "unit_loads",
    "axial_patterns",
    "point_receptance",
    "section_cut_ons",
]


@dataclass(frozen=True, kw_only=True)
class WaveSet:
    """The positive-going waves found at one frequency.

    Attributes
    ----------
    f_hz
        Frequency, Hz.
    kappa
        Complex wavenumbers, rad/m, shape (n_waves,), Im kappa <= 0, sorted by |Im kappa|.
    shapes
        Section shapes (U~_x, U_y, U_z) on the free DOFs, shape (n_dofs, n_waves), normalised
        so that U^T (K1 + 2 kappa K2) U = 1 (the residue normalisation).
    """

    f_hz: float
    kappa: np.ndarray
    shapes: np.ndarray


def waves_from_pencil(
    lam: np.ndarray, W: np.ndarray, axial: np.ndarray, K1, K2, M
) -> tuple[np.ndarray, np.ndarray]:
    """Positive-going waves from eigenpairs (lambda, w) of the lambda = kappa^2 problem.

    kappa = +-sqrt(lambda) with Im kappa < 0; for an undamped propagating wave (real kappa) the sign
    that gives a positive group velocity U^T (2 kappa K2 + K1) U / (2 w U^T M U)
    (docs/theory/rail-waveguide.md#formulation). U~_a = w_a / kappa, U_p = w_p; shapes scaled so
    that U^T (K1 + 2 kappa K2) U = 1 (the residue
    normalisation). ``axial`` marks the rows of ``W`` that are axial. Returns kappa (k,) and shapes
    (n, k).

    Parameters
    ----------
    lam : numpy.ndarray
        Eigenvalues lambda = kappa^2, rad^2/m^2.
    W : numpy.ndarray
        Eigenvectors (n, k).
    axial : numpy.ndarray
        Which rows of W are axial.
    K1, K2, M : scipy.sparse matrix
        The operators (N/m per m, kg/m).

    Returns
    -------
    tuple of numpy.ndarray
        kappa (k,) in rad/m and residue-normalised shapes (n, k).
    """
    kappa = np.sqrt(lam.astype(complex))
    kappa = np.where(kappa.imag > 0, -kappa, kappa)
    U = np.array(W, dtype=complex)
    U[axial] /= kappa
    norm = np.einsum("ij,ij->j", U, K1 @ U + 2 * kappa * (K2 @ U))
    real = np.abs(kappa.imag) <= 1e-9 * np.abs(kappa)
    if np.any(real):  # the group velocity's sign: that of norm / U^T M U (U is real up to a phase)
        backward = real & (np.real(norm / np.einsum("ij,ij->j", U, M @ U)) < 0)
        kappa = np.where(backward, -kappa, kappa)
        U[np.ix_(axial, backward)] *= -1.0
        norm = np.where(backward, -norm, norm)
    return kappa, U / np.sqrt(norm)


def _least_decaying_first(kappa: np.ndarray) -> np.ndarray:
    """Order of the waves by |Im kappa| (ties broken by |kappa|)."""
    return np.argsort(np.abs(kappa.imag) + 1e-9 * np.abs(kappa))


def nearest_waves(waves: "WaveSet", n_waves: int) -> "WaveSet":
    """The ``n_waves`` least-decaying waves of a set (smallest |Im kappa|), in that order.

    Parameters
    ----------
    waves : WaveSet
        A set of waves (kappa in rad/m).
    n_waves : int
        Waves kept.

    Returns
    -------
    WaveSet
        The least-decaying ones.
    """
    order = _least_decaying_first(waves.kappa)[:n_waves]
    return WaveSet(f_hz=waves.f_hz, kappa=waves.kappa[order], shapes=waves.shapes[:, order])


def free_waves(ops: WaveguideOperators, f_hz: float, n_waves: int = 24) -> WaveSet:
    """The ``n_waves`` least-decaying of the ``n_waves + 4`` positive-going waves of smallest
    |kappa|
    at ``f_hz`` (Hz), from the full model.

    Parameters
    ----------
    ops : WaveguideOperators
        The full model (SI).
    f_hz : float
        Frequency, Hz.
    n_waves : int
        Waves returned.

    Returns
    -------
    WaveSet
        Wavenumbers (rad/m) and residue-normalised shapes.
    """
    A, B = ops.pencil(2 * np.pi * f_hz)
    lu = sla.splu(A)
    n = ops.n_dofs
    op = sla.LinearOperator((n, n), matvec=lambda v: lu.solve(B @ v), dtype=complex)
    try:  # eigenvalues of A^-1 B are -1 / lambda
        nu, W = sla.eigs(
            op, k=min(n_waves + 4, n - 2), which="LM", v0=np.ones(n, dtype=complex), tol=1e-10
        )
    except sla.ArpackNoConvergence as exc:
        raise ConvergenceError(
            f"free waves at {f_hz} Hz did not converge; try fewer waves."
        ) from exc
    kappa, shapes = waves_from_pencil(-1.0 / nu, W, ops.axial_mask, ops.K1, ops.K2, ops.M)
    return nearest_waves(WaveSet(f_hz=float(f_hz), kappa=kappa, shapes=shapes), n_waves)


def wave_residuals(ops: WaveguideOperators, waves: "WaveSet") -> np.ndarray:
    """Backward error of each wave in the full model, |K(kappa) U| / (|A0 U| + |kappa K1 U| +
    |kappa^2 K2 U|)
    with A0 = K0 - w^2 M (2-norms), shape (n_waves,). Shapes on the free DOFs.

    Parameters
    ----------
    ops : WaveguideOperators
        The full model (SI).
    waves : WaveSet
        The waves (kappa in rad/m).

    Returns
    -------
    numpy.ndarray
        Backward errors, dimensionless.
    """
    U, k = waves.shapes, waves.kappa
    A0U = ops.K0 @ U - (2 * np.pi * waves.f_hz) ** 2 * (ops.M @ U)
    K1U, K2U = k * (ops.K1 @ U), k**2 * (ops.K2 @ U)
    scale = np.linalg.norm(A0U, axis=0) + np.linalg.norm(K1U, axis=0) + np.linalg.norm(K2U, axis=0)
    return np.linalg.norm(A0U + K1U + K2U, axis=0) / scale


def decay_rate_db_per_m(kappa) -> np.ndarray:
    """Decay rate 20 log10(e) |Im kappa| in dB/m (docs/theory/track.md#beam-models).

    Parameters
    ----------
    kappa : array_like
        Wavenumbers, rad/m (complex).

    Returns
    -------
    numpy.ndarray
        Decay rates, dB/m.
    """
    return 20 * np.log10(np.e) * np.abs(np.imag(kappa))


def unit_loads(ops: WaveguideOperators, dofs: Sequence[int]) -> np.ndarray:
    """Load matrix (n_dofs, len(dofs)) of unit forces at free-DOF indices ``dofs``.

    Parameters
    ----------
    ops : WaveguideOperators
        The operators.
    dofs : sequence of int
        Free-DOF indices.

    Returns
    -------
    numpy.ndarray
        (n_dofs, len(dofs)), N.
    """
    L = np.zeros((ops.n_dofs, len(dofs)))
    L[np.asarray(dofs), np.arange(len(dofs))] = 1.0
    return L


def axial_patterns(ops: WaveguideOperators, loads: np.ndarray) -> np.ndarray:
    """True for each load column that acts on axial DOFs only.

    Parameters
    ----------
    ops : WaveguideOperators
        The operators.
    loads : numpy.ndarray
        Load matrix (n_dofs, k), N.

    Returns
    -------
    numpy.ndarray
        (k,) bool (no units).
    """
    return np.array([np.all(ops.axial_mask[np.nonzero(col)[0]]) for col in np.asarray(loads).T])


def point_receptance(
    ops: WaveguideOperators, waves: WaveSet, loads, x_m: float = 0.0, axial=None
) -> np.ndarray:
    """Receptance matrix between load patterns by wave superposition, m/N.

    ``loads`` is a load matrix (n_dofs, k) (columns: unit load patterns, e.g. a traction over a
    contact patch; the response is the same pattern's weighted displacement, so reciprocity holds)
    or a sequence of free-DOF indices (unit nodal forces). alpha = -i (L^T U) diag(exp(-i kappa
    |x|))
    (U^T L) for x > 0 (shapes residue-normalised, docs/theory/rail-waveguide.md#formulation). The
    negative-going waves are
    mirror images (kappa -> -kappa, U~_x -> -U~_x), so alpha(-x) = P alpha(x) P with P flipping
    axial
    patterns; at x = 0 the mean of both sides is returned (axial-transverse cross terms jump there).
    ``axial`` (one bool per load column) says which patterns are axial; it is found from the loads'
    DOFs when not given (give it for loads projected on a reduced basis with reduced wave shapes).

    Parameters
    ----------
    ops : WaveguideOperators
        The operators.
    waves : WaveSet
        The positive-going waves (rad/m).
    loads : numpy.ndarray or sequence of int
        Load matrix (n_dofs, k), N, or free-DOF indices.
    x_m : float
        Distance along the rail, m.
    axial : numpy.ndarray, optional
        Which load columns are axial.

    Returns
    -------
    numpy.ndarray
        (k, k) receptance, m/N.
    """
    L = np.asarray(loads)
    if L.ndim == 1:
        L = unit_loads(ops, L)
    projected = L.T @ waves.shapes
    phase = np.exp(-1j * waves.kappa * abs(x_m))
    alpha = -1j * (projected * phase) @ projected.T
    if axial is None:
        axial = axial_patterns(ops, L)
    p = np.where(axial, -1.0, 1.0)
    mirrored = p[:, None] * alpha * p[None, :]
    if x_m > 0:
        return alpha
    if x_m < 0:
        return mirrored
    return 0.5 * (alpha + mirrored)


def section_cut_ons(ops: WaveguideOperators, f_max_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Cut-on frequencies (Hz) of the waves, the roots of det(K0 - w^2 M) = 0 (kappa = 0), below
    f_max_hz.

    Losses are left out (real part of K0). Returns frequencies (n,) and section shapes (n_dofs, n).

    Parameters
    ----------
    ops : WaveguideOperators
        The operators (SI).
    f_max_hz : float
        Highest cut-on looked for, Hz.

    Returns
    -------
    tuple of numpy.ndarray
        Frequencies (n,) in Hz and section shapes (n_dofs, n).
    """
    K0 = ops.K0.real.tocsc()
    M = ops.M.tocsc()
    massless = np.asarray(abs(M).sum(axis=1)).ravel() == 0
    if np.any(massless):  # condense massless (pad) DOFs statically
        keep, drop = np.nonzero(~massless)[0], np.nonzero(massless)[0]
        Kdd = sla.splu(K0[drop][:, drop].tocsc())
        Kkd = K0[keep][:, drop]
        S = (K0[keep][:, keep] - Kkd @ sp.csc_matrix(Kdd.solve(Kkd.T.toarray()))).tocsc()
        Mk = M[keep][:, keep]
    else:
        keep, S, Mk = np.arange(ops.n_dofs), K0, M
    k = 12
    while True:
        vals, vecs = sla.eigsh(
            S, k=min(k, S.shape[0] - 2), M=Mk, sigma=-1.0, which="LM", v0=np.ones(S.shape[0])
        )
        f = np.sqrt(np.clip(vals, 0, None)) / (2 * np.pi)
        if f.max() > f_max_hz or k >= S.shape[0] - 2:
            break
        k *= 2
    order = np.argsort(f)
    f, vecs = f[order], vecs[:, order]
    full = np.zeros((ops.n_dofs, len(f)))
    full[keep] = vecs
    sel = f <= f_max_hz
    return f[sel], full[:, sel]
