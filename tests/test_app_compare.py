"""femodal compare (femodal.app.compare): pairs.csv and --inherit-labels on two solved wheels."""

import csv

import femodal as fm
from femodal.app.cli import main


def test_hollow_wear_pairs_follow_the_smooth_shift(tmp_path):
    """1 mm of hollow wear moves the low modes by under 3 %; the pairs keep n, the MAC stays high,
    and femodal compare writes them (with --inherit-labels, B relabelled with A's labels)."""
    from femodal.basis.solve import SolveOptions
    from femodal.wheel.job import WheelJob

    folders = {}
    for name, depth in (("new", 0.0), ("worn", 0.001)):
        design = fm.WheelDesign(hollow_depth_m=depth)
        job = WheelJob(
            section=fm.build_wheel_section(design),
            design=design,
            mesh=fm.MeshSpec(size_m=0.02, tread_size_m=0.006),
            solve=SolveOptions(f_max_hz=4000.0, n_max=6),
        )
        folders[name] = tmp_path / name
        folders[name].mkdir()
        fm.save_basis(job.run(), folders[name] / "basis.h5")
    out = tmp_path / "cmp"
    assert (
        main(
            [
                "compare",
                str(folders["new"]),
                str(folders["worn"] / "basis.h5"),
                "--out",
                str(out),
                "--quiet",
                "--inherit-labels",
            ]
        )
        == 0
    )
    rows = list(csv.DictReader((out / "pairs.csv").open()))
    low = [r for r in rows if float(r["f_a_hz"]) < 3000.0]
    assert low and all(abs(float(r["df_percent"])) < 3.0 and float(r["mac"]) > 0.9 for r in low)
    relabelled = fm.load_basis(out / "basis.h5")
    for r in rows:
        assert relabelled.label[int(r["index_b"])].split("#")[0] == r["label_a"].split("#")[0]
