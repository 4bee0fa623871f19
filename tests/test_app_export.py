"""femodal export (femodal.app.export): every format, suffix checks, file sizes and UFF 58 function
types."""

import numpy as np
import pytest

import femodal as fm
from femodal.app.cli import main
from femodal.geometry.section import rectangle_section
from femodal.materials import STEEL
from femodal.rom.craig_bampton import MASTER_DOFS, craig_bampton


@pytest.mark.parametrize("fmt", ["uff", "vtu", "npz"])
def test_export_formats(basis_file, tmp_path, fmt):
    out = tmp_path / f"wheel.{fmt}"
    assert main(["export", str(basis_file), "--to", fmt, "--out", str(out)]) == 0
    assert out.stat().st_size > 0


def test_export_refuses_mismatched_suffix(basis_file, tmp_path, capsys):
    assert main(["export", str(basis_file), "--to", "uff", "--out", str(tmp_path / "x.vtu")]) == 2
    assert ".uff" in capsys.readouterr().err and not list(tmp_path.iterdir())


def test_example_vtu_is_compact_and_uff_frfs_are_type_4(basis_file, tmp_path):
    """The example's VTU at the default resolution stays under 30 MB (float32 on the corner nodes,
    compressed); its points at angle 0 are the section's corner nodes. The UFF 58 records read back
    with pyuff as FRFs (function type 4), frequency over velocity / force."""
    import meshio
    import numpy as np
    import pyuff

    from femodal.basis.files import load_basis
    from femodal.basis.revolve import default_angles

    basis = load_basis(basis_file)
    vtu = tmp_path / "wheel.vtu"
    assert main(["export", str(basis_file), "--to", "vtu", "--out", str(vtu)]) == 0
    assert vtu.stat().st_size < 30e6
    mesh = meshio.read(vtu)
    corners = np.unique(basis.triangles[:, :3])
    assert (
        len(mesh.points) == default_angles(basis.n_max) * len(corners)
        and mesh.points.dtype == np.float32
    )
    uff = tmp_path / "wheel.uff"
    assert main(["export", str(basis_file), "--to", "uff", "--out", str(uff)]) == 0
    frfs = [s for s in pyuff.UFF(str(uff)).read_sets() if s["type"] == 58]
    assert len(frfs) == 9
    for s in frfs:
        assert s["func_type"] == 4 and s["abscissa_spec_data_type"] == 18
        assert s["ordinate_spec_data_type"] == 11 and s["orddenom_spec_data_type"] == 13
        assert np.iscomplexobj(s["data"]) and s["x"][0] == pytest.approx(20.0)


def test_op4_reads_back_with_pyyeti_and_pynastran(basis_file, example_basis, tmp_path):
    body = craig_bampton(example_basis)
    from pyyeti.nastran import op4

    path = tmp_path / "wheel.op4"
    assert (
        main(["export", str(basis_file), "--to", "op4", "--interface", "hub", "--out", str(path)])
        == 0
    )
    back = op4.read(str(path))
    for name, matrix in (
        ("KAAX", body.stiffness_matrix),
        ("MAAX", body.mass_matrix),
        ("BAAX", body.damping_matrix),
    ):
        np.testing.assert_allclose(
            back[name.lower()], matrix, rtol=1e-12, atol=1e-14 * np.abs(matrix).max()
        )  # pyyeti lowercases
    if not hasattr(np, "in1d"):
        np.in1d = np.isin
    reader = pytest.importorskip("pyNastran.op4.op4", reason="pyNastran is installed by .ci/run")
    matrices = {k.upper(): v for k, v in reader.read_op4(str(path)).items()}
    data = matrices["MAAX"].data
    np.testing.assert_allclose(
        np.asarray(data.todense() if hasattr(data, "todense") else data),
        body.mass_matrix,
        rtol=1e-12,
        atol=1e-14 * body.mass_matrix.max(),
    )


def test_export_bdf_command_and_its_bad_inputs(basis_file, tmp_path, capsys):

    out = tmp_path / "wheel.bdf"
    assert (
        main(
            [
                "export",
                str(basis_file),
                "--to",
                "nastran",
                "--interface",
                "hub",
                "--f-max",
                "3000",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    assert out.read_text().count("SPOINT 10") > 10
    assert (
        main(
            [
                "export",
                str(basis_file),
                "--to",
                "bdf",  # and no --interface: the hub is the only one, and the default
                "--f-max",
                "3000",
                "--out",
                str(tmp_path / "b.bdf"),
            ]
        )
        == 0
    )
    assert (tmp_path / "b.bdf").read_bytes() == out.read_bytes()  # the same format by either name
    capsys.readouterr()
    for argv, word in (
        (
            ["--to", "nastran", "--interface", "hub", "--out", str(tmp_path / "a.nas")],
            "should end in .bdf",
        ),
        (
            ["--to", "uff", "--interface", "hub", "--out", str(tmp_path / "a.uff")],
            "--interface hub goes with",
        ),
        (
            [
                "--to",
                "bdf",
                "--interface",
                "hub",
                "--n-theta",
                "12",
                "--out",
                str(tmp_path / "a.bdf"),
            ],
            "at least 25 angles",
        ),
        (
            [
                "--to",
                "op4",
                "--interface",
                "hub",
                "--n-theta",
                "32",
                "--out",
                str(tmp_path / "a.op4"),
            ],
            "--n-theta",
        ),
    ):
        assert main(["export", str(basis_file), *argv]) == 2
        err = capsys.readouterr().err
        assert word in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "a.bdf").exists() and not (tmp_path / "a.uff").exists()


def test_a_free_basis_has_no_hub_interface(tmp_path, capsys):

    section = rectangle_section(0.1, 0.25, -0.05, 0.05, STEEL)
    free = fm.solve_modal_basis(
        section,
        fm.mesh_section(section, fm.MeshSpec(size_m=0.03, tread_size_m=0.03)),
        f_max_hz=3000.0,
        n_max=2,
        boundary="free",
    )
    fm.save_basis(free, tmp_path / "free.h5")
    assert (
        main(
            [
                "export",
                str(tmp_path / "free.h5"),
                "--to",
                "bdf",
                "--interface",
                "hub",
                "--out",
                str(tmp_path / "w.bdf"),
            ]
        )
        == 2
    )
    assert (
        "clamped at its hub bore" in capsys.readouterr().err and not (tmp_path / "w.bdf").exists()
    )
    assert MASTER_DOFS == ("X", "Y", "Z", "RX", "RY", "RZ")


def test_exudyn_example_reproduces_the_first_ten_frequencies(tmp_path):
    """The shipped EXUDYN example on a coarse wheel: frame held -> the clamped frequencies, frame
    free -> six rigid modes and the free rigid-hub frequencies, the first ten within 1 %."""
    pytest.importorskip("exudyn")
    import runpy
    from pathlib import Path

    section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
    basis = fm.solve_modal_basis(
        section, fm.mesh_section(section, fm.MeshSpec().scaled(1.5)), f_max_hz=3000.0, n_max=8
    )
    fm.save_basis(basis, tmp_path / "basis.h5")
    body = tmp_path / "wheel.npz"
    assert (
        main(
            [
                "export",
                str(tmp_path / "basis.h5"),
                "--to",
                "exudyn",
                "--interface",
                "hub",
                "--out",
                str(body),
            ]
        )
        == 0
    )
    example = runpy.run_path(
        str(Path(__file__).resolve().parents[1] / "examples" / "exudyn_wheel.py")
    )
    assert example["main"](str(body), str(tmp_path / "basis.h5")) < 0.01
    assert (
        main(
            [
                "export",
                str(tmp_path / "basis.h5"),
                "--to",
                "exudyn",
                "--interface",
                "hub",
                "--n-theta",
                "12",
                "--out",
                str(tmp_path / "few.npz"),
            ]
        )
        == 2
    )  # n_max = 8 needs 17 angles
    assert not (tmp_path / "few.npz").exists()
