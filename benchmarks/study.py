"""Benchmark: studies on dask (issue target: the 200-variant occurrence study under a minute).

1. A 200-variant occurrence study of the example wheel (examples/study_occurrence.toml) on 1 and
   on 2 local workers: wall time, cost per variant, speed-up (baseline: 1 worker).
2. The 20-design web screening (examples/study_screening.toml: 20 designs + the reference, each
   with its modal basis and 20 variants) on 1 and 2 workers.
Each run starts from an empty store (no cached bases). Prints one table row per run.

    python3 benchmarks/study.py
"""

from __future__ import annotations

import resource
import tempfile
import time
from pathlib import Path

from femodal.app.study import collect, load_study, plan, run_study

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def main() -> None:
    print(
        f"{'study':34s} {'workers':>7s} {'time [s]':>9s} {'per variant [s]':>15s} "
        f"{'peak [MB]':>9s} {'speed-up':>8s}  result"
    )
    for name in ("study_occurrence.toml", "study_screening.toml"):
        study = load_study(EXAMPLES / name)
        n_var = study.n_variants * len(study.states)
        base = None
        for workers in (1, 2):
            with tempfile.TemporaryDirectory() as tmp:
                t0 = time.perf_counter()
                stats = run_study(study, tmp, workers=workers)
                seconds = time.perf_counter() - t0
                res = collect(study, tmp)
            base = base or seconds
            peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
            best = res.names[res.ranking[0]]
            print(
                f"{study.name:34s} {workers:7d} {seconds:9.1f} {seconds / max(n_var, 1):15.3f} "
                f"{peak:9.0f} "
                f"{base / seconds:8.2f}  {len(plan(study))} tasks, {stats.failed} failed; "
                f"max occurrence {res.occurrence.max():.0f} %; best: {best}"
            )


if __name__ == "__main__":
    main()
