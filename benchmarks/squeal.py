"""Benchmark: squeal solvers (issue targets: 2 s, 5 s, 2 s on this machine).

1. Two-mode stability map of 10^6 points (mu x lateral offset), Routh-Hurwitz, against the
   batched-eigenvalue map of the same points (baseline, and the accuracy: points that agree).
2. CEA of a 40-coordinate wheel ROM of the example wheel on the 4-direction rail ROM for 1,000
   parameter sets (mu, contact angle), eigenvalues only, against full eigen-decomposition with
   participation (baseline) on the first 100 sets, scaled.
3. Nyquist sweep of 2,000 frequencies (mobilities, open loop, eigenloci tracked by eigenvector
   continuity) for the same wheel and rail, against untracked per-frequency numpy.linalg.eig
   of the same loop (baseline: what tracking costs).
4. The README's time-domain example (Ding's case on the example wheel, 0.5 s simulated) on one
   BLAS thread, against the same integration with BLAS's own threads (baseline: the previous
   behaviour, which oversubscribes a 2-core machine); accuracy: the limit-cycle frequency of both.

    python3 benchmarks/squeal.py            (all four)
    python3 benchmarks/squeal.py --quick    (without the 2 x 0.5 s time domain)
"""

from __future__ import annotations

import contextlib
import resource
import sys
import time
import tracemalloc

import numpy as np

import femodal as fm
from femodal.rom.contact.point import constant_friction
from femodal.rom.rail_rom import track_rom
from femodal.rom.squeal import (
    TwoModeModel,
    WheelMode,
    complex_eigenvalues,
    eigenloci,
    max_growth_rates,
    nyquist,
    open_loop,
    rail_at_contacts,
)
from femodal.rom.squeal.sources import contact_outputs, mobility_at
from femodal.rom.wheel_rom import wheel_rom


def _timed(fn):
    tracemalloc.start()
    t0 = time.perf_counter()
    out = fn()
    seconds = time.perf_counter() - t0
    peak = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    return out, seconds, peak


def _wall(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def _row(case, seconds, peak, base_seconds, accuracy):
    print(
        f"{case:44s} {seconds:8.3f} {peak:9.0f} {base_seconds:9.3f} {base_seconds / seconds:7.1f}  "
        f"{accuracy}"
    )


def main() -> None:
    print(
        f"{'case':44s} {'time [s]':>8s} {'peak [MB]':>9s} {'base [s]':>9s} {'speedup':>7s}  "
        f"accuracy"
    )
    modes = (
        WheelMode(f_hz=3611.8, lateral=0.1038, vertical=0.0116, roll=-0.8912, damping=1e-4),
        WheelMode(f_hz=3608.8, lateral=0.0233, vertical=-0.0083, roll=-1.5216, damping=1e-4),
    )
    tm = TwoModeModel(modes, 1.12e9)
    mu = np.linspace(-1, 1, 1000)[:, None]
    off = np.linspace(-0.01, 0.01, 1000)[None]
    U, t_rh, m_rh = _timed(lambda: tm.is_unstable(mu, -1.5, off))
    s, t_eig, _ = _timed(lambda: tm.eigenvalues(mu, -1.5, off))
    E = np.any(s.real > 1e-9 * np.abs(s), axis=-1)
    _row(
        "two-mode map, 10^6 points (RH vs eig)",
        t_rh,
        m_rh,
        t_eig,
        f"{100 * np.mean(U == E):.4f} % points agree",
    )

    section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
    basis = fm.solve_modal_basis(
        section, fm.mesh_section(section, fm.MeshSpec()), f_max_hz=10000.0, n_max=12
    )
    c0 = constant_friction(
        0.3, k_hertz_n_per_m=1.12e9, normal_load_n=62e3, speed_m_s=10.0, contact_angle_deg=-1.5
    )
    rom = wheel_rom(basis, f_min_hz=300.0, f_max_hz=3700.0, contacts=[c0])
    wheel = rom.model
    rail = rail_at_contacts(track_rom(), [c0])
    rng = np.random.default_rng(0)
    # friction and contact stiffness vary; the contact angle stays that of the ROMs' contact frame
    # (a model built for one frame refuses another: rebuild the ROMs per angle)
    sets = [
        [
            constant_friction(
                m, k_hertz_n_per_m=k, normal_load_n=62e3, speed_m_s=10.0, contact_angle_deg=-1.5
            )
        ]
        for m, k in zip(rng.uniform(-0.6, 0.6, 1000), rng.uniform(0.8e9, 1.4e9, 1000))
    ]
    (g, f), t_cea, m_cea = _timed(lambda: max_growth_rates(wheel, rail, sets, f_max_hz=6000.0))
    full, t_full, _ = _timed(
        lambda: [complex_eigenvalues(wheel, rail, c, f_max_hz=6000.0) for c in sets[:100]]
    )
    agree = np.mean(
        [
            (len(r.unstable) > 0) == (gi > 1e-9 * 2 * np.pi * fi)
            for r, gi, fi in zip(full, g[:100], f[:100])
        ]
    )
    _row(
        f"CEA {wheel.n_modes} wheel + {rail.n_modes} rail coords, 1000 sets",
        t_cea,
        m_cea,
        10 * t_full,
        f"{100 * agree:.0f} % same verdict as full CEA; {np.mean(g > 0) * 100:.0f} % sets unstable",
    )

    _waveguide_rail(wheel, sets, c0)

    freqs = np.geomspace(200.0, 6000.0, 2000)
    names = contact_outputs([c0])

    def sweep():
        Q = open_loop(
            mobility_at(wheel, freqs, names) + mobility_at(rail, freqs, names), [c0], freqs
        )
        return eigenloci(Q)

    loci, t_nyq, m_nyq = _timed(sweep)
    Q = open_loop(mobility_at(wheel, freqs, names) + mobility_at(rail, freqs, names), [c0], freqs)
    _, t_loop, _ = _timed(lambda: [np.linalg.eig(q) for q in Q])
    full_nyq = nyquist(wheel, rail, [c0], 200.0, 6000.0, n_base=2000)
    _row(
        "Nyquist sweep, 2000 frequencies",
        t_nyq,
        m_nyq,
        t_loop,
        f"{len(full_nyq.crossings)} crossings on the refined grid ({len(full_nyq.f_hz)} points)",
    )
    if "--quick" not in sys.argv:
        _time_domain(basis)


def _waveguide_rail(wheel, sets, c0) -> None:
    """The 60E1 waveguide (examples/rail_60e1_pads.toml's rail): the passive fit for two contact
    points (head centre and 18.5 mm off it), and CEA with the one-contact model for the 1000
    sets."""
    import dataclasses
    from pathlib import Path

    from femodal.app.jobs.rail import load_rail_job
    from femodal.rail import solve_rail
    from femodal.rom.rail_mimo import waveguide_rail_model

    job = load_rail_job(Path(__file__).resolve().parents[1] / "examples" / "rail_60e1_pads.toml")
    result = solve_rail(job.spec, job.mesh, job.solve)
    two = [
        dataclasses.replace(c0, name="tread"),
        dataclasses.replace(c0, name="off", offset_m=(0.0, -0.0185, 0.0)),
    ]
    (model2, fits2), t_fit, m_fit = _timed(
        lambda: waveguide_rail_model(
            result.f_hz, result.transfer, result.points_m, two, "right", cut_on_hz=result.cut_on_hz
        )
    )
    _row(
        "waveguide rail fit, 2 contact points",
        t_fit,
        m_fit,
        t_fit,
        f"{model2.n_modes} modes; worst entry {max(f.rms_error_db.max() for f in fits2):.2f} dB "
        f"rms, passive",
    )
    rail, _ = waveguide_rail_model(
        result.f_hz, result.transfer, result.points_m, [c0], "right", cut_on_hz=result.cut_on_hz
    )
    (g, _), t_cea, m_cea = _timed(lambda: max_growth_rates(wheel, rail, sets, f_max_hz=6000.0))
    _row(
        f"CEA with the waveguide rail ({rail.n_modes} coords), 1000 sets",
        t_cea,
        m_cea,
        t_cea,
        f"{np.mean(g > 0) * 100:.0f} % sets unstable",
    )


def _time_domain(basis) -> None:
    """Item 4: SquealScenario.time_domain as the CLI runs it, then with threadpool limits lifted."""
    from unittest import mock

    from femodal.rom import SquealScenario

    job = SquealScenario()
    (h1, c1), t_one = _wall(lambda: job.time_domain(basis, 0.5))
    with mock.patch(
        "femodal.rom.squeal.timedomain.threadpool_limits", lambda n: contextlib.nullcontext()
    ):
        (h2, c2), t_all = _wall(lambda: job.time_domain(basis, 0.5))
    # tracemalloc would slow the RHS calls 10x
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    _row(
        "time domain, README example (0.5 s)",
        t_one,
        peak,
        t_all,
        f"limit cycle {c1.f_hz:.1f} Hz (threaded: {c2.f_hz:.1f} Hz); target < 30 s",
    )


if __name__ == "__main__":
    main()
