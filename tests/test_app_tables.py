"""Every command's result table keeps the wheel table's 80-column layout: no line wider than 80
characters and one line per row (a wrapped row's continuation has an empty first cell), with
--wide for the columns that do not fit."""

import pytest
from sample_jobs import STUDY_BASE

from femodal.app.cli import main

WHEELSET = """
[mesh]
size_m = 0.03
tread_size_m = 0.012
[solve]
f_max_hz = 2000.0
n_max = 3
"""
STUDY = (
    '[study]\nkind = "screening"\nn_variants = 0\n'
    + STUDY_BASE
    + '[[sweep]]\nparameter = "web_thickness_m"\nvalues = [0.02, 0.03]\n'
)


def _check_80(out: str) -> list[str]:
    lines = out.splitlines()
    assert lines, "no table printed"
    assert max(len(line) for line in lines) <= 80, [line for line in lines if len(line) > 80]
    if any(line.startswith("│") for line in lines):  # a boxed table
        rows = [line for line in lines if line.startswith("│")]
        assert rows and all(row.split("│")[1].strip() for row in rows), rows
        return rows
    # a plain table: its rows below the rule, each with its first cell (no continuation line)
    rule = next(i for i, line in enumerate(lines) if set(line.strip()) == {"─"})
    rows = [line for line in lines[rule + 1 :] if line.strip()]
    body = [line for line in rows if not line.startswith(("wrote", "note"))]
    assert body and all(line[:3].strip() for line in body), body
    return body


@pytest.fixture
def eighty(monkeypatch):
    monkeypatch.setenv("COLUMNS", "80")


def test_squeal_table(basis_file, tmp_path, capsys, eighty):
    assert main(["squeal", "--example", "--basis", str(basis_file), "--out", str(tmp_path)]) == 0
    rows = _check_80(capsys.readouterr().out)
    assert (
        main(
            ["squeal", "--example", "--basis", str(basis_file), "--out", str(tmp_path)] + ["--wide"]
        )
        == 0
    )
    wide = capsys.readouterr().out
    assert "Nyquist f [Hz]" in wide and len(
        [r for r in wide.splitlines() if r.startswith("│")]
    ) == len(rows)


def test_sound_table(basis_file, tmp_path, capsys, eighty):
    argv = ["sound", str(basis_file), "--f-max", "800", "--count", "2", "--out", str(tmp_path)]
    assert main(argv) == 0
    _check_80(capsys.readouterr().out)


def test_contact_table(tmp_path, capsys, eighty):
    assert main(["contact", "--example", "--out", str(tmp_path)]) == 0
    _check_80(capsys.readouterr().out)


def test_wheelset_table(tmp_path, capsys, eighty):
    job = tmp_path / "ws.toml"
    job.write_text(WHEELSET)
    assert main(["wheelset", str(job), "--out", str(tmp_path / "out")]) == 0
    _check_80(capsys.readouterr().out)


def test_study_table(tmp_path, capsys, eighty):
    job = tmp_path / "study.toml"
    job.write_text(STUDY)
    assert main(["study", str(job), "--out", str(tmp_path / "out"), "--serial"]) == 0
    _check_80(capsys.readouterr().out)
