"""A rail job: the rail on its pads, the section mesh and the frequency solve (SI units).

The library twin of ``femodal rail``: :meth:`RailJob.run` solves the waveguide over the job's
frequencies (docs/theory/rail-waveguide.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ..fe.mesh import MeshSpec
from .section import PadSpec, RailSpec
from .solve import RAIL_MESH, RailResult, RailSolve, solve_rail

__all__ = ["RailJob", "example_rail_job", "EXAMPLE_PAD"]

EXAMPLE_PAD = PadSpec(
    stiffness_per_pad_n_per_m=100e6,
    spacing_m=0.6,
    thickness_m=0.01,
    loss_factor=0.25,
    nu=0.45,
    rho=0.0,
)
"""Resilient pads of the example track: 100 MN/m per pad every 0.6 m, 10 mm thick, loss factor
0.25, massless (docs/theory/rail-waveguide.md#formulation)."""


@dataclass(frozen=True, kw_only=True)
class RailJob:
    """A rail job: the rail and pad, the mesh and the frequency solve.

    Parameters
    ----------
    spec : RailSpec
        Rail outline, material, pad and response points (m, Pa, kg/m^3).
    mesh : MeshSpec
        Element sizes of the rail section (m).
    solve : RailSolve
        Frequencies (Hz), number of waves and the contact angle (degrees).
    """

    spec: RailSpec = RailSpec()
    mesh: MeshSpec = RAIL_MESH
    solve: RailSolve = RailSolve()

    def run(
        self, progress: Callable[[int], None] | None = None, workers: int | None = None
    ) -> RailResult:
        """Solve the rail over the job's frequencies.

        Parameters
        ----------
        progress : callable, optional
            Called with the index of each frequency as it is solved.
        workers : int, optional
            Frequencies solved at the same time (threads; the same result for any number);
            default the cores available.

        Returns
        -------
        RailResult
            Waves, dispersion, cut-on frequencies (Hz) and mobilities (m/(s N)).
        """
        return solve_rail(self.spec, self.mesh, self.solve, progress=progress, workers=workers)


def example_rail_job() -> RailJob:
    """The built-in example: 60E1 on 100 MN/m pads every 0.6 m, contact angle 3.5 degrees.

    Returns
    -------
    RailJob
        The job of ``femodal rail --example``.
    """
    return RailJob(spec=RailSpec(pad=EXAMPLE_PAD), solve=RailSolve(contact_angle_deg=3.5))
