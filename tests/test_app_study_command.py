"""femodal study (femodal.app.study.command): tables, figures, report; partial studies."""

from sample_jobs import STUDY_BASE

from femodal.app.cli import main


def test_study_command_writes_tables_figures_and_report(tmp_path, capsys):
    config = tmp_path / "study.toml"
    config.write_text(
        """
[study]
kind = "wear"
name = "cli wear"
n_variants = 2
"""
        + STUDY_BASE
        + """[wear]
radius_loss_m = [0.02]
"""
    )
    out = tmp_path / "out"
    assert main(["study", str(config), "--out", str(out), "--serial"]) == 0
    for name in ("modes.csv", "occurrence.csv", "ranking.csv", "study.json", "report.html"):
        assert (out / name).exists(), name
    assert (out / "figures" / "frequencies_by_state.png").exists()
    assert "cli wear: ranking" in capsys.readouterr().out
    # resumes: nothing to do
    assert main(["study", str(config), "--out", str(out), "--serial"]) == 0
    assert "0 task(s) run" in capsys.readouterr().err


def test_study_with_a_failing_design_writes_the_others_and_exits_3(
    tmp_path, fail_thin_webs, capsys
):
    """One design of four fails at run time: the three good ones are ranked and reported, the
    failed one is listed, and the command exits 3."""
    import json

    config = tmp_path / "study.toml"
    config.write_text(
        """
[study]
kind = "screening"
name = "partial"
n_variants = 0
"""
        + STUDY_BASE
        + """[[sweep]]
parameter = "web_thickness_m"
values = [0.02, 0.03, 0.035]
"""
    )
    out = tmp_path / "out"
    assert main(["study", str(config), "--out", str(out), "--serial"]) == 3
    ranking = (out / "ranking.csv").read_text().splitlines()
    assert len(ranking) == 1 + 3 and not any("0.02" in row for row in ranking[1:])
    study = json.loads((out / "study.json").read_text())
    assert [f["name"] for f in study["failed"]] == ["design 1: web_thickness_m=0.02"]
    assert "Failed tasks" in (out / "report.html").read_text() and (out / "modes.csv").exists()
    assert "1 of 4 states failed" in capsys.readouterr().err
