"""``femodal wheelset``: the job file, the table and the files it writes."""

import csv
import json

import pytest

from femodal.app.cli import main
from femodal.app.wheelset import OUTPUT_FILES

JOB = """
[wheels]
nominal_radius_m = 0.46
[left_wheel]
rim_depth_m = 0.055
[mesh]
size_m = 0.025
tread_size_m = 0.01
[solve]
f_max_hz = 1200.0
n_max = 3
[bearings]
radial_n_per_m = 1.2e6
axial_n_per_m = 5e6
"""


def test_wheelset_command_names_the_modes_and_writes_json_and_csv(tmp_path, capsys):
    job = tmp_path / "ws.toml"
    job.write_text(JOB)
    assert main(["wheelset", str(job), "--out", str(tmp_path / "out")]) == 0
    printed = capsys.readouterr().out
    assert "T1" in printed and "B1" in printed
    modes = json.loads((tmp_path / "out" / "wheelset_modes.json").read_text())
    labels = [m["label"] for m in modes]
    # on its axle boxes: the lowest modes move the wheelset on its springs (bounce, axial,
    # pitch), then the axle's torsion and bending; the spin about the axle is left out (0 Hz)
    supports = [m for m in modes if m["carrier"] == "supports"]
    assert len(supports) == 3 and all(m["f_hz"] < 30 for m in supports)
    elastic = [m["label"] for m in modes if m["carrier"] != "supports"]
    assert elastic[:2] == ["T1", "B1"] and "(2,0)L" in labels and "(2,0)R" in labels
    assert len(set(labels)) == len(labels) and all(m["f_hz"] > 1.0 for m in modes)
    with open(tmp_path / "out" / "wheelset_modes.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["label"] for r in rows] == labels and float(rows[0]["axle_strain_share"]) > 0.7
    # the basis, its table, the mass summary and the atlas; the journals' flexible body exports
    out = tmp_path / "out"
    for name in OUTPUT_FILES:
        assert (out / name).stat().st_size > 0, name
    mass = json.loads((out / "mass.json").read_text())
    # the left wheel's shallower rim is lighter: the centre of mass lies towards the right (+z)
    assert 900 < mass["mass_kg"] < 1200 and 0.001 < mass["centre_of_mass_m"][2] < 0.05
    basis = json.loads((out / "modes.json").read_text())
    assert [m["label"] for m in basis if m["family"] != "rigid"] == labels
    assert (
        main(["export", str(out / "basis.h5"), "--to", "nastran", "--out", str(out / "ws.bdf")])
        == 0
    )
    deck = (out / "ws.bdf").read_text()
    assert "master GRID 2 (journal_left)" in deck and "RBE2" in deck
    for extra, message in (
        (["--to", "nastran", "--interface", "hub", "--out", str(out / "h.bdf")], "hub bore"),
        (["--to", "exudyn", "--n-theta", "4", "--out", str(out / "ws.npz")], "--n-theta"),
    ):
        capsys.readouterr()
        assert main(["export", str(out / "basis.h5"), *extra]) == 2
        err = capsys.readouterr().err
        assert message in err and len(err.strip().splitlines()) == 1
        assert not (out / extra[-1]).exists()


def _to_6_khz(text: str) -> str:
    """A job with its [solve] table set to 6 kHz and n <= 10 (the band of the label rule)."""
    import re

    text = re.sub(r"\[solve\][^\[]*", "", text)
    return text + "\n[solve]\nf_max_hz = 6000.0\nn_max = 10\n"


@pytest.mark.slow
@pytest.mark.parametrize(
    "example", [None, "wheelset_worn.toml", "wheelset_disc_braked.toml"], ids=str
)
def test_no_wheelset_label_repeats_below_6_khz(example, tmp_path):
    """Each lone-wheel mode names at most one wheelset mode per harmonic, carrier and symmetry;
    a wheel mode coupled with the axle is named by both (B5+(1,1)a), never a repeat (#2)."""
    import re
    from pathlib import Path

    examples = Path(__file__).resolve().parents[1] / "examples"
    text = "" if example is None else (examples / example).read_text()
    job = tmp_path / "job.toml"  # the examples name no file: they run from anywhere
    job.write_text(_to_6_khz(text))
    assert main(["-q", "wheelset", str(job), "--out", str(tmp_path / "out")]) == 0
    rows = list(csv.DictReader(open(tmp_path / "out" / "wheelset_modes.csv")))
    labels = [r["label"] for r in rows]
    assert len(labels) == len(set(labels)), sorted(labels)
    assert not [label for label in labels if re.search(r"#\d+$", label)]
    coupled = [r for r in rows if r["coupled_with"]]
    assert all(r["label"].startswith(r["coupled_with"] + "+") for r in coupled)
