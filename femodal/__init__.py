"""femodal: railway wheel/rail squeal toolkit (SI units throughout).

The wheel pipeline: :func:`build_wheel_section` (or an outline) -> :func:`mesh_section`
-> :func:`solve_modal_basis` -> :class:`ModalBasis` -> :func:`mobility`.

Layers (enforced by import-linter, ``pyproject.toml``): this core package (geometry, mesh, FE
operators, basis, mobility, rail and track) <- :mod:`femodal.rom` (ROMs, contact mechanics,
squeal) <- :mod:`femodal.viz` (pictures from results) <- :mod:`femodal.app` (CLI, jobs, studies),
the only layer that imports all the others.
"""

__version__ = "0.1.0"

from .basis import ModalBasis
from .basis_files import load_basis, save_basis, write_modes_json
from .errors import ConvergenceError, FemodalError, FileFormatError, InputError, MeshError
from .geometry import (
    BoundaryPart,
    Region,
    Section,
    read_outline_csv,
    section_area,
    section_mass,
    validate_outline,
)
from .materials import RUBBER, STEEL, Material
from .mesh import MeshSpec, SectionMesh, mesh_section, read_msh
from .mobility import contact_shapes, doublet_frequencies, mobility, wave_shapes
from .profiles import Profile, read_profile, read_prw, tread_on_wheel
from .solve import SolveOptions, solve_modal_basis, solve_wheel
from .wheel import EXAMPLE_WHEEL, WheelDesign, build_wheel_section

__all__ = [
    "ModalBasis",
    "load_basis",
    "save_basis",
    "write_modes_json",
    "SolveOptions",
    "solve_wheel",
    "ConvergenceError",
    "FemodalError",
    "FileFormatError",
    "InputError",
    "MeshError",
    "BoundaryPart",
    "Region",
    "Section",
    "read_outline_csv",
    "section_area",
    "section_mass",
    "validate_outline",
    "RUBBER",
    "STEEL",
    "Material",
    "MeshSpec",
    "SectionMesh",
    "mesh_section",
    "read_msh",
    "contact_shapes",
    "doublet_frequencies",
    "mobility",
    "wave_shapes",
    "Profile",
    "read_profile",
    "read_prw",
    "tread_on_wheel",
    "solve_modal_basis",
    "EXAMPLE_WHEEL",
    "WheelDesign",
    "build_wheel_section",
]
