"""femodal: railway wheel/rail squeal toolkit (SI units throughout).

The wheel pipeline: :func:`build_wheel_section` (or an outline) -> :func:`mesh_section`
-> :func:`solve_modal_basis` -> :class:`ModalBasis` -> :func:`mobility`.

The core is one folder per concept, floors bottom up (import-linter, ``pyproject.toml``):
:mod:`femodal.geometry` (sections, outlines, profiles) <- :mod:`femodal.fe` (the harmonic finite
elements) <- :mod:`femodal.modes` (the reading of modes) <- :mod:`femodal.basis`,
:mod:`femodal.rail` and :mod:`femodal.sound` <- :mod:`femodal.wheel` <- :mod:`femodal.wheelset`;
then :mod:`femodal.rom` (ROMs, contact mechanics, squeal) <- :mod:`femodal.viz` (pictures from
results) <- :mod:`femodal.app` (CLI, jobs, studies), the only layer that imports all the others.
"""

__version__ = "0.1.0"

import importlib
import sys
import types

from ._lazy import lazy_exports
from .deprecation import install_moved_modules

# Each public name and the module it lives in. They load on first use (PEP 562), so that
# ``import femodal`` and ``femodal --help`` stay light: ``femodal.mesh_section`` imports gmsh and
# scikit-fem only when it is first touched.
_WHERE = {
    "ModalBasis": "basis.modal",
    "load_basis": "basis.files",
    "save_basis": "basis.files",
    "write_modes_json": "basis.files",
    "ConvergenceError": "errors",
    "FemodalError": "errors",
    "FileFormatError": "errors",
    "InputError": "errors",
    "MeshError": "errors",
    "BoundaryPart": "geometry.section",
    "Region": "geometry.section",
    "Section": "geometry.section",
    "read_outline_csv": "geometry.section",
    "section_area": "geometry.section",
    "section_mass": "geometry.section",
    "validate_outline": "geometry.section",
    "RUBBER": "materials",
    "STEEL": "materials",
    "Material": "materials",
    "MeshSpec": "fe.mesh",
    "SectionMesh": "fe.mesh",
    "mesh_section": "fe.mesh",
    "read_msh": "fe.mesh",
    "contact_shapes": "basis.mobility",
    "doublet_frequencies": "basis.mobility",
    "mobility": "basis.mobility",
    "wave_shapes": "basis.mobility",
    "Profile": "geometry.profiles",
    "read_profile": "geometry.profiles",
    "read_prw": "geometry.profiles",
    "tread_on_wheel": "geometry.profiles",
    "SolveOptions": "basis.solve",
    "solve_modal_basis": "basis.solve",
    "solve_wheel": "basis.solve",
    "EXAMPLE_WHEEL": "wheel.design",
    "WheelDesign": "wheel.design",
    "build_wheel_section": "wheel.design",
}


__getattr__, __dir__ = lazy_exports(__name__, _WHERE)


class _Package(types.ModuleType):
    """``femodal.mobility`` is the function, also once the old module path of that name is imported
    (the
    import system then sets the package attribute to the module; a data descriptor wins)."""

    @property
    def mobility(self):
        return importlib.import_module(".basis.mobility", __name__).mobility

    @mobility.setter
    def mobility(self, module) -> None:
        pass  # the old path stays in sys.modules["femodal.mobility"]


sys.modules[__name__].__class__ = _Package
install_moved_modules()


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
