"""Profiles in the contact frame (femodal.rom.wheelrail.profiles): readers' flags, orientation,
canted rails not inclined twice, curvatures of circles exact, Hertz from the curvatures."""

from pathlib import Path

import numpy as np
import pytest

from femodal.geometry.profiles import read_simpack
from femodal.rom.contact.hertz import hertz_contact
from femodal.rom.wheelrail import (
    TrackSetup,
    place,
    rail_contact_profile,
    rail_head_from_outline,
    wheel_contact_profile,
)
from femodal.rom.wheelrail.placement import gauge_point
from femodal.rom.wheelrail.profiles import _resampled, curvature, incline
from femodal.rom.wheelrail.search import contact_at
from femodal.rom.wheelrail.sweep import point_curvatures, point_hertz

ROOT = Path(__file__).resolve().parents[1]
PROFILES = ROOT / "meshes" / "profiles"


def test_s1002_in_the_contact_frame_has_its_flange_at_negative_y():
    w = wheel_contact_profile(read_simpack(PROFILES / "MBench_S1002_v3.prw"))
    tip = w.y_m[np.argmax(w.z_m)]
    assert tip == pytest.approx(-0.0549, abs=2e-4) and w.z_m.max() == pytest.approx(0.028, abs=1e-5)
    # the tape circle at the origin
    assert np.interp(0.0, w.y_m, w.z_m) == pytest.approx(0.0, abs=1e-7)


def test_canted_rail_file_is_not_inclined_twice():
    """The Manchester rail is canted 1:40 already (its comment says so): placed on 1:40 track it is
    not turned again, so its head matches the upright 60E1 outline inclined once: same gauge
    point within 0.3 mm."""
    canted = rail_contact_profile(PROFILES / "MBench_UIC60_v3.prr")
    assert canted.inclination_rad == pytest.approx(np.arctan(1 / 40))
    upright = rail_head_from_outline(
        np.loadtxt(ROOT / "meshes" / "rails" / "60E1.csv", delimiter=",", skiprows=1)
    )
    once = incline(upright, np.arctan(1 / 40))
    g_canted, g_once = gauge_point(canted, 0.014), gauge_point(once, 0.014)
    assert (g_canted - canted.y_m[np.argmin(canted.z_m)]) == pytest.approx(
        g_once - once.y_m[np.argmin(once.z_m)], abs=3e-4
    )
    twice = incline(canted, np.arctan(1 / 40))
    offset_once = g_once - once.y_m[np.argmin(once.z_m)]
    assert abs(gauge_point(twice, 0.014) - twice.y_m[np.argmin(twice.z_m)] - offset_once) > 5e-4


def test_measured_rail_heads_read_with_the_gauge_face_at_negative_y():
    for name in ("avg_HR.BAN", "avg_low2.ban"):
        r = rail_contact_profile(PROFILES / name)
        top = r.y_m[np.argmin(r.z_m)]
        assert r.z_m.min() == pytest.approx(0.0, abs=1e-6) and 0.01 < r.z_m.max() < 0.05
        assert gauge_point(r, 0.014) < top  # the gauge face on the track-centre side


@pytest.mark.parametrize("radius", [0.013, 0.08, 0.3])
def test_curvature_of_a_circle_is_exact(radius):
    t = np.linspace(-0.5, 0.5, 400) * min(1.0, 0.03 / radius)
    arc = _resampled("rail", radius * np.sin(t), radius * (1 - np.cos(t)), "arc")
    s_mid = arc.s_m[-1] / 2
    assert -curvature(arc, s_mid, 0.004) == pytest.approx(-1 / radius, rel=1e-4) or curvature(
        arc, s_mid, 0.004
    ) == pytest.approx(1 / radius, rel=1e-4)


def test_two_circular_profiles_give_their_curvatures_and_the_hertz_closed_form():
    """A concave wheel arc (R_wt = 0.5 m) on a circular crown (R_rt = 0.3 m), roll-free at y = 0:
    the curvatures at the contact are the circles' (1e-4), and Hertz from them equals
    rom.hertz_contact with the radii given directly."""
    R_wt, R_rt = 0.5, 0.3
    yw = np.linspace(-0.05, 0.05, 1001)
    # lower away from the middle
    wheel = _resampled("wheel", yw, R_wt - np.sqrt(R_wt**2 - yw**2), "concave arc")
    yr = np.linspace(-0.03, 0.03, 601)
    crown_y = np.concatenate([[-0.035, -0.035], yr, [0.035, 0.035]])
    crown_z = np.concatenate([[0.02, 0.0025], R_rt - np.sqrt(R_rt**2 - yr**2), [0.0025, 0.02]])
    rail = _resampled("rail", crown_y, crown_z, "crown")
    pair = place(
        TrackSetup(inclination_rad=0.0, tape_offset_m=0.0725),
        {"right": wheel, "left": wheel},
        {"right": rail, "left": rail},
    )
    p = contact_at(pair, 0.0, roll=False).main("right")
    k = point_curvatures(pair, p)
    assert k["rail_lateral"] == pytest.approx(1 / R_rt, rel=1e-3)
    assert k["wheel_lateral"] == pytest.approx(-1 / R_wt, rel=1e-3)
    assert k["wheel_rolling"] == pytest.approx(
        np.cos(np.radians(p.wheel_angle_deg)) / p.rolling_radius_m, rel=1e-12
    )
    h = point_hertz(pair, p, 62e3)
    ref = hertz_contact(
        62e3,
        p.rolling_radius_m / np.cos(np.radians(p.wheel_angle_deg)),
        R_rt,
        wheel_transverse_radius_m=-R_wt,
    )
    assert h.a_m == pytest.approx(
        ref.a_m, rel=2e-3
    ) and h.normal_stiffness_n_per_m == pytest.approx(ref.normal_stiffness_n_per_m, rel=2e-3)
