"""The results store of a study: one JSON file per finished task, a manifest, failures, and
the cache of modal bases keyed by a hash of geometry + mesh + material + solve options.

Layout::

    DIR/manifest.json          study name, kind and every task id with its description
    DIR/tasks/<id>.json        a finished task's result (written atomically: present = done)
    DIR/tasks/<id>.failed.json the error of a failed task (retried on the next run)
    DIR/cache/<hash>.h5        modal bases, shared by every task that needs the same wheel
"""

from __future__ import annotations

import functools
import hashlib
import json
from dataclasses import asdict
from pathlib import Path

import numpy as np

from ...basis.files import load_basis, save_basis
from ...basis.modal import ModalBasis
from ...files import atomic_write
from ...wheelset.design import build_wheelset_section
from ...wheelset.job import WheelsetJob

__all__ = ["Store", "basis_key"]


# a task's id hashes its state's section, many times per run: a wheelset's is built once
_wheelset_section = functools.lru_cache(maxsize=1024)(build_wheelset_section)


def basis_key(job, scale: float = 1.0) -> str:
    """SHA-256 of everything that decides a modal basis: outlines, materials, parts, contact
    point, mesh and solve options, damping and the scale factor (of a wheelset job: its section,
    mesh, band and bearings)."""
    h = hashlib.sha256()
    if isinstance(job, WheelsetJob):
        s = _wheelset_section(job.design)
        bearings = None if job.bearings is None else asdict(job.bearings)
        options = [asdict(job.mesh), job.f_max_hz, job.n_max, job.journals, bearings]
    else:
        s = job.section
        options = [asdict(job.mesh), asdict(job.solve), dict(sorted(job.damping.items())), scale]
    _hash_section(h, s)
    h.update(
        json.dumps(
            [s.contact_point, list(s.refine_parts), *options], sort_keys=True, default=float
        ).encode()
    )
    return h.hexdigest()[:24]


def _hash_section(h, s) -> None:
    """Add a section's outlines, parts and materials to ``h``."""
    for region in s.regions:
        h.update(region.name.encode() + region.material.encode())
        h.update(
            np.ascontiguousarray(np.round(np.asarray(region.outline, dtype=float), 12)).tobytes()
        )
    for part in s.parts:
        h.update(part.name.encode())
        h.update(np.ascontiguousarray(np.round(np.asarray(part.points, dtype=float), 12)).tobytes())
    h.update(
        json.dumps({k: asdict(m) for k, m in sorted(s.materials.items())}, sort_keys=True).encode()
    )


class Store:
    """A study's folder of results (see the module docstring)."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        (self.root / "tasks").mkdir(parents=True, exist_ok=True)
        (self.root / "cache").mkdir(parents=True, exist_ok=True)

    def remove_stale_temporaries(self) -> list[Path]:
        """Remove the temporary files a killed worker left (``.NAME.*.tmp``, see
        :func:`~femodal.files.atomic_write`); call it while no task of this store runs.

        Returns
        -------
        list of Path
            The files removed.
        """
        stale = [p for folder in ("tasks", "cache") for p in (self.root / folder).glob(".*.tmp")]
        for path in stale:
            path.unlink(missing_ok=True)
        return stale

    def task_path(self, task_id: str) -> Path:
        """Path of a task's result file."""
        return self.root / "tasks" / f"{task_id}.json"

    def done(self, task_id: str) -> bool:
        """True when the task's result is stored."""
        return self.task_path(task_id).exists()

    def write(self, task_id: str, result: dict) -> None:
        """Store a task's result atomically (and drop an old failure record)."""
        text = json.dumps(result, indent=1, default=float)
        atomic_write(self.task_path(task_id), lambda tmp: Path(tmp).write_text(text))
        failed = self.root / "tasks" / f"{task_id}.failed.json"
        if failed.exists():
            failed.unlink()

    def fail(self, task_id: str, error: str) -> None:
        """Record a task's error."""
        text = json.dumps({"task": task_id, "error": error})
        atomic_write(
            self.root / "tasks" / f"{task_id}.failed.json", lambda tmp: Path(tmp).write_text(text)
        )

    def read(self, task_id: str) -> dict:
        """A stored task result."""
        return json.loads(self.task_path(task_id).read_text())

    def failures(self) -> list[dict]:
        """Every recorded failure."""
        return [
            json.loads(p.read_text()) for p in sorted((self.root / "tasks").glob("*.failed.json"))
        ]

    def write_manifest(self, manifest: dict) -> None:
        """Write the manifest atomically."""
        text = json.dumps(manifest, indent=1, default=float)
        atomic_write(self.root / "manifest.json", lambda tmp: Path(tmp).write_text(text))

    def cached_basis(self, key: str) -> ModalBasis | None:
        """The cached basis of ``key``, or None."""
        path = self.root / "cache" / f"{key}.h5"
        return load_basis(path) if path.exists() else None

    def cache_basis(self, key: str, basis: ModalBasis) -> Path:
        """Cache a basis under ``key``; returns its path."""
        path = self.root / "cache" / f"{key}.h5"
        save_basis(basis, path)
        return path
