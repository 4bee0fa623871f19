"""The wheel (SI units): the parametric wheel design and its section (tread from a
profile, worn or reprofiled), and the wheel job that solves its basis.

Modules: :mod:`.parameters`, :mod:`.design`, :mod:`.job`.
"""

from .._lazy import lazy_exports

_WHERE = {
    "WheelDesign": "parameters",
    "EXAMPLE_WHEEL": "parameters",
    "hollow_worn": "design",
    "reprofiled": "design",
    "tread_curve": "design",
    "build_wheel_section": "design",
    "profile_path": "design",
    "SHIPPED_PROFILES": "design",
    "matched_reference_y_m": "design",
    "rim_faces_z": "design",
    "web_midline": "design",
    "WheelJob": "job",
    "example_job": "job",
    "plausibility": "job",
    "refuse_unusual": "job",
    "PLAUSIBLE_RADIUS_M": "job",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE, fallback="design")
__all__ = list(_WHERE)
