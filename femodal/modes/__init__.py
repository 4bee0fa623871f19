"""The reading of modes (SI units): classification into families, the evidence it rests
on, the family ladder, labels and the MAC. It reads plain data (measurements, frequencies,
shapes) and never calls the solver.

Modules: :mod:`.labels`, :mod:`.tracking`, :mod:`.evidence`, :mod:`.classify`, :mod:`.ladder`,
:mod:`.reading`.
"""

from .._lazy import lazy_exports

_WHERE = {
    "ModeLabel": "labels",
    "Family": "labels",
    "FAMILY_CODES": "labels",
    "mode_label": "labels",
    "mac_matrix": "tracking",
    "mac": "tracking",
    "assign": "tracking",
    "ZERO_SHARE": "evidence",
    "count_nodal_circles": "evidence",
    "ModeClass": "classify",
    "classify_mode": "classify",
    "EVIDENCE": "classify",
    "FamilyRule": "classify",
    "family_rule_for": "classify",
    "LADDER_AXIAL_SHARE": "ladder",
    "CONTINUITY_MAC": "ladder",
    "FAMILY_MAC": "ladder",
    "VEERING_GAP": "ladder",
    "fill_ladder": "ladder",
    "follow_families_down": "ladder",
    "unique_labels": "ladder",
    "read_modes": "reading",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE)
__all__ = list(_WHERE)
