"""The wheelset as one axisymmetric body: geometry, mass, rigid-body modes, and how its two wheels
share (symmetric wheelset) or split (one worn wheel) the wheel modes."""

import dataclasses

import numpy as np
import pytest

import femodal as fm
from femodal.fe.assemble import assemble_operators
from femodal.fe.eigen import solve_harmonic
from femodal.rom.craig_bampton import section_inertia
from femodal.wheel.job import WheelJob
from femodal.wheelset.design import EXAMPLE_WHEELSET, BrakeDisc, build_wheelset_section

MESH = fm.MeshSpec(size_m=0.02, tread_size_m=0.008)


def _operators(design):
    section = build_wheelset_section(design)
    mesh = fm.mesh_section(section, MESH)
    return section, assemble_operators(mesh, section.materials, boundary="free")


@pytest.fixture(scope="module")
def wheelset():
    return _operators(EXAMPLE_WHEELSET)


def _green_mass(section) -> float:
    """Rho 2 pi int r dA of every region by Green's theorem on its outline (int r dA = closed
    integral of r^2/2 dz), independent of the mesh."""
    total = 0.0
    for region in section.regions:
        r, z = np.vstack([region.outline, region.outline[:1]]).T
        rho = section.materials[region.material].rho
        total += (
            rho
            * 2
            * np.pi
            * abs(np.sum(0.5 * (r[:-1] ** 2 + r[:-1] * r[1:] + r[1:] ** 2) / 3 * np.diff(z)))
        )
    return total


def _kinetic_shares(ops, vector) -> dict[str, float]:
    total = vector @ (ops.M @ vector)
    return {name: float(vector @ (m[3] @ vector) / total) for name, m in ops.regions.items()}


def test_the_section_reaches_the_axis_with_conforming_press_fits(wheelset):
    section, ops = wheelset
    assert [r.name for r in section.regions] == ["axle", "wheel_right", "wheel_left"]
    assert len(ops.axis_nodes) > 50
    flange_backs = [section.part(f"flange_{s}").points[:, 1] for s in ("right", "left")]
    assert flange_backs[0].min() - flange_backs[1].max() == pytest.approx(1.360, abs=1e-12)
    # tied press fits: the wheel bores' nodes are axle nodes (one mesh, shared boundary)
    bore = section.part("hub_bore_right").points
    nodes = ops.basis.mesh.doflocs.T
    on_bore = np.abs(nodes[:, 0] - bore[0, 0]) < 1e-9
    on_bore &= (nodes[:, 1] >= bore[:, 1].min() - 1e-9) & (nodes[:, 1] <= bore[:, 1].max() + 1e-9)
    assert on_bore.sum() > 10


def test_a_free_wheelset_has_six_rigid_modes_and_its_mass(wheelset):
    """About 1070 kg for the example (two 920 mm wheels on a passenger axle without discs); the
    axial rigid mode's amplitude gives the mass to 1e-9 against Green's theorem on the outlines."""
    section, ops = wheelset
    axial, torsional = solve_harmonic(ops, 0, 20.0)
    assert list(axial.f_hz) == [0.0] and list(torsional.f_hz) == [0.0]
    assert list(solve_harmonic(ops, 1, 20.0)[0].f_hz) == [0.0, 0.0]
    uz = axial.vectors[ops.component_dofs[2], 0]
    mass = _green_mass(section)
    assert 1 / uz.mean() ** 2 == pytest.approx(mass, rel=1e-9)
    assert 1000 < mass < 1150


def test_the_first_torsion_and_bending_modes_lie_where_wheelsets_have_them(wheelset):
    """Measured and modelled passenger wheelsets have their first torsion and bending modes at
    60-100 Hz; the example's are 73 and 80 Hz, the wheels moving against each other."""
    _, ops = wheelset
    torsion = solve_harmonic(ops, 0, 150.0)[1]
    bending = solve_harmonic(ops, 1, 150.0)[0]
    assert 60 < torsion.f_hz[1] < 100 and 60 < bending.f_hz[2] < 100
    shares = _kinetic_shares(ops, torsion.vectors[:, 1])
    assert shares["wheel_right"] == pytest.approx(shares["wheel_left"], abs=0.02)


def test_two_equal_wheels_share_each_wheel_mode_and_a_worn_one_localises_it(wheelset):
    """The (2,0) of a symmetric wheelset is a pair a hair apart (the axle barely couples its
    wheels at n = 2): any two orthonormal modes of the pair carry one wheel's worth of energy in
    each wheel between them (a trace, whatever mix the solver returns). With the left wheel's rim
    10 mm thinner the pair splits and each mode lives on one wheel."""
    _, ops = wheelset
    pair = solve_harmonic(ops, 2, 500.0)[0]
    assert len(pair.f_hz) == 2 and pair.f_hz[1] / pair.f_hz[0] - 1 < 1e-3
    shares = [_kinetic_shares(ops, pair.vectors[:, k]) for k in range(2)]
    for wheel in ("wheel_right", "wheel_left"):
        assert sum(s[wheel] for s in shares) == pytest.approx(1.0, abs=0.05)
    worn = dataclasses.replace(
        EXAMPLE_WHEELSET,
        left=dataclasses.replace(EXAMPLE_WHEELSET.left, rim_depth_m=0.055),
    )
    _, worn_ops = _operators(worn)
    split = solve_harmonic(worn_ops, 2, 500.0)[0]
    owners = []
    for k in range(len(split.f_hz)):
        shares = _kinetic_shares(worn_ops, split.vectors[:, k])
        owners.append(max(("wheel_right", "wheel_left"), key=shares.get))
        assert max(shares["wheel_right"], shares["wheel_left"]) > 0.9
    assert sorted(owners) == ["wheel_left", "wheel_right"]


def test_on_its_axle_boxes_the_wheelset_keeps_only_its_spin_free():
    """Primary-suspension springs at both journals: the lateral and axial rigid modes become
    spring modes at sqrt(2 k / m) (7.7 and 15.6 Hz, the wheelset stiff against them), the spin
    about the axle stays at zero."""
    from femodal.fe.bearings import BearingSprings

    section = build_wheelset_section(EXAMPLE_WHEELSET)
    mesh = fm.mesh_section(section, MESH)
    springs = BearingSprings()
    ops = assemble_operators(
        mesh,
        section.materials,
        boundary="free",
        bearings={"journal_right": springs, "journal_left": springs},
    )
    mass = _green_mass(section)
    axial, spin = solve_harmonic(ops, 0, 30.0)
    assert list(spin.f_hz) == [0.0]
    expected = np.sqrt(2 * springs.axial_n_per_m / mass) / (2 * np.pi)
    assert axial.f_hz[0] == pytest.approx(expected, rel=0.01)
    bounce = solve_harmonic(ops, 1, 30.0)[0].f_hz[0]
    assert bounce == pytest.approx(
        np.sqrt(2 * springs.radial_n_per_m / mass) / (2 * np.pi), rel=0.01
    )


def _green_inertia(section) -> tuple[float, float, float]:
    """Mass, polar and diametral inertia (about the centre of mass) by Green's theorem on the
    outlines: int f dA as the closed integral of F dz with dF/dr = f, for f = r, r^3, r z^k."""
    m = J = Iz2 = mz = 0.0
    for region in section.regions:
        rho = section.materials[region.material].rho * 2 * np.pi
        r, z = np.vstack([region.outline, region.outline[:1]]).T
        for (r0, z0), (r1, z1) in zip(zip(r[:-1], z[:-1]), zip(r[1:], z[1:])):
            # Gauss-Legendre on each edge, exact for these polynomial integrands
            t, w = np.polynomial.legendre.leggauss(6)
            rr = 0.5 * (r0 + r1) + 0.5 * (r1 - r0) * t
            zz = 0.5 * (z0 + z1) + 0.5 * (z1 - z0) * t
            dz = 0.5 * (z1 - z0) * w
            m += rho * np.sum(rr**2 / 2 * dz)
            J += rho * np.sum(rr**4 / 4 * dz)
            mz += rho * np.sum(rr**2 / 2 * zz * dz)
            Iz2 += rho * np.sum(rr**2 / 2 * zz**2 * dz)
    m, J, mz, Iz2 = (abs(v) for v in (m, J, mz, Iz2))
    zc = mz / m if m else 0.0
    return m, J, J / 2 + Iz2 - m * zc**2


def test_the_mass_matrix_gives_the_wheelsets_inertia(wheelset):
    """Rigid rotations through the mass matrix: about the axle (n = 0, U_theta = r) the polar
    inertia, about a diameter through the centre of mass (n = 1, U_r = -U_theta = z - z_c,
    U_z = -r) the diametral one; both equal Green's theorem on the outlines to 1e-6 (Pappus)."""
    section, ops = wheelset
    r, z = ops.basis.mesh.doflocs
    ur, ut, uz = (np.asarray(d) for d in ops.component_dofs)
    mass, polar, diametral = _green_inertia(section)
    spin = np.zeros(ops.basis.N)
    spin[ut] = r
    assert spin @ (ops.mass(0) @ spin) == pytest.approx(polar, rel=1e-6)
    axial = np.zeros(ops.basis.N)
    axial[uz] = 1.0
    lever = np.zeros(ops.basis.N)
    lever[uz] = z
    z_c = float(lever @ (ops.mass(0) @ axial)) / float(axial @ (ops.mass(0) @ axial))
    tilt = np.zeros(ops.basis.N)
    tilt[ur], tilt[ut], tilt[uz] = z - z_c, -(z - z_c), -r
    assert tilt @ (ops.mass(1) @ tilt) == pytest.approx(diametral, rel=1e-6)
    assert axial @ (ops.mass(0) @ axial) == pytest.approx(mass, rel=1e-6)


def _wheel_shift(job, result) -> dict[str, float]:
    """Each n >= 2 wheel mode of a wheelset against the lone wheel clamped at its bore (same
    mesh sizes): relative frequency difference by wheelset label."""
    lone = WheelJob(
        section=fm.build_wheel_section(job.design.right),
        design=job.design.right,
        mesh=job.mesh,
        solve=fm.SolveOptions(f_max_hz=job.f_max_hz * 1.5, n_max=job.n_max),
    ).run()
    clamped = dict(zip(lone.label, lone.f_hz))
    return {
        m.label: m.f_hz / clamped[m.wheel_label] - 1
        for m in result.modes
        if m.n >= 2 and m.wheel_label in clamped and m.mac > 0.9
    }


def test_on_a_stiff_axle_the_wheel_modes_are_the_clamped_wheels(coarse_wheelset, validation):
    """The lone wheel as a limit: with the axle 1e4 times stiffer its bore is clamped, and every
    n >= 2 wheel mode is the clamped-bore wheel's within 0.05 % (the two meshes differ at the
    press fit). The real axle lowers them a little (its bore is nearly, not quite, clamped):
    reported on the validation page."""
    job, real = coarse_wheelset
    stiff_steel = dataclasses.replace(fm.STEEL, name="stiff steel", E=1e4 * fm.STEEL.E)
    axle = dataclasses.replace(job.design.axle, material=stiff_steel)
    stiff = dataclasses.replace(
        job, design=dataclasses.replace(job.design, axle=axle), journals=False
    )
    shift = _wheel_shift(stiff, stiff.solve())
    assert len(shift) >= 8 and max(abs(v) for v in shift.values()) < 5e-4, shift
    for label, value in sorted(_wheel_shift(job, real).items()):
        if label.endswith("R"):
            validation(
                "journal-body",
                f"{label[:-1]} on the real axle vs the clamped-bore wheel",
                1.0,
                1.0 + value,
                "reported",
                "femodal wheel, boundary = clamped",
            )


def test_brake_discs_add_their_mass_and_their_own_modes(coarse_wheelset):
    """Two 640 mm discs on the axle body: the section's mass by Green's theorem grows by the
    discs' (each a hub, a web and a ring: their annuli, 2 pi rho int r dA, exactly), the mass
    matrix gives it to 1e-9, and each disc's n >= 2 modes are its own, labelled (n,disc1) /
    (n,disc2) at equal frequencies."""
    job = coarse_wheelset[0]
    discs = (BrakeDisc(z_m=0.35), BrakeDisc(z_m=-0.35))
    design = dataclasses.replace(job.design, discs=discs)
    section = build_wheelset_section(design)
    assert [r.name for r in section.regions][-2:] == ["disc_1", "disc_2"]

    def annuli(d):
        r0 = job.design.axle.body_radius_m
        rings = (
            (r0, d.hub_outer_radius_m, d.hub_length_m),
            (d.hub_outer_radius_m, d.ring_inner_radius_m, d.web_thickness_m),
            (d.ring_inner_radius_m, d.ring_outer_radius_m, d.ring_width_m),
        )
        return sum(np.pi * (b**2 - a**2) * w for a, b, w in rings) * d.material.rho

    added = _green_mass(section) - _green_mass(build_wheelset_section(job.design))
    assert added == pytest.approx(sum(annuli(d) for d in discs), rel=1e-6)
    result = dataclasses.replace(job, design=design, journals=False, f_max_hz=1800.0).solve()
    mass = section_inertia(result.basis)["mass_kg"]
    assert mass == pytest.approx(_green_mass(section), rel=1e-9)
    own = {m.label: m.f_hz for m in result.modes if m.carrier.startswith("disc_")}
    assert own["(2,disc1)"] == pytest.approx(own["(2,disc2)"], rel=1e-4)
    assert {"(2,disc1)", "(2,disc2)", "(3,disc1)", "(3,disc2)"} <= set(own)


def test_a_disc_off_the_axle_or_on_another_is_refused(coarse_wheelset):
    design = coarse_wheelset[0].design
    for discs, message in (
        ((BrakeDisc(z_m=0.6),), "off the axle body"),
        ((BrakeDisc(z_m=0.1), BrakeDisc(z_m=0.15)), "overlap"),
        ((BrakeDisc(ring_inner_radius_m=0.1),), "radii must grow"),
    ):
        with pytest.raises(fm.InputError, match=message):
            build_wheelset_section(dataclasses.replace(design, discs=discs))


@pytest.mark.slow
def test_the_wheelsets_modes_converge_under_mesh_refinement(validation):
    """The example wheelset's modes below 4.8 kHz on the default mesh against a mesh 0.6 times its
    size (and 1.5 times: the error shrinks): the k-th mode of each harmonic n <= 8 within 0.5 %,
    the worst recorded. (By rank in each harmonic, not by label: near-equal wheel modes of the
    two wheels may swap their s/a names between meshes.) The press fits' re-entrant corners
    converge slowly, like a lone wheel's hub bore, so this is the mesh's honest error."""
    from femodal.wheelset.job import WheelsetJob

    runs = {}
    for factor in (1.5, 1.0, 0.6):
        modes = WheelsetJob(
            mesh=fm.MeshSpec(size_m=0.02, tread_size_m=0.008).scaled(factor),
            f_max_hz=5000.0,
            n_max=8,
            journals=False,
        ).run()
        runs[factor] = {n: np.sort([m.f_hz for m in modes if m.n == n]) for n in range(9)}
    errors, coarser = [], []
    for n in range(9):
        fine, default, coarse = (runs[k][n] for k in (0.6, 1.0, 1.5))
        keep = default[default < 4800.0]
        assert len(fine) >= len(keep) and len(coarse) >= len(keep)
        errors.append(np.abs(keep / fine[: len(keep)] - 1))
        coarser.append(np.abs(coarse[: len(keep)] / fine[: len(keep)] - 1))
    errors, coarser = np.concatenate(errors), np.concatenate(coarser)
    assert errors.max() < 5e-3, errors.max()
    assert np.median(coarser) > np.median(errors)
    validation(
        "journal-body",
        "wheelset modes < 4.8 kHz, default vs 0.6x mesh, worst",
        1.0,
        1.0 + errors.max(),
        0.005,
        "femodal wheelset on a finer mesh",
    )
