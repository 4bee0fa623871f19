"""The femodal wheelset as a flexible body in EXUDYN, on its axle-box springs: load the body, hang
it on a Cartesian spring at each journal's bearing seat, and compare EXUDYN's own eigenvalue
analysis of that system with femodal's journal body on the same springs.

    femodal wheelset --example --out out/wheelset
    femodal export out/wheelset/basis.h5 --to exudyn --out out/wheelset/wheelset.npz
    python3 examples/exudyn_wheelset.py out/wheelset/wheelset.npz out/wheelset/basis.h5

The body's floating frame is the right journal's master (its seat clamped to the frame); its
modes are the left journal's six constraint modes and the fixed-interface modes. Each spring acts
at a marker on its bearing seat (the seat's nodes, equal weights): radial 1.2 MN/m, axial
5 MN/m per box, a passenger car's primary suspension. The lowest modes are the wheelset bouncing
and swaying (7.7 Hz), pitching and yawing (10.5 Hz) and moving along its axle (15.6 Hz) on the
springs; the spin stays free; then the axle's torsion and bending.
"""

from __future__ import annotations

import sys

import numpy as np

RADIAL_N_PER_M = 1.2e6
AXIAL_N_PER_M = 5.0e6


def seat_markers(body_file: str) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per journal: the body's node numbers on its bearing seat and their centroid (m)."""
    data = np.load(body_file, allow_pickle=True)
    points = data["xRef"].reshape(-1, 3)
    seats = {}
    for name in ("journal_right", "journal_left"):
        nodes = np.unique(data[f"nodeSet_{name}"])
        seats[name] = (nodes, points[nodes].mean(axis=0))
    return seats


def exudyn_frequencies(body_file: str) -> np.ndarray:
    """Natural frequencies (Hz, ascending) of the body on its axle-box springs, by EXUDYN."""
    import exudyn as exu
    from exudyn.FEM import ObjectFFRFreducedOrderInterface
    from exudyn.itemInterface import (
        MarkerBodyPosition,
        MarkerSuperElementRigid,
        ObjectConnectorCartesianSpringDamper,
        ObjectGround,
    )

    from femodal.rom.exchange.exudyn import system_frequencies

    body = ObjectFFRFreducedOrderInterface()
    body.LoadFromFile(body_file)
    system = exu.SystemContainer()
    mbs = system.AddSystem()
    added = body.AddObjectFFRFreducedOrder(mbs, positionRef=[0.0, 0.0, 0.0])
    ground = mbs.AddObject(ObjectGround())
    stiffness = [RADIAL_N_PER_M, RADIAL_N_PER_M, AXIAL_N_PER_M]
    for nodes, centre in seat_markers(body_file).values():
        seat = mbs.AddMarker(
            MarkerSuperElementRigid(
                bodyNumber=added["oFFRFreducedOrder"],
                meshNodeNumbers=nodes.tolist(),
                weightingFactors=[1.0 / len(nodes)] * len(nodes),
            )
        )
        fixed = mbs.AddMarker(MarkerBodyPosition(bodyNumber=ground, localPosition=list(centre)))
        mbs.AddObject(
            ObjectConnectorCartesianSpringDamper(markerNumbers=[fixed, seat], stiffness=stiffness)
        )
    mbs.Assemble()
    return system_frequencies(mbs)


def femodal_frequencies(body_file: str, basis_file: str) -> np.ndarray:
    """The same system from femodal's journal body: the springs added to the reduced stiffness
    at each seat's centroid (master translation plus the rotation times the lever)."""
    from scipy.linalg import eigh

    from femodal.basis.files import load_basis
    from femodal.rom.craig_bampton import journal_body

    body = journal_body(load_basis(basis_file))
    K = body.stiffness_matrix.copy()
    for k, (_, centre) in enumerate(seat_markers(body_file).values()):
        dz = centre[2] - body.points[k][2]
        for axis, (stiff, row) in enumerate(
            zip((RADIAL_N_PER_M, RADIAL_N_PER_M, AXIAL_N_PER_M), ((0, 4), (1, 3), (2, None)))
        ):
            c = np.zeros(len(K))
            c[6 * k + axis] = 1.0
            if row[1] is not None:  # X at the centroid: X + RY dz; Y: Y - RX dz
                c[6 * k + row[1]] = dz if axis == 0 else -dz
            K += stiff * np.outer(c, c)
    w2 = eigh(K, body.mass_matrix, eigvals_only=True)
    return np.sqrt(np.clip(w2, 0.0, None)) / (2 * np.pi)


def main(body_file: str, basis_file: str, n_compare: int = 16) -> float:
    """Print EXUDYN's first ``n_compare`` frequencies against femodal's; returns the largest
    relative difference (the spin's zero left out)."""
    found = exudyn_frequencies(body_file)
    reference = femodal_frequencies(body_file, basis_file)
    assert found[0] < 1e-2 and reference[0] < 1e-2  # the spin about the axle
    found, reference = found[1 : n_compare + 1], reference[1 : n_compare + 1]
    error = np.abs(found / reference - 1)
    for f_e, f_r, e in zip(found, reference, error):
        print(f"  EXUDYN {f_e:9.2f} Hz   femodal {f_r:9.2f} Hz   {100 * e:.4f} %")
    return float(error.max())


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    worst = main(sys.argv[1], sys.argv[2])
    print(f"largest difference: {100 * worst:.4f} %")
    sys.exit(0 if worst < 1e-3 else 1)
