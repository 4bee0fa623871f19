"""Sections that reach the axis r = 0: the regularity conditions of each harmonic, against
exact and tabulated answers (a free-free solid shaft, a clamped solid circular plate).

Tolerances: torsion of a circular shaft is exact in 3D (a shear wave along it), so only the
elements' axial discretisation remains: 5e-5 (measured 1.5e-5 for the third mode); the
longitudinal modes are compared with the Rayleigh-Love rod (a first-order correction, 1e-3);
bending with a converged Timoshenko beam (Cowper's shear coefficient), which a solid of
L/D = 10 matches to well under 1 % in its first modes; the thin plate converges to Kirchhoff as
(h/a)^2.
"""

import numpy as np
import pytest
import scipy.sparse as sp
import scipy.sparse.linalg as sla

import femodal as fm
from femodal.fe.assemble import assemble_operators
from femodal.fe.eigen import solve_harmonic
from femodal.geometry.section import BoundaryPart, Region, Section

STEEL = fm.STEEL
R_M, L_M = 0.05, 1.0


def _rectangle(r_max: float, z_max: float, parts=()) -> Section:
    """The (r, z) rectangle from the axis, with the parts' ends on its outer side as vertices."""
    ends = sorted({float(z) for p in parts for r, z in p.points if 0 < z < z_max and r == r_max})
    outer = [[r_max, 0.0], *([r_max, z] for z in ends), [r_max, z_max]]
    outline = np.array([[0.0, 0.0], *outer, [0.0, z_max]])
    return Section(
        regions=(Region(name="body", outline=outline, material="steel"),),
        materials={"steel": STEEL},
        parts=parts,
        refine_parts=(),
    )


@pytest.fixture(scope="module")
def shaft():
    mesh = fm.mesh_section(_rectangle(R_M, L_M), fm.MeshSpec(size_m=0.02, tread_size_m=0.02))
    return assemble_operators(mesh, {"steel": STEEL}, boundary="free")


def _timoshenko_free_free(n_elements: int = 2000, k: int = 4) -> np.ndarray:
    """Bending frequencies (Hz) of the free-free Timoshenko beam of the shaft: linear elements
    with one-point shear (no locking), consistent mass with rotary inertia; converged to 1e-6."""
    A, I = np.pi * R_M**2, np.pi * R_M**4 / 4
    G = STEEL.E / (2 * (1 + STEEL.nu))
    kappa = 6 * (1 + STEEL.nu) / (7 + 6 * STEEL.nu)
    le = L_M / n_elements
    bend = STEEL.E * I / le * np.array([[0, 0, 0, 0], [0, 1, 0, -1], [0, 0, 0, 0], [0, -1, 0, 1]])
    g = np.array([-1 / le, -0.5, 1 / le, -0.5])
    ke = bend + kappa * G * A * le * np.outer(g, g)
    me = np.zeros((4, 4))
    lumped = le / 6 * np.array([[2, 1], [1, 2]])
    me[np.ix_([0, 2], [0, 2])] = STEEL.rho * A * lumped
    me[np.ix_([1, 3], [1, 3])] = STEEL.rho * I * lumped
    dofs = 2 * np.arange(n_elements)[:, None] + np.arange(4)
    rows = np.repeat(dofs, 4, axis=1).ravel()
    cols = np.tile(dofs, 4).ravel()
    N = 2 * (n_elements + 1)
    K = sp.csc_matrix((np.tile(ke.ravel(), n_elements), (rows, cols)), shape=(N, N))
    M = sp.csc_matrix((np.tile(me.ravel(), n_elements), (rows, cols)), shape=(N, N))
    vals = np.sort(sla.eigsh(K, k=k + 2, M=M, sigma=-1.0, which="LM")[0])
    return np.sqrt(np.clip(vals[2:], 0, None)) / (2 * np.pi)


def test_a_free_free_shaft_has_six_rigid_modes_and_its_mass(shaft):
    """At n = 0: axial translation and rotation about the axis; n = 1: lateral translation and
    tilt, each a pair (S and A members): six zeros. The translation modes' amplitudes give the
    mass rho pi R^2 L (modal mass 1 kg)."""
    axial, torsional = solve_harmonic(shaft, 0, 100.0)
    bending = solve_harmonic(shaft, 1, 100.0)[0]
    assert list(axial.f_hz) == [0.0] and list(torsional.f_hz) == [0.0]
    assert list(bending.f_hz) == [0.0, 0.0]
    mass = STEEL.rho * np.pi * R_M**2 * L_M
    uz = axial.vectors[shaft.component_dofs[2], 0]
    np.testing.assert_allclose(uz, uz.mean(), rtol=1e-8)
    assert 1 / uz.mean() ** 2 == pytest.approx(mass, rel=1e-10)
    # the n = 1 axis points translate: U_theta = -U_r there, U_z = 0
    ur, ut, uz1 = (bending.vectors[d[shaft.axis_nodes]] for d in shaft.component_dofs)
    np.testing.assert_array_equal(ut, -ur)
    np.testing.assert_array_equal(uz1, 0.0)


def test_shaft_torsion_is_exact_and_longitudinal_modes_follow_rayleigh_love(shaft, validation):
    k = np.arange(1, 4)
    axial, torsional = solve_harmonic(shaft, 0, 8000.0)
    G = STEEL.E / (2 * (1 + STEEL.nu))
    for i in range(3):
        validation(
            "shaft-and-plate",
            f"free shaft torsion, mode {i + 1} [Hz]",
            (i + 1) / (2 * L_M) * np.sqrt(G / STEEL.rho),
            torsional.f_hz[i + 1],
            5e-5,
            "exact: k/(2L) sqrt(G/rho)",
        )
    np.testing.assert_allclose(
        torsional.f_hz[1:4], k / (2 * L_M) * np.sqrt(G / STEEL.rho), rtol=5e-5
    )
    c, r_g = np.sqrt(STEEL.E / STEEL.rho), R_M / np.sqrt(2)
    love = k * c / (2 * L_M) * (1 - 0.5 * (STEEL.nu * k * np.pi * r_g / L_M) ** 2)
    np.testing.assert_allclose(axial.f_hz[1:4], love, rtol=1e-3)


def test_shaft_bending_is_the_timoshenko_beam(shaft, validation):
    """At n = 1 (the tied axis condition): the first four bending modes within 0.5 % of the
    Timoshenko beam (measured 0.05, 0.15, 0.29, 0.44 %: the 3D solid is not a beam)."""
    bending = solve_harmonic(shaft, 1, 4000.0)[0]
    beam = _timoshenko_free_free()
    for i, (f, ref) in enumerate(zip(bending.f_hz[2:6], beam)):
        validation(
            "shaft-and-plate",
            f"free shaft bending (n = 1), mode {i + 1} [Hz]",
            ref,
            f,
            5e-3,
            "Timoshenko beam, Cowper's kappa",
        )
    np.testing.assert_allclose(bending.f_hz[2:6], beam, rtol=5e-3)


def test_a_harmonic_above_one_holds_the_axis_and_has_no_low_modes(shaft):
    assert solve_harmonic(shaft, 2, 8000.0)[0].f_hz.size == 0  # section modes lie far above
    T = shaft.constraint(2)
    held = np.concatenate([d[shaft.axis_nodes] for d in shaft.component_dofs])
    assert T[held].nnz == 0 and T.shape[1] == shaft.basis.N - held.size


# Leissa (NASA SP-160), clamped circular plate: lambda^2 = omega a^2 sqrt(rho h / D)
CLAMPED_LAMBDA2 = {0: 10.2158, 1: 21.2604, 2: 34.8770}


def _plate_errors(h_over_a: float, a: float = 0.5) -> dict[int, float]:
    h = h_over_a * a
    section = _rectangle(
        a, h, parts=(BoundaryPart(name="edge", points=np.array([[a, 0], [a, h]])),)
    )
    mesh = fm.mesh_section(section, fm.MeshSpec(size_m=h / 2, tread_size_m=h / 2))
    ops = assemble_operators(mesh, {"steel": STEEL}, boundary="clamped", clamped_part="edge")
    D = STEEL.E * h**3 / (12 * (1 - STEEL.nu**2))
    errors = {}
    for n, lam2 in CLAMPED_LAMBDA2.items():
        f = solve_harmonic(ops, n, 1e4)[0].f_hz[0]
        errors[n] = f / (lam2 / (2 * np.pi * a**2) * np.sqrt(D / (STEEL.rho * h))) - 1
    return errors


def _converges_to_kirchhoff(validation, edge, lambda2, coarse, fine, source) -> None:
    """The solid plate's errors at h/a = 0.04 (coarse) and 0.02 (fine) are negative, shrink, and
    extrapolate (Richardson, as (h/a)^2) to Kirchhoff's lambda^2 within 0.1 %; recorded."""
    for n, lam2 in lambda2.items():
        extrapolated = fine[n] + (fine[n] - coarse[n]) / 3
        validation(
            "shaft-and-plate",
            f"{edge} solid plate, n = {n}, lambda^2 (Richardson, h/a -> 0)",
            lam2,
            lam2 * (1 + extrapolated),
            2e-3,
            source,
        )
        assert -3e-3 < fine[n] < 0 and coarse[n] < fine[n]
        assert abs(extrapolated) < 1e-3


def test_a_thin_clamped_plate_converges_to_kirchhoff(validation):
    """Each of n = 0, 1 and 2 tests one branch of the axis condition. The solid plate is stiffer in
    no way and softer by shear and rotary inertia, of order (h/a)^2: halving h/a cuts the error
    about four times, and the Richardson extrapolation is Kirchhoff within 0.1 %."""
    coarse, fine = _plate_errors(0.04), _plate_errors(0.02)
    _converges_to_kirchhoff(
        validation, "clamped", CLAMPED_LAMBDA2, coarse, fine, "Leissa, NASA SP-160 (Kirchhoff)"
    )
    for n in CLAMPED_LAMBDA2:
        assert coarse[n] / fine[n] > 3


def _free_plate_lambda2(n: int, nu: float) -> float:
    """Kirchhoff's free circular plate: the first root x > 0 of the edge conditions M_r = 0 and
    V_r = 0 for w = (A J_n(x r/a) + C I_n(x r/a)) cos n theta (Leissa, NASA SP-160, eq. 2.17),
    as lambda^2 = x^2; n = 0 and 1 skip their rigid-body root at 0."""
    from scipy.optimize import brentq
    from scipy.special import iv, ivp, jv, jvp

    def det(x):
        J, Jp, Jpp = jv(n, x), jvp(n, x, 1), jvp(n, x, 2)
        I, Ip, Ipp = iv(n, x), ivp(n, x, 1), ivp(n, x, 2)
        mJ, mI = x * x * Jpp + nu * (x * Jp - n * n * J), x * x * Ipp + nu * (x * Ip - n * n * I)
        vJ = -(x**3) * Jp - (1 - nu) * n * n * (x * Jp - J)
        vI = x**3 * Ip - (1 - nu) * n * n * (x * Ip - I)
        return mJ * vI - mI * vJ

    xs = np.linspace(0.5, 8.0, 3000)
    d = det(xs)
    k = int(np.flatnonzero(np.sign(d[:-1]) != np.sign(d[1:]))[0])
    return brentq(det, xs[k], xs[k + 1]) ** 2


def _free_plate_errors(h_over_a: float, a: float = 0.5) -> dict[int, float]:
    h = h_over_a * a
    mesh = fm.mesh_section(_rectangle(a, h), fm.MeshSpec(size_m=h / 2, tread_size_m=h / 2))
    ops = assemble_operators(mesh, {"steel": STEEL}, boundary="free")
    D = STEEL.E * h**3 / (12 * (1 - STEEL.nu**2))
    errors = {}
    for n in (0, 1, 2):
        f = solve_harmonic(ops, n, 2e3)[0].f_hz
        lowest = f[f > 0][0]  # the first bending mode: in-plane ones lie far higher
        exact = _free_plate_lambda2(n, STEEL.nu) / (2 * np.pi * a**2) * np.sqrt(D / (STEEL.rho * h))
        errors[n] = lowest / exact - 1
    return errors


def test_a_thin_free_plate_converges_to_kirchhoff(validation):
    """The free edge, whose Kirchhoff answer (9.0031, 20.475, 5.3583 for n = 0, 1, 2 at nu = 0.3)
    the test solves from the Bessel-function edge conditions: the same (h/a)^2 convergence from
    below, Richardson within 0.1 %."""
    assert _free_plate_lambda2(2, 0.3) == pytest.approx(5.3583, abs=1e-4)
    coarse, fine = _free_plate_errors(0.04), _free_plate_errors(0.02)
    _converges_to_kirchhoff(
        validation,
        "free",
        {n: _free_plate_lambda2(n, STEEL.nu) for n in (0, 1, 2)},
        coarse,
        fine,
        "Kirchhoff's free-edge conditions (Leissa, NASA SP-160, eq. 2.17), solved",
    )


def test_a_shaft_on_axle_box_springs_bounces_pitches_and_still_spins_freely():
    """Soft springs under a stiff shaft (the springs' modes far below its first bending mode at
    449 Hz): lateral bounce sqrt(2 k_r / m), pitch sqrt(2 k_r b^2 / I) with b the journal
    centres' half-distance, axial sqrt(2 k_a / m), tilt springs add 2 k_t to the pitch; the
    spin about the axis stays a rigid mode. Within 0.5 % (the shaft's own flexibility)."""
    from femodal.fe.bearings import BearingSprings

    journal = 0.1
    parts = tuple(
        BoundaryPart(name=name, points=np.array([[R_M, z0], [R_M, z0 + journal]]))
        for name, z0 in (("journal_left", 0.0), ("journal_right", L_M - journal))
    )
    mesh = fm.mesh_section(_rectangle(R_M, L_M, parts), fm.MeshSpec(size_m=0.02, tread_size_m=0.02))
    springs = BearingSprings(radial_n_per_m=1e6, axial_n_per_m=2e6, tilting_nm_per_rad=3e3)
    ops = assemble_operators(
        mesh, {"steel": STEEL}, boundary="free", bearings={p.name: springs for p in parts}
    )
    m = STEEL.rho * np.pi * R_M**2 * L_M
    inertia = m * (L_M**2 / 12 + R_M**2 / 4)
    b = L_M / 2 - journal / 2
    axial, spin = solve_harmonic(ops, 0, 200.0)
    assert spin.f_hz[0] == 0.0
    two_pi = 2 * np.pi
    assert axial.f_hz[0] == pytest.approx(np.sqrt(2 * springs.axial_n_per_m / m) / two_pi, rel=5e-3)
    bounce, pitch = solve_harmonic(ops, 1, 200.0)[0].f_hz[:2]
    assert bounce == pytest.approx(np.sqrt(2 * springs.radial_n_per_m / m) / two_pi, rel=5e-3)
    k_pitch = 2 * springs.radial_n_per_m * b**2 + 2 * springs.tilting_nm_per_rad
    assert pitch == pytest.approx(np.sqrt(k_pitch / inertia) / two_pi, rel=5e-3)
