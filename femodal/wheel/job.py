"""A wheel job: a section, its mesh sizes and solve options, run to a modal basis (SI units).

The library twin of ``femodal wheel``: :class:`WheelJob` holds what a job file says, and
:meth:`WheelJob.run` meshes the section and solves every harmonic.

Examples
--------
>>> from femodal.wheel.job import example_job
>>> basis = example_job().run()                                          # doctest: +SKIP
>>> basis.label[:3]                                                      # doctest: +SKIP
('(1,0)', '(0,0)', '(2,0)')
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Mapping

import numpy as np

from ..basis.modal import ModalBasis
from ..basis.solve import SolveOptions, solve_wheel
from ..errors import InputError
from ..fe.mesh import MeshSpec, mesh_section
from ..geometry.section import Section
from .design import EXAMPLE_WHEEL, WheelDesign, build_wheel_section

__all__ = ["WheelJob", "example_job", "plausibility", "refuse_unusual", "PLAUSIBLE_RADIUS_M"]

log = logging.getLogger(__name__)

PLAUSIBLE_RADIUS_M = (0.15, 0.7)
"""Rolling radii of railway and tram wheels, m; outside it an error unless the job allows
unusual wheels (a millimetre slip, or a scale model)."""


@dataclass(frozen=True, kw_only=True)
class WheelJob:
    """A wheel job: the section, mesh sizes, solve options and damping overrides.

    Parameters
    ----------
    section : Section
        The (r, z) cross-section with its regions, materials and boundary parts (m).
    mesh : MeshSpec
        Element sizes (m).
    solve : SolveOptions
        Frequency limit (Hz), harmonics, boundary condition and solver options.
    damping : mapping of str to float
        Viscous damping ratios by mode label or family, overriding the default.
    design : WheelDesign or None
        The parametric design the section was built from, if any.
    """

    section: Section
    mesh: MeshSpec = MeshSpec()
    solve: SolveOptions = SolveOptions()
    damping: Mapping[str, float] = field(default_factory=dict)
    design: WheelDesign | None = None

    def run(
        self,
        progress: Callable[[int], None] | None = None,
        msh_path: str | Path | None = None,
        workers: int | None = None,
        meshed: Callable[[int], None] | None = None,
    ) -> ModalBasis:
        """Mesh the section and solve every harmonic.

        Parameters
        ----------
        progress : callable, optional
            Called with each harmonic n as it is solved.
        msh_path : str or Path, optional
            Also write the gmsh mesh there.
        workers : int, optional
            Harmonics solved at the same time (threads); the result does not depend on it.
        meshed : callable, optional
            Called with the number of nodes once the section is meshed (before the solve).

        Returns
        -------
        ModalBasis
            Every mode below ``solve.f_max_hz``, classified and mass-normalised.
        """
        section_mesh = mesh_section(self.section, self.mesh, path=msh_path)
        log.info(
            "meshed the section: %d nodes, %d elements",
            len(section_mesh.nodes),
            section_mesh.mesh.t.shape[1],
        )
        if meshed is not None:
            meshed(len(section_mesh.nodes))
        return solve_wheel(
            self.section,
            section_mesh,
            self.solve,
            damping=self.damping,
            progress=progress,
            workers=workers,
        )


def _radius_note(job: WheelJob) -> str | None:
    if job.design is not None:
        radius, name = job.design.nominal_radius_m, "[wheel] nominal_radius_m"
    else:
        radius, name = job.section.contact_point[0], "the radius of [section] contact_point"
    lo, hi = PLAUSIBLE_RADIUS_M
    if lo <= radius <= hi:
        return None
    return (
        f"{name} = {radius:g} m is outside {lo}-{hi} m (railway and tram wheels); check the units"
    )


def refuse_unusual(job: WheelJob) -> None:
    """Refuse a wheel outside the railway range before minutes of solving.

    Parameters
    ----------
    job : WheelJob
        The job (its section in m).

    Raises
    ------
    InputError
        When the rolling radius (m) is outside :data:`PLAUSIBLE_RADIUS_M`; the message names the
        override (``--allow-unusual`` on the command line).
    """
    note = _radius_note(job)
    if note is not None:
        raise InputError(f"{note}, or pass --allow-unusual to solve it anyway.")


def example_job() -> WheelJob:
    """The built-in example: the 920 mm S1002 wheel with default mesh and solve options.

    Returns
    -------
    WheelJob
        The job of ``femodal wheel --example``.
    """
    return WheelJob(section=build_wheel_section(EXAMPLE_WHEEL), design=EXAMPLE_WHEEL)


def plausibility(job: WheelJob) -> list[str]:
    """One-line warnings for unusual but possible values of a wheel job.

    Parameters
    ----------
    job : WheelJob
        The job.

    Returns
    -------
    list of str
        A rolling radius outside :data:`PLAUSIBLE_RADIUS_M` (m), a mesh size above a tenth of
        the section.
    """
    notes = [] if _radius_note(job) is None else [_radius_note(job)]
    outline = np.vstack([r.outline for r in job.section.regions])
    extent = float(np.ptp(outline, axis=0).max())
    if job.mesh.size_m > 0.1 * extent:
        notes.append(
            f"[mesh] size_m = {job.mesh.size_m:g} m is more than a tenth of the section "
            f"({extent:.3g} m); "
            f"frequencies will be coarse."
        )
    return notes
