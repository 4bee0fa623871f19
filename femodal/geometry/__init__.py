"""The section's geometry (SI units, metres): the (r, z) cross-section of a body of revolution
with its regions, materials and boundary parts, outlines read from CSV, and wheel and rail
profiles. The first floor of the pipeline: everything above meshes one of these.

Modules: :mod:`.section`, :mod:`.outlines`, :mod:`.profiles`.
"""

from .._lazy import lazy_exports

_WHERE = {
    "scale_section": "section",
    "hub_bore_part": "section",
    "Region": "section",
    "BoundaryPart": "section",
    "outline_chain": "section",
    "Section": "section",
    "DEFAULT_PART": "section",
    "validate_outline": "section",
    "validate_section": "section",
    "read_outline_csv": "section",
    "section_area": "section",
    "section_mass": "section",
    "outline_polygon": "section",
    "rectangle_section": "section",
    "simplify_outline": "section",
    "MAX_PLAUSIBLE_SIZE_M": "outlines",
    "Profile": "profiles",
    "read_prw": "profiles",
    "read_simpack": "profiles",
    "read_ban": "profiles",
    "read_ban_points": "profiles",
    "read_profile": "profiles",
    "tread_on_wheel": "profiles",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE, fallback="section")
__all__ = list(_WHERE)
