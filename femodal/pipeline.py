"""The wheel job end to end: section -> mesh -> modal basis -> files."""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from .basis import ModalBasis, save_basis, write_modes_json
from .config import WheelJob
from .mesh import mesh_section
from .solve import solve_modal_basis

__all__ = ["WheelResult", "run_wheel", "OUTPUT_FILES"]

OUTPUT_FILES = ("basis.h5", "modes.json", "section.msh", "outline.csv")


@dataclass(frozen=True, kw_only=True)
class WheelResult:
    """The basis and the files written for it."""

    basis: ModalBasis
    files: tuple[Path, ...]


def _write_outline(job: WheelJob, path: Path) -> None:
    lines = ["region,r_m,z_m"]
    for region in job.section.regions:
        closed = np.vstack([region.outline, region.outline[:1]])
        lines += [f"{region.name},{r:.9g},{z:.9g}" for r, z in closed]
    path.write_text("\n".join(lines) + "\n")


def run_wheel(job: WheelJob, out_dir: str | Path, progress: Callable[[int], None] | None = None) -> WheelResult:
    """Mesh, solve and write ``basis.h5``, ``modes.json``, ``section.msh`` and ``outline.csv``.

    Everything is computed in a temporary folder inside ``out_dir``'s parent and moved
    into ``out_dir`` only when all files are complete, so a failed run leaves nothing.
    """
    out = Path(out_dir)
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out.parent, prefix=f".{out.name}.") as tmp:
        tmp = Path(tmp)
        section_mesh = mesh_section(job.section, job.mesh, path=tmp / "section.msh")
        opts = job.solve
        basis = solve_modal_basis(
            job.section, section_mesh, f_max_hz=opts.f_max_hz, n_max=opts.n_max, boundary=opts.boundary,
            rotation_method=opts.rotation_method, fit_radius_m=opts.fit_radius_m, damping=job.damping, family_rule=opts.family_rule,
            progress=progress,
        )
        save_basis(basis, tmp / "basis.h5")
        write_modes_json(basis, tmp / "modes.json")
        _write_outline(job, tmp / "outline.csv")
        out.mkdir(exist_ok=True)
        for name in OUTPUT_FILES:
            os.replace(tmp / name, out / name)
    return WheelResult(basis=basis, files=tuple(out / name for name in OUTPUT_FILES))
