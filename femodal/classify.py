"""Automatic classification of wheel modes: n, family, nodal circles m and label.

Family, ``rule="energy"`` (solid wheels): a mode is *axial* when most of its kinetic
energy is axial (out of plane); otherwise *radial* or *circumferential* by the larger
in-plane component at the contact point. ``rule="contact"`` (resilient wheels, docs/theory/conventions.md#directions, after Castellini et al.): the largest contact-point component decides. n = 0
torsional modes are circumferential under both rules. In a multi-material section a mode whose
kinetic energy lies mostly (``LAYER_ENERGY_SHARE``) in a soft layer (Young's modulus below
``SOFT_LAYER_RATIO`` of the stiffest material's) is a *layer* mode labelled ``(n,layer)``; the
component energy shares that decide the other families count the stiff parts only. Nodal circles m are the sign changes of the axial displacement along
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

from collections import Counter
from dataclasses import dataclass, replace
from typing import Literal, Sequence

import numpy as np
import scipy.sparse as sp
from shapely.geometry import LineString

from .assemble import HarmonicOperators
from .tracking import assign
from .errors import InputError
from .labels import ModeLabel, mode_label
from .geometry import Section, outline_polygon

__all__ = ["ModeClass", "classify_mode", "rim_nodes", "rim_motion", "contact_region", "EVIDENCE", "wheel_parts", "part_energy_shares",
           "WHEEL_PARTS", "radial_midline", "count_nodal_circles", "unique_labels", "FamilyRule", "family_rule_for", "soft_regions",
           "region_energy_shares", "stiff_parts_mass", "fill_ladder",
           "follow_families_down"]

FamilyRule = Literal["energy", "contact"]
ZERO_SHARE = 0.05
AXIAL_ENERGY_SHARE = 0.5
LAYER_ENERGY_SHARE = 0.5
LADDER_AXIAL_SHARE = 0.3
LOW_CONFIDENCE = 0.1
SOFT_LAYER_RATIO = 0.01
CENTRE_ENERGY_SHARE = 0.5
RIM_DEPTH_SHARE = 0.15
CONTINUITY_MAC = 0.4
FAMILY_MAC = 0.85
VEERING_GAP = 0.03
WHEEL_PARTS = ("hub", "web", "rim")
EVIDENCE = ("nodal_circles_counted", "rim_rigid_share", "rim_radial", "rim_circumferential", "rim_axial", "rim_rotation",
            "kinetic_hub", "kinetic_web", "kinetic_rim", "strain_hub", "strain_web", "strain_rim", "continuity_mac")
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


def soft_regions(section: Section) -> tuple[str, ...]:
    """Names of the regions whose Young's modulus is below ``SOFT_LAYER_RATIO`` of the stiffest."""
    moduli = {region.name: section.materials[region.material].E for region in section.regions}
    stiffest = max(moduli.values())
    return tuple(name for name, E in moduli.items() if E < SOFT_LAYER_RATIO * stiffest)


def stiff_parts_mass(ops: HarmonicOperators, soft: tuple[str, ...]) -> sp.csr_matrix:
    """Mass matrix of the regions not named in ``soft``: the wheel body's families use it."""
    return sum((M for name, (*_, M) in ops.regions.items() if name not in soft), start=sp.csr_matrix(ops.M.shape)).tocsr()


def _energy_shares(operators, vector: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Kinetic and strain energy share of each (K0, K1, K2, M) in ``operators`` for one mode vector
    of harmonic n (strain shares zero for a rigid-body mode)."""
    kinetic = np.array([vector @ (M @ vector) for _, _, _, M in operators])
    strain = np.array([vector @ (K0 @ vector) + n * (vector @ (K1 @ vector)) + n * n * (vector @ (K2 @ vector))
                       for K0, K1, K2, _ in operators])
    return kinetic / kinetic.sum(), strain / strain.sum() if strain.sum() > 0 else np.zeros_like(strain)


def region_energy_shares(ops: HarmonicOperators, vector: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Kinetic and strain energy share of each region of ``ops.regions`` for one mode vector."""
    return _energy_shares(ops.regions.values(), vector, n)


def contact_region(section: Section) -> str:
    """Name of the region whose outline carries the contact point (the tyre of a resilient wheel)."""
    from shapely.geometry import Point

    point = Point(section.contact_point)
    return min(section.regions, key=lambda region: outline_polygon(region.outline).distance(point)).name


def wheel_parts(nodes: np.ndarray, triangles: np.ndarray, contact_point: Sequence[float]) -> dict[str, np.ndarray]:
    """Element indices of the hub, web and rim by the radius of each triangle's centroid: the rim
    as in :func:`rim_nodes`, the hub within the same share of the bore-to-contact distance above
    the bore, the web between."""
    r = nodes[triangles[:, :3], 0].mean(axis=1)
    hub_top, rim_foot = _part_radii(nodes, contact_point)
    return {"hub": np.flatnonzero(r <= hub_top), "web": np.flatnonzero((r > hub_top) & (r < rim_foot)),
            "rim": np.flatnonzero(r >= rim_foot)}


def _part_radii(nodes: np.ndarray, contact_point: Sequence[float]) -> tuple[float, float]:
    """Top of the hub and foot of the rim: ``RIM_DEPTH_SHARE`` of the bore-to-contact distance
    above the bore and below the contact radius."""
    r_contact, r_bore = contact_point[0], nodes[:, 0].min()
    band = RIM_DEPTH_SHARE * (r_contact - r_bore)
    return r_bore + band, r_contact - band


def part_energy_shares(parts: dict, vector: np.ndarray, n: int) -> tuple[float, ...]:
    """Kinetic shares of hub, web, rim, then their strain shares (zeros for a part not present)."""
    present = [k for k, name in enumerate(WHEEL_PARTS) if name in parts]
    kinetic, strain = np.zeros(len(WHEEL_PARTS)), np.zeros(len(WHEEL_PARTS))
    kinetic[present], strain[present] = _energy_shares([parts[WHEEL_PARTS[k]] for k in present], vector, n)
    return (*kinetic, *strain)


def rim_nodes(nodes: np.ndarray, contact_point: Sequence[float]) -> np.ndarray:
    """Indices of the nodes (r, z) of the rim: within ``RIM_DEPTH_SHARE`` of the bore-to-contact
    distance below the contact radius, and everything above it (the flange)."""
    return np.flatnonzero(nodes[:, 0] >= _part_radii(nodes, contact_point)[1])


def rim_motion(vector: np.ndarray, dofs: Sequence[np.ndarray], coords: np.ndarray, weights: np.ndarray) -> tuple[float, ...]:
    """Rigid-body fit of the rim's cross-section, mass-weighted: (explained share, radial,
    circumferential, axial, rotation shares of the fit). Rotation is the rim's rocking in the
    section plane (out of plane, as in the (n,m) modes); the circumferential share includes
    the rim's twist in u_theta.

    ``dofs`` are the rim nodes' (u_r, u_theta, u_z) indices into ``vector``, ``coords`` their
    (r, z) and ``weights`` their lumped masses. The in-plane fit is u_r = a_r - phi dz,
    u_z = a_z + phi dr; the circumferential one u_theta = a_theta + c_r dr + c_z dz, with dr, dz
    from the rim's centre of mass.
    """
    u_r, u_t, u_z = (vector[d] for d in dofs)
    w = weights / weights.sum()
    dr, dz = (coords - w @ coords).T
    one, zero = np.ones_like(dr), np.zeros_like(dr)
    sw = np.sqrt(w)
    in_plane = np.block([[one[:, None], zero[:, None], -dz[:, None]], [zero[:, None], one[:, None], dr[:, None]]])
    a_r, a_z, phi = np.linalg.lstsq(in_plane * np.tile(sw, 2)[:, None], np.concatenate([u_r, u_z]) * np.tile(sw, 2), rcond=None)[0]
    a_t, c_r, c_z = np.linalg.lstsq(np.stack([one, dr, dz], axis=1) * sw[:, None], u_t * sw, rcond=None)[0]
    parts = np.array([a_r**2, a_t**2 + w @ (c_r * dr + c_z * dz) ** 2, a_z**2, phi**2 * (w @ (dr**2 + dz**2))])
    total = w @ (u_r**2 + u_t**2 + u_z**2)
    if total == 0:
        return (0.0, 0.0, 0.0, 0.0, 0.0)
    return (float(min(parts.sum() / total, 1.0)), *(float(x) for x in parts / parts.sum()))


def radial_midline(section: Section, n_points: int = 160) -> np.ndarray:
    """Points (r, z) in metres along the middle of the section from the bore to the flange tip.

    At each radius the section's axial chord nearest to the previous midpoint is taken,
    so the line follows the web of a wheel. Shape (n_points, 2).
    """
    poly = outline_polygon(section.regions[0].outline)
    for region in section.regions[1:]:
        poly = poly.union(outline_polygon(region.outline))
    r_min, z_min, r_max, z_max = poly.bounds
    radii = np.linspace(r_min, r_max, n_points + 2)[1:-1]
    points, previous = [], None
    for r in radii:
        chord = poly.intersection(LineString([(r, z_min - 1), (r, z_max + 1)]))
        pieces = getattr(chord, "geoms", [chord])
        mids = [0.5 * (g.bounds[1] + g.bounds[3]) for g in pieces if not g.is_empty and g.length > 0]
        if not mids:
            continue
        z = mids[0] if previous is None else min(mids, key=lambda m: abs(m - previous))
        points.append((r, z))
        previous = z
    return np.asarray(points)


def count_nodal_circles(values: np.ndarray, reference: float | None = None) -> int:
    """Sign changes of ``values`` along a line, ignoring entries below ZERO_SHARE of
    ``reference`` (the mode's largest displacement; the line's own peak when None)."""
    peak = np.abs(values).max() if reference is None else reference
    if peak == 0:
        return 0
    signs = np.sign(values[np.abs(values) > ZERO_SHARE * peak])
    return int(np.count_nonzero(signs[1:] != signs[:-1]))


def classify_mode(
    ops: HarmonicOperators,
    vector: np.ndarray,
    n: int,
    f_hz: float,
    contact_node: int,
    midline_probe,
    torsional: bool = False,
    rule: FamilyRule = "energy",
    soft: tuple[str, ...] = (),
    stiff_mass: sp.csr_matrix | None = None,
    rim=None,
    centre: tuple[str, ...] = (),
    parts: dict | None = None,
) -> ModeClass:
    """Classify one mode from its amplitude vector (shape (n_dofs,)).

    ``midline_probe`` maps a vector to the axial displacement along the radial mid-line;
    ``soft`` names the soft-layer regions (:func:`soft_regions`) and ``stiff_mass`` is the mass
    of the other regions (:func:`stiff_parts_mass`, default the whole mass). ``rim`` maps a vector
    to its :func:`rim_motion` (None: the contact point decides the in-plane family); ``centre``
    names the stiff regions that do not carry the contact point (resilient wheel centres);
    ``parts`` holds the hub, web and rim operators (:func:`wheel_parts`) for the energy evidence.
    """
    dofs = ops.component_dofs
    names = list(ops.regions)
    kinetic, strain = region_energy_shares(ops, vector, n) if names else (np.ones(1), np.ones(1))
    Mv = (ops.M if stiff_mass is None else stiff_mass) @ vector
    energy = np.array([vector[d] @ Mv[d] for d in dofs])
    energy_share = energy / energy.sum()
    at_contact = np.array([vector[d[contact_node]] for d in dofs])  # (u_r, u_theta, u_z)
    squared = at_contact**2
    contact_share = squared / squared.sum() if squared.sum() > 0 else np.zeros(3)
    shares = dict(energy_share=tuple(energy_share), contact_share=tuple(contact_share),
                  region_kinetic=tuple(kinetic) if names else (), region_strain=tuple(strain) if names else ())
    counted = count_nodal_circles(midline_probe(vector), np.abs(vector).max())
    rim_fit = rim(vector) if rim is not None else (np.nan,) * 5
    by_part = part_energy_shares(parts, vector, n) if parts else (np.nan,) * 6
    shares["evidence"] = (float(counted), *rim_fit, *by_part, np.nan)
    if f_hz == 0.0:
        return ModeClass(family="rigid", m=-1, label=mode_label(0, "rigid"), reason="rigid", **shares)
    layer_share = sum(k for name, k in zip(names, kinetic) if name in soft)
    if layer_share >= LAYER_ENERGY_SHARE:
        return ModeClass(family="layer", m=-1, label=mode_label(n, "layer"), reason="layer", confidence=abs(2 * layer_share - 1), **shares)
    centre_share = sum(k for name, k in zip(names, kinetic) if name in centre)
    if centre_share >= CENTRE_ENERGY_SHARE:
        return ModeClass(family="centre", m=-1, label=mode_label(n, "centre"), reason="centre", confidence=abs(2 * centre_share - 1),
                         **shares)
    axial_margin = _axial_margin(energy_share[2], rim_fit if rim is not None else None)
    radial_share = _radial_share(energy_share, rim_fit if rim is not None else None, at_contact)
    u_r, u_t = radial_share, 1 - radial_share
    in_plane_margin = abs(2 * radial_share - 1)
    if torsional:
        family, reason, confidence = "circumferential", "torsion", 1.0
    elif rule == "contact":
        top = np.sort(squared)[::-1]
        family, reason = ("radial", "circumferential", "axial")[int(np.argmax(squared))], "contact"
        confidence = (top[0] - top[1]) / (top[0] + top[1]) if top[0] > 0 else 0.0
    elif energy_share[2] >= AXIAL_ENERGY_SHARE:
        family, reason, confidence = "axial", "energy", axial_margin
    elif n == 0 or u_r >= u_t:
        family, reason, confidence = "radial", "energy", axial_margin if n == 0 else min(axial_margin, in_plane_margin)
    else:
        family, reason, confidence = "circumferential", "energy", min(axial_margin, in_plane_margin)
    m = counted if family == "axial" else -1
    label = mode_label(n, family, m)
    return ModeClass(family=family, m=m, label=label, reason=reason, confidence=float(confidence), **shares)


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


def fill_ladder(n: int, f_hz: Sequence[float], classes: Sequence[ModeClass], continuity: np.ndarray | None = None,
                previous_rungs: Sequence[int] = ()) -> list[ModeClass]:
    """The classes of one harmonic ``n`` with their (n,m) ladder settled.

    1. Where the counted rungs are not 0, 1, ... once each, and ``continuity`` is given (the MAC,
       shape (n_modes, len(previous_rungs)), of this harmonic's modes with the axial modes of
       n - 1, whose rungs are ``previous_rungs``), the axial modes take the rungs of the modes
       they continue (one-to-one, MAC at least ``CONTINUITY_MAC``): families are smooth in n.
    2. Missing rungs are filled from in-plane repeats.
    3. In frequency order each axial mode's rung is its rung so far, or one above the rung below
       it where that repeats or falls back (a gap nothing could close stays).
    """
    out = list(classes)
    if continuity is not None and len(previous_rungs):
        out = _rungs_from_continuity(n, out, np.asarray(continuity), previous_rungs)
    out = _fill_missing_rungs(n, f_hz, out)
    below = -1
    for _, i in sorted((f, i) for i, (f, c) in enumerate(zip(f_hz, out)) if c.family == "axial"):
        rung = max(out[i].m, below + 1)
        if out[i].m != rung:
            out[i] = replace(out[i], m=rung, label=mode_label(n, "axial", rung), reason="ladder")
        below = rung
    return _mark_repeats(f_hz, out)


def _veering(i: int, same_n: Sequence[int], f_hz: np.ndarray) -> bool:
    """Whether mode ``i`` has a wheel-body neighbour of its harmonic within ``VEERING_GAP`` in
    frequency: such a pair exchanges character from one n to the next (MAC about 0.75 / 0.25
    either way), so its labels come from each mode's own evidence."""
    return any(k != i and abs(f_hz[k] - f_hz[i]) <= VEERING_GAP * f_hz[i] for k in same_n)


def _record_continuity(out: list[ModeClass], n_of: np.ndarray, mac_with_next) -> list[ModeClass]:
    """Each axial mode's MAC with the axial mode of the same rung at n - 1, as evidence."""
    for n in sorted(set(int(n) for n in n_of))[1:]:
        below = {out[i].m: i for i in range(len(out)) if n_of[i] == n - 1 and out[i].family == "axial"}
        here = [i for i in range(len(out)) if n_of[i] == n and out[i].family == "axial" and out[i].m in below and out[i].evidence]
        if not here:
            continue
        mac = mac_with_next([below[out[i].m] for i in here], here)
        for k, i in enumerate(here):
            out[i] = replace(out[i], evidence=(*out[i].evidence[:-1], float(mac[k, k])))
    return out


def _rungs_from_continuity(n: int, out: list[ModeClass], mac: np.ndarray, previous_rungs: Sequence[int]) -> list[ModeClass]:
    axial = [i for i, c in enumerate(out) if c.family == "axial"]
    if sorted(out[i].m for i in axial) == list(range(len(axial))):
        return out  # the counts are a clean ladder: nothing to settle
    for a, p in assign(mac[axial], min_score=CONTINUITY_MAC):
        i, rung = axial[a], int(previous_rungs[p])
        if out[i].m != rung:
            out[i] = replace(out[i], m=rung, label=mode_label(n, "axial", rung), reason="continuity")
    return out


_TRACKED = ("axial", "radial", "circumferential")


def follow_families_down(classes: Sequence[ModeClass], n_of: np.ndarray, f_hz: np.ndarray, mac_with_next) -> list[ModeClass]:
    """Labels of mixed low-n modes made continuous with the clean families above them.

    From the second-highest harmonic down to n = 1, the wheel-body modes of n are paired one-to-one
    with those of n + 1 by ``mac_with_next(rows_n, rows_n1)`` (the MAC matrix of their section
    shapes). A pair with MAC at least ``FAMILY_MAC`` whose labels differ, and whose mode at n is
    the less confident, gives the mode at n the family and rung of its partner (reason
    ``continuity``, confidence the MAC's margin over the row's next best) - but only where every
    label of n stays unique, so a swap of two mixed modes goes through and a lone change does not,
    and not within a near-degenerate veering pair (:func:`_veering`).
    Last, each axial mode's MAC with the same rung at n - 1 is recorded as evidence.
    """
    out = list(classes)
    harmonics = sorted(set(int(n) for n in n_of))
    for n in reversed(harmonics[1:-1] if harmonics and harmonics[0] == 0 else harmonics[:-1]):
        if n + 1 not in harmonics:
            continue
        here = [i for i in range(len(out)) if n_of[i] == n and out[i].family in _TRACKED and out[i].reason != "torsion"]
        above = [i for i in range(len(out)) if n_of[i] == n + 1 and out[i].family in _TRACKED]
        if not here or not above:
            continue
        mac = mac_with_next(here, above)
        changed = {}
        for a, b in assign(mac, min_score=FAMILY_MAC):
            i, j = here[a], above[b]
            if (out[i].family, out[i].m) != (out[j].family, out[j].m) and not _veering(i, here, f_hz):
                others = np.delete(mac[a], b)
                margin = float(mac[a, b] - (others.max() if others.size else 0.0))
                label = mode_label(n, out[j].family, out[j].m)
                changed[i] = replace(out[i], family=out[j].family, m=out[j].m, label=label, reason="continuity", confidence=margin)
        trial = [changed.get(i, out[i]) for i in here]
        labels = [c.label for c in trial if c.reason != "repeat"]
        if changed and len(set(labels)) == len(labels):
            for i, c in changed.items():
                out[i] = c
    return _record_continuity(out, np.asarray(n_of), mac_with_next)


def _mark_repeats(f_hz: Sequence[float], classes: list[ModeClass]) -> list[ModeClass]:
    """A second in-plane (or layer, centre) mode of a family in one harmonic is a higher-order
    member of it: the label repeats (made unique with ``#k`` later) and the reason says so."""
    seen: Counter[str] = Counter()
    out = list(classes)
    for i in np.argsort(f_hz, kind="stable"):
        seen[out[i].label] += 1
        if seen[out[i].label] > 1 and out[i].family != "rigid":
            out[i] = replace(out[i], reason="repeat")
    return out


def _fill_missing_rungs(n: int, f_hz: Sequence[float], out: list[ModeClass]) -> list[ModeClass]:
    while True:
        rungs = {c.m: f for f, c in zip(f_hz, out) if c.family == "axial"}
        missing = [k for k in range(max(rungs, default=-1) + 1) if k not in rungs]
        if not missing:
            return out
        k = missing[0]
        low, high = rungs.get(k - 1, 0.0), min(f for m, f in rungs.items() if m > k)
        repeats = [i for i, (f, c) in enumerate(zip(f_hz, out))
                   if c.family in ("radial", "circumferential") and low < f < high
                   and c.energy_share[2] >= LADDER_AXIAL_SHARE
                   and any(o.family == c.family and g < f for g, o in zip(f_hz, out))]
        if not repeats:
            return out
        pick = max(repeats, key=lambda i: out[i].energy_share[2])
        out[pick] = replace(out[pick], family="axial", m=k, label=mode_label(n, "axial", k), reason="ladder")


def unique_labels(labels: list[str]) -> list[str]:
    """Make repeated labels unique by appending ``#2``, ``#3``, ... in order of appearance."""
    seen: Counter[str] = Counter()
    out = []
    for label in labels:
        seen[label] += 1
        out.append(label if seen[label] == 1 else str(replace(ModeLabel.parse(label), repeat=seen[label])))
    return out


def family_rule_for(section: Section, rule: str = "auto") -> FamilyRule:
    """Resolve ``"auto"``: the contact rule for multi-material (resilient) sections, else energy."""
    if rule == "auto":
        return "contact" if len(set(section.materials)) > 1 else "energy"
    if rule not in ("energy", "contact"):
        raise InputError(f"family_rule = '{rule}' is not known; use 'auto', 'energy' or 'contact'.")
    return rule  # type: ignore[return-value]
