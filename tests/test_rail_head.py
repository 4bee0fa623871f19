"""The 60E1 design head (EN 13674-1 arcs and flanks) against the exact UIC60 profile, and what
it changes in the contact geometry and in the SAFE rail."""

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from shapely.geometry import LineString, Point

from femodal.rail.head import HEAD_60E1, head_points, tangent_points
from femodal.rom.wheelrail import ContactGeometryJob
from femodal.rom.wheelrail.profiles import rail_contact_profile

ROOT = Path(__file__).resolve().parents[1]
EXACT = ROOT / "meshes" / "profiles" / "MBench_UIC60_v3.prr"


def _exact_upright() -> np.ndarray:
    """The exact UIC60 head of the shipped .prr, its 1:40 inclination undone, top at (0, 0):
    (y, depth) in metres."""
    p = rail_contact_profile(EXACT)  # the contact frame: gauge at -y, inclined as in the file
    b = -np.arctan(1 / 40)
    y = p.y_m * np.cos(b) + p.z_m * np.sin(b)
    z = -p.y_m * np.sin(b) + p.z_m * np.cos(b)
    top = int(np.argmin(z))
    return np.column_stack([y - y[top], z - z[top]])


def test_the_design_head_is_the_exact_uic60_head_within_20_um():
    """Over the running band (the top 20 mm: crown, gauge and field corners) every point of the
    exact profile lies within 20 um of the constructed head (measured: under 2 um, the
    digitisation of the .prr)."""
    exact = _exact_upright()
    band = exact[exact[:, 1] < 0.02]
    head = LineString(head_points(HEAD_60E1, 0.03, 1e-5))
    distance = np.array([head.distance(Point(p)) for p in band])
    assert band[:, 0].min() < -0.035 and band[:, 0].max() > 0.035  # both corners are in it
    assert distance.max() < 20e-6


def test_the_head_has_the_drawing_dimensions_and_no_kinks():
    points = tangent_points(HEAD_60E1)
    np.testing.assert_allclose(points[[0, 2], 0], [0.0105, 0.036], atol=1e-12)
    head = head_points(HEAD_60E1, 0.03, 2e-5)
    width = 2 * np.interp(0.014, head[head[:, 0] > 0, 1], head[head[:, 0] > 0, 0])
    assert width == pytest.approx(0.072, abs=5e-5)  # the 72 mm head, 14 mm below the top
    step = np.diff(head, axis=0)
    turn = np.abs(np.diff(np.unwrap(np.arctan2(step[:, 1], step[:, 0]))))
    assert turn.max() < 2e-5 / 0.013 * 1.01  # no corner sharper than the R13 arc's own turning
    np.testing.assert_allclose(head[::-1] * [-1, 1], head, atol=1e-15)  # symmetric


def test_the_default_contact_example_equals_the_exact_profile_within_1_percent():
    """lambda_eq(3 mm) and the flange onsets of femodal contact --example (the design head)
    and of the same job on the exact .prr head agree within 1 % (they were 10 % apart with the
    SAFE outline's polyline head)."""
    job = ContactGeometryJob()
    exact = dataclasses.replace(job, rails={side: str(EXACT) for side in job.rails})
    a, b = job.run(), exact.run()
    for key in ("harmonic", "regression"):
        assert a.lambda_eq_3mm[key] == pytest.approx(b.lambda_eq_3mm[key], rel=0.01)
    for side in a.flange_onset_y_m:
        assert a.flange_onset_y_m[side] == pytest.approx(b.flange_onset_y_m[side], rel=0.01)


def test_the_safe_rail_cut_ons_change_by_less_than_half_a_percent():
    """The SAFE rail with the design head against the shipped outline as drawn for the
    waveguide (measured: 0.01-0.1 %, largest for the web-bending cut-on)."""
    from femodal.rail.job import example_rail_job

    job = example_rail_job()
    job = dataclasses.replace(job, solve=dataclasses.replace(job.solve, n_frequencies=4))
    polyline = str(ROOT / "meshes" / "rails" / "60E1.csv")  # a path: read as drawn
    design = job.run()
    drawn = dataclasses.replace(job, spec=dataclasses.replace(job.spec, outline=polyline)).run()
    assert design.cut_on_labels == drawn.cut_on_labels
    np.testing.assert_allclose(design.cut_on_hz, drawn.cut_on_hz, rtol=5e-3)
