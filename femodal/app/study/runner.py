"""Running a study: tasks, their execution (serially or on dask.distributed) and the results.

Tasks: one ``modes`` task per wheel state (modal basis from the cache or solved and cached,
frequency table, coupling-prone pairs) and, for occurrence, ``variants`` tasks of
``variants_per_task`` variants each (Nyquist per variant). Every task writes its result
atomically to the store; a re-run skips finished tasks, so an interrupted study completes
only what is missing. The variants of a study are drawn from its seed, the same for every
wheel state (common random numbers), so designs are compared on the same contact conditions.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import os
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from ...basis.mobility import contact_shapes
from ...basis.modal import ModalBasis
from ...basis.solve import solve_wheel
from ...fe.mesh import mesh_section
from ...geometry.section import scale_section
from ...rom.squeal.occurrence import draw_variants, variant_unstable_hz
from ...rom.wheel_rom import point_shapes
from ...wheelset.basis import frame_side
from ...wheelset.job import WheelsetJob
from .config import Study, WheelState
from .metrics import coupling_pairs
from .store import Store, basis_key

__all__ = ["Task", "plan", "execute_task", "state_basis", "RunStats", "run_study"]


@dataclass(frozen=True)
class Task:
    """One unit of work: ``kind`` ("modes" or "variants"), the state index and the variant slice."""

    kind: str
    state: int
    start: int = 0
    stop: int = 0

    def id(self, study: Study) -> str:
        """A stable id: kind, state, start and a digest of everything the result depends on."""
        state = study.states[self.state]
        text = json.dumps(
            [
                basis_key(state.wheel, state.scale),
                state.scale,
                dataclasses.asdict(state.squeal),
                study.seed,
                dataclasses.asdict(study.variation),
                study.n_variants,
            ],
            sort_keys=True,
            default=str,
        )
        digest = hashlib.sha256(text.encode()).hexdigest()[:10]
        return f"{self.kind}-{self.state:03d}-{self.start:05d}-{digest}"


def plan(study: Study) -> list[Task]:
    """Every task of the study: modes tasks first, then the variant chunks."""
    tasks = [Task("modes", k) for k in range(len(study.states))]
    step = max(1, study.variants_per_task)
    for k in range(len(study.states)):
        tasks += [
            Task("variants", k, i, min(i + step, study.n_variants))
            for i in range(0, study.n_variants, step)
        ]
    return tasks


def state_basis(state: WheelState, store: Store) -> tuple[ModalBasis, str]:
    """The state's modal basis from the cache, or solved (and cached); returns (basis, key).

    ``scale`` multiplies the section, the mesh sizes and divides the frequency limit, so a
    scaled wheel is meshed alike and keeps the same modes (geometric similarity)."""
    job = state.job()
    key = basis_key(job, state.scale)
    cached = store.cached_basis(key)
    if cached is not None:
        return cached, key
    if isinstance(job, WheelsetJob):
        basis = job.solve().basis
        store.cache_basis(key, basis)
        return basis, key
    s = state.scale
    section = scale_section(job.section, s) if s != 1.0 else job.section
    mesh_spec = dataclasses.replace(
        job.mesh,
        **{
            f.name: getattr(job.mesh, f.name) * s
            for f in dataclasses.fields(job.mesh)
            if f.name.endswith("_m")
        },
    )
    options = dataclasses.replace(
        job.solve, f_max_hz=job.solve.f_max_hz / s, fit_radius_m=job.solve.fit_radius_m * s
    )
    basis = solve_wheel(section, mesh_section(section, mesh_spec), options, damping=job.damping)
    store.cache_basis(key, basis)
    return basis, key


def _modes_result(study: Study, k: int, store: Store) -> dict:
    basis, key = state_basis(study.states[k], store)
    sq = study.states[k].squeal.resolved(basis)
    c = sq.contacts[0]
    # at the first contact's own point (a wheelset's left wheel, a contact from the profiles)
    side = frame_side(basis, sq.wheel.side)
    at_point = point_shapes(basis, c)
    psi = contact_shapes(basis, side, psi=at_point)
    modes = [
        {
            "index": i,
            "label": basis.label[i],
            "n": int(basis.n[i]),
            "family": basis.family[i],
            "f_hz": float(basis.f_hz[i]),
            "lateral": float(psi[i, 1]),
            "vertical": float(psi[i, 2]),
        }
        for i in range(basis.n_modes)
    ]
    pairs = coupling_pairs(basis, c.k_hertz_n_per_m, c.contact_angle_deg, side, psi=at_point)
    contacts = [
        {
            "name": x.name,
            "contact_angle_deg": x.contact_angle_deg,
            "normal_load_n": x.normal_load_n,
            "k_hertz_n_per_m": x.k_hertz_n_per_m,
            "point_rz": list(x.point_rz) if x.point_rz else None,
        }
        for x in sq.contacts
    ]
    return {
        "state": k,
        "name": study.states[k].name,
        "params": dict(study.states[k].params),
        "basis_key": key,
        "modes": modes,
        "coupling_pairs": pairs,
        "contacts": contacts,
    }


def _variants_result(study: Study, task: Task, store: Store) -> dict:
    basis, _ = state_basis(study.states[task.state], store)
    sq = study.states[task.state].squeal.resolved(basis)
    rail, _ = sq.rail_model()
    variants = draw_variants(
        sq.wheel.speed_m_s, sq.contacts, sq.friction, study.n_variants, study.seed, study.variation
    )
    unstable = [
        variant_unstable_hz(
            basis,
            v,
            rail,
            side=sq.wheel.side,
            f_min_hz=sq.wheel.f_min_hz,
            f_max_hz=sq.wheel.f_max_hz,
        )
        for v in variants[task.start : task.stop]
    ]
    return {"state": task.state, "start": task.start, "stop": task.stop, "unstable_hz": unstable}


def execute_task(study: Study, task: Task, root: str) -> tuple[str, str]:
    """Run one task and store its result; returns (task id, "done" | "skipped" | "failed").
    A failure is recorded with its error in the store and does not raise."""
    store = Store(root)
    task_id = task.id(study)
    if store.done(task_id):
        return task_id, "skipped"
    try:
        result = (
            _modes_result(study, task.state, store)
            if task.kind == "modes"
            else _variants_result(study, task, store)
        )
        store.write(task_id, result)
        return task_id, "done"
    except Exception as exc:  # one bad design must not stop a study of hundreds
        store.fail(task_id, f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}")
        return task_id, "failed"


@dataclass(frozen=True)
class RunStats:
    """How many tasks ran, were already done, or failed in this run; ``pending`` were left."""

    executed: int
    skipped: int
    failed: int
    pending: int


def _client(workers: int | None, scheduler: str | None):
    from distributed import (  # lazy: dask loads only when this runs (start-up time)
        Client,
        LocalCluster,
    )

    if scheduler:
        return Client(scheduler), None
    n = workers or max(1, min(os.cpu_count() or 1, 4))
    cluster = LocalCluster(
        n_workers=n,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        silence_logs=logging.ERROR,
    )
    return Client(cluster), cluster


def run_study(
    study: Study,
    out_dir: str | Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    serial: bool = False,
    max_tasks: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> RunStats:
    """Run the study's missing tasks into ``out_dir``.

    ``serial`` runs in this process; otherwise on a local dask cluster of ``workers``
    processes (default: the machine's cores, at most 4) or on the cluster at ``scheduler``.
    ``max_tasks`` stops after that many tasks (what an interruption leaves). ``progress(done,
    total)`` is called after each task.
    """
    store = Store(out_dir)
    store.remove_stale_temporaries()  # what a run killed mid-write left
    tasks = plan(study)
    store.write_manifest(
        {
            "name": study.name,
            "kind": study.kind,
            "seed": study.seed,
            "n_variants": study.n_variants,
            "states": [
                {"name": s.name, "params": dict(s.params), "scale": s.scale} for s in study.states
            ],
            "tasks": [{"id": t.id(study), **dataclasses.asdict(t)} for t in tasks],
        }
    )
    todo = [t for t in tasks if not store.done(t.id(study))]
    skipped = len(tasks) - len(todo)
    if max_tasks is not None:
        todo = todo[:max_tasks]
    counts = {"done": 0, "skipped": 0, "failed": 0}
    total = len(todo)
    if serial or not todo:
        for i, t in enumerate(todo):
            counts[execute_task(study, t, str(store.root))[1]] += 1
            if progress:
                progress(i + 1, total)
    else:
        from distributed import as_completed  # lazy: dask loads only when this runs (start-up time)

        client, cluster = _client(workers, scheduler)
        try:
            modes = [t for t in todo if t.kind == "modes"]
            rest = [t for t in todo if t.kind != "modes"]
            finished = 0
            for batch in (modes, rest):  # modes first: they fill the basis cache for the variants
                futures = [
                    client.submit(execute_task, study, t, str(store.root.resolve()), pure=False)
                    for t in batch
                ]
                for future in as_completed(futures):
                    counts[future.result()[1]] += 1
                    finished += 1
                    if progress:
                        progress(finished, total)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    pending = len(tasks) - skipped - counts["done"] - counts["skipped"]
    return RunStats(
        executed=counts["done"],
        skipped=skipped + counts["skipped"],
        failed=counts["failed"],
        pending=pending,
    )
