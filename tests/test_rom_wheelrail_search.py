"""Rigid contact search (femodal.rom.wheelrail.search) on closed-form cases: a cone on a circular
crown (with and without the axle's roll), symmetry, refinement; and S1002 on 60E1 at 1:40."""

import numpy as np
import pytest

from femodal.errors import InputError
from femodal.geometry.profiles import read_simpack
from femodal.rom.wheelrail import (
    TrackSetup,
    contact_at,
    contact_table,
    equivalent_conicity,
    flange_onset,
    place,
    rail_head_from_outline,
    wheel_contact_profile,
)
from femodal.rom.wheelrail.profiles import _resampled

LAMBDA, R_CROWN, R0 = 0.05, 0.3, 0.46
# an upright rail: circular crown, then vertical flanks 35 mm either side (the gauge face)
GAUGE_Y = 0.035


def _crown(step: float = 1e-4):
    y = np.linspace(-0.03, 0.03, 601)
    z = R_CROWN - np.sqrt(R_CROWN**2 - y**2)
    yy = np.concatenate([[-GAUGE_Y, -GAUGE_Y], y, [GAUGE_Y, GAUGE_Y]])
    zz = np.concatenate([[0.02, z[0] + 1e-3], z, [z[-1] + 1e-3, 0.02]])
    return _resampled("rail", yy, zz, "crown", 0.0, step)


def _cone(step: float = 1e-4):
    y = np.linspace(-0.06, 0.06, 1201)
    return _resampled("wheel", y, -LAMBDA * y, "cone", 0.0, step)


def _pair(step=1e-4):
    setup = TrackSetup(
        inclination_rad=0.0, tape_offset_m=0.0725, radius_right_m=R0, radius_left_m=R0
    )
    w, r = _cone(step), _crown(step)
    return place(setup, {"right": w, "left": w}, {"right": r, "left": r})


def test_cone_on_crown_without_roll_is_the_closed_form():
    """Roll-free: the rail contact stays at y_p = -R sin(delta), delta = atan(lambda), and
    Delta r = 2 lambda y exactly (to 1e-6 of the value: the refined minima are sub-grid)."""
    pair = _pair()
    delta = np.arctan(LAMBDA)
    for y in (-0.004, -0.001, 0.0, 0.002, 0.005):
        c = contact_at(pair, y, roll=False)
        assert c.rolling_radius_difference_m == pytest.approx(2 * LAMBDA * y, abs=2e-9)
        for side in ("right", "left"):
            p = c.main(side)
            assert p.y_rail_m == pytest.approx(-R_CROWN * np.sin(delta), abs=2e-6)
            assert np.radians(p.contact_angle_deg) == pytest.approx(delta, abs=2e-5)


def test_cone_on_crown_with_roll_follows_the_first_order_closed_form():
    """The rigid axle rolls by phi = -lambda y / (b_r - (R + r0) lambda); the equivalent conicity is
    lambda (b0 + R lambda) / (b0 - r0 lambda) (contact-geometry reference, section 10, derived to
    first order in y): within 0.5 % at small shifts."""
    pair = _pair()
    b_w, b_r = pair.offsets("right")
    delta = np.arctan(LAMBDA)
    b0 = b_r - R_CROWN * np.sin(delta)
    y = np.linspace(-0.002, 0.002, 81)
    table = contact_table(pair, y)
    phi_expected = -LAMBDA * y / (b_r - (R_CROWN + R0) * LAMBDA)
    np.testing.assert_allclose(table.roll_rad[y != 0], phi_expected[y != 0], rtol=5e-3)
    lam = [
        r["lambda_eq"]
        for r in equivalent_conicity(y, table.delta_r_m, [0.001])
        if r["method"] == "harmonic"
    ][0]
    assert lam == pytest.approx(LAMBDA * (b0 + R_CROWN * LAMBDA) / (b0 - R0 * LAMBDA), rel=5e-3)


def test_identical_profiles_are_symmetric():
    """Same profile both sides: Delta r and the roll odd in y, the height even, mirrored angles
    (to the roll solver's tolerance, 1e-9 rad, and what it moves: nanometres)."""
    pair = _s1002_pair()
    y = np.linspace(-0.005, 0.005, 21)
    t = contact_table(pair, y)
    np.testing.assert_allclose(t.delta_r_m, -t.delta_r_m[::-1], atol=1e-9)
    np.testing.assert_allclose(t.roll_rad, -t.roll_rad[::-1], atol=2e-9)
    np.testing.assert_allclose(
        [c.z_m for c in t.contacts], [c.z_m for c in t.contacts[::-1]], atol=1e-9
    )
    np.testing.assert_allclose(t.angle_deg("right"), t.angle_deg("left")[::-1], atol=1e-5)
    assert t.delta_r_m[10] == 0.0 and abs(t.roll_rad[10]) < 1e-12


def test_halving_the_sampling_moves_contacts_less_than_0_1_mm():
    pair, fine = _pair(2e-4), _pair(1e-4)
    for y in (-0.003, 0.0, 0.004):
        a, b = contact_at(pair, y), contact_at(fine, y)
        for side in ("right", "left"):
            assert abs(a.main(side).y_wheel_m - b.main(side).y_wheel_m) < 1e-4
            assert abs(a.main(side).y_rail_m - b.main(side).y_rail_m) < 1e-4


def _s1002_pair(setup=TrackSetup()):
    from pathlib import Path

    root = Path(__file__).resolve().parents[1]
    w = wheel_contact_profile(read_simpack(root / "meshes" / "profiles" / "MBench_S1002_v3.prw"))
    r = rail_head_from_outline(
        np.loadtxt(root / "meshes" / "rails" / "60E1.csv", delimiter=",", skiprows=1)
    )
    return place(setup, {"right": w, "left": w}, {"right": r, "left": r})


@pytest.fixture(scope="module")
def s1002_table():
    return contact_table(_s1002_pair(), np.linspace(-0.01, 0.01, 401))


def test_s1002_on_60e1_flange_contact_onset(s1002_table, validation):
    """S1002 on 60E1 at 1:40, 1435/1360: the flange root meets the gauge corner at a shift of
    about 6.2 mm (the flangeway clearance of the nominal pair is about 7 mm); the contact angle
    jumps from tread values (below 5 degrees) to the flange (above 60 degrees), and a two-point
    state (tread + flange) is reported at the onset."""
    right, left = flange_onset(s1002_table, "right"), flange_onset(s1002_table, "left")
    validation(
        "contact-geometry",
        "S1002 / 60E1 1:40 flange contact onset [mm]",
        6.25,
        1e3 * right,
        "5-7.5 mm",
        "Manchester benchmark profiles (MBench S1002 / UIC60), Shackleton & Iwnicki (2008)",
    )
    assert right == pytest.approx(-left, abs=1e-12) and 0.005 < right < 0.0075
    k = int(np.searchsorted(s1002_table.y_m, right - 1e-12))
    at, before = s1002_table.contacts[k], s1002_table.contacts[k - 1]
    assert max(p.contact_angle_deg for p in at.closed("right")) > 60.0
    assert max(p.contact_angle_deg for p in before.closed("right")) < 45.0
    assert s1002_table.angle_deg("right")[200] < 5.0


def test_narrow_gauge_changes_the_onset_by_half_the_change():
    """The onset moves by about Delta G / 2 when the gauge changes by Delta G."""
    y = np.linspace(0.0, 0.0095, 191)
    wide = flange_onset(contact_table(_s1002_pair(TrackSetup(gauge_m=1.439)), y), "right")
    nominal = flange_onset(contact_table(_s1002_pair(), y), "right")
    assert wide - nominal == pytest.approx(0.002, abs=1e-4)


@pytest.mark.parametrize(
    "setup, word",
    [
        (TrackSetup(gauge_m=1435.0), "millimetres"),
        (TrackSetup(gauge_m=1.7), "overlap"),
    ],
)
def test_bad_track_setups_are_named(setup, word):
    with pytest.raises(InputError, match=word):
        _s1002_pair(setup)


def test_shift_beyond_flange_climb_is_reported():
    with pytest.raises(InputError, match="flange"):
        contact_at(_s1002_pair(), 0.03)


def test_profiles_that_do_not_overlap_are_refused():
    """A wheel profile that lies wholly outside the rail head laterally (a tread given from the
    wrong origin, say) cannot touch: the placement says so instead of extrapolating."""
    y = np.linspace(0.06, 0.1, 200)
    off = _resampled("wheel", y, np.zeros_like(y), "off", 0.0, 1e-4)
    with pytest.raises(InputError, match="overlap"):
        place(
            TrackSetup(inclination_rad=0.0),
            {"right": off, "left": off},
            {"right": _crown(), "left": _crown()},
        )


def test_yaw_puts_a_steep_cone_contact_on_its_locus():
    """A 70 degree cone on a round head, roll-free, yaw 10 mrad: the contact angle on the wheel
    satisfies sin(theta_c) = s tan(delta) tan(psi) exactly (the locus equation at phi = 0), the
    right wheel's contact leads the axle plane (x_c > 0, rho tan(delta) psi ahead) and the left's
    trails."""
    slope = np.tan(np.radians(70.0))
    y = np.linspace(-0.01, 0.01, 201)
    cone = _resampled("wheel", y, -slope * y, "steep cone", 0.0, 1e-4)
    R = 0.02
    yr = np.linspace(-0.0199, 0.0199, 800)
    head = _resampled("rail", yr, R - np.sqrt(R**2 - yr**2), "round head", 0.0, 1e-4)
    # the cone's tape circle over the head's gauge side, where its slope is 70 degrees (y_r = -R sin
    # 70)
    setup = TrackSetup(inclination_rad=0.0)
    b_r = setup.gauge_m / 2 + np.sqrt(R**2 - (R - 0.014) ** 2)
    setup = TrackSetup(
        inclination_rad=0.0,
        tape_offset_m=b_r - R * np.sin(np.radians(70.0)) - setup.flange_back_m / 2,
    )
    pair = place(setup, {"right": cone, "left": cone}, {"right": head, "left": head})
    psi = 0.01
    c = contact_at(pair, 0.0, roll=False, yaw_rad=psi)
    for side, sign in (("right", 1), ("left", -1)):
        p = c.main(side)
        assert np.sin(p.theta_rad) == pytest.approx(sign * slope * np.tan(psi), rel=1e-6)
        assert sign * p.x_m == pytest.approx(p.rolling_radius_m * slope * psi, rel=0.02)
    flat = contact_at(pair, 0.0, roll=False)
    assert flat.main("right").x_m == 0.0 and flat.main("right").theta_rad == 0.0


def test_yaw_of_either_sign_brings_the_flange_contact_earlier():
    y = np.linspace(0.0, 0.009, 181)
    pair = _s1002_pair()
    straight = flange_onset(contact_table(pair, y), "right")
    for psi in (0.01, -0.01):
        assert flange_onset(contact_table(pair, y, yaw_rad=psi), "right") <= straight


def test_two_touching_bumps_are_both_reported():
    """A wheel with two equal bumps 20 mm apart over a circular crown, roll-free and centred: both
    touch at once, so both points are closed (normal gap below the threshold) and reported; moved
    0.5 mm sideways, one lifts and is reported as the next candidate with its gap instead."""
    y = np.linspace(-0.03, 0.03, 3001)
    # noqa: E731  (z_p down: the bumps reach lowest)
    bump = lambda c: 1e-3 - (y - c) ** 2 / (2 * 0.05)
    wheel = _resampled("wheel", y, np.maximum(bump(-0.01), bump(0.01)), "two bumps", 0.0, 1e-4)
    rails = {"right": _crown(), "left": _crown()}
    b_r = place(TrackSetup(inclination_rad=0.0), {"right": wheel, "left": wheel}, rails).offsets(
        "right"
    )[1]
    # bumps astride the crown
    setup = TrackSetup(inclination_rad=0.0, tape_offset_m=b_r - TrackSetup().flange_back_m / 2)
    pair = place(setup, {"right": wheel, "left": wheel}, rails)
    both = contact_at(pair, 0.0, roll=False)
    closed = both.closed("right")
    assert len(closed) == 2 and all(p.normal_gap_m <= pair.setup.two_point_gap_m for p in closed)
    # one on each bump, mirrored (off the apex: the crown is curved)
    a, b = sorted(p.y_wheel_m for p in closed)
    assert a == pytest.approx(-b, abs=2e-4) and 0.008 < b < 0.0101
    shifted = contact_at(pair, 5e-4, roll=False)
    assert (
        len(shifted.closed("right")) == 1
        and shifted.gap_next_m["right"] > pair.setup.two_point_gap_m
    )
