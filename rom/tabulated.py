"""Wheel modes given as a table (measured EMA modes, published tables) instead of an FE basis.

Each mode has a frequency (Hz), a viscous damping ratio, a modal mass (kg) and, per contact
point, its shape components in contact directions 1, 2, 3 (translations) and 4, 5, 6 (rotations;
6 is spin), in the nominal contact frame of the wheel (the squeal solvers turn them to each
contact's angle). A table describes one wheel side: ``side`` says which, and :func:`mirror_side`
converts a table to the other side (docs/theory/conventions.md#directions: directions 1, 2, 4 and 5
change sign).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Mapping, Sequence

import numpy as np

from femodal.errors import InputError

from .squeal.twomode import WheelMode
from .statespace import ModalModel, ModeId

__all__ = [
    "TabulatedMode",
    "tabulated_model",
    "tabulated_two_mode",
    "mirror_side",
    "TABLE_DIRECTIONS",
]

TABLE_DIRECTIONS = (1, 2, 3, 4, 5, 6)
"""Directions a table gives per contact: 1, 2, 3 translations and 4, 5, 6 rotations (6: spin)."""
_MIRRORED = {1: -1.0, 2: -1.0, 3: 1.0, 4: -1.0, 5: -1.0, 6: 1.0}


@dataclass(frozen=True, kw_only=True)
class TabulatedMode:
    """One tabulated wheel mode.

    Attributes
    ----------
    label : str
        Its label, e.g. ``"(3,0)"``.
    f_hz : float
        Frequency, Hz.
    damping : float
        Viscous damping ratio, dimensionless.
    modal_mass_kg : float
        The modal mass the shapes are scaled for, kg.
    shapes : mapping
        ``shapes[contact][d]`` for d in :data:`TABLE_DIRECTIONS` (missing directions are zero), m
        (rad for rotations) per unit modal coordinate.
    side : str
        The wheel the table was measured on.
    """

    label: str
    f_hz: float
    damping: float
    modal_mass_kg: float = 1.0
    shapes: Mapping[str, Mapping[int, float]] = field(default_factory=dict)
    side: str = "right"

    def __post_init__(self):
        if not self.f_hz > 0:
            raise InputError(
                f"mode '{self.label}': f_hz = {self.f_hz!r} must be a positive frequency in Hz."
            )
        if not self.modal_mass_kg > 0:
            raise InputError(
                f"mode '{self.label}': modal_mass_kg = {self.modal_mass_kg!r} must be positive "
                f"(kg)."
            )
        if not 0 <= self.damping < 1:
            raise InputError(
                f"mode '{self.label}': damping = {self.damping!r} must be a viscous ratio in [0, "
                f"1)."
            )
        if self.side not in ("right", "left"):
            raise InputError(
                f"mode '{self.label}': side = {self.side!r} must be 'right' or 'left'."
            )
        for name, comps in self.shapes.items():
            bad = [d for d in comps if d not in TABLE_DIRECTIONS]
            if bad:
                raise InputError(
                    f"mode '{self.label}', contact '{name}': directions {bad}; give "
                    f"{list(TABLE_DIRECTIONS)}."
                )


def mirror_side(modes: Sequence[TabulatedMode]) -> tuple[TabulatedMode, ...]:
    """The table of the other wheel side: components 1, 2, 4 (and 5) change sign, 3 and 6 do not.

    Parameters
    ----------
    modes : sequence of TabulatedMode
        The table (m, Hz).

    Returns
    -------
    tuple of TabulatedMode
        The mirrored table (m, Hz).
    """
    other = {"right": "left", "left": "right"}
    return tuple(
        replace(
            m,
            side=other[m.side],
            shapes={
                c: {d: _MIRRORED[d] * v for d, v in comps.items()} for c, comps in m.shapes.items()
            },
        )
        for m in modes
    )


def _on_side(modes: Sequence[TabulatedMode], side: str) -> Sequence[TabulatedMode]:
    sides = {m.side for m in modes}
    if len(sides) > 1:
        raise InputError(
            f"the mode table mixes sides {sorted(sides)}; give every mode for one wheel."
        )
    return mirror_side(modes) if sides and sides != {side} else modes


def tabulated_model(
    modes: Sequence[TabulatedMode], contact_names: Sequence[str], side: str = "right"
) -> ModalModel:
    """A standing modal model of the table at the contacts ``contact_names`` (outputs ``name.d``,
    d = 1 ... 6), mass-normalised by the modal masses, nominal frame.

    Parameters
    ----------
    modes : sequence of TabulatedMode
        The table (Hz, m, kg).
    contact_names : sequence of str
        The contacts to output.
    side : str
        The wheel.

    Returns
    -------
    ModalModel
        Stiffness (1/s^2), damping (1/s) and shapes (kg^-1/2) at the outputs.
    """
    if not modes:
        raise InputError("the mode table is empty; give at least one mode.")
    modes = _on_side(modes, side)
    missing = sorted({c for c in contact_names for m in modes if c not in m.shapes})
    if missing:
        raise InputError(
            f"the mode table has no shapes at contact(s) {missing}; give shapes = {{name = [...]}} "
            f"per mode."
        )
    directions = TABLE_DIRECTIONS
    outputs = tuple(f"{c}.{d}" for c in contact_names for d in directions)
    shapes = np.array(
        [[m.shapes[c].get(d, 0.0) for m in modes] for c in contact_names for d in directions]
    )
    shapes = shapes / np.sqrt([m.modal_mass_kg for m in modes])[None, :]
    wn = 2 * np.pi * np.array([m.f_hz for m in modes])
    zeta = np.array([m.damping for m in modes])
    return ModalModel(
        stiffness=np.diag(wn**2),
        damping=np.diag(2 * zeta * wn),
        shapes=shapes,
        outputs=outputs,
        modes=tuple(ModeId(m.label) for m in modes),
    )


def tabulated_two_mode(
    modes: Sequence[TabulatedMode], labels: Sequence[str], contact: str, side: str = "right"
) -> tuple[WheelMode, ...]:
    """The two-mode model's wheel modes for ``labels`` from the table at ``contact``.

    Parameters
    ----------
    modes : sequence of TabulatedMode
        The table (Hz, m, kg).
    labels : sequence of two str
        The modes.
    contact : str
        The contact.
    side : str
        The wheel.

    Returns
    -------
    tuple of WheelMode
        The two modes (Hz, kg, m).
    """
    by_label = {m.label: m for m in _on_side(modes, side)}
    missing = [label for label in labels if label not in by_label]
    if missing:
        raise InputError(f"modes {missing} are not in the table; it has {sorted(by_label)}.")
    out = []
    for label in labels:
        m = by_label[label]
        s = m.shapes[contact]
        out.append(
            WheelMode(
                f_hz=m.f_hz,
                modal_mass=m.modal_mass_kg,
                lateral=s.get(2, 0.0),
                vertical=s.get(3, 0.0),
                roll=s.get(4, 0.0),
                damping=m.damping,
                label=label,
                side=side,
            )
        )
    return tuple(out)
