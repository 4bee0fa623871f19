"""A wheelset as a basis (femodal.wheelset.basis): its rigid and elastic modes, their mass
normalisation, the file, both wheels' contact points and the mobility between them, and a squeal
scenario with contacts on both wheels."""

import dataclasses

import numpy as np
import pytest

from femodal.basis.files import load_basis, save_basis
from femodal.errors import InputError
from femodal.rom.contact.inputs import ContactInput
from femodal.rom.craig_bampton import section_mass_matrix
from femodal.rom.squeal.inputs import RailInput, WheelInput
from femodal.rom.squeal.scenario import SquealScenario
from femodal.rom.wheel_rom import ContactGeometry, wheel_rom
from femodal.wheelset.basis import is_wheelset_basis, nominal_contact_point


@pytest.fixture(scope="module")
def basis(coarse_wheelset):
    return coarse_wheelset[1].basis


def test_the_basis_holds_the_rigid_modes_first_then_the_named_ones(basis, coarse_wheelset):
    modes = coarse_wheelset[1].modes
    # free-free: the axial translation and the spin (n = 0), the lateral translation pair and
    # the rocking pair (n = 1): six rigid-body motions in four entries
    assert basis.label[:4] == ("rigid", "rigid#2", "rigid#3", "rigid#4")
    assert sorted(basis.n[:4]) == [0, 0, 1, 1] and np.all(basis.f_hz[:4] == 0)
    assert basis.label[4:] == tuple(m.label for m in modes)
    np.testing.assert_allclose(basis.f_hz[4:], [m.f_hz for m in modes])
    family = dict(zip(basis.label, basis.family))
    assert family["T1"] == family["B1"] == "axle" and family["(2,0)R"] == "axial"
    assert basis.m[basis.index("(2,0)R")] == 0 and basis.boundary == "free"
    assert is_wheelset_basis(basis) and basis.residual_flexibility is None


def test_its_shapes_are_mass_normalised_on_the_section(basis):
    """Against the section mass matrix assembled from the basis's own mesh and densities (not
    the solver's): U^T M U times the harmonic weight is one kilogram for every mode."""
    M = section_mass_matrix(basis)
    for i in range(basis.n_modes):
        U = basis.shapes[i].T.ravel()
        weight = 2 * np.pi if basis.n[i] == 0 else np.pi
        assert weight * U @ (M @ U) == pytest.approx(1.0, rel=1e-8)


def test_the_file_keeps_the_journals(basis, tmp_path):
    save_basis(basis, tmp_path / "basis.h5")
    back = load_basis(tmp_path / "basis.h5")
    assert back.label == basis.label and back.node_set_names == basis.node_set_names
    j, k = basis.journals, back.journals
    for field in dataclasses.fields(j):
        a, b = getattr(k, field.name), getattr(j, field.name)
        if isinstance(b, tuple):
            assert a == b, field.name
        else:
            np.testing.assert_array_equal(a, b, err_msg=field.name)


def test_the_left_wheels_nominal_point_mirrors_the_right_ones(basis):
    r, z = nominal_contact_point(basis, "left")
    assert r == pytest.approx(basis.contact_point[0], abs=1e-6)
    assert z == pytest.approx(-basis.contact_point[1], abs=2e-3)  # a tread node, mesh 12 mm


def test_the_mobility_between_the_wheels_is_reciprocal(basis, validation):
    contacts = (
        ContactGeometry(name="right"),
        ContactGeometry(name="left", point_rz=nominal_contact_point(basis, "left")),
    )
    rom = wheel_rom(basis, f_min_hz=1.0, contacts=contacts, directions=(1, 2, 3), residual=False)
    Y = rom.model.mobility(np.array([150.0, 700.0, 1900.0]))
    transfer = Y[:, :3, 3:]
    asym = np.abs(transfer - np.swapaxes(Y[:, 3:, :3], 1, 2)).max() / np.abs(transfer).max()
    assert asym < 1e-10
    validation(
        "journal-body",
        "transfer mobility right-left wheel, reciprocity",
        0.0,
        asym,
        "1e-10 abs",
        "Y_RL = Y_LR^T",
    )
    # the axle couples the wheels: the transfer is no small share of the point mobility
    assert np.abs(transfer[:, 2, 2]).max() > 1e-3 * np.abs(Y[:, 2, 2]).max()


def _scenario(**wheel):
    return SquealScenario(
        wheel=WheelInput(speed_m_s=5.0, f_min_hz=200.0, f_max_hz=2400.0),
        rail=RailInput(model="ding"),
        contacts=(
            ContactInput(name="inner", wheel="right", contact_angle_deg=-3.0),
            ContactInput(name="outer", **wheel),
        ),
    )


def test_a_squeal_scenario_takes_contacts_on_both_wheels(basis):
    scenario = _scenario(wheel="left", contact_angle_deg=3.0).resolved(basis)
    left = scenario.contacts[1]
    assert left.point_rz == nominal_contact_point(basis, "left")
    contacts, wheel, rail, _ = scenario.coupled_models(basis)
    names = [o for c in contacts for o in c.outputs((1, 2, 3, 6))]
    Yr, Yw = rail.mobility([500.0], names)[0], wheel.mobility([500.0], names)[0]
    # each wheel on its own rail (no mobility between the rails), coupled through the axle
    assert np.all(Yr[:4, 4:] == 0) and np.abs(Yr[:4, :4]).max() > 0
    assert np.abs(Yw[:4, 4:]).max() > 1e-3 * np.abs(Yw[:4, :4]).max()
    result = scenario.run(basis)
    assert result.cea is not None


def test_a_contact_on_another_wheel_needs_a_wheelset_basis(example_basis):
    with pytest.raises(InputError, match="wheelset basis"):
        _scenario(wheel="left").resolved(example_basis)
