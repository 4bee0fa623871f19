"""Tutorial: the 60E1 rail on resilient pads as a waveguide: dispersion and mobilities.

Run: python3 docs/tutorials/rail.py   (figures into $FEMODAL_DOCS_FIGURES or ./figures)
"""

import os
from pathlib import Path

import numpy as np

from femodal.fe.mesh import MeshSpec
from femodal.rail import EXAMPLE_PAD, RailSolve, RailSpec, solve_rail
from femodal.viz.plots import dispersion_figure, mobility_figure, save_figure

out = Path(os.environ.get("FEMODAL_DOCS_FIGURES", "figures"))
out.mkdir(parents=True, exist_ok=True)

pad = EXAMPLE_PAD
spec = RailSpec(pad=pad, response_y_m=(0.0, 0.0185))
result = solve_rail(
    spec,
    MeshSpec(size_m=0.025, tread_size_m=0.01),
    RailSolve(f_min_hz=50.0, f_max_hz=4000.0, n_frequencies=80),
)
print(
    f"{len(result.branches)} tracked wave branches; cut-ons at "
    f"{np.round(result.cut_on_hz[:4]).tolist()} Hz"
)
save_figure(
    dispersion_figure(result.branches, title="60E1 on pads: dispersion"),
    out / "tutorial_rail_dispersion",
    formats=("png",),
)
T = result.transfer
curves = {
    "vertical, head centre": T[:, 2, 2],
    "lateral, head centre": T[:, 1, 1],
    "lateral-vertical, 18.5 mm off centre": T[:, 4, 5],
    "vertical transfer centre -> 18.5 mm": T[:, 2, 5],
}
save_figure(
    mobility_figure(result.f_hz, curves, title="60E1 on pads: point and transfer mobilities"),
    out / "tutorial_rail_mobility",
    formats=("png",),
)
# symmetric rail: no cross term at the centre
assert np.abs(T[:, 1, 2]).max() < 1e-4 * np.abs(T[:, 2, 2]).max()
