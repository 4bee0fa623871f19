"""Waveguide finite elements (SAFE / 2.5D FE) of a prismatic rail (physics.md section 13).

Waves exp(i(w t - kappa x)) along the rail axis x; section unknowns (U~_x, U_y, U_z) with
U~_x = i U_x, so that K(kappa) = K0 + kappa K1 + kappa^2 K2 is complex symmetric (complex only
through the loss factors) and left and right eigenvectors coincide.

K0, K2 and M do not couple the axial unknowns (a) with the in-plane ones (p); K1 couples only
them. With w = (kappa U~_a, U_p) the quadratic problem is therefore linear in lambda = kappa^2
and of the model's own size (not twice it):

    (A + lambda B) w = 0,   A = K0 - w^2 M + K1_pa,   B = K2 + K1_ap,

one eigenvalue per pair of waves +-kappa. The waves of smallest |kappa| come from a shift-invert
Arnoldi iteration on A^-1 B (one sparse LU of A per frequency); every wave of a Ritz-reduced
model comes from one small dense eigen solution. The positive-going wave has Im kappa < 0.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Mapping, Sequence

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla
from scipy.optimize import linear_sum_assignment
from skfem import Basis, ElementTriP2, ElementVector

from .errors import ConvergenceError, InputError
from .forms import plane_mass_form, waveguide_stiffness_forms
from .materials import Material, lame_parameters
from .mesh import SectionMesh

__all__ = [
    "WaveguideOperators", "WaveSet", "Branch", "assemble_waveguide", "free_waves", "section_cut_ons",
    "track_branches", "point_receptance", "unit_loads", "decay_rate_db_per_m", "ReducedWaveguide", "reduce_waveguide", "all_waves",
    "axial_patterns", "nearest_waves", "wave_residuals", "waves_from_pencil", "enrich_waveguide", "NEAR_FIELD_KAPPAS", "POINT_FORCE_KAPPAS",
]


@dataclass(frozen=True, kw_only=True)
class WaveguideOperators:
    """K0, K1, K2 (N/m per m of rail, complex with losses) and M (kg/m) of a section.

    Attributes
    ----------
    basis
        scikit-fem basis of the (U~_x, U_y, U_z) field on the (y, z) section mesh.
    K0, K1, K2, M
        Sparse matrices restricted to the free degrees of freedom.
    free
        Free degree-of-freedom indices into the full basis.
    component_dofs
        Full-basis indices of U~_x, U_y, U_z, each in mesh node order.
    regions
        Region name -> element indices (for labelling).
    """

    basis: Basis
    K0: sp.csr_matrix
    K1: sp.csr_matrix
    K2: sp.csr_matrix
    M: sp.csr_matrix
    free: np.ndarray
    component_dofs: tuple[np.ndarray, np.ndarray, np.ndarray]

    @property
    def n_dofs(self) -> int:
        return len(self.free)

    @cached_property
    def axial_mask(self) -> np.ndarray:
        """True for the free DOFs that are axial (U~_x) components, shape (n_dofs,)."""
        return np.isin(self.free, self.component_dofs[0])

    @cached_property
    def K1_split(self) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        """K1's (in-plane rows, axial columns) and (axial rows, in-plane columns) parts."""
        a = sp.diags(self.axial_mask.astype(float))
        p = sp.diags((~self.axial_mask).astype(float))
        return (p @ self.K1 @ a).tocsr(), (a @ self.K1 @ p).tocsr()

    def pencil(self, omega: float) -> tuple[sp.csc_matrix, sp.csc_matrix]:
        """A and B of the lambda = kappa^2 problem (A + lambda B) w = 0 at ``omega`` (rad/s)."""
        lower, upper = self.K1_split
        return (self.K0 - omega**2 * self.M + lower).tocsc(), (self.K2 + upper).tocsc()

    def to_full(self, shapes: np.ndarray) -> np.ndarray:
        """Free-DOF vectors (n_dofs, k) -> full-basis vectors (N, k), fixed DOFs zero."""
        full = np.zeros((self.basis.N,) + shapes.shape[1:], dtype=shapes.dtype)
        full[self.free] = shapes
        return full

    def dof(self, node: int, component: int) -> int:
        """Position in the free-DOF vector of ``component`` (0 x, 1 y, 2 z) at mesh ``node``."""
        full = self.component_dofs[component][node]
        pos = np.searchsorted(self.free, full)
        if pos >= len(self.free) or self.free[pos] != full:
            raise InputError(f"node {node} component {component} is a fixed degree of freedom.")
        return int(pos)


def assemble_waveguide(
    section_mesh: SectionMesh,
    materials: Mapping[str, Material],
    loss_factors: Mapping[str, float],
    fixed_part: str | None = "pad_base",
) -> WaveguideOperators:
    """Assemble the waveguide operators region by region.

    Parameters
    ----------
    section_mesh
        Meshed (y, z) section, metres.
    materials
        Material key -> material (Pa, kg/m^3).
    loss_factors
        Material key -> hysteretic loss factor eta (modulus E (1 + i eta)).
    fixed_part
        Boundary part whose displacements are fixed (the pad base); None for a free rail.
    """
    mesh = section_mesh.mesh
    element = ElementVector(ElementTriP2(), 3)
    full = Basis(mesh, element, intorder=4)
    N = full.N
    mats = [sp.csr_matrix((N, N), dtype=complex) for _ in range(3)]
    M = sp.csr_matrix((N, N))
    for region, elements in section_mesh.regions.items():
        key = section_mesh.region_materials[region]
        material = materials[key]
        basis = Basis(mesh, element, intorder=4, elements=elements)
        lam, mu = lame_parameters(material)
        scale = 1.0 + 1j * loss_factors.get(key, 0.0)
        for i, form in enumerate(waveguide_stiffness_forms(lam, mu)):
            mats[i] = mats[i] + scale * form.assemble(basis)
        if material.rho > 0:
            M = M + plane_mass_form(material.rho).assemble(basis)
    if fixed_part is not None and fixed_part in section_mesh.boundaries:
        fixed = np.unique(full.get_dofs(section_mesh.boundaries[fixed_part]).flatten())
    elif fixed_part is not None and fixed_part != "pad_base":
        raise InputError(f"fixed part '{fixed_part}' is not a boundary of the mesh ({sorted(section_mesh.boundaries)}).")
    else:
        fixed = np.array([], dtype=np.int64)
    free = np.setdiff1d(np.arange(N), fixed)
    sub = lambda A: A[free][:, free].tocsr()
    return WaveguideOperators(basis=full, K0=sub(mats[0]), K1=sub(mats[1]), K2=sub(mats[2]), M=sub(M), free=free,
                              component_dofs=tuple(np.asarray(d) for d in full.split_indices()))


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


def waves_from_pencil(lam: np.ndarray, W: np.ndarray, axial: np.ndarray, K1, K2, M) -> tuple[np.ndarray, np.ndarray]:
    """Positive-going waves from eigenpairs (lambda, w) of the lambda = kappa^2 problem.

    kappa = +-sqrt(lambda) with Im kappa < 0; for an undamped propagating wave (real kappa) the sign
    that gives a positive group velocity U^T (2 kappa K2 + K1) U / (2 w U^T M U) (physics.md section
    13). U~_a = w_a / kappa, U_p = w_p; shapes scaled so that U^T (K1 + 2 kappa K2) U = 1 (the residue
    normalisation). ``axial`` marks the rows of ``W`` that are axial. Returns kappa (k,) and shapes (n, k).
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
    """The ``n_waves`` least-decaying waves of a set (smallest |Im kappa|), in that order."""
    order = _least_decaying_first(waves.kappa)[:n_waves]
    return WaveSet(f_hz=waves.f_hz, kappa=waves.kappa[order], shapes=waves.shapes[:, order])


def free_waves(ops: WaveguideOperators, f_hz: float, n_waves: int = 24) -> WaveSet:
    """The ``n_waves`` least-decaying of the ``n_waves + 4`` positive-going waves of smallest |kappa|
    at ``f_hz`` (Hz), from the full model."""
    A, B = ops.pencil(2 * np.pi * f_hz)
    lu = sla.splu(A)
    n = ops.n_dofs
    op = sla.LinearOperator((n, n), matvec=lambda v: lu.solve(B @ v), dtype=complex)
    try:  # eigenvalues of A^-1 B are -1 / lambda
        nu, W = sla.eigs(op, k=min(n_waves + 4, n - 2), which="LM", v0=np.ones(n, dtype=complex), tol=1e-10)
    except sla.ArpackNoConvergence as exc:
        raise ConvergenceError(f"free waves at {f_hz} Hz did not converge; try fewer waves.") from exc
    kappa, shapes = waves_from_pencil(-1.0 / nu, W, ops.axial_mask, ops.K1, ops.K2, ops.M)
    return nearest_waves(WaveSet(f_hz=float(f_hz), kappa=kappa, shapes=shapes), n_waves)


def wave_residuals(ops: WaveguideOperators, waves: "WaveSet") -> np.ndarray:
    """Backward error of each wave in the full model, |K(kappa) U| / (|A0 U| + |kappa K1 U| + |kappa^2 K2 U|)
    with A0 = K0 - w^2 M (2-norms), shape (n_waves,). Shapes on the free DOFs."""
    U, k = waves.shapes, waves.kappa
    A0U = ops.K0 @ U - (2 * np.pi * waves.f_hz) ** 2 * (ops.M @ U)
    K1U, K2U = k * (ops.K1 @ U), k**2 * (ops.K2 @ U)
    scale = np.linalg.norm(A0U, axis=0) + np.linalg.norm(K1U, axis=0) + np.linalg.norm(K2U, axis=0)
    return np.linalg.norm(A0U + K1U + K2U, axis=0) / scale


def decay_rate_db_per_m(kappa) -> np.ndarray:
    """Decay rate 20 log10(e) |Im kappa| in dB/m (physics.md section 12)."""
    return 20 * np.log10(np.e) * np.abs(np.imag(kappa))


def unit_loads(ops: WaveguideOperators, dofs: Sequence[int]) -> np.ndarray:
    """Load matrix (n_dofs, len(dofs)) of unit forces at free-DOF indices ``dofs``."""
    L = np.zeros((ops.n_dofs, len(dofs)))
    L[np.asarray(dofs), np.arange(len(dofs))] = 1.0
    return L


def point_receptance(ops: WaveguideOperators, waves: WaveSet, loads, x_m: float = 0.0, axial=None) -> np.ndarray:
    """Receptance matrix between load patterns by wave superposition, m/N.

    ``loads`` is a load matrix (n_dofs, k) (columns: unit load patterns, e.g. a traction over a
    contact patch; the response is the same pattern's weighted displacement, so reciprocity holds)
    or a sequence of free-DOF indices (unit nodal forces). alpha = -i (L^T U) diag(exp(-i kappa |x|))
    (U^T L) for x > 0 (shapes residue-normalised, physics.md section 13). The negative-going waves are
    mirror images (kappa -> -kappa, U~_x -> -U~_x), so alpha(-x) = P alpha(x) P with P flipping axial
    patterns; at x = 0 the mean of both sides is returned (axial-transverse cross terms jump there).
    ``axial`` (one bool per load column) says which patterns are axial; it is found from the loads'
    DOFs when not given (give it for loads projected on a reduced basis with reduced wave shapes).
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
    """Cut-on frequencies (Hz) of the waves, the roots of det(K0 - w^2 M) = 0 (kappa = 0), below f_max_hz.

    Losses are left out (real part of K0). Returns frequencies (n,) and section shapes (n_dofs, n).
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
        vals, vecs = sla.eigsh(S, k=min(k, S.shape[0] - 2), M=Mk, sigma=-1.0, which="LM")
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


@dataclass(frozen=True, kw_only=True)
class Branch:
    """One wave followed across frequency.

    Attributes
    ----------
    label
        Wave type from its section shape (see :func:`femodal.rail_labels.label_wave`).
    f_hz, kappa
        Frequencies (Hz) and complex wavenumbers (rad/m) along the branch, shape (n_points,).
    """

    label: str
    f_hz: np.ndarray
    kappa: np.ndarray

    @property
    def decay_db_per_m(self) -> np.ndarray:
        return decay_rate_db_per_m(self.kappa)


def _mac(A: np.ndarray, B: np.ndarray, M) -> np.ndarray:
    """Mass-weighted MAC |a^H M b|^2 / ((a^H M a)(b^H M b)), shape (n_a, n_b)."""
    MA, MB = M @ A, M @ B
    cross = np.abs(A.conj().T @ MB) ** 2
    return cross / np.outer(np.einsum("ij,ij->j", A.conj(), MA).real, np.einsum("ij,ij->j", B.conj(), MB).real)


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
    labels each branch from its section shape where it first propagates (|Im kappa| < |Re kappa| / 2:
    just above its cut-on, not where it is still an evanescent near field, nor far above, where
    wave types mix), or where it decays least if it never does.
    """
    M = ops.M + 1e-12 * sp.identity(ops.n_dofs)
    open_branches: list[dict] = []
    finished: list[dict] = []
    for ws in wavesets:
        near = np.nonzero(decay_rate_db_per_m(ws.kappa) <= max_decay_db_per_m)[0]
        shapes = ws.shapes[:, near]
        decay = decay_rate_db_per_m(ws.kappa[near])
        # a propagating wave outranks any evanescent one; among evanescent ones the least decaying
        rank = np.where(np.abs(ws.kappa[near].imag) < 0.5 * np.abs(ws.kappa[near].real), -np.inf, decay)
        matched = set()
        keep = []
        if open_branches and len(near):
            last = np.column_stack([b["shape"] for b in open_branches])
            mac = _mac(last, shapes, M)
            rows, cols = linear_sum_assignment(1.0 - mac)
            for r, c in zip(rows, cols):
                if mac[r, c] >= min_mac:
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
                open_branches.append({"f": [ws.f_hz], "k": [ws.kappa[near[c]]], "shape": shapes[:, c],
                                      "rank": rank[c], "label_shape": shapes[:, c]})
    finished += open_branches
    finished = [b for b in finished if len(b["f"]) >= 2]
    finished.sort(key=lambda b: b["f"][0])
    labels = labels_of(np.column_stack([b["label_shape"] for b in finished])) if finished else []
    return [Branch(label=l, f_hz=np.array(b["f"]), kappa=np.array(b["k"])) for b, l in zip(finished, labels)]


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
        """G0 = B^-1 (K0 + K1_pa) and GM = B^-1 M: the eigenvalues of w^2 GM - G0 are lambda = kappa^2."""
        import scipy.linalg as la

        a = self.axial_rows
        B = self.K2 + np.where(a[:, None] & ~a[None, :], self.K1, 0.0)
        lower = np.where(~a[:, None] & a[None, :], self.K1, 0.0)
        lu = la.lu_factor(B)
        return la.lu_solve(lu, self.K0 + lower), la.lu_solve(lu, self.M)


NEAR_FIELD_KAPPAS = (0.0, 30.0, 100.0, 300.0, 1e3, 1e4, 1e5)
"""Wavenumbers (rad/m) of the static load responses in the reduced basis, for loads spread over a
contact patch (the rail job's): up to 1e5 rad/m, so that the near field (decaying over an element
or two) is represented. Point receptances within 0.1 % of the full model (tests/test_rail.py)."""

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


def _split_basis(ops: WaveguideOperators, leading: np.ndarray, rest: np.ndarray, rtol: float,
                 leading_rtol: float) -> tuple[np.ndarray, np.ndarray]:
    """Axial and in-plane bases: ``leading`` columns compressed to ``leading_rtol``, then what
    ``rest`` adds to them, compressed to ``rtol``."""
    empty = np.zeros((ops.n_dofs, 0))
    blocks = [_extend(_extend(empty, leading, leading_rtol, rows), rest, rtol, rows) for rows in (ops.axial_mask, ~ops.axial_mask)]
    return blocks[0], blocks[1]


def _reduced(ops: WaveguideOperators, Va: np.ndarray, Vp: np.ndarray) -> ReducedWaveguide:
    V = np.hstack([Va, Vp])
    red = lambda A: V.T @ (A @ V)
    return ReducedWaveguide(V=V, n_axial=Va.shape[1], K0=red(ops.K0), K1=red(ops.K1), K2=red(ops.K2), M=red(ops.M))


def _wave_columns(waves: Sequence[WaveSet]) -> np.ndarray:
    return np.hstack([np.hstack([ws.shapes.real, ws.shapes.imag]) for ws in waves])


def reduce_waveguide(ops: WaveguideOperators, loads, sample_hz: Sequence[float], n_waves: int = 16,
                     n_modes: int = 10, kappas: Sequence[float] = NEAR_FIELD_KAPPAS, rtol: float = 1e-6,
                     wave_rtol: float = 1e-4) -> ReducedWaveguide:
    """Reduced model on the shapes (real and imaginary parts) of the ``n_waves`` full-model waves
    (:func:`free_waves`) at each of the frequencies ``sample_hz`` (Hz), ``n_modes`` section modes
    (kappa = 0) and the static responses to the loads ``loads`` (a load matrix (n_dofs, k) or
    free-DOF indices) at the wavenumbers ``kappas`` (rad/m).

    A sample every 1.5 kHz or so keeps the reduced dispersion within about 1e-6 of the full model's
    between them; the static responses carry the near field of the loads, so that the point
    receptance from all reduced waves agrees with the full model (tests/test_rail.py states how well).
    """
    waves = [free_waves(ops, f, n_waves) for f in sample_hz]
    K0r, K1r, K2r = ops.K0.real, ops.K1.real, ops.K2.real
    diag = ops.M.diagonal()
    M_reg = (ops.M + sp.diags(np.where(diag == 0, 1e-6 * diag.max(), 0.0))).tocsc()
    _, modes = sla.eigsh(K0r.tocsc(), k=min(n_modes, ops.n_dofs - 2), M=M_reg, sigma=-1.0, which="LM")
    E = np.asarray(loads, dtype=float)
    E = unit_loads(ops, E.astype(int)) if E.ndim == 1 else E
    shift = (2 * np.pi) ** 2 * M_reg  # keeps K(0) regular for free rails
    statics = [sla.spsolve((K0r + k * K1r + k * k * K2r + shift).tocsc(), E).reshape(ops.n_dofs, -1) for k in kappas]
    leading = _wave_columns(waves) if waves else np.zeros((ops.n_dofs, 0))
    Va, Vp = _split_basis(ops, leading, np.hstack([modes] + statics), rtol, wave_rtol)
    return _reduced(ops, Va, Vp)


def enrich_waveguide(ops: WaveguideOperators, red: ReducedWaveguide, f_hz: float, n_waves: int = 16,
                     rtol: float = 1e-6) -> ReducedWaveguide:
    """``red`` with the shapes of the ``n_waves`` full-model waves at ``f_hz`` (Hz) added (what they
    add to its basis, to ``rtol``)."""
    a, shapes = red.n_axial, _wave_columns([free_waves(ops, f_hz, n_waves)])
    return _reduced(ops, _extend(red.V[:, :a], shapes, rtol, ops.axial_mask), _extend(red.V[:, a:], shapes, rtol, ~ops.axial_mask))


def axial_patterns(ops: WaveguideOperators, loads: np.ndarray) -> np.ndarray:
    """True for each load column that acts on axial DOFs only."""
    return np.array([np.all(ops.axial_mask[np.nonzero(col)[0]]) for col in np.asarray(loads).T])


def all_waves(red: ReducedWaveguide, f_hz: float, expand: bool = True) -> WaveSet:
    """Every positive-going wave of the reduced model at ``f_hz`` (Hz), shapes on the full free DOFs
    (``expand=False``: in the reduced coordinates, for loads projected with ``red.V.T``)."""
    import scipy.linalg as la

    G0, GM = red.pencil_blocks
    lam, W = la.eig((2 * np.pi * f_hz) ** 2 * GM - G0, check_finite=False)
    kappa, U = waves_from_pencil(lam, W, red.axial_rows, red.K1, red.K2, red.M)
    order = _least_decaying_first(kappa)
    return WaveSet(f_hz=float(f_hz), kappa=kappa[order], shapes=red.V @ U[:, order] if expand else U[:, order])
