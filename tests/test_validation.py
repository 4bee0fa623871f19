"""The wheel solver (femodal.basis.solve) against published numbers: the clamped annular plate
(exact
Bessel frequency equation, Blevins, Leissa), NAFEMS FV41, and convergence under mesh refinement."""

import numpy as np
import pytest

import femodal as fm
from femodal.geometry.section import rectangle_section
from femodal.materials import Material

PLATE = Material(name="plate", E=2.1e11, nu=0.3, rho=7850.0)
# docs/validation.md#annular-plate: lambda^2 = omega a^2 sqrt(rho h / D), clamped inside, free
# outside
LAMBDA2 = {
    0.1: {0: (4.237, 3.478, 5.623, 12.45), 1: (25.26, 27.67, 36.94, 53.20)},
    0.5: {0: (13.02, 13.29, 14.70, 18.56), 1: (85.03, 86.71, 91.74, 100.2)},
}
A_M, H_M = 1.0, 0.01  # h/a = 0.01: shear and rotary inertia move the modes by well under 1 %


def plate_parameters(b_over_a: float, size_m: float) -> dict[tuple[int, int], float]:
    section = rectangle_section(b_over_a * A_M, A_M, -H_M / 2, H_M / 2, PLATE)
    mesh = fm.mesh_section(section, fm.MeshSpec(size_m=size_m, tread_size_m=size_m))
    D = PLATE.E * H_M**3 / (12 * (1 - PLATE.nu**2))
    scale = A_M**2 * np.sqrt(PLATE.rho * H_M / D)
    basis = fm.solve_modal_basis(section, mesh, f_max_hz=110 / scale / (2 * np.pi), n_max=3)
    out = {}
    for i in range(basis.n_modes):
        if basis.family[i] == "axial" and (basis.n[i], basis.m[i]) not in out:
            out[(int(basis.n[i]), int(basis.m[i]))] = 2 * np.pi * basis.f_hz[i] * scale
    return out


@pytest.mark.parametrize("b_over_a", [0.1, 0.5])
def test_annular_plate_frequency_parameters(b_over_a, validation):
    """Within 1.5 % (the issue's tolerance; Kirchhoff vs 3D elasticity differs by < 0.5 % here)."""
    found = plate_parameters(b_over_a, size_m=0.01)
    for m in (0, 1):
        for n in range(4):
            validation(
                "annular-plate",
                f"b/a = {b_over_a}, lambda^2 of ({n},{m})",
                LAMBDA2[b_over_a][m][n],
                found[(n, m)],
                0.015,
                "Leissa (1969), Blevins (1979): clamped-free annular plate",
            )
            assert found[(n, m)] == pytest.approx(LAMBDA2[b_over_a][m][n], rel=0.015), (n, m)


def observed_rate(sizes, values) -> np.ndarray:
    """Convergence rate p of values(h) ~ v + C h^p from successive differences (one refinement
    ratio): the least-squares slope of log |v(h_i) - v(h_i+1)| against log h_i, per column."""
    d = np.abs(np.diff(np.asarray(values, dtype=float), axis=0))
    h = np.log(np.asarray(sizes[:-1], dtype=float))
    return np.polyfit(h, np.log(d), 1)[0]


def test_annular_plate_mesh_convergence():
    """The clamped edge meets the free faces at right angles: the field there is singular like
    r^lambda with Williams' clamped-free exponent lambda = 0.5445 (nu = 0.3), so eigenvalues
    converge
    like h^(2 lambda) = h^1.09 asymptotically and not like the h^4 of smooth P2 problems. On the two
    finest refinements the observed rate must lie in (1.0, 1.7), the finest within 0.5 % of the
    table."""
    sizes = (0.02, 0.01, 0.005)
    runs = [plate_parameters(0.5, s) for s in sizes]
    keys = [(n, m) for n in range(4) for m in (0, 1)]
    rates = observed_rate(sizes, [[r[k] for k in keys] for r in runs])
    assert np.all((rates > 1.0) & (rates < 1.7)), rates
    assert max(abs(runs[-1][k] / LAMBDA2[0.5][k[1]][k[0]] - 1) for k in keys) < 0.005


def test_smooth_problem_converges_at_the_p2_rate():
    """FV41's section has only free corners (no singularity): the five n = 0 frequencies converge
    like h^4 (eigenvalue error of quadratic elements is the square of the energy-norm error h^2);
    observed over h = 0.4, 0.2, 0.1, 0.05 m the fitted rate must lie in (3.5, 5.0)."""
    sizes = (0.4, 0.2, 0.1, 0.05)
    runs = []
    for s in sizes:
        section = rectangle_section(1.8, 2.2, -5.0, 5.0, FV41)
        basis = fm.solve_modal_basis(
            section,
            fm.mesh_section(section, fm.MeshSpec(size_m=s, tread_size_m=s)),
            f_max_hz=450.0,
            n_max=0,
            boundary="free",
        )
        runs.append(
            [
                basis.f_hz[i]
                for i in range(basis.n_modes)
                if basis.f_hz[i] > 0 and basis.family[i] != "circumferential"
            ][:5]
        )
    rates = observed_rate(sizes, runs)
    assert np.all((rates > 3.5) & (rates < 5.0)), rates


FV41 = Material(name="fv41", E=2e11, nu=0.3, rho=8000.0)
FV41_HZ = (243.53, 377.41, 394.11, 397.72, 405.28)


def test_nafems_fv41_free_thick_cylinder(validation):
    """N = 0 axial-radial modes within 0.5 % (commercial quadratic elements: 0.3 %)."""
    section = rectangle_section(1.8, 2.2, -5.0, 5.0, FV41)
    mesh = fm.mesh_section(section, fm.MeshSpec(size_m=0.2, tread_size_m=0.2))
    basis = fm.solve_modal_basis(section, mesh, f_max_hz=450.0, n_max=0, boundary="free")
    rigid = [i for i in range(basis.n_modes) if basis.f_hz[i] == 0.0]
    assert len(rigid) == 2  # axial translation and rotation about the axis
    axial_radial = [
        basis.f_hz[i]
        for i in range(basis.n_modes)
        if basis.f_hz[i] > 0 and basis.family[i] != "circumferential"
    ]
    for k, (ref, got) in enumerate(zip(FV41_HZ, axial_radial[:5])):
        validation(
            "nafems-fv41",
            f"axial-radial mode {k + 1} [Hz]",
            ref,
            got,
            0.005,
            "NAFEMS FV41 (free thick hollow cylinder)",
        )
    np.testing.assert_allclose(axial_radial[:5], FV41_HZ, rtol=0.005)
    torsional = [
        basis.f_hz[i] for i in range(basis.n_modes) if basis.family[i] == "circumferential"
    ]
    # torsional family: c_s / (2 L) and c_s / L with c_s = sqrt(G / rho), the 155 / 310 Hz of
    # docs/validation.md#nafems-fv41
    c_s = np.sqrt(FV41.E / (2 * (1 + FV41.nu)) / FV41.rho)
    np.testing.assert_allclose(torsional[:2], [c_s / 20.0, c_s / 10.0], rtol=1e-3)


def test_example_wheel_mesh_convergence(example_section, example_basis):
    """The first four modes of every n <= 6 converge, from the mesh twice as coarse to the default
    to half its size, at a rate between the clamped-free corner's h^1.09 (hub bore ends) and the
    smooth P2 rate h^4: each observed rate in (1.0, 4.5), their median above 1.5 (observed 1.4-2.4,
    median 1.9); and the default mesh is converged to 0.3 %."""
    coarse = fm.solve_modal_basis(
        example_section,
        fm.mesh_section(example_section, fm.MeshSpec().scaled(2.0)),
        f_max_hz=5000.0,
        n_max=6,
    )
    fine = fm.solve_modal_basis(
        example_section,
        fm.mesh_section(example_section, fm.MeshSpec().scaled(0.5)),
        f_max_hz=5000.0,
        n_max=6,
    )

    def matched(a, b):
        out = []
        for n in range(7):
            fa, fb = a.f_hz[a.n == n], b.f_hz[b.n == n]
            k = min(len(fa), len(fb))
            out.append(np.abs(fa[:k] / fb[:k] - 1))
        return np.concatenate(out)

    default = fm.solve_modal_basis(
        example_section, fm.mesh_section(example_section, fm.MeshSpec()), f_max_hz=5000.0, n_max=6
    )
    runs = [
        np.concatenate([b.f_hz[b.n == n][:4] for n in range(7)]) for b in (coarse, default, fine)
    ]
    rates = observed_rate((2.0, 1.0, 0.5), runs)
    assert np.all((rates > 1.0) & (rates < 4.5)) and np.median(rates) > 1.5, rates
    assert matched(default, fine).max() < 0.003
