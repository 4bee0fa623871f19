"""The femodal command (femodal.app.cli): help for every command, exit codes from a real process."""

import subprocess
import sys

import pytest

from femodal.app.cli import main


def test_help_for_every_command(capsys):
    for argv in (
        ["--help"],
        ["wheel", "--help"],
        ["rail", "--help"],
        ["rom", "--help"],
        ["rom", "wheel", "--help"],
        ["view", "--help"],
        ["report", "--help"],
        ["study", "--help"],
        ["rom", "rail", "--help"],
        ["export", "--help"],
        ["squeal", "--help"],
    ):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 0
    assert "modes" in capsys.readouterr().out


def test_console_script_exit_code(tmp_path):
    result = subprocess.run(
        [sys.executable, "-m", "femodal.app.cli", "wheel", str(tmp_path / "missing.toml")],
        capture_output=True,
        text=True,
    )
    assert result.returncode == 2 and "cannot be read" in result.stderr
