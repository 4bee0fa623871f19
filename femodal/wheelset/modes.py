"""What each mode of a wheelset is: an axle mode (torsion T, bending B, axial A) or a wheel mode,
and which wheel carries it.

A mode whose strain energy lies mostly in the axle is an axle mode, numbered in frequency order
per family: ``T1``, ``T2``, ... (n = 0, torsional), ``A1``, ... (n = 0, axial-radial), ``B1``,
... (n = 1, bending); a rare axle mode of n >= 2 is ``(n,axle)``. Otherwise it is a wheel mode
named after the lone wheel's mode it is (the wheel clamped at its bore, femodal's usual basis):
the wheelset mode, read at the lone wheel's nodes (the left wheel mirrored into its own frame),
is paired by MAC with the lone wheel's modes of the same n. Its suffix says who carries it:
``R`` or ``L`` (more than :data:`LOCAL_SHARE` of the wheels' kinetic energy in one wheel: an
asymmetric, e.g. worn, wheelset localises modes), otherwise ``s`` or ``a``, symmetric or
antisymmetric about the wheelset's mid-plane (the two wheels as mirror images, or opposite).
On axle boxes, a mode whose stiffness energy lies mostly in the springs (the wheelset bouncing,
pitching or moving along its axis) is ``(n,support)``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Mapping

import numpy as np

from ..basis.modal import ModalBasis
from ..fe.assemble import HarmonicOperators
from ..fe.eigen import HarmonicModes
from ..fe.measures import region_energy_shares
from ..modes.tracking import assign

__all__ = [
    "WheelsetMode",
    "identify_wheelset_modes",
    "mode_columns",
    "LOCAL_SHARE",
    "AXLE_STRAIN_SHARE",
    "PAIR_MAC",
]

LOCAL_SHARE = 0.9
"""A wheel mode with more than this share of the wheels' kinetic energy in one wheel is that
wheel's (``R``/``L``)."""
AXLE_STRAIN_SHARE = 0.5
"""A mode with at least this share of its strain energy in the axle is an axle mode."""
PAIR_MAC = 0.5
"""The least MAC with which a wheelset mode takes a lone-wheel mode's label in the one-to-one
assignment; a wheel mode left without one couples with the axle (``B5+(1,1)a``)."""


@dataclass(frozen=True, kw_only=True)
class WheelsetMode:
    """One mode of a wheelset.

    Attributes
    ----------
    label : str
        ``T1``, ``B2``, ``A1``, ``(n,axle)``, or a wheel label with its carrier, e.g. ``(2,0)s``.
    n : int
        Harmonic.
    f_hz : float
        Frequency, Hz.
    carrier : str
        ``axle``, ``right``, ``left``, ``both``, ``supports``, or ``disc_1``, ``disc_2``, ...
        (a brake disc's own mode, at least :data:`AXLE_STRAIN_SHARE` of the strain energy in the
        discs, labelled ``(n,disc1)``; ``discs`` and ``(n,disc)`` when no disc holds more than
        :data:`LOCAL_SHARE` of the discs' kinetic energy).
    symmetry : str
        ``symmetric`` or ``antisymmetric`` about the mid-plane for ``both``; else empty.
    wheel_label : str
        The lone wheel's label it pairs with (wheel modes), else empty.
    mac : float
        That pairing's MAC (wheel modes), else NaN.
    kinetic_share, strain_share : mapping of str to float
        Energy shares of the regions ``axle``, ``wheel_right``, ``wheel_left``.
    coupled_with : str
        For a wheel mode that a lone-wheel label names a second time (a wheel mode coupled with
        the axle's bending or torsion), the axle mode nearest it in frequency; its label is then
        ``AXLE+WHEEL``, e.g. ``B4+(1,1)s``. Empty otherwise.
    """

    label: str
    n: int
    f_hz: float
    carrier: str
    symmetry: str
    wheel_label: str
    mac: float
    kinetic_share: Mapping[str, float]
    strain_share: Mapping[str, float]
    coupled_with: str = ""


def _shares(
    ops: HarmonicOperators, n: int, vector: np.ndarray, f_hz: float
) -> tuple[dict, dict, float]:
    """Kinetic and strain energy shares by region, and the body's share of the mode's whole
    stiffness energy (the rest is in the axle-box springs; the mode is mass-normalised, so that
    whole energy is omega^2)."""
    kinetic, strain = region_energy_shares(ops, vector, n)
    names = list(ops.regions)
    springs = ops.springs.get(n)
    in_springs = float(vector @ (springs @ vector)) if springs is not None else 0.0
    body = 1.0 - in_springs / (2 * np.pi * f_hz) ** 2
    return dict(zip(names, map(float, kinetic))), dict(zip(names, map(float, strain))), body


def _at_points(ops: HarmonicOperators, P, vector: np.ndarray, mirror: bool):
    """(U_r, U_theta, U_z) of ``vector`` at the points of the interpolation matrix ``P``, shape
    (n_points, 3); ``mirror`` flips U_z (the left wheel read in its own frame)."""
    U = np.column_stack([P @ vector[np.asarray(d)] for d in ops.component_dofs])
    return U * np.array([1.0, 1.0, -1.0 if mirror else 1.0])


def _macs(shape: np.ndarray, lone: ModalBasis, n: int, keep: np.ndarray) -> dict[str, float]:
    """MAC of ``shape`` (at the nodes ``keep``) with each lone-wheel mode of harmonic ``n``."""
    a = shape.ravel()
    out = {}
    for k in np.flatnonzero(np.asarray(lone.n) == n):
        b = lone.shapes[k][keep].ravel()
        out[lone.label[k]] = float((a @ b) ** 2 / ((a @ a) * (b @ b)))
    return out


def _best_pair(
    shape: np.ndarray, lone: ModalBasis, n: int, keep: np.ndarray
) -> tuple[str, float, dict[str, float]]:
    """The lone wheel's mode of harmonic ``n`` most like ``shape`` (at the nodes ``keep``), its
    MAC, and the MAC with every lone mode of ``n`` (for the one-to-one assignment)."""
    macs = _macs(shape, lone, n, keep)
    if not macs:
        return "", float("nan"), macs
    best = max(macs, key=macs.get)
    return best, macs[best], macs


def mode_columns(
    blocks: Mapping[int, list[HarmonicModes]], rigid: bool = False
) -> list[tuple[int, HarmonicModes, int]]:
    """(n, block, column) of every mode of the solved harmonics in frequency order (ties in n
    order), the rigid-body modes (0 Hz) first with ``rigid``, else left out: the order of
    :func:`identify_wheelset_modes`.

    Parameters
    ----------
    blocks : mapping of int to list of HarmonicModes
        The solved harmonics by n (frequencies in Hz).
    rigid : bool
        Keep the rigid-body modes (first).

    Returns
    -------
    list of tuple
        (n, block, column) per mode (no units).
    """
    found = [
        (float(block.f_hz[j]), n, block, j)
        for n in sorted(blocks)
        for block in blocks[n]
        for j in range(len(block.f_hz))
        if rigid or block.f_hz[j] > 0
    ]
    found.sort(key=lambda x: (x[0], x[1]))
    return [(n, block, j) for _, n, block, j in found]


def identify_wheelset_modes(
    ops: HarmonicOperators,
    blocks: Mapping[int, list[HarmonicModes]],
    lone: Mapping[str, tuple[ModalBasis, np.ndarray, np.ndarray, np.ndarray]],
) -> list[WheelsetMode]:
    """Name every elastic mode of a wheelset (module docstring).

    Parameters
    ----------
    ops : HarmonicOperators
        The wheelset's operators, with the regions ``axle``, ``wheel_right``, ``wheel_left``.
    blocks : mapping of int to list of HarmonicModes
        The solved harmonics (:func:`femodal.fe.eigen.solve_harmonic`), by n.
    lone : mapping of str to (ModalBasis, ndarray, ndarray, ndarray)
        Per side (``"right"``, ``"left"``), the lone wheel's basis, its nodes and its contact
        point placed in the wheelset's (r, z) (m), and the indices of the nodes to compare at
        (those inside the wheelset's mesh).

    Returns
    -------
    list of WheelsetMode
        In frequency order; rigid-body modes (0 Hz) are left out.
    """
    rows, counts = [], {}
    # interpolation at each wheel's compared nodes and at its contact point, found once
    probes = {
        side: (
            ops.probe_basis.probes(nodes[keep].T),
            ops.probe_basis.probes(np.atleast_2d(point).T),
        )
        for side, (_, nodes, point, keep) in lone.items()
    }
    macs = []
    for n, block, j in mode_columns(blocks):
        vector = block.vectors[:, j]
        mode, mode_macs = _identify(
            ops, n, block.subfamily, float(block.f_hz[j]), vector, lone, probes
        )
        rows.append(mode)
        macs.append(mode_macs)
    out = []
    for m in rows:
        if m.carrier == "axle" and m.n <= 1:
            counts[m.label] = counts.get(m.label, 0) + 1
            m = replace(m, label=f"{m.label}{counts[m.label]}")
        elif m.carrier.startswith("disc"):  # a disc's modes of one n in frequency order
            counts[m.label] = counts.get(m.label, 0) + 1
            if counts[m.label] > 1:
                m = replace(m, label=f"{m.label[:-1]}:{counts[m.label]})")
        out.append(m)
    out = _unique_wheel_labels(out, macs)
    # what still repeats (a lone label beside the axle mode it couples with twice) gets #2, ...
    seen: dict[str, int] = {}
    for i, m in enumerate(out):
        seen[m.label] = seen.get(m.label, 0) + 1
        if seen[m.label] > 1:
            out[i] = replace(m, label=f"{m.label}#{seen[m.label]}")
    return out


def _identify(ops, n, subfamily, f_hz, vector, lone, probes) -> tuple[WheelsetMode, dict]:
    """The mode's name and, for a wheel mode, its MAC with each lone mode of its n."""
    kinetic, strain, body = _shares(ops, n, vector, f_hz)
    common = dict(n=n, f_hz=f_hz, kinetic_share=kinetic, strain_share=strain)
    if body < 0.5:  # the wheelset moves as a rigid body on its axle boxes
        return WheelsetMode(
            label=f"({n},support)",
            carrier="supports",
            symmetry="",
            wheel_label="",
            mac=float("nan"),
            **common,
        ), {}
    in_discs = sum(v for name, v in strain.items() if name.startswith("disc_"))
    if in_discs >= AXLE_STRAIN_SHARE:  # a brake disc's own mode: on one disc, or on several
        moving = {k: v for k, v in kinetic.items() if k.startswith("disc_")}
        top = max(moving, key=moving.get)
        alone = moving[top] > LOCAL_SHARE * sum(moving.values())
        return WheelsetMode(
            label=f"({n},{top.replace('_', '') if alone else 'disc'})",
            carrier=top if alone else "discs",
            symmetry="",
            wheel_label="",
            mac=float("nan"),
            **common,
        ), {}
    if strain.get("axle", 0.0) >= AXLE_STRAIN_SHARE:
        family = {0: "T" if subfamily == "torsional" else "A", 1: "B"}.get(n, f"({n},axle)")
        return WheelsetMode(
            label=family, carrier="axle", symmetry="", wheel_label="", mac=float("nan"), **common
        ), {}
    shapes = {
        side: _at_points(ops, probes[side][0], vector, mirror=side == "left") for side in lone
    }
    right = kinetic["wheel_right"] / (kinetic["wheel_right"] + kinetic["wheel_left"])
    if right > LOCAL_SHARE or right < 1 - LOCAL_SHARE:
        side = "right" if right > 0.5 else "left"
        label, mac, macs = _best_pair(shapes[side], lone[side][0], n, lone[side][3])
        return WheelsetMode(
            label=f"{label}{side[0].upper()}",
            carrier=side,
            symmetry="",
            wheel_label=label,
            mac=mac,
            **common,
        ), macs
    label, mac, macs = _best_pair(shapes["right"], lone["right"][0], n, lone["right"][3])
    # mirror images: at its contact point, read in its own (mirrored) frame, the left wheel moves
    # as the right one does at its own
    at = {side: _at_points(ops, probes[side][1], vector, mirror=side == "left")[0] for side in lone}
    symmetry = "symmetric" if float(at["right"] @ at["left"]) >= 0 else "antisymmetric"
    return WheelsetMode(
        label=f"{label}{symmetry[0]}",
        carrier="both",
        symmetry=symmetry,
        wheel_label=label,
        mac=mac,
        **common,
    ), macs


def _unique_wheel_labels(modes: list[WheelsetMode], macs: list[dict]) -> list[WheelsetMode]:
    """Each lone-wheel mode names at most one wheelset mode per harmonic, carrier and symmetry
    (a one-to-one assignment by MAC, at least :data:`PAIR_MAC`); a wheel mode left over couples
    with the axle: it is named by both, ``B4+(1,1)s``, after the axle mode of its harmonic
    nearest in frequency (the next one where that pair is named already), and by the lone mode
    it is most like."""
    out = list(modes)
    groups: dict[tuple, list[int]] = {}
    for i, m in enumerate(modes):
        if m.wheel_label:
            groups.setdefault((m.n, m.carrier, m.symmetry), []).append(i)
    axle = [m for m in modes if m.carrier == "axle"]
    for members in groups.values():
        labels = sorted({label for i in members for label in macs[i]})
        score = np.array([[macs[i].get(label, 0.0) for label in labels] for i in members])
        assigned = dict(assign(score, min_score=PAIR_MAC))
        for row, i in enumerate(members):
            m = modes[i]
            suffix = m.label[len(m.wheel_label) :]
            if row in assigned:
                label = labels[assigned[row]]
                out[i] = replace(m, label=f"{label}{suffix}", wheel_label=label, mac=macs[i][label])
                continue
            # the axle mode of its harmonic nearest in frequency whose pair is not yet named
            near = sorted((a for a in axle if a.n == m.n), key=lambda a: abs(a.f_hz - m.f_hz))
            taken = {o.label for o in out}
            free = [a.label for a in near if f"{a.label}+{m.label}" not in taken]
            if free:
                out[i] = replace(m, label=f"{free[0]}+{m.label}", coupled_with=free[0])
    return out
