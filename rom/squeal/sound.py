"""From squeal to sound: a limit cycle's modal velocities radiated by the axisymmetric BEM into
sound power and ⅓-octave spectra at microphones (:mod:`femodal.sound`).

The last half of the time history gives the complex amplitude of every wheel coordinate at the
limit cycle's fundamental and overtones (a Hann-windowed Fourier sum at each tone). Rail and
axle radiation are not counted (docs/theory/sound.md#squeal). Without a time domain,
:func:`saturation_sound` estimates the level of one mode squealing at the saturation amplitude.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...basis.modal import ModalBasis
from ...errors import InputError
from ...sound import (
    AcousticSurface,
    BandSpectrum,
    SoundSpec,
    band_spectrum,
    check_microphones,
    level_db,
    radiate_tone,
    sound_power_level_db,
    wetted_surface,
    wheel_coordinates,
)
from ...sound.levels import P_REF, W_REF
from ...sound.radiation import PANELS_PER_WAVELENGTH
from ...sound.resample import surface_at
from ...wheelset.basis import is_wheelset_basis
from .timedomain import LimitCycle, TimeHistory

__all__ = [
    "SaturationSound",
    "SquealSound",
    "microphone_points",
    "saturation_sound",
    "squeal_sound",
    "tone_amplitudes",
]


def tone_amplitudes(history: TimeHistory, f_hz: float, window_s: float | None = None) -> np.ndarray:
    """Complex amplitude of each wheel coordinate's velocity at ``f_hz`` over the last window.

    Parameters
    ----------
    history
        A time history with the wheel's modal velocities.
    f_hz
        The tone, Hz.
    window_s
        Length of the window at the end of the history, s (default: its last half).

    Returns
    -------
    numpy.ndarray
        Amplitudes V such that q'(t) ≈ Re(V e^{iωt}), shape (n_wheel_modes,), m/s kg^1/2.
    """
    if history.wheel_modal_velocity is None:
        raise InputError("the time history has no modal velocities (simulate it again).")
    t = history.t
    n = int(round((window_s if window_s is not None else 0.5 * (t[-1] - t[0])) / (t[1] - t[0])))
    w = np.hanning(n)
    phase = np.exp(-2j * np.pi * f_hz * t[-n:])
    return 2.0 * (w * phase) @ history.wheel_modal_velocity[-n:] / w.sum()


@dataclass(frozen=True)
class SquealSound:
    """The sound of a squeal limit cycle.

    Attributes
    ----------
    f_hz
        Tones: the fundamental and its overtones, Hz, shape (K,).
    power_w
        Radiated sound power of each tone, W, shape (K,).
    mean_square_pa2
        p_rms² of each tone at each microphone, Pa², shape (microphones, K).
    microphones
        Microphone names.
    spectra
        ⅓-octave spectrum at each microphone (dB re 2e-5 Pa, and dB(A)).
    power_spectrum
        ⅓-octave sound power spectrum (dB re 1e-12 W, and A-weighted).
    """

    f_hz: np.ndarray
    power_w: np.ndarray
    mean_square_pa2: np.ndarray
    microphones: tuple[str, ...]
    spectra: BandSpectrum
    power_spectrum: BandSpectrum

    @property
    def lw_db(self) -> float:
        """Total sound power level, dB re 1e-12 W."""
        return float(sound_power_level_db(self.power_w.sum()))

    def rows(self) -> list[dict]:
        """One row per tone: frequency, Lw and SPL at each microphone (for sound.csv)."""
        spl = level_db(np.maximum(self.mean_square_pa2, 1e-300) / P_REF**2)
        return [
            {
                "f_hz": float(f),
                "lw_db": float(sound_power_level_db(w)),
                **{f"spl_db {m}": float(spl[i, k]) for i, m in enumerate(self.microphones)},
            }
            for k, (f, w) in enumerate(zip(self.f_hz, self.power_w))
        ]


def microphone_points(
    basis: ModalBasis, spec: SoundSpec, surface: AcousticSurface | None = None
) -> np.ndarray:
    """The microphones' (r, z) in the basis's frame, checked to be in the air.

    Parameters
    ----------
    basis
        A wheel basis (z = 0 at its tape circle) or a wheelset basis (z = 0 at the track
        centre).
    spec
        The microphones and the axle.
    surface
        The wetted surface (default: built here, coarse: only its outline matters).

    Returns
    -------
    numpy.ndarray
        Shape (microphones, 2), m; an InputError for one inside the body.
    """
    surface = surface if surface is not None else wetted_surface(basis, 0.05, spec.axle)
    lateral = 0.0 if is_wheelset_basis(basis) else spec.wheel_lateral_m
    places = [wheel_coordinates(m, basis.nominal_radius_m, lateral) for m in spec.microphones]
    points = np.array([(r, z) for r, z, _ in places])
    check_microphones(zip(spec.microphones, points), surface.contains)
    return points


def _radiate(basis: ModalBasis, modes, velocity, f_hz: float, points, spec: SoundSpec):
    """The tone of ``modes`` moving with modal ``velocity`` at ``f_hz``, on the surface of that
    frequency (:func:`femodal.sound.resample.surface_at`)."""
    medium = spec.medium
    surface = surface_at(basis, f_hz, spec.axle, PANELS_PER_WAVELENGTH, medium.speed_m_s)
    return radiate_tone(
        surface, basis.shapes[modes], basis.n[modes], velocity, f_hz, points, medium
    )


def squeal_sound(
    basis: ModalBasis, history: TimeHistory, cycle: LimitCycle, spec: SoundSpec
) -> SquealSound:
    """Radiate a limit cycle's tones from the wheel's surface.

    Parameters
    ----------
    basis
        The basis the wheel ROM was built from.
    history
        The time history (with the wheel's modal velocities and coordinates).
    cycle
        Its limit cycle (the fundamental frequency).
    spec
        Microphones, bands, axle and air.

    Returns
    -------
    SquealSound
        Power and spectra.
    """
    spec.check()
    # residual-flexibility coordinates (no basis index) stand for static deformation: not
    # radiated
    modes = sorted({m.basis_index for m in history.wheel_modes if m.basis_index is not None})
    if not modes:
        raise InputError("[sound] needs a wheel ROM built from a basis (not a mode table).")
    f_tones = cycle.f_hz * np.arange(1, spec.harmonics + 1)
    f_tones = f_tones[f_tones <= spec.f_max_hz * 2 ** (1 / 6)]
    points = microphone_points(basis, spec)
    power, mean_square = [], []
    for f in f_tones:
        amplitude = tone_amplitudes(history, f)
        velocity = np.zeros((len(modes), 2), complex)
        for coordinate, mode_id in enumerate(history.wheel_modes):
            if mode_id.basis_index is None:
                continue
            member = 1 if mode_id.member == "II" else 0
            velocity[modes.index(mode_id.basis_index), member] += amplitude[coordinate]
        tone = _radiate(basis, modes, velocity, f, points, spec)
        power.append(tone.total_power_w)
        mean_square.append(tone.mean_square_pa2)
    power = np.array(power)
    mean_square = np.array(mean_square).T
    return SquealSound(
        f_hz=f_tones,
        power_w=power,
        mean_square_pa2=mean_square,
        microphones=tuple(m.name for m in spec.microphones),
        spectra=band_spectrum(f_tones, mean_square, P_REF**2, spec.f_min_hz, spec.f_max_hz),
        power_spectrum=band_spectrum(f_tones, power, W_REF, spec.f_min_hz, spec.f_max_hz),
    )


@dataclass(frozen=True)
class SaturationSound:
    """A squeal level estimated without the time domain: one mode at saturation.

    Attributes
    ----------
    label, f_hz
        The squealing mode and its frequency, Hz.
    contact_velocity_m_s
        The lateral contact velocity amplitude assumed (the steady lateral creep velocity), m/s.
    lw_db
        Sound power level, dB re 1e-12 W.
    spl_dba
        A-weighted level at each microphone, dB(A) (a tone: its band's weight).
    """

    label: str
    f_hz: float
    contact_velocity_m_s: float
    lw_db: float
    spl_dba: tuple[float, ...]


def saturation_sound(
    basis: ModalBasis,
    index: int,
    lateral_shape: float,
    contact_velocity_m_s: float,
    spec: SoundSpec = SoundSpec(),
) -> SaturationSound:
    """The sound of mode ``index`` squealing at the saturation amplitude.

    A falling-friction squeal stops growing where the oscillation reaches the steady sliding
    velocity: the contact sticks for part of each cycle and the energy input levels off. The
    lateral contact velocity amplitude is then about the lateral creep velocity |γ₂| V
    (docs/theory/sound.md#saturation). This is an estimate of the order of the level, for
    studies that run no time domain.

    Parameters
    ----------
    basis
        The wheel's basis.
    index
        The squealing mode.
    lateral_shape
        Its lateral displacement at the contact per unit modal coordinate, m kg^-1/2
        (:func:`femodal.basis.mobility.contact_shapes`, column 2).
    contact_velocity_m_s
        Lateral contact velocity amplitude, m/s.
    spec
        Microphones, axle and air.

    Returns
    -------
    SaturationSound
        Lw and the A-weighted level at each microphone.
    """
    if not abs(lateral_shape) > 0:
        raise InputError(f"mode {basis.label[index]} does not move the contact laterally.")
    f = float(basis.f_hz[index])
    modal = np.array([[contact_velocity_m_s / abs(lateral_shape), 0.0]], complex)
    tone = _radiate(basis, [index], modal, f, microphone_points(basis, spec), spec)
    spectra = band_spectrum([f], tone.mean_square_pa2[:, None], P_REF**2, 12.5, 20_000.0)
    return SaturationSound(
        label=basis.label[index],
        f_hz=f,
        contact_velocity_m_s=float(contact_velocity_m_s),
        lw_db=float(sound_power_level_db(tone.total_power_w)),
        spl_dba=tuple(float(v) for v in spectra.total_dba),
    )
