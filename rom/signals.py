"""Names in a modal model: which mode a coordinate belongs to (:class:`ModeId`) and the contact
frame a model's outputs were built in (:class:`ContactFrame`; offsets in m, angles in degrees)."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["ModeId", "ContactFrame"]


@dataclass(frozen=True)
class ModeId:
    """Who a modal coordinate is: a label for people, and for basis modes the basis index and
    which member of an n >= 1 pair (``"I"`` or ``"II"``; ``""`` for n = 0 and other single modes).

    Coordinates of one mode share :attr:`mode` (the pair without its member), which is how
    participations are summed and modes removed as a whole.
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
    """The frame a model's contact outputs ``name.d`` are expressed in: the contact's offset from
    the nominal point (m), its contact angle (deg) and, for a wheel, its boundary point (r, z)."""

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
