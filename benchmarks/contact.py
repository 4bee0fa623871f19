"""Benchmark: wheel-rail contact geometry (issue targets: 0.5 s, and under 5 % of a study).

1. The contact table of S1002 on 60E1 at 1:40 (1435/1360): 401 lateral shifts, both wheels, with
   the rigid axle's roll, against the same search with the roll bracketed over +-50 mrad at every
   shift (baseline: no warm start from the neighbouring shift); accuracy: the largest difference
   of Delta r between the two, the flange onset and lambda_eq(3 mm).
2. A 10-state worn-profile study (hollow wear 0 to 1.8 mm, contacts from the profiles at a 3 mm
   shift, coarse bases) run serially: the share of its time spent deriving the contacts.

    python3 benchmarks/contact.py
"""

from __future__ import annotations

import tempfile
import time
import tracemalloc
from unittest import mock

import numpy as np

from femodal.rom.wheelrail import (
    contact_at,
    contact_table,
    equivalent_conicity,
    example_contact_job,
    flange_onset,
    placed_pair,
)
from femodal.rom.wheelrail.sweep import ContactTable


def _row(case, seconds, peak, base_seconds, accuracy):
    print(
        f"{case:44s} {seconds:8.3f} {peak:9.1f} {base_seconds:9.3f} {base_seconds / seconds:7.1f}  "
        f"{accuracy}"
    )


def table_case() -> None:
    pair = placed_pair(example_contact_job())
    y = np.linspace(-0.01, 0.01, 401)
    t0 = time.perf_counter()
    fast = contact_table(pair, y)
    seconds = time.perf_counter() - t0
    # a second run for the peak: tracemalloc slows the many small numpy calls 3x
    tracemalloc.start()
    contact_table(pair, y)
    peak = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    t0 = time.perf_counter()
    cold = ContactTable(y_m=y, contacts=tuple(contact_at(pair, float(v)) for v in y))
    base = time.perf_counter() - t0
    lam = {r["method"]: r["lambda_eq"] for r in equivalent_conicity(y, fast.delta_r_m, [0.003])}
    _row(
        "contact table, 401 shifts, both wheels",
        seconds,
        peak,
        base,
        f"max |dDelta r| vs cold {np.abs(fast.delta_r_m - cold.delta_r_m).max():.1e} m; onset "
        f"{1e3 * flange_onset(fast, 'right'):.2f} mm; lambda_eq(3 mm) {lam['harmonic']:.3f} / "
        f"{lam['regression']:.3f}",
    )


def study_case() -> None:
    from femodal.app.study import parse_study, run_study
    from femodal.rom import SquealScenario

    spent = [0.0]
    resolve = SquealScenario.resolved

    def timed(job, basis):
        t0 = time.perf_counter()
        out = resolve(job, basis)
        spent[0] += time.perf_counter() - t0
        return out

    study = parse_study(
        {
            "study": {"kind": "wear", "name": "bench", "n_variants": 0},
            "base": {
                "wheel": {"nominal_radius_m": 0.46},
                "mesh": {"size_m": 0.02, "tread_size_m": 0.008},
                "solve": {"f_max_hz": 3000.0, "n_max": 4},
            },
            "squeal": {
                "wheel": {"f_min_hz": 400.0, "f_max_hz": 2800.0},
                "contact": {"from_profiles": True, "lateral_shift_m": 0.003},
            },
            "wear": {"hollow_depth_m": [0.0002 * k for k in range(1, 10)]},
        }
    )
    with tempfile.TemporaryDirectory() as out, mock.patch.object(SquealScenario, "resolved", timed):
        t0 = time.perf_counter()
        run_study(study, out, serial=True)
        total = time.perf_counter() - t0
    _row(
        "10-state wear study, contacts share",
        spent[0],
        0.0,
        total,
        f"contacts {spent[0]:.2f} s of {total:.1f} s = {100 * spent[0] / total:.1f} % (target < 5 "
        f"%)",
    )


def main() -> None:
    print(
        f"{'case':44s} {'time [s]':>8s} {'peak [MB]':>9s} {'base [s]':>9s} {'ratio':>7s}  accuracy"
    )
    table_case()
    study_case()


if __name__ == "__main__":
    main()
