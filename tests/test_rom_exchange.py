"""Exports and imports: state-space files, universal files, VTU, measured-mode pairing."""

import re

import numpy as np
import pytest

from femodal.basis.mobility import mobility
from femodal.errors import FileFormatError, InputError
from femodal.rom.exchange import (
    MeasuredModes,
    calibrate_basis,
    fe_member_shapes,
    load_state_space,
    pair_modes,
    read_modes_csv,
    read_uff_modes,
    save_state_space,
    uff_points,
    write_uff,
    write_vtu,
)
from femodal.rom.statespace import state_space
from femodal.rom.wheel_rom import wheel_rom


@pytest.mark.parametrize("ext", ["npz", "mat"])
def test_state_space_round_trip_is_exact(example_basis, tmp_path, ext):
    ss = state_space(wheel_rom(example_basis, f_max_hz=2000.0).model)
    path = tmp_path / f"wheel.{ext}"
    save_state_space(ss, path)
    back = load_state_space(path)
    for k in "ABCD":
        np.testing.assert_array_equal(getattr(back, k), getattr(ss, k))
    assert back.inputs == ss.inputs and back.outputs == ss.outputs and back.states == ss.states


def test_state_space_rejects_unknown_suffix(example_basis, tmp_path):
    with pytest.raises(InputError, match=".npz, .mat"):
        save_state_space(
            state_space(wheel_rom(example_basis, f_max_hz=1000.0).model), tmp_path / "x.txt"
        )
    assert not list(tmp_path.iterdir())


def test_uff_round_trip(example_basis, tmp_path):
    import pyuff

    b = example_basis
    f = np.geomspace(100, 4000, 30)
    path = tmp_path / "wheel.uff"
    write_uff(b, path, frf=(f, mobility(b, f, directions=(2, 3)), ("2", "3")))
    m = read_uff_modes(path)
    n_members = int(np.sum(b.multiplicity))
    assert len(m.f_hz) == n_members
    np.testing.assert_allclose(
        np.unique(np.round(m.f_hz, 2)), np.unique(np.round(b.f_hz, 2)), rtol=1e-5
    )
    nodes, theta, pts = uff_points(b)
    _, shapes = fe_member_shapes(b, nodes, theta)
    # the file's 6 digits
    np.testing.assert_allclose(m.shapes, shapes, atol=1e-5 * np.abs(shapes).max())
    types = [s["type"] for s in pyuff.UFF(str(path)).read_sets()]
    assert types.count(2411) == 1 and types.count(58) == 4
    frf = [s for s in pyuff.UFF(str(path)).read_sets() if s["type"] == 58][1]
    np.testing.assert_allclose(frf["data"], mobility(b, f, directions=(2, 3))[:, 0, 1], rtol=1e-4)


def test_vtu_has_one_field_per_member(example_basis, tmp_path):
    import meshio

    path = tmp_path / "wheel.vtu"
    write_vtu(example_basis, path, n_theta=12)
    mesh = meshio.read(path)
    assert len(mesh.point_data) == int(np.sum(example_basis.multiplicity))
    i = example_basis.index("(4,0)")
    name = f"mode{i:03d}_(4,0)_S_{example_basis.f_hz[i]:.1f}Hz"
    assert name in mesh.point_data  # the frequency in the field's name, for ParaView's list
    corners = np.unique(example_basis.triangles[:, :3])
    assert mesh.cells[0].type == "wedge" and len(mesh.points) == 12 * len(corners)
    assert mesh.points.dtype == np.float32
    np.testing.assert_allclose(
        mesh.points[: len(corners), [0, 2]], example_basis.nodes[corners], atol=1e-7
    )


def test_pairing_recovers_a_perturbed_shuffled_copy(example_basis):
    b = example_basis
    rng = np.random.default_rng(7)
    nodes, theta, pts = uff_points(b)
    members, shapes = fe_member_shapes(b, nodes, theta)
    measured = []
    for i in range(b.n_modes):
        group = shapes[[k for k, (j, _) in enumerate(members) if j == i]]
        s = np.tensordot(rng.normal(size=len(group)), group, axes=1)  # any member combination
        measured.append(s + 0.05 * np.abs(s).max() * rng.normal(size=s.shape))
    perm = rng.permutation(b.n_modes)
    f = b.f_hz * (1 + rng.uniform(-0.03, 0.03, b.n_modes))
    ema = MeasuredModes(
        f_hz=f[perm],
        damping_ratio=np.full(b.n_modes, 0.01),
        shapes=np.stack(measured)[perm],
        node_nums=np.arange(1, len(pts) + 1),
    )
    pairs = pair_modes(b, ema)
    assert len(pairs) == b.n_modes
    assert all(perm[p.measured] == p.fe_mode for p in pairs)


def test_calibrated_basis_uses_measured_frequency_and_damping(example_basis, tmp_path):
    path = tmp_path / "ema.csv"
    path.write_text('label,f_hz,damping_percent\n"(2,0)",380.0,0.8\n"(3,0)",990.0,0.72\n')
    ema = read_modes_csv(path)
    pairs = pair_modes(example_basis, ema)
    assert [example_basis.label[p.fe_mode] for p in pairs] == ["(2,0)", "(3,0)"]
    cal = calibrate_basis(example_basis, ema, pairs)
    i = cal.index("(3,0)")
    assert cal.f_hz[i] == 990.0 and cal.damping_ratio[i] == pytest.approx(0.0072)
    assert np.all(np.diff(cal.f_hz) >= 0)
    np.testing.assert_array_equal(cal.shapes[i], example_basis.shapes[example_basis.index("(3,0)")])


def test_csv_without_damping_is_refused(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("f_hz\n100\n")
    with pytest.raises(FileFormatError, match="damping_ratio"):
        read_modes_csv(path)


@pytest.mark.parametrize(
    "cells, word",
    [
        ("380.0,-0.001", "damping ratio -0.001"),
        ("380.0,5.0", "damping ratio 5.0"),
        ("380.0,0.0", "damping ratio 0.0"),
        ("nan,0.001", "f_hz = nan"),
        ("380.0,x", "is not a number"),
    ],
)
def test_measured_values_outside_their_range_are_refused(tmp_path, cells, word):
    """A damping ratio must be a ratio of a wheel mode, (0, 0.2]: -0.001 or 5.0 (a per cent
    slip) no longer calibrate."""
    path = tmp_path / "ema.csv"
    path.write_text(f"f_hz,damping_ratio\n{cells}\n")
    with pytest.raises(FileFormatError, match=re.escape(word)):
        read_modes_csv(path)


def test_a_header_without_modes_is_named_as_such(tmp_path):
    path = tmp_path / "ema.csv"
    path.write_text("f_hz,damping_ratio\n")
    with pytest.raises(FileFormatError, match="no modes"):
        read_modes_csv(path)
