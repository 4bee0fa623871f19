"""The axisymmetric boundary element method: one exterior Helmholtz problem per harmonic.

Constant panels, collocation at panel midpoints, e^{iωt}. With q = ∂p/∂n = -iωρ v_n the surface
pressure p of harmonic n solves the Helmholtz integral equation at the panel midpoints,

    ½ p(x) - ∫ p ∂G_n/∂n_y dS = -∫ G_n q dS,

and, at each CHIEF ring inside the body, 0 = ∫ (p ∂G_n/∂n_y - G_n q) dS; the stacked system is
solved in least squares, which removes the interior-resonance non-uniqueness
(docs/theory/sound.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as la

from .kernels import far_ring_kernels, phi_count, ring_kernels
from .surface import AcousticSurface

__all__ = [
    "HarmonicOperators",
    "SurfaceSolution",
    "assemble_operators",
    "far_field",
    "field_pressure",
    "harmonic_weight",
    "normal_flux",
    "solve_surface",
]

PANEL_POINTS = 2  # Gauss points on a panel seen from afar
NEAR_POINTS = 8  # ... from closer than NEAR panel lengths
NEAR = 2.5
SELF_POINTS = 8  # points on each half of a panel seen from its own midpoint
CHUNK = 4_000_000  # kernel entries (targets x sources x ring points) per block


@dataclass(frozen=True)
class HarmonicOperators:
    """The discrete single- and double-layer operators of one frequency, every harmonic.

    Attributes
    ----------
    k
        Wavenumber, rad/m.
    harmonics
        Harmonics n, shape (H,).
    single, double
        ∫_panel g_n r ds and ∫_panel h_n r ds from every target to every panel, shape
        (H, T, P), m and 1 (complex); the targets are the panel midpoints, then the CHIEF
        points.
    """

    k: float
    harmonics: np.ndarray
    single: np.ndarray
    double: np.ndarray

    def of(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Single and double layer of harmonic ``n``."""
        i = int(np.flatnonzero(self.harmonics == n)[0])
        return self.single[i], self.double[i]


@dataclass(frozen=True)
class SurfaceSolution:
    """Pressure and normal velocity on the panels for one harmonic at one frequency.

    Attributes
    ----------
    n, f_hz
        Harmonic and frequency, Hz.
    pressure
        Complex pressure amplitude of each panel, shape (..., P), Pa.
    velocity
        Complex normal velocity amplitude, shape (..., P), m/s (out of the body).
    density_kg_m3
        Density of the air, kg/m^3.
    """

    n: int
    f_hz: float
    pressure: np.ndarray
    velocity: np.ndarray
    density_kg_m3: float

    @property
    def flux(self) -> np.ndarray:
        """∂p/∂n = -iωρ v on the panels, Pa/m."""
        return normal_flux(self.f_hz, self.density_kg_m3, self.velocity)


def normal_flux(f_hz: float, density_kg_m3: float, velocity: np.ndarray) -> np.ndarray:
    """∂p/∂n = -iωρ v (Euler's equation, e^{iωt}) of normal velocities ``velocity``, Pa/m.

    Parameters
    ----------
    f_hz : float
        Frequency, Hz.
    density_kg_m3 : float
        Density of the fluid, kg/m^3.
    velocity : numpy.ndarray
        Normal velocity amplitudes, m/s.

    Returns
    -------
    numpy.ndarray
        dp/dn, Pa/m (complex).
    """
    return -1j * 2.0 * np.pi * f_hz * density_kg_m3 * np.asarray(velocity)


def harmonic_weight(n: int) -> float:
    """∫_0^{2π} cos² nφ dφ: 2π for n = 0, π otherwise (the 2D → 3D weight of a harmonic).

    Parameters
    ----------
    n : int
        The harmonic.

    Returns
    -------
    float
        The weight, rad.
    """
    return 2.0 * np.pi if n == 0 else np.pi


def _panel_rule(
    surface: AcousticSurface, points: int = PANEL_POINTS
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Gauss points, their r ds weights and their normals, shape (P, g, 2), (P, g), (P, g, 2)."""
    t, w = np.polynomial.legendre.leggauss(points)
    t = 0.5 * (t + 1.0)
    d = surface.end - surface.start
    y = surface.start[:, None, :] + t[None, :, None] * d[:, None, :]
    weights = 0.5 * w[None, :] * surface.length[:, None] * y[..., 0]
    normals = np.broadcast_to(surface.normal[:, None, :], y.shape)
    return y, weights, normals


def _self_rule(surface: AcousticSurface) -> tuple[np.ndarray, np.ndarray]:
    """Points clustered at each panel's midpoint (s = h u², u Gauss), for its log singularity."""
    u, w = np.polynomial.legendre.leggauss(SELF_POINTS)
    u, w = 0.5 * (u + 1.0), 0.5 * w
    half = 0.5 * surface.length[:, None]
    tangent = (surface.end - surface.start) / surface.length[:, None]
    s = np.concatenate([-(u**2), u**2])[None, :] * half  # (P, 2g) distances from the midpoint
    y = surface.midpoint[:, None, :] + s[..., None] * tangent[:, None, :]
    weights = np.concatenate([2 * u * w, 2 * u * w])[None, :] * half * y[..., 0]
    return y, weights


def _blocks(count: int, per_target: int) -> list[slice]:
    step = max(1, CHUNK // max(per_target, 1))
    return [slice(i, min(i + step, count)) for i in range(0, count, step)]


def assemble_operators(
    surface: AcousticSurface, k: float, harmonics: np.ndarray, targets: np.ndarray | None = None
) -> HarmonicOperators:
    """Single and double layer of every harmonic at wavenumber ``k``.

    Parameters
    ----------
    surface
        The panels.
    k
        Wavenumber ω/c, rad/m.
    harmonics
        Harmonics n to assemble, shape (H,).
    targets
        Points off the surface (r, z), shape (T, 2), m; None: the panel midpoints (with their
        self terms) followed by the CHIEF points.

    Returns
    -------
    HarmonicOperators
        The operators, shape (H, T, P).
    """
    harmonics = np.atleast_1d(np.asarray(harmonics, int))
    on_surface = targets is None
    x = np.vstack([surface.midpoint, surface.chief]) if on_surface else np.asarray(targets, float)
    y, weights, normals = _panel_rule(surface)
    P, g = weights.shape
    # e^{-ikR} turns by at most k |R(π) - R(0)| <= 2 k r_y around a source ring, wherever the
    # target is
    n_phi = phi_count(k, surface.r_max_m, int(harmonics.max()))
    single = np.empty((len(harmonics), len(x), P), complex)
    double = np.empty_like(single)
    flat_y, flat_n = y.reshape(-1, 2), normals.reshape(-1, 2)
    for block in _blocks(len(x), P * g * n_phi):
        s, d = ring_kernels(x[block], flat_y, flat_n, k, harmonics, n_phi)
        single[:, block] = (s.reshape(len(harmonics), -1, P, g) * weights).sum(-1)
        double[:, block] = (d.reshape(len(harmonics), -1, P, g) * weights).sum(-1)
    near_t, near_p = np.nonzero(
        np.linalg.norm(x[:, None, :] - surface.midpoint[None], axis=-1)
        < NEAR * surface.length[None, :]
    )
    if on_surface:
        far = near_t != near_p
        near_t, near_p = near_t[far], near_p[far]
    if len(near_t):
        yn, wn, nn = _panel_rule(surface, NEAR_POINTS)
        for block in _blocks(len(near_t), NEAR_POINTS * n_phi):
            t_, p_ = near_t[block], near_p[block]
            s, d = ring_kernels(x[t_], yn[p_], nn[p_], k, harmonics, n_phi)
            single[:, t_, p_] = (s * wn[p_]).sum(-1)
            double[:, t_, p_] = (d * wn[p_]).sum(-1)
    if on_surface:
        ys, ws = _self_rule(surface)
        ns = np.broadcast_to(surface.normal[:, None, :], ys.shape)
        diag = np.arange(P)
        for block in _blocks(P, ys.shape[1] * n_phi):
            s, d = ring_kernels(surface.midpoint[block], ys[block], ns[block], k, harmonics, n_phi)
            single[:, diag[block], diag[block]] = (s * ws[block]).sum(-1)
            double[:, diag[block], diag[block]] = (d * ws[block]).sum(-1)
    return HarmonicOperators(k=k, harmonics=harmonics, single=single, double=double)


def solve_surface(
    surface: AcousticSurface,
    operators: HarmonicOperators,
    n: int,
    velocity: np.ndarray,
    f_hz: float,
    density_kg_m3: float,
) -> SurfaceSolution:
    """Surface pressure of harmonic ``n`` for normal velocities on the panels.

    Parameters
    ----------
    surface
        The panels.
    operators
        :func:`assemble_operators` of this frequency (targets on the surface).
    n
        Harmonic.
    velocity
        Normal velocity amplitudes, shape (P,) or (cases, P), m/s.
    f_hz
        Frequency, Hz.
    density_kg_m3
        Density of the air, kg/m^3.

    Returns
    -------
    SurfaceSolution
        Pressure amplitudes, Pa, shaped as ``velocity``.
    """
    velocity = np.asarray(velocity, complex)
    single, double = operators.of(n)
    P = surface.n_panels
    flux = normal_flux(f_hz, density_kg_m3, np.atleast_2d(velocity))
    lhs = -double.copy()
    lhs[np.arange(P), np.arange(P)] += 0.5
    rhs = -single @ flux.T
    rhs[P:] *= -1.0  # CHIEF rows: D p = S q
    lhs[P:] *= -1.0
    scale = np.ones(len(lhs))
    if len(lhs) > P:
        scale[P:] = np.linalg.norm(lhs[:P], axis=1).mean() / np.linalg.norm(lhs[P:], axis=1)
    pressure, *_ = la.lstsq(lhs * scale[:, None], rhs * scale[:, None], lapack_driver="gelsy")
    return SurfaceSolution(
        n=n,
        f_hz=f_hz,
        pressure=pressure.T.reshape(velocity.shape),
        velocity=velocity,
        density_kg_m3=density_kg_m3,
    )


def field_pressure(
    surface: AcousticSurface, solution: SurfaceSolution, points: np.ndarray, k: float
) -> np.ndarray:
    """Pressure at points off the surface, from the Helmholtz integral.

    Parameters
    ----------
    surface
        The panels.
    solution
        Surface pressure and velocity of one harmonic.
    points
        Field points (r, z) in the plane φ = 0 of the harmonic's cos nφ, shape (T, 2), m.
    k
        Wavenumber, rad/m.

    Returns
    -------
    numpy.ndarray
        Complex pressure amplitude, shape (..., T), Pa (multiply by cos nφ elsewhere).
    """
    ops = assemble_operators(surface, k, [solution.n], targets=points)
    single, double = ops.single[0], ops.double[0]
    return solution.pressure @ double.T - solution.flux @ single.T


def far_field(
    surface: AcousticSurface, solution: SurfaceSolution, theta: np.ndarray, k: float
) -> np.ndarray:
    """Far-field amplitude F(ϑ): p → F(ϑ) e^{-ikρ}/ρ cos nφ at distance ρ and polar angle ϑ.

    Parameters
    ----------
    surface
        The panels.
    solution
        Surface pressure and velocity of one harmonic.
    theta
        Polar angles from the +z axis, shape (A,), rad.
    k
        Wavenumber, rad/m.

    Returns
    -------
    numpy.ndarray
        F, complex, shape (..., A), Pa m.
    """
    y, weights, normals = _panel_rule(surface)
    single, double = far_ring_kernels(
        np.asarray(theta, float), y.reshape(-1, 2), normals.reshape(-1, 2), k, solution.n
    )
    P, g = weights.shape
    single = (single.reshape(len(theta), P, g) * weights).sum(-1)
    double = (double.reshape(len(theta), P, g) * weights).sum(-1)
    return solution.pressure @ double.T - solution.flux @ single.T
