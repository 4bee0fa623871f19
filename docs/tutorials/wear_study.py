"""Tutorial: how the wheel's modes move with hollow wear, paired by mode identity (MAC).

Run: python3 docs/tutorials/wear_study.py   (figures into $FEMODAL_DOCS_FIGURES or ./figures)
The same study with contact geometry and squeal per state, on dask:
femodal study examples/study_wear.toml
"""

import dataclasses
import os
from pathlib import Path

import numpy as np

import femodal as fm
from femodal.basis.compare import pair_bases
from femodal.viz.plots import _figure, save_figure

out = Path(os.environ.get("FEMODAL_DOCS_FIGURES", "figures"))
out.mkdir(parents=True, exist_ok=True)

spec = fm.MeshSpec().scaled(1.5)
depths_mm = (0.0, 1.0, 2.0, 3.0)
bases = []
for depth in depths_mm:
    section = fm.build_wheel_section(
        dataclasses.replace(fm.EXAMPLE_WHEEL, hollow_depth_m=depth * 1e-3)
    )
    bases.append(
        fm.solve_modal_basis(section, fm.mesh_section(section, spec), f_max_hz=5000.0, n_max=8)
    )
new = bases[0]
shown = [
    label
    for label in ("(2,0)", "(3,0)", "(4,0)", "(5,0)", "(6,0)", "(2,1)", "(3,r)")
    if label in new.label
]
shift = {label: [0.0] for label in shown}
for worn in bases[1:]:
    pairs = {p.label_a: p for p in pair_bases(new, worn)}
    for label in shown:
        shift[label].append(pairs[label].df_percent)
        assert pairs[label].label_b == label  # the labels survive the wear
fig, ax = _figure()
for label in shown:
    ax.plot(depths_mm, shift[label], "o-", label=label)
ax.set_xlabel("hollow wear depth [mm]")
ax.set_ylabel("frequency change [%]")
ax.legend(fontsize=8)
ax.set_title("example wheel: modes under hollow wear (paired by MAC)")
save_figure(fig, out / "tutorial_wear", formats=("png",))
for label in shown:
    print(f"{label}: {np.round(shift[label], 2).tolist()} %")
