"""femodal view (femodal.app.view), headless."""

from femodal.app.cli import main
from femodal.basis.files import save_basis
from femodal.viz.rerun_log import rrd_entities


def test_view_writes_recording_and_figures(example_basis, tmp_path):
    save_basis(example_basis, tmp_path / "basis.h5")
    out = tmp_path / "view"
    assert (
        main(
            [
                "view",
                str(tmp_path / "basis.h5"),
                "--out",
                str(out),
                "--frames",
                "3",
                "--rolling",
                "(2,0)",
            ]
        )
        == 0
    )
    rows = rrd_entities(out / "wheel.rrd")
    assert sum(k.startswith("/wheel/modes/") for k in rows) == example_basis.n_modes
    assert (out / "figures" / "wheel_mobility.png").exists() and (
        out / "figures" / "wheel_mobility.svg"
    ).exists()
