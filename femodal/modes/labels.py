"""Mode labels: the one format and the one parse of the names wheel engineers give modes.

A wheel mode is named by its nodal-diameter number n and its family: ``(n,m)`` for an axial
(out-of-plane) mode with m nodal circles, ``(n,r)`` radial, ``(n,c)`` circumferential,
``(n,layer)`` and ``(n,centre)`` for the layer and wheel-centre modes of resilient wheels, and
``rigid`` for a rigid-body mode of a free wheel. A repeated label carries ``#k`` (k = 2, 3, ...)
in order of frequency (docs/guide/labels.md).

Examples
--------
>>> from femodal.modes.labels import ModeLabel
>>> str(ModeLabel(n=3, family="axial", m=1))
'(3,1)'
>>> ModeLabel.parse("(4,r)#2")
ModeLabel(n=4, family='radial', m=-1, repeat=2)
>>> ModeLabel.parse("(4,r)#2").base()
'(4,r)'
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Literal

from ..errors import InputError

__all__ = ["ModeLabel", "Family", "FAMILY_CODES", "mode_label"]

Family = Literal["axial", "radial", "circumferential", "layer", "centre", "rigid"]
FAMILY_CODES = {"radial": "r", "circumferential": "c", "layer": "layer", "centre": "centre"}
"""The label code of each family whose label has no nodal-circle count."""
_FAMILY_OF = {code: family for family, code in FAMILY_CODES.items()}
_PATTERN = re.compile(r"^\((\d+),(\d+|r|c|layer|centre)\)(?:#(\d+))?$")


@dataclass(frozen=True)
class ModeLabel:
    """A mode's name: nodal diameters, family, nodal circles and repeat number.

    Parameters
    ----------
    n : int
        Nodal-diameter number (harmonic), 0 or more; 0 for rigid modes.
    family : {"axial", "radial", "circumferential", "layer", "centre", "rigid"}
        The mode family.
    m : int
        Nodal circles of an axial mode; -1 for the other families.
    repeat : int
        1 for the first mode with this name, 2, 3, ... for repeats (``#2``).
    """

    n: int
    family: Family
    m: int = -1
    repeat: int = 1

    def base(self) -> str:
        """The label without its repeat number, e.g. ``"(4,r)"``."""
        if self.family == "rigid":
            return "rigid"
        return f"({self.n},{self.m if self.family == 'axial' else FAMILY_CODES[self.family]})"

    def __str__(self) -> str:
        return self.base() if self.repeat == 1 else f"{self.base()}#{self.repeat}"

    @classmethod
    def parse(cls, text: str) -> "ModeLabel":
        """Read a label such as ``"(2,0)"``, ``"(3,r)#2"`` or ``"rigid"``.

        Parameters
        ----------
        text : str
            The label.

        Returns
        -------
        ModeLabel
            The parsed label; an :class:`~femodal.errors.InputError` for text that is no label.
        """
        if text == "rigid" or text.startswith("rigid#"):
            return cls(n=0, family="rigid", repeat=int(text[6:]) if "#" in text else 1)
        match = _PATTERN.match(text)
        if not match:
            raise InputError(
                f"'{text}' is not a mode label like '(2,0)', '(3,r)', '(4,c)' or '(1,layer)'."
            )
        n, code, repeat = match.groups()
        if code.isdigit():
            return cls(n=int(n), family="axial", m=int(code), repeat=int(repeat or 1))
        return cls(n=int(n), family=_FAMILY_OF[code], repeat=int(repeat or 1))

    @classmethod
    def is_label(cls, text: str) -> bool:
        """Whether ``text`` parses as a mode label."""
        try:
            cls.parse(text)
        except InputError:
            return False
        return True


def mode_label(n: int, family: Family, m: int = -1) -> str:
    """The label text of a mode (no repeat number), e.g. ``mode_label(2, "axial", 0) == "(2,0)"``.

    Parameters
    ----------
    n : int
        Nodal-diameter number.
    family : str
        The mode family.
    m : int
        Nodal circles (axial modes only).

    Returns
    -------
    str
        The label.
    """
    return ModeLabel(n=n, family=family, m=m).base()
