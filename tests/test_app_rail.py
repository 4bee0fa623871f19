"""femodal rail (femodal.app.rail): help, bad input, the files it writes."""

import pytest

from femodal.app.cli import main


def test_rail_cli_help_and_bad_input(tmp_path, capsys):
    with pytest.raises(SystemExit) as exc:
        main(["rail", "--help"])
    assert exc.value.code == 0
    bad = tmp_path / "bad.toml"
    bad.write_text("[pad]\nstiffness_n_per_m2 = 1.6e8\nthicknes_m = 0.01\n")
    assert main(["rail", str(bad), "--out", str(tmp_path / "out")]) == 2
    assert "thicknes_m" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_rail_job_writes_its_files(tmp_path):
    cfg = tmp_path / "r.toml"
    cfg.write_text(
        "[pad]\nstiffness_per_pad_n_per_m = 1e8\nspacing_m = 0.6\n[mesh]\nsize_m = 0.03\n"
        "[solve]\nf_min_hz = 100.0\nf_max_hz = 2000.0\nn_frequencies = 12\n"
    )
    assert main(["rail", str(cfg), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == [
        "cut_ons.csv",
        "dispersion.csv",
        "mobility.csv",
        "rail.h5",
    ]
