"""Wheel and rail seen at the contact points: mobility sources for the squeal solvers.

A source has ``outputs`` (names ``contact.d``) and ``mobility(f_hz, outputs)``; a
:class:`~rom.statespace.ModalModel` is one. Outputs a source lacks (a one-mode equivalent
wheel has no spin) count as rigid in that direction: zero mobility.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import Callable, Mapping, Sequence

import numpy as np

from femodal.errors import InputError
from femodal.frames import axial_rotation

from ..contact.point import ContactPoint, output_names
from ..statespace import ContactFrame, ModalModel, combine

__all__ = [
    "on_two_rails",
    "DIRECTIONS",
    "contact_outputs",
    "rail_rotation",
    "rail_at_contacts",
    "in_contact_frames",
    "AnalyticRail",
    "mobility_at",
    "shapes_at",
]

DIRECTIONS = (1, 2, 3, 6)


def contact_outputs(contacts: Sequence[ContactPoint]) -> tuple[str, ...]:
    """All contacts' outputs in solver order: contact-major, directions (1, 2, 3, 6).

    Parameters
    ----------
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).

    Returns
    -------
    tuple of str
        Output names (no units).
    """
    names = [c.name for c in contacts]
    if len(set(names)) != len(names):
        raise InputError(f"contact names {names} must be distinct.")
    return tuple(o for c in contacts for o in output_names(c.name, DIRECTIONS))


def rail_rotation(contact_angle_deg: float) -> np.ndarray:
    """4 x 4 passive rotation of rail directions (1, 2, 3, 6) by the contact angle about e1.

    The rail ROM has no roll (4) or pitch (5) DOFs, so spin stays spin and a lateral offset
    on the rail head does not couple roll into the normal direction.

    Parameters
    ----------
    contact_angle_deg : float
        Contact angle, degrees.

    Returns
    -------
    numpy.ndarray
        (4, 4), dimensionless.
    """
    R = np.eye(4)
    R[:3, :3] = axial_rotation(contact_angle_deg)
    return R


def rail_at_contacts(rail: ModalModel, contacts: Sequence[ContactPoint]) -> ModalModel:
    """A one-point rail model with outputs ``("1", "2", "3", "6")`` (any subset) seen at every
    contact, rotated to each contact angle; all contacts share the rail's modes.

    Parameters
    ----------
    rail : ModalModel
        A one-point rail model (1/s^2, 1/s, kg^-1/2).
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).

    Returns
    -------
    ModalModel
        The rail at every contact.
    """
    rows = []
    for c in contacts:
        full = np.zeros((4, rail.n_modes))
        for k, d in enumerate(DIRECTIONS):
            if str(d) in rail.outputs:
                full[k] = rail.shapes[rail.outputs.index(str(d))]
        rows.append(rail_rotation(c.contact_angle_deg) @ full)
    return ModalModel(
        stiffness=rail.stiffness,
        damping=rail.damping,
        shapes=np.vstack(rows),
        outputs=contact_outputs(contacts),
        modes=rail.modes,
        frames=tuple(ContactFrame.of(c) for c in contacts),
    )


def on_two_rails(rails: Sequence[ModalModel]) -> ModalModel:
    """The rails under each wheel of a wheelset (:func:`rail_at_contacts` of each wheel's
    contacts) as one model: their modes apart, so there is no mobility between the rails.

    Parameters
    ----------
    rails : sequence of ModalModel
        Each wheel's rail at its contacts (SI).

    Returns
    -------
    ModalModel
        One model of both rails.
    """
    joined = combine(rails)
    return dataclasses.replace(joined, frames=tuple(f for r in rails for f in r.frames))


def _check_frames(model: ModalModel, contacts: Sequence[ContactPoint], body: str) -> None:
    """A model built for contacts must have been built for these (angle, offset, point)."""
    have = {f.name: f for f in model.frames}
    for c in contacts:
        want, got = ContactFrame.of(c), have.get(c.name)
        if got is not None and (
            abs(got.contact_angle_deg - want.contact_angle_deg) > 1e-9
            or np.any(np.abs(np.subtract(got.offset_m, want.offset_m)) > 1e-12)
            or got.point_rz != want.point_rz
        ):
            raise InputError(
                f"contact '{c.name}': the {body} model was built for angle "
                f"{got.contact_angle_deg:g} deg, offset {list(got.offset_m)} m, point "
                f"{got.point_rz}; the contact has {want.contact_angle_deg:g} deg, "
                f"{list(want.offset_m)} m, {want.point_rz}: rebuild it for these contacts."
            )


def _rotate_to(shapes: np.ndarray, model: ModalModel, c: ContactPoint, body: str) -> None:
    """Turn the nominal-frame outputs of contact ``c`` in ``shapes`` to its angle, in place."""
    rows = {
        d: model.outputs.index(f"{c.name}.{d}")
        for d in (1, 2, 3, 5, 6)
        if f"{c.name}.{d}" in model.outputs
    }
    R = axial_rotation(c.contact_angle_deg)
    block = np.array([shapes[rows[d]] if d in rows else np.zeros(model.n_modes) for d in (1, 2, 3)])
    rotated = R @ block
    for k, d in enumerate((1, 2, 3)):
        if d in rows:
            shapes[rows[d]] = rotated[k]
        elif np.any(rotated[k] != 0):
            raise InputError(
                f"contact '{c.name}': the contact angle mixes output {c.name}.{d}, which the "
                f"{body} model lacks; give outputs .2 and .3 together."
            )
    if 6 in rows:
        if 5 not in rows:
            raise InputError(
                f"contact '{c.name}': at a contact angle the spin {c.name}.6 needs {c.name}.5 too."
            )
        b5, b6 = shapes[rows[5]].copy(), shapes[rows[6]].copy()
        shapes[rows[5]] = R[1, 1] * b5 + R[1, 2] * b6
        shapes[rows[6]] = R[2, 1] * b5 + R[2, 2] * b6


def in_contact_frames(
    model: ModalModel, contacts: Sequence[ContactPoint], body: str = "wheel"
) -> ModalModel:
    """``model`` with its outputs in each contact's frame.

    A model built for the contacts (``frames`` set, by ``wheel_rom`` or :func:`rail_at_contacts`)
    must match them: another angle, offset or boundary point is an error (it would be silently
    ignored otherwise). A model without frames (a user's, in the nominal frame) has its outputs
    ``name.1, name.2, name.3`` rotated by each contact angle (and ``name.6`` with ``name.5``); an
    offset or boundary point needs the shapes there, which such a model does not hold: an error.

    Parameters
    ----------
    model : ModalModel
        The body (SI).
    contacts : sequence of ContactPoint
        The linearised contacts (N/m, N, m/s).
    body : str
        The body's name, for the message.

    Returns
    -------
    ModalModel
        Its outputs in the contact frames.
    """
    if model.frames is not None:
        _check_frames(model, contacts, body)
        return model
    shapes = model.shapes.copy()
    for c in contacts:
        if body == "wheel" and (
            np.any(np.asarray(c.offset_m) != 0) or getattr(c, "point_rz", None) is not None
        ):
            raise InputError(
                f"contact '{c.name}': an offset or boundary point needs the {body}'s shapes there; "
                "build the model with femodal.rom.wheel_rom(..., contacts=...) instead of in the "
                "nominal frame."
            )
        if c.contact_angle_deg != 0:
            _rotate_to(shapes, model, c, body)
    return ModalModel(
        stiffness=model.stiffness,
        damping=model.damping,
        shapes=shapes,
        outputs=model.outputs,
        modes=model.modes,
        frames=tuple(ContactFrame.of(c) for c in contacts),
    )


@dataclass(frozen=True)
class AnalyticRail:
    """Rail point mobilities per direction placed at the contacts, rotated to each contact angle.

    Between contacts the point mobility is used (the contacts lie on one rail head).

    Attributes
    ----------
    point : mapping of int to callable
        Direction -> ``f_hz -> mobility`` (s/kg; rad/(s N m) for spin).
    contacts : sequence of ContactPoint
        The contacts.
    """

    point: Mapping[int, Callable[[np.ndarray], np.ndarray]]
    contacts: Sequence[ContactPoint]

    @property
    def outputs(self) -> tuple[str, ...]:
        """Output names ``contact.d`` of every contact."""
        return contact_outputs(self.contacts)

    def mobility(self, f_hz, outputs: Sequence[str] | None = None) -> np.ndarray:
        """Mobility between ``outputs`` (all by default) at ``f_hz`` (Hz), shape (n_f, n, n)."""
        f = np.atleast_1d(np.asarray(f_hz, dtype=float))
        D = np.zeros((len(f), 4, 4), dtype=complex)
        for k, d in enumerate(DIRECTIONS):
            if d in self.point:
                D[:, k, k] = self.point[d](f)
        T = np.vstack([rail_rotation(c.contact_angle_deg) for c in self.contacts])
        Y = T[None] @ D @ T.T[None]
        if outputs is None:
            return Y
        idx = [self.outputs.index(o) for o in outputs]
        return Y[:, idx][:, :, idx]


def mobility_at(source, f_hz, names: Sequence[str]) -> np.ndarray:
    """Mobility of ``source`` between ``names``, zero rows/columns for names it lacks.

    Parameters
    ----------
    source : ModalModel or AnalyticRail
        A mobility source.
    f_hz : array_like
        Frequencies, Hz.
    names : sequence of str
        Output names.

    Returns
    -------
    numpy.ndarray
        (n_f, n, n), m/(s N).
    """
    have = [i for i, n in enumerate(names) if n in source.outputs]
    f = np.atleast_1d(np.asarray(f_hz, dtype=float))
    Y = np.zeros((len(f), len(names), len(names)), dtype=complex)
    if have:
        Y[np.ix_(np.arange(len(f)), have, have)] = source.mobility(f, [names[i] for i in have])
    return Y


def shapes_at(model: ModalModel, names: Sequence[str]) -> np.ndarray:
    """Output shapes of ``model`` at ``names``, zero rows for names it lacks, shape (len(names),
    n).

    Parameters
    ----------
    model : ModalModel
        The model (kg^-1/2).
    names : sequence of str
        Output names.

    Returns
    -------
    numpy.ndarray
        (len(names), n), kg^-1/2.
    """
    out = np.zeros((len(names), model.n_modes))
    for i, n in enumerate(names):
        if n in model.outputs:
            out[i] = model.shapes[model.outputs.index(n)]
    return out
