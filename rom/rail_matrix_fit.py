"""A rail's mobility matrix fitted by a sum of modes (SI units): the modal sum, the fitted record,
the symmetry masks of the head centre, the starting frequencies and the least-squares fit itself."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import least_squares

from femodal.errors import InputError

from .rail_rom import modal_factors, peak_frequencies
from .statespace import passivity_margin

__all__ = [
    "matrix_mobility",
    "RailMatrixFit",
    "symmetric_masks",
    "fit_rail_matrix",
    "default_seeds",
]


def matrix_mobility(f_hz, f_n, zeta, phi) -> np.ndarray:
    """Mobility matrix of the modal sum, shape (n_f, n, n); ``phi`` (K, n) in kg^-1/2.

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    f_n : numpy.ndarray
        Natural frequencies (K,), Hz.
    zeta : numpy.ndarray
        Damping ratios (K,), dimensionless.
    phi : numpy.ndarray
        Shapes (K, n), kg^-1/2.

    Returns
    -------
    numpy.ndarray
        (n_f, n, n) mobility, m/(s N).
    """
    return np.einsum("fk,ki,kj->fij", modal_factors(f_hz, f_n, zeta), phi, phi)


@dataclass(frozen=True)
class RailMatrixFit:
    """A rail's mobility matrix fitted by a modal sum.

    Attributes
    ----------
    f_hz : numpy.ndarray
        The fitted modes' frequencies, Hz.
    zeta : numpy.ndarray
        Their damping ratios, dimensionless.
    phi : numpy.ndarray
        Their shapes (K, n), kg^-1/2.
    entries : tuple of tuple of int
        The fitted entries (i, j).
    rms_error_db : numpy.ndarray
        Each entry's rms error over ``band_hz``, dB.
    band_hz : tuple of 2 float
        The fitted band, Hz.
    passivity : float
        The model's passivity margin (dimensionless; >= 0 is passive).
    """

    f_hz: np.ndarray
    zeta: np.ndarray
    phi: np.ndarray
    entries: tuple[tuple[int, int], ...]
    rms_error_db: np.ndarray
    band_hz: tuple[float, float]
    passivity: float

    def mobility(self, f_hz) -> np.ndarray:
        """The fitted mobility matrix at ``f_hz`` (Hz), m/(s N), shape (n_f, n, n)."""
        return matrix_mobility(f_hz, self.f_hz, self.zeta, self.phi)


def symmetric_masks(n_points_off_centre: int, n_symmetric: int, n_antisymmetric: int) -> np.ndarray:
    """Free shape components for the (y, z) block of the head centre followed by off-centre points:
    symmetric modes have no lateral motion at the centre, antisymmetric ones no vertical motion.

    Parameters
    ----------
    n_points_off_centre : int
        Points besides the head centre.
    n_symmetric, n_antisymmetric : int
        Modes of each symmetry.

    Returns
    -------
    numpy.ndarray
        (K, 2 (1 + n_points_off_centre)) bool masks (no units).
    """
    n = 2 * (1 + n_points_off_centre)
    sym = np.ones(n, bool)
    sym[0] = False
    anti = np.ones(n, bool)
    anti[1] = False
    return np.array([sym] * n_symmetric + [anti] * n_antisymmetric)


def _resampled(f_all, Y_all, band_hz, n_fit):
    """The matrix at ``n_fit`` log-spaced frequencies around the band (real and imaginary parts
    interpolated), shape (n_fit, n, n)."""
    f = np.geomspace(max(f_all[0], band_hz[0] / 2), min(f_all[-1], band_hz[1] * 1.2), n_fit)
    n = Y_all.shape[1]
    columns = [
        np.interp(f, f_all, Y_all[:, i, j].real) + 1j * np.interp(f, f_all, Y_all[:, i, j].imag)
        for i in range(n)
        for j in range(n)
    ]
    return f, np.stack(columns, -1).reshape(len(f), n, n)


def _significant_entries(Yd):
    """The point-mobility scale, the upper-triangle entries and those that carry signal (above
    1e-3 of the scale at more than half the frequencies)."""
    n = Yd.shape[1]
    scale = np.sqrt(np.abs(np.einsum("fii->fi", Yd)))
    scale = scale[:, :, None] * scale[:, None, :]
    upper = [(i, j) for i in range(n) for j in range(i, n)]
    entries = tuple(
        (i, j) for i, j in upper if (np.abs(Yd[:, i, j]) > 1e-3 * scale[:, i, j]).mean() > 0.5
    )
    return scale, upper, entries


class _MatrixFit:
    """The least-squares problem of :func:`fit_rail_matrix`: log frequencies and dampings of the
    K modes, then their free shape components; weighted residuals and the analytic Jacobian."""

    def __init__(self, f, target, entries, seeds, masks):
        self.w, self.seeds, self.free = 2 * np.pi * f, seeds, masks.ravel()
        self.K, self.n = masks.shape
        self.ei = np.array([e[0] for e in entries])
        self.ej = np.array([e[1] for e in entries])
        self.target, self.weight = target, 1 / np.abs(target)

    def parts(self, p):
        K, w = self.K, self.w
        fn = self.seeds * np.exp(p[:K])
        z = np.exp(p[K : 2 * K])
        phi = np.zeros(K * self.n)
        phi[self.free] = p[2 * K :]
        wn = 2 * np.pi * fn
        d = wn[None] ** 2 - w[:, None] ** 2 + 2j * z[None] * wn[None] * w[:, None]
        return fn, z, phi.reshape(K, self.n), wn, d, 1j * w[:, None] / d

    def residual(self, p):
        *_, phi, _, _, b = self.parts(p)
        r = self.weight * (b @ (phi[:, self.ei] * phi[:, self.ej]) - self.target)
        return np.concatenate([r.real.ravel(), r.imag.ravel()])

    def jacobian(self, p):
        _, z, phi, wn, d, b = self.parts(p)
        w, ei, ej, K, n = self.w, self.ei, self.ej, self.K, self.n
        prod = phi[:, ei] * phi[:, ej]
        common = -1j * w[:, None] / d**2
        d_lw = common * (2 * wn[None] ** 2 + 2j * z[None] * wn[None] * w[:, None])
        d_lz = common * (2j * z[None] * wn[None] * w[:, None])
        J_shape = np.zeros((len(w), K, n, len(ei)), complex)
        for e, (i, j) in enumerate(zip(ei, ej)):
            J_shape[:, :, i, e] += b * phi[:, j][None]
            J_shape[:, :, j, e] += b * phi[:, i][None]
        blocks = [
            d_lw[:, :, None] * prod[None],
            d_lz[:, :, None] * prod[None],
            J_shape.reshape(len(w), K * n, len(ei))[:, self.free],
        ]
        J = np.concatenate(blocks, axis=1) * self.weight[:, None, :]
        J = np.transpose(J, (0, 2, 1)).reshape(len(w) * len(ei), -1)
        return np.vstack([J.real, J.imag])

    def bounds(self):
        K, m = self.K, int(self.free.sum())
        lo = np.concatenate([np.full(K, -np.log(3)), np.full(K, np.log(1e-3)), np.full(m, -np.inf)])
        hi = np.concatenate([np.full(K, np.log(3)), np.full(K, np.log(50.0)), np.full(m, np.inf)])
        return lo, hi


def fit_rail_matrix(
    f_hz,
    Y,
    seeds_hz,
    masks=None,
    band_hz=(100.0, 5000.0),
    n_fit: int = 160,
    zeta0: float = 0.1,
    max_nfev: int = 200,
) -> RailMatrixFit:
    """Fit the modal sum (module docstring) to the mobility matrix ``Y`` (n_f, n, n) sampled at
    ``f_hz``; ``seeds_hz`` are the starting frequencies (each may move by a factor three), ``masks``
    (K, n) the free shape components (default all), ``n_fit`` log-spaced frequencies are fitted.

    Parameters
    ----------
    f_hz : array_like
        Frequencies of ``Y``, Hz.
    Y : numpy.ndarray
        The mobility matrix (n_f, n, n), m/(s N).
    seeds_hz : array_like
        Starting natural frequencies, Hz.
    masks : numpy.ndarray, optional
        Free shape components (K, n).
    band_hz : tuple of 2 float
        The fitted band, Hz.
    n_fit : int
        Fitted frequencies.
    zeta0 : float
        Starting damping ratio, dimensionless.
    max_nfev : int
        Most function evaluations of the least-squares fit.

    Returns
    -------
    RailMatrixFit
        The modes (Hz, kg^-1/2) and the errors (dB).
    """
    f_all, Y_all = np.asarray(f_hz, dtype=float), np.asarray(Y, dtype=complex)
    if Y_all.ndim != 3 or Y_all.shape[1] != Y_all.shape[2] or len(f_all) != len(Y_all):
        raise InputError("fit_rail_matrix needs Y of shape (n_f, n, n) matching f_hz.")
    f, Yd = _resampled(f_all, Y_all, band_hz, n_fit)
    seeds = np.asarray(seeds_hz, dtype=float)
    masks = np.ones((len(seeds), Yd.shape[1]), bool) if masks is None else np.asarray(masks, bool)
    scale, upper, entries = _significant_entries(Yd)
    problem = _MatrixFit(
        f, Yd[:, [e[0] for e in entries], [e[1] for e in entries]], entries, seeds, masks
    )
    phi0 = _initial_shapes(f, Yd, seeds, zeta0, masks, upper, scale)
    K = len(seeds)
    p0 = np.concatenate([np.zeros(K), np.full(K, np.log(zeta0)), phi0.ravel()[problem.free]])
    sol = least_squares(
        problem.residual,
        p0,
        jac=problem.jacobian,
        bounds=problem.bounds(),
        x_scale="jac",
        max_nfev=max_nfev,
        xtol=1e-12,
    )
    fn, z, phi, *_ = problem.parts(sol.x)
    sel = (f_all >= band_hz[0]) & (f_all <= band_hz[1])
    fitted = matrix_mobility(f_all[sel], fn, z, phi)
    errors = np.array(
        [
            np.sqrt(np.mean((20 * np.log10(np.abs(fitted[:, i, j] / Y_all[sel][:, i, j]))) ** 2))
            for i, j in entries
        ]
    )
    dense = np.geomspace(1.0, 1e5, 2000)
    return RailMatrixFit(
        f_hz=fn,
        zeta=z,
        phi=phi,
        entries=entries,
        rms_error_db=errors,
        band_hz=tuple(band_hz),
        passivity=passivity_margin(matrix_mobility(dense, fn, z, phi)),
    )


def _initial_shapes(f, Y, seeds, zeta0, masks, upper, scale) -> np.ndarray:
    """Rank-1 (masked) parts of the residues of a linear fit with the poles at the seeds (``f``
    Hz)."""
    B = modal_factors(f, seeds, np.full(len(seeds), zeta0))
    K, n = masks.shape
    R = np.zeros((K, n, n))
    for i, j in upper:
        wt = 1 / np.maximum(np.abs(Y[:, i, j]), 1e-3 * scale[:, i, j])
        A, y = B * wt[:, None], Y[:, i, j] * wt
        c = np.linalg.lstsq(
            np.vstack([A.real, A.imag]), np.concatenate([y.real, y.imag]), rcond=None
        )[0]
        R[:, i, j] = R[:, j, i] = c
    phi = np.zeros((K, n))
    for k in range(K):
        m = masks[k]
        lam, V = np.linalg.eigh(R[k][np.ix_(m, m)])
        # a residue the linear fit made negative still starts the mode with some amplitude: at zero
        # the shape's gradient vanishes and the mode could never come back
        phi[k, m] = V[:, -1] * np.sqrt(max(lam[-1], 1e-2 * np.abs(lam).max(), 1e-30))
    return phi


def default_seeds(f_hz, Y_diagonal: np.ndarray, n_base: int = 8) -> np.ndarray:
    """Starting frequencies: log-spaced over the band plus the peaks of a diagonal entry.

    Parameters
    ----------
    f_hz : array_like
        Frequencies, Hz.
    Y_diagonal : numpy.ndarray
        A diagonal entry of the mobility, m/(s N).
    n_base : int
        Log-spaced seeds.

    Returns
    -------
    numpy.ndarray
        Seeds, Hz.
    """
    return np.sort(
        np.concatenate([np.geomspace(100.0, 4000.0, n_base), peak_frequencies(f_hz, Y_diagonal, 4)])
    )
