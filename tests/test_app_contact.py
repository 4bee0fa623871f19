"""femodal contact (femodal.app.contact): the example's files, the profile pair from a file, and
the mm/m, overlap and flange-climb errors (with the other commands' in test_app_common)."""

import csv
import json

import numpy as np
import pytest

from femodal.app.cli import main


@pytest.fixture(scope="module")
def example_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("contact") / "out"
    assert main(["contact", "--example", "--out", str(out), "--quiet"]) == 0
    return out


def test_example_writes_the_tables_and_figures(example_run):
    rows = list(csv.DictReader((example_run / "contact.csv").open()))
    need = {
        "y_m",
        "side",
        "point",
        "y_wheel_m",
        "y_rail_m",
        "contact_angle_deg",
        "rolling_radius_m",
        "gap_next_m",
    }
    assert need <= set(rows[0])
    assert {r["side"] for r in rows} == {"right", "left"} and {r["point"] for r in rows} <= {
        "0",
        "1",
    }
    assert len({r["y_m"] for r in rows}) == 401
    con = list(csv.DictReader((example_run / "conicity.csv").open()))
    assert {r["method"] for r in con} == {"harmonic", "regression"} and len(con) == 12
    summary = json.loads((example_run / "contact.json").read_text())
    onset = summary["flange_onset_y_m"]
    assert onset["right"] == pytest.approx(-onset["left"]) and 0.005 < onset["right"] < 0.0075
    assert 0.1 < summary["lambda_eq_3mm"]["harmonic"] < 0.25
    assert summary["hertz_at_centre"]["right"]["k_hertz_n_per_m"] > 5e8
    for stem in (
        "delta_r",
        "contact_angle",
        "conicity",
        "contact_points_right",
        "contact_points_left",
    ):
        assert (example_run / "figures" / f"{stem}.png").exists() and (
            example_run / "figures" / f"{stem}.svg"
        ).exists()


def test_a_measured_rail_pair_from_a_file(tmp_path):
    """A job file with the shipped worn wheel on the measured high rail (MiniProf), left wheel new:
    the measured pair differs, so Delta r is no longer odd."""
    from pathlib import Path

    profiles = Path(__file__).resolve().parents[1] / "meshes" / "profiles"
    job = tmp_path / "pair.toml"
    job.write_text(f"""
[wheels]
right_profile = "{profiles / "worn_high_mileage.prw"}"
right_profile_reference_y_m = 0.07
left_profile = "S1002"
[track]
rail = "{profiles / "avg_HR.BAN"}"
[sweep]
y_min_m = -0.004
y_max_m = 0.004
n = 81
""")
    assert main(["contact", str(job), "--out", str(tmp_path / "out"), "--quiet"]) == 0
    rows = [
        r for r in csv.DictReader((tmp_path / "out" / "contact.csv").open()) if r["point"] == "0"
    ]
    right = {float(r["y_m"]): float(r["rolling_radius_m"]) for r in rows if r["side"] == "right"}
    left = {float(r["y_m"]): float(r["rolling_radius_m"]) for r in rows if r["side"] == "left"}
    dr = np.array([right[y] - left[y] for y in sorted(right) if y in left])
    assert np.abs(dr + dr[::-1]).max() > 1e-5
