"""femodal rom (femodal.app.rom): wheel and rail ROMs, from a rail.h5, calibrated by measured
modes."""

import json

import numpy as np

from femodal.app.cli import main
from femodal.rom.exchange import load_state_space


def test_rom_wheel_and_rail(basis_file, tmp_path):
    assert (
        main(
            [
                "rom",
                "wheel",
                str(basis_file),
                "--f-max",
                "5000",
                "--speed",
                "10",
                "--out",
                str(tmp_path),
            ]
        )
        == 0
    )
    report = json.loads((tmp_path / "wheel_rom.json").read_text())
    assert report["n_pseudo_modes"] > 0 and any(m["label"] == "(3,0)" for m in report["modes"])
    ss = load_state_space(tmp_path / "wheel_rom.mat")
    assert ss.outputs[:2] == ("vtread.1", "vtread.2") and ss.is_stable()
    assert main(["rom", "rail", "--out", str(tmp_path)]) == 0
    fits = json.loads((tmp_path / "rail_rom.json").read_text())["fits"]
    assert {f["direction"] for f in fits} == {"1", "2", "3", "6"} and all(
        f["passive"] for f in fits
    )
    assert load_state_space(tmp_path / "rail_rom.npz").A.shape[0] > 0


def test_rom_rail_from_a_rail_result(rail_file, tmp_path):
    """Femodal rom rail RAIL.h5 fits the SAFE point mobilities (x, y, z -> directions 1, 2, 3);
    rail.h5 reads back as written."""
    from femodal.rail import load_rail_result
    from femodal.rail.track import track_point_mobilities

    back = load_rail_result(rail_file)
    np.testing.assert_allclose(
        back.mobility[0, :, 2, 2], track_point_mobilities(back.f_hz)["3"], rtol=1e-12
    )
    assert back.schema_version == 2 and back.contact_angle_deg == 0.0
    assert main(["rom", "rail", str(rail_file), "--out", str(tmp_path / "rom")]) == 0
    fits = json.loads((tmp_path / "rom" / "rail_rom.json").read_text())["fits"]
    assert [f["direction"] for f in fits] == ["1", "2", "3"] and all(
        f["rms_error_db"] < 1.0 for f in fits
    )


def test_rom_wheel_calibrated_by_measured_modes(basis_file, tmp_path):
    ema = tmp_path / "ema.csv"
    ema.write_text('label,f_hz,damping_ratio\n"(2,0)",380.0,0.008\n"(3,0)",990.0,0.0072\n')
    assert (
        main(
            [
                "rom",
                "wheel",
                str(basis_file),
                "--f-max",
                "3000",
                "--ema",
                str(ema),
                "--out",
                str(tmp_path),
            ]
        )
        == 0
    )
    report = json.loads((tmp_path / "wheel_rom.json").read_text())
    assert len(report["calibration"]) == 2
    row = next(m for m in report["modes"] if m["label"] == "(3,0)")
    assert row["f_hz"] == 990.0 and row["damping_ratio"] == 0.0072
