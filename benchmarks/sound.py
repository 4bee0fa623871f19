"""Benchmark: σ(f) of every example-wheel mode below 5 kHz at 40 frequencies, whole-process
(``femodal sound``), and one mode at one frequency against an independent 3D BEM (bempp-cl) on
the revolved surface, in the same run.

Prints one table: wall time, peak resident memory, accuracy and the ratio against the 3D BEM.
The accuracy of the sweep is σ of five of the example's modes at three frequencies against the
same BEM on the FE boundary split to 3 mm; that of the cross-check is σ against bempp's.

    python3 benchmarks/sound.py [--mode "(1,1)"] [--panel-m 0.025] [--n-theta 72] [--no3d]
"""

from __future__ import annotations

import argparse
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))


def _peak_children_mb() -> float:
    return resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mode", default="(1,1)")
    parser.add_argument("--panel-m", type=float, default=0.025)
    parser.add_argument("--n-theta", type=int, default=72)
    parser.add_argument("--no3d", action="store_true", help="skip the bempp cross-check")
    args = parser.parse_args()
    from femodal.basis.files import load_basis
    from femodal.sound import mode_radiation, wetted_surface

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        example = [sys.executable, "-m", "femodal.app", "wheel", "--example"]
        subprocess.run(example + ["--out", str(out / "ex"), "--quiet"], check=True)
        basis = load_basis(out / "ex" / "basis.h5")
        t0 = time.perf_counter()
        subprocess.run(
            [
                sys.executable,
                "-m",
                "femodal.app",
                "sound",
                str(out / "ex" / "basis.h5"),
                "--out",
                str(out / "sound"),
                "--count",
                "40",
                "--f-max",
                "5000",
                "--quiet",
            ],
            check=True,
            capture_output=True,
        )
        sweep = time.perf_counter() - t0
        peak = _peak_children_mb()
        modes = int(np.sum((basis.f_hz > 1) & (basis.f_hz <= 5000)))
        picked = [basis.index(m) for m in ("(0,0)", "(2,0)", "(1,1)", "(5,0)", "(2,r)")]
        coarse = mode_radiation(basis, [300.0, 1500.0, 3000.0], picked)
        fine = mode_radiation(
            basis, [300.0, 1500.0, 3000.0], picked, surface=wetted_surface(basis, 0.003)
        )
        change = float(np.abs(fine.sigma / coarse.sigma - 1).max())
        rows.append(
            (
                f"femodal sound: {modes} modes x 40 f, 5 kHz",
                sweep,
                peak,
                f"σ within {100 * change:.2f} % of 3 mm panels",
                "target < 30 s",
            )
        )
        if not args.no3d:
            from bem3d import axisymmetric_sigma, bempp_sigma, coarse_section, mode_velocity

            i = basis.index(args.mode)
            f = float(basis.f_hz[i])
            surface = coarse_section(basis, args.panel_m)
            v = mode_velocity(basis, i, surface, f)
            t0 = time.perf_counter()
            axi = axisymmetric_sigma(surface, int(basis.n[i]), v, f)
            t_axi = time.perf_counter() - t0
            t0 = time.perf_counter()
            full, triangles = bempp_sigma(surface, int(basis.n[i]), v, f, args.n_theta)
            t_3d = time.perf_counter() - t0
            peak_self = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
            rows.append(
                (
                    f"axisymmetric BEM {args.mode} {f:.0f} Hz, {surface.n_panels} panels",
                    t_axi,
                    peak_self,
                    f"σ = {axi:.4f}",
                    "baseline",
                )
            )
            rows.append(
                (
                    f"bempp-cl 3D, {triangles} triangles",
                    t_3d,
                    peak_self,
                    f"σ = {full:.4f} ({100 * (full / axi - 1):+.2f} %)",
                    f"{t_3d / t_axi:.0f}x slower",
                )
            )
    print(f"{'case':52s} {'time [s]':>9s} {'peak [MB]':>10s}  {'accuracy':34s} ratio")
    for name, t, mb, acc, ratio in rows:
        print(f"{name:52s} {t:9.2f} {mb:10.0f}  {acc:34s} {ratio}")


if __name__ == "__main__":
    main()
