"""femodal export (femodal.app.export): every format, suffix checks, file sizes and UFF 58 function types."""

import pytest

from femodal.app.cli import main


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

    from femodal.revolve import default_angles
    from femodal.basis import load_basis

    basis = load_basis(basis_file)
    vtu = tmp_path / "wheel.vtu"
    assert main(["export", str(basis_file), "--to", "vtu", "--out", str(vtu)]) == 0
    assert vtu.stat().st_size < 30e6
    mesh = meshio.read(vtu)
    corners = np.unique(basis.triangles[:, :3])
    assert len(mesh.points) == default_angles(basis.n_max) * len(corners) and mesh.points.dtype == np.float32
    uff = tmp_path / "wheel.uff"
    assert main(["export", str(basis_file), "--to", "uff", "--out", str(uff)]) == 0
    frfs = [s for s in pyuff.UFF(str(uff)).read_sets() if s["type"] == 58]
    assert len(frfs) == 9
    for s in frfs:
        assert s["func_type"] == 4 and s["abscissa_spec_data_type"] == 18
        assert s["ordinate_spec_data_type"] == 11 and s["orddenom_spec_data_type"] == 13
        assert np.iscomplexobj(s["data"]) and s["x"][0] == pytest.approx(20.0)
