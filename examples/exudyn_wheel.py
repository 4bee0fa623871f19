"""The femodal wheel as a flexible body in EXUDYN: load the body, put it in a multibody system and
recover its frequencies with EXUDYN's own eigenvalue analysis of the assembled system.

    femodal wheel --example --out out/example
    femodal export out/example/basis.h5 --to exudyn --interface hub --out out/example/wheel.npz
    python3 examples/exudyn_wheel.py out/example/wheel.npz out/example/basis.h5

With its floating frame (the hub) held, the body has the clamped frequencies of the basis; free, six
rigid-body modes and the free wheel with a rigid hub (femodal's Craig-Bampton body, the reference).
"""

from __future__ import annotations

import sys

import numpy as np


def exudyn_frequencies(body_file: str, frame: str = "free") -> np.ndarray:
    """Natural frequencies (Hz, ascending) of the body in an EXUDYN system, its frame ``"fixed"``
    (the six coordinates of the rigid-body node held) or ``"free"``."""
    import exudyn as exu
    from exudyn.FEM import ObjectFFRFreducedOrderInterface

    from femodal.rom.exchange.exudyn import system_frequencies

    body = ObjectFFRFreducedOrderInterface()
    body.LoadFromFile(body_file)
    system = exu.SystemContainer()
    mbs = system.AddSystem()
    body.AddObjectFFRFreducedOrder(mbs, positionRef=[0.0, 0.0, 0.0])
    mbs.Assemble()
    return system_frequencies(mbs, held=tuple(range(6)) if frame == "fixed" else ())


def main(body_file: str, basis_file: str, n_compare: int = 10) -> float:
    """Print EXUDYN's first ``n_compare`` flexible frequencies against femodal's; returns the
    largest
    relative difference."""
    from femodal.basis.files import load_basis
    from femodal.rom.craig_bampton import craig_bampton

    basis = load_basis(basis_file)
    reference = {
        "fixed": craig_bampton(basis).frequencies_hz("fixed"),
        "free": craig_bampton(basis).frequencies_hz("free")[6:],
    }
    worst = 0.0
    for frame in ("fixed", "free"):
        found = exudyn_frequencies(body_file, frame)
        if frame == "free":
            assert np.all(found[:6] < 1e-2), found[:6]  # six rigid-body modes
            found = found[6:]
        ref = reference[frame][:n_compare]
        error = np.abs(found[:n_compare] / ref - 1)
        worst = max(worst, float(error.max()))
        print(f"frame {frame}:")
        for f_e, f_r, e in zip(found, ref, error):
            print(f"  EXUDYN {f_e:9.2f} Hz   femodal {f_r:9.2f} Hz   {100 * e:.4f} %")
    return worst


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    print(f"largest difference: {100 * main(sys.argv[1], sys.argv[2]):.4f} %")
