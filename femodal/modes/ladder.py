"""The family ladders of the wheel's modes: per n the axial modes (n,0), (n,1), ... in frequency
order, their continuity across n (mass-weighted MAC with the harmonic below and above), repeats
and the unique labels (docs/guide/labels.md).

:func:`fill_ladder` gives a missing rung to the in-plane *repeat* (a second (n,r) or (n,c) of the
same n) that lies between its neighbouring rungs and has the most axial energy (at least
``LADDER_AXIAL_SHARE``): on curved-web wheels the low (n,1) and (n,r) mix, and energy alone cannot
tell them apart.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import replace
from typing import Sequence

import numpy as np

from .classify import ModeClass
from .labels import ModeLabel, mode_label
from .tracking import assign

__all__ = [
    "LADDER_AXIAL_SHARE",
    "CONTINUITY_MAC",
    "FAMILY_MAC",
    "VEERING_GAP",
    "fill_ladder",
    "follow_families_down",
    "unique_labels",
]

LADDER_AXIAL_SHARE = 0.3


CONTINUITY_MAC = 0.4


FAMILY_MAC = 0.85


VEERING_GAP = 0.03


def fill_ladder(
    n: int,
    f_hz: Sequence[float],
    classes: Sequence[ModeClass],
    continuity: np.ndarray | None = None,
    previous_rungs: Sequence[int] = (),
) -> list[ModeClass]:
    """The classes of one harmonic ``n`` with their (n,m) ladder settled.

    1. Where the counted rungs are not 0, 1, ... once each, and ``continuity`` is given (the MAC,
       shape (n_modes, len(previous_rungs)), of this harmonic's modes with the axial modes of
       n - 1, whose rungs are ``previous_rungs``), the axial modes take the rungs of the modes
       they continue (one-to-one, MAC at least ``CONTINUITY_MAC``): families are smooth in n.
    2. Missing rungs are filled from in-plane repeats.
    3. In frequency order each axial mode's rung is its rung so far, or one above the rung below
       it where that repeats or falls back (a gap nothing could close stays).

    Parameters
    ----------
    n : int
        The harmonic.
    f_hz : sequence of float
        Its modes' frequencies, Hz.
    classes : sequence of ModeClass
        Their classes on their own.
    continuity : numpy.ndarray, optional
        MAC (dimensionless) of these modes with the axial modes of n - 1.
    previous_rungs : sequence of int
        The rungs of those modes of n - 1.

    Returns
    -------
    list of ModeClass
        The classes with the ladder settled (reason ``ladder`` or ``repeat`` where it changed).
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
        below = {
            out[i].m: i for i in range(len(out)) if n_of[i] == n - 1 and out[i].family == "axial"
        }
        here = [
            i
            for i in range(len(out))
            if n_of[i] == n and out[i].family == "axial" and out[i].m in below and out[i].evidence
        ]
        if not here:
            continue
        mac = mac_with_next([below[out[i].m] for i in here], here)
        for k, i in enumerate(here):
            out[i] = replace(out[i], evidence=(*out[i].evidence[:-1], float(mac[k, k])))
    return out


def _rungs_from_continuity(
    n: int, out: list[ModeClass], mac: np.ndarray, previous_rungs: Sequence[int]
) -> list[ModeClass]:
    axial = [i for i, c in enumerate(out) if c.family == "axial"]
    if sorted(out[i].m for i in axial) == list(range(len(axial))):
        return out  # the counts are a clean ladder: nothing to settle
    for a, p in assign(mac[axial], min_score=CONTINUITY_MAC):
        i, rung = axial[a], int(previous_rungs[p])
        if out[i].m != rung:
            out[i] = replace(
                out[i], m=rung, label=mode_label(n, "axial", rung), reason="continuity"
            )
    return out


_TRACKED = ("axial", "radial", "circumferential")


def follow_families_down(
    classes: Sequence[ModeClass], n_of: np.ndarray, f_hz: np.ndarray, mac_with_next
) -> list[ModeClass]:
    """Labels of mixed low-n modes made continuous with the clean families above them.

    From the second-highest harmonic down to n = 1, the wheel-body modes of n are paired one-to-one
    with those of n + 1 by ``mac_with_next(rows_n, rows_n1)`` (the MAC matrix of their section
    shapes). A pair with MAC at least ``FAMILY_MAC`` whose labels differ, and whose mode at n is
    the less confident, gives the mode at n the family and rung of its partner (reason
    ``continuity``, confidence the MAC's margin over the row's next best) - but only where every
    label of n stays unique, so a swap of two mixed modes goes through and a lone change does not,
    and not within a near-degenerate veering pair (:func:`_veering`).
    Last, each axial mode's MAC with the same rung at n - 1 is recorded as evidence.

    Parameters
    ----------
    classes : sequence of ModeClass
        Every mode's class, the ladders settled.
    n_of : numpy.ndarray
        Each mode's harmonic.
    f_hz : numpy.ndarray
        Each mode's frequency, Hz.
    mac_with_next : callable
        ``mac_with_next(rows_n, rows_n1)`` -> the MAC matrix (dimensionless) of two lists of rows.

    Returns
    -------
    list of ModeClass
        The classes, continuous in n where the MAC says so.
    """
    out = list(classes)
    harmonics = sorted(set(int(n) for n in n_of))
    for n in reversed(harmonics[1:-1] if harmonics and harmonics[0] == 0 else harmonics[:-1]):
        if n + 1 not in harmonics:
            continue
        here = [
            i
            for i in range(len(out))
            if n_of[i] == n and out[i].family in _TRACKED and out[i].reason != "torsion"
        ]
        above = [i for i in range(len(out)) if n_of[i] == n + 1 and out[i].family in _TRACKED]
        if not here or not above:
            continue
        mac = mac_with_next(here, above)
        changed = {}
        for a, b in assign(mac, min_score=FAMILY_MAC):
            i, j = here[a], above[b]
            if (out[i].family, out[i].m) != (out[j].family, out[j].m) and not _veering(
                i, here, f_hz
            ):
                others = np.delete(mac[a], b)
                margin = float(mac[a, b] - (others.max() if others.size else 0.0))
                label = mode_label(n, out[j].family, out[j].m)
                changed[i] = replace(
                    out[i],
                    family=out[j].family,
                    m=out[j].m,
                    label=label,
                    reason="continuity",
                    confidence=margin,
                )
        trial = [changed.get(i, out[i]) for i in here]
        labels = [c.label for c in trial if c.reason != "repeat"]
        if changed and len(set(labels)) == len(labels):
            for i, c in changed.items():
                out[i] = c
    return _record_continuity(
        _rungs_in_frequency_order(out, n_of, f_hz), np.asarray(n_of), mac_with_next
    )


def _rungs_in_frequency_order(
    out: list[ModeClass], n_of: np.ndarray, f_hz: np.ndarray
) -> list[ModeClass]:
    """Per n, the axial modes' rungs rise with frequency: continuity may hand rungs over, never
    put (n,1) below (n,0). The set of rungs of each n is kept; only their order is restored."""
    out = list(out)
    for n in sorted(set(int(n) for n in n_of)):
        axial = sorted(
            (f_hz[i], i) for i in range(len(out)) if n_of[i] == n and out[i].family == "axial"
        )
        rungs = sorted(out[i].m for _, i in axial)
        for (_, i), rung in zip(axial, rungs):
            if out[i].m != rung:
                out[i] = replace(
                    out[i], m=rung, label=mode_label(n, "axial", rung), reason="ladder"
                )
    return out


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
        repeats = [
            i
            for i, (f, c) in enumerate(zip(f_hz, out))
            if c.family in ("radial", "circumferential")
            and low < f < high
            and c.energy_share[2] >= LADDER_AXIAL_SHARE
            and any(o.family == c.family and g < f for g, o in zip(f_hz, out))
        ]
        if not repeats:
            return out
        pick = max(repeats, key=lambda i: out[i].energy_share[2])
        out[pick] = replace(
            out[pick], family="axial", m=k, label=mode_label(n, "axial", k), reason="ladder"
        )


def unique_labels(labels: list[str]) -> list[str]:
    """Make repeated labels unique by appending ``#2``, ``#3``, ... in order of appearance.

    Parameters
    ----------
    labels : list of str
        Labels in frequency order.

    Returns
    -------
    list of str
        The same labels, repeats suffixed (no units).
    """
    seen: Counter[str] = Counter()
    out = []
    for label in labels:
        seen[label] += 1
        out.append(
            label if seen[label] == 1 else str(replace(ModeLabel.parse(label), repeat=seen[label]))
        )
    return out
