"""femodal report (femodal.app.report) and the wheel's --view flag."""

from sample_jobs import COARSE_WHEEL as COARSE

from femodal.app.cli import main


def test_wheel_view_flag_and_report(tmp_path):
    config = tmp_path / "w.toml"
    config.write_text(COARSE)
    out = tmp_path / "out"
    assert main(["wheel", str(config), "--out", str(out), "--view", "--quiet"]) == 0
    assert (out / "wheel.rrd").stat().st_size > 0
    assert main(["report", str(out)]) == 0
    page = (out / "report.html").read_text()
    assert "wheel.rrd" in page and "<img" in page


def test_report_of_nothing_fails_cleanly(tmp_path, capsys):
    assert main(["report", str(tmp_path)]) == 2
    assert "no femodal results" in capsys.readouterr().err
