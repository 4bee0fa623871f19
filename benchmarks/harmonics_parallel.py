"""Benchmark: ``femodal wheel --example`` whole-process, harmonics serial against in parallel.

Prints one table: min and median wall time of ``--repeat`` fresh processes, the peak resident
memory of the slowest run, whether the bases are bit-identical, and the speed-up over the serial
path (``--workers 1``) measured in the same run.

    python3 benchmarks/harmonics_parallel.py [--repeat 5] [--workers 2]
"""

from __future__ import annotations

import argparse
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def _run(workers: int, out: Path) -> float:
    t0 = time.perf_counter()
    subprocess.run(
        [
            sys.executable,
            "-m",
            "femodal.app",
            "wheel",
            "--example",
            "--out",
            str(out),
            "--quiet",
            "--workers",
            str(workers),
        ],
        check=True,
        capture_output=True,
    )
    return time.perf_counter() - t0


def _same(a: Path, b: Path) -> bool:
    import femodal as fm

    x, y = fm.load_basis(a / "basis.h5"), fm.load_basis(b / "basis.h5")
    return x.label == y.label and all(
        np.array_equal(getattr(x, k), getattr(y, k)) for k in ("f_hz", "shapes", "contact_psi")
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        runs = {}
        for workers in (1, args.workers):
            runs[workers] = [
                _run(workers, Path(tmp) / f"w{workers}_{k}") for k in range(args.repeat)
            ]
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024
        same = _same(Path(tmp) / "w1_0", Path(tmp) / f"w{args.workers}_0")
    serial = statistics.median(runs[1])
    header = f"{'case':40s} {'min [s]':>8s} {'median [s]':>11s} {'peak [MB]':>10s}"
    print(f"{header} {'speed-up':>9s}  result")
    for workers, times in runs.items():
        label = f"femodal wheel --example --workers {workers}"
        print(
            f"{label:40s} {min(times):8.2f} {statistics.median(times):11.2f} {peak:10.0f} "
            f"{serial / statistics.median(times):8.2f}x  "
            f"{'baseline' if workers == 1 else ('bit-identical' if same else 'DIFFERS')}"
        )


if __name__ == "__main__":
    main()
