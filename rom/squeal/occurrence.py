"""Statistical squeal occurrence (docs/theory/studies.md#occurrence; Castellini et al.), SI units.

For a scenario (nominal contact points, speed, friction), ``n`` variants are drawn by
perturbing the contact parameters: speed, normal load, creepages and contact angle by a
relative +-20 % (uniform), the lateral contact position by +-5 mm, mu0 in [0.2, 0.7], Polach
A in [0.1, 0.5] and B in [0.5, 1] s/m. Each variant is linearised (Polach friction by
default) and analysed with the Nyquist loop; a variant counts once in every one-third-octave
band that holds one of its unstable frequencies; P_b = 100 N_unstable,b / N_total.

Near-zero nominal values (spin creepage, a contact angle close to 0 degrees) hardly vary
under a relative perturbation (docs/theory/studies.md#occurrence): :class:`Variation` accepts
absolute
half-ranges for them.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, replace
from typing import Sequence

import numpy as np

from femodal.basis.modal import ModalBasis
from femodal.sound.levels import third_octave_edges

from ..contact.inputs import ContactInput, FrictionInput, linear_contact
from ..wheel_rom import wheel_rom
from .nyquist import nyquist
from .sources import rail_at_contacts

__all__ = [
    "Variation",
    "Variant",
    "third_octave_bands",
    "draw_variants",
    "variant_unstable_hz",
    "occurrence",
    "band_counts",
]


@dataclass(frozen=True, kw_only=True)
class Variation:
    """Ranges of the variants (docs/theory/studies.md#occurrence defaults).

    Attributes
    ----------
    relative
        Half-range of the uniform relative perturbation of speed, normal load, creepages and
        contact angle (0.2: +-20 %).
    lateral_shift_m
        Half-range of the lateral contact position, m.
    mu0
        Range [low, high] of the friction coefficient.
    polach_A, polach_B_s_per_m
        Ranges [low, high] of Polach's A (1) and B (s/m).
    spin_absolute_per_m
        Absolute half-range added to the spin creepage, 1/m (near-zero nominal spin).
    angle_absolute_deg
        Absolute half-range added to the contact angle, degrees (a near-zero nominal angle).
    """

    relative: float = 0.2
    lateral_shift_m: float = 0.005
    mu0: tuple[float, float] = (0.2, 0.7)
    polach_A: tuple[float, float] = (0.1, 0.5)
    polach_B_s_per_m: tuple[float, float] = (0.5, 1.0)
    spin_absolute_per_m: float = 0.0
    angle_absolute_deg: float = 0.0


@dataclass(frozen=True)
class Variant:
    """One drawn set of contact conditions.

    Attributes
    ----------
    speed_m_s : float
        Speed, m/s.
    contacts : tuple of ContactInput
        The contacts (m, degrees, N).
    friction : FrictionInput
        The friction (dimensionless coefficients).
    """

    speed_m_s: float
    contacts: tuple[ContactInput, ...]
    friction: FrictionInput

    def to_dict(self) -> dict:
        """Plain values for JSON."""
        return {
            "speed_m_s": self.speed_m_s,
            "contacts": [asdict(c) for c in self.contacts],
            "friction": asdict(self.friction),
        }


def third_octave_bands(f_min_hz: float = 500.0, f_max_hz: float = 5000.0) -> np.ndarray:
    """⅓-octave bands (IEC 61260-1, base 10: centres 1000 10^(k/10) Hz, edges f_c 10^(±1/20))
    from the one nearest ``f_min_hz`` to the one nearest ``f_max_hz``, shape (n, 3): (lower,
    centre, upper) (:func:`femodal.sound.levels.third_octave_edges`).

    Parameters
    ----------
    f_min_hz, f_max_hz : float
        The range, Hz.

    Returns
    -------
    numpy.ndarray
        (n, 3) lower, centre and upper frequencies, Hz.
    """
    return third_octave_edges(f_min_hz, f_max_hz)


def draw_variants(
    speed_m_s: float,
    contacts: Sequence[ContactInput],
    friction: FrictionInput,
    n: int,
    seed: int,
    variation: Variation = Variation(),
) -> list[Variant]:
    """``n`` variants from ``np.random.default_rng(seed)`` (independent uniform draws; the same
    seed gives the same variants in any order of evaluation).

    Parameters
    ----------
    speed_m_s : float
        Nominal speed, m/s.
    contacts : sequence of ContactInput
        Nominal contacts (SI).
    friction : FrictionInput
        Nominal friction.
    n : int
        Variants.
    seed : int
        Seed of the generator.
    variation : Variation
        The ranges drawn from (relative shares, m, degrees).

    Returns
    -------
    list of Variant
        The variants (SI).
    """
    rng = np.random.default_rng(seed)
    rel = variation.relative

    def scale(x):
        return x * (1 + rng.uniform(-rel, rel))

    out = []
    for _ in range(n):
        speed = scale(speed_m_s)
        drawn = []
        for c in contacts:
            g1, g2, g6 = c.creepage
            g6 = scale(g6) + (
                rng.uniform(-1, 1) * variation.spin_absolute_per_m
                if variation.spin_absolute_per_m
                else 0.0
            )
            angle = scale(c.contact_angle_deg) + (
                rng.uniform(-1, 1) * variation.angle_absolute_deg
                if variation.angle_absolute_deg
                else 0.0
            )
            load = scale(c.normal_load_n)
            hertz = (load / c.normal_load_n) ** (1 / 3)  # a, b and k_H grow as N^(1/3)
            offset = (
                c.offset_m[0],
                c.offset_m[1] + rng.uniform(-variation.lateral_shift_m, variation.lateral_shift_m),
                c.offset_m[2],
            )
            drawn.append(
                replace(
                    c,
                    normal_load_n=load,
                    creepage=(scale(g1), scale(g2), g6),
                    contact_angle_deg=angle,
                    offset_m=offset,
                    semi_axes_m=tuple(hertz * a for a in c.semi_axes_m),
                    k_hertz_n_per_m=hertz * c.k_hertz_n_per_m,
                )
            )
        fr = replace(
            friction,
            law="polach",
            mu0=rng.uniform(*variation.mu0),
            polach_A=rng.uniform(*variation.polach_A),
            polach_B_s_per_m=rng.uniform(*variation.polach_B_s_per_m),
        )
        out.append(Variant(speed_m_s=speed, contacts=tuple(drawn), friction=fr))
    return out


def variant_unstable_hz(
    basis: ModalBasis,
    variant: Variant,
    rail,
    *,
    side: str = "right",
    f_min_hz: float = 400.0,
    f_max_hz: float = 5700.0,
    n_base: int = 800,
) -> list[float]:
    """Unstable frequencies (Hz) of one variant: Nyquist crossings with loop gain above one.
    ``rail`` is a one-point rail model (e.g. :func:`rom.rail_rom.track_rom`), None for a rigid
    rail.

    Parameters
    ----------
    basis : ModalBasis
        The wheel's basis (Hz, kg^-1/2).
    variant : Variant
        The conditions.
    rail : ModalModel or None
        A one-point rail model; None for a rigid rail.
    side : str
        The wheel.
    f_min_hz, f_max_hz : float
        The band, Hz.
    n_base : int
        Log-spaced grid points.

    Returns
    -------
    list of float
        Unstable frequencies, Hz.
    """
    contacts = tuple(
        linear_contact(c, variant.friction, variant.speed_m_s) for c in variant.contacts
    )
    wheel = wheel_rom(
        basis,
        f_min_hz=0.5 * f_min_hz,
        f_max_hz=min(1.3 * f_max_hz, basis.f_max_hz),
        contacts=contacts,
        side=side,
        speed_m_s=variant.speed_m_s,
    ).model
    rail_model = rail_at_contacts(rail, contacts) if rail is not None else None
    result = nyquist(wheel, rail_model, contacts, f_min_hz, f_max_hz, n_base=n_base)
    return sorted(c.f_hz for c in result.unstable)


def band_counts(unstable_hz: Sequence[Sequence[float]], bands: np.ndarray) -> np.ndarray:
    """Variants with at least one unstable frequency in each band (counted once per band).

    Parameters
    ----------
    unstable_hz : sequence of sequence of float
        Each variant's unstable frequencies, Hz.
    bands : numpy.ndarray
        (n, 3) band edges and centres, Hz.

    Returns
    -------
    numpy.ndarray
        (n,) counts (dimensionless).
    """
    counts = np.zeros(len(bands), dtype=int)
    for freqs in unstable_hz:
        f = np.asarray(freqs)
        counts += np.array([np.any((f >= lo) & (f < hi)) for lo, _, hi in bands], dtype=int)
    return counts


def occurrence(
    unstable_hz: Sequence[Sequence[float]], bands: np.ndarray | None = None
) -> np.ndarray:
    """P_b = 100 N_unstable,b / N_total per band, percent.

    Parameters
    ----------
    unstable_hz : sequence of sequence of float
        Each variant's unstable frequencies, Hz.
    bands : numpy.ndarray, optional
        (n, 3) bands, Hz; default 500 Hz to 5 kHz.

    Returns
    -------
    numpy.ndarray
        (n,) P_b, percent (dimensionless).
    """
    bands = third_octave_bands() if bands is None else bands
    return 100.0 * band_counts(unstable_hz, bands) / max(len(unstable_hz), 1)
