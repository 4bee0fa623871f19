"""Names in a modal model: which mode a coordinate belongs to (:class:`ModeId`) and the contact
frame a model's outputs were built in (:class:`ContactFrame`; offsets in m, angles in degrees)."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["ModeId", "ContactFrame"]


@dataclass(frozen=True)
class ModeId:
    """Who a modal coordinate is: a label for people, and for basis modes its index and member.

    Coordinates of one mode share :attr:`mode` (the pair without its member), which is how
    participations are summed and modes removed as a whole.

    Attributes
    ----------
    label : str
        The label, e.g. ``(3,0)``.
    basis_index : int or None
        The basis's mode index.
    member : str
        ``'I'`` or ``'II'`` of an n >= 1 pair; empty for single modes (no units).
    """

    label: str
    basis_index: int | None = None
    member: str = ""

    @property
    def mode(self) -> "ModeId":
        """The mode this coordinate belongs to (member dropped)."""
        return ModeId(self.label, self.basis_index)

    def __str__(self) -> str:
        return f"{self.label} {self.member}" if self.member else self.label

    def to_dict(self) -> dict:
        """Plain values for JSON."""
        return {"label": self.label, "basis_index": self.basis_index, "member": self.member}


@dataclass(frozen=True)
class ContactFrame:
    """The frame a model's contact outputs ``name.d`` are expressed in.

    Attributes
    ----------
    name : str
        The contact.
    offset_m : tuple of 3 float
        Offset from the nominal point, m.
    contact_angle_deg : float
        The contact angle, degrees.
    point_rz : tuple of 2 float or None
        A wheel's boundary point (r, z), m.
    """

    name: str
    offset_m: tuple[float, float, float] = (0.0, 0.0, 0.0)
    contact_angle_deg: float = 0.0
    point_rz: tuple[float, float] | None = None

    @classmethod
    def of(cls, contact) -> "ContactFrame":
        """The frame of a contact point (any object with name, offset_m, contact_angle_deg)."""
        point = getattr(contact, "point_rz", None)
        return cls(
            contact.name,
            tuple(float(v) for v in contact.offset_m),
            float(contact.contact_angle_deg),
            None if point is None else tuple(float(v) for v in point),
        )
