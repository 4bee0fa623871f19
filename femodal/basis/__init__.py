"""The modal basis (SI units): :class:`ModalBasis`, its HDF5 file, the solve that
builds it (FE solve first, then one labelling pass), mobilities and contact shapes, shapes at
any boundary point, the revolved 3D expansion and the comparison of two bases.

Modules: :mod:`.modal`, :mod:`.files`, :mod:`.solve`, :mod:`.mobility`, :mod:`.boundary`,
:mod:`.revolve`, :mod:`.compare`.
"""

from .._lazy import lazy_exports

_WHERE = {
    "ModalBasis": "modal",
    "JournalReduction": "modal",
    "MODE_FIELDS": "modal",
    "json_value": "modal",
    "save_basis": "files",
    "load_basis": "files",
    "write_modes_json": "files",
    "SCHEMA_VERSION": "files",
    "solve_modal_basis": "solve",
    "solve_wheel": "solve",
    "SolveOptions": "solve",
    "check_damping": "solve",
    "default_damping": "solve",
    "DEFAULT_DAMPING": "solve",
    "type_mask": "solve",
    "MAX_HARMONIC": "solve",
    "FAMILIES": "solve",
    "check_solve_options": "solve",
    "solve_harmonics": "solve",
    "default_workers": "solve",
    "contact_shapes": "mobility",
    "wave_shapes": "mobility",
    "rotation_rate": "mobility",
    "doublet_frequencies": "mobility",
    "direct_mobility": "mobility",
    "DIRECTIONS": "mobility",
    "contact_frame": "mobility",
    "direction_indices": "mobility",
    "BoundaryPoint": "boundary",
    "locate_on_boundary": "boundary",
    "boundary_edges": "boundary",
    "boundary_psi": "boundary",
    "ON_BOUNDARY_M": "boundary",
    "CHORD_SHARE": "boundary",
    "revolved_points": "revolve",
    "mode_displacement": "revolve",
    "member_displacements": "revolve",
    "boundary_nodes": "revolve",
    "revolved_wedges": "revolve",
    "member_list": "revolve",
    "revolved_wedge15": "revolve",
    "revolved_wedge18": "revolve",
    "ring_angles": "revolve",
    "ring_surface": "revolve",
    "min_angles": "revolve",
    "default_angles": "revolve",
    "ModePairing": "compare",
    "common_points": "compare",
    "inside_section": "compare",
    "interpolate_shapes": "compare",
    "pair_bases": "compare",
    "inherit_labels": "compare",
}

__getattr__, __dir__ = lazy_exports(__name__, _WHERE, fallback="modal")
__all__ = list(_WHERE)
