"""Automatic classification of wheel modes: n, family, nodal circles m and label.

Family, ``rule="energy"`` (solid wheels): a mode is *axial* when most of its kinetic
energy is axial (out of plane); otherwise *radial* or *circumferential* by the larger
in-plane component at the contact point. ``rule="contact"`` (resilient wheels,
docs/theory/conventions.md#directions, after Castellini et al.): the largest contact-point component
decides. n = 0
torsional modes are circumferential under both rules. In a multi-material section a mode whose
kinetic energy lies mostly (``LAYER_ENERGY_SHARE``) in a soft layer (Young's modulus below
``SOFT_LAYER_RATIO`` of the stiffest material's) is a *layer* mode labelled ``(n,layer)``; the
component energy shares that decide the other families count the stiff parts only. Nodal circles m
are the sign changes of the axial displacement along
the section's radial mid-line through hub, web, rim and flange (from the bore up to the flange
tip), ignoring amplitudes below ``ZERO_SHARE`` of the mode's largest displacement anywhere. A
line that stopped at the contact radius missed the node of (n,2), (n,3) modes that lies in the
rim, so their count flipped with the mesh.

The out-of-plane family is a ladder: per n, (n,0), (n,1), ... in frequency order.
:func:`fill_ladder` gives a missing rung to the in-plane *repeat* (a second (n,r) or (n,c) of
the same n) that lies between its neighbouring rungs and has the most axial energy (at least
``LADDER_AXIAL_SHARE``): on curved-web wheels the low (n,1) and (n,r) mix, and energy alone cannot
tell them apart.

Each label carries a *confidence* in [0, 1], the margin of the decision that made it: for the
energy rule ``|2 a - 1|`` with ``a`` the axial energy share, averaged with the rim fit's margin
where the rim agrees and reduced by it where it does not (and, for in-plane modes, the margin of
the radial/circumferential split, whichever is smaller); for the contact rule the normalised gap
between the two largest contact components; for layer and centre modes ``|2 l - 1|`` with ``l``
the region's kinetic share. Labels below ``LOW_CONFIDENCE`` are
mixed modes whose label a reader should not trust blindly; ``reason`` says which rule decided.

The in-plane family (radial or circumferential) is decided by the *rim's rigid-body motion*, not by
the contact point alone: the rim (nodes within ``RIM_DEPTH_SHARE`` of the bore-to-contact
distance below the contact radius, flange included) is fitted, mass-weighted, with a rigid motion
of its cross-section: translations a_r, a_theta, a_z and rotations. A radial mode translates the rim
radially, a circumferential one circumferentially. The fit's shares and the share of the rim's
motion it explains are recorded as evidence (:data:`EVIDENCE`).

The ladder is one-to-one: per n the axial modes in frequency order are (n,0), (n,1), ... The
counted nodal circles are kept as evidence; where the count and the rung differ (at high n the
node of (n,1) sits in the hub where the amplitude is below the threshold) the rung wins and the
reason is ``ladder``. In a resilient wheel a mode whose kinetic energy lies mostly in a stiff part
other than the one carrying the contact point (the wheel centre) is a *centre* mode ``(n,centre)``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Literal

import numpy as np

from ..deprecation import moved_names
from ..errors import InputError
from ..geometry.section import Section
from .evidence import count_nodal_circles
from .labels import mode_label

if TYPE_CHECKING:  # the measurements are plain data; the FE solve makes them
    from ..fe.measures import ModeMeasures

__all__ = [
    "ModeClass",
    "classify_mode",
    "EVIDENCE",
    "count_nodal_circles",
    "FamilyRule",
    "family_rule_for",
]

FamilyRule = Literal["energy", "contact"]
AXIAL_ENERGY_SHARE = 0.5
LAYER_ENERGY_SHARE = 0.5
LOW_CONFIDENCE = 0.1
CONTACT_AXIAL_SHARE = 0.5
"""Where the energy rule cannot tell (margin below :data:`LOW_CONFIDENCE`), a mode whose contact
point moves at least this share (squared) axially, with the rim rocking out of plane, is axial."""
CENTRE_ENERGY_SHARE = 0.5
EVIDENCE = (
    "nodal_circles_counted",
    "rim_rigid_share",
    "rim_radial",
    "rim_circumferential",
    "rim_axial",
    "rim_rotation",
    "kinetic_hub",
    "kinetic_web",
    "kinetic_rim",
    "strain_hub",
    "strain_web",
    "strain_rim",
    "continuity_mac",
)
"""Names of the per-mode evidence columns (ModeClass.evidence, basis.h5 /modes/label_evidence)."""


@dataclass(frozen=True, kw_only=True)
class ModeClass:
    """Classification of one mode.

    Attributes
    ----------
    family
        ``"axial"``, ``"radial"``, ``"circumferential"``, ``"layer"``, ``"centre"`` or ``"rigid"``.
    m
        Nodal circles for axial modes, -1 otherwise.
    label
        ``"(2,0)"``, ``"(3,r)"``, ``"(0,c)"``, ``"(4,layer)"``, ``"(1,centre)"``, ``"rigid"``.
    energy_share
        Kinetic-energy share of (radial, circumferential, axial) motion of the stiff
        (non-layer) parts, sums to 1.
    contact_share
        Share of (axial, radial, circumferential) squared displacement at the contact point.
    """

    family: str
    m: int
    label: str
    energy_share: tuple[float, float, float]
    contact_share: tuple[float, float, float]
    region_kinetic: tuple[float, ...] = ()
    """Kinetic-energy share of each region, in the operators' region order; sums to 1."""
    region_strain: tuple[float, ...] = ()
    """Strain-energy share of each region, in the same order; sums to 1 (zeros for rigid modes)."""
    confidence: float = 1.0
    """Margin of the deciding rule, 0 (a tie) to 1 (clear-cut)."""
    reason: str = "energy"
    """Which rule decided: ``energy``, ``contact``, ``torsion``, ``layer``, ``centre``, ``ladder``,
    ``repeat`` or ``rigid``."""
    evidence: tuple[float, ...] = ()
    """The values named by :data:`EVIDENCE`: counted nodal circles, the share of the rim's motion a
    rigid-body fit explains, that fit's radial, circumferential, axial and rotation shares, the
    kinetic and strain energy shares of hub, web and rim, and the MAC with the same rung at n - 1
    (NaN where not compared)."""


def classify_mode(
    measures: ModeMeasures,
    n: int,
    f_hz: float,
    *,
    rule: FamilyRule = "energy",
    soft: tuple[str, ...] = (),
    centre: tuple[str, ...] = (),
) -> ModeClass:
    """Classify one mode from what the solve measured on it.

    Parameters
    ----------
    measures : ModeMeasures
        The mode's energies, contact motion, rim fit and mid-line profile
        (:func:`femodal.fe.measures.measure_mode`), SI.
    n : int
        The harmonic.
    f_hz : float
        The mode's frequency, Hz (0 for a rigid-body mode).
    rule : {"energy", "contact"}
        The family rule (:func:`family_rule_for`).
    soft : tuple of str
        The soft-layer regions (a layer mode has most of its kinetic energy there).
    centre : tuple of str
        The stiff regions that do not carry the contact point (a resilient wheel's centre).

    Returns
    -------
    ModeClass
        Family, nodal circles, label, confidence and evidence (dimensionless shares).
    """
    names = list(measures.region_names)
    shares = _shares(measures)
    if f_hz == 0.0:
        return ModeClass(
            family="rigid", m=-1, label=mode_label(0, "rigid"), reason="rigid", **shares
        )
    kinetic = shares["region_kinetic"] or (1.0,)
    for family, regions, threshold in (
        ("layer", soft, LAYER_ENERGY_SHARE),
        ("centre", centre, CENTRE_ENERGY_SHARE),
    ):
        share = sum(k for name, k in zip(names, kinetic) if name in regions)
        if share >= threshold:
            return ModeClass(
                family=family,
                m=-1,
                label=mode_label(n, family),
                reason=family,
                confidence=abs(2 * share - 1),
                **shares,
            )
    rim_fit = shares["evidence"][1:6] if measures.rim_fit is not None else None
    energy_share, at_contact = np.array(measures.energy_share), np.array(measures.at_contact)
    family, reason, confidence = _family(
        n, energy_share, at_contact, rim_fit, measures.torsional, rule
    )
    m = int(shares["evidence"][0]) if family == "axial" else -1
    return ModeClass(
        family=family,
        m=m,
        label=mode_label(n, family, m),
        reason=reason,
        confidence=float(confidence),
        **shares,
    )


def _shares(measures: ModeMeasures) -> dict:
    """The measurements as the class records them: energy and contact shares, energies by region,
    and the evidence (the counted nodal circles, the rim fit, energies by part)."""
    counted = count_nodal_circles(measures.midline_uz, measures.peak)
    rim_fit = measures.rim_fit if measures.rim_fit is not None else (np.nan,) * 5
    return dict(
        energy_share=tuple(measures.energy_share),
        contact_share=tuple(measures.contact_share),
        region_kinetic=tuple(measures.region_kinetic),
        region_strain=tuple(measures.region_strain),
        evidence=(float(counted), *rim_fit, *measures.part_shares, np.nan),
    )


def _family(n, energy_share, at_contact, rim_fit, torsional, rule):
    """(family, reason, confidence) of a wheel-body mode by the torsion, contact or energy rule."""
    axial_margin = _axial_margin(energy_share[2], rim_fit)
    radial_share = _radial_share(energy_share, rim_fit, at_contact)
    in_plane_margin = abs(2 * radial_share - 1)
    squared = at_contact**2
    if torsional:
        return "circumferential", "torsion", 1.0
    if rule == "contact":
        top = np.sort(squared)[::-1]
        confidence = (top[0] - top[1]) / (top[0] + top[1]) if top[0] > 0 else 0.0
        return (
            ("radial", "circumferential", "axial")[int(np.argmax(squared))],
            "contact",
            confidence,
        )
    if energy_share[2] >= AXIAL_ENERGY_SHARE:
        return "axial", "energy", axial_margin
    contact_axial = squared[2] / squared.sum() if squared.sum() > 0 else 0.0
    rim_out_of_plane = rim_fit is None or rim_fit[3] + rim_fit[4] >= 0.5
    if axial_margin < LOW_CONFIDENCE and contact_axial >= CONTACT_AXIAL_SHARE and rim_out_of_plane:
        # the body's energy splits evenly (n = 0, 1 of small wheels: hub and web move in plane
        # while the rim rocks out of it): the tread's own motion decides
        return "axial", "contact", abs(2 * contact_axial - 1)
    if n == 0 or radial_share >= 1 - radial_share:
        return "radial", "energy", axial_margin if n == 0 else min(axial_margin, in_plane_margin)
    return "circumferential", "energy", min(axial_margin, in_plane_margin)


def _axial_margin(axial_energy: float, rim_fit) -> float:
    """Margin of the out-of-plane decision: the energy margin |2 a - 1|, averaged with the rim's
    (|2 o - 1| times the rigid share, o its axial + rocking share) where the rim agrees, and
    reduced by it, e_margin (1 - rim_margin), where the rim disagrees."""
    energy_margin = abs(2 * axial_energy - 1)
    if rim_fit is None:
        return energy_margin
    out_of_plane = rim_fit[3] + rim_fit[4]
    rim_margin = rim_fit[0] * abs(2 * out_of_plane - 1)
    if (out_of_plane >= 0.5) == (axial_energy >= AXIAL_ENERGY_SHARE):
        return 0.5 * (energy_margin + rim_margin)
    return energy_margin * (1 - rim_margin)


def _radial_share(energy_share, rim_fit, at_contact) -> float:
    """How radial (1) rather than circumferential (0) the in-plane motion is: the mean of the
    body's kinetic-energy split and the rim's rigid translation split (at n = 1 a rigid rim
    translation moves u_r and u_theta equally, so the body's energy must count too). Without a
    rim fit, the contact point's split."""

    def split(a, b):
        return a / (a + b) if a + b > 0 else 0.5

    if rim_fit is None:
        return split(abs(at_contact[0]), abs(at_contact[1]))
    return 0.5 * (split(energy_share[0], energy_share[1]) + split(rim_fit[1], rim_fit[2]))


def family_rule_for(section: Section, rule: str = "auto") -> FamilyRule:
    """Resolve ``"auto"``: the contact rule for multi-material (resilient) sections, else energy.

    Parameters
    ----------
    section : Section
        The section, with its materials.
    rule : {"auto", "energy", "contact"}
        The rule asked for.

    Returns
    -------
    {"energy", "contact"}
        The rule to use (no units); an InputError for an unknown rule.
    """
    if rule == "auto":
        return "contact" if len(set(section.materials)) > 1 else "energy"
    if rule not in ("energy", "contact"):
        raise InputError(f"family_rule = '{rule}' is not known; use 'auto', 'energy' or 'contact'.")
    return rule  # type: ignore[return-value]


_LADDER = moved_names(
    __name__, ("fill_ladder", "follow_families_down", "unique_labels"), "femodal.modes.ladder"
)
_MEASURES = moved_names(
    __name__,
    (
        "rim_nodes",
        "rim_motion",
        "contact_region",
        "wheel_parts",
        "part_energy_shares",
        "WHEEL_PARTS",
        "radial_midline",
        "soft_regions",
        "region_energy_shares",
        "stiff_parts_mass",
    ),
    "femodal.fe.measures",
)


def __getattr__(name: str):
    try:
        return _LADDER(name)
    except AttributeError:
        return _MEASURES(name)
