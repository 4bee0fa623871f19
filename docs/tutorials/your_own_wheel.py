"""Tutorial: your own wheel, from a drawing to a squeal prediction and an export.

Run: python3 docs/tutorials/your_own_wheel.py   (outputs into a temporary folder, figures into
$FEMODAL_DOCS_FIGURES or ./figures)
"""

import os
import tempfile
import tomllib
from pathlib import Path

import numpy as np

import femodal as fm
from femodal.app.cli import main
from femodal.geometry.section import outline_chain
from femodal.rom import ContactGeometryJob, SquealScenario, WheelInput
from femodal.rom.wheelrail import TrackSetup
from femodal.viz.atlas import mode_atlas_figure
from femodal.viz.drawing import wheel_drawing_figure
from femodal.viz.plots import _figure, save_figure

here = Path(__file__).resolve().parent
root = here.parent.parent
out = Path(os.environ.get("FEMODAL_DOCS_FIGURES", "figures"))
out.mkdir(parents=True, exist_ok=True)


results: list[str] = []


def report(line: str) -> None:
    """Print a result line; the page shows them all (figures/own_wheel_results.txt)."""
    print(line)
    results.append(line)


def femodal(*args: str) -> None:
    """Run a femodal command as a shell would (``femodal ARGS``), here in this process."""
    code = main(list(args))
    assert code == 0, f"femodal {' '.join(args)} exited {code}"


# 1. The drawing: every [wheel] key as a dimension. Read your drawing's numbers into them.
job = here / "own_wheel.toml"
design = fm.WheelDesign(**tomllib.loads(job.read_text())["wheel"])
save_figure(wheel_drawing_figure(design), out / "own_wheel_drawing", formats=("png",))

with tempfile.TemporaryDirectory() as tmp:
    tmp = Path(tmp)
    # 2. The job file: checked without computing, then solved
    femodal("validate", "wheel", str(job))
    femodal("wheel", str(job), "--out", str(tmp / "own"), "--quiet")
    basis = fm.load_basis(tmp / "own" / "basis.h5")
    report(f"own wheel: {basis.n_modes} modes below {basis.f_max_hz:g} Hz")

    # 3. A section the parameters cannot express: an outline CSV with an S-shaped web
    s_web = root / "examples" / "wheel_840_s_web.toml"
    femodal("wheel", str(s_web), "--out", str(tmp / "s_web"), "--quiet")
    s_basis = fm.load_basis(tmp / "s_web" / "basis.h5")
    outline = fm.read_outline_csv(root / "examples" / "outlines" / "wheel_840_s_web.csv")
    fig, ax = _figure(size=(4.5, 6.0))
    ax.fill(outline[:, 1] * 1e3, outline[:, 0] * 1e3, color="0.85", ec="0.1", lw=0.8)
    for part, colour in zip(tomllib.loads(s_web.read_text())["section"]["parts"], ("r", "b")):
        chain = outline_chain(outline, *part["between"]) * 1e3  # what the job's 'between' names
        ax.plot(chain[:, 1], chain[:, 0], color=colour, lw=2.0, label=part["name"])
    ax.legend(fontsize=7)
    section = fm.build_wheel_section(design)  # the parametric wheel beside it, for comparison
    other = section.regions[0].outline
    ax.plot(other[:, 1] * 1e3, other[:, 0] * 1e3, color="tab:orange", lw=0.8, ls="--")
    ax.set_aspect("equal")
    ax.set_xlabel("z, mm")
    ax.set_ylabel("r, mm")
    ax.set_title("S-web outline (grey) and the parametric wheel (dashed)", fontsize=8)
    save_figure(fig, out / "own_wheel_outline", formats=("png",))

    # 4. The labels: the same families on both wheels; how far the S-web moved them
    for label in ("(2,0)", "(3,0)", "(4,0)", "(0,1)", "(2,r)"):
        if label in basis.label and label in s_basis.label:
            f1, f2 = basis.f_hz[basis.index(label)], s_basis.f_hz[s_basis.index(label)]
            report(
                f"{label}: {f1:7.1f} Hz parametric, {f2:7.1f} Hz S-web "
                f"({100 * (f2 / f1 - 1):+.1f} %)"
            )
    save_figure(
        mode_atlas_figure(s_basis, title="S-web wheel: mode atlas"),
        out / "own_wheel_atlas",
        formats=("png",),
    )

    # 5. The contact from its profile: S1002 on 60E1 at 1:40, the 840 mm wheels
    setup = TrackSetup(radius_right_m=0.42, radius_left_m=0.42)
    geometry = ContactGeometryJob(setup=setup, normal_load_n=50e3).run()
    hertz = geometry.hertz_at_centre["right"]
    report(
        f"contact: conicity {geometry.lambda_eq_3mm['harmonic']:.3f} at 3 mm, flange contact "
        f"from {1e3 * geometry.flange_onset_y_m['right']:.1f} mm; Hertz at the centre: "
        f"a = {1e3 * hertz['a_m']:.1f} mm, b = {1e3 * hertz['b_m']:.1f} mm, "
        f"k = {hertz['k_hertz_n_per_m']:.3g} N/m"
    )

    # 6. Squeal of the S-web wheel in Ding's reference conditions
    result = SquealScenario(wheel=WheelInput(f_min_hz=200.0, f_max_hz=5000.0)).run(s_basis)
    for u in sorted(result.cea.unstable, key=lambda u: u.f_hz):
        report(
            f"S-web: unstable at {u.f_hz:7.1f} Hz, growth {u.growth_rate:6.2f} 1/s ({u.mechanism})"
        )

    # 7. Export: a universal file for test analysis (the Nastran deck of the flexible body is
    # one more command, on the page)
    femodal("export", str(tmp / "s_web" / "basis.h5"), "--to", "uff", "--out", str(tmp / "w.uff"))
    report(f"exported {(tmp / 'w.uff').stat().st_size / 1e6:.1f} MB UFF")
    assert np.isfinite(basis.f_hz).all() and s_basis.n_modes > 10

(out / "own_wheel_results.txt").write_text("\n".join(results) + "\n")
