"""What a squeal job's run checks in the files it names before it computes (SI units): the basis
file is a basis, each contact's own point lies on its boundary, a waveguide rail's file is a
rail result, and the microphones stand in the air. ``femodal validate squeal`` runs the same
checks, so that "valid" means the run will start."""

from __future__ import annotations

from femodal.basis.modal import ModalBasis
from femodal.rail.store import load_rail_result
from femodal.wheelset.basis import is_wheelset_basis

from ..wheel_rom import point_shapes
from .sound import microphone_points

__all__ = ["check_scenario_files"]


def check_scenario_files(scenario, basis: ModalBasis | None = None) -> ModalBasis | None:
    """Open and check the files a squeal scenario names, as its run does before computing.

    Parameters
    ----------
    scenario : SquealScenario
        The checked scenario (:meth:`~femodal.rom.squeal.scenario.SquealScenario.check`).
    basis : ModalBasis, optional
        The wheel's basis (Hz, kg^-1/2, m) where the caller has it; else the scenario's
        ``[wheel] basis`` file is read where it names one (none with a mode table; without
        either, the checks that need the basis are left to the run).

    Returns
    -------
    ModalBasis or None
        The basis checked against (None for a mode table).

    Raises
    ------
    InputError
        Naming the field: the basis file (its kind and datasets), a contact's ``point_rz`` off
        the meshed boundary, the rail file, or a microphone inside the body.
    """
    if basis is None and not scenario.wheel_modes and scenario.wheel.basis:
        basis = scenario.load_basis()[0]
    if scenario.rail.model == "safe":
        load_rail_result(scenario.rail.file)
    if basis is None:
        return None
    if is_wheelset_basis(basis) or not scenario.contact.from_profiles:
        # the contacts on their wheels (a profile pair's search is the run's computation)
        scenario = scenario.resolved(basis)
    for contact in scenario.contacts:
        point_shapes(basis, contact)
    if scenario.sound is not None:
        microphone_points(basis, scenario.sound)
    return basis
