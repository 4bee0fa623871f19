"""Tutorial: from the wheel geometry to a squeal prediction (Ding's reference case).

Run: python3 docs/tutorials/wheel_to_squeal.py   (figures into $FEMODAL_DOCS_FIGURES or ./figures)
"""

import os
from pathlib import Path

import femodal as fm
from femodal.rom import SquealScenario, WheelInput
from femodal.viz.atlas import mode_atlas_figure
from femodal.viz.plots import nyquist_figure, save_figure, wheel_mobility_figure

out = Path(os.environ.get("FEMODAL_DOCS_FIGURES", "figures"))
out.mkdir(parents=True, exist_ok=True)

# 1. The wheel: section, mesh (coarser than the default, so that the tutorial runs in seconds),
# basis
section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
mesh = fm.mesh_section(section, fm.MeshSpec().scaled(1.5))
basis = fm.solve_modal_basis(section, mesh, f_max_hz=6000.0, n_max=10)
print(f"{basis.n_modes} modes below 6 kHz; (2,0) at {basis.f_hz[basis.index('(2,0)')]:.0f} Hz")
save_figure(
    mode_atlas_figure(basis, title="example wheel: mode atlas"),
    out / "tutorial_atlas",
    formats=("png",),
)
save_figure(wheel_mobility_figure(basis), out / "tutorial_wheel_mobility", formats=("png",))

# 2. Squeal: Ding's reference input set (right wheel, 10 m/s, 62 kN, lateral creepage -0.025,
#    Huang's falling friction law, the published equivalent track)
scenario = SquealScenario(wheel=WheelInput(f_min_hz=200.0, f_max_hz=5000.0))
result = scenario.run(basis)
for u in sorted(result.cea.unstable, key=lambda u: u.f_hz):
    modes = ", ".join(k.label for k in list(u.wheel_participation)[:2])
    print(f"unstable at {u.f_hz:7.1f} Hz, growth {u.growth_rate:6.2f} 1/s, {u.mechanism}: {modes}")
save_figure(nyquist_figure(result.nyquist), out / "tutorial_nyquist", formats=("png",))
assert result.cea.unstable, "the reference case squeals"
