"""Free waves of the rail waveguide (femodal.rail.waves, .operators): cut-ons, beam limits, group
velocity, reciprocity, residue sums."""

import numpy as np
import pytest
import scipy.linalg as la
import scipy.sparse.linalg as sla
from reference_helpers import COARSE_RAIL_MESH as COARSE
from reference_helpers import RAIL_PAD as PAD
from reference_helpers import dense_waves
from scipy.integrate import quad_vec

from femodal.fe.mesh import MeshSpec
from femodal.rail import (
    POINT_FORCE_KAPPAS,
    RAIL_STEEL,
    RailSpec,
    WaveSet,
    all_waves,
    build_rail_model,
    free_waves,
    label_shapes,
    physical_receptance,
    point_receptance,
    reduce_waveguide,
    section_cut_ons,
    unit_loads,
)
from femodal.rail.track import Beam, lateral_torsional_wavenumbers, timoshenko_wavenumbers


def test_vertical_cut_on_is_rail_mass_on_pad_stiffness(on_pads):
    f, shapes = section_cut_ons(on_pads.operators, 6000.0)
    labels = label_shapes(
        on_pads.operators, shapes.astype(complex), on_pads.rail_nodes, on_pads.outline
    )
    vertical = f[labels.index("vertical bending")]
    expected = np.sqrt(100e6 / 0.6 / on_pads.properties.mass_per_length_kg_m) / (2 * np.pi)
    assert vertical == pytest.approx(expected, rel=0.03)


def test_web_bending_and_foot_flapping_cut_ons(on_pads, validation):
    """docs/theory/rail-waveguide.md#formulation (Ding 2018): web bending near 1.36 and 3.91 kHz,
    foot flapping near 5.4 kHz."""
    f, shapes = section_cut_ons(on_pads.operators, 6000.0)
    labels = label_shapes(
        on_pads.operators, shapes.astype(complex), on_pads.rail_nodes, on_pads.outline
    )
    web = [fi for fi, l in zip(f, labels) if l == "web bending"]
    foot = [fi for fi, l in zip(f, labels) if l == "foot flapping"]
    for name, ref, got, band in (
        ("web bending 1", 1360.0, web[0], "1.3-1.5 kHz"),
        ("web bending 2", 3910.0, web[1], "3.7-4.2 kHz"),
        ("foot flapping", 5400.0, foot[0], "4.8-5.6 kHz"),
    ):
        validation(
            "rail-waveguide", f"{name} cut-on [Hz]", ref, got, band, "Ding (2018), UIC60 on pads"
        )
    assert 1300 < web[0] < 1500 and 3700 < web[1] < 4200
    assert 4800 < foot[0] < 5600


def test_shear_rotation_cut_on_is_timoshenkos_second_spectrum(on_pads):
    """The section mode rotating about the lateral axis (kappa = 0) is the cut-on of the Timoshenko
    beam's second spectrum, sqrt(k G A / (rho I)) / 2 pi: within 3 % for the shear coefficient 0.4
    the beam checks use (5057 Hz against 5136 Hz; the SAFE value means k = 0.388)."""
    f, shapes = section_cut_ons(on_pads.operators, 6000.0)
    labels = label_shapes(
        on_pads.operators, shapes.astype(complex), on_pads.rail_nodes, on_pads.outline
    )
    p = on_pads.properties
    G = RAIL_STEEL.E / (2 * (1 + RAIL_STEEL.nu))
    second = np.sqrt(0.4 * G * p.area_m2 / (RAIL_STEEL.rho * p.I_yy_m4)) / (2 * np.pi)
    assert labels.count("vertical shear-rotation") == 1
    assert f[labels.index("vertical shear-rotation")] == pytest.approx(second, rel=0.03)


def test_cut_ons_converge_under_mesh_refinement():
    """The two web-bending cut-ons (about 1.36 and 3.9 kHz, deforming sections) converge at a rate
    between the clamped-free corner's h^1.09 (where the pad's fixed base meets its free sides) and
    the smooth P2 rate h^4: fitted over h = 30, 15, 7.5 mm it must lie in (1.0, 4.5) (observed 2.7).
    The rigid-section cut-ons below 300 Hz follow the pad calibration, which is done on each mesh,
    and
    are not monotone in h; every cut-on moves less than 1 % on the last refinement."""
    sizes = (0.03, 0.015, 0.0075)
    runs = []
    for size in sizes:
        model = build_rail_model(RailSpec(pad=PAD), MeshSpec(size_m=size, tread_size_m=size))
        runs.append(section_cut_ons(model.operators, 4500.0)[0][:6])
    d = np.abs(np.diff(np.array(runs)[:, 4:], axis=0))
    rates = np.polyfit(np.log(sizes[:-1]), np.log(d), 1)[0]
    assert np.all((rates > 1.0) & (rates < 4.5)), rates
    assert np.abs(runs[2] / runs[1] - 1).max() < 0.01


def _safe_kappa(model, f_hz, label):
    ws = free_waves(model.operators, f_hz, 12)
    labels = label_shapes(model.operators, ws.shapes, model.rail_nodes, model.outline)
    return [
        k.real for k, l in zip(ws.kappa, labels) if l == label and abs(k.imag) < 0.05 * abs(k.real)
    ]


@pytest.mark.parametrize("f_hz", [100.0, 300.0, 500.0])
def test_free_rail_vertical_bending_matches_timoshenko(free_rail, f_hz):
    """SAFE and a Timoshenko beam with the meshed properties agree within 2 %."""
    p = free_rail.properties
    beam = Beam(
        E=RAIL_STEEL.E,
        nu=RAIL_STEEL.nu,
        rho=RAIL_STEEL.rho,
        area_m2=p.area_m2,
        I_m4=p.I_yy_m4,
        shear_coefficient=0.4,
        loss_factor=0.0,
    )
    k_beam = timoshenko_wavenumbers(beam, None, f_hz)[0][0].real
    assert min(
        _safe_kappa(free_rail, f_hz, "vertical bending"), key=lambda k: abs(k - k_beam)
    ) == pytest.approx(k_beam, rel=0.02)


def _coupled(model, f_hz):
    p = model.properties
    return lateral_torsional_wavenumbers(
        E=RAIL_STEEL.E,
        nu=RAIL_STEEL.nu,
        rho=RAIL_STEEL.rho,
        area_m2=p.area_m2,
        I_lateral_m4=p.I_zz_m4,
        torsion_constant_m4=p.torsion_constant_m4,
        warping_constant_m6=p.warping_constant_m6,
        polar_centroid_m4=p.polar_m4,
        shear_centre_offset_m=p.shear_centre_m[1] - p.centroid_m[1],
        f_hz=f_hz,
    )[0]


@pytest.mark.parametrize("f_hz", [100.0, 300.0, 500.0])
def test_free_rail_lateral_bending_matches_the_coupled_beam(free_rail, f_hz):
    """Lateral bending of the mono-symmetric rail couples with torsion through the shear-centre
    offset: SAFE agrees with a Timoshenko-Vlasov coupled beam (meshed A, I_zz, J, Gamma, shear
    centre) within 2 % below 500 Hz (a bare lateral beam is 3 % off by 300 Hz)."""
    k_beam = _coupled(free_rail, f_hz)[1]
    assert min(
        _safe_kappa(free_rail, f_hz, "lateral bending"), key=lambda k: abs(k - k_beam)
    ) == pytest.approx(k_beam, rel=0.02)


@pytest.mark.parametrize("f_hz", [50.0, 100.0, 200.0])
def test_free_rail_torsional_wave_speed(free_rail, f_hz):
    """The torsion wave's speed w / kappa equals the coupled beam's within 2 % up to 200 Hz; above,
    the web's distortion (which a beam lacks) softens the section: 1.9 % at 300 Hz, 3.4 % at 500
    Hz."""
    k_beam = _coupled(free_rail, f_hz)[0]
    k_safe = min(_safe_kappa(free_rail, f_hz, "torsion"), key=lambda k: abs(k - k_beam))
    assert 2 * np.pi * f_hz / k_safe == pytest.approx(2 * np.pi * f_hz / k_beam, rel=0.02)


def test_free_rail_longitudinal_wave_speed(free_rail):
    f_hz = 200.0
    ws = free_waves(free_rail.operators, f_hz, 12)
    labels = label_shapes(free_rail.operators, ws.shapes, free_rail.rail_nodes, free_rail.outline)
    k = [k.real for k, l in zip(ws.kappa, labels) if l == "longitudinal"][0]
    c_rod = np.sqrt(RAIL_STEEL.E / RAIL_STEEL.rho)
    assert 2 * np.pi * f_hz / k == pytest.approx(c_rod, rel=0.01)


def test_undamped_rail_picks_positive_group_velocity_waves():
    """Without losses kappa is real and Im kappa < 0 cannot choose the positive-going wave: the sign
    of the group velocity does. The undamped transfer receptance is the lightly damped one's
    limit."""
    loads = None
    results = []
    for eta in (0.0, 1e-6):
        model = build_rail_model(RailSpec(pad=None, loss_factor=eta), COARSE)
        ops = model.operators
        loads = [ops.dof(int(model.point_nodes[0]), c) for c in range(3)]
        waves = free_waves(ops, 1200.0, 12)
        if eta == 0.0:
            # real roots present
            assert np.sum(np.abs(waves.kappa.imag) < 1e-9 * np.abs(waves.kappa)) >= 4
        results.append(point_receptance(ops, waves, loads, 0.5))
    np.testing.assert_allclose(results[0], results[1], atol=1e-3 * np.abs(results[1]).max())


def test_transfer_receptance_is_reciprocal(on_pads):
    ops = on_pads.operators
    ws = free_waves(ops, 1200.0, 24)
    node = int(on_pads.point_nodes[1])
    loads = unit_loads(ops, [ops.dof(node, c) for c in range(3)])
    ahead, behind = (
        physical_receptance(ops, ws, loads, 0.5),
        physical_receptance(ops, ws, loads, -0.5),
    )
    np.testing.assert_allclose(ahead, behind.T, atol=1e-12 * np.abs(ahead).max())
    point = physical_receptance(ops, ws, loads, 0.0)
    np.testing.assert_allclose(point, point.T, atol=1e-12 * np.abs(point).max())


@pytest.mark.slow  # dense reference solution: run by .ci/run's second step and `pytest -m slow`
def test_residue_sum_of_all_waves_equals_the_fourier_integral():
    """The wave superposition (docs/theory/rail-waveguide.md#formulation) against the 2.5D Fourier
    integral: all waves of
    the full model (dense) within 5 % (0.5 % found), and all waves of a reduced model with the
    denser near-field set a nodal force needs within 1 %."""
    model = build_rail_model(RailSpec(pad=PAD), COARSE)
    ops = model.operators
    n = ops.n_dofs
    dofs = [ops.dof(int(model.point_nodes[1]), c) for c in (1, 2)]
    f_hz = 1500.0
    w = 2 * np.pi * f_hz
    waves = dense_waves(ops, f_hz)
    k = waves.kappa
    residues = -1j * waves.shapes[dofs] @ waves.shapes[dofs].T
    E = np.zeros((n, 2))
    E[dofs, [0, 1]] = 1.0
    g = lambda q: sla.spsolve((ops.K0 - w**2 * ops.M + q * ops.K1 + q * q * ops.K2).tocsc(), E)[
        dofs
    ].ravel()
    poles = sorted({abs(q.real) for q in k if abs(q.imag) < 0.3 * abs(q.real)})
    edge = 1.5 * max(poles) + 5
    total = (
        quad_vec(
            g, -edge, edge, points=sorted(poles + [-p for p in poles]), epsrel=1e-6, limit=4000
        )[0]
        + quad_vec(g, edge, np.inf, epsrel=1e-6)[0]
        + quad_vec(g, -np.inf, -edge, epsrel=1e-6)[0]
    )
    fourier = (total / (2 * np.pi)).reshape(2, 2)
    np.testing.assert_allclose(residues, fourier, rtol=0.05)
    loads = [ops.dof(int(node), c) for node in model.point_nodes for c in range(3)]
    reduced = point_receptance(
        ops,
        all_waves(reduce_waveguide(ops, loads, (1000.0, 2000.0), kappas=POINT_FORCE_KAPPAS), f_hz),
        dofs,
    )
    np.testing.assert_allclose(reduced, fourier, rtol=0.01)
    truncated = point_receptance(ops, free_waves(ops, f_hz, 12), dofs)
    # why the near field is needed
    assert np.abs(truncated - fourier).max() > 0.2 * np.abs(fourier).max()


@pytest.mark.slow  # dense reference solution: run by .ci/run's second step and `pytest -m slow`
def test_kappa_squared_pencil_has_the_companion_waves():
    """K0, K2, M do not couple axial and in-plane unknowns, K1 only couples them: the quadratic
    problem is linear in kappa^2 at the model's own size. Its waves equal the 2n companion
    linearisation's, and so does the residue sum of all of them."""
    model = build_rail_model(RailSpec(pad=PAD), COARSE)
    ops = model.operators
    a = ops.axial_mask
    for A in (ops.K0, ops.K2, ops.M):
        assert abs(A.tocsr()[a][:, ~a]).max() == 0
    assert abs(ops.K1.tocsr()[a][:, a]).max() == 0 and abs(ops.K1.tocsr()[~a][:, ~a]).max() == 0
    n, f_hz = ops.n_dofs, 2000.0
    w = 2 * np.pi * f_hz
    A0, K1, K2 = (ops.K0 - w**2 * ops.M).toarray(), ops.K1.toarray(), ops.K2.toarray()
    Z, I = np.zeros((n, n)), np.eye(n)
    kappa, V = la.eig(np.block([[Z, I], [-la.solve(K2, A0), -la.solve(K2, K1)]]))
    plus = kappa.imag < 0
    k, U = kappa[plus], V[:n, plus]
    U = U / np.sqrt(np.einsum("ij,ij->j", U, K1 @ U + 2 * k * (K2 @ U)))
    pencil = dense_waves(ops, f_hz)
    assert len(pencil.kappa) == len(k) == n
    for q in k[np.abs(k) < 200]:
        assert np.min(np.abs(pencil.kappa - q)) < 1e-7 * abs(q)
    dofs = [ops.dof(int(model.point_nodes[1]), c) for c in range(3)]
    companion = WaveSet(f_hz=f_hz, kappa=k, shapes=U)
    for x in (0.0, 0.3):
        np.testing.assert_allclose(
            point_receptance(ops, pencil, dofs, x),
            point_receptance(ops, companion, dofs, x),
            rtol=1e-6,
        )
    sparse = free_waves(ops, f_hz, 12)
    assert all(np.min(np.abs(pencil.kappa - q)) < 1e-7 * abs(q) for q in sparse.kappa)


def test_safe_and_timoshenko_agree_between_300_hz_and_1500_hz():
    """Vertical point mobility at the head centre within 2 dB of the Timoshenko beam on the same
    pad (one layer) and on the two-layer track of docs/theory/track.md#beam-models (sleepers
    decouple above ~300 Hz)."""
    from femodal.rail import all_waves, patch_loads, reduce_waveguide
    from femodal.rail.track import (
        DING_VERTICAL_SUPPORT,
        Support,
        point_mobility,
        timoshenko_receptance,
    )

    spec = RailSpec(pad=PAD)
    model = build_rail_model(spec, MeshSpec(size_m=0.02, tread_size_m=0.005, tread_band_m=0.02))
    ops = model.operators
    loads = patch_loads(ops, model.section_mesh, 0.0, spec.load_half_width_m)
    reduced = reduce_waveguide(ops, loads, (500.0, 1200.0))
    p = model.properties
    beam = Beam(
        E=RAIL_STEEL.E,
        nu=RAIL_STEEL.nu,
        rho=RAIL_STEEL.rho,
        area_m2=p.area_m2,
        I_m4=p.I_yy_m4,
        shear_coefficient=0.4,
        loss_factor=spec.loss_factor,
    )
    one_layer = Support(pad_n_per_m2=PAD.stiffness_per_length, pad_loss_factor=PAD.loss_factor)
    for f in (300.0, 500.0, 800.0, 1200.0, 1500.0):
        safe = 2j * np.pi * f * physical_receptance(ops, all_waves(reduced, f), loads)[2, 2]
        for support in (one_layer, DING_VERTICAL_SUPPORT):
            beam_y = point_mobility(timoshenko_receptance(beam, support, f)[0], f)[0]
            assert abs(20 * np.log10(abs(safe) / abs(beam_y))) < 2.0, f
