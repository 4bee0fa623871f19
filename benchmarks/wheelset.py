"""Benchmark: the example wheelset's basis and its flexible body, against a 3D model of the same
wheelset in CalculiX (an independent FE code, installed for the benchmark only:
``apt-get install calculix-ccx``; not a dependency of femodal).

Prints one table: wall time and peak memory of each case (each a fresh process: the femodal
cases run the command line as a user does), what it computed, its accuracy, and the ratio
against the 3D baseline in the same run.

    python3 benchmarks/wheelset.py [--f-max 5000] [--n-max 12] [--size3d 0.05] [--f3d 1000]
                                   [--no3d]

Cases:

- ``femodal wheelset`` to ``--f-max`` Hz, n = 0..``--n-max``, without the journal reduction
  (the basis: modes, names, basis.h5, atlas);
- the same with the journal reduction (the fixed-journal solve besides), and
  ``femodal export --interface journals`` to Nastran from it (the Craig-Bampton body);
- the 3D baseline: the revolved section in straight-sided quadratic tetrahedra (gmsh, C3D10;
  12 elements round each circle), both bearing
  seats clamped, its ``*FREQUENCY`` modes below ``--f3d`` Hz in CalculiX: the fixed-interface
  problem of the Craig-Bampton body, solved in 3D. Its frequencies are compared with femodal's
  fixed-journal frequencies (both members of each n >= 1 pair), the 3D mesh being the coarser.
"""

from __future__ import annotations

import argparse
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from wheel_basis import in_fresh_process  # noqa: E402

GNU_TIME = "/usr/bin/time"


def run_command(words: list[str], cwd: Path, env: dict | None = None) -> dict:
    """Run one command in a fresh process: wall time (s) and its own peak memory (MB, from GNU
    time; without it the largest of all children so far)."""
    timed = Path(GNU_TIME).exists()
    t0 = time.perf_counter()
    done = subprocess.run(
        [GNU_TIME, "-f", "peak_kb=%M", *words] if timed else words,
        cwd=cwd,
        capture_output=True,
        text=True,
        env=env,
    )
    seconds = time.perf_counter() - t0
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(words)} failed:\n{(done.stderr + done.stdout)[-2000:]}")
    peak = re.findall(r"peak_kb=(\d+)", done.stderr)
    peak_mb = (
        int(peak[-1]) / 1024.0
        if peak
        else resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
    )
    return {"seconds": seconds, "peak_mb": peak_mb}


def fixed_journal_frequencies(basis_file: Path) -> np.ndarray:
    from femodal.basis.files import load_basis

    return np.sort(load_basis(basis_file).journals.f_hz)


def calculix_fixed_journals(size_m: float, f_max_hz: float, work: Path) -> dict:
    """The wheelset in 3D (C3D10), both bearing seats clamped, modes below ``f_max_hz``."""
    import gmsh
    import meshio

    from femodal.wheelset.design import EXAMPLE_WHEELSET, build_wheelset_section

    t0 = time.perf_counter()
    section = build_wheelset_section(EXAMPLE_WHEELSET)
    gmsh.initialize(interruptible=False)
    gmsh.option.setNumber("General.Terminal", 0)
    volumes = []
    for region in section.regions:  # (x, y) = (r, z), revolved about the y axis
        pts = [gmsh.model.occ.addPoint(r, z, 0.0) for r, z in region.outline]
        lines = [gmsh.model.occ.addLine(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))]
        surface = gmsh.model.occ.addPlaneSurface([gmsh.model.occ.addCurveLoop(lines)])
        volumes += gmsh.model.occ.revolve([(2, surface)], 0, 0, 0, 0, 1, 0, 2 * np.pi)
    solids = [v for v in volumes if v[0] == 3]
    gmsh.model.occ.fragment(solids[:1], solids[1:])  # the press fits: shared faces
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMax", size_m)
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 12)
    gmsh.option.setNumber("Mesh.ElementOrder", 2)
    # straight-sided: curved quadratic tetrahedra of this size fold near the axis
    gmsh.option.setNumber("Mesh.SecondOrderLinear", 1)
    gmsh.model.mesh.generate(3)
    msh = work / "wheelset3d.msh"
    gmsh.write(str(msh))
    gmsh.finalize()
    raw = meshio.read(msh)
    points, cells = raw.points, raw.cells_dict["tetra10"]
    t_mesh = time.perf_counter() - t0
    steel = section.materials[section.regions[0].material]
    radius = np.hypot(points[:, 0], points[:, 2])
    seats = []
    for part in ("journal_right", "journal_left"):
        z = section.part(part).points[:, 1]
        seats.append(
            np.flatnonzero(
                (np.abs(radius - EXAMPLE_WHEELSET.axle.journal_radius_m) < 1e-6)
                & (points[:, 1] >= z.min() - 1e-9)
                & (points[:, 1] <= z.max() + 1e-9)
            )
        )
    fixed = np.concatenate(seats) + 1
    inp = work / "wheelset3d.inp"
    # meshio's tetra10 node order is CalculiX's C3D10 order; short fields (CalculiX reads at
    # most 20 characters a number)
    text = "*NODE\n" + "".join(
        f"{k + 1}, {x:.12e}, {y:.12e}, {z:.12e}\n" for k, (x, y, z) in enumerate(points)
    )
    text += "*ELEMENT, TYPE=C3D10, ELSET=EALL\n" + "".join(
        f"{e + 1}, " + ", ".join(str(v + 1) for v in cell) + "\n" for e, cell in enumerate(cells)
    )
    text += "*NSET, NSET=SEATS\n" + "\n".join(
        ", ".join(str(v) for v in fixed[i : i + 12]) for i in range(0, len(fixed), 12)
    )
    count = 4 * int(f_max_hz / 100) + 40  # more modes than lie below the band
    text += (
        f"\n*MATERIAL, NAME=STEEL\n*ELASTIC\n{steel.E:.6e}, {steel.nu}\n*DENSITY\n{steel.rho}\n"
        "*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n*BOUNDARY\nSEATS, 1, 3\n"
        f"*STEP\n*FREQUENCY\n{count}\n*END STEP\n"
    )
    inp.write_text(text)
    env = dict(os.environ, OMP_NUM_THREADS="2", CCX_NPROC_EQUATION_SOLVER="2")
    solve = run_command(["ccx", "-i", "wheelset3d"], work, env)
    seconds = time.perf_counter() - t0
    table = (work / "wheelset3d.dat").read_text()
    found = re.findall(r"^\s*\d+\s+\S+\s+\S+\s+(\S+)\s+\S+\s*$", table, re.M)
    f = np.sort(np.array([float(v) for v in found]))
    return {
        "seconds": seconds,
        "solve_seconds": solve["seconds"],
        "mesh_seconds": t_mesh,
        "peak_mb": solve["peak_mb"],
        "dofs": 3 * (len(points) - len(fixed)),
        "f_hz": f[f <= f_max_hz],
    }


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--f-max", type=float, default=5000.0, help="band, Hz [%(default)s]")
    parser.add_argument("--n-max", type=int, default=12, help="highest harmonic [%(default)s]")
    parser.add_argument(
        "--size3d", type=float, default=0.05, help="3D element size, m [%(default)s]"
    )
    parser.add_argument("--f3d", type=float, default=1000.0, help="3D band, Hz [%(default)s]")
    parser.add_argument("--no3d", action="store_true", help="skip the CalculiX model")
    args = parser.parse_args()
    femodal = [sys.executable, "-m", "femodal"]
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        rows = []
        for name, journals in (("basis", "false"), ("basis + journals", "true")):
            job = work / f"{journals}.toml"
            job.write_text(
                f"[solve]\nf_max_hz = {args.f_max}\nn_max = {args.n_max}\n"
                f"[flexible_body]\njournals = {journals}\n"
            )
            out = work / f"out_{journals}"
            case = run_command([*femodal, "wheelset", str(job), "--out", str(out)], work)
            rows.append((f"femodal wheelset, {name}", case, out))
        out = rows[-1][2]
        export = run_command(
            [
                *femodal,
                "export",
                str(out / "basis.h5"),
                "--to",
                "nastran",
                "--out",
                str(out / "ws.bdf"),
            ],
            work,
        )
        size = (out / "ws.bdf").stat().st_size / 1e6
        f_fixed = fixed_journal_frequencies(out / "basis.h5")
        print(f"\nwheelset to {args.f_max:g} Hz, n = 0..{args.n_max}; 3D baseline: CalculiX C3D10")
        print(f"{'case':58s} {'time [s]':>9s} {'peak [MB]':>10s}  notes")
        targets = {
            "basis": "target < 10 s",
            "basis + journals": "",
            "export": "target < 20 s, 2 GB",
        }
        baseline = None
        if not args.no3d and shutil.which("ccx"):
            # in a fresh process, so that the meshing and the deck are timed and measured alone
            baseline = in_fresh_process(calculix_fixed_journals, args.size3d, args.f3d, work)
        for label, case, _ in rows:
            ratio = (
                f"  {baseline['seconds'] / case['seconds']:.1f}x faster than 3D" if baseline else ""
            )
            target = targets[label.split(", ", 1)[1]]
            print(f"{label:58s} {case['seconds']:9.2f} {case['peak_mb']:10.0f} {ratio}  {target}")
        print(
            f"{'femodal export --interface journals --to nastran':58s} {export['seconds']:9.2f} "
            f"{export['peak_mb']:10.0f}  {size:.0f} MB deck; with the journal reduction "
            f"{rows[1][1]['seconds'] - rows[0][1]['seconds'] + export['seconds']:.1f} s; "
            f"{targets['export']}"
        )
        if baseline is None:
            print("(no 3D baseline: ccx not found or --no3d)")
            return
        ours = f_fixed[(f_fixed > 1.0) & (f_fixed <= args.f3d)]
        theirs = baseline["f_hz"]
        k = min(len(ours), len(theirs))
        error = theirs[:k] / ours[:k] - 1
        print(
            f"{'CalculiX 3D, seats clamped, f < %g Hz' % args.f3d:58s} {baseline['seconds']:9.2f} "
            f"{baseline['peak_mb']:10.0f}  {baseline['dofs']} dofs, solve "
            f"{baseline['solve_seconds']:.1f} s, mesh {baseline['mesh_seconds']:.1f} s"
        )
        print(
            f"fixed-journal frequencies below {args.f3d:g} Hz: {len(ours)} femodal, "
            f"{len(theirs)} CalculiX; 3D vs femodal: max {100 * np.abs(error).max():.2f} %, "
            f"median {100 * np.median(np.abs(error)):.2f} % (the 3D mesh is the coarser)"
        )


if __name__ == "__main__":
    main()
