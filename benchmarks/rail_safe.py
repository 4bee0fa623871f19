"""Benchmark: the 60E1-on-pads rail example (issue target: under 15 s).

400 frequencies from 10 Hz to 6 kHz: dispersion, tracked branches and point and cross mobility at
two points (``solve_rail``: one reduced model, one small dense eigen solution per frequency).

Baselines, in the same run, timed on every 10th frequency and scaled to 400: the full model's
shift-invert Arnoldi at every frequency on the kappa^2 form (n unknowns), and on
docs/theory/rail-waveguide.md#formulation's companion linearisation (2n unknowns, what femodal did
before), both for the
dispersion alone (the full model gives the mobilities, near field included, only from a dense
eigen solution: about 75 s a frequency). Accuracy:
the job's least-decaying waves against that full-model solution, and the largest backward error
of the job's tracked waves in the full model. ``--dense`` also compares the point and cross
mobilities with all waves of the full model (one dense eigen solution, about 75 s) at 5.5 kHz.

    python3 benchmarks/rail_safe.py [--dense]
"""

from __future__ import annotations

import argparse
import resource
import time

import numpy as np

from femodal.rail import (
    WaveSet,
    example_rail_job,
    free_waves,
    patch_loads,
    physical_receptance,
    waves_from_pencil,
)


def companion_waves(ops, f_hz: float, n_waves: int) -> np.ndarray:
    """The 2n companion linearisation z = (U, kappa U) with shift-invert Arnoldi: wavenumbers of the
    ``n_waves`` least-decaying of its smallest-|kappa| positive-going waves."""
    import scipy.sparse.linalg as sla

    lu = sla.splu((ops.K0 - (2 * np.pi * f_hz) ** 2 * ops.M).tocsc())
    n = ops.n_dofs
    matvec = lambda z: np.concatenate([-lu.solve(ops.K1 @ z[:n] + ops.K2 @ z[n:]), z[:n]])
    op = sla.LinearOperator((2 * n, 2 * n), matvec=matvec, dtype=complex)
    nu = sla.eigs(
        op,
        k=2 * n_waves + 8,
        which="LM",
        v0=np.ones(2 * n, dtype=complex),
        tol=1e-10,
        return_eigenvectors=False,
    )
    kappa = 1.0 / nu
    kappa = kappa[kappa.imag < 0]
    return kappa[np.argsort(np.abs(kappa.imag) + 1e-9 * np.abs(kappa))][:n_waves]


def dense_mobility_error(result, f_hz: float) -> float:
    """Largest mobility difference (relative to the largest entry) against all full-model waves."""
    import scipy.linalg as la

    model, job = result.model, example_rail_job()
    ops = model.operators
    i = int(np.argmin(abs(result.f_hz - f_hz)))
    A, B = ops.pencil(2 * np.pi * result.f_hz[i])
    lam, W = la.eig(-la.solve(B.toarray(), A.toarray()))
    kappa, shapes = waves_from_pencil(lam, W, ops.axial_mask, ops.K1, ops.K2, ops.M)
    waves = WaveSet(f_hz=result.f_hz[i], kappa=kappa, shapes=shapes)
    worst = 0.0
    for p, (y, _) in enumerate(model.points_m):
        L = patch_loads(ops, model.section_mesh, y, job.spec.load_half_width_m)
        exact = 2j * np.pi * result.f_hz[i] * physical_receptance(ops, waves, L)
        worst = max(worst, np.abs(result.mobility[p, i] - exact).max() / np.abs(exact).max())
    return worst


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--dense",
        action="store_true",
        help="also check the mobilities against all full-model waves",
    )
    args = parser.parse_args()
    job = example_rail_job()
    t0 = time.perf_counter()
    result = job.run()
    seconds = time.perf_counter() - t0
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    ops = result.model.operators

    subset = np.arange(0, len(result.f_hz), 10)
    t0 = time.perf_counter()
    full = [free_waves(ops, result.f_hz[i], job.solve.n_waves) for i in subset]
    baseline = (time.perf_counter() - t0) * len(result.f_hz) / len(subset)
    t0 = time.perf_counter()
    companion = [companion_waves(ops, result.f_hz[i], job.solve.n_waves) for i in subset]
    companion_s = (time.perf_counter() - t0) * len(result.f_hz) / len(subset)
    forms_agree = max(
        np.min(np.abs(c - q)) / abs(q) for ws, c in zip(full, companion) for q in ws.kappa[:8]
    )
    kappa_error = max(
        np.nanmin(np.abs(result.kappa[i] - q)) / abs(q)
        for i, ws in zip(subset, full)
        for q in ws.kappa[:8]
    )
    m = result.model.properties.mass_per_length_kg_m
    s = job.spec.pad.stiffness_per_length
    vertical = result.cut_on_hz[result.cut_on_labels.index("vertical bending")]
    target = np.sqrt(s / m) / (2 * np.pi)

    print(f"{'case':44s} {'time [s]':>9s} {'peak [MB]':>10s} {'DOFs':>6s}  accuracy")
    print(
        f"{'solve_rail, 400 frequencies':44s} {seconds:9.2f} {peak:10.0f} {ops.n_dofs:6d}  "
        f"kappa within {kappa_error:.1e} of the full model (8 least-decaying waves, 40 "
        f"frequencies); "
        f"largest backward error {result.max_wave_residual:.1e}; "
        f"reduced basis {result.basis_size} columns, {len(result.enriched_hz)} enrichments"
    )
    print(
        f"{'baseline: full-model Arnoldi, kappa^2 form':44s} {baseline:9.2f} {'':>10s} "
        f"{ops.n_dofs:6d}  "
        f"dispersion only (40 of 400 frequencies timed, scaled)"
    )
    print(
        f"{'baseline: full-model Arnoldi, 2n companion':44s} {companion_s:9.2f} {'':>10s} "
        f"{2 * ops.n_dofs:6d}  "
        f"dispersion only; its waves within {forms_agree:.1e} of the kappa^2 form's"
    )
    print(
        f"\nspeed-up: {baseline / seconds:.1f}x over the kappa^2 Arnoldi, "
        f"{companion_s / seconds:.1f}x over the companion "
        f"Arnoldi (dispersion alone); issue target 15 s"
    )
    print(
        f"vertical cut-on {vertical:.1f} Hz vs sqrt(s/m')/2pi {target:.1f} Hz "
        f"({100 * (vertical / target - 1):+.2f} %)"
    )
    if args.dense:
        print(
            f"mobility at 5.5 kHz vs all full-model waves: "
            f"{100 * dense_mobility_error(result, 5500.0):.3f} % of the largest entry"
        )
    print(
        "\ncut-ons:",
        ", ".join(f"{f:.0f} Hz {l}" for f, l in zip(result.cut_on_hz, result.cut_on_labels)),
    )
    print("branches:", ", ".join(f"{b.label} from {b.f_hz[0]:.0f} Hz" for b in result.branches))


if __name__ == "__main__":
    main()
