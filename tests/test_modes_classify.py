import re
from pathlib import Path

import numpy as np
import pytest
from sample_wheels import resilient_wheel_job, tram_wheel_job

import femodal as fm
from femodal.basis.solve import DEFAULT_DAMPING, check_damping
from femodal.fe.assemble import assemble_operators
from femodal.fe.eigen import solve_harmonic
from femodal.fe.measures import soft_regions
from femodal.modes.classify import LAYER_ENERGY_SHARE, count_nodal_circles
from femodal.modes.ladder import unique_labels

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_nodal_circle_count_ignores_small_amplitudes():
    r = np.linspace(0, 1, 200)
    assert count_nodal_circles(np.sin(np.pi * r) + 0.01 * np.sin(40 * r)) == 0
    assert count_nodal_circles(np.cos(np.pi * r)) == 1
    assert count_nodal_circles(np.cos(2 * np.pi * r + 0.3)) == 2


def test_labels_are_made_unique_in_order():
    assert unique_labels(["(2,r)", "(3,0)", "(2,r)", "(2,r)"]) == [
        "(2,r)",
        "(3,0)",
        "(2,r)#2",
        "(2,r)#3",
    ]


def test_example_wheel_labels_follow_the_field_convention(example_basis):
    b = example_basis
    axial0 = {int(b.n[i]): b.f_hz[i] for i in range(b.n_modes) if b.label[i] == f"({b.n[i]},0)"}
    assert sorted(axial0) == list(range(0, 13))  # one (n,0) mode for every n
    f = [axial0[n] for n in range(2, 13)]
    assert np.all(np.diff(f) > 0)  # (n,0) modes rise with n
    # usual 920 mm wheel values: (2,0) a few hundred Hz, (3,0) near 1 kHz, (4,0) near 1.8 kHz
    assert 250 < axial0[2] < 500 and 800 < axial0[3] < 1200 and 1500 < axial0[4] < 2100
    assert {"(0,c)", "(1,c)", "(2,r)", "(3,r)", "(4,r)"} <= set(b.label)
    assert all(b.multiplicity[i] == (1 if b.n[i] == 0 else 2) for i in range(b.n_modes))
    for i in range(b.n_modes):
        if b.family[i] == "axial" and b.m[i] == 0 and 2 <= b.n[i] <= 6:
            assert b.contact_share[i, 2] > 0.9  # low (n,0) modes move the tread axially
        if b.label[i] == "(0,c)":
            assert b.energy_share[i, 1] > 0.99


@pytest.fixture(scope="module")
def resilient():
    job = resilient_wheel_job()
    section_mesh = fm.mesh_section(job.section, job.mesh)
    return (
        job.section,
        section_mesh,
        fm.solve_modal_basis(job.section, section_mesh, f_max_hz=6000.0, n_max=8),
    )


def test_region_operators_add_up_to_the_whole_and_give_the_rayleigh_quotient(resilient):
    section, section_mesh, _ = resilient
    ops = assemble_operators(section_mesh, section.materials, boundary="clamped")
    for k, whole in enumerate((ops.K0, ops.K1, ops.K2, ops.M)):
        parts = sum(region[k] for region in ops.regions.values())
        assert abs(parts - whole).max() <= 1e-12 * abs(whole).max()
    block = solve_harmonic(ops, 3, 3000.0)[0]
    vector, omega = block.vectors[:, 0], 2 * np.pi * block.f_hz[0]
    strain = sum(
        vector @ ((K0 + 3 * K1 + 9 * K2) @ vector) for K0, K1, K2, _ in ops.regions.values()
    )
    kinetic = sum(vector @ (M @ vector) for *_, M in ops.regions.values())
    assert strain / kinetic == pytest.approx(omega**2, rel=1e-8)  # K phi = omega^2 M phi


def test_resilient_wheel_rubber_modes_form_their_own_family(resilient):
    section, _, b = resilient
    assert soft_regions(section) == ("rubber",)
    rubber = b.region_names.index("rubber")
    np.testing.assert_allclose(b.region_kinetic_share.sum(axis=1), 1.0, rtol=1e-12)
    np.testing.assert_allclose(b.region_strain_share.sum(axis=1), 1.0, rtol=1e-12)
    layer = np.array(b.family) == "layer"
    assert np.all(b.region_kinetic_share[layer, rubber] >= LAYER_ENERGY_SHARE)
    assert np.all(b.region_kinetic_share[~layer, rubber] < LAYER_ENERGY_SHARE)
    assert layer.sum() > 30  # the tread-band rubber ring has dozens of modes near 5 kHz
    assert all(b.label[i].startswith(f"({b.n[i]},layer)") for i in np.flatnonzero(layer))
    assert not any(re.match(r"^\(\d+,(\d+|r|c)\)", b.label[i]) for i in np.flatnonzero(layer))
    wheel_modes = [b.label[i] for i in np.flatnonzero(~layer)]
    assert {"(2,0)", "(3,0)", "(2,r)"} <= set(wheel_modes)
    assert all(b.damping_ratio[i] == DEFAULT_DAMPING["layer"] for i in np.flatnonzero(layer))


def test_layer_labels_and_family_are_accepted_as_damping_keys():
    assert check_damping({"layer": 0.1, "(3,layer)#2": 0.2}) == {"layer": 0.1, "(3,layer)#2": 0.2}


def test_example_wheel_axial_modes_climb_the_nodal_circle_ladder(example_basis):
    """Per n the out-of-plane modes in frequency order are (n,0), (n,1), (n,2), ...: the count
    runs through web, rim and flange, so the rim node of (n,2) and (n,3) is not missed."""
    b = example_basis
    for n in range(0, 13):
        axial = sorted(
            (b.f_hz[i], int(b.m[i]))
            for i in range(b.n_modes)
            if b.n[i] == n and b.family[i] == "axial"
        )
        assert [m for _, m in axial] == list(range(len(axial))), n


def test_example_wheel_labels_are_unique_below_6_khz_and_survive_mesh_refinement(example_section):
    """No repeated label below 6 kHz, and halving the element size changes no label (nor the
    order of the modes): the nodal-circle count and the ladder do not depend on the mesh."""
    coarse = fm.solve_modal_basis(
        example_section, fm.mesh_section(example_section, fm.MeshSpec()), f_max_hz=6000.0, n_max=12
    )
    fine = fm.solve_modal_basis(
        example_section,
        fm.mesh_section(example_section, fm.MeshSpec().scaled(0.5)),
        f_max_hz=6000.0,
        n_max=12,
    )
    assert not [label for label in coarse.label if "#" in label]
    assert coarse.label == fine.label
    # filled from the (2,r) repeat
    assert "(2,1)" in coarse.label and coarse.family[coarse.index("(2,1)")] == "axial"


def test_a_missing_rung_is_filled_from_the_in_plane_repeat_only():
    from femodal.modes.classify import ModeClass
    from femodal.modes.ladder import fill_ladder

    def cls(family, m, axial):
        label = f"(2,{m})" if family == "axial" else f"(2,{family[0]})"
        return ModeClass(
            family=family,
            m=m,
            label=label,
            energy_share=(1 - axial, 0.0, axial),
            contact_share=(0, 0, 1),
        )

    f = [300.0, 1600.0, 2100.0, 3000.0]
    classes = [
        cls("axial", 0, 0.9),
        cls("radial", -1, 0.39),
        cls("radial", -1, 0.40),
        cls("axial", 2, 0.6),
    ]
    filled = fill_ladder(2, f, classes)
    assert [c.label for c in filled] == ["(2,0)", "(2,r)", "(2,1)", "(2,2)"] and filled[
        1
    ] == classes[1]
    assert filled[2].reason == "ladder"
    unfilled = fill_ladder(2, f, [classes[0], classes[1], cls("radial", -1, 0.1), classes[3]])
    # a second (2,r), and said so
    assert unfilled[2].family == "radial" and unfilled[2].reason == "repeat"
    # a gap nothing can close stays visible, not renumbered away
    assert unfilled[3].label == "(2,2)"


def test_the_ladder_is_one_to_one_in_frequency_order():
    """Two axial modes counted with the same m (the hub node of a high-n (n,1) lies below the
    amplitude floor) become consecutive rungs; the count is kept as evidence."""
    from femodal.modes.classify import ModeClass
    from femodal.modes.ladder import fill_ladder

    def axial(m):
        return ModeClass(
            family="axial",
            m=m,
            label=f"(8,{m})",
            energy_share=(0.2, 0.0, 0.8),
            contact_share=(0, 0, 1),
        )

    out = fill_ladder(8, [8547.0, 7703.0, 9900.0], [axial(0), axial(0), axial(2)])
    assert [c.label for c in out] == ["(8,1)", "(8,0)", "(8,2)"]
    assert [c.reason for c in out] == ["ladder", "energy", "energy"]


def test_continuity_in_n_settles_a_miscounted_ladder():
    """A gap in the counted rungs ((6,1) with no (6,0)) is closed by the MAC with the axial modes
    of n - 1; a clean count is left alone whatever the MAC says."""
    from femodal.modes.classify import ModeClass
    from femodal.modes.ladder import fill_ladder

    def axial(m):
        return ModeClass(
            family="axial",
            m=m,
            label=f"(6,{m})",
            energy_share=(0.2, 0.0, 0.8),
            contact_share=(0, 0, 1),
            evidence=(float(m),) + (0.5,) * 5 + (np.nan,),
        )

    # rows: this harmonic's modes; columns: (5,0), (5,centre-like (5,1))
    mac = np.array([[0.65, 0.03], [0.12, 0.59]])
    out = fill_ladder(6, [5245.0, 5687.0], [axial(1), axial(2)], mac, previous_rungs=[0, 1])
    assert [c.label for c in out] == ["(6,0)", "(6,1)"] and {c.reason for c in out} == {
        "continuity"
    }
    clean = fill_ladder(
        6, [5245.0, 5687.0], [axial(0), axial(1)], mac[:, ::-1], previous_rungs=[0, 1]
    )
    assert [c.label for c in clean] == ["(6,0)", "(6,1)"] and {c.reason for c in clean} == {
        "energy"
    }


def test_every_label_carries_its_margin_and_mixed_modes_are_marked(example_basis, tram):
    from femodal.modes.classify import EVIDENCE, LOW_CONFIDENCE

    b = example_basis
    assert np.all((b.label_confidence >= 0) & (b.label_confidence <= 1))
    assert set(b.label_reason) <= {
        "energy",
        "contact",
        "torsion",
        "layer",
        "centre",
        "continuity",
        "ladder",
        "repeat",
        "rigid",
    }
    # the n = 2 pair is mixed; (3,1) and (4,1) settle it
    assert b.label_reason[b.index("(2,1)")] == "continuity"
    # every duplicate says why
    assert all(b.label_reason[i] == "repeat" for i in range(b.n_modes) if "#" in b.label[i])
    # (4,0): energy and rim agree that it is out of plane, so the margin is the mean of theirs
    i, ev = b.index("(4,0)"), dict(zip(EVIDENCE, b.label_evidence[b.index("(4,0)")]))
    rim_out = ev["rim_axial"] + ev["rim_rotation"]
    assert rim_out > 0.5 and b.label_confidence[i] == pytest.approx(
        0.5 * (abs(2 * b.energy_share[i, 2] - 1) + ev["rim_rigid_share"] * abs(2 * rim_out - 1))
    )
    # the tram wheel's (4,1) has barely more axial than radial energy (0.53) while its rim
    # translates radially (0.67): energy and rim disagree, a mixed mode that must be flagged
    r = tram[1]
    rows = r.mode_table()
    low = [row["label"] for row in rows if row["low_confidence"]]
    assert low == [r.label[i] for i in range(r.n_modes) if r.label_confidence[i] < LOW_CONFIDENCE]
    assert "(4,1)" in low and "(2,0)" not in low


STEEL = fm.Material(name="steel", E=2.1e11, nu=0.3, rho=7850.0)


def test_thin_ring_gives_the_in_plane_and_out_of_plane_ring_families():
    """A free ring, mean radius R = 0.5 m, square section t = 20 mm (t/R = 0.04). Thin-ring theory
    (Hoppe; Love): in plane w^2 = EI/(rho A R^4) n^2 (n^2-1)^2 / (n^2+1), labelled (n,r); out of
    plane with torsion w^2 = EI/(rho A R^4) n^2 (n^2-1)^2 / (n^2 + EI/GJ), labelled (n,0), with
    J = 0.1406 t^4 (Saint-Venant, square). Within 1 %: shear and rotary inertia enter as (n
    t/R)^2."""
    from femodal.geometry.section import rectangle_section

    R, t = 0.5, 0.02
    section = rectangle_section(R - t / 2, R + t / 2, -t / 2, t / 2, STEEL)
    b = fm.solve_modal_basis(
        section,
        fm.mesh_section(section, fm.MeshSpec(size_m=0.005, tread_size_m=0.005)),
        f_max_hz=400.0,
        n_max=4,
        boundary="free",
    )
    EI, GJ = STEEL.E * t**4 / 12, STEEL.E / (2 * (1 + STEEL.nu)) * 0.1406 * t**4
    base = EI / (STEEL.rho * t * t * R**4)
    for n in (2, 3, 4):
        in_plane = np.sqrt(base * n**2 * (n**2 - 1) ** 2 / (n**2 + 1)) / (2 * np.pi)
        out_of_plane = np.sqrt(base * n**2 * (n**2 - 1) ** 2 / (n**2 + EI / GJ)) / (2 * np.pi)
        assert b.f_hz[b.index(f"({n},r)")] == pytest.approx(in_plane, rel=0.01), n
        assert b.f_hz[b.index(f"({n},0)")] == pytest.approx(out_of_plane, rel=0.01), n
    # z, theta, (r,theta) and tilt
    assert sum(label == "rigid" or label.startswith("rigid#") for label in b.label) == 4


def test_thick_disc_separates_in_plane_from_out_of_plane_modes():
    """A free disc with h/a = 0.2 symmetric about its mid-plane: membrane and bending motion
    decouple, so each mode is either nearly all in-plane or mostly axial (bending of a thick
    plate carries the rotation of its normals, about 10 % radial energy) and nothing in between."""
    from femodal.geometry.section import rectangle_section

    section = rectangle_section(0.05, 0.5, -0.05, 0.05, STEEL)
    b = fm.solve_modal_basis(
        section,
        fm.mesh_section(section, fm.MeshSpec(size_m=0.02, tread_size_m=0.02)),
        f_max_hz=6000.0,
        n_max=6,
        boundary="free",
    )
    elastic = [i for i in range(b.n_modes) if b.family[i] != "rigid"]
    axial = np.array([b.energy_share[i, 2] for i in elastic])
    assert np.all((axial < 0.1) | (axial > 0.85)), axial
    assert all((b.family[i] == "axial") == (b.energy_share[i, 2] > 0.5) for i in elastic)
    assert {"(2,r)", "(3,r)", "(1,c)", "(0,c)", "(2,0)", "(0,1)", "(2,1)"} <= set(b.label)


@pytest.mark.parametrize("wheel", ["example", "tram"])
@pytest.mark.parametrize("wear", ["hollow 1 mm", "worn profile"])
def test_labels_survive_hollow_wear_and_the_shipped_worn_profile(example_basis, tram, wheel, wear):
    """Every mode below 6 kHz pairs (MAC, femodal.basis.compare) with a mode of the worn wheel that
    moved by less than 5 % and carries the same label (both solved to 10 kHz: a rung filled from
    above depends on the modes above)."""
    import dataclasses

    from femodal.basis.compare import pair_bases
    from femodal.wheel.design import matched_reference_y_m, profile_path

    base, basis = (
        (fm.EXAMPLE_WHEEL, example_basis) if wheel == "example" else (tram[0].design, tram[1])
    )
    if wear == "hollow 1 mm":
        design = dataclasses.replace(base, hollow_depth_m=0.001)
    else:
        reference = matched_reference_y_m(profile_path("worn_high_mileage"))
        design = dataclasses.replace(
            base, profile="worn_high_mileage", profile_reference_y_m=reference
        )
    section = fm.build_wheel_section(design)
    spec = fm.MeshSpec() if wheel == "example" else tram[0].mesh
    worn = fm.solve_modal_basis(section, fm.mesh_section(section, spec), f_max_hz=10000.0, n_max=12)
    new = basis.take(np.flatnonzero(basis.f_hz < 6000.0))
    pairs = pair_bases(new, worn.take(np.flatnonzero(worn.f_hz < 6500.0)))
    assert len(pairs) == new.n_modes
    assert all(abs(p.df_percent) < 5 and p.label_a == p.label_b for p in pairs), [
        (p.label_a, p.label_b, p.df_percent) for p in pairs if p.label_a != p.label_b
    ]


def test_rim_fit_recovers_rigid_translations_and_rocking():
    from femodal.fe.measures import rim_motion

    rng = np.random.default_rng(0)
    coords = np.column_stack([0.40 + 0.06 * rng.random(40), -0.06 + 0.12 * rng.random(40)])
    weights = 0.5 + rng.random(40)
    dofs = [np.arange(40), np.arange(40, 80), np.arange(80, 120)]
    centre = weights @ coords / weights.sum()
    dr, dz = (coords - centre).T

    def vector(u_r, u_t, u_z):
        return np.concatenate([u_r, u_t, u_z])

    one, zero = np.ones(40), np.zeros(40)
    assert rim_motion(vector(one, zero, zero), dofs, coords, weights) == pytest.approx(
        (1, 1, 0, 0, 0)
    )
    assert rim_motion(vector(zero, 2 * one, zero), dofs, coords, weights) == pytest.approx(
        (1, 0, 1, 0, 0)
    )
    assert rim_motion(vector(zero, zero, one), dofs, coords, weights) == pytest.approx(
        (1, 0, 0, 1, 0)
    )
    assert rim_motion(vector(-1e-3 * dz, zero, 1e-3 * dr), dofs, coords, weights) == pytest.approx(
        (1, 0, 0, 0, 1)
    )
    bent = rim_motion(vector(zero, zero, np.sin(40 * dr)), dofs, coords, weights)
    assert bent[0] < 0.5  # a deforming rim is not explained by a rigid motion


@pytest.fixture(scope="module")
def tram():
    job = tram_wheel_job()
    return (
        job,
        fm.solve_modal_basis(
            job.section, fm.mesh_section(job.section, job.mesh), f_max_hz=10000.0, n_max=12
        ),
    )


def test_tram_wheel_ladder_is_one_to_one_and_its_low_zero_ring_mode_is_out_of_plane(tram):
    """A 680 mm wheel with a straight thin web, built through [wheel]: the mode near 2.1 kHz that
    moves the tread axially is (0,1), not an in-plane (0,r); at n = 8, 9 the count finds no hub
    node in (n,1) and the ladder (or continuity) gives the rung; below 6 kHz only flagged
    repeats."""
    _, b = tram
    i = int(np.argmin(np.abs(b.f_hz - 2080.0)))
    assert b.label[i] == "(0,1)" and b.contact_share[i, 2] > 0.8
    for n in range(0, 13):
        axial = sorted(
            (b.f_hz[j], int(b.m[j]))
            for j in range(b.n_modes)
            if b.n[j] == n and b.family[j] == "axial"
        )
        assert [m for _, m in axial] == list(range(len(axial))), n
    assert not [label for label in b.label if label.startswith(("(8,0)#", "(9,0)#"))]
    below = [j for j in range(b.n_modes) if b.f_hz[j] < 6000.0]
    assert all(b.label_reason[j] == "repeat" for j in below if "#" in b.label[j])
    assert {"(0,0)", "(1,0)", "(2,0)", "(2,r)", "(3,r)", "(2,c)", "(0,c)", "(1,c)"} <= set(b.label)


def test_tram_wheel_labels_survive_mesh_refinement_below_6_khz(tram):
    job, _ = tram
    coarse, fine = (
        fm.solve_modal_basis(
            job.section, fm.mesh_section(job.section, spec), f_max_hz=6000.0, n_max=12
        )
        for spec in (job.mesh, job.mesh.scaled(0.5))
    )
    assert coarse.label == fine.label


def test_families_are_continuous_in_n(example_basis, tram):
    """Each (n,m) continues (n-1,m): the MAC of their section shapes (mass-weighted) is recorded.
    From n = 2 up: at n = 1 a rim moving sideways moves u_r and u_theta alike, and (1,1), (1,r),
    (1,c) are mixtures whose MAC with n = 2 is only about 0.75 for any labelling. The tram wheel's
    (n,1) and (n,r) lie within 3 % of each other for n = 4 to 9 and trade character (MAC 0.75 / 0.25
    between neighbouring n): such veering pairs are labelled from their own evidence."""
    from femodal.modes.classify import EVIDENCE
    from femodal.modes.ladder import _veering

    column = EVIDENCE.index("continuity_mac")
    for b, enough in ((example_basis, 15), (tram[1], 7)):
        checked = 0
        for j in range(b.n_modes):
            if b.family[j] != "axial" or b.n[j] <= 2 or b.f_hz[j] > 6000.0:
                continue
            same_n = [
                k
                for k in range(b.n_modes)
                if b.n[k] == b.n[j] and b.family[k] in ("axial", "radial", "circumferential")
            ]
            if _veering(j, same_n, b.f_hz):
                # a near-degenerate pair trades character with n: labelled by its own evidence
                continue
            below = [
                k
                for k in range(b.n_modes)
                if b.n[k] == b.n[j] - 1 and b.family[k] == "axial" and b.m[k] == b.m[j]
            ]
            if below:
                assert b.label_evidence[j, column] >= 0.4, b.label[j]
                checked += 1
        assert checked >= enough


def test_resilient_wheel_centre_modes_and_continuity_across_the_layer(resilient):
    """Modes in which the wheel centre moves and the tyre does not are (n,centre); the tyre's
    (n,0) and (n,1) families run on across n where the count sees the centre web's node:
    (4,1) and (6,0) continue (3,1) and (5,0)."""
    _, _, b = resilient
    centre = b.region_names.index("centre")
    modes = np.flatnonzero(np.array(b.family) == "centre")
    assert len(modes) >= 10 and np.all(b.region_kinetic_share[modes, centre] >= 0.5)
    assert all(re.match(r"^\(\d+,centre\)(#\d+)?$", b.label[i]) for i in modes)
    wheel = np.flatnonzero(np.isin(b.family, ("axial", "radial", "circumferential")))
    assert np.all(b.region_kinetic_share[wheel, centre] < 0.5)
    zero = {int(b.n[i]): b.f_hz[i] for i in range(b.n_modes) if b.label[i] == f"({b.n[i]},0)"}
    assert sorted(zero) == list(range(7)) and np.all(np.diff([zero[n] for n in range(1, 7)]) > 0)
    one = {int(b.n[i]): b.f_hz[i] for i in range(b.n_modes) if b.label[i] == f"({b.n[i]},1)"}
    assert sorted(one)[:5] == list(range(5)) and np.all(np.diff([one[n] for n in range(5)]) > 0)
    assert (
        b.label_reason[b.index("(4,1)")] == "continuity"
        and b.label_reason[b.index("(6,0)")] == "continuity"
    )
    assert DEFAULT_DAMPING["centre"] == DEFAULT_DAMPING["axial"]


def test_resilient_wheel_labels_survive_mesh_refinement(resilient):
    """Halving the element size of the resilient wheel changes no wheel, centre or layer label
    below 4.8 kHz (above, the 59 rubber-ring modes crowd within a few hertz of each other and
    their order is mesh-dependent; they are all (n,layer) either way)."""
    section, _, b = resilient
    job = resilient_wheel_job()
    fine = fm.solve_modal_basis(
        section, fm.mesh_section(section, job.mesh.scaled(0.5)), f_max_hz=4800.0, n_max=8
    )
    assert [b.label[i] for i in range(b.n_modes) if b.f_hz[i] < 4800.0] == list(fine.label)


def test_energy_by_wheel_part_is_evidence_of_every_label(example_basis):
    """Kinetic and strain energy of hub, web and rim: shares summing to 1; an (n,0) mode moves the
    rim (most kinetic energy there), the mixed (2,1)/(2,r) pair bends the web (most strain there),
    and the clamped hub hardly moves."""
    from femodal.modes.classify import EVIDENCE

    b = example_basis
    col = {name: EVIDENCE.index(name) for name in EVIDENCE}
    E = b.label_evidence
    kinetic = E[:, [col["kinetic_hub"], col["kinetic_web"], col["kinetic_rim"]]]
    strain = E[:, [col["strain_hub"], col["strain_web"], col["strain_rim"]]]
    np.testing.assert_allclose(kinetic.sum(axis=1), 1.0, rtol=1e-10)
    np.testing.assert_allclose(strain.sum(axis=1), 1.0, rtol=1e-10)
    for n in range(2, 8):
        assert E[b.index(f"({n},0)"), col["kinetic_rim"]] > 0.6
    for label in ("(2,1)", "(2,r)"):
        assert E[b.index(label), col["strain_web"]] > 0.5
    # some high modes flex the hub itself (5 % of their kinetic energy)
    assert kinetic[:, 0].max() < 0.1
