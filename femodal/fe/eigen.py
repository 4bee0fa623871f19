"""Eigen solution of each harmonic: all modes below a frequency limit.

Shift-invert Lanczos (ARPACK through scipy) about a shift just below zero, so that
rigid-body modes of free bodies are found too; the number of requested modes grows
until the highest one found lies above the limit, so no mode below it is missed.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable

import numpy as np
import qdldl
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from ..errors import ConvergenceError, InputError
from .assemble import HarmonicOperators

__all__ = ["HarmonicModes", "solve_harmonic", "RIGID_BODY_HZ"]

logger = logging.getLogger(__name__)
K_START = 8
"""Modes asked for first: the few a harmonic has below a wheel's band cost least as few (24 took
1.5 times as long on the example wheel, benchmarks/wheel_basis.py); more are asked for, by
Weyl's law, until one lies above the band."""
RIGID_BODY_HZ = 1.0
"""Modes of a free body below this frequency (Hz) count as rigid-body modes."""


@dataclass(frozen=True, kw_only=True)
class HarmonicModes:
    """The modes of one harmonic (and, for n = 0, one of its two families).

    Attributes
    ----------
    n
        Harmonic (number of nodal diameters).
    subfamily
        ``"all"`` for n >= 1; ``"axial-radial"`` or ``"torsional"`` for n = 0.
    f_hz
        Natural frequencies in Hz, shape (n_modes,), ascending; rigid-body modes are 0.
    vectors
        Mass-normalised S-family amplitudes over all degrees of freedom, shape
        (n_dofs, n_modes), kg^-1/2 (3D modal mass 1 kg per member).
    """

    n: int
    subfamily: str
    f_hz: np.ndarray
    vectors: np.ndarray
    static: "Callable[[np.ndarray], np.ndarray] | None" = None
    """Static solve of this subproblem, u = T K^-1 T^T f for loads ``f`` over all degrees of
    freedom (columns), when the eigen solve factorised K itself (a body held at zero shift):
    the residual flexibility reuses that factorisation."""


def _subproblems(ops: HarmonicOperators, n: int) -> list[tuple[str, np.ndarray]]:
    free = ops.free_dofs
    if n > 0:
        return [("all", free)]
    ur, ut, uz = ops.component_dofs
    in_plane = np.union1d(ur, uz)
    return [
        ("axial-radial", np.intersect1d(free, in_plane)),
        ("torsional", np.intersect1d(free, ut)),
    ]


def _sign_fix(vectors: np.ndarray) -> np.ndarray:
    """Make the largest-magnitude entry of each vector positive (reproducible signs)."""
    idx = np.argmax(np.abs(vectors), axis=0)
    signs = np.sign(vectors[idx, np.arange(vectors.shape[1])])
    signs[signs == 0] = 1.0
    return vectors * signs


def _more_modes(k: int, highest: float, wanted: float) -> int:
    """How many modes to ask for next, when ``k`` reached only ``highest`` (omega^2 less the
    shift) of ``wanted``: a section's mode count grows like omega^2 (Weyl's law in 2D), so
    k wanted/highest with a fifth more; from twice to three times as many as before (the lowest
    modes, rigid ones among them, say little of the count)."""
    return min(max(2 * k, int(np.ceil(1.2 * k * wanted / max(highest, 1e-30))) + 2), 3 * k)


class SymmetricFactor:
    """A factorisation A = L D L^T of a symmetric positive-definite sparse matrix.

    qdldl with an AMD ordering: about half SuperLU's factor time and a third of its solve time on a
    wheel section, and its solves release the GIL, so that harmonics solved on threads run side by
    side. A matrix it cannot factor without pivoting falls back to SuperLU.

    Parameters
    ----------
    A : scipy.sparse matrix
        The matrix (a shifted stiffness, N/m); calling the factor solves A x = b.
    """

    def __init__(self, A: sp.spmatrix):
        A = sp.csc_matrix(A)
        self.shape = A.shape
        try:
            self._solver = qdldl.Solver(A)
            self._lu = None
        except (ValueError, RuntimeError):  # a zero pivot: no LDL^T without pivoting
            self._solver, self._lu = None, sla.splu(A)

    def solve(self, b: np.ndarray) -> np.ndarray:
        """A^-1 b for a vector or for the columns of a matrix."""
        if self._lu is not None:
            return self._lu.solve(b)
        b = np.asarray(b, dtype=float)
        if b.ndim == 1:
            return self._solver.solve(b)
        return np.column_stack([self._solver.solve(np.ascontiguousarray(c)) for c in b.T])


def _eigs_below(K, M, omega_max: float, shift: float, k0: int, factorised: list):
    ndof = K.shape[0]
    k = min(k0, ndof - 2)
    lu = SymmetricFactor(K - shift * M)
    op = sla.LinearOperator(K.shape, matvec=lu.solve, dtype=float)
    factorised.append(lu)
    while True:
        try:
            vals, vecs = sla.eigsh(
                K, k=k, M=M, sigma=shift, which="LM", OPinv=op, tol=1e-10, v0=np.ones(ndof)
            )
        except sla.ArpackNoConvergence as exc:
            raise ConvergenceError(
                f"ARPACK did not converge for {k} modes; lower f_max_hz or coarsen the mesh."
            ) from exc
        order = np.argsort(vals)
        vals, vecs = vals[order], vecs[:, order]
        if vals[-1] > omega_max**2 or k >= ndof - 2:
            keep = vals <= omega_max**2
            return vals[keep], vecs[:, keep]
        k = min(_more_modes(k, vals[-1] - shift, omega_max**2 - shift), ndof - 2)


def _static_solve(lu, dofs: np.ndarray, T, n_dofs: int):
    """U = K^-1 f restricted to a subproblem (its degrees of freedom ``dofs``, or the constraint
    basis ``T`` of a section on the axis), for loads given over all degrees of freedom."""

    def solve(f: np.ndarray) -> np.ndarray:
        f = np.asarray(f, dtype=float).reshape(n_dofs, -1)
        if T is None:
            u = np.zeros_like(f)
            u[dofs] = lu.solve(np.ascontiguousarray(f[dofs]))
            return u
        return T @ lu.solve(np.ascontiguousarray(T.T @ f))

    return solve


def solve_harmonic(
    ops: HarmonicOperators, n: int, f_max_hz: float, k_start: int = K_START
) -> list[HarmonicModes]:
    """All modes of harmonic ``n`` below ``f_max_hz``.

    Parameters
    ----------
    ops
        Assembled operators with their boundary condition.
    n
        Harmonic, n >= 0.
    f_max_hz
        Frequency limit in Hz.
    k_start
        Number of modes asked for first (:data:`K_START`).

    Returns
    -------
    list of HarmonicModes
        One entry for n >= 1, two (axial-radial, torsional) for n = 0.
    """
    if not (f_max_hz > 0):
        raise InputError(f"f_max_hz = {f_max_hz!r} must be positive.")
    K, M = ops.stiffness(n), ops.mass(n)
    omega_max = 2 * np.pi * f_max_hz
    shift = -((2 * np.pi * RIGID_BODY_HZ) ** 2) * 100 if ops.boundary == "free" else 0.0
    out = []
    for name, dofs in _subproblems(ops, n):
        # a section reaching the axis: its regularity conditions as a transformation u = T q
        T = ops.constraint(n, dofs) if ops.constrained(n) else None
        if T is None:
            Ks, Ms = K[dofs][:, dofs], M[dofs][:, dofs]
        else:
            Ks, Ms = ((T.T @ A @ T).tocsr() for A in (K, M))
        factorised: list = []
        vals, vecs = _eigs_below(Ks, Ms, omega_max, shift, k_start, factorised)
        norms = np.sqrt(np.einsum("ij,ij->j", vecs, Ms @ vecs))
        vecs = _sign_fix(vecs / norms)
        if T is None:
            full = np.zeros((ops.basis.N, vecs.shape[1]))
            full[dofs] = vecs
        else:
            full = T @ vecs
        f_hz = np.sqrt(np.clip(vals, 0.0, None)) / (2 * np.pi)
        f_hz[f_hz < RIGID_BODY_HZ] = 0.0
        static = None
        if shift == 0.0:
            static = _static_solve(factorised[0], dofs, T, ops.basis.N)
        out.append(HarmonicModes(n=n, subfamily=name, f_hz=f_hz, vectors=full, static=static))
        logger.debug("n=%d %s: %d modes below %g Hz", n, name, len(f_hz), f_max_hz)
    return out
