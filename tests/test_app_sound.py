"""femodal sound (femodal.app.sound) and the [sound] of a squeal job."""

import csv
import json

import numpy as np
import pytest

from femodal.app.cli import main

SQUEAL_SOUND = """
[wheel]
basis = "{basis}"
f_min_hz = 200.0
f_max_hz = 2000.0

[sound]
harmonics = 1

[[sound.microphones]]
name = "near"
distance_m = 2.5
height_m = 1.2
"""


def test_sound_writes_sigma_curves_and_mode_table(basis_file, tmp_path, capsys):
    out = tmp_path / "sound"
    argv = ["sound", str(basis_file), "--out", str(out), "--f-max", "1000", "--count", "3"]
    argv += ["--pressure", "(2,0)"]
    assert main(argv) == 0
    printed = capsys.readouterr().out
    assert "(2,0)" in printed and "σ estimate" in printed
    rows = list(csv.DictReader(open(out / "radiation.csv")))
    modes = list(csv.DictReader(open(out / "radiation_modes.csv")))
    assert len(rows) == 3 * len(modes)
    assert {"mode", "f_hz", "sigma", "lw_per_velocity_db"} <= set(rows[0])
    sigma = np.array([float(r["sigma"]) if r["sigma"] else np.nan for r in rows])
    assert np.all((sigma[np.isfinite(sigma)] > 0) & (sigma[np.isfinite(sigma)] < 2))
    for table in (rows, modes):  # a silent mode is an empty cell with its reason, never "nan"
        assert all("nan" not in value.lower() for r in table for value in r.values())
        assert all(r["note"] == "" or r["note"].startswith("silent") for r in table)
    meta = json.loads((out / "radiation.json").read_text())
    assert meta["axle"] == "rigid" and meta["panels"] > 100
    for name in ("radiation.png", "directivity.png", "pressure_2_0.png"):
        assert (out / "figures" / name).stat().st_size > 0


def test_squeal_job_with_sound_writes_spectra(basis_file, tmp_path):
    cfg = tmp_path / "job.toml"
    cfg.write_text(SQUEAL_SOUND.replace("{basis}", str(basis_file)))
    out = tmp_path / "squeal"
    assert main(["squeal", str(cfg), "--out", str(out), "--time-domain", "0.02", "--quiet"]) == 0
    tones = list(csv.DictReader(open(out / "sound.csv")))
    assert len(tones) == 1 and "spl_db near" in tones[0]
    bands = list(csv.DictReader(open(out / "spectrum.csv")))
    assert bands[0]["band_hz"] == "50" and bands[-1]["band_hz"] == "10000"
    result = json.loads((out / "squeal.json").read_text())
    assert "lw_db" in result["sound"] and "near" in result["sound"]["microphones"]
    assert (out / "figures" / "spectrum.png").stat().st_size > 0


def test_mode_table_takes_sigma_at_the_modes_own_frequency(basis_file, tmp_path):
    from femodal.basis.files import load_basis
    from femodal.sound import mode_radiation

    out = tmp_path / "sound"
    argv = ["sound", str(basis_file), "--out", str(out), "--f-max", "1000", "--count", "3"]
    assert main(["-q", *argv]) == 0
    modes = list(csv.DictReader(open(out / "radiation_modes.csv")))
    basis = load_basis(basis_file)
    row = next(r for r in modes if r["sigma_bem"])
    j = int(row["mode"])
    solved = mode_radiation(basis, [float(basis.f_hz[j])], [j]).sigma[0, 0]
    assert float(row["sigma_bem"]) == pytest.approx(solved, rel=1e-5)
    meta = json.loads((out / "radiation.json").read_text())
    assert [m["label"] for m in meta["modes"]] == [r["label"] for r in modes]


def test_a_silent_mode_writes_empty_cells_with_the_reason_and_json_null():
    from femodal.app.sound import SILENT, _mode_json, _sigma_cells

    assert _sigma_cells(float("nan"), float("nan")) == ("", "", SILENT)
    assert _sigma_cells(float("nan"), float("nan"), estimate=0.5) == ("", "0.5", "", SILENT)
    assert _sigma_cells(0.25, 100.0) == ("0.25", "100.000", "")
    row = _mode_json((3, "(0,c)", 0, "circumferential", 900.0, float("nan"), float("nan"), 0.0))
    assert row["sigma_bem"] is None and row["lw_per_velocity_db"] is None
    assert row["note"] == SILENT and "nan" not in json.dumps(row).lower()
