"""The wheelset (SI units): the axle and two wheels as one axisymmetric section, its
brake discs, the journals' Craig-Bampton reduction, the wheelset's mode names (torsion,
bending, wheel modes) and the wheelset job.

Modules: :mod:`.parts`, :mod:`.checks`, :mod:`.design`, :mod:`.journals`, :mod:`.modes`,
:mod:`.basis`, :mod:`.job`.
"""

from .._lazy import lazy_exports

_WHERE = {
    "BACK_TO_BACK_M": "parts",
    "AxleDesign": "parts",
    "GREY_CAST_IRON": "parts",
    "BrakeDisc": "parts",
    "WheelsetDesign": "parts",
    "EXAMPLE_WHEELSET": "parts",
    "AXLE_RANGES_M": "checks",
    "WHEEL_RADIUS_M": "checks",
    "HUB_LENGTH_M": "checks",
    "check_wheels": "checks",
    "check_axle": "checks",
    "check_discs": "design",
    "disc_outline": "design",
    "build_wheelset_section": "design",
    "axle_outline": "design",
    "wheel_placement": "design",
    "JournalReduction": "journals",
    "reduce_journals": "journals",
    "JOURNALS": "journals",
    "MASTER_DOFS": "journals",
    "master_patterns": "journals",
    "seat_dofs": "journals",
    "distributing_rows": "journals",
    "SEATS": "journals",
    "WheelsetMode": "modes",
    "identify_wheelset_modes": "modes",
    "mode_columns": "modes",
    "LOCAL_SHARE": "modes",
    "AXLE_STRAIN_SHARE": "modes",
    "wheelset_basis": "basis",
    "wheelset_family": "basis",
    "is_wheelset_basis": "basis",
    "frame_side": "basis",
    "nominal_contact_point": "basis",
    "SUPPORT_DAMPING": "basis",
    "WheelsetJob": "job",
    "WheelsetResult": "job",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE, fallback="design")
__all__ = list(_WHERE)
