import json

import numpy as np
import pytest

import femodal as fm
from femodal.errors import FileFormatError


def test_hdf5_round_trip_is_exact(example_basis, tmp_path):
    fm.save_basis(example_basis, tmp_path / "b.h5")
    back = fm.load_basis(tmp_path / "b.h5")
    for key, value in example_basis.to_dict().items():
        other = getattr(back, key)
        if isinstance(value, np.ndarray):
            np.testing.assert_array_equal(other, value)
        else:
            assert other == value, key


def test_modes_json_has_the_required_keys(example_basis, tmp_path):
    fm.write_modes_json(example_basis, tmp_path / "modes.json")
    rows = json.loads((tmp_path / "modes.json").read_text())
    assert len(rows) == example_basis.n_modes
    assert {"n", "m", "family", "label", "f_hz", "multiplicity", "modal_mass_kg"} <= set(rows[0])


def test_shapes_are_mass_normalised_in_3d(example_basis, example_section, example_mesh):
    """Each 3D member has modal mass 1 kg: integral of rho |u|^2 over the solid."""
    from femodal.assemble import assemble_operators

    ops = assemble_operators(example_mesh, example_section.materials)
    for i in (example_basis.index("(0,0)"), example_basis.index("(3,0)"), example_basis.index("(2,r)")):
        u = np.zeros(ops.basis.N)
        for c, dofs in enumerate(ops.component_dofs):
            u[dofs] = example_basis.shapes[i, :, c]
        assert u @ ops.mass(int(example_basis.n[i])) @ u == pytest.approx(1.0, rel=1e-10)


def test_wrong_file_is_a_format_error(tmp_path):
    path = tmp_path / "x.h5"
    path.write_text("not hdf5")
    with pytest.raises(FileFormatError):
        fm.load_basis(path)


def test_results_are_reproducible(example_section, example_mesh, example_basis):
    again = fm.solve_modal_basis(example_section, example_mesh, f_max_hz=10000.0, n_max=12)
    np.testing.assert_array_equal(again.f_hz, example_basis.f_hz)
    np.testing.assert_array_equal(again.shapes, example_basis.shapes)
