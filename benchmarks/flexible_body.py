"""Benchmark: flexible-body export of the example wheel (Craig-Bampton, Nastran and EXUDYN) and a
3D Craig-Bampton reduction of the same wheel done directly in 3D (the baseline).

Prints one table: wall time, peak memory (resident set of the fresh process that ran the case),
size,
accuracy, and the ratio against the 3D baseline in the same run. Each case runs in a fresh process.

    python3 benchmarks/flexible_body.py [--size3d 0.02] [--f3d 2500] [--no3d]

The 3D baseline is the clamped (fixed-interface) eigen-solution of the revolved wheel in 3D P2
tetrahedra (scikit-fem, sparse factorisation; benchmarks/wheel_basis.py's model); the six
constraint modes of a rigid hub are rigid-body motions in 3D as well, so the eigen-solution is
the cost of a 3D Craig-Bampton body. The femodal cases for the ratio solve the same band.
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
# noqa: E402
from wheel_basis import _peak_mb, baseline_arguments, benchmark_section, in_fresh_process, solid_3d


def femodal_body(
    f_max_hz: float, n_max: int, simplify_m: float, save_to: str | None = None
) -> dict:
    import femodal as fm
    from femodal.rom.craig_bampton import craig_bampton

    t0 = time.perf_counter()
    section = benchmark_section(simplify_m)
    basis = fm.solve_modal_basis(
        section, fm.mesh_section(section, fm.MeshSpec()), f_max_hz=f_max_hz, n_max=n_max
    )
    body = craig_bampton(basis)
    out = {
        "seconds": time.perf_counter() - t0,
        "members": body.n_modes,
        "fixed_hz": body.frequencies_hz("fixed"),
        "basis_hz": np.sort(np.repeat(basis.f_hz, basis.multiplicity)),
        "section_nodes": len(basis.nodes),
        "peak_mb": _peak_mb(),
    }
    if save_to:
        fm.save_basis(basis, save_to)
    return out


def export_case(basis_file: str, fmt: str, name: str) -> dict:
    """``femodal export BASIS --to fmt --interface hub`` (default angles): time, the process's peak
    memory, and the file's size."""
    from femodal.app.cli import main

    out = Path(basis_file).parent / name
    t = time.perf_counter()
    assert main(["export", basis_file, "--to", fmt, "--interface", "hub", "--out", str(out)]) == 0
    return {
        "seconds": time.perf_counter() - t,
        "peak_mb": _peak_mb(),
        "mb": out.stat().st_size / 1e6,
        "deflated": deflated_share(out) if fmt == "exudyn" else None,
    }


def deflated_share(path: Path, sample_mb: float = 64.0) -> float:
    """The size deflate (zlib level 6, as ZIP_DEFLATED) would leave of the EXUDYN file's mode
    shapes, measured on their first ``sample_mb`` MB: why the file is stored uncompressed."""
    import zipfile
    import zlib

    with zipfile.ZipFile(path) as archive, archive.open("modeBasis.npy") as f:
        data = f.read(int(sample_mb * 1e6))
    return len(zlib.compress(data, 6)) / len(data)


def exudyn_check(f_max_hz: float) -> dict:
    """The EXUDYN example on the exported body: largest difference of the first ten frequencies."""
    import runpy

    import femodal as fm
    from femodal.app.cli import main

    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
        basis = fm.solve_modal_basis(
            section, fm.mesh_section(section, fm.MeshSpec()), f_max_hz=f_max_hz, n_max=12
        )
        fm.save_basis(basis, Path(tmp) / "basis.h5")
        main(
            [
                "export",
                str(Path(tmp) / "basis.h5"),
                "--to",
                "exudyn",
                "--interface",
                "hub",
                "--out",
                str(Path(tmp) / "w.npz"),
            ]
        )
        example = runpy.run_path(
            str(Path(__file__).resolve().parents[1] / "examples" / "exudyn_wheel.py")
        )
        worst = example["main"](str(Path(tmp) / "w.npz"), str(Path(tmp) / "basis.h5"))
    return {"seconds": time.perf_counter() - t0, "peak_mb": _peak_mb(), "worst": worst}


def main() -> None:
    args = baseline_arguments(__doc__)
    run = in_fresh_process

    from femodal.basis.revolve import default_angles

    tmp = tempfile.TemporaryDirectory()
    example, dense = str(Path(tmp.name) / "basis.h5"), str(Path(tmp.name) / "dense" / "basis.h5")
    Path(dense).parent.mkdir()
    full = run(femodal_body, 10000.0, 12, 0.0, example)
    more = run(femodal_body, 10500.0, 12, 0.0, dense)
    bdf, exu_file = (
        run(export_case, example, "bdf", "wheel.bdf"),
        run(export_case, example, "exudyn", "wheel.npz"),
    )
    stream = run(export_case, dense, "exudyn", "wheel.npz")
    exu = run(exudyn_check, 10000.0)
    nodes = 2 * default_angles(12) * more["section_nodes"]
    rows = [
        (
            "femodal basis + Craig-Bampton, f < 10 kHz",
            full["seconds"],
            full["peak_mb"],
            f"{full['members']} mode members",
            f"master fixed = clamped basis to "
            f"{np.abs(full['fixed_hz'] / full['basis_hz'] - 1).max():.1e}",
        ),
        (
            "  export --to nastran (DMIG + revolved solid)",
            bdf["seconds"],
            bdf["peak_mb"],
            f"{bdf['mb']:.0f} MB",
            "",
        ),
        (
            "  export --to exudyn (streamed)",
            exu_file["seconds"],
            exu_file["peak_mb"],
            f"{exu_file['mb']:.0f} MB",
            f"{2 * default_angles(12) * full['section_nodes']} nodes x {full['members']} shapes; "
            f"deflated {exu_file['deflated']:.2f} of the size",
        ),
        (
            "  export --to exudyn, f < 10.5 kHz",
            stream["seconds"],
            stream["peak_mb"],
            f"{stream['mb']:.0f} MB",
            f"{nodes} nodes x {more['members']} shapes",
        ),
        (
            "  EXUDYN example (load, eigenvalues)",
            exu["seconds"],
            exu["peak_mb"],
            "",
            f"first ten frequencies within {100 * exu['worst']:.4f} %",
        ),
    ]
    base = None
    if not args.no3d:
        band = run(femodal_body, args.f3d, 12, args.simplify)
        solid = run(solid_3d, args.size3d, args.f3d, args.simplify)
        ref = band["basis_hz"]
        k = min(len(ref), len(solid["f_hz"]))
        dev = 100 * np.abs(solid["f_hz"][:k] / ref[:k] - 1)
        base = solid["seconds"]
        rows.append(
            (
                f"femodal, simplified outline, f < {args.f3d:g} Hz",
                band["seconds"],
                band["peak_mb"],
                f"{band['members']} members",
                "",
            )
        )
        rows.append(
            (
                "3D P2 tetrahedra clamped modes (baseline)",
                solid["seconds"],
                solid["peak_mb"],
                f"{solid['dofs']} DOFs",
                f"vs femodal max {dev.max():.2f} %, median {np.median(dev):.2f} %",
            )
        )
    print(f"{'case':46s} {'time [s]':>9s} {'peak [MB]':>10s} {'size':>18s} {'ratio':>7s}  accuracy")
    for name, seconds, peak, size, note in rows:
        ratio = f"{base / seconds:.0f}x" if base else ""
        print(f"{name:46s} {seconds:9.2f} {peak:10.0f} {size:>18s} {ratio:>7s}  {note}")
    tmp.cleanup()


if __name__ == "__main__":
    main()
