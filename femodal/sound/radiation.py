"""Radiation of a basis's modes: efficiency σ(f), power per unit mean-square velocity, surface
pressure and directivity, from the axisymmetric BEM (:mod:`femodal.sound.bem`).

A mode's surface moves with its section shape times cos nφ (the S member; the A member radiates
the same power). Its normal velocity amplitude on the surface is iω times the normal
displacement. With W the time-averaged radiated power and ⟨v²⟩ the space- and time-averaged
squared normal velocity over the whole wetted surface S,

    σ = W / (ρ c S ⟨v²⟩),    W = ½ c_n Re ∫ p v* r ds,    ⟨v²⟩ = c_n ∫ |v|² r ds / (2 S),

with c_n = ∫ cos² nφ dφ (2π or π), which cancels in σ.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .bem import SurfaceSolution, assemble_operators, far_field, harmonic_weight, solve_surface
from .levels import sound_power_level_db
from .resample import surface_at
from .surface import RIGID_AXLE, AcousticSurface, AxleBaffle, wetted_surface

__all__ = [
    "AIR",
    "Medium",
    "ModeRadiation",
    "check_frequencies",
    "mean_square_velocity",
    "PANELS_PER_WAVELENGTH",
    "mode_far_field",
    "mode_radiation",
    "solve_mode",
    "radiated_power",
    "radiation_efficiency",
]

PANELS_PER_WAVELENGTH = 8.0


@dataclass(frozen=True)
class Medium:
    """The air the body radiates into.

    Attributes
    ----------
    density_kg_m3
        Density, kg/m^3 (1.204 at 20 °C, 101.325 kPa).
    speed_m_s
        Speed of sound, m/s (343.2 at 20 °C).
    """

    density_kg_m3: float = 1.204
    speed_m_s: float = 343.2

    @property
    def impedance(self) -> float:
        """Characteristic impedance ρc, Pa s/m."""
        return self.density_kg_m3 * self.speed_m_s

    def wavenumber(self, f_hz: float) -> float:
        """Wavenumber ω/c at ``f_hz``, rad/m."""
        return 2.0 * np.pi * f_hz / self.speed_m_s


AIR = Medium()


def radiated_power(surface: AcousticSurface, solution: SurfaceSolution) -> np.ndarray:
    """Time-averaged radiated power W = ½ ∫ Re(p v*) dS, W (per case of the solution).

    Parameters
    ----------
    surface : AcousticSurface
        The surface (m), with its normal velocities.
    solution : SurfaceSolution
        Its solved surface pressures, Pa.

    Returns
    -------
    numpy.ndarray
        Power per case, W.
    """
    weight = harmonic_weight(solution.n)
    integrand = solution.pressure * np.conj(solution.velocity) * surface.ring_area
    return 0.5 * weight * np.real(integrand.sum(axis=-1))


def mean_square_velocity(surface: AcousticSurface, n: int, velocity: np.ndarray) -> np.ndarray:
    """Space- and time-averaged ⟨v²⟩ over the whole surface, (m/s)^2 (per case).

    Parameters
    ----------
    surface : AcousticSurface
        The surface, m.
    n : int
        The harmonic (its circumferential mean of cos^2).
    velocity : numpy.ndarray
        Normal velocity amplitudes per panel (and case), m/s.

    Returns
    -------
    numpy.ndarray
        <v^2>, (m/s)^2.
    """
    weight = harmonic_weight(n)
    total = (np.abs(velocity) ** 2 * surface.ring_area).sum(axis=-1)
    return weight * total / (2.0 * surface.area_m2)


def radiation_efficiency(
    surface: AcousticSurface, solution: SurfaceSolution, medium: Medium = AIR
) -> np.ndarray:
    """σ = W / (ρ c S ⟨v²⟩) of a solved case (or cases), dimensionless; NaN for a surface that
    does not move normal to itself (a torsional mode radiates nothing).

    Parameters
    ----------
    surface : AcousticSurface
        The surface, m.
    solution : SurfaceSolution
        Its solved pressures, Pa.
    medium : Medium
        The fluid (kg/m^3, m/s).

    Returns
    -------
    numpy.ndarray
        sigma per case, dimensionless.
    """
    w = radiated_power(surface, solution)
    v2 = mean_square_velocity(surface, solution.n, solution.velocity)
    scale = medium.impedance * surface.area_m2 * v2
    still = v2 <= 1e-24 * np.max(np.abs(solution.velocity) ** 2, initial=1e-300)
    return np.where(still, np.nan, w / np.where(still, 1.0, scale))


@dataclass(frozen=True)
class ModeRadiation:
    """Radiation of a basis's modes over a sweep of frequencies.

    Attributes
    ----------
    label, n, f_mode_hz
        The modes: labels, harmonics and natural frequencies (Hz), shape (M,).
    f_hz
        Frequencies of the sweep, shape (F,), Hz.
    sigma
        Radiation efficiency of each mode's shape at each frequency, shape (M, F).
    area_m2
        Radiating surface S (wetted, rigid baffle included), m^2.
    medium
        The air.
    axle
        What filled the hub bore.
    n_panels
        Panels of the BEM at the highest frequency.
    sigma_mode
        Radiation efficiency of each mode at its own frequency, shape (M,): solved there (one
        BEM frequency per mode), not read off the sweep, whose curves oscillate between its
        points; NaN for a mode with no normal motion (a torsional mode radiates nothing).
    """

    label: tuple[str, ...]
    n: np.ndarray
    f_mode_hz: np.ndarray
    f_hz: np.ndarray
    sigma: np.ndarray
    area_m2: float
    medium: Medium
    axle: AxleBaffle
    n_panels: int
    sigma_mode: np.ndarray | None = None

    @property
    def power_per_velocity(self) -> np.ndarray:
        """W / ⟨v²⟩ = ρ c S σ, shape (M, F), W/(m/s)^2."""
        return self.medium.impedance * self.area_m2 * self.sigma

    @property
    def lw_per_velocity_db(self) -> np.ndarray:
        """Sound power level for ⟨v²⟩ = 1 (m/s)^2, dB re 1e-12 W, shape (M, F)."""
        return sound_power_level_db(np.maximum(self.power_per_velocity, 1e-300))

    def sigma_at(self, f_hz: np.ndarray) -> np.ndarray:
        """σ of each mode at one frequency each, interpolated in log σ, log f between the sweep's
        points (for a curve's look; a mode's own value is :attr:`sigma_mode`, solved).

        Parameters
        ----------
        f_hz : numpy.ndarray
            One frequency per mode, Hz.

        Returns
        -------
        numpy.ndarray
            (M,) radiation efficiencies, dimensionless.
        """
        f_hz = np.broadcast_to(np.asarray(f_hz, float), self.n.shape)
        lf = np.log(self.f_hz)
        ls = np.log(np.maximum(self.sigma, 1e-300))
        return np.array([np.exp(np.interp(np.log(f), lf, row)) for f, row in zip(f_hz, ls)])


def check_frequencies(f_hz: Sequence[float]) -> np.ndarray:
    """Frequencies as a sorted array, or an InputError naming the bad one.

    Parameters
    ----------
    f_hz : sequence of float
        Frequencies, Hz; each finite and positive.

    Returns
    -------
    numpy.ndarray
        Sorted, Hz.
    """
    f = np.atleast_1d(np.asarray(f_hz, float))
    if f.size == 0 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise InputError(
            f"sound frequencies: {f_hz!r} must be positive and finite, Hz; give f > 0."
        )
    return np.sort(f)


def mode_radiation(
    basis,
    f_hz: Sequence[float],
    modes: Sequence[int] | None = None,
    axle: AxleBaffle = RIGID_AXLE,
    medium: Medium = AIR,
    panels_per_wavelength: float = PANELS_PER_WAVELENGTH,
    progress: Callable[[int, int], None] | None = None,
    surface: AcousticSurface | None = None,
) -> ModeRadiation:
    """σ(f) of the basis's modes (rigid-body modes left out) over the frequencies ``f_hz``.

    Parameters
    ----------
    basis
        A wheel or wheelset :class:`~femodal.basis.modal.ModalBasis`.
    f_hz
        Frequencies, Hz (> 0).
    modes
        Mode indices; None: every mode with a frequency above 1 Hz.
    axle
        What fills a wheel's hub bore (:class:`~femodal.sound.surface.AxleBaffle`).
    medium
        The air.
    panels_per_wavelength
        Panels per acoustic wavelength at the highest frequency.
    progress
        Called with (frequencies done, frequencies) after each frequency: the sweep's, then one
        per mode at the mode's own frequency.
    surface
        One wetted surface for every frequency (default: at each frequency its own,
        :func:`~femodal.sound.resample.surface_at`: the FE boundary resampled to
        ``panels_per_wavelength`` panels per wavelength, no longer than the geometry's scale).

    Returns
    -------
    ModeRadiation
        σ of each mode at each frequency.
    """
    f = check_frequencies(f_hz)
    index = np.flatnonzero(basis.f_hz > 1.0) if modes is None else np.asarray(list(modes), int)
    if index.size == 0:
        raise InputError("sound modes: the basis has no elastic mode to radiate.")
    sigma = np.empty((len(index), len(f)))
    for j, fj in enumerate(f):
        here = _sigma_at(
            basis, index, fj, sigma[:, j], axle, medium, panels_per_wavelength, surface
        )
        if progress is not None:
            progress(j + 1, len(f) + len(index))
    # each mode at its own frequency: the curves oscillate between the sweep's points
    own = np.empty(len(index))
    for i in range(len(index)):
        f_own = float(basis.f_hz[index[i]])
        _sigma_at(
            basis,
            index[i : i + 1],
            f_own,
            own[i : i + 1],
            axle,
            medium,
            panels_per_wavelength,
            surface,
        )
        if progress is not None:
            progress(len(f) + i + 1, len(f) + len(index))
    area = (surface if surface is not None else wetted_surface(basis, 0.05, axle)).area_m2
    return ModeRadiation(
        label=tuple(basis.label[i] for i in index),
        n=basis.n[index],
        f_mode_hz=basis.f_hz[index],
        f_hz=f,
        sigma=sigma,
        area_m2=area,
        medium=medium,
        axle=axle,
        n_panels=here.n_panels,
        sigma_mode=own,
    )


def _sigma_at(basis, index, f_hz, out, axle, medium, panels_per_wavelength, surface):
    """σ of the modes ``index`` at ``f_hz`` into ``out``; returns the surface solved on."""
    here = (
        surface
        if surface is not None
        else surface_at(basis, f_hz, axle, panels_per_wavelength, medium.speed_m_s)
    )
    n = basis.n[index]
    harmonics = np.unique(n)
    u = here.normal_displacement(basis.shapes[index])
    ops = assemble_operators(here, medium.wavenumber(f_hz), harmonics)
    for h in harmonics:
        rows = np.flatnonzero(n == h)
        v = 2j * np.pi * f_hz * u[rows]
        solution = solve_surface(here, ops, int(h), v, f_hz, medium.density_kg_m3)
        out[rows] = radiation_efficiency(here, solution, medium)
    return here


def solve_mode(
    surface: AcousticSurface, shape: np.ndarray, n: int, f_hz: float, medium: Medium = AIR
) -> SurfaceSolution:
    """Surface pressure of one mode shape moving at ``f_hz`` with unit modal velocity.

    Parameters
    ----------
    surface
        The wetted surface.
    shape
        The mode's section shape (U_r, U_theta, U_z) at the nodes, shape (n_nodes, 3).
    n
        Its harmonic.
    f_hz
        Frequency, Hz.
    medium
        The air.

    Returns
    -------
    SurfaceSolution
        Pressure (Pa) and normal velocity (m/s) per panel, for a modal velocity of 1 m/s kg^1/2.
    """
    ops = assemble_operators(surface, medium.wavenumber(f_hz), [n])
    v = 2j * np.pi * f_hz * surface.normal_displacement(shape[None])[0]
    return solve_surface(surface, ops, n, v, f_hz, medium.density_kg_m3)


def mode_far_field(
    surface: AcousticSurface,
    shape: np.ndarray,
    n: int,
    f_hz: float,
    theta: np.ndarray,
    medium: Medium = AIR,
) -> tuple[np.ndarray, float]:
    """Far field of one mode shape at ``f_hz``, for a unit modal velocity amplitude.

    Parameters
    ----------
    surface
        The wetted surface.
    shape
        The mode's section shape (U_r, U_theta, U_z) at the nodes, shape (n_nodes, 3).
    n
        Its harmonic.
    f_hz
        Frequency, Hz.
    theta
        Polar angles from the axle's +z axis, rad, shape (A,).
    medium
        The air.

    Returns
    -------
    tuple
        F(ϑ) (Pa m, complex, shape (A,): p → F e^{-ikρ}/ρ cos nφ) and σ at ``f_hz``.
    """
    solution = solve_mode(surface, shape, n, f_hz, medium)
    far = far_field(surface, solution, theta, medium.wavenumber(f_hz))
    return far, float(radiation_efficiency(surface, solution, medium))
