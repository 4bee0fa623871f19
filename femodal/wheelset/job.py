"""A wheelset job: the axle and two wheels meshed as one section, solved free or on its axle
boxes, every mode below a limit named (SI units).

Examples
--------
>>> from femodal.wheelset.job import WheelsetJob
>>> modes = WheelsetJob().run()                                        # doctest: +SKIP
>>> [m.label for m in modes[:3]]                                       # doctest: +SKIP
['T1', 'B1', 'B2']
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Callable, NamedTuple

import numpy as np
import shapely
from shapely.geometry import Polygon

from ..basis.modal import ModalBasis
from ..basis.solve import SolveOptions
from ..errors import InputError
from ..fe.assemble import HarmonicOperators, assemble_operators
from ..fe.bearings import BearingSprings
from ..fe.eigen import solve_harmonic
from ..fe.harmonics import map_harmonics, resolve_workers
from ..fe.mesh import MeshSpec, SectionMesh, mesh_section
from ..geometry.section import Section
from ..limits import require_band
from ..wheel.design import build_wheel_section
from ..wheel.job import WheelJob
from .basis import wheelset_basis
from .design import EXAMPLE_WHEELSET, WheelsetDesign, build_wheelset_section, wheel_placement
from .journals import SEATS, reduce_journals
from .modes import WheelsetMode, identify_wheelset_modes

__all__ = ["WheelsetJob", "WheelsetResult"]


INSIDE_M = 1e-6
"""Lone-wheel nodes are read where they lie at least this far (m) inside the wheel's region of
the wheelset (the boundary ones, moved by rounding, may fall just outside its mesh)."""


def _inside(points: np.ndarray, outline: np.ndarray) -> np.ndarray:
    """Indices of ``points`` inside the region ``outline`` by at least :data:`INSIDE_M`."""
    region = Polygon(outline).buffer(-INSIDE_M)
    return np.flatnonzero(shapely.contains_xy(region, points[:, 0], points[:, 1]))


def _solve_all(
    ops: HarmonicOperators,
    n_max: int,
    f_max_hz: float,
    workers: int,
    progress: Callable[[int], None] | None = None,
) -> dict:
    """Harmonics 0..n_max of ``ops`` (:func:`femodal.fe.harmonics.map_harmonics`), by n."""
    solved = map_harmonics(
        lambda k: solve_harmonic(ops, k, f_max_hz), n_max, workers=workers, progress=progress
    )
    return dict(enumerate(solved))


class _Solved(NamedTuple):
    """What the named modes came from: the section, its mesh and operators, the solved
    harmonics and the modes."""

    section: Section
    mesh: SectionMesh
    ops: HarmonicOperators
    blocks: dict
    modes: list


@dataclass(frozen=True, kw_only=True)
class WheelsetResult:
    """A solved wheelset.

    Attributes
    ----------
    modes : list of WheelsetMode
        Every elastic mode below the limit, named, in frequency order (Hz).
    basis : ModalBasis
        The same modes with the rigid-body ones, as a basis (:mod:`femodal.wheelset.basis`;
        shapes in kg^-1/2), with the journals' Craig-Bampton ingredients when the job asked for
        them.
    """

    modes: list[WheelsetMode]
    basis: ModalBasis


@dataclass(frozen=True, kw_only=True)
class WheelsetJob:
    """A wheelset, its mesh sizes, the band and the supports.

    Parameters
    ----------
    design : WheelsetDesign
        Axle and wheels (m).
    mesh : MeshSpec
        Element sizes (m), for the wheelset and the lone wheels its modes are named after.
    f_max_hz : float
        Frequency limit, Hz.
    n_max : int
        Highest harmonic.
    bearings : BearingSprings or None
        The springs of each axle box; None: free-free (for multibody export and squeal).
    journals : bool
        Also reduce the free wheelset to its two journals (fixed-interface and constraint modes
        to ``f_max_hz``, :mod:`femodal.wheelset.journals`), for ``femodal export --interface
        journals``.
    seat : {"rigid", "distributing"}
        How each bearing seat meets its master (:data:`femodal.wheelset.journals.SEATS`): rigid
        (RBE2)
        or distributing (RBE3: the seat keeps its stiffness, so that the free body tends to the
        free-free wheelset).
    """

    design: WheelsetDesign = EXAMPLE_WHEELSET
    mesh: MeshSpec = MeshSpec(size_m=0.02, tread_size_m=0.008)
    f_max_hz: float = 3000.0
    n_max: int = 8
    bearings: BearingSprings | None = None
    journals: bool = True
    seat: str = "rigid"

    def check(self) -> "WheelsetJob":
        """Check the band and the mesh; returns ``self`` or raises an InputError."""
        if not self.f_max_hz > 0:
            raise InputError(f"[solve] f_max_hz = {self.f_max_hz!r} must be a positive frequency.")
        require_band(self.f_max_hz, "[solve] f_max_hz")
        if (
            isinstance(self.n_max, bool)
            or not isinstance(self.n_max, int)
            or not 0 <= self.n_max <= 30
        ):
            raise InputError(f"[solve] n_max = {self.n_max!r} must be a whole number from 0 to 30.")
        self.mesh.check()
        if self.bearings is not None:
            self.bearings.check()
        if self.seat not in SEATS:
            raise InputError(
                f"[flexible_body] seat = {self.seat!r} must be one of {', '.join(SEATS)}."
            )
        build_wheelset_section(self.design)  # the geometry, before any meshing
        return self

    def _named(self, progress, workers: int) -> _Solved:
        """Mesh, solve every harmonic and name the modes."""
        self.check()
        section = build_wheelset_section(self.design)
        mesh = mesh_section(section, self.mesh)
        supports = (
            None
            if self.bearings is None
            else {"journal_right": self.bearings, "journal_left": self.bearings}
        )
        ops = assemble_operators(mesh, section.materials, boundary="free", bearings=supports)
        blocks = _solve_all(ops, self.n_max, self.f_max_hz, workers, progress)
        lone, bases = {}, {}
        for side, wheel in (("right", self.design.right), ("left", self.design.left)):
            if wheel not in bases:  # two equal wheels: one lone basis
                # the lone wheel, clamped at its bore, whose labels the wheel modes take
                bases[wheel] = WheelJob(
                    section=build_wheel_section(wheel),
                    design=wheel,
                    mesh=self.mesh,
                    solve=SolveOptions(f_max_hz=1.5 * self.f_max_hz, n_max=self.n_max),
                ).run(workers=workers)
            basis = bases[wheel]
            move = wheel_placement(self.design, side)
            nodes = move(basis.nodes)
            keep = _inside(nodes, section.regions[1 if side == "right" else 2].outline)
            contact = move([basis.contact_point])[0]
            nearest = keep[np.argmin(np.linalg.norm(nodes[keep] - contact, axis=1))]
            lone[side] = (basis, nodes, nodes[nearest], keep)
        modes = identify_wheelset_modes(ops, blocks, lone)
        return _Solved(section, mesh, ops, blocks, modes)

    def run(
        self, progress: Callable[[int], None] | None = None, workers: int | None = None
    ) -> list[WheelsetMode]:
        """Mesh, solve every harmonic and name the modes (:meth:`solve` without the basis).

        Parameters
        ----------
        progress : callable, optional
            Called with each harmonic n as it is solved, in n order.
        workers : int, optional
            Harmonics solved at the same time (threads, one BLAS thread each: the result does
            not depend on it); default: the cores available.

        Returns
        -------
        list of WheelsetMode
            Every elastic mode below ``f_max_hz``, in frequency order.
        """
        return self._named(progress, resolve_workers(workers)).modes

    def solve(
        self, progress: Callable[[int], None] | None = None, workers: int | None = None
    ) -> WheelsetResult:
        """Mesh, solve every harmonic, name the modes and build the basis.

        Parameters
        ----------
        progress : callable, optional
            Called with each harmonic n as it is solved, in n order (the journals' harmonics
            after, n_max + 1 more calls, when ``journals``).
        workers : int, optional
            Harmonics solved at the same time (threads, one BLAS thread each: the result does
            not depend on it); default: the cores available.

        Returns
        -------
        WheelsetResult
            The named modes and the basis (frequencies in Hz, shapes in kg^-1/2).
        """
        workers = resolve_workers(workers)
        section, mesh, ops, blocks, modes = self._named(progress, workers)
        journals = None
        if self.journals:
            half = self.design.axle.bearing_centres_m / 2  # the masters at the bearing centres
            free = dataclasses.replace(ops, springs={})
            journals = reduce_journals(
                free,
                mesh,
                self.f_max_hz,
                self.n_max,
                solve_all=lambda held, n_max, f_max: _solve_all(
                    held,
                    n_max,
                    f_max,
                    workers,
                    None if progress is None else lambda n: progress(self.n_max + 1 + n),
                ),
                master_z_m=(half, -half),
                seat=self.seat,
            )
        basis = wheelset_basis(
            section,
            mesh,
            ops,
            blocks,
            modes,
            f_max_hz=self.f_max_hz,
            n_max=self.n_max,
            journals=journals,
        )
        return WheelsetResult(modes=modes, basis=basis)
