"""Waveguide finite elements (SAFE / 2.5D FE) of a prismatic rail (physics.md section 13).

Waves exp(i(w t - kappa x)) along the rail axis x; section unknowns (U~_x, U_y, U_z) with
U~_x = i U_x, so that K(kappa) = K0 + kappa K1 + kappa^2 K2 is complex symmetric (complex only
through the loss factors) and left and right eigenvectors coincide.

For each frequency the waves of smallest |kappa| come from a shift-invert Arnoldi
iteration on the linearised problem: with A0 = K0 - w^2 M and z = (U, kappa U) the operator
z -> (-A0^-1 (K1 z1 + K2 z2), z1) has eigenvalues 1 / kappa, so one sparse LU of A0 serves
the whole iteration. The positive-going set has Im kappa < 0.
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
    "track_branches", "point_receptance", "unit_loads", "decay_rate_db_per_m", "ReducedWaveguide", "reduce_waveguide", "all_waves", "axial_patterns",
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


def free_waves(ops: WaveguideOperators, f_hz: float, n_waves: int = 24) -> WaveSet:
    """The ``n_waves`` positive-going waves of smallest |kappa| at ``f_hz`` (Hz)."""
    omega = 2 * np.pi * f_hz
    A0 = (ops.K0 - omega**2 * ops.M).tocsc()
    lu = sla.splu(A0)
    n = ops.n_dofs
    K1, K2 = ops.K1, ops.K2

    def matvec(z):
        z1, z2 = z[:n], z[n:]
        return np.concatenate([-lu.solve(K1 @ z1 + K2 @ z2), z1])

    op = sla.LinearOperator((2 * n, 2 * n), matvec=matvec, dtype=complex)
    k = min(2 * n_waves + 2, 2 * n - 2)
    try:
        nu, vecs = sla.eigs(op, k=k, which="LM", v0=np.ones(2 * n, dtype=complex), tol=1e-8)
    except sla.ArpackNoConvergence as exc:
        raise ConvergenceError(f"free waves at {f_hz} Hz did not converge; try fewer waves.") from exc
    kappa = 1.0 / nu
    shapes = vecs[:n]
    plus = kappa.imag < 0
    kappa, shapes = kappa[plus], shapes[:, plus]
    norm = np.einsum("ij,ij->j", shapes, K1 @ shapes + 2 * kappa * (K2 @ shapes))
    shapes = shapes / np.sqrt(norm)
    order = np.argsort(np.abs(kappa.imag) + 1e-9 * np.abs(kappa))
    return WaveSet(f_hz=float(f_hz), kappa=kappa[order][:n_waves], shapes=shapes[:, order][:, :n_waves])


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
    labels the section shapes of a new branch.
    """
    M = ops.M + 1e-12 * sp.identity(ops.n_dofs)
    open_branches: list[dict] = []
    finished: list[dict] = []
    for ws in wavesets:
        near = np.nonzero(decay_rate_db_per_m(ws.kappa) <= max_decay_db_per_m)[0]
        shapes = ws.shapes[:, near]
        matched = set()
        if open_branches and len(near):
            last = np.column_stack([b["shape"] for b in open_branches])
            mac = _mac(last, shapes, M)
            rows, cols = linear_sum_assignment(1.0 - mac)
            keep = []
            for r, c in zip(rows, cols):
                if mac[r, c] >= min_mac:
                    b = open_branches[r]
                    b["f"].append(ws.f_hz)
                    b["k"].append(ws.kappa[near[c]])
                    b["shape"] = shapes[:, c]
                    matched.add(c)
                    keep.append(r)
            finished += [b for i, b in enumerate(open_branches) if i not in keep]
            open_branches = [open_branches[i] for i in sorted(keep)]
        else:
            finished += open_branches
            open_branches = []
        new = [c for c in range(len(near)) if c not in matched]
        if new:
            new_labels = labels_of(shapes[:, new])
            for c, label in zip(new, new_labels):
                open_branches.append({"label": label, "f": [ws.f_hz], "k": [ws.kappa[near[c]]], "shape": shapes[:, c]})
    finished += open_branches
    finished = [b for b in finished if len(b["f"]) >= 2]
    finished.sort(key=lambda b: b["f"][0])
    return [Branch(label=b["label"], f_hz=np.array(b["f"]), kappa=np.array(b["k"])) for b in finished]


@dataclass(frozen=True, kw_only=True)
class ReducedWaveguide:
    """A Ritz-reduced waveguide: operators V^T K V on a basis V of section modes and static
    point-load responses, so that every wave of the reduced model (near field included) is
    found by one small dense eigen solution per frequency.

    Attributes
    ----------
    V
        Basis, shape (n_dofs, m), real.
    K0, K1, K2, M
        Reduced dense matrices, shape (m, m).
    """

    V: np.ndarray
    K0: np.ndarray
    K1: np.ndarray
    K2: np.ndarray
    M: np.ndarray

    @cached_property
    def companion_blocks(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """K2^-1 K0, K2^-1 M and K2^-1 K1, the frequency-independent parts of the companion matrix."""
        import scipy.linalg as la

        return la.solve(self.K2, self.K0), la.solve(self.K2, self.M), la.solve(self.K2, self.K1)


STATIC_KAPPAS = (0.0,) + tuple(np.geomspace(1.0, 1e5, 12))
"""Wavenumbers (rad/m) of the static point-load responses in the reduced basis: up to 1e5 rad/m,
so that the near field of a nodal load (decaying over an element) is represented."""


def reduce_waveguide(ops: WaveguideOperators, loads, n_modes: int = 40,
                     kappas: Sequence[float] = STATIC_KAPPAS) -> ReducedWaveguide:
    """Basis of ``n_modes`` section modes (kappa = 0) and the static responses to unit loads at
    ``loads`` (a load matrix (n_dofs, k) or free-DOF indices) for the wavenumbers ``kappas``
    (rad/m); the reduced operators on it.

    The point receptance at the load DOFs from all waves of the reduced model agrees with the
    2.5D Fourier integral of the full model to about 1 % (tests/test_rail.py).
    """
    K0r, K1r, K2r = ops.K0.real, ops.K1.real, ops.K2.real
    diag = ops.M.diagonal()
    M_reg = (ops.M + sp.diags(np.where(diag == 0, 1e-6 * diag.max(), 0.0))).tocsc()
    _, modes = sla.eigsh(K0r.tocsc(), k=min(n_modes, ops.n_dofs - 2), M=M_reg, sigma=-1.0, which="LM")
    E = np.asarray(loads, dtype=float)
    E = unit_loads(ops, E.astype(int)) if E.ndim == 1 else E
    shift = (2 * np.pi) ** 2 * M_reg  # keeps K(0) regular for free rails
    statics = [sla.spsolve((K0r + k * K1r + k * k * K2r + shift).tocsc(), E) for k in kappas]
    V, _ = np.linalg.qr(np.hstack([modes] + [np.atleast_2d(s.T).T for s in statics]))
    red = lambda A: V.T @ (A @ V)
    return ReducedWaveguide(V=V, K0=red(ops.K0), K1=red(ops.K1), K2=red(ops.K2), M=red(ops.M))


def axial_patterns(ops: WaveguideOperators, loads: np.ndarray) -> np.ndarray:
    """True for each load column that acts on axial DOFs only."""
    return np.array([np.all(ops.axial_mask[np.nonzero(col)[0]]) for col in np.asarray(loads).T])


def all_waves(red: ReducedWaveguide, f_hz: float, expand: bool = True) -> WaveSet:
    """Every positive-going wave of the reduced model at ``f_hz`` (Hz), shapes on the full free DOFs
    (``expand=False``: in the reduced coordinates, for loads projected with ``red.V.T``).

    The pencil is turned into a standard eigenproblem: with B = diag(I, K2) the matrix B^-1 A is
    [[0, I], [-K2^-1 (K0 - w^2 M), -K2^-1 K1]] (K2 is positive definite).
    """
    import scipy.linalg as la

    m = red.K0.shape[0]
    G0, GM, G1 = red.companion_blocks
    C = np.block([[np.zeros((m, m)), np.eye(m)], [-(G0 - (2 * np.pi * f_hz) ** 2 * GM), -G1]])
    kappa, vecs = la.eig(C, check_finite=False)
    plus = kappa.imag < 0
    kappa, U = kappa[plus], vecs[:m, plus]
    norm = np.einsum("ij,ij->j", U, red.K1 @ U + 2 * kappa * (red.K2 @ U))
    U = U / np.sqrt(norm)
    order = np.argsort(np.abs(kappa.imag) + 1e-9 * np.abs(kappa))
    return WaveSet(f_hz=float(f_hz), kappa=kappa[order], shapes=red.V @ U[:, order] if expand else U[:, order])
