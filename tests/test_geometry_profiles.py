import numpy as np
import pytest

from femodal.errors import FileFormatError, InputError
from femodal.geometry.profiles import read_profile, read_prw, tread_on_wheel
from femodal.wheel.design import profile_path

S1002 = profile_path("S1002")
WORN = profile_path("worn_high_mileage")


def test_s1002_is_read_in_metres():
    p = read_prw(S1002)
    assert len(p.y_m) == 399  # the file holds 399 active points (one is commented out)
    # mirror.y = 1 and inversion = 1 applied: y towards the field side, the flange at negative y
    assert p.y_m[0] == pytest.approx(0.060) and p.y_m[-1] == pytest.approx(-0.069612628)
    assert p.z_m.max() == pytest.approx(0.0279995, abs=1e-6)  # S1002 flange height 28 mm
    assert p.y_m[np.argmax(p.z_m)] == pytest.approx(-0.054892, abs=1e-6)


def test_tread_is_placed_at_the_nominal_radius_with_the_flange_inboard():
    curve = tread_on_wheel(read_prw(S1002), 0.46, 0.0)
    assert np.interp(0.0, curve[:, 1], curve[:, 0]) == pytest.approx(0.46, abs=1e-5)
    tip = curve[np.argmax(curve[:, 0])]
    assert tip[1] < -0.04 and tip[0] == pytest.approx(0.46 + 0.028, abs=1e-4)
    assert np.all(np.diff(curve[:, 1]) > 0)


def test_worn_profile_needs_its_reference_point():
    worn = read_profile(WORN)
    with pytest.raises(InputError, match="profile_reference_y_m"):
        tread_on_wheel(worn, 0.46, 0.0)
    curve = tread_on_wheel(worn, 0.46, 0.07)
    assert curve[np.argmax(curve[:, 0]), 1] < 0  # flange inboard whatever the file's y direction


def test_file_without_points_is_a_format_error(tmp_path):
    bad = tmp_path / "bad.prw"
    bad.write_text("header.begin\nheader.end\n")
    with pytest.raises(FileFormatError, match="point.begin"):
        read_prw(bad)


def test_unknown_profile_format(tmp_path):
    with pytest.raises(InputError, match="ending"):
        read_profile(tmp_path / "x.txt")
