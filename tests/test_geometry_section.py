import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from femodal.errors import InputError
from femodal.geometry.section import (
    Region,
    Section,
    read_outline_csv,
    rectangle_section,
    section_area,
    section_mass,
    validate_outline,
    validate_section,
)
from femodal.materials import STEEL

SQUARE = [[0.1, 0.0], [0.2, 0.0], [0.2, 0.1], [0.1, 0.1], [0.1, 0.0]]


def test_valid_outline_is_counter_clockwise_without_repeat():
    pts = validate_outline(SQUARE[::-1])
    assert len(pts) == 4
    x, y = pts[:, 0], pts[:, 1]
    assert 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y) > 0


def test_open_outline_is_rejected():
    u_shape = [
        [0.1, 0.0],
        [0.11, 0.0],
        [0.12, 0.0],
        [0.13, 0.0],
        [0.13, 0.01],
        [0.13, 0.02],
        [0.13, 0.1],
    ]
    with pytest.raises(InputError, match="open"):
        validate_outline(u_shape)


def test_small_closing_gap_is_closed():
    pts = validate_outline([[0.1, 0.0], [0.2, 0.0], [0.2, 0.1], [0.1, 0.1], [0.1, 0.001]])
    assert len(pts) == 5


def test_self_intersecting_outline_is_rejected():
    bow_tie = [[0.1, 0.0], [0.2, 0.1], [0.2, 0.0], [0.1, 0.1], [0.1, 0.0]]
    with pytest.raises(InputError, match="self-intersecting"):
        validate_outline(bow_tie)


def test_negative_radius_is_rejected():
    with pytest.raises(InputError, match="r = -0.1"):
        validate_outline([[-0.1, 0.0], [0.2, 0.0], [0.2, 0.1], [-0.1, 0.0]])


def test_degenerate_region_is_rejected():
    with pytest.raises(InputError, match="degenerate"):
        validate_outline([[0.1, 0.0], [0.2, 0.0], [0.3, 1e-12], [0.1, 0.0]])


@settings(deadline=None, max_examples=25)
@given(st.floats(min_value=5.01, max_value=1e4))
def test_millimetre_coordinates_are_rejected(scale_to_mm):
    pts = np.array(SQUARE) / 0.2 * scale_to_mm
    with pytest.raises(InputError, match="millimetres"):
        validate_outline(pts)


def test_overlapping_regions_are_rejected():
    a = validate_outline(SQUARE)
    b = a + [0.05, 0.0]
    section = Section(
        regions=(
            Region(name="a", outline=a, material="steel"),
            Region(name="b", outline=b, material="steel"),
        ),
        materials={"steel": STEEL},
    )
    with pytest.raises(InputError, match="overlap"):
        validate_section(section)


def test_unknown_material_key_names_the_region():
    section = Section(
        regions=(Region(name="tyre", outline=validate_outline(SQUARE), material="unobtainium"),),
        materials={"steel": STEEL},
    )
    with pytest.raises(InputError, match="tyre.*unobtainium"):
        validate_section(section)


def test_csv_outline_with_header(tmp_path):
    path = tmp_path / "o.csv"
    path.write_text("r,z\n" + "\n".join(f"{r},{z}" for r, z in SQUARE))
    assert read_outline_csv(path).shape == (4, 2)


def test_pappus_mass_of_an_annulus():
    s = rectangle_section(0.1, 0.3, 0.0, 0.02, STEEL)
    assert section_area(s) == pytest.approx(0.2 * 0.02)
    assert section_mass(s) == pytest.approx(STEEL.rho * np.pi * (0.3**2 - 0.1**2) * 0.02)


def test_outline_chain_runs_the_shorter_way_between_the_nearest_points():
    from femodal.geometry.section import outline_chain

    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]])
    # from near (1, 0) to near (1, 1): one edge, not three
    chain = outline_chain(square, (1.01, -0.01), (0.99, 1.02))
    assert np.allclose(chain, [[1.0, 0.0], [1.0, 1.0]])
    # across the closing point: (0, 1) -> (0, 0) -> (1, 0)
    chain = outline_chain(square, (0.0, 1.0), (1.0, 0.0))
    assert len(chain) == 3 and np.allclose(chain[[0, -1]], [[0.0, 1.0], [1.0, 0.0]])
    with pytest.raises(InputError, match="both ends at one point"):
        outline_chain(square, (0.0, 0.0), (0.01, 0.0))
