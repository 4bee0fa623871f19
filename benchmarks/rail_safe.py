"""Benchmark: the 60E1-on-pads rail example (issue target: under 15 s).

400 frequencies from 10 Hz to 6 kHz: dispersion, tracked branches and point and cross
mobility at two points. Prints time, peak memory (this process, Python included) and the
vertical cut-on against sqrt(s/m')/2 pi. The issue names no baseline code, only the target.

    python3 benchmarks/rail_safe.py
"""

from __future__ import annotations

import resource
import time

import numpy as np

from femodal.rail_job import example_rail_job, solve_rail


def main() -> None:
    job = example_rail_job()
    t0 = time.perf_counter()
    result = solve_rail(job)
    seconds = time.perf_counter() - t0
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    m = result.model.properties.mass_per_length_kg_m
    s = job.spec.pad.stiffness_per_length
    vertical = result.cut_on_hz[result.cut_on_labels.index("vertical bending")]
    target = np.sqrt(s / m) / (2 * np.pi)
    print(f"{'case':40s} {'time [s]':>9s} {'peak [MB]':>10s} {'DOFs':>6s}  accuracy")
    print(f"{'60E1 on pads, 400 frequencies':40s} {seconds:9.2f} {peak:10.0f} {result.model.operators.n_dofs:6d}  "
          f"vertical cut-on {vertical:.1f} Hz vs sqrt(s/m')/2pi {target:.1f} Hz ({100 * (vertical / target - 1):+.2f} %)")
    print("\ncut-ons:", ", ".join(f"{f:.0f} Hz {l}" for f, l in zip(result.cut_on_hz, result.cut_on_labels)))
    print("branches:", ", ".join(f"{b.label} from {b.f_hz[0]:.0f} Hz" for b in result.branches))


if __name__ == "__main__":
    main()
