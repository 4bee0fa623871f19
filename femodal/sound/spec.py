"""What a user asks of the sound: microphones, bands, the axle in the bore, the air."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import InputError
from .microphones import TRACKSIDE_2_5M, WHEEL_LATERAL_M, Microphone
from .radiation import AIR, Medium
from .surface import RIGID_AXLE, AxleBaffle

__all__ = ["SoundSpec"]


@dataclass(frozen=True)
class SoundSpec:
    """The ``[sound]`` of a job.

    Attributes
    ----------
    microphones
        Where the pressure is wanted (default: 2.5 m from the track centre, 1.2 m high).
    f_min_hz, f_max_hz
        First and last nominal ⅓-octave band centres of the spectra, Hz.
    harmonics
        Tones of a limit cycle counted: its fundamental and the overtones up to this multiple.
    axle
        What fills the wheel's hub bore.
    medium
        The air.
    wheel_lateral_m
        Lateral distance of the wheel's tape circle from the track centre, m.
    """

    microphones: tuple[Microphone, ...] = (TRACKSIDE_2_5M,)
    f_min_hz: float = 50.0
    f_max_hz: float = 10_000.0
    harmonics: int = 3
    axle: AxleBaffle = RIGID_AXLE
    medium: Medium = AIR
    wheel_lateral_m: float = WHEEL_LATERAL_M

    def check(self) -> "SoundSpec":
        """Every value in range, or an InputError naming the field."""
        if not 12.5 <= self.f_min_hz < self.f_max_hz <= 20_000.0:
            raise InputError(
                f"[sound] f_min_hz = {self.f_min_hz}, f_max_hz = {self.f_max_hz}: need "
                "12.5 <= f_min_hz < f_max_hz <= 20000 (Hz)."
            )
        if not (isinstance(self.harmonics, int) and 1 <= self.harmonics <= 10):
            raise InputError(f"[sound] harmonics = {self.harmonics!r}: give an integer 1..10.")
        if not self.microphones:
            raise InputError("[sound] microphones: give at least one [[sound.microphones]].")
        for k, mic in enumerate(self.microphones):
            for key in ("distance_m", "height_m", "along_m"):
                if not math.isfinite(getattr(mic, key)):
                    raise InputError(
                        f"[sound.microphones[{k}]] {key} = {getattr(mic, key)!r} must be a finite "
                        "distance in metres."
                    )
        for value, name in (
            (self.medium.density_kg_m3, "density_kg_m3"),
            (self.medium.speed_m_s, "speed_m_s"),
        ):
            if not value > 0:
                raise InputError(f"[sound] {name} = {value}: must be > 0.")
        return self
