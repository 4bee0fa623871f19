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
    assert {
        "n",
        "m",
        "family",
        "label",
        "f_hz",
        "multiplicity",
        "modal_mass_kg",
        "region_energy",
    } <= set(rows[0])
    assert rows[0]["region_energy"] == {
        "wheel": {"kinetic": pytest.approx(1.0), "strain": pytest.approx(1.0)}
    }


def test_shapes_are_mass_normalised_in_3d(example_basis, example_section, example_mesh):
    """Each 3D member has modal mass 1 kg: the integral of rho |u|^2 over the solid of revolution,
    computed here without femodal's harmonic weights. The section integral uses a scalar P2 mass
    matrix with weight rho r (assembled here with scikit-fem), the angle integral the trapezoidal
    rule on 64 angles (exact for cos^2 and sin^2 of n theta, n <= 31): the 2 pi (n = 0) or pi
    (n >= 1) factor is not put in by hand. Tolerance 1e-9: both are exact up to rounding."""
    from skfem import Basis, BilinearForm, ElementTriP2

    rho = {
        name: example_section.materials[mat].rho
        for name, mat in example_mesh.region_materials.items()
    }
    mass = 0
    for region, elements in example_mesh.regions.items():
        basis = Basis(example_mesh.mesh, ElementTriP2(), intorder=6, elements=elements)

        @BilinearForm
        def weighted(u, v, w, rho=rho[region]):
            return rho * u * v * w.x[0]  # x[0] = r

        mass = mass + weighted.assemble(basis)
    theta = 2 * np.pi * np.arange(64) / 64
    one = np.ones_like
    for i in (
        example_basis.index("(0,0)"),
        example_basis.index("(0,c)"),
        example_basis.index("(3,0)"),
        example_basis.index("(2,r)"),
        example_basis.index("(6,1)"),
    ):
        n, U = int(example_basis.n[i]), example_basis.shapes[i]
        # angular factors of (u_r, u_theta, u_z): uniform at n = 0, cos/sin (S) and sin/cos (A)
        # members above
        members = (
            [(one, one, one)] if n == 0 else [(np.cos, np.sin, np.cos), (np.sin, np.cos, np.sin)]
        )
        for trig in members:
            total = sum(
                np.sum(f(n * theta) ** 2) * (2 * np.pi / 64) * (U[:, c] @ mass @ U[:, c])
                for c, f in enumerate(trig)
            )
            assert total == pytest.approx(1.0, rel=1e-9), (example_basis.label[i], total)


def test_wrong_file_is_a_format_error(tmp_path):
    path = tmp_path / "x.h5"
    path.write_text("not hdf5")
    with pytest.raises(FileFormatError):
        fm.load_basis(path)


def test_results_are_reproducible(example_section, example_mesh, example_basis):
    again = fm.solve_modal_basis(example_section, example_mesh, f_max_hz=10000.0, n_max=12)
    np.testing.assert_array_equal(again.f_hz, example_basis.f_hz)
    np.testing.assert_array_equal(again.shapes, example_basis.shapes)


def test_a_basis_written_without_region_energies_still_loads(example_basis, tmp_path):
    import h5py

    fm.save_basis(example_basis, tmp_path / "b.h5")
    with h5py.File(tmp_path / "b.h5", "a") as h:  # the layout before region energies were recorded
        for name in (
            "region_kinetic_share",
            "region_strain_share",
            "label_confidence",
            "label_reason",
        ):
            del h[f"modes/{name}"]
        del h["modes"].attrs["region_names"]
    back = fm.load_basis(tmp_path / "b.h5")
    assert (
        back.region_names == ()
        and back.region_kinetic_share is None
        and back.label_confidence is None
    )
    np.testing.assert_array_equal(back.f_hz, example_basis.f_hz)
    rows = back.mode_table()
    assert "region_energy" not in rows[0] and "confidence" not in rows[0]


def test_take_keeps_every_per_mode_field_together(example_basis):
    order = np.arange(example_basis.n_modes)[::-1][:5]
    taken = example_basis.take(order)
    assert taken.label == tuple(example_basis.label[i] for i in order)
    np.testing.assert_array_equal(taken.shapes, example_basis.shapes[order])
    np.testing.assert_array_equal(
        taken.region_strain_share, example_basis.region_strain_share[order]
    )
    np.testing.assert_array_equal(taken.contact_psi, example_basis.contact_psi[order])
