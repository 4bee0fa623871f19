"""femodal: railway wheel/rail squeal toolkit (SI units throughout).

The wheel pipeline: :func:`build_wheel_section` (or an outline) -> :func:`mesh_section`
-> :func:`solve_modal_basis` -> :class:`ModalBasis` -> :func:`mobility`.
"""

__version__ = "0.1.0"

from .basis import ModalBasis, load_basis, save_basis, write_modes_json
from .config import WheelJob, load_job, parse_job
from .errors import ConvergenceError, FemodalError, FileFormatError, InputError, MeshError
from .geometry import BoundaryPart, Region, Section, read_outline_csv, section_area, section_mass, validate_outline
from .materials import RUBBER, STEEL, Material
from .mesh import MeshSpec, SectionMesh, mesh_section, read_msh
from .mobility import contact_shapes, doublet_frequencies, mobility, wave_shapes
from .pipeline import run_wheel
from .profiles import Profile, read_profile, read_prw, tread_on_wheel
from .solve import solve_modal_basis
from .wheel import EXAMPLE_WHEEL, WheelDesign, build_wheel_section

__all__ = [
    "ModalBasis", "load_basis", "save_basis", "write_modes_json", "WheelJob", "load_job", "parse_job",
    "ConvergenceError", "FemodalError", "FileFormatError", "InputError", "MeshError", "BoundaryPart", "Region",
    "Section", "read_outline_csv", "section_area", "section_mass", "validate_outline", "RUBBER", "STEEL",
    "Material", "MeshSpec", "SectionMesh", "mesh_section", "read_msh", "contact_shapes", "doublet_frequencies",
    "mobility", "wave_shapes", "run_wheel", "Profile", "read_profile", "read_prw", "tread_on_wheel",
    "solve_modal_basis", "EXAMPLE_WHEEL", "WheelDesign", "build_wheel_section",
]
