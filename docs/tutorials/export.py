"""Tutorial: export a wheel basis to other solvers and read it back with independent readers.

Run: python3 docs/tutorials/export.py   (files into a temporary folder, figures into
$FEMODAL_DOCS_FIGURES or ./figures)
"""

import os
import tempfile
from pathlib import Path

import numpy as np

import femodal as fm
from femodal.basis.revolve import default_angles
from femodal.rom import state_space, wheel_rom
from femodal.rom.craig_bampton import craig_bampton
from femodal.rom.exchange import save_state_space, write_uff
from femodal.rom.exchange.nastran import revolved_geometry, write_nastran_dmig
from femodal.viz.plots import mobility_figure, save_figure

out = Path(os.environ.get("FEMODAL_DOCS_FIGURES", "figures"))
out.mkdir(parents=True, exist_ok=True)

section = fm.build_wheel_section(fm.EXAMPLE_WHEEL)
basis = fm.solve_modal_basis(
    section, fm.mesh_section(section, fm.MeshSpec().scaled(1.5)), f_max_hz=4000.0, n_max=8
)
with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    # the universal file: mode shapes and point mobilities
    f = np.geomspace(20.0, basis.f_max_hz, 400)
    write_uff(
        basis,
        tmp / "wheel.uff",
        frf=(f, fm.mobility(basis, f, directions=(1, 2, 3)), ("1", "2", "3")),
    )
    # the wheel ROM as a state space, for MATLAB and NumPy
    model = state_space(wheel_rom(basis).model)
    for suffix in ("mat", "npz"):
        save_state_space(model, tmp / f"wheel.{suffix}")
    import pyuff  # an independent reader of the universal file

    sets = pyuff.UFF(str(tmp / "wheel.uff")).read_sets()
    shapes = [s for s in sets if s["type"] == 55]
    frfs = [s for s in sets if s["type"] == 58]
    print(f"UFF: {len(shapes)} mode shapes (dataset 55), {len(frfs)} FRFs (dataset 58)")
    from scipy.io import loadmat  # and MATLAB's format through scipy

    mat = loadmat(tmp / "wheel.mat")
    print("MAT state space:", {k: v.shape for k, v in mat.items() if k in ("A", "B", "C", "D")})
    body = craig_bampton(basis)  # the Craig-Bampton body, master node on the axle at the hub
    write_nastran_dmig(
        body, tmp / "wheel.bdf", geometry=revolved_geometry(basis, default_angles(basis.n_max))
    )
    from pyyeti.nastran import bulk  # the Craig-Bampton body's DMIG matrices, read back

    dmig = bulk.rddmig(str(tmp / "wheel.bdf"))
    print("Nastran DMIG:", {k: v.shape for k, v in dmig.items()})
    vertical = next(s for s in frfs if s["rsp_dir"] == 3 and s["ref_dir"] == 3)
    fig = mobility_figure(
        np.real(vertical["x"]),
        {"Y33 read back from the UFF (dataset 58)": vertical["data"]},
        title="example wheel: exported vertical point mobility",
    )
    save_figure(fig, out / "tutorial_export_frf", formats=("png",))
