"""femodal: railway wheel/rail squeal toolkit (SI units throughout).

The wheel pipeline: :func:`build_wheel_section` (or an outline) -> :func:`mesh_section`
-> :func:`solve_modal_basis` -> :class:`ModalBasis` -> :func:`mobility`.

Layers (enforced by import-linter, ``pyproject.toml``): this core package (geometry, mesh, FE
operators, basis, mobility, rail and track) <- :mod:`femodal.rom` (ROMs, contact mechanics,
squeal) <- :mod:`femodal.viz` (pictures from results) <- :mod:`femodal.app` (CLI, jobs, studies),
the only layer that imports all the others.
"""

__version__ = "0.1.0"

import importlib
import sys
import types

# Each public name and the module it lives in. They load on first use (PEP 562), so that
# ``import femodal`` and ``femodal --help`` stay light: ``femodal.mesh_section`` imports gmsh and
# scikit-fem only when it is first touched.
_WHERE = {
    "ModalBasis": "basis",
    "load_basis": "basis_files",
    "save_basis": "basis_files",
    "write_modes_json": "basis_files",
    "ConvergenceError": "errors",
    "FemodalError": "errors",
    "FileFormatError": "errors",
    "InputError": "errors",
    "MeshError": "errors",
    "BoundaryPart": "geometry",
    "Region": "geometry",
    "Section": "geometry",
    "read_outline_csv": "geometry",
    "section_area": "geometry",
    "section_mass": "geometry",
    "validate_outline": "geometry",
    "RUBBER": "materials",
    "STEEL": "materials",
    "Material": "materials",
    "MeshSpec": "mesh",
    "SectionMesh": "mesh",
    "mesh_section": "mesh",
    "read_msh": "mesh",
    "contact_shapes": "mobility",
    "doublet_frequencies": "mobility",
    "mobility": "mobility",
    "wave_shapes": "mobility",
    "Profile": "profiles",
    "read_profile": "profiles",
    "read_prw": "profiles",
    "tread_on_wheel": "profiles",
    "SolveOptions": "solve",
    "solve_modal_basis": "solve",
    "solve_wheel": "solve",
    "EXAMPLE_WHEEL": "wheel",
    "WheelDesign": "wheel",
    "build_wheel_section": "wheel",
}


def __getattr__(name: str):
    if name in _WHERE:
        value = getattr(importlib.import_module(f".{_WHERE[name]}", __name__), name)
        globals()[name] = value  # later lookups skip this function
        return value
    raise AttributeError(f"module 'femodal' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_WHERE))


class _Package(types.ModuleType):
    """``femodal.mobility`` is the function, also once the module of that name is imported (the
    import system then sets the package attribute to the module; a data descriptor wins)."""

    @property
    def mobility(self):
        return importlib.import_module(".mobility", __name__).mobility

    @mobility.setter
    def mobility(self, module) -> None:
        pass  # the submodule stays in sys.modules["femodal.mobility"]


sys.modules[__name__].__class__ = _Package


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
