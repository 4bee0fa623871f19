"""What a squeal scenario returns: the stability analyses and the two-mode map (SI units)."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np

from ..contact.point import ContactPoint
from .cea import CEAResult
from .nyquist import NyquistResult

__all__ = ["SquealResult", "TwoModeStudy"]


@dataclass(frozen=True)
class SquealResult:
    """What a squeal scenario found.

    Attributes
    ----------
    scenario : SquealScenario
        The scenario run, with its contacts resolved (from the profiles where asked).
    contacts : tuple of ContactPoint
        The linearised contact points.
    cea : CEAResult
        Complex eigenvalues, unstable roots with growth rates (1/s) and mechanisms.
    nyquist : NyquistResult
        Open-loop crossings with loop gains and the responsible wheel modes.
    rail_fit_notes : tuple of str
        Notes on the rail model's fit (dB rms).
    """

    scenario: Any  # a SquealScenario: that module builds this one, not the other way
    contacts: tuple[ContactPoint, ...]
    cea: CEAResult
    nyquist: NyquistResult
    rail_fit_notes: tuple[str, ...] = field(default=())

    @property
    def job(self) -> Any:
        """The scenario (the name a job file's reader knows it by)."""
        return self.scenario

    def to_dict(self) -> dict:
        """Plain values for JSON: the scenario, the contacts and both analyses."""
        return {
            "job": asdict(self.scenario),
            "contacts": [
                {
                    "name": c.name,
                    "mu": list(map(float, c.mu)),
                    "dmu_dgamma": np.asarray(c.dmu_dgamma).tolist(),
                    "dmu_dN": list(map(float, c.dmu_dN)),
                }
                for c in self.contacts
            ],
            "cea": self.cea.to_dict(),
            "nyquist": self.nyquist.to_dict(),
            "rail_fit_notes": list(self.rail_fit_notes),
        }


@dataclass(frozen=True)
class TwoModeStudy:
    """The two-mode model of two wheel modes at a contact, over friction and lateral offset.

    Attributes
    ----------
    labels : tuple of str
        The two mode labels.
    contact_angle_deg : float
        Contact angle of the contact used, degrees.
    mu : ndarray
        Friction coefficients of the map.
    offset_m : ndarray
        Lateral contact offsets of the map, m.
    unstable : ndarray of bool
        (len(mu), len(offset_m)) stability map.
    critical : dict
        For "positive" and "negative" friction: None (stable up to |mu| = 1) or
        ``{"mu": float, "f_hz": float}``.
    """

    labels: tuple[str, str]
    contact_angle_deg: float
    mu: np.ndarray
    offset_m: np.ndarray
    unstable: np.ndarray
    critical: dict
