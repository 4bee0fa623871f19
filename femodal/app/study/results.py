"""Tables, plots and the summary of a finished study (from its store)."""

from __future__ import annotations

import csv
import io
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...basis.compare import inside_section
from ...basis.mobility import contact_shapes
from ...errors import InputError
from ...files import atomic_write
from ...rom.squeal.occurrence import band_counts, third_octave_bands
from ...rom.squeal.sound import saturation_sound
from ...rom.wheel_rom import point_shapes
from ...wheelset.basis import frame_side
from .config import Study
from .metrics import propensity_score, sample_points, track_modes
from .runner import plan
from .store import Store

__all__ = ["StudyResults", "collect", "squeal_level", "write_results"]


@dataclass(frozen=True)
class StudyResults:
    """Per state whose tasks all succeeded (``states``: their indices in the study): names,
    tracked frequency table rows, occurrence (percent per band), coupling pairs and the propensity
    score; the band centres; the ranking (positions in these lists, best first); the estimated
    level of each state's most frequent squeal (:func:`squeal_level`; None where it does not
    squeal); and the failed tasks (``{"task", "state", "name", "error"}``), whose states are
    left out."""

    states: list[int]
    failed: list[dict]
    names: list[str]
    mode_rows: list[dict]
    bands_hz: np.ndarray
    occurrence: np.ndarray
    n_variants: np.ndarray
    pairs: list[list[dict]]
    scores: np.ndarray
    ranking: list[int]
    contacts: list[list[dict]]
    levels: list[dict | None]


def collect(study: Study, out_dir: str | Path, *, partial: bool = False) -> StudyResults:
    """Gather the stored task results. Unfinished tasks are refused; failed ones too unless
    ``partial``, when the states with a failed task are left out (and listed)."""
    store = Store(out_dir)
    tasks = plan(study)
    keep, failed = _finished_states(study, tasks, store, out_dir, partial)
    modes = {
        t.state: store.read(t.id(study)) for t in tasks if t.kind == "modes" and t.state in keep
    }
    bands = third_octave_bands(
        max(study.squeal.wheel.f_min_hz, 400.0), min(study.squeal.wheel.f_max_hz, 5700.0)
    )
    unstable: dict[int, list] = {k: [] for k in keep}
    for t in sorted(
        (t for t in tasks if t.kind == "variants" and t.state in keep),
        key=lambda t: (t.state, t.start),
    ):
        unstable[t.state] += store.read(t.id(study))["unstable_hz"]
    n_var = np.array([len(unstable[k]) for k in keep])
    occ = np.array(
        [100.0 * band_counts(unstable[k], bands) / max(len(unstable[k]), 1) for k in keep]
    )
    states = [study.states[k] for k in keep]
    bases = [store.cached_basis(modes[k]["basis_key"]) for k in keep]
    pairs = [modes[k]["coupling_pairs"] for k in keep]
    scores = np.array(
        [
            propensity_score(occ[j] if study.rank_by_occurrence else [], pairs[j])
            for j in range(len(keep))
        ]
    )
    return StudyResults(
        states=keep,
        failed=failed,
        names=[s.name for s in states],
        mode_rows=_mode_rows(study, keep, states, bases, modes),
        bands_hz=bands[:, 1],
        occurrence=occ,
        n_variants=n_var,
        pairs=pairs,
        scores=scores,
        ranking=[int(i) for i in np.argsort(scores, kind="stable")],
        contacts=[modes[k].get("contacts", []) for k in keep],
        levels=[
            squeal_level(study.states[k].squeal, basis, unstable[k], bands, occ[j])
            for j, (k, basis) in enumerate(zip(keep, bases))
        ],
    )


def squeal_level(scenario, basis, unstable_hz, bands: np.ndarray, occurrence_row) -> dict | None:
    """The estimated level of a state's most frequent squeal: the band squealing in the most
    variants, its median unstable frequency, the wheel mode within 3 % of it that moves the
    contact most laterally, and that mode at saturation, its lateral contact velocity the
    scenario's lateral creep velocity |γ₂| V (:func:`femodal.rom.squeal.sound.saturation_sound`).
    None where no variant squeals, no mode is near or the creepage is zero."""
    if not np.max(occurrence_row, initial=0.0) > 0:
        return None
    b = int(np.argmax(occurrence_row))
    lo, centre, hi = bands[b]
    freqs = [f for variant in unstable_hz for f in variant if lo <= f < hi]
    sq = scenario.resolved(basis)
    contact = sq.contacts[0]
    velocity = abs(contact.creepage[1]) * sq.wheel.speed_m_s
    f = float(np.median(freqs))
    near = np.flatnonzero((basis.f_hz > 1.0) & (np.abs(basis.f_hz / f - 1) < 0.03))
    if not freqs or velocity == 0 or near.size == 0:
        return None
    psi = contact_shapes(
        basis,
        frame_side(basis, sq.wheel.side),
        contact_angle_deg=contact.contact_angle_deg,
        psi=point_shapes(basis, contact),
    )
    i = int(near[np.argmax(np.abs(psi[near, 1]))])
    sound = saturation_sound(basis, i, psi[i, 1], velocity)
    return {
        "band_hz": float(centre),
        "mode": sound.label,
        "f_hz": sound.f_hz,
        "contact_velocity_m_s": sound.contact_velocity_m_s,
        "lw_db": sound.lw_db,
        "spl_dba_2_5m": sound.spl_dba[0],
    }


def _finished_states(study, tasks, store, out_dir, partial):
    """The states whose tasks all finished and the failed tasks (refused unless ``partial``)."""
    errors = {f["task"]: f["error"] for f in store.failures()}
    missing = [t for t in tasks if not store.done(t.id(study))]
    unfinished = [t.id(study) for t in missing if t.id(study) not in errors]
    if unfinished or (missing and not partial):
        first = (unfinished or [missing[0].id(study)])[0]
        raise InputError(
            f"study '{study.name}': {len(missing)} task(s) not finished (e.g. {first}); run it "
            f"again."
        )
    failed = [
        {
            "task": t.id(study),
            "state": t.state,
            "name": study.states[t.state].name,
            "error": errors[t.id(study)].splitlines()[0],
        }
        for t in missing
    ]
    keep = [k for k in range(len(study.states)) if k not in {f["state"] for f in failed}]
    if not keep:
        raise InputError(
            f"study '{study.name}': every state failed (see "
            f"{Path(out_dir) / 'tasks'}/*.failed.json)."
        )
    return keep, failed


def _mode_rows(study, keep, states, bases, modes) -> list[dict]:
    """One row per mode and state, tracked to the reference state's modes by MAC on common
    material points (inside every state: below the deepest wear, scaled with each state)."""
    contact = {(k, m["index"]): m for k, r in modes.items() for m in r["modes"]}
    unscaled = min(float(b.nodes[:, 0].max()) / s.scale for b, s in zip(bases, states))
    worn = max([0.0] + [_worn_m(s.params) for s in states])
    s0 = states[0].scale
    points0 = sample_points(bases[0], below_radius_m=s0 * (unscaled - worn - 0.03))
    if len(bases) > 1 and all(s.scale == 1.0 for s in states):  # in every state's section
        points0 = points0[np.all([inside_section(b, points0) for b in bases[1:]], axis=0)]
    tracks = track_modes(bases, [points0 * (s.scale / s0) for s in states])
    ref = {i: bases[0].f_hz[i] for i in range(bases[0].n_modes)}
    rows = []
    for k, b, ids in zip(keep, bases, tracks):
        for i in range(b.n_modes):
            tid = int(ids[i]) if i < len(ids) else -1
            f_ref = ref.get(tid)
            rows.append(
                {
                    "state": k,
                    "name": study.states[k].name,
                    "label": b.label[i],
                    "n": int(b.n[i]),
                    "family": b.family[i],
                    "f_hz": float(b.f_hz[i]),
                    "track": tid,
                    "reference_label": bases[0].label[tid] if tid >= 0 else "",
                    "shift_percent": float(100 * (b.f_hz[i] / f_ref - 1)) if f_ref else None,
                    "contact_lateral": contact[(k, i)]["lateral"],
                    "contact_vertical": contact[(k, i)]["vertical"],
                }
            )
    return rows


def _worn_m(params) -> float:
    """The most radius a state's wear takes off one wheel, m (``radius_loss_m`` plus
    ``hollow_depth_m``, each wheel's own on a wheelset: ``right_wheel.hollow_depth_m``, ...)."""
    per_wheel: dict[str, float] = {}
    for key, value in params.items():
        wheel, _, name = key.rpartition(".")
        if name in ("radius_loss_m", "hollow_depth_m"):
            per_wheel[wheel] = per_wheel.get(wheel, 0.0) + float(value)
    return max(per_wheel.values(), default=0.0)


def _csv(rows: list[dict]) -> str:
    buf = io.StringIO()
    if rows:
        w = csv.DictWriter(buf, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    return buf.getvalue()


def _level_columns(level: dict | None) -> dict:
    keys = ("squeal_mode", "squeal_lw_db", "squeal_spl_dba_2_5m")
    if level is None:
        return dict.fromkeys(keys, "")
    return dict(zip(keys, (level["mode"], f"{level['lw_db']:.1f}", f"{level['spl_dba_2_5m']:.1f}")))


def write_results(study: Study, results: StudyResults, out_dir: str | Path) -> list[Path]:
    """Write ``modes.csv``, ``occurrence.csv``, ``ranking.csv``, ``study.json`` and the figures."""
    out = Path(out_dir)
    occ_rows = [
        {
            "state": s,
            "name": n,
            "band_hz": float(b),
            "occurrence_percent": float(results.occurrence[k, j]),
            "n_variants": int(results.n_variants[k]),
        }
        for k, (s, n) in enumerate(zip(results.states, results.names))
        for j, b in enumerate(results.bands_hz)
    ]
    rank_rows = [
        {
            "rank": r + 1,
            "state": results.states[k],
            "name": results.names[k],
            "score": float(results.scores[k]),
            "squealing_bands_per_variant": float(results.occurrence[k].sum() / 100),
            "coupling_prone_pairs": len(results.pairs[k]),
            **_level_columns(results.levels[k]),
        }
        for r, k in enumerate(results.ranking)
    ]
    files = {
        "modes.csv": _csv(results.mode_rows),
        "occurrence.csv": _csv(occ_rows),
        "ranking.csv": _csv(rank_rows),
        "study.json": json.dumps(
            {
                "name": study.name,
                "kind": study.kind,
                "seed": study.seed,
                "states": results.names,
                "ranking": rank_rows,
                "bands_hz": list(map(float, results.bands_hz)),
                "failed": results.failed,
                "contacts": [
                    {"state": s, "name": n, "contacts": c}
                    for s, n, c in zip(results.states, results.names, results.contacts)
                ],
                "score": "sum of P_b / 100 over the bands + 0.1 per "
                "coupling-prone pair with "
                "two-mode critical |mu| <= 0.6",
                "squeal_level": "estimate: the most frequent squeal band's wheel mode at "
                "saturation (lateral contact velocity |gamma2| V), free field, 2.5 m from the "
                "track centre, 1.2 m high (docs/theory/sound.md#saturation)",
                "levels": [
                    {"state": s, "name": n, **(level or {})}
                    for s, n, level in zip(results.states, results.names, results.levels)
                ],
            },
            indent=1,
        ),
    }
    paths = []
    for name, text in files.items():
        atomic_write(out / name, lambda tmp, text=text: Path(tmp).write_text(text))
        paths.append(out / name)
    paths += _figures(study, results, out / "figures")
    return paths


def _figures(study: Study, results: StudyResults, figs: Path) -> list[Path]:
    from ...viz.plots import _figure, save_figure  # lazy: plotting loads only when a command draws

    paths = []
    fig, ax = _figure(size=(8.0, 5.0))
    tracks: dict[int, list] = {}
    position = {s: k for k, s in enumerate(results.states)}
    for r in results.mode_rows:
        if r["track"] >= 0 and 300 <= r["f_hz"] <= 6000:
            tracks.setdefault(r["track"], []).append(
                (position[r["state"]], r["f_hz"], r["reference_label"])
            )
    for pts in tracks.values():
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", ms=3, lw=0.8)
        ax.annotate(
            pts[0][2],
            (pts[0][0], pts[0][1]),
            fontsize=6,
            xytext=(-18, 0),
            textcoords="offset points",
        )
    ax.set_xticks(range(len(results.names)), results.names, rotation=30, ha="right", fontsize=7)
    ax.set_ylabel("natural frequency [Hz]")
    ax.set_title(f"{study.name}: modes tracked across states (MAC)")
    ax.grid(True, alpha=0.3)
    paths += save_figure(fig, figs / "frequencies_by_state")[:1]
    if results.n_variants.sum() > 0:
        fig, ax = _figure(size=(8.0, 4.5))
        width = 0.8 / len(results.names)
        x = np.arange(len(results.bands_hz))
        for k, name in enumerate(results.names):
            ax.bar(x + k * width, results.occurrence[k], width, label=name)
        ax.set_xticks(x + 0.4 - width / 2, [f"{b:.0f}" for b in results.bands_hz], fontsize=8)
        ax.set_xlabel("one-third-octave band centre [Hz]")
        ax.set_ylabel("squeal occurrence [%]")
        ax.legend(fontsize=7)
        ax.set_title(f"{study.name}: occurrence over {int(results.n_variants.max())} variants")
        paths += save_figure(fig, figs / "occurrence")[:1]
    fig, ax = _figure(size=(7.0, 0.4 * len(results.names) + 1.5))
    order = results.ranking[::-1]
    ax.barh([results.names[k] for k in order], [results.scores[k] for k in order])
    ax.set_xlabel("propensity score (higher squeals more)")
    ax.set_title(f"{study.name}: ranking")
    paths += save_figure(fig, figs / "ranking")[:1]
    return paths
