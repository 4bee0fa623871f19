"""Rail cross-sections and pads (femodal.rail.section): EN 13674-1 properties, outlines, symmetry,
pad forms, shear centre and warping."""

import dataclasses

import numpy as np
import pytest
from reference_helpers import RAIL_PAD as PAD

from femodal.errors import InputError
from femodal.fe.mesh import MeshSpec, mesh_section
from femodal.geometry.section import Region, Section, validate_section
from femodal.rail import (
    RAIL_STEEL,
    PadSpec,
    RailSpec,
    build_rail_model,
    pad_stiffness_per_length,
    section_cut_ons,
    warping_properties,
)


def test_60e1_section_properties_match_en_13674(on_pads, validation):
    """EN 13674-1 values within 1 % (the outline is simplified by 0.2 mm for meshing)."""
    p = on_pads.properties
    for name, ref, got in (
        ("area [m^2]", 76.70e-4, p.area_m2),
        ("I_yy [m^4]", 3038.3e-8, p.I_yy_m4),
        ("I_zz [m^4]", 512.3e-8, p.I_zz_m4),
        ("mass [kg/m]", 60.21, p.mass_per_length_kg_m),
    ):
        validation("rail-60e1", name, ref, got, 0.01, "EN 13674-1, 60E1")
    assert p.area_m2 == pytest.approx(76.70e-4, rel=0.01)
    assert p.I_yy_m4 == pytest.approx(3038.3e-8, rel=0.01)
    assert p.I_zz_m4 == pytest.approx(512.3e-8, rel=0.01)
    assert p.mass_per_length_kg_m == pytest.approx(60.21, rel=0.01)
    assert 1.5e-6 < p.torsion_constant_m4 < 3e-6


def test_any_closed_outline_from_csv(tmp_path):
    """A rail outline read from CSV (here an asymmetric grooved rail): the meshed area and second
    moments equal the polygon's exact values (within 0.5 %: straight edges, so only quadrature),
    and the waveguide job runs on it: its vertical cut-on is sqrt(s/m')/2 pi within 3 %."""
    from femodal.rail import RailSolve, solve_rail

    path = tmp_path / "grooved.csv"
    path.write_text("y_m,z_m\n" + "\n".join(f"{y},{z}" for y, z in GROOVED) + "\n")
    y, z = np.array(GROOVED).T
    y1, z1 = np.roll(y, -1), np.roll(z, -1)
    cross = y * z1 - y1 * z
    area = cross.sum() / 2
    zc, yc = ((z + z1) * cross).sum() / (6 * area), ((y + y1) * cross).sum() / (6 * area)
    # bending in the vertical plane
    I_yy = (cross * (z**2 + z * z1 + z1**2)).sum() / 12 - area * zc**2
    I_zz = (cross * (y**2 + y * y1 + y1**2)).sum() / 12 - area * yc**2
    spec = RailSpec(outline=str(path), pad=PAD, response_y_m=(-0.015,))
    result = solve_rail(
        spec,
        MeshSpec(size_m=0.01, tread_size_m=0.005, tread_band_m=0.02),
        RailSolve(f_min_hz=100.0, f_max_hz=1500.0, n_frequencies=8),
    )
    p = result.model.properties
    assert p.area_m2 == pytest.approx(area, rel=5e-3)
    assert p.I_yy_m4 == pytest.approx(I_yy, rel=5e-3) and p.I_zz_m4 == pytest.approx(I_zz, rel=5e-3)
    vertical = result.cut_on_hz[result.cut_on_labels.index("vertical bending")]
    assert vertical == pytest.approx(
        np.sqrt(PAD.stiffness_per_length / p.mass_per_length_kg_m) / (2 * np.pi), rel=0.03
    )
    assert np.all(np.isfinite(result.mobility)) and result.enriched_hz == ()


GROOVED = [
    (-0.09, 0.0),
    (0.09, 0.0),
    (0.09, 0.012),
    (0.006, 0.012),
    (0.006, 0.12),
    (0.055, 0.12),
    (0.055, 0.178),
    (0.04, 0.178),
    (0.04, 0.15),
    (0.0, 0.15),
    (0.0, 0.18),
    (-0.03, 0.18),
    (-0.03, 0.12),
    (-0.006, 0.12),
    (-0.006, 0.012),
    (-0.09, 0.012),
]


def test_shipped_60e1_outline_is_centred_on_its_symmetry_axis():
    """Response points are lateral positions from the head centre: the shipped outline's mirror
    image
    about y = 0 lies within 0.05 mm of it (the published file is symmetric about y = +0.4 mm)."""
    from shapely.geometry import Point, Polygon

    from femodal.geometry.section import read_outline_csv
    from femodal.rail.section import _RAIL_DIR, SHIPPED_RAILS

    outline = read_outline_csv(_RAIL_DIR / SHIPPED_RAILS["60E1"], half_plane=False)
    ring = Polygon(outline).exterior
    assert max(ring.distance(Point(-y, z)) for y, z in outline) < 5e-5
    assert outline[:, 0].min() == pytest.approx(-0.075, abs=1e-6) and outline[
        :, 0
    ].max() == pytest.approx(0.075, abs=1e-6)


def test_symmetric_rail_is_meshed_mirror_symmetrically():
    """A symmetric outline is rebuilt from its right half and meshed with the right half as the
    mirror image of the left: every node has its mirror node, pad included. A section flagged
    mirrored that is not symmetric is refused."""
    from scipy.spatial import cKDTree

    from femodal.errors import MeshError
    from femodal.rail.section import build_rail_section, mirror_deviation

    section = build_rail_section(RailSpec(pad=PAD, response_y_m=(0.0, 0.0185)))
    assert section.mirrored and mirror_deviation(section.regions[0].outline) < 1e-12
    nodes = mesh_section(
        section, MeshSpec(size_m=0.02, tread_size_m=0.005, tread_band_m=0.02)
    ).nodes
    distance, _ = cKDTree(nodes).query(nodes * np.array([-1.0, 1.0]))
    assert distance.max() < 1e-12
    lopsided = dataclasses.replace(
        section,
        regions=(
            dataclasses.replace(
                section.regions[0], outline=section.regions[0].outline + np.array([0.002, 0.0])
            ),
        )
        + section.regions[1:],
    )
    with pytest.raises(MeshError, match="not symmetric"):
        mesh_section(lopsided, MeshSpec(size_m=0.02, tread_size_m=0.02))


def test_pad_stiffness_input_forms():
    assert pad_stiffness_per_length(PAD) == pytest.approx(100e6 / 0.6)
    with pytest.raises(InputError, match="stiffness"):
        pad_stiffness_per_length(PadSpec())


def test_shear_centre_and_warping_constant_of_an_i_section():
    """Thin-walled I-section (flanges 60 x 6 and 120 x 6 mm, web 4 mm, 100 mm high): the shear
    centre lies h I1 / (I1 + I2) above the lower flange's mid-line and Gamma = h^2 I1 I2 / (I1 +
    I2);
    the solid-section values agree within 1 % (the thin-walled formulas neglect the web's share)."""
    mm = 1e-3
    P = (
        np.array(
            [
                [-60, 0],
                [60, 0],
                [60, 6],
                [2, 6],
                [2, 94],
                [30, 94],
                [30, 100],
                [-30, 100],
                [-30, 94],
                [-2, 94],
                [-2, 6],
                [-60, 6],
            ]
        )
        * mm
    )
    section = validate_section(
        Section(
            regions=(Region(name="rail", outline=P, material=RAIL_STEEL.name),),
            materials={RAIL_STEEL.name: RAIL_STEEL},
            contact_point=(0.0, 0.1),
            refine_parts=(),
            axisymmetric=False,
        )
    )
    mesh = mesh_section(section, MeshSpec(size_m=0.003, tread_size_m=0.003, tread_band_m=0.001))
    centre, gamma, J = warping_properties(mesh)
    I1, I2, h = 6 * 60**3 / 12, 6 * 120**3 / 12, 94.0
    assert centre[0] == pytest.approx(0.0, abs=1e-6)
    assert centre[1] / mm == pytest.approx(3 + h * I1 / (I1 + I2), rel=0.01)
    assert gamma / mm**6 == pytest.approx(h**2 * I1 * I2 / (I1 + I2), rel=0.01)
    thin_J = (60 * 6**3 + 120 * 6**3 + 88 * 4**3) / 3 * mm**4  # sum b t^3 / 3, an upper estimate
    assert 0.7 * thin_J < J < thin_J


def test_60e1_shear_centre_and_torsion_constant_cross_check(on_pads):
    """The warping-function J equals the Prandtl stress-function J within 1 %; the shear centre lies
    on the symmetry axis, 35 mm below the centroid (towards the foot, the stiffer flange)."""
    p = on_pads.properties
    _, _, J = warping_properties(on_pads.section_mesh)
    assert J == pytest.approx(p.torsion_constant_m4, rel=0.01)
    assert p.shear_centre_m[0] == pytest.approx(p.centroid_m[0], abs=1e-3)
    assert -0.045 < p.shear_centre_m[1] - p.centroid_m[1] < -0.025


def test_lateral_pad_stiffness_option():
    """With a lateral stiffness the layer's Poisson's ratio is set so that the FE layer has both the
    vertical and the lateral stiffness; the lateral cut-on rises from 65 Hz towards the published
    ~70 Hz with the 13 MN/m per pad of docs/theory/track.md#equivalent-track."""
    from femodal.materials import Material
    from femodal.rail.pad import _layer_reaction, calibrate_pad
    from femodal.rail.section import build_rail_section

    pad = dataclasses.replace(PAD, lateral_stiffness_per_pad_n_per_m=13e6)
    section_mesh = mesh_section(
        build_rail_section(RailSpec(pad=pad)), MeshSpec(size_m=0.02, tread_size_m=0.02)
    )
    material = calibrate_pad(section_mesh, pad, Material(name="pad", E=1e7, nu=0.45, rho=0.0))
    assert _layer_reaction(section_mesh, material, 2) == pytest.approx(100e6 / 0.6, rel=1e-9)
    assert _layer_reaction(section_mesh, material, 1) == pytest.approx(13e6 / 0.6, rel=1e-8)
    assert 0.4 < material.nu < 0.45
    plain = section_cut_ons(
        build_rail_model(RailSpec(pad=PAD), MeshSpec(size_m=0.02, tread_size_m=0.02)).operators,
        500.0,
    )[0]
    stiff = section_cut_ons(
        build_rail_model(RailSpec(pad=pad), MeshSpec(size_m=0.02, tread_size_m=0.02)).operators,
        500.0,
    )[0]
    assert plain[0] == pytest.approx(65.0, abs=1.5) and stiff[0] == pytest.approx(70.0, abs=2.0)
    # the vertical cut-on keeps its calibration
    assert stiff[3] == pytest.approx(plain[3], rel=0.01)
    with pytest.raises(InputError, match="lateral/vertical"):
        calibrate_pad(
            section_mesh,
            dataclasses.replace(PAD, lateral_stiffness_per_pad_n_per_m=90e6),
            Material(name="pad", E=1e7, nu=0.45, rho=0.0),
        )
