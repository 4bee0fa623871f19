"""Benchmark: the example wheel's modal basis against a 3D solid model of the same wheel.

Prints one table: wall time, peak memory (resident set of the process that ran the case,
Python and libraries included), number of DOFs, accuracy, and the speed ratio against the
3D baseline in the same run. Each case runs in a fresh process.

    python3 benchmarks/wheel_basis.py [--size3d 0.02] [--f3d 2500]

Accuracy: the axisymmetric basis is compared with a mesh twice as fine in each direction
(converged to 0.2 % is the target); the 3D model's frequencies below --f3d Hz are compared
with the axisymmetric ones (each n >= 1 mode counted twice; target 0.5 %).
"""

from __future__ import annotations

import argparse
import resource
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

import numpy as np


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def benchmark_section(simplify_m: float):
    """The example section, its outline simplified to ``simplify_m`` (m) so a 3D mesh stays coarse.

    Both models of the 3D comparison use this same section.
    """
    import dataclasses

    from shapely.geometry import Polygon

    import femodal as fm

    section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
    if simplify_m <= 0:
        return section
    outline = np.asarray(Polygon(section.regions[0].outline).simplify(simplify_m).exterior.coords)[
        :-1
    ]
    top = np.argmin(np.where(outline[:, 0] > 0.4, np.abs(outline[:, 1]), np.inf))
    region = dataclasses.replace(section.regions[0], outline=outline)
    contact = (float(outline[top, 0]), float(outline[top, 1]))
    return dataclasses.replace(
        section, regions=(region,), contact_point=contact, parts=section.parts[2:], refine_parts=()
    )


def axisymmetric(mesh_factor: float, f_max_hz: float, n_max: int, simplify_m: float = 0.0) -> dict:
    import femodal as fm

    t0 = time.perf_counter()
    section = benchmark_section(simplify_m)
    mesh = fm.mesh_section(section, fm.MeshSpec().scaled(mesh_factor))
    basis = fm.solve_modal_basis(section, mesh, f_max_hz=f_max_hz, n_max=n_max)
    seconds = time.perf_counter() - t0
    return {
        "seconds": seconds,
        "peak_mb": _peak_mb(),
        "dofs": 3 * len(mesh.nodes),
        "f_hz": basis.f_hz,
        "n": basis.n,
        "labels": basis.label,
        "multiplicity": basis.multiplicity,
    }


def solid_3d(size_m: float, f_max_hz: float, simplify_m: float) -> dict:
    """3D P2 tetrahedra (curved, isoparametric) of the revolved section, clamped at the bore."""
    import gmsh
    import meshio
    import scipy.sparse.linalg as sla
    from skfem import Basis, BilinearForm, ElementTetP2, ElementVector, condense
    from skfem.helpers import dot
    from skfem.io.meshio import from_meshio
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    import femodal as fm

    t0 = time.perf_counter()
    section = benchmark_section(simplify_m)
    material = fm.EXAMPLE_WHEEL.material
    gmsh.initialize(interruptible=False)
    gmsh.option.setNumber("General.Terminal", 0)
    outline = section.regions[0].outline
    pts = [gmsh.model.occ.addPoint(r, z, 0.0) for r, z in outline]
    lines = [gmsh.model.occ.addLine(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
    surface = gmsh.model.occ.addPlaneSurface([gmsh.model.occ.addCurveLoop(lines)])
    gmsh.model.occ.revolve([(2, surface)], 0, 0, 0, 0, 1, 0, 2 * np.pi)  # (x, y) = (r, z); axis = y
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", size_m)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.ElementOrder", 2)
    gmsh.model.mesh.generate(3)
    path = "/tmp/femodal_bench_3d.msh"
    gmsh.write(path)
    gmsh.finalize()
    raw = meshio.read(path)
    m = meshio.Mesh(raw.points, [("tetra10", raw.cells_dict["tetra10"])])
    mesh = from_meshio(m)
    t_mesh = time.perf_counter() - t0
    basis = Basis(mesh, ElementVector(ElementTetP2()), intorder=4)
    lam, mu = lame_parameters(material.E, material.nu)
    K = linear_elasticity(lam, mu).assemble(basis)

    @BilinearForm
    def mass(u, v, w):
        return material.rho * dot(u, v)

    M = mass.assemble(basis)
    r_bore = fm.EXAMPLE_WHEEL.hub_bore_radius_m
    x = basis.doflocs  # every P2 node of the bore lies on the cylinder (curved geometry)
    fixed = np.nonzero(np.abs(np.hypot(x[0], x[2]) - r_bore) < 1e-7)[0]
    Kc, Mc, _, I = condense(K, M, D=fixed)
    # symmetric ordering: far less fill than COLAMD
    lu = sla.splu(Kc.tocsc(), permc_spec="MMD_AT_PLUS_A")
    op = sla.LinearOperator(Kc.shape, matvec=lu.solve, dtype=float)
    k = 40
    while True:
        vals, _ = sla.eigsh(Kc, k=k, M=Mc, sigma=0.0, which="LM", OPinv=op)
        f = np.sort(np.sqrt(np.abs(vals))) / (2 * np.pi)
        if f[-1] > f_max_hz:
            break
        k *= 2
    seconds = time.perf_counter() - t0
    return {
        "seconds": seconds,
        "mesh_seconds": t_mesh,
        "peak_mb": _peak_mb(),
        "dofs": len(I),
        "f_hz": f[f <= f_max_hz],
    }


def expanded(result: dict, f_max_hz: float) -> np.ndarray:
    f = np.repeat(result["f_hz"], result["multiplicity"])
    return np.sort(f[f <= f_max_hz])


def baseline_arguments(description: str) -> argparse.Namespace:
    """The command line of the benchmarks with the 3D baseline (--size3d, --f3d, --simplify,
    --no3d)."""
    parser = argparse.ArgumentParser(
        description=description, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument(
        "--size3d", type=float, default=0.02, help="3D element size, m [default: %(default)s]"
    )
    parser.add_argument(
        "--f3d", type=float, default=2500.0, help="3D comparison band, Hz [default: %(default)s]"
    )
    parser.add_argument(
        "--simplify",
        type=float,
        default=5e-4,
        help="outline simplification for the 3D comparison, m [default: %(default)s]",
    )
    parser.add_argument("--no3d", action="store_true", help="skip the 3D model")
    return parser.parse_args()


def in_fresh_process(fn, *a):
    """``fn(*a)`` in a new (spawned) process, so that its peak memory is its own."""
    with ProcessPoolExecutor(max_workers=1, mp_context=get_context("spawn")) as pool:
        return pool.submit(fn, *a).result()


def main() -> None:
    args = baseline_arguments(__doc__)
    run = in_fresh_process

    full = run(axisymmetric, 1.0, 10000.0, 12)
    fine = run(axisymmetric, 0.5, 10000.0, 12)
    err = []
    for n in range(13):
        a, b = full["f_hz"][full["n"] == n], fine["f_hz"][fine["n"] == n]
        k = min(len(a), len(b))
        err.append(np.abs(a[:k] / b[:k] - 1))
    conv = 100 * np.concatenate(err).max()
    rows = [
        (
            "axisymmetric basis, n=0..12, f<10 kHz",
            full,
            f"{full['f_hz'].size} modes; max change vs 2x finer mesh {conv:.3f} %",
        )
    ]
    rows.append(("  same, mesh 2x finer", fine, ""))
    if not args.no3d:
        band = run(axisymmetric, 1.0, args.f3d, 12, args.simplify)
        solid = run(solid_3d, args.size3d, args.f3d, args.simplify)
        ref = expanded(band, args.f3d)
        k = min(len(ref), len(solid["f_hz"]))
        dev = 100 * np.abs(solid["f_hz"][:k] / ref[:k] - 1)
        rows.append(
            (f"axisymmetric, simplified outline, f<{args.f3d:g} Hz", band, f"{len(ref)} 3D modes")
        )
        rows.append(
            (
                f"3D P2 tetrahedra, h={args.size3d:g} m (baseline)",
                solid,
                f"{len(solid['f_hz'])} modes; vs axisymmetric max {dev.max():.2f} %, median "
                f"{np.median(dev):.2f} %",
            )
        )
    print(f"{'case':48s} {'time [s]':>9s} {'peak [MB]':>10s} {'DOFs':>9s} {'ratio':>7s}  accuracy")
    base = rows[-1][1]["seconds"] if not args.no3d else None
    for name, res, note in rows:
        ratio = f"{base / res['seconds']:.0f}x" if base else ""
        print(
            f"{name:48s} {res['seconds']:9.2f} {res['peak_mb']:10.0f} {res['dofs']:9d} {ratio:>7s} "
            f" {note}"
        )
    if not args.no3d:
        print("\n3D vs axisymmetric frequencies [Hz]:")
        for a, b in zip(solid["f_hz"][:k], ref[:k]):
            print(f"  {a:9.1f} {b:9.1f} {100 * (a / b - 1):+6.2f} %")


if __name__ == "__main__":
    main()
