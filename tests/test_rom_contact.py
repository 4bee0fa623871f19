"""Hertz contact (rom/contact.py) against docs/theory/contact.md#hertz and the closed form for
spheres."""

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from femodal.errors import InputError
from femodal.rom.contact import (
    ellipse_coefficients,
    hertz_contact,
    tangential_stiffness_factor,
)

# docs/theory/contact.md#hertz check table: 62 kN, E = 210 GPa, nu = 0.3, R_w = 0.42 m, conical
# tread, straight rail
TABLE = [  # R_rt, a mm, b mm, g, sigma1, sigma2, xi, k_H
    (0.30, 5.84, 4.67, 1.25, 1.122, 0.897, 1.988, 1.21e9),
    (0.23, 6.08, 4.07, 1.49, 1.234, 0.827, 1.961, 1.16e9),
    (0.20, 6.21, 3.79, 1.64, 1.299, 0.793, 1.941, 1.14e9),
    (0.175, 6.33, 3.54, 1.79, 1.365, 0.763, 1.919, 1.12e9),
]


@pytest.mark.parametrize("row", TABLE)
def test_check_table(row, validation):
    R_rt, a, b, g, s1, s2, xi, k = row
    c = hertz_contact(62e3, 0.42, R_rt)
    source = "Hertz check table (62 kN, R_w = 0.42 m), after Thompson (2009)"
    validation("hertz-contact", f"a [mm], R_rt = {R_rt} m", a, c.a_m * 1e3, "0.01 mm abs", source)
    validation("hertz-contact", f"b [mm], R_rt = {R_rt} m", b, c.b_m * 1e3, "0.01 mm abs", source)
    validation(
        "hertz-contact", f"k_H [N/m], R_rt = {R_rt} m", k, c.normal_stiffness_n_per_m, 0.01, source
    )
    # the table is printed to 3 significant figures
    assert c.a_m * 1e3 == pytest.approx(a, abs=0.01) and c.b_m * 1e3 == pytest.approx(b, abs=0.01)
    assert c.a_m / c.b_m == pytest.approx(g, abs=0.01)
    assert (c.sigma1, c.sigma2, c.xi) == pytest.approx((s1, s2, xi), abs=1.5e-3)
    assert c.normal_stiffness_n_per_m == pytest.approx(k, rel=0.01)


def test_tangential_factors_of_the_table():
    c = hertz_contact(62e3, 0.42, 0.30)
    assert c.normal_stiffness_n_per_m / c.longitudinal_stiffness_n_per_m == pytest.approx(
        1.23, abs=0.01
    )
    assert c.normal_stiffness_n_per_m / c.lateral_stiffness_n_per_m == pytest.approx(1.20, abs=0.01)
    assert tangential_stiffness_factor(0.3, 1.0) == pytest.approx(1 + 0.3 / (2 * 0.7))  # Mindlin


def test_published_stiffness_is_plausible():
    """docs/validation.md#hertz-contact: about 1.12e9 N/m at 62 kN (+-5 %; the source's a, b and k_H
    disagree)."""
    assert hertz_contact(62e3, 0.42, 0.18).normal_stiffness_n_per_m == pytest.approx(
        1.12e9, rel=0.05
    )


def test_equal_spheres_closed_form():
    """Two equal spheres of radius R: a = (3 N R* / (4 E*))^(1/3), delta = a^2 / R*, k = 2 E* a
    (Johnson 1985)."""
    R, N, E, nu = 0.1, 1e4, 2.1e11, 0.3
    c = hertz_contact(
        N, R, R, wheel_transverse_radius_m=R, rail_longitudinal_radius_m=R, E=E, nu=nu
    )
    R_star = R / 2
    E_star = E / (2 * (1 - nu**2))
    a = (3 * N * R_star / (4 * E_star)) ** (1 / 3)
    assert c.a_m == pytest.approx(a, rel=1e-9) and c.b_m == pytest.approx(a, rel=1e-9)
    assert c.approach_m == pytest.approx(a * a / R_star, rel=1e-9)
    assert c.normal_stiffness_n_per_m == pytest.approx(2 * E_star * a, rel=1e-9)
    assert (c.sigma1, c.xi) == pytest.approx((1.0, 2.0))


@settings(deadline=None, max_examples=40)
@given(st.floats(0.05, 2.0), st.floats(0.05, 2.0))
def test_swapping_the_curvatures_swaps_the_axes(A, B):
    s_a, s_b, xi, _ = ellipse_coefficients(A, B)
    t_a, t_b, xi2, _ = ellipse_coefficients(B, A)
    assert (s_a, s_b, xi) == pytest.approx((t_b, t_a, xi2), rel=1e-9)
    assert (s_a >= s_b) == (A <= B)  # the major axis lies along the smaller curvature


def test_bad_inputs():
    with pytest.raises(InputError, match="positive"):
        hertz_contact(-1.0, 0.42, 0.3)
    with pytest.raises(InputError, match="millimetres"):
        hertz_contact(62e3, 420.0, 0.3)
